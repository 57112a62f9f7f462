//! What an FMI 3.0 call returns, before it becomes a C `fmi3Status`. Success is `Ok(())`; an
//! `Err` has been logged with its reason (when the host lets the FMU log) by the time it is
//! returned. This FMU returns no fmi3Discard (doStep either reaches its time or ends the
//! flight with terminateSimulation) and no fmi3Fatal (a panic is caught and is an error).

use super::types::Status;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Error {
    /// The call was refused or failed: the instance is now Terminated (FMI 3.0, 2.3.1).
    Error,
}

pub type Fmi3Result = Result<(), Fmi3Error>;

impl From<Fmi3Result> for Status {
    fn from(r: Fmi3Result) -> Status {
        match r {
            Ok(()) => Status::Ok,
            Err(Fmi3Error::Error) => Status::Error,
        }
    }
}
