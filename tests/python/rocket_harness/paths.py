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
