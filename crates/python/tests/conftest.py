"""Shared fixtures of the standoff pytest suite: the repository, the shipped scenarios and
the `standoff` CLI binary the package's outputs are compared with."""

import os
import pathlib
import shutil

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = REPO / "scenarios"
SHIPPED = sorted(SCENARIOS.glob("*.toml"))


@pytest.fixture(scope="session")
def repo() -> pathlib.Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> str:
    """The `standoff` binary: $STANDOFF_CLI, else the workspace's release or debug build."""
    env = os.environ.get("STANDOFF_CLI")
    candidates = [env] if env else []
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    candidates += [str(target / "release" / "standoff"), str(target / "debug" / "standoff")]
    for c in candidates:
        if c and os.access(c, os.X_OK):
            return c
    found = shutil.which("standoff")
    if found:
        return found
    pytest.fail("no standoff CLI binary: build it (cargo build --release -p standoff-cli) or set STANDOFF_CLI")
