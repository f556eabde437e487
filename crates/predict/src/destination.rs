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
use crate::segment_index::SegmentCoverageIndex;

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

/// Every this many particles form the sample of [`some_view_splits_a_sample`].
const SPLIT_SAMPLE_STRIDE: usize = 16;

/// At most this many candidates are tested particle by particle against the sample.
const SPLIT_SAMPLE_CANDIDATES: usize = 8;

/// Whether the disc of radius `fov_radius_m` about some candidate certainly holds some of
/// the usable particles but not all (so [`CloudBounds`] cannot decide it), judged from
/// every [`SPLIT_SAMPLE_STRIDE`]-th particle: `true` only when a sampled particle lies
/// inside and another outside one disc (the test of
/// [`brute_force_weight_within`](crate::coverage_index::brute_force_weight_within)).
/// Only candidates whose disc boundary crosses the sample's bounding box are tested, at
/// most [`SPLIT_SAMPLE_CANDIDATES`] of them; `false` means "not shown", not "no split".
fn some_view_splits_a_sample(
    positions: &[DVec2],
    weights: &[f64],
    candidates: &[DVec2],
    fov_radius_m: f64,
) -> bool {
    let n = positions.len().min(weights.len());
    let sample = || {
        (0..n)
            .step_by(SPLIT_SAMPLE_STRIDE)
            .map(|i| (positions[i], weights[i]))
            .filter(|&(p, w)| p.is_finite() && w.is_finite() && w > 0.0)
    };
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for (p, _) in sample() {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let r2 = fov_radius_m * fov_radius_m;
    if !(lo.x <= hi.x && r2.is_finite()) {
        return false;
    }
    let crossing = candidates.iter().filter(|&&c| {
        let far = (c - lo).abs().max((hi - c).abs());
        let near = (lo - c).max(c - hi).max(DVec2::ZERO);
        far.length_squared() > r2 && near.length_squared() <= r2
    });
    for &c in crossing.take(SPLIT_SAMPLE_CANDIDATES) {
        let (mut inside, mut outside) = (false, false);
        for (p, _) in sample() {
            if (p - c).length_squared() <= r2 {
                inside = true;
            } else {
                outside = true;
            }
            if inside && outside {
                return true;
            }
        }
    }
    false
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

/// Road particles on at most this many road edges are scored with the
/// [`SegmentCoverageIndex`] (whose queries visit every occupied edge), more spread ones with
/// the [`CoverageIndex`] grid.
pub const SEGMENT_INDEX_MAX_EDGES: usize = 128;

/// Which coverage structure a [`Planner::plan`] scored the candidates with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ScoringIndex {
    /// None: the particles' bounding box decided every candidate ([`CloudBounds`]), or no
    /// plan yet.
    #[default]
    BoundsOnly,
    /// The 2-D grid, [`Planner::index`].
    Grid,
    /// The per-edge index of road particles, [`Planner::segment_index`].
    Segments,
}

/// One planning cycle's destination selection with reusable buffers: samples candidates
/// over the reachable region, indexes the particles, scores every candidate by eq. 19 and
/// picks by eq. 20.
///
/// The index is skipped when the particles' bounding box alone decides every candidate
/// ([`CloudBounds`]); the pass computing the box is itself skipped when every 16th particle
/// already shows a candidate whose view holds some particles but not all (the box could
/// not decide that one). Otherwise road particles on at most [`SEGMENT_INDEX_MAX_EDGES`]
/// edges go into a [`SegmentCoverageIndex`] (per-edge arc-length bins: the cost of a query
/// does not depend on how densely the particles crowd the streets), all others into a
/// [`CoverageIndex`] grid. Both are exact, so the choice affects speed only.
#[derive(Debug, Clone)]
pub struct Planner {
    index: CoverageIndex,
    segment_index: SegmentCoverageIndex,
    segments: Vec<(DVec2, DVec2)>,
    edge_of_lane: Vec<u32>,
    candidates: Vec<DVec2>,
    cells_per_radius: f64,
    last: ScoringIndex,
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
            segment_index: SegmentCoverageIndex::default(),
            segments: Vec::new(),
            edge_of_lane: Vec::new(),
            candidates: Vec::new(),
            cells_per_radius,
            last: ScoringIndex::BoundsOnly,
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
        // The bounding box decides every candidate only if no field of view splits the
        // particles; when a sample already shows a split, skip the pass over the box.
        let bounds =
            if some_view_splits_a_sample(positions, weights, &self.candidates, fov_radius_m) {
                None
            } else {
                let bounds = CloudBounds::of(positions, weights);
                let all_trivial = self
                    .candidates
                    .iter()
                    .all(|&c| bounds.trivial_weight(c, fov_radius_m).is_some());
                all_trivial.then_some(bounds)
            };
        let uav_pos = region.uav_pos();
        let best = if let Some(bounds) = bounds {
            // Every field of view holds all particles or none: no index needed.
            self.last = ScoringIndex::BoundsOnly;
            let total = bounds.total_weight();
            let share = |w: f64| {
                if total > 0.0 {
                    (w / total).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            };
            choose_destination(&self.candidates, uav_pos, |c| {
                share(bounds.trivial_weight(c, fov_radius_m).unwrap_or(0.0))
            })?
        } else if self.rebuild_segment_index(predictor) {
            self.last = ScoringIndex::Segments;
            let index = &self.segment_index;
            choose_destination(&self.candidates, uav_pos, |c| {
                index.fraction_within(c, fov_radius_m)
            })?
        } else {
            self.last = ScoringIndex::Grid;
            self.index
                .rebuild(positions, weights, fov_radius_m, self.cells_per_radius);
            let index = &self.index;
            choose_destination(&self.candidates, uav_pos, |c| {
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

    /// Fills the segment index with road particles on at most [`SEGMENT_INDEX_MAX_EDGES`]
    /// edges; `false` (index empty) for free-space particles or more edges.
    fn rebuild_segment_index(&mut self, predictor: &ParticlePredictor) -> bool {
        let (Some(network), Some(lanes)) = (predictor.road_network(), predictor.road_positions())
        else {
            return false;
        };
        self.segments.clear();
        self.segments.extend(network.segments());
        // Edge of each lane, looked up once per lane seen.
        let edge_of_lane = &mut self.edge_of_lane;
        edge_of_lane.clear();
        edge_of_lane.resize(network.lane_count(), u32::MAX);
        self.segment_index.rebuild_limited(
            predictor.positions(),
            predictor.weights(),
            &self.segments,
            |i| {
                let pos = &lanes[i];
                match edge_of_lane.get_mut(pos.lane()) {
                    Some(e) if *e != u32::MAX => *e as usize,
                    Some(e) => {
                        let edge = network.edge_of(pos);
                        *e = edge as u32;
                        edge
                    }
                    None => network.edge_of(pos),
                }
            },
            SEGMENT_INDEX_MAX_EDGES,
        )
    }

    /// The candidates of the last [`Planner::plan`].
    pub fn candidates(&self) -> &[DVec2] {
        &self.candidates
    }

    /// Which index the last [`Planner::plan`] scored with.
    pub fn scoring_index(&self) -> ScoringIndex {
        self.last
    }

    /// The grid coverage index, as filled by the last [`Planner::plan`] that used it
    /// ([`ScoringIndex::Grid`]).
    pub fn index(&self) -> &CoverageIndex {
        &self.index
    }

    /// The per-edge coverage index of road particles, as filled by the last
    /// [`Planner::plan`] that used it ([`ScoringIndex::Segments`]).
    pub fn segment_index(&self) -> &SegmentCoverageIndex {
        &self.segment_index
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
