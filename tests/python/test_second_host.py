"""A second, independent FMI host: fmi-sim (the rust-fmi project's simulator, `cargo install
fmi-sim`) flies the packaged FMU from the command line; its apogee and impact time must
equal fmpy's for the same parameters.

fmi-sim is found as $FMI_SIM, else on PATH, else in <repo>/.tools/bin (where
scripts/setup-tests installs it). A missing binary fails the test: CI installs it.
"""

from __future__ import annotations

import csv
import subprocess
from pathlib import Path

import pytest
from fmpy import simulate_fmu

from rocket_harness.paths import fmi_sim

def fly_fmi_sim(fmu: str, tmp_path: Path, start: dict[str, float]) -> dict[str, float]:
    """Run fmi-sim's co-simulation to impact; return the last output row."""
    out = tmp_path / "fmi_sim.csv"
    # fmi-sim communicates at its output points: with --step 0.1 alone it stepped every 0.05 s
    # (2,113 rows to impact), with --output-interval 0.1 too every 0.1 s, as fmpy below.
    args = [fmi_sim(), "--model", fmu, "-o", str(out), "co-simulation", "-f", "200", "--step", "0.1",
            "--output-interval", "0.1"]
    for name, value in start.items():
        args += ["--init-values", f"{name}={value}"]
    subprocess.run(args, check=True, capture_output=True, timeout=120)
    with out.open() as f:
        rows = list(csv.DictReader(f))
    return {k: (float(v) if v not in ("true", "false") else v == "true") for k, v in rows[-1].items()}


CASES = {
    "default": {},
    "heavier, rippled thrust": {"m0": 40.0, "a[1]": 500.0, "b[2]": -300.0},
    "drag and a 3 m rail": {"CD": 0.35, "rail_length": 3.0},
}


@pytest.mark.parametrize("case", CASES)
def test_fmi_sim_flies_the_fmu_like_fmpy(fmu_path, tmp_path, case):
    start = CASES[case]
    last = fly_fmi_sim(fmu_path, tmp_path, start)
    result = simulate_fmu(fmu_path, stop_time=200, output_interval=0.1, start_values=start,
                          output=["h_max", "t_apogee"])
    # Same library, parameters, integrator tolerance and communication grid: the two hosts drive
    # the same integrator steps, so they agree to rounding (measured: 1.6e-11 m and 1e-14 s on
    # the default case), and both stop at the same ground impact. A communication point ends an
    # integrator step, so on different grids they would differ by the integrator's error
    # instead (fmi-sim at 0.05 s against fmpy at 0.1 s: 7.5e-7 m and 1.4e-9 s at rel_tol 1e-8).
    assert last["apogee_reached"] is True
    assert abs(last["h_max"] - result["h_max"][-1]) < 1e-8, (last["h_max"], result["h_max"][-1])
    assert abs(last["t_apogee"] - result["t_apogee"][-1]) < 1e-11
    assert abs(last["time"] - result["time"][-1]) < 1e-6, "both end at ground impact"
    assert last["h"] == 0.0


def test_fmi_sim_sets_a_switch_by_its_number(fmu_path, tmp_path):
    """The switches are FMI 2.0 Integers: fmi-sim sets after_impact = 2 (rest) by number and
    flies past the impact (about 106 s) to its stop time, landed, to fmpy's apogee. (An item
    name, `after_impact=rest`, it drops without a word: the flight then ends at the impact.)"""
    start = {"after_impact": 2}
    last = fly_fmi_sim(fmu_path, tmp_path, start)
    result = simulate_fmu(fmu_path, stop_time=200, output_interval=0.1, start_values=start,
                          output=["h_max", "landed"])
    assert last["time"] == pytest.approx(200.0) and result["time"][-1] == pytest.approx(200.0)
    assert last["landed"] is True and bool(result["landed"][-1])
    assert last["h"] == 0.0
    assert abs(last["h_max"] - result["h_max"][-1]) < 1e-8, (last["h_max"], result["h_max"][-1])
