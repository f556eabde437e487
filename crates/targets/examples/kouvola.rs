//! Drives a random target for ten minutes on the OpenStreetMap extract of Kouvola and prints
//! the map's counts and the target's track (one line per minute).
//!
//! Run with `cargo run -p standoff-targets --example kouvola`.
//! Map data (c) OpenStreetMap contributors, ODbL 1.0, https://www.openstreetmap.org/copyright

use std::sync::Arc;

use glam::DVec2;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_targets::{RoadMotion, RoadNetwork, RoadWalker, TargetError, TargetModel};

const KOUVOLA: &str = include_str!("../../../scenarios/maps/osm-roads-kouvola.geojson");

fn main() -> Result<(), TargetError> {
    let full = RoadNetwork::from_geojson_str(KOUVOLA, None)?;
    let (lon, lat) = full.reference().unwrap_or_default();
    println!("Kouvola extract, metres about ({lon:.5} E, {lat:.5} N):");
    println!(
        "  {} nodes, {} edges ({} one-way), {} intersections, {} dead ends, {} components, {:.1} km of road",
        full.node_count(),
        full.edge_count(),
        full.oneway_count(),
        full.intersection_count(),
        full.dead_end_count(),
        full.component_count(),
        full.total_length_m() / 1000.0,
    );
    // Drive on the strongly connected core, where no one-way street leads off the map.
    let core = Arc::new(full.largest_strong_component()?);
    println!(
        "  strongly connected core: {} nodes, {} edges",
        core.node_count(),
        core.edge_count()
    );

    let motion = RoadMotion {
        speed_min_m_s: 8.0,
        speed_max_m_s: 14.0,
        speed_noise_std_m_s: 1.0,
        u_turn_probability: 0.05,
    };
    let mut rng = Pcg64::seed_from_u64(2026);
    let mut car = RoadWalker::new(core, DVec2::ZERO, motion, &mut rng)?;
    println!("t_s,x_m,y_m,speed_m_s");
    for t in 0..=600 {
        if t % 60 == 0 {
            let s = car.state();
            println!("{t},{:.1},{:.1},{:.1}", s.pos.x, s.pos.y, s.vel.length());
        }
        car.advance(1.0, &mut rng);
    }
    Ok(())
}
