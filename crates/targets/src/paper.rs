//! The target parameters of the paper's figure 11 (section 5), as constants.

use glam::DVec2;

/// The six waypoints of figure 11 (both waypoint panels), m.
pub const FIGURE_11_WAYPOINTS: [DVec2; 6] = [
    DVec2::new(-100.0, -120.0),
    DVec2::new(-50.0, -20.0),
    DVec2::new(10.0, 0.0),
    DVec2::new(-50.0, 102.0),
    DVec2::new(-110.0, 150.0),
    DVec2::new(-300.0, 200.0),
];

/// Arrival times of the time-based panel of figure 11, s.
pub const FIGURE_11_TIMES_S: [f64; 6] = [0.0, 8.0, 18.0, 37.0, 52.0, 68.0];

/// Segment speeds of the speed-based panel of figure 11, m/s.
///
/// The paper lists seven speeds, "10, 8, 7, 2, 15, 12 and 14 m/s", for five segments; these
/// are the first five. The last two (12 and 14 m/s) match no segment and are not used.
pub const FIGURE_11_SPEEDS_M_S: [f64; 5] = [10.0, 8.0, 7.0, 2.0, 15.0];
