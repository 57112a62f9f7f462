//! The vehicle file (`--vehicle FILE`, TOML) and everything else that says what flies: the
//! command line's vehicle options and `--set NAME=VALUE`. `resolve` turns them into FMU
//! set-up values by name (typed through `variables.rs`) and the host's `Vehicle`, in the
//! documented order of precedence: FMU defaults < vehicle file < command-line options <
//! `--set`. The schema is in docs/vehicles.md and examples/vehicles/*.toml.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::curves::{self, Curve, EngHeader, SeriesRequest};
use crate::fmu::Fmu;
use crate::formulation::Vehicle;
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
    /// `[[recovery]]`: the recovery devices, table k the FMU's device k.
    #[serde(default)]
    recovery: Vec<RecoverySection>,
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
    h: Option<Vec<f64>>,
    speed: Option<Vec<f64>>,
    from_deg: Option<Vec<f64>>,
    csv: Option<PathBuf>,
}

/// One `[[recovery]]` table. Every key is optional here so that a missing one is an error
/// naming the table.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RecoverySection {
    name: Option<String>,
    cds: Option<f64>,
    trigger: Option<String>,
    altitude: Option<f64>,
    delay: Option<f64>,
    fill_time: Option<f64>,
}

/// What starts a recovery device's delay: the items of the FMU's `chute_trigger[k]`.
pub const TRIGGERS: [&str; 3] = ["apogee", "altitude", "burnout"];

/// A recovery device of the vehicle file (`[[recovery]]`): the FMU's `chute_*[k]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Recovery {
    /// `name`, or `device k`.
    pub name: String,
    /// Drag area CD S when fully open, m2 (`chute_cds`).
    pub cds: f64,
    /// An item of [`TRIGGERS`] (`chute_trigger`).
    pub trigger: String,
    /// Height above the pad descending through which it is triggered, m (trigger
    /// `altitude` only; `chute_altitude`).
    pub altitude: Option<f64>,
    /// From the trigger to the deployment, s (`chute_delay`).
    pub delay: f64,
    /// From the deployment to the full drag area, s (`chute_fill`).
    pub fill_time: f64,
}

/// What a wind profile's heights are measured from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindDatum {
    /// `h`: above the pad, as the FMU's `wind_h`.
    Pad,
    /// `altitude`: above sea level (a CSV with the header `altitude,speed,from_deg`); the
    /// pad's elevation is subtracted when the vehicle is resolved.
    SeaLevel,
}

/// One point of a wind profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindPoint {
    /// Height (above the pad or sea level: [`Wind::datum`]), m.
    pub h: f64,
    /// Horizontal speed, m/s (negative: blowing towards `from_deg`).
    pub speed: f64,
    /// The direction it blows from, degrees clockwise from north; None: the FMU's default
    /// (`wind_from` = pi, from the south).
    pub from_deg: Option<f64>,
}

/// `[wind]`: the profile as the file gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Wind {
    pub points: Vec<WindPoint>,
    pub datum: WindDatum,
    /// `csv`, resolved against the vehicle file's folder.
    pub csv: Option<PathBuf>,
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
    /// `[[recovery]]`, in the file's order.
    pub recovery: Vec<Recovery>,
    /// CD(Mach) points of `[drag] mach_csv`.
    pub drag: Option<Vec<(f64, f64)>>,
    /// `[wind]`: the profile, inline or from its CSV.
    pub wind: Option<Wind>,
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
        Some(w) => Some(wind(w, dir).map_err(|e| err(&format!("[wind] {e}")))?),
    };
    let recovery = recovery(&file.recovery).map_err(|e| err(&e))?;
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
        recovery,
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

/// `[wind]`: `h`, `speed` (and `from_deg`) inline, or `csv`.
fn wind(w: &WindSection, dir: &Path) -> Result<Wind, String> {
    let inline = w.h.is_some() || w.speed.is_some() || w.from_deg.is_some();
    if let Some(csv) = &w.csv {
        if inline {
            return Err("give csv, or h, speed and from_deg, not both".into());
        }
        let path = dir.join(csv);
        let read = |e: &dyn std::fmt::Display| format!("csv {}: {e}", path.display());
        let text = std::fs::read_to_string(&path).map_err(|e| read(&e))?;
        let (points, datum) = wind_csv(&text).map_err(|e| read(&e))?;
        return Ok(Wind {
            points,
            datum,
            csv: Some(path),
        });
    }
    let (Some(h), Some(speed)) = (&w.h, &w.speed) else {
        return Err(
            "give h (m above the pad) and speed (m/s), with from_deg (degrees clockwise from \
             north the wind blows from) if not from the south, or csv"
                .into(),
        );
    };
    if h.len() != speed.len() {
        return Err(format!(
            "h has {} values and speed {}: they go in pairs",
            h.len(),
            speed.len()
        ));
    }
    if let Some(from) = &w.from_deg {
        if from.len() != h.len() {
            return Err(format!(
                "from_deg has {} values and h {}: one direction for each height",
                from.len(),
                h.len()
            ));
        }
    }
    let points: Vec<WindPoint> = (0..h.len())
        .map(|k| WindPoint {
            h: h[k],
            speed: speed[k],
            from_deg: w.from_deg.as_ref().map(|f| f[k]),
        })
        .collect();
    if points.windows(2).any(|p| p[1].h <= p[0].h) {
        return Err(format!("h = {h:?} must increase"));
    }
    if let Some(p) = points.iter().find(|p| p.h < 0.0 || p.h.is_nan()) {
        return Err(format!(
            "h = {} is below the pad: h is the height above it (an altitude above sea level \
             goes in a csv with the header altitude,speed,from_deg)",
            p.h
        ));
    }
    check_wind(&points, "h")?;
    Ok(Wind {
        points,
        datum: WindDatum::Pad,
        csv: None,
    })
}

/// Finite speeds and directions within [0, 360] degrees.
fn check_wind(points: &[WindPoint], height: &str) -> Result<(), String> {
    for p in points {
        if !(p.h.is_finite() && p.speed.is_finite()) {
            return Err(format!(
                "{height} = {}, speed = {}: expected numbers",
                p.h, p.speed
            ));
        }
        if let Some(d) = p.from_deg {
            if !(0.0..=360.0).contains(&d) {
                return Err(format!(
                    "from_deg = {d} at {height} = {} must be within 0 <= from_deg <= 360 \
                     (degrees clockwise from north the wind blows from)",
                    p.h
                ));
            }
        }
    }
    Ok(())
}

/// A wind CSV: the header `h,speed,from_deg` (m above the pad) or `altitude,speed,from_deg`
/// (m above sea level), then one point per line, the heights increasing. Blank lines and
/// `#` comments are skipped.
fn wind_csv(text: &str) -> Result<(Vec<WindPoint>, WindDatum), String> {
    let mut datum = None;
    let mut points = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let Some(datum) = datum else {
            datum = Some(match fields.as_slice() {
                ["h", "speed", "from_deg"] => WindDatum::Pad,
                ["altitude", "speed", "from_deg"] => WindDatum::SeaLevel,
                _ => {
                    return Err(format!(
                        "line {}: the header must be h,speed,from_deg (h in m above the pad) \
                         or altitude,speed,from_deg (m above sea level), found {raw:?}",
                        k + 1
                    ))
                }
            });
            continue;
        };
        let height = match datum {
            WindDatum::Pad => "h",
            WindDatum::SeaLevel => "altitude",
        };
        let numbers: Option<Vec<f64>> = fields.iter().map(|f| f.parse().ok()).collect();
        let Some([h, speed, from]) = numbers.and_then(|v| <[f64; 3]>::try_from(v).ok()) else {
            return Err(format!(
                "line {}: expected three numbers {height},speed,from_deg, found {raw:?}",
                k + 1
            ));
        };
        if let Some(last) = points.last().map(|p: &WindPoint| p.h) {
            if h <= last || h.is_nan() {
                return Err(format!(
                    "line {}: {height} = {h} after {last}: the heights must increase",
                    k + 1
                ));
            }
        }
        points.push(WindPoint {
            h,
            speed,
            from_deg: Some(from),
        });
        check_wind(&points[points.len() - 1..], height)
            .map_err(|e| format!("line {}: {e}", k + 1))?;
    }
    match datum {
        None => {
            Err("empty: expected the header h,speed,from_deg or altitude,speed,from_deg".into())
        }
        Some(_) if points.is_empty() => Err("no points after the header".into()),
        Some(datum) => {
            if datum == WindDatum::Pad {
                if let Some(p) = points.iter().find(|p| p.h < 0.0) {
                    return Err(format!(
                        "h = {} is below the pad: h is the height above it (the header \
                         altitude,speed,from_deg gives altitudes above sea level)",
                        p.h
                    ));
                }
            }
            Ok((points, datum))
        }
    }
}

/// The `[[recovery]]` tables, checked: errors name the table, the key and the rule.
fn recovery(tables: &[RecoverySection]) -> Result<Vec<Recovery>, String> {
    let mut devices: Vec<Recovery> = Vec::new();
    for (k, t) in tables.iter().enumerate() {
        let which = match &t.name {
            Some(n) => format!("[[recovery]] {} ({n:?})", k + 1),
            None => format!("[[recovery]] {}", k + 1),
        };
        let e = |rule: String| format!("{which}: {rule}");
        let name = t
            .name
            .clone()
            .unwrap_or_else(|| format!("device {}", k + 1));
        if name.trim().is_empty() {
            return Err(e("name is empty".into()));
        }
        if let Some(j) = devices.iter().position(|d| d.name == name) {
            return Err(e(format!(
                "name {name:?} is also that of [[recovery]] {}: each device needs its own",
                j + 1
            )));
        }
        let cds = t.cds.ok_or_else(|| {
            e("cds is missing: the drag area CD S of the canopy fully open, m2".into())
        })?;
        if !(cds.is_finite() && cds > 0.0) {
            return Err(e(format!("cds = {cds} must be positive (m2)")));
        }
        let items = "\"apogee\", \"altitude\" or \"burnout\"";
        let trigger = t
            .trigger
            .clone()
            .ok_or_else(|| e(format!("trigger is missing: {items}")))?;
        if !TRIGGERS.contains(&trigger.as_str()) {
            return Err(e(format!("trigger = {trigger:?} must be {items}")));
        }
        match (trigger.as_str(), t.altitude) {
            ("altitude", None) => {
                return Err(e(
                    "trigger = \"altitude\" needs altitude, the height above \
                               the pad descending through which it deploys (m)"
                        .into(),
                ))
            }
            ("altitude", Some(a)) if !(a.is_finite() && a > 0.0) => {
                return Err(e(format!(
                    "altitude = {a} must be positive (m above the pad)"
                )))
            }
            ("altitude", _) | (_, None) => {}
            (other, Some(a)) => {
                return Err(e(format!(
                    "altitude = {a} applies to trigger = \"altitude\", not {other:?}"
                )))
            }
        }
        let at_least_zero = |key: &str, x: Option<f64>, what: &str| match x {
            None => Ok(0.0),
            Some(x) if x.is_finite() && x >= 0.0 => Ok(x),
            Some(x) => Err(e(format!("{key} = {x} must be zero or positive ({what})"))),
        };
        devices.push(Recovery {
            name,
            cds,
            trigger,
            altitude: t.altitude,
            delay: at_least_zero("delay", t.delay, "s from the trigger")?,
            fill_time: at_least_zero("fill_time", t.fill_time, "s from deployment to fully open")?,
        });
    }
    Ok(devices)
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
    /// The vehicle file's recovery devices (`[[recovery]]`), device k at k - 1.
    pub recovery: Vec<Recovery>,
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
    s.extend(recovery_setup(file, variables)?);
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

/// An error naming the file when the FMU lacks one of `names`, which `section` sets.
fn fmu_has(
    file: &VehicleFile,
    variables: &Variables,
    section: &str,
    names: &[&str],
) -> Result<(), String> {
    match names.iter().find(|n| variables.get(n).is_err()) {
        Some(n) => Err(format!(
            "vehicle file {}: {section} needs the FMU variable {n}, which this FMU does not have",
            file.path.display()
        )),
        None => Ok(()),
    }
}

/// Set-up of the file's `[[recovery]]` tables: `chute_n` and device k's `chute_cds[k]`,
/// `chute_trigger[k]` (by item name), `chute_altitude[k]` (trigger altitude), `chute_delay[k]`
/// and `chute_fill[k]`. Nothing without tables (the FMU's default: no devices).
fn recovery_setup(
    file: &VehicleFile,
    variables: &Variables,
) -> Result<Vec<(String, Value)>, String> {
    let devices = &file.recovery;
    if devices.is_empty() {
        return Ok(Vec::new());
    }
    let names = [
        "chute_n",
        "chute_cds[1]",
        "chute_trigger[1]",
        "chute_altitude[1]",
        "chute_delay[1]",
        "chute_fill[1]",
    ];
    fmu_has(file, variables, "[[recovery]]", &names)?;
    let max = variables.array_len("chute_cds");
    if devices.len() > max {
        return Err(format!(
            "vehicle file {}: {} [[recovery]] tables; the FMU holds at most {max} recovery \
             devices (chute_n <= {max})",
            file.path.display(),
            devices.len()
        ));
    }
    let mut s: Vec<(String, Value)> =
        vec![("chute_n".into(), Value::Integer(devices.len() as i32))];
    for (k, d) in devices.iter().enumerate() {
        let k = k + 1;
        s.push((format!("chute_cds[{k}]"), d.cds.into()));
        s.push((format!("chute_trigger[{k}]"), Value::item(&d.trigger)));
        if let Some(a) = d.altitude {
            s.push((format!("chute_altitude[{k}]"), a.into()));
        }
        s.push((format!("chute_delay[{k}]"), d.delay.into()));
        s.push((format!("chute_fill[{k}]"), d.fill_time.into()));
    }
    Ok(s)
}

/// The pad's elevation above sea level, m: the last `h0` of the set-up (the vehicle file's
/// `[site] elevation` or `[parameters] h0`, then `--set h0=`), else the FMU's default.
fn pad_elevation(setup: &[(String, Value)], variables: &Variables) -> f64 {
    real(setup, "h0").unwrap_or_else(|| variables.start_real("h0").unwrap_or(0.0))
}

/// The wind east and north components (m/s, where it blows to) of `speed` blowing from
/// `from_deg`.
fn components(speed: f64, from_deg: f64) -> (f64, f64) {
    let (sin, cos) = from_deg.to_radians().sin_cos();
    (-speed * sin, -speed * cos)
}

/// A profile's points at heights above the pad, those below it left out: the profile at
/// the pad (h = 0) is interpolated between the last point below and the first above as the
/// FMU interpolates (the east and north components linear in height; constant beyond the
/// ends), so the wind above the pad is the profile's. Also how many points were below.
fn above_pad(points: &[WindPoint]) -> (Vec<WindPoint>, usize) {
    let below = points.iter().take_while(|p| p.h < 0.0).count();
    if below == 0 {
        return (points.to_vec(), 0);
    }
    let mut kept: Vec<WindPoint> = points[below..].to_vec();
    if kept.first().is_some_and(|p| p.h == 0.0) {
        return (kept, below);
    }
    let a = points[below - 1];
    let at_pad = match kept.first() {
        None => WindPoint { h: 0.0, ..a },
        Some(&b) => {
            let f = -a.h / (b.h - a.h);
            let (ua, va) = components(a.speed, a.from_deg.unwrap_or(180.0));
            let (ub, vb) = components(b.speed, b.from_deg.unwrap_or(180.0));
            let (u, v) = (ua + f * (ub - ua), va + f * (vb - va));
            WindPoint {
                h: 0.0,
                speed: u.hypot(v),
                from_deg: Some((-u).atan2(-v).to_degrees().rem_euclid(360.0)),
            }
        }
    };
    kept.insert(0, at_pad);
    (kept, below)
}

/// FMU set-up and the notes that go with it.
type WithNotes = (Vec<(String, Value)>, Vec<String>);

/// Set-up of the file's `[wind]` (`wind_n`, `wind_h[k]`, `wind_speed[k]`, `wind_from[k]` in
/// radians where directions are given): a profile above sea level is taken to heights above
/// the pad at `elevation`, the points below it left out (`above_pad`, with a note).
fn wind_setup(
    file: &VehicleFile,
    variables: &Variables,
    elevation: f64,
) -> Result<WithNotes, String> {
    let Some(wind) = &file.wind else {
        return Ok((Vec::new(), Vec::new()));
    };
    let directed = wind.points.iter().any(|p| p.from_deg.is_some());
    let mut names = vec!["wind_n", "wind_h[1]", "wind_speed[1]"];
    if directed {
        names.push("wind_from[1]");
    }
    fmu_has(file, variables, "[wind]", &names)?;
    let mut notes = Vec::new();
    let points = match wind.datum {
        WindDatum::Pad => wind.points.clone(),
        WindDatum::SeaLevel => {
            let shifted: Vec<WindPoint> = wind
                .points
                .iter()
                .map(|p| WindPoint {
                    h: p.h - elevation,
                    ..*p
                })
                .collect();
            let (kept, below) = above_pad(&shifted);
            if below > 0 {
                let csv = wind
                    .csv
                    .as_ref()
                    .map_or(String::new(), |c| format!("{}: ", c.display()));
                let p = kept[0];
                notes.push(format!(
                    "note: [wind] {csv}{below} of {} points lie below the pad (elevation {elevation} m) \
                     and are left out; at the pad the profile gives {:.3} m/s from {:.1} deg",
                    wind.points.len(),
                    p.speed,
                    p.from_deg.unwrap_or(180.0)
                ));
            }
            kept
        }
    };
    let max = variables.array_len("wind_h");
    if points.len() > max {
        return Err(format!(
            "vehicle file {}: [wind] has {} points{}; the FMU's table holds {max}",
            file.path.display(),
            points.len(),
            if wind.datum == WindDatum::SeaLevel {
                " above the pad"
            } else {
                ""
            }
        ));
    }
    let mut s: Vec<(String, Value)> = vec![("wind_n".into(), Value::Integer(points.len() as i32))];
    for (k, p) in points.iter().enumerate() {
        let k = k + 1;
        s.push((format!("wind_h[{k}]"), p.h.into()));
        s.push((format!("wind_speed[{k}]"), p.speed.into()));
        if let Some(d) = p.from_deg {
            s.push((format!("wind_from[{k}]"), d.to_radians().into()));
        }
    }
    Ok((s, notes))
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
    if let Some(f) = file {
        let elevation = pad_elevation(&[before.as_slice(), &after].concat(), variables);
        let (wind, said) = wind_setup(f, variables, elevation)?;
        before.extend(wind);
        notes.extend(said);
    }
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
        recovery: file.map(|f| f.recovery.clone()).unwrap_or_default(),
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

    /// The variables of the FMU this repository builds (its reviewed modelDescription.xml).
    fn fmu_vars() -> Variables {
        let xml = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        ));
        Variables::from_xml(xml).unwrap()
    }

    fn loaded(name: &str, files: &[(&str, &str)]) -> Result<VehicleFile, String> {
        let dir = scratch(name, files);
        load(&dir.join("v.toml"), &fmu_vars())
    }

    fn get<'a>(setup: &'a [(String, Value)], name: &str) -> Option<&'a Value> {
        setup.iter().rev().find(|(n, _)| n == name).map(|p| &p.1)
    }

    const TWO_DEVICES: &str = "[[recovery]]\nname = \"drogue\"\ncds = 0.6\ntrigger = \
        \"apogee\"\ndelay = 2\nfill_time = 0.8\n\n[[recovery]]\nname = \"main\"\ncds = 5.5\n\
        trigger = \"altitude\"\naltitude = 300\nfill_time = 3.0\n";

    #[test]
    fn recovery_tables_are_the_fmus_devices_in_order() {
        let f = loaded("recovery", &[("v.toml", TWO_DEVICES)]).unwrap();
        let names: Vec<&str> = f.recovery.iter().map(|d| d.name.as_str()).collect();
        assert_eq!(names, ["drogue", "main"]);
        let vars = fmu_vars();
        let s = recovery_setup(&f, &vars).unwrap();
        let want: [(&str, Value); 10] = [
            ("chute_n", Value::Integer(2)),
            ("chute_cds[1]", Value::Real(0.6)),
            ("chute_trigger[1]", Value::item("apogee")),
            ("chute_delay[1]", Value::Real(2.0)),
            ("chute_fill[1]", Value::Real(0.8)),
            ("chute_cds[2]", Value::Real(5.5)),
            ("chute_trigger[2]", Value::item("altitude")),
            ("chute_altitude[2]", Value::Real(300.0)),
            ("chute_delay[2]", Value::Real(0.0)),
            ("chute_fill[2]", Value::Real(3.0)),
        ];
        let got: Vec<(&str, &Value)> = s.iter().map(|(n, v)| (n.as_str(), v)).collect();
        let want: Vec<(&str, &Value)> = want.iter().map(|(n, v)| (*n, v)).collect();
        assert_eq!(got, want);
        // The triggers travel as the FMU's integers: 1 apogee, 2 altitude, 3 burnout (the
        // description of chute_trigger in the XML says so too).
        for (item, x) in [("apogee", 1), ("altitude", 2), ("burnout", 3)] {
            let (_, typed) = vars
                .resolve("chute_trigger[3]", &Value::item(item))
                .unwrap();
            assert_eq!(typed, crate::variables::Typed::Integer(x), "{item}");
        }
        // No tables: nothing set, the FMU's chute_n = 0 stands.
        let none = loaded("recovery-none", &[("v.toml", "dry_mass = 3\n")]).unwrap();
        assert!(recovery_setup(&none, &vars).unwrap().is_empty());
        // Unnamed devices are numbered.
        let text = "[[recovery]]\ncds = 1\ntrigger = \"burnout\"\ndelay = 7\n";
        let f = loaded("recovery-unnamed", &[("v.toml", text)]).unwrap();
        assert_eq!(f.recovery[0].name, "device 1");
    }

    #[test]
    fn bad_recovery_tables_name_the_table_the_key_and_the_rule() {
        let device = |body: &str| {
            format!("[[recovery]]\nname = \"drogue\"\ncds = 1\ntrigger = \"apogee\"\n\n[[recovery]]\n{body}")
        };
        let cases = [
            (device("name = \"main\"\ntrigger = \"apogee\"\n"), "[[recovery]] 2 (\"main\"): cds is missing"),
            (device("name = \"main\"\ncds = -2\ntrigger = \"apogee\"\n"), "[[recovery]] 2 (\"main\"): cds = -2 must be positive (m2)"),
            (device("cds = 0\ntrigger = \"apogee\"\n"), "[[recovery]] 2: cds = 0 must be positive"),
            (device("name = \"main\"\ncds = 5\n"), "[[recovery]] 2 (\"main\"): trigger is missing: \"apogee\", \"altitude\" or \"burnout\""),
            (device("name = \"main\"\ncds = 5\ntrigger = \"Apogee\"\n"), "[[recovery]] 2 (\"main\"): trigger = \"Apogee\" must be \"apogee\", \"altitude\" or \"burnout\""),
            (device("name = \"main\"\ncds = 5\ntrigger = \"altitude\"\n"), "[[recovery]] 2 (\"main\"): trigger = \"altitude\" needs altitude"),
            (device("name = \"main\"\ncds = 5\ntrigger = \"altitude\"\naltitude = -10\n"), "[[recovery]] 2 (\"main\"): altitude = -10 must be positive (m above the pad)"),
            (device("name = \"main\"\ncds = 5\ntrigger = \"apogee\"\naltitude = 300\n"), "[[recovery]] 2 (\"main\"): altitude = 300 applies to trigger = \"altitude\", not \"apogee\""),
            (device("name = \"main\"\ncds = 5\ntrigger = \"burnout\"\ndelay = -1\n"), "[[recovery]] 2 (\"main\"): delay = -1 must be zero or positive"),
            (device("name = \"main\"\ncds = 5\ntrigger = \"apogee\"\nfill_time = -0.5\n"), "[[recovery]] 2 (\"main\"): fill_time = -0.5 must be zero or positive"),
            (device("name = \"drogue\"\ncds = 5\ntrigger = \"apogee\"\n"), "[[recovery]] 2 (\"drogue\"): name \"drogue\" is also that of [[recovery]] 1"),
            (device("name = \"main\"\ncds = 5\ntrigger = \"apogee\"\ncd = 1.5\n"), "unknown field `cd`"),
        ];
        for (k, (text, want)) in cases.iter().enumerate() {
            let e = loaded(&format!("rec-err{k}"), &[("v.toml", text)]).unwrap_err();
            assert!(e.starts_with("vehicle file "), "{e}");
            assert!(e.contains(want), "{text}\n{e}");
        }
        // The FMU holds four devices: a fifth table is an error naming the limit.
        let five = (1..=5)
            .map(|k| format!("[[recovery]]\nname = \"d{k}\"\ncds = 1\ntrigger = \"apogee\"\n"))
            .collect::<String>();
        let f = loaded("rec-five", &[("v.toml", &five)]).unwrap();
        let e = recovery_setup(&f, &fmu_vars()).unwrap_err();
        assert!(
            e.ends_with(
                "5 [[recovery]] tables; the FMU holds at most 4 recovery devices (chute_n <= 4)"
            ),
            "{e}"
        );
        // An FMU without recovery devices cannot fly them: the file says so.
        let f = loaded("rec-old", &[("v.toml", TWO_DEVICES)]).unwrap();
        let e = recovery_setup(&f, &vars()).unwrap_err();
        assert!(
            e.contains("[[recovery]] needs the FMU variable chute_n"),
            "{e}"
        );
    }

    /// The wind (east, north) at height `h` of a profile (h, speed, from_deg), interpolated
    /// as the FMU's variables describe it: components linear in height, constant beyond the
    /// ends. Written here from the description, not from the code under test.
    fn wind_at(profile: &[(f64, f64, f64)], h: f64) -> (f64, f64) {
        let uv = |&(_, s, d): &(f64, f64, f64)| {
            let d = f64::to_radians(d);
            (-s * d.sin(), -s * d.cos())
        };
        let first = profile[0];
        let last = profile[profile.len() - 1];
        if h <= first.0 {
            return uv(&first);
        }
        if h >= last.0 {
            return uv(&last);
        }
        let k = profile.windows(2).position(|w| h <= w[1].0).unwrap();
        let (a, b) = (profile[k], profile[k + 1]);
        let f = (h - a.0) / (b.0 - a.0);
        let ((ua, va), (ub, vb)) = (uv(&a), uv(&b));
        (ua + f * (ub - ua), va + f * (vb - va))
    }

    /// The profile a set-up gives the FMU: (wind_h, wind_speed, wind_from in degrees).
    fn flown_wind(s: &[(String, Value)]) -> Vec<(f64, f64, f64)> {
        let Some(Value::Integer(n)) = get(s, "wind_n") else {
            panic!("no wind_n")
        };
        let real = |name: String| match get(s, &name) {
            Some(Value::Real(x)) => *x,
            other => panic!("{name}: {other:?}"),
        };
        (1..=*n)
            .map(|k| {
                (
                    real(format!("wind_h[{k}]")),
                    real(format!("wind_speed[{k}]")),
                    real(format!("wind_from[{k}]")).to_degrees(),
                )
            })
            .collect()
    }

    #[test]
    fn a_wind_csv_above_sea_level_is_the_same_profile_above_the_pad() {
        let rows = [
            (0.0, 3.0, 230.0),
            (100.0, 4.0, 240.0),
            (400.0, 5.5, 255.0),
            (1400.0, 9.0, 350.0),
        ];
        let csv = |head: &str, dh: f64| {
            let mut t = format!("# a comment\n{head}\n");
            for (h, s, d) in rows {
                t += &format!("{}, {s}, {d}\n", h + dh);
            }
            t
        };
        let inline = format!(
            "[wind]\nh = {:?}\nspeed = {:?}\nfrom_deg = {:?}\n",
            rows.map(|r| r.0),
            rows.map(|r| r.1),
            rows.map(|r| r.2)
        );
        let vars = fmu_vars();
        let setup = |name: &str, files: &[(&str, &str)], elevation: f64| {
            let f = loaded(name, files).unwrap();
            wind_setup(&f, &vars, elevation).unwrap()
        };
        let (by_h, notes) = setup(
            "wind-h",
            &[
                ("v.toml", "[wind]\ncsv = \"w.csv\"\n"),
                ("w.csv", &csv("h,speed,from_deg", 0.0)),
            ],
            1400.0,
        );
        assert!(notes.is_empty());
        let (asl, notes) = setup(
            "wind-asl",
            &[
                ("v.toml", "[wind]\ncsv = \"w.csv\"\n"),
                ("w.csv", &csv("altitude,speed,from_deg", 1400.0)),
            ],
            1400.0,
        );
        assert!(notes.is_empty(), "{notes:?}");
        let (inline, _) = setup("wind-inline", &[("v.toml", &inline)], 1400.0);
        assert_eq!(by_h, asl);
        assert_eq!(by_h, inline);
        assert_eq!(get(&by_h, "wind_n"), Some(&Value::Integer(4)));
        assert_eq!(
            get(&by_h, "wind_from[2]"),
            Some(&Value::Real(240f64.to_radians()))
        );
        assert_eq!(get(&by_h, "wind_h[4]"), Some(&Value::Real(1400.0)));
        // Without directions the FMU's default (from the south) stands: today's files.
        let (plain, _) = setup(
            "wind-plain",
            &[("v.toml", "[wind]\nh = [0, 500]\nspeed = [2, 6]\n")],
            0.0,
        );
        assert!(get(&plain, "wind_from[1]").is_none(), "{plain:?}");
    }

    #[test]
    fn wind_points_below_the_pad_are_clipped_keeping_the_profile_above_it() {
        // Altitudes above sea level; the pad at 1250 m: two points below it.
        let asl = [
            (900.0, 2.0, 200.0),
            (1100.0, 6.0, 350.0),
            (1500.0, 10.0, 20.0),
            (2600.0, 14.0, 90.0),
        ];
        let mut text = String::from("altitude,speed,from_deg\n");
        for (h, s, d) in asl {
            text += &format!("{h},{s},{d}\n");
        }
        let f = loaded(
            "wind-clip",
            &[("v.toml", "[wind]\ncsv = \"w.csv\"\n"), ("w.csv", &text)],
        )
        .unwrap();
        let (s, notes) = wind_setup(&f, &fmu_vars(), 1250.0).unwrap();
        let flown = flown_wind(&s);
        assert_eq!(flown.len(), 3, "{flown:?}");
        assert_eq!(flown[0].0, 0.0);
        assert!(
            notes[0].contains("2 of 4 points lie below the pad (elevation 1250 m)"),
            "{notes:?}"
        );
        // Above the pad the flown profile is the file's, at every height.
        let file: Vec<(f64, f64, f64)> = asl.iter().map(|&(h, s, d)| (h - 1250.0, s, d)).collect();
        for h in [0.0, 1.0, 100.0, 250.0, 251.0, 800.0, 1350.0, 5000.0] {
            let (a, b) = (wind_at(&file, h), wind_at(&flown, h));
            assert!(
                (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12,
                "h {h}: {a:?} {b:?}"
            );
        }
        // Every point below: the profile's top wind, everywhere.
        let f = loaded(
            "wind-all-below",
            &[("v.toml", "[wind]\ncsv = \"w.csv\"\n"), ("w.csv", &text)],
        )
        .unwrap();
        let (s, _) = wind_setup(&f, &fmu_vars(), 3000.0).unwrap();
        assert_eq!(flown_wind(&s), [(0.0, 14.0, 90.0)]);
        // A point exactly at the pad is kept as it is.
        let (s, _) = wind_setup(&f, &fmu_vars(), 1100.0).unwrap();
        assert_eq!(
            flown_wind(&s)[0],
            (0.0, 6.0, 350.0f64.to_radians().to_degrees())
        );
    }

    #[test]
    fn bad_wind_sections_name_the_key_and_the_rule() {
        let with_csv = |csv: &str| {
            vec![
                ("v.toml", "[wind]\ncsv = \"w.csv\"\n".to_string()),
                ("w.csv", csv.to_string()),
            ]
        };
        let cases: Vec<(Vec<(&str, String)>, &str)> = vec![
            (
                vec![(
                    "v.toml",
                    "[wind]\nh = [0, 100]\nspeed = [1, 2]\nfrom_deg = [90]\n".into(),
                )],
                "[wind] from_deg has 1 values and h 2",
            ),
            (
                vec![(
                    "v.toml",
                    "[wind]\nh = [0, 100]\nspeed = [1, 2]\nfrom_deg = [90, 400]\n".into(),
                )],
                "[wind] from_deg = 400 at h = 100 must be within 0 <= from_deg <= 360",
            ),
            (
                vec![("v.toml", "[wind]\nh = [-10, 100]\nspeed = [1, 2]\n".into())],
                "[wind] h = -10 is below the pad",
            ),
            (
                vec![("v.toml", "[wind]\nspeed = [1, 2]\n".into())],
                "[wind] give h (m above the pad) and speed",
            ),
            (
                vec![(
                    "v.toml",
                    "[wind]\ncsv = \"w.csv\"\nh = [0]\nspeed = [1]\n".into(),
                )],
                "[wind] give csv, or h, speed and from_deg, not both",
            ),
            (
                vec![("v.toml", "[wind]\ncsv = \"none.csv\"\n".into())],
                "[wind] csv ",
            ),
            (
                with_csv("height,speed,from_deg\n0,1,2\n"),
                "w.csv: line 1: the header must be h,speed,from_deg",
            ),
            (with_csv("h,speed\n0,1\n"), "line 1: the header must be"),
            (
                with_csv("h,speed,from_deg\n0,1,90\n100,2\n"),
                "w.csv: line 3: expected three numbers h,speed,from_deg, found \"100,2\"",
            ),
            (
                with_csv("altitude,speed,from_deg\n1500,1,90\n1400,2,90\n"),
                "line 3: altitude = 1400 after 1500: the heights must increase",
            ),
            (
                with_csv("h,speed,from_deg\n0,1,-5\n"),
                "line 2: from_deg = -5 at h = 0 must be within 0 <= from_deg <= 360",
            ),
            (
                with_csv("h,speed,from_deg\n-5,1,5\n"),
                "h = -5 is below the pad",
            ),
            (with_csv("h,speed,from_deg\n"), "no points after the header"),
            (with_csv("# nothing\n"), "empty: expected the header"),
        ];
        for (k, (files, want)) in cases.iter().enumerate() {
            let files: Vec<(&str, &str)> = files.iter().map(|(n, t)| (*n, t.as_str())).collect();
            let e = loaded(&format!("wind-err{k}"), &files).unwrap_err();
            assert!(e.starts_with("vehicle file "), "{e}");
            assert!(e.contains(want), "{files:?}\n{e}");
        }
        // More points above the pad than the FMU's 16.
        let mut text = String::from("h,speed,from_deg\n");
        for k in 0..17 {
            text += &format!("{},{},{}\n", 100 * k, 5, 270);
        }
        let f = loaded(
            "wind-17",
            &[("v.toml", "[wind]\ncsv = \"w.csv\"\n"), ("w.csv", &text)],
        )
        .unwrap();
        let e = wind_setup(&f, &fmu_vars(), 0.0).unwrap_err();
        assert!(
            e.ends_with("[wind] has 17 points; the FMU's table holds 16"),
            "{e}"
        );
        // Directions need an FMU with wind_from.
        let f = loaded(
            "wind-old",
            &[("v.toml", "[wind]\nh = [0]\nspeed = [1]\nfrom_deg = [0]\n")],
        )
        .unwrap();
        let e = wind_setup(&f, &vars(), 0.0).unwrap_err();
        assert!(e.contains("[wind] needs the FMU variable wind_n"), "{e}");
    }
}
