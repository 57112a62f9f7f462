//! What an FMI call returns, before it becomes a C `fmi2Status`. The successful statuses
//! are `Ok(())`; the others are `Err`, and an `Err(Error)` has always been logged with its
//! reason by the time it is returned.

use super::types::Status;

/// A call that did not succeed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi2Error {
    /// The call did not do what was asked, but the instance is fine (the flight ended
    /// before the end of the step; a status this FMU cannot give).
    Discard,
    /// The call was refused or failed; the reason was logged.
    Error,
}

pub type Fmi2Result = Result<(), Fmi2Error>;

impl From<Fmi2Result> for Status {
    fn from(r: Fmi2Result) -> Status {
        match r {
            Ok(()) => Status::Ok,
            Err(Fmi2Error::Discard) => Status::Discard,
            Err(Fmi2Error::Error) => Status::Error,
        }
    }
}
