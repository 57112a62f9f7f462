//! What the FMI 2.0 and FMI 3.0 interfaces do alike, written once: C arrays as slices
//! (`ffi`), the FMU states an instance hands out (`states`), and the checks and messages
//! around a flight (`run`), and Model Exchange over the model's hybrid system (`me`). The instance data (`Sim`, generic over the state machine) and the
//! serialized FMU-state layout are `fmi2::sim` and `fmi2::snapshot`, which both interfaces
//! use.

pub mod ffi;
pub mod me;
pub mod run;
pub mod states;
