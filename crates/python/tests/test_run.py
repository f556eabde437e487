"""Runs from Python against the CLI: the same files byte for byte, and the trajectory's
arrays (columns, dtypes, values) against trajectory.csv."""

import csv
import io
import json
import subprocess

import numpy as np
import pytest

import standoff
from conftest import SCENARIOS

# One scenario of each kind of output: two UAVs, moving target, particles with the horizon
# search on a road map, obstacles, tlvfg-plus (its mode column), Kouvola's road target, a team that
# loses a member (phase, circle, alive).
CASES = [
    ("fig12-wind02.toml", None),
    ("fig13-target05-wind02.toml", 7),
    ("fig14-crossroads-pd07.toml", 3),
    ("obstacle-on-orbit.toml", None),
    ("plus-fig12-wind13.toml", 11),
    ("road-kouvola.toml", 2),
    ("team4-loses-one-phase.toml", None),  # [team]: phase, circle, alive
]


def cli_files(cli, scenario, out, seed=None):
    path = scenario
    if seed is not None:
        # The CLI takes the seed from the file: a copy with `sim.seed` replaced.
        text = scenario.read_text()
        assert "seed = " in text
        lines = [f"seed = {seed}" if l.strip().startswith("seed =") else l for l in text.splitlines()]
        path = out.parent / f"{scenario.stem}-seed{seed}.toml"
        path.write_text("\n".join(lines) + "\n")
        for m in ("maps",):
            link = out.parent / m
            if not link.exists():
                link.symlink_to(SCENARIOS / m)
    subprocess.run([cli, "run", str(path), "--out", str(out), "--no-replay"], check=True,
                   capture_output=True)
    return path


@pytest.mark.parametrize("name,seed", CASES)
def test_write_equals_the_cli_byte_for_byte(cli, tmp_path, name, seed):
    scenario = SCENARIOS / name
    cli_out = tmp_path / "cli" / "out"
    cli_out.parent.mkdir()
    path = cli_files(cli, scenario, cli_out, seed)
    py_out = tmp_path / "py"
    run = standoff.run(scenario, seed=seed)
    written = run.write(py_out)
    assert sorted(p.rsplit("/", 1)[1] for p in written) == ["summary.json", "trajectory.csv"]
    for f in ("trajectory.csv", "summary.json"):
        ours, theirs = (py_out / f).read_bytes(), (cli_out / f).read_bytes()
        # The summary names the scenario, which for the CLI's copy is its stem too.
        assert ours == theirs, f"{name} seed {seed}: {f} differs"
    assert run.trajectory_csv() == (cli_out / "trajectory.csv").read_text()
    assert run.summary == json.loads((cli_out / "summary.json").read_text())
    assert path.exists()


def test_same_seed_same_bytes_other_seed_other_target():
    a = standoff.run(SCENARIOS / "fig14-crossroads.toml", seed=5)
    b = standoff.run(SCENARIOS / "fig14-crossroads.toml", seed=5)
    c = standoff.run(SCENARIOS / "fig14-crossroads.toml", seed=6)
    assert a.trajectory_csv() == b.trajectory_csv()
    assert a.summary["seed"] == 5 and c.summary["seed"] == 6
    assert not np.array_equal(a.trajectory["target_x_m"], c.trajectory["target_x_m"])


def read_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


BOOL_SUFFIXES = ("_in_fov", "_detected", "_feasible", "_searching", "_avoiding", "_alive")


@pytest.mark.parametrize("name,seed", CASES)
def test_trajectory_arrays_match_the_csv_columns_dtypes_and_values(name, seed):
    run = standoff.run(SCENARIOS / name, seed=seed)
    traj = run.trajectory
    head, rows = read_csv(run.trajectory_csv())
    n_uavs = len(run.summary["uavs"])
    extra = [f"uav{i}_{c}" for i in range(n_uavs) for c in ("cmd_speed_m_s", "heading_rad", "cmd_heading_rad")]
    # Every CSV column, in the CSV's order, plus the commanded speeds and radian headings.
    assert [c for c in traj if c not in extra] == head
    assert all(c in traj for c in extra)
    n = len(rows)
    for j, col in enumerate(head):
        a = traj[col]
        assert a.shape == (n,), col
        cells = [r[j] for r in rows]
        if col.endswith(BOOL_SUFFIXES):
            assert a.dtype == np.bool_, col
            assert list(a) == [c == "1" for c in cells], col
        elif col.endswith("_modes"):
            assert a.dtype == np.int64, col
            assert list(a) == [int(c) for c in cells], col
        elif col.endswith("_mode"):
            assert a.dtype.kind == "U", col
            assert list(a) == cells, col
            assert set(cells) <= set(standoff.guidance.MODES)
        else:
            assert a.dtype == np.float64, col
            want = np.array([float(c) if c else np.nan for c in cells])
            assert np.array_equal(np.isnan(a), np.isnan(want)), col
            # The CSV rounds to 6 decimals (and prints -0 as 0).
            ok = ~np.isnan(a)
            assert np.all(np.abs(a[ok] - want[ok]) <= 5.0000001e-7 + 1e-15 * np.abs(want[ok])), col
    assert not any(np.isnan(traj[c]).any() for c in ("t_s", "uav0_x_m", "uav0_cmd_heading_deg"))
    for c in extra:
        assert traj[c].dtype == np.float64 and np.isfinite(traj[c]).all()
    for i in range(n_uavs):
        assert np.allclose(np.degrees(traj[f"uav{i}_heading_rad"]), traj[f"uav{i}_heading_deg"], atol=1e-9, rtol=0)


def test_summary_is_the_json_summary_as_a_dict():
    run = standoff.run(SCENARIOS / "fig12-wind02.toml")
    s = run.summary
    assert s == json.loads(run.summary_json())
    assert [u["name"] for u in s["uavs"]] == ["lvfg", "tlvfg"]
    assert s["steps"] == 600 and s["dt_s"] == 1.0
    # T+LVFG holds the 30 m circle in a 2 m/s wind better than LVFG (the paper's fig12).
    rms = {u["name"]: u["metrics"]["standoff_rms_m"] for u in s["uavs"]}
    assert rms["tlvfg"] < rms["lvfg"], rms
    assert run.standoff_radii_m == [30.0, 30.0]
    assert "Run('fig12-wind02', 600 steps, seed 1)" == repr(run)


def test_to_pandas_when_pandas_is_installed():
    pd = pytest.importorskip("pandas")
    run = standoff.run(SCENARIOS / "fig12-wind02.toml")
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == list(run.trajectory)
    assert len(df) == 601 and df["uav1_in_fov"].dtype == bool


def test_roads_of_a_road_target():
    run = standoff.run(SCENARIOS / "fig14-crossroads.toml")
    roads = run.roads_m
    assert roads.ndim == 3 and roads.shape[1:] == (2, 2) and len(roads) > 0
    assert standoff.run(SCENARIOS / "fig12-wind02.toml").roads_m.shape == (0, 2, 2)


def test_write_into_a_file_path_raises_oserror_and_leaves_nothing(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    run = standoff.run(SCENARIOS / "fig05-rho0.toml")
    with pytest.raises(OSError, match="cannot write the outputs"):
        run.write(blocker)
    assert blocker.read_text() == "x"
