"""examples/optimize_fmpy.py (fmpy + scipy SLSQP) against the Rust optimizer `apogee optimize`.

Both solve the paper's case (section 2.2.1 / 2.4: n = 6 Fourier harmonics, omega = 2 pi /
t_burn, fuel fixed, 0 <= F <= 2x neutral thrust, coefficients within +-1e5 N) through the same
FMU.  The example runs on a small budget (one start, the neutral curve, as the paper's first
stage); the Rust CLI runs with two starts.  Checked:

* the neutral apogees agree to 1e-6 m (same FMU, same integrator tolerance: a wiring check);
* the optimum apogees agree within APOGEE_TOL_M, and both gain the paper's ~2.5 %;
* the Python curve, re-flown here through fmpy's simulate_fmu, delivers the apogee the example
  reported and burns exactly m_fuel (FMU output fuel_used, and the integral of F computed here
  from the coefficients) to 1e-6 kg;
* the Python curve stays >= -1e-3 N and <= the peak bound + 1e-3 N on a fine grid;
* both curves have the paper's V shape: near zero in the middle third, at the peak at both ends.

Tolerance on the optimum (measured on the 2-core dev machine, fmpy 0.3.32, scipy 1.17.1): the
example reaches 13014.9311 m from the neutral start (68 SLSQP iterations, 1887 flights), the Rust
CLI 13014.9306 m (--starts 2, and the same with its default 12 starts); an earlier Rust build of
the same day gave 13014.9300 m, and its first stage alone 13014.9231 m.  Twelve SLSQP starts of
the example spread over 0.1 mm.  The apogee is flat near the optimum (the two curves differ by
up to 20 N on the low arc for 0.5 mm of apogee), so what is left is each optimizer's stopping
point.  APOGEE_TOL_M = 0.1 m is 200x the measured difference and 10x the worst Rust shortfall
seen, yet 8e-6 relative: 60x tighter than 0.05 % and 3000x smaller than the 320 m gain.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "optimize_fmpy.py"
RUST_CLI = REPO / "target" / "release" / "apogee"

HARMONICS = 6
PEAK_RATIO = 2.0
MAXITER = 100  # SLSQP converges from the neutral curve in ~70 iterations (~1 s, ~1900 flights)
FLIGHT_BUDGET = 10_000  # flights are deterministic: a runtime guard that does not depend on the machine

APOGEE_TOL_M = 0.1  # Python vs Rust optimum (module docstring)
NEUTRAL_TOL_M = 1e-6  # Python vs Rust neutral flight: the same FMU call
REFLY_TOL_M = 1e-3  # re-flown here with other communication steps (h_max is root-found inside doStep)
FUEL_TOL_KG = 1e-6
MIN_THRUST_TOL_N = 1e-3
FINE_POINTS = 100_001  # ~400x the example's constraint grid (241 points + the added extremes)

PAPER_GAIN_PCT = 2.5  # the paper's gain over the neutral curve (section 3)


def _run(cmd, timeout):
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=timeout)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}",
                    pytrace=False)
    return proc, wall


def _run_json(cmd, out):
    """Run a command that writes JSON to `out`; the JSON with the wall time and the table."""
    proc, wall = _run(cmd, timeout=300)
    result = json.loads(out.read_text())
    result["process_wall_s"] = wall
    result["table"] = proc.stdout
    return result


@pytest.fixture(scope="module")
def python_result(fmu_path, tmp_path_factory):
    """The example's JSON on the small budget, with the measured wall time and its table."""
    out = tmp_path_factory.mktemp("optimize_fmpy") / "python.json"
    cmd = [sys.executable, str(EXAMPLE), "--harmonics", str(HARMONICS), "--peak-ratio", str(PEAK_RATIO),
           "--starts", "1", "--maxiter", str(MAXITER), "--fmu", fmu_path, "--json", str(out)]
    return _run_json(cmd, out)


@pytest.fixture(scope="module")
def rust_result(fmu_path, tmp_path_factory):
    """`apogee optimize --starts 2` on the same FMU."""
    if not RUST_CLI.is_file():
        pytest.fail(f"Rust CLI not found at {RUST_CLI.relative_to(REPO)}; build it with `cargo build --release`",
                    pytrace=False)
    out = tmp_path_factory.mktemp("apogee") / "rust.json"
    cmd = [str(RUST_CLI), "optimize", "--quiet", "--harmonics", str(HARMONICS), "--peak-ratio", str(PEAK_RATIO),
           "--starts", "2", "--fmu", fmu_path, "--json", str(out), "--no-out"]
    return _run_json(cmd, out)


@pytest.fixture(scope="module")
def vehicle(variables):
    """m_fuel, Isp, g, t_burn and the neutral thrust from the FMU's start values."""
    v = {name: float(variables[name].start) for name in ("m_fuel", "Isp", "g", "t_burn")}
    v["neutral_thrust"] = v["m_fuel"] * v["g"] * v["Isp"] / v["t_burn"]
    return v


def fourier_thrust(coefficients, omega, t):
    """F(t) from {'a0': .., 'a[i]': .., 'b[i]': ..} (written here, independently of the example)."""
    f = np.full_like(t, coefficients["a0"], dtype=float)
    for i in range(1, HARMONICS + 1):
        f += coefficients[f"a[{i}]"] * np.cos(i * omega * t) + coefficients[f"b[{i}]"] * np.sin(i * omega * t)
    return f


def test_neutral_flights_agree(python_result, rust_result):
    assert abs(python_result["neutral_apogee_m"] - rust_result["neutral_apogee_m"]) <= NEUTRAL_TOL_M


def test_optimum_agrees_with_rust(python_result, rust_result):
    py, rs = python_result["apogee_m"], rust_result["apogee_m"]
    print(f"\npython {py:.4f} m ({python_result['improvement_pct']:+.4f} %, {python_result['flights']} flights, "
          f"{python_result['wall_s']:.2f} s in the example, {python_result['process_wall_s']:.2f} s process)"
          f"\nrust   {rs:.4f} m ({rust_result['improvement_pct']:+.4f} %, {rust_result['flights']} flights, "
          f"{rust_result['wall_s']:.2f} s in the CLI, {rust_result['process_wall_s']:.2f} s process)"
          f"\ndifference {py - rs:+.4f} m")
    assert abs(py - rs) <= APOGEE_TOL_M, f"python {py:.4f} m vs rust {rs:.4f} m"


@pytest.mark.parametrize("side", ["python", "rust"])
def test_paper_gain(side, python_result, rust_result):
    """The paper's +2.5 % over the neutral curve with the peak bound 2x."""
    gain = (python_result if side == "python" else rust_result)["improvement_pct"]
    assert abs(gain - PAPER_GAIN_PCT) < 0.1, f"{side}: {gain:+.3f} %"


def test_python_optimum_reflies(python_result, fmu_path, vehicle):
    """Re-fly the Python coefficients with simulate_fmu: same apogee, all the fuel, no negative thrust."""
    c = python_result["coefficients"]
    start = dict(c, thrust_model=1, end_at_apogee=True, omega=python_result["omega"], t_burn=vehicle["t_burn"])
    res = simulate_fmu(fmu_path, start_values=start, stop_time=200.0, output_interval=0.5,
                       relative_tolerance=1e-9,  # the example's rel_tol (fmpy passes it to setupExperiment)
                       output=["h_max", "fuel_used", "negative_impulse", "apogee_reached"])
    last = res[-1]
    print(f"\nre-flown: h_max {last['h_max']:.6f} m (example {python_result['apogee_m']:.6f} m), "
          f"fuel_used {float(last['fuel_used'])!r} kg")
    assert last["apogee_reached"]
    assert abs(last["h_max"] - python_result["apogee_m"]) <= REFLY_TOL_M
    assert abs(last["fuel_used"] - vehicle["m_fuel"]) <= FUEL_TOL_KG, f"fuel_used {last['fuel_used']!r}"
    assert last["negative_impulse"] <= 1e-9
    # fuel_used is capped at m_fuel (the FMU flames out when the propellant is gone), so an
    # over-burning curve would also show m_fuel: check the integral of F over the burn too.
    omega, tb = python_result["omega"], vehicle["t_burn"]
    impulse = c["a0"] * tb + sum(
        c[f"a[{i}]"] * math.sin(i * omega * tb) / (i * omega)
        + c[f"b[{i}]"] * (1.0 - math.cos(i * omega * tb)) / (i * omega)
        for i in range(1, HARMONICS + 1))
    assert abs(impulse / (vehicle["g"] * vehicle["Isp"]) - vehicle["m_fuel"]) <= FUEL_TOL_KG


def test_python_thrust_bounds_on_fine_grid(python_result, vehicle):
    t = np.linspace(0.0, vehicle["t_burn"], FINE_POINTS)
    f = fourier_thrust(python_result["coefficients"], python_result["omega"], t)
    peak = PEAK_RATIO * vehicle["neutral_thrust"]
    assert f.min() >= -MIN_THRUST_TOL_N, f"min {f.min():.6f} N at t = {t[f.argmin()]:.4f} s"
    assert f.max() <= peak + MIN_THRUST_TOL_N, f"max {f.max():.6f} N > {peak:.6f} N"


@pytest.mark.parametrize("side", ["python", "rust"])
def test_v_shape(side, python_result, rust_result, vehicle):
    """The paper's V: near zero thrust in the middle third of the burn, at the peak at both ends."""
    curve = np.asarray((python_result if side == "python" else rust_result)["thrust_curve"])
    tb, neutral = vehicle["t_burn"], vehicle["neutral_thrust"]
    curve = curve[curve[:, 0] <= tb + 1e-12]
    t, f = curve[:, 0], curve[:, 1]
    middle = (t >= tb / 3) & (t <= 2 * tb / 3)
    assert f[middle].min() <= 0.01 * neutral, f"{side}: middle-third minimum {f[middle].min():.1f} N"
    for end in (f[0], f[-1]):
        assert end >= 0.99 * PEAK_RATIO * neutral, f"{side}: end thrust {end:.1f} N"


def test_python_budget(python_result):
    """The small budget is small: the flights used (deterministic) and SLSQP's convergence."""
    runs = python_result["starts"]
    print(f"\npython: {python_result['flights']} flights, {runs[0]['iterations']} SLSQP iterations, "
          f"{runs[0]['rounds']} grid rounds, {python_result['wall_s']:.2f} s\n{python_result['table']}")
    assert runs[0]["success"], runs[0]["message"]
    assert python_result["flights"] <= FLIGHT_BUDGET
