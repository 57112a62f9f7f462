#!/usr/bin/env python3
"""Benchmarks of one flight of the default rocket to apogee: the Python side, and the tables.

What it measures (docs/benchmarks.md shows the results and how to read them):

* the FMU through fmpy as an optimizer drives it (rocket_harness.fmu): one FMU2Slave kept
  alive; per flight fmi2SetFMUstate to a snapshot taken after initialization, fmi2SetReal
  of the 25 Fourier coefficients, one fmi2DoStep to apogee (end_at_apogee: fmi2Discard),
  fmi2GetReal of h_max, t_apogee, fuel_used. Three ways: fmpy's FMU2Slave methods; the
  same four C functions on fmpy's instance, called through the harness's own ctypes
  binding of the library (rocket_harness.capi: prebuilt arrays, no per-call wrappers);
  and fmi2Reset + setup + initialization per flight instead of the snapshot;
* JSBSim (the project's model in tests/python/jsbsim, flat non-rotating planet) through its
  Python API, at dt 1/120 s (its default) and 1e-3 s and a dt sweep: the flight loop alone
  (model loaded, run_ic done) and load + flight (what a new thrust profile costs, since
  JSBSim reads thrust from the engine file);
* scipy solve_ivp DOP853 (tests/python/rocket_harness/reference.py, event location for
  the apogee);
* fixed-step RK4 at dt 1e-3 s (the paper ran ode45 at 1 ms), written here on
  reference.py's right-hand side, a dt sweep, and dt 1e-3 with the first 10 ms (the
  launch transient at V0 = 1 mm/s) in steps of 1e-5 s;
* RocketPy (PyPI) in its 3-DOF point-mass mode, if it is installed;
* the in-process FMU (fmi crate) and the pure Rust model: not timed here but read from
  criterion's estimates (``cargo bench --bench flight``, target/criterion/), and the
  parallel throughput from ``cargo run --release --example throughput -- --json
  target/bench/throughput.json``. ``scripts/bench`` runs all of it in order; without those
  results (target/criterion/, target/bench/throughput.json) the tables say so and leave
  their rows out.

Apogee errors are against a converged reference: the FMU at rel_tol 1e-13 with the same ISA
convention as the candidate (geopotential=false, the paper's, for the FMU, the Rust model,
scipy and RK4; geopotential=true for JSBSim and RocketPy, which convert geometric altitude
to geopotential before the ISA). Both references are cross-checked against independent
scipy integrations (reference.py and jsbsim_rocket.reference).

Every timing is repeated; tables show the minimum and the median of the repeats (the
machine may be shared). Outputs in target/bench/: results.json, tables.md,
accuracy_vs_cost.png.

    .venv/bin/python scripts/bench.py [--quick] [--no-rocketpy]

Needs the harness package rocket_harness in the venv (scripts/setup-tests installs it).
"""

from __future__ import annotations

import argparse
import ctypes
import datetime
import gc
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

try:
    from rocket_harness import capi
    from rocket_harness import jsbsim_rocket as jr
    from rocket_harness import reference as ref
    from rocket_harness.fmu import FLIGHT_LIMIT_S, Instance, RocketFMU
    from rocket_harness.paths import require_fmu
except ImportError as e:
    sys.exit(f"scripts/bench.py: {e}: the harness package rocket_harness is not installed in "
             f"{sys.executable}; run scripts/setup-tests (it does `pip install -e tests/python`)")

REPO = Path(__file__).resolve().parents[1]

OUT = REPO / "target" / "bench"
CRITERION = REPO / "target" / "criterion"

RTOLS = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
RTOL_DEFAULT = 1e-8  # the FMU's default rel_tol
RTOL_REF = 1e-13
FOURIER = ["a0"] + [f"a[{i}]" for i in range(1, 13)] + [f"b[{i}]" for i in range(1, 13)]
SUMMARY = ["h_max", "t_apogee", "fuel_used"]
JSBSIM_DEFAULT_DT = 1.0 / 120.0
NO_CRITERION = ("no criterion results in target/criterion/ (step 2 of scripts/bench, `cargo bench "
                "--bench flight`, writes them): the rows of the FMU in process and of the Rust "
                "model, the ratio column and the long-burn timings are left out")
NO_THROUGHPUT = ("no target/bench/throughput.json (step 3 of scripts/bench, `cargo run --release "
                 "--example throughput -- --json target/bench/throughput.json`, writes it): the "
                 "scaling table is left out")


# --------------------------------------------------------------------------------------
# Timing
# --------------------------------------------------------------------------------------


def timed(fn, number: int, repeats: int) -> dict:
    """Seconds per call of ``fn()``: ``repeats`` runs of ``number`` calls (gc off)."""
    fn()  # warm up
    runs = []
    for _ in range(repeats):
        gc.collect()
        gc.disable()
        try:
            start = time.perf_counter()
            for _ in range(number):
                fn()
            runs.append((time.perf_counter() - start) / number)
        finally:
            gc.enable()
    return dict(min=min(runs), median=statistics.median(runs), runs=runs, number=number)


def fmt_time(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:.1f} us"
    if s < 1.0:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


def fmt_err(e: float | None) -> str:
    if e is None:
        return "-"
    a = abs(e)
    if a < 1e-3:
        return f"{e * 1e6:+.3g} um"
    if a < 1.0:
        return f"{e * 1e3:+.3g} mm"
    return f"{e:+.3f} m"


# --------------------------------------------------------------------------------------
# The FMU through fmpy
# --------------------------------------------------------------------------------------


class Flyer:
    """One instance initialized with ``setup`` and snapshotted, as an optimizer keeps it, and
    its flight three ways: the same FMI calls, the same apogee.

    ``fly``: fmpy's FMU2Slave methods (rocket_harness.fmu's flight: restore, set, one
    doStep, get). ``fly_ctypes``: the same four calls without fmpy (CtypesFlight).
    ``fly_reset``: fmi2Reset, the setup parameters and the initialization instead of
    restoring the snapshot.
    """

    def __init__(self, model: RocketFMU, setup: dict):
        self.setup = {"end_at_apogee": True, **setup}
        self.inst = model.instance()
        self.inst.initialize(self.setup)
        self.inst.snapshot()
        self.fly = self.inst.flight(FOURIER, SUMMARY)
        self.fly_ctypes = CtypesFlight(model, self.inst)
        self.fly_reset = self.inst.flight(FOURIER, SUMMARY, start=self._reinitialize)

    def _reinitialize(self):
        self.inst.reset()
        self.inst.initialize(self.setup)

    def close(self):
        self.inst.free()


class CtypesFlight:
    """The snapshot flight's four C calls on fmpy's instance, through the harness's own ctypes
    binding of the same loaded library (rocket_harness.capi), with prebuilt arrays: the
    library's cost without fmpy's per-call wrappers."""

    def __init__(self, model: RocketFMU, inst: Instance):
        lib = capi.load(model.library)
        self._set_state, self._set_real = lib.fmi2SetFMUstate, lib.fmi2SetReal
        self._do_step, self._get_real = lib.fmi2DoStep, lib.fmi2GetReal
        self._component, self._state = inst.fmu.component, inst.state
        self._vrs = capi.uints(inst.real_vrs(FOURIER))
        self._values = (ctypes.c_double * len(FOURIER))()
        self._out_vrs = capi.uints(inst.real_vrs(SUMMARY))
        self._out = (ctypes.c_double * len(SUMMARY))()

    def __call__(self, values) -> list:
        c = self._component
        self._values[:] = values
        self._set_state(c, self._state)
        self._set_real(c, self._vrs, len(self._vrs), self._values)
        status = self._do_step(c, 0.0, FLIGHT_LIMIT_S, 1)
        if status not in (capi.OK, capi.DISCARD):  # fmi2Discard: the flight ended at apogee
            raise RuntimeError(f"fmi2DoStep returned {status}")
        self._get_real(c, self._out_vrs, len(self._out_vrs), self._out)
        return list(self._out)


def neutral_values(model: RocketFMU) -> list:
    return [model.start("a0")] + [0.0] * (len(FOURIER) - 1)


# --------------------------------------------------------------------------------------
# JSBSim, RK4, RocketPy
# --------------------------------------------------------------------------------------


def jsbsim_flight(dt: float, profile=None) -> dict:
    """One JSBSim flight to apogee (flat planet), stopping as jsbsim_rocket.fly does.

    Returns the apogee (parabola through the last three samples, as jsbsim_rocket.fly) and
    the wall time of the flight loop alone and of load + loop.
    """
    profile = profile or jr.neutral()
    t0 = time.perf_counter()
    with jr.prepare_root(profile, jr.TABLE1, True) as tmp:
        fdm = jr.load_fdm(Path(tmp), dt, "flat", 0.0, 0.0)
        h_node = fdm.get_property_manager().get_node("position/h-sl-meters")
        t_burn = profile.t_burn
        gc.disable()
        t1 = time.perf_counter()
        ts, hs = [fdm.get_sim_time()], [h_node.get_double_value()]
        n = 1
        while True:
            fdm.run()
            t, h = fdm.get_sim_time(), h_node.get_double_value()
            ts.append(t)
            hs.append(h)
            n += 1
            if n > 4 and h < hs[-2] and t > t_burn:
                break
            if t > 200.0:
                raise RuntimeError("JSBSim: no apogee before 200 s")
            if n > 8:  # keep the last few samples only
                del ts[0], hs[0]
                n -= 1
        t2 = time.perf_counter()
        gc.enable()
    t3 = time.perf_counter()
    t_ap, h_ap = jr.parabola_vertex(ts[-3:], hs[-3:])
    return dict(apogee=float(h_ap), t_apogee=float(t_ap), loop=t2 - t1, total=t3 - t0)


def rk4_apogee(rocket: ref.Rocket, dt: float, t_fine: float = 0.0,
               dt_fine: float = 0.0) -> tuple[float, int]:
    """Fixed-step classical RK4 on reference.py's right-hand side, to apogee.

    The burn [0, t_burn] is split into equal steps of about dt that land on t_burn (where
    the thrust stops), then steps of dt. The apogee is located inside the last step by
    Newton iterations on the RK4 step length s with vz(s) = 0, so it carries the method's
    error, not an interpolation's. With t_fine > 0 the first t_fine seconds are flown in
    steps of dt_fine (the launch transient at V0). Returns (apogee, RHS evaluations).
    """
    rhs = ref.derivatives
    flight = ref.FLIGHT
    evals = 0

    def step(t, y, h, f_thrust):
        nonlocal evals
        evals += 4
        k1 = rhs(rocket, t, y, flight, f_thrust)
        k2 = rhs(rocket, t + 0.5 * h, y + 0.5 * h * k1, flight, f_thrust)
        k3 = rhs(rocket, t + 0.5 * h, y + 0.5 * h * k2, flight, f_thrust)
        k4 = rhs(rocket, t + h, y + h * k3, flight, f_thrust)
        return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    y = np.array([0.0, 0.0, rocket.V0 * math.cos(rocket.gamma0),
                  rocket.V0 * math.sin(rocket.gamma0), rocket.m0])
    # The default rocket's thrust is the neutral constant a0 (Fourier series, a = b = 0).
    f_burn = rocket.commanded_thrust(0.0)
    n_fine = round(t_fine / dt_fine) if t_fine > 0.0 else 0
    for k in range(n_fine):
        y = step(k * dt_fine, y, dt_fine, f_burn)
    t0 = n_fine * dt_fine
    n_burn = max(1, round((rocket.t_burn - t0) / dt))
    h_burn = (rocket.t_burn - t0) / n_burn
    for k in range(n_burn):
        y = step(t0 + k * h_burn, y, h_burn, f_burn)
    t = rocket.t_burn
    while True:
        y1 = step(t, y, dt, 0.0)
        if y1[3] < 0.0:
            break
        y, t = y1, t + dt
    s = dt * y[3] / (y[3] - y1[3])
    for _ in range(8):
        ys = step(t, y, s, 0.0)
        az = rhs(rocket, t + s, ys, flight, 0.0)[3]
        evals += 1
        ds = -ys[3] / az
        s += ds
        if abs(ds) < 1e-13:
            break
    return float(step(t, y, s, 0.0)[1]), evals


def rocketpy_version() -> str | None:
    from importlib import metadata

    try:
        return metadata.version("rocketpy")
    except metadata.PackageNotFoundError:
        return None


def rocketpy_setup(exact_density: bool = False):
    """RocketPy's point-mass (3-DOF) rocket with the paper's data, or None if absent.

    Constant g 9.81, ISA ("standard_atmosphere"), Earth rotation switched off (the
    Coriolis term), CD 0.24059 on and off power, reference area 0.01348 m2 (radius from
    it), a constant neutral thrust for 6.16 s with 10.84 kg of propellant (RocketPy's mass
    flow is F / (I_total / m_prop) = F / (g Isp) with g = 9.81, as the paper's), 23.84 kg
    dry mass, launched from a 1 cm rail at 89.99 deg (RocketPy needs a rail; 1 mm or 10 cm
    change the apogee by 15 um).

    exact_density: replace RocketPy's ISA density (its pressure is a natural cubic spline
    through 100 samples from 0 to 80 km, off by about 1e-4 in density below 11 km) with the
    exact ISA 1976 density of jsbsim_rocket.isa_density (geopotential), to show what the
    spline is worth.
    """
    if rocketpy_version() is None:
        return None
    from rocketpy import Environment, PointMassMotor, PointMassRocket

    p = jr.TABLE1
    env = Environment(gravity=p["g"], latitude=0.0, longitude=0.0, elevation=0.0)
    env.set_atmospheric_model(type="standard_atmosphere")
    env.earth_rotation_vector = [0.0, 0.0, 0.0]
    if exact_density:
        from rocketpy import Function

        env.density = Function(lambda h: jr.isa_density(h, True))
    motor = PointMassMotor(thrust_source=jr.mean_thrust(), dry_mass=0.0,
                           propellant_initial_mass=p["m_fuel"], burn_time=p["t_burn"])
    rocket = PointMassRocket(radius=math.sqrt(p["S_ref"] / math.pi),
                             mass=p["m0"] - p["m_fuel"], center_of_mass_without_motor=0.0,
                             power_off_drag=p["CD"], power_on_drag=p["CD"])
    rocket.add_motor(motor, position=0)
    return dict(version=rocketpy_version(), env=env, rocket=rocket)


def rocketpy_flight(rp: dict, rtol: float | None, atol: float | None = None):
    """One RocketPy flight to apogee; rtol None: RocketPy's defaults (rtol 1e-6, atol 1e-3
    on positions and velocities); atol: the same absolute tolerance on all 13 states."""
    from rocketpy import Flight

    kw = {} if rtol is None else dict(rtol=rtol)
    if atol is not None:
        kw["atol"] = [atol] * 13
    fl = Flight(rocket=rp["rocket"], environment=rp["env"], rail_length=0.01,
                inclination=math.degrees(jr.TABLE1["gamma0"]), heading=0.0,
                terminate_on_apogee=True, simulation_mode="3 DOF", verbose=False, **kw)
    return float(fl.apogee)


# --------------------------------------------------------------------------------------
# Rust results
# --------------------------------------------------------------------------------------


def criterion_results() -> dict:
    """{full_id: {median, mean, min}} in seconds per iteration, from target/criterion."""
    out = {}
    for bench in CRITERION.glob("**/new/benchmark.json"):
        info = json.loads(bench.read_text())
        est = json.loads((bench.parent / "estimates.json").read_text())
        sample = json.loads((bench.parent / "sample.json").read_text())
        per_iter = [t / n for t, n in zip(sample["times"], sample["iters"])]
        out[info["full_id"]] = dict(median=est["median"]["point_estimate"] * 1e-9,
                                    mean=est["mean"]["point_estimate"] * 1e-9,
                                    min=min(per_iter) * 1e-9,
                                    mtime=bench.stat().st_mtime)
    return out


def machine() -> dict:
    def run(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        except (OSError, subprocess.CalledProcessError):
            return ""

    model = next((ln.split(":", 1)[1].strip() for ln in run(["lscpu"]).splitlines()
                  if ln.startswith("Model name")), platform.processor())
    import fmpy
    import jsbsim
    import scipy

    versions = dict(python=platform.python_version(), numpy=np.__version__,
                    scipy=scipy.__version__, fmpy=fmpy.__version__, jsbsim=jsbsim.__version__,
                    rustc=run(["rustc", "--version"]).strip())
    versions["rocketpy"] = rocketpy_version() or "not installed"
    return dict(date=datetime.datetime.now().isoformat(timespec="seconds"), cpu=model,
                cores=os.cpu_count(), kernel=platform.release(), versions=versions,
                load_average=os.getloadavg())


# --------------------------------------------------------------------------------------
# The run
# --------------------------------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats and sweep points")
    ap.add_argument("--no-rocketpy", action="store_true")
    args = ap.parse_args()
    try:
        path = require_fmu(REPO)
    except FileNotFoundError as e:
        sys.exit(f"scripts/bench.py: {e}")
    with RocketFMU(path) as model:  # read and extracted once, for every instance below
        run(args, model)


def run(args, model: RocketFMU):
    OUT.mkdir(parents=True, exist_ok=True)
    rep_fast, rep_slow = (3, 2) if args.quick else (7, 3)
    n_fmpy = 300 if args.quick else 1000
    res = dict(machine=machine(), fmu=model.path)
    print(f"{res['machine']['date']}  {res['machine']['cpu']}, {res['machine']['cores']} cores, "
          f"load {res['machine']['load_average']}", flush=True)
    values = neutral_values(model)

    # -- converged references -----------------------------------------------------------
    refs = {}
    for geo in (False, True):
        fl = Flyer(model, {"rel_tol": RTOL_REF, "geopotential": geo})
        refs[geo] = fl.fly(values)[0]
        fl.close()
    t = time.perf_counter()
    scipy_tight = ref.apogee(ref.Rocket(), rtol=1e-13, atol=1e-13)[0]
    t_scipy_tight = time.perf_counter() - t
    jr_geo = jr.reference(geopotential=True).apogee
    res["references"] = dict(
        fmu_rtol_1e13=refs[False], fmu_rtol_1e13_geopotential=refs[True],
        reference_py_dop853_rtol_atol_1e13=scipy_tight,
        jsbsim_rocket_reference_geopotential_rtol_1e11=jr_geo)
    print(f"references: FMU rel_tol 1e-13 {refs[False]:.6f} m (paper ISA), "
          f"{refs[True]:.6f} m (geopotential); reference.py DOP853 1e-13: {scipy_tight:.6f} m "
          f"(diff {scipy_tight - refs[False]:+.2e}, {t_scipy_tight:.1f} s); "
          f"jsbsim_rocket.reference geopotential: {jr_geo:.6f} m "
          f"(diff {jr_geo - refs[True]:+.2e})", flush=True)

    rows = []  # the single-flight table

    def add(name, tm, apogee, geo, note="", group="single", **extra):
        err = None if apogee is None else apogee - refs[geo]
        row = dict(name=name, group=group, min=tm["min"], median=tm["median"],
                   apogee=apogee, error=err, reference="geopotential" if geo else "paper ISA",
                   note=note, **extra)
        rows.append(row)
        print(f"  {name:<52} min {fmt_time(tm['min']):>10}  median {fmt_time(tm['median']):>10}"
              f"  error {fmt_err(err):>12}", flush=True)
        return row

    # -- FMU through fmpy -----------------------------------------------------------------
    print("FMU through fmpy (FMU2Slave kept alive):", flush=True)
    # The millimetre target: the loosest rel_tol of the sweep whose apogee error is < 1 mm.
    errors = {}
    for rtol in RTOLS:
        fl = Flyer(model, {"rel_tol": rtol})
        errors[rtol] = fl.fly(values)[0] - refs[False]
        fl.close()
    rtol_mm = next(r for r in RTOLS if abs(errors[r]) < 1e-3)
    res["rtol_mm"] = rtol_mm
    print(f"  loosest rel_tol with an apogee error below 1 mm: {rtol_mm:g}", flush=True)
    fmpy_curve = []
    for rtol in RTOLS:
        fl = Flyer(model, {"rel_tol": rtol})
        h = fl.fly(values)[0]
        assert abs(fl.fly_ctypes(values)[0] - h) == 0.0
        tm = timed(lambda: fl.fly(values), n_fmpy, rep_fast)
        tc = timed(lambda: fl.fly_ctypes(values), n_fmpy, rep_fast)
        fmpy_curve.append(dict(rtol=rtol, apogee=h, error=h - refs[False],
                               fmpy=tm, ctypes=tc))
        if rtol in (RTOL_DEFAULT, rtol_mm):
            add(f"FMU via fmpy, snapshot, rel_tol {rtol:g}", tm, h, False, rtol=rtol)
            add(f"FMU via ctypes on fmpy's instance, snapshot, rel_tol {rtol:g}", tc, h, False,
                rtol=rtol)
        if rtol == RTOL_DEFAULT:
            assert abs(fl.fly_reset(values)[0] - h) == 0.0
            tr = timed(lambda: fl.fly_reset(values), n_fmpy // 2, rep_fast)
            add(f"FMU via fmpy, reset + re-initialize, rel_tol {rtol:g}", tr, h, False,
                rtol=rtol)
        fl.close()
    res["fmpy_curve"] = fmpy_curve
    print("  rel_tol sweep: " + ", ".join(
        f"{c['rtol']:g}: {fmt_time(c['fmpy']['min'])} ({fmt_err(c['error'])})"
        for c in fmpy_curve), flush=True)

    # -- JSBSim -------------------------------------------------------------------------
    print("JSBSim (flat planet, Python API):", flush=True)
    dts = [JSBSIM_DEFAULT_DT, 4e-3, 2e-3, 1e-3, 5e-4, 2e-4] + ([] if args.quick else [1e-4])
    check = jr.fly(jr.neutral(), 1e-3, "flat").apogee
    jsb_curve = []
    for dt in dts:
        runs = [jsbsim_flight(dt) for _ in range(rep_slow)]
        loop = [r["loop"] for r in runs]
        total = [r["total"] for r in runs]
        h = runs[0]["apogee"]
        if dt == 1e-3:
            assert abs(h - check) < 1e-9, (h, check)  # same flight as jsbsim_rocket.fly
        c = dict(dt=dt, apogee=h, error=h - refs[True],
                 loop=dict(min=min(loop), median=statistics.median(loop)),
                 total=dict(min=min(total), median=statistics.median(total)),
                 steps=round(runs[0]["t_apogee"] / dt))
        jsb_curve.append(c)
        if dt in (1e-3, JSBSIM_DEFAULT_DT):
            # The project's cross-check function: load + fly, 5 properties sampled per step.
            c["jsbsim_rocket_fly"] = timed(lambda: jr.fly(jr.neutral(), dt, "flat"), 1, rep_slow)
            label = "1/120 (default)" if dt == JSBSIM_DEFAULT_DT else f"{dt:g}"
            add(f"JSBSim dt {label} s, flight loop", c["loop"], h, True, dt=dt,
                load_and_fly=c["total"], jsbsim_rocket_fly=c["jsbsim_rocket_fly"])
    res["jsbsim_curve"] = jsb_curve
    print("  dt sweep: " + ", ".join(
        f"{c['dt']:.3g}: {fmt_time(c['loop']['min'])} ({fmt_err(c['error'])})"
        for c in jsb_curve), flush=True)

    # -- scipy solve_ivp ------------------------------------------------------------------
    print("scipy solve_ivp DOP853 (rocket_harness/reference.py):", flush=True)
    rocket = ref.Rocket()
    scipy_curve = []
    for rtol in ([1e-6, 1e-8, 1e-10] if args.quick else [1e-4, 1e-6, 1e-8, 1e-10, 1e-12]):
        atol = min(ref.ATOL, rtol * 1e-3)
        h = ref.apogee(rocket, rtol=rtol, atol=atol)[0]
        tm = timed(lambda: ref.apogee(rocket, rtol=rtol, atol=atol), 1, rep_slow + 2)
        scipy_curve.append(dict(rtol=rtol, atol=atol, apogee=h, error=h - refs[False], **tm))
        if rtol == ref.RTOL:
            add(f"scipy solve_ivp DOP853, rtol {rtol:g} atol {atol:g}", tm, h, False)
    res["scipy_curve"] = scipy_curve

    # -- RK4 --------------------------------------------------------------------------------
    print("fixed-step RK4 (numpy, reference.py right-hand side):", flush=True)
    rk4_curve = []
    for dt in ([1e-2, 1e-3] if args.quick else [1e-2, 5e-3, 2e-3, 1e-3, 5e-4]):
        h, evals = rk4_apogee(rocket, dt)
        tm = timed(lambda: rk4_apogee(rocket, dt), 1, rep_slow if dt >= 1e-3 else 2)
        rk4_curve.append(dict(dt=dt, apogee=h, error=h - refs[False], evals=evals, **tm))
        if dt == 1e-3:
            add(f"RK4 dt 1e-3 s ({evals} RHS evaluations)", tm, h, False, evals=evals)
    # The same with the launch transient resolved: the first 10 ms in steps of 1e-5 s.
    h, evals = rk4_apogee(rocket, 1e-3, 0.01, 1e-5)
    tm = timed(lambda: rk4_apogee(rocket, 1e-3, 0.01, 1e-5), 1, rep_slow)
    rk4_curve.append(dict(dt=1e-3, fine="first 10 ms at 1e-5 s", apogee=h,
                          error=h - refs[False], evals=evals, **tm))
    res["rk4_curve"] = rk4_curve
    print("  dt sweep: " + ", ".join(
        f"{c['dt']:g}: {fmt_time(c['min'])} ({fmt_err(c['error'])})" for c in rk4_curve),
        flush=True)

    # -- RocketPy -------------------------------------------------------------------------
    rp = None if args.no_rocketpy else rocketpy_setup()
    rp_curve = []
    if rp is None:
        print("RocketPy: not installed (pip install rocketpy) or skipped", flush=True)
    else:
        print(f"RocketPy {rp['version']} 3-DOF point mass:", flush=True)
        rp_exact = rocketpy_setup(exact_density=True)
        settings = [(None, None), (1e-8, 1e-7), (1e-10, 1e-9), (1e-12, 1e-12)]
        for exact, model in ((False, rp), (True, rp_exact)):
            for rtol, atol in settings[:2] if args.quick else settings:
                h = rocketpy_flight(model, rtol, atol)
                tm = timed(lambda: rocketpy_flight(model, rtol, atol), 1, rep_slow + 2)
                label = ("defaults (rtol 1e-6, atol 1e-3)" if rtol is None
                         else f"rtol {rtol:g}, atol {atol:g}")
                rp_curve.append(dict(rtol=rtol or 1e-6, atol=atol, label=label,
                                     exact_density=exact, apogee=h, error=h - refs[True],
                                     **tm))
                if not exact and rtol in (None, 1e-10):
                    add(f"RocketPy {rp['version']} 3-DOF, {label}", tm, h, True, rtol=rtol)
    res["rocketpy_curve"] = rp_curve
    res["rocketpy"] = rp["version"] if rp else None

    # -- long burns: accuracy (the timings are Rust's: criterion and throughput) ---------
    print("long burns (t_burn 61.6 s):", flush=True)
    long_burns = []
    for name, factor in (("same propellant", 1.0), ("10x propellant", 10.0)):
        m_fuel = factor * jr.TABLE1["m_fuel"]
        m0 = jr.TABLE1["m0"] + (factor - 1.0) * jr.TABLE1["m_fuel"]
        a0 = m_fuel * jr.TABLE1["g"] * jr.TABLE1["Isp"] / 61.6
        setup = dict(m0=m0, m_fuel=m_fuel, t_burn=61.6, omega=2 * math.pi / 61.6)
        vals = [a0] + [0.0] * (len(FOURIER) - 1)
        out = {}
        for rtol in (RTOL_DEFAULT, RTOL_REF):
            fl = Flyer(model, {"rel_tol": rtol, **setup})
            out[rtol] = fl.fly(vals)
            fl.close()
        rk = ref.Rocket(m0=m0, m_fuel=m_fuel, t_burn=61.6, a0=a0, omega=2 * math.pi / 61.6)
        tr = ref.simulate(rk, t_end=2000.0, stop_at_apogee=True, rtol=1e-13, atol=1e-15)
        row = dict(case=f"t_burn 61.6 s, {name}", m0=m0, m_fuel=m_fuel, a0=a0,
                   apogee=out[RTOL_DEFAULT][0], t_apogee=out[RTOL_DEFAULT][1],
                   error=out[RTOL_DEFAULT][0] - out[RTOL_REF][0],
                   reference_py=tr.h_max, t_liftoff_reference_py=tr.t_liftoff,
                   fmu_minus_reference_py=out[RTOL_REF][0] - tr.h_max)
        long_burns.append(row)
        print(f"  {row['case']}: apogee {row['apogee']:.6g} m at {row['t_apogee']:.4g} s, "
              f"rel_tol {RTOL_DEFAULT:g} error {fmt_err(row['error'])}, FMU 1e-13 - reference.py "
              f"{fmt_err(row['fmu_minus_reference_py'])}", flush=True)
    res["long_burns"] = long_burns

    # -- Rust (criterion, throughput) -----------------------------------------------------
    crit = criterion_results()
    res["criterion"] = crit
    inproc = {}
    for rtol in RTOLS:
        for kind in ("fmu_in_process", "rust_model"):
            k = f"single_flight/{kind}/{rtol:.0e}".replace("e-0", "e-")
            if k in crit:
                inproc[(kind, rtol)] = crit[k]
    errs = {c["rtol"]: c["error"] for c in fmpy_curve}
    for kind, label in (("fmu_in_process", "FMU in process (fmi crate, criterion)"),
                        ("rust_model", "Rust model, no FMI (criterion)")):
        for rtol in (RTOL_DEFAULT, rtol_mm):
            if (kind, rtol) in inproc:
                c = inproc[(kind, rtol)]
                add(f"{label}, rel_tol {rtol:g}", c, errs[rtol] + refs[False], False,
                    rtol=rtol, kind=kind)
    # The flight with its gradient (sensitivities = true, the 25 gradient outputs read too).
    for rtol in (RTOL_DEFAULT, 1e-10):
        k = f"single_flight/fmu_in_process_sensitivities/{rtol:.0e}".replace("e-0", "e-")
        if k in crit and rtol in errs:
            inproc[("sensitivities", rtol)] = crit[k]
            add(f"FMU in process with sensitivities (criterion), rel_tol {rtol:g}", crit[k],
                None, False, rtol=rtol, kind="sensitivities")
        k = f"single_flight/rust_model_sensitivities/{rtol:.0e}".replace("e-0", "e-")
        if k in crit and rtol in errs:
            add(f"Rust model with sensitivities, no FMI (criterion), rel_tol {rtol:g}", crit[k],
                None, False, rtol=rtol, kind="rust_model_sensitivities")
    thr_path = OUT / "throughput.json"
    res["throughput"] = json.loads(thr_path.read_text()) if thr_path.is_file() else None
    res["missing"] = ([NO_CRITERION] if not inproc else []) + ([NO_THROUGHPUT] if res["throughput"] is None else [])
    for note in res["missing"]:
        print(f"note: {note}", flush=True)

    (OUT / "results.json").write_text(json.dumps(res, indent=1, default=str))
    tables = make_tables(res, rows, inproc, refs)
    (OUT / "tables.md").write_text(tables)
    plot(res, inproc, OUT / "accuracy_vs_cost.png")
    print("\n" + tables)
    print(f"wrote {OUT / 'results.json'}, {OUT / 'tables.md'}, {OUT / 'accuracy_vs_cost.png'}")


# --------------------------------------------------------------------------------------
# Tables and plot
# --------------------------------------------------------------------------------------


def make_tables(res, rows, inproc, refs) -> str:
    m = res["machine"]
    base = inproc.get(("fmu_in_process", RTOL_DEFAULT))
    lines = [f"Run {m['date']} on {m['cpu']} ({m['cores']} cores, load average at start "
             f"{', '.join(f'{x:.2f}' for x in m['load_average'])}); "
             + ", ".join(f"{k} {v}" for k, v in m["versions"].items()) + ".", ""]
    lines += [f"Note: {note}." for note in res["missing"]] + ([""] if res["missing"] else [])
    r = res["references"]
    lines += [
        "Converged references: FMU at rel_tol 1e-13, "
        f"{r['fmu_rtol_1e13']:.6f} m (paper ISA convention; reference.py DOP853 at "
        f"rtol = atol = 1e-13: {r['reference_py_dop853_rtol_atol_1e13']:.6f} m, "
        f"{fmt_err(r['reference_py_dop853_rtol_atol_1e13'] - r['fmu_rtol_1e13'])}) and "
        f"{r['fmu_rtol_1e13_geopotential']:.6f} m (geopotential=true, for JSBSim and "
        f"RocketPy; jsbsim_rocket.reference: "
        f"{r['jsbsim_rocket_reference_geopotential_rtol_1e11']:.6f} m, "
        f"{fmt_err(r['jsbsim_rocket_reference_geopotential_rtol_1e11'] - r['fmu_rtol_1e13_geopotential'])}).",
        "",
        "### One flight of the default rocket to apogee",
        "",
        f"| what | time per flight (min) | median | ratio to FMU in process (rel_tol {RTOL_DEFAULT:g}, min) "
        "| apogee error | against |",
        "|---|---|---|---|---|---|",
    ]
    order = ["FMU in process", "Rust model", "FMU via", "scipy", "RK4", "JSBSim",
             "RocketPy"]
    rows = sorted(rows, key=lambda x: (next(i for i, o in enumerate(order)
                                            if x["name"].startswith(o)), x["min"]))
    for x in rows:
        ratio = f"{x['min'] / base['min']:.3g}" if base else "-"
        extra = ""
        if "load_and_fly" in x:
            extra = (f" (load + fly: {fmt_time(x['load_and_fly']['min'])}; "
                     f"jsbsim_rocket.fly: {fmt_time(x['jsbsim_rocket_fly']['min'])})")
        lines.append(f"| {x['name']}{extra} | {fmt_time(x['min'])} | {fmt_time(x['median'])} | "
                     f"{ratio} | {fmt_err(x['error'])} | {x['reference']} |")

    # The issue-9 ratios, from this run's rows.
    def row_named(prefix):
        return next((x for x in rows if x["name"].startswith(prefix)), None)
    fmpy_default = row_named(f"FMU via fmpy, snapshot, rel_tol {RTOL_DEFAULT:g}")
    jsb = row_named("JSBSim dt 0.001 s")
    if fmpy_default and jsb:
        lines += ["", f"JSBSim at dt 0.001 s over the FMU through fmpy at the default rel_tol "
                  f"{RTOL_DEFAULT:g} (medians): {jsb['median'] / fmpy_default['median']:,.0f}x."]
    for rtol in (RTOL_DEFAULT, 1e-10):
        sens, plain = inproc.get(("sensitivities", rtol)), inproc.get(("fmu_in_process", rtol))
        if sens and plain:
            lines += ["", f"A flight with its gradient (sensitivities) over a plain flight, in "
                      f"process at rel_tol {rtol:g} (medians): "
                      f"{sens['median'] / plain['median']:.2f}x."]
    lines += ["", "### Accuracy versus cost", "",
              "FMU `rel_tol` sweep (error against rel_tol 1e-13; same apogee in process and "
              "through fmpy):", "",
              "| rel_tol | apogee error | FMU in process (min / median) | Rust model (min) | "
              "fmpy (min) | ctypes on fmpy's instance (min) |", "|---|---|---|---|---|---|"]
    for c in res["fmpy_curve"]:
        fi = inproc.get(("fmu_in_process", c["rtol"]))
        rm = inproc.get(("rust_model", c["rtol"]))
        lines.append(
            f"| {c['rtol']:g} | {fmt_err(c['error'])} | "
            f"{fmt_time(fi['min']) + ' / ' + fmt_time(fi['median']) if fi else '-'} | "
            f"{fmt_time(rm['min']) if rm else '-'} | {fmt_time(c['fmpy']['min'])} | "
            f"{fmt_time(c['ctypes']['min'])} |")
    lines += ["", "Fixed-step RK4 on reference.py's right-hand side (Python), error against the "
              "FMU at 1e-13 (paper ISA):", "",
              "| dt (s) | RHS evaluations | apogee error | time per flight (min / median) |",
              "|---|---|---|---|"]
    for c in res["rk4_curve"]:
        dt = f"{c['dt']:g}" + (f", {c['fine']}" if c.get("fine") else "")
        lines.append(f"| {dt} | {c['evals']} | {fmt_err(c['error'])} | "
                     f"{fmt_time(c['min'])} / {fmt_time(c['median'])} |")
    lines += ["", "JSBSim (flat planet), error against the FMU at 1e-13 with geopotential=true:",
              "", "| dt (s) | steps | apogee error | flight loop (min / median) | "
              "load + fly (min) |", "|---|---|---|---|---|"]
    for c in res["jsbsim_curve"]:
        dt = "1/120" if abs(c["dt"] - JSBSIM_DEFAULT_DT) < 1e-12 else f"{c['dt']:g}"
        lines.append(f"| {dt} | {c['steps']} | {fmt_err(c['error'])} | "
                     f"{fmt_time(c['loop']['min'])} / {fmt_time(c['loop']['median'])} | "
                     f"{fmt_time(c['total']['min'])} |")
    lines += ["", "scipy solve_ivp DOP853 (reference.py), error against the FMU at 1e-13:", "",
              "| rtol | atol | apogee error | time per flight (min / median) |",
              "|---|---|---|---|"]
    for c in res["scipy_curve"]:
        lines.append(f"| {c['rtol']:g} | {c['atol']:g} | {fmt_err(c['error'])} | "
                     f"{fmt_time(c['min'])} / {fmt_time(c['median'])} |")
    if res["rocketpy_curve"]:
        lines += ["", f"RocketPy {res['rocketpy']} 3-DOF, error against the FMU at 1e-13 with "
                  "geopotential=true:", "", "| atmosphere | tolerances | apogee error | "
                  "time per flight (min / median) |", "|---|---|---|---|"]
        for c in res["rocketpy_curve"]:
            atm = ("exact ISA density (diagnostic)" if c["exact_density"]
                   else "RocketPy standard_atmosphere")
            lines.append(f"| {atm} | {c['label']} | {fmt_err(c['error'])} | "
                         f"{fmt_time(c['min'])} / {fmt_time(c['median'])} |")
    thr = res.get("throughput")
    if thr:
        lines += ["", "### Scaling (examples/throughput.rs, rel_tol "
                  f"{thr[0]['rel_tol']:g}, one FMU instance per worker thread; load average "
                  f"at its start {thr[0].get('load_average', '?')})", "",
                  "| case | apogee | workers | flights/s (median) | best | per flight and "
                  "worker | speed-up vs 1 worker |", "|---|---|---|---|---|---|---|"]
        single = {}
        for t in thr:
            if t["workers"] == 1:
                single[t["case"]] = t["flights_per_s_median"]
            lines.append(
                f"| {t['case']} | {t['apogee_m']:.3f} m at {t['t_apogee_s']:.2f} s | "
                f"{t['workers']} | {t['flights_per_s_median']:.0f} | "
                f"{t['flights_per_s_best']:.0f} | "
                f"{fmt_time(t['workers'] / t['flights_per_s_median'])} | "
                f"{t['flights_per_s_median'] / single[t['case']]:.2f} |")
    long = [(k, v) for k, v in res["criterion"].items() if k.startswith("long_burn/")]
    if long:
        lines += ["", "Long burns, one flight (criterion, rel_tol 1e-10):", "",
                  "| benchmark | time per flight (min / median) |", "|---|---|"]
        for k, v in sorted(long):
            lines.append(f"| {k} | {fmt_time(v['min'])} / {fmt_time(v['median'])} |")
    lines += ["", "Long burns, accuracy (FMU via fmpy; reference.py DOP853 at rtol 1e-13, "
              "atol 1e-15):", "", f"| case | m0 / m_fuel / a0 | apogee at rel_tol {RTOL_DEFAULT:g} | "
              "error vs rel_tol 1e-13 | FMU 1e-13 minus reference.py |", "|---|---|---|---|---|"]
    for r in res["long_burns"]:
        lines.append(f"| {r['case']} | {r['m0']:.2f} kg / {r['m_fuel']:.2f} kg / {r['a0']:.1f} N "
                     f"| {r['apogee']:.6g} m at {r['t_apogee']:.4g} s | {fmt_err(r['error'])} | "
                     f"{fmt_err(r['fmu_minus_reference_py'])} |")
    return "\n".join(lines) + "\n"


def plot(res, inproc, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    floor = 1e-9
    fig, ax = plt.subplots(figsize=(9, 6))

    def series(xs, es, labels, style, name):
        es = [max(abs(e), floor) for e in es]
        ax.loglog(xs, es, style, label=name)
        for x, e, lab in zip(xs, es, labels):
            ax.annotate(lab, (x, e), textcoords="offset points", xytext=(4, 3), fontsize=7)

    fc = res["fmpy_curve"]
    pts = [(inproc[("fmu_in_process", c["rtol"])]["min"], c["error"], f"{c['rtol']:.0e}")
           for c in fc if ("fmu_in_process", c["rtol"]) in inproc]
    if pts:
        series(*zip(*pts), "o-", "FMU in process (fmi crate), rel_tol")
    series([c["fmpy"]["min"] for c in fc], [c["error"] for c in fc], [""] * len(fc), "s--",
           "FMU via fmpy (snapshot), rel_tol")
    rk = [c for c in res["rk4_curve"] if not c.get("fine")]
    series([c["min"] for c in rk], [c["error"] for c in rk], [f"{c['dt']:g}" for c in rk],
           "^-", "RK4 (Python), dt")
    for c in res["rk4_curve"]:
        if c.get("fine"):
            series([c["min"]], [c["error"]], ["1e-3"], "^", f"RK4 (Python), {c['fine']}")
    jc = res["jsbsim_curve"]
    series([c["loop"]["min"] for c in jc], [c["error"] for c in jc],
           ["1/120" if abs(c["dt"] - JSBSIM_DEFAULT_DT) < 1e-12 else f"{c['dt']:g}" for c in jc],
           "D-", "JSBSim (flight loop), dt")
    sc = res["scipy_curve"]
    series([c["min"] for c in sc], [c["error"] for c in sc], [f"{c['rtol']:.0e}" for c in sc],
           "v-", "scipy DOP853, rtol")
    rc = [c for c in res["rocketpy_curve"] if not c["exact_density"]]
    if rc:
        series([c["min"] for c in rc], [c["error"] for c in rc],
               [f"{c['rtol']:.0e}" for c in rc], "P-", "RocketPy 3-DOF, rtol")
    ax.axhline(1e-3, color="grey", lw=0.8, ls=":")
    ax.text(ax.get_xlim()[0] * 1.2, 1.15e-3, "1 mm", color="grey", fontsize=8)
    ax.set_xlabel("time per flight to apogee (s, min of repeats)")
    ax.set_ylabel(f"|apogee error| (m; floored at {floor:g})")
    ax.set_title("Default rocket, one flight to apogee: accuracy versus cost\n"
                 "(errors vs the FMU at rel_tol 1e-13; JSBSim and RocketPy vs its "
                 "geopotential variant)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
