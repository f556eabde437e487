//! Benchmarks of road-network operations on the OpenStreetMap extract of Kouvola
//! (Data (c) OpenStreetMap contributors, ODbL 1.0): loading, closest point, and one step of
//! 1000 road particles; and loading generated GeoJSON street grids of 10^3 to 10^5 edges
//! (`load_grid/*`, throughput in edges; the text is generated in memory before timing).
//! Peak memory per size: `cargo run --release -p standoff-targets --example map_load`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_main};
use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_targets::road::street_grid_geojson;
use standoff_targets::{RoadMotion, RoadNetwork};

const KOUVOLA: &str = include_str!("../../../scenarios/maps/osm-roads-kouvola.geojson");

fn road(c: &mut Criterion) {
    c.bench_function("load kouvola geojson", |b| {
        b.iter(|| RoadNetwork::from_geojson_str(black_box(KOUVOLA), None))
    });
    let net = RoadNetwork::from_geojson_str(KOUVOLA, None).expect("the extract loads");
    c.bench_function("largest strong component", |b| {
        b.iter(|| black_box(&net).largest_strong_component())
    });
    c.bench_function("closest point (781 edges)", |b| {
        let mut k = 0.0;
        b.iter(|| {
            k += 1.0;
            net.closest(black_box(DVec2::new((k * 37.0) % 2000.0 - 1000.0, 250.0)))
        })
    });
    let motion = RoadMotion {
        speed_min_m_s: 5.0,
        speed_max_m_s: 15.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.05,
    };
    let mut rng = Pcg64::seed_from_u64(1);
    let mut particles: Vec<_> = (0..1000)
        .map(|i| net.closest(DVec2::new(i as f64 - 500.0, 0.0)))
        .collect();
    c.bench_function("advance 1000 road particles by 1 s", |b| {
        b.iter(|| {
            for p in particles.iter_mut() {
                let v = motion.sample_step_speed(10.0, &mut rng);
                net.advance(p, v, motion.u_turn_probability, &mut rng);
            }
        })
    });
}

fn load_grid(c: &mut Criterion) {
    let mut group = c.benchmark_group("load_grid");
    group.sample_size(10);
    for n in [23, 71, 224] {
        let text = street_grid_geojson(n, n, 100.0);
        let edges = 2 * n * n - 2 * n;
        group.throughput(Throughput::Elements(edges as u64));
        group.bench_function(format!("{n}x{n}_{edges}_edges"), |b| {
            b.iter(|| RoadNetwork::from_geojson_str(black_box(&text), None).expect("loads"))
        });
    }
    group.finish();
}

/// The generated group function carries no doc comment, so it lives in its own module.
mod group {
    #![allow(missing_docs)]
    criterion::criterion_group!(benches, super::road, super::load_grid);
}
criterion_main!(group::benches);
