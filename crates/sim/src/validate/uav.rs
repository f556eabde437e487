//! Validation of `[[uavs]]`: limits, heading, sensor, and the doubtful-input warnings.

use standoff_guidance::{
    InfeasibleOrbit, OrbitDirection, TangentAim, UavLimits, UavState, orbit_feasible,
};

use super::{Checker, Rule, show};
use crate::file::UavFile;
use crate::limits;
use crate::locate::KeyPath;
use crate::scenario::{Flag, LawKind, SimSettings, TargetSpec, UavConfig};

impl Checker<'_> {
    pub(super) fn uavs(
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
        let law = self
            .required(u.law, &law_key)
            .and_then(|l| self.keyed::<LawKind>(&l, &law_key));
        let direction = self.keyed_or(
            u.direction.as_deref(),
            &p.key("direction"),
            OrbitDirection::default(),
        );
        let orbit_key = p.key("infeasible_orbit");
        let infeasible_orbit = match u.infeasible_orbit.as_deref() {
            None => Some(InfeasibleOrbit::default()),
            Some(key) if law.is_some_and(|l| l != LawKind::TangentLyapunovPlus) => {
                self.problem(
                    &orbit_key,
                    format!(
                        "{key:?} is for law {:?} only; remove the key or change the law",
                        LawKind::TangentLyapunovPlus.key()
                    ),
                );
                None
            }
            Some(key) => self.keyed(key, &orbit_key),
        };
        let aim_key = p.key("tangent_aim");
        let tangent_aim = match u.tangent_aim.as_deref() {
            None => Some(TangentAim::default()),
            Some(key)
                if law.is_some_and(|l| !matches!(l, LawKind::Tvfg | LawKind::TangentLyapunov)) =>
            {
                self.problem(
                    &aim_key,
                    format!(
                        "{key:?} is for laws {:?} and {:?} only; remove the key or change the law",
                        LawKind::Tvfg.key(),
                        LawKind::TangentLyapunov.key()
                    ),
                );
                None
            }
            Some(key) => self.keyed(key, &aim_key),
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
            1.0,
        );
        let lost_at_s = match u.lost_at_s {
            None => Some(None),
            Some(v) => self
                .check(v, &p.key("lost_at_s"), Rule::NonNegative)
                .map(Some),
        };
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
        // The paper's laws never change speed: their UAV only ever flies its start speed.
        let (top_speed, what, why) = match law {
            Some(l) if l.schedules_airspeed() => (limits.speed_max_m_s, "the maximum airspeed", ""),
            None => (limits.speed_max_m_s, "the maximum airspeed", ""),
            Some(_) => (speed, "the airspeed", " (its law never changes speed)"),
        };
        if let Some(w) = wind_speed_m_s
            && w >= top_speed
        {
            self.warn(
                &KeyPath::root().key("wind").key("speed_m_s"),
                format!(
                    "{} m/s is at or above {what} {} m/s of {p}{why}: \
                         it cannot hold its position against the wind",
                    show(w),
                    show(top_speed),
                ),
            );
            flags.push(Flag::WindAtOrAboveAirspeed);
        }
        name_ok?;
        Some(UavConfig {
            name,
            law: law?,
            direction: direction?,
            infeasible_orbit: infeasible_orbit?,
            tangent_aim: tangent_aim?,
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
            lost_at_s: lost_at_s?,
            flags,
        })
    }
}
