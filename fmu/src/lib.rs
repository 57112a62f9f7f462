//! Rocket3DOF: the 3-DOF point-mass sounding rocket of Abdulkerim (2022) as an FMI 2.0
//! and an FMI 3.0 FMU (each co-simulation and Model Exchange): one library exports both
//! versions' functions (`fmi2*` and `fmi3*`), packaged in two archives, each with its own
//! modelDescription.xml.
//! This crate is the C ABI only; the physics and the table of variables are
//! `rocket3dof_model`, the declared interface is `rocket3dof_description`.
//!
//! `fmi2/api.rs` exports the FMI 2.0 C functions; each goes through one guarded call
//! (`fmi2/call.rs`: state check, panic catch, status) into a safe `Instance`
//! (`fmi2/instance.rs`) that runs the state machine over a plain `Sim` (`fmi2/sim.rs`).
//! `fmi3/` is the same for FMI 3.0, over the same `Sim` with its own states; `shared/`
//! holds what both do alike (FMU-state ownership, the experiment and step checks, event
//! messages, C arrays as slices).

pub mod fmi2;
pub mod fmi3;
mod shared;

/// The GUID of this build's modelDescription.xml, computed by build.rs from the XML that
/// `rocket3dof_description::xml` writes (the library carries the result, not the writer).
pub const GUID: &str = include_str!(concat!(env!("OUT_DIR"), "/guid.txt"));

/// The modelDescription.xml that goes with this library, as build.rs wrote it (for tests;
/// an FMU host reads it from the .fmu).
pub const MODEL_DESCRIPTION_PATH: &str = concat!(env!("OUT_DIR"), "/modelDescription.xml");

/// The instantiation token of this build's FMI 3.0 modelDescription.xml (build.rs, from
/// `rocket3dof_description::xml3`).
pub const INSTANTIATION_TOKEN: &str = include_str!(concat!(env!("OUT_DIR"), "/token3.txt"));

/// The FMI 3.0 modelDescription.xml that goes with this library (for tests).
pub const MODEL_DESCRIPTION_FMI3_PATH: &str =
    concat!(env!("OUT_DIR"), "/modelDescription-fmi3.xml");
