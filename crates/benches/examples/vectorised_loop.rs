//! The Rust loop of the Python package's `guidance.command` alone: the 10^6 states of
//! `standoff_benches::vectorised`, law `LAW` evaluated `REPS` times; prints the fastest
//! pass. With `REPS = 0` it only builds the states (the baseline for instruction counts:
//! `valgrind --tool=callgrind`, see `docs/performance.md`, section Python).
//!
//! ```sh
//! cargo run --release -p standoff-benches --example vectorised_loop -- tlvfg 7
//! ```

use std::hint::black_box;
use std::time::Instant;

use standoff_benches::vectorised::{N, fill, law, outputs, states};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let key = args.get(1).map_or("tlvfg", String::as_str);
    let reps: usize = args.get(2).and_then(|r| r.parse().ok()).unwrap_or(7);
    let Some(command) = law(key) else {
        eprintln!("unknown law {key:?}");
        std::process::exit(2);
    };
    let inputs = states();
    let mut out = outputs(N);
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        let start = Instant::now();
        fill(&*command, black_box(&inputs), &mut out);
        best = best.min(start.elapsed().as_secs_f64());
    }
    black_box(&out);
    if reps > 0 {
        println!(
            "{key:6} {:8.1} ns/state  ({:.1} ms for 10^6)",
            best / N as f64 * 1e9,
            best * 1e3
        );
    }
}
