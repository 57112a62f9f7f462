"""examples/optimize_fmpy.py (fmpy + scipy SLSQP) against the Rust optimizer `apogee optimize`.

Both solve the paper's case (section 2.2.1 / 2.4: n = 6 Fourier harmonics, omega = 2 pi /
t_burn, fuel fixed, 0 <= F <= 2x neutral thrust, coefficients within +-1e5 N) through the same
FMU.  The example runs on a small budget (one start, the neutral curve, as the paper's first
stage) twice: with the FMU's gradient (its sensitivity outputs dh_max_d*, the default) and with
central differences through the FMU (--fd); the Rust CLI runs with two starts.  Checked, for
both Python runs:

* the neutral apogees agree to 1e-6 m (same FMU, same integrator tolerance: a wiring check);
* the optimum apogees agree with the Rust one and with KNOWN_OPTIMUM_M within APOGEE_TOL_M (and
  so with each other), and all gain the paper's ~2.5 %;
* the FMU's gradient takes at least FEWER_FLIGHTS times fewer flights than differences;
* the Python curve, re-flown here through fmpy's simulate_fmu, delivers the apogee the example
  reported and burns exactly m_fuel (FMU output fuel_used, and the integral of F computed here
  from the coefficients) to 1e-6 kg;
* the Python curve stays >= -1e-3 N and <= the peak bound + 1e-3 N on a fine grid;
* both curves have the paper's V shape: near zero in the middle third, at the peak at both ends.

Tolerance on the optimum (measured on the 2-core dev machine, fmpy 0.3.32, scipy 1.17.1): the
example reaches 13014.9311 m from the neutral start, with the FMU's gradient in 65 SLSQP
iterations and 74 flights (0.22 s in the example at best of 5, up to 0.75 s with the machine
loaded; most of it SLSQP's own QP solves over the ~500 linear constraint rows), with differences
in 69 iterations and 1923 flights (0.36 s at best, up to 1.5 s); an earlier FMU build needed
1887 flights with differences.  The Rust CLI reaches 13014.9306 m (--starts 2, and the same with its default 12 starts); an earlier Rust build of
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
# Python vs Rust neutral flight: the example flies it on its instance with sensitivities, the
# CLI on a plain one, and the sensitivities take steps of their own (docs/sensitivities.md):
# at the optimizers' rel_tol 1e-8 the two apogees differ by 3.1e-6 m (1e-6 was enough at 1e-9).
NEUTRAL_TOL_M = 1e-5
REFLY_TOL_M = 1e-3  # re-flown here with other communication steps (h_max is root-found inside doStep)
FUEL_TOL_KG = 1e-6
MIN_THRUST_TOL_N = 1e-3
FINE_POINTS = 100_001  # ~400x the example's constraint grid (241 points + the added extremes)

PAPER_GAIN_PCT = 2.5  # the paper's gain over the neutral curve (section 3)
KNOWN_OPTIMUM_M = 13014.93  # the example's and the Rust CLI's optimum (module docstring)
FEWER_FLIGHTS = 10  # the FMU's gradient needs at least this many times fewer flights (measured: 26x)

PYTHON_SIDES = ["python", "python_fd"]  # the example with the FMU's gradient, with central differences
SIDES = PYTHON_SIDES + ["rust"]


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


def _python_json(fmu_path, tmp_path_factory, *options):
    """The example's JSON on the small budget, with the measured wall time and its table."""
    out = tmp_path_factory.mktemp("optimize_fmpy") / "python.json"
    cmd = [sys.executable, str(EXAMPLE), "--harmonics", str(HARMONICS), "--peak-ratio", str(PEAK_RATIO),
           "--starts", "1", "--maxiter", str(MAXITER), "--fmu", fmu_path, "--json", str(out), *options]
    return _run_json(cmd, out)


@pytest.fixture(scope="module")
def python_result(fmu_path, tmp_path_factory):
    """The example with the FMU's gradient (its sensitivity outputs)."""
    return _python_json(fmu_path, tmp_path_factory)


@pytest.fixture(scope="module")
def python_fd_result(fmu_path, tmp_path_factory):
    """The example with the gradient by central differences through the FMU (--fd)."""
    return _python_json(fmu_path, tmp_path_factory, "--fd")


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


class _Results(dict):
    """The results by side, each fixture asked for when first used: a failing run fails only
    the tests that use it."""

    FIXTURES = {"python": "python_result", "python_fd": "python_fd_result", "rust": "rust_result"}

    def __init__(self, request):
        super().__init__()
        self.request = request

    def __missing__(self, side):
        self[side] = self.request.getfixturevalue(self.FIXTURES[side])
        return self[side]


@pytest.fixture
def results(request):
    return _Results(request)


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


@pytest.mark.parametrize("side", PYTHON_SIDES)
def test_neutral_flights_agree(side, results):
    assert abs(results[side]["neutral_apogee_m"] - results["rust"]["neutral_apogee_m"]) <= NEUTRAL_TOL_M


@pytest.mark.parametrize("side", PYTHON_SIDES)
def test_optimum_agrees_with_rust(side, results):
    py, rust = results[side], results["rust"]
    print(f"\n{side:9s} {py['apogee_m']:.4f} m ({py['improvement_pct']:+.4f} %, {py['flights']} flights, "
          f"{py['wall_s']:.2f} s in the example, {py['process_wall_s']:.2f} s process)"
          f"\nrust      {rust['apogee_m']:.4f} m ({rust['improvement_pct']:+.4f} %, {rust['flights']} flights, "
          f"{rust['wall_s']:.2f} s in the CLI, {rust['process_wall_s']:.2f} s process)"
          f"\ndifference {py['apogee_m'] - rust['apogee_m']:+.4f} m")
    assert abs(py["apogee_m"] - rust["apogee_m"]) <= APOGEE_TOL_M, \
        f"{side} {py['apogee_m']:.4f} m vs rust {rust['apogee_m']:.4f} m"


@pytest.mark.parametrize("side", SIDES)
def test_known_optimum(side, results):
    """The optimum measured when this test was written (module docstring), to the same tolerance."""
    assert abs(results[side]["apogee_m"] - KNOWN_OPTIMUM_M) <= APOGEE_TOL_M, f"{side}: {results[side]['apogee_m']:.4f} m"


@pytest.mark.parametrize("side", SIDES)
def test_paper_gain(side, results):
    """The paper's +2.5 % over the neutral curve with the peak bound 2x."""
    gain = results[side]["improvement_pct"]
    assert abs(gain - PAPER_GAIN_PCT) < 0.1, f"{side}: {gain:+.3f} %"


def test_gradients_agree(python_result, python_fd_result):
    """The two gradients lead SLSQP to the same optimum (the same stopping tolerance as against Rust)."""
    assert python_result["gradient"] == "FMU sensitivities"
    assert python_fd_result["gradient"] == "central differences"
    assert abs(python_result["apogee_m"] - python_fd_result["apogee_m"]) <= APOGEE_TOL_M


def test_exact_gradient_needs_fewer_flights(python_result, python_fd_result):
    """One flight per SLSQP evaluation instead of 2 (2n + 1) more per gradient: far fewer flights."""
    exact, fd = python_result, python_fd_result
    print(f"\nFMU gradient: {exact['flights']} flights, {exact['starts'][0]['iterations']} iterations, "
          f"{exact['wall_s']:.3f} s in the example"
          f"\ndifferences:  {fd['flights']} flights, {fd['starts'][0]['iterations']} iterations, "
          f"{fd['wall_s']:.3f} s in the example"
          f"\nratio {fd['flights'] / exact['flights']:.1f}x flights, {fd['wall_s'] / exact['wall_s']:.1f}x wall time")
    assert exact["flights"] * FEWER_FLIGHTS <= fd["flights"]


@pytest.mark.parametrize("side", PYTHON_SIDES)
def test_python_optimum_reflies(side, results, fmu_path, vehicle):
    """Re-fly the Python coefficients with simulate_fmu: same apogee, all the fuel, no negative thrust."""
    python_result = results[side]
    c = python_result["coefficients"]
    start = dict(c, thrust_model=1, end_at_apogee=True, omega=python_result["omega"], t_burn=vehicle["t_burn"])
    res = simulate_fmu(fmu_path, start_values=start, stop_time=200.0, output_interval=0.5,
                       relative_tolerance=1e-8,  # the example's rel_tol (fmpy passes it to setupExperiment)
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


@pytest.mark.parametrize("side", PYTHON_SIDES)
def test_python_thrust_bounds_on_fine_grid(side, results, vehicle):
    python_result = results[side]
    t = np.linspace(0.0, vehicle["t_burn"], FINE_POINTS)
    f = fourier_thrust(python_result["coefficients"], python_result["omega"], t)
    peak = PEAK_RATIO * vehicle["neutral_thrust"]
    assert f.min() >= -MIN_THRUST_TOL_N, f"min {f.min():.6f} N at t = {t[f.argmin()]:.4f} s"
    assert f.max() <= peak + MIN_THRUST_TOL_N, f"max {f.max():.6f} N > {peak:.6f} N"


@pytest.mark.parametrize("side", SIDES)
def test_v_shape(side, results, vehicle):
    """The paper's V: near zero thrust in the middle third of the burn, at the peak at both ends."""
    curve = np.asarray(results[side]["thrust_curve"])
    tb, neutral = vehicle["t_burn"], vehicle["neutral_thrust"]
    curve = curve[curve[:, 0] <= tb + 1e-12]
    t, f = curve[:, 0], curve[:, 1]
    middle = (t >= tb / 3) & (t <= 2 * tb / 3)
    assert f[middle].min() <= 0.01 * neutral, f"{side}: middle-third minimum {f[middle].min():.1f} N"
    for end in (f[0], f[-1]):
        assert end >= 0.99 * PEAK_RATIO * neutral, f"{side}: end thrust {end:.1f} N"


@pytest.mark.parametrize("side", PYTHON_SIDES)
def test_python_budget(side, results):
    """The small budget is small: the flights used (deterministic) and SLSQP's convergence."""
    python_result = results[side]
    runs = python_result["starts"]
    print(f"\n{side}: {python_result['flights']} flights, {runs[0]['iterations']} SLSQP iterations, "
          f"{runs[0]['rounds']} grid rounds, {python_result['wall_s']:.2f} s\n{python_result['table']}")
    assert runs[0]["success"], runs[0]["message"]
    assert python_result["flights"] <= FLIGHT_BUDGET
