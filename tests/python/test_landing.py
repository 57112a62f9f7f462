"""Where it lands (issue 18, "Verification"): the FMU in three dimensions, with a wind that
has a direction and parachutes, against the independent scipy reference
``rocket_harness.reference3d`` (written from the specification; DOP853 at rtol 1e-11 with
events for lift-off, rail exit, flame-out, apogee, a chute's altitude and impact, and the
deployment and fill times as segment boundaries), and against the analytic descent rate
under parachutes.

Tolerances (issue 18): landing point within 0.5 m, ``t_impact`` within 0.01 s, ``v_impact``
within 0.1 %. The reference is converged far below them (test_the_reference_is_converged);
the FMU at its defaults (rel_tol 1e-8, under the canopies 100 times that) is within 2.1 mm
(docs/verification.md has the measured numbers), so the tolerances leave room for the FMU's
integration only, and test_the_tolerances_catch_model_errors shows that the plausible
mistakes (canopies that replace each other, speed and direction interpolated instead of the
components, no fill time, the turn of the wind the wrong way) move the landing point by more
than 4 times the tolerance.

Flown: FMI 2.0 co-simulation (the FMU's own integrator, one doStep to the end, after_impact
= rest), FMI 2.0 model exchange (fmpy's CVode at rtol 1e-10, the FMU's event indicators) on
every vehicle, and FMI 3.0 co-simulation on one.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import Dict

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from rocket_harness import reference as ref2
from rocket_harness import reference3d as ref
from rocket_harness.fmu import RocketFMU
from rocket_harness.paths import require_fmu3
from rocket_harness.reference3d import Chute, Rocket3D

LANDING_TOL_M = 0.5
T_IMPACT_TOL_S = 0.01
V_IMPACT_REL_TOL = 1e-3
H_MAX_TOL_M = 0.05  # as test_fmu_fmpy.py
APOGEE_POINT_TOL_M = 0.05
T_DEPLOY_TOL_S = 1e-3  # apogee + delay: as test_fmu_fmpy.py's t_apogee; the altitude trigger too

D = math.radians


def deg(values):
    return [D(v) for v in values]


# Drogue at the apogee after a delay (it opens over 0.8 s), main at 300 m above the pad.
DROGUE = Chute(cds=0.6, trigger="apogee", delay=2.0, fill=0.8)
MAIN = Chute(cds=5.5, trigger="altitude", altitude=300.0, fill=3.0)

VEHICLES: Dict[str, Rocket3D] = {
    # (a) a constant 8 m/s crosswind from the east (one profile point: constant at all
    # heights) on a northward launch, ballistic: the thrust weathercocks into the wind.
    "a_crosswind_constant": Rocket3D(wind_h=[0.0], wind_speed=[8.0], wind_from=[D(90.0)],
                                     rail_length=4.0, gamma0=D(86.0)),
    # (b) shear over 5 points, the direction turning from 200 to 320 deg, one drogue at the
    # apogee (no delay, no fill): the descent drifts through every layer.
    "b_shear_turning": Rocket3D(wind_h=[0.0, 400.0, 1500.0, 4000.0, 9000.0],
                                wind_speed=[2.0, 7.0, 12.0, 20.0, 28.0],
                                wind_from=deg([200.0, 240.0, 275.0, 300.0, 320.0]),
                                chutes=[Chute(cds=1.2, trigger="apogee")]),
    # (c) drogue at the apogee with a delay, main at 300 m with a fill time, sheared wind.
    "c_drogue_main_shear": Rocket3D(wind_h=[0.0, 300.0, 1200.0, 3000.0],
                                    wind_speed=[3.0, 6.0, 11.0, 16.0],
                                    wind_from=deg([250.0, 265.0, 290.0, 310.0]),
                                    chutes=[DROGUE, MAIN]),
    # (d) azimuth 120 deg at 80 deg elevation from a 1200 m site, a rippled Fourier thrust,
    # a sheared wind from the north-east, drogue and main.
    "d_azimuth_120": Rocket3D(azimuth=D(120.0), gamma0=D(80.0), rail_length=6.0, h0=1200.0,
                              a=[300.0, 0.0, -150.0] + [0.0] * 9,
                              b=[-200.0, 250.0] + [0.0] * 10,
                              wind_h=[0.0, 800.0, 2500.0], wind_speed=[4.0, 9.0, 14.0],
                              wind_from=deg([30.0, 45.0, 70.0]), chutes=[DROGUE, MAIN]),
    # The campaign parameters: thrust_scale 1.06 (flame-out before t_burn), the profile scaled
    # by 1.3 and turned by -40 deg; a drogue on the burnout trigger with a 35 s delay (a
    # motor's ejection charge) and a main at 450 m.
    "e_campaign_scales_burnout": Rocket3D(thrust_scale=1.06, wind_scale=1.3, wind_turn=D(-40.0),
                                          wind_h=[0.0, 1000.0, 5000.0],
                                          wind_speed=[5.0, 10.0, -6.0],
                                          wind_from=deg([180.0, 200.0, 90.0]),
                                          azimuth=D(-30.0), gamma0=D(84.0), rail_length=3.0,
                                          chutes=[Chute(cds=0.9, trigger="burnout", delay=35.0,
                                                        fill=1.5),
                                                  Chute(cds=7.0, trigger="altitude",
                                                        altitude=450.0, delay=0.4, fill=2.5)]),
}

# Corner cases of the recovery devices, each flown in co-simulation and model exchange.
_W = dict(wind_h=[0.0, 300.0, 1200.0], wind_speed=[3.0, 6.0, 11.0], wind_from=deg([250.0, 265.0, 290.0]))
EDGE_CASES: Dict[str, Rocket3D] = {
    # never reached: the trigger altitude is above the apogee
    "altitude_above_the_apogee": Rocket3D(**_W, chutes=[Chute(1.0, "altitude", 20000.0)]),
    # below the top of the rail (4.98 m): not at lift-off, only descending
    "altitude_below_the_rail_top": Rocket3D(**_W, chutes=[Chute(1.0, "altitude", 2.0)]),
    # the main's trigger altitude is a wind point (two events at one height)
    "altitude_at_a_wind_point": Rocket3D(**_W, chutes=[Chute(1.0, "apogee"),
                                                       Chute(5.0, "altitude", 300.0)]),
    # deploys after the landing: not deployed, t_deploy 0
    "delay_past_the_landing": Rocket3D(**_W, chutes=[Chute(1.0, "apogee", delay=2000.0)]),
    # at burn-out without a delay, with the propellant lasting past t_burn (the burn ends by time)
    "burnout_by_time_no_delay": Rocket3D(**_W, thrust_scale=0.9,
                                         chutes=[Chute(0.3, "burnout", fill=2.0)]),
    # all four devices, every trigger
    "four_devices": Rocket3D(**_W, chutes=[Chute(0.2, "burnout", delay=5.0),
                                           Chute(0.5, "apogee", delay=1.0, fill=1.0),
                                           Chute(2.0, "altitude", 2000.0, fill=4.0),
                                           Chute(6.0, "altitude", 500.0, delay=2.0, fill=3.0)]),
    # vertical launch (the azimuth then changes nothing but the names)
    "vertical_launch": Rocket3D(**_W, gamma0=D(90.0), azimuth=D(45.0),
                                chutes=[Chute(1.0, "apogee")]),
    # a 25 m/s tailwind off a 3 m rail
    "strong_wind_short_rail": Rocket3D(wind_h=[0.0], wind_speed=[25.0], rail_length=3.0,
                                       gamma0=D(80.0), chutes=[Chute(1.0, "apogee")]),
    # still filling at the ground
    "fill_longer_than_the_descent": Rocket3D(**_W, chutes=[Chute(3.0, "altitude", 200.0,
                                                                 fill=100.0)]),
    # a thrust table, the ejection charge 3 s after t_burn
    "table_thrust_ejection": Rocket3D(**_W, thrust_model=ref2.TABLE,
                                      table_t=[0.0, 0.5, 4.0, 8.0],
                                      table_F=[0.0, 2600.0, 2300.0, 900.0],
                                      chutes=[Chute(1.0, "burnout", delay=3.0)]),
}

RESULTS = ["east", "north", "t_impact", "v_impact", "h_max", "t_apogee", "apogee_east",
           "apogee_north", "chutes_deployed", "t_deploy[1]", "t_deploy[2]", "t_deploy[3]",
           "t_deploy[4]"]
ALL = {**VEHICLES, **EDGE_CASES}


@lru_cache(maxsize=None)
def reference_flight(name: str) -> ref.Flight3D:
    return ref.simulate(ALL[name])


def stop_time(name: str) -> float:
    return math.ceil(reference_flight(name).t_impact + 30.0)


@lru_cache(maxsize=None)
def co_simulation(name: str, fmu_path: str, **extra) -> Dict[str, float]:
    """FMI 2.0 co-simulation: one doStep well past the landing (after_impact = rest)."""
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(ALL[name].start_values(), stop_time=stop_time(name))
        assert inst.step_to(stop_time(name)), f"{name}: doStep discarded\n{inst.log_text()}"
        out = inst.get_many(RESULTS + ["landed"])
    return out


@lru_cache(maxsize=None)
def model_exchange(name: str, fmu_path: str) -> Dict[str, float]:
    """FMI 2.0 model exchange, fmpy's CVode at rtol 1e-10: the last row (at rest)."""
    res = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode",
                       relative_tolerance=1e-10, stop_time=stop_time(name), output_interval=5.0,
                       start_values=ALL[name].start_values(), output=RESULTS + ["landed"])
    return {n: res[-1][n].item() for n in res.dtype.names}


def fmi3_start_values(fmu3: str, start: Dict[str, object]) -> Dict[str, object]:
    """FMI 2.0 element start values (``wind_h[3]``) as the FMI 3.0 arrays (``wind_h``), the
    elements not set keeping the model description's start values."""
    md = read_model_description(fmu3)
    variables = {v.name: v for v in md.modelVariables}
    out: Dict[str, object] = {}
    arrays: Dict[str, list] = {}
    for key, value in start.items():
        m = re.fullmatch(r"(\w+)\[(\d+)\]", key)
        if not m:
            out[key] = value
            continue
        name, index = m.group(1), int(m.group(2))
        if name not in arrays:
            var = variables[name]
            cast = float if var.type.startswith("Float") else int
            arrays[name] = [cast(x) for x in var.start.split()]
        arrays[name][index - 1] = value
    out.update(arrays)
    return out


def check_against_reference(name: str, out: Dict[str, float], how: str) -> None:
    fl = reference_flight(name)
    r = fl.outputs()
    d_land = math.hypot(out["east"] - r["east"], out["north"] - r["north"])
    d_apo = math.hypot(out["apogee_east"] - r["apogee_east"], out["apogee_north"] - r["apogee_north"])
    print(f"{name} ({how}): landing ({out['east']:.3f}, {out['north']:.3f}) m, "
          f"{d_land:.2e} m from the reference; t_impact {out['t_impact']:.4f} s "
          f"({out['t_impact'] - r['t_impact']:+.2e}); v_impact {out['v_impact']:.4f} m/s "
          f"({out['v_impact'] / r['v_impact'] - 1:+.2e} rel); h_max {out['h_max'] - r['h_max']:+.2e} m; "
          f"apogee point {d_apo:.2e} m")
    assert bool(out["landed"]), (name, how)
    assert d_land < LANDING_TOL_M, (name, how, out, r)
    assert abs(out["t_impact"] - r["t_impact"]) < T_IMPACT_TOL_S, (name, how)
    assert math.isclose(out["v_impact"], r["v_impact"], rel_tol=V_IMPACT_REL_TOL), (name, how)
    assert abs(out["h_max"] - r["h_max"]) < H_MAX_TOL_M, (name, how)
    assert d_apo < APOGEE_POINT_TOL_M, (name, how)
    assert int(out["chutes_deployed"]) == r["chutes_deployed"], (name, how)
    for k in (1, 2, 3, 4):
        key = f"t_deploy[{k}]"
        if key in out:
            assert abs(out[key] - r[key]) < T_DEPLOY_TOL_S, (name, how, key, out[key], r[key])


# ---------------------------------------------------------------------------------------------
# The reference itself
# ---------------------------------------------------------------------------------------------


def test_the_reference_wind_convention():
    """From the south (the default pi) blows towards north; from the east towards west; a
    negative speed blows towards wind_from; the components, not the speed and direction,
    are interpolated; wind_scale and wind_turn scale and rotate the whole profile."""
    r = Rocket3D(wind_h=[0.0], wind_speed=[10.0])
    assert r.wind_en(50.0) == pytest.approx((0.0, 10.0), abs=1e-12)
    r = Rocket3D(wind_h=[0.0], wind_speed=[10.0], wind_from=[D(90.0)])
    assert r.wind_en(0.0) == pytest.approx((-10.0, 0.0), abs=1e-12)
    r = Rocket3D(wind_h=[0.0], wind_speed=[-10.0], wind_from=[D(90.0)])
    assert r.wind_en(0.0) == pytest.approx((10.0, 0.0), abs=1e-12)
    r = Rocket3D(wind_h=[0.0, 100.0], wind_speed=[10.0, 10.0], wind_from=deg([0.0, 90.0]))
    assert r.wind_en(50.0) == pytest.approx((-5.0, -5.0), abs=1e-12)  # 7.07 m/s, not 10
    assert r.wind_en(-1.0) == pytest.approx((0.0, -10.0), abs=1e-12)
    assert r.wind_en(1e4) == pytest.approx((-10.0, 0.0), abs=1e-12)
    r = Rocket3D(wind_h=[0.0], wind_speed=[10.0], wind_from=[D(180.0)], wind_scale=0.5,
                 wind_turn=D(90.0))  # from the west: towards east
    assert r.wind_en(0.0) == pytest.approx((5.0, 0.0), abs=1e-12)


def test_the_reference_is_converged():
    """At rtol = 1e-13 the landing moves < 1 mm: the tolerances are all the FMU's."""
    for name in ("c_drogue_main_shear", "d_azimuth_120"):
        a = reference_flight(name)
        b = ref.simulate(VEHICLES[name], rtol=1e-13, atol=1e-12)
        assert math.hypot(a.east - b.east, a.north - b.north) < 1e-3, name
        assert abs(a.t_impact - b.t_impact) < 1e-5, name
        assert abs(a.v_impact / b.v_impact - 1.0) < 1e-8, name
        assert abs(a.h_max - b.h_max) < 1e-4, name


def test_the_reference_in_the_plane_is_the_planar_reference():
    """No crosswind and no chutes: the 3-D reference flies the established planar one
    (reference.py, test_fmu_fmpy.py's) -- the north of the one is the downrange of the other."""
    common = dict(wind_h=[0.0, 2000.0], wind_speed=[3.0, 12.0], rail_length=5.0,
                  gamma0=D(84.0), a=[250.0] + [0.0] * 11)
    planar = ref2.simulate(ref2.Rocket(**common), t_end=2000.0)
    spatial = ref.simulate(Rocket3D(**common))
    assert abs(spatial.h_max - planar.h_max) < 1e-4
    assert abs(spatial.t_impact - planar.t_impact) < 1e-6
    x, z, vx, vz, m = planar.state(planar.t_impact)
    assert abs(spatial.north - x) < 1e-3 and abs(spatial.east) < 1e-9
    assert abs(spatial.v_impact - math.hypot(vx, vz)) < 1e-6


# ---------------------------------------------------------------------------------------------
# The FMU against the reference
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", list(VEHICLES))
def test_co_simulation_lands_on_the_reference(name, fmu_path):
    check_against_reference(name, co_simulation(name, fmu_path), "FMI 2.0 CS")


@pytest.mark.parametrize("name", list(VEHICLES))
def test_model_exchange_lands_on_the_reference(name, fmu_path):
    check_against_reference(name, model_exchange(name, fmu_path), "FMI 2.0 ME, CVode")


def test_fmi3_co_simulation_lands_on_the_reference():
    try:
        fmu3 = str(require_fmu3())
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)
    name = "c_drogue_main_shear"
    start = fmi3_start_values(fmu3, VEHICLES[name].start_values())
    names = [n for n in RESULTS if "[" not in n] + ["t_deploy", "landed"]
    res = simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=stop_time(name),
                       output_interval=10.0, start_values=start, output=names)
    last = res[-1]
    out = {n: last[n] for n in names if n != "t_deploy"}
    out["t_deploy[1]"], out["t_deploy[2]"] = (float(x) for x in last["t_deploy"][:2])
    check_against_reference(name, out, "FMI 3.0 CS")


@pytest.mark.parametrize("name", list(EDGE_CASES))
def test_recovery_corner_cases_land_on_the_reference(name, fmu_path):
    check_against_reference(name, co_simulation(name, fmu_path), "FMI 2.0 CS")
    check_against_reference(name, model_exchange(name, fmu_path), "FMI 2.0 ME, CVode")
    fl = reference_flight(name)
    if name == "altitude_above_the_apogee" or name == "delay_past_the_landing":
        assert fl.chutes_deployed == 0
    if name == "four_devices":
        assert fl.chutes_deployed == 4
    if name == "fill_longer_than_the_descent":
        assert fl.t_impact < fl.t_deploy[0] + 100.0


def test_the_vehicles_are_what_they_say():
    """The cases exercise what they are named for (else a pass would prove little)."""
    a = reference_flight("a_crosswind_constant")
    assert a.chutes_deployed == 0 and abs(a.east) > 1000.0  # out of the launch plane
    b = reference_flight("b_shear_turning")
    assert b.h_max > 9000.0 and b.t_impact - b.t_apogee > 150.0
    c = reference_flight("c_drogue_main_shear")
    assert c.t_deploy[0] == pytest.approx(c.t_apogee + 2.0, abs=1e-9)
    assert c.t_impact - c.t_deploy[1] > 3.0 * MAIN.fill  # the main fills well before landing
    d = reference_flight("d_azimuth_120")
    # The flight leaves the pad towards the azimuth (south-east) before the wind takes it.
    e_, n_ = d.state(d.t_rail_exit)[:2]
    assert math.degrees(math.atan2(e_, n_)) == pytest.approx(120.0, abs=1e-6)
    e = reference_flight("e_campaign_scales_burnout")
    assert e.t_flameout is not None and e.t_flameout < VEHICLES["e_campaign_scales_burnout"].t_burn
    assert e.t_deploy[0] == pytest.approx(e.t_flameout + 35.0, abs=1e-9)
    assert e.t_deploy[0] < e.t_apogee  # the ejection charge fires before the apogee


# ---------------------------------------------------------------------------------------------
# The tolerances can fail
# ---------------------------------------------------------------------------------------------


class CanopiesReplace(Rocket3D):
    """RocketPy's way: a new canopy replaces the previous one."""

    def canopy_area(self, t, parts):
        c, td, filling = parts[-1]
        return c.area(t, td, filling)


class SpeedDirectionInterpolated(Rocket3D):
    """Speed and direction interpolated in height instead of the east and north components."""

    def wind_en(self, z):
        if not self.wind_h:
            return 0.0, 0.0
        s = float(np.interp(z, self.wind_h, self.wind_speed)) * self.wind_scale
        f = float(np.interp(z, self.wind_h, self.wind_from)) + self.wind_turn
        return -s * math.sin(f), -s * math.cos(f)


def mistakes(r: Rocket3D):
    fields = {f: getattr(r, f) for f in r.__dataclass_fields__}
    yield "canopies replace", CanopiesReplace(**fields)
    yield "speed and direction interpolated", SpeedDirectionInterpolated(**fields)
    yield "no fill time", r.replace(chutes=[Chute(c.cds, c.trigger, c.altitude, c.delay, 0.0)
                                           for c in r.chutes])
    yield "wind_turn counterclockwise", r.replace(wind_turn=-r.wind_turn)


@pytest.mark.parametrize("name", ["c_drogue_main_shear", "e_campaign_scales_burnout"])
def test_the_tolerances_catch_model_errors(name, fmu_path):
    """Each plausible mistake lands more than 4x LANDING_TOL_M (or 4x the t_impact or
    v_impact tolerance) from the FMU: a wrong landing point by a few metres fails."""
    out = co_simulation(name, fmu_path)
    caught = {}
    for what, wrong in mistakes(VEHICLES[name]):
        if what == "wind_turn counterclockwise" and VEHICLES[name].wind_turn == 0.0:
            continue
        fl = ref.simulate(wrong)
        d = math.hypot(out["east"] - fl.east, out["north"] - fl.north)
        dt = abs(out["t_impact"] - fl.t_impact)
        dv = abs(out["v_impact"] / fl.v_impact - 1.0)
        caught[what] = (d, dt, dv)
        print(f"{name}, {what}: landing {d:.2f} m, t_impact {dt:.3f} s, v_impact {dv:.2e} away")
        assert (d > 4 * LANDING_TOL_M or dt > 4 * T_IMPACT_TOL_S
                or dv > 4 * V_IMPACT_REL_TOL), (what, d, dt, dv)
    assert len(caught) >= 3


@pytest.mark.parametrize("when", ["ascent", "under the drogue"])
def test_a_wind_turned_in_flight_lands_where_the_reference_does(when, fmu_path):
    """wind_from and wind_turn are tunable: a host that sets them between two doSteps (in the
    ascent, 20 s after lift-off; or under the drogue, 30 s after the apogee) gets the landing
    of the reference whose air has the new directions from that time on
    (``reference3d.simulate(retuned=...)``), within the tolerances; and the change moves the
    landing by far more than them (the test would see a change that took no effect)."""
    name = "c_drogue_main_shear"
    before = VEHICLES[name]
    after = before.replace(wind_from=deg([70.0, 100.0, 140.0, 180.0]), wind_turn=D(25.0))
    t_change = 20.0 if when == "ascent" else reference_flight(name).t_apogee + 30.0
    fl = ref.simulate(before, retuned=(t_change, after))
    unchanged = reference_flight(name)
    moved = math.hypot(fl.east - unchanged.east, fl.north - unchanged.north)
    assert moved > 20 * LANDING_TOL_M, moved
    stop = math.ceil(fl.t_impact + 30.0)
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(before.start_values(), stop_time=stop)
        assert inst.step_to(t_change), inst.log_text()
        changed = {f"wind_from[{k + 1}]": v for k, v in enumerate(after.wind_from)}
        changed["wind_turn"] = after.wind_turn
        inst.set_many(changed)
        assert inst.step_to(stop), f"doStep discarded\n{inst.log_text()}"
        out = inst.get_many(["east", "north", "t_impact", "v_impact", "landed"])
    d = math.hypot(out["east"] - fl.east, out["north"] - fl.north)
    print(f"{name}, wind turned at t = {t_change:.1f} s ({when}): landing {d:.2e} m from the "
          f"reference, t_impact {out['t_impact'] - fl.t_impact:+.2e} s; the change moved the "
          f"reference's landing by {moved:.1f} m")
    assert bool(out["landed"])
    assert d < LANDING_TOL_M, (d, out, fl.east, fl.north)
    assert abs(out["t_impact"] - fl.t_impact) < T_IMPACT_TOL_S
    assert math.isclose(out["v_impact"], fl.v_impact, rel_tol=V_IMPACT_REL_TOL)


# ---------------------------------------------------------------------------------------------
# Analytic: the descent rate under parachutes
# ---------------------------------------------------------------------------------------------


def test_descent_rate_is_the_terminal_rate_at_the_pads_density(fmu_path):
    """Calm air, a vertical launch from a 900 m site, drogue at the apogee and a main at
    2500 m: near the ground the descent rate is sqrt(2 m g / (rho CD·S)), m the dry mass,
    rho the ISA density at h0, CD·S the canopies' plus the body's S_ref CD.

    The quasi-steady rate lags the density: descending at v into denser air the vehicle
    decelerates at v^2/(2 H), H = 10.4 km the density scale height, which needs a drag
    excess of v^2/(2 g H), i.e. v_impact above the terminal rate by v^2/(4 g H) = 2e-4
    relative at 9.5 m/s: within the 0.1 %. Canopies that replaced each other would be 6 % off.
    """
    r = Rocket3D(gamma0=D(89.5), rail_length=5.0, h0=900.0,
                 chutes=[Chute(0.5, "apogee", delay=1.0, fill=1.0),
                         Chute(4.2, "altitude", altitude=2500.0, fill=2.0)])
    cds = sum(c.cds for c in r.chutes) + r.S_ref * r.CD
    rho = ref2.atmosphere(r.h0)[2]
    v_terminal = math.sqrt(2.0 * r.m_dry * r.g / (rho * cds))
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(r.start_values())
        assert inst.step_to(1500.0), inst.log_text()
        out = inst.get_many(["v_impact", "t_impact", "chutes_deployed", "landed", "east", "north"])
    print(f"v_impact {out['v_impact']:.5f} m/s, sqrt(2 m g / (rho CDS)) = {v_terminal:.5f} m/s "
          f"(rho = {rho:.5f} kg/m3, CDS = {cds:.5f} m2): {out['v_impact'] / v_terminal - 1:+.2e}")
    assert out["landed"] and out["chutes_deployed"] == 2
    assert math.isclose(out["v_impact"], v_terminal, rel_tol=1e-3)
    # The reference agrees with the same bound, and with the FMU far more closely.
    fl = ref.simulate(r)
    assert math.isclose(fl.v_impact, v_terminal, rel_tol=1e-3)
    assert math.isclose(out["v_impact"], fl.v_impact, rel_tol=1e-6)
    # Only the body's CD*S is missing from a rate with the canopies alone (0.04 %), but a
    # model where the main replaced the drogue is out by 6 %.
    v_replace = math.sqrt(2.0 * r.m_dry * r.g / (rho * (4.2 + r.S_ref * r.CD)))
    assert abs(out["v_impact"] / v_replace - 1.0) > 0.05


# ---------------------------------------------------------------------------------------------
# Host behaviour of the landing outputs
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("descent_tol_factor, landing_m, t_impact_s", [
    # One tolerance for the whole flight (rel_tol 1e-8): within a millimetre.
    (1.0, 1e-3, 1e-6),
    # The default: under the canopies at 100 times rel_tol (flight.rs `descent_rtol`), the
    # discretisation the communication points cut moves the landing by millimetres (2.2 mm
    # and 3.5e-6 s when written; the one doStep lands 0.3 mm from the reference).
    (None, 5e-3, 1e-5),
])
def test_the_landing_does_not_depend_on_the_communication_step(fmu_path, descent_tol_factor,
                                                               landing_m, t_impact_s):
    """0.5 s steps through the whole descent, then 10 s steps at rest: the same landing as
    one doStep, and with after_impact = rest the landing values stay, the speeds are 0."""
    name = "c_drogue_main_shear"
    start = dict(VEHICLES[name].start_values())
    if descent_tol_factor is not None:
        start["descent_tol_factor"] = descent_tol_factor
    t_end = stop_time(name)
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(start, stop_time=t_end)
        assert inst.step_to(t_end), inst.log_text()
        one = inst.get_many(RESULTS)
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(start, stop_time=t_end + 100.0)
        t = 0.0
        while t < t_end:
            t = min(t + 0.5, t_end)
            assert inst.step_to(t), inst.log_text()
        first = inst.get_many(RESULTS)
        for k in range(10):
            assert inst.step_to(t_end + 10.0 * (k + 1))
        later = inst.get_many(RESULTS + ["V", "vx", "vz", "q", "mach", "D", "accel", "F", "h",
                                         "landed"])
    d = math.hypot(first["east"] - one["east"], first["north"] - one["north"])
    print(f"descent_tol_factor {descent_tol_factor}: 0.5 s steps against one doStep: landing "
          f"{d:.2e} m, t_impact {first['t_impact'] - one['t_impact']:+.2e} s")
    assert d < landing_m and abs(first["t_impact"] - one["t_impact"]) < t_impact_s
    for n in RESULTS:
        assert later[n] == first[n], n
    assert later["landed"] and later["h"] == 0.0
    for n in ("V", "vx", "vz", "q", "mach", "D", "accel", "F"):
        assert later[n] == 0.0, n


# Under the canopies the FMU integrates at descent_tol_factor (default 100) times its
# tolerance (fmu/model/src/flight.rs, `descent_rtol`; docs/benchmarks.md). What that costs the
# landing, far inside the 0.5 m: at most 2.1 mm from the reference over these
# vehicles when written (FMI 3.0's 10 s communication steps included).
DESCENT_LANDING_TOL_M = 1e-2


@pytest.mark.parametrize("name", [n for n in ALL if ALL[n].chutes])
def test_the_descent_tolerance_moves_the_landing_by_millimetres(name, fmu_path):
    """The default descent tolerance against the reference and against the FMU's own flight
    at one tolerance (descent_tol_factor = 1): the same landing to 1 cm, the same impact."""
    fl = reference_flight(name)
    loose = co_simulation(name, fmu_path)
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize({**ALL[name].start_values(), "descent_tol_factor": 1.0},
                        stop_time=stop_time(name))
        assert inst.step_to(stop_time(name)), inst.log_text()
        one = inst.get_many(RESULTS)
    for what, other in (("the reference", fl.outputs()), ("one tolerance", one)):
        d = math.hypot(loose["east"] - other["east"], loose["north"] - other["north"])
        print(f"{name}: {d:.2e} m from {what}, t_impact {loose['t_impact'] - other['t_impact']:+.1e} s")
        assert d < DESCENT_LANDING_TOL_M, (name, what)
        assert abs(loose["t_impact"] - other["t_impact"]) < 1e-3, (name, what)
        assert math.isclose(loose["v_impact"], other["v_impact"], rel_tol=1e-5), (name, what)


def test_a_snapshot_between_the_drogue_and_the_main_flies_to_the_same_landing(fmu_path):
    """fmi2GetFMUstate under the drogue, fly to the landing, fmi2SetFMUstate, fly again: the
    state holds the recovery devices (the main still to come, the drogue's area)."""
    name = "c_drogue_main_shear"
    fl = reference_flight(name)
    t_snap = 0.5 * (fl.t_deploy[0] + fl.t_deploy[1])
    t_end = stop_time(name)
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(VEHICLES[name].start_values(), stop_time=t_end)
        assert inst.step_to(t_snap)
        assert inst.get("chutes_deployed") == 1
        inst.snapshot()
        assert inst.step_to(t_end)
        first = inst.get_many(RESULTS)
        inst.restore()
        assert inst.get("chutes_deployed") == 1 and inst.get("t_deploy[2]") == 0.0
        assert inst.step_to(t_end)
        again = inst.get_many(RESULTS)
    assert again == first


def test_model_exchange_logs_each_deployment_once(fmu_path):
    """Deployments are events in model exchange: logged once each, at the reference's times."""
    name = "c_drogue_main_shear"
    fl = reference_flight(name)
    messages = []

    def logger(_env, _name, _status, category, message):
        if category == b"logEvents":
            messages.append(message.decode())

    simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                 stop_time=stop_time(name), output_interval=10.0, output=["h"],
                 start_values=VEHICLES[name].start_values(), debug_logging=True, logger=logger)
    for k in (1, 2):
        lines = [m for m in messages if m.startswith(f"recovery device {k} deploys")]
        assert len(lines) == 1, messages
        t = float(re.search(r"at t = ([-+0-9.e]+) s", lines[0]).group(1))
        assert abs(t - fl.t_deploy[k - 1]) < T_DEPLOY_TOL_S, (k, t, fl.t_deploy)
