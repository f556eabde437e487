//! Trajectory samples and their CSV form (`trajectory.csv`).

use std::fmt::Write as _;

use glam::DVec2;
use standoff_guidance::GuidanceMode;

use crate::RunResult;

/// A UAV's particle tracking at one sample (scenarios with `[predictor]`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct TrackSample {
    /// The estimate after this sample's update (m): the particles' weighted mean with the
    /// `one-cycle` search; with the `horizon` search the point of the tracked (or heaviest)
    /// mode of the cloud, a particle's position.
    pub estimate_pos: DVec2,
    /// The estimate's velocity: the weighted mean particle velocity, or the mode's (m/s).
    pub estimate_vel: DVec2,
    /// Weighted RMS distance of the particles (of the mode's, with the horizon search) from
    /// their mean (m).
    pub spread_m: f64,
    /// With the horizon search: the share of the weight in the estimate's mode and the
    /// number of modes holding at least 5 % of the weight (`None` with `one-cycle`).
    pub modes: Option<(f64, usize)>,
    /// The destination of the last planning cycle (m), if one was chosen yet.
    pub destination: Option<DVec2>,
    /// The estimate is out of view and the UAV flies to the destination.
    pub searching: bool,
}

/// A team member at one sample (scenarios with `[team]`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct TeamSample {
    /// Phase about the true target in the direction of flight (deg, in (-180, 180]).
    pub phase_deg: f64,
    /// Radius of the circle the UAV's coordination asked it to fly (m).
    pub circle_m: f64,
    /// Still flying (false from its `lost_at_s` on; the sample then repeats its last one).
    pub alive: bool,
}

/// One UAV at one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct UavSample {
    /// Position (m).
    pub pos: DVec2,
    /// Heading (rad, CCW from east, in (-pi, pi]).
    pub heading_rad: f64,
    /// Airspeed (m/s).
    pub speed_m_s: f64,
    /// Distance to the true target (m).
    pub range_m: f64,
    /// The target is inside the field-of-view radius.
    pub in_fov: bool,
    /// The sensor detected the target (inside the field of view and drawn with the detection
    /// probability).
    pub detected: bool,
    /// Heading the guidance law commanded at this sample (rad); the UAV turns toward it
    /// during the next step.
    pub cmd_heading_rad: f64,
    /// Airspeed the guidance law commanded (m/s).
    pub cmd_speed_m_s: f64,
    /// The law could hold its field direction (the wind triangle had a solution).
    pub feasible: bool,
    /// The point the UAV steers by: the true target, the particle estimate it orbits, or
    /// the destination it flies to.
    pub reference_pos: DVec2,
    /// Particle tracking, for scenarios with a predictor.
    pub track: Option<TrackSample>,
    /// The UAV follows a planned path around obstacles instead of its law.
    pub avoiding: bool,
    /// What the law reported doing ([`GuidanceMode::Nominal`] for the paper's laws).
    pub mode: GuidanceMode,
    /// With `[team]`: the phase, the circle flown, alive.
    pub team: Option<TeamSample>,
}

/// One sample of a run: the time, the target and every UAV (a view into a [`Trajectory`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Sample<'a> {
    /// Time `t = k * dt_s` (s).
    pub t_s: f64,
    /// True target position (m).
    pub target_pos: DVec2,
    /// True target velocity (m/s).
    pub target_vel: DVec2,
    /// The UAVs, in scenario order.
    pub uavs: &'a [UavSample],
}

/// The time and the target of one kept sample.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Head {
    t_s: f64,
    target_pos: DVec2,
    target_vel: DVec2,
}

/// The kept samples of a run, in time order.
///
/// Stored in two columns allocated once for the whole run: the time and target of each
/// sample, and the UAV samples of all samples one after the other (sample-major, every
/// sample holding the same number of UAVs). [`Trajectory::get`], [`Trajectory::iter`] and
/// friends give [`Sample`] views; [`Trajectory::uav`] gives one UAV's samples.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory {
    heads: Vec<Head>,
    uavs: Vec<UavSample>,
    uav_count: usize,
}

impl Trajectory {
    /// An empty trajectory with room for `samples` samples of `uav_count` UAVs each.
    pub(crate) fn with_capacity(samples: usize, uav_count: usize) -> Self {
        Self {
            heads: Vec::with_capacity(samples),
            uavs: Vec::with_capacity(samples.saturating_mul(uav_count)),
            uav_count,
        }
    }

    /// Appends the next UAV of the sample being recorded (UAVs in scenario order, then
    /// [`Self::push_sample`] closes the sample).
    pub(crate) fn push_uav(&mut self, uav: UavSample) {
        self.uavs.push(uav);
    }

    /// Closes the sample being recorded, whose UAVs were appended by [`Self::push_uav`].
    pub(crate) fn push_sample(&mut self, t_s: f64, target_pos: DVec2, target_vel: DVec2) {
        self.heads.push(Head {
            t_s,
            target_pos,
            target_vel,
        });
        debug_assert_eq!(self.uavs.len(), self.heads.len() * self.uav_count);
    }

    /// Number of kept samples.
    pub fn len(&self) -> usize {
        self.heads.len()
    }

    /// No sample kept (a run always keeps at least its first and last sample).
    pub fn is_empty(&self) -> bool {
        self.heads.is_empty()
    }

    /// Number of UAVs in every sample.
    pub fn uav_count(&self) -> usize {
        self.uav_count
    }

    /// Sample `i` (`None` past the end).
    pub fn get(&self, i: usize) -> Option<Sample<'_>> {
        let h = self.heads.get(i)?;
        let n = self.uav_count;
        Some(Sample {
            t_s: h.t_s,
            target_pos: h.target_pos,
            target_vel: h.target_vel,
            uavs: &self.uavs[i * n..(i + 1) * n],
        })
    }

    /// The first sample.
    pub fn first(&self) -> Option<Sample<'_>> {
        self.get(0)
    }

    /// The last sample.
    pub fn last(&self) -> Option<Sample<'_>> {
        self.len().checked_sub(1).and_then(|i| self.get(i))
    }

    /// The samples in time order.
    pub fn iter(&self) -> SampleIter<'_> {
        SampleIter {
            trajectory: self,
            range: 0..self.len(),
        }
    }

    /// UAV `i`'s samples in time order (empty if there is no UAV `i`).
    pub fn uav(&self, i: usize) -> impl ExactSizeIterator<Item = &UavSample> + '_ {
        let (n, len) = (
            self.uav_count,
            if i < self.uav_count { self.len() } else { 0 },
        );
        (0..len).map(move |k| &self.uavs[k * n + i])
    }
}

/// Iterator over the samples of a [`Trajectory`], from [`Trajectory::iter`].
#[derive(Debug, Clone)]
pub struct SampleIter<'a> {
    trajectory: &'a Trajectory,
    range: std::ops::Range<usize>,
}

impl<'a> Iterator for SampleIter<'a> {
    type Item = Sample<'a>;

    fn next(&mut self) -> Option<Sample<'a>> {
        self.range.next().and_then(|i| self.trajectory.get(i))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        self.range.size_hint()
    }

    fn nth(&mut self, n: usize) -> Option<Sample<'a>> {
        self.range.nth(n).and_then(|i| self.trajectory.get(i))
    }
}

impl DoubleEndedIterator for SampleIter<'_> {
    fn next_back(&mut self) -> Option<Self::Item> {
        self.range.next_back().and_then(|i| self.trajectory.get(i))
    }
}

impl ExactSizeIterator for SampleIter<'_> {}

impl std::iter::FusedIterator for SampleIter<'_> {}

impl<'a> IntoIterator for &'a Trajectory {
    type Item = Sample<'a>;
    type IntoIter = SampleIter<'a>;

    fn into_iter(self) -> SampleIter<'a> {
        self.iter()
    }
}

/// Fixed-point rendering with 6 decimals; an empty field for a non-finite value; values that
/// round to zero print as `0.000000` (never `-0.000000`).
fn num(out: &mut String, v: f64) {
    if v.is_finite() {
        let v = if v.abs() < 5e-7 { 0.0 } else { v };
        let _ = write!(out, "{v:.6}");
    }
}

/// The trajectory as CSV: a header, then one row per kept sample.
///
/// Columns: `t_s, target_x_m, target_y_m, target_vx_m_s, target_vy_m_s`, then for each UAV
/// `i` (scenario order, 0-based) `uav{i}_x_m, uav{i}_y_m, uav{i}_heading_deg,
/// uav{i}_speed_m_s, uav{i}_range_m, uav{i}_in_fov, uav{i}_detected,
/// uav{i}_cmd_heading_deg, uav{i}_feasible, uav{i}_ref_x_m, uav{i}_ref_y_m`; with a
/// predictor also `uav{i}_est_x_m, uav{i}_est_y_m, uav{i}_est_spread_m, uav{i}_dest_x_m,
/// uav{i}_dest_y_m, uav{i}_searching` (the destination fields are empty before the first
/// plan), and with the horizon search `uav{i}_est_weight, uav{i}_modes` (the weight share
/// of the estimate's mode, the number of modes holding at least 5 % of the weight); with
/// obstacles also `uav{i}_avoiding`; when a UAV flies `tlvfg-plus` also
/// `uav{i}_mode` (`nominal`, `radius-adapted`, `turn-limited`, `station-keeping`, `minimum-drift`). Numbers have 6 decimals, flags are
/// `0`/`1`, line ends are `\n`. Deterministic: the same result gives the same bytes.
pub fn trajectory_csv(result: &RunResult) -> String {
    let n_uavs = result.trajectory.first().map_or(0, |s| s.uavs.len());
    let tracked = result
        .trajectory
        .first()
        .is_some_and(|s| s.uavs.iter().any(|u| u.track.is_some()));
    let cloud_modes = result.trajectory.first().is_some_and(|s| {
        s.uavs
            .iter()
            .any(|u| u.track.is_some_and(|t| t.modes.is_some()))
    });
    let obstacles = !result.plot.obstacles.is_empty();
    let modes = result.summary.uavs.iter().any(|u| u.law == "tlvfg-plus");
    let team = result.summary.team.is_some();
    let mut out = String::with_capacity(64 + result.trajectory.len() * (48 + 110 * n_uavs));
    out.push_str("t_s,target_x_m,target_y_m,target_vx_m_s,target_vy_m_s");
    for i in 0..n_uavs {
        for col in [
            "x_m",
            "y_m",
            "heading_deg",
            "speed_m_s",
            "range_m",
            "in_fov",
            "detected",
            "cmd_heading_deg",
            "feasible",
            "ref_x_m",
            "ref_y_m",
        ] {
            let _ = write!(out, ",uav{i}_{col}");
        }
        if tracked {
            for col in [
                "est_x_m",
                "est_y_m",
                "est_spread_m",
                "dest_x_m",
                "dest_y_m",
                "searching",
            ] {
                let _ = write!(out, ",uav{i}_{col}");
            }
        }
        if cloud_modes {
            let _ = write!(out, ",uav{i}_est_weight,uav{i}_modes");
        }
        if obstacles {
            let _ = write!(out, ",uav{i}_avoiding");
        }
        if modes {
            let _ = write!(out, ",uav{i}_mode");
        }
        if team {
            let _ = write!(out, ",uav{i}_phase_deg,uav{i}_circle_m,uav{i}_alive");
        }
    }
    out.push('\n');
    for s in &result.trajectory {
        num(&mut out, s.t_s);
        for v in [
            s.target_pos.x,
            s.target_pos.y,
            s.target_vel.x,
            s.target_vel.y,
        ] {
            out.push(',');
            num(&mut out, v);
        }
        for u in s.uavs.iter().take(n_uavs) {
            for v in [
                u.pos.x,
                u.pos.y,
                u.heading_rad.to_degrees(),
                u.speed_m_s,
                u.range_m,
            ] {
                out.push(',');
                num(&mut out, v);
            }
            out.push_str(if u.in_fov { ",1" } else { ",0" });
            out.push_str(if u.detected { ",1" } else { ",0" });
            out.push(',');
            num(&mut out, u.cmd_heading_rad.to_degrees());
            out.push_str(if u.feasible { ",1" } else { ",0" });
            for v in [u.reference_pos.x, u.reference_pos.y] {
                out.push(',');
                num(&mut out, v);
            }
            if tracked {
                let t = u.track;
                let dest = t.and_then(|t| t.destination);
                for v in [
                    t.map(|t| t.estimate_pos.x),
                    t.map(|t| t.estimate_pos.y),
                    t.map(|t| t.spread_m),
                    dest.map(|d| d.x),
                    dest.map(|d| d.y),
                ] {
                    out.push(',');
                    num(&mut out, v.unwrap_or(f64::NAN));
                }
                out.push_str(if t.is_some_and(|t| t.searching) {
                    ",1"
                } else {
                    ",0"
                });
            }
            if cloud_modes {
                let m = u.track.and_then(|t| t.modes);
                out.push(',');
                num(&mut out, m.map_or(f64::NAN, |m| m.0));
                let _ = write!(out, ",{}", m.map_or(0, |m| m.1));
            }
            if obstacles {
                out.push_str(if u.avoiding { ",1" } else { ",0" });
            }
            if modes {
                out.push(',');
                out.push_str(crate::mode_key(u.mode));
            }
            if team {
                let ts = u.team;
                for v in [ts.map(|t| t.phase_deg), ts.map(|t| t.circle_m)] {
                    out.push(',');
                    num(&mut out, v.unwrap_or(f64::NAN));
                }
                out.push_str(if ts.is_some_and(|t| t.alive) {
                    ",1"
                } else {
                    ",0"
                });
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_format_is_fixed_and_drops_non_finite() {
        let mut s = String::new();
        num(&mut s, -0.0);
        s.push('|');
        num(&mut s, f64::NAN);
        s.push('|');
        num(&mut s, 1.0 / 3.0);
        s.push('|');
        num(&mut s, -1e-9);
        assert_eq!(s, "0.000000||0.333333|0.000000");
    }

    fn uav_at(x: f64) -> UavSample {
        UavSample {
            pos: DVec2::new(x, -x),
            heading_rad: 0.0,
            speed_m_s: 14.0,
            range_m: x,
            in_fov: false,
            detected: false,
            cmd_heading_rad: 0.0,
            cmd_speed_m_s: 14.0,
            feasible: true,
            reference_pos: DVec2::ZERO,
            track: None,
            avoiding: false,
            mode: GuidanceMode::Nominal,
            team: None,
        }
    }

    #[test]
    fn samples_are_views_into_the_columns() {
        let mut t = Trajectory::with_capacity(3, 2);
        for k in 0..3 {
            let k = f64::from(k);
            t.push_uav(uav_at(10.0 * k));
            t.push_uav(uav_at(10.0 * k + 1.0));
            t.push_sample(k, DVec2::splat(k), DVec2::X);
        }
        assert_eq!((t.len(), t.uav_count(), t.is_empty()), (3, 2, false));
        let s = t.get(1).unwrap();
        assert_eq!(
            (s.t_s, s.target_pos, s.target_vel),
            (1.0, DVec2::ONE, DVec2::X)
        );
        assert_eq!(s.uavs, &[uav_at(10.0), uav_at(11.0)]);
        assert_eq!(t.first().unwrap().uavs[1], uav_at(1.0));
        assert_eq!(t.last().unwrap().t_s, 2.0);
        assert!(t.get(3).is_none());
        let times: Vec<f64> = t.iter().rev().map(|s| s.t_s).collect();
        assert_eq!(times, [2.0, 1.0, 0.0]);
        assert_eq!(t.iter().len(), 3);
        assert_eq!((&t).into_iter().nth(2), t.get(2));
        let second: Vec<f64> = t.uav(1).map(|u| u.range_m).collect();
        assert_eq!(second, [1.0, 11.0, 21.0]);
        assert_eq!(t.uav(2).len(), 0);
        assert!(Trajectory::default().last().is_none());
    }
}
