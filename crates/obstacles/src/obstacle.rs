//! One no-fly zone: a parry2d-f64 shape with a pose, its bounding circle and the time it
//! becomes known.

use crate::error::ObstacleError;
use glam::DVec2;
use parry2d_f64::math::Pose;
use parry2d_f64::query;
use parry2d_f64::shape::{Segment, Shape, SharedShape};
use standoff_geometry::Circle;

/// A no-fly zone: a shape (any parry2d-f64 shape: [`parry2d_f64::shape::Ball`],
/// `Cuboid`, `Capsule`, `ConvexPolygon`, ...) placed by a pose, known from `appears_at_s` on.
///
/// Planning uses the shape's bounding circle ([`Obstacle::bounding_circle`], the paper's
/// conservative treatment of non-circular shapes); clearance checks use the real shape
/// ([`Obstacle::signed_distance_to_segment`]).
#[derive(Debug, Clone)]
pub struct Obstacle {
    shape: SharedShape,
    pose: Pose,
    bounding: Circle,
    appears_at_s: f64,
}

fn finite(what: &'static str, value: f64) -> Result<f64, ObstacleError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ObstacleError::NonFinite { what, value })
    }
}

fn positive(what: &'static str, value: f64) -> Result<f64, ObstacleError> {
    finite(what, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ObstacleError::NonPositive { what, value })
    }
}

fn finite_point(
    what_x: &'static str,
    what_y: &'static str,
    p: DVec2,
) -> Result<DVec2, ObstacleError> {
    finite(what_x, p.x)?;
    finite(what_y, p.y)?;
    Ok(p)
}

impl Obstacle {
    /// The most points [`Obstacle::outline`] returns.
    pub const MAX_OUTLINE_POINTS: usize = 1_000_000;

    /// Largest coordinate magnitude (m) handed to parry's distance queries; beyond it the
    /// bounding circle stands in for the shape (see [`Obstacle::signed_distance_to_segment`]).
    /// Far beyond any scenario, and far enough below `f64::MAX` that parry's products and
    /// sums cannot overflow.
    pub const PARRY_SAFE_M: f64 = 1e150;

    /// Whether `points` and the bounding circle's extent are all within [`Self::PARRY_SAFE_M`].
    fn parry_safe(&self, points: &[DVec2]) -> bool {
        let c = self.bounding;
        let extent = c.center.abs().max_element() + c.radius;
        extent <= Self::PARRY_SAFE_M
            && points
                .iter()
                .all(|p| p.abs().max_element() <= Self::PARRY_SAFE_M)
    }

    /// A circular no-fly zone (its own bounding circle), known from the start.
    ///
    /// Errors: non-finite centre or radius, radius `<= 0`.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::circle(DVec2::new(10.0, 40.0), 45.0).unwrap();
    /// assert_eq!(o.bounding_circle().radius, 45.0);
    /// assert!(Obstacle::circle(DVec2::ZERO, -1.0).is_err());
    /// ```
    pub fn circle(center: DVec2, radius_m: f64) -> Result<Self, ObstacleError> {
        let center = finite_point("center.x", "center.y", center)?;
        let radius_m = positive("radius_m", radius_m)?;
        Self::from_shape(SharedShape::ball(radius_m), Pose::from_translation(center))
    }

    /// A convex no-fly zone: the convex hull of `points` (world coordinates, m).
    ///
    /// Errors: a non-finite coordinate, or fewer than 3 points not all on one line
    /// ([`ObstacleError::DegeneratePolygon`]). The hull is computed overflow- and
    /// underflow-safe (scaled by a power of two); a hull whose edge normals or area cannot be
    /// computed in `f64` at its real size (sizes near `1e-154` m and below, or so large that
    /// its area or bounding circle overflows) is also rejected, never a panic.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let sq = [DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 2.0), DVec2::new(0.0, 2.0)];
    /// let o = Obstacle::convex_polygon(&sq).unwrap();
    /// let c = o.bounding_circle();
    /// assert!((c.center - DVec2::new(1.0, 1.0)).length() < 1e-9);
    /// assert!((c.radius - 2f64.sqrt()).abs() < 1e-9);
    /// ```
    pub fn convex_polygon(points: &[DVec2]) -> Result<Self, ObstacleError> {
        for p in points {
            finite_point("points.x", "points.y", *p)?;
        }
        let degenerate = ObstacleError::DegeneratePolygon {
            count: points.len(),
        };
        // Our own hull: parry's asserts or indexes out of bounds on identical, tiny or
        // nearly collinear points.
        let hull = convex_hull_ccw(points);
        if hull.len() < 3 {
            return Err(degenerate);
        }
        let shape = SharedShape::convex_polyline(hull).ok_or(degenerate.clone())?;
        let area = shape
            .as_convex_polygon()
            .map(|poly| {
                let pts = poly.points();
                (0..pts.len())
                    .map(|i| pts[i].perp_dot(pts[(i + 1) % pts.len()]))
                    .sum::<f64>()
                    / 2.0
            })
            .unwrap_or(0.0);
        if area.is_nan() || area.abs() <= 0.0 {
            return Err(degenerate);
        }
        Self::from_shape(shape, Pose::identity())
    }

    /// A rectangular no-fly zone centred at `center`, with half sizes `half_extents` (m) along
    /// its own axes, rotated by `angle_rad` (CCW from east).
    ///
    /// Errors: non-finite input, a half extent `<= 0`.
    pub fn rectangle(
        center: DVec2,
        half_extents: DVec2,
        angle_rad: f64,
    ) -> Result<Self, ObstacleError> {
        let center = finite_point("center.x", "center.y", center)?;
        positive("half_extents.x", half_extents.x)?;
        positive("half_extents.y", half_extents.y)?;
        finite("angle_rad", angle_rad)?;
        Self::from_shape(
            SharedShape::cuboid(half_extents.x, half_extents.y),
            Pose::new(center, angle_rad),
        )
    }

    /// A stadium-shaped no-fly zone: all points within `radius_m` of the segment `a`-`b`.
    ///
    /// Errors: non-finite input, radius `<= 0`.
    pub fn capsule(a: DVec2, b: DVec2, radius_m: f64) -> Result<Self, ObstacleError> {
        let a = finite_point("a.x", "a.y", a)?;
        let b = finite_point("b.x", "b.y", b)?;
        let radius_m = positive("radius_m", radius_m)?;
        Self::from_shape(SharedShape::capsule(a, b, radius_m), Pose::identity())
    }

    /// Any parry2d-f64 shape placed by `pose`; its bounding circle is parry's bounding sphere.
    ///
    /// Errors: a non-finite pose, or a non-finite or non-positive bounding radius (an empty
    /// or unbounded shape such as a half-space).
    pub fn from_shape(shape: SharedShape, pose: Pose) -> Result<Self, ObstacleError> {
        finite("pose.translation.x", pose.translation.x)?;
        finite("pose.translation.y", pose.translation.y)?;
        let sphere = shape.compute_bounding_sphere(&pose);
        let center = finite_point("bounding_center.x", "bounding_center.y", sphere.center())?;
        let radius = positive("bounding_radius_m", sphere.radius())?;
        Ok(Self {
            shape,
            pose,
            bounding: Circle::new(center, radius),
            appears_at_s: f64::NEG_INFINITY,
        })
    }

    /// The same obstacle, known only from time `t_s` on (s). The default is
    /// `f64::NEG_INFINITY`: known from the start. `+inf` means never known.
    ///
    /// Errors: NaN.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::circle(DVec2::ZERO, 5.0).unwrap().appearing_at(30.0).unwrap();
    /// assert!(!o.is_known_at(29.9));
    /// assert!(o.is_known_at(30.0));
    /// ```
    pub fn appearing_at(mut self, t_s: f64) -> Result<Self, ObstacleError> {
        if t_s.is_nan() {
            return Err(ObstacleError::NanAppearanceTime);
        }
        self.appears_at_s = t_s;
        Ok(self)
    }

    /// Time (s) from which the obstacle is known.
    pub fn appears_at_s(&self) -> f64 {
        self.appears_at_s
    }

    /// Whether the obstacle is known at time `t_s` (`appears_at_s <= t_s`).
    ///
    /// Edge cases: a NaN `t_s` is no time at all, so nothing is known then (`false`, for
    /// every obstacle); `t_s = +inf` knows every obstacle, `-inf` only those known from the
    /// start (`appears_at_s = -inf`).
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::circle(DVec2::ZERO, 5.0).unwrap();
    /// assert!(o.is_known_at(f64::NEG_INFINITY));
    /// assert!(!o.is_known_at(f64::NAN));
    /// let later = o.appearing_at(30.0).unwrap();
    /// assert!(!later.is_known_at(f64::NEG_INFINITY));
    /// assert!(later.is_known_at(f64::INFINITY));
    /// ```
    pub fn is_known_at(&self, t_s: f64) -> bool {
        self.appears_at_s <= t_s
    }

    /// The circle enclosing the shape, used for planning (a circle is its own bounding
    /// circle).
    pub fn bounding_circle(&self) -> Circle {
        self.bounding
    }

    /// The parry2d-f64 shape (in its local frame).
    pub fn shape(&self) -> &dyn Shape {
        &*self.shape.0
    }

    /// The pose placing the shape in the world.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Signed distance (m) from point `p` to the shape: positive outside, negative inside
    /// (minus the distance to the boundary), zero on it. A non-finite `p` gives `+inf`.
    /// Beyond [`Obstacle::PARRY_SAFE_M`] (a coordinate of `p` or of the bounding circle's
    /// extent), where parry's arithmetic could overflow, the bounding circle is used
    /// (conservative: never more than the true distance), computed overflow-safe.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::rectangle(DVec2::ZERO, DVec2::new(2.0, 1.0), 0.0).unwrap();
    /// assert!((o.signed_distance_to_point(DVec2::new(5.0, 0.0)) - 3.0).abs() < 1e-9);
    /// assert!((o.signed_distance_to_point(DVec2::ZERO) + 1.0).abs() < 1e-9);
    /// ```
    pub fn signed_distance_to_point(&self, p: DVec2) -> f64 {
        if !p.is_finite() {
            return f64::INFINITY;
        }
        if !self.parry_safe(&[p]) {
            return circle_segment_signed(&self.bounding, p, p);
        }
        let proj = self.shape.project_point(&self.pose, p, false);
        let d = proj.point.distance(p);
        let signed = if proj.is_inside { -d } else { d };
        if signed.is_nan() {
            // parry cannot project a ball's centre; the bounding circle is exact there.
            self.bounding.signed_distance(p)
        } else {
            signed
        }
    }

    /// Signed clearance (m) of the flown segment `a`-`b` from the shape: the distance between
    /// them when apart, minus the penetration depth (parry's contact query: the shortest
    /// translation separating the segment from the shape) when they overlap.
    ///
    /// A zero-length segment is the point `a` ([`Obstacle::signed_distance_to_point`]). A
    /// non-finite endpoint gives `+inf` (such a segment is nowhere). If parry does not support
    /// the shape pair (or returns NaN), the bounding circle is used, which is conservative; so
    /// it is beyond [`Obstacle::PARRY_SAFE_M`] (an endpoint coordinate or the bounding
    /// circle's extent), where parry's arithmetic could overflow or panic. Never NaN: the
    /// bounding-circle clearance is computed scaled, and is `±inf` only when the true value
    /// exceeds `f64::MAX`.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::circle(DVec2::ZERO, 1.0).unwrap();
    /// let apart = o.signed_distance_to_segment(DVec2::new(-5.0, 3.0), DVec2::new(5.0, 3.0));
    /// assert!((apart - 2.0).abs() < 1e-9);
    /// let through = o.signed_distance_to_segment(DVec2::new(-5.0, 0.5), DVec2::new(5.0, 0.5));
    /// assert!((through + 0.5).abs() < 1e-9);
    /// ```
    pub fn signed_distance_to_segment(&self, a: DVec2, b: DVec2) -> f64 {
        if !(a.is_finite() && b.is_finite()) {
            return f64::INFINITY;
        }
        if !self.parry_safe(&[a, b]) {
            return circle_segment_signed(&self.bounding, a, b);
        }
        if a.distance_squared(b) <= 1e-24 {
            return self.signed_distance_to_point(a);
        }
        let seg = Segment::new(a, b);
        let id = Pose::identity();
        let d = match query::distance(&id, &seg, &self.pose, self.shape()) {
            Ok(d) if d.distance > 0.0 => d.distance,
            _ => match query::contact(&id, &seg, &self.pose, self.shape(), 0.0) {
                Ok(Some(c)) => c.dist.min(0.0),
                Ok(None) => 0.0,
                Err(_) => f64::NAN,
            },
        };
        if d.is_nan() {
            // Unsupported pair or a degenerate query: the bounding circle (conservative).
            circle_segment_signed(&self.bounding, a, b)
        } else {
            d
        }
    }

    /// Boundary points of the shape, counter-clockwise, for plotting: the vertices of a
    /// polygon or rectangle; `n` points on a circle; for other shapes (capsules included) `n`
    /// points found by projecting a circle of directions onto the shape. Where a projection
    /// cannot be done (shapes beyond [`Obstacle::PARRY_SAFE_M`], where the arithmetic could
    /// overflow) or fails, the point is taken on the bounding circle instead, so no point is
    /// NaN.
    ///
    /// `n` is clamped to `8..=`[`Obstacle::MAX_OUTLINE_POINTS`] (1 000 000, as
    /// [`crate::Path::sample`]), so a huge `n` cannot allocate without bound.
    ///
    /// ```
    /// use standoff_obstacles::Obstacle;
    /// use glam::DVec2;
    /// let o = Obstacle::circle(DVec2::ZERO, 5.0).unwrap();
    /// assert_eq!(o.outline(0).len(), 8);
    /// assert_eq!(o.outline(100).len(), 100);
    /// ```
    pub fn outline(&self, n: usize) -> Vec<DVec2> {
        let n = n.clamp(8, Self::MAX_OUTLINE_POINTS);
        if let Some(poly) = self.shape.as_convex_polygon() {
            return poly
                .points()
                .iter()
                .map(|p| self.pose.transform_point(*p))
                .collect();
        }
        if let Some(cuboid) = self.shape.as_cuboid() {
            let h = cuboid.half_extents;
            return [(1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0)]
                .iter()
                .map(|&(sx, sy)| self.pose.transform_point(DVec2::new(sx * h.x, sy * h.y)))
                .collect();
        }
        let c = self.bounding;
        let is_ball = self.shape.as_ball().is_some();
        (0..n)
            .map(|i| {
                let dir = DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64);
                let on_circle = c.center + dir * c.radius;
                if is_ball {
                    return on_circle;
                }
                let far = c.center + dir * (2.0 * c.radius + 1.0);
                if !self.parry_safe(&[far]) {
                    return on_circle; // parry asserts on a non-finite projection
                }
                let p = self.shape.project_point(&self.pose, far, true).point;
                if p.is_nan() { on_circle } else { p }
            })
            .collect()
    }
}

/// The convex hull of finite `points`, counter-clockwise, without repeated or collinear
/// vertices (Andrew's monotone chain). Orientation tests run on the points divided by a power
/// of two near the largest coordinate (exact), so they neither overflow nor underflow; the
/// returned vertices are the input points themselves. Fewer than 3 vertices when the points
/// are all on one line.
fn convex_hull_ccw(points: &[DVec2]) -> Vec<DVec2> {
    let s = points
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    if !(s > 0.0 && s.is_finite()) {
        return Vec::new(); // all at the origin (or non-finite input)
    }
    let scale = if s >= f64::MIN_POSITIVE {
        f64::from_bits(s.to_bits() & 0x7ff0_0000_0000_0000)
    } else {
        f64::from_bits(1)
    };
    let mut pts: Vec<(DVec2, DVec2)> = points.iter().map(|p| (*p / scale, *p)).collect();
    pts.sort_by(|a, b| a.0.x.total_cmp(&b.0.x).then(a.0.y.total_cmp(&b.0.y)));
    pts.dedup_by(|a, b| a.0 == b.0);
    if pts.len() < 3 {
        return Vec::new();
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    // One chain (lower for increasing x, upper for decreasing), keeping left turns only.
    let chain = |iter: &mut dyn Iterator<Item = (DVec2, DVec2)>| {
        let mut h: Vec<(DVec2, DVec2)> = Vec::new();
        for p in iter {
            while h.len() >= 2 && cross(h[h.len() - 2].0, h[h.len() - 1].0, p.0) <= 0.0 {
                h.pop();
            }
            h.push(p);
        }
        h.pop(); // the last point starts the other chain
        h
    };
    let mut hull = chain(&mut pts.iter().copied());
    hull.extend(chain(&mut pts.iter().rev().copied()));
    hull.into_iter().map(|(_, world)| world).collect()
}

/// Signed distance of a segment from a disc: closest-point distance minus the radius (a
/// zero-length segment is a point). Overflow-safe: computed after dividing every coordinate
/// by a power of two near the largest (exact), so never NaN for finite input; `±inf` only
/// when the true value exceeds `f64::MAX`.
fn circle_segment_signed(c: &Circle, a: DVec2, b: DVec2) -> f64 {
    let r = c.effective_radius();
    let s = [a, b, c.center]
        .iter()
        .map(|p| p.abs().max_element())
        .fold(r, f64::max);
    if !s.is_finite() {
        return if r == f64::INFINITY {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
    }
    if s <= 0.0 {
        return 0.0; // everything at the origin: on the (point) circle
    }
    let scale = if s >= f64::MIN_POSITIVE {
        f64::from_bits(s.to_bits() & 0x7ff0_0000_0000_0000)
    } else {
        f64::from_bits(1)
    };
    let (a, b, center, r) = (a / scale, b / scale, c.center / scale, r / scale);
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((center - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((a + ab * t).distance(center) - r) * scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn bounding_circles_enclose_the_shapes() {
        let rect = Obstacle::rectangle(DVec2::new(5.0, 5.0), DVec2::new(3.0, 4.0), 0.3).unwrap();
        assert_abs_diff_eq!(rect.bounding_circle().radius, 5.0, epsilon = 1e-9);
        assert_abs_diff_eq!(rect.bounding_circle().center.x, 5.0, epsilon = 1e-9);
        let cap = Obstacle::capsule(DVec2::ZERO, DVec2::new(10.0, 0.0), 2.0).unwrap();
        assert_abs_diff_eq!(cap.bounding_circle().radius, 7.0, epsilon = 1e-9);
        for o in [&rect, &cap] {
            for p in o.outline(64) {
                assert!(o.bounding_circle().signed_distance(p) <= 1e-9);
            }
        }
    }

    #[test]
    fn polygon_clearance_uses_the_real_shape_not_the_circle() {
        let sq = [
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, -1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(-1.0, 1.0),
        ];
        let o = Obstacle::convex_polygon(&sq).unwrap();
        // Passes inside the bounding circle (radius sqrt 2) but outside the square.
        let d = o.signed_distance_to_segment(DVec2::new(-3.0, 1.2), DVec2::new(3.0, 1.2));
        assert_abs_diff_eq!(d, 0.2, epsilon = 1e-9);
        let d = o.signed_distance_to_segment(DVec2::new(-3.0, 0.75), DVec2::new(3.0, 0.75));
        assert_abs_diff_eq!(d, -0.25, epsilon = 1e-6);
        // A segment wholly inside: the depth to get it out.
        let d = o.signed_distance_to_segment(DVec2::new(-0.5, 0.0), DVec2::new(0.5, 0.0));
        assert_abs_diff_eq!(d, -1.0, epsilon = 1e-6);
    }

    #[test]
    fn rotated_rectangle_and_capsule_clearances() {
        // A 4 x 2 rectangle turned 90 degrees: 1 m half-width along x, 2 m along y.
        let rect = Obstacle::rectangle(
            DVec2::ZERO,
            DVec2::new(2.0, 1.0),
            std::f64::consts::FRAC_PI_2,
        )
        .unwrap();
        let d = rect.signed_distance_to_segment(DVec2::new(1.5, -5.0), DVec2::new(1.5, 5.0));
        assert_abs_diff_eq!(d, 0.5, epsilon = 1e-9);
        let d = rect.signed_distance_to_segment(DVec2::new(0.5, -5.0), DVec2::new(0.5, 5.0));
        assert_abs_diff_eq!(d, -0.5, epsilon = 1e-6);
        let cap = Obstacle::capsule(DVec2::ZERO, DVec2::new(10.0, 0.0), 2.0).unwrap();
        let d = cap.signed_distance_to_segment(DVec2::new(5.0, 3.0), DVec2::new(5.0, 10.0));
        assert_abs_diff_eq!(d, 1.0, epsilon = 1e-6); // GJK: iterative, ~1e-9 accurate
        let d = cap.signed_distance_to_segment(DVec2::new(5.0, 1.0), DVec2::new(5.0, 10.0));
        assert_abs_diff_eq!(d, -1.0, epsilon = 1e-6);
    }

    #[test]
    fn bad_input_is_rejected_with_the_value() {
        assert_eq!(
            Obstacle::circle(DVec2::new(f64::NAN, 0.0), 1.0)
                .unwrap_err()
                .to_string(),
            "obstacle center.x must be finite, got NaN"
        );
        assert_eq!(
            Obstacle::circle(DVec2::ZERO, 0.0).unwrap_err().to_string(),
            "obstacle radius_m must be > 0, got 0"
        );
        let line = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)];
        assert!(matches!(
            Obstacle::convex_polygon(&line),
            Err(ObstacleError::DegeneratePolygon { count: 3 })
        ));
        assert!(Obstacle::convex_polygon(&line[..2]).is_err());
        assert!(
            Obstacle::circle(DVec2::ZERO, 1.0)
                .unwrap()
                .appearing_at(f64::NAN)
                .is_err()
        );
    }

    #[test]
    fn non_finite_queries_are_far_away() {
        let o = Obstacle::circle(DVec2::ZERO, 1.0).unwrap();
        assert_eq!(o.signed_distance_to_point(DVec2::NAN), f64::INFINITY);
        assert_eq!(
            o.signed_distance_to_segment(DVec2::ZERO, DVec2::INFINITY),
            f64::INFINITY
        );
        assert_abs_diff_eq!(
            o.signed_distance_to_segment(DVec2::ZERO, DVec2::ZERO),
            -1.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn outline_point_count_is_capped() {
        let cap = Obstacle::capsule(DVec2::ZERO, DVec2::new(10.0, 0.0), 2.0).unwrap();
        assert_eq!(cap.outline(3).len(), 8);
        let pts = cap.outline(usize::MAX);
        assert_eq!(pts.len(), Obstacle::MAX_OUTLINE_POINTS);
        assert!(pts.iter().all(|p| p.is_finite()));
    }

    #[test]
    fn huge_coordinates_give_no_panic_and_no_nan() {
        // parry's GJK panics on a segment spanning +-f64::MAX (found by tests/it/no_nan.rs).
        let c = DVec2::new(f64::MAX, -303.0562327023996);
        let p = DVec2::new(3.1204570812378285, 834.3848498567207);
        let o = Obstacle::rectangle(c, p, 8.848315792469666e201).unwrap();
        let (a, b) = (DVec2::new(f64::MAX, 0.0), DVec2::new(-f64::MAX, 0.0));
        let d = o.signed_distance_to_segment(a, b);
        assert!(!d.is_nan() && d <= 0.0, "the segment runs through it: {d}");
        // Far from an ordinary obstacle: the bounding circle, exact for a disc.
        let disc = Obstacle::circle(DVec2::ZERO, 1.0).unwrap();
        let d =
            disc.signed_distance_to_segment(DVec2::new(-1e300, 1e300), DVec2::new(1e300, 1e300));
        assert_abs_diff_eq!(d / 1e300, 1.0, epsilon = 1e-12);
        assert_abs_diff_eq!(
            disc.signed_distance_to_point(DVec2::new(3e200, 4e200)) / 5e200,
            1.0,
            epsilon = 1e-12
        );
        // Identical polygon points used to trip parry's hull assertion.
        assert!(matches!(
            Obstacle::convex_polygon(&[DVec2::ZERO; 3]),
            Err(ObstacleError::DegeneratePolygon { count: 3 })
        ));
        let big = [
            DVec2::splat(f64::MAX),
            DVec2::splat(-f64::MAX),
            DVec2::new(f64::MAX, -f64::MAX),
        ];
        assert!(Obstacle::convex_polygon(&big).is_err()); // bounding circle too large
        // A ball of radius f64::MAX: its outline is its circle, not NaN.
        let huge = Obstacle::circle(DVec2::ZERO, f64::MAX).unwrap();
        assert!(huge.outline(16).iter().all(|p| p.is_finite()));
        // A point-like capsule of radius f64::MAX: parry asserted projecting onto it.
        let huge = Obstacle::capsule(DVec2::ZERO, DVec2::ZERO, f64::MAX).unwrap();
        assert!(huge.outline(16).iter().all(|p| p.is_finite()));
    }

    #[test]
    fn polygon_hull_is_robust() {
        // Interior, repeated and collinear points are not vertices.
        let pts = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(2.0, 2.0),
        ];
        let o = Obstacle::convex_polygon(&pts).unwrap();
        let v = o.outline(8);
        assert_eq!(v.len(), 4);
        let area: f64 = (0..4).map(|i| v[i].perp_dot(v[(i + 1) % 4])).sum::<f64>() / 2.0;
        assert_abs_diff_eq!(area, 4.0, epsilon = 1e-12); // counter-clockwise
        // Tiny points (found by tests/it/no_nan.rs: parry's hull indexed out of bounds).
        let tiny = [
            DVec2::ZERO,
            DVec2::new(3.896349574146582e-223, 0.0),
            DVec2::new(0.0, 9.32088005888073e-309),
        ];
        assert!(Obstacle::convex_polygon(&tiny).is_err());
        // Small but representable: accepted, and the hull is exact.
        let small = [
            DVec2::ZERO,
            DVec2::new(1e-100, 0.0),
            DVec2::new(0.0, 1e-100),
        ];
        let o = Obstacle::convex_polygon(&small).unwrap();
        assert_eq!(o.outline(8).len(), 3);
    }
}
