//! Rocket3DOF: the 3-DOF point-mass sounding rocket of Abdulkerim (2022) as an FMI 2.0
//! co-simulation FMU.
//!
//! - [`model`]: the physics (no FFI).
//! - [`vars`]: the one table of variables: value references, names, units, start values,
//!   rules; it drives get/set, the XML and the GUID.
//! - [`model_description`]: writes modelDescription.xml from the table (build.rs uses it).
//! - `fmi2`: the C ABI (no physics).

pub mod model;
pub mod model_description;
pub mod vars;

pub mod fmi2;
