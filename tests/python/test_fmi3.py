"""The FMI 3.0 archive, target/fmu/Rocket3DOF-fmi3.fmu (co-simulation and Model Exchange),
through two hosts.

* fmpy's validator finds nothing in it; its model description declares the FMI 2.0 FMU's
  variables with the same value references (an array: its first element's), one independent
  variable `time`, and the same library exports every function of the standard's
  fmi3Functions.h;
* fmpy's simulate_fmu (FMI 3.0 co-simulation) flies three vehicles -- the paper's default
  rocket, a table thrust set through the arrays table_t and table_F, a Fourier series set
  through the arrays a and b -- to the FMI 2.0 archive's apogee, flown in the same test through
  fmpy (the same library, integrator and communication grid: equal to rounding, 1e-9 m);
* fmi-sim (a second, independent host, the rust-fmi project's simulator) flies the FMI 3.0
  archive to the same apogee. fmi-sim 0.7 reads every output with one fmi3GetFloat64 of one
  value, which an array output refuses (nValues must count its elements), so it flies a copy
  of the archive whose model description leaves out the array outputs (dh_max_da,
  dh_max_db, dh_max_dtable_F, t_deploy, ...): the same library and instantiation token;
* the packaged library through ctypes alone: arrays with a wrong count and NaN refused with
  the variable named, a flight to terminateSimulation; and through fmpy's FMU3Slave by hand:
  arrays, an enumeration through Int64, FMU states serialized and restored;
* Model Exchange: the model description declares the FMI 2.0 states with their der(x)
  variables and the event indicators as variables; fmpy's CVode (rel_tol 1e-10)
  integrates five vehicles -- the three above, a wind profile set through the arrays wind_h
  and wind_speed off a rail, a table thrust with a headwind off a rail -- to the FMI 2.0
  co-simulation apogee at rel_tol 1e-13 within 1 mm, stopping at terminateSimulation;
  sensitivities = true is refused with the reason; fmi-sim's model-exchange mode (forward
  Euler) flies it to an apogee that converges to the same one at first order.
"""

from __future__ import annotations

import ctypes
import math
import re
import subprocess
import zipfile
from functools import lru_cache
from pathlib import Path

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from rocket_harness.paths import require_fmu, require_fmu3
from rocket_harness.paths import fmi_sim

# Every function of fmi3Functions.h (FMI 3.0.2), in the header's order.
FMI3_FUNCTIONS = """
fmi3GetVersion fmi3SetDebugLogging fmi3InstantiateModelExchange fmi3InstantiateCoSimulation
fmi3InstantiateScheduledExecution fmi3FreeInstance fmi3EnterInitializationMode
fmi3ExitInitializationMode fmi3EnterEventMode fmi3Terminate fmi3Reset fmi3GetFloat32
fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8 fmi3GetInt16 fmi3GetUInt16 fmi3GetInt32 fmi3GetUInt32
fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString fmi3GetBinary fmi3GetClock
fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt8 fmi3SetUInt8 fmi3SetInt16 fmi3SetUInt16 fmi3SetInt32
fmi3SetUInt32 fmi3SetInt64 fmi3SetUInt64 fmi3SetBoolean fmi3SetString fmi3SetBinary fmi3SetClock
fmi3GetNumberOfVariableDependencies fmi3GetVariableDependencies fmi3GetFMUState fmi3SetFMUState
fmi3FreeFMUState fmi3SerializedFMUStateSize fmi3SerializeFMUState fmi3DeserializeFMUState
fmi3GetDirectionalDerivative fmi3GetAdjointDerivative fmi3EnterConfigurationMode
fmi3ExitConfigurationMode fmi3GetIntervalDecimal fmi3GetIntervalFraction fmi3GetShiftDecimal
fmi3GetShiftFraction fmi3SetIntervalDecimal fmi3SetIntervalFraction fmi3SetShiftDecimal
fmi3SetShiftFraction fmi3EvaluateDiscreteStates fmi3UpdateDiscreteStates
fmi3EnterContinuousTimeMode fmi3CompletedIntegratorStep fmi3SetTime fmi3SetContinuousStates
fmi3GetContinuousStateDerivatives fmi3GetEventIndicators fmi3GetContinuousStates
fmi3GetNominalsOfContinuousStates fmi3GetNumberOfEventIndicators
fmi3GetNumberOfContinuousStates fmi3EnterStepMode fmi3GetOutputDerivatives fmi3DoStep
fmi3ActivateModelPartition
""".split()

STOP, DT = 200.0, 0.1


@pytest.fixture(scope="module")
def fmu2() -> str:
    try:
        return str(require_fmu())
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


@pytest.fixture(scope="module")
def fmu3() -> str:
    try:
        return str(require_fmu3())
    except FileNotFoundError as e:
        pytest.fail(str(e), pytrace=False)


def test_fmpy_validates_the_fmi3_archive(fmu3):
    assert len(FMI3_FUNCTIONS) == 75
    assert validate_fmu(fmu3) == []


SWITCHES = ("thrust_model", "drag_model", "after_impact", "chute_trigger")


def test_the_fmi3_variables_are_the_fmi2_ones(fmu2, fmu3):
    md2, md3 = read_model_description(fmu2), read_model_description(fmu3)
    assert md3.fmiVersion == "3.0"
    assert md3.coSimulation.modelIdentifier == "Rocket3DOF"
    v3 = {v.name: v for v in md3.modelVariables}
    independent = [v for v in md3.modelVariables if v.causality == "independent"]
    assert [v.name for v in independent] == ["time"]
    assert independent[0].valueReference == 100000
    # Each FMI 2.0 scalar `x` is FMI 3.0 `x` with its value reference; the elements `x[k]`
    # are the array `x`, whose value reference is `x[1]`'s and whose length is the largest k.
    lengths: dict[str, int] = {}
    for v in md2.modelVariables:
        m = re.fullmatch(r"(\w+)\[(\d+)\]", v.name)
        name, k = (m.group(1), int(m.group(2))) if m else (v.name, 1)
        assert name in v3, name
        # The switches are FMI 2.0 Integers (for libcosim, which ignores Enumerations) and
        # FMI 3.0 Enumerations.
        want = "Enumeration" if name in SWITCHES else {"Real": "Float64",
                                                        "Integer": "Int32"}.get(v.type, v.type)
        assert v3[name].type == want, name
        if k == 1:
            assert v3[name].valueReference == v.valueReference, name
        lengths[name] = max(lengths.get(name, 0), k)
    for name, n in lengths.items():
        dims = [int(d.start) for d in v3[name].dimensions]
        assert dims == ([n] if n > 1 else []), (name, dims)
    # Beyond the FMI 2.0 variables: time, and the event indicators, which FMI 3.0 declares as
    # variables (FMI 2.0 counts them in numberOfEventIndicators).
    indicators = {u.variable.name for u in md3.eventIndicators}
    assert len(indicators) == md2.numberOfEventIndicators
    assert all(n.startswith("event_indicator.") for n in indicators)
    assert set(v3) == set(lengths) | {"time"} | indicators
    vrs = [v.valueReference for v in md3.modelVariables]
    assert len(vrs) == len(set(vrs)), "value references are unique"
    # Units come with the declared types (one Float64Type per unit), as fmi-sim needs.
    def unit(v):
        return v.unit or (v.declaredType.unit if v.declaredType is not None else None)

    assert (unit(v3["h"]), unit(v3["gamma0"]), unit(v3["a"])) == ("m", "rad", "N")
    assert v3["gamma0"].declaredType.displayUnit == "deg"
    for v in md2.modelVariables:
        name = re.sub(r"\[\d+\]$", "", v.name)
        assert unit(v3[name]) == v.unit, name


def test_one_library_exports_every_fmi3_function_and_the_fmi2_ones(fmu2, fmu3, tmp_path):
    d2 = Path(extract(fmu2, str(tmp_path / "fmi2")))
    d3 = Path(extract(fmu3, str(tmp_path / "fmi3")))
    so2 = d2 / "binaries" / "linux64" / "Rocket3DOF.so"
    so3 = d3 / "binaries" / "x86_64-linux" / "Rocket3DOF.so"
    assert so2.read_bytes() == so3.read_bytes(), "the same library in both archives"
    lib = ctypes.CDLL(str(so3))
    missing = [f for f in FMI3_FUNCTIONS if not hasattr(lib, f)]
    assert missing == []
    assert hasattr(lib, "fmi2DoStep") and hasattr(lib, "fmi2Instantiate")
    lib.fmi3GetVersion.restype = ctypes.c_char_p
    assert lib.fmi3GetVersion() == b"3.0"


def regressive_table():
    """A 4-point regressive motor as FMI 3.0 arrays and as FMI 2.0 elements."""
    t, f = [0.0, 1.0, 3.0, 6.0], [6000.0, 4000.0, 2500.0, 1500.0]
    fmi3 = {"thrust_model": 2, "table_n": 4, "table_t": t + [0.0] * 60, "table_F": f + [0.0] * 60}
    fmi2 = {"thrust_model": 2, "table_n": 4}
    for k in range(4):
        fmi2[f"table_t[{k + 1}]"] = t[k]
        fmi2[f"table_F[{k + 1}]"] = f[k]
    return fmi3, fmi2


def fourier():
    """A rippled Fourier thrust through the arrays a and b."""
    a = [500.0, -200.0] + [0.0] * 10
    b = [300.0, 0.0, -150.0] + [0.0] * 9
    fmi2 = {f"a[{k + 1}]": x for k, x in enumerate(a) if x}
    fmi2.update({f"b[{k + 1}]": x for k, x in enumerate(b) if x})
    return {"a": a, "b": b}, fmi2


VEHICLES = {
    "paper default": ({}, {}),
    "table thrust (arrays table_t, table_F)": regressive_table(),
    "Fourier series (arrays a, b)": fourier(),
}

DEFAULT_H_MAX = 12694.372  # the README's neutral apogee, m


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_fmi3_co_simulation_flies_to_the_fmi2_apogee(fmu2, fmu3, vehicle):
    start3, start2 = VEHICLES[vehicle]
    out = ["h_max", "t_apogee", "h", "landed"]
    r3 = simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=STOP, output_interval=DT,
                      start_values=start3, output=out)
    r2 = simulate_fmu(fmu2, fmi_type="CoSimulation", stop_time=STOP, output_interval=DT,
                      start_values=start2, output=out)
    h3, h2 = r3["h_max"][-1], r2["h_max"][-1]
    print(f"{vehicle}: h_max FMI 3.0 {h3!r} m, FMI 2.0 {h2!r} m, difference {h3 - h2:.3e} m")
    assert abs(h3 - h2) <= 1e-9, (h3, h2)
    assert abs(r3["t_apogee"][-1] - r2["t_apogee"][-1]) <= 1e-9
    # Both stopped at ground impact: FMI 3.0 through terminateSimulation, well before 200 s.
    assert r3["landed"][-1] and r2["landed"][-1]
    assert r3["time"][-1] < STOP - 50
    if start3:
        # A thousand times the tolerance: the arrays took effect.
        assert abs(h3 - DEFAULT_H_MAX) > 1.0, "the arrays took effect"
    else:
        assert abs(h3 - DEFAULT_H_MAX) < 5e-3


def without_array_outputs(fmu3: str, path: Path) -> str:
    """A copy of the archive for fmi-sim 0.7: the model description without the array
    outputs (and their ModelStructure entries), everything else byte for byte."""
    with zipfile.ZipFile(fmu3) as z:
        xml = z.read("modelDescription.xml").decode()
        arrays = re.findall(r'<Float64 name="(\w+)" valueReference="(\d+)"[^>]*causality="output"'
                            r'[^>]*>\s*<Dimension start="\d+"/>\s*</Float64>', xml)
        # Every array output, as fmpy reads the model description (and no other variable).
        md = read_model_description(fmu3)
        assert [a[0] for a in arrays] == [v.name for v in md.modelVariables
                                          if v.causality == "output" and v.dimensions]
        assert {"dh_max_da", "dh_max_db", "dh_max_dtable_F", "t_deploy"} <= {a[0] for a in arrays}
        for name, vr in arrays:
            xml = re.sub(rf'\s*<Float64 name="{name}" valueReference="{vr}"[^>]*>\s*'
                         r'<Dimension start="\d+"/>\s*</Float64>', "", xml)
            xml = re.sub(rf'\s*<(Output|InitialUnknown) valueReference="{vr}"/>', "", xml)
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as out:
            for info in z.infolist():
                out.writestr(info, xml if info.filename == "modelDescription.xml" else z.read(info))
    return str(path)


FMI_SIM_CASES = {
    "default": {},
    "heavier": {"m0": 40.0},
    "drag and a 3 m rail": {"CD": 0.35, "rail_length": 3.0},
}


@pytest.mark.parametrize("case", FMI_SIM_CASES)
def test_fmi_sim_flies_the_fmi3_archive_to_the_same_apogee(fmu2, fmu3, tmp_path, case):
    start = FMI_SIM_CASES[case]
    model = without_array_outputs(fmu3, tmp_path / "Rocket3DOF-fmi3.fmu")
    out = tmp_path / "fmi_sim.csv"
    args = [fmi_sim(), "--model", model, "-o", str(out), "co-simulation", "-f", str(STOP),
            "--step", str(DT), "--output-interval", str(DT)]
    for name, value in start.items():
        args += ["--init-values", f"{name}={value}"]
    run = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    with out.open() as f:
        header, *rows = f.read().splitlines()
    last = dict(zip(header.split(","), rows[-1].split(",")))
    # fmi-sim stops at terminateSimulation (ground impact) and records the outputs before that
    # last step: h_max, located at apogee about 50 s earlier, is final by then.
    assert float(last["time"]) < STOP - 50
    assert last["apogee_reached"] == "true"
    r2 = simulate_fmu(fmu2, stop_time=STOP, output_interval=DT, start_values=start,
                      output=["h_max"])
    h_sim, h2 = float(last["h_max"]), r2["h_max"][-1]
    print(f"{case}: h_max fmi-sim FMI 3.0 {h_sim!r} m, fmpy FMI 2.0 {h2!r} m")
    assert abs(h_sim - h2) <= 1e-9, (h_sim, h2)


def test_the_packaged_library_through_ctypes(fmu3, tmp_path):
    """The packaged .so called with ctypes alone (C `bool`, `size_t`, the four-argument
    logger): an array with a wrong count and a NaN are refused with the variable named, and
    a flight ends with terminateSimulation at lastSuccessfulTime before the step's end."""
    from ctypes import (CFUNCTYPE, POINTER, byref, c_bool, c_char_p, c_double, c_int, c_size_t,
                        c_uint, c_void_p)
    d = Path(extract(fmu3, str(tmp_path / "fmi3")))
    lib = ctypes.CDLL(str(d / "binaries" / "x86_64-linux" / "Rocket3DOF.so"))
    token = read_model_description(fmu3).guid  # fmpy keeps instantiationToken as guid
    messages = []
    Logger = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
    logger = Logger(lambda env, status, cat, msg: messages.append((status, cat.decode(), msg.decode())))
    lib.fmi3InstantiateCoSimulation.restype = c_void_p
    lib.fmi3InstantiateCoSimulation.argtypes = [c_char_p, c_char_p, c_char_p, c_bool, c_bool, c_bool,
                                                c_bool, c_void_p, c_size_t, c_void_p, Logger, c_void_p]
    set_f64 = lib.fmi3SetFloat64
    set_f64.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double), c_size_t]
    get_f64 = lib.fmi3GetFloat64
    get_f64.argtypes = [c_void_p, POINTER(c_uint), c_size_t, POINTER(c_double), c_size_t]
    for name in ("fmi3Reset", "fmi3ExitInitializationMode", "fmi3Terminate"):
        getattr(lib, name).argtypes = [c_void_p]
    lib.fmi3EnterInitializationMode.argtypes = [c_void_p, c_bool, c_double, c_double, c_bool, c_double]
    lib.fmi3DoStep.argtypes = [c_void_p, c_double, c_double, c_bool, POINTER(c_bool), POINTER(c_bool),
                               POINTER(c_bool), POINTER(c_double)]
    lib.fmi3FreeInstance.argtypes = [c_void_p]

    inst = lib.fmi3InstantiateCoSimulation(b"ctypes", token.encode(), None, False, False, False, False,
                                           None, 0, None, logger, None)
    assert inst
    vr = lambda *v: (c_uint * len(v))(*v)  # noqa: E731
    doubles = lambda v: (c_double * len(v))(*v)  # noqa: E731
    assert set_f64(inst, vr(20), 1, doubles([1.0] * 11), 11) == 3
    assert messages[-1][0] == 3 and "nValues = 11" in messages[-1][2] and "a 12" in messages[-1][2]
    assert lib.fmi3Reset(inst) == 0
    assert set_f64(inst, vr(0), 1, doubles([float("nan")]), 1) == 3
    assert "m0" in messages[-1][2] and "finite" in messages[-1][2]
    assert lib.fmi3Reset(inst) == 0
    a = [400.0, -100.0] + [0.0] * 10
    assert set_f64(inst, vr(20), 1, doubles(a), 12) == 0
    back = doubles([0.0] * 13)
    assert get_f64(inst, vr(19, 20), 2, back, 13) == 0
    assert list(back)[1:] == a
    assert lib.fmi3EnterInitializationMode(inst, False, 0.0, 0.0, False, 0.0) == 0
    assert lib.fmi3ExitInitializationMode(inst) == 0
    event, terminate, early, last = c_bool(True), c_bool(False), c_bool(True), c_double(0.0)
    t, h = 0.0, 7.0
    while True:
        status = lib.fmi3DoStep(inst, t, h, True, byref(event), byref(terminate), byref(early),
                                byref(last))
        assert status == 0, messages[-1:]
        assert not event.value and not early.value
        if terminate.value:
            break
        assert last.value == t + h
        t += h
    assert t < last.value < t + h
    h_vr = vr(277, 100000)
    out = doubles([1.0, 0.0])
    assert get_f64(inst, h_vr, 2, out, 2) == 0
    assert out[0] == 0.0 and out[1] == last.value, "on the ground at the impact time"
    assert lib.fmi3Terminate(inst) == 0
    lib.fmi3FreeInstance(inst)


def test_fmpy_fmu3slave_fmu_states_and_arrays(fmu3, tmp_path):
    """fmpy's own FMI 3.0 wrapper, driven by hand: arrays by value reference with nValues,
    an FMU state taken at 20 s, serialized and restored, flies to the same apogee and end."""
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(fmu3)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu3, str(tmp_path / "x")),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="by hand")
    s.instantiate()
    a = [250.0 * (-1) ** k for k in range(12)]
    s.setFloat64([vr["a"]], a)
    assert list(s.getFloat64([vr["a"]], nValues=12)) == a
    assert list(s.getInt64([vr["thrust_model"]])) == [1]
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()

    def fly(t, h):
        while True:
            event, terminate, early, last = s.doStep(t, h)
            assert not event and not early
            if terminate:
                return s.getFloat64([vr["h_max"]])[0], last
            t += h

    for k in range(20):
        assert s.doStep(float(k), 1.0)[1] is False
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    first = fly(20.0, 0.5)
    s.setFMUState(state)
    assert fly(20.0, 0.5) == first
    again = s.deserializeFMUState(blob)
    s.setFMUState(again)
    assert s.getFloat64([vr["time"]])[0] == 20.0
    assert fly(20.0, 0.5) == first
    s.freeFMUState(again)
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()
    assert 0.0 < first[1] < 200.0 and first[0] > 1000.0


# FMI 3.0 Model Exchange ------------------------------------------------------------------------

def wind_and_rail():
    """A wind profile through the arrays wind_h and wind_speed, off a 5 m rail at 84 deg."""
    h, v = [0.0, 500.0, 2000.0, 6000.0], [2.0, 9.0, 15.0, 25.0]
    common = {"wind_n": 4, "rail_length": 5.0, "gamma0": math.radians(84.0)}
    fmi3 = {**common, "wind_h": h + [0.0] * 12, "wind_speed": v + [0.0] * 12}
    fmi2 = dict(common)
    for k in range(4):
        fmi2[f"wind_h[{k + 1}]"] = h[k]
        fmi2[f"wind_speed[{k + 1}]"] = v[k]
    return fmi3, fmi2


def table_headwind_rail():
    """The table thrust with a headwind that grows with height, off a 6 m rail."""
    t3, t2 = regressive_table()
    w3, w2 = wind_and_rail()
    h, v = [0.0, 3000.0], [-6.0, -20.0]
    w3 = {**w3, "wind_n": 2, "wind_h": h + [0.0] * 14, "wind_speed": v + [0.0] * 14,
          "rail_length": 6.0, "gamma0": math.radians(86.0)}
    w2 = {"wind_n": 2, "rail_length": 6.0, "gamma0": math.radians(86.0),
          "wind_h[1]": h[0], "wind_h[2]": h[1], "wind_speed[1]": v[0], "wind_speed[2]": v[1]}
    return {**t3, **w3}, {**t2, **w2}


ME_VEHICLES = {
    **VEHICLES,
    "wind profile (arrays wind_h, wind_speed) and a rail": wind_and_rail(),
    "table thrust, headwind and a rail": table_headwind_rail(),
}

H_MAX_TOL_ME = 1e-3  # issue 17: 1 mm


def test_the_fmi3_archive_declares_model_exchange(fmu2, fmu3):
    md, md2 = read_model_description(fmu3), read_model_description(fmu2)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    assert md.modelExchange.needsCompletedIntegratorStep
    # The FMI 2.0 states, in the same order, each with its der(x) variable.
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == ["downrange", "h", "vx", "vz", "m", "negative_impulse", "crossrange", "vy"]
    assert states == [d.variable.derivative.name for d in md2.derivatives]
    assert [d.variable.name for d in md.derivatives] == [f"der({x})" for x in states]
    # The event indicators are variables of FMI 3.0, with value references of their own,
    # consecutive from 100001 (after `time`), as many as FMI 2.0's numberOfEventIndicators.
    names = [e.variable.name for e in md.eventIndicators]
    assert len(names) == md2.numberOfEventIndicators
    assert all(n.startswith("event_indicator.") for n in names)
    assert [e.variable.valueReference for e in md.eventIndicators] == \
        list(range(100001, 100001 + len(names)))
    vrs = [v.valueReference for v in md.modelVariables]
    assert len(vrs) == len(set(vrs))


@lru_cache(maxsize=None)
def fmi2_reference(fmu2: str, vehicle: str):
    """The FMI 2.0 co-simulation flight at rel_tol 1e-13 (converged well below 1 mm)."""
    start2 = ME_VEHICLES[vehicle][1]
    r = simulate_fmu(fmu2, fmi_type="CoSimulation", stop_time=STOP, output_interval=DT,
                     start_values={**start2, "rel_tol": 1e-13},
                     output=["h_max", "t_apogee", "v_rail", "t_impact", "landed"])
    return r[-1]


@pytest.mark.parametrize("vehicle", ME_VEHICLES)
def test_fmi3_model_exchange_flies_to_the_fmi2_co_simulation_apogee(fmu2, fmu3, vehicle):
    """fmpy's CVode (rel_tol 1e-10) integrates the FMI 3.0 Model Exchange equations to the
    FMI 2.0 co-simulation apogee within 1 mm, and stops at ground impact through
    terminateSimulation from fmi3UpdateDiscreteStates."""
    start3 = ME_VEHICLES[vehicle][0]
    ref2 = fmi2_reference(fmu2, vehicle)
    r3 = simulate_fmu(fmu3, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                      stop_time=STOP, start_values=start3,
                      output=["h_max", "t_apogee", "v_rail", "apogee_reached"])
    last = r3[-1]
    h3, h2 = float(last["h_max"]), float(ref2["h_max"])
    print(f"{vehicle}: h_max FMI 3.0 ME {h3!r} m, FMI 2.0 CS {h2!r} m, difference {h3 - h2:.3e} m")
    assert abs(h3 - h2) <= H_MAX_TOL_ME, (h3, h2)
    assert abs(last["t_apogee"] - ref2["t_apogee"]) <= 1e-4
    assert math.isclose(last["v_rail"], ref2["v_rail"], rel_tol=1e-6)
    assert last["apogee_reached"] and ref2["landed"]
    # terminateSimulation at the impact: fmpy's last row is there.
    assert abs(last["time"] - ref2["t_impact"]) <= 1e-4, (last["time"], ref2["t_impact"])
    if start3:
        # A thousand times the tolerance: the arrays took effect.
        assert abs(h3 - DEFAULT_H_MAX) > 1.0, "the arrays took effect"


def test_sensitivities_are_refused_in_fmi3_model_exchange(fmu3):
    messages = []

    def logger(*args):
        messages.append(args[-1].decode() if isinstance(args[-1], bytes) else str(args[-1]))

    with pytest.raises(Exception):
        simulate_fmu(fmu3, fmi_type="ModelExchange", solver="CVode", stop_time=10.0,
                     start_values={"sensitivities": True}, logger=logger)
    text = "\n".join(messages)
    assert "sensitivities" in text and "co-simulation only" in text, text


def test_fmi_sim_flies_fmi3_model_exchange(fmu2, fmu3, tmp_path):
    """fmi-sim 0.7's model-exchange mode integrates with forward Euler at the output interval:
    it flies the FMI 3.0 Model Exchange archive (the copy without the array outputs, as for
    co-simulation) to ground impact, and its apogee converges to the FMI 2.0 co-simulation
    one at first order -- ten times closer for a ten times smaller step, within a metre at
    1 ms (1 mm would take a million times more Euler steps than that)."""
    model = without_array_outputs(fmu3, tmp_path / "Rocket3DOF-fmi3.fmu")
    h2 = float(fmi2_reference(fmu2, "paper default")["h_max"])
    errors = []
    for step in (0.01, 0.001):
        out = tmp_path / f"me_{step}.csv"
        run = subprocess.run([fmi_sim(), "--model", model, "-o", str(out), "model-exchange",
                              "-f", str(STOP), "--output-interval", str(step), "-n", "1000000"],
                             capture_output=True, text=True, timeout=300)
        assert run.returncode == 0, run.stderr
        with out.open() as f:
            header, *rows = f.read().splitlines()
        last = dict(zip(header.split(","), rows[-1].split(",")))
        # Stopped by terminateSimulation at the impact, not at the stop time.
        assert 100.0 < float(last["time"]) < STOP - 50, last["time"]
        assert last["apogee_reached"] == "true"
        errors.append(float(last["h_max"]) - h2)
        print(f"fmi-sim ME, Euler step {step} s: h_max {last['h_max']} m, "
              f"FMI 2.0 CS {h2!r} m, difference {errors[-1]:.3e} m")
    assert abs(errors[1]) < 1.0, errors
    assert 5.0 < errors[0] / errors[1] < 20.0, errors
