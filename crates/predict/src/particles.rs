//! The two kinds of particles of a [`crate::ParticlePredictor`]: free-space particles
//! (nearly constant velocity) and road particles (the road motion of `standoff_targets`),
//! each with its own motion state next to the predictor's shared positions and weights.

use std::sync::Arc;

use glam::DVec2;
use rand::Rng;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use standoff_targets::{RoadMotion, RoadNetwork, RoadPosition, standard_normal};

use crate::motion::FreeSpaceMotion;

/// Entries of the lane-direction cache of [`RoadParticles::sums`].
const DIRECTION_CACHE: usize = 32;

/// What one kind of particles does with its motion state; `pos` is the predictor's
/// position of every particle, in the same order (the motion state has one entry per
/// position).
pub(crate) trait Particles {
    /// Redraws every particle: positions `center + N(0, std_m^2 I)`, moving with `vel`
    /// (free space: plus `N(0, vel_std^2 I)`, within the speed limit; road: the direction
    /// only, see [`RoadParticles`]).
    fn redraw(
        &mut self,
        pos: &mut [DVec2],
        center: DVec2,
        std_m: f64,
        vel: DVec2,
        vel_std: f64,
        rng: &mut Pcg64,
    );

    /// Moves every particle by the motion model over `dt_s` (finite and > 0).
    fn predict(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64);

    /// Moves every particle by the motion model's mean motion over `dt_s`: free-space
    /// particles at constant velocity, road particles at their base speed without speed
    /// noise or U-turns (the branch at a junction is still drawn). A look-ahead's motion.
    fn predict_mean(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64);

    /// Replaces the motion state of particle `k` by that of particle `idx[k]` (the
    /// predictor gathers the positions and weights).
    fn gather(&mut self, idx: &[usize]);

    /// The weighted sums of positions and velocities, in index order.
    fn sums(&self, pos: &[DVec2], weights: &[f64]) -> Sums;

    /// The velocity of particle `i` (m/s): its own in free space, its last driven speed
    /// along its lane on roads.
    fn velocity(&self, i: usize) -> DVec2;

    /// The velocity a re-initialisation redraws with, given the failed cloud's mean
    /// velocity: in free space that mean (its speed matters; the prior's velocity noise
    /// spreads it), on roads none, so each particle takes either lane direction with
    /// probability 1/2. A re-initialisation means the cloud's hypothesis failed, and on a
    /// road its direction is what fails after an unseen U-turn or an acute branch: redrawn
    /// along it, every particle drives away from the target, the next detection is
    /// outside the gate again, and the filter stays locked on the wrong direction
    /// (docs/results.md, Figure 14, Kouvola seed 17).
    fn reinitialisation_vel(&self, cloud_vel: DVec2) -> DVec2;
}

/// The one-pass sums of an estimate, positions relative to the first particle (which keeps
/// the variance free of cancellation far from the origin).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sums {
    /// The first particle's position (zero for none), m.
    pub(crate) origin: DVec2,
    /// Sum of the weights.
    pub(crate) w: f64,
    /// Sum of the squared weights.
    pub(crate) w2: f64,
    /// Weighted sum of the positions relative to `origin`, m.
    pub(crate) d: DVec2,
    /// Weighted sum of the squared distances from `origin`, m^2.
    pub(crate) d2: f64,
    /// Weighted sum of the velocities, m/s.
    pub(crate) vel: DVec2,
}

impl Sums {
    /// Empty sums about the first of `pos`.
    fn about(pos: &[DVec2]) -> Self {
        Self {
            origin: pos.first().copied().unwrap_or(DVec2::ZERO),
            w: 0.0,
            w2: 0.0,
            d: DVec2::ZERO,
            d2: 0.0,
            vel: DVec2::ZERO,
        }
    }

    /// Adds a particle at `p` of weight `w` whose weighted velocity is `w_vel`.
    #[inline]
    fn add(&mut self, p: DVec2, w: f64, w_vel: DVec2) {
        let d = p - self.origin;
        self.w += w;
        self.w2 += w * w;
        self.d += w * d;
        self.d2 += w * d.length_squared();
        self.vel += w_vel;
    }
}

/// Replaces `v` by `v[idx[k]]`, using `scratch` as the second buffer.
pub(crate) fn gather<T: Copy>(v: &mut Vec<T>, scratch: &mut Vec<T>, idx: &[usize]) {
    scratch.clear();
    scratch.extend(idx.iter().map(|&i| v[i]));
    std::mem::swap(v, scratch);
}

/// A standard normal 2-vector.
fn normal2(rng: &mut Pcg64) -> DVec2 {
    DVec2::new(rng.sample(StandardNormal), rng.sample(StandardNormal))
}

/// Free-space particles: nearly-constant-velocity motion, one velocity per particle.
#[derive(Debug, Clone)]
pub(crate) struct FreeParticles {
    motion: FreeSpaceMotion,
    /// Velocity of each particle, m/s.
    vel: Vec<DVec2>,
    /// The second buffer of [`gather`] (its contents never matter).
    scratch_vel: Vec<DVec2>,
}

impl FreeParticles {
    /// `n` particles moving with `motion`, at rest until drawn.
    pub(crate) fn new(motion: FreeSpaceMotion, n: usize) -> Self {
        Self {
            motion,
            vel: vec![DVec2::ZERO; n],
            scratch_vel: Vec::new(),
        }
    }

    /// The motion state of `source` into the buffers `self` has (its scratch stays).
    pub(crate) fn copy_from(&mut self, source: &Self) {
        self.motion = source.motion;
        self.vel.clone_from(&source.vel);
    }
}

impl Particles for FreeParticles {
    fn redraw(
        &mut self,
        pos: &mut [DVec2],
        center: DVec2,
        std_m: f64,
        vel: DVec2,
        vel_std: f64,
        rng: &mut Pcg64,
    ) {
        for (p, v) in pos.iter_mut().zip(self.vel.iter_mut()) {
            *p = center + std_m * normal2(rng);
            let draw = if vel_std > 0.0 {
                vel + vel_std * normal2(rng)
            } else {
                vel
            };
            *v = self.motion.clamp_speed(draw);
        }
    }

    fn predict(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64) {
        let std = self.motion.accel_std(dt_s);
        for (p, v) in pos.iter_mut().zip(self.vel.iter_mut()) {
            self.motion.step(p, v, dt_s, std, rng);
        }
    }

    fn predict_mean(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64) {
        for (p, v) in pos.iter_mut().zip(self.vel.iter_mut()) {
            self.motion.step(p, v, dt_s, 0.0, rng);
        }
    }

    fn gather(&mut self, idx: &[usize]) {
        gather(&mut self.vel, &mut self.scratch_vel, idx);
    }

    fn sums(&self, pos: &[DVec2], weights: &[f64]) -> Sums {
        let mut sums = Sums::about(pos);
        for ((&p, &w), &v) in pos.iter().zip(weights).zip(&self.vel) {
            sums.add(p, w, w * v);
        }
        sums
    }

    fn velocity(&self, i: usize) -> DVec2 {
        self.vel[i]
    }

    fn reinitialisation_vel(&self, cloud_vel: DVec2) -> DVec2 {
        cloud_vel
    }
}

/// Road particles: each on a lane of the network, driving as `standoff_targets::RoadWalker`
/// does (via [`RoadNetwork::advance`]).
///
/// A redraw snaps each particle with [`RoadNetwork::closest_towards`] (the lane direction
/// closer to the velocity; [`RoadNetwork::closest`] and either direction with probability
/// 1/2 when it is zero) and draws its base speed uniformly between the motion's limits.
#[derive(Debug, Clone)]
pub(crate) struct RoadParticles {
    network: Arc<RoadNetwork>,
    motion: RoadMotion,
    /// Where each particle is on the network.
    lanes: Vec<RoadPosition>,
    /// Base speed of each particle, drawn once (as `RoadWalker` does), m/s.
    base_speed: Vec<f64>,
    /// Speed actually driven in the last step, m/s.
    speed: Vec<f64>,
    /// The second buffers of [`gather`] (their contents never matter).
    scratch_lanes: Vec<RoadPosition>,
    scratch_speed: Vec<f64>,
}

impl RoadParticles {
    /// `n` particles on `network` moving with the checked `motion`, all at `start` until
    /// drawn.
    pub(crate) fn new(
        network: Arc<RoadNetwork>,
        motion: RoadMotion,
        start: RoadPosition,
        n: usize,
    ) -> Self {
        Self {
            network,
            motion,
            lanes: vec![start; n],
            base_speed: vec![0.0; n],
            speed: vec![0.0; n],
            scratch_lanes: Vec::new(),
            scratch_speed: Vec::new(),
        }
    }

    /// Where each particle is on the network.
    pub(crate) fn lanes(&self) -> &[RoadPosition] {
        &self.lanes
    }

    /// The network the particles drive on.
    pub(crate) fn network(&self) -> &RoadNetwork {
        &self.network
    }

    /// The motion state of `source` into the buffers `self` has (its scratch stays).
    pub(crate) fn copy_from(&mut self, source: &Self) {
        if !Arc::ptr_eq(&self.network, &source.network) {
            self.network = Arc::clone(&source.network);
        }
        self.motion = source.motion;
        self.lanes.clone_from(&source.lanes);
        self.base_speed.clone_from(&source.base_speed);
        self.speed.clone_from(&source.speed);
    }
}

impl Particles for RoadParticles {
    fn redraw(
        &mut self,
        pos: &mut [DVec2],
        center: DVec2,
        std_m: f64,
        vel: DVec2,
        _vel_std: f64,
        rng: &mut Pcg64,
    ) {
        let network = &self.network;
        let dir = if vel.length_squared() > 0.0 && vel.is_finite() {
            Some(vel)
        } else {
            None
        };
        let particles = pos
            .iter_mut()
            .zip(&mut self.lanes)
            .zip(&mut self.base_speed)
            .zip(&mut self.speed);
        for (((p, lane), base_speed), speed) in particles {
            let drawn = center + std_m * normal2(rng);
            *lane = match dir {
                Some(d) => network.closest_towards(drawn, d),
                None => {
                    let lane = network.closest(drawn);
                    match network.reverse(&lane) {
                        Some(rev) if rng.random::<bool>() => rev,
                        _ => lane,
                    }
                }
            };
            *base_speed = self.motion.sample_base_speed(rng);
            *speed = *base_speed;
            *p = network.point(lane);
        }
    }

    fn predict(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64) {
        // One pass over the columns (lanes, base speeds, speeds, positions); per particle
        // a speed draw, the drive (inlined while it stays on its lane) and the point.
        //
        // The speed is `RoadMotion::sample_step_speed` (the same draw and the same value)
        // with its clamp as two comparisons: the motion was validated (finite limits, min <=
        // max, a finite non-negative noise) and every base speed was drawn within the limits,
        // so the sum is a number and the NaN-proof `max`/`min` chain is not needed.
        let (network, motion) = (&*self.network, &self.motion);
        let (lo, hi) = (motion.speed_min_m_s, motion.speed_max_m_s);
        let noise_std = motion.speed_noise_std_m_s;
        let inv_dt = 1.0 / dt_s;
        let n = pos.len();
        let lanes = &mut self.lanes[..n];
        let base_speed = &self.base_speed[..n];
        let speed = &mut self.speed[..n];
        for i in 0..n {
            let noise = if noise_std > 0.0 {
                noise_std * standard_normal(rng)
            } else {
                0.0
            };
            let v = base_speed[i] + noise;
            let s = if v < lo {
                lo
            } else if v > hi {
                hi
            } else {
                v
            };
            let (driven, p) =
                network.advance_point(&mut lanes[i], s * dt_s, motion.u_turn_probability, rng);
            speed[i] = driven * inv_dt;
            pos[i] = p;
        }
    }

    fn predict_mean(&mut self, pos: &mut [DVec2], dt_s: f64, rng: &mut Pcg64) {
        let network = &*self.network;
        let particles = pos.iter_mut().zip(&mut self.lanes).zip(&self.base_speed);
        for ((p, lane), &base_speed) in particles {
            *p = network.advance_point(lane, base_speed * dt_s, 0.0, rng).1;
        }
    }

    fn gather(&mut self, idx: &[usize]) {
        gather(&mut self.lanes, &mut self.scratch_lanes, idx);
        gather(&mut self.base_speed, &mut self.scratch_speed, idx);
        gather(&mut self.speed, &mut self.scratch_speed, idx);
    }

    fn sums(&self, pos: &[DVec2], weights: &[f64]) -> Sums {
        let mut sums = Sums::about(pos);
        // A lane's direction depends on its index only: a small direct-mapped cache of
        // `network.direction` (a call per particle otherwise).
        let mut cache = [(usize::MAX, DVec2::ZERO); DIRECTION_CACHE];
        let particles = pos.iter().zip(weights).zip(&self.lanes).zip(&self.speed);
        for (((&p, &w), lane), &s) in particles {
            let slot = &mut cache[lane.lane() % DIRECTION_CACHE];
            if slot.0 != lane.lane() {
                *slot = (lane.lane(), self.network.direction(lane));
            }
            sums.add(p, w, (w * s) * slot.1);
        }
        sums
    }

    fn velocity(&self, i: usize) -> DVec2 {
        self.speed[i] * self.network.direction(&self.lanes[i])
    }

    fn reinitialisation_vel(&self, _cloud_vel: DVec2) -> DVec2 {
        DVec2::ZERO
    }
}
