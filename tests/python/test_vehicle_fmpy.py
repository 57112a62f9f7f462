"""Vehicles beyond the paper's, through fmpy, against the independent scipy reference.

The FMU's drag coefficient table over Mach (`drag_model = mach_table`, `cd_table_*`), launch
site elevation (`h0`), horizontal wind linear in height (`wind_*`), and the rail with wind,
each alone and all at once, flown to ground impact through fmpy; rocket_harness.reference
integrates the same vehicles from the written model (numpy and scipy only). Asserted, as
issue 11 asks: the apogee within 0.05 m, the impact range within 0.5 m, the maxima
(`q_max`, `mach_max`, `g_load_max`) within 0.1 %, and `v_rail` and `altitude`.

Also the paper's absolute figures: with skin friction on, the neutral apogee is within 2 m of
the paper's 9351 m (docs/optimizer.md, "What the paper's figures show").
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Dict

import pytest

from rocket_harness import reference as ref
from rocket_harness.reference import Rocket

APOGEE_TOL_M = 0.05
IMPACT_RANGE_TOL_M = 0.5
MAXIMA_REL_TOL = 1e-3
V_RAIL_REL_TOL = 1e-6

# A drag rise through the transonic range (illustrative, RocketPy/OpenRocket style Mach,CD).
CD_MACH = [0.0, 0.6, 0.9, 1.05, 1.3, 2.0, 3.0]
CD_CD = [0.40, 0.40, 0.46, 0.62, 0.55, 0.45, 0.40]

CASES: Dict[str, Rocket] = {
    "cd_mach_table": Rocket(drag_model="mach_table", cd_table_mach=CD_MACH, cd_table_cd=CD_CD),
    "site_1400m": Rocket(h0=1400.0),
    "site_1400m_geopotential": Rocket(h0=1400.0, geopotential=True),
    "uniform_wind_rail": Rocket(wind_h=[0.0], wind_speed=[8.0], rail_length=3.0,
                                gamma0=math.radians(85.0)),
    "wind_profile_rail": Rocket(wind_h=[0.0, 500.0, 2000.0, 6000.0],
                                wind_speed=[2.0, 9.0, 15.0, 25.0], rail_length=5.0,
                                gamma0=math.radians(84.0)),
    "headwind_slow_motor": Rocket(wind_h=[0.0, 3000.0], wind_speed=[-6.0, -20.0],
                                  rail_length=6.0, gamma0=math.radians(86.0),
                                  thrust_model=ref.TABLE, table_t=[0.0, 0.5, 4.0, 8.0],
                                  table_F=[0.0, 2600.0, 2300.0, 900.0]),
    "everything": Rocket(drag_model="mach_table", cd_table_mach=CD_MACH, cd_table_cd=CD_CD,
                         h0=1200.0, wind_h=[0.0, 300.0, 4000.0], wind_speed=[3.0, 10.0, 18.0],
                         rail_length=4.0, gamma0=math.radians(85.0), skin_friction=True,
                         a=[300.0, 0, -150.0] + [0.0] * 9, b=[-200.0, 250.0] + [0.0] * 10),
}


@lru_cache(maxsize=None)
def reference_flight(name: str) -> ref.Trajectory:
    return ref.simulate(CASES[name], t_end=2000.0)


@lru_cache(maxsize=None)
def fmu_flight(name: str, fmu_path: str) -> Dict[str, object]:
    from rocket_harness.fmu import RocketFMU

    with RocketFMU(fmu_path) as model:
        with model.instance() as inst:
            inst.initialize(CASES[name].start_values(include_defaults=False))
            assert not inst.step_to(2000.0), f"{name}: no ground impact by 2000 s\n{inst.log_text()}"
            out = inst.get_many(["h_max", "t_apogee", "r", "downrange", "crossrange", "h",
                                 "q_max", "mach_max", "g_load_max", "v_rail", "altitude"])
            out["t_impact"] = inst.time
    return out


def test_the_fmu_declares_the_vehicle_variables(variables):
    names = ["drag_model", "cd_table_n", "cd_table_mach[32]", "cd_table_cd[32]", "h0", "wind_n",
             "wind_h[16]", "wind_speed[16]", "after_impact", "altitude", "q_max", "mach_max",
             "g_load_max", "v_rail", "landed"]
    missing = [n for n in names if n not in variables]
    assert not missing, f"the FMU has no {missing}"


@pytest.mark.parametrize("name", list(CASES))
def test_apogee_and_impact_match_the_reference(name, fmu_path):
    traj = reference_flight(name)
    got = fmu_flight(name, fmu_path)
    x_impact = traj.state(traj.t_impact)[0]  # the planar reference's signed downrange
    problems = []
    if abs(got["h_max"] - traj.h_max) > APOGEE_TOL_M:
        problems.append(f"h_max {got['h_max']:.4f} vs {traj.h_max:.4f}")
    if abs(got["downrange"] - x_impact) > IMPACT_RANGE_TOL_M:
        problems.append(f"impact downrange {got['downrange']:.3f} vs {x_impact:.3f}")
    # In the launch plane (the wind blows along it): no crossrange at all, and r, the
    # horizontal distance, is the downrange's magnitude.
    if got["crossrange"] != 0.0:
        problems.append(f"impact crossrange {got['crossrange']!r}, not 0")
    if abs(got["r"] - abs(x_impact)) > IMPACT_RANGE_TOL_M:
        problems.append(f"impact range {got['r']:.3f} vs {abs(x_impact):.3f}")
    if abs(got["t_impact"] - traj.t_impact) > 1e-3:
        problems.append(f"impact time {got['t_impact']:.5f} vs {traj.t_impact:.5f}")
    assert not problems, f"{name}: " + "; ".join(problems)


@pytest.mark.parametrize("name", list(CASES))
def test_maxima_and_rail_exit_speed_match_the_reference(name, fmu_path):
    traj = reference_flight(name)
    got = fmu_flight(name, fmu_path)
    want = traj.maxima()
    problems = [f"{k} {got[k]:.6g} vs {v:.6g}" for k, v in want.items()
                if not math.isclose(got[k], v, rel_tol=MAXIMA_REL_TOL)]
    v_rail = traj.v_rail()
    if not math.isclose(got["v_rail"], v_rail, rel_tol=V_RAIL_REL_TOL, abs_tol=1e-9):
        problems.append(f"v_rail {got['v_rail']:.9g} vs {v_rail:.9g}")
    # At impact h = 0, so the altitude above sea level is the site's elevation.
    if not math.isclose(got["altitude"], CASES[name].h0 + got["h"], abs_tol=1e-9):
        problems.append(f"altitude {got['altitude']} vs h0 + h = {CASES[name].h0 + got['h']}")
    assert not problems, f"{name}: " + "; ".join(problems)


def test_wind_drifts_the_impact_upwind_and_a_table_of_constant_cd_changes_nothing(fmu_path):
    """Independent of the reference: a rocket weathercocks into the wind, so a wind blowing
    downrange moves the impact point uprange; a CD table that is constant at CD flies the
    constant-CD flight."""
    calm = fmu_flight_of(fmu_path, Rocket(rail_length=3.0, gamma0=math.radians(85.0)))
    windy = fmu_flight_of(fmu_path, CASES["uniform_wind_rail"])
    assert windy["downrange"] < calm["downrange"] - 100.0, (calm["downrange"], windy["downrange"])
    flat = Rocket(drag_model="mach_table", cd_table_mach=[0.0, 5.0], cd_table_cd=[0.24059] * 2)
    assert fmu_flight_of(fmu_path, flat)["h_max"] == pytest.approx(
        fmu_flight_of(fmu_path, Rocket())["h_max"], abs=1e-6)


def fmu_flight_of(fmu_path: str, rocket: Rocket) -> Dict[str, object]:
    name = f"adhoc-{id(rocket)}"
    CASES.setdefault(name, rocket)
    return fmu_flight(name, fmu_path)


def test_skin_friction_reproduces_the_papers_neutral_apogee(fmu_path):
    """The paper's Table 1 with its eq. 2.8-2.10 skin friction: 9351 m for the neutral curve."""
    got = fmu_flight_of(fmu_path, Rocket(skin_friction=True))
    assert abs(got["h_max"] - 9351.0) < 2.0, got["h_max"]
    h_ref, _ = ref.apogee(Rocket(skin_friction=True))
    assert abs(got["h_max"] - h_ref) < APOGEE_TOL_M
