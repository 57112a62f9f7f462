"""Conformance of the packaged library, called through ctypes (no fmpy wrapper in between).

The shared library of the packaged Rocket3DOF.fmu (binaries/linux64/Rocket3DOF.so, as a host
loads it) is driven directly:

* the conformance matrix: every exported FMI 2.0 function in every state of the
  co-simulation state machine that a synchronous slave reaches (instantiated,
  initialization mode, step complete, step failed, terminated, error), with valid and
  invalid arguments (NULL pointers, empty and large arrays, invalid value references,
  wrong types). The expected table is written here from the FMI 2.0.4 standard
  (section 4.2.4), independently of the FMU's own table. Calls the standard allows give
  their documented result; the others return fmi2Error with a logged reason and leave the
  state unchanged; the process survives all of it;
* the model-exchange state machine: every exported function in every state of the FMI 2.0
  model-exchange state machine (instantiated, initialization mode, event mode,
  continuous-time mode, terminated, error), against the table of FMI 2.0.4 section 3.2.3
  written here again; the co-simulation functions refused with a message that they belong
  to co-simulation; a flight to ground impact integrated here through the ME functions; a
  co-simulation state's bytes refused;
* the bad-value battery, iterated over the model description: every parameter and input
  set to NaN, +-inf, 0, -1, +-1e300, its bounds and just beyond them. Refused values are
  named in the message with their rule; accepted ones are flown to impact or 1,000 s and
  every output stays finite.

The Rust tests in fmu/tests run the same ideas (with fuzzing, threads and leak counting)
against the FMU crate itself; this file checks the artifact that is shipped.
"""

from __future__ import annotations

import ctypes
import math
from ctypes import byref, c_char_p, c_double, c_int, c_size_t, c_void_p
from typing import Dict, List, Optional, Tuple

import pytest

from rocket_harness import capi
from rocket_harness.capi import (CO_SIMULATION, DISCARD, DO_STEP_STATUS, ERROR, LAST_SUCCESSFUL_TIME,
                                 LOGGER, MODEL_EXCHANGE, OK, PENDING_STATUS, TERMINATED_KIND, Callbacks,
                                 EventInfo, buf, doubles, ints, uints)

# States of the FMI 2.0 co-simulation state machine reachable by a synchronous slave.
INST, INIT, STEP, FAIL, TERM, ERR = "Instantiated", "InitMode", "StepComplete", "StepFailed", "Terminated", "Error"
STATES = (INST, INIT, STEP, FAIL, TERM, ERR)
ALL = set(STATES)

# FMI 2.0.4, section 4.2.4, co-simulation: where each function may be called.
ALLOWED: Dict[str, set] = {
    "fmi2SetDebugLogging": ALL,
    "fmi2SetupExperiment": {INST},
    "fmi2EnterInitializationMode": {INST},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {STEP, FAIL},
    "fmi2Reset": ALL,
    "fmi2GetReal": ALL - {INST},
    "fmi2GetInteger": ALL - {INST},
    "fmi2GetBoolean": ALL - {INST},
    "fmi2GetString": ALL - {INST},
    "fmi2SetReal": {INST, INIT, STEP},
    "fmi2SetInteger": {INST, INIT, STEP},
    "fmi2SetBoolean": {INST, INIT, STEP},
    "fmi2SetString": {INST, INIT, STEP},
    "fmi2GetFMUstate": ALL,
    "fmi2SetFMUstate": ALL,
    "fmi2FreeFMUstate": ALL,
    "fmi2SerializedFMUstateSize": ALL,
    "fmi2SerializeFMUstate": ALL,
    "fmi2DeSerializeFMUstate": ALL,
    "fmi2GetDirectionalDerivative": ALL - {INST},
    "fmi2SetRealInputDerivatives": {INST, INIT, STEP},
    "fmi2GetRealOutputDerivatives": {STEP, FAIL, TERM, ERR},
    "fmi2DoStep": {STEP},
    "fmi2CancelStep": set(),  # stepInProgress only, which a synchronous slave never enters
    "fmi2GetStatus": {STEP, FAIL, TERM},
    "fmi2GetRealStatus": {STEP, FAIL, TERM},
    "fmi2GetIntegerStatus": {STEP, FAIL, TERM},
    "fmi2GetBooleanStatus": {STEP, FAIL, TERM},
    "fmi2GetStringStatus": {STEP, FAIL, TERM},
}

# ---------------------------------------------------------------------------
# Fixtures: the library and the model description
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def lib(rocket_fmu):
    """The extracted library, every FMI 2.0 function typed (AttributeError if one is not exported)."""
    return capi.load(rocket_fmu.library)


@pytest.fixture(scope="module")
def md(model_description):
    return model_description


class Host:
    """One instance with its own log, and the calls the tests need."""

    def __init__(self, lib, md, name: str = "conformance", logging_on: bool = False,
                 fmu_type: int = CO_SIMULATION):
        self.lib, self.md = lib, md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.vars = {v.name: v for v in md.modelVariables}
        self.log: List[Tuple[int, str, str]] = []

        def record(env, instance, status, category, fmt, message):
            assert fmt == b"%s", fmt
            self.log.append((status, (category or b"").decode(), (message or b"").decode()))

        self._logger = LOGGER(record)  # kept alive as long as the instance
        self._callbacks = Callbacks(self._logger, None, None, None, None)
        self.c = lib.fmi2Instantiate(name.encode(), fmu_type, md.guid.encode(), b"file:///tmp",
                                     byref(self._callbacks), 0, int(logging_on))
        assert self.c, f"fmi2Instantiate failed: {self.log}"

    def free(self):
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    def errors_since(self, n: int) -> List[str]:
        return [m for s, _, m in self.log[n:] if s == ERROR]

    # plain calls
    def setup(self, stop: Optional[float] = None) -> int:
        return self.lib.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, int(stop is not None), stop or 0.0)

    def enter(self) -> int:
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit(self) -> int:
        return self.lib.fmi2ExitInitializationMode(self.c)

    def initialize(self):
        assert (self.setup(), self.enter(), self.exit()) == (OK, OK, OK), self.log

    def step(self, t: float, h: float) -> int:
        return self.lib.fmi2DoStep(self.c, t, h, 1)

    def set(self, name: str, x) -> int:
        v = self.vars[name]
        vr = uints([v.valueReference])
        if v.type == "Real":
            return self.lib.fmi2SetReal(self.c, vr, 1, doubles([x]))
        if v.type == "Boolean":
            return self.lib.fmi2SetBoolean(self.c, vr, 1, ints([int(bool(x))]))
        return self.lib.fmi2SetInteger(self.c, vr, 1, ints([int(x)]))

    def get(self, name: str) -> float:
        v = self.vars[name]
        vr = uints([v.valueReference])
        if v.type == "Real":
            out = doubles([math.nan])
            assert self.lib.fmi2GetReal(self.c, vr, 1, out) == OK, self.log[-1:]
        else:
            out = ints([-99])
            getter = self.lib.fmi2GetBoolean if v.type == "Boolean" else self.lib.fmi2GetInteger
            assert getter(self.c, vr, 1, out) == OK, self.log[-1:]
        return out[0]

    def outputs(self) -> Dict[str, float]:
        return {v.name: self.get(v.name) for v in self.md.modelVariables if v.causality == "output"}

    def last_time(self) -> Tuple[int, float]:
        t = c_double(math.nan)
        return self.lib.fmi2GetRealStatus(self.c, LAST_SUCCESSFUL_TIME, byref(t)), t.value

    def get_state(self) -> c_void_p:
        p = c_void_p()
        assert self.lib.fmi2GetFMUstate(self.c, byref(p)) == OK
        return p

    def serialize(self, p: c_void_p) -> bytes:
        n = c_size_t()
        assert self.lib.fmi2SerializedFMUstateSize(self.c, p, byref(n)) == OK
        buf = ctypes.create_string_buffer(n.value)
        assert self.lib.fmi2SerializeFMUstate(self.c, p, buf, n.value) == OK
        return buf.raw

    def drive(self, state: str):
        """Into `state` by ordinary calls (Error: g0 = 1e-300 overflows the mass flow F/(g0 Isp))."""
        if state == INIT:
            assert (self.setup(), self.enter()) == (OK, OK)
        elif state == STEP:
            self.initialize()
            assert self.step(0.0, 1.0) == OK
        elif state == FAIL:
            assert self.set("end_at_apogee", 1) == OK
            self.initialize()
            assert self.step(0.0, 1000.0) == DISCARD
        elif state == TERM:
            self.drive(STEP)
            assert self.lib.fmi2Terminate(self.c) == OK
        elif state == ERR:
            assert self.set("g0", 1e-300) == OK
            self.initialize()
            n = len(self.log)
            assert self.step(0.0, 1.0) == ERROR
            assert any("step size" in m for m in self.errors_since(n)), self.log[n:]

    def probe(self) -> str:
        """The current state, by calls that change nothing (refused ones only log)."""
        lib, c = self.lib, self.c
        get = lib.fmi2GetReal(c, None, 0, None) == OK
        setv = lib.fmi2SetReal(c, None, 0, None) == OK
        status = self.last_time()[0] == OK
        table = {(False, True, False): INST, (True, True, False): INIT, (True, True, True): STEP,
                 (True, False, False): ERR}
        if (get, setv, status) in table:
            return table[(get, setv, status)]
        assert (get, setv, status) == (True, False, True)
        saved = self.get_state()
        failed = lib.fmi2Terminate(c) == OK
        assert lib.fmi2SetFMUstate(c, saved) == OK
        assert lib.fmi2FreeFMUstate(c, byref(saved)) == OK
        return FAIL if failed else TERM


# ---------------------------------------------------------------------------
# The matrix
# ---------------------------------------------------------------------------


class Ctx:
    def __init__(self, host: Host, state: str, pc: c_void_p, blob: bytes):
        self.h, self.state, self.pc, self.blob = host, state, pc, blob
        self.time = host.last_time()[1] if state == STEP else 0.0


FOREIGN = ctypes.create_string_buffer(4096)  # memory no instance made


def foreign() -> c_void_p:
    return c_void_p(ctypes.addressof(FOREIGN))


def real_vrs(x: Ctx) -> List[int]:
    return [v.valueReference for v in x.h.md.modelVariables if v.type == "Real"]


def get_reals(x: Ctx, vrs) -> int:
    out = doubles([math.nan] * len(vrs))
    s = x.h.lib.fmi2GetReal(x.h.c, uints(vrs), len(vrs), out)
    if s == OK:
        assert all(math.isfinite(v) for v in out), (x.state, list(out))
    return s


# (function, arguments, result where allowed: "ok" | "error" | "discard" | set of states with OK,
#  state after an OK call or None, the call)
CASES: List[Tuple[str, str, object, Optional[str], Callable[[Ctx], int]]] = [
    ("fmi2SetDebugLogging", "on, all categories", "ok", None, lambda x: x.h.lib.fmi2SetDebugLogging(x.h.c, 1, 0, None)),
    ("fmi2SetDebugLogging", "logEvents", "ok", None, lambda x: x.h.lib.fmi2SetDebugLogging(x.h.c, 1, 1, (c_char_p * 1)(b"logEvents"))),
    ("fmi2SetDebugLogging", "unknown category", "error", None, lambda x: x.h.lib.fmi2SetDebugLogging(x.h.c, 1, 1, (c_char_p * 1)(b"nope"))),
    ("fmi2SetDebugLogging", "categories NULL, n = 2", "error", None, lambda x: x.h.lib.fmi2SetDebugLogging(x.h.c, 1, 2, None)),
    ("fmi2SetupExperiment", "valid", "ok", None, lambda x: x.h.lib.fmi2SetupExperiment(x.h.c, 1, 1e-8, 0.0, 1, 100.0)),
    ("fmi2SetupExperiment", "tolerance NaN", "error", None, lambda x: x.h.lib.fmi2SetupExperiment(x.h.c, 1, math.nan, 0.0, 0, 0.0)),
    ("fmi2SetupExperiment", "stop before start", "error", None, lambda x: x.h.lib.fmi2SetupExperiment(x.h.c, 0, 0.0, 5.0, 1, 1.0)),
    ("fmi2EnterInitializationMode", "", "ok", INIT, lambda x: x.h.lib.fmi2EnterInitializationMode(x.h.c)),
    ("fmi2ExitInitializationMode", "", "ok", STEP, lambda x: x.h.lib.fmi2ExitInitializationMode(x.h.c)),
    ("fmi2Terminate", "", "ok", TERM, lambda x: x.h.lib.fmi2Terminate(x.h.c)),
    ("fmi2Reset", "", "ok", INST, lambda x: x.h.lib.fmi2Reset(x.h.c)),
    ("fmi2GetReal", "every Real variable", "ok", None, lambda x: get_reals(x, real_vrs(x))),
    ("fmi2GetReal", "100,000 values", "ok", None, lambda x: get_reals(x, (real_vrs(x) * 1000)[:100_000])),
    ("fmi2GetReal", "n = 0, NULL arrays", "ok", None, lambda x: x.h.lib.fmi2GetReal(x.h.c, None, 0, None)),
    ("fmi2GetReal", "vr NULL", "error", None, lambda x: x.h.lib.fmi2GetReal(x.h.c, None, 1, doubles([0.0]))),
    ("fmi2GetReal", "value NULL", "error", None, lambda x: x.h.lib.fmi2GetReal(x.h.c, uints([0]), 1, None)),
    ("fmi2GetReal", "vr 9999", "error", None, lambda x: get_reals(x, [9999])),
    ("fmi2GetReal", "a Boolean", "error", None, lambda x: get_reals(x, [x.h.vr["skin_friction"]])),
    ("fmi2GetInteger", "table_n, thrust_model", "ok", None, lambda x: x.h.lib.fmi2GetInteger(x.h.c, uints([x.h.vr["table_n"], x.h.vr["thrust_model"]]), 2, ints([0, 0]))),
    ("fmi2GetInteger", "a Real", "error", None, lambda x: x.h.lib.fmi2GetInteger(x.h.c, uints([0]), 1, ints([0]))),
    ("fmi2GetBoolean", "apogee_reached", "ok", None, lambda x: x.h.lib.fmi2GetBoolean(x.h.c, uints([x.h.vr["apogee_reached"]]), 1, ints([0]))),
    ("fmi2GetBoolean", "a Real", "error", None, lambda x: x.h.lib.fmi2GetBoolean(x.h.c, uints([0]), 1, ints([0]))),
    ("fmi2GetString", "n = 0", "ok", None, lambda x: x.h.lib.fmi2GetString(x.h.c, None, 0, None)),
    ("fmi2GetString", "vr 0", "error", None, lambda x: x.h.lib.fmi2GetString(x.h.c, uints([0]), 1, (c_char_p * 1)())),
    ("fmi2SetReal", "tunable CD", {INST, INIT, STEP}, None, lambda x: x.h.set("CD", 0.3)),
    ("fmi2SetReal", "input F_in", {INST, INIT, STEP}, None, lambda x: x.h.set("F_in", 10.0)),
    ("fmi2SetReal", "fixed m0", {INST, INIT}, None, lambda x: x.h.set("m0", 30.0)),
    ("fmi2SetReal", "output h", "error", None, lambda x: x.h.set("h", 1.0)),
    ("fmi2SetReal", "CD NaN", "error", None, lambda x: x.h.set("CD", math.nan)),
    ("fmi2SetReal", "10,000 values", {INST, INIT, STEP}, None, lambda x: x.h.lib.fmi2SetReal(x.h.c, uints([x.h.vr["CD"]] * 10_000), 10_000, doubles([0.25] * 10_000))),
    ("fmi2SetReal", "value NULL", "error", None, lambda x: x.h.lib.fmi2SetReal(x.h.c, uints([0]), 1, None)),
    ("fmi2SetReal", "a Boolean", "error", None, lambda x: x.h.lib.fmi2SetReal(x.h.c, uints([x.h.vr["skin_friction"]]), 1, doubles([1.0]))),
    ("fmi2SetInteger", "table_n = 3", {INST, INIT, STEP}, None, lambda x: x.h.set("table_n", 3)),
    ("fmi2SetInteger", "table_n = 65", "error", None, lambda x: x.h.set("table_n", 65)),
    ("fmi2SetInteger", "fixed thrust_model = 2", {INST, INIT}, None, lambda x: x.h.set("thrust_model", 2)),
    ("fmi2SetBoolean", "skin_friction", {INST, INIT, STEP}, None, lambda x: x.h.set("skin_friction", 1)),
    ("fmi2SetBoolean", "output apogee_reached", "error", None, lambda x: x.h.set("apogee_reached", 1)),
    ("fmi2SetString", "n = 0", {INST, INIT, STEP}, None, lambda x: x.h.lib.fmi2SetString(x.h.c, None, 0, None)),
    ("fmi2SetString", "vr 0", "error", None, lambda x: x.h.lib.fmi2SetString(x.h.c, uints([0]), 1, (c_char_p * 1)(b"x"))),
    ("fmi2GetFMUstate", "new", "ok", None, lambda x: x.h.lib.fmi2GetFMUstate(x.h.c, byref(c_void_p()))),
    ("fmi2GetFMUstate", "NULL", "error", None, lambda x: x.h.lib.fmi2GetFMUstate(x.h.c, None)),
    ("fmi2GetFMUstate", "foreign", "error", None, lambda x: x.h.lib.fmi2GetFMUstate(x.h.c, byref(foreign()))),
    ("fmi2SetFMUstate", "from StepComplete", "ok", STEP, lambda x: x.h.lib.fmi2SetFMUstate(x.h.c, x.pc)),
    ("fmi2SetFMUstate", "NULL", "error", None, lambda x: x.h.lib.fmi2SetFMUstate(x.h.c, None)),
    ("fmi2SetFMUstate", "foreign", "error", None, lambda x: x.h.lib.fmi2SetFMUstate(x.h.c, foreign())),
    ("fmi2FreeFMUstate", "own", "ok", None, lambda x: x.h.lib.fmi2FreeFMUstate(x.h.c, byref(x.pc))),
    ("fmi2FreeFMUstate", "foreign", "error", None, lambda x: x.h.lib.fmi2FreeFMUstate(x.h.c, byref(foreign()))),
    ("fmi2FreeFMUstate", "NULL", "error", None, lambda x: x.h.lib.fmi2FreeFMUstate(x.h.c, None)),
    ("fmi2SerializedFMUstateSize", "own", "ok", None, lambda x: x.h.lib.fmi2SerializedFMUstateSize(x.h.c, x.pc, byref(c_size_t()))),
    ("fmi2SerializedFMUstateSize", "size NULL", "error", None, lambda x: x.h.lib.fmi2SerializedFMUstateSize(x.h.c, x.pc, None)),
    ("fmi2SerializeFMUstate", "exact size", "ok", None, lambda x: x.h.lib.fmi2SerializeFMUstate(x.h.c, x.pc, ctypes.create_string_buffer(len(x.blob)), len(x.blob))),
    ("fmi2SerializeFMUstate", "one byte short", "error", None, lambda x: x.h.lib.fmi2SerializeFMUstate(x.h.c, x.pc, ctypes.create_string_buffer(len(x.blob)), len(x.blob) - 1)),
    ("fmi2DeSerializeFMUstate", "valid", "ok", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, buf(x.blob), len(x.blob), byref(c_void_p()))),
    ("fmi2DeSerializeFMUstate", "garbage", "error", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, buf(bytes(range(256)) * 2), 512, byref(c_void_p()))),
    ("fmi2DeSerializeFMUstate", "truncated", "error", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, buf(x.blob), len(x.blob) - 1, byref(c_void_p()))),
    ("fmi2DeSerializeFMUstate", "NULL bytes", "error", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, None, 100, byref(c_void_p()))),
    ("fmi2GetDirectionalDerivative", "not provided", "error", None, lambda x: x.h.lib.fmi2GetDirectionalDerivative(x.h.c, uints([0]), 1, uints([0]), 1, doubles([1.0]), doubles([0.0]))),
    ("fmi2SetRealInputDerivatives", "not provided", "error", None, lambda x: x.h.lib.fmi2SetRealInputDerivatives(x.h.c, uints([0]), 1, ints([1]), doubles([1.0]))),
    ("fmi2GetRealOutputDerivatives", "not provided", "error", None, lambda x: x.h.lib.fmi2GetRealOutputDerivatives(x.h.c, uints([0]), 1, ints([1]), doubles([0.0]))),
    ("fmi2DoStep", "0.1 s", "ok", None, lambda x: x.h.step(x.time, 0.1)),
    ("fmi2DoStep", "h < 0", "error", None, lambda x: x.h.step(x.time, -1.0)),
    ("fmi2DoStep", "h NaN", "error", None, lambda x: x.h.step(x.time, math.nan)),
    ("fmi2DoStep", "wrong time", "error", None, lambda x: x.h.step(x.time + 3.0, 0.1)),
    ("fmi2CancelStep", "", "error", None, lambda x: x.h.lib.fmi2CancelStep(x.h.c)),
    ("fmi2GetStatus", "fmi2DoStepStatus", "discard", None, lambda x: x.h.lib.fmi2GetStatus(x.h.c, DO_STEP_STATUS, byref(c_int()))),
    ("fmi2GetRealStatus", "fmi2LastSuccessfulTime", "ok", None, lambda x: x.h.last_time()[0]),
    ("fmi2GetRealStatus", "another kind", "discard", None, lambda x: x.h.lib.fmi2GetRealStatus(x.h.c, PENDING_STATUS, byref(c_double()))),
    ("fmi2GetRealStatus", "value NULL", "error", None, lambda x: x.h.lib.fmi2GetRealStatus(x.h.c, LAST_SUCCESSFUL_TIME, None)),
    ("fmi2GetIntegerStatus", "any kind", "discard", None, lambda x: x.h.lib.fmi2GetIntegerStatus(x.h.c, DO_STEP_STATUS, byref(c_int()))),
    ("fmi2GetBooleanStatus", "fmi2Terminated", "ok", None, lambda x: x.h.lib.fmi2GetBooleanStatus(x.h.c, TERMINATED_KIND, byref(c_int()))),
    ("fmi2GetBooleanStatus", "another kind", "discard", None, lambda x: x.h.lib.fmi2GetBooleanStatus(x.h.c, LAST_SUCCESSFUL_TIME, byref(c_int()))),
    ("fmi2GetStringStatus", "fmi2PendingStatus", "discard", None, lambda x: x.h.lib.fmi2GetStringStatus(x.h.c, PENDING_STATUS, byref(c_char_p()))),
]


def prepare(lib, md, state: str) -> Ctx:
    h = Host(lib, md)
    h.initialize()
    pc = h.get_state()
    blob = h.serialize(pc)
    assert h.lib.fmi2Reset(h.c) == OK
    h.drive(state)
    return Ctx(h, state, pc, blob)


def expected(function: str, want, state: str) -> int:
    if state not in ALLOWED[function]:
        return ERROR
    if isinstance(want, set):
        return OK if state in want else ERROR
    return {"ok": OK, "error": ERROR, "discard": DISCARD}[want]


def test_every_function_is_exported_and_covered(lib):
    for name in ALLOWED:
        assert any(c[0] == name for c in CASES), f"no case for {name}"
    assert lib.fmi2GetTypesPlatform() == b"default"
    assert lib.fmi2GetVersion() == b"2.0"


@pytest.mark.parametrize("state", STATES)
def test_conformance_matrix(lib, md, state):
    """Each case on a fresh instance driven into `state`: status and state afterwards."""
    for function, args, want, after, call in CASES:
        x = prepare(lib, md, state)
        try:
            assert x.h.probe() == state
            n = len(x.h.log)
            status = call(x)
            what = f"{function} ({args}) in {state}"
            assert status == expected(function, want, state), f"{what}: {status}, log {x.h.log[n:]}"
            if status == ERROR:
                errors = x.h.errors_since(n)
                assert errors, f"{what}: fmi2Error without a logged reason"
                if state not in ALLOWED[function]:
                    assert any("not allowed" in e or "NULL" in e for e in errors), f"{what}: {errors}"
            if status == DISCARD:
                assert any(s == DISCARD for s, _, _ in x.h.log[n:]), f"{what}: Discard without a message"
            assert not any("internal error" in m for _, _, m in x.h.log), f"{what}: a panic inside the FMU"
            now = after if (status == OK and after) else state
            assert x.h.probe() == now, f"{what}: wrong state afterwards"
        finally:
            x.h.free()


def test_null_instance_is_refused_everywhere(lib):
    """Every function with a NULL component: fmi2Error, no crash."""
    d, i = c_double(), c_int()
    calls = [
        lib.fmi2SetDebugLogging(None, 1, 0, None), lib.fmi2SetupExperiment(None, 0, 0.0, 0.0, 0, 0.0),
        lib.fmi2EnterInitializationMode(None), lib.fmi2ExitInitializationMode(None), lib.fmi2Terminate(None),
        lib.fmi2Reset(None), lib.fmi2GetReal(None, uints([0]), 1, doubles([0.0])),
        lib.fmi2SetReal(None, uints([0]), 1, doubles([0.0])), lib.fmi2GetFMUstate(None, byref(c_void_p())),
        lib.fmi2DoStep(None, 0.0, 1.0, 0), lib.fmi2GetRealStatus(None, LAST_SUCCESSFUL_TIME, byref(d)),
        lib.fmi2GetBooleanStatus(None, TERMINATED_KIND, byref(i)), lib.fmi2CancelStep(None),
    ]
    assert calls == [ERROR] * len(calls)
    lib.fmi2FreeInstance(None)


def test_instantiate_refusals_are_logged(lib, md):
    log = []

    def record(env, instance, status, category, fmt, message):
        log.append((status, message.decode()))

    logger = LOGGER(record)
    cb = Callbacks(logger, None, None, None, None)
    # fmuType 7 is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1); 0 is accepted since
    # the FMU provides model exchange (test_model_exchange_state_machine below).
    for name, kind, guid in [(None, CO_SIMULATION, md.guid.encode()), (b"x", 7, md.guid.encode()),
                             (b"x", CO_SIMULATION, b"{wrong}"), (b"x", CO_SIMULATION, None)]:
        n = len(log)
        assert not lib.fmi2Instantiate(name, kind, guid, None, byref(cb), 0, 0)
        assert log[n:] and log[n][0] == ERROR and "fmi2Instantiate" in log[n][1], log[n:]
    c = lib.fmi2Instantiate(b"no callbacks", CO_SIMULATION, md.guid.encode(), None, None, 0, 0)
    assert c
    assert lib.fmi2DoStep(c, 0.0, 1.0, 0) == ERROR  # nowhere to log, still an error
    lib.fmi2FreeInstance(c)


# ---------------------------------------------------------------------------
# Model exchange
# ---------------------------------------------------------------------------

ME_INST, ME_INIT, ME_EVENT, ME_CONT, ME_TERM, ME_ERR = ("Instantiated", "InitMode", "EventMode",
                                                        "ContinuousTimeMode", "Terminated", "Error")
ME_STATES = (ME_INST, ME_INIT, ME_EVENT, ME_CONT, ME_TERM, ME_ERR)
ME_ALL = set(ME_STATES)
GETS = {ME_INIT, ME_EVENT, ME_CONT, ME_TERM, ME_ERR}

# FMI 2.0.4, section 3.2.3, "FMI 2.0 for Model Exchange": where each function may be called
# (fatal never happens). Condition 8 (fmi2SetTime in event mode) is for pure discrete-time FMUs
# only, which this one is not. The co-simulation functions: nowhere.
ME_ALLOWED: Dict[str, set] = {
    "fmi2SetDebugLogging": ME_ALL, "fmi2Reset": ME_ALL,
    "fmi2SetupExperiment": {ME_INST}, "fmi2EnterInitializationMode": {ME_INST},
    "fmi2ExitInitializationMode": {ME_INIT}, "fmi2Terminate": {ME_EVENT, ME_CONT},
    "fmi2GetReal": GETS, "fmi2GetInteger": GETS, "fmi2GetBoolean": GETS, "fmi2GetString": GETS,
    "fmi2SetReal": {ME_INST, ME_INIT, ME_EVENT, ME_CONT},
    "fmi2SetInteger": {ME_INST, ME_INIT, ME_EVENT}, "fmi2SetBoolean": {ME_INST, ME_INIT, ME_EVENT},
    "fmi2SetString": {ME_INST, ME_INIT, ME_EVENT},
    "fmi2GetFMUstate": ME_ALL, "fmi2SetFMUstate": ME_ALL, "fmi2FreeFMUstate": ME_ALL,
    "fmi2SerializedFMUstateSize": ME_ALL, "fmi2SerializeFMUstate": ME_ALL,
    "fmi2DeSerializeFMUstate": ME_ALL, "fmi2GetDirectionalDerivative": GETS,
    "fmi2EnterEventMode": {ME_EVENT, ME_CONT}, "fmi2NewDiscreteStates": {ME_EVENT},
    "fmi2EnterContinuousTimeMode": {ME_EVENT}, "fmi2CompletedIntegratorStep": {ME_CONT},
    "fmi2SetTime": {ME_CONT}, "fmi2SetContinuousStates": {ME_CONT},
    "fmi2GetEventIndicators": GETS, "fmi2GetContinuousStates": GETS, "fmi2GetDerivatives": GETS,
    "fmi2GetNominalsOfContinuousStates": ME_ALL,
    **{f: set() for f in ("fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
                          "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus",
                          "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus")},
}
CS_ONLY = {f for f, states in ME_ALLOWED.items() if not states}


class MeHost(Host):
    """A model-exchange instance (fmuType 0) and the ME calls."""

    def __init__(self, lib, md, name: str = "me", logging_on: bool = False):
        super().__init__(lib, md, name, logging_on, fmu_type=MODEL_EXCHANGE)
        # The state vector as the model description declares it: the variables whose
        # derivatives ModelStructure/Derivatives lists, in its order (FMI 2.0.4, 2.2.8).
        self.state_names = [d.variable.derivative.name for d in md.derivatives]
        self.nx, self.ni = len(self.state_names), md.numberOfEventIndicators

    def index(self, state: str) -> int:
        """Where the state `state` is in the state vector."""
        return self.state_names.index(state)

    def array(self, function: str, n: int) -> Tuple[int, List[float]]:
        out = doubles([math.nan] * n)
        return getattr(self.lib, function)(self.c, out, n), list(out)

    def states(self) -> List[float]:
        s, x = self.array("fmi2GetContinuousStates", self.nx)
        assert s == OK, self.log[-1:]
        return x

    def new_discrete_states(self) -> Tuple[int, EventInfo]:
        info = EventInfo()
        return self.lib.fmi2NewDiscreteStates(self.c, byref(info)), info

    def event_iteration(self) -> EventInfo:
        while True:
            s, info = self.new_discrete_states()
            assert s == OK, self.log[-3:]
            if not info.newDiscreteStatesNeeded or info.terminateSimulation:
                return info

    def completed(self) -> Tuple[int, int, int]:
        enter, terminate = c_int(-1), c_int(-1)
        s = self.lib.fmi2CompletedIntegratorStep(self.c, 1, byref(enter), byref(terminate))
        return s, enter.value, terminate.value

    def drive_me(self, state: str):
        """Into `state` by ordinary calls (Error: a finite speed whose square overflows)."""
        lib, c = self.lib, self.c
        if state == ME_INST:
            return
        if state == ME_INIT:
            assert (self.setup(), self.enter()) == (OK, OK)
            return
        self.initialize()
        self.event_iteration()
        if state == ME_EVENT:
            return
        assert lib.fmi2EnterContinuousTimeMode(c) == OK
        x = self.states()
        if state == ME_ERR:
            x[self.index("vx")] = 1e200
            assert lib.fmi2SetContinuousStates(c, doubles(x), self.nx) == OK
            n = len(self.log)
            assert self.array("fmi2GetDerivatives", self.nx)[0] == ERROR
            assert any("is not finite" in m for m in self.errors_since(n)), self.log[n:]
            return
        assert lib.fmi2SetTime(c, 0.1) == OK
        assert self.completed()[0] == OK
        if state == ME_TERM:
            assert lib.fmi2Terminate(c) == OK

    def restored(self, call) -> int:
        """`call()` on a saved FMU state, put back afterwards."""
        saved = self.get_state()
        s = call()
        assert self.lib.fmi2SetFMUstate(self.c, saved) == OK
        assert self.lib.fmi2FreeFMUstate(self.c, byref(saved)) == OK
        return s

    def probe_me(self) -> str:
        """The state, by calls the table allows in some states only (changes undone);
        terminated and error allow the same calls: the state word of a serialized state
        (word 0 after the 12-byte header: 4 terminated, 5 error) tells them apart."""
        lib, c = self.lib, self.c
        get = lib.fmi2GetReal(c, None, 0, None) == OK
        set_int = lib.fmi2SetInteger(c, None, 0, None) == OK
        set_real = lib.fmi2SetReal(c, None, 0, None) == OK
        completed = self.restored(lambda: self.completed()[0]) == OK
        key = (get, set_int, set_real, completed)
        if key == (False, True, True, False):
            return ME_INST
        if key == (True, True, True, False):
            ct = self.restored(lambda: lib.fmi2EnterContinuousTimeMode(c)) == OK
            return ME_EVENT if ct else ME_INIT
        if key == (True, False, True, True):
            return ME_CONT
        assert key == (True, False, False, False), key
        p = self.get_state()
        blob = self.serialize(p)
        assert lib.fmi2FreeFMUstate(c, byref(p)) == OK
        word = ctypes.c_double.from_buffer_copy(blob[12:20]).value
        return {4.0: ME_TERM, 5.0: ME_ERR}[word]


class MeCtx:
    def __init__(self, host: MeHost, state: str, pe: c_void_p, blob: bytes, cs_blob: bytes):
        self.h, self.state, self.pe, self.blob, self.cs_blob = host, state, pe, blob, cs_blob


def vr_array(x: MeCtx, names) -> ctypes.Array:
    return uints([x.h.vr[n] for n in names])


def set_states_then_check(x: MeCtx, values) -> int:
    before = x.h.array("fmi2GetContinuousStates", x.h.nx)[1]
    s = x.h.lib.fmi2SetContinuousStates(x.h.c, doubles(values), len(values))
    if s != OK and x.state == ME_CONT:
        assert x.h.states() == before, "a refused fmi2SetContinuousStates changed the states"
    return s


def moved(x: MeCtx) -> List[float]:
    v = x.h.array("fmi2GetContinuousStates", x.h.nx)[1]
    return [0.0 if math.isnan(a) else a for a in v]


def moved_with(x: MeCtx, state: str, value: float) -> List[float]:
    """`moved(x)` with the state `state` set to `value`."""
    v = moved(x)
    v[x.h.index(state)] = value
    return v


# (function, arguments, result where allowed: "ok" | "error" | set of states with OK, state after
#  an OK call or None, the call)
ME_CASES: List[Tuple[str, str, object, Optional[str], Callable[[MeCtx], int]]] = [
    ("fmi2SetDebugLogging", "on", "ok", None, lambda x: x.h.lib.fmi2SetDebugLogging(x.h.c, 1, 0, None)),
    ("fmi2SetupExperiment", "valid", "ok", None, lambda x: x.h.lib.fmi2SetupExperiment(x.h.c, 0, 0.0, 0.0, 0, 0.0)),
    ("fmi2EnterInitializationMode", "", "ok", ME_INIT, lambda x: x.h.lib.fmi2EnterInitializationMode(x.h.c)),
    ("fmi2ExitInitializationMode", "", "ok", ME_EVENT, lambda x: x.h.lib.fmi2ExitInitializationMode(x.h.c)),
    ("fmi2Terminate", "", "ok", ME_TERM, lambda x: x.h.lib.fmi2Terminate(x.h.c)),
    ("fmi2Reset", "", "ok", ME_INST, lambda x: x.h.lib.fmi2Reset(x.h.c)),
    ("fmi2GetReal", "the states", "ok", None, lambda x: x.h.lib.fmi2GetReal(x.h.c, vr_array(x, x.h.state_names), x.h.nx, doubles([0.0] * x.h.nx))),
    ("fmi2GetReal", "vr 9999", "error", None, lambda x: x.h.lib.fmi2GetReal(x.h.c, uints([9999]), 1, doubles([0.0]))),
    ("fmi2GetInteger", "table_n", "ok", None, lambda x: x.h.lib.fmi2GetInteger(x.h.c, vr_array(x, ["table_n"]), 1, ints([0]))),
    ("fmi2GetBoolean", "landed", "ok", None, lambda x: x.h.lib.fmi2GetBoolean(x.h.c, vr_array(x, ["landed"]), 1, ints([0]))),
    ("fmi2GetString", "n = 0", "ok", None, lambda x: x.h.lib.fmi2GetString(x.h.c, None, 0, None)),
    ("fmi2SetReal", "tunable CD", {ME_INST, ME_INIT, ME_EVENT}, None, lambda x: x.h.set("CD", 0.3)),
    ("fmi2SetReal", "input F_in", {ME_INST, ME_INIT, ME_EVENT, ME_CONT}, None, lambda x: x.h.set("F_in", 10.0)),
    ("fmi2SetReal", "fixed m0", {ME_INST, ME_INIT}, None, lambda x: x.h.set("m0", 30.0)),
    ("fmi2SetReal", "the state h (condition 5)", {ME_CONT}, None, lambda x: x.h.set("h", 1.0)),
    ("fmi2SetReal", "output h_max", "error", None, lambda x: x.h.set("h_max", 1.0)),
    ("fmi2SetInteger", "tunable table_n", {ME_INST, ME_INIT, ME_EVENT}, None, lambda x: x.h.set("table_n", 3)),
    ("fmi2SetBoolean", "tunable skin_friction", {ME_INST, ME_INIT, ME_EVENT}, None, lambda x: x.h.set("skin_friction", 1)),
    ("fmi2SetString", "n = 0", {ME_INST, ME_INIT, ME_EVENT}, None, lambda x: x.h.lib.fmi2SetString(x.h.c, None, 0, None)),
    ("fmi2GetFMUstate", "new", "ok", None, lambda x: x.h.lib.fmi2GetFMUstate(x.h.c, byref(c_void_p()))),
    ("fmi2SetFMUstate", "from event mode", "ok", ME_EVENT, lambda x: x.h.lib.fmi2SetFMUstate(x.h.c, x.pe)),
    ("fmi2FreeFMUstate", "own", "ok", None, lambda x: x.h.lib.fmi2FreeFMUstate(x.h.c, byref(x.pe))),
    ("fmi2SerializedFMUstateSize", "own", "ok", None, lambda x: x.h.lib.fmi2SerializedFMUstateSize(x.h.c, x.pe, byref(c_size_t()))),
    ("fmi2SerializeFMUstate", "exact size", "ok", None, lambda x: x.h.lib.fmi2SerializeFMUstate(x.h.c, x.pe, ctypes.create_string_buffer(len(x.blob)), len(x.blob))),
    ("fmi2DeSerializeFMUstate", "event-mode bytes", "ok", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, buf(x.blob), len(x.blob), byref(c_void_p()))),
    ("fmi2DeSerializeFMUstate", "a co-simulation state's bytes", "error", None, lambda x: x.h.lib.fmi2DeSerializeFMUstate(x.h.c, buf(x.cs_blob), len(x.cs_blob), byref(c_void_p()))),
    ("fmi2GetDirectionalDerivative", "not provided", "error", None, lambda x: x.h.lib.fmi2GetDirectionalDerivative(x.h.c, uints([0]), 1, uints([0]), 1, doubles([1.0]), doubles([0.0]))),
    ("fmi2EnterEventMode", "", "ok", ME_EVENT, lambda x: x.h.lib.fmi2EnterEventMode(x.h.c)),
    ("fmi2NewDiscreteStates", "", "ok", None, lambda x: x.h.new_discrete_states()[0]),
    ("fmi2NewDiscreteStates", "NULL", "error", None, lambda x: x.h.lib.fmi2NewDiscreteStates(x.h.c, None)),
    ("fmi2EnterContinuousTimeMode", "", "ok", ME_CONT, lambda x: x.h.lib.fmi2EnterContinuousTimeMode(x.h.c)),
    ("fmi2CompletedIntegratorStep", "", "ok", None, lambda x: x.h.completed()[0]),
    ("fmi2CompletedIntegratorStep", "NULL", "error", None, lambda x: x.h.lib.fmi2CompletedIntegratorStep(x.h.c, 1, None, None)),
    ("fmi2SetTime", "0.2", "ok", None, lambda x: x.h.lib.fmi2SetTime(x.h.c, 0.2)),
    ("fmi2SetTime", "NaN", "error", None, lambda x: x.h.lib.fmi2SetTime(x.h.c, math.nan)),
    ("fmi2SetContinuousStates", "as they are", "ok", None, lambda x: set_states_then_check(x, moved(x))),
    ("fmi2SetContinuousStates", "nx - 1", "error", None, lambda x: set_states_then_check(x, moved(x)[:-1])),
    ("fmi2SetContinuousStates", "m = inf", "error", None, lambda x: set_states_then_check(x, moved_with(x, "m", math.inf))),
    ("fmi2GetEventIndicators", "ni", "ok", None, lambda x: x.h.array("fmi2GetEventIndicators", x.h.ni)[0]),
    ("fmi2GetEventIndicators", "ni - 1", "error", None, lambda x: x.h.array("fmi2GetEventIndicators", x.h.ni - 1)[0]),
    ("fmi2GetContinuousStates", "nx", "ok", None, lambda x: x.h.array("fmi2GetContinuousStates", x.h.nx)[0]),
    ("fmi2GetContinuousStates", "NULL", "error", None, lambda x: x.h.lib.fmi2GetContinuousStates(x.h.c, None, x.h.nx)),
    ("fmi2GetDerivatives", "nx (overflow in Error)", {ME_INIT, ME_EVENT, ME_CONT, ME_TERM}, None, lambda x: x.h.array("fmi2GetDerivatives", x.h.nx)[0]),
    ("fmi2GetDerivatives", "nx + 1", "error", None, lambda x: x.h.array("fmi2GetDerivatives", x.h.nx + 1)[0]),
    ("fmi2GetNominalsOfContinuousStates", "nx", "ok", None, lambda x: x.h.array("fmi2GetNominalsOfContinuousStates", x.h.nx)[0]),
    ("fmi2GetNominalsOfContinuousStates", "nx = 0", "error", None, lambda x: x.h.lib.fmi2GetNominalsOfContinuousStates(x.h.c, None, 0)),
    ("fmi2SetRealInputDerivatives", "", "error", None, lambda x: x.h.lib.fmi2SetRealInputDerivatives(x.h.c, uints([0]), 1, ints([1]), doubles([1.0]))),
    ("fmi2GetRealOutputDerivatives", "", "error", None, lambda x: x.h.lib.fmi2GetRealOutputDerivatives(x.h.c, uints([0]), 1, ints([1]), doubles([0.0]))),
    ("fmi2DoStep", "", "error", None, lambda x: x.h.step(0.0, 0.1)),
    ("fmi2CancelStep", "", "error", None, lambda x: x.h.lib.fmi2CancelStep(x.h.c)),
    ("fmi2GetStatus", "", "error", None, lambda x: x.h.lib.fmi2GetStatus(x.h.c, DO_STEP_STATUS, byref(c_int()))),
    ("fmi2GetRealStatus", "", "error", None, lambda x: x.h.last_time()[0]),
    ("fmi2GetIntegerStatus", "", "error", None, lambda x: x.h.lib.fmi2GetIntegerStatus(x.h.c, DO_STEP_STATUS, byref(c_int()))),
    ("fmi2GetBooleanStatus", "", "error", None, lambda x: x.h.lib.fmi2GetBooleanStatus(x.h.c, TERMINATED_KIND, byref(c_int()))),
    ("fmi2GetStringStatus", "", "error", None, lambda x: x.h.lib.fmi2GetStringStatus(x.h.c, PENDING_STATUS, byref(c_char_p()))),
]


def prepare_me(lib, md, state: str) -> MeCtx:
    h = MeHost(lib, md)
    h.drive_me(ME_EVENT)
    pe = h.get_state()
    blob = h.serialize(pe)
    assert lib.fmi2Reset(h.c) == OK
    h.drive_me(state)
    cs = Host(lib, md)
    try:
        cs_blob = cs.serialize(cs.get_state())
    finally:
        cs.free()
    return MeCtx(h, state, pe, blob, cs_blob)


def test_every_function_has_a_model_exchange_row_and_case():
    assert set(ME_ALLOWED) == set(capi.SIGNATURES) - {"fmi2GetTypesPlatform", "fmi2GetVersion",
                                                      "fmi2Instantiate", "fmi2FreeInstance"}
    for name in ME_ALLOWED:
        assert any(c[0] == name for c in ME_CASES), f"no case for {name}"


@pytest.mark.parametrize("state", ME_STATES)
def test_model_exchange_state_machine(lib, md, state):
    """Each case on a fresh model-exchange instance in `state`: status, reason, state after."""
    for function, args, want, after, call in ME_CASES:
        x = prepare_me(lib, md, state)
        try:
            assert x.h.probe_me() == state
            n = len(x.h.log)
            status = call(x)
            what = f"{function} ({args}) in {state}"
            if state not in ME_ALLOWED[function]:
                expected_status = ERROR
            elif isinstance(want, set):
                expected_status = OK if state in want else ERROR
            else:
                expected_status = {"ok": OK, "error": ERROR}[want]
            assert status == expected_status, f"{what}: {status}, log {x.h.log[n:]}"
            errors = x.h.errors_since(n)
            if status == ERROR:
                assert errors, f"{what}: fmi2Error without a logged reason"
            if function in CS_ONLY:
                assert any("is a function of CoSimulation" in e for e in errors), f"{what}: {errors}"
            elif state not in ME_ALLOWED[function]:
                assert any("not allowed" in e for e in errors), f"{what}: {errors}"
            assert not any("internal error" in m for _, _, m in x.h.log), f"{what}: a panic"
            now = after if (status == OK and after) else state
            assert x.h.probe_me() == now, f"{what}: wrong state afterwards"
        finally:
            x.h.free()


def test_a_model_exchange_flight_through_ctypes(lib, md):
    """Explicit Euler through the ME functions to terminateSimulation at ground impact; an FMU
    state taken in continuous-time mode repeats the rest of the flight exactly."""
    h = MeHost(lib, md)
    try:
        h.initialize()
        info = h.event_iteration()

        def fly(t, next_time, dt=0.01, keep_at=None, in_event=True):
            kept, trace = None, []
            if in_event:
                assert lib.fmi2EnterContinuousTimeMode(h.c) == OK
            while t < 1000.0:
                x = h.states()
                s, dx = h.array("fmi2GetDerivatives", h.nx)
                assert s == OK, h.log[-1:]
                z0 = h.array("fmi2GetEventIndicators", h.ni)[1]
                time_event = next_time is not None and next_time - t <= dt
                t_end = next_time if time_event else t + dt
                x = [a + (t_end - t) * d for a, d in zip(x, dx)]
                t = t_end
                assert lib.fmi2SetTime(h.c, t) == OK
                assert lib.fmi2SetContinuousStates(h.c, doubles(x), h.nx) == OK
                z = h.array("fmi2GetEventIndicators", h.ni)[1]
                s, enter, _ = h.completed()
                assert s == OK
                trace.append((t, tuple(x)))
                if keep_at is not None and kept is None and t >= keep_at:
                    kept = (h.get_state(), t, next_time, len(trace))
                if any((a > 0) != (b > 0) for a, b in zip(z0, z)) or time_event or enter:
                    assert lib.fmi2EnterEventMode(h.c) == OK
                    info = h.event_iteration()
                    if info.terminateSimulation:
                        return trace, kept
                    next_time = info.nextEventTime if info.nextEventTimeDefined else None
                    assert lib.fmi2EnterContinuousTimeMode(h.c) == OK
            raise AssertionError("no impact by 1000 s")

        first = info.nextEventTime if info.nextEventTimeDefined else None
        trace, kept = fly(0.0, first, keep_at=20.0)
        assert h.get("landed") == 1 and h.get("apogee_reached") == 1
        # Explicit Euler at 10 ms: first order, so only near the co-simulation flight's apogee.
        cs = Host(lib, md)
        try:
            cs.initialize()
            assert cs.step(0.0, 1000.0) == DISCARD
            h_cs = cs.get("h_max")
        finally:
            cs.free()
        print(f"ME Euler 10 ms h_max {h.get('h_max'):.3f} m, co-simulation {h_cs:.3f} m")
        assert abs(h.get("h_max") - h_cs) < 1e-3 * h_cs  # measured: 5.7e-4 (7.3 m)
        p, t, next_time, at = kept
        assert lib.fmi2SetFMUstate(h.c, p) == OK
        assert h.probe_me() == ME_CONT
        again, _ = fly(t, next_time, in_event=False)
        assert again == trace[at:], "the rewound flight differs"
    finally:
        h.free()


# ---------------------------------------------------------------------------
# The bad-value battery, over the model description
# ---------------------------------------------------------------------------


def battery_values(v) -> List[float]:
    if v.type == "Boolean":
        return [0, 1]
    lo = float(v.min) if v.min is not None else None
    hi = float(v.max) if v.max is not None else None
    xs = [math.nan, math.inf, -math.inf, 0.0, -1.0, 1e300, -1e300, 5e-324]
    if v.type == "Integer":
        xs = [0, -1, 65, 2**31 - 1, -(2**31)]
    for b, direction in ((lo, -1), (hi, 1)):
        if b is not None:
            xs.append(b)
            if v.type == "Real":
                xs.append(b + direction * max(abs(b), 1.0) * 1e-9)
            else:
                xs.append(int(b) + direction)
    return xs


def declared_ok(v, x) -> Optional[bool]:
    """Inside the XML's range? None at a bound an exclusive rule may refuse (0 < m0)."""
    if isinstance(x, float) and not math.isfinite(x):
        return False
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    if x == lo:
        return None
    return lo <= x <= hi


def fly(h: Host, t: float = 0.0, t_end: float = 1000.0, dt: float = 5.0) -> Tuple[int, float]:
    while t < t_end:
        s = h.step(t, dt)
        if s == OK:
            t += dt
            continue
        return s, (h.last_time()[1] if s == DISCARD else t)
    return OK, t


def test_bad_value_battery(lib, md):
    tried, outcomes = 0, {}
    for v in md.modelVariables:
        if v.causality in ("output", "local"):  # computed by the model (der(...) are locals)
            continue
        for x in battery_values(v):
            tried += 1
            h = Host(lib, md)
            try:
                n = len(h.log)
                s = h.set(v.name, x)
                ok = declared_ok(v, x)
                if ok is False:
                    assert s == ERROR, f"{v.name} = {x} accepted outside its declared range"
                if ok is True:
                    assert s == OK, f"{v.name} = {x} refused inside its range: {h.log[n:]}"
                if s != OK:
                    msg = " ".join(h.errors_since(n))
                    assert v.name in msg, f"{v.name} = {x}: the message does not name it: {msg}"
                    assert ("must satisfy" in msg or "finite" in msg or "is not one of" in msg), msg
                    outcomes["refused"] = outcomes.get("refused", 0) + 1
                    continue
                assert (h.setup(), h.enter()) == (OK, OK)
                if h.exit() != OK:
                    msg = " ".join(h.errors_since(n))
                    assert "must be" in msg, msg
                    outcomes["refused at exit"] = outcomes.get("refused at exit", 0) + 1
                    continue
                status, t = fly(h)
                if status == ERROR:
                    msg = " ".join(h.errors_since(n))
                    assert "fmi2DoStep" in msg and "Error state" in msg, msg
                    assert not any(math.isnan(y) for y in h.outputs().values())
                    outcomes["integration failed (logged)"] = outcomes.get("integration failed (logged)", 0) + 1
                    continue
                out = h.outputs()
                bad = {k: y for k, y in out.items() if not math.isfinite(y)}
                assert not bad, f"{v.name} = {x}: non-finite outputs after the flight: {bad}"
                key = "flew to impact" if status == DISCARD else "flew to 1000 s"
                outcomes[key] = outcomes.get(key, 0) + 1
            finally:
                h.free()
    print(f"bad-value battery through ctypes: {tried} values: {outcomes}")
    assert tried > 1000


def test_combinations(lib, md):
    """m_fuel >= m0, repeated table times, too much thrust (flame-out), m_fuel below burned."""
    h = Host(lib, md)
    assert h.set("m_fuel", 40.0) == OK and (h.setup(), h.enter()) == (OK, OK)
    n = len(h.log)
    assert h.exit() == ERROR and "m_fuel" in h.errors_since(n)[0] and "m0" in h.errors_since(n)[0]
    h.free()
    h = Host(lib, md)
    for name, x in [("thrust_model", 2), ("table_n", 3), ("table_t[2]", 1.0), ("table_t[3]", 1.0)]:
        assert h.set(name, x) == OK
    assert (h.setup(), h.enter()) == (OK, OK)
    n = len(h.log)
    assert h.exit() == ERROR and "table_t[3]" in h.errors_since(n)[0]
    h.free()
    h = Host(lib, md, logging_on=True)
    assert h.set("a0", 3 * float(h.vars["a0"].start)) == OK  # three times the propellant
    h.initialize()
    assert h.step(0.0, 1.0) == OK
    n = len(h.log)
    assert h.set("m_fuel", 1.0) == ERROR and "already burned" in h.errors_since(n)[0]
    status, t = fly(h, 1.0)
    assert status == DISCARD
    out = h.outputs()
    assert abs(out["fuel_remaining"]) < 1e-9 and out["F"] == 0.0 and all(map(math.isfinite, out.values()))
    assert any("flame-out" in m for _, _, m in h.log)
    h.free()
