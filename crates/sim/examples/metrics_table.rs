//! Runs scenario files and prints one row per UAV: the metrics the paper comparison uses.
//!
//! `cargo run --release -p standoff-sim --example metrics_table -- scenarios/fig12-*.toml`

use std::path::Path;
use std::process::ExitCode;

fn cell(v: Option<f64>) -> String {
    v.map_or_else(|| "null".to_owned(), |x| format!("{x:.3}"))
}

fn main() -> ExitCode {
    let paths: Vec<String> = std::env::args().skip(1).collect();
    if paths.is_empty() {
        eprintln!("usage: metrics_table SCENARIO.toml...");
        return ExitCode::from(2);
    }
    println!(
        "| scenario | uav | law | standoff_rms_m | asb_m | fov_fraction | time_to_orbit_s | efficiency | estimation_rms_m | min_obstacle_clearance_m | flags |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut code = ExitCode::SUCCESS;
    for path in &paths {
        let scenario = match standoff_sim::load_scenario(Path::new(path)) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                code = ExitCode::from(2);
                continue;
            }
        };
        let result = standoff_sim::run(&scenario);
        for u in &result.summary.uavs {
            let m = &u.metrics;
            let flags: Vec<&str> = u.flags.iter().map(|f| f.name()).collect();
            println!(
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                result.summary.name,
                u.name,
                u.law,
                cell(m.standoff_rms_m),
                cell(m.asb_m),
                cell(m.fov_fraction),
                cell(m.time_to_orbit_s),
                cell(m.efficiency),
                cell(m.estimation_rms_m),
                cell(m.min_obstacle_clearance_m),
                flags.join(" ")
            );
        }
    }
    code
}
