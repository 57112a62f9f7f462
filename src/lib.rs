//! apogee: thrust-profile optimization of a sounding rocket through the Rocket3DOF FMU.

pub mod checks;
pub mod curves;
pub mod dispersion;
pub mod fit;
pub mod flight;
pub mod fmu;
pub mod fmu_log;
pub mod formulation;
pub mod goddard;
pub mod impulse;
pub mod optimize;
pub mod output;
pub mod plot;
pub mod pool;
pub mod problem;
pub mod qp;
pub mod random;
pub mod report;
pub mod simulate;
pub mod sqp;
pub mod stats;
pub mod variables;
pub mod vehicle;
