"""The FMU's derivatives of the apogee (``sensitivities = true``, outputs ``dh_max_d*``) against
central differences of ``h_max`` flown through fmpy with the same FMU.

Every flight ends at the apogee (``end_at_apogee``).  The FMU's derivatives are read from a
flight at rel_tol = REL_TOL (1e-13: the derivatives' own error control runs at 3e5 rel_tol,
fmu/model/src/tangent.rs (tolerance); when it ran at 1e6 rel_tol, at 1e-12 a clipped curve's small
ones were 1.2e-5 of the largest off, at 1e-13 a few 1e-6); the differences fly with sensitivities off at
FD_REL_TOL = 1e-14, the FMU's tightest: at 1e-12 the flights that clip the series or flame out
carry about 2e-8 m of integrator noise in h_max (the step sequence changes with the
parameters), which over steps of 1 N is 1e-5 of the smaller derivatives; at 1e-14 it is 1e-9 m
or less (what is left is mostly the flame-out time, located to ~1e-13 s).

The reference for each parameter p is the central difference D(d) = (h(p + d) - h(p - d)) / 2d
with its d^2 error extrapolated away (Richardson): R(d) = (4 D(d/2) - D(d)) / 3.  "Two step
sizes": R(delta) is the reference, and R(delta/2) must agree with it to STEPS_AGREE = 3e-6 of
the scale below, which bounds what is left of truncation and noise in R(delta) well below the
tolerance.  The FMU's s_p = d h_max / d p must then satisfy

    |R_p(delta) - s_p| <= AGREE * max(|s_p|, FLOOR * max_q |s_q|),   AGREE = 1e-5, FLOOR = 1e-3,

with q over the parameters of the same unit (the thrust coefficients, N; CD alone).  The
floor: the error of a difference is absolute, about the same for every coefficient of one unit
(integrator noise / delta and the curvature of h_max), so a derivative near zero (a harmonic
the flight hardly feels, 1e-4 of the largest) cannot be checked to 1e-5 of itself by any step;
it is still checked to 1e-8 of the gradient's largest component.

Plain central differences do not reach this on every case, measured with the curves below at
1e-14: D(1 N) and D(0.5 N) differ by 2.5e-6 of the scale on the clipped curves (the zeros of the
series move with the coefficients and h_max curves 30x more than on smooth ones), while on the
flame-out curve the smallest derivatives (4e-5 m/N) carry ~1e-5 of noise at steps of 2 N.
With the extrapolation the steps are delta = 16 N on the Fourier curves (R(16 N) and R(8 N)
agree to 4e-8 of the scale on smooth curves, 8e-7 on the clipped one that flames out), 8 N on
the clipped one with fuel left (2e-8), 32 N on the flame-out one (2.1e-6 on a[12], 1.3e-6 with
the standard step-size controller before issue 9's predictive one: h_max's noise at 1e-14, about
1e-9 m per flight, over steps of 16 N; larger steps would reach the kink), 8 N on the tables
(2e-11), 4e-4 in CD.  No step reaches
a kink: the impulse stays KINK_MARGIN steps x t_burn away from the propellant's running out
exactly at t_burn, and the clipped series' extremes KINK_MARGIN steps away from zero.

Cases (seeded, so the same curves every run; each case asserts the property that makes it the
case it claims to be):

* ``positive_*``: Fourier curves around the default a0 with random a[k], b[k] of a few hundred N
  (harmonics up to 12) that stay above 0.2 x the neutral thrust.  At the default a0 with
  omega = 2 pi / t_burn the harmonics deliver no net impulse, so the propellant runs out exactly
  at t_burn: h_max has a kink in a0 there (more a0: flame-out earlier; less: fuel left at
  t_burn).  dh_max_da0 must then match one of the two one-sided differences (second order,
  extrapolated the same way, delta = KINK_STEP); the harmonics keep the impulse, and central
  differences apply to them.
* ``positive_below_neutral``: the same at a0 = 0.98 x neutral, smooth in a0 too.
* ``clipped_*``: curves whose series dips below zero over 5 to 30 % of the burn (the FMU
  delivers max(F, 0)), one with propellant left at t_burn, one that flames out.
* ``table_*``: ``thrust_model = table``, 12 points over 6 s; derivatives w.r.t. table_F[1..12]
  (and 0 for the unused points, the Fourier coefficients).  One burns out by time, one flames out.
* ``cd_035``: a constant CD of 0.35 (dh_max_dCD is checked in every case).
* ``rail``: a 3 m launch rail at gamma0 = 85 deg: rail exit moves with the parameters.
* ``flameout``: a0 = 1.05 x neutral: the propellant runs out before t_burn, and the flame-out
  time moves with every coefficient.
* ``mach_table``: ``drag_model = mach_table``: dh_max_dCD is 0, the thrust derivatives still
  agree.

Also: with ``sensitivities = false`` every dh_max_d* output is 0; with them on h_max is as
accurate as without (not bit-identical on every case: see test_h_max_with_sensitivities_on); an optimizer-style flight (fmi2SetFMUstate to a snapshot,
fmi2SetReal of the coefficients, one doStep) gives the same derivatives as a fresh
initialization; a flight in 0.5 s communication steps without end_at_apogee gives, at the step
that reaches the apogee, the derivatives of the single doStep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, List, Sequence, Tuple

import numpy as np
import pytest

from rocket_harness.fmu import FLIGHT_LIMIT_S, SENSITIVITY_PARAMETERS, sensitivity_output

REL_TOL = 1e-13  # integrator tolerance of the flights that read the FMU's derivatives
OPTIMIZER_REL_TOL = 1e-8  # examples/optimize_fmpy.py's (and the Rust optimizer's)
ON_OFF_FLOOR_M = 1e-9  # at rel_tol 1e-12 (scaled with the tolerance): test_h_max_with_sensitivities_on
REFERENCE_NOISE_M = 1e-8  # the order of h_max's noise at FD_REL_TOL: test_h_max_with_sensitivities_on
TOL_FACTORS = (0.7, 0.85, 1.0, 1.2, 1.4)  # of the tolerance, in test_h_max_with_sensitivities_on
FD_REL_TOL = 1e-14  # of the flights of the central differences: the FMU's tightest (module docstring)
AGREE = 1e-5  # FMU derivative vs the extrapolated difference, relative (module docstring)
STEPS_AGREE = 3e-6  # the extrapolated differences of step delta and delta/2 among themselves
FLOOR = 1e-3  # of the largest derivative of the same unit (module docstring)
KINK_MARGIN = 3.0  # steps: a change d of one coefficient moves the impulse by at most d t_burn, F by d
CD_STEP = 4e-4  # delta of CD
KINK_STEP = 2.0  # delta of the one-sided differences in a0 at the kink, N

FOURIER = ["a0"] + [f"a[{k}]" for k in range(1, 13)] + [f"b[{k}]" for k in range(1, 13)]
TABLE_F = [f"table_F[{k}]" for k in range(1, 65)]
OUTPUTS = [sensitivity_output(p) for p in SENSITIVITY_PARAMETERS]


# -- the vehicle and the curves ---------------------------------------------------------------


@dataclass(frozen=True)
class Vehicle:
    """The FMU's default propulsion data (start values of the model description)."""

    m_fuel: float
    isp: float
    g: float
    t_burn: float
    omega: float
    weight_n: float

    @property
    def impulse(self) -> float:
        """The propellant's total impulse, N s."""
        return self.m_fuel * self.g * self.isp

    @property
    def neutral(self) -> float:
        return self.impulse / self.t_burn


def fourier(start: Dict[str, float], omega: float, t: np.ndarray) -> np.ndarray:
    """The Fourier series of the start values (unset coefficients 0) at t: the commanded thrust."""
    f = np.full_like(t, start["a0"])
    for k in range(1, 13):
        f += start.get(f"a[{k}]", 0.0) * np.cos(k * omega * t) + start.get(f"b[{k}]", 0.0) * np.sin(k * omega * t)
    return f


def local_extremes(f: np.ndarray) -> np.ndarray:
    mid = f[1:-1]
    return mid[((mid <= f[:-2]) & (mid <= f[2:])) | ((mid >= f[:-2]) & (mid >= f[2:]))]


def random_harmonics(rng: np.random.Generator, harmonics: Sequence[int], amplitude: float) -> Dict[str, float]:
    """a[k], b[k] uniform in +-amplitude / sqrt(k) for the given k."""
    c = {}
    for k in harmonics:
        c[f"a[{k}]"] = float(rng.uniform(-1.0, 1.0) * amplitude / math.sqrt(k))
        c[f"b[{k}]"] = float(rng.uniform(-1.0, 1.0) * amplitude / math.sqrt(k))
    return c


# -- the cases --------------------------------------------------------------------------------


@dataclass
class Case:
    name: str
    start: Dict[str, object]  # start values (besides rel_tol, end_at_apogee, sensitivities)
    params: List[str]  # the thrust coefficients differentiated (N); CD always too
    step: float  # delta of the thrust coefficients, N: flights at +-delta, +-delta/2, +-delta/4
    kink_a0: bool = False  # a0 sits on the flame-out = burnout kink: one-sided differences for it
    expect: Dict[str, object] = field(default_factory=dict)  # what makes the case: checked


def make_cases(v: Vehicle) -> List[Case]:
    rng = np.random.default_rng(20251215)
    t = np.linspace(0.0, v.t_burn, 20_001)
    cases: List[Case] = []

    def positive(harmonics, amplitude):
        while True:
            c = {"a0": v.neutral, **random_harmonics(rng, harmonics, amplitude)}
            if fourier(c, v.omega, t).min() > 0.2 * v.neutral:
                return c

    def clipped(a0):
        while True:
            c = {"a0": a0, **random_harmonics(rng, range(1, 5), 1500.0)}
            f = fourier(c, v.omega, t)
            if 0.05 < np.mean(f < 0.0) < 0.3 and f[t < 0.3].min() > 0.5 * v.neutral:
                return c

    fourier_curves = [
        ("positive_all12", positive(range(1, 13), 300.0)),
        ("positive_some", positive(sorted(rng.choice(np.arange(1, 13), 5, replace=False)), 400.0)),
        ("positive_low_and_12", positive([1, 2, 3, 12], 500.0)),
    ]
    for name, c in fourier_curves:
        cases.append(Case(name, dict(c), FOURIER, step=16.0, kink_a0=True))
    below = positive(range(1, 13), 300.0)
    cases.append(Case("positive_below_neutral", dict(below, a0=0.98 * v.neutral), FOURIER, step=16.0,
                      expect={"fuel_left": True}))
    cases.append(Case("clipped_fuel_left", clipped(0.97 * v.neutral), FOURIER, step=8.0,
                      expect={"clipped": True, "fuel_left": True}))
    cases.append(Case("clipped_flameout", clipped(1.02 * v.neutral), FOURIER, step=16.0,
                      expect={"clipped": True, "flameout": True}))
    cases.append(Case("cd_035", dict(positive(range(1, 7), 400.0), a0=0.98 * v.neutral, CD=0.35), FOURIER,
                      step=16.0, expect={"fuel_left": True}))
    cases.append(Case("rail", dict(positive(range(1, 13), 300.0), a0=0.98 * v.neutral, rail_length=3.0,
                                   gamma0=math.radians(85.0)), FOURIER, step=16.0,
                      expect={"fuel_left": True, "rail": True}))
    cases.append(Case("flameout", dict(positive(range(1, 13), 300.0), a0=1.05 * v.neutral), FOURIER, step=32.0,
                      expect={"flameout": True}))
    cases.append(Case("mach_table", dict(positive(range(1, 7), 400.0), a0=0.98 * v.neutral,
                                         drag_model="mach_table", cd_table_n=6,
                                         **{f"cd_table_mach[{k + 1}]": m
                                            for k, m in enumerate([0.0, 0.6, 1.0, 1.2, 2.0, 4.0])},
                                         **{f"cd_table_cd[{k + 1}]": cd
                                            for k, cd in enumerate([0.25, 0.26, 0.42, 0.45, 0.33, 0.25])}),
                      FOURIER, step=16.0, expect={"fuel_left": True}))

    n = 12
    table_t = np.linspace(0.0, 6.0, n)
    for name, thrust, expect in [
        ("table_random", v.neutral * rng.uniform(0.5, 1.4, n), {"fuel_left": True}),
        ("table_progressive_flameout", np.linspace(1700.0, 5600.0, n) + rng.uniform(-200.0, 200.0, n),
         {"flameout": True}),
    ]:
        start = {"thrust_model": "table", "table_n": n}
        start.update({f"table_t[{k + 1}]": float(x) for k, x in enumerate(table_t)})
        start.update({f"table_F[{k + 1}]": float(x) for k, x in enumerate(thrust)})
        cases.append(Case(name, start, TABLE_F[:n], step=8.0, expect=expect))
    return cases


def impulse_of(case: Case, v: Vehicle) -> float:
    """The impulse the case's curve would deliver over its whole burn with unlimited propellant, N s."""
    if case.start.get("thrust_model") == "table":
        n = int(case.start["table_n"])
        tt = np.array([case.start[f"table_t[{k}]"] for k in range(1, n + 1)])
        ff = np.array([case.start[f"table_F[{k}]"] for k in range(1, n + 1)])
        return float(np.sum(0.5 * (ff[1:] + ff[:-1]) * np.diff(tt)))
    t = np.linspace(0.0, v.t_burn, 200_001)
    f = np.maximum(fourier(case.start, v.omega, t), 0.0)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)))


# -- fixtures and flights ---------------------------------------------------------------------


@pytest.fixture(scope="module")
def vehicle(rocket_fmu) -> Vehicle:
    s = rocket_fmu.start
    return Vehicle(m_fuel=s("m_fuel"), isp=s("Isp"), g=s("g"), t_burn=s("t_burn"), omega=s("omega"),
                   weight_n=s("m0") * s("g"))


@pytest.fixture(scope="module")
def inst(rocket_fmu):
    missing = [n for n in OUTPUTS + ["sensitivities"] if n not in rocket_fmu.variables]
    if missing:
        pytest.fail(f"{rocket_fmu.path} has no {missing[:3]}... ({len(missing)} of the sensitivity variables)",
                    pytrace=False)
    with rocket_fmu.instance() as instance:
        yield instance


CASE_NAMES = ["positive_all12", "positive_some", "positive_low_and_12", "positive_below_neutral",
              "clipped_fuel_left", "clipped_flameout", "cd_035", "rail", "flameout", "mach_table",
              "table_random", "table_progressive_flameout"]
KINK_CASES = [n for n in CASE_NAMES if n.startswith("positive_") and n != "positive_below_neutral"]


@pytest.fixture(scope="module")
def cases(vehicle) -> Dict[str, Case]:
    made = make_cases(vehicle)
    assert [c.name for c in made] == CASE_NAMES
    assert [c.name for c in made if c.kink_a0] == KINK_CASES
    return {c.name: c for c in made}


def fly(inst, start, sensitivities: bool, outputs=("h_max",)) -> Dict[str, object]:
    """One flight to the apogee at REL_TOL; ``sensitivities`` false leaves the FMU's default (off)."""
    return inst.fly_to_apogee({"rel_tol": REL_TOL, **start, **({"sensitivities": True} if sensitivities else {})},
                              outputs)


def h_max(inst, start, **change) -> float:
    """h_max of one flight of the central differences (at FD_REL_TOL, sensitivities off)."""
    return fly(inst, {**start, **change, "rel_tol": FD_REL_TOL}, False)["h_max"]


def central(inst, start, p: str, value: float, delta: float) -> float:
    """D(delta): the central difference of h_max in p at value."""
    return (h_max(inst, start, **{p: value + delta}) - h_max(inst, start, **{p: value - delta})) / (2.0 * delta)


def one_sided(inst, start, p: str, value: float, delta: float, side: int) -> float:
    """The second-order one-sided difference, side +1 (forward) or -1 (backward)."""
    h0, h1, h2 = (h_max(inst, start, **{p: value + side * k * delta}) for k in (0, 1, 2))
    return side * (-3.0 * h0 + 4.0 * h1 - h2) / (2.0 * delta)


def extrapolated(diff, delta: float) -> Tuple[float, float]:
    """R(delta) and R(delta/2), R(d) = (4 diff(d/2) - diff(d)) / 3, for a difference ``diff(d)``
    whose error is c d^2 + O(d^3): the d^2 term cancels."""
    d1, d2, d4 = diff(delta), diff(delta / 2), diff(delta / 4)
    return (4.0 * d2 - d1) / 3.0, (4.0 * d4 - d2) / 3.0


def scales(s: Dict[str, float], params: Sequence[str]) -> Dict[str, float]:
    """max(|s_p|, FLOOR * max_q |s_q|) over params of one unit."""
    top = max(abs(s[p]) for p in params)
    return {p: max(abs(s[p]), FLOOR * top) for p in params}


def report(rows: List[Tuple[str, float, float, float, float, float]]) -> str:
    """Worst rows first: parameter, FMU, R(delta), R(delta/2), |R(delta) - FMU| and
    |R(delta) - R(delta/2)| over the scale."""
    rows = sorted(rows, key=lambda r: -r[4])
    return "\n".join(f"  {p:>12}  fmu {s:+.12e}  R(d) {r1:+.12e}  R(d/2) {r2:+.12e}  err {e:.1e}  spread {sp:.1e}"
                     for p, s, r1, r2, e, sp in rows[:8])


# -- the tests --------------------------------------------------------------------------------


@pytest.mark.parametrize("name", CASE_NAMES)
def test_case_is_what_it_claims(name, cases, inst, vehicle):
    """The curve has the property its name says, and no step of the differences crosses a kink."""
    case = cases[name]
    out = fly(inst, case.start, False, ["h_max", "fuel_remaining", "fuel_used", "v_rail", "negative_impulse"])
    excess = impulse_of(case, vehicle) - vehicle.impulse  # > 0: flame-out before the burn's end
    print(f"\n{name}: h_max {out['h_max']:.4f} m, fuel_remaining {out['fuel_remaining']:.6f} kg, "
          f"impulse excess {excess:+.1f} N s, negative impulse {out['negative_impulse']:.1f} N s, "
          f"v_rail {out['v_rail']:.3f} m/s")
    assert out["h_max"] > 5000.0
    if not case.kink_a0:
        assert abs(excess) > KINK_MARGIN * case.step * vehicle.t_burn, f"{name}: too close to the kink"
    if case.expect.get("fuel_left"):
        assert excess < 0 and out["fuel_remaining"] > 0.01
    if case.expect.get("flameout"):
        assert excess > 0 and out["fuel_used"] == pytest.approx(vehicle.m_fuel, abs=1e-9)
    if case.expect.get("clipped"):
        f = fourier(case.start, vehicle.omega, np.linspace(0.0, vehicle.t_burn, 20_001))
        assert f.min() < -100.0 and out["negative_impulse"] > 10.0
        # no dip's bottom or hump's top within reach of a step: the set where F > 0 moves smoothly
        assert np.abs(local_extremes(f)).min() > KINK_MARGIN * case.step
    if case.expect.get("rail"):
        assert out["v_rail"] > 10.0
    if case.kink_a0:
        assert excess == pytest.approx(0.0, abs=1e-6 * vehicle.impulse)


@pytest.mark.parametrize("name", CASE_NAMES)
def test_sensitivities_match_central_differences(name, cases, inst):
    case = cases[name]
    out = fly(inst, case.start, True, ["h_max"] + OUTPUTS)
    s = {p: out[sensitivity_output(p)] for p in SENSITIVITY_PARAMETERS}
    start = dict(case.start)

    groups = [(case.params, case.step)]
    if case.start.get("drag_model") == "mach_table":
        assert h_max(inst, start, CD=2.0 * s["CD"] + 0.5) == h_max(inst, start)  # CD unused: exactly
    else:
        groups.append((["CD"], CD_STEP))
    failures, rows = [], []
    for params, delta in groups:
        scale = scales(s, params)
        for p in params:
            if p == "a0" and case.kink_a0:
                continue  # test_kink_in_a0
            value = float(start.get(p, inst.model.start(p)))
            r1, r2 = extrapolated(lambda d: central(inst, start, p, value, d), delta)
            err, spread = abs(r1 - s[p]) / scale[p], abs(r1 - r2) / scale[p]
            rows.append((p, s[p], r1, r2, err, spread))
            if spread > STEPS_AGREE:
                failures.append(f"{p}: the steps {delta:g} and {delta / 2:g} disagree by {spread:.2e} of the scale")
            if err > AGREE:
                failures.append(f"{p}: FMU {s[p]:+.12e} vs difference {r1:+.12e} ({err:.2e} of the scale)")
    print(f"\n{name}: h_max {out['h_max']:.6f} m, {len(rows)} derivatives, worst error "
          f"{max(r[4] for r in rows):.2e}, worst spread {max(r[5] for r in rows):.2e} of the scale, "
          f"dh_max_dCD {s['CD']:+.4f} m\n{report(rows)}")
    assert not failures, f"{name}:\n" + "\n".join(failures) + "\n" + report(rows)


@pytest.mark.parametrize("name", KINK_CASES)
def test_kink_in_a0(name, cases, inst, vehicle):
    """At the default a0 the propellant runs out exactly at t_burn: h_max has two one-sided
    derivatives in a0 (backward: fuel left at t_burn; forward: flame-out before it), which
    differ by orders of magnitude, and the FMU's must be one of them."""
    case = cases[name]
    out = fly(inst, case.start, True, OUTPUTS)
    top = max(abs(out[sensitivity_output(p)]) for p in FOURIER)
    sides = {label: extrapolated(lambda d: one_sided(inst, case.start, "a0", vehicle.neutral, d, side), KINK_STEP)
             for side, label in ((+1, "forward"), (-1, "backward"))}
    s = out[sensitivity_output("a0")]
    print(f"\n{name}: dh_max_da0 {s:+.12e}; forward {sides['forward'][0]:+.12e}, "
          f"backward {sides['backward'][0]:+.12e}")
    (forward, _), (backward, _) = sides["forward"], sides["backward"]
    assert abs(forward - backward) > 0.5 * max(abs(forward), abs(backward)), "no kink: not the case it claims"
    label = min(sides, key=lambda k: abs(sides[k][0] - s))
    r1, r2 = sides[label]
    scale = max(abs(r1), FLOOR * top)
    assert abs(r1 - r2) <= STEPS_AGREE * scale, f"{label}: the steps disagree: {r1!r} {r2!r}"
    assert abs(s - r1) <= AGREE * scale, \
        f"dh_max_da0 {s!r} is neither one-sided derivative (forward {forward!r}, backward {backward!r})"


@pytest.mark.parametrize("name", CASE_NAMES)
def test_ignored_parameters_are_zero(name, cases, inst):
    """0 for what the thrust and drag models in use ignore; nonzero for what they use."""
    case = cases[name]
    out = fly(inst, case.start, True, OUTPUTS)
    s = {p: out[sensitivity_output(p)] for p in SENSITIVITY_PARAMETERS}
    used = set(case.params) | ({"CD"} if case.start.get("drag_model") != "mach_table" else set())
    ignored = [p for p in SENSITIVITY_PARAMETERS if p not in used]
    assert {p: s[p] for p in ignored if s[p] != 0.0} == {}
    assert all(s[p] != 0.0 for p in used)


@pytest.mark.parametrize("name", CASE_NAMES)
def test_sensitivities_off(name, cases, inst):
    """sensitivities = false: every derivative output is 0."""
    out = fly(inst, {**cases[name].start, "sensitivities": False}, False, OUTPUTS)
    assert {n: out[n] for n in OUTPUTS if out[n] != 0.0} == {}


@pytest.mark.parametrize("tol", [OPTIMIZER_REL_TOL, REL_TOL])
@pytest.mark.parametrize("name", CASE_NAMES)
def test_h_max_with_sensitivities_on(name, tol, cases, inst):
    """With sensitivities on, h_max is not bit-identical to the flight without on every case
    (docs/sensitivities.md: their own error control changes the state's steps); it must stay
    as accurate. On a curve with kinks the error scatters with the step sequence rather than
    following the tolerance (the clipped curve that flames out, at rel_tol 0.5e-9 to 2e-9: 3e-6 to
    1.2e-4 m off without sensitivities, 3e-6 to 1.6e-4 m with, both signs; at exactly 1e-9,
    1.6e-5 m without and 8.2e-5 m with), so one flight each is no measure: the largest error
    with sensitivities over the tolerances TOL_FACTORS x tol must be within twice the largest
    without (or ON_OFF_FLOOR_M x tol / 1e-12, the order of these flights' integration error,
    should that be near zero by chance; or twice REFERENCE_NOISE_M). Measured otherwise:
    identical on the smooth curves without a rail."""
    case = cases[name]
    ref = h_max(inst, case.start)

    def worst(sensitivities: bool) -> float:
        return max(abs(inst.fly_to_apogee({**case.start, "rel_tol": f * tol, "sensitivities": sensitivities},
                                          ["h_max"])["h_max"] - ref) for f in TOL_FACTORS)

    off, on = worst(False), worst(True)
    # At rel_tol 1e-13 both errors are at the level of the reference's own noise (flights at
    # 1e-14 vary by ~1e-9 m with the step sequence).
    bound = 2.0 * max(off, ON_OFF_FLOOR_M * tol / 1e-12, REFERENCE_NOISE_M)
    print(f"\n{name} at rel_tol {tol:g} x {TOL_FACTORS}: largest error {on:.3e} m with sensitivities, "
          f"{off:.3e} m without")
    assert on <= bound, f"{name} at rel_tol {tol:g} x {TOL_FACTORS}: h_max with sensitivities up to {on:.3e} m " \
                        f"off, without up to {off:.3e} m"


def test_default_is_off(rocket_fmu, inst):
    assert rocket_fmu.variable("sensitivities").start == "false"
    out = inst.fly_to_apogee({"rel_tol": REL_TOL}, OUTPUTS)
    assert {n: out[n] for n in OUTPUTS if out[n] != 0.0} == {}


def test_snapshot_flight_gives_the_same_derivatives(cases, inst):
    """The optimizer's flight: initialize once, snapshot; fmi2SetFMUstate, fmi2SetReal of the
    coefficients, one doStep. The derivatives are those of a fresh initialization."""
    case = cases["positive_below_neutral"]
    coefficients = {p: float(case.start.get(p, 0.0)) for p in FOURIER}
    fresh = fly(inst, case.start, True, ["h_max"] + OUTPUTS)

    inst.reset()
    inst.initialize({"rel_tol": REL_TOL, "end_at_apogee": True, "sensitivities": True})
    inst.snapshot()
    flight = inst.flight(list(coefficients), ["h_max"] + OUTPUTS)
    flight([0.5 * x for x in coefficients.values()])  # another candidate first
    again = dict(zip(["h_max"] + OUTPUTS, flight(list(coefficients.values()))))
    assert again["h_max"] == fresh["h_max"]
    diff = {n: (again[n], fresh[n]) for n in OUTPUTS if again[n] != fresh[n]}
    assert diff == {}


def test_communication_steps(cases, inst):
    """Without end_at_apogee, in 0.5 s doSteps: at the first step with apogee_reached the
    derivatives are those of the one doStep that ends at the apogee (to integrator noise)."""
    case = cases["rail"]
    single = fly(inst, case.start, True, ["h_max"] + OUTPUTS)
    inst.reset()
    inst.initialize({"rel_tol": REL_TOL, **case.start, "sensitivities": True, "end_at_apogee": False})
    t = 0.0
    while not inst.get("apogee_reached"):
        t += 0.5
        assert inst.step_to(t) and t < FLIGHT_LIMIT_S
    stepped = inst.get_many(["h_max"] + OUTPUTS)
    inst.step_to(t + 0.5)
    later = inst.get_many(OUTPUTS)  # frozen with h_max after the apogee
    assert stepped["h_max"] == pytest.approx(single["h_max"], rel=1e-12, abs=1e-6)
    s = {p: single[sensitivity_output(p)] for p in FOURIER}
    scale = scales(s, FOURIER)
    errs = {p: abs(stepped[sensitivity_output(p)] - s[p]) / scale[p] for p in FOURIER}
    errs["CD"] = abs(stepped["dh_max_dCD"] / single["dh_max_dCD"] - 1.0)
    print(f"\nstepped vs single doStep: worst {max(errs.values()):.2e} of the scale")
    assert max(errs.values()) <= 1e-7, sorted(errs.items(), key=lambda kv: -kv[1])[:5]
    assert later == {n: stepped[n] for n in OUTPUTS}
