//! The exported FMI 2.0 functions: every common and co-simulation function (fmpy resolves
//! them all at load). Each one checks its pointers, turns them into slices, and calls the
//! safe `Instance` inside `catch_unwind`, so no panic crosses the C ABI.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicUsize, Ordering};

use super::instance::{Call, Instance, Sim, State};
use super::logger::{Category, Logger};
use super::types::*;
use crate::model_description::{guid, MODEL_IDENTIFIER};
use crate::vars::{Type, Value};

/// Instances alive in this process, so that the library's unload knows whether a host
/// thread may still be inside the FMU (a count for that only: no instance state is global).
static LIVE_INSTANCES: AtomicUsize = AtomicUsize::new(0);

/// Runs when the host unloads the library (dlclose) and at process exit. Rust does not drop
/// statics, so the variable table built on first use would be lost with every load; it is
/// freed here unless an instance is still alive (then a thread of the host may still be in
/// an FMU call, so it is left alone: a host that never frees its instances leaks anyway).
#[cfg(target_os = "linux")]
extern "C" fn unload() {
    if LIVE_INSTANCES.load(Ordering::SeqCst) == 0 {
        // SAFETY: no instance is alive, so no FMU call holds a reference into the table.
        unsafe { crate::vars::free_table() };
    }
}

#[cfg(target_os = "linux")]
#[used]
#[link_section = ".fini_array"]
static UNLOAD: extern "C" fn() = unload;

/// Marks a live instance; cleared when it is freed, so a stale pointer is refused.
const MAGIC: u64 = 0x5233_444f_465f_4649; // "R3DOF_FI"

struct Handle {
    magic: u64,
    instance: Instance,
}

/// The instance behind a component pointer, or None for NULL or a freed instance.
unsafe fn handle<'a>(c: Component) -> Option<&'a mut Handle> {
    let h = (c as *mut Handle).as_mut()?;
    (h.magic == MAGIC).then_some(h)
}

/// Run `f` on the instance; a panic becomes fmi2Error with a log message and the Error state.
fn guarded(c: Component, function: &str, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    // SAFETY: the host passes a component from fmi2Instantiate (NULL and freed are refused).
    let Some(h) = (unsafe { handle(c) }) else {
        return Status::Error;
    };
    let instance = &mut h.instance;
    match catch_unwind(AssertUnwindSafe(|| f(instance))) {
        Ok(s) => s,
        Err(_) => {
            instance.sim.state = State::Error;
            instance.log.log(
                Status::Error,
                Category::Error,
                &format!("{function}: internal error (a bug in the FMU); call fmi2Reset"),
            );
            Status::Error
        }
    }
}

/// A C array as a slice: empty when n is 0, None when NULL or absurdly long.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts(p, n))
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts_mut(p, n))
}

fn null_argument(instance: &Instance, function: &str, what: &str) -> Status {
    instance.error(&format!("{function}: {what} is NULL"))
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
    // Counted from here: this call reads the variable table (the GUID) before it has an
    // instance.
    LIVE_INSTANCES.fetch_add(1, Ordering::SeqCst);
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = match instance_name.as_ref() {
            Some(_) => CStr::from_ptr(instance_name).to_string_lossy().into_owned(),
            None => {
                log_without_instance(functions, "", "fmi2Instantiate: instanceName is NULL");
                return std::ptr::null_mut();
            }
        };
        if fmu_type != CO_SIMULATION {
            log_without_instance(
                functions,
                &name,
                &format!(
                    "fmi2Instantiate: fmuType = {fmu_type} is not supported: {MODEL_IDENTIFIER} \
                     is a co-simulation FMU (fmi2CoSimulation = 1)"
                ),
            );
            return std::ptr::null_mut();
        }
        let given = if fmu_guid.is_null() {
            None
        } else {
            Some(CStr::from_ptr(fmu_guid).to_string_lossy())
        };
        if given.as_deref() != Some(guid()) {
            log_without_instance(
                functions,
                &name,
                &format!(
                    "fmi2Instantiate: GUID {given:?} does not match this library's {}: the \
                     modelDescription.xml belongs to another build",
                    guid()
                ),
            );
            return std::ptr::null_mut();
        }
        let (logger, environment) = match functions.as_ref() {
            Some(f) => (f.logger, f.component_environment),
            None => (None, std::ptr::null_mut()),
        };
        let log = Logger::new(logger, environment, &name, logging_on != FALSE);
        let handle = Box::new(Handle {
            magic: MAGIC,
            instance: Instance::new(log),
        });
        Box::into_raw(handle) as Component
    }));
    let c = result.unwrap_or(std::ptr::null_mut());
    if c.is_null() {
        LIVE_INSTANCES.fetch_sub(1, Ordering::SeqCst);
    }
    c
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if let Some(h) = handle(c) {
        h.magic = 0;
        let boxed = Box::from_raw(h as *mut Handle);
        // Dropping frees the FMU states the host did not free; never unwind into C.
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
        LIVE_INSTANCES.fetch_sub(1, Ordering::SeqCst);
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const FmiString,
) -> Status {
    guarded(c, "fmi2SetDebugLogging", |inst| {
        let Some(list) = slice(categories, n) else {
            return null_argument(inst, "fmi2SetDebugLogging", "categories");
        };
        if list.iter().any(|p| p.is_null()) {
            return null_argument(inst, "fmi2SetDebugLogging", "a category name");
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
    guarded(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (tolerance_defined != FALSE).then_some(tolerance),
            start_time,
            (stop_time_defined != FALSE).then_some(stop_time),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    guarded(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    guarded(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
    guarded(c, "fmi2Terminate", |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
    guarded(c, "fmi2Reset", |i| i.reset())
}

// Getting and setting values ----------------------------------------------------------------

unsafe fn get_values<T>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut T,
    ty: Type,
    function: &str,
    convert: impl Fn(Value) -> T,
) -> Status {
    guarded(c, function, |inst| {
        let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
            return null_argument(inst, function, "vr or value");
        };
        inst.get(vrs, out, ty, function, convert)
    })
}

unsafe fn set_values<T: Copy>(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const T,
    ty: Type,
    function: &str,
    convert: impl Fn(T) -> Value,
) -> Status {
    guarded(c, function, |inst| {
        let (Some(vrs), Some(values)) = (slice(vr, n), slice(value, n)) else {
            return null_argument(inst, function, "vr or value");
        };
        let values: Vec<Value> = values.iter().map(|v| convert(*v)).collect();
        inst.set(vrs, &values, ty, function)
    })
}

fn real_of(v: Value) -> Real {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => b as i32 as f64,
    }
}

fn integer_of(v: Value) -> Integer {
    match v {
        Value::Integer(i) => i,
        other => real_of(other) as Integer,
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Real,
) -> Status {
    get_values(c, vr, n, value, Type::Real, "fmi2GetReal", real_of)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Integer,
) -> Status {
    get_values(c, vr, n, value, Type::Integer, "fmi2GetInteger", integer_of)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut Boolean,
) -> Status {
    get_values(c, vr, n, value, Type::Boolean, "fmi2GetBoolean", |v| {
        (real_of(v) != 0.0) as Boolean
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut FmiString,
) -> Status {
    no_strings(c, vr, n, value as *const FmiString, "fmi2GetString")
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const Real,
) -> Status {
    set_values(c, vr, n, value, Type::Real, "fmi2SetReal", Value::Real)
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
        Type::Integer,
        "fmi2SetInteger",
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
    set_values(c, vr, n, value, Type::Boolean, "fmi2SetBoolean", |b| {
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
    no_strings(c, vr, n, value, "fmi2SetString")
}

/// The FMU has no String variables: an empty call succeeds, any value reference is refused.
unsafe fn no_strings(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const FmiString,
    function: &str,
) -> Status {
    let call = if function == "fmi2SetString" {
        Call::SetValues
    } else {
        Call::GetValues
    };
    guarded(c, function, |inst| {
        if let Err(s) = inst.check(call, function) {
            return s;
        }
        let (Some(vrs), Some(_)) = (slice(vr, n), slice(value, n)) else {
            return null_argument(inst, function, "vr or value");
        };
        match vrs.first() {
            None => Status::Ok,
            Some(vr) => inst.error(&format!(
                "{function}: value reference {vr} is not a String (this FMU has no String variables)"
            )),
        }
    })
}

// FMU state ----------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuStatePtr) -> Status {
    guarded(c, "fmi2GetFMUstate", |inst| match state.as_mut() {
        None => null_argument(inst, "fmi2GetFMUstate", "FMUstate"),
        Some(slot) => {
            let mut p = *slot as *mut Sim;
            let s = inst.get_fmu_state(&mut p);
            *slot = p as FmuStatePtr;
            s
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuStatePtr) -> Status {
    guarded(c, "fmi2SetFMUstate", |inst| {
        inst.set_fmu_state(state as *mut Sim)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuStatePtr) -> Status {
    guarded(c, "fmi2FreeFMUstate", |inst| match state.as_mut() {
        None => null_argument(inst, "fmi2FreeFMUstate", "FMUstate"),
        Some(slot) => {
            let mut p = *slot as *mut Sim;
            let s = inst.free_fmu_state(&mut p);
            *slot = p as FmuStatePtr;
            s
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuStatePtr,
    size: *mut usize,
) -> Status {
    guarded(c, "fmi2SerializedFMUstateSize", |inst| {
        match size.as_mut() {
            None => null_argument(inst, "fmi2SerializedFMUstateSize", "size"),
            Some(size) => inst.serialized_size(state as *mut Sim, size),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuStatePtr,
    bytes: *mut Byte,
    size: usize,
) -> Status {
    guarded(c, "fmi2SerializeFMUstate", |inst| {
        match slice_mut(bytes as *mut u8, size) {
            None => null_argument(inst, "fmi2SerializeFMUstate", "serializedState"),
            Some(buf) => inst.serialize(state as *mut Sim, buf),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuStatePtr,
) -> Status {
    guarded(c, "fmi2DeSerializeFMUstate", |inst| {
        let (Some(buf), Some(slot)) = (slice(bytes as *const u8, size), state.as_mut()) else {
            return null_argument(
                inst,
                "fmi2DeSerializeFMUstate",
                "serializedState or FMUstate",
            );
        };
        let mut p = *slot as *mut Sim;
        let s = inst.deserialize(buf, &mut p);
        *slot = p as FmuStatePtr;
        s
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
    guarded(c, "fmi2GetDirectionalDerivative", |inst| {
        inst.unsupported(
            Call::DirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative is false",
        )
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
    guarded(c, "fmi2SetRealInputDerivatives", |inst| {
        inst.unsupported(
            Call::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs is false",
        )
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
    guarded(c, "fmi2GetRealOutputDerivatives", |inst| {
        inst.unsupported(
            Call::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder is 0",
        )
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
    guarded(c, "fmi2DoStep", |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> Status {
    guarded(c, "fmi2CancelStep", |inst| {
        inst.unsupported(
            Call::CancelStep,
            "fmi2CancelStep",
            "doStep never runs asynchronously",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: Component, _kind: c_int, _value: *mut Status) -> Status {
    guarded(c, "fmi2GetStatus", |inst| {
        inst.no_status(
            "fmi2GetStatus",
            "doStep never returns fmi2Pending, so there is no asynchronous status",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut Real) -> Status {
    guarded(c, "fmi2GetRealStatus", |inst| match value.as_mut() {
        None => null_argument(inst, "fmi2GetRealStatus", "value"),
        Some(v) => inst.real_status(kind, v),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    _kind: c_int,
    _value: *mut Integer,
) -> Status {
    guarded(c, "fmi2GetIntegerStatus", |inst| {
        inst.no_status("fmi2GetIntegerStatus", "no integer status kinds exist")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> Status {
    guarded(c, "fmi2GetBooleanStatus", |inst| match value.as_mut() {
        None => null_argument(inst, "fmi2GetBooleanStatus", "value"),
        Some(v) => inst.boolean_status(kind, v),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    _kind: c_int,
    _value: *mut FmiString,
) -> Status {
    guarded(c, "fmi2GetStringStatus", |inst| {
        inst.no_status(
            "fmi2GetStringStatus",
            "fmi2PendingStatus is never available: doStep is synchronous",
        )
    })
}
