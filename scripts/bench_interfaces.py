"""One flight of the paper's rocket to ground impact through each interface of the FMU, timed
side by side in one run with fmpy's `simulate_fmu` (the way a user flies it):

- FMI 2.0 co-simulation: the FMU's own integrator, one communication step to the impact
  (output_interval = stop time), at the FMU's default rel_tol 1e-8 and at 1e-10;
- FMI 2.0 model exchange: fmpy's CVode over the FMU's equations and event indicators, at
  relative_tolerance 1e-10 (the accuracy issue 17 asks for: h_max within 1 mm) and 1e-6;
- FMI 3.0 co-simulation and model exchange, when target/fmu/Rocket3DOF-fmi3.fmu exists.

Each archive is extracted once; the figure is the median of `--repeats` whole
`simulate_fmu` calls (reading the model description, instantiate, initialize, fly, free: for
co-simulation the reading is most of it), with h_max and its difference to
the co-simulation flight at rel_tol 1e-13. Ratios are against FMI 2.0 co-simulation at its
default tolerance in the same run.

    .venv/bin/python scripts/bench_interfaces.py [--repeats 20] [--json target/bench/interfaces.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

REPO = Path(__file__).resolve().parents[1]
FMU2 = REPO / "target" / "fmu" / "Rocket3DOF.fmu"
FMU3 = REPO / "target" / "fmu" / "Rocket3DOF-fmi3.fmu"
STOP = 200.0


def fly(unzipdir: str, fmi_type: str, **kwargs) -> float:
    """One flight to impact; returns h_max."""
    if fmi_type == "CoSimulation":
        kwargs.setdefault("output_interval", STOP)
    result = simulate_fmu(unzipdir, fmi_type=fmi_type, stop_time=STOP, output=["h_max"],
                          **kwargs)
    return float(result[-1]["h_max"])


def flight_loop(unzipdir: str, version: int, flights: int) -> tuple[float, float]:
    """The flight alone: one instance kept alive, per flight fmi?Reset, initialization and one
    communication step to the impact, then h_max read (what an optimizer or a campaign does);
    the median time per flight over `flights`, and h_max."""
    md = read_model_description(unzipdir)
    vr = {v.name: v.valueReference for v in md.modelVariables}["h_max"]
    ident = md.coSimulation.modelIdentifier
    cls = FMU2Slave if version == 2 else FMU3Slave
    fmu = cls(guid=md.guid if version == 2 else md.instantiationToken, unzipDirectory=unzipdir,
              modelIdentifier=ident, instanceName="bench")
    fmu.instantiate()
    times, h_max = [], None
    for _ in range(flights):
        t0 = time.perf_counter()
        fmu.reset()
        if version == 2:
            fmu.setupExperiment(tolerance=1e-8, startTime=0.0)
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            try:
                fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=STOP)
            except Exception:  # fmi2Discard at the impact
                pass
            h_max = fmu.getReal([vr])[0]
        else:
            fmu.enterInitializationMode(tolerance=1e-8, startTime=0.0)
            fmu.exitInitializationMode()
            fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=STOP)
            h_max = fmu.getFloat64([vr])[0]
        times.append(time.perf_counter() - t0)
    fmu.terminate()
    fmu.freeInstance()
    return statistics.median(times), h_max


def timed(repeats: int, fn) -> tuple[float, float]:
    times, value = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), value


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    dirs = {2: extract(str(FMU2))}
    if FMU3.exists():
        dirs[3] = extract(str(FMU3))
    # (simulate_fmu passes its relative_tolerance to fmi2SetupExperiment, which the FMU's
    # integrator takes before its rel_tol parameter.)
    reference = fly(dirs[2], "CoSimulation", relative_tolerance=1e-13)
    cases = [
        ("FMI 2.0 co-simulation, rel_tol 1e-8 (default)", 2, "CoSimulation",
         {"relative_tolerance": 1e-8}),
        ("FMI 2.0 co-simulation, rel_tol 1e-10", 2, "CoSimulation",
         {"relative_tolerance": 1e-10}),
        ("FMI 2.0 model exchange, fmpy CVode rtol 1e-10", 2, "ModelExchange",
         {"solver": "CVode", "relative_tolerance": 1e-10, "output_interval": STOP}),
        ("FMI 2.0 model exchange, fmpy CVode rtol 1e-6", 2, "ModelExchange",
         {"solver": "CVode", "relative_tolerance": 1e-6, "output_interval": STOP}),
    ]
    if 3 in dirs:
        cases += [
            ("FMI 3.0 co-simulation, rel_tol 1e-8 (default)", 3, "CoSimulation",
             {"relative_tolerance": 1e-8}),
            ("FMI 3.0 model exchange, fmpy CVode rtol 1e-10", 3, "ModelExchange",
             {"solver": "CVode", "relative_tolerance": 1e-10, "output_interval": STOP}),
        ]
    rows = []
    for name, version, fmi_type, kwargs in cases:
        try:
            wall, h_max = timed(args.repeats, lambda: fly(dirs[version], fmi_type, **kwargs))
        except Exception as e:  # an interface this build does not provide
            print(f"{name}: not run ({e})")
            continue
        rows.append({"name": name, "wall_s": wall, "h_max": h_max,
                     "error_m": h_max - reference})
    base = rows[0]["wall_s"]
    print(f"one flight to impact through fmpy simulate_fmu, median of {args.repeats}; "
          f"h_max reference (co-simulation, rel_tol 1e-13) {reference:.6f} m")
    for r in rows:
        r["ratio"] = r["wall_s"] / base
        print(f"  {r['name']:50s} {r['wall_s'] * 1e3:8.2f} ms  {r['ratio']:6.2f}x  "
              f"h_max error {r['error_m']:+.2e} m")
    loops = []
    for version in sorted(dirs):
        wall, h_max = flight_loop(dirs[version], version, 20 * args.repeats)
        loops.append({"name": f"FMI {version}.0 co-simulation, instance kept, rel_tol 1e-8",
                      "wall_s": wall, "h_max": h_max, "error_m": h_max - reference})
    print(f"the flight alone (one instance, reset + initialize + one doStep + get, median of "
          f"{20 * args.repeats}):")
    for r in loops:
        r["ratio"] = r["wall_s"] / loops[0]["wall_s"]
        print(f"  {r['name']:50s} {r['wall_s'] * 1e6:8.1f} us  {r['ratio']:6.2f}x  "
              f"h_max error {r['error_m']:+.2e} m")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"reference_h_max": reference, "rows": rows,
                                         "flight_loop": loops}, indent=1))


if __name__ == "__main__":
    main()
