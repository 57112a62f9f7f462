//! The rocket's physics, free of FFI: a 3-DOF point mass over a flat, non-rotating Earth
//! with constant gravity and the ISA 1976 atmosphere (Abdulkerim 2022).
//!
//! - [`params`]: everything a flight depends on, with the paper's Table 1 as the default.
//! - [`atmosphere`], [`wind`], [`thrust`], [`aero`], [`dynamics`]: the air and its wind, the
//!   thrust command, the drag coefficient and skin friction, the equations of motion.
//! - [`piecewise`]: the linear tables (wind, CD) held to a segment between events.
//! - [`peaks`]: the maxima of q, Mach number and g-load, located inside steps.
//! - [`integrator`], [`flight`]: the Runge-Kutta pair and the flight loop with its events.
//! - [`hybrid`]: the same flight for a host's own integrator (Model Exchange): states,
//!   derivatives, event indicators, time events and the action at an event.
//! - [`linearization`], [`tangent`]: the right-hand side's partial derivatives and the
//!   forward sensitivities dy/dp and dh_max/dp carried beside the state.
//! - [`vars`]: the one table of the model's variables (names, types, units, rules, access),
//!   from which a host interface and its description are built.
//! - [`text`]: number formatting for messages.
//!
//! Unit-testable on its own and usable as a Rust library.

pub mod aero;
pub mod atmosphere;
pub mod coast;
pub mod dynamics;
pub mod enumeration;
pub mod flight;
pub mod hybrid;
pub mod integrator;
pub mod linearization;
mod maxima;
pub mod params;
pub mod peaks;
pub mod piecewise;
pub mod recovery;
pub mod tangent;
pub mod text;
pub mod thrust;
pub mod vars;
pub mod wind;

pub use flight::{End, Flight, FlightError, Outcome, Outputs, Stats};
pub use params::{AfterImpact, DragModel, Params, ThrustModel};
