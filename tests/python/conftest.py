"""Shared pytest fixtures for the Python tests of the Rocket3DOF FMU.

The FMU under test is ``$ROCKET_FMU`` if set, else ``<repo>/target/fmu/Rocket3DOF.fmu``
(built by ``cargo build``; see rocket_harness.paths). A missing FMU is a test *failure*,
not a skip: in CI a skipped harness would hide a broken build.

The harness itself is the package ``rocket_harness`` beside this file, installed into the
venv by ``scripts/setup-tests`` (``pip install -e tests/python``).
"""

from __future__ import annotations

import pytest

try:
    from rocket_harness.fmu import RocketFMU
    from rocket_harness.paths import require_fmu
except ImportError as e:  # pragma: no cover - the message is the point
    raise ImportError(f"{e}: the test harness package is not installed in this Python "
                      f"(run scripts/setup-tests, which does `pip install -e tests/python`)") from e


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """Path of the FMU under test (str, as fmpy wants); fails if it does not exist."""
    try:
        return str(require_fmu())
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


@pytest.fixture(scope="session")
def rocket_fmu(fmu_path, tmp_path_factory) -> RocketFMU:
    """The FMU read and extracted once per session (into a temporary directory)."""
    return RocketFMU(fmu_path, unzipdir=str(tmp_path_factory.mktemp("Rocket3DOF")))


@pytest.fixture(scope="session")
def model_description(rocket_fmu):
    """fmpy ModelDescription of the FMU."""
    return rocket_fmu.md


@pytest.fixture(scope="session")
def unzipdir(rocket_fmu) -> str:
    """The directory the FMU is extracted to."""
    return rocket_fmu.unzipdir


@pytest.fixture(scope="session")
def variables(rocket_fmu):
    """{variable name: fmpy ScalarVariable}."""
    return rocket_fmu.variables
