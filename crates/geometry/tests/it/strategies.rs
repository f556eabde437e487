//! Shared proptest strategies: points and circles at realistic scales, and any finite f64.

use glam::DVec2;
use proptest::prelude::*;
use standoff_geometry::Circle;

/// Coordinates within +-10 km (the scale of a tracking scenario).
pub fn coord() -> impl Strategy<Value = f64> {
    -1.0e4..1.0e4f64
}

/// A point within +-10 km.
pub fn point() -> impl Strategy<Value = DVec2> {
    (coord(), coord()).prop_map(|(x, y)| DVec2::new(x, y))
}

/// Radius in [0, 2 km], zero included often.
pub fn radius() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 9 => 0.0..2.0e3f64]
}

/// A circle with centre within +-10 km and radius in [0, 2 km].
pub fn circle() -> impl Strategy<Value = Circle> {
    (point(), radius()).prop_map(|(c, r)| Circle::new(c, r))
}

/// Any finite f64 (normal, subnormal or zero, either sign), including values near `f64::MAX`.
pub fn any_finite() -> impl Strategy<Value = f64> {
    use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
    prop_oneof![
        (POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO),
        -1.0e6..1.0e6f64,
        Just(0.0),
        Just(f64::MAX),
        Just(-f64::MAX),
    ]
}

/// Any f64 at all, NaN and infinities included.
pub fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any_finite(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
    ]
}

/// A point with any finite coordinates.
pub fn any_finite_point() -> impl Strategy<Value = DVec2> {
    (any_finite(), any_finite()).prop_map(|(x, y)| DVec2::new(x, y))
}

/// A circle with any finite centre and radius (negative radii included).
pub fn any_finite_circle() -> impl Strategy<Value = Circle> {
    (any_finite_point(), any_finite()).prop_map(|(center, radius)| Circle { center, radius })
}

/// A point with any coordinates, NaN and infinities included.
pub fn any_point() -> impl Strategy<Value = DVec2> {
    (any_f64(), any_f64()).prop_map(|(x, y)| DVec2::new(x, y))
}

/// A circle with any centre and radius, NaN and infinities included.
pub fn any_circle() -> impl Strategy<Value = Circle> {
    (any_point(), any_f64()).prop_map(|(center, radius)| Circle { center, radius })
}

/// Length scale of a configuration, for absolute tolerances: `1 + max |coordinate or radius|`.
pub fn scale(values: &[f64]) -> f64 {
    1.0 + values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Proptest configuration for this suite: `cases` cases from a fixed seed, so every run tests
/// the same inputs (no flaky CI), and no regression files written into the source tree.
/// `PROPTEST_RNG_SEED=<u64>` explores other inputs.
pub fn config(cases: u32) -> ProptestConfig {
    use proptest::test_runner::RngSeed;
    let default = ProptestConfig::default();
    let rng_seed = match default.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x5eed_2026),
        fixed => fixed,
    };
    ProptestConfig {
        cases,
        rng_seed,
        failure_persistence: None,
        ..default
    }
}
