//! Validation of `[target]`: the model's keys, waypoints, and road maps.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec2;
use standoff_targets::{RoadMotion, RoadNetwork};

use super::{Checker, Limited, Rule, read_limited, show};
use crate::file::TargetFile;
use crate::limits;
use crate::locate::KeyPath;
use crate::scenario::{Target, TargetModelKind, TargetSpec};
use crate::targets::TargetPrototype;

impl Checker<'_> {
    pub(super) fn target(
        &mut self,
        t: TargetFile,
        p: &KeyPath,
        scenario_path: &Path,
    ) -> Option<Target> {
        let model_key = p.key("model");
        let name = self.required(t.model.clone(), &model_key)?;
        let model: TargetModelKind = self.keyed(&name, &model_key)?;
        let allowed = model_keys(model);
        let mut stray = false;
        for key in present_target_keys(&t) {
            if !allowed.contains(&key) {
                self.problem(
                    &p.key(key),
                    format!(
                        "is not a key of target model {name:?} (its keys: {})",
                        allowed.join(", ")
                    ),
                );
                stray = true;
            }
        }
        let spec = match model {
            TargetModelKind::Stationary => self
                .target_pos(&t, p)
                .map(|pos| TargetSpec::Stationary { pos }),
            TargetModelKind::ConstantVelocity => {
                let pos = self.target_pos(&t, p);
                let speed = self.num(t.speed_m_s, &p.key("speed_m_s"), Rule::NonNegative);
                let heading = self.num(t.heading_deg, &p.key("heading_deg"), Rule::Finite);
                Some(TargetSpec::ConstantVelocity {
                    pos: pos?,
                    speed_m_s: speed?,
                    heading_rad: heading?.to_radians(),
                })
            }
            TargetModelKind::Ncv => {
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
            TargetModelKind::SpeedWaypoints => {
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
            TargetModelKind::TimedWaypoints => {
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
            TargetModelKind::Road => self.road(&t, p, scenario_path),
        };
        if stray {
            return None;
        }
        let spec = spec?;
        // The targets crate has the final word on its parameters.
        match TargetPrototype::new(&spec) {
            Ok(model) => Some(Target { spec, model }),
            Err(e) => {
                self.problem(p, e.to_string());
                None
            }
        }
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

/// The keys of `[target]` that `model` takes, besides `model`.
fn model_keys(model: TargetModelKind) -> &'static [&'static str] {
    match model {
        TargetModelKind::Stationary => &["position_m"],
        TargetModelKind::ConstantVelocity => &["position_m", "speed_m_s", "heading_deg"],
        TargetModelKind::Ncv => &[
            "position_m",
            "speed_m_s",
            "heading_deg",
            "speed_max_m_s",
            "accel_noise_m_s_per_sqrt_s",
        ],
        TargetModelKind::SpeedWaypoints => &["points_m", "speeds_m_s"],
        TargetModelKind::TimedWaypoints => &["points_m", "times_s"],
        TargetModelKind::Road => &[
            "map",
            "map_reference_lon_lat_deg",
            "position_m",
            "speed_min_m_s",
            "speed_max_m_s",
            "speed_noise_std_m_s",
            "u_turn_probability",
        ],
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
