"""The FMU's shared library through ctypes alone: every FMI 2.0 function (common,
co-simulation and model exchange) with its C signature.

No fmpy in between: ``load(path)`` opens binaries/linux64/Rocket3DOF.so (the path is
``fmu.RocketFMU.library``, or ``library_path`` of an extracted FMU) with ``ctypes.CDLL`` and
gives each exported function its argument and result types from fmi2Functions.h. Used by
tests/python/test_conformance.py (the whole C ABI) and scripts/bench.py (four calls per
flight with prebuilt arrays, to time the library without fmpy's wrappers).

The same path opened by fmpy and here is the same loaded library (the dynamic loader keeps
one copy per path), so an instance made by fmpy can be driven through these functions.
"""

from __future__ import annotations

import ctypes
import functools
import os
from ctypes import CFUNCTYPE, POINTER, c_char, c_char_p, c_double, c_int, c_size_t, c_uint, c_void_p

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED_KIND = 0, 1, 2, 3
# fmi2Type
MODEL_EXCHANGE, CO_SIMULATION = 0, 1

# fmi2CallbackLogger(componentEnvironment, instanceName, status, category, message, ...).
# ctypes cannot take the variadic arguments; the FMU logs with the format "%s" and the text
# as the one argument after it, which on x86-64 arrives as the sixth parameter.
LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_char_p)


class Callbacks(ctypes.Structure):
    """fmi2CallbackFunctions (allocateMemory and freeMemory may be NULL for this FMU)."""

    _fields_ = [("logger", LOGGER), ("allocateMemory", c_void_p), ("freeMemory", c_void_p),
                ("stepFinished", c_void_p), ("componentEnvironment", c_void_p)]


class EventInfo(ctypes.Structure):
    """fmi2EventInfo."""

    _fields_ = [("newDiscreteStatesNeeded", c_int), ("terminateSimulation", c_int),
                ("nominalsOfContinuousStatesChanged", c_int),
                ("valuesOfContinuousStatesChanged", c_int), ("nextEventTimeDefined", c_int),
                ("nextEventTime", c_double)]


P = c_void_p
VRS = POINTER(c_uint)
REALS = POINTER(c_double)
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2Instantiate": (P, [c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks), c_int, c_int]),
    "fmi2FreeInstance": (None, [P]),
    "fmi2SetDebugLogging": (c_int, [P, c_int, c_size_t, POINTER(c_char_p)]),
    "fmi2SetupExperiment": (c_int, [P, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [P]),
    "fmi2ExitInitializationMode": (c_int, [P]),
    "fmi2Terminate": (c_int, [P]),
    "fmi2Reset": (c_int, [P]),
    "fmi2GetReal": (c_int, [P, VRS, c_size_t, POINTER(c_double)]),
    "fmi2GetInteger": (c_int, [P, VRS, c_size_t, POINTER(c_int)]),
    "fmi2GetBoolean": (c_int, [P, VRS, c_size_t, POINTER(c_int)]),
    "fmi2GetString": (c_int, [P, VRS, c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (c_int, [P, VRS, c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [P, VRS, c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [P, VRS, c_size_t, POINTER(c_int)]),
    "fmi2SetString": (c_int, [P, VRS, c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (c_int, [P, POINTER(P)]),
    "fmi2SetFMUstate": (c_int, [P, P]),
    "fmi2FreeFMUstate": (c_int, [P, POINTER(P)]),
    "fmi2SerializedFMUstateSize": (c_int, [P, P, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [P, P, POINTER(c_char), c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [P, POINTER(c_char), c_size_t, POINTER(P)]),
    "fmi2GetDirectionalDerivative": (c_int, [P, VRS, c_size_t, VRS, c_size_t, POINTER(c_double), POINTER(c_double)]),
    "fmi2SetRealInputDerivatives": (c_int, [P, VRS, c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (c_int, [P, VRS, c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2DoStep": (c_int, [P, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [P]),
    "fmi2GetStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [P, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (c_int, [P, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (c_int, [P, c_int, POINTER(c_char_p)]),
    # Model exchange
    "fmi2EnterEventMode": (c_int, [P]),
    "fmi2NewDiscreteStates": (c_int, [P, POINTER(EventInfo)]),
    "fmi2EnterContinuousTimeMode": (c_int, [P]),
    "fmi2CompletedIntegratorStep": (c_int, [P, c_int, POINTER(c_int), POINTER(c_int)]),
    "fmi2SetTime": (c_int, [P, c_double]),
    "fmi2SetContinuousStates": (c_int, [P, REALS, c_size_t]),
    "fmi2GetDerivatives": (c_int, [P, REALS, c_size_t]),
    "fmi2GetEventIndicators": (c_int, [P, REALS, c_size_t]),
    "fmi2GetContinuousStates": (c_int, [P, REALS, c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (c_int, [P, REALS, c_size_t]),
}


def library_path(unzipdir: str | os.PathLike, model_identifier: str) -> str:
    """The linux64 shared library of an extracted FMU."""
    return os.path.join(unzipdir, "binaries", "linux64", model_identifier + ".so")


@functools.lru_cache(maxsize=None)
def load(path: str) -> ctypes.CDLL:
    """The library at ``path`` with every function of SIGNATURES typed (once per path).

    Every function must be exported: a missing one raises AttributeError.
    """
    dll = ctypes.CDLL(str(path))
    for name, (restype, argtypes) in SIGNATURES.items():
        f = getattr(dll, name)
        f.restype, f.argtypes = restype, argtypes
    return dll


def uints(values) -> ctypes.Array:
    return (c_uint * len(values))(*values)


def doubles(values) -> ctypes.Array:
    return (c_double * len(values))(*values)


def ints(values) -> ctypes.Array:
    return (c_int * len(values))(*values)


def buf(b: bytes) -> ctypes.Array:
    """A char array holding exactly the bytes ``b`` (no terminating NUL)."""
    return ctypes.create_string_buffer(b, len(b))
