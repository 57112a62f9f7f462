"""Fig. 6 of the paper, redone: altitude and speed vs time, FMU vs JSBSim.

    .venv/bin/python -m rocket_harness.jsbsim_fig6 [--fmu PATH] [--dt 2e-4] [--out PNG]

Writes ``target/verification/jsbsim_fig6.png`` (created if needed). Top panels: h(t)
and V(t) to apogee for the neutral thrust curve, FMU (geopotential ISA) against JSBSim
on the flat planet, with JSBSim on its default rotating WGS84 Earth as a thin line for
scale. Bottom panels: the differences JSBSim - FMU (flat: left axis, orange; WGS84:
right axis, blue). Without an FMU (not built yet) the
scipy reference of ``jsbsim_rocket`` stands in for it and the legend says so.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

from . import jsbsim_rocket as jr
from . import paths

DEFAULT_OUT = paths.REPO / "target" / "verification" / "jsbsim_fig6.png"


def _difference(other: jr.Flight, base: jr.Flight, key: str):
    """(t, other - base) of series ``key`` on base's times up to the earlier apogee."""
    t = base.t[base.t <= other.t[-1]]
    return t, np.interp(t, other.t, getattr(other, key)) - np.interp(
        t, base.t, getattr(base, key))


def write_fig6(fmu_path: str | os.PathLike | None = None, out: Path = DEFAULT_OUT,
               dt: float = 2e-4, profile: jr.Profile | None = None) -> Path:
    """Fly the FMU (or the reference) and JSBSim, plot, save the PNG; return its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    profile = profile or jr.neutral()
    if fmu_path is not None and Path(fmu_path).is_file():
        base, base_label = jr.fly_fmu(str(fmu_path), profile), "FMU (fmpy, geopotential ISA)"
    else:
        base, base_label = jr.reference(profile), "scipy reference (no FMU built yet)"
    flat = jr.fly(profile, dt, "flat")
    earth = jr.fly(profile, dt, "default")

    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True,
                           gridspec_kw=dict(height_ratios=(3, 1.4)))
    for col, (key, unit) in enumerate((("h", "m"), ("V", "m/s"))):
        ax[0, col].plot(base.t, getattr(base, key), "k-", lw=2.2, label=base_label)
        ax[0, col].plot(flat.t, getattr(flat, key), "--", color="tab:orange", lw=1.6,
                        label=f"JSBSim, flat planet, dt = {dt:g} s")
        ax[0, col].plot(earth.t, getattr(earth, key), ":", color="tab:blue", lw=1.2,
                        label="JSBSim, default WGS84 Earth")
        ax[0, col].set_ylabel(f"{key} ({unit})")
        twin = ax[1, col].twinx()
        for a, other, style, color, name in ((ax[1, col], flat, "-", "tab:orange", "flat"),
                                             (twin, earth, ":", "tab:blue", "WGS84")):
            a.plot(*_difference(other, base, key), style, color=color, lw=1.3)
            a.set_ylabel(f"JSBSim {name} - base, {key} ({unit})", color=color, fontsize=8)
            a.tick_params(axis="y", colors=color)
        ax[1, col].set_xlabel("t (s)")
        ax[1, col].axhline(0.0, color="grey", lw=0.6)
        for a in ax[:, col]:
            a.grid(alpha=0.3)
    ax[0, 0].legend(loc="lower right", fontsize=8)
    fig.suptitle(
        f"Sounding rocket, {profile.name} thrust: apogee {base.apogee:.2f} m (base), "
        f"JSBSim flat {flat.apogee:.2f} m ({flat.apogee - base.apogee:+.2f}), "
        f"WGS84 {earth.apogee:.2f} m ({earth.apogee - base.apogee:+.2f})", fontsize=10)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=str(paths.fmu_path()), help="default $ROCKET_FMU, else target/fmu/Rocket3DOF.fmu")
    parser.add_argument("--dt", type=float, default=2e-4)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = parser.parse_args()
    print(write_fig6(args.fmu, args.out, args.dt))


if __name__ == "__main__":
    main()
