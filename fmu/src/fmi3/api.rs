//! The exported FMI 3.0 functions: every function of fmi3Functions.h (FMI 3.0.2) with its C
//! signature, Scheduled Execution and clock functions included (hosts resolve them at load;
//! those not provided log why and return fmi3Error). Each names itself with its
//! `Function` token, goes through `call::guarded`, turns its pointers into slices and calls
//! the safe `Instance`.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use rocket3dof_description::MODEL_IDENTIFIER;
use rocket3dof_model::vars::Value;

use super::call::{guarded, handle, Handle};
use super::function::Function;
use super::function::Interface;
use super::instance::{CType, Instance};
use super::logger::Logger;
use super::sim::Sim;
use super::status::{Fmi3Error, Fmi3Result};
use super::types::*;
use crate::fmi2::logger::Category;
use crate::shared::ffi::{slice, slice_mut};
use crate::INSTANTIATION_TOKEN;

fn null_argument(instance: &Instance, f: Function, what: &str) -> Fmi3Error {
    instance.error(&format!("{}: {what} is NULL", f.name()))
}

/// A function this FMU does not provide: the guarded call refuses it with the reason from
/// the function table.
unsafe fn not_provided(c: Instance3, f: Function) -> Status {
    guarded(c, f, |inst| {
        Err(inst.error(&format!("{}: not provided", f.name())))
    })
}

type Instance3 = super::types::Instance;

// Inquire version ----------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

// Creation and destruction ------------------------------------------------------------------

/// Log through the host's callback before an instance exists (a NULL return must say why).
unsafe fn log_without_instance(
    callback: LogMessageCallback,
    environment: InstanceEnvironment,
    message: &str,
) {
    Logger::new(callback, environment, true).log(Status::Error, Category::Error, message);
}

/// The checks both instantiate functions make; the new instance, or NULL with the reason
/// logged. `f`: the function; `refusal`: a co-simulation argument the FMU cannot honour.
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    f: &str,
    interface: Interface,
    instance_name: FmiString,
    instantiation_token: FmiString,
    logging_on: Boolean,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    refusal: Option<&str>,
) -> Instance3 {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let refuse = |message: &str| {
            log_without_instance(
                log_message,
                instance_environment,
                &format!("{f}: {message}"),
            );
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return refuse("instanceName is NULL");
        }
        let given = if instantiation_token.is_null() {
            None
        } else {
            Some(CStr::from_ptr(instantiation_token).to_string_lossy())
        };
        if given.as_deref() != Some(INSTANTIATION_TOKEN) {
            return refuse(&format!(
                "instantiationToken {given:?} does not match this library's \
                 {INSTANTIATION_TOKEN}: the modelDescription.xml belongs to another build"
            ));
        }
        if let Some(why) = refusal {
            return refuse(why);
        }
        // The resource path (a file path, or NULL) is not used: the FMU has no resources.
        let log = Logger::new(log_message, instance_environment, logging_on);
        let instance = Instance::new(log, interface);
        Box::into_raw(Box::new(Handle::new(instance))) as Instance3
    }));
    result.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: FmiString,
    instantiation_token: FmiString,
    _resource_path: FmiString,
    _visible: Boolean,
    logging_on: Boolean,
    event_mode_used: Boolean,
    _early_return_allowed: Boolean,
    _required_intermediate_variables: *const ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    _intermediate_update: IntermediateUpdateCallback,
) -> Instance3 {
    let refusal = if event_mode_used {
        Some(
            "eventModeUsed = true is not allowed: this FMU declares no Event Mode in \
             co-simulation (hasEventMode is false)",
        )
    } else if n_required_intermediate_variables != 0 {
        Some(
            "nRequiredIntermediateVariables must be 0: this FMU provides no intermediate \
             update (providesIntermediateUpdate is false)",
        )
    } else {
        None
    };
    instantiate(
        "fmi3InstantiateCoSimulation",
        Interface::CoSimulation,
        instance_name,
        instantiation_token,
        logging_on,
        instance_environment,
        log_message,
        refusal,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: FmiString,
    instantiation_token: FmiString,
    _resource_path: FmiString,
    _visible: Boolean,
    logging_on: Boolean,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
) -> Instance3 {
    instantiate(
        "fmi3InstantiateModelExchange",
        Interface::ModelExchange,
        instance_name,
        instantiation_token,
        logging_on,
        instance_environment,
        log_message,
        None,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: FmiString,
    _instantiation_token: FmiString,
    _resource_path: FmiString,
    _visible: Boolean,
    _logging_on: Boolean,
    instance_environment: InstanceEnvironment,
    log_message: LogMessageCallback,
    _clock_update: ClockUpdateCallback,
    _lock_preemption: LockPreemptionCallback,
    _unlock_preemption: UnlockPreemptionCallback,
) -> Instance3 {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        log_without_instance(
            log_message,
            instance_environment,
            &format!(
                "fmi3InstantiateScheduledExecution: Scheduled Execution is not provided by \
                 this FMU: {MODEL_IDENTIFIER} is a co-simulation and Model Exchange FMU \
                 (fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange)"
            ),
        )
    }));
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: Instance3) {
    if let Some(h) = handle(c) {
        h.retire();
        let boxed = Box::from_raw(h as *mut Handle);
        let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: Instance3,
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
        inst.set_debug_logging(logging_on, &names)
    })
}

// Initialization, termination, reset --------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: Instance3,
    tolerance_defined: Boolean,
    tolerance: Float64,
    start_time: Float64,
    stop_time_defined: Boolean,
    stop_time: Float64,
) -> Status {
    guarded(c, Function::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode(
            tolerance_defined.then_some(tolerance),
            start_time,
            stop_time_defined.then_some(stop_time),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Instance3) -> Status {
    guarded(c, Function::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(c: Instance3) -> Status {
    guarded(c, Function::EnterEventMode, |i| i.enter_event_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: Instance3) -> Status {
    guarded(c, Function::Terminate, |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: Instance3) -> Status {
    guarded(c, Function::Reset, |i| i.reset())
}

// Getting and setting values ----------------------------------------------------------------

unsafe fn get_values<T>(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    value: *mut T,
    n_values: usize,
    ty: CType,
    f: Function,
    convert: impl Fn(Value) -> T,
) -> Status {
    guarded(c, f, |inst| {
        let (Some(vrs), Some(out)) = (slice(vr, n_vr), slice_mut(value, n_values)) else {
            return Err(null_argument(inst, f, "valueReferences or values"));
        };
        inst.get(vrs, out, ty, f, convert)
    })
}

unsafe fn set_values<T: Copy>(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    value: *const T,
    n_values: usize,
    ty: CType,
    f: Function,
    convert: impl Fn(T) -> Value,
) -> Status {
    guarded(c, f, |inst| {
        let (Some(vrs), Some(values)) = (slice(vr, n_vr), slice(value, n_values)) else {
            return Err(null_argument(inst, f, "valueReferences or values"));
        };
        let values: Vec<Value> = values.iter().map(|v| convert(*v)).collect();
        inst.set(vrs, &values, ty, f)
    })
}

/// A get or set of a type this FMU has no variables of.
unsafe fn no_variables(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values_given: bool,
    ty: &str,
    f: Function,
) -> Status {
    guarded(c, f, |inst| {
        let Some(vrs) = slice(vr, n_vr) else {
            return Err(null_argument(inst, f, "valueReferences"));
        };
        if !vrs.is_empty() && !values_given {
            return Err(null_argument(inst, f, "values"));
        }
        inst.no_variables(vrs, ty, f)
    })
}

fn integer_of(v: Value) -> i64 {
    match v {
        Value::Integer(i) => i as i64,
        other => other.as_f64() as i64,
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *mut Float64,
    n_values: usize,
) -> Status {
    let f = Function::GetFloat64;
    get_values(c, vr, n_vr, values, n_values, CType::Float64, f, |v| {
        v.as_f64()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *mut Int32,
    n_values: usize,
) -> Status {
    let f = Function::GetInt32;
    get_values(c, vr, n_vr, values, n_values, CType::Int32, f, |v| {
        integer_of(v) as Int32
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *mut Int64,
    n_values: usize,
) -> Status {
    let f = Function::GetInt64;
    get_values(c, vr, n_vr, values, n_values, CType::Int64, f, integer_of)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *mut Boolean,
    n_values: usize,
) -> Status {
    let f = Function::GetBoolean;
    get_values(c, vr, n_vr, values, n_values, CType::Boolean, f, |v| {
        v.as_f64() != 0.0
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *const Float64,
    n_values: usize,
) -> Status {
    let f = Function::SetFloat64;
    set_values(
        c,
        vr,
        n_vr,
        values,
        n_values,
        CType::Float64,
        f,
        Value::Real,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *const Int32,
    n_values: usize,
) -> Status {
    let f = Function::SetInt32;
    set_values(
        c,
        vr,
        n_vr,
        values,
        n_values,
        CType::Int32,
        f,
        Value::Integer,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *const Int64,
    n_values: usize,
) -> Status {
    let f = Function::SetInt64;
    // An Int64 beyond the enumerations' Int32 items is refused by the item check as the
    // number it is.
    set_values(
        c,
        vr,
        n_vr,
        values,
        n_values,
        CType::Int64,
        f,
        |x| match i32::try_from(x) {
            Ok(i) => Value::Integer(i),
            Err(_) => Value::Real(x as f64),
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    values: *const Boolean,
    n_values: usize,
) -> Status {
    let f = Function::SetBoolean;
    // Read as bytes: a host's bool that is neither 0 nor 1 is true, not undefined behaviour.
    set_values(
        c,
        vr,
        n_vr,
        values as *const u8,
        n_values,
        CType::Boolean,
        f,
        |b| Value::Boolean(b != 0),
    )
}

macro_rules! no_variables_of_type {
    ($($get:ident $set:ident $t:ty, $name:literal, $fget:ident, $fset:ident;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: Instance3,
            vr: *const ValueReference,
            n_vr: usize,
            values: *mut $t,
            _n_values: usize,
        ) -> Status {
            no_variables(c, vr, n_vr, !values.is_null(), $name, Function::$fget)
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: Instance3,
            vr: *const ValueReference,
            n_vr: usize,
            values: *const $t,
            _n_values: usize,
        ) -> Status {
            no_variables(c, vr, n_vr, !values.is_null(), $name, Function::$fset)
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32 fmi3SetFloat32 Float32, "Float32", GetFloat32, SetFloat32;
    fmi3GetInt8 fmi3SetInt8 Int8, "Int8", GetInt8, SetInt8;
    fmi3GetUInt8 fmi3SetUInt8 UInt8, "UInt8", GetUInt8, SetUInt8;
    fmi3GetInt16 fmi3SetInt16 Int16, "Int16", GetInt16, SetInt16;
    fmi3GetUInt16 fmi3SetUInt16 UInt16, "UInt16", GetUInt16, SetUInt16;
    fmi3GetUInt32 fmi3SetUInt32 UInt32, "UInt32", GetUInt32, SetUInt32;
    fmi3GetUInt64 fmi3SetUInt64 UInt64, "UInt64", GetUInt64, SetUInt64;
    fmi3GetString fmi3SetString FmiString, "String", GetString, SetString;
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    value_sizes: *mut usize,
    values: *mut Binary,
    _n_values: usize,
) -> Status {
    let given = !values.is_null() && !value_sizes.is_null();
    no_variables(c, vr, n_vr, given, "Binary", Function::GetBinary)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: Instance3,
    vr: *const ValueReference,
    n_vr: usize,
    value_sizes: *const usize,
    values: *const Binary,
    _n_values: usize,
) -> Status {
    let given = !values.is_null() && !value_sizes.is_null();
    no_variables(c, vr, n_vr, given, "Binary", Function::SetBinary)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _values: *mut Clock,
) -> Status {
    not_provided(c, Function::GetClock)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _values: *const Clock,
) -> Status {
    not_provided(c, Function::SetClock)
}

// Variable dependencies -------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: Instance3,
    _vr: ValueReference,
    _n_dependencies: *mut usize,
) -> Status {
    not_provided(c, Function::GetNumberOfVariableDependencies)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: Instance3,
    _dependent: ValueReference,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut ValueReference,
    _element_indices_of_independents: *mut usize,
    _dependency_kinds: *mut DependencyKind,
    _n_dependencies: usize,
) -> Status {
    not_provided(c, Function::GetVariableDependencies)
}

// FMU state ----------------------------------------------------------------------------------

unsafe fn with_state_slot(
    inst: &mut Instance,
    f: Function,
    state: *mut FmuStatePtr,
    body: impl FnOnce(&mut Instance, &mut *mut Sim) -> Fmi3Result,
) -> Fmi3Result {
    let Some(slot) = state.as_mut() else {
        return Err(null_argument(inst, f, "FMUState"));
    };
    let mut p = *slot as *mut Sim;
    let r = body(inst, &mut p);
    *slot = p as FmuStatePtr;
    r
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: Instance3, state: *mut FmuStatePtr) -> Status {
    let f = Function::GetFmuState;
    guarded(c, f, |inst| {
        with_state_slot(inst, f, state, |i, p| i.get_fmu_state(p))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: Instance3, state: FmuStatePtr) -> Status {
    guarded(c, Function::SetFmuState, |inst| {
        inst.set_fmu_state(state as *mut Sim)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: Instance3, state: *mut FmuStatePtr) -> Status {
    let f = Function::FreeFmuState;
    guarded(c, f, |inst| {
        with_state_slot(inst, f, state, |i, p| i.free_fmu_state(p))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: Instance3,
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
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: Instance3,
    state: FmuStatePtr,
    bytes: *mut Byte,
    size: usize,
) -> Status {
    let f = Function::SerializeFmuState;
    guarded(c, f, |inst| match slice_mut(bytes, size) {
        None => Err(null_argument(inst, f, "serializedState")),
        Some(buf) => inst.serialize(state as *mut Sim, buf),
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: Instance3,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuStatePtr,
) -> Status {
    let f = Function::DeserializeFmuState;
    guarded(c, f, |inst| {
        let (Some(buf), Some(_)) = (slice(bytes, size), state.as_ref()) else {
            return Err(null_argument(inst, f, "serializedState or FMUState"));
        };
        with_state_slot(inst, f, state, |i, p| i.deserialize(buf, p))
    })
}

// Derivatives, configuration, clocks: not provided -----------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: Instance3,
    _unknowns: *const ValueReference,
    _n_unknowns: usize,
    _knowns: *const ValueReference,
    _n_knowns: usize,
    _seed: *const Float64,
    _n_seed: usize,
    _sensitivity: *mut Float64,
    _n_sensitivity: usize,
) -> Status {
    not_provided(c, Function::GetDirectionalDerivative)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: Instance3,
    _unknowns: *const ValueReference,
    _n_unknowns: usize,
    _knowns: *const ValueReference,
    _n_knowns: usize,
    _seed: *const Float64,
    _n_seed: usize,
    _sensitivity: *mut Float64,
    _n_sensitivity: usize,
) -> Status {
    not_provided(c, Function::GetAdjointDerivative)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: Instance3) -> Status {
    not_provided(c, Function::EnterConfigurationMode)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: Instance3) -> Status {
    not_provided(c, Function::ExitConfigurationMode)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _intervals: *mut Float64,
    _qualifiers: *mut IntervalQualifier,
) -> Status {
    not_provided(c, Function::GetIntervalDecimal)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _counters: *mut UInt64,
    _resolutions: *mut UInt64,
    _qualifiers: *mut IntervalQualifier,
) -> Status {
    not_provided(c, Function::GetIntervalFraction)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _shifts: *mut Float64,
) -> Status {
    not_provided(c, Function::GetShiftDecimal)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _counters: *mut UInt64,
    _resolutions: *mut UInt64,
) -> Status {
    not_provided(c, Function::GetShiftFraction)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _intervals: *const Float64,
) -> Status {
    not_provided(c, Function::SetIntervalDecimal)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _counters: *const UInt64,
    _resolutions: *const UInt64,
) -> Status {
    not_provided(c, Function::SetIntervalFraction)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _shifts: *const Float64,
) -> Status {
    not_provided(c, Function::SetShiftDecimal)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _counters: *const UInt64,
    _resolutions: *const UInt64,
) -> Status {
    not_provided(c, Function::SetShiftFraction)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: Instance3) -> Status {
    not_provided(c, Function::EvaluateDiscreteStates)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: Instance3,
    discrete_states_need_update: *mut Boolean,
    terminate_simulation: *mut Boolean,
    nominals_of_continuous_states_changed: *mut Boolean,
    values_of_continuous_states_changed: *mut Boolean,
    next_event_time_defined: *mut Boolean,
    next_event_time: *mut Float64,
) -> Status {
    let f = Function::UpdateDiscreteStates;
    guarded(c, f, |inst| {
        let (Some(need), Some(terminate), Some(nominals), Some(values), Some(defined), Some(next)) = (
            discrete_states_need_update.as_mut(),
            terminate_simulation.as_mut(),
            nominals_of_continuous_states_changed.as_mut(),
            values_of_continuous_states_changed.as_mut(),
            next_event_time_defined.as_mut(),
            next_event_time.as_mut(),
        ) else {
            return Err(null_argument(inst, f, "an output argument"));
        };
        let u = inst.update_discrete_states()?;
        *need = u.discrete_states_need_update;
        *terminate = u.terminate_simulation;
        *nominals = u.nominals_of_continuous_states_changed;
        *values = u.values_of_continuous_states_changed;
        *defined = u.next_event_time.is_some();
        *next = u.next_event_time.unwrap_or(0.0);
        Ok(())
    })
}

// Model Exchange -------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Instance3) -> Status {
    guarded(c, Function::EnterContinuousTimeMode, |i| {
        i.enter_continuous_time_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: Instance3,
    _no_set_fmu_state_prior_to_current_point: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> Status {
    let f = Function::CompletedIntegratorStep;
    guarded(c, f, |inst| {
        let (Some(event), Some(terminate)) =
            (enter_event_mode.as_mut(), terminate_simulation.as_mut())
        else {
            return Err(null_argument(
                inst,
                f,
                "enterEventMode or terminateSimulation",
            ));
        };
        (*event, *terminate) = inst.completed_integrator_step()?;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(c: Instance3, time: Float64) -> Status {
    guarded(c, Function::SetTime, |i| i.set_time(time))
}

/// A Model Exchange array argument (`n` values at `p`), or fmi3Error when NULL.
unsafe fn me_array<'a>(
    inst: &Instance,
    f: Function,
    what: &str,
    p: *mut Float64,
    n: usize,
) -> Result<&'a mut [Float64], Fmi3Error> {
    slice_mut(p, n).ok_or_else(|| null_argument(inst, f, what))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: Instance3,
    continuous_states: *const Float64,
    n_continuous_states: usize,
) -> Status {
    let f = Function::SetContinuousStates;
    guarded(c, f, |inst| {
        let Some(x) = slice(continuous_states, n_continuous_states) else {
            return Err(null_argument(inst, f, "continuousStates"));
        };
        inst.set_continuous_states(x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: Instance3,
    derivatives: *mut Float64,
    n_continuous_states: usize,
) -> Status {
    let f = Function::GetContinuousStateDerivatives;
    guarded(c, f, |inst| {
        let dx = me_array(inst, f, "derivatives", derivatives, n_continuous_states)?;
        inst.get_derivatives(dx)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: Instance3,
    event_indicators: *mut Float64,
    n_event_indicators: usize,
) -> Status {
    let f = Function::GetEventIndicators;
    guarded(c, f, |inst| {
        let z = me_array(
            inst,
            f,
            "eventIndicators",
            event_indicators,
            n_event_indicators,
        )?;
        inst.get_event_indicators(z)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: Instance3,
    continuous_states: *mut Float64,
    n_continuous_states: usize,
) -> Status {
    let f = Function::GetContinuousStates;
    guarded(c, f, |inst| {
        let x = me_array(
            inst,
            f,
            "continuousStates",
            continuous_states,
            n_continuous_states,
        )?;
        inst.get_continuous_states(x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: Instance3,
    nominals: *mut Float64,
    n_continuous_states: usize,
) -> Status {
    let f = Function::GetNominalsOfContinuousStates;
    guarded(c, f, |inst| {
        let x = me_array(inst, f, "nominals", nominals, n_continuous_states)?;
        inst.get_nominals(x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: Instance3,
    n_event_indicators: *mut usize,
) -> Status {
    let f = Function::GetNumberOfEventIndicators;
    guarded(c, f, |inst| match n_event_indicators.as_mut() {
        None => Err(null_argument(inst, f, "nEventIndicators")),
        Some(n) => {
            *n = rocket3dof_model::hybrid::INDICATORS;
            Ok(())
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: Instance3,
    n_continuous_states: *mut usize,
) -> Status {
    let f = Function::GetNumberOfContinuousStates;
    guarded(c, f, |inst| match n_continuous_states.as_mut() {
        None => Err(null_argument(inst, f, "nContinuousStates")),
        Some(n) => {
            *n = rocket3dof_model::hybrid::STATES;
            Ok(())
        }
    })
}

// Co-simulation -------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(c: Instance3) -> Status {
    not_provided(c, Function::EnterStepMode)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: Instance3,
    _vr: *const ValueReference,
    _n_vr: usize,
    _orders: *const Int32,
    _values: *mut Float64,
    _n_values: usize,
) -> Status {
    not_provided(c, Function::GetOutputDerivatives)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: Instance3,
    current_communication_point: Float64,
    communication_step_size: Float64,
    _no_set_fmu_state_prior_to_current_point: Boolean,
    event_handling_needed: *mut Boolean,
    terminate_simulation: *mut Boolean,
    early_return: *mut Boolean,
    last_successful_time: *mut Float64,
) -> Status {
    let f = Function::DoStep;
    guarded(c, f, |inst| {
        let (Some(event), Some(terminate), Some(early), Some(last)) = (
            event_handling_needed.as_mut(),
            terminate_simulation.as_mut(),
            early_return.as_mut(),
            last_successful_time.as_mut(),
        ) else {
            return Err(null_argument(
                inst,
                f,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
            ));
        };
        let ended = inst.do_step(current_communication_point, communication_step_size)?;
        *event = false;
        *terminate = ended;
        *early = false;
        *last = inst.sim.last_successful_time;
        Ok(())
    })
}

// Scheduled Execution: not provided --------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    c: Instance3,
    _clock_reference: ValueReference,
    _activation_time: Float64,
) -> Status {
    not_provided(c, Function::ActivateModelPartition)
}
