//! Merging overlapping circles into enclosing circles (an optional, more conservative
//! alternative to planning around their union).

use glam::DVec2;
use standoff_geometry::Circle;

/// The smallest circle enclosing both `a` and `b`.
///
/// If one contains the other, that one; otherwise the circle through the two far points on
/// the centre line: radius `(|c_b - c_a| + r_a + r_b) / 2`.
///
/// ```
/// use standoff_obstacles::enclosing_circle;
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let c = enclosing_circle(&Circle::new(DVec2::ZERO, 1.0), &Circle::new(DVec2::new(4.0, 0.0), 1.0));
/// assert_eq!(c.center, DVec2::new(2.0, 0.0));
/// assert_eq!(c.radius, 3.0);
/// ```
pub fn enclosing_circle(a: &Circle, b: &Circle) -> Circle {
    let d = a.center.distance(b.center);
    if d + b.radius <= a.radius {
        return *a;
    }
    if d + a.radius <= b.radius {
        return *b;
    }
    let r = (d + a.radius + b.radius) / 2.0;
    let dir = (b.center - a.center).try_normalize().unwrap_or(DVec2::X);
    Circle::new(a.center + dir * (r - a.radius), r)
}

/// Replaces every pair of overlapping or touching circles (`|c_a - c_b| <= r_a + r_b`) by
/// their [`enclosing_circle`], repeating until no two circles overlap: the paper's
/// precondition (its obstacles are "assumed to be non-overlapping").
///
/// The result is conservative (it covers every input disc) and can be much larger than the
/// union; the planners of this crate do not need it, since they plan around the union of
/// overlapping circles exactly. Terminates: each merge removes one circle. `O(n^3)` worst
/// case. Input order is kept for circles that are not merged.
///
/// ```
/// use standoff_obstacles::merge_overlapping;
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let merged = merge_overlapping(&[
///     Circle::new(DVec2::ZERO, 2.0),
///     Circle::new(DVec2::new(3.0, 0.0), 2.0),
///     Circle::new(DVec2::new(100.0, 0.0), 1.0),
/// ]);
/// assert_eq!(merged.len(), 2);
/// assert_eq!(merged[0].radius, 3.5);
/// ```
pub fn merge_overlapping(circles: &[Circle]) -> Vec<Circle> {
    let mut out: Vec<Circle> = circles.to_vec();
    'again: loop {
        for i in 0..out.len() {
            for j in i + 1..out.len() {
                if out[i].center.distance(out[j].center) <= out[i].radius + out[j].radius {
                    out[i] = enclosing_circle(&out[i], &out[j]);
                    out.remove(j);
                    continue 'again;
                }
            }
        }
        return out;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn chain_of_overlaps_collapses_to_one_circle_covering_all() {
        let input: Vec<Circle> = (0..5)
            .map(|i| Circle::new(DVec2::new(3.0 * i as f64, 0.0), 2.0))
            .collect();
        let merged = merge_overlapping(&input);
        assert_eq!(merged.len(), 1);
        for c in &input {
            let reach = merged[0].center.distance(c.center) + c.radius;
            assert!(reach <= merged[0].radius + 1e-9);
        }
        assert_abs_diff_eq!(merged[0].radius, 8.0, epsilon = 1e-9);
    }

    #[test]
    fn nested_and_touching_circles() {
        let big = Circle::new(DVec2::ZERO, 10.0);
        let small = Circle::new(DVec2::new(1.0, 0.0), 1.0);
        assert_eq!(enclosing_circle(&small, &big), big);
        let touching = merge_overlapping(&[
            Circle::new(DVec2::ZERO, 1.0),
            Circle::new(DVec2::new(2.0, 0.0), 1.0),
        ]);
        assert_eq!(touching.len(), 1);
        let apart = merge_overlapping(&[
            Circle::new(DVec2::ZERO, 1.0),
            Circle::new(DVec2::new(2.1, 0.0), 1.0),
        ]);
        assert_eq!(apart.len(), 2);
    }
}
