//! apogee: thrust-profile optimization of a sounding rocket through the Rocket3DOF FMU.

pub mod fmu;
pub mod sqp;
pub mod formulation;
pub mod optimize;
pub mod pool;
pub mod report;
