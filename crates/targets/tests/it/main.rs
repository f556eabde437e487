//! Integration tests of standoff-targets: one binary, one module per concern.

mod bad_input;
mod crossroads;
mod geojson_reader;
mod kinematic;
mod osm;
mod overshoot;
mod props;
mod waypoints;

use rand::SeedableRng;
use rand_pcg::Pcg64;

/// The hand-made map shipped in `scenarios/maps/`.
pub const CROSSROADS_TOML: &str = include_str!("../../../../scenarios/maps/crossroads.toml");

/// The OpenStreetMap extract shipped in `scenarios/maps/`
/// (Data (c) OpenStreetMap contributors, ODbL 1.0).
pub const KOUVOLA_GEOJSON: &str =
    include_str!("../../../../scenarios/maps/osm-roads-kouvola.geojson");

/// A seeded generator.
pub fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// Distance from `p` to segment `a`-`b`, computed here independently of the crate.
pub fn segment_distance(a: glam::DVec2, b: glam::DVec2, p: glam::DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    p.distance(a + t * ab)
}

/// Whether `count` successes in `n` trials agree with probability `p` within 3 sigma.
pub fn within_3_sigma(count: usize, n: usize, p: f64) -> bool {
    let mean = n as f64 * p;
    let sigma = (n as f64 * p * (1.0 - p)).sqrt();
    (count as f64 - mean).abs() <= 3.0 * sigma
}
