"""400 mutated scenario dicts: each loads or raises ScenarioError (never another exception,
never a crash), and a value replaced by one of the wrong type is named by its key."""

import math
import random

import pytest

import standoff
from conftest import SCENARIOS
from test_scenario import as_dict

BASES = ["fig12-wind02.toml", "fig14-crossroads-pd07.toml", "obstacle-polygon.toml",
         "plus-fig13-target05-wind02.toml", "fig11-timed-waypoints.toml"]
WRONG_TYPE = [None, "x", [], {}, [1, "a"], {"a": None}, object(), b"bytes", {1: 2}, (1, None)]
BAD_NUMBER = [-1.0, 0.0, -0.0, math.nan, math.inf, -math.inf, 1e308, -(2**63), 2**63 - 1, True, 1e-300]


def leaves(node, path=""):
    """(path, container, key) of every value in a nested dict/list."""
    items = node.items() if isinstance(node, dict) else enumerate(node)
    for k, v in items:
        p = (f"{path}.{k}" if path else k) if isinstance(node, dict) else f"{path}[{k}]"
        yield p, node, k
        if isinstance(v, (dict, list)):
            yield from leaves(v, p)


def mutate(d, rng):
    """One random mutation; returns the key path of a value replaced by a wrong type, else
    None."""
    spots = list(leaves(d))
    path, box, key = rng.choice(spots)
    kind = rng.randrange(6)
    old = box[key]
    if kind == 0 and isinstance(box, dict):
        del box[key]
    elif kind == 1:
        box[key] = rng.choice(BAD_NUMBER)
    elif kind == 2 and isinstance(box, dict):
        box[f"unknown_{rng.randrange(100)}"] = 1.0
    elif kind == 3 and isinstance(old, (int, float)) and not isinstance(old, bool):
        new = rng.choice(WRONG_TYPE)
        box[key] = new
        return path
    elif kind == 4 and isinstance(old, list):
        box[key] = old * rng.randrange(0, 4)
    else:
        box[key] = rng.choice(WRONG_TYPE + BAD_NUMBER)
    return None


@pytest.mark.parametrize("seed", range(400))
def test_mutated_dicts_load_or_raise_scenario_error(seed):
    rng = random.Random(seed)
    d = as_dict(SCENARIOS / BASES[seed % len(BASES)])
    count = 1 + rng.randrange(3)
    wrong = [w for w in (mutate(d, rng) for _ in range(count)) if w is not None]
    try:
        s = standoff.load_scenario(d, base_dir=SCENARIOS)
    except standoff.ScenarioError as e:
        assert str(e) and e.problems, e
        assert all(p["file"].endswith("<dict>") and p["line"] is None for p in e.problems)
        if wrong and count == 1:
            # The one mutation put a value of the wrong type: its key is named (or a key
            # inside it, for a list or dict).
            assert any(p["key"].startswith(wrong[0]) for p in e.problems), (wrong, str(e))
        return
    # (With several mutations a later one may have removed the wrong value again.)
    assert not (wrong and count == 1), f"{wrong} of the wrong type was accepted"
    assert s.steps >= 1
