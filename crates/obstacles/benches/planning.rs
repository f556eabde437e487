//! Planning-cycle benchmarks: exact and paper planners with 50 obstacles (target <= 1 ms).

// criterion_group!/criterion_main! generate undocumented items.
#![allow(missing_docs)]

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use glam::DVec2;
use standoff_geometry::Circle;
use standoff_obstacles::{PaperConfig, plan_exact, plan_paper, safety_margin_m};

/// 50 non-overlapping circles, radius 15-40 m, scattered over a 1.6 km square by a fixed
/// linear congruential sequence (deterministic, no rand dependency), then inflated by the
/// paper UAV's margin (so some overlap, as in flight).
fn field(inflate: bool) -> Vec<Circle> {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out: Vec<Circle> = Vec::new();
    while out.len() < 50 {
        let c = Circle::new(
            DVec2::new(next() * 1600.0 - 800.0, next() * 1600.0 - 800.0),
            15.0 + 25.0 * next(),
        );
        let clear_of_ends = [DVec2::new(-900.0, -900.0), DVec2::new(900.0, 900.0)]
            .iter()
            .all(|p| c.signed_distance(*p) > 100.0);
        if clear_of_ends
            && out
                .iter()
                .all(|o| o.center.distance(c.center) > o.radius + c.radius + 5.0)
        {
            out.push(c);
        }
    }
    let margin = if inflate {
        safety_margin_m(14.0, 30f64.to_radians(), 1.0)
    } else {
        0.0
    };
    out.iter().map(|c| c.inflated(margin)).collect()
}

fn bench(c: &mut Criterion) {
    let (start, goal) = (DVec2::new(-900.0, -900.0), DVec2::new(900.0, 900.0));
    for (name, circles) in [("raw", field(false)), ("inflated", field(true))] {
        c.bench_function(&format!("exact_50_{name}"), |b| {
            b.iter(|| plan_exact(black_box(start), black_box(goal), black_box(&circles)).unwrap())
        });
        let cfg = PaperConfig::default();
        c.bench_function(&format!("paper_50_{name}"), |b| {
            b.iter(|| {
                plan_paper(black_box(start), black_box(goal), black_box(&circles), &cfg).unwrap()
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
