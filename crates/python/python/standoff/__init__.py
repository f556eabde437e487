"""standoff: fixed-wing UAV standoff tracking with T+LVFG guidance, from Python.

The Rust simulator of the `standoff` workspace as a Python package: scenarios from TOML
files or dicts, runs whose trajectories come back as numpy arrays, Monte Carlo sweeps, and
the guidance laws over arrays of states. Units are SI and every name carries its unit
(``speed_m_s``, ``heading_deg``); angles are counter-clockwise from east.

API
---
load_scenario(source, base_dir=None) -> Scenario
    A scenario from a TOML file or from a dict with the same keys (docs/scenario-format.md),
    validated by the simulator's own code; problems raise ScenarioError.
run(scenario, seed=None) -> Run
    One simulation (the GIL released; Ctrl-C stops it). ``run.summary`` (the JSON summary as
    a dict), ``run.trajectory`` (numpy arrays per column), ``run.to_pandas()``,
    ``run.write(out_dir)`` (the CLI's trajectory.csv and summary.json, byte for byte).
sweep(scenario, grid=None, threads=None, progress=None) -> Sweep
    The Monte Carlo sweep of the scenario's ``[sweep]`` table (or ``grid``), on a thread
    pool; ``sweep.runs`` and ``sweep.stats`` as arrays, a tqdm bar when tqdm is installed.
guidance.command(law, rel_pos, heading_rad, speed_m_s, ...) -> guidance.Command
    The laws (lvfg, tvfg, tlvfg, tlvfg-plus, npfg, l1) over arrays of states, one Rust loop.
guidance.field(law, rel_pos, radius_m) -> ndarray
    The laws' vector fields, for quiver plots.
coverage_probability(fov_radius_m, uncertainty_radius_m, distance_m) -> ndarray
    Prop. 4 of the paper (eq. 13-16) over arrays.
ScenarioError
    Raised for a bad scenario: one line per problem, ``<file>: <key>: <what> (line N)``.

Example
-------
>>> import standoff
>>> run = standoff.run("scenarios/fig12-wind02.toml")      # doctest: +SKIP
>>> run.summary["uavs"][1]["metrics"]["standoff_rms_m"]    # doctest: +SKIP
>>> x, y = run.trajectory["uav1_x_m"], run.trajectory["uav1_y_m"]   # doctest: +SKIP
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Union

import numpy as np

from . import _standoff, guidance
from ._standoff import Scenario, ScenarioError

__all__ = [
    "Run",
    "Scenario",
    "ScenarioError",
    "Sweep",
    "coverage_probability",
    "guidance",
    "load_scenario",
    "run",
    "sweep",
]

__version__ = "0.1.0"

ScenarioSource = Union[str, "os.PathLike[str]", Mapping[str, Any], Scenario]


def _path_or_none(p: Optional[Union[str, "os.PathLike[str]"]]) -> Optional[str]:
    return None if p is None else os.fspath(p)


def load_scenario(
    source: ScenarioSource, base_dir: Optional[Union[str, "os.PathLike[str]"]] = None
) -> Scenario:
    """Loads and validates a scenario.

    ``source`` is a path to a TOML scenario file, a dict with the keys of such a file (the
    same nesting: ``{"sim": {"dt_s": 1.0, ...}, "uavs": [{...}], "target": {...}}``), or a
    Scenario (returned as is). A dict is written as TOML and checked by the same code as a
    file, so it is valid exactly when the file would be. ``base_dir`` is the folder relative
    map paths are read from (default: the file's folder, or the current folder for a
    dict); a relative path ``source`` is taken under it.

    Raises ScenarioError naming the file (``<dict>`` for a dict), the key and, for a file,
    the line of every problem; ``err.problems`` lists them as dicts. Values that are not
    TOML (None, objects) are problems too, named by their key.
    """
    return _standoff.load_scenario(_scenario_arg(source), _path_or_none(base_dir))


def _scenario_arg(source: ScenarioSource) -> Any:
    if isinstance(source, (Scenario, dict)):
        return source
    if isinstance(source, Mapping):
        return dict(source)
    if isinstance(source, (str, os.PathLike)):
        return os.fspath(source)
    return source


def _column(kind: str, data: Any) -> np.ndarray:
    if kind == "U":
        return np.array(data, dtype=str)
    return np.frombuffer(data, dtype=np.dtype(kind)).copy()


class Run:
    """The results of one run (from :func:`run`).

    Attributes
    ----------
    summary : dict
        The JSON summary (``summary.json``): name, steps, duration_s, dt_s, seed,
        target_model, flags, warnings, ``metrics`` (with one UAV) and ``uavs`` (each with
        name, law, standoff_radius_m, flags, metrics; null metrics are None).
    trajectory : dict of str to numpy.ndarray
        One array per column of ``trajectory.csv``, same names and units, at full
        precision: float64 for numbers (NaN where the CSV has an empty field), bool for the
        0/1 flags, int64 for ``uav<i>_modes``, str for ``uav<i>_mode``; also
        ``uav<i>_cmd_speed_m_s``, ``uav<i>_heading_rad`` and ``uav<i>_cmd_heading_rad``
        (the headings in radians, as the simulator holds them). CSV columns in the CSV's
        order, the extra ones after each UAV's ``ref_y_m``.
    standoff_radii_m : list of float
        Each UAV's standoff radius (m).
    roads_m : numpy.ndarray
        Road segments of a road target's map, shape (n, 2, 2) (m); empty otherwise.
    """

    def __init__(self, raw: Any) -> None:
        self._raw = raw
        self._summary: Optional[Dict[str, Any]] = None
        self._trajectory: Optional[Dict[str, np.ndarray]] = None

    @property
    def summary(self) -> Dict[str, Any]:
        if self._summary is None:
            self._summary = json.loads(self._raw.summary_json())
        return self._summary

    @property
    def trajectory(self) -> Dict[str, np.ndarray]:
        if self._trajectory is None:
            self._trajectory = {
                name: _column(kind, data) for name, kind, data in self._raw.columns()
            }
        return self._trajectory

    @property
    def standoff_radii_m(self) -> list:
        return list(self._raw.standoff_radii_m())

    @property
    def roads_m(self) -> np.ndarray:
        return np.array(self._raw.roads_m(), dtype=np.float64).reshape(-1, 2, 2)

    def summary_json(self) -> str:
        """The summary as the text of ``summary.json``."""
        return self._raw.summary_json()

    def trajectory_csv(self) -> str:
        """The trajectory as the text of ``trajectory.csv``."""
        return self._raw.trajectory_csv()

    def to_pandas(self) -> Any:
        """The trajectory as a pandas DataFrame (needs pandas, which standoff does not
        require: ImportError otherwise)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Run.to_pandas() needs pandas: pip install pandas") from e
        return pd.DataFrame(self.trajectory)

    def write(self, out_dir: Union[str, "os.PathLike[str]"]) -> list:
        """Writes ``trajectory.csv`` and ``summary.json`` into ``out_dir`` (created if
        needed), atomically, byte for byte what ``standoff run --out`` writes for them
        (the CLI's SVG plot and replay page are the CLI's own). Returns the paths."""
        return self._raw.write(os.fspath(out_dir))

    def __repr__(self) -> str:
        s = self.summary
        return f"Run({s['name']!r}, {s['steps']} steps, seed {s['seed']})"


def run(
    scenario: ScenarioSource,
    seed: Optional[int] = None,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> Run:
    """Runs a scenario (a Scenario, a path or a dict, as :func:`load_scenario` takes) with
    ``seed`` (default: its ``sim.seed``) and returns its :class:`Run`.

    The same scenario and seed give the same results, bit for bit. The GIL is released
    during the run (other Python threads go on); Ctrl-C (SIGINT) stops it within about
    0.05 s with KeyboardInterrupt.
    """
    return Run(_standoff.run(_scenario_arg(scenario), seed, _path_or_none(base_dir)))


def _parse_csv(text: Optional[str], ints: Sequence[str], bools: Sequence[str]) -> Dict[str, np.ndarray]:
    import csv
    import io

    if not text:
        return {}
    rows = list(csv.reader(io.StringIO(text)))
    head, body = rows[0], rows[1:]
    out: Dict[str, np.ndarray] = {}
    for j, name in enumerate(head):
        cells = [r[j] for r in body]
        if name in ints:
            out[name] = np.array([int(c) for c in cells], dtype=np.int64)
        elif name in bools:
            out[name] = np.array([c == "1" for c in cells], dtype=bool)
        else:
            try:
                out[name] = np.array([float(c) if c else np.nan for c in cells], dtype=np.float64)
            except ValueError:
                out[name] = np.array(cells, dtype=str)
    return out


class Sweep:
    """The results of a sweep (from :func:`sweep`).

    Attributes
    ----------
    runs : dict of str to numpy.ndarray
        ``runs.csv`` as arrays: run, point, seed (int64), the swept keys (float64, or str
        for text values), the flags (bool) and the metrics (float64, NaN for null), one
        element per run in run order.
    stats : dict of str to numpy.ndarray
        ``stats.csv`` as arrays: point (int64), the swept keys, metric (str), n (int64),
        mean, std, ci95_low, ci95_high (float64, NaN where empty).
    manifest : dict
        ``sweep.json``.
    """

    def __init__(self, raw: Any) -> None:
        self._raw = raw
        self.manifest: Dict[str, Any] = json.loads(raw.manifest_json())
        self.runs = _parse_csv(
            raw.runs_csv(), ["run", "point", "seed"], self.manifest["flag_columns"]
        )
        self.stats = _parse_csv(raw.stats_csv(), ["point", "n"], [])

    def runs_csv(self) -> str:
        """``runs.csv`` as ``standoff sweep`` writes it."""
        return self._raw.runs_csv()

    def stats_csv(self) -> Optional[str]:
        """``stats.csv`` as ``standoff sweep`` writes it."""
        return self._raw.stats_csv()

    def write(self, out_dir: Union[str, "os.PathLike[str]"]) -> list:
        """Writes runs.csv, stats.csv and sweep.json into ``out_dir`` atomically, as
        ``standoff sweep --out`` does. Returns the paths."""
        return self._raw.write(os.fspath(out_dir))

    def to_pandas(self) -> Any:
        """``runs`` as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.runs)

    def __len__(self) -> int:
        return int(self.manifest["total_runs"])

    def __repr__(self) -> str:
        return f"Sweep({self.manifest['scenario']!r}, {len(self)} runs)"


def _default_progress(total_hint: str) -> Optional[Callable[[int, int], None]]:
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    bar: Dict[str, Any] = {}

    def update(done: int, total: int) -> None:
        if "bar" not in bar:
            bar["bar"] = tqdm(total=total, desc=total_hint, unit="run")
        b = bar["bar"]
        b.update(done - b.n)
        if done >= total:
            b.close()

    return update


def sweep(
    scenario: ScenarioSource,
    grid: Optional[Mapping[str, Any]] = None,
    threads: Optional[int] = None,
    progress: Union[bool, Callable[[int, int], None], None] = None,
    base_dir: Optional[Union[str, "os.PathLike[str]"]] = None,
) -> Sweep:
    """Runs the Monte Carlo sweep of ``scenario``: its ``[sweep]`` table, or ``grid`` (the
    same keys: ``{"seeds": 10, "uavs[0].speed_m_s": [12.0, 14.0]}``) in its place.

    Every grid point is validated before anything runs (ScenarioError otherwise). The runs
    go on ``threads`` threads (default: one per core) without the GIL; the results do not
    depend on the thread count and equal ``standoff sweep``'s files. ``progress``: a
    callable ``progress(done, total)``, called from this thread about every 0.1 s; True
    or None (default) shows a tqdm bar when tqdm is installed (terminals and notebooks)
    and nothing otherwise; False shows nothing. Ctrl-C stops the sweep.
    """
    if progress is None or progress is True:
        cb = _default_progress("sweep")
    elif progress is False:
        cb = None
    else:
        cb = progress
    raw = _standoff.sweep(
        _scenario_arg(scenario),
        None if grid is None else dict(grid),
        threads,
        cb,
        _path_or_none(base_dir),
    )
    return Sweep(raw)


def coverage_probability(
    fov_radius_m: Any, uncertainty_radius_m: Any, distance_m: Any
) -> np.ndarray:
    """Prop. 4 (eq. 13-16): the probability that a field of view of radius ``fov_radius_m``
    at ``distance_m`` from the centre of a uniform disc of radius ``uncertainty_radius_m``
    holds the target, over broadcast arrays (float64 result of the broadcast shape).

    Edges as ``standoff_predict::coverage_probability``: NaN input gives 0, negative radii
    count as 0, the distance's sign is ignored, a zero uncertainty radius gives 1 inside
    the field of view and 0 outside.
    """
    args = [np.asarray(a, dtype=np.float64) for a in (fov_radius_m, uncertainty_radius_m, distance_m)]
    shape = np.broadcast_shapes(*(a.shape for a in args))
    flat = [guidance._flat(a, shape) for a in args]
    n = int(np.prod(shape, dtype=np.int64))
    out = np.empty(n, dtype=np.float64)
    _standoff.coverage_probability(n, *flat, out)
    return out.reshape(shape)
