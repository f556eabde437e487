//! What a plot of a run needs: paths, standoff circles, roads (the CLI draws it as SVG).

use glam::DVec2;
use standoff_geometry::Circle;

/// One UAV's flown path.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct UavPath {
    /// UAV name.
    pub name: String,
    /// Guidance law key.
    pub law: String,
    /// Positions of the kept samples (m), first = start.
    pub points: Vec<DVec2>,
    /// The standoff circle about the target's last position.
    pub standoff_circle: Circle,
    /// Field-of-view radius (m).
    pub fov_radius_m: f64,
    /// The particle estimate over the kept samples (m); empty without a predictor.
    pub estimate_points: Vec<DVec2>,
}

impl UavPath {
    /// A path from its parts (what a run builds; for plots of paths from elsewhere).
    pub fn new(
        name: impl Into<String>,
        law: impl Into<String>,
        points: Vec<DVec2>,
        standoff_circle: Circle,
        fov_radius_m: f64,
        estimate_points: Vec<DVec2>,
    ) -> Self {
        Self {
            name: name.into(),
            law: law.into(),
            points,
            standoff_circle,
            fov_radius_m,
            estimate_points,
        }
    }
}

/// One obstacle as drawn.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ObstacleOutline {
    /// Boundary of the real shape, counter-clockwise (m).
    pub outline: Vec<DVec2>,
    /// The bounding circle the planners use (before inflation).
    pub bounding_circle: Circle,
    /// When the obstacle becomes known (s).
    pub appears_at_s: f64,
}

impl ObstacleOutline {
    /// An obstacle from its parts.
    pub fn new(outline: Vec<DVec2>, bounding_circle: Circle, appears_at_s: f64) -> Self {
        Self {
            outline,
            bounding_circle,
            appears_at_s,
        }
    }
}

/// Everything the trajectory plot shows, in world metres (east = x, north = y).
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct PlotData {
    /// Scenario name (for the title).
    pub title: String,
    /// One path per UAV.
    pub uav_paths: Vec<UavPath>,
    /// The target's path over the kept samples (m), first = start.
    pub target_path: Vec<DVec2>,
    /// Road segments of a road target's map (empty otherwise).
    pub roads: Vec<(DVec2, DVec2)>,
    /// The obstacles (empty without `[[obstacles]]`).
    pub obstacles: Vec<ObstacleOutline>,
}

impl PlotData {
    /// Smallest axis-aligned box `(min, max)` holding every path point, circle and obstacle;
    /// `None` when there is nothing to show. Roads are left out (a city map would dwarf the
    /// paths).
    pub fn bounds(&self) -> Option<(DVec2, DVec2)> {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        let mut add = |p: DVec2| {
            if p.is_finite() {
                lo = lo.min(p);
                hi = hi.max(p);
            }
        };
        for p in &self.target_path {
            add(*p);
        }
        for u in &self.uav_paths {
            u.points.iter().for_each(|p| add(*p));
            let c = u.standoff_circle;
            add(c.center - DVec2::splat(c.radius));
            add(c.center + DVec2::splat(c.radius));
        }
        for o in &self.obstacles {
            o.outline.iter().for_each(|p| add(*p));
        }
        (lo.x <= hi.x && lo.y <= hi.y).then_some((lo, hi))
    }
}
