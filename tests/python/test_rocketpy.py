"""The FMU against RocketPy 1.13 (issue 18): one vehicle with a drogue and a main in a constant
wind, flown by RocketPy's point-mass model (``PointMassRocket``, ``PointMassMotor``,
``Flight(simulation_mode="3 DOF")``) and by the FMU: apogee, deployment and impact times,
landing point. docs/verification.md ("Landing: against RocketPy") has the numbers and why
they differ.

The vehicle: the paper's rocket (neutral constant thrust 3392.2 N for 6.16 s, 10.84 kg of
propellant, 23.84 kg dry, S_ref 0.01348 m2, CD 0.24059), off a 5 m rail at 85 deg towards
north, a 6 m/s wind from the west at every height, a 0.6 m2 drogue 1.5 s after the apogee and
a 5.5 m2 main at 300 m above the pad (no fill time: RocketPy's canopies open at once). The
FMU flies with ``geopotential = true`` (RocketPy's ISA takes geometric heights).

Where the models differ, RocketPy is configured to the FMU's model where it can be, and the
rest is measured:

* attitude: RocketPy's 3-DOF body axis turns towards the air-relative velocity at
  ``weathercock_coeff * sin(angle)`` rad/s, the FMU's thrust follows it at once. With
  ``weathercock_coeff = 3e4`` the lag is turn rate / 3e4 (the apogee converges on the FMU's:
  +5.9 m at 1e3, +0.74 m at 1e4, +0.39 m at 3e4); at RocketPy's default 0 the body keeps the
  rail's direction and the apogee is 846 m higher.
* canopies: in RocketPy a new canopy replaces the one before and the body's drag stops under
  a canopy; in the FMU they add and the body's S_ref CD stays. The "matched" flight gives
  RocketPy the FMU's total drag areas (drogue 0.6 + S_ref CD, main 0.6 + 5.5 + S_ref CD);
  the "same canopies" flight gives it 0.6 and 5.5 and is compared with the independent
  reference flown with RocketPy's canopy rules (``RocketPyCanopies``).
* added mass of the canopy (its ``added_mass_coefficient``) and Earth rotation (the Coriolis
  term of its parachute equations; its 3-DOF free flight has none): off in the matched flight,
  each switched on in a flight of its own and measured; the Coriolis drift is predicted.
* triggers are sampled (``sampling_rate`` 100 Hz): deployments up to 0.01 s late.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Dict

import numpy as np
import pytest

rocketpy = pytest.importorskip("rocketpy", reason="RocketPy (tests/python/requirements.txt) "
                                                  "is not installed")

from rocket_harness import reference3d as ref  # noqa: E402
from rocket_harness.fmu import RocketFMU  # noqa: E402
from rocket_harness.reference3d import Chute, Rocket3D  # noqa: E402

D = math.radians
WIND_U = 6.0  # m/s towards east: from the west
LATITUDE, LONGITUDE = 32.99, -106.97  # a desert launch site, for the Earth-rotation flight
SAMPLING_HZ = 100.0
WEATHERCOCK = 3e4  # 1/s

VEHICLE = Rocket3D(rail_length=5.0, gamma0=D(85.0), azimuth=0.0, geopotential=True,
                   wind_h=[0.0], wind_speed=[WIND_U], wind_from=[D(270.0)],
                   chutes=[Chute(0.6, "apogee", delay=1.5), Chute(5.5, "altitude", 300.0)])
BODY_CDS = VEHICLE.S_ref * VEHICLE.CD

# Tolerances of the matched flight (measured: apogee +0.39 m, apogee point 0.25 m, landing
# 0.73 m, t_impact +0.012 s, v_impact -2.9e-6, deployments +0.006 s and -0.009 s):
# - apogee: what is left of the weathercocking lag at 3e4 1/s and RocketPy's ISA, which it
#   interpolates on a height grid (density within 1.3e-4 of the exact ISA, measured at 0 to
#   12.5 km; about 0.3 m of apogee): 1.5 m, 4x the measured;
APOGEE_TOL_M = 1.5
T_APOGEE_TOL_S = 0.01
APOGEE_POINT_TOL_M = 1.5
# - deployments: the 100 Hz trigger sampling (up to 0.01 s late) and its barometric height
#   (the altitude trigger reads the height from the pressure: 0.2 m at 300 m is 0.008 s at
#   25 m/s): 0.02 s;
T_DEPLOY_TOL_S = 0.02
# - impact: the deployment times and the density (1.3e-4 in density is 6.5e-5 in the descent
#   rate, 0.025 s over the 375 s descent): 0.05 s; the drift with it is 0.3 m at 6 m/s, plus
#   the apogee point's and the late drogue's (40 m/s air speed for up to 0.01 s): 2 m;
T_IMPACT_TOL_S = 0.05
LANDING_TOL_M = 2.0
# - the impact speed under the main is the terminal rate at the pad: its density, 1e-3.
V_IMPACT_REL_TOL = 1e-3


class RocketPyCanopies(Rocket3D):
    """The independent reference with RocketPy's parachute rules: the last canopy deployed
    replaces the ones before, and the body's drag stops while a canopy is open."""

    def canopy_area(self, t, parts):
        c, td, filling = parts[-1]
        return c.area(t, td, filling)

    def drag_area(self, mach, cda_chutes):
        if cda_chutes > 0.0:
            return cda_chutes
        return super().drag_area(mach, cda_chutes)


@lru_cache(maxsize=None)
def rocketpy_flight(drogue_cds: float, main_cds: float, added_mass: bool = False,
                    earth_rotation: bool = False,
                    weathercock: float = WEATHERCOCK) -> Dict[str, object]:
    """VEHICLE flown by RocketPy's point-mass 3-DOF model; the results under FMU names."""
    from rocketpy import Environment, Flight, PointMassMotor, PointMassRocket

    r = VEHICLE
    env = Environment(gravity=r.g, latitude=LATITUDE, longitude=LONGITUDE, elevation=r.h0)
    env.set_atmospheric_model(type="custom_atmosphere", wind_u=WIND_U, wind_v=0.0)
    if not earth_rotation:
        env.earth_rotation_vector = [0.0, 0.0, 0.0]
    motor = PointMassMotor(thrust_source=r.a0_value, dry_mass=0.0,
                           propellant_initial_mass=r.m_fuel, burn_time=r.t_burn)
    rocket = PointMassRocket(radius=math.sqrt(r.S_ref / math.pi), mass=r.m_dry,
                             center_of_mass_without_motor=0.0, power_off_drag=r.CD,
                             power_on_drag=r.CD, weathercock_coeff=weathercock)
    rocket.add_motor(motor, position=0.0)
    drogue, main = r.chutes
    rocket.add_parachute("drogue", cd_s=drogue_cds, trigger="apogee",
                         sampling_rate=SAMPLING_HZ, lag=drogue.delay)
    rocket.add_parachute("main", cd_s=main_cds, trigger=main.altitude,
                         sampling_rate=SAMPLING_HZ, lag=main.delay)
    if not added_mass:
        for p in rocket.parachutes:
            p.added_mass_coefficient = 0.0
    fl = Flight(rocket=rocket, environment=env, rail_length=r.rail_length,
                inclination=math.degrees(r.gamma0), heading=math.degrees(r.azimuth),
                simulation_mode="3 DOF", max_time=2000.0, rtol=1e-10)
    tf = fl.t_final
    deploy = {p.name: t + p.lag for t, p in fl.parachute_events}
    return {
        "h_max": fl.apogee - r.h0, "t_apogee": fl.apogee_time,
        "apogee_east": fl.apogee_x, "apogee_north": fl.apogee_y,
        "t_impact": tf, "east": fl.x_impact, "north": fl.y_impact,
        "v_impact": math.sqrt(fl.vx(tf) ** 2 + fl.vy(tf) ** 2 + fl.vz(tf) ** 2),
        "t_deploy[1]": deploy.get("drogue", 0.0), "t_deploy[2]": deploy.get("main", 0.0),
        "v_rail": fl.out_of_rail_velocity,
    }


def matched() -> Dict[str, object]:
    drogue, main = VEHICLE.chutes
    return rocketpy_flight(drogue.cds + BODY_CDS, drogue.cds + main.cds + BODY_CDS)


@lru_cache(maxsize=None)
def fmu_flight(fmu_path: str) -> Dict[str, object]:
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize(VEHICLE.start_values())
        assert inst.step_to(1000.0), inst.log_text()
        return inst.get_many(["h_max", "t_apogee", "apogee_east", "apogee_north", "t_impact",
                              "east", "north", "v_impact", "t_deploy[1]", "t_deploy[2]",
                              "v_rail", "landed", "chutes_deployed"])


def compare(a: Dict[str, object], b: Dict[str, object], what: str) -> None:
    d_land = math.hypot(a["east"] - b["east"], a["north"] - b["north"])
    d_apo = math.hypot(a["apogee_east"] - b["apogee_east"], a["apogee_north"] - b["apogee_north"])
    print(f"{what}: apogee {a['h_max'] - b['h_max']:+.3f} m at {a['t_apogee'] - b['t_apogee']:+.4f} s, "
          f"apogee point {d_apo:.3f} m; deployments {a['t_deploy[1]'] - b['t_deploy[1]']:+.4f} s, "
          f"{a['t_deploy[2]'] - b['t_deploy[2]']:+.4f} s; t_impact {a['t_impact'] - b['t_impact']:+.4f} s; "
          f"landing ({a['east'] - b['east']:+.3f}, {a['north'] - b['north']:+.3f}) m = {d_land:.3f} m; "
          f"v_impact {a['v_impact'] / b['v_impact'] - 1:+.2e}")
    assert abs(a["h_max"] - b["h_max"]) < APOGEE_TOL_M, what
    assert abs(a["t_apogee"] - b["t_apogee"]) < T_APOGEE_TOL_S, what
    assert d_apo < APOGEE_POINT_TOL_M, what
    for k in ("t_deploy[1]", "t_deploy[2]"):
        assert abs(a[k] - b[k]) < T_DEPLOY_TOL_S, (what, k, a[k], b[k])
    assert abs(a["t_impact"] - b["t_impact"]) < T_IMPACT_TOL_S, what
    assert d_land < LANDING_TOL_M, what
    assert math.isclose(a["v_impact"], b["v_impact"], rel_tol=V_IMPACT_REL_TOL), what


def test_rocketpy_matched_to_the_fmu_model_flies_the_fmu_flight(fmu_path):
    """RocketPy with the FMU's total drag areas, no added mass and no Earth rotation."""
    fmu = fmu_flight(fmu_path)
    assert fmu["landed"] and fmu["chutes_deployed"] == 2
    rp = matched()
    compare(rp, fmu, "RocketPy (matched) - FMU")
    assert math.isclose(rp["v_rail"], fmu["v_rail"], rel_tol=2e-4)  # V0 = 0 there, 1e-3 here


def test_rocketpy_canopies_replace_and_drop_the_body_drag(fmu_path):
    """RocketPy given the FMU's canopies (0.6 and 5.5 m2) lands 2.8 s earlier and 19 m
    further west than the FMU: its main replaces the drogue and the body's drag stops, so it
    descends faster. The independent reference flown with those rules lands where RocketPy
    does (the same tolerances as the matched flight): the difference is the canopy rules."""
    drogue, main = VEHICLE.chutes
    rp = rocketpy_flight(drogue.cds, main.cds)
    fmu = fmu_flight(fmu_path)
    fields = {f: getattr(VEHICLE, f) for f in VEHICLE.__dataclass_fields__}
    rules = ref.simulate(RocketPyCanopies(**fields)).outputs()
    compare(rp, rules, "RocketPy (same canopies) - reference with RocketPy's canopy rules")
    print(f"RocketPy (same canopies) - FMU: t_impact {rp['t_impact'] - fmu['t_impact']:+.3f} s, "
          f"landing ({rp['east'] - fmu['east']:+.2f}, {rp['north'] - fmu['north']:+.2f}) m, "
          f"v_impact {rp['v_impact'] / fmu['v_impact'] - 1:+.2e}")
    assert rp["t_impact"] - fmu["t_impact"] < -1.0
    assert math.hypot(rp["east"] - fmu["east"], rp["north"] - fmu["north"]) > 5.0
    # Under RocketPy's main alone the vertical rate is sqrt(2 m g / (rho 5.5)).
    rho0 = ref.atmosphere(VEHICLE.h0, True)[2]
    v_main = math.sqrt(2.0 * VEHICLE.m_dry * VEHICLE.g / (rho0 * main.cds))
    assert math.isclose(rp["v_impact"], math.hypot(v_main, WIND_U), rel_tol=1e-3)


def test_rocketpy_added_mass_of_the_canopy(fmu_path):
    """RocketPy's added mass (coefficient 1.0, a hemispheroid of the canopy's radius:
    4.2 kg of air for the main at the ground, 18 % of the vehicle) divides the accelerations
    under a canopy, not the weight's balance: the steady descent rate is the same, only the
    main's opening takes longer. Measured: the landing 0.1 s earlier and about 1.2 m away from
    the matched flight."""
    drogue, main = VEHICLE.chutes
    base = matched()
    am = rocketpy_flight(drogue.cds + BODY_CDS, drogue.cds + main.cds + BODY_CDS, added_mass=True)
    dt = am["t_impact"] - base["t_impact"]
    d = math.hypot(am["east"] - base["east"], am["north"] - base["north"])
    print(f"added mass: t_impact {dt:+.4f} s, landing {d:.3f} m, "
          f"v_impact {am['v_impact'] / base['v_impact'] - 1:+.2e} against the matched flight")
    assert -0.3 < dt < 0.0 and d < 3.0
    assert math.isclose(am["v_impact"], base["v_impact"], rel_tol=1e-4)
    assert am["h_max"] == base["h_max"]  # nothing before the first canopy


def test_rocketpy_earth_rotation_drift_is_the_coriolis_estimate(fmu_path):
    """RocketPy's parachute equations carry the Coriolis acceleration (its 3-DOF free flight
    does not). Under a canopy the horizontal velocity relaxes to the wind at the rate g / |v|,
    so the Coriolis term a_c adds a drift velocity a_c |v| / g: east, from the descent speed,
    2 Omega cos(latitude) / g * integral of v_up^2 dt; north, from the eastward wind,
    -2 Omega sin(latitude) / g * integral of v_east |v_up| dt. Predicted from the FMU's
    descent (the reference's) and compared with RocketPy's shift, within 25 %."""
    drogue, main = VEHICLE.chutes
    base = matched()
    rot = rocketpy_flight(drogue.cds + BODY_CDS, drogue.cds + main.cds + BODY_CDS,
                          earth_rotation=True)
    fl = ref.simulate(VEHICLE)
    ts = np.linspace(fl.t_deploy[0], fl.t_impact, 20001)
    ys = np.array([fl.state(t) for t in ts])
    omega = 2.0 * math.pi / 86164.1
    lat = math.radians(LATITUDE)
    east = 2.0 * omega * math.cos(lat) / VEHICLE.g * np.trapezoid(ys[:, 5] ** 2, ts)
    north = -2.0 * omega * math.sin(lat) / VEHICLE.g * np.trapezoid(ys[:, 3] * np.abs(ys[:, 5]), ts)
    de, dn = rot["east"] - base["east"], rot["north"] - base["north"]
    print(f"Earth rotation at {LATITUDE} deg N: landing shift ({de:+.3f}, {dn:+.3f}) m, "
          f"predicted ({east:+.3f}, {north:+.3f}) m; t_impact {rot['t_impact'] - base['t_impact']:+.4f} s")
    assert de == pytest.approx(east, rel=0.25)
    assert dn == pytest.approx(north, rel=0.25, abs=0.2)
    assert abs(rot["t_impact"] - base["t_impact"]) < 0.1


def test_rocketpy_default_attitude_model_keeps_the_rail_direction(fmu_path):
    """At RocketPy's default weathercock_coeff = 0 the 3-DOF body axis stays on the rail's
    direction: thrust and drag along it, no gravity turn and no turn into the wind, so the
    apogee is far higher and straight downrange (no upwind drift) -- a different model, not a
    tolerance: the matched flight uses 3e4 1/s."""
    drogue, main = VEHICLE.chutes
    fixed = rocketpy_flight(drogue.cds + BODY_CDS, drogue.cds + main.cds + BODY_CDS,
                            weathercock=0.0)
    fmu = fmu_flight(fmu_path)
    print(f"weathercock_coeff 0: apogee {fixed['h_max'] - fmu['h_max']:+.1f} m, apogee east "
          f"{fixed['apogee_east']:+.1f} m (FMU {fmu['apogee_east']:+.1f} m)")
    assert fixed["h_max"] - fmu["h_max"] > 500.0
    assert abs(fixed["apogee_east"]) < 1e-6 < abs(fmu["apogee_east"])
