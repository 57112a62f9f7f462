"""Shared pytest fixtures for the Python tests of the Rocket3DOF FMU.

The FMU under test is ``$ROCKET_FMU`` if set, else
``<repo>/target/fmu/Rocket3DOF.fmu`` (built by ``cargo build``).  A missing
FMU is a test *failure*, not a skip: in CI a skipped harness would hide a
broken build.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
DEFAULT_FMU = REPO / "target" / "fmu" / "Rocket3DOF.fmu"

# Make `import reference` work however pytest is invoked.
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))


def _fmu_path() -> Path:
    env = os.environ.get("ROCKET_FMU")
    return Path(env).expanduser().resolve() if env else DEFAULT_FMU


@pytest.fixture(scope="session")
def fmu_path() -> str:
    """Path of the FMU under test (str, as fmpy wants); fails if it does not exist."""
    path = _fmu_path()
    if not path.is_file():
        source = "ROCKET_FMU" if os.environ.get("ROCKET_FMU") else "the default location"
        pytest.fail(
            f"FMU not found at {path} (from {source}). Build it with `cargo build --release` "
            f"(it packages target/fmu/Rocket3DOF.fmu) or set ROCKET_FMU=/path/to/Rocket3DOF.fmu.",
            pytrace=False,
        )
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    """fmpy ModelDescription of the FMU (read once per session)."""
    from fmpy import read_model_description

    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory) -> str:
    """The FMU extracted once per session into a temporary directory."""
    from fmpy import extract

    return str(extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("Rocket3DOF"))))


@pytest.fixture(scope="session")
def variables(model_description):
    """{variable name: fmpy ScalarVariable}."""
    return {v.name: v for v in model_description.modelVariables}
