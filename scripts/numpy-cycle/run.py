"""Runs the numpy/filterpy planning cycle and standoff's `cycle_timing` side by side,
interleaved in one process, and prints the ratio per case.

Usage (see run.sh, which makes the virtual environment and builds the example):
    taskset -c 1 python run.py --standoff target/release/examples/cycle_timing [--rounds 5]

Each round times one numpy cycle (a fresh copy of the tracked state, the copy not timed;
wall time and the process's CPU time, which a loaded machine inflates less), then runs `cycle_timing REPEATS --cycle-only` (its own minimum over REPEATS cycles per
case, each from a fresh clone). The table gives the minimum over the rounds of each, the
load average seen during the rounds, and numpy's time over standoff's per case.
"""

import argparse
import os
import subprocess
import time

import numpy as np

import numpy_cycle as nc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--standoff", required=True, help="path of the cycle_timing example binary")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=20, help="cycles per case per round (Rust)")
    args = ap.parse_args()

    rng = np.random.default_rng(2026)
    g, state, uav, z = nc.tracked_state(rng)
    numpy_ms = []
    numpy_cpu_ms = []
    rust_ms = {}
    loads = [os.getloadavg()[0]]
    for _ in range(args.rounds):
        s = nc.copy_state(state)
        t, c = time.perf_counter(), time.process_time()
        nc.cycle(g, s, uav, z, rng)
        numpy_ms.append((time.perf_counter() - t) * 1e3)
        numpy_cpu_ms.append((time.process_time() - c) * 1e3)
        out = subprocess.run(
            [args.standoff, str(args.repeats), "--cycle-only"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        for line in out.splitlines():
            name, ms = line.split()
            rust_ms.setdefault(name, []).append(float(ms))
        loads.append(os.getloadavg()[0])

    affinity = sorted(os.sched_getaffinity(0))
    best_numpy = min(numpy_ms)
    best_cpu = min(numpy_cpu_ms)
    print(
        f"cores {affinity}, {args.rounds} rounds, load average (1 min) "
        f"{min(loads):.2f}-{max(loads):.2f}; numpy {np.__version__}"
    )
    print(f"numpy cycle: min {best_numpy:.0f} ms wall (rounds: {', '.join(f'{x:.0f}' for x in numpy_ms)})")
    print(f"numpy cycle: min {best_cpu:.0f} ms CPU (rounds: {', '.join(f'{x:.0f}' for x in numpy_cpu_ms)})")
    print()
    print("| case | standoff full cycle (min wall) | numpy (min wall) | ratio | numpy (min CPU) | ratio |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, ms in rust_ms.items():
        best = min(ms)
        print(
            f"| {name} | {best:.2f} ms | {best_numpy:.0f} ms | {best_numpy / best:.0f}x "
            f"| {best_cpu:.0f} ms | {best_cpu / best:.0f}x |"
        )


if __name__ == "__main__":
    main()
