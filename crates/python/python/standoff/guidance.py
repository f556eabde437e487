"""The guidance laws over arrays of states: one Rust loop per call, no per-element Python.

Each element is the scalar law of ``standoff-guidance`` evaluated exactly as the simulator
calls it (``GuidanceLaw::command`` with the UAV relative to the target, eq. 9-10 for the
wind and the target's motion). States are independent: L1, the only law with a memory (its
previous ``eta``), starts afresh at each state.

Laws (``LAWS``): ``lvfg`` (eq. 3-4), ``tvfg`` (eq. 5-7), ``tlvfg`` (the paper's T+LVFG,
section 2.3), ``tlvfg-plus`` (speed schedule and infeasible orbits, not in the paper),
``npfg`` (PX4's NPFG loiter) and ``l1`` (ArduPilot's L1 loiter).
"""

from __future__ import annotations

from typing import Any, NamedTuple, Optional, Tuple

import numpy as np

from . import _standoff

__all__ = ["Command", "LAWS", "MODES", "command", "field"]

#: The law keys.
LAWS: Tuple[str, ...] = tuple(_standoff.LAWS)
#: The mode keys, indexed by ``Command.mode``.
MODES: Tuple[str, ...] = tuple(_standoff.MODES)


class Command(NamedTuple):
    """Commands for an array of states (each field has the states' broadcast shape)."""

    #: Desired heading (rad, counter-clockwise from east, in (-pi, pi]), float64.
    heading_rad: np.ndarray
    #: Desired airspeed (m/s), float64, within the speed limits.
    speed_m_s: np.ndarray
    #: Whether the wind triangle had a solution (else the heading is a best effort), bool.
    feasible: np.ndarray
    #: What the law did, uint8 codes into ``MODES`` (0, ``nominal``, for the paper's laws).
    mode: np.ndarray

    def mode_keys(self) -> np.ndarray:
        """``mode`` as the keys of ``MODES`` (str array)."""
        return np.asarray(MODES)[self.mode]


def _flat(a: np.ndarray, shape: Tuple[int, ...]) -> np.ndarray:
    """One value (broadcast by the Rust loop), or a C-contiguous float64 array of ``shape``
    (numpy's own copy when ``a`` is strided or broadcast: the Rust side then copies it out
    of its buffer with one memcpy)."""
    a = np.asarray(a, dtype=np.float64)
    if a.size == 1:
        return a.reshape(1)
    return np.ascontiguousarray(np.broadcast_to(a, shape))


def _xy(name: str, v: Any) -> Tuple[np.ndarray, np.ndarray]:
    a = np.asarray(v, dtype=np.float64)
    if a.ndim == 0 or a.shape[-1] != 2:
        raise ValueError(f"{name}: expected (..., 2) values (x east, y north), got shape {a.shape}")
    return a[..., 0], a[..., 1]


def command(
    law: str,
    rel_pos: Any,
    heading_rad: Any,
    speed_m_s: Any,
    *,
    radius_m: float,
    target_vel: Any = (0.0, 0.0),
    wind: Any = (0.0, 0.0),
    dt_s: float = 1.0,
    direction: str = "ccw",
    turn_rate_max_deg_s: float = 30.0,
    speed_min_m_s: Optional[float] = None,
    speed_max_m_s: Optional[float] = None,
    min_turn_radius_m: Optional[float] = None,
    infeasible_orbit: str = "receding-horizon",
    nominal_speed_m_s: Optional[float] = None,
) -> Command:
    """Heading and speed commands of ``law`` for arrays of states.

    Parameters (arrays broadcast together; the result has their broadcast shape):

    - ``rel_pos``: UAV position minus target position (m), shape (..., 2).
    - ``heading_rad``: UAV heading (rad, counter-clockwise from east).
    - ``speed_m_s``: UAV airspeed (m/s).
    - ``target_vel``: target ground velocity (m/s), (..., 2); ``wind``: wind velocity
      (m/s, the direction it blows toward), (..., 2).
    - ``radius_m``: standoff radius; ``direction``: ``"ccw"`` or ``"cw"``; ``dt_s``: the
      sample period the law plans for (s).
    - Limits: ``turn_rate_max_deg_s``; ``speed_min_m_s`` and ``speed_max_m_s`` (default:
      ``speed_m_s`` when it is one value, the constant-speed UAV of the paper; required
      otherwise for ``tlvfg-plus`` and ``npfg``, which schedule their airspeed);
      ``min_turn_radius_m`` (optional).
    - ``infeasible_orbit`` (``tlvfg-plus``): ``receding-horizon``, ``turn-limited`` or
      ``adapt-radius``; ``nominal_speed_m_s`` (``npfg``'s nominal airspeed, as the
      scenario's ``speed_m_s``; default: ``speed_m_s`` when it is one value, required
      otherwise).

    Equal, element by element, to the scalar Rust law (``GuidanceLaw::command``); the UAV's
    position is taken as ``rel_pos`` (the target at the origin). Never NaN: degenerate
    input has the Rust law's documented result. Unknown keys raise ValueError.
    """
    rx, ry = _xy("rel_pos", rel_pos)
    tvx, tvy = _xy("target_vel", target_vel)
    wx, wy = _xy("wind", wind)
    hd = np.asarray(heading_rad, dtype=np.float64)
    sp = np.asarray(speed_m_s, dtype=np.float64)
    arrays = [rx, ry, hd, sp, tvx, tvy, wx, wy]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    one_speed = float(sp.reshape(-1)[0]) if sp.size == 1 else None
    if speed_min_m_s is None or speed_max_m_s is None:
        if one_speed is None and law in ("tlvfg-plus", "npfg"):
            raise ValueError(f"{law}: give speed_min_m_s and speed_max_m_s for an array of speeds")
        fallback = one_speed if one_speed is not None else float(np.max(sp))
        speed_min_m_s = fallback if speed_min_m_s is None else speed_min_m_s
        speed_max_m_s = fallback if speed_max_m_s is None else speed_max_m_s
    if nominal_speed_m_s is None:
        if one_speed is None and law == "npfg":
            raise ValueError("npfg: give nominal_speed_m_s for an array of speeds")
        nominal_speed_m_s = one_speed if one_speed is not None else 0.0
    n = int(np.prod(shape, dtype=np.int64))
    flat = [_flat(a, shape) for a in arrays]
    raw = _standoff.command(
        law,
        n,
        *flat,
        float(dt_s),
        float(radius_m),
        direction,
        float(np.deg2rad(turn_rate_max_deg_s)),
        float(speed_min_m_s),
        float(speed_max_m_s),
        None if min_turn_radius_m is None else float(min_turn_radius_m),
        infeasible_orbit,
        float(nominal_speed_m_s),
    )
    # Four arrays viewing the one buffer the Rust loop wrote (no copy).
    return Command(
        np.frombuffer(raw, np.float64, n, 0).reshape(shape),
        np.frombuffer(raw, np.float64, n, 8 * n).reshape(shape),
        np.frombuffer(raw, np.bool_, n, 16 * n).reshape(shape),
        np.frombuffer(raw, np.uint8, n, 17 * n).reshape(shape),
    )


def field(law: str, rel_pos: Any, *, radius_m: float, direction: str = "ccw") -> np.ndarray:
    """The vector field of ``law`` at ``rel_pos`` (m, shape (..., 2)): the desired direction
    of the relative velocity, unit vectors of shape (..., 2), zero where the law defines
    none (what the paper's vector-field figures plot)."""
    rx, ry = _xy("rel_pos", rel_pos)
    shape = rx.shape
    n = int(np.prod(shape, dtype=np.int64))
    ox = np.empty(n, dtype=np.float64)
    oy = np.empty(n, dtype=np.float64)
    _standoff.field(law, n, _flat(rx, shape), _flat(ry, shape), float(radius_m), direction, ox, oy)
    return np.stack([ox.reshape(shape), oy.reshape(shape)], axis=-1)
