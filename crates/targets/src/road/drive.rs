//! Driving along the lanes: branching, U-turns, dead ends and one-way streets (section 3.3.1).

use glam::DVec2;
use rand::Rng;
use rand_pcg::Pcg64;

use super::network::{RoadNetwork, RoadPosition};

/// At most this many lane changes happen in one [`RoadNetwork::advance`] call.
pub const MAX_LANE_CHANGES_PER_ADVANCE: usize = 1_000_000;

impl RoadNetwork {
    /// Whether the target at `pos` is stuck: at the end of a one-way lane whose end node has
    /// no other lane out (a one-way dead end, e.g. a one-way street cut by the map border).
    /// A lane out of range is read as lane 0; a NaN offset is not at the end.
    pub fn is_stuck(&self, pos: &RoadPosition) -> bool {
        let lane = self.lane_of(pos);
        pos.offset_m >= lane.length_m
            && lane.reverse.is_none()
            && self.out_lanes[lane.to].is_empty()
    }

    /// Drives `pos` forward by `distance_m` along the lanes and returns the distance actually
    /// driven (less than asked only when the target gets stuck, see
    /// [`RoadNetwork::is_stuck`]). Road motion of the paper's section 3.3.1:
    ///
    /// - Arriving at an *intersection* (a node with three or more edges), the target makes
    ///   a U-turn with probability `u_turn_probability` if its edge is two-way; otherwise
    ///   it takes one of the *forward* lanes out of the node (all lanes leaving the node
    ///   except the reverse of the arriving one), each with equal probability.
    ///   One-way lanes into the node are never taken against their direction, and a U-turn
    ///   is never made on a one-way edge (there the draw is skipped, not redrawn).
    /// - At other nodes the target takes the single forward lane if there is one.
    /// - Where no forward lane exists (a dead end, or only one-way streets leading in), the
    ///   target turns around onto the reverse lane; if its own edge is one-way too, it
    ///   cannot leave lawfully and stops at the node for good (it stays stuck there; use
    ///   [`RoadNetwork::largest_strong_component`] for a map without such traps).
    ///
    /// The loop continues until the whole distance is consumed, however many short edges
    /// that crosses (at most [`MAX_LANE_CHANGES_PER_ADVANCE`] lane changes per call, after
    /// which it stops where it is). A distance that is not finite and positive drives
    /// nothing. `u_turn_probability` is clamped to `[0, 1]` (NaN counts as 0).
    ///
    /// ```
    /// use glam::DVec2;
    /// use rand::SeedableRng;
    /// use standoff_targets::{RoadEdge, RoadNetwork};
    ///
    /// // A 100 m two-way road: a dead end at each end.
    /// let net = RoadNetwork::new(
    ///     vec![DVec2::ZERO, DVec2::new(100.0, 0.0)],
    ///     &[RoadEdge { from: 0, to: 1, oneway: false }],
    /// )?;
    /// let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    /// let mut pos = net.closest(DVec2::new(90.0, 0.0)); // heading east
    /// let driven = net.advance(&mut pos, 30.0, 0.0, &mut rng);
    /// assert_eq!(driven, 30.0);
    /// // 10 m to the dead end, turn around, 20 m back west.
    /// assert!((net.point(&pos) - DVec2::new(80.0, 0.0)).length() < 1e-9);
    /// assert_eq!(net.direction(&pos), -DVec2::X);
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    #[inline]
    pub fn advance(
        &self,
        pos: &mut RoadPosition,
        distance_m: f64,
        u_turn_probability: f64,
        rng: &mut Pcg64,
    ) -> f64 {
        // The common case, inline: the distance ends on the same lane. The same operations
        // as the first turn of the loop below, so the same result bit for bit.
        if let Some(lane) = self.lanes.get(pos.lane) {
            let offset = Self::clamped_offset(lane, pos.offset_m);
            // `left` is finite, so this also refuses a NaN or infinite distance.
            if distance_m > 0.0 && distance_m < lane.length_m - offset {
                pos.offset_m = offset + distance_m;
                return distance_m;
            }
        }
        self.advance_across(pos, distance_m, u_turn_probability, rng)
    }

    /// [`Self::advance`], then [`Self::point`] of the new position: the distance driven and
    /// the point, the same bits as the two calls, with one lane lookup when the distance
    /// ends on the same lane (the common case of a particle step, inlined into the caller).
    ///
    /// ```
    /// use glam::DVec2;
    /// use rand::SeedableRng;
    /// use standoff_targets::{RoadEdge, RoadNetwork};
    ///
    /// let net = RoadNetwork::new(
    ///     vec![DVec2::ZERO, DVec2::new(100.0, 0.0)],
    ///     &[RoadEdge { from: 0, to: 1, oneway: false }],
    /// )?;
    /// let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    /// let mut pos = net.closest_towards(DVec2::new(20.0, 3.0), DVec2::X);
    /// let (driven, point) = net.advance_point(&mut pos, 30.0, 0.0, &mut rng);
    /// assert_eq!((driven, point), (30.0, DVec2::new(50.0, 0.0)));
    /// assert_eq!(point, net.point(&pos));
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    #[inline(always)]
    pub fn advance_point(
        &self,
        pos: &mut RoadPosition,
        distance_m: f64,
        u_turn_probability: f64,
        rng: &mut Pcg64,
    ) -> (f64, DVec2) {
        if let Some(lane) = self.lanes.get(pos.lane) {
            let offset = Self::clamped_offset(lane, pos.offset_m);
            if distance_m > 0.0 && distance_m < lane.length_m - offset {
                let new = offset + distance_m;
                pos.offset_m = new;
                // `clamped_offset(new)`: `new` is positive and not NaN.
                let on_lane = if new > lane.length_m {
                    lane.length_m
                } else {
                    new
                };
                let s = on_lane / lane.length_m;
                return (distance_m, lane.start.lerp(lane.end, s));
            }
        }
        self.advance_point_across(pos, distance_m, u_turn_probability, rng)
    }

    /// [`Self::advance_point`] when the distance reaches the lane's end (or the input is odd).
    #[inline(never)]
    fn advance_point_across(
        &self,
        pos: &mut RoadPosition,
        distance_m: f64,
        u_turn_probability: f64,
        rng: &mut Pcg64,
    ) -> (f64, DVec2) {
        let driven = self.advance_across(pos, distance_m, u_turn_probability, rng);
        (driven, self.point(pos))
    }

    /// [`Self::advance`] when the distance reaches the lane's end (or the input is odd).
    #[inline(never)]
    fn advance_across(
        &self,
        pos: &mut RoadPosition,
        distance_m: f64,
        u_turn_probability: f64,
        rng: &mut Pcg64,
    ) -> f64 {
        if pos.lane >= self.lanes.len() {
            *pos = RoadPosition {
                lane: 0,
                offset_m: 0.0,
            };
        }
        pos.offset_m = Self::clamped_offset(&self.lanes[pos.lane], pos.offset_m);
        if !(distance_m.is_finite() && distance_m > 0.0) {
            return 0.0;
        }
        let p_u = if u_turn_probability.is_nan() {
            0.0
        } else {
            u_turn_probability.clamp(0.0, 1.0)
        };
        let mut remaining = distance_m;
        for _ in 0..=MAX_LANE_CHANGES_PER_ADVANCE {
            let lane = &self.lanes[pos.lane];
            let left = lane.length_m - pos.offset_m;
            if remaining < left {
                pos.offset_m += remaining;
                return distance_m;
            }
            remaining -= left;
            pos.offset_m = lane.length_m;
            match self.next_lane(pos.lane, p_u, rng) {
                Some(next) => {
                    pos.lane = next;
                    pos.offset_m = 0.0;
                }
                None => break,
            }
        }
        distance_m - remaining
    }

    /// The lane taken on arriving at the end of `lane`, `None` if stuck.
    fn next_lane(&self, lane: usize, u_turn_probability: f64, rng: &mut Pcg64) -> Option<usize> {
        let l = &self.lanes[lane];
        let node = l.to;
        if self.degree[node] >= 3
            && l.reverse.is_some()
            && u_turn_probability > 0.0
            && rng.random::<f64>() < u_turn_probability
        {
            return l.reverse;
        }
        let outs = &self.out_lanes[node];
        let forward_count = outs.len() - usize::from(l.reverse.is_some());
        if forward_count == 0 {
            return l.reverse;
        }
        let pick = if forward_count == 1 {
            0
        } else {
            rng.random_range(0..forward_count)
        };
        outs.iter()
            .copied()
            .filter(|&o| Some(o) != l.reverse)
            .nth(pick)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::network::tests::line;
    use approx::assert_abs_diff_eq;
    use rand::SeedableRng;

    #[test]
    fn one_way_dead_end_gets_stuck() {
        let net = line(true);
        let mut rng = Pcg64::seed_from_u64(0);
        let mut pos = net.closest(DVec2::new(5.0, 1.0));
        let driven = net.advance(&mut pos, 100.0, 0.5, &mut rng);
        assert_abs_diff_eq!(driven, 15.0, epsilon = 1e-12);
        assert!(net.is_stuck(&pos));
        assert_abs_diff_eq!(net.point(&pos).x, 20.0, epsilon = 1e-12);
        assert_eq!(net.advance(&mut pos, 1.0, 0.5, &mut rng), 0.0);
        assert!(net.reverse(&pos).is_none());
    }
}
