"""The vectorised laws against the scalar Rust laws (one state per call, and the commands
the simulator flew), their broadcasting, and Prop. 4 against the lens-area formula."""

import math

import numpy as np
import pytest

import standoff
from standoff import guidance
from conftest import SCENARIOS

LAWS = ["lvfg", "tvfg", "tlvfg", "tlvfg-plus", "npfg", "l1"]


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    r = rng.uniform(0.0, 400.0, n)
    phi = rng.uniform(-math.pi, math.pi, n)
    rel = np.stack([r * np.cos(phi), r * np.sin(phi)], axis=-1)
    heading = rng.uniform(-math.pi, math.pi, n)
    speed = rng.uniform(10.0, 20.0, n)
    target = rng.normal(0.0, 4.0, (n, 2))
    wind = rng.normal(0.0, 5.0, (n, 2))
    return rel, heading, speed, target, wind


LIMITS = dict(speed_min_m_s=10.0, speed_max_m_s=20.0, turn_rate_max_deg_s=30.0)


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("direction", ["ccw", "cw"])
def test_vectorised_equals_one_state_at_a_time(law, direction):
    n = 60 if law == "tlvfg-plus" else 400
    rel, heading, speed, target, wind = random_states(n, 17)
    kw = dict(radius_m=30.0, direction=direction, dt_s=1.0, nominal_speed_m_s=14.0, **LIMITS)
    many = guidance.command(law, rel, heading, speed, target_vel=target, wind=wind, **kw)
    assert many.heading_rad.shape == (n,) and many.feasible.dtype == np.bool_
    assert many.mode.dtype == np.uint8
    for i in range(n):
        one = guidance.command(law, rel[i], heading[i], speed[i], target_vel=target[i], wind=wind[i], **kw)
        assert one.heading_rad.shape == ()
        got = (many.heading_rad[i], many.speed_m_s[i], many.feasible[i], many.mode[i])
        want = (float(one.heading_rad), float(one.speed_m_s), bool(one.feasible), int(one.mode))
        assert got == want, (law, i)
    assert np.isfinite(many.heading_rad).all() and np.isfinite(many.speed_m_s).all()
    assert (many.speed_m_s >= 10.0).all() and (many.speed_m_s <= 20.0).all()
    assert (np.abs(many.heading_rad) <= math.pi).all()


# The commands the simulator flew, recomputed from its trajectory: the same bits.
FLOWN = [
    ("fig12-wind02.toml", None),  # lvfg and tlvfg, stationary target, wind
    ("fig13-target05-wind02.toml", None),  # a moving target
    ("plus-fig12-wind13.toml", None),  # tlvfg-plus in a 13 m/s wind, speed 10-20 m/s
]


@pytest.mark.parametrize("name,_", FLOWN)
def test_vectorised_equals_the_commands_the_simulator_flew(name, _):
    import tomllib

    with open(SCENARIOS / name, "rb") as f:
        doc = tomllib.load(f)
    scenario = standoff.load_scenario(SCENARIOS / name)
    run = standoff.run(scenario)
    t = run.trajectory
    target = np.stack([t["target_x_m"], t["target_y_m"]], axis=-1)
    target_vel = np.stack([t["target_vx_m_s"], t["target_vy_m_s"]], axis=-1)
    for i, uav in enumerate(doc["uavs"]):
        if uav["law"] == "l1":
            continue
        pos = np.stack([t[f"uav{i}_x_m"], t[f"uav{i}_y_m"]], axis=-1)
        speed = t[f"uav{i}_speed_m_s"]
        if uav["law"] not in ("tlvfg-plus", "npfg"):
            speed = np.full_like(speed, uav["speed_m_s"])  # the nominal speed, as the loop gives
        cmd = guidance.command(
            uav["law"], pos - target, t[f"uav{i}_heading_rad"], speed,
            target_vel=target_vel, wind=scenario.wind_m_s, dt_s=scenario.dt_s,
            radius_m=uav["standoff_radius_m"], direction=uav.get("direction", "ccw"),
            turn_rate_max_deg_s=uav["turn_rate_max_deg_s"],
            speed_min_m_s=uav.get("speed_min_m_s", uav["speed_m_s"]),
            speed_max_m_s=uav.get("speed_max_m_s", uav["speed_m_s"]),
            nominal_speed_m_s=uav["speed_m_s"],
        )
        assert np.array_equal(cmd.heading_rad, t[f"uav{i}_cmd_heading_rad"]), (name, i)
        assert np.array_equal(cmd.speed_m_s, t[f"uav{i}_cmd_speed_m_s"]), (name, i)
        assert np.array_equal(cmd.feasible, t[f"uav{i}_feasible"]), (name, i)
        if f"uav{i}_mode" in t:
            assert list(cmd.mode_keys()) == list(t[f"uav{i}_mode"]), (name, i)


def test_broadcasting_and_strided_inputs():
    xs, ys = np.meshgrid(np.linspace(-200, 200, 7), np.linspace(-150, 150, 5))
    rel = np.stack([xs, ys], axis=-1)  # (5, 7, 2)
    c = guidance.command("tlvfg", rel, 0.5, 14.0, radius_m=40.0, wind=(3.0, -1.0))
    assert c.heading_rad.shape == (5, 7)
    # Per-row headings broadcast against the grid; a transposed (strided) grid.
    h = np.linspace(-1, 1, 7)
    c2 = guidance.command("tlvfg", rel, h, 14.0, radius_m=40.0, wind=(3.0, -1.0))
    for j in range(7):
        one = guidance.command("tlvfg", rel[:, j], h[j], 14.0, radius_m=40.0, wind=(3.0, -1.0))
        assert np.array_equal(c2.heading_rad[:, j], one.heading_rad)
    ct = guidance.command("tlvfg", rel.transpose(1, 0, 2), 0.5, 14.0, radius_m=40.0, wind=(3.0, -1.0))
    assert np.array_equal(ct.heading_rad, c.heading_rad.T)
    assert guidance.command("lvfg", np.zeros((0, 2)), 0.0, 14.0, radius_m=30.0).heading_rad.shape == (0,)


def test_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="lvfg"):
        guidance.command("pid", (100.0, 0.0), 0.0, 14.0, radius_m=30.0)
    with pytest.raises(ValueError, match="ccw"):
        guidance.command("lvfg", (100.0, 0.0), 0.0, 14.0, radius_m=30.0, direction="left")
    with pytest.raises(ValueError, match="rel_pos"):
        guidance.command("lvfg", [1.0, 2.0, 3.0], 0.0, 14.0, radius_m=30.0)
    with pytest.raises(ValueError):
        guidance.command("lvfg", np.zeros((4, 2)), np.zeros(3), 14.0, radius_m=30.0)
    with pytest.raises(ValueError, match="speed_min_m_s"):
        guidance.command("npfg", np.zeros((3, 2)), 0.0, np.array([12.0, 14.0, 16.0]), radius_m=30.0)
    with pytest.raises(ValueError, match="nominal_speed_m_s"):
        guidance.command("npfg", np.zeros((3, 2)), 0.0, np.array([12.0, 14.0, 16.0]), radius_m=30.0,
                         speed_min_m_s=10.0, speed_max_m_s=20.0)
    # Degenerate input: finite, never NaN.
    c = guidance.command("tlvfg", [[0.0, 0.0], [np.nan, 1.0], [1e300, -1e300]], np.nan, 14.0, radius_m=30.0)
    assert np.isfinite(c.heading_rad).all() and np.isfinite(c.speed_m_s).all()


def test_lvfg_field_is_tangent_on_the_circle_and_unit():
    phi = np.linspace(-math.pi, math.pi, 13)
    on = 30.0 * np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    f = guidance.field("lvfg", on, radius_m=30.0)
    # Eq. 3 on the circle: the counter-clockwise tangent (-sin, cos).
    assert np.allclose(f, np.stack([-np.sin(phi), np.cos(phi)], axis=-1), atol=1e-12)
    cw = guidance.field("lvfg", on, radius_m=30.0, direction="cw")
    assert np.allclose(cw, -f, atol=1e-12)
    grid = np.random.default_rng(3).uniform(-300, 300, (500, 2))
    for law in LAWS:
        g = guidance.field(law, grid, radius_m=30.0)
        norms = np.linalg.norm(g, axis=-1)
        assert np.all((np.abs(norms - 1.0) < 1e-9) | (norms == 0.0)), law


def lens_probability(rc, rt, d):
    """Area of the intersection of two discs over the uncertainty disc's (the textbook
    circle-circle intersection, written independently of the Rust code)."""
    if d >= rc + rt:
        return 0.0
    if d <= abs(rc - rt):
        return min(rc, rt) ** 2 / rt**2
    a = rc**2 * math.acos((d * d + rc * rc - rt * rt) / (2 * d * rc))
    b = rt**2 * math.acos((d * d + rt * rt - rc * rc) / (2 * d * rt))
    c = 0.5 * math.sqrt((-d + rc + rt) * (d + rc - rt) * (d - rc + rt) * (d + rc + rt))
    return (a + b - c) / (math.pi * rt**2)


def test_coverage_probability_is_prop4_over_arrays():
    rng = np.random.default_rng(5)
    rc = rng.uniform(5, 100, 2000)
    rt = rng.uniform(5, 100, 2000)
    d = rng.uniform(0, 250, 2000)
    p = standoff.coverage_probability(rc, rt, d)
    want = np.array([lens_probability(*x) for x in zip(rc, rt, d)])
    assert np.allclose(p, want, atol=1e-9, rtol=0)
    assert ((p >= 0) & (p <= 1)).all()
    # Broadcasting: one field of view against a grid of distances and radii.
    grid = standoff.coverage_probability(50.0, np.array([[10.0], [40.0]]), np.linspace(0, 120, 9))
    assert grid.shape == (2, 9) and grid[0, 0] == 1.0 and grid[0, -1] == 0.0
    assert standoff.coverage_probability(50.0, 0.0, [10.0, 60.0]).tolist() == [1.0, 0.0]
    assert standoff.coverage_probability(np.nan, 1.0, 1.0) == 0.0
