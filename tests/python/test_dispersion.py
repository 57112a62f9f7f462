"""Dispersion campaigns from outside the Rust code.

* Samples of an `apogee dispersion` campaign re-flown by the independent scipy reference
  (rocket_harness.reference): apogee within 0.05 m, impact range within 0.5 m.
* examples/dispersion_dask.py on a 2-worker LocalCluster, through fmpy, flying the CLI's own
  CSV: the same columns, and sample by sample the same h_max to 1e-6 m (and the other
  results to the same precision), with the failing samples failing for the same reason.
"""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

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
        r_impact = traj.state(traj.t_impact)[0]
        assert abs(float(row["h_max"]) - traj.h_max) < APOGEE_TOL_M, (row, traj.h_max)
        assert abs(float(row["r_impact"]) - r_impact) < IMPACT_RANGE_TOL_M, (row, r_impact)
        assert abs(float(row["t_impact"]) - traj.t_impact) < 1e-3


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
        for key in ("t_apogee", "r_impact", "t_impact", "g_load_max", "q_max"):
            assert float(a[key]) == pytest.approx(float(b[key]), rel=1e-9, abs=1e-9), key
