//! Closest road point to a query point (with a preferred driving direction).

use glam::DVec2;
use standoff_geometry::{segment_closest_param, segment_point_distance};

use super::network::{RoadNetwork, RoadPosition};

impl RoadNetwork {
    /// The position on the network closest to `p`. On a two-way edge the lane is the one
    /// from the edge's first node to its second (see [`RoadNetwork::reverse`] for the other,
    /// or [`RoadNetwork::closest_towards`]). Ties go to the lowest edge index; a non-finite
    /// `p` gives the start of lane 0.
    ///
    /// ```
    /// use glam::DVec2;
    /// use standoff_targets::{RoadEdge, RoadNetwork};
    ///
    /// let net = RoadNetwork::new(
    ///     vec![DVec2::ZERO, DVec2::new(100.0, 0.0)],
    ///     &[RoadEdge { from: 0, to: 1, oneway: false }],
    /// )?;
    /// let pos = net.closest(DVec2::new(30.0, 8.0));
    /// assert_eq!(net.point(&pos), DVec2::new(30.0, 0.0));
    /// assert_eq!(net.direction(&pos), DVec2::X);
    /// # Ok::<(), standoff_targets::TargetError>(())
    /// ```
    pub fn closest(&self, p: DVec2) -> RoadPosition {
        self.closest_towards(p, DVec2::ZERO)
    }

    /// Like [`RoadNetwork::closest`], but on a two-way edge takes the lane whose direction
    /// is closer to `dir` (a zero or non-finite `dir` keeps the default lane).
    pub fn closest_towards(&self, p: DVec2, dir: DVec2) -> RoadPosition {
        if !p.is_finite() {
            return RoadPosition {
                lane: 0,
                offset_m: 0.0,
            };
        }
        let mut best = (f64::INFINITY, 0);
        for (k, e) in self.edges.iter().enumerate() {
            // The distance to the bounding box bounds the distance to the segment below.
            let outside = (e.bbox.0 - p).max(p - e.bbox.1).max(DVec2::ZERO);
            if outside.length_squared() >= best.0 * best.0 {
                continue;
            }
            let d = segment_point_distance(self.nodes[e.a], self.nodes[e.b], p);
            if d < best.0 {
                best = (d, k);
            }
        }
        let k = best.1;
        let e = &self.edges[k];
        let s = segment_closest_param(self.nodes[e.a], self.nodes[e.b], p);
        let along_a_to_b = s * e.length_m;
        let forward = e.forward.map(|l| RoadPosition {
            lane: l,
            offset_m: along_a_to_b,
        });
        let backward = e.backward.map(|l| RoadPosition {
            lane: l,
            offset_m: e.length_m - along_a_to_b,
        });
        match (forward, backward) {
            (Some(f), Some(b)) => {
                if dir.is_finite()
                    && self.lanes[b.lane].dir.dot(dir) > self.lanes[f.lane].dir.dot(dir)
                {
                    b
                } else {
                    f
                }
            }
            (Some(f), None) => f,
            (None, Some(b)) => b,
            // Every edge has at least one lane by construction.
            (None, None) => RoadPosition {
                lane: 0,
                offset_m: 0.0,
            },
        }
    }
}
