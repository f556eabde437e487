"""Long runs release the GIL (another Python thread makes progress meanwhile) and stop on
Ctrl-C (SIGINT) with KeyboardInterrupt."""

import subprocess
import sys
import threading
import time

import standoff
from conftest import SCENARIOS
from test_scenario import as_dict


def long_scenario(duration_s):
    d = as_dict(SCENARIOS / "fig14-crossroads-pd07.toml")
    d["sim"]["duration_s"] = duration_s
    # Keep at most about 10^4 samples.
    d["sim"]["record_every_steps"] = max(1, int(duration_s / d["sim"]["dt_s"]) // 10_000)
    return d


def test_another_thread_runs_during_a_run():
    scenario = standoff.load_scenario(long_scenario(3000.0), base_dir=SCENARIOS)
    span = {}

    def work():
        span["start"] = time.perf_counter()
        standoff.run(scenario)
        span["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    inside = [x for x in ticks if span["start"] < x < span["end"]]
    # With the GIL held for the whole run this thread could not tick inside it.
    assert len(inside) >= 20, (len(inside), span)


def test_a_second_run_in_a_thread_gives_the_same_bytes():
    scenario = standoff.load_scenario(SCENARIOS / "fig14-crossroads.toml")
    results = [None, None]

    def work(i):
        results[i] = standoff.run(scenario).trajectory_csv()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0] == results[1] == standoff.run(scenario).trajectory_csv()


CTRL_C = r"""
import os, signal, sys, threading, standoff
sys.path.insert(0, {tests!r})
from test_threads import long_scenario
scenario = standoff.load_scenario(long_scenario({duration}), base_dir={base!r})
threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    standoff.{call}
except KeyboardInterrupt:
    print("interrupted")
else:
    print("finished")
"""


def ctrl_c(call, duration_s):
    script = CTRL_C.format(tests=str(SCENARIOS.parent / "crates" / "python" / "tests"),
                           base=str(SCENARIOS), call=call, duration=duration_s)
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    return p


def test_ctrl_c_stops_a_long_run():
    # 9 * 10^6 steps: far longer than the timeout of this test.
    p = ctrl_c("run(scenario)", 9_000_000.0)
    assert p.returncode == 0 and p.stdout.strip() == "interrupted", (p.stdout, p.stderr)


def test_ctrl_c_stops_a_sweep():
    # 10^4 runs of 3000 steps: far longer than the timeout (a sweep stops between runs).
    p = ctrl_c('sweep(scenario, grid={"seeds": 10000}, threads=2, progress=False)', 3000.0)
    assert p.returncode == 0 and p.stdout.strip() == "interrupted", (p.stdout, p.stderr)
