//! The scenario file format: serde types that mirror the TOML text, nothing more.
//!
//! Every key is optional here so that validation ([`crate::validate`]) can report every
//! missing or bad key at once; unknown keys are refused by `deny_unknown_fields`. Keys carry
//! their unit (`_m`, `_s`, `_m_s`, `_deg`, `_deg_s`). `docs/scenario-format.md` documents each.

use serde::Deserialize;

/// A point or vector in metres, `[x_east, y_north]`.
pub(crate) type PointFile = [f64; 2];

/// The whole scenario file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ScenarioFile {
    /// Scenario name (default: the file stem).
    pub name: Option<String>,
    /// Free text.
    pub description: Option<String>,
    /// `[sim]`: time step, duration, planning cycle, seed.
    pub sim: Option<SimFile>,
    /// `[wind]`: constant wind.
    pub wind: Option<WindFile>,
    /// `[[uavs]]`: one or more UAVs.
    pub uavs: Option<Vec<UavFile>>,
    /// `[target]`: the ground target's motion model.
    pub target: Option<TargetFile>,
    /// `[metrics]`: steady-state window and orbit tolerance.
    pub metrics: Option<MetricsFile>,
    /// `[predictor]`: particle prediction and destination choice.
    pub predictor: Option<PredictorFile>,
    /// `[[obstacles]]`: no-fly zones.
    pub obstacles: Option<Vec<ObstacleFile>>,
    /// `[avoidance]`: obstacle planner and safety margin.
    pub avoidance: Option<AvoidanceFile>,
    /// `[sweep]`: Monte Carlo campaign grid, read by `standoff sweep`, ignored by `run`.
    pub sweep: Option<toml::Table>,
    /// `[conditions]`: roll dynamics, wind estimate, turbulence, target sensor.
    pub conditions: Option<ConditionsFile>,
    /// `[team]`: coordinated standoff tracking by two or more UAVs.
    pub team: Option<TeamFile>,
}

/// `[team]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct TeamFile {
    pub phase_offsets_deg: Option<Vec<f64>>,
    pub coordination: Option<String>,
    pub neighbours: Option<String>,
    pub destinations: Option<String>,
    pub min_separation_m: Option<f64>,
    pub phase_gain_1_s: Option<f64>,
    pub dcf_gain_m_rad: Option<f64>,
    pub message_period_s: Option<f64>,
    pub latency_s: Option<f64>,
    pub loss_probability: Option<f64>,
    pub timeout_s: Option<f64>,
}

/// `[conditions]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ConditionsFile {
    pub roll_time_constant_s: Option<f64>,
    pub bank_limit_deg: Option<f64>,
    pub roll_substeps: Option<i64>,
    pub wind_estimate_bias_m_s: Option<PointFile>,
    pub wind_estimate_noise_std_m_s: Option<f64>,
    pub turbulence: Option<String>,
    pub turbulence_altitude_m: Option<f64>,
    pub target_update_rate_hz: Option<f64>,
    pub target_latency_s: Option<f64>,
    pub target_noise_std_m: Option<f64>,
    pub target_gap_s: Option<f64>,
    pub target_gap_every_s: Option<f64>,
    pub target_filter_accel_psd_m2_s3: Option<f64>,
}

/// `[sim]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SimFile {
    pub dt_s: Option<f64>,
    pub duration_s: Option<f64>,
    pub planning_cycle_s: Option<f64>,
    pub seed: Option<i64>,
    pub record_every_steps: Option<i64>,
}

/// `[wind]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WindFile {
    pub speed_m_s: Option<f64>,
    pub toward_deg: Option<f64>,
}

/// One `[[uavs]]` entry.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct UavFile {
    pub name: Option<String>,
    pub law: Option<String>,
    pub position_m: Option<PointFile>,
    pub heading_deg: Option<f64>,
    pub relative_heading_deg: Option<f64>,
    pub speed_m_s: Option<f64>,
    pub speed_min_m_s: Option<f64>,
    pub speed_max_m_s: Option<f64>,
    pub turn_rate_max_deg_s: Option<f64>,
    pub min_turn_radius_m: Option<f64>,
    pub standoff_radius_m: Option<f64>,
    pub direction: Option<String>,
    pub infeasible_orbit: Option<String>,
    pub tangent_aim: Option<String>,
    pub fov_radius_m: Option<f64>,
    pub detection_probability: Option<f64>,
    pub measurement_noise_std_m: Option<f64>,
    pub lost_at_s: Option<f64>,
}

/// `[target]`: one flat table; which keys apply depends on `model`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct TargetFile {
    pub model: Option<String>,
    pub position_m: Option<PointFile>,
    pub speed_m_s: Option<f64>,
    pub heading_deg: Option<f64>,
    pub speed_min_m_s: Option<f64>,
    pub speed_max_m_s: Option<f64>,
    pub accel_noise_m_s_per_sqrt_s: Option<f64>,
    pub points_m: Option<Vec<PointFile>>,
    pub speeds_m_s: Option<Vec<f64>>,
    pub times_s: Option<Vec<f64>>,
    pub map: Option<String>,
    pub map_reference_lon_lat_deg: Option<PointFile>,
    pub speed_noise_std_m_s: Option<f64>,
    pub u_turn_probability: Option<f64>,
}

/// `[metrics]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MetricsFile {
    pub steady_state_from_s: Option<f64>,
    pub orbit_tolerance_m: Option<f64>,
}

/// `[predictor]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PredictorFile {
    pub particles: Option<i64>,
    pub candidates: Option<i64>,
    pub resample_threshold: Option<f64>,
    pub gate_sigmas: Option<f64>,
    pub initial_position_std_m: Option<f64>,
    pub initial_velocity_std_m_s: Option<f64>,
    pub motion: Option<String>,
    pub accel_noise_m_s_per_sqrt_s: Option<f64>,
    pub speed_max_m_s: Option<f64>,
    pub reachable_model: Option<String>,
    pub search: Option<String>,
    pub search_horizon_s: Option<f64>,
}

/// One `[[obstacles]]` entry: one flat table; which keys apply depends on `shape`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ObstacleFile {
    pub shape: Option<String>,
    pub center_m: Option<PointFile>,
    pub radius_m: Option<f64>,
    pub vertices_m: Option<Vec<PointFile>>,
    pub half_extents_m: Option<PointFile>,
    pub rotation_deg: Option<f64>,
    pub from_m: Option<PointFile>,
    pub to_m: Option<PointFile>,
    pub appears_at_s: Option<f64>,
}

/// `[avoidance]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct AvoidanceFile {
    pub planner: Option<String>,
    pub safety_margin_m: Option<f64>,
}
