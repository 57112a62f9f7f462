//! Thrust curves from files and what the CLI does with them: parsing a table (CSV) or a RASP
//! `.eng` motor file, the impulse, thinning a long curve to the FMU's table size, and the
//! least-squares Fourier fit of the paper's Fig. 5.

use std::path::Path;

use nalgebra::{DMatrix, DVector};

/// The header line of a RASP `.eng` motor.
#[derive(Clone, Debug, PartialEq)]
pub struct EngHeader {
    pub name: String,
    pub diameter_mm: f64,
    pub length_mm: f64,
    pub delays: String,
    pub prop_mass_kg: f64,
    pub total_mass_kg: f64,
    pub manufacturer: String,
}

/// A tabulated thrust curve: (t [s], F [N]) with increasing times.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// The motor's header when the curve came from a `.eng` file.
    pub eng: Option<EngHeader>,
}

/// Read a curve: a RASP motor if the file name ends in `.eng`, else a table.
pub fn load(path: &Path) -> Result<Curve, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let stem = path
        .file_stem()
        .map_or("curve".into(), |s| s.to_string_lossy().into_owned());
    let is_eng = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("eng"));
    let curve = if is_eng {
        parse_eng(&text)
    } else {
        parse_table(&text, &stem)
    };
    curve.map_err(|e| format!("{}: {e}", path.display()))
}

/// The numbers of a line split at commas, semicolons, tabs or spaces; None if any is not one.
fn numbers(line: &str) -> Option<Vec<f64>> {
    line.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .map(|s| s.parse::<f64>().ok())
        .collect()
}

/// A table: `t, F` per line (commas, semicolons or white space between them; further columns
/// ignored). Blank lines and `#` comments are skipped; lines before the first data line that
/// are not numbers are taken as a header.
pub fn parse_table(text: &str, name: &str) -> Result<Curve, String> {
    let mut points = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        match numbers(line) {
            Some(v) if v.len() >= 2 => points.push((v[0], v[1])),
            _ if points.is_empty() => continue, // a header
            _ => return Err(format!("line {}: expected `t, F`, found {raw:?}", k + 1)),
        }
    }
    check(&points)?;
    Ok(Curve {
        name: name.to_string(),
        points,
        eng: None,
    })
}

/// A RASP `.eng` motor: `;` comment lines, the header `name diameter_mm length_mm delays
/// prop_mass_kg total_mass_kg manufacturer`, then `time thrust` lines. Only the first motor
/// of the file is read. As in RASP, the curve starts from zero thrust at t = 0.
pub fn parse_eng(text: &str) -> Result<Curve, String> {
    let mut header: Option<EngHeader> = None;
    let mut points = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = raw.split(';').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if header.is_none() {
            header = Some(eng_header(line).map_err(|e| format!("line {}: {e}", k + 1))?);
            continue;
        }
        match numbers(line) {
            Some(v) if v.len() == 2 => points.push((v[0], v[1])),
            // The next motor's header: this one is complete. Anything else is an error,
            // never the end of the curve.
            None if !points.is_empty() && eng_header(line).is_ok() => break,
            _ => {
                return Err(format!(
                    "line {}: expected `time thrust`, found {raw:?}",
                    k + 1
                ))
            }
        }
    }
    let header = header.ok_or("no motor header line")?;
    if points.first().is_some_and(|p| p.0 > 0.0) {
        points.insert(0, (0.0, 0.0));
    }
    check(&points)?;
    Ok(Curve {
        name: header.name.clone(),
        points,
        eng: Some(header),
    })
}

fn eng_header(line: &str) -> Result<EngHeader, String> {
    let f: Vec<&str> = line.split_whitespace().collect();
    if f.len() < 7 {
        return Err(format!(
            "expected the header `name diameter_mm length_mm delays prop_mass_kg \
             total_mass_kg manufacturer`, found {line:?}"
        ));
    }
    let num = |i: usize, what: &str| {
        f[i].parse::<f64>().map_err(|_| {
            format!(
                "header field {} ({what}) is not a number: {:?}",
                i + 1,
                f[i]
            )
        })
    };
    Ok(EngHeader {
        name: f[0].to_string(),
        diameter_mm: num(1, "diameter_mm")?,
        length_mm: num(2, "length_mm")?,
        delays: f[3].to_string(),
        prop_mass_kg: num(4, "prop_mass_kg")?,
        total_mass_kg: num(5, "total_mass_kg")?,
        manufacturer: f[6..].join(" "),
    })
}

/// A curve the host can fly: at least two points, finite, t >= 0 non-decreasing, F >= 0,
/// and no more than two points at one time (a step; `flyable` turns it into what the FMU's
/// table, whose times increase, holds).
fn check(points: &[(f64, f64)]) -> Result<(), String> {
    if points.len() < 2 {
        return Err(format!(
            "a thrust curve needs at least 2 points, found {}",
            points.len()
        ));
    }
    for (k, &(t, f)) in points.iter().enumerate() {
        if !t.is_finite() || !f.is_finite() || t < 0.0 || f < 0.0 {
            return Err(format!(
                "point {}: ({t}, {f}) must be finite with t >= 0 and F >= 0",
                k + 1
            ));
        }
        if k > 0 && t < points[k - 1].0 {
            return Err(format!("point {}: time {t} s does not increase", k + 1));
        }
        if k > 1 && t == points[k - 2].0 {
            return Err(format!(
                "point {}: a third point at time {t} s (a step is two points at one time)",
                k + 1
            ));
        }
    }
    Ok(())
}

/// Width of the ramp that stands in for a step in the FMU's table, s.
pub const STEP_WIDTH: f64 = 1e-6;

/// The curve with every step (two points at one time t) flown as a ramp over
/// [t - STEP_WIDTH / 2, t + STEP_WIDTH / 2], which has the step's impulse; a step at the
/// curve's first time ramps over [t, t + STEP_WIDTH] instead. The times then increase.
pub fn flyable(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for (k, &(t, f)) in points.iter().enumerate() {
        let step = k > 0 && points[k - 1].0 == t;
        match out.last_mut() {
            Some(last) if step && k >= 2 => {
                last.0 = t - 0.5 * STEP_WIDTH;
                out.push((t + 0.5 * STEP_WIDTH, f));
            }
            Some(_) if step => out.push((t + STEP_WIDTH, f)),
            _ => out.push((t, f)),
        }
    }
    out
}

/// Total impulse of a linearly interpolated curve (trapezoids), N s.
pub fn impulse(points: &[(f64, f64)]) -> f64 {
    points
        .windows(2)
        .map(|w| 0.5 * (w[0].1 + w[1].1) * (w[1].0 - w[0].0))
        .sum()
}

/// Area of the triangle a, b, c: what removing b changes of the impulse.
fn triangle(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    0.5 * ((b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1)).abs()
}

/// Thin a curve to at most `max` of its own points (Visvalingam-Whyatt): repeatedly drop the
/// interior point whose removal changes the area under the curve least. The ends, the peak
/// and the corners survive; the impulse changes by the dropped triangles only.
pub fn thin(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    let mut kept = points.to_vec();
    let max = max.max(2);
    while kept.len() > max {
        let k = (1..kept.len() - 1)
            .min_by(|&i, &j| {
                let area = |k: usize| triangle(kept[k - 1], kept[k], kept[k + 1]);
                area(i).total_cmp(&area(j))
            })
            .expect("an interior point");
        kept.remove(k);
    }
    kept
}

/// A curve the FMU's table can hold: the curve itself if it has at most `max` points, else
/// `thin`'s knots with their values refitted by least squares to all the points (weighted by
/// their time spacing, as a continuous L2 fit). Keeping the original values would bias the
/// impulse: a chord lies below a concave arc of the curve and above a convex one.
pub fn fit_table(points: &[(f64, f64)], max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points.to_vec();
    }
    let knots: Vec<f64> = thin(points, max).iter().map(|p| p.0).collect();
    let n = points.len();
    // Trapezoid weights of the points; sqrt for the least-squares rows.
    let weight = |i: usize| {
        let left = if i > 0 {
            points[i].0 - points[i - 1].0
        } else {
            0.0
        };
        let right = if i + 1 < n {
            points[i + 1].0 - points[i].0
        } else {
            0.0
        };
        (0.5 * (left + right)).sqrt()
    };
    let mut design = DMatrix::zeros(n, knots.len());
    for (i, &(t, _)) in points.iter().enumerate() {
        let k = knots
            .partition_point(|&tk| tk < t)
            .clamp(1, knots.len() - 1);
        let u = (t - knots[k - 1]) / (knots[k] - knots[k - 1]);
        design[(i, k - 1)] = weight(i) * (1.0 - u);
        design[(i, k)] = weight(i) * u;
    }
    let y = DVector::from_iterator(n, (0..n).map(|i| weight(i) * points[i].1));
    let values = design
        .svd(true, true)
        .solve(&y, 1e-12)
        .expect("U and V were computed");
    knots
        .iter()
        .zip(values.iter())
        .map(|(&t, &f)| (t, f.max(0.0)))
        .collect()
}

/// Linear interpolation of a curve, zero outside it (as the FMU's table).
pub fn interpolate(points: &[(f64, f64)], t: f64) -> f64 {
    let (first, last) = (points[0], points[points.len() - 1]);
    if t < first.0 || t > last.0 {
        return 0.0;
    }
    let k = points
        .partition_point(|p| p.0 < t)
        .clamp(1, points.len() - 1);
    let (a, b) = (points[k - 1], points[k]);
    a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
}

// The Fourier fit (the paper's Fig. 5) ---------------------------------------------------------

/// A Fourier series as the command line or a vehicle file's `[motor]` gives it: what is not
/// given is the neutral curve (`simulate::series_flight` makes the series).
#[derive(Clone, Debug, Default)]
pub struct SeriesRequest {
    /// Constant term, N (default: the neutral thrust m_fuel g Isp / t_burn).
    pub a0: Option<f64>,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    /// Fundamental, rad/s (default 2 pi / t_burn).
    pub omega: Option<f64>,
    /// Burn window, s (default: the vehicle's).
    pub t_burn: Option<f64>,
}

/// F(t) = a0 + sum_i a_i cos(i omega t) + b_i sin(i omega t), as the FMU's Fourier model.
#[derive(Clone, Debug, PartialEq)]
pub struct FourierSeries {
    pub a0: f64,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub omega: f64,
}

impl FourierSeries {
    pub fn harmonics(&self) -> usize {
        self.a.len().max(self.b.len())
    }

    /// The largest coefficient magnitude, N.
    pub fn largest_coefficient(&self) -> f64 {
        self.a
            .iter()
            .chain(&self.b)
            .fold(self.a0.abs(), |m, c| m.max(c.abs()))
    }

    pub fn eval(&self, t: f64) -> f64 {
        let term = |c: &[f64], i: usize| c.get(i).copied().unwrap_or(0.0);
        (0..self.harmonics()).fold(self.a0, |f, i| {
            let x = (i + 1) as f64 * self.omega * t;
            f + term(&self.a, i) * x.cos() + term(&self.b, i) * x.sin()
        })
    }

    /// The FMU parameters of the series: (name, value) for a0, a[i], b[i] and omega.
    pub fn parameters(&self) -> Vec<(String, f64)> {
        let mut p = vec![
            ("a0".to_string(), self.a0),
            ("omega".to_string(), self.omega),
        ];
        p.extend(
            self.a
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("a[{}]", i + 1), *v)),
        );
        p.extend(
            self.b
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("b[{}]", i + 1), *v)),
        );
        p
    }
}

/// The result of a fit: the series and its RMS residual at the data points, N.
#[derive(Clone, Debug)]
pub struct Fit {
    pub series: FourierSeries,
    pub rms: f64,
}

/// Candidate frequencies scanned before the golden-section refinement.
const OMEGA_SCAN: usize = 600;

/// Least-squares fit of `harmonics` harmonics to the points, with omega free in
/// `omega_range` (equal ends: omega fixed) and every coefficient within +-`max_coefficient`.
///
/// Variable projection: for each omega the coefficients are a linear least-squares problem,
/// solved exactly; omega is then a 1-D search, a fine scan (the residual is multimodal in
/// omega) refined by golden section. The coefficient bound matters: as omega falls the basis
/// tends to polynomials, the residual keeps falling and the coefficients grow without bound,
/// cancelling each other. Omegas whose coefficients break the bound are rejected.
pub fn fit_fourier(
    points: &[(f64, f64)],
    harmonics: usize,
    omega_range: (f64, f64),
    max_coefficient: f64,
) -> Result<Fit, String> {
    let unknowns = 2 * harmonics + 2;
    if points.len() < unknowns {
        return Err(format!(
            "{harmonics} harmonics with omega free need at least {unknowns} points, the curve has {}",
            points.len()
        ));
    }
    let (lo, hi) = omega_range;
    if !(lo > 0.0 && hi >= lo && hi.is_finite()) {
        return Err(format!(
            "omega range [{lo}, {hi}] must satisfy 0 < lo <= hi"
        ));
    }
    // The RMS residual at omega, infinite where the coefficients break the bound.
    let cost = |w: f64| {
        let (series, rms) = linear_fit(points, harmonics, w);
        if series.largest_coefficient() <= max_coefficient {
            rms
        } else {
            f64::INFINITY
        }
    };
    let step = (hi - lo) / OMEGA_SCAN as f64;
    let scan: Vec<(f64, f64)> = if hi == lo {
        vec![(lo, cost(lo))]
    } else {
        (0..=OMEGA_SCAN)
            .map(|k| lo + step * k as f64)
            .map(|w| (w, cost(w)))
            .collect()
    };
    let (k, &(mut omega, mut best)) = scan
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .expect("a scan");
    if best.is_infinite() {
        return Err(format!(
            "no omega in [{lo}, {hi}] rad/s gives coefficients within +-{max_coefficient} N"
        ));
    }
    if scan.len() > 1 {
        let a = scan[k.saturating_sub(1)].0;
        let b = scan[(k + 1).min(scan.len() - 1)].0;
        let refined = golden_section(cost, a, b);
        if cost(refined) <= best {
            (omega, best) = (refined, cost(refined));
        }
    }
    let (series, rms) = linear_fit(points, harmonics, omega);
    debug_assert_eq!(rms, best);
    Ok(Fit { series, rms })
}

/// The best coefficients for a fixed omega, and their RMS residual.
fn linear_fit(points: &[(f64, f64)], harmonics: usize, omega: f64) -> (FourierSeries, f64) {
    let n = harmonics;
    let design = DMatrix::from_fn(points.len(), 2 * n + 1, |r, c| {
        let t = points[r].0;
        match c {
            0 => 1.0,
            c if c <= n => (c as f64 * omega * t).cos(),
            c => ((c - n) as f64 * omega * t).sin(),
        }
    });
    let y = DVector::from_iterator(points.len(), points.iter().map(|p| p.1));
    let svd = design.clone().svd(true, true);
    let tol = 1e-13 * svd.singular_values.max();
    let x = svd.solve(&y, tol).expect("U and V were computed");
    let residual = &design * &x - &y;
    let rms = (residual.norm_squared() / points.len() as f64).sqrt();
    let series = FourierSeries {
        a0: x[0],
        a: (1..=n).map(|i| x[i]).collect(),
        b: (1..=n).map(|i| x[n + i]).collect(),
        omega,
    };
    (series, rms)
}

/// The minimizer of a unimodal f on [a, b].
fn golden_section(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    while b - a > 1e-13 * b.abs() {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - r * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const MOTOR: &str = "\
; A made-up motor for the parser
; with two comment lines
X100 75 500 0-5-10 1.200 2.500 Acme Rocketry
0.05 900.0
0.50 1100.0 ; a trailing comment
2.00 1000.0

2.50 0.0
;
Y200 75 500 P 1.0 2.0 Other
0.1 10.0
";

    #[test]
    fn eng_parser_reads_header_and_points() {
        let c = parse_eng(MOTOR).unwrap();
        let h = c.eng.as_ref().unwrap();
        assert_eq!(c.name, "X100");
        assert_eq!((h.diameter_mm, h.length_mm), (75.0, 500.0));
        assert_eq!(h.delays, "0-5-10");
        assert_eq!((h.prop_mass_kg, h.total_mass_kg), (1.2, 2.5));
        assert_eq!(h.manufacturer, "Acme Rocketry");
        // The implicit start at (0, 0), then the first motor's points only.
        assert_eq!(
            c.points,
            vec![
                (0.0, 0.0),
                (0.05, 900.0),
                (0.5, 1100.0),
                (2.0, 1000.0),
                (2.5, 0.0)
            ]
        );
    }

    #[test]
    fn eng_parser_rejects_a_bad_header_and_decreasing_times() {
        assert!(parse_eng("X100 75 500\n0.1 10\n")
            .unwrap_err()
            .contains("header"));
        let e = parse_eng("X 1 2 P 1 2 M\n0.5 10\n0.4 5\n").unwrap_err();
        assert!(e.contains("does not increase"), "{e}");
    }

    #[test]
    fn eng_parser_refuses_a_garbage_line_instead_of_stopping_there() {
        let e = parse_eng("X 1 2 P 1 2 M\n0.5 10\n0.7 abc\n1.0 0\n").unwrap_err();
        assert!(e.starts_with("line 3: expected `time thrust`"), "{e}");
        let e = parse_eng("X 1 2 P 1 2 M\n0.5 10\n0.7 5 3\n").unwrap_err();
        assert!(e.starts_with("line 3:"), "{e}");
    }

    #[test]
    fn a_step_is_two_points_at_one_time_flown_as_a_ramp_of_the_same_impulse() {
        let c = parse_table("0,100\n1,100\n1,20\n3,20\n3,0\n", "x").unwrap();
        let flown = flyable(&c.points);
        let h = 0.5 * STEP_WIDTH;
        assert_eq!(
            flown,
            vec![
                (0.0, 100.0),
                (1.0 - h, 100.0),
                (1.0 + h, 20.0),
                (3.0 - h, 20.0),
                (3.0 + h, 0.0)
            ]
        );
        assert!(flown.windows(2).all(|w| w[1].0 > w[0].0));
        let exact = 100.0 + 2.0 * 20.0;
        assert!((impulse(&c.points) - exact).abs() < 1e-12);
        assert!((impulse(&flown) - exact).abs() < 1e-9);
        // A step at the start ramps forward; three points at one time are refused.
        assert_eq!(
            flyable(&[(0.0, 0.0), (0.0, 5.0), (1.0, 5.0)])[1],
            (STEP_WIDTH, 5.0)
        );
        let e = parse_table("0,1\n1,2\n1,3\n1,4\n", "x").unwrap_err();
        assert!(e.contains("a third point at time 1 s"), "{e}");
    }

    #[test]
    fn table_parser_takes_an_optional_header() {
        let c = parse_table("t_s,F_N\n0,10\n1, 20 # peak\n\n2\t0\n", "x").unwrap();
        assert_eq!(c.points, vec![(0.0, 10.0), (1.0, 20.0), (2.0, 0.0)]);
        let c = parse_table("0 10\n1 20\n", "x").unwrap();
        assert_eq!(c.points.len(), 2);
        assert!(parse_table("0,1\nx,y\n", "x").is_err());
    }

    #[test]
    fn thinning_keeps_ends_and_corners() {
        // A trapezoid sampled densely: its four corners carry the whole shape.
        let pts: Vec<(f64, f64)> = (0..=300)
            .map(|k| {
                let t = k as f64 / 100.0;
                (t, 100.0 * t.min(1.0).min(3.0 - t).max(0.0))
            })
            .collect();
        let thin = thin(&pts, 4);
        assert_eq!(
            thin,
            vec![(0.0, 0.0), (1.0, 100.0), (2.0, 100.0), (3.0, 0.0)]
        );
        assert!((impulse(&thin) - impulse(&pts)).abs() < 1e-9);
    }

    #[test]
    fn refitted_table_keeps_the_impulse_of_a_smooth_curve() {
        // A concave arc: chords between kept points lose area, refitted knots do not.
        let pts: Vec<(f64, f64)> = (0..=1000)
            .map(|k| {
                let t = 6.0 * k as f64 / 1000.0;
                (t, 1000.0 + 3000.0 * (std::f64::consts::PI * t / 6.0).sin())
            })
            .collect();
        let exact = impulse(&pts);
        let kept = thin(&pts, 16);
        let fitted = fit_table(&pts, 16);
        assert_eq!(fitted.len(), 16);
        let (e_kept, e_fit) = (
            (impulse(&kept) - exact).abs(),
            (impulse(&fitted) - exact).abs(),
        );
        assert!(e_fit < 0.05 * e_kept, "kept {e_kept}, fitted {e_fit}");
        assert_eq!(fit_table(&pts[..10], 16), pts[..10].to_vec());
    }

    #[test]
    fn interpolation_is_the_fmu_table() {
        let pts = [(1.0, 10.0), (2.0, 30.0), (4.0, 10.0)];
        assert_eq!(interpolate(&pts, 0.5), 0.0);
        assert_eq!(interpolate(&pts, 1.0), 10.0);
        assert_eq!(interpolate(&pts, 1.5), 20.0);
        assert_eq!(interpolate(&pts, 3.0), 20.0);
        assert_eq!(interpolate(&pts, 4.5), 0.0);
    }

    #[test]
    fn fit_recovers_known_coefficients_and_omega() {
        let truth = FourierSeries {
            a0: 3000.0,
            a: vec![400.0, -250.0, 120.0, 60.0, -30.0, 20.0, 10.0],
            b: vec![-800.0, 300.0, 90.0, -70.0, 40.0, -15.0, 5.0],
            omega: 0.93,
        };
        let t_end = 6.16;
        let pts: Vec<(f64, f64)> = (0..=150)
            .map(|k| {
                let t = t_end * k as f64 / 150.0;
                (t, truth.eval(t))
            })
            .collect();
        let fit = fit_fourier(&pts, 7, (PI / t_end, 4.0 * PI / t_end), 1e5).unwrap();
        let s = &fit.series;
        assert!((s.omega - truth.omega).abs() < 1e-8, "omega {}", s.omega);
        assert!((s.a0 - truth.a0).abs() < 1e-4, "a0 {}", s.a0);
        for i in 0..7 {
            assert!(
                (s.a[i] - truth.a[i]).abs() < 1e-4,
                "a[{}] {}",
                i + 1,
                s.a[i]
            );
            assert!(
                (s.b[i] - truth.b[i]).abs() < 1e-4,
                "b[{}] {}",
                i + 1,
                s.b[i]
            );
        }
        assert!(fit.rms < 1e-6, "rms {}", fit.rms);
    }

    #[test]
    fn fit_keeps_the_coefficients_bounded() {
        // A trapezoid: the residual falls toward low omega while the coefficients grow.
        let pts: Vec<(f64, f64)> = (0..=200)
            .map(|k| {
                let t = 6.0 * k as f64 / 200.0;
                (t, 3000.0 * (t / 0.2).min(1.0).min((6.0 - t) / 0.5))
            })
            .collect();
        let range = (PI / 6.0, 4.0 * PI / 6.0);
        let free = fit_fourier(&pts, 7, range, f64::INFINITY).unwrap();
        let bounded = fit_fourier(&pts, 7, range, 1e5).unwrap();
        assert!(free.series.largest_coefficient() > 1e5);
        assert!(bounded.series.largest_coefficient() <= 1e5);
        assert!(bounded.rms >= free.rms && bounded.series.omega > free.series.omega);
    }

    #[test]
    fn fit_with_fixed_omega_is_linear_least_squares() {
        // A constant curve: a0 is its value, everything else zero.
        let pts: Vec<(f64, f64)> = (0..40).map(|k| (k as f64 * 0.1, 500.0)).collect();
        let fit = fit_fourier(&pts, 3, (1.0, 1.0), f64::INFINITY).unwrap();
        assert!((fit.series.a0 - 500.0).abs() < 1e-9);
        assert!(fit
            .series
            .a
            .iter()
            .chain(&fit.series.b)
            .all(|c| c.abs() < 1e-9));
        assert_eq!(fit.series.omega, 1.0);
    }
}
