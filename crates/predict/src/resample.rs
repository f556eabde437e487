//! Effective sample size and systematic resampling of particle weights.

use rand::Rng;
use rand_pcg::Pcg64;

/// Effective sample size `(sum w)^2 / sum w^2` of (not necessarily normalised) weights.
///
/// It is `N` for equal weights and `1` when one particle holds all the weight. Returns `0`
/// for an empty slice or when the weights sum to zero or to a non-finite value.
///
/// ```
/// use standoff_predict::resample::effective_sample_size;
/// assert_eq!(effective_sample_size(&[0.25; 4]), 4.0);
/// assert_eq!(effective_sample_size(&[0.0, 3.0, 0.0]), 1.0);
/// assert_eq!(effective_sample_size(&[]), 0.0);
/// ```
pub fn effective_sample_size(weights: &[f64]) -> f64 {
    let (sum, sum_sq) = weights
        .iter()
        .fold((0.0, 0.0), |(s, q), &w| (s + w, q + w * w));
    ess_of_sums(sum, sum_sq)
}

/// The effective sample size from the weights' sum and sum of squares, both added in index
/// order from `0.0` (as [`effective_sample_size`] does); `0` when either is not finite and
/// positive.
pub(crate) fn ess_of_sums(sum: f64, sum_sq: f64) -> f64 {
    let usable = |x: f64| x.is_finite() && x > 0.0;
    if !(usable(sum) && usable(sum_sq)) {
        return 0.0;
    }
    sum * sum / sum_sq
}

/// Systematic resampling: the indices of `count` particles drawn with probability
/// proportional to `weights`, using one uniform offset `u ~ U[0, 1)` and the stratified
/// points `(u + k) / count`, `k = 0 .. count` (Kitagawa 1996). Indices come out sorted.
///
/// Particle `i` is copied either `floor(count w_i)` or `ceil(count w_i)` times (with
/// normalised `w_i`), so the resampled set keeps the weighted distribution with the lowest
/// variance of the usual schemes.
///
/// Weights that are negative or not finite count as zero. If no weight is positive (or
/// `weights` is empty) there is nothing to draw from proportionally: the result is then the
/// even spread `k * len / count` over the existing particles (empty when `weights` is empty).
///
/// ```
/// use rand::SeedableRng;
/// use standoff_predict::resample::systematic_resample;
/// let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
/// let idx = systematic_resample(&[0.0, 0.5, 0.0, 0.5], 4, &mut rng);
/// assert_eq!(idx, vec![1, 1, 3, 3]);
/// ```
pub fn systematic_resample(weights: &[f64], count: usize, rng: &mut Pcg64) -> Vec<usize> {
    let mut out = Vec::with_capacity(count);
    systematic_resample_into(weights, count, rng, &mut out);
    out
}

/// [`systematic_resample`] writing into `out` (cleared first), to reuse its allocation.
pub fn systematic_resample_into(
    weights: &[f64],
    count: usize,
    rng: &mut Pcg64,
    out: &mut Vec<usize>,
) {
    out.clear();
    if weights.is_empty() || count == 0 {
        return;
    }
    let clean = |w: f64| if w.is_finite() && w > 0.0 { w } else { 0.0 };
    let total: f64 = weights.iter().map(|&w| clean(w)).sum();
    if !(total.is_finite() && total > 0.0) {
        let n = weights.len();
        out.extend((0..count).map(|k| k * n / count));
        return;
    }
    let step = total / count as f64;
    let mut target = rng.random::<f64>() * step;
    let mut cumulative = 0.0;
    let mut i = 0usize;
    let last_positive = weights.iter().rposition(|&w| clean(w) > 0.0).unwrap_or(0);
    for _ in 0..count {
        // Advance to the particle whose cumulative interval holds `target`; never past the
        // last positive weight (guards against the cumulative sum falling short of `total`
        // by rounding).
        while i < last_positive && cumulative + clean(weights[i]) <= target {
            cumulative += clean(weights[i]);
            i += 1;
        }
        out.push(i);
        target += step;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use rand::SeedableRng;

    #[test]
    fn copies_are_floor_or_ceil_of_expected() {
        let mut rng = Pcg64::seed_from_u64(7);
        let weights: Vec<f64> = (0..50).map(|i| ((i * 37) % 11) as f64 + 0.5).collect();
        let total: f64 = weights.iter().sum();
        for count in [10, 50, 173] {
            let idx = systematic_resample(&weights, count, &mut rng);
            assert_eq!(idx.len(), count);
            assert!(idx.windows(2).all(|w| w[0] <= w[1]));
            for (i, w) in weights.iter().enumerate() {
                let copies = idx.iter().filter(|&&j| j == i).count() as f64;
                let expected = count as f64 * w / total;
                assert!(
                    copies >= expected.floor() - 1e-9 && copies <= expected.ceil() + 1e-9,
                    "particle {i}: {copies} copies, expected {expected}"
                );
            }
        }
    }

    #[test]
    fn zero_weights_are_never_drawn() {
        let mut rng = Pcg64::seed_from_u64(3);
        let weights = [0.0, 1.0, 0.0, 0.0, 2.0, 0.0, f64::NAN, -1.0];
        for _ in 0..100 {
            let idx = systematic_resample(&weights, 9, &mut rng);
            assert!(idx.iter().all(|&i| i == 1 || i == 4));
        }
    }

    #[test]
    fn all_zero_weights_give_even_spread() {
        let mut rng = Pcg64::seed_from_u64(3);
        assert_eq!(
            systematic_resample(&[0.0; 4], 8, &mut rng),
            vec![0, 0, 1, 1, 2, 2, 3, 3]
        );
        assert!(systematic_resample(&[], 3, &mut rng).is_empty());
        assert!(systematic_resample(&[1.0], 0, &mut rng).is_empty());
    }

    #[test]
    fn ess_of_two_levels() {
        assert_relative_eq!(
            effective_sample_size(&[1.0, 1.0, 2.0]),
            16.0 / 6.0,
            epsilon = 1e-12
        );
        assert_eq!(effective_sample_size(&[0.0, 0.0]), 0.0);
        assert_eq!(effective_sample_size(&[f64::INFINITY, 1.0]), 0.0);
    }
}
