//! Shared helpers: random non-overlapping fields and path checks.

use glam::DVec2;
use proptest::prelude::*;
use standoff_geometry::Circle;
use standoff_obstacles::{Path, PathPiece};

/// Up to `max` circles in a 400 m square, radius 5-40 m; later circles that overlap earlier
/// ones (with a 1 m gap) are dropped, so the field is non-overlapping.
pub fn field(max: usize) -> impl Strategy<Value = Vec<Circle>> {
    prop::collection::vec((-200.0..200.0f64, -200.0..200.0f64, 5.0..40.0f64), 1..=max).prop_map(
        |raw| {
            let mut out: Vec<Circle> = Vec::new();
            for (x, y, r) in raw {
                let c = Circle::new(DVec2::new(x, y), r);
                if out
                    .iter()
                    .all(|o| o.center.distance(c.center) > o.radius + c.radius + 1.0)
                {
                    out.push(c);
                }
            }
            out
        },
    )
}

/// A point anywhere in a 600 m square.
pub fn point() -> impl Strategy<Value = DVec2> {
    (-300.0..300.0f64, -300.0..300.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

/// Whether `p` is outside every circle by at least `gap`.
pub fn outside(p: DVec2, circles: &[Circle], gap: f64) -> bool {
    circles.iter().all(|c| c.signed_distance(p) >= gap)
}

/// Distance from `c`'s centre to the segment `a`-`b`, minus the radius.
pub fn segment_signed(a: DVec2, b: DVec2, c: &Circle) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((c.center - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t).distance(c.center) - c.radius
}

/// Smallest signed clearance of the path from the circles: straight legs exactly, arcs by
/// dense sampling (0.05 m); the pieces must also join up.
pub fn path_clearance(path: &Path, circles: &[Circle]) -> f64 {
    let mut worst = f64::INFINITY;
    for w in path.pieces.windows(2) {
        assert!(
            w[0].end().distance(w[1].start()) < 1e-6,
            "pieces do not join: {w:?}"
        );
    }
    for piece in &path.pieces {
        match *piece {
            PathPiece::Line { from, to } => {
                for c in circles {
                    worst = worst.min(segment_signed(from, to, c));
                }
            }
            PathPiece::Arc { .. } => {
                let len = piece.length_m();
                let n = (len / 0.05).ceil().max(1.0) as usize;
                for k in 0..=n {
                    let q = piece.point_at(len * k as f64 / n as f64);
                    for c in circles {
                        worst = worst.min(c.signed_distance(q));
                    }
                }
            }
        }
    }
    worst
}

/// Proptest configuration: `cases` cases from a fixed seed, so every run tests the same
/// inputs (no flaky CI), and no regression files written into the source tree.
/// `PROPTEST_RNG_SEED=<u64>` explores other inputs, `PROPTEST_CASES=<n>` more of them.
pub fn config(cases: u32) -> ProptestConfig {
    use proptest::test_runner::RngSeed;
    let default = ProptestConfig::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x0b57_ac1e),
        fixed => fixed,
    };
    let cases = if std::env::var_os("PROPTEST_CASES").is_some() {
        default.cases
    } else {
        cases
    };
    ProptestConfig {
        cases,
        rng_seed,
        failure_persistence: None,
        max_global_rejects: 1 << 20,
        ..default
    }
}
