//! The FMI 3.0 C ABI (co-simulation and Model Exchange), beside the FMI 2.0 one in the same
//! library. No physics here, and as little FMI logic of its own as the interface allows: the
//! instance data is the FMI 2.0 `Sim` with this interface's states, FMU states are
//! serialized by the same `fmi2::snapshot` layout (another magic number) and owned through
//! `shared::states`, the experiment and step checks and the event messages are
//! `shared::run`, Model Exchange is `shared::me` (as FMI 2.0's), values go through
//! `rocket3dof_model::vars`.
//!
//! - `types`: the C types of fmi3PlatformTypes.h and fmi3FunctionTypes.h.
//! - `status`: `Fmi3Result`, what every call returns before it becomes an `fmi3Status`.
//! - `logger`: messages to the host's fmi3LogMessageCallback.
//! - `sim`: the states of the co-simulation and Model Exchange state machines.
//! - `function`: every function of fmi3Functions.h, with the states of each interface type
//!   that allow it, or why this FMU does not provide it there.
//! - `call`: the one guarded call every export goes through.
//! - `instance`: the state machine over `Sim`: values (arrays included), stepping, FMU
//!   states.
//! - `model_exchange`: time, states, derivatives, event indicators, Event Mode.
//! - `api`: the exported functions.

pub mod api;
pub mod call;
pub mod function;
pub mod instance;
pub mod logger;
pub mod model_exchange;
pub mod sim;
pub mod status;
pub mod types;
