//! Shared helpers: a valid base scenario and error collection.

use std::path::Path;

/// A valid single-UAV scenario; tests edit it with `str::replace`.
pub const BASE: &str = r#"name = "base"

[sim]
dt_s = 1.0
duration_s = 100.0

[[uavs]]
law = "tlvfg"
position_m = [100.0, 100.0]
heading_deg = 0.0
speed_m_s = 14.0
turn_rate_max_deg_s = 30.0
standoff_radius_m = 30.0

[target]
model = "stationary"
position_m = [0.0, 0.0]
"#;

/// The error lines of `text` (panics if it validates).
pub fn errors(text: &str) -> Vec<String> {
    match standoff_sim::parse_scenario(text, Path::new("scenarios/bad.toml")) {
        Ok(_) => panic!("scenario validated:\n{text}"),
        Err(e) => {
            assert!(e.is_bad_input());
            e.to_string().lines().map(str::to_owned).collect()
        }
    }
}
