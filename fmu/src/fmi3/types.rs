//! The FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h of FMI 3.0.2), written here
//! for the same reason as the FMI 2.0 ones (docs/fmi-hosts.md).

use std::ffi::{c_char, c_void};

pub type Instance = *mut c_void;
pub type InstanceEnvironment = *mut c_void;
pub type FmuStatePtr = *mut c_void;
pub type ValueReference = u32;
pub type Float32 = f32;
pub type Float64 = f64;
pub type Int8 = i8;
pub type UInt8 = u8;
pub type Int16 = i16;
pub type UInt16 = u16;
pub type Int32 = i32;
pub type UInt32 = u32;
pub type Int64 = i64;
pub type UInt64 = u64;
/// C `bool`. Passed by value and written by the FMU as `bool`; arrays of them from the host
/// are read as bytes (any nonzero byte is true), so a host's stray value is no undefined
/// behaviour here.
pub type Boolean = bool;
pub type Char = c_char;
pub type FmiString = *const c_char;
pub type Byte = u8;
pub type Binary = *const u8;
/// C `bool`, like fmi3Boolean.
pub type Clock = bool;

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

/// fmi3DependencyKind (a C enum: int-sized).
pub type DependencyKind = i32;
/// fmi3IntervalQualifier (a C enum: int-sized).
pub type IntervalQualifier = i32;

pub type LogMessageCallback =
    Option<unsafe extern "C" fn(InstanceEnvironment, Status, FmiString, FmiString)>;
pub type ClockUpdateCallback = Option<unsafe extern "C" fn(InstanceEnvironment)>;
pub type IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        InstanceEnvironment,
        Float64,
        Boolean,
        Boolean,
        Boolean,
        Boolean,
        *mut Boolean,
        *mut Float64,
    ),
>;
pub type LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
