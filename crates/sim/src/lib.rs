//! Scenario files, the fixed-increment time loop, metrics and outputs for UAV standoff
//! tracking simulations.
//!
//! `standoff-sim` is the orchestrator of the `standoff` workspace: it reads a TOML scenario,
//! checks it, flies one or more UAVs with the guidance laws of `standoff-guidance` against a
//! target of `standoff-targets`, and reports metrics, a trajectory and plot data. It is the
//! only library crate that touches files.
//!
//! # Catalogue
//!
//! | What | Where |
//! | --- | --- |
//! | Read and validate a scenario file; every problem with key and line | [`load_scenario`], [`parse_scenario`], [`ScenarioError`], [`Problem`] |
//! | The validated scenario | [`Scenario`], [`UavConfig`], [`TargetSpec`], [`SimSettings`], [`MetricsSettings`], [`PredictorSettings`], [`ParticleMotion`], [`ObstacleSettings`], [`LawKind`], [`Flag`] |
//! | The time loop (`docs/ARCHITECTURE.md`; sensor, predictor, planning, guidance, turn-limited step) | [`run`], [`run_with_progress`] |
//! | Obstacle avoidance: when the UAV follows a planned path | [`run`] (module docs of the loop), `docs/scenario-format.md` |
//! | The no-fly-zone guarantee: every flown segment keeps 1 m from every known obstacle while a verified escape exists, else [`Flag::ObstacleUnavoidable`] | [`run`], `docs/obstacles.md` |
//! | Particle tracking: where the UAV steers with a predictor | [`run`] (module docs of the loop), `docs/scenario-format.md` |
//! | Metrics per UAV, as defined in `docs/scenario-format.md` | [`Metrics`] |
//! | Summary and its JSON | [`Summary`], [`UavSummary`], [`summary_json`] |
//! | Trajectory and its CSV | [`Trajectory`], [`Sample`], [`UavSample`], [`TrackSample`], [`trajectory_csv`] |
//! | Plot data for the CLI's SVG | [`PlotData`], [`UavPath`], [`ObstacleOutline`] |
//! | Opt-in recording for replays: particle clouds, candidates, detours per sample | [`record::run_recorded`], [`record::Recording`] |
//! | Atomic output files | [`write_outputs_atomic`] |
//! | The eight keys with a fixed set of values, their decoder and messages | [`Keyed`], [`keyed`] |
//! | Resource limits | [`limits`] |
//! | Monte Carlo sweeps: `[sweep]` grid x seeds, shards, merge, `runs.csv` / `stats.csv` | [`sweep`] |
//! | Teams (`[team]`): the phase law and DCF (eq. T1-T5), the link, the give-way rule, the team's summary | [`team`], [`TeamSummary`], [`TeamLoss`], [`TeamSample`] |
//!
//! The scenario format is documented key by key in `docs/scenario-format.md`.
//!
//! # Example
//!
//! ```
//! use std::path::Path;
//!
//! let text = r#"
//! name = "lvfg-vs-tlvfg"
//! [sim]
//! dt_s = 1.0
//! duration_s = 300.0
//!
//! [[uavs]]
//! name = "lvfg"
//! law = "lvfg"
//! position_m = [100.0, 100.0]
//! relative_heading_deg = 0.0
//! speed_m_s = 14.0
//! turn_rate_max_deg_s = 30.0
//! standoff_radius_m = 40.0
//!
//! [[uavs]]
//! name = "tlvfg"
//! law = "tlvfg"
//! position_m = [100.0, 100.0]
//! relative_heading_deg = 0.0
//! speed_m_s = 14.0
//! turn_rate_max_deg_s = 30.0
//! standoff_radius_m = 40.0
//!
//! [target]
//! model = "stationary"
//! position_m = [0.0, 0.0]
//! "#;
//! let scenario = standoff_sim::parse_scenario(text, Path::new("example.toml"))?;
//! let result = standoff_sim::run(&scenario);
//! let lvfg = result.summary.uavs[0].metrics.asb_m.unwrap();
//! let tlvfg = result.summary.uavs[1].metrics.asb_m.unwrap();
//! // Prop. 3: LVFG settles about 6.5 m off a 40 m circle, T+LVFG within 0.65 m.
//! assert!(tlvfg < 0.7 && lvfg > 6.0);
//! let json = standoff_sim::summary_json(&result);
//! assert!(json.contains("\"standoff_rms_m\""));
//! let csv = standoff_sim::trajectory_csv(&result);
//! assert_eq!(csv.lines().count(), 1 + 301);
//! # Ok::<(), standoff_sim::ScenarioError>(())
//! ```

mod avoid;
pub mod conditions;
mod error;
mod file;
mod guard;
pub mod keyed;
mod law;
pub mod limits;
mod locate;
mod metrics;
mod modes;
mod output;
mod plot;
pub mod record;
mod run;
mod scenario;
mod summary;
pub mod sweep;
mod targets;
pub mod team;
mod tracking;
mod trajectory;
mod validate;

pub use error::{Problem, ScenarioError};
pub use keyed::Keyed;
pub use metrics::Metrics;
pub use modes::{MODE_KEYS, mode_key};
pub use output::write_outputs_atomic;
pub use plot::{ObstacleOutline, PlotData, UavPath};
pub use run::{run, run_with_progress};
pub use scenario::{
    Flag, LawKind, MetricsSettings, ObstacleSettings, ParticleMotion, PredictorSettings, Scenario,
    SimSettings, TargetSpec, UavConfig,
};
pub use summary::{Summary, UavSummary, summary_json};
pub use team::metrics::{TeamLoss, TeamSummary};
pub use trajectory::{
    Sample, SampleIter, TeamSample, TrackSample, Trajectory, UavSample, trajectory_csv,
};
pub use validate::{load_scenario, parse_scenario};

/// Everything a run produces.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct RunResult {
    /// Summary with the metrics of every UAV.
    pub summary: Summary,
    /// The kept samples (every `sim.record_every_steps`-th and the last), in time order.
    pub trajectory: Trajectory,
    /// What the trajectory plot shows.
    pub plot: PlotData,
}
