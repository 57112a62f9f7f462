//! The FMI 2.0 co-simulation C ABI. No physics here: `instance` runs the state machine
//! over `model::Flight`, `api` exports the C functions, `snapshot` serializes FMU states.

pub mod api;
pub mod instance;
pub mod logger;
pub mod snapshot;
pub mod types;
