"""Where things are: the repository this package lives in, and the FMU under test.

The package is installed in editable mode (scripts/setup-tests), so ``__file__`` is inside
the repository: tests/python/rocket_harness/paths.py.
"""

from __future__ import annotations

import os
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]  # tests/python
REPO = TESTS.parents[1]
JSBSIM_MODEL = TESTS / "jsbsim"  # the JSBSim model files (aircraft, engine, planet)
FMU_RELATIVE = Path("target") / "fmu" / "Rocket3DOF.fmu"  # where `cargo build` packages it
FMU3_NAME = "Rocket3DOF-fmi3.fmu"  # the FMI 3.0 archive, beside the FMI 2.0 one


def fmu_path(repo: Path = REPO) -> Path:
    """The FMU under test: ``$ROCKET_FMU`` if set, else ``<repo>/target/fmu/Rocket3DOF.fmu``.

    Not checked for existence: see ``require_fmu``.
    """
    env = os.environ.get("ROCKET_FMU")
    return Path(env).expanduser().resolve() if env else repo / FMU_RELATIVE


def require_fmu(repo: Path = REPO) -> Path:
    """``fmu_path(repo)``, or FileNotFoundError saying where it was looked for and how to build it."""
    path = fmu_path(repo)
    if not path.is_file():
        source = "ROCKET_FMU" if os.environ.get("ROCKET_FMU") else "the default location"
        raise FileNotFoundError(
            f"FMU not found at {path} (from {source}). Build it with `cargo build --release` "
            f"(it packages target/fmu/Rocket3DOF.fmu) or set ROCKET_FMU=/path/to/Rocket3DOF.fmu.")
    return path


def fmu3_path(repo: Path = REPO) -> Path:
    """The FMI 3.0 FMU under test: ``$ROCKET_FMU3`` if set, else ``Rocket3DOF-fmi3.fmu`` beside
    ``fmu_path(repo)`` (``cargo build`` writes both archives into target/fmu/).

    Not checked for existence: see ``require_fmu3``.
    """
    env = os.environ.get("ROCKET_FMU3")
    return Path(env).expanduser().resolve() if env else fmu_path(repo).with_name(FMU3_NAME)


def require_fmu3(repo: Path = REPO) -> Path:
    """``fmu3_path(repo)``, or FileNotFoundError saying where it was looked for."""
    path = fmu3_path(repo)
    if not path.is_file():
        raise FileNotFoundError(
            f"FMI 3.0 FMU not found at {path}. Build it with `cargo build --release` (it packages "
            f"target/fmu/{FMU3_NAME}) or set ROCKET_FMU3=/path/to/{FMU3_NAME}.")
    return path


def fmi_sim() -> str:
    """The second FMI host's binary: ``$FMI_SIM``, else ``fmi-sim`` on PATH, else
    ``<repo>/.tools/bin/fmi-sim`` (where scripts/setup-tests installs it). Missing: a test
    failure, not a skip (CI installs it)."""
    import shutil

    import pytest

    for candidate in (os.environ.get("FMI_SIM"), shutil.which("fmi-sim"),
                      REPO / ".tools" / "bin" / "fmi-sim"):
        if candidate and Path(candidate).is_file():
            return str(candidate)
    pytest.fail("fmi-sim not found: run scripts/setup-tests (cargo install fmi-sim --root .tools)")
