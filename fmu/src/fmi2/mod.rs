//! The FMI 2.0 C ABI, co-simulation and model exchange. No physics here.
//!
//! - `types`: the C types of the standard's headers.
//! - `status`: `Fmi2Result`, what every call returns before it becomes a C status.
//! - `logger`: messages to the host's logger callback.
//! - `sim`: the plain data of one instance (an FMU state is a copy of it).
//! - `snapshot`: FMU states as bytes.
//! - `call`: the FMI functions, each with its name and the states that allow it, and the
//!   guarded call every export goes through.
//! - `instance`: the state machine over `Sim`: values, stepping, FMU states.
//! - `model_exchange`: the model-exchange functions of an instance.
//! - `api`: the exported functions.

pub mod api;
pub mod call;
pub mod function;
pub mod instance;
pub mod logger;
pub mod model_exchange;
pub mod sim;
pub mod snapshot;
pub mod status;
pub mod types;
