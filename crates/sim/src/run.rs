//! The fixed-increment time loop (`docs/ARCHITECTURE.md`, "The time loop").
//!
//! At each sample `k = 0..=steps` (`t_k = k * dt_s`): the target's true state is read; for
//! each UAV (independently) the sensor looks (target inside the field-of-view radius, then
//! detected with the detection probability); with a predictor, the particles are predicted
//! and updated with that look and, every planning cycle, the destination is chosen (see
//! the tracking rules below); the guidance law computes the command from the position
//! relative to its reference, the reference's velocity and the wind (eq. 9-10); the metrics
//! take the sample, and, unless `k` is the last sample, the UAV takes the turn-limited
//! heading-then-move step ([`UavState::step`](standoff_guidance::UavState::step)). Then
//! the target advances by `dt_s`.
//!
//! With obstacles, every planning cycle each UAV plans around the ones known by then and
//! follows the plan instead of its law when the way to its goal, or the orbit just ahead,
//! is blocked (the rules are in `docs/scenario-format.md`, section `[avoidance]`). Then,
//! every sample, the obstacle guard keeps the command only if a verified escape from the
//! known obstacles remains after its step, and flies its escape otherwise: every flown
//! segment keeps 1 m from every known obstacle while it holds one (`docs/obstacles.md`);
//! when it does not, the UAV gets [`Flag::ObstacleUnavoidable`] and a warning. The
//! clearance of every flown segment enters `min_obstacle_clearance_m`.
//!
//! Without a predictor the reference is the true target (position and velocity). With
//! one, while the particle estimate is inside the field of view and the cloud is
//! concentrated, the law orbits the estimate (with its mean velocity) at the nominal speed;
//! otherwise the UAV flies straight to the destination of the last planning cycle at its maximum
//! speed (the reachable point whose field of view holds the most particle weight at the
//! end of the cycle: eq. 19, ties by eq. 20).
//!
//! Random streams: the target draws from `Pcg64` seeded with `seed`; UAV `i`'s sensor and
//! predictor from its own stream (`Pcg64::new(seed, 2 i + 1)`), so adding a UAV or changing
//! a detection probability does not change the target's motion.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_guidance::{GuidanceCommand, GuidanceInput, GuidanceLaw, UavLimits, follow_course};

use crate::RunResult;
use crate::avoid::{Aim, Avoider};
use crate::conditions::ConditionsRun;
use crate::guard::{Guard, Unguarded};
use crate::law::Law;
use crate::metrics::MetricsAcc;
use crate::plot::{ObstacleOutline, PlotData, UavPath};
use crate::record::Recorder;
use crate::scenario::{Flag, LawKind, Scenario, UavConfig};
use crate::summary::{Summary, UavSummary};
use crate::team::link::Look;
use crate::team::phase::{Shape, Situation, phase_rad, phase_rate_rad_s};
use crate::team::plans::SharedPlan;
use crate::team::{Own, TeamRun};
use crate::tracking::{Steer, Tracker};
use crate::trajectory::{TeamSample, TrackSample, Trajectory, UavSample};
use standoff_predict::Observation;

/// One UAV during a run.
struct UavRun<'a> {
    cfg: &'a UavConfig,
    law: Law,
    state: standoff_guidance::UavState,
    rng: Pcg64,
    acc: MetricsAcc,
    /// Guidance modes seen (tlvfg-plus reports its fallbacks, see its summary sentence).
    modes: crate::modes::ModeTally,
    tracker: Option<Tracker>,
    avoider: Option<Avoider>,
    /// With obstacles: the guard that keeps a verified escape (see [`crate::guard`]).
    guard: Option<Guard>,
    /// Smallest clearance of a flown segment (m) and the time its segment started.
    worst_clearance: Option<(f64, f64)>,
    /// With `[conditions]`: the UAV's roll state, gusts, wind estimate and target sensor.
    cond: Option<ConditionsRun>,
    /// This sample's decisions, between the passes of the loop.
    now: Decision,
    /// The last sample recorded (a lost team member keeps reporting it).
    last: Option<UavSample>,
    /// With joint destinations: the views it planned at its last planning cycle.
    plan: Option<SharedPlan>,
}

/// What a UAV decided at the current sample, from sensing to its command.
#[derive(Debug, Clone, Copy)]
struct Decision {
    steer: Steer,
    detected: bool,
    track: Option<TrackSample>,
    range_m: f64,
    /// The point and velocity its phase is measured about (its orbit's reference, or its
    /// estimate while it searches).
    team_ref: (DVec2, DVec2),
    /// The wind its law is given.
    law_wind: DVec2,
    /// With a predictor: its look, for its teammates.
    look: Option<Look>,
    /// What the team's coordination asked.
    shape: Option<Shape>,
    cmd: GuidanceCommand,
    reference_pos: DVec2,
    avoiding: bool,
}

impl Default for Decision {
    fn default() -> Self {
        Self {
            steer: Steer::FlyTo(DVec2::ZERO),
            detected: false,
            track: None,
            range_m: 0.0,
            team_ref: (DVec2::ZERO, DVec2::ZERO),
            law_wind: DVec2::ZERO,
            look: None,
            shape: None,
            cmd: GuidanceCommand::new(0.0, 0.0),
            reference_pos: DVec2::ZERO,
            avoiding: false,
        }
    }
}

/// Runs `scenario` to the end and returns its summary, trajectory and plot data.
///
/// Deterministic: the same scenario (and seed) gives the same result, bit for bit. Never
/// panics and never produces NaN in the summary (non-finite metrics are `None`).
///
/// ```
/// use std::path::Path;
/// let text = r#"
/// [sim]
/// dt_s = 1.0
/// duration_s = 200.0
/// [[uavs]]
/// law = "tlvfg"
/// position_m = [100.0, 100.0]
/// relative_heading_deg = 0.0
/// speed_m_s = 14.0
/// turn_rate_max_deg_s = 30.0
/// standoff_radius_m = 30.0
/// [target]
/// model = "stationary"
/// position_m = [0.0, 0.0]
/// "#;
/// let scenario = standoff_sim::parse_scenario(text, Path::new("doc.toml")).unwrap();
/// let result = standoff_sim::run(&scenario);
/// assert_eq!(result.trajectory.len(), 201);
/// let m = result.summary.metrics.as_ref().unwrap();
/// assert!(m.asb_m.unwrap() < 1.0); // T+LVFG holds the 30 m circle closely
/// ```
pub fn run(scenario: &Scenario) -> RunResult {
    run_with_progress(scenario, &mut |_| {})
}

/// [`run`], calling `on_step(k)` after each step `k` (from 1 to `sim.steps`), e.g. for a
/// progress bar. The result is the same as [`run`]'s.
pub fn run_with_progress(scenario: &Scenario, on_step: &mut dyn FnMut(u64)) -> RunResult {
    run_loop(scenario, on_step, None)
}

/// The loop of [`run_with_progress`], feeding `recorder` (if any) at each kept sample.
pub(crate) fn run_loop(
    scenario: &Scenario,
    on_step: &mut dyn FnMut(u64),
    mut recorder: Option<&mut Recorder>,
) -> RunResult {
    let sim = &scenario.sim;
    let dt_s = sim.dt_s;
    let wind_vel = scenario.wind_vel;
    let mut target_rng = Pcg64::seed_from_u64(sim.seed);
    let mut target = scenario.target.model.start(&mut target_rng);
    let initial = target.state();
    let mut uavs: Vec<UavRun<'_>> = Vec::with_capacity(scenario.uavs.len());
    for (i, cfg) in scenario.uavs.iter().enumerate() {
        let mut rng = Pcg64::new(u128::from(sim.seed), 2 * i as u128 + 1);
        let tracker = scenario
            .predictor
            .as_ref()
            .map(|p| Tracker::new(p, i, initial, sim, &mut rng));
        uavs.push(UavRun {
            cfg,
            // tlvfg-plus's (P16), never worse than T+LVFG at the speed the paper's laws
            // are given; not about a particle-filter estimate (a target on roads breaks
            // the plan's constant-velocity model) nor in a team (its phase law sets the
            // airspeed).
            law: if scenario.predictor.is_none() && scenario.team().is_none() {
                Law::new(cfg, cfg.standoff_radius_m).with_cruise_speed(cfg.start.speed_m_s)
            } else {
                Law::new(cfg, cfg.standoff_radius_m)
            },
            state: cfg.start,
            rng,
            modes: Default::default(),
            acc: MetricsAcc::new(
                cfg.standoff_radius_m,
                scenario.metrics.orbit_tolerance_m,
                scenario.metrics.steady_state_from_s,
                cfg.fov_radius_m,
            ),
            tracker,
            avoider: scenario.obstacles.as_ref().map(|o| {
                let cycle_s = sim.planning_every_steps as f64 * dt_s;
                Avoider::new(
                    o.margin_for(cfg, dt_s, wind_vel.length()),
                    cfg.limits.speed_max_m_s * cycle_s,
                )
            }),
            guard: scenario
                .obstacles
                .as_ref()
                .map(|_| Guard::new(cfg.limits, wind_vel, dt_s)),
            worst_clearance: None,
            cond: scenario
                .conditions
                .as_ref()
                .map(|c| ConditionsRun::new(c, sim.seed, i, initial.pos)),
            now: Decision::default(),
            last: None,
            plan: None,
        });
    }
    let mut team = scenario.team.as_ref().map(|t| {
        TeamRun::new(t, &scenario.uavs, sim.seed)
            .with_steady_state_from(scenario.metrics.steady_state_from_s)
    });
    let mut cmds: Vec<GuidanceCommand> = Vec::with_capacity(uavs.len());
    let mut before: Vec<DVec2> = Vec::with_capacity(uavs.len());
    let mut true_phases: Vec<f64> = Vec::with_capacity(uavs.len());
    let every = sim.record_every_steps.max(1);
    let kept = sim.kept_samples();
    // Both columns are allocated here, once: recording a sample allocates nothing.
    let mut trajectory = Trajectory::with_capacity(usize::try_from(kept).unwrap_or(0), uavs.len());
    for k in 0..=sim.steps {
        let t_s = k as f64 * dt_s;
        let truth = target.state();
        let record = k % every == 0 || k == sim.steps;
        let plan_now = k % sim.planning_every_steps.max(1) == 0;
        // Sensing and steering (with joint destinations, planning after the teammates
        // before it, as their reports told).
        for (i, u) in uavs.iter_mut().enumerate() {
            if flying(u.cfg, t_s) {
                let ahead = u.tracker.as_ref().and_then(Tracker::look_ahead);
                let views = match (team.as_mut(), ahead) {
                    (Some(team), Some((steps, step_s))) if plan_now => {
                        team.teammate_views(i, t_s, steps, step_s)
                    }
                    _ => Vec::new(),
                };
                sense(u, scenario, (k, t_s), plan_now, truth, &views);
            }
        }
        // The team's link and coordination.
        if let Some(team) = team.as_mut() {
            let sign = scenario.uavs[0].direction.sign();
            let own = uavs.iter().map(|u| {
                flying(u.cfg, t_s).then(|| {
                    let (ref_pos, ref_vel) = u.now.team_ref;
                    let rel_pos = u.state.pos - ref_pos;
                    let ground =
                        u.state.speed_m_s * DVec2::from_angle(u.state.heading_rad) + wind_vel;
                    Own {
                        look: u.now.look,
                        plan: u.plan,
                        rel_pos,
                        sign,
                        phase_rad: phase_rad(rel_pos, sign),
                        phase_rate_rad_s: phase_rate_rad_s(rel_pos, ground - ref_vel, sign),
                        pos: u.state.pos,
                    }
                })
            });
            team.exchange(t_s, own);
            // Teammates' looks that arrived update this UAV's particles.
            for (i, look) in team.take_looks() {
                let u = &mut uavs[i];
                if let Some(tracker) = u.tracker.as_mut() {
                    let observation = look.seen.map_or(Observation::Miss, Observation::Detection);
                    tracker.shared_look(dt_s, look.from, &observation, &mut u.rng);
                }
            }
            for (i, u) in uavs.iter_mut().enumerate() {
                u.now.shape = None;
                if let (true, Steer::Orbit { pos, vel }) = (team.alive(i, t_s), u.now.steer) {
                    let situation = Situation {
                        rel_pos: u.state.pos - pos,
                        a: vel - u.now.law_wind,
                        course: u.law.field(u.state.pos - pos),
                        sign,
                        radius_m: u.cfg.standoff_radius_m,
                        v_nom_m_s: u.cfg.start.speed_m_s,
                        limits: u.cfg.limits,
                        dt_s,
                    };
                    u.now.shape = team.shape(i, t_s, &situation);
                }
            }
        }
        // Commands.
        for u in uavs.iter_mut() {
            if flying(u.cfg, t_s) {
                command(u, scenario, t_s, plan_now, dt_s);
            }
        }
        // Separation: later members give way to earlier ones.
        let mut gave_way = 0;
        if let Some(team) = team.as_mut() {
            cmds.clear();
            cmds.extend(uavs.iter().map(|u| u.now.cmd));
            gave_way = team.separate(
                t_s,
                uavs.iter().map(|u| (u.state, u.cfg.limits)),
                &mut cmds,
                wind_vel,
                dt_s,
            );
            for (u, c) in uavs.iter_mut().zip(&cmds) {
                u.now.cmd = *c;
            }
        }
        // Metrics, record, step.
        let mut in_view = 0;
        before.clear();
        true_phases.clear();
        for (i, u) in uavs.iter_mut().enumerate() {
            before.push(u.state.pos);
            if let Some(team) = team.as_ref() {
                let sign = u.cfg.direction.sign();
                true_phases.push(team.phase_rad(i, u.state.pos - truth.pos, sign));
                if !team.alive(i, t_s) {
                    if record {
                        let mut last = u.last.unwrap_or_else(|| frozen(u));
                        if let Some(ts) = last.team.as_mut() {
                            ts.alive = false;
                        }
                        trajectory.push_uav(last);
                        if let Some(r) = recorder.as_deref_mut() {
                            r.uav(None, None);
                        }
                    }
                    continue;
                }
            }
            let d = u.now;
            let cmd = d.cmd;
            let in_fov = u.acc.sample(t_s, d.range_m, cmd.feasible);
            in_view += usize::from(in_fov);
            u.modes.record(cmd.mode);
            if record {
                let sample = UavSample {
                    pos: u.state.pos,
                    heading_rad: u.state.heading_rad,
                    speed_m_s: u.state.speed_m_s,
                    range_m: d.range_m,
                    in_fov,
                    detected: d.detected,
                    cmd_heading_rad: cmd.heading_rad,
                    cmd_speed_m_s: cmd.speed_m_s,
                    feasible: cmd.feasible,
                    reference_pos: d.reference_pos,
                    track: d.track,
                    avoiding: d.avoiding,
                    mode: cmd.mode,
                    team: team.as_ref().map(|_| TeamSample {
                        phase_deg: true_phases[i].to_degrees(),
                        circle_m: d.shape.map_or(u.cfg.standoff_radius_m, |s| s.radius_m),
                        alive: true,
                    }),
                };
                trajectory.push_uav(sample);
                u.last = Some(sample);
                if let Some(r) = recorder.as_deref_mut() {
                    r.uav(u.tracker.as_ref(), u.avoider.as_ref());
                }
            }
            if k < sim.steps {
                step(u, scenario, t_s, dt_s);
            }
        }
        if let Some(team) = team.as_mut() {
            team.measure(t_s, &true_phases, in_view, gave_way);
            if k < sim.steps {
                team.step_separation(t_s, &before, uavs.iter().map(|u| u.state.pos), dt_s);
            }
        }
        if record {
            trajectory.push_sample(t_s, truth.pos, truth.vel);
            if let Some(r) = recorder.as_deref_mut() {
                r.end_sample();
            }
        }
        if k < sim.steps {
            target.advance(dt_s, &mut target_rng);
            on_step(k + 1);
        }
    }
    let team_summary = team.as_ref().map(|t| t.finish(&scenario.uavs));
    finish(scenario, &uavs, trajectory, team_summary)
}

/// `cfg` still flies at `t_s` (not yet lost).
fn flying(cfg: &UavConfig, t_s: f64) -> bool {
    cfg.lost_at_s.is_none_or(|l| t_s < l)
}

/// A UAV's first sample when it is lost before its first record (a team member with
/// `lost_at_s = 0`): where it started.
fn frozen(u: &UavRun<'_>) -> UavSample {
    UavSample {
        pos: u.state.pos,
        heading_rad: u.state.heading_rad,
        speed_m_s: u.state.speed_m_s,
        range_m: 0.0,
        in_fov: false,
        detected: false,
        cmd_heading_rad: u.state.heading_rad,
        cmd_speed_m_s: u.state.speed_m_s,
        feasible: true,
        reference_pos: u.state.pos,
        track: None,
        avoiding: false,
        mode: Default::default(),
        team: Some(TeamSample {
            phase_deg: 0.0,
            circle_m: u.cfg.standoff_radius_m,
            alive: false,
        }),
    }
}

/// Sensing and steering of one UAV at sample `k` (time `t_s`): the look, the predictor's
/// update and plan (given the views its teammates before it plan), and where it steers
/// (into `u.now`).
fn sense(
    u: &mut UavRun<'_>,
    scenario: &Scenario,
    (k, t_s): (u64, f64),
    plan_now: bool,
    truth: standoff_targets::TargetState,
    teammates: &[standoff_predict::TeammateView<'_>],
) {
    let sim = &scenario.sim;
    let wind_vel = scenario.wind_vel;
    let range_m = (u.state.pos - truth.pos).length();
    let (steer, detected, track, team_ref) = match u.tracker.as_mut() {
        None => {
            let pd = u.cfg.detection_probability;
            let in_fov = range_m <= u.cfg.fov_radius_m;
            let detected = in_fov && (pd >= 1.0 || u.rng.random::<f64>() < pd);
            let (pos, vel) = match (u.cond.as_mut(), scenario.conditions.as_ref()) {
                (Some(r), Some(c)) => r.target(c, t_s, truth.pos, truth.vel),
                _ => (truth.pos, truth.vel),
            };
            (Steer::Orbit { pos, vel }, detected, None, (pos, vel))
        }
        Some(tracker) => {
            let observation = tracker.look(k, sim.dt_s, u.state.pos, truth.pos, &mut u.rng);
            let detected = matches!(observation, Observation::Detection(_));
            u.now.look = Some(Look {
                from: u.state.pos,
                seen: match observation {
                    Observation::Detection(p) => Some(p),
                    Observation::Miss => None,
                },
            });
            if plan_now {
                tracker.plan(&u.state, &u.cfg.limits, wind_vel, teammates, &mut u.rng);
                u.plan = tracker.shared_plan(t_s, u.state.pos);
            }
            let steer = tracker.steer(&u.state, &u.cfg.limits, wind_vel);
            let est = tracker.estimate();
            let searching = matches!(steer, Steer::FlyTo(_) | Steer::Chase(_));
            u.acc.tracked((est.mean - truth.pos).length(), searching);
            let track = TrackSample {
                estimate_pos: est.mean,
                estimate_vel: est.mean_vel,
                spread_m: est.spread_m,
                destination: tracker.destination(),
                searching,
                modes: tracker.mode_report(),
            };
            let team_ref = match steer {
                Steer::Orbit { pos, vel } => (pos, vel),
                _ => (est.mean, est.mean_vel),
            };
            (steer, detected, Some(track), team_ref)
        }
    };
    // The wind the law is given (the estimate, with [conditions]). L1 uses no wind
    // estimate, only the ground velocity (GPS's, the truth): it gets the true wind.
    u.now.law_wind = match (u.cond.as_mut(), scenario.conditions.as_ref()) {
        (Some(r), Some(c)) if u.cfg.law != LawKind::L1 => r.law_wind(c, wind_vel),
        _ => wind_vel,
    };
    u.now.steer = steer;
    u.now.detected = detected;
    u.now.track = track;
    u.now.range_m = range_m;
    u.now.team_ref = team_ref;
}

/// The command of one UAV (into `u.now`): its law (about the circle and at the airspeed
/// its team asks for, if any) or its obstacle plan, then the obstacle guard.
fn command(u: &mut UavRun<'_>, scenario: &Scenario, t_s: f64, plan_now: bool, dt_s: f64) {
    let wind_vel = scenario.wind_vel;
    let steer = u.now.steer;
    let law_wind = u.now.law_wind;
    let modulated;
    let law = match u.now.shape {
        Some(s) if s.radius_m != u.cfg.standoff_radius_m => {
            modulated = Law::new(u.cfg, s.radius_m);
            &modulated
        }
        _ => &u.law,
    };
    let airspeed = u.now.shape.and_then(|s| s.airspeed_m_s);
    let mut avoiding = false;
    let (cmd, reference_pos) = match (u.avoider.as_mut(), scenario.obstacles.as_ref()) {
        (Some(av), Some(obstacles)) => {
            if plan_now {
                av.replan(obstacles, t_s, u.state.pos, aim(steer, u.cfg));
            }
            match (av.course(u.state.pos), av.goal()) {
                (Some(dir), Some(goal)) => {
                    avoiding = true;
                    (follow_ground(dir, u.cfg, u.state, wind_vel, dt_s), goal)
                }
                _ => steered_command(law, steer, u.cfg, u.state, law_wind, dt_s, airspeed),
            }
        }
        _ => steered_command(law, steer, u.cfg, u.state, law_wind, dt_s, airspeed),
    };
    // Last: the guard keeps a verified escape from the no-fly zones, whatever the
    // command above.
    let cmd = match (u.guard.as_mut(), scenario.obstacles.as_ref()) {
        (Some(guard), Some(obstacles)) => {
            let (cmd, overridden) = guard.filter(&obstacles.field, t_s, u.state, cmd);
            avoiding |= overridden;
            cmd
        }
        _ => cmd,
    };
    u.now.cmd = cmd;
    u.now.reference_pos = reference_pos;
    u.now.avoiding = avoiding;
}

/// One step of one UAV with its command of this sample, and its clearance of the
/// obstacles.
fn step(u: &mut UavRun<'_>, scenario: &Scenario, t_s: f64, dt_s: f64) {
    let wind_vel = scenario.wind_vel;
    let cmd = u.now.cmd;
    let before = u.state.pos;
    match (u.cond.as_mut(), scenario.conditions.as_ref()) {
        (Some(r), Some(c)) => {
            r.step(c, &mut u.state, &cmd, &u.cfg.limits, wind_vel, dt_s);
        }
        _ => u.state.step(&cmd, &u.cfg.limits, wind_vel, dt_s),
    }
    u.acc.moved((u.state.pos - before).length());
    if let Some(obstacles) = scenario.obstacles.as_ref() {
        // Against the obstacles known when the segment starts.
        let c = obstacles
            .field
            .segment_clearance_m(before, u.state.pos, t_s);
        u.acc.clearance(c);
        if c.is_finite() && u.worst_clearance.is_none_or(|(w, _)| c < w) {
            u.worst_clearance = Some((c, t_s));
        }
    }
}

/// The command for a UAV with a predictor: its law about the estimate at the nominal speed,
/// or straight to the destination at the maximum speed. Returns the reference point too.
fn steered_command(
    law: &dyn GuidanceLaw,
    steer: Steer,
    cfg: &UavConfig,
    mut uav: standoff_guidance::UavState,
    wind_vel: DVec2,
    dt_s: f64,
    team_airspeed_m_s: Option<f64>,
) -> (GuidanceCommand, DVec2) {
    match steer {
        Steer::Orbit { pos, vel } => {
            // The paper's laws keep the speed they are given: give them the nominal one (a
            // fly-to may have sped the UAV up), or the one the team asks for. tlvfg-plus
            // and npfg schedule their own airspeed, which the team's replaces.
            if let Some(v) = team_airspeed_m_s {
                uav.speed_m_s = v;
            } else if !cfg.law.schedules_airspeed() {
                uav.speed_m_s = cfg.start.speed_m_s;
            }
            let input = GuidanceInput {
                rel_pos: uav.pos - pos,
                target_vel: vel,
                wind_vel,
                uav,
                limits: cfg.limits,
                dt_s,
            };
            let mut cmd = law.command(&input);
            if let Some(v) = team_airspeed_m_s {
                cmd.speed_m_s = v;
            }
            (cmd, pos)
        }
        Steer::FlyTo(dest) | Steer::Chase(dest) => {
            uav.speed_m_s = match steer {
                Steer::Chase(_) => chase_speed_m_s(
                    &cfg.limits,
                    uav.pos,
                    uav.heading_rad,
                    wind_vel,
                    dest,
                    0.5 * cfg.fov_radius_m,
                ),
                _ => cfg.limits.speed_max_m_s,
            };
            let input = GuidanceInput {
                rel_pos: uav.pos - dest,
                target_vel: DVec2::ZERO,
                wind_vel,
                uav,
                limits: cfg.limits,
                dt_s,
            };
            (follow_course(dest - uav.pos, &input), dest)
        }
    }
}

/// Airspeeds a chase compares: the band's minimum, middle and maximum.
const CHASE_SPEED_SHARES: [f64; 3] = [0.0, 0.5, 1.0];

/// How far ahead a chase compares its airspeeds (s), and the step of that look (s).
const CHASE_LOOK_S: f64 = 20.0;
const CHASE_LOOK_STEP_S: f64 = 0.5;

/// The airspeed of a chase of `dest` (the intercept of a target just lost) by a UAV at
/// `uav_pos` with heading `heading_rad` in wind `wind_vel`: of the band's minimum, middle
/// and maximum, the one that gets within `near_m` of `dest` soonest, flying the unicycle
/// (turn toward the point at the maximum rate, move with the wind) for up to 20 s; ties and
/// misses go to the faster. Slow turns tightly (a point behind the UAV is reached on a
/// circle of `v_min / w_max`, 19 m for 10 m/s at 30 deg/s, instead of 38 m at 20 m/s); fast
/// makes ground against the wind. Constant-speed UAVs keep their speed.
fn chase_speed_m_s(
    limits: &UavLimits,
    uav_pos: DVec2,
    heading_rad: f64,
    wind_vel: DVec2,
    dest: DVec2,
    near_m: f64,
) -> f64 {
    let (lo, hi) = (limits.speed_min_m_s, limits.speed_max_m_s);
    if hi <= lo || hi.is_nan() {
        return hi;
    }
    let max_turn = limits.turn_rate_max_rad_s * CHASE_LOOK_STEP_S;
    let steps = (CHASE_LOOK_S / CHASE_LOOK_STEP_S) as usize;
    let time_to_reach = |v: f64| {
        let (mut pos, mut heading) = (uav_pos, heading_rad);
        for k in 0..steps {
            if (dest - pos).length() <= near_m {
                return k;
            }
            let want = DVec2::from_angle(heading).angle_to(dest - pos);
            heading += want.clamp(-max_turn, max_turn);
            pos += (v * DVec2::from_angle(heading) + wind_vel) * CHASE_LOOK_STEP_S;
        }
        steps
    };
    let mut best = (usize::MAX, hi);
    for share in CHASE_SPEED_SHARES.iter().rev() {
        let v = lo + share * (hi - lo);
        let t = time_to_reach(v);
        if t < best.0 {
            best = (t, v);
        }
    }
    best.1
}

/// The avoidance aim of a steering decision.
fn aim(steer: Steer, cfg: &UavConfig) -> Aim {
    match steer {
        Steer::Orbit { pos, .. } => Aim::Orbit {
            center: pos,
            radius_m: cfg.standoff_radius_m,
            direction: cfg.direction,
        },
        Steer::FlyTo(p) | Steer::Chase(p) => Aim::Point(p),
    }
}

/// The command that flies the ground direction `dir` (a planned path) at the nominal speed.
fn follow_ground(
    dir: DVec2,
    cfg: &UavConfig,
    mut uav: standoff_guidance::UavState,
    wind_vel: DVec2,
    dt_s: f64,
) -> GuidanceCommand {
    uav.speed_m_s = cfg.start.speed_m_s;
    let input = GuidanceInput {
        rel_pos: DVec2::ZERO,
        target_vel: DVec2::ZERO,
        wind_vel,
        uav,
        limits: cfg.limits,
        dt_s,
    };
    follow_course(dir, &input)
}

/// The warning for a UAV that had no verified escape from the no-fly zones at some sample,
/// or that entered one (the guard makes the second imply the first).
fn obstacle_warning(u: &UavRun<'_>) -> Option<String> {
    let name = &u.cfg.name;
    let entered = u
        .worst_clearance
        .filter(|&(c, _)| c < 0.0)
        .map(|(c, t)| format!("; it entered an obstacle by {:.1} m at t = {t} s", -c));
    let guard = u.guard.as_ref();
    match (guard.and_then(|g| g.unguarded), entered) {
        (None, None) => None,
        (Some((t, why)), entered) => {
            let why = match why {
                Unguarded::Start => {
                    "its start is too close to a no-fly zone for any escape".to_owned()
                }
                Unguarded::Appeared => format!(
                    "a no-fly zone appeared too close for any escape; one appearing at least \
                     {:.0} m away cannot do this",
                    guard.map_or(0.0, Guard::reach_m)
                ),
                Unguarded::Later => "it lost every escape".to_owned(),
            };
            Some(format!(
                "{name}: no verified escape from the no-fly zones from t = {t} s ({why}); \
                 the flown path is not guaranteed to keep out of them{}",
                entered.unwrap_or_default()
            ))
        }
        (None, Some(entered)) => Some(format!("{name}: obstacle clearance not kept{entered}")),
    }
}

/// A UAV's validation flags plus [`Flag::OrbitInfeasible`] when its law left the requested
/// orbit (a tlvfg-plus fallback).
fn uav_flags(u: &UavRun<'_>) -> Vec<Flag> {
    let mut flags = u.cfg.flags.clone();
    if u.modes.total() > u.modes.nominal {
        flags.push(Flag::OrbitInfeasible);
    }
    if obstacle_warning(u).is_some() {
        flags.push(Flag::ObstacleUnavoidable);
    }
    flags.sort();
    flags
}

/// The summary and plot data of a finished run: the validation warnings, then each UAV's
/// fallback sentence.
fn finish(
    scenario: &Scenario,
    uavs: &[UavRun<'_>],
    trajectory: Trajectory,
    team: Option<crate::team::metrics::TeamSummary>,
) -> RunResult {
    let mut warnings = scenario.warnings.clone();
    warnings.extend(
        uavs.iter()
            .filter_map(|u| u.modes.sentence(&u.cfg.name, u.cfg.standoff_radius_m)),
    );
    warnings.extend(uavs.iter().filter_map(obstacle_warning));
    let sim = &scenario.sim;
    let uav_summaries: Vec<UavSummary> = uavs
        .iter()
        .map(|u| UavSummary {
            name: u.cfg.name.clone(),
            law: u.cfg.law.key().to_owned(),
            standoff_radius_m: u.cfg.standoff_radius_m,
            flags: uav_flags(u),
            metrics: u.acc.finish(),
        })
        .collect();
    let mut flags: Vec<Flag> = uav_summaries
        .iter()
        .flat_map(|u| u.flags.iter().copied())
        .collect();
    flags.sort();
    flags.dedup();
    let summary = Summary {
        name: scenario.name.clone(),
        steps: sim.steps,
        duration_s: sim.duration_s(),
        dt_s: sim.dt_s,
        seed: sim.seed,
        target_model: scenario.target.spec.model_key().to_owned(),
        flags,
        warnings,
        metrics: (uav_summaries.len() == 1).then(|| uav_summaries[0].metrics.clone()),
        uavs: uav_summaries,
        team,
    };
    let target_end = trajectory.last().map_or(DVec2::ZERO, |s| s.target_pos);
    let plot = PlotData {
        title: scenario.name.clone(),
        uav_paths: uavs
            .iter()
            .enumerate()
            .map(|(i, u)| UavPath {
                name: u.cfg.name.clone(),
                law: u.cfg.law.key().to_owned(),
                points: trajectory.uav(i).map(|x| x.pos).collect(),
                standoff_circle: standoff_geometry::Circle::new(
                    target_end,
                    u.cfg.standoff_radius_m,
                ),
                fov_radius_m: u.cfg.fov_radius_m,
                estimate_points: trajectory
                    .uav(i)
                    .filter_map(|x| x.track.map(|t| t.estimate_pos))
                    .collect(),
            })
            .collect(),
        target_path: trajectory.iter().map(|s| s.target_pos).collect(),
        obstacles: scenario
            .obstacles
            .as_ref()
            .map(|o| {
                o.field
                    .obstacles()
                    .iter()
                    .map(|ob| ObstacleOutline {
                        outline: ob.outline(64),
                        bounding_circle: ob.bounding_circle(),
                        appears_at_s: ob.appears_at_s(),
                    })
                    .collect()
            })
            .unwrap_or_default(),
        roads: scenario
            .target
            .spec
            .road_network()
            .map(|n| n.segments().collect())
            .unwrap_or_default(),
    };
    RunResult {
        summary,
        trajectory,
        plot,
    }
}
