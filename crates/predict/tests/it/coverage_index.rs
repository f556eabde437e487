//! The coverage indices equal brute force (up to floating-point summation), on clouds shaped
//! like the predictor's: Gaussian blobs, particles on axis-parallel and diagonal roads,
//! duplicates, with and without zero weights; for the per-segment index, particles on
//! random segments, some off their segment or with wrong keys.

use glam::DVec2;
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use standoff_predict::coverage_index::{CloudBounds, CoverageIndex, brute_force_weight_within};
use standoff_predict::segment_index::SegmentCoverageIndex;

/// A cloud of `n` particles of one of four shapes, from `seed`.
fn cloud(shape: u8, n: usize, spread: f64, seed: u64) -> (Vec<DVec2>, Vec<f64>) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let centre = DVec2::new(
        rng.random_range(-500.0..500.0),
        rng.random_range(-500.0..500.0),
    );
    let mut pts = Vec::with_capacity(n);
    for _ in 0..n {
        let g = DVec2::new(rng.sample(StandardNormal), rng.sample(StandardNormal));
        let t: f64 = rng.random_range(-1.0..1.0);
        let p = match shape % 4 {
            0 => centre + spread * g,
            // A horizontal road: every particle at exactly the same y.
            1 => centre + DVec2::new(spread * t * 3.0, 0.0),
            // A crossing of two roads.
            2 if rng.random::<bool>() => centre + DVec2::new(0.0, spread * t * 3.0),
            2 => centre + DVec2::new(spread * t * 3.0, 0.0),
            // A diagonal road with a few exact duplicates.
            _ => centre + spread * DVec2::splat((t * 8.0).round() / 8.0),
        };
        pts.push(p);
    }
    let w = (0..n)
        .map(|i| {
            if i % 7 == 3 {
                0.0
            } else {
                rng.random_range(0.01..1.0)
            }
        })
        .collect();
    (pts, w)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(5), ..ProptestConfig::default() })]

    #[test]
    fn index_equals_brute_force(
        shape in 0u8..4,
        n in 1usize..3000,
        spread in 0.01f64..80.0,
        seed in 0u64..1000,
        fov in 1.0f64..150.0,
        cells in prop_oneof![Just(0.0), 1.0f64..64.0],
        probes in proptest::collection::vec((-1.5f64..1.5, -1.5f64..1.5, 0.5f64..1.5), 40),
    ) {
        let (pts, w) = cloud(shape, n, spread, seed);
        let mut index = CoverageIndex::default();
        index.rebuild(&pts, &w, fov, cells);
        let bounds = CloudBounds::of(&pts, &w);
        let total: f64 = w.iter().sum();
        let anchor = pts[0];
        for (ux, uy, ur) in probes {
            // Discs around the cloud, boundaries through it.
            let c = anchor + DVec2::new(ux, uy) * (fov + 3.0 * spread);
            let r = fov * ur;
            let brute = brute_force_weight_within(&pts, &w, c, r);
            let fast = index.weight_within(c, r);
            prop_assert!((fast - brute).abs() <= 1e-12 * total.max(1.0), "fast {} brute {}", fast, brute);
            if let Some(t) = bounds.trivial_weight(c, r) {
                prop_assert!((t - brute).abs() <= 1e-12 * total.max(1.0));
            }
        }
    }
}

#[test]
fn discs_centred_on_particles_with_radius_to_another_particle() {
    // Boundary cases: a particle exactly at the centre and one exactly at the radius.
    let (pts, w) = cloud(0, 2000, 10.0, 77);
    let index = CoverageIndex::build(&pts, &w, 10.0);
    let total: f64 = w.iter().sum();
    for k in 0..200 {
        let c = pts[k];
        let r = (pts[k + 1000] - c).length();
        let fast = index.weight_within(c, r);
        let brute = brute_force_weight_within(&pts, &w, c, r);
        assert!(
            (fast - brute).abs() <= 1e-12 * total,
            "disc {k}: {fast} vs {brute}"
        );
    }
}

/// Segments, particle positions, weights and segment keys.
type RoadCloud = (Vec<(DVec2, DVec2)>, Vec<DVec2>, Vec<f64>, Vec<usize>);

/// Road-like particles: `n` on random segments from a junction and along a grid line
/// (positions by `lerp`, as road particles), some pushed off their segment, some with a
/// wrong or out-of-range key, every seventh with zero weight.
fn road_cloud(n: usize, segments: usize, seed: u64) -> RoadCloud {
    let mut rng = Pcg64::seed_from_u64(seed);
    let hub = DVec2::new(
        rng.random_range(-500.0..500.0),
        rng.random_range(-500.0..500.0),
    );
    let segs: Vec<(DVec2, DVec2)> = (0..segments)
        .map(|k| {
            let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let len = rng.random_range(1.0..200.0);
            let start = if k % 3 == 2 {
                hub + DVec2::new(len, 0.0)
            } else {
                hub
            };
            (start, start + len * DVec2::new(a.cos(), a.sin()))
        })
        .collect();
    let mut pts = Vec::with_capacity(n);
    let mut keys = Vec::with_capacity(n);
    for i in 0..n {
        let k = rng.random_range(0..segments);
        // Clustered along the segment, with exact duplicates and both end points.
        let s = match i % 13 {
            0 => 0.0,
            1 => 1.0,
            2 => 0.25,
            _ => rng.random_range(0.0f64..1.0).powi(3),
        };
        let mut p = segs[k].0.lerp(segs[k].1, s);
        let mut key = k;
        match i % 97 {
            0 => p += DVec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0)),
            1 => key = (k + 1) % segments,
            2 => key = segments + 5,
            _ => {}
        }
        pts.push(p);
        keys.push(key);
    }
    let w = (0..n)
        .map(|i| {
            if i % 7 == 3 {
                0.0
            } else {
                rng.random_range(0.01..1.0)
            }
        })
        .collect();
    (segs, pts, w, keys)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(6), ..ProptestConfig::default() })]

    #[test]
    fn segment_index_equals_brute_force(
        n in 1usize..4000,
        segments in 1usize..12,
        seed in 0u64..1000,
        fov in 1.0f64..150.0,
        probes in proptest::collection::vec((0usize..4000, -1.2f64..1.2, -1.2f64..1.2, 0.3f64..1.5), 40),
    ) {
        let (segs, pts, w, keys) = road_cloud(n, segments, seed);
        let mut index = SegmentCoverageIndex::default();
        index.rebuild(&pts, &w, &segs, |i| keys[i]);
        let total: f64 = w.iter().sum();
        for (k, ux, uy, ur) in probes {
            // Discs near a particle, boundaries through the cloud; every fourth exactly
            // through another particle.
            let c = pts[k % n] + DVec2::new(ux, uy) * fov;
            let r = if k % 4 == 0 { (pts[(k * 7 + 1) % n] - c).length() } else { fov * ur };
            let brute = brute_force_weight_within(&pts, &w, c, r);
            let fast = index.weight_within(c, r);
            prop_assert!((fast - brute).abs() <= 1e-12 * total.max(1.0), "fast {} brute {}", fast, brute);
        }
    }
}
