"""Sweeps from Python against `standoff sweep`: the same files byte for byte, whatever the
thread count; the arrays' dtypes; bad grids raise ScenarioError."""

import json
import subprocess

import numpy as np
import pytest

import standoff
from conftest import SCENARIOS

GRID_TOML = '\n[sweep]\nseeds = 3\n"uavs[0].speed_m_s" = [12.0, 14.0]\n"wind.speed_m_s" = [0.0, 2.0]\n'
GRID = {"seeds": 3, "uavs[0].speed_m_s": [12.0, 14.0], "wind.speed_m_s": [0.0, 2.0]}


@pytest.fixture(scope="module")
def campaign(tmp_path_factory, cli):
    """fig11-kinematic-wind with a [sweep] table, and the CLI's files for it."""
    root = tmp_path_factory.mktemp("sweep")
    path = root / "campaign.toml"
    path.write_text((SCENARIOS / "fig11-kinematic-wind.toml").read_text() + GRID_TOML)
    out = root / "cli"
    subprocess.run([cli, "sweep", str(path), "--out", str(out)], check=True, capture_output=True)
    return path, out


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_sweep_equals_the_cli_byte_for_byte(campaign, tmp_path, threads):
    path, cli_out = campaign
    calls = []
    result = standoff.sweep(path, threads=threads, progress=lambda done, total: calls.append((done, total)))
    result.write(tmp_path)
    for f in ("runs.csv", "stats.csv", "sweep.json"):
        assert (tmp_path / f).read_bytes() == (cli_out / f).read_bytes(), f
    assert calls[0] == (0, 12) and calls[-1] == (12, 12)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))


def test_a_grid_dict_runs_the_same_runs(campaign):
    path, cli_out = campaign
    from_grid = standoff.sweep(SCENARIOS / "fig11-kinematic-wind.toml", grid=GRID, progress=False)
    # The grid is written into the TOML text, so only the campaign fingerprint differs.
    assert from_grid.runs_csv() == (cli_out / "runs.csv").read_text()
    assert from_grid.stats_csv() == (cli_out / "stats.csv").read_text()
    m = json.loads((cli_out / "sweep.json").read_text())
    m.pop("fingerprint")
    mine = dict(from_grid.manifest)
    mine.pop("fingerprint")
    assert mine == m


def test_sweep_arrays_and_dtypes(campaign):
    path, _ = campaign
    s = standoff.sweep(path, progress=False)
    assert len(s) == 12 and repr(s).startswith("Sweep(")
    r = s.runs
    assert r["run"].tolist() == list(range(12)) and r["run"].dtype == np.int64
    assert r["seed"].dtype == np.int64 and r["point"].tolist() == [p // 3 for p in range(12)]
    assert r["uavs[0].speed_m_s"].dtype == np.float64
    assert sorted(set(r["wind.speed_m_s"].tolist())) == [0.0, 2.0]
    for flag in s.manifest["flag_columns"]:
        assert r[flag].dtype == np.bool_, flag
    for metric in s.manifest["metric_columns"]:
        assert r[metric].dtype == np.float64, metric
    st = s.stats
    assert st["metric"].dtype.kind == "U" and st["n"].dtype == np.int64
    assert st["mean"].dtype == np.float64 and len(st["point"]) == 4 * (
        len(s.manifest["flag_columns"]) + len(s.manifest["metric_columns"]))


def test_tqdm_bar_when_tqdm_is_installed(campaign, capsys):
    pytest.importorskip("tqdm")
    path, _ = campaign
    standoff.sweep(path, threads=1)
    assert "12/12" in capsys.readouterr().err


def test_bad_grid_raises_scenario_error_naming_the_key():
    with pytest.raises(standoff.ScenarioError) as e:
        standoff.sweep(SCENARIOS / "fig11-kinematic-wind.toml", grid={"uavs[0].speed_m_s": [14.0, -1.0]}, progress=False)
    assert "uavs[0].speed_m_s" in str(e.value) and "sweep point 1" in str(e.value)
    with pytest.raises(standoff.ScenarioError, match="sweep.seeds"):
        standoff.sweep(SCENARIOS / "fig11-kinematic-wind.toml", grid={"seeds": None}, progress=False)
    with pytest.raises(ValueError, match="threads"):
        standoff.sweep(SCENARIOS / "fig11-kinematic-wind.toml", grid={"seeds": 2}, threads=0, progress=False)
