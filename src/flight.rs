//! The host's one flight path: [`Flyer`], an FMU instance that flies a set-up again and
//! again, each flight begun from a snapshot taken after initialization (the optimizer's
//! candidates, which vary tunable parameters) or from fmi2Reset (a campaign's samples,
//! which may vary fixed ones such as `m0`); [`FlightSummary`], what every flight gives, read
//! in one fmi2GetReal from outputs resolved by name once, when the flyer is made; and
//! [`End`], how a flight ended.

use std::borrow::Cow;
use std::sync::Arc;

use fmi::fmi2::instance::{CoSimulation, Common, FmuState, InstanceCS};
use fmi::fmi2::Fmi2Error;

use crate::fmu::{call, failed, Error, Fmu, Result};
use crate::fmu_log;
use crate::variables::{Typed, Value, Variables};

mod outputs;

use outputs::{Reads, SampleOutputs, SummaryOutputs};

/// Longest flight the host asks for, s; the FMU ends a flight at its apogee or at ground
/// impact long before. A climb to the apogee takes a minute or two; a descent under a canopy
/// takes far longer. Its rate grows as the air thins (as 1 / sqrt(rho)), so from any height
/// it lasts at most about 2 H / v0 (H = 7 km, the air's scale height; v0 the rate at the
/// ground): 40 minutes at a main parachute's 6 m/s, but 4 hours at the 1 m/s of a large
/// canopy on a light vehicle, beyond the 1e4 s the optimizer had. 1e5 s (28 hours) cuts
/// short no descent, and costs nothing: a flight is one doStep to its end. Only a flight
/// that never ends (a vehicle left at rest by `after_impact = rest`) reaches it.
pub const FLIGHT_LIMIT_S: f64 = 1.0e5;

/// How a flight ended. A flight the FMU refused (a value out of range, a failed step)
/// ends in an [`Error`] instead.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum End {
    /// Stopped by the FMU at the apogee (`end_at_apogee`, the optimizer's flights).
    #[default]
    Apogee,
    /// Ended by the FMU at ground impact.
    Impact,
    /// Still going at [`FLIGHT_LIMIT_S`].
    Limit,
}

/// What one flight gives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlightSummary {
    pub end: End,
    /// Time at which the flight ended, s.
    pub t_end_s: f64,
    pub apogee_m: f64,
    pub t_apogee_s: f64,
    pub fuel_used_kg: f64,
    pub negative_impulse_ns: f64,
    /// Downrange distance `r` when the flight ended, m (the impact range of a flight to
    /// the ground).
    pub r_end_m: f64,
    /// The flight's extremes, where the FMU has them (issue 11).
    pub q_max_pa: Option<f64>,
    pub mach_max: Option<f64>,
    pub g_load_max: Option<f64>,
    pub v_rail_ms: Option<f64>,
    /// Where a flight to the ground came down, on an FMU that flies in three dimensions
    /// (None on one without those outputs, and before ground contact).
    pub touchdown: Option<Touchdown>,
}

/// Where and how a flight came down.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Touchdown {
    /// Ground contact, east and north of the pad, m (`east`, `north`).
    pub east_m: f64,
    pub north_m: f64,
    /// Speed at ground contact, m/s (`v_impact`), and its time, s (`t_impact`).
    pub v_impact_ms: f64,
    pub t_impact_s: f64,
    /// The apogee's point, m (`apogee_east`, `apogee_north`).
    pub apogee_east_m: f64,
    pub apogee_north_m: f64,
}

impl Touchdown {
    /// Horizontal distance from the pad, m.
    pub fn range_m(&self) -> f64 {
        self.east_m.hypot(self.north_m)
    }

    /// Horizontal distance from the apogee's point to the landing point, m.
    pub fn drift_m(&self) -> f64 {
        (self.east_m - self.apogee_east_m).hypot(self.north_m - self.apogee_north_m)
    }
}

/// The outputs [`Touchdown`] is read from, in the order [`Touchdown`]'s fields are bound.
pub const TOUCHDOWN: [&str; 6] = [
    "east",
    "north",
    "v_impact",
    "t_impact",
    "apogee_east",
    "apogee_north",
];

/// One trajectory sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub h: f64,
    pub r: f64,
    pub v: f64,
    pub vz: f64,
    pub m: f64,
    pub f: f64,
    /// Drag, N.
    pub d: f64,
}

/// How each flight of a [`Flyer`] begins.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// From a snapshot taken after initialization, then the flight's Real parameters set:
    /// only tunable parameters can vary, and a flight costs no initialization.
    Snapshot,
    /// From fmi2Reset: the set-up, the flight's Real parameters, then initialization. Any
    /// parameter can vary (`m0`, `gamma0`, `rail_length` are fixed after initialization),
    /// for a few microseconds a flight.
    Reset,
}

/// One entry of a set-up, resolved once: the value reference and the value its set call
/// carries, and the name and value as given (for the messages).
struct Setting {
    name: String,
    value: Value,
    vr: u32,
    typed: Typed,
}

impl Setting {
    fn resolve(variables: &Variables, name: &str, value: Value) -> Result<Self> {
        let (vr, typed) = variables.resolve(name, &value).map_err(Error::Value)?;
        Ok(Self {
            name: name.to_string(),
            value,
            vr,
            typed,
        })
    }

    fn apply(&self, inst: &mut InstanceCS, id: &str) -> Result<()> {
        let what = || format!("setting {} = {}", self.name, self.value);
        let vr = [self.vr];
        match self.typed {
            Typed::Real(x) => call(id, what, inst.set_real(&vr, &[x]))?,
            Typed::Integer(x) => call(id, what, inst.set_integer(&vr, &[x]))?,
            Typed::Boolean(x) => call(id, what, inst.set_boolean(&vr, &[x as i32]))?,
        };
        Ok(())
    }
}

/// Initialize an instance whose parameters are set: an experiment from t = 0 with the
/// FMU's own tolerance, then initialization mode in and out.
fn initialize(inst: &mut InstanceCS, id: &str) -> Result<()> {
    call(
        id,
        || "fmi2SetupExperiment".into(),
        inst.setup_experiment(None, 0.0, None),
    )?;
    call(
        id,
        || "fmi2EnterInitializationMode".into(),
        Common::enter_initialization_mode(inst),
    )?;
    call(
        id,
        || "fmi2ExitInitializationMode".into(),
        Common::exit_initialization_mode(inst),
    )?;
    Ok(())
}

enum Begin {
    Snapshot(FmuState),
    Reset,
}

/// A co-simulation instance of the FMU that flies one set-up again and again, each flight
/// with its own values of some Real parameters, to the apogee unless the set-up says
/// `end_at_apogee = false`.
pub struct Flyer {
    instance: InstanceCS,
    /// The instance's name, under which `fmu_log` keeps what the FMU says.
    name: String,
    setup: Vec<Setting>,
    begin: Begin,
    /// The FMU's variables, to name a parameter in a message.
    variables: Arc<Variables>,
    /// The summary's outputs, read in one fmi2GetReal (each call evaluates the FMU's
    /// outputs once) of `reads`.
    summary: SummaryOutputs,
    reads: Reads,
    samples: SampleOutputs,
    end_at_apogee_vr: u32,
    /// Whether the set-up stops the flight at its apogee.
    stops_at_apogee: bool,
}

impl Flyer {
    /// Instantiate with `setup` (fixed and starting parameters, by name), initialize, and
    /// snapshot ([`Start::Snapshot`]).
    pub fn new<S: AsRef<str>, V: Clone + Into<Value>>(fmu: &Fmu, setup: &[(S, V)]) -> Result<Self> {
        Self::with_start(fmu, setup, Start::Snapshot)
    }

    /// A flyer whose every flight begins from fmi2Reset ([`Start::Reset`]).
    pub fn resetting<S: AsRef<str>, V: Clone + Into<Value>>(
        fmu: &Fmu,
        setup: &[(S, V)],
    ) -> Result<Self> {
        Self::with_start(fmu, setup, Start::Reset)
    }

    fn with_start<S: AsRef<str>, V: Clone + Into<Value>>(
        fmu: &Fmu,
        setup: &[(S, V)],
        start: Start,
    ) -> Result<Self> {
        let variables = fmu.shared_variables();
        let mut resolved = vec![Setting::resolve(
            &variables,
            "end_at_apogee",
            Value::Boolean(true),
        )?];
        for (name, value) in setup {
            resolved.push(Setting::resolve(
                &variables,
                name.as_ref(),
                value.clone().into(),
            )?);
        }
        let stops_at_apogee = resolved
            .iter()
            .rev()
            .find(|s| s.name == "end_at_apogee")
            .is_some_and(|s| s.typed == Typed::Boolean(true));
        let mut reads = Reads::default();
        let summary = SummaryOutputs::resolve(fmu, &mut reads, !stops_at_apogee)?;
        let samples = SampleOutputs::resolve(fmu)?;
        let end_at_apogee_vr = fmu.vr("end_at_apogee")?;
        let (name, mut instance) = fmu.instance()?;
        let begin = match start {
            Start::Reset => Ok(Begin::Reset),
            Start::Snapshot => Self::snapshot(&mut instance, &name, &resolved),
        };
        let begin = begin.inspect_err(|_| fmu_log::forget(&name))?;
        Ok(Self {
            instance,
            name,
            setup: resolved,
            begin,
            variables,
            summary,
            reads,
            samples,
            end_at_apogee_vr,
            stops_at_apogee,
        })
    }

    /// Set up, initialize and snapshot a new instance.
    fn snapshot(inst: &mut InstanceCS, id: &str, setup: &[Setting]) -> Result<Begin> {
        for s in setup {
            s.apply(inst, id)?;
        }
        initialize(inst, id)?;
        let state = call(id, || "fmi2GetFMUstate".into(), inst.get_fmu_state())?;
        Ok(Begin::Snapshot(state))
    }

    /// Begin a flight with the Real parameters `vrs` set to `values`.
    fn begin(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let (id, inst) = (self.name.as_str(), &mut self.instance);
        match &self.begin {
            Begin::Snapshot(state) => {
                call(
                    id,
                    || "fmi2SetFMUstate".into(),
                    inst.set_fmu_state(state).into(),
                )?;
                call(
                    id,
                    || format!("fmi2SetReal of {} parameters {values:?}", vrs.len()),
                    inst.set_real(vrs, values),
                )?;
            }
            Begin::Reset => {
                call(id, || "fmi2Reset".into(), Common::reset(inst))?;
                for s in &self.setup {
                    s.apply(inst, id)?;
                }
                // One by one, so that a refused value is named (a campaign's CSV says why).
                for (&vr, &x) in vrs.iter().zip(values) {
                    let what = || match self.variables.real_name(vr) {
                        Some(name) => format!("setting {name} = {x}"),
                        None => format!("setting value reference {vr} = {x}"),
                    };
                    call(id, what, inst.set_real(&[vr], &[x]))?;
                }
                initialize(inst, id)?;
            }
        }
        Ok(())
    }

    /// Have the FMU log its flight events (the category `logEvents`: lift-off, apogee, a
    /// recovery device's deployment, impact, ..) and keep them for [`Flyer::events`].
    pub fn log_events(&mut self) -> Result<()> {
        fmu_log::keep_events(&self.name);
        call(
            &self.name,
            || "fmi2SetDebugLogging(logEvents)".into(),
            Common::set_debug_logging(&mut self.instance, true, &["logEvents"]),
        )?;
        Ok(())
    }

    /// The event messages the FMU logged since the last call, in order (none without
    /// [`Flyer::log_events`]).
    pub fn events(&mut self) -> Vec<String> {
        fmu_log::take_events(&self.name)
    }

    /// Integer variables now, by value reference.
    pub fn integers(&mut self, vrs: &[u32]) -> Result<Vec<i32>> {
        let mut out = vec![0; vrs.len()];
        call(
            &self.name,
            || "fmi2GetInteger".into(),
            self.instance.get_integer(vrs, &mut out),
        )?;
        Ok(out)
    }

    /// Fly one flight: the Real parameters `vrs` set to `values`.
    pub fn fly(&mut self, vrs: &[u32], values: &[f64]) -> Result<FlightSummary> {
        self.fly_reading(vrs, values, &[])
            .map(|(summary, _)| summary)
    }

    /// Fly one flight and read the Real outputs `also` at its end, in the same
    /// fmi2GetReal as the summary (a flyer set up with `sensitivities` reads its gradient
    /// outputs so).
    pub fn fly_reading(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        also: &[u32],
    ) -> Result<(FlightSummary, Vec<f64>)> {
        self.begin(vrs, values)?;
        let (end, t_end) = self.fly_to_the_end(values)?;
        let summary_len = self.reads.vrs().len();
        let read: Cow<[u32]> = if also.is_empty() {
            self.reads.vrs().into()
        } else {
            [self.reads.vrs(), also].concat().into()
        };
        let mut out = vec![0.0; read.len()];
        call(
            &self.name,
            || "fmi2GetReal".into(),
            self.instance.get_real(&read, &mut out),
        )?;
        let extra = out.split_off(summary_len);
        Ok((self.summary.summary(&out, end, t_end), extra))
    }

    /// One doStep to the end of the flight: how it ended, and when.
    fn fly_to_the_end(&mut self, values: &[f64]) -> Result<(End, f64)> {
        let (id, inst) = (self.name.as_str(), &mut self.instance);
        match inst.do_step(0.0, FLIGHT_LIMIT_S, true) {
            Ok(_) => Ok((End::Limit, FLIGHT_LIMIT_S)),
            Err(Fmi2Error::Discard) => {
                let t = call(
                    id,
                    || "fmi2GetRealStatus".into(),
                    inst.last_successful_time(),
                )?;
                let end = match self.stops_at_apogee {
                    true => End::Apogee,
                    false => End::Impact,
                };
                Ok((end, t))
            }
            Err(error) => {
                // A snapshot flight's candidate is said; a reset flight's values are its
                // sample's, which its row of the campaign gives.
                let what = match self.begin {
                    Begin::Snapshot(_) => format!("fmi2DoStep with parameters {values:?}"),
                    Begin::Reset => "fmi2DoStep".into(),
                };
                Err(failed(id, what, error))
            }
        }
    }

    /// The trajectory of one flight, sampled every `dt`, to apogee or (when `to_ground`)
    /// to ground impact.
    pub fn trajectory(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        dt: f64,
        to_ground: bool,
    ) -> Result<Vec<Sample>> {
        self.begin(vrs, values)?;
        let end_vr = self.end_at_apogee_vr;
        call(
            &self.name,
            || "setting end_at_apogee".into(),
            self.instance.set_boolean(&[end_vr], &[(!to_ground) as i32]),
        )?;
        let mut samples = vec![self.sample(0.0)?];
        let mut t = 0.0;
        loop {
            match self.instance.do_step(t, dt, true) {
                Ok(_) => t += dt,
                Err(Fmi2Error::Discard) => {
                    let t_end = call(
                        &self.name,
                        || "fmi2GetRealStatus".into(),
                        self.instance.last_successful_time(),
                    )?;
                    samples.push(self.sample(t_end)?);
                    return Ok(samples);
                }
                Err(error) => {
                    return Err(failed(&self.name, format!("fmi2DoStep at t = {t}"), error))
                }
            }
            samples.push(self.sample(t)?);
            if t > FLIGHT_LIMIT_S {
                return Ok(samples);
            }
        }
    }

    fn sample(&mut self, t: f64) -> Result<Sample> {
        let outputs = &self.samples;
        let mut read = vec![0.0; outputs.vrs().len()];
        call(
            &self.name,
            || "fmi2GetReal".into(),
            self.instance.get_real(outputs.vrs(), &mut read),
        )?;
        Ok(outputs.sample(t, &read))
    }
}

impl Drop for Flyer {
    fn drop(&mut self) {
        fmu_log::forget(&self.name);
    }
}

/// The summary of one flight with everything set up front.
pub fn fly<S: AsRef<str>, V: Clone + Into<Value>>(
    fmu: &Fmu,
    setup: &[(S, V)],
) -> Result<FlightSummary> {
    Flyer::new(fmu, setup)?.fly(&[], &[])
}

/// One flight to apogee sampled every `dt`: `setup`, then the Real parameters `names` set
/// to `values`.
pub fn trajectory<S: AsRef<str>, V: Clone + Into<Value>>(
    fmu: &Fmu,
    setup: &[(S, V)],
    names: &[String],
    values: &[f64],
    dt: f64,
) -> Result<Vec<Sample>> {
    let mut flyer = Flyer::new(fmu, setup)?;
    let vrs = fmu.vrs(names)?;
    flyer.trajectory(&vrs, values, dt, false)
}
