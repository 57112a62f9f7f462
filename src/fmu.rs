//! The Rocket3DOF FMU seen from a host: loaded with the `fmi` crate, value references looked
//! up by name in its modelDescription.xml (the host never links the FMU's own code), its
//! instances, and the errors of FMI calls with what the FMU logged. Flights are
//! `flight.rs`'s.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use std::sync::Arc;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::InstanceCS;
use fmi::fmi2::Fmi2Error;
use fmi::traits::FmiImport;

use crate::fmu_log;
use crate::variables::Variables;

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

/// The failure of an FMI call of the instance `name`, with what the FMU logged.
pub(crate) fn failed(name: &str, what: String, error: Fmi2Error) -> Error {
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
    /// Shared with every flyer, which names a parameter in its messages.
    variables: Arc<Variables>,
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
        Ok(Self {
            import,
            variables: Arc::new(variables),
        })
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

    /// The variables, shared.
    pub(crate) fn shared_variables(&self) -> Arc<Variables> {
        self.variables.clone()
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

/// The FMU's Boolean parameter that turns on the sensitivities of h_max (set before
/// initialization; off by default).
pub const SENSITIVITIES: &str = "sensitivities";

/// The output that holds d h_max / d `parameter` (m per unit of it): `a0` -> `dh_max_da0`,
/// `a[k]` -> `dh_max_da[k]`, `table_F[k]` -> `dh_max_dtable_F[k]`, `CD` -> `dh_max_dCD`.
/// Valid once the flight has reached its apogee, with `sensitivities` on.
pub fn sensitivity_of(parameter: &str) -> String {
    format!("dh_max_d{parameter}")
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
