#!/usr/bin/env python3
"""The optimizer end to end: `apogee optimize` on issue 19's cases beside the fmpy SLSQP example.

Cases (each `apogee optimize --quiet --no-out --json`): the paper's (Fourier n = 6, peak 2x
neutral), `--formulation free`, `--max-g-load 20`, `--max-q 150000`; and
`examples/optimize_fmpy.py` (fmpy + scipy SLSQP on the FMU's gradient, its stage 1 only).
With `--before BIN` the same cases also run on another `apogee` binary (a build of an earlier
commit), interleaved with this tree's: run k of every binary and of the fmpy example, then
run k + 1, so that the machine's load (it may be shared) falls on all alike.

For each case and binary: the apogee, the FMU flights, the JSON's wall_s, flight_s (time in
FMU flights) and qp_s (time in the QP solver), median and best of the runs, stage 1's flights
and wall time, the re-flown g_load_max and q_max, whether the limits are met, and the
gradients used (for the limits too). Written to target/bench/optimize.txt and
target/bench/optimize.json.

    .venv/bin/python scripts/bench_optimize.py [--runs 5] [--before PATH] [--apogee PATH]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CASES = {
    "paper": [],
    "free": ["--formulation", "free"],
    "max-g-load 20": ["--max-g-load", "20"],
    "max-q 150000": ["--max-q", "150000"],
}


def run_apogee(binary: Path, args: list, out: Path) -> dict:
    subprocess.run([str(binary), "optimize", "--quiet", "--no-out", *args, "--json", str(out)],
                   check=True, stdout=subprocess.DEVNULL)
    return json.loads(out.read_text())


def run_fmpy(python: str, fmu: Path, out: Path) -> dict:
    subprocess.run([python, str(REPO / "examples" / "optimize_fmpy.py"), "--fmu", str(fmu),
                    "--json", str(out)], check=True, stdout=subprocess.DEVNULL)
    return json.loads(out.read_text())


def summary(runs: list) -> dict:
    """Medians and bests of a case's runs (the first run's apogee and flights: they repeat)."""
    first = runs[0]
    med = lambda key: statistics.median(r[key] for r in runs)
    # flight_s and qp_s are new with issue 19: a binary from before has neither (None).
    med_new = lambda key: med(key) if all(key in r for r in runs) else None
    stage1 = [r["stages"][1] for r in runs]
    return {
        "apogee_m": first["apogee_m"],
        "flights": first["flights"],
        "gradient_flights": first.get("gradient_flights"),
        "wall_s_median": med("wall_s"),
        "wall_s_best": min(r["wall_s"] for r in runs),
        "flight_s_median": med_new("flight_s"),
        "qp_s_median": med_new("qp_s"),
        "stage1_flights": stage1[0]["flights"],
        "stage1_apogee_m": stage1[0]["apogee_m"],
        "stage1_wall_s_median": statistics.median(s["wall_s"] for s in stage1),
        "g_load_max": first.get("g_load_max"),
        "q_max_pa": first.get("q_max_pa"),
        "limits_met": first.get("limits", {}).get("met"),
        "gradients": first.get("gradients"),
    }


def fmpy_summary(runs: list) -> dict:
    first = runs[0]
    stage1 = [r["starts"][0] for r in runs]
    return {
        "apogee_m": first["apogee_m"],
        "flights": first["flights"],
        "wall_s_median": statistics.median(r["wall_s"] for r in runs),
        "wall_s_best": min(r["wall_s"] for r in runs),
        "stage1_flights": stage1[0]["flights"],
        "stage1_wall_s_median": statistics.median(s["wall_s"] for s in stage1),
    }


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--apogee", type=Path, default=REPO / "target" / "release" / "apogee")
    p.add_argument("--before", type=Path, default=None, help="another apogee binary to compare")
    p.add_argument("--fmu", type=Path, default=REPO / "target" / "fmu" / "Rocket3DOF.fmu",
                   help="the FMU the fmpy example flies")
    p.add_argument("--python", default=sys.executable, help="the Python with fmpy and scipy")
    p.add_argument("--out", type=Path, default=REPO / "target" / "bench")
    args = p.parse_args(argv)
    binaries = {"after": args.apogee}
    if args.before:
        binaries = {"before": args.before, **binaries}
    raw = {b: {c: [] for c in CASES} for b in binaries}
    fmpy = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.json"
        for _ in range(args.runs):
            for case, case_args in CASES.items():
                for name, binary in binaries.items():
                    raw[name][case].append(run_apogee(binary, case_args, out))
            fmpy.append(run_fmpy(args.python, args.fmu, out))
    results = {b: {c: summary(r) for c, r in cases.items()} for b, cases in raw.items()}
    results["optimize_fmpy.py"] = fmpy_summary(fmpy)
    lines = [f"apogee optimize, {args.runs} runs each, interleaved (median wall; best in brackets)", ""]
    header = (f"{'case':15} {'binary':7} {'apogee m':>10} {'flights':>8} {'wall s':>16} {'flight s':>9}"
              f" {'qp s':>7} {'stage 1':>16} {'g_load_max':>10} {'q_max Pa':>9} {'met':>5}  gradients")
    lines.append(header)
    opt = lambda x, width, digits: f"{x:{width}.{digits}f}" if x is not None else f"{'-':>{width}}"
    for case in CASES:
        for name in binaries:
            r = results[name][case]
            g = r["gradients"] or {}
            limits = g.get("limits") or {}
            grads = g.get("method", "")
            if limits:
                grads += f"; limits: {limits.get('method')}"
            lines.append(
                f"{case:15} {name:7} {r['apogee_m']:10.3f} {r['flights']:8d} "
                f"{r['wall_s_median']:7.3f} ({r['wall_s_best']:.3f}) {opt(r['flight_s_median'], 9, 3)} "
                f"{opt(r['qp_s_median'], 7, 3)} {r['stage1_flights']:4d} fl {r['stage1_wall_s_median']:.3f} s "
                f"{r['g_load_max']:10.4f} {r['q_max_pa']:9.0f} {str(r['limits_met']):>5}  {grads}")
    f = results["optimize_fmpy.py"]
    lines.append(
        f"{'paper':15} {'fmpy':7} {f['apogee_m']:10.3f} {f['flights']:8d} "
        f"{f['wall_s_median']:7.3f} ({f['wall_s_best']:.3f}) {'':9} {'':7} "
        f"{f['stage1_flights']:4d} fl {f['stage1_wall_s_median']:.3f} s  (examples/optimize_fmpy.py, SLSQP)")
    if "before" in results:
        lines.append("")
        for case in CASES:
            b, a = results["before"][case], results["after"][case]
            lines.append(f"{case:15} after / before: wall {a['wall_s_median'] / b['wall_s_median']:.3f}, "
                         f"flights {a['flights'] / b['flights']:.3f}"
                         + (f", qp_s {a['qp_s_median'] / max(b['qp_s_median'], 1e-12):.4f}"
                            if b["qp_s_median"] is not None else ""))
    a = results["after"]["paper"]
    lines.append(f"paper stage 1 / fmpy's SLSQP: wall {a['stage1_wall_s_median'] / f['stage1_wall_s_median']:.3f}, "
                 f"flights {a['stage1_flights']} / {f['stage1_flights']}")
    text = "\n".join(lines)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "optimize.txt").write_text(text + "\n")
    (args.out / "optimize.json").write_text(json.dumps({"results": results, "raw": raw, "fmpy": fmpy}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
