//! A command loop to profile under `perf record`: 2 * 10^7 `GuidanceLaw::command` calls of
//! one law on the fixed input of the `guidance` bench.
//!
//! `cargo build --profile bench -p standoff-benches --example command_profile`, then
//! `perf record target/release/examples/command_profile tlvfg` (or `lvfg`, `tvfg`).

use std::hint::black_box;

use standoff_benches::{LAWS, fixed_guidance_input, law};

fn main() {
    let key = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "tlvfg".to_owned());
    if !LAWS.contains(&key.as_str()) {
        eprintln!("error: unknown law {key:?}; use one of {LAWS:?}");
        std::process::exit(2);
    }
    let fixed = fixed_guidance_input();
    let l = law(&key);
    let mut sum = 0.0;
    for _ in 0..20_000_000u64 {
        sum += l.command(black_box(&fixed)).heading_rad;
    }
    println!("{key}: sum of headings {sum}");
}
