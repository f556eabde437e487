//! Validation of `[team]` and of `uavs[].lost_at_s`.

use super::{Checker, Rule, show};
use crate::file::TeamFile;
use crate::locate::KeyPath;
use crate::scenario::{Search, SimSettings, UavConfig};
use crate::team::{Coordination, Destinations, LinkSettings, Neighbours, Spacing, TeamSettings};

/// Defaults of the link (s): Paparazzi's DCF sends every 0.2 s (here: once per sample when
/// `sim.dt_s` is longer); the timeout is 10 s.
const DEFAULT_MESSAGE_PERIOD_S: f64 = 0.2;
const DEFAULT_TIMEOUT_S: f64 = 10.0;

impl Checker<'_> {
    /// `[team]` for the validated `uavs` (`None` where they did not validate); `search` is
    /// the validated `[predictor]`'s search (`Some(None)` without `[predictor]`, `None` where
    /// it did not validate).
    pub(super) fn team(
        &mut self,
        t: TeamFile,
        p: &KeyPath,
        uavs: Option<&[UavConfig]>,
        sim: Option<&SimSettings>,
        with_obstacles: bool,
        search: Option<Option<Search>>,
    ) -> Option<TeamSettings> {
        let mut ok = true;
        if with_obstacles {
            self.problem(
                p,
                "cannot be combined with [[obstacles]] yet: the give-way rule would override \
                 the obstacle guard's verified escape; remove one of them",
            );
            ok = false;
        }
        let coordination = self.keyed_or(
            t.coordination.as_deref(),
            &p.key("coordination"),
            Coordination::Phase,
        );
        let neighbours = self.keyed_or(
            t.neighbours.as_deref(),
            &p.key("neighbours"),
            Neighbours::Ring,
        );
        let destinations = self.destinations(t.destinations.as_deref(), p, search);
        let min_sep = self.num_or(
            t.min_separation_m,
            &p.key("min_separation_m"),
            Rule::NonNegative,
            10.0,
        );
        let phase_gain = self.num_or(
            t.phase_gain_1_s,
            &p.key("phase_gain_1_s"),
            Rule::Within(0.0, 10.0),
            TeamSettings::DEFAULT_PHASE_GAIN_1_S,
        );
        let dcf_gain = self.num_or(
            t.dcf_gain_m_rad,
            &p.key("dcf_gain_m_rad"),
            Rule::Within(0.0, 1000.0),
            TeamSettings::DEFAULT_DCF_GAIN_M_RAD,
        );
        let period = self.num_or(
            t.message_period_s,
            &p.key("message_period_s"),
            Rule::Positive,
            DEFAULT_MESSAGE_PERIOD_S,
        );
        let latency = self.num_or(t.latency_s, &p.key("latency_s"), Rule::NonNegative, 0.0);
        let loss = self.num_or(
            t.loss_probability,
            &p.key("loss_probability"),
            Rule::Within(0.0, 1.0),
            0.0,
        );
        let timeout = self.num_or(
            t.timeout_s,
            &p.key("timeout_s"),
            Rule::Positive,
            DEFAULT_TIMEOUT_S,
        );
        if let (Some(period), Some(latency), Some(timeout)) = (period, latency, timeout) {
            // A member hears a neighbour at most every max(period, dt) and latency late.
            let every = period.max(sim.map_or(0.0, |s| s.dt_s));
            if timeout <= latency + every {
                self.problem(
                    &p.key("timeout_s"),
                    format!(
                        "must be longer than latency_s + the time between two messages \
                         ({} s), or every neighbour is dropped; got {}",
                        show(latency + every),
                        show(timeout)
                    ),
                );
                ok = false;
            }
        }
        let spacing = self.spacing(t.phase_offsets_deg, &p.key("phase_offsets_deg"), uavs);
        if let Some(uavs) = uavs {
            ok &= self.team_members(uavs, p, min_sep);
        }
        let out = TeamSettings {
            spacing: spacing?,
            coordination: coordination?,
            neighbours: neighbours?,
            destinations: destinations?,
            min_separation_m: min_sep?,
            phase_gain_1_s: phase_gain?,
            dcf_gain_m_rad: dcf_gain?,
            link: LinkSettings {
                message_period_s: period?,
                latency_s: latency?,
                loss_probability: loss?,
                timeout_s: timeout?,
            },
        };
        ok.then_some(out)
    }

    /// `destinations`: `joint` needs the horizon search (the default where it runs), `own`
    /// applies anywhere (the default elsewhere).
    fn destinations(
        &mut self,
        key: Option<&str>,
        p: &KeyPath,
        search: Option<Option<Search>>,
    ) -> Option<Destinations> {
        let path = p.key("destinations");
        let horizon = search.map(|s| s == Some(Search::Horizon));
        let default = match horizon {
            Some(true) => Destinations::Joint,
            _ => Destinations::Own,
        };
        let d = self.keyed_or(key, &path, default)?;
        if d == Destinations::Joint && horizon == Some(false) {
            self.problem(
                &path,
                "\"joint\" needs [predictor] with search = \"horizon\" (the members share \
                 their planned pursuits); use \"own\" or change the search",
            );
            return None;
        }
        Some(d)
    }

    /// `phase_offsets_deg`: one per UAV, the first 0, increasing, below 360.
    fn spacing(
        &mut self,
        offsets: Option<Vec<f64>>,
        key: &KeyPath,
        uavs: Option<&[UavConfig]>,
    ) -> Option<Spacing> {
        let Some(offsets) = offsets else {
            return Some(Spacing::Even);
        };
        let n = uavs.map(<[UavConfig]>::len);
        if let Some(n) = n
            && offsets.len() != n
        {
            self.problem(
                key,
                format!("must give one offset per UAV ({n}), got {}", offsets.len()),
            );
            return None;
        }
        let mut prev: Option<f64> = None;
        for (i, &o) in offsets.iter().enumerate() {
            let k = key.index(i);
            let o = self.check(o, &k, Rule::Within(0.0, 360.0))?;
            if i == 0 && o != 0.0 {
                self.problem(
                    &k,
                    format!("the first UAV's offset must be 0, got {}", show(o)),
                );
                return None;
            }
            if prev.is_some_and(|p| o <= p) || (i > 0 && o >= 360.0) {
                self.problem(
                    &k,
                    format!(
                        "offsets must increase and stay below 360 (each UAV trails the one \
                         before it), got {} after {}",
                        show(o),
                        show(prev.unwrap_or(0.0))
                    ),
                );
                return None;
            }
            prev = Some(o);
        }
        Some(Spacing::Offsets(
            offsets.iter().map(|o| o.to_radians()).collect(),
        ))
    }

    /// The UAVs as a team: two or more, one orbit direction, starts apart by the
    /// separation.
    fn team_members(&mut self, uavs: &[UavConfig], p: &KeyPath, min_sep: Option<f64>) -> bool {
        if uavs.len() < 2 {
            self.problem(
                p,
                format!(
                    "a team needs at least 2 UAVs in [[uavs]], got {}; remove [team] or add UAVs",
                    uavs.len()
                ),
            );
            return false;
        }
        let uavs_key = KeyPath::root().key("uavs");
        let mut ok = true;
        if let Some(i) = uavs.iter().position(|u| u.direction != uavs[0].direction) {
            self.problem(
                &uavs_key.index(i).key("direction"),
                "every UAV of a team must orbit in the same direction as the first",
            );
            ok = false;
        }
        if let Some(sep) = min_sep {
            'pairs: for j in 1..uavs.len() {
                for i in 0..j {
                    let d = (uavs[i].start.pos - uavs[j].start.pos).length();
                    if d < sep {
                        self.problem(
                            &uavs_key.index(j).key("position_m"),
                            format!(
                                "starts {d:.2} m from {:?}, closer than team.min_separation_m \
                                 = {} m",
                                uavs[i].name,
                                show(sep)
                            ),
                        );
                        ok = false;
                        break 'pairs;
                    }
                }
            }
        }
        ok
    }

    /// `uavs[].lost_at_s` given without `[team]`.
    pub(super) fn lost_without_team(&mut self, uavs: &[UavConfig]) {
        for (i, u) in uavs.iter().enumerate() {
            if u.lost_at_s.is_some() {
                self.problem(
                    &KeyPath::root().key("uavs").index(i).key("lost_at_s"),
                    "applies only with [team]; add a [team] table or remove this key",
                );
            }
        }
    }
}
