"""Test and benchmark harness of the Rocket3DOF FMU (tests/python, scripts/bench.py).

Modules (import the one you need; this file imports none of them, so that importing
``rocket_harness.reference`` loads nothing of the FMU side):

* ``paths``: where the repository and the FMU under test are (``$ROCKET_FMU``).
* ``fmu``: the FMU through fmpy: read and extracted once, instances with name-based typed
  get/set, initialization, stepping with fmi2Discard handling, a log per instance and the
  FMU-state snapshot an optimizer restores for every candidate.
* ``capi``: the FMU's shared library bound with ctypes alone, every FMI 2.0 function with
  its C signature (no fmpy in between).
* ``reference``: an independent scipy DOP853 integration of the model, written from the
  specification; it imports neither the FMU nor the modules above.
* ``reference3d``: the same in three dimensions, with a wind that has a direction and
  parachutes (issue 18); numpy, scipy and ``reference`` only.
* ``jsbsim_rocket``: the rocket as a JSBSim model (tests/python/jsbsim/), its own scipy
  reference, and the FMU flown through fmpy's ``simulate_fmu`` for the comparison.
* ``jsbsim_fig6``: the paper's Fig. 6 redone, FMU against JSBSim.

Installed in editable mode by ``scripts/setup-tests`` (``pip install -e tests/python``).
"""
