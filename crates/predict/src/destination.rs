//! Choosing the UAV's destination among candidates (eq. 18-20), the planning cycle that
//! ties predictor, reachable region and coverage index together, and how the UAV steers to
//! the destination.
//!
//! # Selection rule
//!
//! Each candidate `C_j` is scored by eq. 19, the share of particle weight within the field
//! of view `R_c` of it (with equal weights exactly `(1/N) sum_i [d(i, j) <= R_c]`; with
//! unequal weights after an update, the weighted share, i.e. eq. 17 with `D = 1`). The
//! highest score wins; scores within [`SCORE_TIE_TOLERANCE`] of the best are ties, broken
//! by the smallest distance from the UAV, eq. 20 (then by the lowest index).
//!
//! When every candidate scores zero (no particle can be in view from anywhere reachable:
//! the target is lost or far away), eq. 19 gives no preference and eq. 20 alone would keep
//! the UAV loitering; the paper does not cover this case. [`Planner::plan`] then picks the
//! candidate closest to the particle estimate instead ([`DestinationKind::TowardEstimate`]).
//!
//! # Steering (what the caller does with the destination)
//!
//! The destination is the guidance reference for the next planning cycle. [`steering_mode`]
//! tells which mode applies. When the estimate lies inside the UAV's field of view the
//! target is being tracked ([`SteeringMode::OrbitDestination`]): the UAV orbits with T+LVFG
//! at the standoff radius. The reference to orbit is the caller's choice: the destination
//! (the point most likely to keep the target in view), or the estimate itself, the paper's
//! desired state ("positioned on a circle of fixed radius about the estimated target
//! location", section 1), which is what `standoff-sim` does, with the estimate's mean
//! velocity as the target velocity. When the estimate is out of view the UAV is searching
//! ([`SteeringMode::FlyToDestination`]) and flies straight to the destination at full
//! speed. Candidates are drawn from the set reachable in one cycle, so the destination is
//! always one the UAV can reach.

use glam::DVec2;
use rand_pcg::Pcg64;

use crate::coverage_index::{CloudBounds, CoverageIndex, DEFAULT_CELLS_PER_RADIUS};
use crate::predictor::ParticlePredictor;
use crate::reachable::ReachableRegion;

/// Scores closer than this to the best are ties (scores are shares in `[0, 1]`).
pub const SCORE_TIE_TOLERANCE: f64 = 1e-9;

/// Why a destination was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DestinationKind {
    /// Best coverage score (eq. 19), ties by distance from the UAV (eq. 20).
    BestCoverage,
    /// No candidate scored above zero: the candidate closest to the estimate.
    TowardEstimate,
}

/// The chosen destination.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Destination {
    /// Its position, m.
    pub pos: DVec2,
    /// Its score: the share of particle weight in view from it (eq. 19), in `[0, 1]`.
    pub score: f64,
    /// Its index among the candidates.
    pub index: usize,
    /// Its distance from the UAV, m (eq. 20).
    pub distance_m: f64,
    /// Which rule chose it.
    pub kind: DestinationKind,
}

/// The candidate with the highest `score` (ties within [`SCORE_TIE_TOLERANCE`] broken by
/// the distance from `uav_pos`, eq. 20, then by index). `score` is called once per
/// candidate; NaN scores count as 0, and scores are clamped to `[0, 1]`.
/// Returns `None` for no candidates.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::choose_destination;
/// let candidates = [DVec2::new(10.0, 0.0), DVec2::new(3.0, 0.0), DVec2::new(0.0, 5.0)];
/// // The two last score the same: the one nearer the UAV at the origin wins.
/// let score = |c: DVec2| if c.x < 5.0 { 0.8 } else { 0.5 };
/// let best = choose_destination(&candidates, DVec2::ZERO, score).unwrap();
/// assert_eq!(best.index, 1);
/// assert_eq!(best.score, 0.8);
/// ```
pub fn choose_destination(
    candidates: &[DVec2],
    uav_pos: DVec2,
    mut score: impl FnMut(DVec2) -> f64,
) -> Option<Destination> {
    let scores: Vec<f64> = candidates
        .iter()
        .map(|&c| {
            let s = score(c);
            if s.is_nan() { 0.0 } else { s.clamp(0.0, 1.0) }
        })
        .collect();
    let best = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut chosen: Option<Destination> = None;
    for (index, (&pos, &s)) in candidates.iter().zip(&scores).enumerate() {
        if s < best - SCORE_TIE_TOLERANCE {
            continue;
        }
        let d = (pos - uav_pos).length();
        let d = if d.is_nan() { f64::INFINITY } else { d };
        if chosen.is_none_or(|c| d < c.distance_m) {
            chosen = Some(Destination {
                pos,
                score: s,
                index,
                distance_m: d,
                kind: DestinationKind::BestCoverage,
            });
        }
    }
    chosen
}

/// How the UAV steers toward a destination (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SteeringMode {
    /// The estimate is in view: orbit (the destination or the estimate) with T+LVFG.
    OrbitDestination,
    /// The estimate is out of view: fly straight to the destination.
    FlyToDestination,
}

/// [`SteeringMode::OrbitDestination`] when `estimate_pos` is within `fov_radius_m` of
/// `uav_pos` (closed disc), else [`SteeringMode::FlyToDestination`] (also for NaN input).
pub fn steering_mode(estimate_pos: DVec2, uav_pos: DVec2, fov_radius_m: f64) -> SteeringMode {
    if (estimate_pos - uav_pos).length_squared() <= fov_radius_m * fov_radius_m {
        SteeringMode::OrbitDestination
    } else {
        SteeringMode::FlyToDestination
    }
}

/// One planning cycle's destination selection with reusable buffers: samples candidates
/// over the reachable region, indexes the particles ([`CoverageIndex`]; skipped when the
/// particles' bounding box alone decides every candidate, [`CloudBounds`]), scores every
/// candidate by eq. 19 and picks by eq. 20.
#[derive(Debug, Clone)]
pub struct Planner {
    index: CoverageIndex,
    candidates: Vec<DVec2>,
    cells_per_radius: f64,
}

impl Default for Planner {
    fn default() -> Self {
        Self::new()
    }
}

impl Planner {
    /// A planner with the default index resolution.
    pub fn new() -> Self {
        Self::with_resolution(DEFAULT_CELLS_PER_RADIUS)
    }

    /// A planner whose coverage index uses `cells_per_radius` cells per field-of-view
    /// radius (speed only; results are exact at any resolution).
    pub fn with_resolution(cells_per_radius: f64) -> Self {
        Self {
            index: CoverageIndex::default(),
            candidates: Vec::new(),
            cells_per_radius,
        }
    }

    /// Draws `candidate_count` candidates uniformly over `region`, scores them against the
    /// predictor's weighted particles within `fov_radius_m`, and returns the choice (see
    /// the [module docs](self) for the rule and the zero-score fallback). `None` only when
    /// `candidate_count` is 0.
    pub fn plan(
        &mut self,
        predictor: &ParticlePredictor,
        region: &ReachableRegion,
        candidate_count: usize,
        fov_radius_m: f64,
        rng: &mut Pcg64,
    ) -> Option<Destination> {
        region.sample_into(candidate_count, rng, &mut self.candidates);
        let (positions, weights) = (predictor.positions(), predictor.weights());
        let bounds = CloudBounds::of(positions, weights);
        let total = bounds.total_weight();
        let share = |w: f64| {
            if total > 0.0 {
                (w / total).clamp(0.0, 1.0)
            } else {
                0.0
            }
        };
        let all_trivial = self
            .candidates
            .iter()
            .all(|&c| bounds.trivial_weight(c, fov_radius_m).is_some());
        let best = if all_trivial {
            // Every field of view holds all particles or none: no index needed.
            choose_destination(&self.candidates, region.uav_pos(), |c| {
                share(bounds.trivial_weight(c, fov_radius_m).unwrap_or(0.0))
            })?
        } else {
            self.index
                .rebuild(positions, weights, fov_radius_m, self.cells_per_radius);
            let index = &self.index;
            choose_destination(&self.candidates, region.uav_pos(), |c| {
                index.fraction_within(c, fov_radius_m)
            })?
        };
        if best.score > 0.0 {
            return Some(best);
        }
        let target = predictor.estimate().mean;
        let toward = choose_destination(&self.candidates, target, |_| 0.0)?;
        Some(Destination {
            distance_m: (toward.pos - region.uav_pos()).length(),
            kind: DestinationKind::TowardEstimate,
            ..toward
        })
    }

    /// The candidates of the last [`Planner::plan`].
    pub fn candidates(&self) -> &[DVec2] {
        &self.candidates
    }

    /// The coverage index of the last [`Planner::plan`] that needed one (plans where every
    /// candidate's field of view holds all particles or none skip it, see
    /// [`CloudBounds`]).
    pub fn index(&self) -> &CoverageIndex {
        &self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_and_nan() {
        assert!(choose_destination(&[], DVec2::ZERO, |_| 1.0).is_none());
        let c = [DVec2::new(1.0, 0.0), DVec2::new(2.0, 0.0)];
        let d = choose_destination(&c, DVec2::ZERO, |p| if p.x > 1.5 { 0.1 } else { f64::NAN })
            .unwrap();
        assert_eq!(d.index, 1);
        // All NaN: all zero, nearest wins.
        let d = choose_destination(&c, DVec2::new(3.0, 0.0), |_| f64::NAN).unwrap();
        assert_eq!(d.index, 1);
    }

    #[test]
    fn strictly_better_score_beats_distance() {
        let c = [DVec2::new(1.0, 0.0), DVec2::new(50.0, 0.0)];
        let d = choose_destination(
            &c,
            DVec2::ZERO,
            |p| if p.x > 10.0 { 0.5 + 1e-6 } else { 0.5 },
        )
        .unwrap();
        assert_eq!(d.index, 1);
        assert_eq!(d.distance_m, 50.0);
    }

    #[test]
    fn steering_modes() {
        assert_eq!(
            steering_mode(DVec2::new(30.0, 40.0), DVec2::ZERO, 50.0),
            SteeringMode::OrbitDestination
        );
        assert_eq!(
            steering_mode(DVec2::new(30.0, 40.1), DVec2::ZERO, 50.0),
            SteeringMode::FlyToDestination
        );
        assert_eq!(
            steering_mode(DVec2::NAN, DVec2::ZERO, 50.0),
            SteeringMode::FlyToDestination
        );
    }
}
