//! From a simulator run (its [`standoff_sim::PlotData`]) to the data of a trajectory plot.

use standoff_sim::{LawKind, RunResult, Scenario};

use crate::plot::trajectory::{ObstacleShape, TrajectoryPlot, UavTrack};

/// The paper's name of a guidance law (`LVFG`, `TVFG`, `T+LVFG`, ...).
pub fn law_label(law: LawKind) -> &'static str {
    match law {
        LawKind::Lvfg => "LVFG",
        LawKind::Tvfg => "TVFG",
        LawKind::TLvfg => "T+LVFG",
        _ => "T+LVFG+",
    }
}

/// [`law_label`] for a law's scenario-file key; unknown keys are shown as they are.
pub fn law_key_label(key: &str) -> String {
    LawKind::from_key(key).map_or_else(|| key.to_owned(), |l| law_label(l).to_owned())
}

/// The plot of one run: every UAV's path (labelled with its name and law), the target's
/// path, the standoff circles about the target's last position, and the road map for road
/// targets; titled with the scenario name and its wind.
pub fn trajectory_plot(scenario: &Scenario, result: &RunResult) -> TrajectoryPlot {
    trajectory_plot_titled(
        result,
        &format!("{}: UAV and target paths", panel_title(scenario)),
    )
}

/// The scenario name plus its wind, e.g. `fig12-wind02 (wind 2 m/s toward -45 deg)`.
pub fn panel_title(scenario: &Scenario) -> String {
    let w = scenario.wind_vel();
    if w.length() > 0.0 {
        let speed = format!("{:.2}", w.length());
        let speed = speed.trim_end_matches('0').trim_end_matches('.');
        let toward = format!("{:.1}", w.y.atan2(w.x).to_degrees());
        let toward = toward.trim_end_matches('0').trim_end_matches('.');
        format!("{} (wind {speed} m/s toward {toward} deg)", scenario.name)
    } else {
        scenario.name.clone()
    }
}

/// [`trajectory_plot`] with a given title.
pub fn trajectory_plot_titled(result: &RunResult, title: &str) -> TrajectoryPlot {
    let plot = &result.plot;
    TrajectoryPlot {
        title: title.to_owned(),
        uavs: plot
            .uav_paths
            .iter()
            .map(|u| UavTrack {
                label: format!("{} ({})", u.name, law_key_label(&u.law)),
                path_m: u.points.clone(),
                standoff_radius_m: u.standoff_circle.radius,
                estimate_m: u.estimate_points.clone(),
            })
            .collect(),
        target_m: plot.target_path.clone(),
        roads_m: plot.roads.clone(),
        obstacles_m: plot
            .obstacles
            .iter()
            .map(|o| ObstacleShape {
                outline_m: o.outline.clone(),
                bounding_m: (o.bounding_circle.center, o.bounding_circle.radius),
                appears_at_s: o.appears_at_s,
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn law_labels() {
        assert_eq!(law_key_label("tlvfg"), "T+LVFG");
        assert_eq!(law_key_label("lvfg"), "LVFG");
        assert_eq!(law_key_label("mystery"), "mystery");
    }
}
