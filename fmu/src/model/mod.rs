//! The rocket's physics, free of FFI: atmosphere, thrust, equations of motion, integrator
//! and the flight loop. Unit-testable on its own and usable as a Rust library.

pub mod atmosphere;
pub mod dynamics;
pub mod flight;
pub mod integrator;
pub mod params;
pub mod thrust;

pub use flight::{Flight, FlightError, Outcome, Outputs, Stats};
pub use params::{Params, ThrustModel};
