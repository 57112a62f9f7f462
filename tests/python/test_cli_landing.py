"""`apogee simulate --json` on the recovery example (examples/vehicles/kestrel-recovery.toml)
against the same vehicle flown here through fmpy (issue 18, "The CLI").

The test reads the example's files itself (the TOML with tomllib, the .eng motor, the
CD(Mach) and wind CSVs) and sets the FMU parameters by name as docs/vehicles.md says the file
maps onto them: the motor's table with (0, 0) prepended, m0 = dry mass + the motor's total,
Isp = impulse / (propellant g0), the wind's altitudes less the site elevation, directions and
the azimuth in radians, each ``[[recovery]]`` table as device k. It does not use the host's
code. Asserted: the landing point, ``v_impact``, the drift from the apogee's point and each
deployment (time, height above the pad, speed) equal fmpy's flight of the FMU (its outputs
and its own log lines of the deployments) to rounding.

The binary is ``target/release/apogee`` of the repository this file is in (``cargo build
--release``); the FMU is ``$ROCKET_FMU`` or that repository's target/fmu/Rocket3DOF.fmu.
"""

from __future__ import annotations

import csv
import json
import math
import re
import subprocess
import tomllib
from pathlib import Path

import pytest

from rocket_harness.fmu import RocketFMU

REPO = Path(__file__).resolve().parents[2]
APOGEE_BIN = REPO / "target" / "release" / "apogee"
EXAMPLES = REPO / "examples" / "vehicles"
EXAMPLE = EXAMPLES / "kestrel-recovery.toml"

# The host computes m0, Isp and the table from the same numbers in another order: the
# flights agree to rounding, far below the landing's 0.5 m of issue 18.
LANDING_TOL_M = 1e-6
DEPLOY_LINE = re.compile(
    r"recovery device (\d+) deploys at t = (\S+) s at h = (\S+) m, (\S+) m/s")


def eng_motor(path: Path):
    """(propellant kg, total kg, [(t, F)] from (0, 0)) of a RASP .eng file."""
    lines = [l.strip() for l in path.read_text().splitlines()]
    lines = [l for l in lines if l and not l.startswith(";")]
    header = lines[0].split()
    points = [(0.0, 0.0)] + [tuple(map(float, l.split()[:2])) for l in lines[1:]]
    return float(header[4]), float(header[5]), points


def csv_rows(path: Path):
    with open(path) as f:
        rows = [r for r in csv.reader(l for l in f if l.strip() and not l.startswith("#"))]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def start_values(model: RocketFMU) -> dict:
    v = tomllib.loads(EXAMPLE.read_text())
    sv = {"end_at_apogee": False}
    sv.update(v["parameters"])
    prop, total, points = eng_motor(EXAMPLES / v["motor"]["eng"])
    impulse = sum(0.5 * (a[1] + b[1]) * (b[0] - a[0]) for a, b in zip(points, points[1:]))
    sv.update({"m0": v["dry_mass"] + total, "m_fuel": prop,
               "Isp": impulse / (prop * model.start("g0")), "t_burn": points[-1][0],
               "thrust_model": "table", "table_n": len(points)})
    for k, (t, f) in enumerate(points, 1):
        sv[f"table_t[{k}]"], sv[f"table_F[{k}]"] = t, f
    head, cd = csv_rows(EXAMPLES / v["drag"]["mach_csv"])
    assert head == ["mach", "cd"]
    sv.update({"drag_model": "mach_table", "cd_table_n": len(cd)})
    for k, (m, c) in enumerate(cd, 1):
        sv[f"cd_table_mach[{k}]"], sv[f"cd_table_cd[{k}]"] = m, c
    site = v["site"]
    sv.update({"h0": site["elevation"], "rail_length": site["rail_length"],
               "gamma0": math.radians(site["launch_angle_deg"]),
               "azimuth": math.radians(site["azimuth_deg"])})
    head, wind = csv_rows(EXAMPLES / v["wind"]["csv"])
    assert head == ["altitude", "speed", "from_deg"]
    assert all(a >= site["elevation"] for a, _, _ in wind), "no point below the pad"
    sv["wind_n"] = len(wind)
    for k, (a, s, d) in enumerate(wind, 1):
        sv[f"wind_h[{k}]"] = a - site["elevation"]
        sv[f"wind_speed[{k}]"], sv[f"wind_from[{k}]"] = s, math.radians(d)
    chutes = v["recovery"]
    sv["chute_n"] = len(chutes)
    for k, c in enumerate(chutes, 1):
        sv[f"chute_cds[{k}]"] = c["cds"]
        sv[f"chute_trigger[{k}]"] = c["trigger"]
        if "altitude" in c:
            sv[f"chute_altitude[{k}]"] = c["altitude"]
        sv[f"chute_delay[{k}]"] = c.get("delay", 0.0)
        sv[f"chute_fill[{k}]"] = c.get("fill_time", 0.0)
    return sv, [c["name"] for c in chutes]


@pytest.fixture(scope="module")
def cli(fmu_path, tmp_path_factory):
    if not APOGEE_BIN.is_file():
        pytest.fail(f"{APOGEE_BIN} not found: cargo build --release", pytrace=False)
    out = tmp_path_factory.mktemp("cli_landing") / "landing.json"
    subprocess.run([str(APOGEE_BIN), "--fmu", fmu_path, "simulate", "--vehicle", str(EXAMPLE),
                    "--json", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def fmpy_flight(fmu_path):
    with RocketFMU(fmu_path) as model:
        sv, names = start_values(model)
        with model.instance(logging_on=True) as inst:
            inst.fmu.setDebugLogging(True, ["logEvents"])
            inst.initialize(sv)
            assert not inst.step_to(1e4), "no landing by 1e4 s"
            out = inst.get_many(["east", "north", "v_impact", "t_impact", "apogee_east",
                                 "apogee_north", "t_apogee", "chutes_deployed"]
                                + [f"t_deploy[{k}]" for k in range(1, len(names) + 1)])
            logged = {}
            for r in inst.log():
                m = DEPLOY_LINE.search(r.message)
                if m:
                    logged[int(m[1])] = tuple(float(x) for x in m.groups()[1:])
    return out, names, logged


def test_the_landing_is_the_fmus(cli, fmpy_flight):
    out, _, _ = fmpy_flight
    assert cli["landing_east_m"] == pytest.approx(out["east"], abs=LANDING_TOL_M)
    assert cli["landing_north_m"] == pytest.approx(out["north"], abs=LANDING_TOL_M)
    assert cli["landing_range_m"] == pytest.approx(math.hypot(out["east"], out["north"]),
                                                   abs=LANDING_TOL_M)
    assert cli["v_impact_ms"] == pytest.approx(out["v_impact"], rel=1e-9)
    assert cli["t_impact_s"] == pytest.approx(out["t_impact"], abs=1e-9)
    drift = math.hypot(out["east"] - out["apogee_east"], out["north"] - out["apogee_north"])
    assert cli["drift_m"] == pytest.approx(drift, abs=LANDING_TOL_M)
    # The example's wind from the south-west to west carries it well off the pad.
    assert cli["landing_range_m"] > 100.0 and drift > 100.0


def test_each_deployment_is_the_fmus(cli, fmpy_flight):
    out, names, logged = fmpy_flight
    assert out["chutes_deployed"] == len(names) == 2
    deps = sorted(cli["deployments"], key=lambda d: d["device"])
    assert [d["name"] for d in deps] == names == ["drogue", "main"]
    assert [d["t_s"] for d in cli["deployments"]] == sorted(d["t_s"] for d in deps)
    for k, d in enumerate(deps, 1):
        t, h, speed = logged[k]
        assert t == out[f"t_deploy[{k}]"]
        assert d["t_s"] == pytest.approx(t, abs=1e-9)
        assert d["altitude_m"] == pytest.approx(h, abs=1e-6)
        assert d["speed_ms"] == pytest.approx(speed, rel=1e-9)
    # The drogue 1 s after the apogee, the main crossing 300 m above the pad.
    assert deps[0]["t_s"] == pytest.approx(out["t_apogee"] + 1.0, abs=1e-9)
    assert deps[1]["altitude_m"] == pytest.approx(300.0, abs=1e-6)
