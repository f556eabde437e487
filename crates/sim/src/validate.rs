//! Validation: the file format turned into checked core types, every problem reported.
//!
//! [`parse_scenario`] parses the TOML text (syntax errors: all that the parser recovers
//! from), deserialises it into the file types of [`crate::file`] (unknown keys and wrong
//! types: serde stops at the first), then checks every value and collects every problem with
//! its key path and line. Doubtful but runnable input becomes a warning and a [`Flag`].

use std::fs;
use std::io::{self, Read};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_guidance::{OrbitDirection, UavLimits, UavState, orbit_feasible};
use standoff_targets::{RoadMotion, RoadNetwork};

use crate::error::{Problem, ScenarioError};
use crate::file::{MetricsFile, ScenarioFile, SimFile, TargetFile, UavFile, WindFile};
use crate::limits;
use crate::locate::{KeyPath, Locator};
use crate::scenario::{
    Flag, LawKind, MetricsSettings, Scenario, SimSettings, TargetSpec, UavConfig,
};
use crate::targets::build_target;

/// Reads and validates the scenario file at `path`.
///
/// Map files named by the scenario are resolved against the scenario's folder. Errors:
/// [`ScenarioError::Read`] when the file cannot be read (missing, not UTF-8, larger than
/// [`limits::MAX_SCENARIO_BYTES`] is reported as invalid instead), otherwise
/// [`ScenarioError::Invalid`] with every problem found.
///
/// ```no_run
/// let scenario = standoff_sim::load_scenario("scenarios/fig05.toml".as_ref())?;
/// println!("{} UAVs", scenario.uavs().len());
/// # Ok::<(), standoff_sim::ScenarioError>(())
/// ```
pub fn load_scenario(path: &Path) -> Result<Scenario, ScenarioError> {
    let read_err = |source| ScenarioError::Read {
        path: path.to_path_buf(),
        source,
    };
    let text = match read_limited(path, limits::MAX_SCENARIO_BYTES).map_err(read_err)? {
        Limited::Text(t) => t,
        Limited::TooLarge => {
            return Err(ScenarioError::Invalid(vec![Problem {
                file: path.to_path_buf(),
                line: None,
                key: String::new(),
                message: format!(
                    "the file is larger than the limit of {} bytes",
                    limits::MAX_SCENARIO_BYTES
                ),
            }]));
        }
    };
    parse_scenario(&text, path)
}

/// Validates the scenario `text`; `path` names the file in messages and is the base for
/// relative map paths (its folder; the current folder when it has none).
///
/// Returns every problem found at once, in line order (problems of missing sections first),
/// as [`ScenarioError::Invalid`]. Syntax errors and serde errors (unknown key, wrong type)
/// stop the checks there, since nothing after them can be trusted.
///
/// ```
/// use std::path::Path;
/// let text = r#"
/// [sim]
/// dt_s = 1.0
/// duration_s = 10.0
/// [[uavs]]
/// law = "tlvfg"
/// position_m = [100.0, 100.0]
/// heading_deg = 0.0
/// speed_m_s = -3.0
/// turn_rate_max_deg_s = 30.0
/// standoff_radius_m = 30.0
/// [target]
/// model = "stationary"
/// position_m = [0.0, 0.0]
/// "#;
/// let err = standoff_sim::parse_scenario(text, Path::new("x.toml")).unwrap_err();
/// assert_eq!(err.to_string(), "x.toml: uavs[0].speed_m_s: must be > 0, got -3 (line 9)");
/// ```
pub fn parse_scenario(text: &str, path: &Path) -> Result<Scenario, ScenarioError> {
    let (loc, syntax) = Locator::parse(text);
    let problem_at = |offset: Option<usize>, message: &str| Problem {
        file: path.to_path_buf(),
        line: offset.map(|o| loc.line_at(o)),
        key: offset
            .map(|o| loc.path_at(o).to_string())
            .unwrap_or_default(),
        message: message.trim().to_owned(),
    };
    if text.len() as u64 > limits::MAX_SCENARIO_BYTES {
        return Err(ScenarioError::Invalid(vec![problem_at(
            None,
            &format!(
                "the text is larger than the limit of {} bytes",
                limits::MAX_SCENARIO_BYTES
            ),
        )]));
    }
    if !syntax.is_empty() {
        let problems = syntax
            .iter()
            .map(|e| problem_at(e.span().map(|s| s.start), e.message()))
            .collect();
        return Err(ScenarioError::Invalid(problems));
    }
    let file: ScenarioFile = match toml::from_str(text) {
        Ok(f) => f,
        Err(e) => {
            let message = e.message().to_owned();
            return Err(ScenarioError::Invalid(vec![problem_at(
                e.span().map(|s| s.start),
                &message,
            )]));
        }
    };
    let mut checker = Checker {
        file: path,
        loc: &loc,
        problems: Vec::new(),
        warnings: Vec::new(),
    };
    let scenario = checker.scenario(file, path);
    let Checker {
        mut problems,
        warnings,
        ..
    } = checker;
    match scenario {
        Some(mut s) if problems.is_empty() => {
            s.warnings = warnings;
            Ok(s)
        }
        _ => {
            if problems.is_empty() {
                // Defensive: a check returned nothing without saying why.
                problems.push(Problem {
                    file: path.to_path_buf(),
                    line: None,
                    key: String::new(),
                    message: "invalid scenario".into(),
                });
            }
            problems.sort_by_key(|p| p.line.unwrap_or(0));
            Err(ScenarioError::Invalid(problems))
        }
    }
}

/// Result of a size-limited read.
pub(crate) enum Limited {
    /// The whole file, as UTF-8.
    Text(String),
    /// The file is larger than the limit.
    TooLarge,
}

/// Reads `path` as UTF-8 if it holds at most `max_bytes`.
pub(crate) fn read_limited(path: &Path, max_bytes: u64) -> io::Result<Limited> {
    let file = fs::File::open(path)?;
    if file.metadata()?.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "is a directory",
        ));
    }
    let mut bytes = Vec::new();
    file.take(max_bytes + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > max_bytes {
        return Ok(Limited::TooLarge);
    }
    String::from_utf8(bytes)
        .map(Limited::Text)
        .map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "the file is not UTF-8 text"))
}

/// A numeric rule for [`Checker::num`].
#[derive(Clone, Copy)]
enum Rule {
    /// Any finite number.
    Finite,
    /// Finite and > 0.
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// Finite and in `[lo, hi]`.
    Within(f64, f64),
}

/// Collects problems and warnings while building the core types.
struct Checker<'a> {
    file: &'a Path,
    loc: &'a Locator<'a>,
    problems: Vec<Problem>,
    warnings: Vec<String>,
}

/// A number for messages: `-3`, `0.5`, `NaN`, `inf`.
fn show(v: f64) -> String {
    format!("{v}")
}

impl Checker<'_> {
    fn problem(&mut self, path: &KeyPath, message: impl Into<String>) {
        self.problems.push(Problem {
            file: self.file.to_path_buf(),
            line: self.loc.line_of(path),
            key: path.to_string(),
            message: message.into(),
        });
    }

    fn warn(&mut self, path: &KeyPath, message: impl AsRef<str>) {
        self.warnings
            .push(format!("{}: {}", path, message.as_ref()));
    }

    /// `v`, or a "missing required key" problem.
    fn required<T>(&mut self, v: Option<T>, path: &KeyPath) -> Option<T> {
        if v.is_none() {
            self.problem(path, "missing required key");
        }
        v
    }

    /// `v`, or a "missing required section" problem naming the TOML header.
    fn section<T>(&mut self, v: Option<T>, path: &KeyPath, header: &str) -> Option<T> {
        if v.is_none() {
            self.problem(path, format!("missing required section {header}"));
        }
        v
    }

    /// Checks `v` against `rule`; `None` (and a problem) when it fails.
    fn check(&mut self, v: f64, path: &KeyPath, rule: Rule) -> Option<f64> {
        if !v.is_finite() {
            self.problem(path, format!("must be a finite number, got {}", show(v)));
            return None;
        }
        let what = match rule {
            Rule::Finite => None,
            Rule::Positive => (v <= 0.0).then(|| "must be > 0".to_owned()),
            Rule::NonNegative => (v < 0.0).then(|| "must be >= 0".to_owned()),
            Rule::Within(lo, hi) => (!(lo..=hi).contains(&v))
                .then(|| format!("must be in [{}, {}]", show(lo), show(hi))),
        };
        match what {
            None => Some(v),
            Some(what) => {
                self.problem(path, format!("{what}, got {}", show(v)));
                None
            }
        }
    }

    /// A required number checked against `rule`.
    fn num(&mut self, v: Option<f64>, path: &KeyPath, rule: Rule) -> Option<f64> {
        let v = self.required(v, path)?;
        self.check(v, path, rule)
    }

    /// An optional number checked against `rule`, `default` when absent.
    fn num_or(&mut self, v: Option<f64>, path: &KeyPath, rule: Rule, default: f64) -> Option<f64> {
        match v {
            None => Some(default),
            Some(v) => self.check(v, path, rule),
        }
    }

    /// A point with finite coordinates.
    fn point(&mut self, v: [f64; 2], path: &KeyPath) -> Option<DVec2> {
        let x = self.check(v[0], &path.index(0), Rule::Finite);
        let y = self.check(v[1], &path.index(1), Rule::Finite);
        Some(DVec2::new(x?, y?))
    }

    /// An optional integer in `[lo, hi]`, `default` when absent.
    fn int_or(
        &mut self,
        v: Option<i64>,
        path: &KeyPath,
        lo: i64,
        hi: i64,
        default: i64,
    ) -> Option<u64> {
        let v = v.unwrap_or(default);
        if v < lo || v > hi {
            self.problem(path, format!("must be an integer in [{lo}, {hi}], got {v}"));
            return None;
        }
        u64::try_from(v).ok()
    }

    fn scenario(&mut self, file: ScenarioFile, path: &Path) -> Option<Scenario> {
        let root = KeyPath::root();
        let name = self.name(file.name, &root.key("name"), path);
        let sim_path = root.key("sim");
        let sim = match self.section(file.sim, &sim_path, "[sim]") {
            Some(s) => self.sim(s, &sim_path),
            None => None,
        };
        let wind = self.wind(file.wind.unwrap_or_default(), &root.key("wind"));
        let wind_vel = wind.map(|(v, _)| v);
        let wind_speed = wind.map(|(_, s)| s);
        let target_path = root.key("target");
        let target = match self.section(file.target, &target_path, "[target]") {
            Some(t) => self.target(t, &target_path, path),
            None => None,
        };
        let uavs_path = root.key("uavs");
        let uavs = match self.section(file.uavs, &uavs_path, "[[uavs]]") {
            Some(u) => self.uavs(u, &uavs_path, target.as_ref(), wind_speed, sim.as_ref()),
            None => None,
        };
        let metrics = self.metrics(
            file.metrics.unwrap_or_default(),
            &root.key("metrics"),
            sim.as_ref(),
        );
        if file.predictor.is_some() {
            self.problem(
                &root.key("predictor"),
                "particle prediction is not wired into the simulator yet",
            );
        }
        if file.obstacles.is_some() {
            self.problem(
                &root.key("obstacles"),
                "obstacles are not wired into the simulator yet",
            );
        }
        Some(Scenario {
            name: name?,
            warnings: Vec::new(),
            description: file.description,
            source: path.to_path_buf(),
            sim: sim?,
            wind_vel: wind_vel?,
            uavs: uavs?,
            target: target?,
            metrics: metrics?,
            sweep: file.sweep,
        })
    }

    fn name(&mut self, name: Option<String>, key: &KeyPath, path: &Path) -> Option<String> {
        let name = name.unwrap_or_else(|| {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scenario".into())
        });
        self.check_name(&name, key)?;
        Some(name)
    }

    fn check_name(&mut self, name: &str, key: &KeyPath) -> Option<()> {
        if name.trim().is_empty() {
            self.problem(key, "must not be empty");
            return None;
        }
        if name.chars().count() > limits::MAX_NAME_CHARS {
            self.problem(
                key,
                format!("must have at most {} characters", limits::MAX_NAME_CHARS),
            );
            return None;
        }
        if name.chars().any(char::is_control) {
            self.problem(key, "must not hold control characters (newlines, tabs)");
            return None;
        }
        Some(())
    }

    fn sim(&mut self, s: SimFile, p: &KeyPath) -> Option<SimSettings> {
        let dt_s = self.num(s.dt_s, &p.key("dt_s"), Rule::Positive);
        let duration_s = self.num(s.duration_s, &p.key("duration_s"), Rule::Positive);
        let seed = self.int_or(s.seed, &p.key("seed"), 0, i64::MAX, 0);
        let record_every = self.int_or(
            s.record_every_steps,
            &p.key("record_every_steps"),
            1,
            i64::MAX,
            1,
        );
        let (dt_s, duration_s) = (dt_s?, duration_s?);
        let ratio = duration_s / dt_s;
        if ratio.is_nan() || ratio > limits::MAX_STEPS as f64 {
            self.problem(
                &p.key("duration_s"),
                format!(
                    "{} s at dt_s = {} s is {} steps, more than the limit of {}",
                    show(duration_s),
                    show(dt_s),
                    show(ratio.ceil()),
                    limits::MAX_STEPS
                ),
            );
            return None;
        }
        // A duration within 1e-9 relative of a whole number of steps is that number.
        let steps = if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) {
            ratio.round()
        } else {
            ratio.ceil()
        }
        .max(1.0) as u64;
        let planning_every_steps = match s.planning_cycle_s {
            None => 1,
            Some(pc) => {
                let key = p.key("planning_cycle_s");
                let pc = self.check(pc, &key, Rule::Positive)?;
                let n = (pc / dt_s).round();
                if n < 1.0 || (pc / dt_s - n).abs() > 1e-6 * n {
                    self.problem(
                        &key,
                        format!(
                            "must be a whole multiple of sim.dt_s = {} s, got {} s",
                            show(dt_s),
                            show(pc)
                        ),
                    );
                    return None;
                }
                n.min(steps as f64) as u64
            }
        };
        Some(SimSettings {
            dt_s,
            steps,
            planning_every_steps,
            seed: seed?,
            record_every_steps: record_every?,
        })
    }

    /// The wind velocity and its speed as given.
    fn wind(&mut self, w: WindFile, p: &KeyPath) -> Option<(DVec2, f64)> {
        let speed = self.num_or(w.speed_m_s, &p.key("speed_m_s"), Rule::NonNegative, 0.0);
        let toward = self.num_or(w.toward_deg, &p.key("toward_deg"), Rule::Finite, 0.0);
        let (speed, toward) = (speed?, toward?.to_radians());
        Some((speed * DVec2::new(toward.cos(), toward.sin()), speed))
    }

    fn metrics(
        &mut self,
        m: MetricsFile,
        p: &KeyPath,
        sim: Option<&SimSettings>,
    ) -> Option<MetricsSettings> {
        let tol = self.num_or(
            m.orbit_tolerance_m,
            &p.key("orbit_tolerance_m"),
            Rule::Positive,
            2.0,
        );
        let duration = sim.map(SimSettings::duration_s);
        let key = p.key("steady_state_from_s");
        let from = match (m.steady_state_from_s, duration) {
            (None, Some(d)) => Some(0.5 * d),
            (None, None) => None,
            (Some(v), d) => {
                let v = self.check(v, &key, Rule::NonNegative)?;
                match d {
                    Some(d) if v > d => {
                        self.problem(
                            &key,
                            format!(
                                "must not be after the end of the run ({} s), got {}",
                                show(d),
                                show(v)
                            ),
                        );
                        None
                    }
                    _ => Some(v),
                }
            }
        };
        Some(MetricsSettings {
            steady_state_from_s: from?,
            orbit_tolerance_m: tol?,
        })
    }

    fn uavs(
        &mut self,
        uavs: Vec<UavFile>,
        p: &KeyPath,
        target: Option<&TargetSpec>,
        wind_speed_m_s: Option<f64>,
        sim: Option<&SimSettings>,
    ) -> Option<Vec<UavConfig>> {
        if uavs.is_empty() {
            self.problem(p, "must list at least one UAV");
            return None;
        }
        if uavs.len() > limits::MAX_UAVS {
            self.problem(
                p,
                format!(
                    "lists {} UAVs, more than the limit of {}",
                    uavs.len(),
                    limits::MAX_UAVS
                ),
            );
            return None;
        }
        if let Some(sim) = sim {
            let recorded = sim.kept_samples() * uavs.len() as u64;
            if recorded > limits::MAX_RECORDED_UAV_SAMPLES {
                self.problem(
                    &KeyPath::root().key("sim").key("duration_s"),
                    format!(
                        "the trajectory would keep {recorded} UAV samples, more than the limit \
                         of {}: shorten the run or raise sim.record_every_steps",
                        limits::MAX_RECORDED_UAV_SAMPLES
                    ),
                );
            }
        }
        let n = uavs.len();
        let mut out = Vec::with_capacity(n);
        let mut ok = true;
        for (i, u) in uavs.into_iter().enumerate() {
            match self.uav(u, &p.index(i), i, target, wind_speed_m_s) {
                Some(u) => out.push(u),
                None => ok = false,
            }
        }
        for i in 0..out.len() {
            if out[..i].iter().any(|u| u.name == out[i].name) {
                let name = out[i].name.clone();
                self.problem(
                    &p.index(i).key("name"),
                    format!("UAV names must be unique, {name:?} is used twice"),
                );
                ok = false;
            }
        }
        ok.then_some(out)
    }

    fn uav(
        &mut self,
        u: UavFile,
        p: &KeyPath,
        index: usize,
        target: Option<&TargetSpec>,
        wind_speed_m_s: Option<f64>,
    ) -> Option<UavConfig> {
        let name_key = p.key("name");
        let name = u.name.unwrap_or_else(|| format!("uav{index}"));
        let name_ok = self.check_name(&name, &name_key);
        let law_key = p.key("law");
        let law = self.required(u.law, &law_key).and_then(|l| {
            let law = LawKind::from_key(&l);
            if law.is_none() {
                self.problem(
                    &law_key,
                    format!("unknown law {l:?}, expected one of \"lvfg\", \"tvfg\", \"tlvfg\", \"tlvfg-plus\""),
                );
            }
            law
        });
        if law == Some(LawKind::TLvfgPlus) {
            self.problem(
                &law_key,
                "\"tlvfg-plus\" is reserved for the improved law of issue 9, not available yet",
            );
        }
        let dir_key = p.key("direction");
        let direction = match u.direction.as_deref() {
            None | Some("ccw") => Some(OrbitDirection::Ccw),
            Some("cw") => Some(OrbitDirection::Cw),
            Some(other) => {
                self.problem(
                    &dir_key,
                    format!("unknown direction {other:?}, expected \"ccw\" or \"cw\""),
                );
                None
            }
        };
        let pos_key = p.key("position_m");
        let pos = self
            .required(u.position_m, &pos_key)
            .and_then(|v| self.point(v, &pos_key));
        let heading = match (u.heading_deg, u.relative_heading_deg) {
            (Some(_), Some(_)) => {
                self.problem(
                    &p.key("relative_heading_deg"),
                    "give heading_deg or relative_heading_deg, not both",
                );
                None
            }
            (None, None) => {
                self.problem(
                    &p.key("heading_deg"),
                    "missing required key (or give relative_heading_deg)",
                );
                None
            }
            (Some(h), None) => self
                .check(h, &p.key("heading_deg"), Rule::Finite)
                .map(f64::to_radians),
            (None, Some(rho)) => {
                let key = p.key("relative_heading_deg");
                let rho = self.check(rho, &key, Rule::Finite);
                match (rho, pos, target) {
                    (Some(rho), Some(pos), Some(t)) => {
                        let los = t.initial_pos() - pos;
                        if los.length() > 0.0 {
                            Some(los.y.atan2(los.x) + rho.to_radians())
                        } else {
                            self.problem(
                                &key,
                                "needs the UAV away from the target's start, both are at the same point",
                            );
                            None
                        }
                    }
                    _ => None,
                }
            }
        };
        let speed_key = p.key("speed_m_s");
        let speed = self.num(u.speed_m_s, &speed_key, Rule::Positive);
        let speed_min = match (u.speed_min_m_s, speed) {
            (Some(v), _) => self.check(v, &p.key("speed_min_m_s"), Rule::Positive),
            (None, s) => s,
        };
        let speed_max = match (u.speed_max_m_s, speed) {
            (Some(v), _) => self.check(v, &p.key("speed_max_m_s"), Rule::Positive),
            (None, s) => s,
        };
        if let (Some(lo), Some(v), Some(hi)) = (speed_min, speed, speed_max) {
            if lo > v {
                self.problem(
                    &p.key("speed_min_m_s"),
                    format!("must be <= speed_m_s = {}, got {}", show(v), show(lo)),
                );
            }
            if hi < v {
                self.problem(
                    &p.key("speed_max_m_s"),
                    format!("must be >= speed_m_s = {}, got {}", show(v), show(hi)),
                );
            }
        }
        let turn = self.num(
            u.turn_rate_max_deg_s,
            &p.key("turn_rate_max_deg_s"),
            Rule::Positive,
        );
        let min_turn_radius = match u.min_turn_radius_m {
            None => Some(None),
            Some(r) => self
                .check(r, &p.key("min_turn_radius_m"), Rule::Positive)
                .map(Some),
        };
        let radius_key = p.key("standoff_radius_m");
        let radius = self.num(u.standoff_radius_m, &radius_key, Rule::Positive);
        let fov = self.num_or(u.fov_radius_m, &p.key("fov_radius_m"), Rule::Positive, 50.0);
        let pd = self.num_or(
            u.detection_probability,
            &p.key("detection_probability"),
            Rule::Within(0.0, 1.0),
            1.0,
        );
        let noise = self.num_or(
            u.measurement_noise_std_m,
            &p.key("measurement_noise_std_m"),
            Rule::NonNegative,
            0.0,
        );
        let limits = UavLimits {
            speed_min_m_s: speed_min?,
            speed_max_m_s: speed_max?,
            turn_rate_max_rad_s: turn?.to_radians(),
            min_turn_radius_m: min_turn_radius?,
        };
        let (speed, radius) = (speed?, radius?);
        if limits.speed_min_m_s > speed || limits.speed_max_m_s < speed {
            return None;
        }
        let mut flags = Vec::new();
        if !orbit_feasible(radius, speed, &limits) {
            let w = limits.turn_rate_limit_rad_s(speed);
            self.warn(
                &radius_key,
                format!(
                    "{} m is below the minimum turn radius {:.2} m at {} m/s \
                     (turn rate {:.2} deg/s): the orbit cannot be flown exactly",
                    show(radius),
                    speed / w,
                    show(speed),
                    w.to_degrees()
                ),
            );
            flags.push(Flag::StandoffRadiusBelowTurnRadius);
        }
        if let Some(w) = wind_speed_m_s {
            if w >= limits.speed_max_m_s {
                self.warn(
                    &KeyPath::root().key("wind").key("speed_m_s"),
                    format!(
                        "{} m/s is at or above the maximum airspeed {} m/s of {}: \
                         it cannot hold its position against the wind",
                        show(w),
                        show(limits.speed_max_m_s),
                        p
                    ),
                );
                flags.push(Flag::WindAtOrAboveAirspeed);
            }
        }
        name_ok?;
        Some(UavConfig {
            name,
            law: law?,
            direction: direction?,
            start: UavState {
                pos: pos?,
                heading_rad: standoff_geometry::wrap_angle(heading?),
                speed_m_s: speed,
            },
            limits,
            standoff_radius_m: radius,
            fov_radius_m: fov?,
            detection_probability: pd?,
            measurement_noise_std_m: noise?,
            flags,
        })
    }

    fn target(&mut self, t: TargetFile, p: &KeyPath, scenario_path: &Path) -> Option<TargetSpec> {
        let model_key = p.key("model");
        let model = self.required(t.model.clone(), &model_key)?;
        let allowed: &[&str] = match model.as_str() {
            "stationary" => &["position_m"],
            "constant-velocity" => &["position_m", "speed_m_s", "heading_deg"],
            "ncv" => &[
                "position_m",
                "speed_m_s",
                "heading_deg",
                "speed_max_m_s",
                "accel_noise_m_s_per_sqrt_s",
            ],
            "speed-waypoints" => &["points_m", "speeds_m_s"],
            "timed-waypoints" => &["points_m", "times_s"],
            "road" => &[
                "map",
                "map_reference_lon_lat_deg",
                "position_m",
                "speed_min_m_s",
                "speed_max_m_s",
                "speed_noise_std_m_s",
                "u_turn_probability",
            ],
            other => {
                self.problem(
                    &model_key,
                    format!(
                        "unknown target model {other:?}, expected one of \"stationary\", \
                         \"constant-velocity\", \"ncv\", \"speed-waypoints\", \
                         \"timed-waypoints\", \"road\""
                    ),
                );
                return None;
            }
        };
        let mut stray = false;
        for key in present_target_keys(&t) {
            if !allowed.contains(&key) {
                self.problem(
                    &p.key(key),
                    format!(
                        "is not a key of target model {model:?} (its keys: {})",
                        allowed.join(", ")
                    ),
                );
                stray = true;
            }
        }
        let spec = match model.as_str() {
            "stationary" => self
                .target_pos(&t, p)
                .map(|pos| TargetSpec::Stationary { pos }),
            "constant-velocity" => {
                let pos = self.target_pos(&t, p);
                let speed = self.num(t.speed_m_s, &p.key("speed_m_s"), Rule::NonNegative);
                let heading = self.num(t.heading_deg, &p.key("heading_deg"), Rule::Finite);
                Some(TargetSpec::ConstantVelocity {
                    pos: pos?,
                    speed_m_s: speed?,
                    heading_rad: heading?.to_radians(),
                })
            }
            "ncv" => {
                let pos = self.target_pos(&t, p);
                let speed = self.num(t.speed_m_s, &p.key("speed_m_s"), Rule::NonNegative);
                let heading = self.num(t.heading_deg, &p.key("heading_deg"), Rule::Finite);
                let vmax_key = p.key("speed_max_m_s");
                let vmax = self.num(t.speed_max_m_s, &vmax_key, Rule::Positive);
                let noise = self.num(
                    t.accel_noise_m_s_per_sqrt_s,
                    &p.key("accel_noise_m_s_per_sqrt_s"),
                    Rule::NonNegative,
                );
                if let (Some(v), Some(m)) = (speed, vmax)
                    && v > m
                {
                    self.problem(
                        &vmax_key,
                        format!("must be >= speed_m_s = {}, got {}", show(v), show(m)),
                    );
                    return None;
                }
                Some(TargetSpec::NearlyConstantVelocity {
                    pos: pos?,
                    speed_m_s: speed?,
                    heading_rad: heading?.to_radians(),
                    speed_max_m_s: vmax?,
                    accel_noise_m_s_per_sqrt_s: noise?,
                })
            }
            "speed-waypoints" => {
                let points = self.waypoints(t.points_m.clone(), &p.key("points_m"));
                let key = p.key("speeds_m_s");
                let speeds = self.required(t.speeds_m_s.clone(), &key);
                let speeds = speeds.and_then(|s| self.list(&s, &key, Rule::Positive));
                let (points, speeds) = (points?, speeds?);
                if speeds.len() + 1 != points.len() {
                    self.problem(
                        &key,
                        format!(
                            "must give one speed per leg: {} points make {} legs, got {} speeds",
                            points.len(),
                            points.len() - 1,
                            speeds.len()
                        ),
                    );
                    return None;
                }
                Some(TargetSpec::SpeedWaypoints {
                    points,
                    speeds_m_s: speeds,
                })
            }
            "timed-waypoints" => {
                let points = self.waypoints(t.points_m.clone(), &p.key("points_m"));
                let key = p.key("times_s");
                let times = self.required(t.times_s.clone(), &key);
                let times = times.and_then(|s| self.list(&s, &key, Rule::NonNegative));
                let (points, times) = (points?, times?);
                if times.len() != points.len() {
                    self.problem(
                        &key,
                        format!(
                            "must give one time per point: {} points, got {} times",
                            points.len(),
                            times.len()
                        ),
                    );
                    return None;
                }
                if let Some(i) = (1..times.len()).find(|&i| times[i] <= times[i - 1]) {
                    self.problem(
                        &key.index(i),
                        format!(
                            "times must increase, got {} after {}",
                            show(times[i]),
                            show(times[i - 1])
                        ),
                    );
                    return None;
                }
                Some(TargetSpec::TimedWaypoints {
                    points,
                    times_s: times,
                })
            }
            _ => self.road(&t, p, scenario_path),
        };
        if stray {
            return None;
        }
        let spec = spec?;
        // The targets crate has the final word on its parameters.
        let mut rng = Pcg64::seed_from_u64(0);
        if let Err(e) = build_target(&spec, &mut rng) {
            self.problem(p, e.to_string());
            return None;
        }
        Some(spec)
    }

    fn target_pos(&mut self, t: &TargetFile, p: &KeyPath) -> Option<DVec2> {
        let key = p.key("position_m");
        let v = self.required(t.position_m, &key)?;
        self.point(v, &key)
    }

    fn list(&mut self, v: &[f64], key: &KeyPath, rule: Rule) -> Option<Vec<f64>> {
        let mut ok = true;
        for (i, &x) in v.iter().enumerate() {
            ok &= self.check(x, &key.index(i), rule).is_some();
        }
        ok.then(|| v.to_vec())
    }

    fn waypoints(&mut self, v: Option<Vec<[f64; 2]>>, key: &KeyPath) -> Option<Vec<DVec2>> {
        let v = self.required(v, key)?;
        if v.len() < 2 {
            self.problem(
                key,
                format!("must list at least 2 waypoints, got {}", v.len()),
            );
            return None;
        }
        if v.len() > limits::MAX_WAYPOINTS {
            self.problem(
                key,
                format!(
                    "lists {} waypoints, more than the limit of {}",
                    v.len(),
                    limits::MAX_WAYPOINTS
                ),
            );
            return None;
        }
        let mut out = Vec::with_capacity(v.len());
        for (i, pt) in v.into_iter().enumerate() {
            out.push(self.point(pt, &key.index(i)));
        }
        out.into_iter().collect()
    }

    fn road(&mut self, t: &TargetFile, p: &KeyPath, scenario_path: &Path) -> Option<TargetSpec> {
        let start = self.target_pos(t, p);
        let vmin = self.num(t.speed_min_m_s, &p.key("speed_min_m_s"), Rule::NonNegative);
        let vmax_key = p.key("speed_max_m_s");
        let vmax = self.num(t.speed_max_m_s, &vmax_key, Rule::Positive);
        let noise = self.num_or(
            t.speed_noise_std_m_s,
            &p.key("speed_noise_std_m_s"),
            Rule::NonNegative,
            0.0,
        );
        let u_turn = self.num_or(
            t.u_turn_probability,
            &p.key("u_turn_probability"),
            Rule::Within(0.0, 1.0),
            0.0,
        );
        if let (Some(lo), Some(hi)) = (vmin, vmax)
            && lo > hi
        {
            self.problem(
                &vmax_key,
                format!("must be >= speed_min_m_s = {}, got {}", show(lo), show(hi)),
            );
            return None;
        }
        let reference = match t.map_reference_lon_lat_deg {
            None => Some(None),
            Some(r) => {
                let key = p.key("map_reference_lon_lat_deg");
                let lon = self.check(r[0], &key.index(0), Rule::Within(-180.0, 180.0));
                let lat = self.check(r[1], &key.index(1), Rule::Within(-90.0, 90.0));
                lon.zip(lat).map(|(lon, lat)| Some([lon, lat]))
            }
        };
        let map_key = p.key("map");
        let map = self.required(t.map.clone(), &map_key)?;
        let (network, map_path) = self.load_map(&map, &map_key, scenario_path, reference?)?;
        Some(TargetSpec::Road {
            network: Arc::new(network),
            map_path,
            start: start?,
            motion: RoadMotion {
                speed_min_m_s: vmin?,
                speed_max_m_s: vmax?,
                speed_noise_std_m_s: noise?,
                u_turn_probability: u_turn?,
            },
        })
    }

    fn load_map(
        &mut self,
        map: &str,
        key: &KeyPath,
        scenario_path: &Path,
        reference: Option<[f64; 2]>,
    ) -> Option<(RoadNetwork, PathBuf)> {
        if map.trim().is_empty() {
            self.problem(key, "must name a map file");
            return None;
        }
        let base = scenario_path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let resolved = base.join(map);
        let ext = resolved
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let is_geojson = match ext.as_deref() {
            Some("toml") => false,
            Some("geojson" | "json") => true,
            _ => {
                self.problem(
                    key,
                    format!("{map:?}: unknown map format, expected a .toml or .geojson file"),
                );
                return None;
            }
        };
        if reference.is_some() && !is_geojson {
            self.problem(
                &key.clone(),
                "map_reference_lon_lat_deg applies only to GeoJSON maps",
            );
            return None;
        }
        let text = match read_limited(&resolved, limits::MAX_MAP_BYTES) {
            Ok(Limited::Text(t)) => t,
            Ok(Limited::TooLarge) => {
                self.problem(
                    key,
                    format!(
                        "{map:?} ({}) is larger than the limit of {} bytes",
                        resolved.display(),
                        limits::MAX_MAP_BYTES
                    ),
                );
                return None;
            }
            Err(e) => {
                self.problem(
                    key,
                    format!("cannot read map {map:?} ({}): {e}", resolved.display()),
                );
                return None;
            }
        };
        let parsed = if is_geojson {
            RoadNetwork::from_geojson_str(&text, reference.map(|r| (r[0], r[1])))
        } else {
            RoadNetwork::from_toml_str(&text)
        };
        match parsed {
            Ok(n) => Some((n, resolved)),
            Err(e) => {
                self.problem(
                    key,
                    format!("invalid map {map:?} ({}): {e}", resolved.display()),
                );
                None
            }
        }
    }
}

/// The keys of `[target]` that the file gives, besides `model`.
fn present_target_keys(t: &TargetFile) -> Vec<&'static str> {
    let mut keys = Vec::new();
    let mut add = |present: bool, key: &'static str| {
        if present {
            keys.push(key);
        }
    };
    add(t.position_m.is_some(), "position_m");
    add(t.speed_m_s.is_some(), "speed_m_s");
    add(t.heading_deg.is_some(), "heading_deg");
    add(t.speed_min_m_s.is_some(), "speed_min_m_s");
    add(t.speed_max_m_s.is_some(), "speed_max_m_s");
    add(
        t.accel_noise_m_s_per_sqrt_s.is_some(),
        "accel_noise_m_s_per_sqrt_s",
    );
    add(t.points_m.is_some(), "points_m");
    add(t.speeds_m_s.is_some(), "speeds_m_s");
    add(t.times_s.is_some(), "times_s");
    add(t.map.is_some(), "map");
    add(
        t.map_reference_lon_lat_deg.is_some(),
        "map_reference_lon_lat_deg",
    );
    add(t.speed_noise_std_m_s.is_some(), "speed_noise_std_m_s");
    add(t.u_turn_probability.is_some(), "u_turn_probability");
    keys
}
