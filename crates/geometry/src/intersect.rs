//! Line-circle and segment-circle hits (eq. 20, section 4) and circle-circle intersection
//! points (eq. 13).

use crate::Circle;
use crate::math::{hypot, sqrt};
use glam::DVec2;

/// Up to two sorted hit parameters: what [`line_circle_intersections`] and
/// [`segment_circle_intersections`] return, without allocating.
///
/// Dereferences to the slice of its hits (`len()`, `is_empty()`, `first()`, indexing,
/// `iter()`); compares equal to a slice or array with the same values.
///
/// ```
/// use standoff_geometry::{line_circle_intersections, Circle};
/// use glam::DVec2;
/// let hits = line_circle_intersections(DVec2::ZERO, DVec2::X, &Circle::new(DVec2::new(5.0, 0.0), 1.0));
/// assert_eq!(hits, [4.0, 6.0]);
/// assert_eq!(hits.first(), Some(&4.0));
/// ```
#[derive(Clone, Copy)]
pub struct Hits {
    t: [f64; 2],
    len: u8,
}

impl Hits {
    /// No hit.
    pub const NONE: Self = Self {
        t: [0.0; 2],
        len: 0,
    };

    /// One hit at `t`.
    fn one(t: f64) -> Self {
        Self {
            t: [t, 0.0],
            len: 1,
        }
    }

    /// Two hits, `t0 <= t1`.
    fn two(t0: f64, t1: f64) -> Self {
        Self {
            t: [t0, t1],
            len: 2,
        }
    }

    /// The hits, sorted ascending.
    pub fn as_slice(&self) -> &[f64] {
        &self.t[..usize::from(self.len)]
    }

    /// Keeps the hits for which `keep` is true, in order.
    fn retain(&mut self, keep: impl Fn(f64) -> bool) {
        let mut out = Self::NONE;
        for &t in self.as_slice() {
            if keep(t) {
                out.t[usize::from(out.len)] = t;
                out.len += 1;
            }
        }
        *self = out;
    }
}

impl core::ops::Deref for Hits {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        self.as_slice()
    }
}

impl core::fmt::Debug for Hits {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        self.as_slice().fmt(f)
    }
}

impl PartialEq for Hits {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl PartialEq<[f64]> for Hits {
    fn eq(&self, other: &[f64]) -> bool {
        self.as_slice() == other
    }
}

impl<const N: usize> PartialEq<[f64; N]> for Hits {
    fn eq(&self, other: &[f64; N]) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<'a> IntoIterator for &'a Hits {
    type Item = &'a f64;
    type IntoIter = core::slice::Iter<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl IntoIterator for Hits {
    type Item = f64;
    type IntoIter = core::iter::Take<core::array::IntoIter<f64, 2>>;
    fn into_iter(self) -> Self::IntoIter {
        self.t.into_iter().take(usize::from(self.len))
    }
}

/// Parameters `t` (sorted ascending) at which the line `a + t (b - a)`, `t` real, meets the
/// circle: the real solutions of the paper's second eq. 20 (section 4, the UAV-target
/// path line against an obstacle circle).
///
/// The paper writes the line in two-point form, `(y - y_t)/(y_u - y_t) = (x - x_t)/(x_u - x_t)`,
/// which divides by zero for axis-parallel lines; the parametric form here has no such case.
/// The roots are computed from the foot of the perpendicular from the centre (distance `m`
/// from the line) as `t = (s0 -+ sqrt(R - m) sqrt(R + m)) / |b - a|`, which avoids both the
/// cancellation of the textbook quadratic and overflow.
///
/// Returns two parameters for a secant line, one for a tangent line (`m == R` exactly) and
/// none for a line that misses.
///
/// Edge cases:
/// - Zero-length `ab` (the "line" is the point `a`): `[0.0]` if `a` is exactly on the circle,
///   else empty.
/// - A zero-radius circle: `[t]` if the point lies exactly on the line, else empty.
/// - Only finite parameters are returned: non-finite input, an overflowing `b - a` or
///   `center - a`, or an infinite radius (boundary at infinity) give no hit.
///
/// ```
/// use standoff_geometry::{line_circle_intersections, Circle};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::new(5.0, 0.0), 1.0);
/// let t = line_circle_intersections(DVec2::ZERO, DVec2::new(1.0, 0.0), &c);
/// assert_eq!(t, [4.0, 6.0]);
/// ```
pub fn line_circle_intersections(a: DVec2, b: DVec2, circle: &Circle) -> Hits {
    let r = circle.effective_radius();
    if !(a.is_finite() && b.is_finite() && circle.center.is_finite() && r.is_finite()) {
        return Hits::NONE;
    }
    let dir = b - a;
    let len = hypot(dir.x, dir.y);
    let ac = circle.center - a;
    if len == 0.0 {
        return if circle.signed_distance(a) == 0.0 {
            Hits::one(0.0)
        } else {
            Hits::NONE
        };
    }
    if !(len.is_finite() && ac.is_finite()) {
        return Hits::NONE;
    }
    let u = dir / len;
    let s0 = ac.dot(u); // distance along the line from a to the foot of the perpendicular
    let m = u.perp_dot(ac).abs(); // distance of the centre from the line
    let hits = if m > r {
        Hits::NONE
    } else {
        let half = sqrt(r - m) * sqrt(r + m);
        if half == 0.0 {
            Hits::one(s0 / len)
        } else {
            Hits::two((s0 - half) / len, (s0 + half) / len)
        }
    };
    if hits.iter().all(|t| t.is_finite()) {
        hits
    } else {
        Hits::NONE
    }
}

/// Parameters `t` in [0, 1] (sorted ascending) at which the segment `a + t (b - a)` crosses or
/// touches the circle: [`line_circle_intersections`] restricted to the segment.
///
/// A segment with both ends inside the disc has no hits (use [`crate::segment_circle_clearance`]
/// or [`segment_intersects_disc`] for overlap tests). Parameters are those of the exact line
/// through the given (rounded) endpoints, so an endpoint placed on the circle by computation
/// may give a hit just outside [0, 1] that is dropped; test clearances with a tolerance.
///
/// Edge cases are those of [`line_circle_intersections`].
///
/// ```
/// use standoff_geometry::{segment_circle_intersections, Circle};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::new(5.0, 0.0), 1.0);
/// let t = segment_circle_intersections(DVec2::ZERO, DVec2::new(5.0, 0.0), &c);
/// assert_eq!(t, [0.8]);
/// ```
pub fn segment_circle_intersections(a: DVec2, b: DVec2, circle: &Circle) -> Hits {
    let mut hits = line_circle_intersections(a, b, circle);
    hits.retain(|t| (0.0..=1.0).contains(&t));
    hits
}

/// Whether the closed segment `ab` has a point in the closed disc of `circle`
/// (`segment_circle_clearance <= 0`); true also when the whole segment is inside.
///
/// Edge cases: a zero-length segment tests the point `a`; non-finite input gives `false`.
///
/// ```
/// use standoff_geometry::{segment_intersects_disc, Circle};
/// use glam::DVec2;
/// let c = Circle::new(DVec2::ZERO, 10.0);
/// assert!(segment_intersects_disc(DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0), &c));
/// assert!(!segment_intersects_disc(DVec2::new(-20.0, 11.0), DVec2::new(20.0, 11.0), &c));
/// ```
pub fn segment_intersects_disc(a: DVec2, b: DVec2, circle: &Circle) -> bool {
    crate::segment_circle_clearance(a, b, circle) <= 0.0
}

/// Common chord of two partially overlapping circles, in units of `scale`:
/// `(x_a, x_b, h)` with `x_a`, `x_b` the signed distances from each centre to the radical line
/// (towards the other centre) and `h` the half chord. Requires `|ra - rb| < d < ra + rb`.
///
/// Scaled by `scale = max(ra, rb, d)` so no sum overflows, and written so that swapping the
/// circles swaps `x_a` and `x_b` and leaves `h` bit-identical.
pub(crate) struct Chord {
    /// Signed distance from centre `a` to the chord, towards `b` (scaled).
    pub x_a: f64,
    /// Signed distance from centre `b` to the chord, towards `a` (scaled).
    pub x_b: f64,
    /// Half length of the chord (scaled).
    pub h: f64,
    /// The unit of the other fields, `max(ra, rb, d)`.
    pub scale: f64,
}

/// The [`Chord`] of circles with radii `ra`, `rb` (>= 0, finite) and centre distance `d`;
/// only meaningful for partial overlap, `|ra - rb| < d < ra + rb`.
pub(crate) fn chord(ra: f64, rb: f64, d: f64) -> Chord {
    let scale = ra.max(rb).max(d);
    let (ra, rb, d) = (ra / scale, rb / scale, d / scale);
    let diff = ra - rb;
    let sum = ra + rb;
    let q = diff / d; // |q| < 1
    let x_a = 0.5 * (d + q * sum);
    let x_b = 0.5 * (d - q * sum);
    // Heron-type product, each factor >= 0; square roots first so nothing underflows.
    let f_outer = sqrt((sum - d).max(0.0)) * sqrt(sum + d);
    let f_inner = sqrt((d + diff).max(0.0)) * sqrt((d - diff).max(0.0));
    let h = f_outer * f_inner / (2.0 * d);
    Chord { x_a, x_b, h, scale }
}

/// Intersection points of two circles: the real solutions of eq. 13, as `(left, right)` where
/// `left` lies to the left of the directed line from `a.center` to `b.center`.
///
/// Solved in closed form through the radical line: the chord's foot lies at
/// `x_a = (d^2 + r_a^2 - r_b^2) / (2 d)` from `a.center` and the half chord is
/// `h = sqrt((r_a+r_b-d)(r_a+r_b+d)(d+r_a-r_b)(d-r_a+r_b)) / (2 d)` (Heron form, stable
/// near tangency), all scaled to avoid overflow.
///
/// Edge cases:
/// - `None` when the circles do not meet: `d > r_a + r_b` or `d < |r_a - r_b|` (one inside
///   the other); the paper's "no real solution of (13)".
/// - Touching circles (`d = r_a + r_b` or `d = |r_a - r_b|`, `d > 0`): both points are the
///   point of contact.
/// - Coincident centres: `None` for concentric circles of different radii and for equal
///   circles (infinitely many common points); two point circles at the same place give that
///   point twice.
/// - A zero-radius circle: its centre twice if it lies exactly on the other circle.
/// - `None` for non-finite input or an overflowing result.
///
/// ```
/// use standoff_geometry::{circle_circle_intersections, Circle};
/// use glam::DVec2;
/// let a = Circle::new(DVec2::ZERO, 5.0);
/// let b = Circle::new(DVec2::new(8.0, 0.0), 5.0);
/// let (left, right) = circle_circle_intersections(&a, &b).unwrap();
/// assert!((left - DVec2::new(4.0, 3.0)).length() < 1e-12);
/// assert!((right - DVec2::new(4.0, -3.0)).length() < 1e-12);
/// ```
pub fn circle_circle_intersections(a: &Circle, b: &Circle) -> Option<(DVec2, DVec2)> {
    let (ra, rb) = (a.effective_radius(), b.effective_radius());
    if !(a.center.is_finite() && b.center.is_finite() && ra.is_finite() && rb.is_finite()) {
        return None;
    }
    let delta = b.center - a.center;
    let d = hypot(delta.x, delta.y);
    if !d.is_finite() {
        return None;
    }
    if d == 0.0 {
        return (ra == 0.0 && rb == 0.0).then_some((a.center, a.center));
    }
    if d > ra + rb || d < (ra - rb).abs() {
        return None;
    }
    let e = delta / d;
    let c = chord(ra, rb, d);
    let foot = a.center + e * (c.x_a * c.scale);
    let off = e.perp() * (c.h * c.scale);
    let (left, right) = (foot + off, foot - off);
    (left.is_finite() && right.is_finite()).then_some((left, right))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn secant_tangent_and_miss() {
        let c = Circle::new(DVec2::new(0.0, 2.0), 2.0);
        let (a, b) = (DVec2::new(-4.0, 2.0), DVec2::new(4.0, 2.0));
        let t = line_circle_intersections(a, b, &c);
        assert_eq!(t.len(), 2);
        assert_abs_diff_eq!(t[0], 0.25, epsilon = 1e-15);
        assert_abs_diff_eq!(t[1], 0.75, epsilon = 1e-15);
        // Tangent line y = 0 touches at the origin, t = 0.5.
        let t = line_circle_intersections(DVec2::new(-4.0, 0.0), DVec2::new(4.0, 0.0), &c);
        assert_eq!(t, [0.5]);
        // Miss.
        let t = line_circle_intersections(DVec2::new(-4.0, -0.1), DVec2::new(4.0, -0.1), &c);
        assert!(t.is_empty());
    }

    #[test]
    fn reversed_line_gives_mirrored_params() {
        let c = Circle::new(DVec2::new(1.0, 1.0), 3.0);
        let (a, b) = (DVec2::new(-5.0, -2.0), DVec2::new(6.0, 3.0));
        let f = line_circle_intersections(a, b, &c);
        let r = line_circle_intersections(b, a, &c);
        assert_eq!(f.len(), 2);
        assert_abs_diff_eq!(f[0], 1.0 - r[1], epsilon = 1e-12);
        assert_abs_diff_eq!(f[1], 1.0 - r[0], epsilon = 1e-12);
        for t in f {
            assert_abs_diff_eq!(c.signed_distance(a + (b - a) * t), 0.0, epsilon = 1e-12);
        }
    }

    #[test]
    fn axis_parallel_lines_work() {
        // The paper's two-point form divides by zero here.
        let c = Circle::new(DVec2::ZERO, 1.0);
        let t = line_circle_intersections(DVec2::new(0.0, -2.0), DVec2::new(0.0, 2.0), &c);
        assert_eq!(t, [0.25, 0.75]);
    }

    #[test]
    fn segment_filters_to_unit_interval() {
        let c = Circle::new(DVec2::ZERO, 1.0);
        let inside = segment_circle_intersections(DVec2::new(-0.5, 0.0), DVec2::new(0.5, 0.0), &c);
        assert!(inside.is_empty());
        assert!(segment_intersects_disc(
            DVec2::new(-0.5, 0.0),
            DVec2::new(0.5, 0.0),
            &c
        ));
        let out = segment_circle_intersections(DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), &c);
        assert_eq!(out, [0.5]);
        let before = segment_circle_intersections(DVec2::new(2.0, 0.0), DVec2::new(3.0, 0.0), &c);
        assert!(before.is_empty());
    }

    #[test]
    fn degenerate_lines() {
        let c = Circle::new(DVec2::ZERO, 5.0);
        let p = DVec2::new(3.0, 4.0);
        assert_eq!(line_circle_intersections(p, p, &c), [0.0]);
        assert!(line_circle_intersections(DVec2::ONE, DVec2::ONE, &c).is_empty());
        // Zero-radius circle on the line.
        let pc = Circle::point(DVec2::new(2.0, 0.0));
        assert_eq!(
            line_circle_intersections(DVec2::ZERO, DVec2::new(4.0, 0.0), &pc),
            [0.5]
        );
        assert!(line_circle_intersections(DVec2::NAN, DVec2::ONE, &c).is_empty());
        let plane = Circle::new(DVec2::ZERO, f64::INFINITY);
        assert!(line_circle_intersections(DVec2::ZERO, DVec2::ONE, &plane).is_empty());
        let big =
            line_circle_intersections(DVec2::new(-f64::MAX, 0.0), DVec2::new(f64::MAX, 0.0), &c);
        assert!(big.iter().all(|t| t.is_finite()));
        assert!(!segment_intersects_disc(DVec2::NAN, DVec2::ONE, &c));
    }

    #[test]
    fn circle_circle_cases() {
        let a = Circle::new(DVec2::new(1.0, 1.0), 2.0);
        let b = Circle::new(DVec2::new(1.0, 4.0), 2.0);
        let (l, r) = circle_circle_intersections(&a, &b).unwrap();
        // Going north from a to b, left is west.
        assert!(l.x < r.x);
        for p in [l, r] {
            assert_abs_diff_eq!(a.signed_distance(p), 0.0, epsilon = 1e-12);
            assert_abs_diff_eq!(b.signed_distance(p), 0.0, epsilon = 1e-12);
        }
        // External and internal tangency.
        let c = Circle::new(DVec2::new(5.0, 1.0), 2.0);
        let (l, r) = circle_circle_intersections(&a, &c).unwrap();
        assert_abs_diff_eq!((l - DVec2::new(3.0, 1.0)).length(), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!((r - DVec2::new(3.0, 1.0)).length(), 0.0, epsilon = 1e-12);
        let inner = Circle::new(DVec2::new(2.0, 1.0), 1.0);
        let (l, r) = circle_circle_intersections(&a, &inner).unwrap();
        assert_abs_diff_eq!((l - DVec2::new(3.0, 1.0)).length(), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!((r - DVec2::new(3.0, 1.0)).length(), 0.0, epsilon = 1e-12);
        // Apart, nested, concentric, equal.
        assert!(circle_circle_intersections(&a, &Circle::new(DVec2::new(9.0, 1.0), 2.0)).is_none());
        assert!(circle_circle_intersections(&a, &Circle::new(DVec2::new(1.5, 1.0), 0.5)).is_none());
        assert!(circle_circle_intersections(&a, &Circle::new(a.center, 1.0)).is_none());
        assert!(circle_circle_intersections(&a, &a).is_none());
        let p = Circle::point(DVec2::ONE);
        assert_eq!(
            circle_circle_intersections(&p, &p),
            Some((DVec2::ONE, DVec2::ONE))
        );
        // A point on the circle.
        let on = Circle::point(DVec2::new(1.0, 3.0));
        let (l, r) = circle_circle_intersections(&a, &on).unwrap();
        assert_abs_diff_eq!((l - on.center).length(), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!((r - on.center).length(), 0.0, epsilon = 1e-12);
        assert!(circle_circle_intersections(&a, &Circle::new(DVec2::NAN, 1.0)).is_none());
    }

    #[test]
    fn chord_is_symmetric_and_underflow_free() {
        let c1 = chord(3.0, 2.5, 4.0);
        let c2 = chord(2.5, 3.0, 4.0);
        assert_eq!(c1.h, c2.h);
        assert_eq!(c1.x_a, c2.x_b);
        // Nearly concentric equal circles: half chord ~ radius, not 0 by underflow.
        let c = chord(1.0, 1.0, 1e-200);
        assert_abs_diff_eq!(c.h * c.scale, 1.0, epsilon = 1e-12);
    }
}
