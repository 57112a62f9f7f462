"""Dispersion campaigns from outside the Rust code.

* Samples of an `apogee dispersion` campaign re-flown by the independent scipy reference
  (rocket_harness.reference): apogee within 0.05 m, impact range and the apogee's point
  within 0.5 m, impact speed within 0.1 %.
* The JSON's landing zones (`landing`, `apogee_point`: mean point, 1/2/3 sigma ellipses,
  R50/R90/R95) recomputed from the CSV with numpy (np.cov, np.linalg.eigh, the
  pseudo-inverse for the Mahalanobis distances, np.percentile).
* The maps of a campaign at a site: landing.geojson and landing.kml parsed (json,
  xml.etree), every landing point taken back to metres east and north of the pad through
  Earth-centred WGS84 coordinates (not the CLI's tangent plane) and compared with the CSV.
* examples/dispersion_dask.py on a 2-worker LocalCluster, through fmpy, flying the CLI's own
  CSV: the same columns, and sample by sample the same h_max to 1e-6 m (and the other
  results to the same precision), with the failing samples failing for the same reason.
"""

from __future__ import annotations

import csv
import json
import math
import subprocess
import xml.etree.ElementTree as ET
import sys
from pathlib import Path

import numpy as np
import pytest

from rocket_harness import reference as ref
from rocket_harness.paths import REPO

APOGEE_TOL_M = 0.05
IMPACT_RANGE_TOL_M = 0.5
APOGEE_BIN = REPO / "target" / "release" / "apogee"
EXAMPLE = REPO / "examples" / "dispersion_dask.py"


def read(path: Path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return list(rows[0].keys()) if rows else [], rows


@pytest.fixture(scope="module")
def campaign(tmp_path_factory, fmu_path):
    """A CLI campaign with some samples the FMU refuses (m_fuel at or above m0)."""
    if not APOGEE_BIN.is_file():
        pytest.fail(f"{APOGEE_BIN} not found: build it with cargo build --release", pytrace=False)
    out = tmp_path_factory.mktemp("dispersion")
    subprocess.run([str(APOGEE_BIN), "--fmu", fmu_path, "dispersion", "--quiet",
                    "--samples", "300", "--seed", "5", "--sigma", "CD=0.012",
                    "--sigma", "Isp=2", "--sigma", "gamma0=0.002",
                    "--uniform", "m_fuel=10.0,35.0", "--out", str(out)],
                   check=True, capture_output=True, timeout=300)
    return out / "dispersion.csv"


def test_samples_flown_again_by_the_reference(campaign):
    header, rows = read(campaign)
    flown = [r for r in rows if not r["error"]]
    assert len(flown) > 200
    for row in flown[:: len(flown) // 6][:6]:
        # The FMU's default thrust is Table 1's neutral a0 in newtons, whatever m_fuel and
        # Isp are dispersed to (the reference derives a0 from them unless it is given).
        rocket = ref.Rocket(CD=float(row["CD"]), Isp=float(row["Isp"]),
                            gamma0=float(row["gamma0"]), m_fuel=float(row["m_fuel"]),
                            a0=ref.Rocket().a0_value)
        traj = ref.simulate(rocket, t_end=2000.0)
        # The reference's downrange (signed: gamma0 above 90 deg flies back over the pad);
        # r_impact is the distance from the pad.
        downrange = traj.state(traj.t_impact)[0]
        assert abs(float(row["h_max"]) - traj.h_max) < APOGEE_TOL_M, (row, traj.h_max)
        assert abs(float(row["r_impact"]) - abs(downrange)) < IMPACT_RANGE_TOL_M, (row, downrange)
        assert abs(float(row["t_impact"]) - traj.t_impact) < 1e-3
        # Calm air at azimuth 0: the flight stays in the north-up plane, so the landing and
        # the apogee's point are on the north axis.
        assert float(row["east"]) == 0.0
        assert abs(float(row["north"]) - downrange) < IMPACT_RANGE_TOL_M, (row, downrange)
        r_apogee = traj.state(traj.t_apogee)[0]
        assert float(row["apogee_east"]) == 0.0
        assert abs(float(row["apogee_north"]) - r_apogee) < IMPACT_RANGE_TOL_M, (row, r_apogee)
        v_impact = traj.outputs(traj.t_impact)["V"]
        assert float(row["v_impact"]) == pytest.approx(v_impact, rel=1e-3), (row, v_impact)


def test_the_dask_example_flies_the_same_campaign(campaign, fmu_path, tmp_path):
    out = tmp_path / "dask.csv"
    done = subprocess.run([sys.executable, str(EXAMPLE), str(campaign), "--out", str(out),
                           "--workers", "2", "--fmu", fmu_path, "--batch", "50"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    header_cli, cli = read(campaign)
    header_dask, dask = read(out)
    assert header_dask == header_cli
    assert [r["sample"] for r in dask] == [r["sample"] for r in cli]
    for a, b in zip(cli, dask):
        assert bool(a["error"]) == bool(b["error"]), (a, b)
        if a["error"]:
            assert "m_fuel" in b["error"] and "m0" in b["error"], b["error"]
            continue
        for key in ("CD", "Isp", "gamma0", "m_fuel"):
            assert float(a[key]) == float(b[key])
        assert abs(float(a["h_max"]) - float(b["h_max"])) < 1e-6, (a, b)
        for key in ("t_apogee", "r_impact", "t_impact", "g_load_max", "q_max", "east",
                    "north", "v_impact", "apogee_east", "apogee_north"):
            assert float(a[key]) == pytest.approx(float(b[key]), rel=1e-9, abs=1e-9), key


def zone_of(points: np.ndarray) -> dict:
    """The landing zone of (east, north) points with numpy, from the definitions."""
    mean = points.mean(axis=0)
    cov = np.cov(points, rowvar=False)  # divided by n - 1
    lam, vec = np.linalg.eigh(cov)  # ascending
    major = vec[:, 1]
    bearing = math.degrees(math.atan2(major[0], major[1])) % 180.0
    d = points - mean
    m2 = np.einsum("ij,jk,ik->i", d, np.linalg.pinv(cov, rcond=1e-12), d)
    r = np.hypot(d[:, 0], d[:, 1])
    return {
        "mean": mean, "lam": lam, "bearing": bearing, "m2": m2,
        "r": {k: float(np.percentile(r, p)) for k, p in (("r50_m", 50), ("r90_m", 90),
                                                          ("r95_m", 95))},
    }


def check_zone(j: dict, points: np.ndarray) -> None:
    z = zone_of(points)
    n = len(points)
    assert j["count"] == n
    assert j["mean_east"] == pytest.approx(z["mean"][0], rel=1e-9, abs=1e-9)
    assert j["mean_north"] == pytest.approx(z["mean"][1], rel=1e-9, abs=1e-9)
    scale = math.sqrt(max(z["lam"][1], 0.0))
    for k, e in enumerate(j["ellipses"], start=1):
        assert e["sigma"] == k
        assert e["semi_major_m"] == pytest.approx(k * scale, rel=1e-7)
        assert e["semi_minor_m"] == pytest.approx(k * math.sqrt(max(z["lam"][0], 0.0)),
                                                  abs=1e-6 * k * scale)
        diff = abs(e["bearing_deg"] - z["bearing"])
        assert min(diff, 180.0 - diff) < 1e-6, (e, z["bearing"])
        inside = int(np.count_nonzero(z["m2"] <= k * k))
        assert abs(e["inside"] * n - inside) <= 1, (e, inside)
    for key, value in z["r"].items():
        assert j[key] == pytest.approx(value, rel=1e-9), key


def test_the_landing_zones_are_those_of_the_csv(campaign):
    _, rows = read(campaign)
    j = json.loads((campaign.parent / "dispersion.json").read_text())
    flown = [r for r in rows if not r["error"]]
    for key, (e, n) in (("landing", ("east", "north")),
                        ("apogee_point", ("apogee_east", "apogee_north"))):
        pts = np.array([[float(r[e]), float(r[n])] for r in flown])
        check_zone(j[key], pts)


def test_numpy_agrees_on_a_rotated_cloud():
    """The same numpy route checked once on a cloud with two real axes: a planar FMU's
    campaign has a zero minor axis, so check_zone is exercised here on a case where the
    Mahalanobis distances use the full inverse (and the CLI's own zone is not involved)."""
    rng = np.random.default_rng(7)
    b = math.radians(35.0)
    xy = rng.standard_normal((100_000, 2)) * [80.0, 20.0]
    pts = np.column_stack([xy[:, 0] * math.sin(b) + xy[:, 1] * math.cos(b),
                           xy[:, 0] * math.cos(b) - xy[:, 1] * math.sin(b)])
    z = zone_of(pts)
    assert z["bearing"] == pytest.approx(35.0, abs=0.5)
    for k, share in ((1, 0.393), (2, 0.865), (3, 0.989)):
        assert np.mean(z["m2"] <= k * k) == pytest.approx(share, abs=0.005)


WGS84_A = 6378137.0
WGS84_F = 1 / 298.257223563


def enu(lat0: float, lon0: float, lat: float, lon: float) -> tuple[float, float]:
    """(east, north) of (lat, lon) from the pad (lat0, lon0), m: both points in Earth-centred
    WGS84 coordinates, their difference turned into the pad's east, north, up frame."""
    e2 = WGS84_F * (2 - WGS84_F)

    def ecef(la, lo):
        p, l = math.radians(la), math.radians(lo)
        n = WGS84_A / math.sqrt(1 - e2 * math.sin(p) ** 2)
        return np.array([n * math.cos(p) * math.cos(l), n * math.cos(p) * math.sin(l),
                         n * (1 - e2) * math.sin(p)])

    d = ecef(lat, lon) - ecef(lat0, lon0)
    p, l = math.radians(lat0), math.radians(lon0)
    east = -math.sin(l) * d[0] + math.cos(l) * d[1]
    north = (-math.sin(p) * math.cos(l) * d[0] - math.sin(p) * math.sin(l) * d[1]
             + math.cos(p) * d[2])
    return east, north


def test_the_maps_of_a_site(tmp_path, fmu_path):
    lat0, lon0 = -31.25, 136.5
    vehicle = tmp_path / "site.toml"
    vehicle.write_text(f"[site]\nlatitude = {lat0}\nlongitude = {lon0}\n")
    out = tmp_path / "out"
    subprocess.run([str(APOGEE_BIN), "--fmu", fmu_path, "dispersion", "--quiet",
                    "--vehicle", str(vehicle), "--samples", "200", "--seed", "9",
                    "--sigma", "CD=0.012", "--sigma", "gamma0=0.01", "--out", str(out)],
                   check=True, capture_output=True, timeout=300)
    _, rows = read(out / "dispersion.csv")
    j = json.loads((out / "dispersion.json").read_text())
    g = json.loads((out / "landing.geojson").read_text())
    assert g["type"] == "FeatureCollection"
    kinds = [f["properties"]["kind"] for f in g["features"]]
    assert kinds.count("landing") == len(rows) == 200
    assert kinds.count("ellipse") == 3
    assert {"pad", "nominal landing", "mean landing point"} <= set(kinds)
    landing = [f for f in g["features"] if f["properties"]["kind"] == "landing"]
    for f, row in zip(landing, rows):
        lon, lat = f["geometry"]["coordinates"]
        e, n = enu(lat0, lon0, lat, lon)
        want_e, want_n = float(row["east"]), float(row["north"])
        d = math.hypot(want_e, want_n)
        # The tangent plane is first order in the distance from the pad.
        tol = 1e-3 + 3 * d * d / 6.37e6
        assert abs(e - want_e) < tol and abs(n - want_n) < tol, (row, e, n)
    for f in g["features"]:
        if f["geometry"]["type"] == "Polygon":
            ring = f["geometry"]["coordinates"][0]
            assert ring[0] == ring[-1] and len(ring) >= 4
            # The ring's points are on the ellipse: back in metres, their Mahalanobis
            # distance from the mean is the ellipse's sigma (to the tangent plane's order).
            sigma = f["properties"]["sigma"]
            e = j["landing"]["ellipses"][sigma - 1]
            a = e["semi_major_m"]
            b = math.radians(e["bearing_deg"])
            for lon, lat in ring:
                pe, pn = enu(lat0, lon0, lat, lon)
                de, dn = pe - j["landing"]["mean_east"], pn - j["landing"]["mean_north"]
                along = de * math.sin(b) + dn * math.cos(b)
                assert abs(along) <= a * (1 + 1e-3) + 1e-2
    root = ET.parse(out / "landing.kml").getroot()
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    assert root.tag == "{http://www.opengis.net/kml/2.2}kml"
    assert len(root.findall(".//k:Placemark", ns)) == 200 + 3 + 3
    rings = root.findall(".//k:Polygon//k:LinearRing/k:coordinates", ns)
    assert len(rings) == 3
    for r in rings:
        pts = r.text.split()
        assert pts[0] == pts[-1]
    names = [p.findtext("k:name", namespaces=ns) for p in root.findall(".//k:Placemark", ns)]
    assert "pad" in names and "nominal landing" in names
    pad = [p for p in root.findall(".//k:Placemark", ns) if p.findtext("k:name", namespaces=ns) == "pad"][0]
    lon, lat, _ = map(float, pad.find(".//k:coordinates", ns).text.split(","))
    assert (lon, lat) == pytest.approx((lon0, lat0), abs=1e-9)
