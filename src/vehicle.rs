//! The vehicle file (`--vehicle FILE`, TOML) and everything else that says what flies: the
//! command line's vehicle options and `--set NAME=VALUE`. `resolve` turns them into FMU
//! set-up values by name (typed through `variables.rs`) and the host's `Vehicle`, in the
//! documented order of precedence: FMU defaults < vehicle file < command-line options <
//! `--set`. The schema is in docs/vehicles.md and examples/vehicles/*.toml.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::curves::{self, Curve, EngHeader};
use crate::fmu::Fmu;
use crate::formulation::Vehicle;
use crate::simulate::SeriesRequest;
use crate::variables::{Kind, Value, Variables};

/// What a vehicle file may hold. Unknown keys are errors.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    description: Option<String>,
    /// The airframe without the motor, kg.
    dry_mass: Option<f64>,
    /// Any FMU parameter by its modelDescription name, typed from the XML.
    #[serde(default)]
    parameters: toml::Table,
    motor: Option<MotorSection>,
    drag: Option<DragSection>,
    wind: Option<WindSection>,
    site: Option<SiteSection>,
    limits: Option<Limits>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MotorSection {
    eng: Option<PathBuf>,
    csv: Option<PathBuf>,
    a0: Option<f64>,
    a: Option<Vec<f64>>,
    b: Option<Vec<f64>>,
    omega: Option<f64>,
    t_burn: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DragSection {
    mach_csv: PathBuf,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WindSection {
    h: Vec<f64>,
    speed: Vec<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SiteSection {
    elevation: Option<f64>,
    rail_length: Option<f64>,
    launch_angle_deg: Option<f64>,
    /// The launch azimuth, degrees clockwise from north (the FMU's `azimuth`, rad).
    azimuth_deg: Option<f64>,
    /// The pad's geodetic (WGS84) latitude and longitude, degrees: the landing zone's maps.
    latitude: Option<f64>,
    longitude: Option<f64>,
}

/// Where the pad is on the Earth: geodetic (WGS84) latitude and longitude, degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeoSite {
    pub latitude: f64,
    pub longitude: f64,
}

/// The optimizer's limits: path constraints and the peak thrust bound.
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Largest g-load of the flight (the FMU's `g_load_max`).
    pub max_g_load: Option<f64>,
    /// Largest dynamic pressure, Pa (the FMU's `q_max`).
    pub max_q: Option<f64>,
    /// Peak thrust bound, N.
    pub peak_thrust: Option<f64>,
}

/// A motor: a tabulated curve (a `.eng` motor carries its masses) or a Fourier series.
#[derive(Clone, Debug)]
pub enum Motor {
    Table(Curve),
    Series(SeriesRequest),
}

/// A vehicle file, read and checked.
#[derive(Clone, Debug, Default)]
pub struct VehicleFile {
    pub path: PathBuf,
    pub name: Option<String>,
    /// `[parameters]`, typed.
    pub parameters: Vec<(String, Value)>,
    pub dry_mass: Option<f64>,
    pub motor: Option<Motor>,
    /// CD(Mach) points of `[drag] mach_csv`.
    pub drag: Option<Vec<(f64, f64)>>,
    /// `[wind]`: (altitude, speed) points.
    pub wind: Option<Vec<(f64, f64)>>,
    pub elevation: Option<f64>,
    pub rail_length: Option<f64>,
    pub launch_angle_deg: Option<f64>,
    pub azimuth_deg: Option<f64>,
    /// `[site] latitude`, `longitude`.
    pub site: Option<GeoSite>,
    pub limits: Limits,
}

/// Read a vehicle file; paths in it are relative to the file. Errors name the file and the
/// key.
pub fn load(path: &Path, variables: &Variables) -> Result<VehicleFile, String> {
    let err = |e: &dyn std::fmt::Display| format!("vehicle file {}: {e}", path.display());
    let text = std::fs::read_to_string(path).map_err(|e| err(&e))?;
    let file: File = toml::from_str(&text).map_err(|e| err(&e.to_string().trim_end()))?;
    let _ = &file.description;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut parameters = Vec::new();
    for (name, value) in &file.parameters {
        let typed = typed(variables, name, value).map_err(|e| err(&format!("[parameters] {e}")))?;
        parameters.push((name.clone(), typed));
    }
    let motor = match file.motor {
        None => None,
        Some(m) => Some(motor(m, dir).map_err(|e| err(&format!("[motor] {e}")))?),
    };
    let drag = match &file.drag {
        None => None,
        Some(d) => {
            let csv = dir.join(&d.mach_csv);
            let table = curves::load(&csv).map_err(|e| err(&format!("[drag] mach_csv: {e}")))?;
            Some(table.points)
        }
    };
    let wind = match &file.wind {
        None => None,
        Some(w) => Some(wind(w).map_err(|e| err(&format!("[wind] {e}")))?),
    };
    let site = file.site.unwrap_or_default();
    let positive = |what: &str, x: Option<f64>| match x {
        Some(x) if !(x.is_finite() && x > 0.0) => {
            Err(err(&format!("{what} = {x} must be positive")))
        }
        _ => Ok(()),
    };
    positive("dry_mass", file.dry_mass)?;
    let geo = geo_site(&site).map_err(|e| err(&format!("[site] {e}")))?;
    if let Some(az) = site.azimuth_deg {
        if !(az.is_finite() && (0.0..360.0).contains(&az)) {
            return Err(err(&format!(
                "[site] azimuth_deg = {az} must be in [0, 360) (degrees clockwise from north)"
            )));
        }
    }
    let limits = file.limits.unwrap_or_default();
    positive("[limits] max_g_load", limits.max_g_load)?;
    positive("[limits] max_q", limits.max_q)?;
    positive("[limits] peak_thrust", limits.peak_thrust)?;
    Ok(VehicleFile {
        path: path.to_path_buf(),
        name: file.name,
        parameters,
        dry_mass: file.dry_mass,
        motor,
        drag,
        wind,
        elevation: site.elevation,
        rail_length: site.rail_length,
        launch_angle_deg: site.launch_angle_deg,
        azimuth_deg: site.azimuth_deg,
        site: geo,
        limits,
    })
}

/// `[site] latitude` and `longitude`: both or neither, the latitude strictly between the
/// poles (the local tangent plane of the maps has no east at a pole), the longitude in
/// [-180, 180].
fn geo_site(site: &SiteSection) -> Result<Option<GeoSite>, String> {
    match (site.latitude, site.longitude) {
        (None, None) => Ok(None),
        (Some(_), None) => Err("latitude is given without longitude: give both".into()),
        (None, Some(_)) => Err("longitude is given without latitude: give both".into()),
        (Some(lat), Some(lon)) => {
            if !(lat.is_finite() && lat > -90.0 && lat < 90.0) {
                return Err(format!(
                    "latitude = {lat} must be within -90 < latitude < 90 degrees"
                ));
            }
            if !(lon.is_finite() && (-180.0..=180.0).contains(&lon)) {
                return Err(format!(
                    "longitude = {lon} must be within -180 <= longitude <= 180 degrees"
                ));
            }
            Ok(Some(GeoSite {
                latitude: lat,
                longitude: lon,
            }))
        }
    }
}

/// A TOML value as the declared type of the FMU variable `name`.
fn typed(variables: &Variables, name: &str, value: &toml::Value) -> Result<Value, String> {
    let var = variables.get(name)?;
    let v = match (&var.kind, value) {
        (Kind::Real, toml::Value::Float(x)) => Value::Real(*x),
        (Kind::Real, toml::Value::Integer(x)) => Value::Real(*x as f64),
        (Kind::Integer, toml::Value::Integer(x)) => {
            Value::Integer(i32::try_from(*x).map_err(|_| format!("{name} = {x}: out of range"))?)
        }
        (Kind::Boolean, toml::Value::Boolean(x)) => Value::Boolean(*x),
        (Kind::Enumeration { .. }, toml::Value::String(s)) => Value::Item(s.clone()),
        (kind, v) => {
            let want = match kind {
                Kind::Real => "a number",
                Kind::Integer => "an integer",
                Kind::Boolean => "true or false",
                Kind::Enumeration { .. } => "an item name (a string)",
            };
            let shown = match v {
                toml::Value::Float(x) => x.to_string(),
                toml::Value::Integer(x) => x.to_string(),
                toml::Value::Boolean(x) => x.to_string(),
                toml::Value::String(x) => format!("{x:?}"),
                other => format!("a {}", other.type_str()),
            };
            return Err(format!("{name} = {shown}: expected {want}"));
        }
    };
    variables.resolve(name, &v)?;
    Ok(v)
}

fn motor(m: MotorSection, dir: &Path) -> Result<Motor, String> {
    let series = m.a0.is_some() || m.a.is_some() || m.b.is_some() || m.omega.is_some();
    match (m.eng, m.csv, series) {
        (Some(file), None, false) | (None, Some(file), false) => {
            if m.t_burn.is_some() {
                return Err("t_burn applies to a Fourier motor (a0, a, b, omega)".into());
            }
            Ok(Motor::Table(curves::load(&dir.join(file))?))
        }
        (None, None, true) => Ok(Motor::Series(SeriesRequest {
            a0: m.a0,
            a: m.a.unwrap_or_default(),
            b: m.b.unwrap_or_default(),
            omega: m.omega,
            t_burn: m.t_burn,
        })),
        (None, None, false) => Err("give eng, csv, or Fourier coefficients a0, a, b, omega".into()),
        _ => Err("give one of eng, csv, or Fourier coefficients".into()),
    }
}

fn wind(w: &WindSection) -> Result<Vec<(f64, f64)>, String> {
    if w.h.len() != w.speed.len() {
        return Err(format!(
            "h has {} values and speed {}: they go in pairs",
            w.h.len(),
            w.speed.len()
        ));
    }
    let points: Vec<(f64, f64)> = w.h.iter().copied().zip(w.speed.iter().copied()).collect();
    if points.windows(2).any(|p| p[1].0 <= p[0].0) {
        return Err(format!("h = {:?} must increase", w.h));
    }
    Ok(points)
}

/// `--set NAME=VALUE` arguments, typed from the model description.
pub fn parse_sets(sets: &[String], variables: &Variables) -> Result<Vec<(String, Value)>, String> {
    sets.iter()
        .map(|s| {
            let (name, text) = s
                .split_once('=')
                .ok_or_else(|| format!("--set {s}: expected NAME=VALUE"))?;
            let name = name.trim();
            let value = variables
                .parse(name, text)
                .map_err(|e| format!("--set {s}: {e}"))?;
            Ok((name.to_string(), value))
        })
        .collect()
}

/// The vehicle that a `.eng` motor makes of `base`: its propellant, a lift-off mass of the
/// dry mass plus the motor's total mass, t_burn its last time, and the Isp at which the
/// curve's impulse burns exactly the propellant. Without a dry mass the airframe is `base`'s m0 - m_fuel.
pub fn with_motor(
    base: &Vehicle,
    h: &EngHeader,
    points: &[(f64, f64)],
    dry_mass: Option<f64>,
) -> Result<(Vehicle, Vec<String>), String> {
    let mut notes = Vec::new();
    if !(h.prop_mass_kg > 0.0 && h.total_mass_kg >= h.prop_mass_kg) {
        return Err(format!(
            "motor {}: propellant {} kg and total mass {} kg: the propellant must be positive \
             and at most the total",
            h.name, h.prop_mass_kg, h.total_mass_kg
        ));
    }
    let impulse = curves::impulse(points);
    if impulse <= 0.0 {
        return Err(format!("motor {}: the curve has no impulse", h.name));
    }
    let dry = dry_mass.unwrap_or_else(|| {
        let dry = base.m0 - base.m_fuel;
        notes.push(format!(
            "note: no dry mass given (--dry-mass or dry_mass in the vehicle file): the airframe \
             is taken as m0 - m_fuel = {dry:.3} kg"
        ));
        dry
    });
    let v = Vehicle {
        m0: dry + h.total_mass_kg,
        m_fuel: h.prop_mass_kg,
        isp: impulse / (h.prop_mass_kg * base.g0),
        t_burn: points[points.len() - 1].0,
        ..*base
    };
    notes.push(format!(
        "motor {} ({}): propellant {} kg, total {} kg, impulse {impulse:.1} N s: m0 = {:.3} kg, \
         m_fuel = {} kg, Isp = {:.2} s, t_burn = {} s",
        h.name, h.manufacturer, h.prop_mass_kg, h.total_mass_kg, v.m0, v.m_fuel, v.isp, v.t_burn
    ));
    Ok((v, notes))
}

/// The command line's part: the vehicle options and `--set`.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    pub m0: Option<f64>,
    pub m_fuel: Option<f64>,
    pub isp: Option<f64>,
    pub dry_mass: Option<f64>,
    pub rail_length: Option<f64>,
    /// `--set NAME=VALUE`, unparsed.
    pub sets: Vec<String>,
}

/// What flies, resolved: FMU set-up before the thrust model's and after it (`--set`, which
/// wins over everything), the host's vehicle, the motor, the limits and notes.
#[derive(Clone, Debug)]
pub struct Resolved {
    pub vehicle: Vehicle,
    pub before: Vec<(String, Value)>,
    pub after: Vec<(String, Value)>,
    pub motor: Option<Motor>,
    pub limits: Limits,
    /// The pad's latitude and longitude (the vehicle file's `[site]`).
    pub site: Option<GeoSite>,
    /// Whether a rail length was given (vehicle file, --rail-length or --set).
    pub rail_given: bool,
    pub notes: Vec<String>,
}

impl Resolved {
    /// The whole set-up around a thrust model's.
    pub fn setup(&self, inner: &[(String, Value)]) -> Vec<(String, Value)> {
        around(&self.before, inner, &self.after)
    }
}

/// `inner` set-up with `before` ahead of it and `after` behind (later values win).
pub fn around(
    before: &[(String, Value)],
    inner: &[(String, Value)],
    after: &[(String, Value)],
) -> Vec<(String, Value)> {
    [before, inner, after].concat()
}

/// The last Real value set for `name`, if any.
fn real(setup: &[(String, Value)], name: &str) -> Option<f64> {
    setup.iter().rev().find_map(|(n, v)| match v {
        Value::Real(x) if n == name => Some(*x),
        _ => None,
    })
}

/// The vehicle with the Real values `setup` gives for m0, m_fuel, Isp, g, g0 and t_burn.
fn vehicle_of(base: Vehicle, setup: &[(String, Value)]) -> Vehicle {
    Vehicle {
        m0: real(setup, "m0").unwrap_or(base.m0),
        m_fuel: real(setup, "m_fuel").unwrap_or(base.m_fuel),
        isp: real(setup, "Isp").unwrap_or(base.isp),
        g: real(setup, "g").unwrap_or(base.g),
        g0: real(setup, "g0").unwrap_or(base.g0),
        t_burn: real(setup, "t_burn").unwrap_or(base.t_burn),
    }
}

/// Set-up of the file's `[drag]`, `[wind]` and `[site]` sections, checked against the FMU.
fn sections(file: &VehicleFile, variables: &Variables) -> Result<Vec<(String, Value)>, String> {
    let mut s: Vec<(String, Value)> = Vec::new();
    let need = |section: &str, names: &[&str]| -> Result<(), String> {
        match names.iter().find(|n| variables.get(n).is_err()) {
            Some(n) => Err(format!(
                "vehicle file {}: {section} needs the FMU variable {n}, which this FMU does not have",
                file.path.display()
            )),
            None => Ok(()),
        }
    };
    let table = |s: &mut Vec<(String, Value)>, n: &str, cols: [&str; 2], pts: &[(f64, f64)]| {
        s.push((n.into(), Value::Integer(pts.len() as i32)));
        for (k, (x, y)) in pts.iter().enumerate() {
            s.push((format!("{}[{}]", cols[0], k + 1), (*x).into()));
            s.push((format!("{}[{}]", cols[1], k + 1), (*y).into()));
        }
    };
    let fits = |section: &str, base: &str, n: usize| {
        let max = variables.array_len(base);
        if n > max {
            return Err(format!(
                "vehicle file {}: {section} has {n} points; the FMU's table holds {max}",
                file.path.display()
            ));
        }
        Ok(())
    };
    if let Some(cd) = &file.drag {
        need(
            "[drag]",
            &[
                "drag_model",
                "cd_table_n",
                "cd_table_mach[1]",
                "cd_table_cd[1]",
            ],
        )?;
        fits("[drag] mach_csv", "cd_table_mach", cd.len())?;
        s.push(("drag_model".into(), Value::item("mach_table")));
        table(&mut s, "cd_table_n", ["cd_table_mach", "cd_table_cd"], cd);
    }
    if let Some(wind) = &file.wind {
        need("[wind]", &["wind_n", "wind_h[1]", "wind_speed[1]"])?;
        fits("[wind]", "wind_h", wind.len())?;
        table(&mut s, "wind_n", ["wind_h", "wind_speed"], wind);
    }
    if let Some(h0) = file.elevation {
        need("[site] elevation", &["h0"])?;
        s.push(("h0".into(), h0.into()));
    }
    if let Some(rail) = file.rail_length {
        s.push(("rail_length".into(), rail.into()));
    }
    if let Some(deg) = file.launch_angle_deg {
        s.push(("gamma0".into(), deg.to_radians().into()));
    }
    if let Some(deg) = file.azimuth_deg {
        need("[site] azimuth_deg", &["azimuth"])?;
        s.push(("azimuth".into(), deg.to_radians().into()));
    }
    Ok(s)
}

/// Resolve the vehicle: FMU defaults, then the vehicle file (`[parameters]`, its sections,
/// its motor's masses), then the command-line options, then `--set`. `motor` (a curve or
/// series from the command line) replaces the file's.
pub fn resolve(
    fmu: &Fmu,
    file: Option<&VehicleFile>,
    cli: &Overrides,
    motor: Option<Motor>,
) -> Result<Resolved, String> {
    let variables = fmu.variables();
    let mut vehicle = Vehicle::from_defaults(variables)?;
    let mut before: Vec<(String, Value)> = Vec::new();
    let mut notes = Vec::new();
    if let Some(f) = file {
        before.extend(f.parameters.iter().cloned());
        before.extend(sections(f, variables)?);
        vehicle = vehicle_of(vehicle, &before);
    }
    let motor = motor.or_else(|| file.and_then(|f| f.motor.clone()));
    let dry_mass = cli.dry_mass.or(file.and_then(|f| f.dry_mass));
    match &motor {
        Some(Motor::Table(Curve {
            eng: Some(h),
            points,
            ..
        })) => {
            let (v, said) = with_motor(&vehicle, h, points, dry_mass)?;
            vehicle = v;
            notes.extend(said);
        }
        Some(Motor::Table(c)) => {
            vehicle.t_burn = c.points[c.points.len() - 1].0;
            if let Some(dry) = dry_mass {
                vehicle.m0 = dry + vehicle.m_fuel;
            }
        }
        Some(Motor::Series(s)) => {
            vehicle.t_burn = s.t_burn.unwrap_or(vehicle.t_burn);
            if let Some(dry) = dry_mass {
                vehicle.m0 = dry + vehicle.m_fuel;
            }
        }
        None => {
            if let Some(dry) = dry_mass {
                vehicle.m0 = dry + vehicle.m_fuel;
            }
        }
    }
    vehicle.m0 = cli.m0.unwrap_or(vehicle.m0);
    vehicle.m_fuel = cli.m_fuel.unwrap_or(vehicle.m_fuel);
    vehicle.isp = cli.isp.unwrap_or(vehicle.isp);
    let after = parse_sets(&cli.sets, variables)?;
    let vehicle = vehicle_of(vehicle, &after);
    for (name, x) in [
        ("m0", vehicle.m0),
        ("m_fuel", vehicle.m_fuel),
        ("Isp", vehicle.isp),
        ("g", vehicle.g),
        ("g0", vehicle.g0),
        ("t_burn", vehicle.t_burn),
    ] {
        // (An FMU built before `g0` was its own parameter has none.)
        if variables.get(name).is_err() {
            continue;
        }
        before.push((name.into(), x.into()));
    }
    if let Some(rail) = cli.rail_length {
        before.push(("rail_length".into(), rail.into()));
    }
    let rail_given = cli.rail_length.is_some()
        || file.is_some_and(|f| f.rail_length.is_some())
        || before.iter().chain(&after).any(|(n, _)| n == "rail_length");
    Ok(Resolved {
        vehicle,
        before,
        after,
        motor,
        limits: file.map(|f| f.limits).unwrap_or_default(),
        site: file.and_then(|f| f.site),
        rail_given,
        notes,
    })
}

/// `resolve` with the vehicle file at `path` (if any) read first; the command line's numbers
/// are checked before.
pub fn from_args(
    fmu: &Fmu,
    path: Option<&Path>,
    cli: &Overrides,
    motor: Option<Motor>,
) -> Result<Resolved, String> {
    for (what, x) in [
        ("--m0", cli.m0),
        ("--m-fuel", cli.m_fuel),
        ("--isp", cli.isp),
        ("--dry-mass", cli.dry_mass),
    ] {
        crate::checks::positive(what, x)?;
    }
    let file = path.map(|p| load(p, fmu.variables())).transpose()?;
    resolve(fmu, file.as_ref(), cli, motor)
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{0}">
      <TypeDefinitions><SimpleType name="Model"><Enumeration>
        <Item name="fourier" value="1"/><Item name="table" value="2"/>
      </Enumeration></SimpleType></TypeDefinitions>
      <ModelVariables>
        <ScalarVariable name="m0" valueReference="0"><Real start="34.68"/></ScalarVariable>
        <ScalarVariable name="m_fuel" valueReference="1"><Real start="10.84"/></ScalarVariable>
        <ScalarVariable name="Isp" valueReference="2"><Real start="196.5"/></ScalarVariable>
        <ScalarVariable name="g" valueReference="3"><Real start="9.81"/></ScalarVariable>
        <ScalarVariable name="t_burn" valueReference="4"><Real start="6.16"/></ScalarVariable>
        <ScalarVariable name="table_n" valueReference="5"><Integer start="2"/></ScalarVariable>
        <ScalarVariable name="skin_friction" valueReference="6"><Boolean start="false"/></ScalarVariable>
        <ScalarVariable name="thrust_model" valueReference="7"><Enumeration declaredType="Model" start="1"/></ScalarVariable>
      </ModelVariables></fmiModelDescription>"#;

    fn vars() -> Variables {
        Variables::from_xml(XML).unwrap()
    }

    fn scratch(name: &str, files: &[(&str, &str)]) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("apogee-vehicle-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for (file, text) in files {
            std::fs::write(dir.join(file), text).unwrap();
        }
        dir
    }

    #[test]
    fn parameters_are_typed_from_the_model_description() {
        let dir = scratch(
            "typed",
            &[(
                "v.toml",
                "[parameters]\nm0 = 30\nIsp = 200.5\ntable_n = 4\nskin_friction = true\n\
                 thrust_model = \"table\"\n",
            )],
        );
        let f = load(&dir.join("v.toml"), &vars()).unwrap();
        let get = |n: &str| f.parameters.iter().find(|p| p.0 == n).unwrap().1.clone();
        assert_eq!(
            get("m0"),
            Value::Real(30.0),
            "an integer is a Real's number"
        );
        assert_eq!(get("table_n"), Value::Integer(4));
        assert_eq!(get("skin_friction"), Value::Boolean(true));
        assert_eq!(get("thrust_model"), Value::item("table"));
    }

    #[test]
    fn errors_name_the_file_and_the_key() {
        let cases = [
            (
                "[parameters]\nm00 = 1\n",
                "[parameters] the FMU has no variable named \"m00\" (closest: m0, ",
            ),
            (
                "[parameters]\ntable_n = 2.5\n",
                "[parameters] table_n = 2.5: expected an integer",
            ),
            (
                "[parameters]\nskin_friction = \"yes\"\n",
                "expected true or false",
            ),
            (
                "[parameters]\nthrust_model = \"tabel\"\n",
                "\"tabel\" is not an item of Model",
            ),
            ("dry_mas = 3\n", "unknown field `dry_mas`"),
            ("dry_mass = \"heavy\"\n", "dry_mass"),
            ("[motor]\neng = \"none.eng\"\n", "[motor] "),
            ("[motor]\n", "[motor] give eng, csv, or Fourier"),
            (
                "[wind]\nh = [0, 100]\nspeed = [1]\n",
                "[wind] h has 2 values and speed 1",
            ),
            (
                "[limits]\nmax_q = -5\n",
                "[limits] max_q = -5 must be positive",
            ),
            ("dry_mass = 0\n", "dry_mass = 0 must be positive"),
            (
                "[site]\nlatitude = 95\nlongitude = 0\n",
                "[site] latitude = 95 must be within -90 < latitude < 90",
            ),
            (
                "[site]\nlatitude = 45\nlongitude = 200\n",
                "[site] longitude = 200 must be within -180 <= longitude <= 180",
            ),
            (
                "[site]\nlatitude = 45\n",
                "[site] latitude is given without longitude",
            ),
            (
                "[site]\nazimuth_deg = 360\n",
                "[site] azimuth_deg = 360 must be in [0, 360)",
            ),
        ];
        for (k, (text, want)) in cases.iter().enumerate() {
            let dir = scratch(&format!("err{k}"), &[("v.toml", text)]);
            let path = dir.join("v.toml");
            let e = load(&path, &vars()).unwrap_err();
            assert!(
                e.starts_with(&format!("vehicle file {}: ", path.display())),
                "{e}"
            );
            assert!(e.contains(want), "{text:?}: {e}");
        }
        let e = load(Path::new("/nonexistent/v.toml"), &vars()).unwrap_err();
        assert!(e.starts_with("vehicle file /nonexistent/v.toml: "), "{e}");
    }

    #[test]
    fn an_eng_motor_sets_the_propellant_mass_burn_and_isp() {
        let eng = "; test\nM1 98 500 P 2.000 3.500 Maker\n0.5 1000\n4.0 1000\n4.5 0\n";
        let dir = scratch(
            "eng",
            &[
                ("m.eng", eng),
                ("v.toml", "dry_mass = 12.0\n[motor]\neng = \"m.eng\"\n"),
            ],
        );
        let f = load(&dir.join("v.toml"), &vars()).unwrap();
        let Some(Motor::Table(c)) = &f.motor else {
            panic!()
        };
        let base = Vehicle::from_defaults(&vars()).unwrap();
        let (v, notes) = with_motor(&base, c.eng.as_ref().unwrap(), &c.points, f.dry_mass).unwrap();
        assert_eq!((v.m0, v.m_fuel, v.t_burn), (15.5, 2.0, 4.5));
        // (0, 0) is prepended: 0.5 * 0.5 * 1000 + 3.5 * 1000 + 0.5 * 0.5 * 1000 = 4000 N s.
        assert!((v.isp * 2.0 * base.g0 - 4000.0).abs() < 1e-9, "{}", v.isp);
        assert!(notes.iter().all(|n| !n.contains("no dry mass")));
        let (v, notes) = with_motor(&base, c.eng.as_ref().unwrap(), &c.points, None).unwrap();
        assert!((v.m0 - (34.68 - 10.84 + 3.5)).abs() < 1e-12);
        assert!(notes[0].contains("no dry mass given"), "{notes:?}");
    }

    #[test]
    fn sets_are_typed_and_unknown_names_list_the_closest() {
        let v = vars();
        let s = parse_sets(&["m0=40".into(), "thrust_model=table".into()], &v).unwrap();
        assert_eq!(
            s,
            vec![
                ("m0".into(), Value::Real(40.0)),
                ("thrust_model".into(), Value::item("table"))
            ]
        );
        let e = parse_sets(&["mfuel=3".into()], &v).unwrap_err();
        assert!(
            e.starts_with(
                "--set mfuel=3: the FMU has no variable named \"mfuel\" (closest: m_fuel"
            ),
            "{e}"
        );
        let e = parse_sets(&["m0".into()], &v).unwrap_err();
        assert_eq!(e, "--set m0: expected NAME=VALUE");
    }

    #[test]
    fn the_site_gives_the_azimuth_in_radians_and_the_pad_on_the_earth() {
        let text = "[site]\nazimuth_deg = 30\nlatitude = 39.5\nlongitude = -8.25\n";
        let dir = scratch("site", &[("v.toml", text)]);
        let path = dir.join("v.toml");
        let f = load(&path, &vars()).unwrap();
        let geo = GeoSite {
            latitude: 39.5,
            longitude: -8.25,
        };
        assert_eq!(f.site, Some(geo));
        // An FMU without `azimuth` (a planar one) cannot fly it: the file says so.
        let e = sections(&f, &vars()).unwrap_err();
        assert!(
            e.contains("[site] azimuth_deg needs the FMU variable azimuth"),
            "{e}"
        );
        let with = XML.replace(
            "</ModelVariables>",
            r#"<ScalarVariable name="azimuth" valueReference="9"><Real start="0"/></ScalarVariable></ModelVariables>"#,
        );
        let s = sections(&f, &Variables::from_xml(&with).unwrap()).unwrap();
        let az = s.iter().find(|(n, _)| n == "azimuth").unwrap();
        assert_eq!(az.1, Value::Real(std::f64::consts::PI / 6.0));
    }

    #[test]
    fn later_values_win_in_the_vehicle() {
        let base = Vehicle::from_defaults(&vars()).unwrap();
        let setup = vec![
            ("m0".to_string(), Value::Real(30.0)),
            ("m0".to_string(), Value::Real(31.0)),
        ];
        assert_eq!(vehicle_of(base, &setup).m0, 31.0);
        assert_eq!(vehicle_of(base, &setup).m_fuel, base.m_fuel);
    }
}
