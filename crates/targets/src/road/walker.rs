//! A target driving at random on a road network (paper section 3.3.1).

use std::sync::Arc;

use glam::DVec2;
use rand::Rng;
use rand_pcg::Pcg64;

use super::network::{RoadNetwork, RoadPosition};
use crate::model::usable_dt;
use crate::{TargetError, TargetModel, TargetState, validate};

/// Speed and turning behaviour of a [`RoadWalker`] (and of road particles).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadMotion {
    /// Slowest speed, m/s (>= 0).
    pub speed_min_m_s: f64,
    /// Fastest speed, m/s (>= `speed_min_m_s`).
    pub speed_max_m_s: f64,
    /// Standard deviation of the Gaussian speed noise added at every step, m/s (>= 0).
    pub speed_noise_std_m_s: f64,
    /// Probability of a U-turn on arriving at an intersection, in [0, 1].
    pub u_turn_probability: f64,
}

impl RoadMotion {
    /// Checks every field.
    ///
    /// # Errors
    /// [`TargetError::InvalidParameter`] for a negative or non-finite speed or noise, or a
    /// probability outside [0, 1]; [`TargetError::SpeedRange`] if the minimum speed exceeds
    /// the maximum.
    pub fn validate(&self) -> Result<(), TargetError> {
        let min = validate::non_negative("speed_min_m_s", self.speed_min_m_s)?;
        let max = validate::non_negative("speed_max_m_s", self.speed_max_m_s)?;
        validate::non_negative("speed_noise_std_m_s", self.speed_noise_std_m_s)?;
        validate::probability("u_turn_probability", self.u_turn_probability)?;
        if min > max {
            return Err(TargetError::SpeedRange { min, max });
        }
        Ok(())
    }

    /// A speed drawn uniformly in `[speed_min_m_s, speed_max_m_s]` (the paper's initial
    /// speed distribution, section 3.3), m/s.
    ///
    /// Edges (fields that [`RoadMotion::validate`] would refuse; no panic, no NaN): when the
    /// interval is empty, a single point, NaN or of infinite width, no number is drawn and
    /// the result is `speed_min_m_s` if it is finite, else 0.
    pub fn sample_base_speed(&self, rng: &mut Pcg64) -> f64 {
        let (min, max) = (self.speed_min_m_s, self.speed_max_m_s);
        if max > min && (max - min).is_finite() {
            rng.random_range(min..=max)
        } else if min.is_finite() {
            min
        } else {
            0.0
        }
    }

    /// The speed for one step, m/s: `base_speed_m_s` plus Gaussian noise of standard
    /// deviation `speed_noise_std_m_s`, clamped to `[speed_min_m_s, speed_max_m_s]`. Draws
    /// one normal only when the noise is positive (a NaN or negative deviation is no noise).
    ///
    /// Edges (no panic, no NaN): a NaN sum gives `speed_min_m_s`; with inconsistent limits
    /// (`speed_min_m_s > speed_max_m_s`, which [`RoadMotion::validate`] refuses) the maximum
    /// wins, and a NaN limit is ignored; if everything is NaN the result is 0.
    #[inline]
    pub fn sample_step_speed(&self, base_speed_m_s: f64, rng: &mut Pcg64) -> f64 {
        let noise = if self.speed_noise_std_m_s > 0.0 {
            // The draw of `rand_distr::StandardNormal`, inlined.
            let z = crate::standard_normal(rng);
            self.speed_noise_std_m_s * z
        } else {
            0.0
        };
        // Equal to `clamp(min, max)` for valid limits, but never panics.
        let speed = (base_speed_m_s + noise)
            .max(self.speed_min_m_s)
            .min(self.speed_max_m_s);
        if speed.is_nan() { 0.0 } else { speed }
    }
}

/// A ground target driving at random on a [`RoadNetwork`] (paper section 3.3.1).
///
/// At construction it draws a base speed uniformly in `[speed_min, speed_max]`; every step
/// it drives at that speed plus Gaussian noise (std `speed_noise_std_m_s`), clamped to
/// `[speed_min, speed_max]`, along its lane. At intersections it branches with equal
/// probability or makes a U-turn, at dead ends it turns around, and it never drives
/// against a one-way street: see [`RoadNetwork::advance`] for the exact rules, including
/// the one-way dead end where it stops for good. It never leaves the component it starts on.
///
/// The reported velocity is the lane direction times the distance actually driven in the
/// last step over its length (so zero once stuck); before the first step it is the base
/// speed.
///
/// ```
/// use std::sync::Arc;
/// use glam::DVec2;
/// use rand::SeedableRng;
/// use standoff_targets::{RoadEdge, RoadMotion, RoadNetwork, RoadWalker, TargetModel};
///
/// // A square loop of two-way roads, 100 m a side.
/// let nodes = vec![DVec2::ZERO, DVec2::new(100.0, 0.0), DVec2::new(100.0, 100.0), DVec2::new(0.0, 100.0)];
/// let edges: Vec<RoadEdge> = (0..4).map(|i| RoadEdge { from: i, to: (i + 1) % 4, oneway: false }).collect();
/// let net = Arc::new(RoadNetwork::new(nodes, &edges)?);
/// let motion = RoadMotion { speed_min_m_s: 5.0, speed_max_m_s: 10.0, speed_noise_std_m_s: 1.0, u_turn_probability: 0.1 };
/// let mut rng = rand_pcg::Pcg64::seed_from_u64(42);
/// let mut target = RoadWalker::new(net.clone(), DVec2::new(50.0, -3.0), motion, &mut rng)?;
/// for _ in 0..100 {
///     target.advance(1.0, &mut rng);
///     let pos = target.state().pos;
///     let on_road = pos.x.abs() < 1e-9 || pos.y.abs() < 1e-9
///         || (pos.x - 100.0).abs() < 1e-9 || (pos.y - 100.0).abs() < 1e-9;
///     assert!(on_road);
/// }
/// # Ok::<(), standoff_targets::TargetError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RoadWalker {
    network: Arc<RoadNetwork>,
    /// Where the walker started, before any direction draw ([`Self::restarted`]).
    start: RoadPosition,
    /// Whether the start's direction was drawn ([`Self::new`]) or given ([`Self::at`]).
    draws_direction: bool,
    pos: RoadPosition,
    motion: RoadMotion,
    base_speed_m_s: f64,
    speed_m_s: f64,
}

impl RoadWalker {
    /// A walker starting at the road point closest to `start_pos` (m), in a random
    /// direction (each of a two-way road's directions with probability 1/2), with a base
    /// speed drawn uniformly in the motion's speed range.
    ///
    /// # Errors
    /// [`TargetError::NonFinitePoint`] for a non-finite `start_pos`; the errors of
    /// [`RoadMotion::validate`].
    pub fn new(
        network: Arc<RoadNetwork>,
        start_pos: DVec2,
        motion: RoadMotion,
        rng: &mut Pcg64,
    ) -> Result<Self, TargetError> {
        validate::point(|| "start_pos".into(), start_pos)?;
        motion.validate()?;
        let start = network.closest(start_pos);
        Ok(Self::drawn(network, start, true, motion, rng))
    }

    /// A walker starting exactly at `pos` (direction included), with a base speed drawn
    /// uniformly in the motion's speed range.
    ///
    /// # Errors
    /// The errors of [`RoadMotion::validate`].
    pub fn at(
        network: Arc<RoadNetwork>,
        pos: RoadPosition,
        motion: RoadMotion,
        rng: &mut Pcg64,
    ) -> Result<Self, TargetError> {
        motion.validate()?;
        Ok(Self::drawn(network, pos, false, motion, rng))
    }

    /// The walker afresh from its start: what the constructor that built it
    /// ([`Self::new`] or [`Self::at`]) returns for the same arguments and `rng`, draw for
    /// draw (the direction, for `new`, then the base speed). Its parameters were checked
    /// then, so this cannot fail: the way to start one checked walker in many runs.
    pub fn restarted(&self, rng: &mut Pcg64) -> Self {
        Self::drawn(
            self.network.clone(),
            self.start,
            self.draws_direction,
            self.motion,
            rng,
        )
    }

    /// A walker at `start` (either of its directions with probability 1/2 when
    /// `draws_direction`), with a base speed drawn in the speed range of the checked
    /// `motion`.
    fn drawn(
        network: Arc<RoadNetwork>,
        start: RoadPosition,
        draws_direction: bool,
        motion: RoadMotion,
        rng: &mut Pcg64,
    ) -> Self {
        let mut pos = start;
        if draws_direction
            && let Some(rev) = network.reverse(&start)
            && rng.random::<bool>()
        {
            pos = rev;
        }
        let base_speed_m_s = motion.sample_base_speed(rng);
        Self {
            network,
            start,
            draws_direction,
            pos,
            motion,
            base_speed_m_s,
            speed_m_s: base_speed_m_s,
        }
    }

    /// Where the walker is on the network (lane and offset).
    pub fn position(&self) -> RoadPosition {
        self.pos
    }

    /// The network it drives on.
    pub fn network(&self) -> &Arc<RoadNetwork> {
        &self.network
    }

    /// Its motion parameters.
    pub fn motion(&self) -> &RoadMotion {
        &self.motion
    }

    /// The base speed drawn at construction, m/s.
    pub fn base_speed_m_s(&self) -> f64 {
        self.base_speed_m_s
    }
}

impl TargetModel for RoadWalker {
    fn state(&self) -> TargetState {
        TargetState {
            pos: self.network.point(&self.pos),
            vel: self.speed_m_s * self.network.direction(&self.pos),
        }
    }

    fn advance(&mut self, dt_s: f64, rng: &mut Pcg64) {
        if !usable_dt(dt_s) {
            return;
        }
        let speed = self.motion.sample_step_speed(self.base_speed_m_s, rng);
        let driven = self.network.advance(
            &mut self.pos,
            speed * dt_s,
            self.motion.u_turn_probability,
            rng,
        );
        self.speed_m_s = driven / dt_s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RoadEdge;
    use rand::SeedableRng;

    /// One straight street from the origin east to `length_m`.
    fn street(length_m: f64, oneway: bool) -> Arc<RoadNetwork> {
        let nodes = vec![DVec2::ZERO, DVec2::new(length_m, 0.0)];
        let edge = RoadEdge {
            from: 0,
            to: 1,
            oneway,
        };
        Arc::new(RoadNetwork::new(nodes, &[edge]).unwrap())
    }

    fn motion() -> RoadMotion {
        RoadMotion {
            speed_min_m_s: 2.0,
            speed_max_m_s: 8.0,
            speed_noise_std_m_s: 0.5,
            u_turn_probability: 0.2,
        }
    }

    #[test]
    fn rejects_bad_motion() {
        let bad = [
            RoadMotion {
                speed_min_m_s: -1.0,
                ..motion()
            },
            RoadMotion {
                speed_max_m_s: f64::NAN,
                ..motion()
            },
            RoadMotion {
                speed_min_m_s: 9.0,
                ..motion()
            },
            RoadMotion {
                speed_noise_std_m_s: -0.1,
                ..motion()
            },
            RoadMotion {
                speed_noise_std_m_s: f64::INFINITY,
                ..motion()
            },
            RoadMotion {
                u_turn_probability: 1.5,
                ..motion()
            },
            RoadMotion {
                u_turn_probability: f64::NAN,
                ..motion()
            },
        ];
        for m in bad {
            assert!(m.validate().is_err(), "{m:?}");
        }
        assert!(matches!(
            RoadMotion {
                speed_min_m_s: 9.0,
                ..motion()
            }
            .validate(),
            Err(TargetError::SpeedRange { .. })
        ));
    }

    #[test]
    fn step_speed_stays_in_range() {
        let m = RoadMotion {
            speed_noise_std_m_s: 10.0,
            ..motion()
        };
        let mut rng = Pcg64::seed_from_u64(5);
        for _ in 0..1000 {
            let base = m.sample_base_speed(&mut rng);
            assert!((2.0..=8.0).contains(&base));
            let v = m.sample_step_speed(base, &mut rng);
            assert!((2.0..=8.0).contains(&v));
        }
    }

    #[test]
    fn unvalidated_motion_never_panics_or_gives_nan() {
        let mut rng = Pcg64::seed_from_u64(6);
        let odd = [
            (f64::NAN, 5.0),
            (5.0, f64::NAN),
            (8.0, 2.0),
            (-f64::MAX, f64::MAX),
            (f64::NEG_INFINITY, 3.0),
            (f64::NAN, f64::NAN),
        ];
        for (speed_min_m_s, speed_max_m_s) in odd {
            for speed_noise_std_m_s in [f64::NAN, -1.0, f64::INFINITY, 1.0] {
                let m = RoadMotion {
                    speed_min_m_s,
                    speed_max_m_s,
                    speed_noise_std_m_s,
                    ..motion()
                };
                let base = m.sample_base_speed(&mut rng);
                assert!(!base.is_nan(), "{m:?}: base {base}");
                for b in [base, f64::NAN, f64::INFINITY] {
                    let v = m.sample_step_speed(b, &mut rng);
                    assert!(!v.is_nan(), "{m:?}: step {v} from {b}");
                }
            }
        }
        // Inconsistent limits: the maximum wins, as documented.
        let m = RoadMotion {
            speed_min_m_s: 8.0,
            speed_max_m_s: 2.0,
            speed_noise_std_m_s: 0.0,
            ..motion()
        };
        assert_eq!(m.sample_step_speed(5.0, &mut rng), 2.0);
        assert_eq!(m.sample_base_speed(&mut rng), 8.0);
    }

    #[test]
    fn velocity_is_zero_once_stuck() {
        let net = street(10.0, true);
        let mut rng = Pcg64::seed_from_u64(1);
        let mut w = RoadWalker::new(net, DVec2::new(1.0, 0.0), motion(), &mut rng).unwrap();
        for _ in 0..20 {
            w.advance(1.0, &mut rng);
        }
        assert_eq!(w.state().pos, DVec2::new(10.0, 0.0));
        assert_eq!(w.state().vel, DVec2::ZERO);
    }

    #[test]
    fn restarted_draws_as_its_constructor() {
        let net = street(100.0, false);
        let start = DVec2::new(30.0, 2.0);
        let proto =
            RoadWalker::new(net.clone(), start, motion(), &mut Pcg64::seed_from_u64(0)).unwrap();
        let placed = RoadWalker::at(
            net.clone(),
            proto.position(),
            motion(),
            &mut Pcg64::seed_from_u64(0),
        )
        .unwrap();
        for seed in 1..40 {
            let fresh = RoadWalker::new(
                net.clone(),
                start,
                motion(),
                &mut Pcg64::seed_from_u64(seed),
            )
            .unwrap();
            let mut rng = Pcg64::seed_from_u64(seed);
            let again = proto.restarted(&mut rng);
            assert_eq!(again.position(), fresh.position());
            assert_eq!(again.base_speed_m_s(), fresh.base_speed_m_s());
            // The same stream afterwards: both consumed the same draws.
            let mut rng_fresh = Pcg64::seed_from_u64(seed);
            let _ = RoadWalker::new(net.clone(), start, motion(), &mut rng_fresh).unwrap();
            assert_eq!(rng, rng_fresh);
            // `at` keeps its direction.
            let kept = placed.restarted(&mut Pcg64::seed_from_u64(seed));
            assert_eq!(kept.position(), placed.position());
        }
    }

    #[test]
    fn rejects_nan_start() {
        let net = street(10.0, false);
        let mut rng = Pcg64::seed_from_u64(1);
        assert!(matches!(
            RoadWalker::new(net, DVec2::NAN, motion(), &mut rng),
            Err(TargetError::NonFinitePoint { .. })
        ));
    }
}
