//! From a simulator run to the data of a trajectory plot.

use standoff_sim::{LawKind, RunResult, Scenario};

use crate::plot::trajectory::{TrajectoryPlot, UavTrack};

/// The paper's name of a guidance law (`LVFG`, `TVFG`, `T+LVFG`, ...).
pub fn law_label(law: LawKind) -> &'static str {
    match law {
        LawKind::Lvfg => "LVFG",
        LawKind::Tvfg => "TVFG",
        LawKind::TLvfg => "T+LVFG",
        _ => "T+LVFG+",
    }
}

/// The plot of one run: every UAV's path (labelled with its name and law), the target's
/// path, the standoff circles at the end, and the road map for road targets.
pub fn trajectory_plot(scenario: &Scenario, result: &RunResult) -> TrajectoryPlot {
    trajectory_plot_titled(
        scenario,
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
pub fn trajectory_plot_titled(
    scenario: &Scenario,
    result: &RunResult,
    title: &str,
) -> TrajectoryPlot {
    let uavs = scenario
        .uavs()
        .iter()
        .enumerate()
        .map(|(i, cfg)| UavTrack {
            label: format!("{} ({})", cfg.name, law_label(cfg.law)),
            path_m: result
                .trajectory
                .iter()
                .filter_map(|s| s.uavs.get(i).map(|u| u.pos))
                .collect(),
            standoff_radius_m: cfg.standoff_radius_m,
        })
        .collect();
    let roads_m = scenario
        .target()
        .road_network()
        .map(|net| net.segments().collect())
        .unwrap_or_default();
    TrajectoryPlot {
        title: title.to_owned(),
        uavs,
        target_m: result.trajectory.iter().map(|s| s.target_pos).collect(),
        estimate_m: Vec::new(),
        roads_m,
        obstacles_m: Vec::new(),
    }
}
