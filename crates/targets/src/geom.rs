//! Private planar helpers (closest point on a segment) until standoff-geometry has them.

use glam::DVec2;

/// Parameter `s` in `[0, 1]` of the point of segment `a`-`b` closest to `p`, and the
/// squared distance to it. A degenerate segment (`a == b`) gives `s = 0`.
pub(crate) fn closest_on_segment(a: DVec2, b: DVec2, p: DVec2) -> (f64, f64) {
    let ab = b - a;
    let len_sq = ab.length_squared();
    let s = if len_sq > 0.0 {
        ((p - a).dot(ab) / len_sq).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = a + s * ab;
    (s, p.distance_squared(q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn closest_points() {
        let (s, d2) = closest_on_segment(DVec2::ZERO, DVec2::new(10.0, 0.0), DVec2::new(3.0, 4.0));
        assert_abs_diff_eq!(s, 0.3, epsilon = 1e-15);
        assert_abs_diff_eq!(d2, 16.0, epsilon = 1e-12);
        let (s, d2) = closest_on_segment(DVec2::ZERO, DVec2::new(10.0, 0.0), DVec2::new(-3.0, 4.0));
        assert_eq!(s, 0.0);
        assert_abs_diff_eq!(d2, 25.0, epsilon = 1e-12);
        let (s, _) = closest_on_segment(DVec2::ONE, DVec2::ONE, DVec2::ZERO);
        assert_eq!(s, 0.0);
    }
}
