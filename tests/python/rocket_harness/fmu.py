"""The Rocket3DOF FMU through fmpy: the one wrapper of the tests and the benchmarks.

    from rocket_harness.fmu import RocketFMU

    with RocketFMU(path) as model:                      # read and extracted once
        with model.instance() as inst:                  # one FMU2Slave, its own log
            inst.initialize({"CD": 0.3, "thrust_model": "table", ...}, stop_time=80.0)
            inst.step_to(10.0)                          # False at fmi2Discard (impact, apogee)
            h, V = inst.get("h"), inst.get("V")

The optimizer's way of flying (restore a snapshot taken after initialization, set the
candidate, one doStep that the FMU ends at the apogee, read the result):

        inst.initialize({"end_at_apogee": True})
        inst.snapshot()
        fly = inst.flight(["a0", "a[1]"], ["h_max", "t_apogee"])
        h_max, t_apogee = fly([3392.2, 100.0])

One flight to the apogee from fmi2Reset, with the FMU's derivatives of h_max (``sensitivities``):

        out = inst.fly_to_apogee({"sensitivities": True, "a[1]": 300.0},
                                 ["h_max"] + [sensitivity_output(p) for p in ("a0", "CD")])
        out["dh_max_dCD"]                               # m per unit CD

Log messages are attributed to instances by the instance name the FMU passes to the logger
(every instance gets a unique one). fmpy formats them in native code (``addLoggerProxy``),
which keeps the Python logger in one C global: all instances share the one logger of this
module, which re-registers itself at every instantiation.
"""

from __future__ import annotations

import itertools
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref
from dataclasses import dataclass
from typing import Callable, Dict, List, Mapping, Optional, Sequence

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Discard,
    fmi2LastSuccessfulTime,
)
from fmpy.logging import addLoggerProxy

from . import capi

FLIGHT_LIMIT_S = 1e4  # one doStep this long: the FMU ends it at the apogee or the impact long before

# The parameters whose derivative of h_max the FMU outputs with ``sensitivities = true``,
# as ``sensitivity_output(p)``: the Fourier coefficients, the thrust table's values and CD.
SENSITIVITY_PARAMETERS = (["a0"] + [f"a[{k}]" for k in range(1, 13)] + [f"b[{k}]" for k in range(1, 13)]
                          + [f"table_F[{k}]" for k in range(1, 65)] + ["CD"])


def sensitivity_output(parameter: str) -> str:
    """The FMU output holding d h_max / d parameter: ``a[3]`` -> ``dh_max_da[3]``."""
    return "dh_max_d" + parameter

# ---------------------------------------------------------------------------
# Log capture
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class LogRecord:
    instance_name: str
    status: int
    category: str
    message: str


_LOGS: Dict[str, List[LogRecord]] = {}  # instance name -> its records
UNATTRIBUTED: List[LogRecord] = []  # records with an instance name no live instance has


def _decode(b: Optional[bytes]) -> str:
    return b.decode("utf-8", "replace") if b else ""


def _log_message(env, instance_name, status, category, message) -> None:
    """fmi2CallbackLogger, called through fmpy's native proxy with the formatted message."""
    record = LogRecord(_decode(instance_name), int(status), _decode(category), _decode(message))
    _LOGS.get(record.instance_name, UNATTRIBUTED).append(record)


_LOGGER = fmi2CallbackLoggerTYPE(_log_message)


def callbacks() -> fmi2CallbackFunctions:
    """A new fmi2CallbackFunctions whose logger feeds the per-instance logs of this module.

    Keep it alive as long as the instance (FMU2Slave keeps the one it instantiated with).
    """
    cb = fmi2CallbackFunctions()
    cb.logger = _LOGGER
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    cb.componentEnvironment = None
    addLoggerProxy(byref(cb))  # the proxy now calls _LOGGER, whoever registered last before
    return cb


# ---------------------------------------------------------------------------
# The FMU, read and extracted once
# ---------------------------------------------------------------------------


ANNOTATIONS_TOOL = "rocket3dof"  #: the VendorAnnotations tool that lists the switches' items


def annotated_items(xml: bytes) -> Dict[str, Dict[str, int]]:
    """{variable: {item name: value}} from the FMU's ``<VendorAnnotations><Tool
    name="rocket3dof"><Enumerations><Enumeration variable=.. name=..><Item name=.. value=../>``:
    the FMI 2.0 description declares the switches as Integers (libcosim ignores Enumerations)
    and lists their items there (fmu/description/src/xml.rs)."""
    root = ET.fromstring(xml)
    out: Dict[str, Dict[str, int]] = {}
    for tool in root.iterfind(f"VendorAnnotations/Tool[@name='{ANNOTATIONS_TOOL}']"):
        for e in tool.iterfind("Enumerations/Enumeration"):
            out[e.get("variable")] = {i.get("name"): int(i.get("value")) for i in e.iterfind("Item")}
    return out


class RocketFMU:
    """The FMU's model description and its extracted files; makes instances.

    ``unzipdir``: extract there (the caller owns it); default a temporary directory that
    ``close()`` (or leaving the ``with`` block) removes.
    """

    _names = itertools.count(1)  # instance names, unique in the process

    def __init__(self, path, unzipdir: Optional[str] = None):
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.variables = {v.name: v for v in self.md.modelVariables}
        with zipfile.ZipFile(self.path) as z:
            self.items = annotated_items(z.read("modelDescription.xml"))
        self.model_identifier = self.md.coSimulation.modelIdentifier
        self._own_dir = unzipdir is None
        target = tempfile.mkdtemp(prefix="Rocket3DOF_") if self._own_dir else unzipdir
        self.unzipdir = str(extract(self.path, unzipdir=target))
        self.library = capi.library_path(self.unzipdir, self.model_identifier)

    def instance(self, name: Optional[str] = None, logging_on: bool = False) -> "Instance":
        """A new instance (``rocketN`` unless named; the name must be unique among live ones)."""
        return Instance(self, name or f"rocket{next(self._names)}", logging_on)

    def variable(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{name!r} is not a variable of {self.path}") from None

    def start(self, name: str) -> float:
        """The start value of a Real variable in the model description."""
        return float(self.variable(name).start)

    def item_values(self, name: str) -> Dict[str, int]:
        """{item name: value} of a switch: an Integer whose items the FMU's annotations list
        (``after_impact``: ``{"end": 1, "rest": 2}``), or an FMI 2.0 Enumeration (as earlier
        builds declared the switches); empty for any other variable."""
        var = self.variable(name)
        if var.type == "Enumeration":
            return {item.name: int(item.value) for item in var.declaredType.items}
        return dict(self.items.get(name, {}))

    def enum_value(self, name: str, value) -> int:
        """The integer of a switch's value given by item name (``"table"``) or number (any
        other Integer's value as a number)."""
        items = self.item_values(name)
        if isinstance(value, str) and items:
            try:
                return items[value]
            except KeyError:
                raise ValueError(f"{name}: {value!r} is not one of {sorted(items)}") from None
        return int(value)

    def close(self) -> None:
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def __enter__(self) -> "RocketFMU":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---------------------------------------------------------------------------
# One instance
# ---------------------------------------------------------------------------


class Instance:
    """One FMU2Slave with name-based typed get/set, its own log and an FMU-state snapshot.

    ``fmu`` is the fmpy FMU2Slave, for the calls this class does not wrap. Use as a context
    manager: the instance (and its snapshot) is freed on exit.
    """

    def __init__(self, model: RocketFMU, name: str, logging_on: bool = False):
        if name in _LOGS:
            raise ValueError(f"an instance named {name!r} is alive: its log would be shared")
        self.model = model
        self.name = name
        self._log = _LOGS[name] = []
        self._time: Optional[float] = 0.0  # None after fmi2Discard: fmi2LastSuccessfulTime
        self.state = None  # the snapshot (fmi2FMUstate) of snapshot()
        self._state_time = 0.0
        try:
            self.fmu = FMU2Slave(guid=model.md.guid, unzipDirectory=model.unzipdir,
                                 modelIdentifier=model.model_identifier, instanceName=name)
            self.fmu.instantiate(callbacks=callbacks(), loggingOn=logging_on)
        except Exception:
            _LOGS.pop(name, None)
            raise

    # -- life cycle -----------------------------------------------------------
    def free(self) -> None:
        if self.fmu is None:
            return
        if self.state is not None:
            self.fmu.freeFMUstate(self.state)
            self.state = None
        self.fmu.freeInstance()
        self.fmu = None
        _LOGS.pop(self.name, None)  # the records stay readable through log()

    def __enter__(self) -> "Instance":
        return self

    def __exit__(self, *exc) -> None:
        self.free()

    # -- log -----------------------------------------------------------------
    def log(self) -> List[LogRecord]:
        """The messages this instance logged so far."""
        return list(self._log)

    def log_text(self) -> str:
        return "\n".join(f"[{r.status}] {r.instance_name}: {r.message}" for r in self._log) or "(no messages)"

    # -- values --------------------------------------------------------------
    def vr(self, name: str) -> int:
        return self.model.variable(name).valueReference

    def set(self, name: str, value) -> None:
        """Set one variable by name: Real, Integer, Boolean; a switch (an Integer with annotated
        items, or an Enumeration) by item name or number."""
        var = self.model.variable(name)
        vr = [var.valueReference]
        if var.type == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif var.type in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [self.model.enum_value(name, value)])
        elif var.type == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            raise TypeError(f"{name}: unsupported type {var.type}")

    def set_many(self, values: Mapping[str, object]) -> None:
        for name, value in values.items():
            self.set(name, value)

    def get(self, name: str):
        """One variable by name: float, int (Integer and Enumeration) or bool."""
        var = self.model.variable(name)
        vr = [var.valueReference]
        if var.type == "Real":
            return self.fmu.getReal(vr)[0]
        if var.type in ("Integer", "Enumeration"):
            return self.fmu.getInteger(vr)[0]
        if var.type == "Boolean":
            return bool(self.fmu.getBoolean(vr)[0])
        raise TypeError(f"{name}: unsupported type {var.type}")

    def get_many(self, names: Sequence[str]) -> Dict[str, object]:
        return {n: self.get(n) for n in names}

    def real_vrs(self, names: Sequence[str]) -> List[int]:
        """Value references of Real variables, for fmpy's setReal/getReal."""
        for n in names:
            if self.model.variable(n).type != "Real":
                raise TypeError(f"{n} is not a Real")
        return [self.vr(n) for n in names]

    # -- initialization and stepping -------------------------------------------
    def initialize(self, start_values: Optional[Mapping[str, object]] = None,
                   stop_time: Optional[float] = None, tolerance: Optional[float] = None) -> None:
        """fmi2SetupExperiment (start 0), the start values, enter and exit initialization mode.

        No tolerance: the FMU integrates with its parameter ``rel_tol``.
        """
        self.fmu.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=stop_time)
        self.set_many(start_values or {})
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self._time = 0.0

    def reset(self) -> None:
        """fmi2Reset: back to the instantiated state with the default values (the snapshot stays)."""
        self.fmu.reset()
        self._time = 0.0

    @property
    def time(self) -> float:
        """The current communication point; after fmi2Discard, fmi2LastSuccessfulTime."""
        if self._time is None:
            self._time = self.fmu.getRealStatus(fmi2LastSuccessfulTime)
        return self._time

    def step_to(self, t: float) -> bool:
        """One doStep from the current time to t. False if the FMU discarded it: the flight
        ended inside the step (ground impact, or the apogee with end_at_apogee) at ``time``."""
        now = self.time
        try:
            self.fmu.doStep(currentCommunicationPoint=now, communicationStepSize=t - now)
        except FMICallException as e:
            if e.status != fmi2Discard:
                raise
            self._time = None  # read from the FMU only if asked
            return False
        self._time = t
        return True

    def fly_to_apogee(self, start_values: Optional[Mapping[str, object]] = None,
                      outputs: Sequence[str] = ("h_max",)) -> Dict[str, object]:
        """One flight to the apogee from scratch: fmi2Reset, ``initialize`` with the start values
        and ``end_at_apogee = true``, one doStep that the FMU ends at the apogee; the outputs.

        Raises if the FMU did not end the step at the apogee (``apogee_reached`` false).
        """
        self.reset()
        self.initialize({"end_at_apogee": True, **(start_values or {})})
        if self.step_to(FLIGHT_LIMIT_S) or not self.get("apogee_reached"):
            raise RuntimeError(f"{self.name}: the flight did not end at an apogee by t = {self.time} s\n"
                               f"{self.log_text()}")
        return self.get_many(outputs)

    # -- snapshot and the optimizer's flight -------------------------------------
    def snapshot(self) -> None:
        """Take the FMU state (fmi2GetFMUstate) that ``restore`` returns to, replacing any earlier one."""
        if self.state is not None:
            self.fmu.freeFMUstate(self.state)
        self.state = self.fmu.getFMUstate()
        self._state_time = self.time

    def restore(self) -> None:
        """fmi2SetFMUstate to the snapshot."""
        if self.state is None:
            raise RuntimeError(f"{self.name}: no snapshot to restore (call snapshot() first)")
        self.fmu.setFMUstate(self.state)
        self._time = self._state_time

    def flight(self, inputs: Sequence[str], outputs: Sequence[str], t_end: float = FLIGHT_LIMIT_S,
               start: Optional[Callable[[], None]] = None) -> Callable[[Sequence[float]], List[float]]:
        """The optimizer's flight as a function of the values of the Real ``inputs``.

        Each call: ``start()`` (default ``restore``: back to the snapshot), fmi2SetReal of
        the inputs, one doStep to ``t_end`` (fmi2Discard when the FMU ends the flight
        first), fmi2GetReal of the Real ``outputs``, returned as a list.
        """
        in_vrs, out_vrs = self.real_vrs(inputs), self.real_vrs(outputs)
        start = start or self.restore
        fmu = self.fmu

        def fly(values: Sequence[float]) -> List[float]:
            start()
            fmu.setReal(in_vrs, values)
            self.step_to(t_end)
            return fmu.getReal(out_vrs)

        return fly
