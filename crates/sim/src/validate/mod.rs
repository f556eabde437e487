//! Validation: the file format turned into checked core types, every problem reported.
//!
//! [`parse_scenario`] parses the TOML text (syntax errors: the first one alone, the parser's
//! recovery after it only cascades), deserialises it into the file types of [`crate::file`]
//! (unknown keys and wrong types: serde stops at the first), then checks every value and
//! collects every problem with its key path and line. Doubtful but runnable input becomes a
//! warning and a [`Flag`].

mod conditions;
mod obstacles;
mod predictor;
mod target;
mod team;
mod uav;

use std::fs;
use std::io::{self, Read};
use std::path::Path;

use glam::DVec2;

use crate::error::{Problem, ScenarioError};
use crate::file::{MetricsFile, ScenarioFile, SimFile, WindFile};
use crate::keyed::{self, Keyed};
use crate::limits;
use crate::locate::{KeyPath, Locator};
use crate::scenario::{MetricsSettings, Scenario, SimSettings};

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
    // The first syntax error alone: the parser's recovery after it (a missing `]` makes the
    // rest of the file one array) only gives cascading, misleading errors.
    if let Some(e) = syntax
        .iter()
        .min_by_key(|e| e.span().map_or(0, |s| s.start))
    {
        let problem = problem_at(e.span().map(|s| s.start), e.message());
        return Err(ScenarioError::Invalid(vec![problem]));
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

    /// The value of `K` whose key is `key`, or a problem at `path` listing every accepted
    /// key.
    fn keyed<K: Keyed>(&mut self, key: &str, path: &KeyPath) -> Option<K> {
        let v = K::from_key(key);
        if v.is_none() {
            self.problem(path, keyed::unknown::<K>(key));
        }
        v
    }

    /// An optional keyed value: `default` when absent, else as [`Self::keyed`].
    fn keyed_or<K: Keyed>(&mut self, key: Option<&str>, path: &KeyPath, default: K) -> Option<K> {
        match key {
            None => Some(default),
            Some(key) => self.keyed(key, path),
        }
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
        let target_spec = target.as_ref().map(|t| &t.spec);
        let uavs_path = root.key("uavs");
        let uavs = match self.section(file.uavs, &uavs_path, "[[uavs]]") {
            Some(u) => self.uavs(u, &uavs_path, target_spec, wind_speed, sim.as_ref()),
            None => None,
        };
        let metrics = self.metrics(
            file.metrics.unwrap_or_default(),
            &root.key("metrics"),
            sim.as_ref(),
        );
        let with = (file.obstacles.is_some(), file.predictor.is_some());
        let predictor = match file.predictor {
            None => Some(None),
            Some(f) => self
                .predictor(
                    f,
                    &root.key("predictor"),
                    target.as_ref(),
                    uavs.as_deref(),
                    sim.as_ref(),
                )
                .map(Some),
        };
        let conditions = match file.conditions {
            None => Some(None),
            Some(c) => self
                .conditions(c, &root.key("conditions"), with.0, with.1)
                .map(Some),
        };
        let obstacles = match (file.obstacles, file.avoidance) {
            (None, None) => Some(None),
            (None, Some(_)) => {
                self.problem(&root.key("avoidance"), "applies only with [[obstacles]]");
                None
            }
            (Some(list), avoidance) => self
                .obstacles(list, avoidance, uavs.as_deref(), target_spec)
                .map(Some),
        };
        let team = match file.team {
            None => {
                if let Some(u) = uavs.as_deref() {
                    self.lost_without_team(u);
                }
                Some(None)
            }
            Some(t) => self
                .team(
                    t,
                    &root.key("team"),
                    uavs.as_deref(),
                    sim.as_ref(),
                    with.0,
                    predictor
                        .as_ref()
                        .map(|p| p.as_ref().map(|p| p.settings.search)),
                )
                .map(Some),
        };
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
            predictor: predictor?,
            obstacles: obstacles?,
            conditions: conditions?,
            team: team?,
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
}
