"""Scenarios from files and dicts: the same validation, the same scenario, the same
messages; bad input raises ScenarioError naming the key."""

import sys

import pytest

import standoff
from conftest import SCENARIOS, SHIPPED

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    tomllib = pytest.importorskip("tomli")


def as_dict(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def test_every_shipped_scenario_is_tested():
    assert len(SHIPPED) >= 40


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_a_dict_gives_the_scenario_its_toml_file_gives(path):
    from_file = standoff.load_scenario(path)
    from_dict = standoff.load_scenario(as_dict(path), base_dir=SCENARIOS)
    assert from_dict.path.endswith("<dict>") and from_file.path == str(path)
    for attr in ("name", "seed", "dt_s", "steps", "uav_names", "laws", "wind_m_s", "warnings"):
        assert getattr(from_dict, attr) == getattr(from_file, attr), attr
    # The same scenario flies the same run, byte for byte (summary and trajectory).
    a, b = standoff.run(from_file), standoff.run(from_dict)
    assert a.summary_json() == b.summary_json()
    assert a.trajectory_csv() == b.trajectory_csv()


def test_a_file_error_is_the_cli_message_with_line(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (SCENARIOS / "fig12-wind02.toml").read_text().replace("speed_m_s = 14.0", "speed_m_s = -3.0", 1)
    bad.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "speed_m_s = -3.0" in l)
    with pytest.raises(standoff.ScenarioError) as e:
        standoff.load_scenario(bad)
    assert str(e.value) == f"{bad}: uavs[0].speed_m_s: must be > 0, got -3 (line {line})"
    assert e.value.problems == [
        {"file": str(bad), "line": line, "key": "uavs[0].speed_m_s", "message": "must be > 0, got -3"}
    ]
    assert isinstance(e.value, ValueError)


def test_a_dict_error_names_the_key_without_a_line():
    d = as_dict(SCENARIOS / "fig12-wind02.toml")
    d["uavs"][1]["speed_m_s"] = -3.0
    d["wind"]["toward_deg"] = float("nan")
    with pytest.raises(standoff.ScenarioError) as e:
        standoff.load_scenario(d)
    keys = [p["key"] for p in e.value.problems]
    assert "uavs[1].speed_m_s" in keys and "wind.toward_deg" in keys, keys
    assert all(p["line"] is None and p["file"] == "<dict>" for p in e.value.problems)
    assert "<dict>: uavs[1].speed_m_s: must be > 0, got -3" in str(e.value).splitlines()


@pytest.mark.parametrize(
    "edit,key,words",
    [
        (lambda d: d["sim"].__setitem__("dt_s", None), "sim.dt_s", "None is not a scenario value"),
        (lambda d: d["sim"].__setitem__("dt_s", object()), "sim.dt_s", "object is not a scenario value"),
        (lambda d: d["uavs"][0].__setitem__("position_m", [1.0, None]), "uavs[0].position_m[1]", "None"),
        (lambda d: d["sim"].__setitem__("dt_s", "fast"), "sim.dt_s", "invalid type"),
        (lambda d: d["sim"].__setitem__("steps_per_hour", 3), "sim", "unknown field"),
        (lambda d: d["uavs"][0].__setitem__("law", "pid"), "uavs[0].law", "lvfg"),
        (lambda d: d["sim"].__setitem__("seed", 2**70), "sim.seed", "64-bit"),
        (lambda d: d.__setitem__(7, 1), "", "keys must be strings"),
        (lambda d: d["target"].pop("model"), "target.model", "missing"),
    ],
)
def test_bad_values_raise_scenario_error_naming_the_key(edit, key, words):
    d = as_dict(SCENARIOS / "fig12-wind02.toml")
    edit(d)
    with pytest.raises(standoff.ScenarioError) as e:
        standoff.load_scenario(d)
    msg = str(e.value)
    assert words in msg, msg
    if key:
        assert any(p["key"].startswith(key) for p in e.value.problems), e.value.problems


def test_numpy_values_are_plain_values():
    np = pytest.importorskip("numpy")
    d = as_dict(SCENARIOS / "fig12-wind02.toml")
    d["uavs"][0]["position_m"] = np.array([100.0, 100.0])
    d["uavs"][0]["speed_m_s"] = np.float32(14.0)
    d["sim"]["seed"] = np.int64(1)
    a = standoff.run(d)
    b = standoff.run(SCENARIOS / "fig12-wind02.toml")
    assert a.trajectory_csv() == b.trajectory_csv()


def test_scenario_object_api(tmp_path):
    s = standoff.load_scenario(SCENARIOS / "fig12-wind02.toml")
    assert (s.name, s.seed, s.dt_s, s.steps, s.duration_s) == ("fig12-wind02", 1, 1.0, 600, 600.0)
    assert s.uav_names == ["lvfg", "tlvfg"] and s.laws == ["lvfg", "tlvfg"]
    assert s.wind_m_s[0] > 0 > s.wind_m_s[1]
    assert s.with_seed(9).seed == 9 and s.seed == 1
    assert "fig12-wind02" in repr(s) and "[sim]" in s.toml
    # A run of a loaded scenario, of its path and of its seed-9 copy.
    assert standoff.run(s).trajectory_csv() == standoff.run(SCENARIOS / "fig12-wind02.toml").trajectory_csv()
    assert standoff.run(s.with_seed(9)).summary["seed"] == 9
    with pytest.raises(standoff.ScenarioError, match="cannot read the scenario file"):
        standoff.load_scenario(tmp_path / "missing.toml")
    with pytest.raises(TypeError, match="a path, a dict or a standoff.Scenario"):
        standoff.load_scenario(3.5)


def test_help_lists_the_api():
    import pydoc

    text = pydoc.render_doc(standoff, renderer=pydoc.plaintext)
    for name in ("load_scenario", "run", "sweep", "guidance.command", "coverage_probability", "ScenarioError", "to_pandas"):
        assert name in text, name
    for f in (standoff.load_scenario, standoff.run, standoff.sweep, standoff.guidance.command,
              standoff.guidance.field, standoff.coverage_probability, standoff.Run.write):
        assert f.__doc__ and len(f.__doc__) > 80, f
