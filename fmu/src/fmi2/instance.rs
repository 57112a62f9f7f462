//! One FMU instance: the FMI 2.0 co-simulation state machine over a [`Sim`], value access
//! through the model's table of variables, stepping, and FMU states. Safe Rust: `api.rs`
//! turns C pointers into the slices and values used here, and `call.rs` has checked that the
//! state allows the call ([`Instance::permit`]) before any method here runs. No physics:
//! the flight is `rocket3dof_model::Flight`.

use std::ffi::CStr;

use rocket3dof_model::hybrid;
use rocket3dof_model::vars::{self, Kind, Scalar, Type, Value};
use rocket3dof_model::{Flight, Outcome, Outputs};

use super::function::Function;
use super::logger::{Category, Logger};
use super::sim::{Sim, State};
use super::snapshot;
use super::status::{Fmi2Error, Fmi2Result};
use super::types::{Status, LAST_SUCCESSFUL_TIME, TERMINATED};
use crate::shared::states::FmuStates;
use crate::shared::{me, run};

/// The value type of an fmi2Get/fmi2Set function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CType {
    Real,
    /// Integer and Enumeration variables.
    Integer,
    Boolean,
}

impl CType {
    fn takes(self, ty: Type) -> bool {
        matches!(
            (self, ty),
            (CType::Real, Type::Real)
                | (CType::Integer, Type::Integer | Type::Enumeration(_))
                | (CType::Boolean, Type::Boolean)
        )
    }
}

/// The interface an instance was created for (fmi2Instantiate's fmuType).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    /// Its number in a serialized FMU state: the fmi2Type.
    pub fn code(self) -> u8 {
        match self {
            Interface::ModelExchange => 0,
            Interface::CoSimulation => 1,
        }
    }

    pub fn from_code(code: u8) -> Option<Self> {
        [Interface::ModelExchange, Interface::CoSimulation]
            .into_iter()
            .find(|i| i.code() == code)
    }

    /// The states of its state machine.
    pub fn states(self) -> &'static [State] {
        match self {
            Interface::ModelExchange => &State::MODEL_EXCHANGE,
            Interface::CoSimulation => &State::CO_SIMULATION,
        }
    }
}

pub struct Instance {
    pub log: Logger,
    pub interface: Interface,
    pub sim: Sim,
    /// FMU states handed to the host, owned here: freed by fmi2FreeFMUstate or, for those a
    /// host never freed, when the instance is dropped.
    snapshots: FmuStates<State>,
}

impl Instance {
    pub fn new(log: Logger, interface: Interface) -> Self {
        Self {
            log,
            interface,
            sim: Sim::default(),
            snapshots: FmuStates::default(),
        }
    }

    /// Log an error; the status to return.
    pub fn error(&self, message: &str) -> Fmi2Error {
        self.log.log(Status::Error, Category::Error, message);
        Fmi2Error::Error
    }

    /// Refuse a call that the state machine does not allow now (and log every call when
    /// the host asked for logCalls).
    pub fn permit(&self, f: Function) -> Fmi2Result {
        if self.log.enabled(Category::Calls) {
            // Formatted only when asked for: no allocation on the hot path otherwise.
            let message = format!("{} in state {:?}", f.name(), self.sim.state);
            self.log.log(Status::Ok, Category::Calls, &message);
        }
        if let Some(other) = f.interface().filter(|i| *i != self.interface) {
            return Err(self.error(&format!(
                "{} is a function of {other:?}; this instance was instantiated for {:?}",
                f.name(),
                self.interface
            )));
        }
        if f.allows(self.sim.state) {
            return Ok(());
        }
        let allowed: Vec<String> = self
            .interface
            .states()
            .iter()
            .filter(|s| f.allows(**s))
            .map(|s| format!("{s:?}"))
            .collect();
        Err(self.error(&format!(
            "{} is not allowed in state {:?} (allowed in: {})",
            f.name(),
            self.sim.state,
            if allowed.is_empty() {
                "none: this FMU never has an asynchronous step in progress".to_string()
            } else {
                allowed.join(", ")
            }
        )))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&CStr]) -> Fmi2Result {
        let names =
            Category::parse_all("fmi2SetDebugLogging", categories).map_err(|e| self.error(&e))?;
        self.log.set_debug_logging(on, &names);
        Ok(())
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Result {
        let f = Function::SetupExperiment.name();
        run::check_experiment(f, tolerance, start_time, stop_time).map_err(|e| self.error(&e))?;
        run::set_experiment(&mut self.sim, tolerance, start_time, stop_time);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Fmi2Result {
        self.sim.state = State::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Fmi2Result {
        let p = self.sim.params;
        let refused = |e: &str| {
            self.error(&format!(
                "fmi2ExitInitializationMode: {e}; the instance stays in initialization mode"
            ))
        };
        p.check_consistency().map_err(|e| refused(&e))?;
        p.check_launch().map_err(|e| refused(&e))?;
        if self.interface == Interface::ModelExchange && p.sensitivities {
            return Err(refused(&me::sensitivities_refused(
                "fmi2Instantiate with fmi2CoSimulation",
            )));
        }
        self.sim.flight = Flight::new(&p);
        self.sim.time = self.sim.start_time;
        self.sim.last_successful_time = self.sim.start_time;
        self.sim.ended = false;
        self.sim.state = match self.interface {
            Interface::CoSimulation => State::StepComplete,
            Interface::ModelExchange => State::EventMode,
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> Fmi2Result {
        self.sim.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Fmi2Result {
        self.sim = Sim::default();
        Ok(())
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

    fn variable(&self, vr: u32, ty: CType, f: Function) -> Result<Scalar, Fmi2Error> {
        let s = vars::by_vr(vr).ok_or_else(|| {
            self.error(&format!(
                "{}: value reference {vr} does not exist (the model description lists the \
                 valid ones)",
                f.name(),
            ))
        })?;
        if !ty.takes(s.var.ty) {
            return Err(self.error(&format!(
                "{}: value reference {vr} is {} of type {:?}, not {ty:?}",
                f.name(),
                s.name(),
                s.var.ty
            )));
        }
        Ok(s)
    }

    /// fmi2GetReal / Integer / Boolean: all values or none. In model exchange, a computed
    /// value that is not finite (the equations overflow at the states the host set) is
    /// refused as fmi2GetDerivatives refuses it, except in the Error state, where values
    /// are for debugging only (FMI 2.0.4, 3.2.3, condition 7) and are given as they are.
    /// (In co-simulation the states are the FMU's own integrator's.)
    pub fn get<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        ty: CType,
        f: Function,
        convert: impl Fn(Value) -> T,
    ) -> Fmi2Result {
        // Check every value reference before writing any value: a refused call leaves the
        // host's array as it was.
        for vr in vrs {
            self.variable(*vr, ty, f)?;
        }
        let outputs = self.outputs();
        if ty == CType::Real
            && self.interface == Interface::ModelExchange
            && self.sim.state != State::Error
        {
            for vr in vrs {
                let s = self.variable(*vr, ty, f)?;
                let x = vars::get(s, &self.sim.params, &outputs).as_f64();
                if !x.is_finite() {
                    return self.computed(f, |_| s.name(), &[x]);
                }
            }
        }
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let s = self.variable(*vr, ty, f)?;
            *slot = convert(vars::get(s, &self.sim.params, &outputs));
        }
        Ok(())
    }

    /// fmi2SetReal / Integer / Boolean: every value is checked first; one refused value
    /// refuses the whole call and changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: &[Value], ty: CType, f: Function) -> Fmi2Result {
        let mut params = self.sim.params;
        let mut y = self.sim.flight.y;
        let mut states_set = false;
        for (vr, value) in vrs.iter().zip(values) {
            let s = self.variable(*vr, ty, f)?;
            if let Some(k) = self.continuous_state(s) {
                let x = value.as_f64();
                if !x.is_finite() {
                    return Err(self.error(&format!(
                        "{}: {} = {x} must be finite (a continuous state); nothing was changed",
                        f.name(),
                        s.name()
                    )));
                }
                y[k] = x;
                states_set = true;
                continue;
            }
            self.settable(s, f)?;
            vars::set(s, &mut params, *value)
                .map_err(|e| self.error(&format!("{}: {e}", f.name())))?;
        }
        if states_set {
            self.sim.flight.set_states(&y);
        }
        if matches!(self.sim.state, State::StepComplete | State::EventMode) {
            // During the flight the flight says what may change.
            self.sim
                .flight
                .retune(&self.sim.params, &params)
                .map_err(|e| self.error(&format!("{}: {e}; nothing was changed", f.name())))?;
        }
        self.sim.params = params;
        Ok(())
    }

    /// The index in the state vector of a continuous-time state variable that a host may
    /// set now: in continuous-time mode of model exchange (FMI 2.0.4, 3.2.3, note 5: "and
    /// for a continuous-time state variable"), like fmi2SetContinuousStates for one state.
    fn continuous_state(&self, s: Scalar) -> Option<usize> {
        if self.sim.state != State::ContinuousTimeMode || s.var.len != 1 {
            return None;
        }
        hybrid::STATE_NAMES.iter().position(|n| *n == s.var.name)
    }

    fn settable(&self, s: Scalar, f: Function) -> Fmi2Result {
        use State::{ContinuousTimeMode, InitializationMode, Instantiated};
        let ok = match (s.var.kind, self.sim.state) {
            (Kind::Output | Kind::Local, _) => false,
            (Kind::Input, _) => true,
            (Kind::TunableParameter, ContinuousTimeMode) => false,
            (Kind::TunableParameter, _) => true,
            (Kind::FixedParameter, Instantiated | InitializationMode) => true,
            (Kind::FixedParameter, _) => false,
        };
        if ok {
            return Ok(());
        }
        let why = match (s.var.kind, self.sim.state) {
            (Kind::Output, _) => "it is an output",
            (Kind::Local, _) => "it is computed by the model",
            (Kind::TunableParameter, _) => {
                "in continuous-time mode only inputs can change: set a tunable parameter in \
                 event mode (fmi2EnterEventMode)"
            }
            _ => {
                "it is a fixed parameter: set it before fmi2ExitInitializationMode, or call \
                 fmi2Reset first"
            }
        };
        Err(self.error(&format!(
            "{}: {} cannot be set now: {why}",
            f.name(),
            s.name()
        )))
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Fmi2Result {
        let t_end = run::check_step(&self.sim, Function::DoStep.name(), t, h, true)
            .map_err(|e| self.error(&e))?;
        let p = self.sim.params;
        let rtol = run::tolerance(&self.sim);
        let log = &self.log;
        let mut events = |line: &str| log.log(Status::Ok, Category::Events, line);
        let events = log
            .enabled(Category::Events)
            .then_some(&mut events as &mut dyn FnMut(&str));
        let result = run::advance(&mut self.sim, rtol, t_end, events);
        match result {
            Ok(Outcome::Reached) => {
                self.sim.time = t_end;
                self.sim.last_successful_time = t_end;
                Ok(())
            }
            Ok(Outcome::Ended) => {
                let t_end = self.sim.start_time + self.sim.flight.t;
                self.sim.time = t_end;
                self.sim.last_successful_time = t_end;
                self.sim.ended = true;
                self.sim.state = State::StepFailed;
                let what = self.sim.flight.end().expect("the flight has ended");
                if self.log.enabled(Category::Events) {
                    self.log.log(
                        Status::Discard,
                        Category::Events,
                        &format!(
                            "{what} at t = {t_end} s: the flight has ended \
                             (fmi2GetBooleanStatus(fmi2Terminated) = true)"
                        ),
                    );
                }
                Err(Fmi2Error::Discard)
            }
            Err(e) => {
                self.sim.state = State::Error;
                let hint = run::overflow_hint(&e, &p);
                Err(self.error(&format!(
                    "fmi2DoStep: {e}{hint}. The instance is now in the Error state: \
                     fmi2Reset, or fmi2SetFMUstate to a saved state, to go on"
                )))
            }
        }
    }

    pub fn real_status(&self, kind: i32, value: &mut f64) -> Fmi2Result {
        if kind != LAST_SUCCESSFUL_TIME {
            return Err(self.status_not_available(&format!(
                "fmi2GetRealStatus: status kind {kind} is not available (only fmi2LastSuccessfulTime)"
            )));
        }
        *value = self.sim.last_successful_time;
        Ok(())
    }

    pub fn boolean_status(&self, kind: i32, value: &mut i32) -> Fmi2Result {
        if kind != TERMINATED {
            return Err(self.status_not_available(&format!(
                "fmi2GetBooleanStatus: status kind {kind} is not available (only fmi2Terminated)"
            )));
        }
        *value = self.sim.ended as i32;
        Ok(())
    }

    /// A status this FMU cannot give: fmi2Discard, not fmi2Error (FMI 2.0.4, 2.1.3: "For
    /// co-simulation: fmi2Discard is returned also if the slave is not able to return the
    /// required status information"; 4.2.3: "If a status is required which cannot be
    /// retrieved by the slave it returns fmi2Discard").
    pub fn status_not_available(&self, message: &str) -> Fmi2Error {
        self.log.log(Status::Discard, Category::Warning, message);
        Fmi2Error::Discard
    }

    /// Refuse a function this FMU does not provide (its capability flag is false).
    pub fn unsupported(&self, f: Function, why: &str) -> Fmi2Result {
        Err(self.error(&format!("{} is not supported: {why}", f.name())))
    }

    // FMU states ---------------------------------------------------------------------------

    fn foreign(&self, f: Function) -> Fmi2Error {
        self.error(&format!(
            "{}: the FMU state pointer was not made by this instance (or was freed)",
            f.name()
        ))
    }

    /// One of this instance's states, or an error naming the function.
    fn saved(&self, p: *mut Sim, f: Function) -> Result<&Sim, Fmi2Error> {
        self.snapshots.get(p).map_err(|_| self.foreign(f))
    }

    /// fmi2GetFMUstate.
    pub fn get_fmu_state(&mut self, slot: &mut *mut Sim) -> Fmi2Result {
        let f = Function::GetFmuState;
        self.snapshots
            .store(slot, self.sim)
            .map_err(|_| self.foreign(f))
    }

    /// (Every state this instance holds is of its own interface type: made by
    /// fmi2GetFMUstate here, or checked by fmi2DeSerializeFMUstate.)
    pub fn set_fmu_state(&mut self, p: *mut Sim) -> Fmi2Result {
        self.sim = *self.saved(p, Function::SetFmuState)?;
        Ok(())
    }

    pub fn free_fmu_state(&mut self, slot: &mut *mut Sim) -> Fmi2Result {
        let f = Function::FreeFmuState;
        self.snapshots.free(slot).map_err(|_| self.foreign(f))
    }

    pub fn serialized_size(&self, p: *mut Sim, size: &mut usize) -> Fmi2Result {
        self.saved(p, Function::SerializedFmuStateSize)?;
        *size = snapshot::SIZE;
        Ok(())
    }

    pub fn serialize(&self, p: *mut Sim, buffer: &mut [u8]) -> Fmi2Result {
        let sim = self.saved(p, Function::SerializeFmuState)?;
        if buffer.len() < snapshot::SIZE {
            return Err(self.error(&format!(
                "fmi2SerializeFMUstate: the buffer has {} bytes, the state needs {} \
                 (fmi2SerializedFMUstateSize)",
                buffer.len(),
                snapshot::SIZE
            )));
        }
        snapshot::encode(sim, self.interface.code(), &mut buffer[..snapshot::SIZE]);
        Ok(())
    }

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut *mut Sim) -> Fmi2Result {
        let (sim, saved_by) = snapshot::decode(bytes)
            .map_err(|e| self.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        let saved_by = Interface::from_code(saved_by);
        if saved_by != Some(self.interface) || !self.interface.states().contains(&sim.state) {
            return Err(self.error(&format!(
                "fmi2DeSerializeFMUstate: the state was saved by an instance for {saved_by:?} \
                 in {:?}; this instance is for {:?} (an FMU state belongs to one interface \
                 type)",
                sim.state, self.interface
            )));
        }
        let f = Function::DeSerializeFmuState;
        self.snapshots.store(slot, sim).map_err(|_| self.foreign(f))
    }
}
