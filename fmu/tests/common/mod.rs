//! A small FMI 2.0 host for the robustness tests: it calls the exported C functions of
//! `rocket3dof::fmi2::api` directly (the same code as the packaged .so), records every log
//! message per instance, and knows the states of the co-simulation state machine on its
//! own (nothing here is imported from the FMU's `instance.rs`, so the tests check the FMU
//! against the standard rather than against itself).

#![allow(dead_code, unused_imports)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

pub use rocket3dof::fmi2::api::*;
pub use rocket3dof::fmi2::types::{
    CallbackFunctions, CallbackLogger, Component, EventInfo, FmuStatePtr, Status, CO_SIMULATION,
    DO_STEP_STATUS, LAST_SUCCESSFUL_TIME, MODEL_EXCHANGE, PENDING_STATUS, TERMINATED,
};
use rocket3dof::GUID;

pub const OK: Status = Status::Ok;
pub const DISCARD: Status = Status::Discard;
pub const ERROR: Status = Status::Error;

/// One message the FMU sent to the logger callback.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: i32,
    pub category: String,
    pub text: String,
}

/// The messages of one instance (its componentEnvironment points here).
#[derive(Default)]
pub struct Log(pub Mutex<Vec<Message>>);

impl Log {
    pub fn len(&self) -> usize {
        self.0.lock().unwrap().len()
    }
    pub fn since(&self, n: usize) -> Vec<Message> {
        self.0.lock().unwrap()[n..].to_vec()
    }
    pub fn all(&self) -> Vec<Message> {
        self.0.lock().unwrap().clone()
    }
}

/// The logger. fmi2CallbackLogger is C-variadic, which stable Rust cannot define; the FMU
/// always calls it with the format "%s" and exactly one string argument, and on the SysV
/// x86-64 and AArch64 Linux ABIs a variadic call with pointer arguments passes them exactly
/// as a call of this fixed-argument function does (fmpy's ctypes logger relies on the same).
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    assert_eq!(
        text(format),
        "%s",
        "the FMU must log through a \"%s\" format"
    );
    if let Some(log) = (env as *const Log).as_ref() {
        log.0.lock().unwrap().push(Message {
            status,
            category: text(category),
            text: text(message),
        });
    }
}

type FixedLogger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// fmi2CallbackLogger without the Option.
type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);

pub fn logger() -> CallbackLogger {
    // SAFETY: see `record`: same size, and the FMU passes exactly these arguments.
    Some(unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(record as FixedLogger) })
}

pub fn callbacks(log: &Log) -> CallbackFunctions {
    CallbackFunctions {
        logger: logger(),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// The states of the FMI 2.0 co-simulation state machine a synchronous slave can be in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

pub const STATES: [St; 6] = [
    St::Instantiated,
    St::InitializationMode,
    St::StepComplete,
    St::StepFailed,
    St::Terminated,
    St::Error,
];

/// An instance with its own log; freed on drop.
pub struct Fmu {
    pub c: Component,
    pub log: Box<Log>,
    callbacks: Box<CallbackFunctions>,
}

// The tests move instances into threads; the FMU keeps no thread affinity.
unsafe impl Send for Fmu {}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

impl Fmu {
    pub fn new() -> Self {
        Self::named("test", false)
    }

    pub fn named(name: &str, logging_on: bool) -> Self {
        Self::instantiate(name, CO_SIMULATION, logging_on)
    }

    /// An instance for model exchange (fmuType = fmi2ModelExchange).
    pub fn model_exchange(name: &str, logging_on: bool) -> Self {
        Self::instantiate(name, MODEL_EXCHANGE, logging_on)
    }

    pub fn instantiate(name: &str, fmu_type: i32, logging_on: bool) -> Self {
        let log = Box::<Log>::default();
        let callbacks = Box::new(callbacks(&log));
        let (name, guid) = (cstr(name), cstr(GUID));
        let resources = cstr("file:///nonexistent/resources");
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                logging_on as i32,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed: {:?}", log.all());
        Self { c, log, callbacks }
    }

    /// Messages logged with status fmi2Error since `n`.
    pub fn errors_since(&self, n: usize) -> Vec<String> {
        self.log
            .since(n)
            .into_iter()
            .filter(|m| m.status == ERROR as i32)
            .map(|m| m.text)
            .collect()
    }

    pub fn last_error(&self) -> String {
        self.errors_since(0).pop().unwrap_or_default()
    }

    /// Call `f`; if it returns fmi2Error, assert that it logged why, and return the message.
    pub fn checked(&self, what: &str, f: impl FnOnce() -> Status) -> (Status, String) {
        let n = self.log.len();
        let s = f();
        (s, self.check_log_since(n, what, s))
    }

    /// After a call that returned `s`: an fmi2Error must have logged a reason, and nothing
    /// may have panicked inside the FMU. Returns the error messages since `n`.
    pub fn check_log_since(&self, n: usize, what: &str, s: Status) -> String {
        let errors = self.errors_since(n);
        if s == ERROR {
            assert!(
                !errors.is_empty(),
                "{what} returned fmi2Error without logging why"
            );
        }
        for m in self.log.since(n) {
            assert!(
                !m.text.contains("internal error"),
                "{what}: the FMU panicked inside: {}",
                m.text
            );
        }
        errors.join(" | ")
    }

    pub fn setup(&self, stop: Option<f64>) -> Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                0.0,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> Status {
        unsafe { fmi2Reset(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// Setup, enter and exit initialization mode: StepComplete (asserts every call is OK).
    pub fn initialize(&self) {
        assert_eq!(self.setup(None), OK, "{:?}", self.log.all());
        assert_eq!(self.enter(), OK, "{:?}", self.log.all());
        assert_eq!(self.exit(), OK, "{:?}", self.log.all());
    }

    pub fn set_real(&self, vr: u32, x: f64) -> Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }
    pub fn set_integer(&self, vr: u32, x: i32) -> Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &x) }
    }
    pub fn set_boolean(&self, vr: u32, x: bool) -> Status {
        let b = x as i32;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }
    pub fn get_real(&self, vr: u32) -> (Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    pub fn get_integer(&self, vr: u32) -> (Status, i32) {
        let mut x = i32::MIN;
        let s = unsafe { fmi2GetInteger(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    pub fn get_boolean(&self, vr: u32) -> (Status, i32) {
        let mut x = -1;
        let s = unsafe { fmi2GetBoolean(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    pub fn real(&self, name: &str) -> f64 {
        let (s, x) = self.get_real(vr(name));
        assert_eq!(s, OK, "get {name}: {}", self.last_error());
        x
    }
    pub fn set(&self, name: &str, x: f64) -> Status {
        let v = var(name);
        match v.ty {
            Ty::Real => self.set_real(v.vr, x),
            Ty::Integer => self.set_integer(v.vr, x as i32),
            Ty::Boolean => self.set_boolean(v.vr, x != 0.0),
        }
    }
    /// Set, asserting OK.
    pub fn put(&self, name: &str, x: f64) {
        let s = self.set(name, x);
        assert_eq!(s, OK, "set {name} = {x}: {}", self.last_error());
    }

    pub fn last_successful_time(&self) -> (Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { fmi2GetRealStatus(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        (s, t)
    }
    pub fn terminated(&self) -> (Status, i32) {
        let mut b = -1;
        let s = unsafe { fmi2GetBooleanStatus(self.c, TERMINATED, &mut b) };
        (s, b)
    }

    /// Every output, as (name, value) (Booleans as 0 or 1); asserts the calls succeed.
    pub fn outputs(&self) -> Vec<(String, f64)> {
        model_variables()
            .iter()
            .filter(|v| v.causality == "output")
            .map(|v| {
                let x = match v.ty {
                    Ty::Real => {
                        let (s, x) = self.get_real(v.vr);
                        assert_eq!(s, OK, "get {}: {}", v.name, self.last_error());
                        x
                    }
                    Ty::Integer => {
                        let (s, i) = self.get_integer(v.vr);
                        assert_eq!(s, OK, "get {}: {}", v.name, self.last_error());
                        i as f64
                    }
                    Ty::Boolean => {
                        let (s, b) = self.get_boolean(v.vr);
                        assert_eq!(s, OK, "get {}: {}", v.name, self.last_error());
                        b as f64
                    }
                };
                (v.name.clone(), x)
            })
            .collect()
    }

    /// Step with `h` from the FMU's time until the flight ends (Discard), fails (Error) or
    /// `t_end` is reached.
    /// Returns the last status and the time reached.
    pub fn fly(&self, h: f64, t_end: f64) -> (Status, f64) {
        let mut t = self.last_successful_time().1; // the FMU's time
        loop {
            let step = h.min(t_end - t);
            if step <= 0.0 {
                return (OK, t);
            }
            let s = self.do_step(t, step);
            match s {
                OK => t += step,
                DISCARD => return (s, self.last_successful_time().1),
                _ => return (s, t),
            }
        }
    }

    /// Drive a fresh instance into state `st` by ordinary calls.
    ///
    /// StepFailed: the flight ends at apogee (end_at_apogee), doStep returns fmi2Discard.
    /// Error: see [`into_error`].
    pub fn drive(&self, st: St) {
        match st {
            St::Instantiated => {}
            St::InitializationMode => {
                assert_eq!(self.setup(None), OK);
                assert_eq!(self.enter(), OK);
            }
            St::StepComplete => {
                self.initialize();
                assert_eq!(self.do_step(0.0, 1.0), OK, "{}", self.last_error());
            }
            St::StepFailed => {
                self.put("end_at_apogee", 1.0);
                self.initialize();
                assert_eq!(self.do_step(0.0, 1000.0), DISCARD, "{}", self.last_error());
            }
            St::Terminated => {
                self.drive(St::StepComplete);
                assert_eq!(self.terminate(), OK);
            }
            St::Error => into_error(self),
        }
    }
}

/// The documented way into the Error state through legal calls only: g0 = 1e-300 m/s2 obeys
/// its rule (0 < g0 <= 1000) but makes the exhaust velocity g0 Isp ~ 2e-298 m/s, so the mass
/// flow F / (g0 Isp) overflows at ignition; the integrator cannot take a step, doStep returns
/// fmi2Error and the instance is in the Error state (only Get*, the FMU-state functions,
/// fmi2Reset and fmi2FreeInstance are allowed there).
pub fn into_error(fmu: &Fmu) {
    fmu.put("g0", 1e-300);
    fmu.initialize();
    let (s, why) = fmu.checked("doStep into Error", || fmu.do_step(0.0, 1.0));
    assert_eq!(s, ERROR, "expected the flight to fail");
    assert!(why.contains("step size"), "{why}");
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
        let _ = &self.callbacks;
    }
}

// The model description, read from the XML the host sees -----------------------------------

/// The FMI 2.0 types the XML declares. The model's enumerations (thrust_model, drag_model,
/// after_impact) are Integers there, with their items' min and max (libcosim ignores FMI 2.0
/// Enumerations; fmu/description/src/xml.rs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
}

#[derive(Clone, Debug)]
pub struct ModelVariable {
    pub name: String,
    pub vr: u32,
    pub ty: Ty,
    pub causality: String,
    pub variability: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The `derivative` attribute of a Real: the 1-based index of the variable it is the
    /// time derivative of.
    pub derivative: Option<usize>,
}

/// The ScalarVariables of modelDescription.xml (as written by the FMU crate for build.rs).
pub fn model_variables() -> &'static [ModelVariable] {
    static VARS: std::sync::LazyLock<Vec<ModelVariable>> = std::sync::LazyLock::new(|| {
        parse(
            &std::fs::read_to_string(rocket3dof::MODEL_DESCRIPTION_PATH)
                .expect("the XML build.rs wrote"),
        )
    });
    &VARS
}

fn parse(xml: &str) -> Vec<ModelVariable> {
    // The generated XML is regular: one element per tag, attributes as key="value".
    fn attrs(tag: &str) -> Vec<(&str, &str)> {
        let mut out = Vec::new();
        let mut rest = tag;
        while let Some(eq) = rest.find("=\"") {
            let key = rest[..eq]
                .rsplit(|c: char| c.is_whitespace())
                .next()
                .unwrap();
            let after = &rest[eq + 2..];
            let close = after.find('"').expect("closing quote");
            out.push((key, &after[..close]));
            rest = &after[close + 1..];
        }
        out
    }
    let mut out = Vec::new();
    for block in xml.split("<ScalarVariable ").skip(1) {
        let block = &block[..block.find("</ScalarVariable>").expect("closed")];
        let head_end = block.find('>').unwrap();
        let head = attrs(&block[..head_end]);
        let get = |list: &[(&str, &str)], k: &str| {
            list.iter()
                .find(|(key, _)| *key == k)
                .map(|(_, v)| v.to_string())
        };
        let body = block[head_end + 1..].trim_start();
        let kind = body[1..]
            .split(|c: char| c.is_whitespace() || c == '/' || c == '>')
            .next()
            .unwrap();
        let child = attrs(&body[..body.find('>').unwrap()]);
        let num = |k: &str| get(&child, k).map(|s| s.parse::<f64>().unwrap());
        out.push(ModelVariable {
            name: get(&head, "name").unwrap(),
            vr: get(&head, "valueReference").unwrap().parse().unwrap(),
            ty: match kind {
                "Real" => Ty::Real,
                "Integer" => Ty::Integer,
                "Boolean" => Ty::Boolean,
                other => panic!("type {other}"),
            },
            causality: get(&head, "causality").unwrap_or("local".into()),
            variability: get(&head, "variability").unwrap_or("continuous".into()),
            start: match get(&child, "start").as_deref() {
                Some("true") => Some(1.0),
                Some("false") => Some(0.0),
                Some(s) => Some(s.parse().unwrap()),
                None => None,
            },
            min: num("min"),
            max: num("max"),
            derivative: get(&child, "derivative").map(|s| s.parse().unwrap()),
        });
    }
    assert!(out.len() > 50, "parsed only {} variables", out.len());
    out
}

pub fn var(name: &str) -> &'static ModelVariable {
    model_variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

pub fn vr(name: &str) -> u32 {
    var(name).vr
}

/// Every value is finite (no NaN, no infinity).
pub fn assert_finite(what: &str, outputs: &[(String, f64)]) {
    for (name, x) in outputs {
        assert!(x.is_finite(), "{what}: output {name} = {x}");
    }
}

pub fn output(outputs: &[(String, f64)], name: &str) -> f64 {
    outputs.iter().find(|(n, _)| n == name).unwrap().1
}

/// The state the instance is in, found by calls that change nothing (a call that a state
/// refuses only logs an error). StepFailed and Terminated answer the same; tell them apart
/// by fmi2Terminate (allowed in StepFailed only) on a saved copy that is then restored.
pub fn probe(fmu: &Fmu) -> St {
    let c = fmu.c;
    let get = unsafe { fmi2GetReal(c, null(), 0, null_mut()) } == OK;
    let set = unsafe { fmi2SetReal(c, null(), 0, null()) } == OK;
    let status = fmu.last_successful_time().0 == OK;
    match (get, set, status) {
        (false, true, false) => St::Instantiated,
        (true, true, false) => St::InitializationMode,
        (true, true, true) => St::StepComplete,
        (true, false, false) => St::Error,
        (true, false, true) => {
            let mut saved: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(c, &mut saved) }, OK);
            let failed = fmu.terminate() == OK;
            assert_eq!(unsafe { fmi2SetFMUstate(c, saved) }, OK);
            assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut saved) }, OK);
            if failed {
                St::StepFailed
            } else {
                St::Terminated
            }
        }
        other => panic!("no state answers {other:?}"),
    }
}

// Model exchange -------------------------------------------------------------------------

/// The states of the FMI 2.0 model-exchange state machine (FMI 2.0.4, section 3.2.3;
/// fatal is never entered).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeSt {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
}

pub const ME_STATES: [MeSt; 6] = [
    MeSt::Instantiated,
    MeSt::InitializationMode,
    MeSt::EventMode,
    MeSt::ContinuousTimeMode,
    MeSt::Terminated,
    MeSt::Error,
];

/// The number of `<Unknown>`s in section `section` of the model description.
pub fn unknowns_in(section: &str) -> usize {
    let xml = std::fs::read_to_string(rocket3dof::MODEL_DESCRIPTION_PATH).unwrap();
    xml.split(&format!("<{section}>")).nth(1).map_or(0, |rest| {
        rest[..rest.find(&format!("</{section}>")).unwrap()]
            .matches("<Unknown ")
            .count()
    })
}

/// The 1-based indices of the `<Unknown>`s in section `section` of the model description,
/// in their order.
pub fn unknown_indices(section: &str) -> Vec<usize> {
    let xml = std::fs::read_to_string(rocket3dof::MODEL_DESCRIPTION_PATH).unwrap();
    xml.split(&format!("<{section}>"))
        .nth(1)
        .map_or(Vec::new(), |rest| {
            rest[..rest.find(&format!("</{section}>")).unwrap()]
                .split("<Unknown index=\"")
                .skip(1)
                .map(|u| u[..u.find('"').unwrap()].parse().unwrap())
                .collect()
        })
}

/// The names of the continuous states, in the order of the state vector: the variables
/// whose time derivatives the `<Derivatives>` of the model description list, in their order
/// (FMI 2.0.4, 2.2.8).
pub fn state_names() -> Vec<&'static str> {
    let vars = model_variables();
    unknown_indices("Derivatives")
        .into_iter()
        .map(|i| {
            let der = &vars[i - 1];
            let state = der
                .derivative
                .unwrap_or_else(|| panic!("{} lists no derivative attribute", der.name));
            vars[state - 1].name.as_str()
        })
        .collect()
}

/// numberOfEventIndicators of the model description.
pub fn event_indicators_declared() -> usize {
    let xml = std::fs::read_to_string(rocket3dof::MODEL_DESCRIPTION_PATH).unwrap();
    let key = "numberOfEventIndicators=\"";
    let at = xml.find(key).expect("declared") + key.len();
    xml[at..at + xml[at..].find('"').unwrap()].parse().unwrap()
}

/// The numbers of continuous states and event indicators, the model's (checked against the
/// model description by me_conformance.rs).
pub const NX: usize = rocket3dof_model::hybrid::STATES;
pub const NI: usize = rocket3dof_model::hybrid::INDICATORS;

impl Fmu {
    pub fn enter_event_mode(&self) -> Status {
        unsafe { fmi2EnterEventMode(self.c) }
    }
    pub fn enter_continuous_time_mode(&self) -> Status {
        unsafe { fmi2EnterContinuousTimeMode(self.c) }
    }
    pub fn new_discrete_states(&self) -> (Status, EventInfo) {
        let mut info = EventInfo {
            new_discrete_states_needed: -1,
            terminate_simulation: -1,
            nominals_of_continuous_states_changed: -1,
            values_of_continuous_states_changed: -1,
            next_event_time_defined: -1,
            next_event_time: f64::NAN,
        };
        let s = unsafe { fmi2NewDiscreteStates(self.c, &mut info) };
        (s, info)
    }
    pub fn set_time(&self, t: f64) -> Status {
        unsafe { fmi2SetTime(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }
    pub fn states(&self) -> (Status, [f64; NX]) {
        let mut x = [f64::NAN; NX];
        let s = unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), NX) };
        (s, x)
    }
    pub fn derivatives(&self) -> (Status, [f64; NX]) {
        let mut dx = [f64::NAN; NX];
        let s = unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), NX) };
        (s, dx)
    }
    pub fn indicators(&self) -> (Status, [f64; NI]) {
        let mut z = [f64::NAN; NI];
        let s = unsafe { fmi2GetEventIndicators(self.c, z.as_mut_ptr(), NI) };
        (s, z)
    }
    /// fmi2CompletedIntegratorStep: (status, enterEventMode, terminateSimulation).
    pub fn completed_step(&self) -> (Status, i32, i32) {
        let (mut enter, mut terminate) = (-1, -1);
        let s = unsafe { fmi2CompletedIntegratorStep(self.c, 1, &mut enter, &mut terminate) };
        (s, enter, terminate)
    }

    /// Event iteration at the current time: fmi2NewDiscreteStates until no new discrete
    /// states are needed (asserts OK); the last event info.
    pub fn event_iteration(&self) -> EventInfo {
        for _ in 0..100 {
            let (s, info) = self.new_discrete_states();
            assert_eq!(s, OK, "fmi2NewDiscreteStates: {}", self.last_error());
            if info.new_discrete_states_needed == 0 || info.terminate_simulation != 0 {
                return info;
            }
        }
        panic!("the event iteration does not converge");
    }

    /// Setup, enter and exit initialization mode, the initial event iteration: EventMode.
    pub fn me_initialize(&self) -> EventInfo {
        self.initialize();
        self.event_iteration()
    }

    /// Drive a fresh model-exchange instance into state `st` by ordinary calls.
    ///
    /// ContinuousTimeMode: after the initial event iteration, time and states moved 0.1 s
    /// along by an explicit Euler step. Error: see [`me_into_error`].
    pub fn drive_me(&self, st: MeSt) {
        match st {
            MeSt::Instantiated => {}
            MeSt::InitializationMode => {
                assert_eq!(self.setup(None), OK);
                assert_eq!(self.enter(), OK);
            }
            MeSt::EventMode => {
                self.me_initialize();
            }
            MeSt::ContinuousTimeMode => {
                self.me_initialize();
                assert_eq!(self.enter_continuous_time_mode(), OK);
                let (s, x) = self.states();
                assert_eq!(s, OK);
                let (s, dx) = self.derivatives();
                assert_eq!(s, OK);
                assert_eq!(self.set_time(0.1), OK);
                let x: Vec<f64> = x.iter().zip(dx).map(|(x, d)| x + 0.1 * d).collect();
                assert_eq!(self.set_states(&x), OK, "{}", self.last_error());
                assert_eq!(self.completed_step().0, OK);
            }
            MeSt::Terminated => {
                self.drive_me(MeSt::ContinuousTimeMode);
                assert_eq!(self.terminate(), OK);
            }
            MeSt::Error => me_into_error(self),
        }
    }
}

/// Into the Error state of model exchange through legal calls only: a finite state whose
/// speed (vx = 1e200 m/s) squared overflows double precision, so the drag and with it the
/// derivatives are not finite: fmi2GetDerivatives returns fmi2Error with the reason, and
/// the instance is in the Error state.
pub fn me_into_error(fmu: &Fmu) {
    fmu.me_initialize();
    assert_eq!(fmu.enter_continuous_time_mode(), OK);
    let (s, mut x) = fmu.states();
    assert_eq!(s, OK);
    x[rocket3dof_model::dynamics::VX] = 1e200;
    assert_eq!(fmu.set_time(0.5), OK);
    assert_eq!(fmu.set_states(&x), OK);
    let (s, why) = fmu.checked("fmi2GetDerivatives into Error", || fmu.derivatives().0);
    assert_eq!(s, ERROR, "expected non-finite derivatives to be refused");
    assert!(why.contains("is not finite"), "{why}");
}

/// Run `f` on the instance and put its FMU state back afterwards (for probes that change it).
fn restored<T>(fmu: &Fmu, f: impl FnOnce() -> T) -> T {
    let c = fmu.c;
    let mut saved: FmuStatePtr = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut saved) }, OK);
    let r = f();
    assert_eq!(unsafe { fmi2SetFMUstate(c, saved) }, OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut saved) }, OK);
    r
}

/// The model-exchange state the instance is in, found by calls that the standard's table
/// allows in some states only (a refused call only logs an error; a call that changes
/// something runs on a saved FMU state that is put back).
///
/// Terminated and Error allow the same calls (FMI 2.0.4, 3.2.3); they are told apart by
/// the state word of a serialized FMU state (word 0 after the 12-byte header, fmu/src/
/// fmi2/snapshot.rs: 4 Terminated, 5 Error).
pub fn probe_me(fmu: &Fmu) -> MeSt {
    let c = fmu.c;
    let get = unsafe { fmi2GetReal(c, null(), 0, null_mut()) } == OK;
    let set_int = unsafe { fmi2SetInteger(c, null(), 0, null()) } == OK;
    let set_real = unsafe { fmi2SetReal(c, null(), 0, null()) } == OK;
    let completed = restored(fmu, || fmu.completed_step().0 == OK);
    match (get, set_int, set_real, completed) {
        (false, true, true, false) => MeSt::Instantiated,
        (true, true, true, false) => {
            // fmi2EnterContinuousTimeMode: allowed in event mode only, and computes nothing.
            if restored(fmu, || fmu.enter_continuous_time_mode() == OK) {
                MeSt::EventMode
            } else {
                MeSt::InitializationMode
            }
        }
        (true, false, true, true) => MeSt::ContinuousTimeMode,
        (true, false, false, false) => {
            let mut p: FmuStatePtr = null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(c, &mut p) }, OK);
            let mut n = 0usize;
            assert_eq!(unsafe { fmi2SerializedFMUstateSize(c, p, &mut n) }, OK);
            let mut bytes = vec![0u8; n];
            assert_eq!(
                unsafe { fmi2SerializeFMUstate(c, p, bytes.as_mut_ptr() as *mut c_char, n) },
                OK
            );
            assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut p) }, OK);
            let word = f64::from_le_bytes(bytes[12..20].try_into().unwrap());
            if word == 4.0 {
                MeSt::Terminated
            } else if word == 5.0 {
                MeSt::Error
            } else {
                panic!("refuses like Terminated or Error, but its state word is {word}")
            }
        }
        other => panic!("no model-exchange state answers {other:?}"),
    }
}

impl Fmu {
    /// A plain model-exchange host: explicit Euler at `dt` from the event mode the instance
    /// is in (after [`Fmu::me_initialize`]), an event where an indicator changes sign at a
    /// step's end (not located: for the tests of memory and threads, not accuracy), time
    /// events met exactly, until terminateSimulation or `t_stop`. Every step's time and
    /// states go into the returned trace as bits. Returns (terminated, trace).
    pub fn fly_me_euler(&self, mut next: Option<f64>, dt: f64, t_stop: f64) -> (bool, Vec<u64>) {
        let mut trace = Vec::new();
        let mut t = 0.0;
        assert_eq!(self.enter_continuous_time_mode(), OK);
        while t < t_stop {
            let (s, x) = self.states();
            assert_eq!(s, OK, "{}", self.last_error());
            let (s, dx) = self.derivatives();
            assert_eq!(s, OK, "{}", self.last_error());
            let (_, z0) = self.indicators();
            let time_event = next.is_some_and(|te| te - t <= dt);
            let t_end = if time_event { next.unwrap() } else { t + dt };
            let h = t_end - t;
            let y: Vec<f64> = x.iter().zip(dx).map(|(x, d)| x + h * d).collect();
            assert_eq!(self.set_time(t_end), OK);
            assert_eq!(self.set_states(&y), OK, "{}", self.last_error());
            t = t_end;
            let (s, z) = self.indicators();
            assert_eq!(s, OK, "{}", self.last_error());
            let (s, enter, _) = self.completed_step();
            assert_eq!(s, OK);
            trace.push(t.to_bits());
            trace.extend(y.iter().map(|v| v.to_bits()));
            let crossed = z0.iter().zip(&z).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
            if crossed || time_event || enter != 0 {
                assert_eq!(self.enter_event_mode(), OK);
                let info = self.event_iteration();
                trace.push(info.terminate_simulation as u64);
                if info.terminate_simulation != 0 {
                    return (true, trace);
                }
                next = (info.next_event_time_defined != 0).then_some(info.next_event_time);
                assert_eq!(self.enter_continuous_time_mode(), OK);
            }
        }
        (false, trace)
    }
}
