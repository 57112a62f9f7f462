"""A third FMI 2.0 host: the Open Simulation Platform's libcosim (PyPI ``libcosimpy``, which
bundles libcosim 0.11), the co-simulation master of maritime and offshore simulators.

What it does that bears on this FMU (docs/fmi-hosts.md):

* it ignores FMI 2.0 Enumeration variables, so the switches ``thrust_model``, ``drag_model``
  and ``after_impact`` are declared as Integers (1 = fourier, 2 = table, 3 = input; ...), and
  it sets them by number;
* it treats any fmi2Discard as a failed step and stops the whole co-simulation, so a flight
  that is to go on past ground impact needs ``after_impact = 2`` (rest).

fmpy, driven through the harness on the same communication grid, is the reference: the two
hosts drive the same integrator steps, so they agree to rounding.
"""

from __future__ import annotations

import math
import re
import zipfile
from pathlib import Path
from typing import Dict, List, Mapping

import pytest

# Not importorskip: libcosimpy is in requirements.txt, and a skipped host would hide its absence.
from libcosimpy.CosimEnums import CosimExecutionState, CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from rocket_harness.fmu import annotated_items

NS = 1_000_000_000  # libcosim's time unit: 1 ns
STEP_NS = 100_000_000  # 0.1 s communication step
AFTER_IMPACT_REST, THRUST_MODEL_TABLE, DRAG_MODEL_MACH_TABLE = 2, 2, 2  # today's item numbers
CHUTE_TRIGGER_ALTITUDE = 2
H_TOL_M = 1e-6  # libcosim's apogee against fmpy's

log_output_level(CosimLogLevel.WARNING)  # its default, INFO, logs every call


class Cosim:
    """One libcosim execution with the FMU as its only slave and a last-value observer."""

    TYPES = {CosimVariableType.REAL.value: "Real", CosimVariableType.INTEGER.value: "Integer",
             CosimVariableType.BOOLEAN.value: "Boolean", CosimVariableType.STRING.value: "String"}

    def __init__(self, fmu_path: str):
        self.execution = CosimExecution.from_step_size(STEP_NS)
        self.slave = CosimLocalSlave(fmu_path=fmu_path, instance_name="rocket")
        self.index = self.execution.add_local_slave(self.slave)
        assert self.index >= 0, "libcosim could not load the FMU"
        self.observer = CosimObserver.create_last_value()
        assert self.execution.add_observer(self.observer)
        self.variables = {v.name.decode(): v for v in self.execution.slave_variables(self.index)}

    def type_of(self, name: str) -> str:
        return self.TYPES[self.variables[name].type]

    def set(self, name: str, value) -> None:
        """An initial value by variable name, of the type libcosim sees."""
        v = self.variables[name]
        setter = {"Real": self.execution.real_initial_value, "Integer": self.execution.integer_initial_value,
                  "Boolean": self.execution.boolean_initial_value}[self.type_of(name)]
        assert setter(self.index, v.reference, value), f"libcosim refused {name} = {value!r}"

    def get(self, name: str):
        v = self.variables[name]
        getter = {"Real": self.observer.last_real_values, "Integer": self.observer.last_integer_values,
                  "Boolean": self.observer.last_boolean_values}[self.type_of(name)]
        return getter(self.index, [v.reference])[0]

    def run_until(self, t_s: float) -> bool:
        """simulate_until(t): False when libcosim stopped (a failed step) before it."""
        return self.execution.simulate_until(round(t_s * NS))

    @property
    def time(self) -> float:
        return self.execution.status().current_time / NS

    @property
    def failed(self) -> bool:
        return self.execution.status().state == CosimExecutionState.ERROR.value


def fmpy_flight(rocket_fmu, values: Mapping[str, object], t_end: float) -> Dict[str, object]:
    """The same set-up through fmpy on libcosim's grid (k * 0.1 s, as libcosim computes it)."""
    with rocket_fmu.instance() as inst:
        inst.initialize(dict(values))
        k = 0
        while (k + 1) * STEP_NS <= round(t_end * NS):
            k += 1
            assert inst.step_to(k * STEP_NS / NS), f"fmpy's flight ended at {inst.time} s\n{inst.log_text()}"
        return inst.get_many(["h", "V", "m", "F", "D", "mach", "h_max", "t_apogee", "r", "landed",
                              "apogee_reached"])


# ---------------------------------------------------------------------------
# Every parameter, by name
# ---------------------------------------------------------------------------


def typed_start(v):
    """A variable's start value as a number or bool."""
    if v.type == "Boolean":
        return v.start in (True, "true", "1", 1)
    return float(v.start) if v.type == "Real" else int(v.start)


def settable(variables) -> List:
    """The variables a host sets: parameters and the input F_in."""
    return [v for v in variables.values() if v.causality in ("parameter", "input")]


def every_value_changed(variables) -> Dict[str, object]:
    """A valid set-up in which every parameter and input differs from its start value: the
    switches at today's item 2 (table thrust, CD(Mach) table, rest after impact, each recovery
    device triggered by its altitude), two recovery devices, the tables' abscissae increasing,
    every other number nudged within its declared range; the wind along the launch azimuth
    (wind_from + wind_turn = azimuth: sensitivities, switched on, refuse a crosswind with the
    nudged CL and alpha_T)."""
    values: Dict[str, object] = {"thrust_model": THRUST_MODEL_TABLE, "drag_model": DRAG_MODEL_MACH_TABLE,
                                 "after_impact": AFTER_IMPACT_REST, "table_n": 3, "cd_table_n": 3, "wind_n": 2,
                                 "rail_length": 2.0, "chute_n": 2, "azimuth": 0.5, "wind_turn": 0.25}
    for v in settable(variables):
        if v.name.startswith("chute_trigger["):
            values[v.name] = CHUTE_TRIGGER_ALTITUDE
        elif v.name.startswith("wind_from["):
            values[v.name] = values["azimuth"] - values["wind_turn"]
    tables = {"table_t": lambda k: 0.5 * k - 0.4, "table_F": lambda k: 3000.0 + 10.0 * k,
              "cd_table_mach": lambda k: 0.1 * k, "cd_table_cd": lambda k: 0.3 + 0.001 * k,
              "wind_h": lambda k: 1000.0 * (k - 1) + 1.0, "wind_speed": lambda k: 0.01 * k}
    for v in settable(variables):
        if v.name in values:
            continue
        base, _, index = v.name.partition("[")
        if base in tables:
            values[v.name] = tables[base](int(index.rstrip("]")))
        elif v.type == "Boolean":
            values[v.name] = not typed_start(v)
        elif v.type == "Real":
            start = float(v.start)
            hi = float(v.max) if v.max is not None else math.inf
            x = start * 1.001 if start != 0.0 else 1e-3
            values[v.name] = x if x <= hi else start * 0.999
        else:
            raise AssertionError(f"{v.name}: no rule for a {v.type}")
    return values


def test_libcosim_sees_and_sets_every_parameter_by_name(fmu_path, variables, rocket_fmu):
    """libcosim lists every parameter and input of the FMU under its name and value
    reference, the switches as Integers; every one set by name to a value other than its
    start reaches the FMU (read back through libcosim's observer after a step), and the flight
    is fmpy's with the same values."""
    cosim = Cosim(fmu_path)
    wanted = settable(variables)
    assert {"thrust_model", "drag_model", "after_impact", "F_in", "table_F[64]", "g0"} <= {v.name for v in wanted}
    for v in wanted:
        seen = cosim.variables.get(v.name)
        assert seen is not None, f"libcosim does not list {v.name} ({v.type})"
        assert seen.reference == v.valueReference, v.name
        assert cosim.type_of(v.name) == v.type, v.name
    # The switches: every variable whose items the annotations list.
    assert {"thrust_model", "drag_model", "after_impact", "chute_trigger[1]"} <= set(rocket_fmu.items)
    for name in rocket_fmu.items:
        assert cosim.type_of(name) == "Integer", name
    values = every_value_changed(variables)
    assert set(values) == {v.name for v in wanted}
    for v in wanted:
        assert values[v.name] != typed_start(v), f"{v.name} keeps its start"
    for name, value in values.items():
        cosim.set(name, value)
    t_end = 3.0
    assert cosim.run_until(t_end), f"libcosim stopped at {cosim.time} s"
    for name, value in values.items():
        assert cosim.get(name) == value, name
    ref = fmpy_flight(rocket_fmu, values, t_end)
    assert ref["h"] > 1.0, "the set-up flies"
    for name in ("h", "V", "m", "F", "D", "mach"):
        assert cosim.get(name) == pytest.approx(ref[name], rel=1e-12, abs=1e-9), name


# ---------------------------------------------------------------------------
# after_impact = rest: the co-simulation runs to its end
# ---------------------------------------------------------------------------


def test_after_impact_rest_runs_to_the_end_and_landed(fmu_path, rocket_fmu):
    """The default rocket lands after about 110 s: with after_impact = 2 (rest) libcosim runs
    the whole 120 s, ``landed`` is true, the vehicle lies at its impact point, and the flight
    is fmpy's."""
    cosim = Cosim(fmu_path)
    cosim.set("after_impact", AFTER_IMPACT_REST)
    assert cosim.run_until(120.0), f"libcosim stopped at {cosim.time} s"
    assert cosim.time == 120.0 and not cosim.failed
    assert cosim.get("landed") is True
    assert cosim.get("h") == 0.0
    ref = fmpy_flight(rocket_fmu, {"after_impact": AFTER_IMPACT_REST}, 120.0)
    assert ref["landed"] is True
    assert abs(cosim.get("h_max") - ref["h_max"]) <= H_TOL_M
    assert abs(cosim.get("r") - ref["r"]) <= H_TOL_M, "the same impact point"


def test_after_impact_end_stops_libcosim_at_the_impact(fmu_path, rocket_fmu):
    """Why rest exists: with after_impact = 1 (end, the default) the impact's fmi2Discard is a
    failed step to libcosim, which stops the whole co-simulation there."""
    with rocket_fmu.instance() as inst:
        inst.initialize({})
        assert not inst.step_to(120.0), "the default rocket lands before 120 s"
        t_impact = inst.time
    cosim = Cosim(fmu_path)
    assert not cosim.run_until(120.0)
    assert cosim.failed
    assert t_impact - 0.1 <= cosim.time <= t_impact, (cosim.time, t_impact)


# ---------------------------------------------------------------------------
# thrust_model = table
# ---------------------------------------------------------------------------

REGRESSIVE_TABLE = {"thrust_model": THRUST_MODEL_TABLE, "table_n": 4, "after_impact": AFTER_IMPACT_REST,
                    "table_t[1]": 0.0, "table_t[2]": 0.5, "table_t[3]": 3.0, "table_t[4]": 6.16,
                    "table_F[1]": 6000.0, "table_F[2]": 5000.0, "table_F[3]": 3000.0, "table_F[4]": 1500.0}


def test_thrust_table_flies_to_fmpys_apogee(fmu_path, rocket_fmu):
    """thrust_model = 2 (table): a regressive curve flies through libcosim to fmpy's apogee
    (1e-6 m) on the same grid, an apogee the default series does not reach."""
    cosim = Cosim(fmu_path)
    for name, value in REGRESSIVE_TABLE.items():
        cosim.set(name, value)
    assert cosim.run_until(120.0), f"libcosim stopped at {cosim.time} s"
    assert cosim.get("apogee_reached") is True and cosim.get("thrust_model") == THRUST_MODEL_TABLE
    ref = fmpy_flight(rocket_fmu, REGRESSIVE_TABLE, 120.0)
    h_max = cosim.get("h_max")
    assert abs(h_max - ref["h_max"]) <= H_TOL_M, (h_max, ref["h_max"])
    assert abs(cosim.get("t_apogee") - ref["t_apogee"]) <= 1e-9
    default = fmpy_flight(rocket_fmu, {"after_impact": AFTER_IMPACT_REST}, 120.0)
    assert abs(h_max - default["h_max"]) > 1.0, "the table, not the default series, flew"


# ---------------------------------------------------------------------------
# Why the switches are Integers
# ---------------------------------------------------------------------------


def with_enumeration_types(xml: str) -> str:
    """The FMU's modelDescription.xml with the switches declared as FMI 2.0 Enumerations of
    TypeDefinitions made from the annotations (as the builds before issue 17 declared them)."""
    block = re.search(r"  <VendorAnnotations>.*?</VendorAnnotations>\n", xml, re.S)
    out = xml[:block.start()] + xml[block.end():]
    types: Dict[str, str] = {}  # one type for the elements of an array (chute_trigger[k])
    annotated = re.findall(r'<Enumeration variable="([^"]+)" name="([^"]+)">(.*?)</Enumeration>',
                           block.group(0), re.S)
    for variable, type_name, items in annotated:
        simple = f'    <SimpleType name="{type_name}">\n      <Enumeration>{items}</Enumeration>\n    </SimpleType>\n'
        assert types.setdefault(type_name, simple) == simple, type_name
        out, n = re.subn(rf'(<ScalarVariable name="{re.escape(variable)}"[^>]*>\s*)<Integer [^>]*/>',
                         rf'\1<Enumeration declaredType="{type_name}" start="1"/>', out)
        assert n == 1, variable
    # Every switch of the FMU (those of rocket_harness.fmu.annotated_items) was converted.
    assert [a[0] for a in annotated] == list(annotated_items(xml.encode()))
    at = out.index("  <LogCategories>")
    return out[:at] + "  <TypeDefinitions>\n" + "".join(types.values()) + "  </TypeDefinitions>\n" + out[at:]


def test_libcosim_ignores_fmi2_enumerations(fmu_path, tmp_path):
    """The premise, observed: the same FMU with its switches declared as FMI 2.0 Enumerations
    (fmpy's validator accepts it) loses them in libcosim, which lists every other variable."""
    from fmpy.validation import validate_fmu
    enumerations = tmp_path / "Rocket3DOF-enumerations.fmu"
    with zipfile.ZipFile(fmu_path) as z, zipfile.ZipFile(enumerations, "w", zipfile.ZIP_DEFLATED) as out:
        for info in z.infolist():
            data = z.read(info)
            if info.filename == "modelDescription.xml":
                data = with_enumeration_types(data.decode()).encode()
            out.writestr(info, data)
    assert validate_fmu(str(enumerations)) == []
    today, before = Cosim(fmu_path).variables, Cosim(str(enumerations)).variables
    with zipfile.ZipFile(fmu_path) as z:
        switches = set(annotated_items(z.read("modelDescription.xml")))
    assert {"thrust_model", "drag_model", "after_impact", "chute_trigger[1]"} <= switches
    assert switches <= set(today)
    assert set(today) - set(before) == switches
