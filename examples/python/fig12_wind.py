"""Regenerates the paper's Figure 12 (LVFG and T+LVFG about a stationary target in winds of
1, 2, 13 and 14 m/s toward -45 deg) from the `standoff` Python package with matplotlib.

    python examples/python/fig12_wind.py [OUT.png]     # default: fig12_wind.png

What a notebook would hold: load each shipped scenario, run it, plot the arrays.
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # write a file; in a notebook leave this out and call plt.show()
import matplotlib.pyplot as plt
import numpy as np

import standoff

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"
PANELS = ["fig12-wind01", "fig12-wind02", "fig12-wind13", "fig12-wind14"]


def main(out: str) -> None:
    fig, axes = plt.subplots(2, 2, figsize=(10, 10))
    for ax, name in zip(axes.flat, PANELS):
        scenario = standoff.load_scenario(SCENARIOS / f"{name}.toml")
        run = standoff.run(scenario)
        t = run.trajectory
        for i, uav in enumerate(run.summary["uavs"]):
            rms = uav["metrics"]["standoff_rms_m"]
            ax.plot(t[f"uav{i}_x_m"], t[f"uav{i}_y_m"], lw=1.0,
                    label=f"{uav['law']} (RMS {rms:.1f} m)" if rms is not None else uav["law"])
        ax.plot(t["target_x_m"][:1], t["target_y_m"][:1], "k*", ms=10, label="target")
        r = run.standoff_radii_m[0]
        phi = np.linspace(0.0, 2.0 * np.pi, 200)
        ax.plot(r * np.cos(phi), r * np.sin(phi), "k--", lw=0.8, label=f"standoff circle, {r:g} m")
        wind = np.hypot(*scenario.wind_m_s)
        ax.set_title(f"{name}: wind {wind:g} m/s toward -45 deg")
        ax.set_xlabel("x east (m)")
        ax.set_ylabel("y north (m)")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Figure 12: LVFG and T+LVFG in wind (standoff Python package)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "fig12_wind.png")
