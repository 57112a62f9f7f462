#!/usr/bin/env python3
"""The paper's thrust-curve optimization (section 2.2.1 and 2.4) from Python: fmpy + scipy SLSQP.

Maximize the apogee of the sounding rocket in ``Rocket3DOF.fmu`` over the Fourier coefficients
of its thrust curve

    F(t) = a0 + sum_{i=1..n} a[i] cos(i omega t) + b[i] sin(i omega t),   0 <= t < t_burn,

with omega = 2 pi / t_burn (``--half-period``: pi / t_burn), subject to

* the fuel equality: the integral of F over [0, t_burn] is m_fuel g Isp.  It is linear in the
  coefficients and passed to SLSQP exactly, as an ``'eq'`` constraint with its Jacobian (with
  omega = 2 pi / t_burn it simply fixes a0 = m_fuel g Isp / t_burn);
* 0 <= F(t_k) <= peak on a time grid t_k over the burn (linear ``'ineq'`` constraints with
  their Jacobian), peak = ``--peak-ratio`` times the neutral thrust (the paper's case: 2);
* the paper's coefficient bounds, +-1e5 N.

A Fourier curve can dip between grid points, so after each SLSQP run the local extremes of the
curve are located and, where they break a bound, added to the grid and SLSQP is run again from
where it stopped (an exchange method for the semi-infinite constraint; the paper's case needs
four rounds, n = 12 seven).  With ``--half-period`` the curve is not periodic over the burn and
the rounds may not settle on the default grid: a finer ``--grid`` (e.g. 1201) helps.

The FMU is loaded once with fmpy's ``FMU2Slave``: instantiate, set the fixed parameters,
initialize, take an ``fmi2GetFMUstate`` snapshot; then each candidate is one
``fmi2SetFMUstate`` + ``fmi2SetReal`` of the coefficients + one ``fmi2DoStep`` that the FMU ends
at the apogee (``end_at_apogee``: fmi2Discard) + ``fmi2GetReal`` of ``h_max``.

The gradient is the FMU's own: with its parameter ``sensitivities = true`` the FMU integrates,
along with the flight, the derivatives of its state with respect to its parameters, and outputs
``dh_max_da0``, ``dh_max_da[i]``, ``dh_max_db[i]`` (m/N) beside ``h_max``.  So the one flight of
a candidate gives SLSQP both the apogee and its gradient (``jac=``), read with the same
``fmi2GetReal``; tests/python/test_sensitivities.py checks these outputs against central
differences to 1e-5.  On the paper's case this takes 30 times fewer flights than differencing
(77 against 2290, the same optimum 13014.931 m, 0.15 against 0.38 s; measured on the FMU of
2026-12-15, after the step-size controller of docs/integrator.md; an earlier build gave 84
against 2368 in 0.34 against 0.91 s, and with ``--harmonics 12`` 121 against 9537).  A
flight with sensitivities costs about 5 times one without (docs/sensitivities.md: the FMU
integrates the derivatives for all its sensitivity parameters), so the wall time falls less
than the flights: with the
FMU's gradient SLSQP's own QP solves, over ~500 linear constraint rows, take most of it.  One subtlety: on the fuel
equality (a0 = m_fuel g Isp / t_burn with omega = 2 pi / t_burn) the propellant runs out exactly
at t_burn, where the apogee has a kink in a0 (more a0 flames out earlier, less leaves fuel), and
the FMU reports one of the two one-sided derivatives in a0; the equality fixes a0, so that
component only moves SLSQP's multiplier of the equality, not its steps.

``--fd`` computes the gradient instead by central finite differences through the FMU, 2 (2n + 1)
flights per gradient, step ``--fd-step`` 1e-4 of the neutral thrust (0.34 N): at the integrator
tolerance used, 1e-9, central quotients with steps 1e-5 and 1e-4 agree to 1e-8 relative, while
forward ones with SLSQP's default step (1.5e-8) are off by 5e-6.

The first start is the neutral (constant) curve, as the paper's first stage; ``--starts N`` adds
N - 1 random feasible curves and keeps the best.  The result is re-flown and reported as a table
(and ``--json PATH``), like ``apogee optimize`` of the Rust CLI.

    .venv/bin/python examples/optimize_fmpy.py                 # n = 6, peak 2x
    .venv/bin/python examples/optimize_fmpy.py --fd            # the same by finite differences
    .venv/bin/python examples/optimize_fmpy.py --starts 4 --json /tmp/py.json
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard
from scipy.optimize import minimize

REPO = Path(__file__).resolve().parents[1]
DEFAULT_FMU = REPO / "target" / "fmu" / "Rocket3DOF.fmu"

COEFFICIENT_BOUND = 1e5  # the paper's coefficient bounds, N
THRUST_MARGIN = 1e-3  # F is kept this far inside [0, peak] at the grid points, N
FLIGHT_RTOL = 1e-8  # integrator tolerance of every flight (as the Rust optimizer)
SENSITIVITY_PREFIX = "dh_max_d"  # the FMU's output d h_max / d p is named dh_max_d<p>
FLIGHT_LIMIT_S = 1e4  # the one doStep's length; the FMU ends the flight at apogee long before
APOGEE_UNIT = 1e4  # the objective is -apogee in units of 10 km
FINE_GRID = 20_001  # points on which the reported peak and minimum thrust are measured
MAX_HARMONICS = 12  # a[1..12], b[1..12] in the FMU


# -- the vehicle and the Fourier thrust curve ------------------------------------------------


@dataclass(frozen=True)
class Vehicle:
    """The propulsion data that enter the constraints, from the FMU's start values."""

    m_fuel: float  # kg
    isp: float  # s
    g: float  # m/s^2
    t_burn: float  # s

    @property
    def impulse(self) -> float:
        """Total impulse of the propellant, N s."""
        return self.m_fuel * self.g * self.isp

    @property
    def neutral_thrust(self) -> float:
        """The constant thrust that burns the propellant in t_burn, N."""
        return self.impulse / self.t_burn


@dataclass
class Fourier:
    """F(t) = a0 + sum a[i] cos(i w t) + b[i] sin(i w t); x = (a0, a[1..n], b[1..n]) in N.

    The optimizer works in z = x / F_neutral (all of order one).
    """

    vehicle: Vehicle
    harmonics: int
    omega: float
    peak: float  # upper thrust bound, N

    @property
    def scale(self) -> float:
        return self.vehicle.neutral_thrust

    @property
    def size(self) -> int:
        return 2 * self.harmonics + 1

    def names(self) -> List[str]:
        """FMU names of the coefficients, in the order of x."""
        n = self.harmonics
        return ["a0"] + [f"a[{i}]" for i in range(1, n + 1)] + [f"b[{i}]" for i in range(1, n + 1)]

    def basis(self, t) -> np.ndarray:
        """dF/dz at the times t: one row (1, cos(i w t), sin(i w t)) * scale per time."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        i = np.arange(1, self.harmonics + 1)
        phase = np.outer(t, i * self.omega)
        return self.scale * np.hstack([np.ones((t.size, 1)), np.cos(phase), np.sin(phase)])

    def thrust(self, z, t) -> np.ndarray:
        """Commanded thrust F(t), N."""
        return self.basis(t) @ np.asarray(z)

    def impulse_row(self) -> np.ndarray:
        """d/dz of the integral of F over [0, t_burn] (exact)."""
        tb, n = self.vehicle.t_burn, self.harmonics
        iw = np.arange(1, n + 1) * self.omega
        return self.scale * np.concatenate([[tb], np.sin(iw * tb) / iw, (1.0 - np.cos(iw * tb)) / iw])

    def neutral(self) -> np.ndarray:
        """The neutral curve F = F_neutral."""
        z = np.zeros(self.size)
        z[0] = 1.0
        return z

    def coefficients(self, z) -> Dict[str, float]:
        """{FMU name: value in N}."""
        return dict(zip(self.names(), (np.asarray(z) * self.scale).tolist()))


# -- the FMU ----------------------------------------------------------------------------------


class Rocket:
    """One FMU2Slave instance, initialized once; ``fly`` restores the snapshot for each candidate.

    ``sensitivities``: the FMU also computes d h_max / d coefficient, returned by ``fly`` as
    ``"gradient"``.  Use as a context manager (the instance is freed on exit).
    """

    OUTPUTS = ("h_max", "t_apogee", "fuel_used", "negative_impulse")

    def __init__(self, fmu_path: Path, md, form_names: List[str], fixed: Dict[str, float],
                 sensitivities: bool):
        self.variables = {v.name: v for v in md.modelVariables}
        self.gradient_names = [SENSITIVITY_PREFIX + n for n in form_names] if sensitivities else []
        missing = [n for n in self.gradient_names + ["sensitivities"] * sensitivities if n not in self.variables]
        if missing:
            raise SystemExit(f"{fmu_path} has no {missing[0]} (an FMU without sensitivity outputs): "
                             f"rebuild it with `cargo build --release`, or use --fd")
        if sensitivities:
            fixed = dict(fixed, sensitivities=True)
        self._unzipdir = extract(str(fmu_path))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self._unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="optimize_fmpy")
        self.fmu.instantiate()
        for name, value in fixed.items():
            self._set(name, value)
        self.fmu.setupExperiment(startTime=0.0)  # no tolerance: the FMU uses rel_tol
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.snapshot = self.fmu.getFMUstate()
        self.coefficient_vrs = [self.variables[n].valueReference for n in form_names]
        self.output_vrs = [self.variables[n].valueReference for n in self.OUTPUTS + tuple(self.gradient_names)]
        self.flights = 0

    def _set(self, name: str, value) -> None:
        var = self.variables[name]
        if var.type == "Real":
            self.fmu.setReal([var.valueReference], [float(value)])
        elif var.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([var.valueReference], [int(value)])
        elif var.type == "Boolean":
            self.fmu.setBoolean([var.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name}: unsupported type {var.type}")

    def fly(self, coefficients) -> Dict[str, object]:
        """Fly one candidate (coefficients in N) to apogee; the outputs at the end (and with
        sensitivities ``"gradient"``: d h_max / d coefficients, m/N, an array)."""
        self.flights += 1
        self.fmu.setFMUstate(self.snapshot)
        self.fmu.setReal(self.coefficient_vrs, [float(c) for c in coefficients])
        try:
            self.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=FLIGHT_LIMIT_S)
        except FMICallException as e:  # end_at_apogee: fmi2Discard at the apogee
            if e.status != fmi2Discard:
                raise
        values = self.fmu.getReal(self.output_vrs)
        out: Dict[str, object] = dict(zip(self.OUTPUTS, values))
        if self.gradient_names:
            out["gradient"] = np.array(values[len(self.OUTPUTS):])
        return out

    def __enter__(self) -> "Rocket":
        return self

    def __exit__(self, *exc) -> None:
        self.fmu.freeFMUstate(self.snapshot)
        self.fmu.freeInstance()
        shutil.rmtree(self._unzipdir, ignore_errors=True)


def vehicle_of(md) -> Vehicle:
    """The vehicle's propulsion data: the FMU's default parameter values (the paper's Table 1)."""
    start = {v.name: v.start for v in md.modelVariables}
    return Vehicle(m_fuel=float(start["m_fuel"]), isp=float(start["Isp"]),
                   g=float(start["g"]), t_burn=float(start["t_burn"]))


def fixed_parameters(form: Fourier) -> Dict[str, float]:
    """Parameters set once, before initialization."""
    fixed = {"thrust_model": 1, "end_at_apogee": True, "rel_tol": FLIGHT_RTOL,
             "omega": form.omega, "t_burn": form.vehicle.t_burn}
    for i in range(form.harmonics + 1, MAX_HARMONICS + 1):  # unused harmonics stay off
        fixed[f"a[{i}]"] = fixed[f"b[{i}]"] = 0.0
    return fixed


# -- the SLSQP problem ------------------------------------------------------------------------


class Objective:
    """-apogee / 10 km of z and its gradient: the FMU's (``fd_step`` None), read from the same
    flight as the value, or central differences through the FMU with step ``fd_step``."""

    def __init__(self, rocket: Rocket, form: Fourier, fd_step: Optional[float]):
        self.rocket, self.form, self.fd_step = rocket, form, fd_step
        self._last: tuple = (None, None)  # (z as bytes, its flight)

    def flight(self, z) -> Dict[str, object]:
        """The FMU's outputs at the end of the flight of z (always a new flight)."""
        return self.rocket.fly(np.asarray(z) * self.form.scale)

    def _cached(self, z) -> Dict[str, object]:
        """The flight of z, flown once for SLSQP's value and gradient at the same point."""
        key = np.asarray(z, dtype=float).tobytes()
        if self._last[0] != key:
            self._last = (key, self.flight(z))
        return self._last[1]

    def apogee(self, z) -> float:
        return self.flight(z)["h_max"]

    def __call__(self, z) -> float:
        return -self._cached(z)["h_max"] / APOGEE_UNIT

    def gradient(self, z) -> np.ndarray:
        if self.fd_step is None:  # d(-h_max / unit)/dz = -(dh_max/dx) scale / unit
            return -self._cached(z)["gradient"] * self.form.scale / APOGEE_UNIT
        z = np.asarray(z, dtype=float)
        grad = np.empty_like(z)
        for j in range(z.size):
            dz = np.zeros_like(z)
            dz[j] = self.fd_step
            grad[j] = (self(z + dz) - self(z - dz)) / (2.0 * self.fd_step)
        return grad


def constraints(form: Fourier, times: np.ndarray) -> List[dict]:
    """SLSQP constraints: the fuel equality and 0 <= F <= peak at the times (all linear)."""
    fuel = form.impulse_row() / form.vehicle.impulse  # row . z = 1
    rows = form.basis(times)
    lower = THRUST_MARGIN * np.ones(len(times))
    upper = (form.peak - THRUST_MARGIN) * np.ones(len(times))
    return [
        {"type": "eq", "fun": lambda z: np.array([fuel @ z - 1.0]), "jac": lambda z: fuel[None, :]},
        {"type": "ineq", "fun": lambda z: rows @ z - lower, "jac": lambda z: rows},
        {"type": "ineq", "fun": lambda z: upper - rows @ z, "jac": lambda z: -rows},
    ]


def extremes(form: Fourier, z, count: int = FINE_GRID) -> np.ndarray:
    """Times of the local minima and maxima of F(z) on [0, t_burn] (fine grid + parabola)."""
    tb = form.vehicle.t_burn
    t = np.linspace(0.0, tb, count)
    f = form.thrust(z, t)
    left, mid, right = f[:-2], f[1:-1], f[2:]
    j = np.flatnonzero(((mid <= left) & (mid <= right)) | ((mid >= left) & (mid >= right))) + 1
    curvature = f[j - 1] - 2.0 * f[j] + f[j + 1]
    safe = np.where(curvature != 0.0, curvature, 1.0)
    shift = np.where(curvature != 0.0, 0.5 * (f[j - 1] - f[j + 1]) / safe, 0.0)  # vertex, in grid steps
    return np.clip(t[j] + np.clip(shift, -1.0, 1.0) * (t[1] - t[0]), 0.0, tb)


def violations(form: Fourier, z, times: np.ndarray) -> np.ndarray:
    """The times among `times` where F(z) is outside [0, peak]."""
    f = form.thrust(z, times)
    return times[(f < 0.0) | (f > form.peak)]


@dataclass
class Run:
    """One SLSQP run (with its grid refinements) from one start."""

    start: int
    z0: np.ndarray
    z: np.ndarray
    apogee_m: float
    iterations: int
    rounds: int
    grid_points: int
    message: str
    success: bool  # SLSQP converged and the curve is inside [0, peak] between grid points too
    flights: int
    wall_s: float


def solve(objective: Objective, form: Fourier, z0, grid: np.ndarray, maxiter: int, ftol: float,
          start: int, max_rounds: int = 10) -> Run:
    """SLSQP from z0; grid points are added where the curve breaks a bound, then SLSQP again."""
    t0, f0 = time.perf_counter(), objective.rocket.flights
    bounds = [(-COEFFICIENT_BOUND / form.scale, COEFFICIENT_BOUND / form.scale)] * form.size
    z, times, iterations, rounds = np.asarray(z0, dtype=float), np.sort(grid), 0, 0
    while True:
        rounds += 1
        result = minimize(objective, z, jac=objective.gradient, method="SLSQP", bounds=bounds,
                          constraints=constraints(form, times),
                          options={"maxiter": maxiter, "ftol": ftol})
        z, iterations = result.x, iterations + result.nit
        bad = violations(form, z, extremes(form, z))
        if bad.size == 0 or rounds == max_rounds:
            break
        times = np.sort(np.concatenate([times, bad]))
    return Run(start=start, z0=np.asarray(z0), z=z, apogee_m=objective.apogee(z), iterations=iterations,
               rounds=rounds, grid_points=times.size, message=result.message,
               success=bool(result.success and bad.size == 0), flights=objective.rocket.flights - f0,
               wall_s=time.perf_counter() - t0)


def random_start(form: Fourier, grid: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A random curve with the neutral a0, scaled to lie inside [0, peak] on the grid."""
    z = form.neutral()
    i = np.arange(1, form.harmonics + 1)
    z[1:] = rng.uniform(-1.0, 1.0, 2 * form.harmonics) / np.concatenate([i, i])
    wiggle = form.basis(grid) @ np.concatenate([[0.0], z[1:]])
    room = np.where(wiggle > 0, (form.peak - form.scale) / np.maximum(wiggle, 1e-300),
                    form.scale / np.maximum(-wiggle, 1e-300))
    z[1:] *= 0.9 * min(1.0, room.min())
    return z


# -- the report -------------------------------------------------------------------------------


@dataclass
class Row:
    """One line of the table: a curve re-flown through the FMU."""

    name: str
    z: np.ndarray
    flight: Dict[str, float]
    fuel_kg: float
    peak_n: float
    min_n: float
    flights: int
    wall_s: float


def describe(name: str, z, objective: Objective, form: Fourier, flights: int, wall_s: float) -> Row:
    """Re-fly z and measure its thrust extremes on a fine grid."""
    flight = objective.flight(z)
    f = form.thrust(z, np.linspace(0.0, form.vehicle.t_burn, FINE_GRID))
    return Row(name=name, z=np.asarray(z), flight=flight, fuel_kg=flight["fuel_used"],
               peak_n=float(f.max()), min_n=float(f.min()), flights=flights, wall_s=wall_s)


def gain_pct(apogee: float, neutral_apogee: float) -> float:
    """The apogee's gain over the neutral curve's, %."""
    return 100.0 * (apogee / neutral_apogee - 1.0)


def print_table(rows: List[Row], neutral_apogee: float, header: str) -> None:
    print(header)
    print(f"{'stage':<28} {'apogee_m':>10} {'gain_%':>8} {'fuel_kg':>10} {'peak_N':>10} {'min_N':>10}"
          f" {'apogee_s':>9} {'flights':>8} {'wall_s':>8}")
    for r in rows:
        gain = gain_pct(r.flight["h_max"], neutral_apogee)
        print(f"{r.name:<28} {r.flight['h_max']:>10.3f} {gain:>+8.3f} {r.fuel_kg:>10.6f} {r.peak_n:>10.1f}"
              f" {r.min_n:>10.4f} {r.flight['t_apogee']:>9.3f} {r.flights:>8d} {r.wall_s:>8.3f}")


def report_json(best: Row, neutral: Row, runs: List[Run], form: Fourier, args, flights: int,
                wall_s: float) -> dict:
    tb = form.vehicle.t_burn
    curve_t = np.linspace(0.0, tb, 1001)
    return {
        "formulation": "fourier",
        "driver": "fmpy + scipy SLSQP",
        "gradient": "central differences" if args.fd else "FMU sensitivities",
        "harmonics": form.harmonics,
        "omega": form.omega,
        "peak_bound_n": form.peak,
        "apogee_m": best.flight["h_max"],
        "neutral_apogee_m": neutral.flight["h_max"],
        "improvement_pct": gain_pct(best.flight["h_max"], neutral.flight["h_max"]),
        "fuel_kg": best.fuel_kg,
        "fuel_analytic_kg": float(form.impulse_row() @ best.z / (form.vehicle.g * form.vehicle.isp)),
        "m_fuel_kg": form.vehicle.m_fuel,
        "peak_thrust_n": best.peak_n,
        "min_thrust_n": best.min_n,
        "t_apogee_s": best.flight["t_apogee"],
        "negative_impulse_ns": best.flight["negative_impulse"],
        "coefficients": form.coefficients(best.z),
        "flights": flights,
        "wall_s": wall_s,
        "starts": [{"start": r.start, "apogee_m": r.apogee_m, "iterations": r.iterations, "rounds": r.rounds,
                    "grid_points": r.grid_points, "message": r.message, "success": r.success,
                    "flights": r.flights, "wall_s": r.wall_s} for r in runs],
        "thrust_curve": np.column_stack([curve_t, form.thrust(best.z, curve_t)]).tolist(),
        "options": vars(args) | {"fmu": str(args.fmu), "json": str(args.json) if args.json else None},
    }


# -- main -------------------------------------------------------------------------------------


def parse_args(argv: Optional[List[str]] = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--harmonics", type=int, default=6, help="harmonics n of the Fourier series (1..12)")
    p.add_argument("--peak-ratio", type=float, default=2.0, help="peak thrust bound / neutral thrust")
    p.add_argument("--half-period", action="store_true", help="omega = pi / t_burn instead of 2 pi / t_burn")
    p.add_argument("--maxiter", type=int, default=100, help="SLSQP iterations per run")
    p.add_argument("--ftol", type=float, default=1e-10, help="SLSQP ftol (objective: -apogee / 10 km)")
    p.add_argument("--fd", action="store_true",
                   help="gradient by central finite differences through the FMU instead of the FMU's sensitivities")
    p.add_argument("--fd-step", type=float, default=1e-4,
                   help="with --fd: central-difference step in coefficient / neutral thrust")
    p.add_argument("--grid", type=int, default=None, help="constraint grid points [default: 40 n + 1, as the Rust CLI]")
    p.add_argument("--starts", type=int, default=1, help="starting points: the neutral curve, then random ones")
    p.add_argument("--seed", type=int, default=1, help="seed of the random starts")
    p.add_argument("--json", type=Path, default=None, help="write the results as JSON")
    p.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="the FMU to drive")
    args = p.parse_args(argv)
    if not 1 <= args.harmonics <= MAX_HARMONICS:
        p.error(f"--harmonics must be in 1..{MAX_HARMONICS}")
    if args.peak_ratio <= 1.0:
        p.error("--peak-ratio must exceed 1 (the fuel fixes the mean thrust at the neutral one)")
    if args.starts < 1:
        p.error("--starts must be at least 1")
    if not args.fmu.is_file():
        p.error(f"FMU not found: {args.fmu} (build it with `cargo build --release`)")
    return args


def main(argv: Optional[List[str]] = None) -> int:
    args = parse_args(argv)
    started = time.perf_counter()
    md = read_model_description(str(args.fmu))
    vehicle = vehicle_of(md)
    period = (2.0 if args.half_period else 1.0) * vehicle.t_burn
    form = Fourier(vehicle, args.harmonics, 2.0 * math.pi / period, args.peak_ratio * vehicle.neutral_thrust)
    grid = np.linspace(0.0, vehicle.t_burn, args.grid or 40 * args.harmonics + 1)

    with Rocket(args.fmu, md, form.names(), fixed_parameters(form), sensitivities=not args.fd) as rocket:
        objective = Objective(rocket, form, args.fd_step if args.fd else None)
        neutral = describe("neutral", form.neutral(), objective, form, 0, 0.0)

        rng = np.random.default_rng(args.seed)
        starts = [form.neutral()] + [random_start(form, grid, rng) for _ in range(args.starts - 1)]
        runs = [solve(objective, form, z0, grid, args.maxiter, args.ftol, k + 1) for k, z0 in enumerate(starts)]

        for r in runs:
            if not r.success:
                print(f"warning: start {r.start}: {r.message} after {r.iterations} iterations, {r.rounds} grid "
                      f"rounds (raise --maxiter?)", file=sys.stderr)
        first = runs[0]
        rows = [neutral, describe("stage 1: SLSQP from neutral", first.z, objective, form, first.flights,
                                  first.wall_s)]
        if len(runs) > 1:
            best = max(runs, key=lambda r: r.apogee_m)
            rows.append(describe(f"stage 2: best of {len(runs)} starts", best.z, objective, form,
                                 sum(r.flights for r in runs[1:]), sum(r.wall_s for r in runs[1:])))
        flights, wall_s = rocket.flights, time.perf_counter() - started

    best_row = max(rows, key=lambda r: r.flight["h_max"])
    print_table(rows, neutral.flight["h_max"],
                f"fmpy + scipy SLSQP, gradient by {'central differences' if args.fd else 'FMU sensitivities'} | "
                f"n = {form.harmonics} | peak {args.peak_ratio:g}x ({form.peak:.1f} N) | "
                f"neutral apogee {neutral.flight['h_max']:.3f} m | {flights} FMU flights | {wall_s:.2f} s")
    if args.json:
        with open(args.json, "w") as out:
            json.dump(report_json(best_row, neutral, runs, form, args, flights, wall_s), out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
