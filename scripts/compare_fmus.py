#!/usr/bin/env python3
"""Two builds of Rocket3DOF.fmu side by side through fmpy, the loop of scripts/bench.py's
"FMU via fmpy, snapshot" row: restore the snapshot, set the 25 Fourier coefficients, one
doStep to the apogee, read the summary; each FMU at its own default rel_tol, then both at
1e-8 and 1e-10.

    .venv/bin/python scripts/compare_fmus.py OLD.fmu NEW.fmu

(for example the FMU of an older commit built in a git worktree against target/fmu/).
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import timeit

from rocket_harness.fmu import RocketFMU

FOURIER = ["a0"] + [f"a[{k}]" for k in range(1, 13)] + [f"b[{k}]" for k in range(1, 13)]
SUMMARY = ["h_max", "t_apogee", "fuel_used"]


def main(paths: list[str]) -> None:
    for path in paths:
        model = RocketFMU(path, unzipdir=tempfile.mkdtemp())
        for tol in (None, 1e-8, 1e-10):
            inst = model.instance()
            inst.initialize({"end_at_apogee": True, **({} if tol is None else {"rel_tol": tol})})
            inst.snapshot()
            fly = inst.flight(FOURIER, SUMMARY)
            values = [model.start("a0")] + [0.0] * (len(FOURIER) - 1)
            h_max = fly(values)[0]
            n = 2000
            times = [t / n for t in timeit.repeat(lambda: fly(values), number=n, repeat=7)]
            label = f"default ({model.start('rel_tol'):g})" if tol is None else f"{tol:g}"
            print(f"{path}: rel_tol {label}: min {min(times) * 1e6:.1f} us, median "
                  f"{statistics.median(times) * 1e6:.1f} us, h_max {h_max:.6f} m")
            inst.free()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
