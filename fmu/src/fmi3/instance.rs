//! One FMI 3.0 instance, co-simulation or Model Exchange (`model_exchange.rs` has the
//! latter's own functions): the state machine over the shared `Sim`, values (scalars and
//! arrays) through the model's table of variables, stepping, and FMU states.
//! Safe Rust: `api.rs` turns C pointers into slices, `call.rs` has checked the state
//! ([`Instance::permit`]) before any method here runs. No physics: the flight is
//! `rocket3dof_model::Flight`.
//!
//! Values: a row of the table is one FMI 3.0 variable, its value reference the row's `vr`;
//! an array row takes `len` consecutive values, and `nValues` must be the sum over the value
//! references of a call. The independent variable `time` is [`TIME_VR`], the event
//! indicators (variables of FMI 3.0 only) follow it from
//! [`rocket3dof_description::EVENT_INDICATOR_VR`].

use std::ffi::CStr;

use rocket3dof_description::{event_indicator, TIME_VR};
use rocket3dof_model::hybrid::Indicator;
use rocket3dof_model::vars::{self, Kind, Type, Value, Variable};
use rocket3dof_model::{Flight, Outcome, Outputs};

use super::function::{Function, Interface, Use};
use super::logger::Logger;
use super::sim::{Sim, State};
use super::status::{Fmi3Error, Fmi3Result};
use super::types::Status;
use crate::fmi2::logger::Category;
use crate::fmi2::snapshot;
use crate::shared::states::FmuStates;
use crate::shared::{me, run};

/// The variable types this FMU has, with the function family that reads and writes each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CType {
    Float64,
    Int32,
    /// Enumerations (FMI 3.0 reads and writes them with fmi3Get/SetInt64).
    Int64,
    Boolean,
}

impl CType {
    fn takes(self, ty: Type) -> bool {
        matches!(
            (self, ty),
            (CType::Float64, Type::Real)
                | (CType::Int32, Type::Integer)
                | (CType::Int64, Type::Enumeration(_))
                | (CType::Boolean, Type::Boolean)
        )
    }
}

/// The FMI 3.0 element of a row's type, and how it is read and written.
fn type_name(ty: Type) -> &'static str {
    match ty {
        Type::Real => "Float64 (fmi3Get/SetFloat64)",
        Type::Integer => "Int32 (fmi3Get/SetInt32)",
        Type::Boolean => "Boolean (fmi3Get/SetBoolean)",
        Type::Enumeration(_) => "Enumeration (fmi3Get/SetInt64)",
    }
}

/// What a value reference names.
#[derive(Clone, Copy, Debug)]
enum Target {
    Time,
    Indicator(Indicator),
    Row(&'static Variable),
}

impl Target {
    fn len(self) -> usize {
        match self {
            Target::Time | Target::Indicator(_) => 1,
            Target::Row(v) => v.len,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Target::Time => "time",
            Target::Indicator(i) => i.name(),
            Target::Row(v) => v.name,
        }
    }
}

pub struct Instance {
    pub log: Logger,
    pub interface: Interface,
    pub sim: Sim,
    /// FMU states handed to the host, owned here: freed by fmi3FreeFMUState or, for those a
    /// host never freed, when the instance is dropped.
    snapshots: FmuStates<State>,
}

/// This instance's interface type in a serialized FMU state (`fmi2::snapshot`).
const CO_SIMULATION: u8 = 1;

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
    pub fn error(&self, message: &str) -> Fmi3Error {
        self.log.log(Status::Error, Category::Error, message);
        Fmi3Error::Error
    }

    /// Refuse a function this FMU does not provide, or one the state does not allow now
    /// (and log every call when the host asked for logCalls).
    pub fn permit(&self, f: Function) -> Fmi3Result {
        if self.log.enabled(Category::Calls) {
            let message = format!("{} in state {:?}", f.name(), self.sim.state);
            self.log.log(Status::Ok, Category::Calls, &message);
        }
        let allowed = match f.usage(self.interface) {
            Use::No(why) => {
                return Err(self.error(&format!("{} is not supported: {why}", f.name())))
            }
            Use::In(_) if f.allows(self.interface, self.sim.state) => return Ok(()),
            Use::In(_) => self
                .interface
                .states()
                .iter()
                .filter(|s| f.allows(self.interface, **s))
                .map(|s| format!("{s:?}"))
                .collect::<Vec<_>>(),
        };
        Err(self.error(&format!(
            "{} is not allowed in state {:?} (allowed in: {}); the instance is now Terminated",
            f.name(),
            self.sim.state,
            allowed.join(", ")
        )))
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&CStr]) -> Fmi3Result {
        let names =
            Category::parse_all("fmi3SetDebugLogging", categories).map_err(|e| self.error(&e))?;
        self.log.set_debug_logging(on, &names);
        Ok(())
    }

    /// fmi3EnterInitializationMode: the experiment (FMI 2.0's fmi2SetupExperiment), then
    /// Initialization Mode.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi3Result {
        let f = Function::EnterInitializationMode.name();
        run::check_experiment(f, tolerance, start_time, stop_time).map_err(|e| self.error(&e))?;
        run::set_experiment(&mut self.sim, tolerance, start_time, stop_time);
        self.sim.state = State::InitializationMode;
        Ok(())
    }

    /// fmi3ExitInitializationMode: in co-simulation (without Event Mode) straight to Step
    /// Mode, in Model Exchange to Event Mode.
    pub fn exit_initialization_mode(&mut self) -> Fmi3Result {
        let p = self.sim.params;
        let refused = |e: &str| {
            self.error(&format!(
                "fmi3ExitInitializationMode: {e}; the instance is now Terminated (fmi3Reset \
                 to start again)"
            ))
        };
        p.check_consistency().map_err(|e| refused(&e))?;
        if self.interface == Interface::ModelExchange {
            p.check_launch().map_err(|e| refused(&e))?;
            if p.sensitivities {
                return Err(refused(&me::sensitivities_refused(
                    "fmi3InstantiateCoSimulation",
                )));
            }
        }
        self.sim.flight = Flight::new(&p);
        self.sim.time = self.sim.start_time;
        self.sim.last_successful_time = self.sim.start_time;
        self.sim.ended = false;
        self.sim.state = match self.interface {
            Interface::CoSimulation => State::StepMode,
            Interface::ModelExchange => State::EventMode,
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> Fmi3Result {
        self.sim.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Fmi3Result {
        self.sim = Sim::default();
        Ok(())
    }

    /// The outputs now: before the flight starts, those of a flight from the parameters as
    /// they are.
    fn outputs(&self) -> Outputs {
        let p = &self.sim.params;
        match self.sim.state {
            State::Instantiated | State::InitializationMode => Flight::new(p).outputs(p),
            State::StepMode | State::EventMode | State::ContinuousTimeMode | State::Terminated => {
                self.sim.flight.outputs(p)
            }
        }
    }

    fn target(&self, vr: u32, ty: CType, f: Function) -> Result<Target, Fmi3Error> {
        if let Some(i) = event_indicator(vr) {
            if ty != CType::Float64 {
                return Err(self.error(&format!(
                    "{}: value reference {vr} is event_indicator.{}, of type Float64 \
                     (fmi3GetFloat64), not {ty:?}",
                    f.name(),
                    i.name()
                )));
            }
            return Ok(Target::Indicator(i));
        }
        if vr == TIME_VR {
            if ty != CType::Float64 {
                return Err(self.error(&format!(
                    "{}: value reference {vr} is time, of type Float64 (fmi3GetFloat64), not \
                     {ty:?}",
                    f.name()
                )));
            }
            return Ok(Target::Time);
        }
        let s = match vars::by_vr(vr) {
            Some(s) if s.index == 0 => s,
            Some(s) => {
                return Err(self.error(&format!(
                    "{}: value reference {vr} does not exist in the FMI 3.0 model description: \
                     it is element {} of the array {} (value reference {}, {} elements), which \
                     FMI 3.0 reads and writes whole",
                    f.name(),
                    s.index + 1,
                    s.var.name,
                    s.var.vr,
                    s.var.len
                )))
            }
            None => {
                return Err(self.error(&format!(
                    "{}: value reference {vr} does not exist (the model description lists the \
                     valid ones)",
                    f.name()
                )))
            }
        };
        if !ty.takes(s.var.ty) {
            return Err(self.error(&format!(
                "{}: value reference {vr} is {}, of type {}, not {ty:?}",
                f.name(),
                s.var.name,
                type_name(s.var.ty)
            )));
        }
        Ok(Target::Row(s.var))
    }

    /// The variables of a call, checked against `nValues`.
    fn targets(
        &self,
        vrs: &[u32],
        n_values: usize,
        ty: CType,
        f: Function,
    ) -> Result<Vec<Target>, Fmi3Error> {
        let targets = vrs
            .iter()
            .map(|vr| self.target(*vr, ty, f))
            .collect::<Result<Vec<_>, _>>()?;
        let total: usize = targets.iter().map(|t| t.len()).sum();
        if total != n_values {
            let mut held: Vec<String> = targets
                .iter()
                .take(8)
                .map(|t| format!("{} {}", t.name(), t.len()))
                .collect();
            if targets.len() > 8 {
                held.push(format!("and {} more", targets.len() - 8));
            }
            return Err(self.error(&format!(
                "{}: nValues = {n_values}, but the {} value references hold {total} values \
                 ({}): an array takes one value per element",
                f.name(),
                vrs.len(),
                held.join(", ")
            )));
        }
        Ok(targets)
    }

    /// fmi3GetFloat64 / Int32 / Int64 / Boolean: all values or none.
    pub fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        ty: CType,
        f: Function,
        convert: impl Fn(Value) -> T,
    ) -> Fmi3Result {
        let targets = self.targets(vrs, out.len(), ty, f)?;
        let outputs = self.outputs();
        let mut slots = out.iter_mut();
        for t in targets {
            match t {
                Target::Time => {
                    *slots.next().expect("counted") = convert(Value::Real(self.sim.time));
                }
                Target::Indicator(i) => {
                    let z = self.me_flight().event_indicators(&self.sim.params);
                    let k = Indicator::ALL.iter().position(|x| *x == i).expect("listed");
                    *slots.next().expect("counted") = convert(Value::Real(z[k]));
                }
                Target::Row(v) => {
                    for k in 0..v.len {
                        let s = vars::by_vr(v.vr + k as u32).expect("an element of the row");
                        *slots.next().expect("counted") =
                            convert(vars::get(s, &self.sim.params, &outputs));
                    }
                }
            }
        }
        Ok(())
    }

    /// fmi3SetFloat64 / Int32 / Int64 / Boolean: every value is checked first; one refused
    /// value refuses the whole call and changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: &[Value], ty: CType, f: Function) -> Fmi3Result {
        let targets = self.targets(vrs, values.len(), ty, f)?;
        let mut params = self.sim.params;
        let mut values = values.iter();
        for t in targets {
            let v = match t {
                Target::Row(v) => v,
                Target::Time => {
                    return Err(self.error(&format!(
                        "{}: time is the independent variable and cannot be set: only \
                         fmi3DoStep (co-simulation) or fmi3SetTime (Model Exchange) advances it",
                        f.name()
                    )))
                }
                Target::Indicator(i) => {
                    return Err(self.error(&format!(
                        "{}: event_indicator.{} cannot be set: it is computed by the model",
                        f.name(),
                        i.name()
                    )))
                }
            };
            self.settable(v, f)?;
            for k in 0..v.len {
                let s = vars::by_vr(v.vr + k as u32).expect("an element of the row");
                let value = *values.next().expect("counted");
                vars::set(s, &mut params, value)
                    .map_err(|e| self.error(&format!("{}: {e}", f.name())))?;
            }
        }
        if matches!(self.sim.state, State::StepMode | State::EventMode) {
            // During the flight the flight says what may change.
            self.sim
                .flight
                .retune(&self.sim.params, &params)
                .map_err(|e| self.error(&format!("{}: {e}; nothing was changed", f.name())))?;
        }
        self.sim.params = params;
        Ok(())
    }

    fn settable(&self, v: &Variable, f: Function) -> Fmi3Result {
        use State::{ContinuousTimeMode, EventMode, StepMode};
        let why = match (v.kind, self.sim.state) {
            (Kind::Output, _) => "it is an output",
            (Kind::FixedParameter, StepMode | EventMode | ContinuousTimeMode) => {
                "it is a fixed parameter: set it before fmi3ExitInitializationMode, or call \
                 fmi3Reset first"
            }
            (Kind::TunableParameter, ContinuousTimeMode) => {
                "in Continuous-Time Mode only continuous inputs can change: set a tunable \
                 parameter in Event Mode (fmi3EnterEventMode)"
            }
            _ => return Ok(()),
        };
        Err(self.error(&format!(
            "{}: {} cannot be set now: {why}",
            f.name(),
            v.name
        )))
    }

    /// The calls for types this FMU has no variables of (Float32, the small and unsigned
    /// integers, String, Binary): an empty call succeeds, any value reference is refused
    /// with what it is.
    pub fn no_variables(&self, vrs: &[u32], ty: &str, f: Function) -> Fmi3Result {
        let Some(vr) = vrs.first() else {
            return Ok(());
        };
        let what = if *vr == TIME_VR {
            "time, of type Float64 (fmi3GetFloat64)".to_string()
        } else if let Some(i) = event_indicator(*vr) {
            format!(
                "event_indicator.{}, of type Float64 (fmi3GetFloat64)",
                i.name()
            )
        } else {
            match vars::by_vr(*vr) {
                Some(s) if s.index == 0 => {
                    format!("{}, of type {}", s.var.name, type_name(s.var.ty))
                }
                _ => "no variable of this FMU".to_string(),
            }
        };
        Err(self.error(&format!(
            "{}: value reference {vr} is {what}: this FMU has no {ty} variables",
            f.name()
        )))
    }

    /// fmi3DoStep: `Ok(true)` is the end of the flight (terminateSimulation), at
    /// `sim.last_successful_time`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<bool, Fmi3Error> {
        let f = Function::DoStep.name();
        let now = self.sim.time;
        if self.sim.ended {
            return Err(self.error(&format!(
                "{f}: the flight ended at t = {now} s (fmi3DoStep returned terminateSimulation \
                 = true): call fmi3Terminate, or fmi3Reset or fmi3SetFMUState to fly again"
            )));
        }
        let t_end = run::check_step(&self.sim, f, t, h, false).map_err(|e| self.error(&e))?;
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
                Ok(false)
            }
            Ok(Outcome::Ended) => {
                let t_end = self.sim.start_time + self.sim.flight.t;
                self.sim.time = t_end;
                self.sim.last_successful_time = t_end;
                self.sim.ended = true;
                let what = self.sim.flight.end().expect("the flight has ended");
                self.log.log(
                    Status::Ok,
                    Category::Events,
                    &format!(
                        "{what} at t = {t_end} s: the flight has ended (terminateSimulation = \
                         true, lastSuccessfulTime = {t_end} s)"
                    ),
                );
                Ok(true)
            }
            Err(e) => {
                let hint = run::overflow_hint(&e, &p);
                Err(self.error(&format!(
                    "{f}: {e}{hint}. The instance is now Terminated: fmi3Reset, or \
                     fmi3SetFMUState to a saved state, to go on"
                )))
            }
        }
    }

    // FMU states ---------------------------------------------------------------------------

    fn foreign(&self, f: Function) -> Fmi3Error {
        self.error(&format!(
            "{}: the FMU state pointer was not made by this instance (or was freed)",
            f.name()
        ))
    }

    fn saved(&self, p: *mut Sim, f: Function) -> Result<&Sim, Fmi3Error> {
        self.snapshots.get(p).map_err(|_| self.foreign(f))
    }

    pub fn get_fmu_state(&mut self, slot: &mut *mut Sim) -> Fmi3Result {
        let f = Function::GetFmuState;
        self.snapshots
            .store(slot, self.sim)
            .map_err(|_| self.foreign(f))
    }

    pub fn set_fmu_state(&mut self, p: *mut Sim) -> Fmi3Result {
        let saved = *self.saved(p, Function::SetFmuState)?;
        self.own_interface(Function::SetFmuState, &saved)?;
        self.sim = saved;
        Ok(())
    }

    /// A state saved in a state of the other interface type cannot be set here.
    fn own_interface(&self, f: Function, saved: &Sim) -> Fmi3Result {
        if self.interface.states().contains(&saved.state) {
            return Ok(());
        }
        Err(self.error(&format!(
            "{}: the state was saved in {:?}, a state of the other interface type; this \
             instance is {:?}",
            f.name(),
            saved.state,
            self.interface
        )))
    }

    pub fn free_fmu_state(&mut self, slot: &mut *mut Sim) -> Fmi3Result {
        let f = Function::FreeFmuState;
        self.snapshots.free(slot).map_err(|_| self.foreign(f))
    }

    pub fn serialized_size(&self, p: *mut Sim, size: &mut usize) -> Fmi3Result {
        self.saved(p, Function::SerializedFmuStateSize)?;
        *size = snapshot::SIZE;
        Ok(())
    }

    pub fn serialize(&self, p: *mut Sim, buffer: &mut [u8]) -> Fmi3Result {
        let sim = self.saved(p, Function::SerializeFmuState)?;
        if buffer.len() < snapshot::SIZE {
            return Err(self.error(&format!(
                "fmi3SerializeFMUState: the buffer has {} bytes, the state needs {} \
                 (fmi3SerializedFMUStateSize)",
                buffer.len(),
                snapshot::SIZE
            )));
        }
        snapshot::encode(sim, CO_SIMULATION, &mut buffer[..snapshot::SIZE]);
        Ok(())
    }

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut *mut Sim) -> Fmi3Result {
        let (sim, saved_by) = snapshot::decode(bytes)
            .map_err(|e| self.error(&format!("fmi3DeserializeFMUState: {e}")))?;
        if saved_by != CO_SIMULATION {
            return Err(self.error(
                "fmi3DeserializeFMUState: the state was saved by a model-exchange instance; \
                 this instance is for co-simulation (an FMU state belongs to one interface type)",
            ));
        }
        let f = Function::DeserializeFmuState;
        self.own_interface(f, &sim)?;
        self.snapshots.store(slot, sim).map_err(|_| self.foreign(f))
    }
}
