//! Merging overlapping circles into enclosing circles (an optional, more conservative
//! alternative to planning around their union).

use glam::DVec2;
use standoff_geometry::Circle;

/// Two finite-centred circles with finite radii, divided by a common power of two so that
/// every coordinate and radius is below 2 in magnitude (below 2^52 for subnormal input):
/// distances and sums can neither overflow nor underflow. Scaling by a power of two is exact (up to underflow of values negligible next to the
/// largest one).
struct Scaled {
    scale: f64,
    ca: DVec2,
    ra: f64,
    cb: DVec2,
    rb: f64,
}

impl Scaled {
    /// `None` when both circles are the origin point (nothing to scale).
    fn new(a: DVec2, ra: f64, b: DVec2, rb: f64) -> Option<Self> {
        let s = a
            .abs()
            .max_element()
            .max(b.abs().max_element())
            .max(ra)
            .max(rb);
        if s <= 0.0 {
            return None;
        }
        // The power of two at or below `s` (its exponent bits); for subnormal `s` the
        // smallest subnormal, which lifts the values to integers below 2^52.
        let scale = if s >= f64::MIN_POSITIVE {
            f64::from_bits(s.to_bits() & 0x7ff0_0000_0000_0000)
        } else {
            f64::from_bits(1)
        };
        Some(Self {
            scale,
            ca: a / scale,
            ra: ra / scale,
            cb: b / scale,
            rb: rb / scale,
        })
    }
}

/// Whether a circle can be merged: a finite centre. Its radius is read through
/// [`Circle::effective_radius`] (NaN and negative radii are points, `+inf` is the plane).
fn usable(c: &Circle) -> bool {
    c.center.is_finite()
}

/// `c` with its radius replaced by the effective one.
fn sanitized(c: &Circle) -> Circle {
    Circle::new(c.center, c.effective_radius())
}

/// Whether two usable circles overlap or touch (`|c_a - c_b| <= r_a + r_b`), without
/// overflow.
fn overlap(a: &Circle, b: &Circle) -> bool {
    let (ra, rb) = (a.effective_radius(), b.effective_radius());
    if ra == f64::INFINITY || rb == f64::INFINITY {
        return true;
    }
    match Scaled::new(a.center, ra, b.center, rb) {
        Some(s) => s.ca.distance(s.cb) <= s.ra + s.rb,
        None => true,
    }
}

/// The smallest circle enclosing both `a` and `b`.
///
/// If one contains the other, that one; otherwise the circle through the two far points on
/// the centre line: radius `(|c_b - c_a| + r_a + r_b) / 2`. Radii are read through
/// [`Circle::effective_radius`] and the result carries it (a NaN or negative radius is a
/// point, so `r = 0`).
///
/// Edge cases (never NaN, never a panic):
/// - A circle with a NaN or infinite centre coordinate is nowhere and is ignored: the result
///   is the other circle; `None` only when both centres are non-finite.
/// - A radius of `+inf` is the whole plane (as [`Circle`] documents), which encloses the
///   other circle: the result is that circle.
/// - The arithmetic is scaled by a power of two, so circles far apart (e.g. centres at
///   `±1e308`) give the exact circle as long as it is representable. If it is not (its
///   radius or centre exceeds `f64::MAX`), the result is the whole plane: radius `+inf`
///   about `a`'s centre (still enclosing both; the planners reject it as non-finite).
///
/// ```
/// use standoff_obstacles::enclosing_circle;
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let c = enclosing_circle(&Circle::new(DVec2::ZERO, 1.0), &Circle::new(DVec2::new(4.0, 0.0), 1.0)).unwrap();
/// assert_eq!(c.center, DVec2::new(2.0, 0.0));
/// assert_eq!(c.radius, 3.0);
/// // Far apart: no overflow.
/// let far = enclosing_circle(
///     &Circle::new(DVec2::new(-1e308, 0.0), 1.0),
///     &Circle::new(DVec2::new(1e308, 0.0), 1.0),
/// ).unwrap();
/// assert_eq!(far.center, DVec2::ZERO);
/// assert_eq!(far.radius, 1e308);
/// // A circle that is nowhere is ignored.
/// let lone = Circle::new(DVec2::X, 2.0);
/// assert_eq!(enclosing_circle(&Circle::new(DVec2::NAN, 1.0), &lone), Some(lone));
/// assert_eq!(enclosing_circle(&Circle::new(DVec2::NAN, 1.0), &Circle::new(DVec2::INFINITY, 1.0)), None);
/// ```
pub fn enclosing_circle(a: &Circle, b: &Circle) -> Option<Circle> {
    match (usable(a), usable(b)) {
        (false, false) => return None,
        (true, false) => return Some(sanitized(a)),
        (false, true) => return Some(sanitized(b)),
        (true, true) => {}
    }
    let (a, b) = (sanitized(a), sanitized(b));
    if a.radius == f64::INFINITY {
        return Some(a);
    }
    if b.radius == f64::INFINITY {
        return Some(b);
    }
    let Some(s) = Scaled::new(a.center, a.radius, b.center, b.radius) else {
        return Some(a); // both are the point at the origin
    };
    let d = s.ca.distance(s.cb);
    if d + s.rb <= s.ra {
        return Some(a);
    }
    if d + s.ra <= s.rb {
        return Some(b);
    }
    let r = (d + s.ra + s.rb) / 2.0;
    let dir = (s.cb - s.ca).try_normalize().unwrap_or(DVec2::X);
    let center = (s.ca + dir * (r - s.ra)) * s.scale;
    let radius = r * s.scale;
    if center.is_finite() && radius.is_finite() {
        Some(Circle::new(center, radius))
    } else {
        Some(Circle::new(a.center, f64::INFINITY))
    }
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
/// Edge cases (never NaN, never a panic):
/// - Circles with a NaN or infinite centre coordinate are dropped (they are nowhere).
/// - Radii are read through [`Circle::effective_radius`] and the output carries it: a NaN or
///   negative radius is a point (`0`).
/// - A radius of `+inf` (the whole plane) overlaps every circle, so it absorbs them all: the
///   result is that one circle. The same happens when an enclosing circle is too large for
///   `f64` (see [`enclosing_circle`]).
/// - The overlap test is overflow-safe (scaled), so finite circles far apart are kept apart.
///
/// ```
/// use standoff_obstacles::merge_overlapping;
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let merged = merge_overlapping(&[
///     Circle::new(DVec2::ZERO, 2.0),
///     Circle::new(DVec2::new(3.0, 0.0), 2.0),
///     Circle::new(DVec2::new(100.0, 0.0), 1.0),
///     Circle::new(DVec2::NAN, 1.0), // dropped
/// ]);
/// assert_eq!(merged.len(), 2);
/// assert_eq!(merged[0].radius, 3.5);
/// ```
pub fn merge_overlapping(circles: &[Circle]) -> Vec<Circle> {
    let mut out: Vec<Circle> = circles
        .iter()
        .filter(|c| usable(c))
        .map(sanitized)
        .collect();
    'again: loop {
        for i in 0..out.len() {
            for j in i + 1..out.len() {
                if overlap(&out[i], &out[j]) {
                    if let Some(c) = enclosing_circle(&out[i], &out[j]) {
                        out[i] = c;
                    }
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
        assert_eq!(enclosing_circle(&small, &big), Some(big));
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

    #[test]
    fn far_apart_circles_do_not_overflow() {
        let a = Circle::new(DVec2::new(-1e308, 0.0), 1.0);
        let b = Circle::new(DVec2::new(1e308, 0.0), 1.0);
        let c = enclosing_circle(&a, &b).unwrap();
        assert_abs_diff_eq!(c.center.x, 0.0, epsilon = 1e-9);
        assert_abs_diff_eq!(c.center.y, 0.0, epsilon = 1e-9);
        assert_abs_diff_eq!(c.radius / 1e308, 1.0, epsilon = 1e-12);
        // Too large for f64: the whole plane about a's centre, not NaN.
        let a = Circle::new(DVec2::new(-1.7e308, 0.0), 1e308);
        let b = Circle::new(DVec2::new(1.7e308, 0.0), 1e308);
        let c = enclosing_circle(&a, &b).unwrap();
        assert_eq!(c, Circle::new(a.center, f64::INFINITY));
        // 3e308 apart with radii 1e308: they do not overlap, and stay apart.
        let a = Circle::new(DVec2::new(-1.5e308, 0.0), 1e308);
        let b = Circle::new(DVec2::new(1.5e308, 0.0), 1e308);
        assert_eq!(merge_overlapping(&[a, b]), vec![a, b]);
        // Tiny circles scale down just as well.
        let a = Circle::new(DVec2::new(-4e-320, 0.0), 0.0);
        let b = Circle::new(DVec2::new(4e-320, 0.0), 0.0);
        let c = enclosing_circle(&a, &b).unwrap();
        assert_eq!(c.center, DVec2::ZERO);
        assert_eq!(c.radius, 4e-320);
    }

    #[test]
    fn the_effective_radius_is_used() {
        // A negative radius is a point: the enclosing circle of the origin and the disc
        // of radius 1 about (10, 0) has radius 5.5 about (5.5, 0).
        let point = Circle {
            center: DVec2::ZERO,
            radius: -5.0,
        };
        let disc = Circle::new(DVec2::new(10.0, 0.0), 1.0);
        let c = enclosing_circle(&point, &disc).unwrap();
        assert_abs_diff_eq!(c.radius, 5.5, epsilon = 1e-12);
        assert_abs_diff_eq!(c.center.x, 5.5, epsilon = 1e-12);
        let nan_radius = Circle {
            center: DVec2::ZERO,
            radius: f64::NAN,
        };
        let c = enclosing_circle(&nan_radius, &disc).unwrap();
        assert_abs_diff_eq!(c.radius, 5.5, epsilon = 1e-12);
        assert_eq!(
            merge_overlapping(&[nan_radius]),
            vec![Circle::new(DVec2::ZERO, 0.0)]
        );
    }

    #[test]
    fn non_finite_circles_are_ignored_or_dropped() {
        let c = Circle::new(DVec2::new(3.0, 4.0), 2.0);
        let nowhere = [
            Circle::new(DVec2::NAN, 1.0),
            Circle::new(DVec2::new(f64::INFINITY, 0.0), 1.0),
            Circle::new(DVec2::new(0.0, f64::NEG_INFINITY), 1.0),
        ];
        for n in &nowhere {
            assert_eq!(enclosing_circle(n, &c), Some(c));
            assert_eq!(enclosing_circle(&c, n), Some(c));
            assert_eq!(enclosing_circle(n, n), None);
        }
        let mut input = nowhere.to_vec();
        input.insert(1, c);
        assert_eq!(merge_overlapping(&input), vec![c]);
        // The whole plane absorbs everything.
        let plane = Circle::new(DVec2::ZERO, f64::INFINITY);
        assert_eq!(enclosing_circle(&c, &plane), Some(plane));
        assert_eq!(merge_overlapping(&[c, plane, c]), vec![plane]);
    }
}
