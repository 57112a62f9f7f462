//! The exported FMI 2.0 functions: every common, co-simulation and model-exchange function
//! (fmpy resolves them all at load). Each one names itself with its `Function` token, goes through
//! `call::guarded` (instance lookup, state check, panic catch, status), turns its pointers
//! into slices and calls the safe `Instance`.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use rocket3dof_model::vars::Value;

use super::call::{guarded, handle, Handle};
use super::function::Function;
use super::instance::{CType, Instance, Interface};
use super::logger::{Category, Logger};
use super::sim::Sim;
use super::status::{Fmi2Error, Fmi2Result};
use super::types::*;
use crate::shared::ffi::{slice, slice_mut};
use crate::GUID;

fn null_argument(instance: &Instance, f: Function, what: &str) -> Fmi2Error {
    instance.error(&format!("{}: {what} is NULL", f.name()))
}

// Inquire platform and version ---------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

// Creation and destruction ------------------------------------------------------------------

/// Log through the host's logger before an instance exists.
unsafe fn log_without_instance(functions: *const CallbackFunctions, name: &str, message: &str) {
    if let Some(f) = functions.as_ref() {
        Logger::new(f.logger, f.component_environment, name, false).log(
            Status::Error,
            Category::Error,
            message,
        );
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: FmiString,
    fmu_type: c_int,
    fmu_guid: FmiString,
    _resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = match instance_name.as_ref() {
            Some(_) => CStr::from_ptr(instance_name).to_string_lossy().into_owned(),
            None => {
                log_without_instance(functions, "", "fmi2Instantiate: instanceName is NULL");
                return std::ptr::null_mut();
            }
        };
        let interface = match fmu_type {
            MODEL_EXCHANGE => Interface::ModelExchange,
            CO_SIMULATION => Interface::CoSimulation,
            _ => {
                log_without_instance(
                    functions,
                    &name,
                    &format!(
                        "fmi2Instantiate: fmuType = {fmu_type} is neither fmi2ModelExchange (0) \
                         nor fmi2CoSimulation (1)"
                    ),
                );
                return std::ptr::null_mut();
            }
        };
        let given = if fmu_guid.is_null() {
            None
        } else {
            Some(CStr::from_ptr(fmu_guid).to_string_lossy())
        };
        if given.as_deref() != Some(GUID) {
            log_without_instance(
                functions,
                &name,
                &format!(
                    "fmi2Instantiate: GUID {given:?} does not match this library's {GUID}: the \
                     modelDescription.xml belongs to another build"
                ),
            );
            return std::ptr::null_mut();
        }
        let (logger, environment) = match functions.as_ref() {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        let log = Logger::new(logger, environment, &name, logging_on != FALSE);
        Box::into_raw(Box::new(Handle::new(Instance::new(log, interface)))) as Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if let Some(h) = handle(c) {
        h.retire();
        let boxed = Box::from_raw(h as *mut Handle);
        // Dropping frees the FMU states the host did not free; never unwind into C.
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const FmiString,
) -> Status {
    let f = Function::SetDebugLogging;
    guarded(c, f, |inst| {
        let Some(list) = slice(categories, n) else {
            return Err(null_argument(inst, f, "categories"));
        };
        if list.iter().any(|p| p.is_null()) {
            return Err(null_argument(inst, f, "a category name"));
        }
        let names: Vec<&CStr> = list.iter().map(|p| CStr::from_ptr(*p)).collect();
        inst.set_debug_logging(logging_on != FALSE, &names)
    })
}

// Initialization, termination, reset --------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Component,
    tolerance_defined: Boolean,
    tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> Status {
    guarded(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(
            (tolerance_defined != FALSE).then_some(tolerance),
            start_time,
            (stop_time_defined != FALSE).then_some(stop_time),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    guarded(c, Function::EnterInitializationMode, |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    guarded(c, Function::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
    guarded(c, Function::Terminate, |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
    guarded(c, Function::Reset, |i| i.reset())
}

// Getting and setting values ----------------------------------------------------------------

unsafe fn get_values<T>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut T,
    ty: CType,
    f: Function,
    convert: impl Fn(Value) -> T,
) -> Status {
    guarded(c, f, |inst| {
        let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
            return Err(null_argument(inst, f, "vr or value"));
        };
        inst.get(vrs, out, ty, f, convert)
    })
}

unsafe fn set_values<T: Copy>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const T,
    ty: CType,
    f: Function,
    convert: impl Fn(T) -> Value,
) -> Status {
    guarded(c, f, |inst| {
        let (Some(vrs), Some(values)) = (slice(vr, n), slice(value, n)) else {
            return Err(null_argument(inst, f, "vr or value"));
        };
        let values: Vec<Value> = values.iter().map(|v| convert(*v)).collect();
        inst.set(vrs, &values, ty, f)
    })
}

fn integer_of(v: Value) -> Integer {
    match v {
        Value::Integer(i) => i,
        other => other.as_f64() as Integer,
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Real,
) -> Status {
    get_values(
        c,
        vr,
        n,
        value,
        CType::Real,
        Function::GetReal,
        Value::as_f64,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Integer,
) -> Status {
    get_values(
        c,
        vr,
        n,
        value,
        CType::Integer,
        Function::GetInteger,
        integer_of,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Boolean,
) -> Status {
    get_values(c, vr, n, value, CType::Boolean, Function::GetBoolean, |v| {
        (v.as_f64() != 0.0) as Boolean
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut FmiString,
) -> Status {
    no_strings(c, vr, n, value as *const FmiString, Function::GetString)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Real,
) -> Status {
    set_values(c, vr, n, value, CType::Real, Function::SetReal, Value::Real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Integer,
) -> Status {
    set_values(
        c,
        vr,
        n,
        value,
        CType::Integer,
        Function::SetInteger,
        Value::Integer,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Boolean,
) -> Status {
    set_values(c, vr, n, value, CType::Boolean, Function::SetBoolean, |b| {
        Value::Boolean(b != FALSE)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const FmiString,
) -> Status {
    no_strings(c, vr, n, value, Function::SetString)
}

/// The FMU has no String variables: an empty call succeeds, any value reference is refused.
unsafe fn no_strings(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const FmiString,
    f: Function,
) -> Status {
    guarded(c, f, |inst| {
        let (Some(vrs), Some(_)) = (slice(vr, n), slice(value, n)) else {
            return Err(null_argument(inst, f, "vr or value"));
        };
        match vrs.first() {
            None => Ok(()),
            Some(vr) => Err(inst.error(&format!(
                "{}: value reference {vr} is not a String (this FMU has no String variables)",
                f.name()
            ))),
        }
    })
}

// FMU state ----------------------------------------------------------------------------------

/// Run `body` on the FMU state pointer in `*state` (NULL or one of ours), writing back what
/// it leaves there.
unsafe fn with_state_slot(
    inst: &mut Instance,
    f: Function,
    state: *mut FmuStatePtr,
    body: impl FnOnce(&mut Instance, &mut *mut Sim) -> Fmi2Result,
) -> Fmi2Result {
    let Some(slot) = state.as_mut() else {
        return Err(null_argument(inst, f, "FMUstate"));
    };
    let mut p = *slot as *mut Sim;
    let r = body(inst, &mut p);
    *slot = p as FmuStatePtr;
    r
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuStatePtr) -> Status {
    let f = Function::GetFmuState;
    guarded(c, f, |inst| {
        with_state_slot(inst, f, state, |i, p| i.get_fmu_state(p))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuStatePtr) -> Status {
    guarded(c, Function::SetFmuState, |inst| {
        inst.set_fmu_state(state as *mut Sim)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuStatePtr) -> Status {
    let f = Function::FreeFmuState;
    guarded(c, f, |inst| {
        with_state_slot(inst, f, state, |i, p| i.free_fmu_state(p))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuStatePtr,
    size: *mut usize,
) -> Status {
    let f = Function::SerializedFmuStateSize;
    guarded(c, f, |inst| match size.as_mut() {
        None => Err(null_argument(inst, f, "size")),
        Some(size) => inst.serialized_size(state as *mut Sim, size),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuStatePtr,
    bytes: *mut Byte,
    size: usize,
) -> Status {
    let f = Function::SerializeFmuState;
    guarded(c, f, |inst| match slice_mut(bytes as *mut u8, size) {
        None => Err(null_argument(inst, f, "serializedState")),
        Some(buf) => inst.serialize(state as *mut Sim, buf),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuStatePtr,
) -> Status {
    let f = Function::DeSerializeFmuState;
    guarded(c, f, |inst| {
        let (Some(buf), Some(_)) = (slice(bytes as *const u8, size), state.as_ref()) else {
            return Err(null_argument(inst, f, "serializedState or FMUstate"));
        };
        with_state_slot(inst, f, state, |i, p| i.deserialize(buf, p))
    })
}

// Not provided (capability flags false) -----------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const Real,
    _dv_unknown: *mut Real,
) -> Status {
    let f = Function::GetDirectionalDerivative;
    guarded(c, f, |inst| {
        inst.unsupported(f, "providesDirectionalDerivative is false")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const Integer,
    _value: *const Real,
) -> Status {
    let f = Function::SetRealInputDerivatives;
    guarded(c, f, |inst| {
        inst.unsupported(f, "canInterpolateInputs is false")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const Integer,
    _value: *mut Real,
) -> Status {
    let f = Function::GetRealOutputDerivatives;
    guarded(c, f, |inst| {
        inst.unsupported(f, "maxOutputDerivativeOrder is 0")
    })
}

// Co-simulation stepping --------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    current_communication_point: Real,
    communication_step_size: Real,
    _no_set_fmu_state_prior_to_current_point: Boolean,
) -> Status {
    guarded(c, Function::DoStep, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
    let f = Function::CancelStep;
    // Never reached past the state check: no state allows it.
    guarded(c, f, |inst| {
        inst.unsupported(f, "doStep never runs asynchronously")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, _kind: c_int, _value: *mut Status) -> Status {
    guarded(c, Function::GetStatus, |inst| {
        Err(inst.status_not_available(
            "fmi2GetStatus: doStep never returns fmi2Pending, so there is no asynchronous status",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut Real) -> Status {
    let f = Function::GetRealStatus;
    guarded(c, f, |inst| match value.as_mut() {
        None => Err(null_argument(inst, f, "value")),
        Some(v) => inst.real_status(kind, v),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    _kind: c_int,
    _value: *mut Integer,
) -> Status {
    guarded(c, Function::GetIntegerStatus, |inst| {
        Err(inst.status_not_available("fmi2GetIntegerStatus: no integer status kinds exist"))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> Status {
    let f = Function::GetBooleanStatus;
    guarded(c, f, |inst| match value.as_mut() {
        None => Err(null_argument(inst, f, "value")),
        Some(v) => inst.boolean_status(kind, v),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    _kind: c_int,
    _value: *mut FmiString,
) -> Status {
    guarded(c, Function::GetStringStatus, |inst| {
        Err(inst.status_not_available(
            "fmi2GetStringStatus: fmi2PendingStatus is never available: doStep is synchronous",
        ))
    })
}

// Model exchange ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Component) -> Status {
    guarded(c, Function::EnterEventMode, |inst| inst.enter_event_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Component, info: *mut EventInfo) -> Status {
    let f = Function::NewDiscreteStates;
    guarded(c, f, |inst| match info.as_mut() {
        None => Err(null_argument(inst, f, "fmi2EventInfo")),
        Some(info) => inst.new_discrete_states(info),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> Status {
    guarded(c, Function::EnterContinuousTimeMode, |inst| {
        inst.enter_continuous_time_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Component,
    _no_set_fmu_state_prior_to_current_point: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> Status {
    let f = Function::CompletedIntegratorStep;
    guarded(c, f, |inst| {
        let (Some(enter), Some(terminate)) =
            (enter_event_mode.as_mut(), terminate_simulation.as_mut())
        else {
            return Err(null_argument(
                inst,
                f,
                "enterEventMode or terminateSimulation",
            ));
        };
        inst.completed_integrator_step()?;
        // Every event is a state or time event the host locates: none at a step's end.
        (*enter, *terminate) = (FALSE, FALSE);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Component, time: Real) -> Status {
    guarded(c, Function::SetTime, |inst| inst.set_time(time))
}

/// A model-exchange call that reads or writes an array of `n` reals.
unsafe fn me_array(
    c: Component,
    f: Function,
    what: &str,
    p: *mut Real,
    n: usize,
    body: impl FnOnce(&mut Instance, &mut [Real]) -> Fmi2Result,
) -> Status {
    guarded(c, f, |inst| match slice_mut(p, n) {
        None => Err(null_argument(inst, f, what)),
        Some(values) => body(inst, values),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Component,
    x: *const Real,
    nx: usize,
) -> Status {
    let f = Function::SetContinuousStates;
    guarded(c, f, |inst| match slice(x, nx) {
        None => Err(null_argument(inst, f, "x")),
        Some(x) => inst.set_continuous_states(x),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(c: Component, dx: *mut Real, nx: usize) -> Status {
    me_array(
        c,
        Function::GetDerivatives,
        "derivatives",
        dx,
        nx,
        |i, v| i.get_derivatives(v),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: Component, z: *mut Real, ni: usize) -> Status {
    me_array(
        c,
        Function::GetEventIndicators,
        "eventIndicators",
        z,
        ni,
        |i, v| i.get_event_indicators(v),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: Component, x: *mut Real, nx: usize) -> Status {
    me_array(c, Function::GetContinuousStates, "x", x, nx, |i, v| {
        i.get_continuous_states(v)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Component,
    x_nominal: *mut Real,
    nx: usize,
) -> Status {
    me_array(
        c,
        Function::GetNominalsOfContinuousStates,
        "x_nominal",
        x_nominal,
        nx,
        |i, v| i.get_nominals(v),
    )
}
