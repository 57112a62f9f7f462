"""Black-box tests of the Rocket3DOF FMI 2.0 co-simulation FMU through fmpy.

What is checked, and against what:

* the modelDescription.xml is valid (fmpy.validate) and declares the
  specified interface (names, types, causalities, default start values);
* the FMU runs under fmpy's simulate_fmu and under a hand-written FMU2Slave
  loop, and stops cleanly at ground impact (fmi2Discard + fmi2Terminated);
* apogee (h_max, t_apogee) and the trajectory h(t), V(t), r(t), m(t) agree
  with the independent scipy reference (rocket_harness/reference.py) for a set of vehicles
  and thrust profiles;
* h_max does not depend on the communication step (it is root-found inside
  the FMU);
* bad parameter values and an invalid value reference are refused with
  fmi2Error and a log message naming the variable, and the process survives
  (a fresh instance still flies).

Tolerances: the reference is converged to ~1e-5 m in apogee (see
reference.RTOL/ATOL and test_reference_is_converged), so the 0.05 m apogee
tolerance is almost entirely the FMU's integration budget, of which it uses
little: at its default rel_tol 1e-10 its apogee is within 1 um of the one at
rel_tol 1e-13 (docs/benchmarks.md, the rel_tol sweep).  t_apogee: near the
apogee vz' ~ -g, so a 1e-3 s tolerance allows ~1 cm/s of vz error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Dict, Optional

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Error, fmi2Terminated
from fmpy.validation import validate_fmu

from rocket_harness import reference as ref
from rocket_harness.fmu import UNATTRIBUTED, Instance, callbacks
from rocket_harness.reference import INPUT, TABLE, Rocket

# ---------------------------------------------------------------------------
# Tolerances (see module docstring)
# ---------------------------------------------------------------------------

APOGEE_TOL_M = 0.05  # h_max vs reference
T_APOGEE_TOL_S = 1e-3  # t_apogee vs reference
H_TOL_M = 0.05  # h(t) vs reference
# r(t) vs reference.  Downrange is the most sensitive output: with gamma0 =
# 89.99 deg the launch velocity has vx = V0*cos(gamma0) = 1.7e-7 m/s, and r
# (tens of metres at 30 s) is set by how the integrator resolves the first
# milliseconds of the gravity turn.  An absolute tolerance of 1e-10 on vx is
# 6e-4 relative there, which shows up as centimetres of r later.
R_TOL_M = 0.05
V_TOL = 5e-3  # V(t) vs reference [m/s]; ~1e-5 relative at burn-out
M_TOL_KG = 1e-6  # m(t) vs reference
STEP_INDEPENDENCE_TOL_M = 1e-4  # h_max, comm step 0.01 s vs one step
STEP_INDEPENDENCE_TOL_S = 1e-5  # t_apogee, same comparison

SAMPLE_TIMES = (0.5, 2.0, 4.0, 6.0, 10.0, 20.0, 30.0)  # trajectory comparison points [s]

# ---------------------------------------------------------------------------
# Test vehicles / thrust profiles
# ---------------------------------------------------------------------------


def _harmonics(**coeffs: float) -> List[float]:
    """12 Fourier coefficients from keywords like h1=900.0, h3=250.0."""
    c = [0.0] * ref.N_FOURIER
    for key, value in coeffs.items():
        c[int(key[1:]) - 1] = value
    return c


CASES: Dict[str, Rocket] = {
    # paper Table 1, neutral thrust; flown with NO start values (FMU defaults)
    "default": Rocket(),
    # lighter, slimmer: apogee ~23 km, crosses the 20 km ISA layer boundary
    "light_slim": Rocket(m0=22.0, m_fuel=10.0, CD=0.2, S_ref=0.01),
    # heavier, fatter, longer burn
    "heavy": Rocket(m0=60.0, m_fuel=14.0, Isp=220.0, t_burn=8.0, CD=0.35, S_ref=0.02, d=0.16),
    # Fourier profile, min F ~1880 N > 0, same fuel (zero-mean harmonics)
    "fourier": Rocket(a=_harmonics(h1=900.0, h3=250.0), b=_harmonics(h1=400.0, h2=-600.0)),
    # regressive table ending at 6 s, 88 % of the fuel: burn ends by time
    "table_regressive": Rocket(thrust_model=TABLE, table_t=[0.0, 1.0, 3.0, 6.0],
                               table_F=[4800.0, 4200.0, 3000.0, 1500.0]),
    # progressive table, 105 % of the fuel: flame-out at ~5.975 s < t_burn
    "table_progressive_flameout": Rocket(thrust_model=TABLE, table_t=[0.0, 2.0, 4.0, 6.16],
                                         table_F=[1500.0, 3000.0, 4200.0, 5200.0]),
    # table starting at 0.3 s: the rocket rests on the pad (no fuel burned) until then
    "table_pad_hold": Rocket(thrust_model=TABLE, table_t=[0.3, 3.0, 6.0],
                             table_F=[4500.0, 3500.0, 2500.0]),
    # constant thrust from the input F_in
    "input_constant": Rocket(thrust_model=INPUT, F_in=3000.0),
    "geopotential": Rocket(geopotential=True),
    "skin_friction": Rocket(skin_friction=True),
    "lift_CL": Rocket(CL=0.01),
    "thrust_angle": Rocket(alpha_T=0.02),
    "gamma0_80deg": Rocket(gamma0=math.radians(80.0)),
}


def case_start_values(name: str) -> Dict[str, object]:
    """Start values for a case: none for 'default' (tests the FMU's own defaults)."""
    if name == "default":
        return {}
    return CASES[name].start_values(include_defaults=False)


@lru_cache(maxsize=None)
def reference_flight(name: str) -> ref.Trajectory:
    """Reference trajectory of a case, to ground impact (cached)."""
    return ref.simulate(CASES[name])


def stop_after_apogee(traj: ref.Trajectory) -> float:
    """A stop time past the apogee but well before ground impact."""
    return round(traj.t_apogee + 0.25 * (traj.t_impact - traj.t_apogee), 1)


TRAJ_OUTPUTS = ("h", "r", "downrange", "crossrange", "V", "m", "vx", "vz")
FINAL_OUTPUTS = ("h", "h_max", "t_apogee", "apogee_reached")


@dataclass
class Flight:
    samples: Dict[float, Dict[str, object]] = field(default_factory=dict)
    final: Dict[str, object] = field(default_factory=dict)
    t_stop: float = 0.0


_flight_cache: Dict[str, Flight] = {}


def fly_case(name: str, rocket_fmu) -> Flight:
    """Fly a case with FMU2Slave: steps to each SAMPLE_TIME, then one step to past the apogee."""
    if name in _flight_cache:
        return _flight_cache[name]
    traj = reference_flight(name)
    t_stop = stop_after_apogee(traj)
    flight = Flight(t_stop=t_stop)
    with rocket_fmu.instance() as inst:
        inst.initialize(case_start_values(name), stop_time=t_stop)
        for t in SAMPLE_TIMES:
            if t < traj.t_apogee:
                assert inst.step_to(t), f"{name}: doStep to {t} s discarded\n{inst.log_text()}"
                flight.samples[t] = inst.get_many(TRAJ_OUTPUTS)
        assert inst.step_to(t_stop), f"{name}: doStep to {t_stop} s discarded\n{inst.log_text()}"
        flight.final = inst.get_many(FINAL_OUTPUTS)
    _flight_cache[name] = flight
    return flight


# ---------------------------------------------------------------------------
# 0. The reference itself
# ---------------------------------------------------------------------------


def test_reference_default_apogee_is_about_12_7_km():
    """Neutral thrust with the paper's Table 1 data and its stated assumptions gives ~12.7 km,
    not the paper's published 9.35 km (with skin friction on the FMU gives 9352 m)."""
    h_max, t_ap = ref.apogee(Rocket())
    assert 12600.0 < h_max < 12800.0, h_max
    assert 45.0 < t_ap < 55.0, t_ap


@pytest.mark.parametrize("name", list(CASES))
def test_reference_is_converged(name):
    """The reference apogee changes by < 1 mm when tightening to rtol=atol=1e-13.

    Justifies attributing the whole 0.05 m apogee tolerance to the FMU.
    """
    h1, t1 = ref.apogee(CASES[name])
    h2, t2 = ref.apogee(CASES[name], rtol=1e-13, atol=1e-13)
    assert abs(h1 - h2) < 1e-3, (h1, h2)
    assert abs(t1 - t2) < 1e-6, (t1, t2)


def test_reference_isa_table_values():
    """ISA 1976 layer-base pressures (US Standard Atmosphere tables, 5 significant digits)."""
    expected = {0.0: 101325.0, 11000.0: 22632.1, 20000.0: 5474.89, 32000.0: 868.019,
                47000.0: 110.906, 51000.0: 66.9389, 71000.0: 3.95642}
    for H, p in expected.items():
        T, P, rho, a = ref.isa(H)
        assert P == pytest.approx(p, rel=2e-5), (H, P)
    assert ref.isa(0.0)[2] == pytest.approx(1.2250, rel=1e-4)
    assert ref.isa(0.0)[3] == pytest.approx(340.294, rel=1e-5)


# ---------------------------------------------------------------------------
# 1. modelDescription.xml
# ---------------------------------------------------------------------------


def test_validate_fmu_reports_no_problems(fmu_path):
    """fmpy.validate.validate_fmu (XSD, variable names, ModelStructure, units...) finds nothing."""
    problems = validate_fmu(fmu_path)
    assert problems == [], "\n".join(problems)


PARAMETERS_REAL = ["m0", "m_fuel", "Isp", "t_burn", "S_ref", "d", "L", "CD", "CL", "alpha_T", "g",
                   "gamma0", "V0", "rail_length", "rel_tol", "a0", "omega"] \
    + [f"a[{i}]" for i in range(1, 13)] + [f"b[{i}]" for i in range(1, 13)] \
    + [f"table_t[{k}]" for k in range(1, 65)] + [f"table_F[{k}]" for k in range(1, 65)]
PARAMETERS_OTHER = {"skin_friction": "Boolean", "geopotential": "Boolean",
                    "thrust_model": "Integer", "table_n": "Integer"}
OUTPUTS_REAL = ["h", "r", "V", "gamma", "vx", "vz", "m", "F", "D", "q", "rho", "mach", "accel",
                "h_max", "t_apogee", "fuel_used", "fuel_remaining", "impulse", "negative_impulse"]


def test_interface_variables(variables):
    """Every specified variable exists with the specified type and causality."""
    problems = []

    def check(name, causality, vtype):
        v = variables.get(name)
        if v is None:
            problems.append(f"missing {name}")
        elif v.causality != causality or v.type != vtype:
            problems.append(f"{name}: {v.causality} {v.type}, expected {causality} {vtype}")

    for name in PARAMETERS_REAL:
        check(name, "parameter", "Real")
    for name, vtype in PARAMETERS_OTHER.items():
        check(name, "parameter", vtype)
    check("F_in", "input", "Real")
    for name in OUTPUTS_REAL:
        check(name, "output", "Real")
    check("apogee_reached", "output", "Boolean")
    assert not problems, "\n".join(problems)


def test_default_start_values(variables):
    """Start values in the XML are the paper's Table 1 / spec defaults."""
    r = Rocket()
    expected = {"m0": r.m0, "m_fuel": r.m_fuel, "Isp": r.Isp, "t_burn": r.t_burn, "S_ref": r.S_ref,
                "d": r.d, "L": r.L, "CD": r.CD, "CL": r.CL, "alpha_T": r.alpha_T, "g": r.g,
                "gamma0": r.gamma0, "V0": r.V0, "rail_length": 0.0, "a0": r.a0_value,
                "omega": r.omega_value, "a[1]": 0.0, "b[12]": 0.0}
    problems = []
    for name, value in expected.items():
        start = float(variables[name].start)
        if not math.isclose(start, value, rel_tol=1e-9, abs_tol=1e-12):
            problems.append(f"{name}: start {start!r}, expected {value!r}")
    for name, value in {"skin_friction": "false", "geopotential": "false", "thrust_model": "1"}.items():
        start = str(variables[name].start).lower()
        if start not in (value, {"false": "0", "true": "1"}.get(value, value)):
            problems.append(f"{name}: start {start!r}, expected {value!r}")
    assert not problems, "\n".join(problems)


# ---------------------------------------------------------------------------
# 2. It runs under fmpy
# ---------------------------------------------------------------------------


def test_simulate_fmu_runs_with_start_values(fmu_path):
    """simulate_fmu with a start value, 30 s at 0.1 s: all outputs recorded, h(30) matches.

    At 30 s the rocket is still climbing; h and V are compared with the
    reference to the trajectory tolerances.
    """
    rocket = Rocket(CD=0.3)
    res = simulate_fmu(fmu_path, start_values={"CD": 0.3}, stop_time=30.0, output_interval=0.1)
    names = res.dtype.names
    for name in OUTPUTS_REAL + ["apogee_reached"]:
        assert name in names, f"output {name} not recorded"
    assert len(res) == 301 and res["time"][-1] == pytest.approx(30.0)
    traj = ref.simulate(rocket, t_end=40.0)
    expect = traj.outputs(30.0)
    assert res["h"][-1] == pytest.approx(expect["h"], abs=H_TOL_M)
    assert res["V"][-1] == pytest.approx(expect["V"], abs=V_TOL)
    assert not res["apogee_reached"][-1]


def test_simulate_fmu_default_apogee(fmu_path):
    """simulate_fmu to 80 s (past the apogee at ~50.3 s): h_max, t_apogee, apogee_reached."""
    h_ref, t_ref = ref.apogee(Rocket())
    res = simulate_fmu(fmu_path, stop_time=80.0, output_interval=0.1)
    assert res["time"][-1] == pytest.approx(80.0)
    assert res["apogee_reached"][-1]
    assert res["h_max"][-1] == pytest.approx(h_ref, abs=APOGEE_TOL_M)
    assert res["t_apogee"][-1] == pytest.approx(t_ref, abs=T_APOGEE_TOL_S)


def test_simulate_fmu_stops_at_ground_impact(fmu_path):
    """Past impact (~105.6 s) doStep returns fmi2Discard; simulate_fmu stops at the impact.

    Asserted: the last recorded time is within one output interval before the
    reference impact time (or at most 1e-3 s after it) and h there is not
    below ground by more than 0.05 m.
    """
    traj = reference_flight("default")
    dt = 0.5
    res = simulate_fmu(fmu_path, stop_time=200.0, output_interval=dt)
    t_last, h_last = res["time"][-1], res["h"][-1]
    assert t_last < 200.0, "simulation did not stop at ground impact"
    assert traj.t_impact - dt - 1e-9 <= t_last <= traj.t_impact + 1e-3, (t_last, traj.t_impact)
    assert h_last >= -H_TOL_M, h_last
    assert res["h_max"][-1] == pytest.approx(traj.h_max, abs=APOGEE_TOL_M)


def test_fmu2slave_manual_loop(model_description, unzipdir):
    """Manual FMU2Slave life cycle with value references from read_model_description.

    instantiate, setupExperiment, enter/exitInitializationMode, 40 doSteps of
    0.5 s, terminate, freeInstance; h and m at 20 s match the reference.
    """
    vrs = {v.name: v.valueReference for v in model_description.modelVariables}
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier=model_description.coSimulation.modelIdentifier,
                    instanceName="manual")
    fmu.instantiate(callbacks=callbacks())
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        t, dt = 0.0, 0.5
        for _ in range(40):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
            t += dt
        h, m = fmu.getReal([vrs["h"], vrs["m"]])
        fmu.terminate()
    finally:
        fmu.freeInstance()
    expect = reference_flight("default").outputs(20.0)
    assert h == pytest.approx(expect["h"], abs=H_TOL_M)
    assert m == pytest.approx(expect["m"], abs=M_TOL_KG)


SWITCHES = {"thrust_model": ["fourier", "table", "input"], "drag_model": ["constant", "mach_table"],
            "after_impact": ["end", "rest"]}
# An array of switches, one for each recovery device the FMU can have (chute_n's max): each
# element an Integer of its own.
CHUTE_TRIGGER = ["apogee", "altitude", "burnout"]


def switches(rocket_fmu) -> dict:
    """SWITCHES and the elements chute_trigger[k], k = 1 .. chute_n's max."""
    devices = int(rocket_fmu.variable("chute_n").max)
    assert devices >= 1
    return {**SWITCHES, **{f"chute_trigger[{k}]": CHUTE_TRIGGER for k in range(1, devices + 1)}}


def test_switches_are_integers_with_their_items_annotated_and_described(rocket_fmu):
    """The switches are FMI 2.0 Integers (libcosim ignores Enumerations): min and max are their
    items' values, the description lists the items ("...: 1 = end, 2 = rest"), and the
    VendorAnnotations give the same items by name, 1, 2, ... in the model's order."""
    assert set(rocket_fmu.items) == set(switches(rocket_fmu))
    for name, items in switches(rocket_fmu).items():
        v = rocket_fmu.variable(name)
        assert v.type == "Integer" and v.declaredType is None, name
        assert (int(v.min), int(v.max), int(v.start)) == (1, len(items), 1), name
        listed = ", ".join(f"{k} = {item}" for k, item in enumerate(items, start=1))
        assert v.description.endswith(": " + listed), v.description
        assert rocket_fmu.item_values(name) == {item: k for k, item in enumerate(items, start=1)}


def test_enumeration_by_item_name(rocket_fmu):
    """thrust_model set by its item name: "input" is the reference's INPUT; with F_in = 0 the
    rocket stays on the pad. An item the annotations do not list is refused by the harness."""
    with rocket_fmu.instance() as inst:
        inst.initialize({"thrust_model": "input", "F_in": 0.0})
        assert inst.get("thrust_model") == INPUT
        assert inst.step_to(1.0)
        assert inst.get("F") == 0.0 and inst.get("h") == 0.0
        with pytest.raises(ValueError, match="is not one of"):
            inst.set("thrust_model", "solid")


# ---------------------------------------------------------------------------
# 3. Agreement with the reference
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(CASES))
def test_apogee_matches_reference(name, rocket_fmu):
    """h_max within 0.05 m and t_apogee within 1e-3 s of the reference; apogee_reached set."""
    traj = reference_flight(name)
    got = fly_case(name, rocket_fmu).final
    assert got["apogee_reached"], got
    dh = got["h_max"] - traj.h_max
    dt = got["t_apogee"] - traj.t_apogee
    assert abs(dh) < APOGEE_TOL_M and abs(dt) < T_APOGEE_TOL_S, (
        f"{name}: FMU h_max={got['h_max']:.4f} m t_apogee={got['t_apogee']:.6f} s; "
        f"reference h_max={traj.h_max:.4f} m t_apogee={traj.t_apogee:.6f} s; "
        f"diff {dh:+.4f} m {dt:+.2e} s")


@pytest.mark.parametrize("name", list(CASES))
def test_trajectory_matches_reference(name, rocket_fmu):
    """h, downrange and r (0.05 m), V (5e-3 m/s), m (1e-6 kg) at the sample times before the
    apogee; the flight stays in the launch plane (crossrange 0, r = |downrange|).

    downrange is the sensitive one (see R_TOL_M): a failure in it alone with h and V
    fine points at the integrator's absolute tolerance on vx at launch.
    """
    traj = reference_flight(name)
    flight = fly_case(name, rocket_fmu)
    tol = {"h": H_TOL_M, "downrange": R_TOL_M, "r": R_TOL_M, "crossrange": 1e-12, "V": V_TOL,
           "m": M_TOL_KG}
    problems = []
    for t, got in flight.samples.items():
        expect = traj.outputs(t)
        for key, tl in tol.items():
            if not abs(got[key] - expect[key]) < tl:
                problems.append(f"t={t:5.1f} {key}: FMU {got[key]:.6f} ref {expect[key]:.6f} "
                                f"diff {got[key] - expect[key]:+.2e} (tol {tl:g})")
    assert not problems, f"{name}:\n" + "\n".join(problems)


def test_output_consistency(rocket_fmu):
    """Algebraic relations between outputs at t = 3 s (burning) and 20 s (coasting).

    V = |v|, gamma = atan2(vz, vx), rho and mach from the ISA at h,
    q = rho V^2/2, D = q S_ref CD, F = a0 while burning and 0 after,
    fuel_used = m0 - m, fuel_remaining = m - (m0 - m_fuel),
    impulse = g Isp fuel_used (because dm/dt = -F/(g Isp)), negative_impulse = 0
    for a positive profile.  All relative 1e-9 except impulse (1e-6: it is a
    separately integrated quantity).
    """
    r = Rocket()
    names = OUTPUTS_REAL
    with rocket_fmu.instance() as inst:
        inst.initialize({})
        inst.step_to(3.0)
        burn = inst.get_many(names)
        inst.step_to(20.0)
        coast = inst.get_many(names)
    problems = []

    def close(label, got, want, rel=1e-9, abs_=1e-9):
        if not math.isclose(got, want, rel_tol=rel, abs_tol=abs_):
            problems.append(f"{label}: {got!r} vs {want!r}")

    for label, o, F in (("t=3", burn, r.a0_value), ("t=20", coast, 0.0)):
        T, P, rho, a = ref.atmosphere(o["h"])
        close(f"{label} V", o["V"], math.hypot(o["vx"], o["vz"]))
        close(f"{label} gamma", o["gamma"], math.atan2(o["vz"], o["vx"]))
        close(f"{label} rho", o["rho"], rho)
        close(f"{label} mach", o["mach"], o["V"] / a)
        close(f"{label} q", o["q"], 0.5 * o["rho"] * o["V"] ** 2)
        close(f"{label} D", o["D"], o["q"] * r.S_ref * r.CD)
        close(f"{label} F", o["F"], F)
        close(f"{label} fuel_used", o["fuel_used"], r.m0 - o["m"])
        close(f"{label} fuel_remaining", o["fuel_remaining"], o["m"] - r.m_dry)
        close(f"{label} impulse", o["impulse"], r.g * r.Isp * o["fuel_used"], rel=1e-6)
        close(f"{label} negative_impulse", o["negative_impulse"], 0.0)
    assert not problems, "\n".join(problems)


# ---------------------------------------------------------------------------
# 4. Communication-step independence
# ---------------------------------------------------------------------------


def _apogee_with_step(rocket_fmu, t_stop: float, dt: Optional[float]):
    with rocket_fmu.instance() as inst:
        inst.initialize({}, stop_time=t_stop)
        if dt is None:
            assert inst.step_to(t_stop)
        else:
            n = int(round(t_stop / dt))
            for k in range(1, n + 1):
                assert inst.step_to(k * dt if k < n else t_stop)
        return inst.get("h_max"), inst.get("t_apogee")


def test_apogee_independent_of_communication_step(rocket_fmu):
    """h_max (1e-4 m) and t_apogee (1e-5 s): comm step 0.01 s vs one single doStep.

    The apogee is root-found inside doStep, so the communication grid must not
    matter beyond the integrator's restart noise.
    """
    t_stop = stop_after_apogee(reference_flight("default"))
    h_one, t_one = _apogee_with_step(rocket_fmu, t_stop, None)
    h_fine, t_fine = _apogee_with_step(rocket_fmu, t_stop, 0.01)
    assert abs(h_one - h_fine) < STEP_INDEPENDENCE_TOL_M, (h_one, h_fine, h_one - h_fine)
    assert abs(t_one - t_fine) < STEP_INDEPENDENCE_TOL_S, (t_one, t_fine, t_one - t_fine)


# ---------------------------------------------------------------------------
# 5. Bad inputs
# ---------------------------------------------------------------------------

INVALID_VR = 999_999

BAD_INPUTS = {
    # id: (start values, variable name the log message must contain)
    "m0_nan": ({"m0": float("nan")}, "m0"),
    "CD_inf": ({"CD": float("inf")}, "CD"),
    "Isp_zero": ({"Isp": 0.0}, "Isp"),
    "t_burn_negative": ({"t_burn": -1.0}, "t_burn"),
    "m_fuel_equals_m0": ({"m_fuel": 34.68}, "m_fuel"),
    "table_n_65": ({"table_n": 65}, "table_n"),
    "table_n_1": ({"table_n": 1}, "table_n"),
    "table_t_not_increasing": ({"thrust_model": TABLE, "table_n": 3, "table_t[1]": 0.0,
                                "table_t[2]": 2.0, "table_t[3]": 2.0, "table_F[1]": 3000.0,
                                "table_F[2]": 3000.0, "table_F[3]": 3000.0}, "table_t"),
}


def _run_until_error(inst: Instance, start_values: Dict[str, object]):
    """Set values, initialize, step; return (stage, FMICallException) of the first failure."""
    stages = [(f"set {n}", lambda n=n, v=v: inst.set(n, v)) for n, v in start_values.items()]
    stages = [("setupExperiment", lambda: inst.fmu.setupExperiment(startTime=0.0))] + stages + [
        ("enterInitializationMode", inst.fmu.enterInitializationMode),
        ("exitInitializationMode", inst.fmu.exitInitializationMode),
        ("doStep", lambda: inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)),
    ]
    for stage, call in stages:
        try:
            call()
        except FMICallException as e:
            return stage, e
    return None, None


def _assert_fresh_instance_flies(rocket_fmu):
    """A new instance in the same process flies the default rocket to 10 s correctly."""
    with rocket_fmu.instance() as inst:
        inst.initialize({})
        assert inst.step_to(10.0)
        h = inst.get("h")
    assert h == pytest.approx(reference_flight("default").outputs(10.0)["h"], abs=H_TOL_M)


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_input_is_refused(case, rocket_fmu):
    """The setter, exitInitializationMode or doStep returns fmi2Error (not Fatal, no crash);
    the logger (loggingOn=False) gets an error message naming the variable; a fresh
    instance then flies normally."""
    values, var_name = BAD_INPUTS[case]
    with rocket_fmu.instance(logging_on=False) as inst:
        stage, exc = _run_until_error(inst, values)
        log = inst.log_text()
        named = [r for r in inst.log() if var_name in r.message]
    assert exc is not None, f"{case}: accepted (no FMI call failed)\nlog:\n{log}"
    assert exc.status == fmi2Error, f"{case}: {stage} returned status {exc.status}, expected 3"
    assert named, f"{case}: refused at {stage} but no log message names {var_name!r}\nlog:\n{log}"
    assert any(r.status == fmi2Error for r in named), f"{case}: message not logged as fmi2Error\n{log}"
    _assert_fresh_instance_flies(rocket_fmu)


@pytest.mark.parametrize("setter", ["Real", "Integer", "Boolean"])
def test_invalid_value_reference_is_refused(setter, rocket_fmu):
    """fmi2Set<T>/fmi2Get<T> with an unknown value reference -> fmi2Error, logged with the number."""
    with rocket_fmu.instance() as inst:
        inst.fmu.setupExperiment(startTime=0.0)
        call = {"Real": lambda: inst.fmu.setReal([INVALID_VR], [1.0]),
                "Integer": lambda: inst.fmu.setInteger([INVALID_VR], [1]),
                "Boolean": lambda: inst.fmu.setBoolean([INVALID_VR], [True])}[setter]
        with pytest.raises(FMICallException) as info:
            call()
        with pytest.raises(FMICallException) as info_get:
            {"Real": inst.fmu.getReal, "Integer": inst.fmu.getInteger,
             "Boolean": inst.fmu.getBoolean}[setter]([INVALID_VR])
        log = inst.log_text()
        named = [r for r in inst.log() if str(INVALID_VR) in r.message]
    assert info.value.status == fmi2Error and info_get.value.status == fmi2Error
    assert named, f"no log message names value reference {INVALID_VR}\nlog:\n{log}"
    _assert_fresh_instance_flies(rocket_fmu)


def test_logger_receives_instance_name(rocket_fmu):
    """The FMU passes its own instanceName to the logger (FMI 2.0, 2.1.5).

    The harness files each message under the instance name it arrives with; one with a
    name no live instance has lands in UNATTRIBUTED.
    """
    stray = len(UNATTRIBUTED)
    with rocket_fmu.instance() as inst:
        _run_until_error(inst, {"Isp": 0.0})
        records = inst.log()
    assert records, f"nothing logged under the instance's name; unattributed: {UNATTRIBUTED[stray:]}"
    assert not UNATTRIBUTED[stray:], UNATTRIBUTED[stray:]


def test_ground_impact_status(rocket_fmu):
    """One doStep past impact: fmi2Discard, fmi2Terminated true, lastSuccessfulTime ~ impact time."""
    traj = reference_flight("default")
    with rocket_fmu.instance() as inst:
        inst.initialize({})
        assert not inst.step_to(200.0), "doStep past ground impact did not return fmi2Discard"
        terminated = inst.fmu.getBooleanStatus(fmi2Terminated)
        t_last = inst.time
        h = inst.get("h")
    assert terminated
    assert t_last == pytest.approx(traj.t_impact, abs=1e-3), (t_last, traj.t_impact)
    assert abs(h) < H_TOL_M, h
