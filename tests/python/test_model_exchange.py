"""FMI 2.0 Model Exchange: fmpy integrates the FMU's equations with its own CVode solver.

The same archive is flown both ways, through fmpy: as co-simulation with the FMU's own
integrator at rel_tol 1e-13 (converged to well below a millimetre), and as model exchange
with `simulate_fmu(fmi_type='ModelExchange', solver='CVode', relative_tolerance=1e-10)`,
where fmpy's CVode locates the state events from the FMU's event indicators and stops at the
time events the FMU announces (burn end, table points). Issue 17 asks for `h_max` within
1 mm of the co-simulation flight on the paper's rocket and the test vehicles; the other
results (`t_apogee`, `v_rail`, the impact time, `landed`) must mean the same too.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import Dict, List

import numpy as np
import pytest
from fmpy import simulate_fmu

from rocket_harness import reference as ref
from rocket_harness.fmu import RocketFMU
from rocket_harness.reference import Rocket

H_MAX_TOL_M = 1e-3
T_APOGEE_TOL_S = 1e-4
V_RAIL_REL_TOL = 1e-6
T_IMPACT_TOL_S = 1e-4

CD_MACH = [0.0, 0.6, 0.9, 1.05, 1.3, 2.0, 3.0]
CD_CD = [0.40, 0.40, 0.46, 0.62, 0.55, 0.45, 0.40]

CASES: Dict[str, Rocket] = {
    "paper": Rocket(),
    "cd_mach_table": Rocket(drag_model="mach_table", cd_table_mach=CD_MACH, cd_table_cd=CD_CD),
    "site_1400m_geopotential": Rocket(h0=1400.0, geopotential=True),
    "wind_profile_rail": Rocket(wind_h=[0.0, 500.0, 2000.0, 6000.0],
                                wind_speed=[2.0, 9.0, 15.0, 25.0], rail_length=5.0,
                                gamma0=math.radians(84.0)),
    "table_headwind_rail": Rocket(wind_h=[0.0, 3000.0], wind_speed=[-6.0, -20.0],
                                  rail_length=6.0, gamma0=math.radians(86.0),
                                  thrust_model=ref.TABLE, table_t=[0.0, 0.5, 4.0, 8.0],
                                  table_F=[0.0, 2600.0, 2300.0, 900.0]),
    "table_pad_hold": Rocket(thrust_model=ref.TABLE, table_t=[0.3, 3.0, 6.0],
                             table_F=[4500.0, 3500.0, 2500.0]),
    "table_progressive_flameout": Rocket(thrust_model=ref.TABLE, table_t=[0.0, 2.0, 4.0, 6.16],
                                         table_F=[1500.0, 3000.0, 4200.0, 5200.0]),
    "fourier_through_zero": Rocket(a=[1900.0] + [0.0] * 11, b=[0.0, -600.0] + [0.0] * 10),
    "input_thrust": Rocket(thrust_model=ref.INPUT, F_in=3000.0),
    "everything": Rocket(drag_model="mach_table", cd_table_mach=CD_MACH, cd_table_cd=CD_CD,
                         h0=1200.0, wind_h=[0.0, 300.0, 4000.0], wind_speed=[3.0, 10.0, 18.0],
                         rail_length=4.0, gamma0=math.radians(85.0), skin_friction=True,
                         a=[300.0, 0, -150.0] + [0.0] * 9, b=[-200.0, 250.0] + [0.0] * 10),
}

RESULTS = ["h_max", "t_apogee", "v_rail", "landed", "apogee_reached"]


def start_values(name: str, fmu_path: str) -> Dict[str, object]:
    """The case's start values, enumeration items by number (as simulate_fmu wants them)."""
    if name == "paper":
        return {}
    values = CASES[name].start_values(include_defaults=False)
    with RocketFMU(fmu_path) as model:
        return {k: model.enum_value(k, v) if isinstance(v, str) else v
                for k, v in values.items()}


@lru_cache(maxsize=None)
def co_simulation(name: str, fmu_path: str) -> Dict[str, object]:
    """The co-simulation flight to ground impact at rel_tol 1e-13, in one doStep."""
    with RocketFMU(fmu_path) as model, model.instance() as inst:
        inst.initialize({**start_values(name, fmu_path), "rel_tol": 1e-13})
        assert not inst.step_to(2000.0), f"{name}: no impact by 2000 s\n{inst.log_text()}"
        out = inst.get_many(RESULTS)
        out["t_impact"] = inst.time
    return out


def fly_model_exchange(fmu_path: str, start: Dict[str, object], **kwargs):
    """fmpy's CVode over the FMU's model exchange, with the FMU's event log (logEvents): the
    result rows and the logged event lines."""
    messages: List[str] = []

    def logger(_env, _name, _status, category, message):
        if category == b"logEvents":
            messages.append(message.decode())

    result = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode",
                          relative_tolerance=1e-10, stop_time=2000.0, output_interval=1.0,
                          start_values=start, output=RESULTS + ["h", "m"],
                          debug_logging=True, logger=logger, **kwargs)
    return result, messages


@lru_cache(maxsize=None)
def model_exchange(name: str, fmu_path: str):
    return fly_model_exchange(fmu_path, start_values(name, fmu_path))


def event_time(messages: List[str], what: str) -> float:
    """The time of the one logged event that starts with `what`."""
    lines = [m for m in messages if m.startswith(what)]
    assert len(lines) == 1, (what, messages)
    return float(re.search(r"at t = ([-+0-9.e]+) s", lines[0]).group(1))


def test_the_fmu_declares_model_exchange(model_description):
    md = model_description
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    assert md.numberOfEventIndicators >= 10
    states = [d.variable.derivative.name for d in md.derivatives]
    # The planar states keep their places; the crossrange ones are appended (r is now the
    # horizontal distance, an output).
    assert states == ["downrange", "h", "vx", "vz", "m", "negative_impulse", "crossrange", "vy"]


@pytest.mark.parametrize("name", list(CASES))
def test_model_exchange_flies_the_co_simulation_flight(name, fmu_path):
    cs = co_simulation(name, fmu_path)
    me, log = model_exchange(name, fmu_path)
    last = me[-1]
    assert abs(last["h_max"] - cs["h_max"]) < H_MAX_TOL_M, (name, last["h_max"], cs["h_max"])
    assert abs(last["t_apogee"] - cs["t_apogee"]) < T_APOGEE_TOL_S, name
    assert math.isclose(last["v_rail"], cs["v_rail"], rel_tol=V_RAIL_REL_TOL), name
    assert bool(last["apogee_reached"]) and bool(cs["apogee_reached"]) and bool(cs["landed"])
    # terminateSimulation at the impact: fmpy's last row is there (recorded just before the
    # FMU handled the event, so `landed` is read from the FMU's event log).
    assert abs(last["time"] - cs["t_impact"]) < T_IMPACT_TOL_S, (name, last["time"],
                                                                 cs["t_impact"])
    assert abs(event_time(log, "ground impact") - cs["t_impact"]) < T_IMPACT_TOL_S, log
    assert abs(event_time(log, "apogee") - cs["t_apogee"]) < T_APOGEE_TOL_S, log
    # Every event once, in time order.
    times = [float(re.search(r"at t = ([-+0-9.e]+) s", m).group(1)) for m in log]
    assert times == sorted(times), log
    assert event_time(log, "lift-off") >= 0.0


def test_the_independent_reference_agrees_with_model_exchange(fmu_path):
    """The ME flight against the scipy reference written from the paper (not the FMU's code)."""
    name = "wind_profile_rail"
    traj = ref.simulate(CASES[name], t_end=2000.0)
    last = model_exchange(name, fmu_path)[0][-1]
    assert abs(last["h_max"] - traj.h_max) < 0.05


def test_mass_and_time_events_in_model_exchange(fmu_path):
    """A table that starts at 0.3 s: nothing burns on the pad before it (time event), and the
    propellant of a progressive table runs out before t_burn (state event)."""
    me, log = model_exchange("table_pad_hold", fmu_path)
    before = me[me["time"] < 0.3]
    assert len(before) > 0 and np.all(before["m"] == Rocket().m0)
    assert abs(event_time(log, "lift-off") - 0.3) < 1e-12, log
    me, log = model_exchange("table_progressive_flameout", fmu_path)
    dry = Rocket().m0 - Rocket().m_fuel
    assert abs(me[-1]["m"] - dry) < 1e-9
    assert 5.9 < event_time(log, "flame-out") < 6.0, log


def test_sensitivities_are_refused_in_model_exchange_with_a_reason(fmu_path):
    messages = []

    def logger(*args):
        messages.append(args[-1].decode() if isinstance(args[-1], bytes) else str(args[-1]))

    with pytest.raises(Exception):
        simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", stop_time=10.0,
                     start_values={"sensitivities": True}, logger=logger, debug_logging=False)
    text = "\n".join(messages)
    assert "sensitivities" in text and "co-simulation only" in text, text


def test_end_at_apogee_terminates_model_exchange_at_the_apogee(fmu_path):
    me, log = fly_model_exchange(fmu_path, {"end_at_apogee": True})
    cs = co_simulation("paper", fmu_path)
    last = me[-1]
    assert abs(last["time"] - cs["t_apogee"]) < T_APOGEE_TOL_S
    assert abs(last["h"] - cs["h_max"]) < H_MAX_TOL_M
    assert not any(m.startswith("ground impact") for m in log)


def test_after_impact_rest_runs_to_the_stop_time_at_rest(fmu_path):
    me, log = fly_model_exchange(fmu_path, {"after_impact": 2}, )
    assert me[-1]["time"] == 2000.0
    assert bool(me[-1]["landed"]) and me[-1]["h"] == 0.0
    assert "rests there" in [m for m in log if m.startswith("ground impact")][0]
