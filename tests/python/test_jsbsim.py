"""JSBSim cross-check of the Rocket3DOF FMU (the paper's section 2.3.2 and Fig. 6).

JSBSim flies the paper's XML model (tests/python/jsbsim/) on a flat, non-rotating planet
with g = 9.81; the FMU (fmpy, geopotential=true, because JSBSim converts geometric to
geopotential altitude before the ISA table) flies the same rocket. Three thrust profiles
that JSBSim's solid rocket can represent: the neutral curve and +-50 % linear ramps
(regressive, progressive), all with the paper's 10.84 kg of propellant.

Where the tolerances come from (measured with ``python -m rocket_harness.jsbsim_rocket`` and the
dt sweeps recorded in jsbsim/README.md):

* JSBSim integrates with a fixed step and explicit Adams-Bashforth (AB2 velocity, AB3
  position), and its solid motor is one step out of phase: ignition acts one step late
  (the first step propagates the derivatives of run_ic, when the engine is not run), the
  thrust is read from the table at the propellant burned by the previous step, and the
  step in which the tank runs dry keeps its full thrust for a partial burn. The apogee
  error is therefore first order in dt and erratic in sign (it depends on where the burn
  end falls inside a step); over 12 random dt in [1e-4, 1e-3] s it stayed below 0.38 of
  K_APOGEE * F_end * dt / m_burnout, the apogee gained from one full extra step of the
  final thrust (K_APOGEE = 51 m per m/s of burnout speed, measured: one extra neutral
  step, 0.142 m/s at dt = 1 ms, raised the apogee by 7.27 m). That term is the bound.
* Speed: the same step offsets near burnout, where the acceleration jumps by
  F_end/m_burnout: a shift of up to two steps plus one partial step, 3 a dt (the largest
  measured speed error over the same dt sweep was 0.56 of v_bound).
* Floors (dt -> 0): 7 cm of apogee (JSBSim's sea-level pressure 2116.228 psf is
  101325.5 Pa, its R = 1e10 m planet still loses 2e-6 of gravity per 12.7 km, unit
  constants good to 1e-8) and 3 mm/s of speed.
* The thrust direction: the paper (and the FMU, alpha_T = 0) point the thrust along the
  velocity; JSBSim's motor is body-fixed and the body keeps its 89.99 deg launch attitude
  (no moments). That changes the apogee by 6 mm (neutral) to 12 cm (progressive: the
  slower start turns the velocity further) and the horizontal speed at apogee, where
  V = |vx|, from 0.29 to 0.07 m/s (neutral) or from 1.23 to 0.07 m/s (progressive). The allowance for V is measured with the scipy reference flown both ways;
  the vertical speed vz has no such term.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest

from rocket_harness import jsbsim_fig6, reference
from rocket_harness import jsbsim_rocket as jr

DT = 2e-4  # s: JSBSim step; 1.0 s of CPU per flight, apogee within a metre (see bounds)
PROFILES = {"neutral": jr.neutral(), "regressive": jr.linear(0.5),
            "progressive": jr.linear(-0.5)}  # +-50 % linear ramps, same fuel

K_APOGEE = 51.0  # m of apogee per m/s of burnout speed (measured, see module docstring)
H_FLOOR = 0.15  # m: twice the measured dt -> 0 residual of JSBSim vs the reference
V_FLOOR = 0.015  # m/s: five times the measured dt -> 0 residual
FMU_H_TOL = 0.05  # m: the FMU's apogee is good to 1 um (docs/benchmarks.md); output grid
FMU_V_TOL = 0.01  # m/s


def burnout(profile: jr.Profile):
    """(final thrust N, burnout mass kg, acceleration jump at burnout m/s2)."""
    f_end = profile.F[-1]
    m_bo = jr.TABLE1["m0"] - jr.TABLE1["m_fuel"]
    return f_end, m_bo, f_end / m_bo


def h_bound(profile: jr.Profile, dt: float) -> float:
    """Allowed JSBSim altitude/apogee error at step dt: one extra step of final thrust."""
    return K_APOGEE * burnout(profile)[2] * dt + H_FLOOR


def v_bound(profile: jr.Profile, dt: float) -> float:
    """Allowed JSBSim speed error at step dt: three steps of the burnout acceleration."""
    return 3.0 * burnout(profile)[2] * dt + V_FLOOR


@functools.lru_cache(maxsize=None)
def jsbsim_flight(name: str, planet: str = "flat", dt: float = DT) -> jr.Flight:
    return jr.fly(PROFILES[name], dt, planet)


@functools.lru_cache(maxsize=None)
def reference_flight(name: str, thrust_axis: str = "velocity") -> jr.Flight:
    return jr.reference(PROFILES[name], thrust_axis=thrust_axis)


@functools.lru_cache(maxsize=None)
def axis_allowance(name: str):
    """(h, V, vz) differences the thrust direction alone makes, from the two references."""
    vel, fixed = reference_flight(name, "velocity"), reference_flight(name, "launch")
    dh, dv = jr.max_differences(vel, fixed)
    t = vel.t[vel.t <= min(vel.t[-1], fixed.t[-1])]
    dvz = float(np.max(np.abs(np.interp(t, vel.t, vel.vz) - np.interp(t, fixed.t, fixed.vz))))
    return dh, dv, dvz


def max_dvz(a: jr.Flight, b: jr.Flight) -> float:
    """Largest |vz_a - vz_b| over a's times up to the earlier apogee."""
    t = a.t[a.t <= min(a.t[-1], b.t[-1])]
    return float(np.max(np.abs(np.interp(t, a.t, a.vz) - np.interp(t, b.t, b.vz))))


# --------------------------------------------------------------------------------------
# The JSBSim model itself (no FMU needed)
# --------------------------------------------------------------------------------------


def test_committed_engine_file_is_the_generated_neutral_one():
    """jsbsim/engine/rocket_motor.xml is what engine_xml(neutral) writes (no hand edits)."""
    committed = (jr.MODEL_DIR / "engine" / "rocket_motor.xml").read_text()
    assert committed == jr.engine_xml(jr.neutral())


@pytest.mark.parametrize("name", PROFILES)
def test_thrust_table_reproduces_the_time_curve(name):
    """The burned-propellant table holds m_fuel and gives back F(t) to 5 mN.

    F is evaluated the way JSBSim does (linear interpolation in burned propellant) at the
    exactly integrated burned(t) of the time curve.
    """
    prof = PROFILES[name]
    burned, thrust = jr.burned_table(prof)
    assert burned[-1] == pytest.approx(jr.TABLE1["m_fuel"], abs=1e-12)
    assert thrust[-1] == 0.0 and burned[-2] == pytest.approx(burned[-1] - jr.CUTOFF)
    t = np.linspace(0.0, prof.t_burn, 20001)[:-1]
    f_t = np.interp(t, prof.t, prof.F)
    b_t = np.concatenate(([0.0], np.cumsum(0.5 * (f_t[1:] + f_t[:-1]) * np.diff(t))))
    b_t /= jr.TABLE1["g"] * jr.TABLE1["Isp"]
    assert np.max(np.abs(np.interp(b_t, burned, thrust) - f_t)) < 5e-3


def test_flat_planet_is_loaded():
    """Sea-level gravity 9.81 m/s2 and radius 1e10 m on the flat planet; WGS84 otherwise."""
    import jsbsim

    def start(planet):
        with jr.prepare_root(jr.neutral(), jr.TABLE1, True) as tmp:
            fdm = jr.load_fdm(Path(tmp), DT, planet, 0.0, 0.0)
            return (fdm["accelerations/gravity-ft_sec2"] * jr.FT,
                    fdm["inertial/sea-level-radius_ft"] * jr.FT)

    assert jsbsim.__version__.startswith("1.3")
    g, radius = start("flat")
    assert g == pytest.approx(9.81, rel=1e-7)
    assert radius == pytest.approx(1e10, rel=1e-8)
    g, radius = start("default")
    assert radius == pytest.approx(6378137.0, rel=1e-6)  # WGS84 equator
    assert g == pytest.approx(9.814, abs=0.001)  # gravitation with J2; centrifugal apart


@pytest.mark.parametrize("name", PROFILES)
def test_jsbsim_burns_the_fuel(name):
    """JSBSim ends the burn at the dry mass, with the paper's total impulse.

    The impulse may exceed m_fuel g Isp by at most one step of the final thrust (the
    step in which the tank runs dry burns less than its thrust says).
    """
    f = jsbsim_flight(name)
    prof = PROFILES[name]
    assert f.m[-1] == pytest.approx(jr.TABLE1["m0"] - jr.TABLE1["m_fuel"], abs=1e-6)
    impulse = float(np.sum(f.F[1:]) * DT)  # sample k holds the thrust of step k -> k+1
    excess = impulse - prof.impulse()
    assert -1e-3 * prof.impulse() < excess < prof.F[-1] * DT + 1e-6 * prof.impulse()


@pytest.mark.parametrize("name", PROFILES)
def test_jsbsim_matches_the_reference(name):
    """JSBSim (flat planet, dt = DT) vs the scipy reference of the paper's equations.

    Apogee and h(t) against the paper's model (thrust along V); V(t) and vz(t) against the
    reference flown with JSBSim's body-fixed thrust, so the bound is the lag term only.
    """
    prof, f = PROFILES[name], jsbsim_flight(name)
    ref, fixed = reference_flight(name), reference_flight(name, "launch")
    hb = h_bound(prof, DT) + axis_allowance(name)[0]
    assert abs(f.apogee - ref.apogee) < hb
    dh, _ = jr.max_differences(f, ref)
    assert dh < hb
    _, dv = jr.max_differences(f, fixed)
    assert dv < v_bound(prof, DT)
    assert max_dvz(f, fixed) < v_bound(prof, DT)


def test_reference_agrees_with_reference_py():
    """jsbsim_rocket's own scipy reference vs rocket_harness.reference (to 1 mm)."""
    for name, prof in PROFILES.items():
        rocket = reference.Rocket(geopotential=True)
        if name != "neutral":
            rocket = rocket.replace(thrust_model=reference.TABLE, table_t=list(prof.t),
                                    table_F=list(prof.F))
        h_max, t_ap = reference.apogee(rocket)
        assert h_max == pytest.approx(reference_flight(name).apogee, abs=1e-3)
        assert t_ap == pytest.approx(reference_flight(name).t_apogee, abs=1e-4)


def test_default_earth_is_worth_tens_of_metres(record_property):
    """Reported, not a tolerance: JSBSim's rotating WGS84 Earth vs the paper's flat one.

    At the equator the weaker effective gravity (9.78 vs 9.81, centrifugal and the
    WGS84 value) and the inverse-square fall-off add about +49 m to the apogee
    (+24 m at 45 deg, -1 m at the pole; see jsbsim/README.md). Asserted only loosely,
    to show the custom flat planet is what makes the comparison meaningful.
    """
    flat, earth = jsbsim_flight("neutral"), jsbsim_flight("neutral", "default")
    ref = reference_flight("neutral")
    record_property("apogee_flat_minus_reference_m", round(flat.apogee - ref.apogee, 3))
    record_property("apogee_wgs84_minus_reference_m", round(earth.apogee - ref.apogee, 3))
    print(f"\nneutral apogee: reference {ref.apogee:.3f} m, JSBSim flat "
          f"{flat.apogee - ref.apogee:+.3f} m, JSBSim default Earth "
          f"{earth.apogee - ref.apogee:+.3f} m")
    assert 20.0 < earth.apogee - ref.apogee < 80.0
    assert abs(earth.apogee - ref.apogee) > 10 * abs(flat.apogee - ref.apogee)


# --------------------------------------------------------------------------------------
# FMU vs JSBSim (needs target/fmu/Rocket3DOF.fmu or $ROCKET_FMU)
# --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fmu_flights(fmu_path):
    """The FMU flown once per profile (geopotential ISA, output every 1 ms)."""
    return {name: jr.fly_fmu(fmu_path, prof) for name, prof in PROFILES.items()}


@pytest.mark.parametrize("name", PROFILES)
def test_fmu_matches_jsbsim(fmu_flights, name):
    """FMU vs JSBSim on the flat planet: apogee, h(t), V(t), vz(t) to apogee.

    Bounds: JSBSim's lag term at DT (h_bound, v_bound), plus what the thrust direction
    alone makes (axis_allowance, from the scipy reference flown both ways), plus the
    FMU's own integration tolerance.
    """
    prof, fmu, jsb = PROFILES[name], fmu_flights[name], jsbsim_flight(name)
    ax_h, ax_v, ax_vz = axis_allowance(name)
    hb = h_bound(prof, DT) + ax_h + FMU_H_TOL
    assert abs(fmu.apogee - jsb.apogee) < hb, (fmu.apogee, jsb.apogee)
    assert abs(fmu.t_apogee - jsb.t_apogee) < 0.05
    dh, dv = jr.max_differences(fmu, jsb)
    assert dh < hb
    assert dv < v_bound(prof, DT) + ax_v + FMU_V_TOL
    assert max_dvz(fmu, jsb) < v_bound(prof, DT) + ax_vz + FMU_V_TOL


@pytest.mark.parametrize("name", PROFILES)
def test_fmu_matches_the_reference(fmu_flights, name):
    """The FMU vs the scipy reference (same physics, thrust along V): a few centimetres.

    Not JSBSim, but it separates FMU errors from JSBSim's lag when the test above fails.
    """
    fmu, ref = fmu_flights[name], reference_flight(name)
    assert fmu.apogee == pytest.approx(ref.apogee, abs=FMU_H_TOL)
    dh, dv = jr.max_differences(fmu, ref)
    assert dh < FMU_H_TOL and dv < FMU_V_TOL


def test_fig6_png(fmu_path):
    """Writes target/verification/jsbsim_fig6.png (h and V vs t, FMU vs JSBSim)."""
    out = jsbsim_fig6.write_fig6(fmu_path, dt=DT)
    assert out.is_file() and out.stat().st_size > 10_000
