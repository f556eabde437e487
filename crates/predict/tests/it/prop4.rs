//! Prop. 4 (eq. 13-16) against an independent Monte Carlo estimate with 10^6 samples.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use standoff_predict::coverage::coverage_probability_paper_printed;
use standoff_predict::coverage_probability;

const SAMPLES: usize = 1_000_000;

/// 10^6 points uniform in the unit disc (rejection from the square).
fn unit_disc(seed: u64) -> Vec<DVec2> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut pts = Vec::with_capacity(SAMPLES);
    while pts.len() < SAMPLES {
        let p = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        if p.length_squared() <= 1.0 {
            pts.push(p);
        }
    }
    pts
}

/// Share of the uncertainty disc (radius `r_t`, centre at distance `d` on the x axis) inside
/// the field of view (radius `r_c`, at the origin).
fn monte_carlo(disc: &[DVec2], r_c: f64, r_t: f64, d: f64) -> f64 {
    let centre = DVec2::new(d, 0.0);
    let inside = disc
        .iter()
        .filter(|&&u| (centre + r_t * u).length_squared() <= r_c * r_c)
        .count();
    inside as f64 / disc.len() as f64
}

/// Distances from 0 to beyond the sum of radii, dense below sqrt(|Rc^2 - Rt^2|) (where the
/// paper's second branches apply) and including the branch distance and the tangencies.
fn distances(r_c: f64, r_t: f64) -> Vec<f64> {
    let branch = (r_c * r_c - r_t * r_t).abs().sqrt();
    let (inner, outer) = ((r_c - r_t).abs(), r_c + r_t);
    let mut d: Vec<f64> = (0..=8).map(|k| branch * k as f64 / 8.0).collect();
    d.extend((1..=6).map(|k| branch + (outer - branch) * k as f64 / 6.0));
    d.extend([inner, 0.5 * (inner + branch), outer * 1.2]);
    d
}

#[test]
fn prop4_matches_monte_carlo_within_three_standard_errors() {
    let disc = unit_disc(4);
    let cases = [
        (10.0, 5.0),
        (5.0, 10.0),
        (8.0, 7.0),
        (3.0, 12.0),
        (40.0, 40.0),
    ];
    for (r_c, r_t) in cases {
        for d in distances(r_c, r_t) {
            let p = coverage_probability(r_c, r_t, d);
            let mc = monte_carlo(&disc, r_c, r_t, d);
            let se = (p * (1.0 - p) / SAMPLES as f64).sqrt();
            // Exactly 0 or 1 (containment, disjoint) must be matched exactly by MC.
            assert!(
                (mc - p).abs() <= 3.0 * se + 1e-12,
                "Rc {r_c} Rt {r_t} d {d}: Prop. 4 {p}, Monte Carlo {mc}, 3 SE {}",
                3.0 * se
            );
        }
    }
}

#[test]
fn paper_printed_formula_fails_below_the_branch_distance() {
    // The same check rejects the printed eq. 15-16 in their second branches.
    let disc = unit_disc(5);
    for (r_c, r_t) in [(10.0_f64, 5.0_f64), (5.0, 10.0)] {
        let branch = (r_c * r_c - r_t * r_t).abs().sqrt();
        let inner = (r_c - r_t).abs();
        let d = 0.5 * (inner + branch);
        let mc = monte_carlo(&disc, r_c, r_t, d);
        let printed = coverage_probability_paper_printed(r_c, r_t, d);
        assert!(
            (printed - mc).abs() > 0.1,
            "Rc {r_c} Rt {r_t} d {d}: printed {printed}, Monte Carlo {mc}"
        );
        // Above the branch distance it agrees.
        let d_out = 0.5 * (branch + r_c + r_t);
        let mc_out = monte_carlo(&disc, r_c, r_t, d_out);
        let p_out = coverage_probability_paper_printed(r_c, r_t, d_out);
        let se = (p_out * (1.0 - p_out) / SAMPLES as f64).sqrt();
        assert!((p_out - mc_out).abs() <= 3.0 * se);
    }
}
