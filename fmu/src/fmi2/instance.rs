//! One FMU instance: the FMI 2.0 co-simulation state machine, value access through the
//! variable table, stepping, and FMU states. Safe Rust; `api.rs` turns C pointers into the
//! slices and values used here. No physics: the flight is `model::Flight`.

use std::ffi::CStr;

use super::logger::{Category, Logger};
use super::types::Status;
use crate::model::{Flight, FlightError, Outcome, Outputs, Params};
use crate::vars::{self, Causality, Type, Value, Variability, Variable};

/// The states of the FMI 2.0 co-simulation state machine (section 4.2.4) that an instance
/// can be in. (stepInProgress and stepCanceled never occur: doStep is synchronous.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
}

impl State {
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    fn bit(self) -> u8 {
        1 << self as u8
    }

    pub fn from_u8(v: u8) -> Option<Self> {
        Self::ALL.into_iter().find(|s| *s as u8 == v)
    }
}

/// The FMI functions that act on an instance, for the one table of where each is allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    FmuState,
    DirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

const INST: u8 = 1 << State::Instantiated as u8;
const INIT: u8 = 1 << State::InitializationMode as u8;
const STEP: u8 = 1 << State::StepComplete as u8;
const FAIL: u8 = 1 << State::StepFailed as u8;
const TERM: u8 = 1 << State::Terminated as u8;
const ERR: u8 = 1 << State::Error as u8;

impl Call {
    /// The states in which the standard allows the call (FMI 2.0.4, table in 4.2.4).
    pub fn allowed(self) -> u8 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => {
                INST | INIT | STEP | FAIL | TERM | ERR
            }
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => STEP | FAIL,
            Call::GetValues | Call::DirectionalDerivative => INIT | STEP | FAIL | TERM | ERR,
            Call::SetValues | Call::SetRealInputDerivatives => INST | INIT | STEP,
            Call::GetRealOutputDerivatives => STEP | FAIL | TERM | ERR,
            Call::DoStep => STEP,
            Call::CancelStep => 0, // only in stepInProgress, which never happens
            Call::GetStatus => STEP | FAIL | TERM,
        }
    }
}

/// Everything that makes up the simulation, and so an FMU state: a plain copy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sim {
    pub state: State,
    pub params: Params,
    pub flight: Flight,
    pub start_time: f64,
    /// `f64::INFINITY` when the host defines none.
    pub stop_time: f64,
    /// Tolerance from fmi2SetupExperiment; 0 when the host defines none (then `rel_tol`).
    pub tolerance: f64,
    /// Current communication point.
    pub time: f64,
    /// The end of the last successful step (after a Discard: the impact time).
    pub last_successful_time: f64,
    /// The flight has ended (ground impact): fmi2GetBooleanStatus(fmi2Terminated).
    pub ended: bool,
}

impl Default for Sim {
    fn default() -> Self {
        let params = Params::default();
        Self {
            state: State::Instantiated,
            params,
            flight: Flight::new(&params),
            start_time: 0.0,
            stop_time: f64::INFINITY,
            tolerance: 0.0,
            time: 0.0,
            last_successful_time: 0.0,
            ended: false,
        }
    }
}

pub struct Instance {
    pub log: Logger,
    pub sim: Sim,
    /// FMU states handed to the host, owned here: freed by fmi2FreeFMUstate or, for those a
    /// host never freed, when the instance is freed.
    snapshots: Vec<*mut Sim>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        for p in self.snapshots.drain(..) {
            // SAFETY: every pointer in the list came from Box::into_raw and is freed once.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

/// Outcome of a call: the status to return. Errors have been logged.
pub type CallResult = Result<Status, Status>;

fn status(r: CallResult) -> Status {
    r.unwrap_or_else(|s| s)
}

impl Instance {
    pub fn new(log: Logger) -> Self {
        Self {
            log,
            sim: Sim::default(),
            snapshots: Vec::new(),
        }
    }

    /// Log an error and return fmi2Error.
    pub fn error(&self, message: &str) -> Status {
        self.log.log(Status::Error, Category::Error, message);
        Status::Error
    }

    /// Refuse a call that the state machine does not allow now.
    pub fn check(&self, call: Call, function: &str) -> Result<(), Status> {
        if self.log.enabled(Category::Calls) {
            // Formatted only when asked for: no allocation on the hot path otherwise.
            let message = format!("{function} in state {:?}", self.sim.state);
            self.log.log(Status::Ok, Category::Calls, &message);
        }
        if call.allowed() & self.sim.state.bit() != 0 {
            return Ok(());
        }
        let allowed: Vec<String> = State::ALL
            .iter()
            .filter(|s| call.allowed() & s.bit() != 0)
            .map(|s| format!("{s:?}"))
            .collect();
        Err(self.error(&format!(
            "{function} is not allowed in state {:?} (allowed in: {})",
            self.sim.state,
            if allowed.is_empty() {
                "none: this FMU never has an asynchronous step in progress".to_string()
            } else {
                allowed.join(", ")
            }
        )))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&CStr]) -> Status {
        status((|| {
            self.check(Call::SetDebugLogging, "fmi2SetDebugLogging")?;
            let mut names = Vec::new();
            for c in categories {
                match c.to_str().ok().and_then(Category::from_name) {
                    Some(cat) => names.push(cat),
                    None => {
                        return Err(self.error(&format!(
                            "fmi2SetDebugLogging: unknown log category {c:?} (known: {})",
                            Category::names().join(", ")
                        )))
                    }
                }
            }
            self.log.set_debug_logging(on, &names);
            Ok(Status::Ok)
        })())
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        status((|| {
            self.check(Call::SetupExperiment, "fmi2SetupExperiment")?;
            if let Some(tol) = tolerance {
                let rule = vars::by_name("rel_tol").expect("rel_tol");
                vars::check(rule, Value::Real(tol)).map_err(|e| {
                    self.error(&format!("fmi2SetupExperiment: tolerance refused: {e}"))
                })?;
            }
            if !start_time.is_finite() {
                return Err(self.error(&format!(
                    "fmi2SetupExperiment: startTime = {start_time} must be finite"
                )));
            }
            if let Some(stop) = stop_time {
                if stop.is_nan() || stop < start_time {
                    return Err(self.error(&format!(
                        "fmi2SetupExperiment: stopTime = {stop} must not be before startTime = {start_time}"
                    )));
                }
            }
            self.sim.tolerance = tolerance.unwrap_or(0.0);
            self.sim.start_time = start_time;
            self.sim.stop_time = stop_time.unwrap_or(f64::INFINITY);
            self.sim.time = start_time;
            Ok(Status::Ok)
        })())
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        status((|| {
            self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode")?;
            self.sim.state = State::InitializationMode;
            Ok(Status::Ok)
        })())
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        status((|| {
            self.check(Call::ExitInitializationMode, "fmi2ExitInitializationMode")?;
            self.sim.params.check_consistency().map_err(|e| {
                self.error(&format!(
                    "fmi2ExitInitializationMode: {e}; the instance stays in initialization mode"
                ))
            })?;
            let p = self.sim.params;
            self.sim.flight = Flight::new(&p);
            self.sim.time = self.sim.start_time;
            self.sim.last_successful_time = self.sim.start_time;
            self.sim.ended = false;
            self.sim.state = State::StepComplete;
            Ok(Status::Ok)
        })())
    }

    pub fn terminate(&mut self) -> Status {
        status((|| {
            self.check(Call::Terminate, "fmi2Terminate")?;
            self.sim.state = State::Terminated;
            Ok(Status::Ok)
        })())
    }

    pub fn reset(&mut self) -> Status {
        status((|| {
            self.check(Call::Reset, "fmi2Reset")?;
            self.sim = Sim::default();
            Ok(Status::Ok)
        })())
    }

    /// The outputs now: in initialization mode, those of a flight that starts from the
    /// parameters as they are.
    fn outputs(&self) -> Outputs {
        let p = &self.sim.params;
        if self.sim.state == State::InitializationMode {
            Flight::new(p).outputs(p)
        } else {
            self.sim.flight.outputs(p)
        }
    }

    fn variable(&self, vr: u32, ty: Type, function: &str) -> Result<&'static Variable, Status> {
        let v = vars::by_value_reference(vr).ok_or_else(|| {
            self.error(&format!(
                "{function}: value reference {vr} does not exist (valid: 0 to {})",
                vars::variables().len() - 1
            ))
        })?;
        let matches = v.ty == ty || (ty == Type::Integer && v.ty == Type::Enumeration);
        if !matches {
            return Err(self.error(&format!(
                "{function}: value reference {vr} is {} of type {:?}, not {ty:?}",
                v.name, v.ty
            )));
        }
        Ok(v)
    }

    /// fmi2GetReal / Integer / Boolean: all values or none.
    pub fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        ty: Type,
        function: &str,
        convert: impl Fn(Value) -> T,
    ) -> Status {
        status((|| {
            self.check(Call::GetValues, function)?;
            // Check every value reference before writing any value: a refused call leaves
            // the host's array as it was.
            for vr in vrs {
                self.variable(*vr, ty, function)?;
            }
            let outputs = self.outputs();
            for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
                let v = self.variable(*vr, ty, function)?;
                *slot = convert(vars::get(v.var, &self.sim.params, &outputs));
            }
            Ok(Status::Ok)
        })())
    }

    /// fmi2SetReal / Integer / Boolean: every value is checked first; one refused value
    /// refuses the whole call and changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: &[Value], ty: Type, function: &str) -> Status {
        status((|| {
            self.check(Call::SetValues, function)?;
            let mut params = self.sim.params;
            for (vr, value) in vrs.iter().zip(values) {
                let v = self.variable(*vr, ty, function)?;
                self.settable(v, function)?;
                vars::set(v, &mut params, *value)
                    .map_err(|e| self.error(&format!("{function}: {e}")))?;
            }
            if self.sim.state == State::StepComplete {
                // Between steps the parameters must also be consistent with each other.
                params
                    .check_consistency()
                    .map_err(|e| self.error(&format!("{function}: {e}; nothing was changed")))?;
                // Propellant already burned cannot be taken back: a lower m_fuel would put
                // the mass below the new dry mass (negative fuel_remaining).
                let burned = params.m0 - self.sim.flight.y[crate::model::dynamics::M];
                if params.m_fuel < self.sim.params.m_fuel && params.m_fuel < burned {
                    return Err(self.error(&format!(
                        "{function}: m_fuel = {} kg must not be less than the {burned} kg of \
                         propellant already burned; nothing was changed",
                        params.m_fuel
                    )));
                }
            }
            self.sim.params = params;
            Ok(Status::Ok)
        })())
    }

    fn settable(&self, v: &Variable, function: &str) -> Result<(), Status> {
        let ok = match (v.causality, self.sim.state) {
            (Causality::Output, _) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, State::StepComplete) => v.variability == Variability::Tunable,
            (Causality::Parameter, _) => true,
        };
        if ok {
            return Ok(());
        }
        let why = if v.causality == Causality::Output {
            "it is an output".to_string()
        } else {
            "it is a fixed parameter: set it before fmi2ExitInitializationMode, or call \
             fmi2Reset first"
                .to_string()
        };
        Err(self.error(&format!("{function}: {} cannot be set now: {why}", v.name)))
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        status((|| {
            self.check(Call::DoStep, "fmi2DoStep")?;
            let now = self.sim.time;
            if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
                return Err(self.error(&format!(
                    "fmi2DoStep: currentCommunicationPoint = {t} s is not the FMU's time {now} s"
                )));
            }
            if !h.is_finite() || h < 0.0 {
                return Err(self.error(&format!(
                    "fmi2DoStep: communicationStepSize = {h} s must be finite and >= 0"
                )));
            }
            let t_end = now + h;
            let stop = self.sim.stop_time;
            if t_end > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(self.error(&format!(
                    "fmi2DoStep: the step ends at {t_end} s, after stopTime = {stop} s"
                )));
            }
            let p = self.sim.params;
            p.check_consistency()
                .map_err(|e| self.error(&format!("fmi2DoStep: {e}")))?;
            let rtol = if self.sim.tolerance > 0.0 {
                self.sim.tolerance
            } else {
                p.rel_tol
            };
            let before = self.sim.flight;
            let result = self
                .sim
                .flight
                .advance(&p, rtol, t_end - self.sim.start_time);
            self.log_events(&before);
            match result {
                Ok(Outcome::Reached) => {
                    self.sim.time = t_end;
                    self.sim.last_successful_time = t_end;
                    Ok(Status::Ok)
                }
                Ok(Outcome::Ended) => {
                    let t_end = self.sim.start_time + self.sim.flight.t;
                    self.sim.time = t_end;
                    self.sim.last_successful_time = t_end;
                    self.sim.ended = true;
                    self.sim.state = State::StepFailed;
                    let what = if self.sim.flight.y[crate::model::dynamics::Z] > 0.0 {
                        "apogee (end_at_apogee)"
                    } else {
                        "ground impact"
                    };
                    self.log.log(
                        Status::Discard,
                        Category::Events,
                        &format!(
                            "{what} at t = {t_end} s: the flight has ended \
                             (fmi2GetBooleanStatus(fmi2Terminated) = true)"
                        ),
                    );
                    Ok(Status::Discard)
                }
                Err(e) => {
                    self.sim.state = State::Error;
                    // Values at the far ends of their ranges (g or Isp near 1e-300, m0 near
                    // 1e-300 kg) overflow the mass flow F / (g Isp) or the acceleration F / m:
                    // say which quantities, since the integrator cannot.
                    let hint = match e {
                        FlightError::TooManySteps { .. } => String::new(),
                        _ => format!(
                            "; the equations overflow double precision for these parameters \
                             (exhaust velocity g * Isp = {} m/s, m0 = {} kg, m_fuel = {} kg)",
                            vars::num(p.exhaust_velocity()),
                            vars::num(p.m0),
                            vars::num(p.m_fuel)
                        ),
                    };
                    Err(self.error(&format!(
                        "fmi2DoStep: {e}{hint}. The instance is now in the Error state: \
                         fmi2Reset, or fmi2SetFMUstate to a saved state, to go on"
                    )))
                }
            }
        })())
    }

    fn log_events(&self, before: &Flight) {
        if !self.log.enabled(Category::Events) {
            return;
        }
        let after = &self.sim.flight;
        let t0 = self.sim.start_time;
        if before.phase != after.phase {
            self.log.log(
                Status::Ok,
                Category::Events,
                &format!(
                    "phase {:?} -> {:?} by t = {} s",
                    before.phase,
                    after.phase,
                    t0 + after.t
                ),
            );
        }
        if !before.flamed_out && after.flamed_out {
            self.log.log(
                Status::Ok,
                Category::Events,
                "flame-out: the propellant is gone",
            );
        }
        if !before.apogee_reached && after.apogee_reached {
            self.log.log(
                Status::Ok,
                Category::Events,
                &format!(
                    "apogee h_max = {} m at t = {} s",
                    after.h_max,
                    t0 + after.t_h_max
                ),
            );
        }
    }

    pub fn real_status(&self, kind: i32, value: &mut f64) -> Status {
        status((|| {
            self.check(Call::GetStatus, "fmi2GetRealStatus")?;
            if kind != super::types::LAST_SUCCESSFUL_TIME {
                return Ok(self.status_not_available(&format!(
                    "fmi2GetRealStatus: status kind {kind} is not available (only fmi2LastSuccessfulTime)"
                )));
            }
            *value = self.sim.last_successful_time;
            Ok(Status::Ok)
        })())
    }

    pub fn boolean_status(&self, kind: i32, value: &mut i32) -> Status {
        status((|| {
            self.check(Call::GetStatus, "fmi2GetBooleanStatus")?;
            if kind != super::types::TERMINATED {
                return Ok(self.status_not_available(&format!(
                    "fmi2GetBooleanStatus: status kind {kind} is not available (only fmi2Terminated)"
                )));
            }
            *value = self.sim.ended as i32;
            Ok(Status::Ok)
        })())
    }

    /// A status this FMU cannot give: fmi2Discard, not fmi2Error (FMI 2.0.4, 2.1.3: "For
    /// co-simulation: fmi2Discard is returned also if the slave is not able to return the
    /// required status information"; 4.2.3: "If a status is required which cannot be
    /// retrieved by the slave it returns fmi2Discard").
    fn status_not_available(&self, message: &str) -> Status {
        self.log.log(Status::Discard, Category::Warning, message);
        Status::Discard
    }

    /// fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus: allowed where the standard
    /// allows them, but nothing to report (doStep is synchronous): fmi2Discard.
    pub fn no_status(&self, function: &str, why: &str) -> Status {
        status((|| {
            self.check(Call::GetStatus, function)?;
            Ok(self.status_not_available(&format!("{function}: {why}")))
        })())
    }

    /// Refuse a function this FMU does not provide (its capability flag is false).
    pub fn unsupported(&self, call: Call, function: &str, why: &str) -> Status {
        status((|| {
            self.check(call, function)?;
            Err(self.error(&format!("{function} is not supported: {why}")))
        })())
    }

    // FMU states ---------------------------------------------------------------------------

    fn owns(&self, p: *mut Sim) -> bool {
        self.snapshots.contains(&p)
    }

    /// fmi2GetFMUstate: a new state when `*slot` is NULL, else overwrite that state.
    pub fn get_fmu_state(&mut self, slot: &mut *mut Sim) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2GetFMUstate")?;
            self.store(slot, self.sim, "fmi2GetFMUstate")
        })())
    }

    fn store(&mut self, slot: &mut *mut Sim, sim: Sim, function: &str) -> CallResult {
        if slot.is_null() {
            let p = Box::into_raw(Box::new(sim));
            self.snapshots.push(p);
            *slot = p;
        } else if self.owns(*slot) {
            // SAFETY: the pointer is one of ours and still alive.
            unsafe { **slot = sim };
        } else {
            return Err(self.error(&format!(
                "{function}: the FMU state pointer was not made by this instance (or was freed)"
            )));
        }
        Ok(Status::Ok)
    }

    // The pointer is dereferenced only after `owns` found it in this instance's own list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_fmu_state(&mut self, p: *mut Sim) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2SetFMUstate")?;
            if !self.owns(p) {
                return Err(self.error(
                    "fmi2SetFMUstate: the FMU state pointer was not made by this instance (or was freed)",
                ));
            }
            // SAFETY: one of ours, alive.
            self.sim = unsafe { *p };
            Ok(Status::Ok)
        })())
    }

    pub fn free_fmu_state(&mut self, slot: &mut *mut Sim) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2FreeFMUstate")?;
            if slot.is_null() {
                return Ok(Status::Ok);
            }
            let Some(i) = self.snapshots.iter().position(|q| *q == *slot) else {
                return Err(self.error(
                    "fmi2FreeFMUstate: the FMU state pointer was not made by this instance (or was freed)",
                ));
            };
            // SAFETY: removed from the list, freed once.
            drop(unsafe { Box::from_raw(self.snapshots.swap_remove(i)) });
            *slot = std::ptr::null_mut();
            Ok(Status::Ok)
        })())
    }

    pub fn serialized_size(&self, p: *mut Sim, size: &mut usize) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2SerializedFMUstateSize")?;
            if !self.owns(p) {
                return Err(self.error(
                    "fmi2SerializedFMUstateSize: the FMU state pointer was not made by this instance",
                ));
            }
            *size = super::snapshot::size();
            Ok(Status::Ok)
        })())
    }

    // The pointer is dereferenced only after `owns` found it in this instance's own list.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, p: *mut Sim, buffer: &mut [u8]) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2SerializeFMUstate")?;
            if !self.owns(p) {
                return Err(self.error(
                    "fmi2SerializeFMUstate: the FMU state pointer was not made by this instance",
                ));
            }
            if buffer.len() < super::snapshot::size() {
                return Err(self.error(&format!(
                    "fmi2SerializeFMUstate: the buffer has {} bytes, the state needs {} \
                     (fmi2SerializedFMUstateSize)",
                    buffer.len(),
                    super::snapshot::size()
                )));
            }
            // SAFETY: one of ours, alive.
            super::snapshot::encode(unsafe { &*p }, &mut buffer[..super::snapshot::size()]);
            Ok(Status::Ok)
        })())
    }

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut *mut Sim) -> Status {
        status((|| {
            self.check(Call::FmuState, "fmi2DeSerializeFMUstate")?;
            let sim = super::snapshot::decode(bytes)
                .map_err(|e| self.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
            self.store(slot, sim, "fmi2DeSerializeFMUstate")
        })())
    }
}
