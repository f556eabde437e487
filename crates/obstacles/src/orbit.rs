//! Where the standoff orbit runs through obstacles, and where to rejoin it beyond them.

use crate::tangents::TOL_M;
use glam::DVec2;
use standoff_geometry::Circle;
use std::f64::consts::TAU;

/// How the orbit ahead of the UAV meets the (inflated) obstacle circles; see
/// [`orbit_blockage`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrbitBlockage {
    /// No obstacle circle covers any part of the orbit.
    Clear,
    /// Travelling along the orbit from the UAV's bearing, the orbit enters the union of the
    /// circles at `enter` (the UAV's own bearing if that is already covered), is covered
    /// for `blocked_arc_m` metres of orbit and leaves it at `rejoin`. `ahead_m` is the
    /// orbit arc length from the UAV's bearing to `enter` (0 when already covered).
    Blocked {
        /// First covered orbit point ahead (on the orbit).
        enter: DVec2,
        /// First free orbit point after the covered stretch: the point to plan to.
        rejoin: DVec2,
        /// Orbit arc length (m) from the UAV's bearing to `enter`.
        ahead_m: f64,
        /// Orbit arc length (m) of the covered stretch.
        blocked_arc_m: f64,
    },
    /// The whole orbit is covered: no point of it can be flown.
    FullyBlocked,
}

/// Where the orbit `orbit`, flown counter-clockwise if `ccw`, runs through `circles`, seen
/// from the UAV at `uav_pos` (its bearing about the orbit centre).
///
/// Each circle covers the orbit over the bearings within `acos((R^2 + L^2 - r^2) / (2 R L))`
/// of the direction to its centre (`R` orbit radius, `r` circle radius, `L` centre
/// distance); the covered intervals are merged, so overlapping circles form one stretch.
/// A stretch shorter than `1e-6` m does not count. The simulator uses this when the standoff
/// circle crosses an obstacle: it leaves the orbit before `enter`, plans around the obstacle
/// to `rejoin` (for example with [`crate::plan_exact`]) and resumes the orbit there.
///
/// Edge cases: a zero-radius or non-finite orbit is a point: `FullyBlocked` if a circle covers
/// it, else `Clear`; a `uav_pos` at the orbit centre takes bearing 0 (east); non-finite
/// circles are ignored.
///
/// ```
/// use standoff_obstacles::{orbit_blockage, OrbitBlockage};
/// use standoff_geometry::Circle;
/// use glam::DVec2;
/// let orbit = Circle::new(DVec2::ZERO, 100.0);
/// let zone = Circle::new(DVec2::new(0.0, 100.0), 20.0); // over the north of the orbit
/// let from_east = orbit_blockage(&orbit, true, DVec2::new(100.0, 0.0), &[zone]);
/// let OrbitBlockage::Blocked { enter, rejoin, .. } = from_east else { panic!() };
/// assert!(enter.x > 0.0 && rejoin.x < 0.0); // enters east of north, rejoins west of it
/// assert!((rejoin.length() - 100.0).abs() < 1e-9);
/// assert_eq!(orbit_blockage(&orbit, true, DVec2::X, &[]), OrbitBlockage::Clear);
/// ```
pub fn orbit_blockage(
    orbit: &Circle,
    ccw: bool,
    uav_pos: DVec2,
    circles: &[Circle],
) -> OrbitBlockage {
    let circles: Vec<&Circle> = circles
        .iter()
        .filter(|c| c.center.is_finite() && c.radius.is_finite() && c.radius > 0.0)
        .collect();
    let big_r = orbit.radius;
    if !(orbit.center.is_finite() && big_r.is_finite()) || big_r <= 0.0 {
        let covered = circles
            .iter()
            .any(|c| c.signed_distance(orbit.center) < -TOL_M);
        return if covered {
            OrbitBlockage::FullyBlocked
        } else {
            OrbitBlockage::Clear
        };
    }
    let s = if ccw { 1.0 } else { -1.0 };
    let rel = uav_pos - orbit.center;
    let theta_u = if rel.length_squared() > 0.0 && rel.is_finite() {
        rel.y.atan2(rel.x)
    } else {
        0.0
    };
    // Covered intervals in travel coordinates t in [0, 2 pi) from the UAV's bearing.
    let mut intervals: Vec<(f64, f64)> = Vec::new();
    for c in circles {
        let r = c.radius - TOL_M;
        let delta = c.center - orbit.center;
        let len = delta.length();
        if len + big_r <= r {
            return OrbitBlockage::FullyBlocked; // the orbit lies inside this circle
        }
        if len >= big_r + r {
            continue; // apart
        }
        if len + r <= big_r {
            continue; // inside the orbit disc, not reaching the orbit
        }
        let half = ((big_r * big_r + len * len - r * r) / (2.0 * big_r * len))
            .clamp(-1.0, 1.0)
            .acos();
        let mid = (s * (delta.y.atan2(delta.x) - theta_u)).rem_euclid(TAU);
        let (a, b) = (mid - half, mid + half);
        for shift in [-TAU, 0.0, TAU] {
            let (lo, hi) = ((a + shift).max(0.0), (b + shift).min(TAU));
            if hi > lo {
                intervals.push((lo, hi));
            }
        }
    }
    intervals.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for (lo, hi) in intervals {
        match merged.last_mut() {
            Some(last) if lo <= last.1 => last.1 = last.1.max(hi),
            _ => merged.push((lo, hi)),
        }
    }
    let min_arc = TOL_M / big_r;
    merged.retain(|(lo, hi)| hi - lo > min_arc);
    let Some(&(lo, hi)) = merged.first() else {
        return OrbitBlockage::Clear;
    };
    if lo <= 0.0 && hi >= TAU {
        return OrbitBlockage::FullyBlocked;
    }
    let point = |t: f64| orbit.center + DVec2::from_angle(theta_u + s * t) * big_r;
    OrbitBlockage::Blocked {
        enter: point(lo),
        rejoin: point(hi),
        ahead_m: lo * big_r,
        blocked_arc_m: (hi - lo) * big_r,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn clockwise_travel_meets_the_other_end_first() {
        let orbit = Circle::new(DVec2::ZERO, 100.0);
        let zone = Circle::new(DVec2::new(0.0, 100.0), 20.0);
        let b = orbit_blockage(&orbit, false, DVec2::new(-100.0, 0.0), &[zone]);
        let OrbitBlockage::Blocked {
            enter,
            rejoin,
            ahead_m,
            blocked_arc_m,
        } = b
        else {
            panic!("{b:?}")
        };
        assert!(enter.x < 0.0 && rejoin.x > 0.0);
        // Half-width of the covered bearing interval, from the law of cosines.
        let half =
            ((2.0 * 100.0f64.powi(2) - (20.0 - TOL_M).powi(2)) / (2.0 * 100.0f64.powi(2))).acos();
        assert_abs_diff_eq!(blocked_arc_m, 2.0 * half * 100.0, epsilon = 1e-9);
        assert_abs_diff_eq!(
            ahead_m,
            (std::f64::consts::FRAC_PI_2 - half) * 100.0,
            epsilon = 1e-9
        );
    }

    #[test]
    fn uav_inside_covered_stretch_and_overlapping_zones_merge() {
        let orbit = Circle::new(DVec2::ZERO, 100.0);
        let zones = [
            Circle::new(DVec2::new(100.0, 0.0), 30.0),
            Circle::new(DVec2::from_angle(0.4) * 100.0, 30.0),
        ];
        let b = orbit_blockage(&orbit, true, DVec2::new(100.0, 0.0), &zones);
        let OrbitBlockage::Blocked {
            ahead_m, rejoin, ..
        } = b
        else {
            panic!("{b:?}")
        };
        assert_eq!(ahead_m, 0.0);
        // Rejoins beyond the second zone.
        assert!(zones[1].signed_distance(rejoin) >= -1e-6);
        assert!(rejoin.y.atan2(rejoin.x) > 0.4);
    }

    #[test]
    fn degenerate_orbits() {
        let zone = Circle::new(DVec2::ZERO, 500.0);
        let orbit = Circle::new(DVec2::new(10.0, 0.0), 100.0);
        assert_eq!(
            orbit_blockage(&orbit, true, DVec2::ZERO, &[zone]),
            OrbitBlockage::FullyBlocked
        );
        let point = Circle::new(DVec2::new(1000.0, 0.0), 0.0);
        assert_eq!(
            orbit_blockage(&point, true, DVec2::ZERO, &[zone]),
            OrbitBlockage::Clear
        );
        let inner = Circle::new(DVec2::ZERO, 10.0); // inside the orbit disc, off the orbit
        assert_eq!(
            orbit_blockage(&orbit, true, DVec2::ZERO, &[inner]),
            OrbitBlockage::Clear
        );
    }
}
