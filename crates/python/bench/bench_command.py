"""Times standoff.guidance.command on 10^6 states, the states of the Rust reference bench
`vectorised_1e6` (crates/benches/benches/vectorised.rs), best of `--repeat` calls.

    python crates/python/bench/bench_command.py [--repeat 7] [--law tlvfg]

`--repeat 0` only builds the states: the baseline of an instruction count (callgrind,
docs/performance.md).

Prints one line per law: nanoseconds per state. Compare with
`cargo bench -p standoff-benches --bench vectorised` (docs/performance.md, section Python).
"""

import argparse
import math
import time

import numpy as np

import standoff

N = 1_000_000


def states():
    i = np.arange(N, dtype=np.int64)
    gx, gy = (i % 1000).astype(np.float64), (i // 1000).astype(np.float64)
    rel = np.stack([-300.0 + 600.0 * gx / 999.0, -300.0 + 600.0 * gy / 999.0], axis=-1)
    heading = np.modf(i * 0.618034)[0] * 2.0 * math.pi - math.pi
    return rel, heading


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=7, help="calls per law (0: only build the states)")
    p.add_argument("--law", action="append", help="a law key (repeatable; default: all five)")
    args = p.parse_args()
    rel, heading = states()
    wind = (math.sqrt(2.0), -math.sqrt(2.0))
    for law in args.law or ("lvfg", "tvfg", "tlvfg", "npfg", "l1"):
        if args.repeat == 0:
            continue
        best = math.inf
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            standoff.guidance.command(law, rel, heading, 14.0, radius_m=30.0, wind=wind, dt_s=1.0)
            best = min(best, time.perf_counter() - t0)
        print(f"{law:6s} {best / N * 1e9:8.1f} ns/state  ({best * 1e3:.1f} ms for 10^6)")


if __name__ == "__main__":
    main()
