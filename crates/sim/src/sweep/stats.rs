//! Statistics of one grid point's values: mean, sample standard deviation and the 95 %
//! Student-t confidence interval of the mean.

/// Mean, sample standard deviation and 95 % Student-t interval of the mean.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Stats {
    pub(super) mean: Option<f64>,
    pub(super) std: Option<f64>,
    pub(super) ci95: Option<(f64, f64)>,
}

impl Stats {
    /// The statistics of `xs`; `None` where there are too few values (`std` and the
    /// interval need 2, the mean 1) or the result is not finite.
    pub(super) fn of(xs: &[f64]) -> Self {
        let n = xs.len();
        if n == 0 {
            return Self {
                mean: None,
                std: None,
                ci95: None,
            };
        }
        let mean = xs.iter().sum::<f64>() / n as f64;
        if n < 2 {
            return Self {
                mean: Some(mean),
                std: None,
                ci95: None,
            };
        }
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let std = var.sqrt();
        let half = student_t_975(n as u64 - 1) * std / (n as f64).sqrt();
        let finite = |x: f64| x.is_finite().then_some(x);
        Self {
            mean: finite(mean),
            std: finite(std),
            ci95: (half.is_finite() && mean.is_finite()).then_some((mean - half, mean + half)),
        }
    }
}

/// The 0.975 quantile of Student's t distribution with `df >= 1` degrees of freedom.
///
/// Exact table values (to 6 digits) for `df <= 30`, above that the Cornish-Fisher
/// expansion in `1 / df` about the normal quantile 1.959964, which is within 1e-6 there.
fn student_t_975(df: u64) -> f64 {
    const TABLE: [f64; 30] = [
        12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157,
        2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922,
        2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831,
        2.048407, 2.045230, 2.042272,
    ];
    if df == 0 {
        return f64::INFINITY;
    }
    if let Some(t) = TABLE.get(df as usize - 1) {
        return *t;
    }
    let z: f64 = 1.959_963_984_540_054;
    let n = df as f64;
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * n)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn stats_of_known_values() {
        let s = Stats::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_abs_diff_eq!(s.mean.unwrap(), 2.5, epsilon = 1e-12);
        assert_abs_diff_eq!(s.std.unwrap(), (5.0f64 / 3.0).sqrt(), epsilon = 1e-12);
        let half = 3.182446 * (5.0f64 / 3.0).sqrt() / 2.0;
        let (lo, hi) = s.ci95.unwrap();
        assert_abs_diff_eq!(lo, 2.5 - half, epsilon = 1e-9);
        assert_abs_diff_eq!(hi, 2.5 + half, epsilon = 1e-9);
        assert_eq!(Stats::of(&[]).mean, None);
        let one = Stats::of(&[7.0]);
        assert_eq!((one.mean, one.std, one.ci95), (Some(7.0), None, None));
    }

    #[test]
    fn student_t_expansion_meets_the_table() {
        // Reference quantiles: t(0.975, 30) = 2.042272, t(0.975, 31) = 2.039513,
        // t(0.975, 60) = 2.000298, t(0.975, 120) = 1.979930, the normal 1.959964.
        assert_abs_diff_eq!(student_t_975(30), 2.042272, epsilon = 1e-6);
        assert_abs_diff_eq!(student_t_975(31), 2.039513, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(60), 2.000298, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(120), 1.979930, epsilon = 2e-6);
        assert_abs_diff_eq!(student_t_975(1_000_000), 1.959964, epsilon = 1e-5);
    }
}
