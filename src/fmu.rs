//! The Rocket3DOF FMU seen from a host: loaded with the `fmi` crate, value references looked
//! up by name in its modelDescription.xml (the host never links the FMU's own code), and one
//! flight per candidate restored from a snapshot taken after initialization.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, FmuState, InstanceCS};
use fmi::fmi2::Fmi2Error;
use fmi::traits::FmiImport;

use crate::fmu_log;
use crate::variables::{Typed, Value, Variables};

pub type Result<T> = std::result::Result<T, Error>;

#[derive(Debug)]
pub enum Error {
    Load(String),
    /// No variable of that name: the message lists the closest names.
    UnknownVariable(String),
    /// A value that does not fit its variable's declaration.
    Value(String),
    /// An FMI call failed; `what` says which, with the values involved, and `message` is
    /// the FMU's last logged error (fmu_log.rs).
    Call {
        what: String,
        error: Fmi2Error,
        message: Option<String>,
    },
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Error::Load(e) => write!(f, "cannot load the FMU: {e}"),
            Error::UnknownVariable(e) => write!(f, "{e}"),
            Error::Value(e) => write!(f, "{e}"),
            Error::Call {
                what,
                error,
                message: Some(m),
            } => write!(f, "{what} failed: fmi2{error}: the FMU says: {m}"),
            Error::Call { what, error, .. } => write!(f, "{what} failed: fmi2{error}"),
        }
    }
}

impl std::error::Error for Error {}

/// The result of an FMI call of the instance `name`, a failure with what the FMU logged.
pub(crate) fn call<T>(
    name: &str,
    what: impl FnOnce() -> String,
    r: std::result::Result<T, Fmi2Error>,
) -> Result<T> {
    r.map_err(|error| failed(name, what(), error))
}

fn failed(name: &str, what: String, error: Fmi2Error) -> Error {
    Error::Call {
        what,
        error,
        message: fmu_log::take_last(name),
    }
}

/// Where this project's build.rs packaged the FMU in the build tree (`target/fmu/`): for
/// the tests, benchmarks and examples of this repository, which run in it. The `apogee`
/// binary never uses it (an installed binary has no build tree): without `--fmu` it flies
/// [`EMBEDDED`].
pub fn default_path() -> PathBuf {
    PathBuf::from(env!("ROCKET3DOF_FMU"))
}

/// The bytes of the .fmu that build.rs packaged for this build, embedded in the binary.
///
/// `cargo install` builds in a temporary directory and deletes it, so a path into the build
/// tree would be dangling in an installed `apogee`. With the archive inside the binary,
/// [`Fmu::embedded`] needs no file of its own at all: the `fmi` crate unpacks it from memory
/// into a fresh temporary directory that it removes when the FMU is dropped, as it does for
/// a .fmu read from a path; no cache to write, so no half-written file another process could
/// see and nothing left behind.
pub static EMBEDDED: &[u8] = include_bytes!(env!("ROCKET3DOF_FMU"));

/// An unpacked FMU and its variables by name. Shared by all worker threads.
pub struct Fmu {
    import: Fmi2Import,
    variables: Variables,
}

// SAFETY: `Fmi2Import` is an unpacked directory and a parsed model description; it is only
// read after construction. Each thread makes its own instance (FMI allows parallel ones).
unsafe impl Sync for Fmu {}
unsafe impl Send for Fmu {}

impl Fmu {
    /// The FMU of a .fmu file (`--fmu PATH`): any FMI 2.0 build of Rocket3DOF.
    pub fn load(path: &Path) -> Result<Self> {
        Self::unpack(&path.display(), fmi::import::from_path(path))
    }

    /// The FMU this binary was built with ([`EMBEDDED`]).
    pub fn embedded() -> Result<Self> {
        Self::unpack(
            &"the FMU built into apogee",
            fmi::import::new(Cursor::new(EMBEDDED)),
        )
    }

    fn unpack(
        what: &dyn std::fmt::Display,
        import: std::result::Result<Fmi2Import, fmi::Error>,
    ) -> Result<Self> {
        let load = |e: &dyn std::fmt::Display| Error::Load(format!("{what}: {e}"));
        let import = import.map_err(|e| load(&e))?;
        let xml = std::fs::read_to_string(import.archive_path().join("modelDescription.xml"))
            .map_err(|e| load(&e))?;
        let variables = Variables::new(import.model_description(), &xml).map_err(|e| load(&e))?;
        Ok(Self { import, variables })
    }

    /// A new co-simulation instance (not yet initialized) and its name, whose log messages
    /// `fmu_log` keeps until `fmu_log::forget`.
    pub fn instance(&self) -> Result<(String, InstanceCS)> {
        let id = fmu_log::instance_name();
        match self.import.instantiate_cs(&id, false, false) {
            Ok(instance) => Ok((id, instance)),
            Err(e) => {
                let said = fmu_log::take_last(&id).map_or(String::new(), |m| format!(": {m}"));
                fmu_log::forget(&id);
                Err(Error::Load(format!("fmi2Instantiate: {e}{said}")))
            }
        }
    }

    /// The variables of the model description: types, start values, enumeration items.
    pub fn variables(&self) -> &Variables {
        &self.variables
    }

    /// What the FMU's thrust models hold, as its variables say.
    pub fn sizes(&self) -> Sizes {
        Sizes::of(&self.variables)
    }

    /// Value reference of a variable.
    pub fn vr(&self, name: &str) -> Result<u32> {
        self.variables
            .get(name)
            .map(|v| v.vr)
            .map_err(Error::UnknownVariable)
    }

    /// Value references of several variables.
    pub fn vrs<S: AsRef<str>>(&self, names: &[S]) -> Result<Vec<u32>> {
        names.iter().map(|n| self.vr(n.as_ref())).collect()
    }

    /// Whether the FMU declares all of `names` (outputs and parameters that not every
    /// version of the FMU has).
    pub fn has(&self, names: &[&str]) -> bool {
        names.iter().all(|n| self.variables.get(n).is_ok())
    }
}

/// How much thrust curve the FMU holds: the points of its table (the highest k of
/// `table_t[k]`) and the harmonics of its Fourier series (the highest i of `a[i]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sizes {
    pub table_points: usize,
    pub harmonics: usize,
}

impl Sizes {
    pub fn of(variables: &Variables) -> Self {
        Self {
            table_points: variables.array_len("table_t"),
            harmonics: variables.array_len("a"),
        }
    }
}

/// What one flight delivers to an optimizer.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlightSummary {
    pub apogee_m: f64,
    pub t_apogee_s: f64,
    pub fuel_used_kg: f64,
    pub negative_impulse_ns: f64,
    /// Time at which the FMU ended the flight (apogee or impact), s.
    pub t_end_s: f64,
    /// Downrange distance `r` when the flight ended, m (the impact range of a flight to
    /// the ground).
    pub r_end_m: f64,
    /// The outputs of OPTIONAL, where the FMU has them.
    pub q_max_pa: Option<f64>,
    pub mach_max: Option<f64>,
    pub g_load_max: Option<f64>,
    pub v_rail_ms: Option<f64>,
}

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

/// The FMU's Boolean parameter that turns on the sensitivities of h_max (set before
/// initialization; off by default).
pub const SENSITIVITIES: &str = "sensitivities";

/// The output that holds d h_max / d `parameter` (m per unit of it): `a0` -> `dh_max_da0`,
/// `a[k]` -> `dh_max_da[k]`, `table_F[k]` -> `dh_max_dtable_F[k]`, `CD` -> `dh_max_dCD`.
/// Valid once the flight has reached its apogee, with `sensitivities` on.
pub fn sensitivity_of(parameter: &str) -> String {
    format!("dh_max_d{parameter}")
}

const SUMMARY: [&str; 5] = ["h_max", "t_apogee", "fuel_used", "negative_impulse", "r"];
/// Outputs of the flight's extremes that newer FMUs have (issue 11): read when declared.
const OPTIONAL: [&str; 4] = ["q_max", "mach_max", "g_load_max", "v_rail"];
const SAMPLE: [&str; 7] = ["h", "r", "V", "vz", "m", "F", "D"];

/// A CS instance of the FMU with a snapshot after initialization: `fly` restores it, sets
/// the candidate's tunable parameters and flies to apogee in one doStep.
pub struct Flyer {
    instance: InstanceCS,
    /// The instance's name, under which fmu_log keeps its messages.
    name: String,
    snapshot: FmuState,
    /// The summary's value references, then those of the optional outputs the FMU has: read
    /// in one fmi2GetReal (each call evaluates the FMU's outputs once).
    read_vrs: Vec<u32>,
    /// Where each optional output is in `read_vrs`, if the FMU has it.
    optional_at: [Option<usize>; 4],
    sample_vrs: [u32; 7],
    end_at_apogee_vr: u32,
}

/// Set a parameter by name with a value of its declared type (an Enumeration by item name).
pub(crate) fn set(
    fmu: &Fmu,
    inst: &mut InstanceCS,
    id: &str,
    name: &str,
    value: &Value,
) -> Result<()> {
    let (vr, typed) = fmu.variables.resolve(name, value).map_err(Error::Value)?;
    let what = || format!("setting {name} = {value}");
    match typed {
        Typed::Real(x) => call(id, what, inst.set_real(&[vr], &[x]))?,
        Typed::Integer(x) => call(id, what, inst.set_integer(&[vr], &[x]))?,
        Typed::Boolean(x) => call(id, what, inst.set_boolean(&[vr], &[x as i32]))?,
    };
    Ok(())
}

/// Initialize an instance whose parameters are set: an experiment from t = 0 with the
/// FMU's own tolerance, then initialization mode in and out.
pub(crate) fn initialize(inst: &mut InstanceCS, id: &str) -> Result<()> {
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

/// Longest flight the host asks for, s (the FMU ends it at apogee or impact long before).
pub const FLIGHT_LIMIT_S: f64 = 1.0e4;

impl Flyer {
    /// Instantiate with `setup` (fixed and starting parameters, by name), initialize, and
    /// snapshot. The flight ends at apogee (`end_at_apogee`) unless `setup` says otherwise.
    pub fn new<S: AsRef<str>, V: Clone + Into<Value>>(fmu: &Fmu, setup: &[(S, V)]) -> Result<Self> {
        let (id, mut instance) = fmu.instance()?;
        let forget = |e: Error| {
            fmu_log::forget(&id);
            e
        };
        let snapshot = Self::initialize(fmu, &mut instance, &id, setup).map_err(forget)?;
        let mut read_vrs = fmu.vrs(&SUMMARY)?;
        let optional_at = OPTIONAL.map(|n| {
            fmu.vr(n).ok().map(|vr| {
                read_vrs.push(vr);
                read_vrs.len() - 1
            })
        });
        Ok(Self {
            instance,
            name: id,
            snapshot,
            read_vrs,
            optional_at,
            sample_vrs: fmu.vrs(&SAMPLE)?.try_into().expect("7 names"),
            end_at_apogee_vr: fmu.vr("end_at_apogee")?,
        })
    }

    /// Set up, initialize and snapshot a new instance.
    fn initialize<S: AsRef<str>, V: Clone + Into<Value>>(
        fmu: &Fmu,
        inst: &mut InstanceCS,
        id: &str,
        setup: &[(S, V)],
    ) -> Result<FmuState> {
        set(fmu, inst, id, "end_at_apogee", &Value::Boolean(true))?;
        for (name, value) in setup {
            set(fmu, inst, id, name.as_ref(), &value.clone().into())?;
        }
        initialize(inst, id)?;
        call(id, || "fmi2GetFMUstate".into(), inst.get_fmu_state())
    }

    fn restore(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let id = &self.name;
        call(
            id,
            || "fmi2SetFMUstate".into(),
            self.instance.set_fmu_state(&self.snapshot).into(),
        )?;
        call(
            id,
            || format!("fmi2SetReal of {} parameters {values:?}", vrs.len()),
            self.instance.set_real(vrs, values),
        )?;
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

    /// Fly one candidate: the Real parameters `vrs` set to `values`.
    pub fn fly(&mut self, vrs: &[u32], values: &[f64]) -> Result<FlightSummary> {
        self.fly_reading(vrs, values, &[])
            .map(|(summary, _)| summary)
    }

    /// Fly one candidate and read the Real outputs `also` at its end, in the same
    /// fmi2GetReal as the summary (an instance set up with `sensitivities` reads its
    /// gradient outputs so).
    pub fn fly_reading(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        also: &[u32],
    ) -> Result<(FlightSummary, Vec<f64>)> {
        self.restore(vrs, values)?;
        let id = &self.name;
        let t_end = match self.instance.do_step(0.0, FLIGHT_LIMIT_S, true) {
            Ok(_) => FLIGHT_LIMIT_S,
            Err(Fmi2Error::Discard) => call(
                id,
                || "fmi2GetRealStatus".into(),
                self.instance.last_successful_time(),
            )?,
            Err(error) => {
                let what = format!("fmi2DoStep with parameters {values:?}");
                return Err(failed(id, what, error));
            }
        };
        let summary_len = self.read_vrs.len();
        let read: std::borrow::Cow<[u32]> = if also.is_empty() {
            self.read_vrs.as_slice().into()
        } else {
            [self.read_vrs.as_slice(), also].concat().into()
        };
        let mut out = vec![0.0; read.len()];
        call(
            id,
            || "fmi2GetReal".into(),
            self.instance.get_real(&read, &mut out),
        )?;
        let extra = out.split_off(summary_len);
        let optional = self.optional_at.map(|at| at.map(|k| out[k]));
        let summary = FlightSummary {
            apogee_m: out[0],
            t_apogee_s: out[1],
            fuel_used_kg: out[2],
            negative_impulse_ns: out[3],
            t_end_s: t_end,
            r_end_m: out[4],
            q_max_pa: optional[0],
            mach_max: optional[1],
            g_load_max: optional[2],
            v_rail_ms: optional[3],
        };
        Ok((summary, extra))
    }

    /// The trajectory of one candidate, sampled every `dt`, to apogee or (when `to_ground`)
    /// to ground impact.
    pub fn trajectory(
        &mut self,
        vrs: &[u32],
        values: &[f64],
        dt: f64,
        to_ground: bool,
    ) -> Result<Vec<Sample>> {
        self.restore(vrs, values)?;
        let end_vr = self.end_at_apogee_vr;
        let id = self.name.clone();
        let id = id.as_str();
        call(
            id,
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
                        id,
                        || "fmi2GetRealStatus".into(),
                        self.instance.last_successful_time(),
                    )?;
                    samples.push(self.sample(t_end)?);
                    return Ok(samples);
                }
                Err(error) => return Err(failed(id, format!("fmi2DoStep at t = {t}"), error)),
            }
            samples.push(self.sample(t)?);
            if t > FLIGHT_LIMIT_S {
                return Ok(samples);
            }
        }
    }

    fn sample(&mut self, t: f64) -> Result<Sample> {
        let mut v = [0.0; 7];
        let vrs = self.sample_vrs;
        call(
            &self.name,
            || "fmi2GetReal".into(),
            self.instance.get_real(&vrs, &mut v),
        )?;
        Ok(Sample {
            t,
            h: v[0],
            r: v[1],
            v: v[2],
            vz: v[3],
            m: v[4],
            f: v[5],
            d: v[6],
        })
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_the_highest_indices_of_table_t_and_a() {
        let var = |name: &str, vr: usize| {
            format!(
                r#"<ScalarVariable name="{name}" valueReference="{vr}"><Real start="0"/></ScalarVariable>"#
            )
        };
        let mut vars: Vec<String> = (1..=5).map(|k| var(&format!("table_t[{k}]"), k)).collect();
        vars.extend((1..=2).map(|i| var(&format!("a[{i}]"), 10 + i)));
        vars.push(var("table_F[9]", 20)); // not what sizes the table
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{{0}}"><ModelVariables>{}</ModelVariables></fmiModelDescription>"#,
            vars.concat()
        );
        let sizes = Sizes::of(&Variables::from_xml(&xml).unwrap());
        assert_eq!(
            sizes,
            Sizes {
                table_points: 5,
                harmonics: 2
            }
        );
    }
}
