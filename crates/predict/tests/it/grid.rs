//! The street grid of the tests and the planning-cycle bench (which includes this file).

use glam::DVec2;
use standoff_targets::RoadEdge;

/// The nodes and two-way edges of a `k x k` grid of streets with `block_m` blocks (m), the
/// origin at the south-west corner; node `i` is at column `i % k`, row `i / k`.
pub fn grid(k: usize, block_m: f64) -> (Vec<DVec2>, Vec<RoadEdge>) {
    let nodes = (0..k * k)
        .map(|i| DVec2::new((i % k) as f64 * block_m, (i / k) as f64 * block_m))
        .collect();
    let mut edges = Vec::new();
    for y in 0..k {
        for x in 0..k {
            let i = y * k + x;
            if x + 1 < k {
                edges.push(RoadEdge {
                    from: i,
                    to: i + 1,
                    oneway: false,
                });
            }
            if y + 1 < k {
                edges.push(RoadEdge {
                    from: i,
                    to: i + k,
                    oneway: false,
                });
            }
        }
    }
    (nodes, edges)
}
