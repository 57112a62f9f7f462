//! The three ways to pose "most apogee for the fuel": the paper's Fourier series over the
//! fixed burn window, a free thrust table over a longer window (Goddard's problem), and a
//! boost-sustain motor. Each maps scaled design variables z to FMU parameters and states its
//! linear constraints; the SQP does the rest.

use crate::curves::{self, flyable, Fit, FourierSeries, STEP_WIDTH};
use crate::random::Rng;
use crate::sqp::Constraints;
use crate::variables::{Value, Variables};

/// The vehicle data the host needs: lift-off mass, propellant, specific impulse, gravity,
/// the specific impulse's standard gravity and burn window. The FMU's start values of `m0`,
/// `m_fuel`, `Isp`, `g`, `g0`, `t_burn` give the paper's vehicle (Table 1):
/// `Vehicle::from_defaults`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    pub m0: f64,
    pub m_fuel: f64,
    pub isp: f64,
    /// Gravity of the flight, m/s2 (the weight).
    pub g: f64,
    /// Standard gravity of the specific impulse, m/s2: exhaust velocity g0 Isp.
    pub g0: f64,
    pub t_burn: f64,
}

impl Vehicle {
    /// The paper's Table 1: a fixture for unit tests without an FMU at hand. The host
    /// reads the vehicle from the FMU (`from_defaults`).
    #[cfg(test)]
    pub const PAPER: Vehicle = Vehicle {
        m0: 34.68,
        m_fuel: 10.84,
        isp: 196.5,
        g: 9.81,
        g0: 9.81,
        t_burn: 6.16,
    };

    /// The vehicle of the FMU's start values.
    pub fn from_defaults(variables: &Variables) -> Result<Self, String> {
        let start = |name| variables.start_real(name);
        Ok(Self {
            m0: start("m0")?,
            m_fuel: start("m_fuel")?,
            isp: start("Isp")?,
            g: start("g")?,
            // An FMU built before `g0` was its own parameter used `g` for it.
            g0: start("g0").or_else(|_| start("g"))?,
            t_burn: start("t_burn")?,
        })
    }

    /// Total impulse of the propellant, N s.
    pub fn impulse(&self) -> f64 {
        self.m_fuel * self.g0 * self.isp
    }

    /// The constant thrust that burns the propellant in t_burn, N.
    pub fn neutral_thrust(&self) -> f64 {
        self.impulse() / self.t_burn
    }
}

/// Keep the commanded thrust this far above zero at the constraint points, N, so that the
/// curve between them (and the QP's tolerance) stays above -1e-6 N.
pub const THRUST_MARGIN: f64 = 1e-3;
/// The paper's coefficient bounds, N.
pub const COEFFICIENT_BOUND: f64 = 1e5;

pub trait Formulation: Sync {
    fn name(&self) -> &'static str;
    /// Fixed FMU parameters of every flight (thrust model, table layout, ...).
    fn setup(&self) -> Vec<(String, Value)>;
    /// The Real parameters set per candidate.
    fn parameter_names(&self) -> Vec<String>;
    fn parameters(&self, z: &[f64]) -> Vec<f64>;
    /// d parameters / d z, one row per parameter (`parameter_names`' order), one column per
    /// variable, where the parameters are linear in z on the feasible set: with the FMU's
    /// gradients of h_max with respect to those parameters, the chain rule gives the
    /// objective's exact gradient. Err says why not (the optimizer then takes central
    /// differences).
    fn jacobian(&self) -> Result<Vec<Vec<f64>>, String>;
    fn constraints(&self, z: &[f64]) -> Constraints;
    /// Commanded thrust at t, N.
    fn thrust(&self, z: &[f64], t: f64) -> f64;
    /// The time span over which the thrust may be nonzero, s.
    fn window(&self, z: &[f64]) -> f64;
    /// (t, F) at `points` (>= 2) times evenly spaced over the window, both ends included.
    fn sampled(&self, z: &[f64], points: usize) -> Vec<(f64, f64)> {
        let w = self.window(z);
        (0..points)
            .map(|k| {
                let t = w * k as f64 / (points - 1) as f64;
                (t, self.thrust(z, t))
            })
            .collect()
    }
    /// Starting points for the global stage (before projection onto the constraints).
    fn starts(&self, count: usize, seed: u64) -> Vec<Vec<f64>>;
    /// The neutral curve in this formulation's variables, if it can express it.
    fn neutral(&self) -> Vec<f64>;
    /// The curve's exact breakpoints (t, F), linear in between and zero after the last; a
    /// step is two points at one time. Flown as a table (steps as `curves::flyable` ramps)
    /// it is the curve this formulation flies.
    fn breakpoints(&self, z: &[f64]) -> Vec<(f64, f64)>;
}

/// The n x n diagonal matrix of `scale`.
fn diagonal(n: usize, scale: f64) -> Vec<Vec<f64>> {
    (0..n)
        .map(|i| (0..n).map(|j| if i == j { scale } else { 0.0 }).collect())
        .collect()
}

/// Points of the grid that represents a Fourier curve as breakpoints.
pub const FOURIER_BREAKPOINTS: usize = 1001;

// The paper's Fourier series -------------------------------------------------------------------

/// (cos k x, sin k x) for k = 1..=n by the angle-addition recurrence from one `sin_cos`: the
/// optimizer evaluates the series at a few thousand times per SQP iteration (the grid of
/// thrust constraints and the search for the curve's extremes), and with two libm calls per
/// harmonic these were 15 % of `apogee optimize`'s time (perf, paper case). The recurrence's
/// rounding grows with k: within 1.4e-14 of libm's values for 12 harmonics over 12 periods
/// (the test below).
fn harmonics(x: f64, n: usize) -> impl Iterator<Item = (f64, f64)> {
    let (s1, c1) = x.sin_cos();
    std::iter::successors(Some((c1, s1)), move |&(c, s)| {
        Some((c * c1 - s * s1, s * c1 + c * s1))
    })
    .take(n)
}

/// F(t) = a0 + sum a_i cos(i w t) + b_i sin(i w t) on [0, t_burn]; z = (a0, a_1..a_n,
/// b_1..b_n) / F_neutral.
pub struct Fourier {
    pub vehicle: Vehicle,
    pub harmonics: usize,
    pub omega: f64,
    /// Upper thrust bound, N (None: only the coefficient bounds).
    pub peak: Option<f64>,
    /// Constraint grid points over the burn.
    pub grid: usize,
}

impl Fourier {
    pub fn new(vehicle: Vehicle, harmonics: usize, half_period: bool, peak: Option<f64>) -> Self {
        let period = if half_period { 2.0 } else { 1.0 } * vehicle.t_burn;
        Self {
            vehicle,
            harmonics,
            omega: 2.0 * std::f64::consts::PI / period,
            peak,
            grid: 20 * harmonics.max(1) + 1,
        }
    }

    fn scale(&self) -> f64 {
        self.vehicle.neutral_thrust()
    }

    /// The least-squares fit of a tabulated curve at this formulation's omega (the paper's
    /// Fig. 5 step) in the scaled variables, with the fit.
    pub fn fit(&self, points: &[(f64, f64)]) -> Result<(Vec<f64>, Fit), String> {
        let (n, w) = (self.harmonics, self.omega);
        let fit = curves::fit_fourier(points, n, (w, w), f64::INFINITY)?;
        Ok((self.variables_of(&fit.series), fit))
    }

    /// A series (at this formulation's omega) in the scaled variables: its first
    /// `harmonics` harmonics, those it lacks zero.
    pub fn variables_of(&self, series: &FourierSeries) -> Vec<f64> {
        let (n, s) = (self.harmonics, self.scale());
        let coefficient = |c: &[f64], i: usize| c.get(i).copied().unwrap_or(0.0) / s;
        let mut z = vec![series.a0 / s];
        z.extend((0..n).map(|i| coefficient(&series.a, i)));
        z.extend((0..n).map(|i| coefficient(&series.b, i)));
        z
    }

    /// d F / d z at time t: the basis functions times the scale.
    fn basis(&self, t: f64) -> Vec<f64> {
        let n = self.harmonics;
        let s = self.scale();
        let mut row = vec![s; 2 * n + 1];
        for (i, (c, sn)) in harmonics(self.omega * t, n).enumerate() {
            row[1 + i] = s * c;
            row[n + 1 + i] = s * sn;
        }
        row
    }

    /// F(z) at the times t_burn j / k, j = 0..=k: the series as the complex polynomial
    /// sum (a_i - i b_i) w^i in w = e^(i omega t), by Horner's rule (stable on the unit
    /// circle) for four times at once (a chain of n dependent products each, which would
    /// otherwise wait on one another), each w four rotations on from the one before and
    /// afresh from `sin_cos` every 32 times, so that the rotations' rounding cannot build
    /// up. A scan of a few thousand times then costs n complex products per time, where
    /// `thrust` costs a libm call and the harmonics' recurrence.
    fn on_grid(&self, z: &[f64], k: usize) -> Vec<f64> {
        const LANES: usize = 4;
        let (n, s) = (self.harmonics, self.scale());
        if n == 0 {
            return vec![s * z[0]; k + 1];
        }
        let step = self.omega * self.vehicle.t_burn / k as f64;
        let times = |(a, b): (f64, f64), (c, d): (f64, f64)| (a * c - b * d, a * d + b * c);
        // e^(i l step), l = 0..=LANES.
        let powers: [(f64, f64); LANES + 1] = std::array::from_fn(|l| {
            let (sn, c) = (step * l as f64).sin_cos();
            (c, sn)
        });
        let mut w = [(1.0, 0.0); LANES];
        let mut out = Vec::with_capacity(k + 1);
        for j0 in (0..=k).step_by(LANES) {
            if j0 % 32 == 0 {
                let (sn, c) = (step * j0 as f64).sin_cos();
                for (w, p) in w.iter_mut().zip(&powers) {
                    *w = times((c, sn), *p);
                }
            } else {
                for w in w.iter_mut() {
                    *w = times(*w, powers[LANES]);
                }
            }
            let mut re = [z[n]; LANES];
            let mut im = [-z[2 * n]; LANES];
            for i in (1..n).rev() {
                for l in 0..LANES {
                    let (c, sn) = w[l];
                    (re[l], im[l]) = (
                        re[l] * c - im[l] * sn + z[i],
                        re[l] * sn + im[l] * c - z[n + i],
                    );
                }
            }
            for l in 0..LANES.min(k + 1 - j0) {
                let (c, sn) = w[l];
                out.push(s * (z[0] + re[l] * c - im[l] * sn));
            }
        }
        out
    }

    /// dF/dt and d2F/dt2 at t.
    fn slope_and_curvature(&self, z: &[f64], t: f64) -> (f64, f64) {
        let (n, w) = (self.harmonics, self.omega);
        let (mut d1, mut d2) = (0.0, 0.0);
        for (i, (c, sn)) in harmonics(w * t, n).enumerate() {
            let kw = (i + 1) as f64 * w;
            let (a, b) = (z[1 + i], z[n + 1 + i]);
            d1 += kw * (b * c - a * sn);
            d2 -= kw * kw * (a * c + b * sn);
        }
        let s = self.scale();
        (s * d1, s * d2)
    }

    /// Times of the local extremes of F(z) on [0, t_burn]: located on a scan of 20 points
    /// per constraint grid point, then the root of dF/dt between the scan's neighbours by
    /// Newton's method kept inside that bracket (bisection where a step would leave it). A
    /// plateau (equal values on the scan) is no extreme.
    fn extremes(&self, z: &[f64]) -> Vec<f64> {
        let tb = self.vehicle.t_burn;
        let k = 20 * self.grid;
        let f = self.on_grid(z, k);
        let time = |j: usize| tb * j as f64 / k as f64;
        let mut out = vec![];
        for j in 1..k {
            let (l, m, r) = (f[j - 1], f[j], f[j + 1]);
            let is_min = m <= l && m <= r && (m < l || m < r);
            let is_max = m >= l && m >= r && (m > l || m > r);
            if !(is_min || is_max) {
                continue;
            }
            out.push(self.stationary_point(z, time(j - 1), time(j + 1), time(j)));
        }
        out
    }

    /// The root of dF/dt in [a, b] (dF/dt of opposite signs at the ends), from `guess`; the
    /// guess itself if dF/dt does not change sign there.
    fn stationary_point(&self, z: &[f64], mut a: f64, mut b: f64, guess: f64) -> f64 {
        let slope = |t: f64| self.slope_and_curvature(z, t).0;
        let (da, db) = (slope(a), slope(b));
        if da == 0.0 {
            return a;
        }
        if db == 0.0 {
            return b;
        }
        if (da < 0.0) == (db < 0.0) {
            return guess;
        }
        let mut t = guess;
        for _ in 0..50 {
            let (d1, d2) = self.slope_and_curvature(z, t);
            if d1 == 0.0 {
                return t;
            }
            // Keep the sign change inside [a, b].
            if (d1 < 0.0) == (da < 0.0) {
                a = t;
            } else {
                b = t;
            }
            let newton = t - d1 / d2;
            let next = if d2 != 0.0 && newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
            let moved = (next - t).abs();
            t = next;
            if moved <= 1e-15 * (1.0 + t.abs()) || b - a <= 1e-15 * (1.0 + t.abs()) {
                break;
            }
        }
        t
    }
}

impl Formulation for Fourier {
    fn name(&self) -> &'static str {
        "fourier"
    }

    fn setup(&self) -> Vec<(String, Value)> {
        vec![
            ("thrust_model".into(), Value::item("fourier")),
            ("omega".into(), self.omega.into()),
            ("t_burn".into(), self.vehicle.t_burn.into()),
        ]
    }

    fn parameter_names(&self) -> Vec<String> {
        let n = self.harmonics;
        let mut names = vec!["a0".to_string()];
        names.extend((1..=n).map(|i| format!("a[{i}]")));
        names.extend((1..=n).map(|i| format!("b[{i}]")));
        names
    }

    fn parameters(&self, z: &[f64]) -> Vec<f64> {
        z.iter().map(|z| z * self.scale()).collect()
    }

    /// The coefficients are z times the neutral thrust.
    fn jacobian(&self) -> Result<Vec<Vec<f64>>, String> {
        Ok(diagonal(2 * self.harmonics + 1, self.scale()))
    }

    fn constraints(&self, z: &[f64]) -> Constraints {
        let n = self.harmonics;
        let (tb, w, s) = (self.vehicle.t_burn, self.omega, self.scale());
        // Fuel: the integral of F over [0, t_burn] is the total impulse (exact, linear).
        let mut fuel = vec![s * tb; 2 * n + 1];
        for i in 1..=n {
            let iw = i as f64 * w;
            fuel[i] = s * (iw * tb).sin() / iw;
            fuel[n + i] = s * (1.0 - (iw * tb).cos()) / iw;
        }
        let times = (0..self.grid).map(|k| tb * k as f64 / (self.grid - 1) as f64);
        let rows = times.chain(self.extremes(z)).map(|t| self.basis(t));
        let mut ineq = Vec::with_capacity(2 * (self.grid + 24));
        for row in rows {
            if let Some(peak) = self.peak {
                ineq.push((row.iter().map(|x| -x).collect(), -(peak - THRUST_MARGIN)));
            }
            ineq.push((row, THRUST_MARGIN));
        }
        let bound = COEFFICIENT_BOUND / s;
        Constraints {
            ineq,
            eq: vec![(fuel, self.vehicle.impulse())],
            lower: vec![-bound; 2 * n + 1],
            upper: vec![bound; 2 * n + 1],
        }
    }

    fn thrust(&self, z: &[f64], t: f64) -> f64 {
        let n = self.harmonics;
        let series = harmonics(self.omega * t, n)
            .enumerate()
            .fold(z[0], |f, (i, (c, sn))| f + z[1 + i] * c + z[n + 1 + i] * sn);
        self.scale() * series
    }

    fn window(&self, _z: &[f64]) -> f64 {
        self.vehicle.t_burn
    }

    /// By Horner's rule on the grid (`on_grid`), not a libm call per time.
    fn sampled(&self, z: &[f64], points: usize) -> Vec<(f64, f64)> {
        let tb = self.vehicle.t_burn;
        let k = points - 1;
        self.on_grid(z, k)
            .into_iter()
            .enumerate()
            .map(|(j, f)| (tb * j as f64 / k as f64, f))
            .collect()
    }

    fn starts(&self, count: usize, seed: u64) -> Vec<Vec<f64>> {
        let n = self.harmonics;
        let mut rng = Rng::new(seed);
        (0..count)
            .map(|_| {
                let mut z = self.neutral();
                for i in 1..=n {
                    let amp = 0.8 / i as f64;
                    z[i] = rng.uniform(-amp, amp);
                    z[n + i] = rng.uniform(-amp, amp);
                }
                z
            })
            .collect()
    }

    fn neutral(&self) -> Vec<f64> {
        let mut z = vec![0.0; 2 * self.harmonics + 1];
        z[0] = 1.0;
        z
    }

    /// A fine grid over the burn window, both ends exact: a series has no breakpoints.
    fn breakpoints(&self, z: &[f64]) -> Vec<(f64, f64)> {
        let (tb, n) = (self.vehicle.t_burn, FOURIER_BREAKPOINTS - 1);
        (0..=n)
            .map(|k| {
                let t = if k == n { tb } else { tb * k as f64 / n as f64 };
                (t, self.thrust(z, t))
            })
            .collect()
    }
}

/// The FMU set-up of a thrust table of `points` points: the thrust model and the length.
pub fn table_model(points: usize) -> Vec<(String, Value)> {
    vec![
        ("thrust_model".into(), Value::item("table")),
        ("table_n".into(), Value::Integer(points as i32)),
    ]
}

// Free thrust table (Goddard) --------------------------------------------------------------------

/// Thrust at K equally spaced nodes over a window longer than t_burn, linear in between:
/// burn timing is free. z_k = F_k / F_neutral.
pub struct FreeTable {
    pub vehicle: Vehicle,
    pub nodes: usize,
    pub window: f64,
    pub peak: f64,
}

impl FreeTable {
    fn times(&self) -> Vec<f64> {
        (0..self.nodes)
            .map(|k| self.window * k as f64 / (self.nodes - 1) as f64)
            .collect()
    }
}

impl Formulation for FreeTable {
    fn name(&self) -> &'static str {
        "free"
    }

    fn setup(&self) -> Vec<(String, Value)> {
        let mut s = table_model(self.nodes);
        s.push(("t_burn".into(), self.window.into()));
        for (k, t) in self.times().iter().enumerate() {
            s.push((format!("table_t[{}]", k + 1), (*t).into()));
        }
        s
    }

    fn parameter_names(&self) -> Vec<String> {
        (1..=self.nodes).map(|k| format!("table_F[{k}]")).collect()
    }

    fn parameters(&self, z: &[f64]) -> Vec<f64> {
        let s = self.vehicle.neutral_thrust();
        z.iter().map(|z| (z * s).max(0.0)).collect()
    }

    /// The node thrusts are z times the neutral thrust: the clamp at zero is inactive on
    /// the feasible set (z >= 0), and its derivative from that side is the scale. (Central
    /// differences at a node on its bound see half of it.)
    fn jacobian(&self) -> Result<Vec<Vec<f64>>, String> {
        Ok(diagonal(self.nodes, self.vehicle.neutral_thrust()))
    }

    fn constraints(&self, _z: &[f64]) -> Constraints {
        let s = self.vehicle.neutral_thrust();
        let dt = self.window / (self.nodes - 1) as f64;
        // Trapezoid weights: exact for the piecewise-linear thrust.
        let mut fuel = vec![s * dt; self.nodes];
        fuel[0] *= 0.5;
        fuel[self.nodes - 1] *= 0.5;
        Constraints {
            ineq: vec![],
            eq: vec![(fuel, self.vehicle.impulse())],
            lower: vec![0.0; self.nodes],
            upper: vec![self.peak / s; self.nodes],
        }
    }

    fn thrust(&self, z: &[f64], t: f64) -> f64 {
        let s = self.vehicle.neutral_thrust();
        let x = t / self.window * (self.nodes - 1) as f64;
        if !(0.0..=(self.nodes - 1) as f64).contains(&x) {
            return 0.0;
        }
        let k = (x.floor() as usize).min(self.nodes - 2);
        let w = x - k as f64;
        s * (z[k] * (1.0 - w) + z[k + 1] * w)
    }

    fn window(&self, _z: &[f64]) -> f64 {
        self.window
    }

    fn starts(&self, count: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut rng = Rng::new(seed);
        let top = self.peak / self.vehicle.neutral_thrust();
        (0..count)
            .map(|_| {
                // A random boost level and length, then a random sustain level.
                let (boost, tb) = (
                    rng.uniform(0.5, 1.0) * top,
                    rng.uniform(0.05, 0.3) * self.window,
                );
                let sustain = rng.uniform(0.02, 0.3);
                self.times()
                    .iter()
                    .map(|&t| if t <= tb { boost } else { sustain })
                    .collect()
            })
            .collect()
    }

    fn neutral(&self) -> Vec<f64> {
        self.times()
            .iter()
            .map(|&t| if t <= self.vehicle.t_burn { 1.0 } else { 0.0 })
            .collect()
    }

    /// The nodes, with the thrust flown at each.
    fn breakpoints(&self, z: &[f64]) -> Vec<(f64, f64)> {
        self.times().into_iter().zip(self.parameters(z)).collect()
    }
}

// Boost-sustain motor ----------------------------------------------------------------------------

/// A two-level motor: boost thrust F_b, then sustain thrust F_s, with the propellant split
/// f : (1 - f) between them. z = (F_b / F_n, F_s / F_n, f); the fuel equality holds by
/// construction. Flown as the 5-point table of its breakpoints (0, F_b), (t1, F_b),
/// (t1, F_s), (t2, F_s), (t2, 0) with both steps as ramps of the steps' impulse
/// (`curves::flyable`).
pub struct DualThrust {
    pub vehicle: Vehicle,
    pub peak: f64,
}

impl DualThrust {
    /// (boost end, sustain end) times for z.
    pub fn timing(&self, z: &[f64]) -> (f64, f64) {
        let s = self.vehicle.neutral_thrust();
        let (fb, fs, f) = (z[0] * s, z[1] * s, z[2]);
        let total = self.vehicle.impulse();
        let t_boost = f * total / fb;
        (t_boost, t_boost + (1.0 - f) * total / fs)
    }

    /// The table flown: the breakpoints with their steps as ramps.
    fn flown(&self, z: &[f64]) -> Vec<(f64, f64)> {
        flyable(&self.breakpoints(z))
    }
}

/// Points of the dual-thrust table.
const DUAL_POINTS: usize = 5;

impl Formulation for DualThrust {
    fn name(&self) -> &'static str {
        "dual-thrust"
    }

    fn setup(&self) -> Vec<(String, Value)> {
        // A valid table to initialize with; every flight then sets its own (t_burn too).
        let (names, values) = (self.parameter_names(), self.parameters(&self.neutral()));
        let mut s = table_model(DUAL_POINTS);
        s.extend(names.into_iter().zip(values.into_iter().map(Value::Real)));
        s
    }

    fn parameter_names(&self) -> Vec<String> {
        let mut n: Vec<String> = (1..=DUAL_POINTS).map(|k| format!("table_t[{k}]")).collect();
        n.extend((1..=DUAL_POINTS).map(|k| format!("table_F[{k}]")));
        n.push("t_burn".into());
        n
    }

    /// None: z moves the table's times (`table_t`, and `t_burn`) nonlinearly, through the
    /// boost and sustain durations, and the FMU gives no gradient with respect to times.
    fn jacobian(&self) -> Result<Vec<Vec<f64>>, String> {
        Err(
            "the dual-thrust formulation moves the table's times (table_t, t_burn), \
             nonlinearly in z, and the FMU has no gradient with respect to them"
                .into(),
        )
    }

    fn parameters(&self, z: &[f64]) -> Vec<f64> {
        let table = self.flown(z);
        let mut p: Vec<f64> = table.iter().map(|p| p.0).collect();
        p.extend(table.iter().map(|p| p.1));
        p.push(self.timing(z).1 + 1.0);
        p
    }

    fn constraints(&self, _z: &[f64]) -> Constraints {
        let top = self.peak / self.vehicle.neutral_thrust();
        Constraints {
            ineq: vec![],
            eq: vec![],
            lower: vec![0.1, 0.02, 0.01],
            upper: vec![top, top, 0.99],
        }
    }

    fn thrust(&self, z: &[f64], t: f64) -> f64 {
        curves::interpolate(&self.flown(z), t)
    }

    fn window(&self, z: &[f64]) -> f64 {
        self.timing(z).1 + 0.5 * STEP_WIDTH
    }

    fn starts(&self, count: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut rng = Rng::new(seed);
        let top = self.peak / self.vehicle.neutral_thrust();
        (0..count)
            .map(|_| {
                vec![
                    rng.uniform(0.5, 1.0) * top,
                    rng.uniform(0.03, 0.4),
                    rng.uniform(0.3, 0.9),
                ]
            })
            .collect()
    }

    fn neutral(&self) -> Vec<f64> {
        vec![1.0, 1.0, 0.5]
    }

    fn breakpoints(&self, z: &[f64]) -> Vec<(f64, f64)> {
        let s = self.vehicle.neutral_thrust();
        let (fb, fs) = (z[0] * s, z[1] * s);
        let (t1, t2) = self.timing(z);
        vec![(0.0, fb), (t1, fb), (t1, fs), (t2, fs), (t2, 0.0)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_recurrence_matches_libm() {
        // Twelve harmonics over twelve periods of the paper's omega: the recurrence's rounding.
        let w = 2.0 * std::f64::consts::PI / 6.16;
        let mut worst = 0.0_f64;
        for j in 0..=1000 {
            let x = w * 12.0 * j as f64 / 1000.0;
            for (k, (c, s)) in harmonics(x, 12).enumerate() {
                let kx = (k + 1) as f64 * x;
                worst = worst.max((c - kx.cos()).abs()).max((s - kx.sin()).abs());
            }
        }
        assert!(worst < 1e-13, "{worst:e}");
    }

    /// The Fourier series sampled by Horner's rule on the grid is the series at those times
    /// (`thrust`: the harmonics' recurrence), for 12 harmonics over two periods.
    #[test]
    fn fourier_samples_are_the_series() {
        let f = Fourier::new(Vehicle::PAPER, 12, true, None);
        let z: Vec<f64> = (0..25).map(|i| 1.0 / (1.0 + i as f64)).collect();
        let samples = f.sampled(&z, 20_001);
        assert_eq!(samples.len(), 20_001);
        assert_eq!((samples[0].0, samples[20_000].0), (0.0, f.vehicle.t_burn));
        for &(t, x) in &samples {
            assert!(
                (x - f.thrust(&z, t)).abs() < 1e-9,
                "{t}: {x} vs {}",
                f.thrust(&z, t)
            );
        }
    }

    /// The extremes of a six-harmonic curve against those of a scan 50 times finer, refined
    /// by golden section on F itself: the same times, and dF/dt zero at each. (Neither looks
    /// within one step of its scan from the ends of the burn, which are grid points.)
    #[test]
    fn fourier_extremes_match_a_finer_scan() {
        let f = Fourier::new(Vehicle::PAPER, 6, false, Some(7000.0));
        let mut rng = Rng::new(9);
        for _ in 0..20 {
            let z: Vec<f64> = (0..13)
                .map(|i| if i == 0 { 1.0 } else { rng.uniform(-0.4, 0.4) })
                .collect();
            let found = f.extremes(&z);
            let tb = f.vehicle.t_burn;
            let k = 50 * 20 * f.grid;
            let value = |t: f64| f.thrust(&z, t);
            let mut reference = vec![];
            for j in 50..k - 49 {
                let t = |j: usize| tb * j as f64 / k as f64;
                let (l, m, r) = (value(t(j - 1)), value(t(j)), value(t(j + 1)));
                if (m < l && m <= r) || (m > l && m >= r) {
                    let sign = if m < l { 1.0 } else { -1.0 };
                    let (mut a, mut b) = (t(j - 1), t(j + 1));
                    for _ in 0..60 {
                        let (c, d) = (b - 0.618 * (b - a), a + 0.618 * (b - a));
                        if sign * value(c) < sign * value(d) {
                            b = d;
                        } else {
                            a = c;
                        }
                    }
                    reference.push(0.5 * (a + b));
                }
            }
            assert_eq!(found.len(), reference.len(), "{found:?} vs {reference:?}");
            for (a, b) in found.iter().zip(&reference) {
                assert!((a - b).abs() < 1e-6, "{found:?} vs {reference:?}");
                let (slope, _) = f.slope_and_curvature(&z, *a);
                assert!(slope.abs() < 1e-6, "dF/dt {slope} at {a}");
            }
        }
    }

    fn integral(f: &dyn Formulation, z: &[f64]) -> f64 {
        let w = f.window(z);
        let n = 200_000;
        (0..n)
            .map(|k| f.thrust(z, (k as f64 + 0.5) * w / n as f64) * w / n as f64)
            .sum()
    }

    #[test]
    fn fourier_fuel_row_is_the_integral_of_the_series() {
        for half in [false, true] {
            let f = Fourier::new(Vehicle::PAPER, 4, half, Some(7000.0));
            let z = vec![1.0, 0.1, -0.2, 0.05, 0.3, 0.2, -0.1, 0.07, 0.0];
            let (row, _) = &f.constraints(&z).eq[0];
            let linear: f64 = row.iter().zip(&z).map(|(a, z)| a * z).sum();
            assert!((linear - integral(&f, &z)).abs() < 1e-6 * linear.abs());
        }
    }

    /// The Jacobian against differences of `parameters` at a feasible point away from the
    /// bounds: exact, since the parameters are linear there.
    #[test]
    fn the_jacobians_are_the_derivatives_of_the_parameters() {
        let v = Vehicle::PAPER;
        let fourier = Fourier::new(v, 3, false, Some(7000.0));
        let free = FreeTable {
            vehicle: v,
            nodes: 6,
            window: 20.0,
            peak: 7000.0,
        };
        let cases: [(&dyn Formulation, Vec<f64>); 2] = [
            (&fourier, vec![1.0, 0.1, -0.2, 0.05, 0.3, 0.2, -0.1]),
            (&free, vec![1.5, 1.0, 0.4, 0.2, 0.1, 0.05]),
        ];
        for (form, z) in cases {
            let jac = form.jacobian().unwrap();
            let p0 = form.parameters(&z);
            assert_eq!(jac.len(), p0.len());
            assert_eq!(jac.len(), form.parameter_names().len());
            for j in 0..z.len() {
                let mut zj = z.clone();
                zj[j] += 1e-3;
                let pj = form.parameters(&zj);
                for i in 0..p0.len() {
                    assert_eq!(jac[i].len(), z.len());
                    let d = (pj[i] - p0[i]) / 1e-3;
                    assert!((d - jac[i][j]).abs() < 1e-6 * jac[i][j].abs().max(1.0));
                }
            }
        }
        let dual = DualThrust {
            vehicle: v,
            peak: 7000.0,
        };
        assert!(dual.jacobian().unwrap_err().contains("table_t"));
    }

    #[test]
    fn fourier_extremes_are_found() {
        let f = Fourier::new(Vehicle::PAPER, 2, false, None);
        let z = vec![1.0, 0.5, 0.0, 0.0, 0.0]; // 1 + 0.5 cos(w t): min at t_b / 2
        let ex = f.extremes(&z);
        let half = 0.5 * Vehicle::PAPER.t_burn;
        assert!(ex.iter().any(|t| (t - half).abs() < 1e-6), "{ex:?}");
    }

    #[test]
    fn a_series_in_fourier_variables_is_the_same_curve() {
        let f = Fourier::new(Vehicle::PAPER, 3, true, None);
        // Two harmonics given of three: the third is zero.
        let series = FourierSeries {
            a0: 3000.0,
            a: vec![400.0, -250.0],
            b: vec![-800.0, 300.0],
            omega: f.omega,
        };
        let z = f.variables_of(&series);
        assert_eq!(z.len(), 7);
        assert_eq!((z[3], z[6]), (0.0, 0.0));
        for k in 0..=20 {
            let t = 6.0 * k as f64 / 20.0;
            assert!((f.thrust(&z, t) - series.eval(t)).abs() < 1e-9);
        }
        // Fitted from its samples, the series comes back.
        let points: Vec<(f64, f64)> = (0..50)
            .map(|k| (0.1 * k as f64, series.eval(0.1 * k as f64)))
            .collect();
        let (fitted, fit) = f.fit(&points).unwrap();
        assert!(fit.rms < 1e-9, "{}", fit.rms);
        assert!(
            fitted.iter().zip(&z).all(|(a, b)| (a - b).abs() < 1e-9),
            "{fitted:?}"
        );
    }

    #[test]
    fn vehicle_defaults_are_the_model_descriptions_start_values() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{0}">
          <ModelVariables>
            <ScalarVariable name="m0" valueReference="0"><Real start="40"/></ScalarVariable>
            <ScalarVariable name="m_fuel" valueReference="1"><Real start="12"/></ScalarVariable>
            <ScalarVariable name="Isp" valueReference="2"><Real start="210"/></ScalarVariable>
            <ScalarVariable name="g" valueReference="3"><Real start="9.8"/></ScalarVariable>
            <ScalarVariable name="t_burn" valueReference="4"><Real start="5"/></ScalarVariable>
          </ModelVariables>
        </fmiModelDescription>"#;
        let v = Vehicle::from_defaults(&Variables::from_xml(xml).unwrap()).unwrap();
        let want = Vehicle {
            m0: 40.0,
            m_fuel: 12.0,
            isp: 210.0,
            g: 9.8,
            g0: 9.8,
            t_burn: 5.0,
        };
        assert_eq!(v, want);
        let without_g = xml.replace("name=\"g\"", "name=\"gravity\"");
        let e = Vehicle::from_defaults(&Variables::from_xml(&without_g).unwrap()).unwrap_err();
        assert!(e.contains("\"g\""), "{e}");
    }

    #[test]
    fn setups_name_the_thrust_model_by_item() {
        let v = Vehicle::PAPER;
        let free = FreeTable {
            vehicle: v,
            nodes: 5,
            window: 10.0,
            peak: 7000.0,
        };
        let dual = DualThrust {
            vehicle: v,
            peak: 7000.0,
        };
        let fourier = Fourier::new(v, 2, false, None);
        for (setup, model, n) in [
            (free.setup(), "table", Some(5)),
            (dual.setup(), "table", Some(5)),
            (fourier.setup(), "fourier", None),
        ] {
            let get = |name: &str| setup.iter().find(|p| p.0 == name).map(|p| p.1.clone());
            assert_eq!(get("thrust_model"), Some(Value::item(model)));
            assert_eq!(get("table_n"), n.map(Value::Integer));
        }
        // The free table's times span its window.
        let t5 = free
            .setup()
            .into_iter()
            .find(|p| p.0 == "table_t[5]")
            .map(|p| p.1);
        assert_eq!(t5, Some(Value::Real(10.0)));
    }

    #[test]
    fn free_table_fuel_row_is_exact() {
        let f = FreeTable {
            vehicle: Vehicle::PAPER,
            nodes: 11,
            window: 20.0,
            peak: 7000.0,
        };
        let z: Vec<f64> = (0..11).map(|k| (k as f64 * 0.7).sin().abs()).collect();
        let (row, _) = &f.constraints(&z).eq[0];
        let linear: f64 = row.iter().zip(&z).map(|(a, z)| a * z).sum();
        assert!((linear - integral(&f, &z)).abs() < 1e-6 * linear);
    }

    #[test]
    fn dual_thrust_burns_exactly_the_fuel() {
        let f = DualThrust {
            vehicle: Vehicle::PAPER,
            peak: 7000.0,
        };
        let z = vec![1.8, 0.12, 0.6];
        let p = f.parameters(&z);
        // Trapezoids over the 5-point table flown.
        let n = DUAL_POINTS;
        let impulse: f64 = (0..n - 1)
            .map(|k| 0.5 * (p[n + k] + p[n + k + 1]) * (p[k + 1] - p[k]))
            .sum();
        assert!((impulse - Vehicle::PAPER.impulse()).abs() < 1e-9 * impulse);
        // The breakpoints: two steps, the same impulse.
        let b = f.breakpoints(&z);
        assert_eq!((b[1].0, b[3].0), (b[2].0, b[4].0));
        assert_eq!(b[4].1, 0.0);
        let exact = curves::impulse(&b);
        assert!((exact - Vehicle::PAPER.impulse()).abs() < 1e-9 * exact);
    }

    #[test]
    fn fourier_and_free_breakpoints_span_the_window_exactly() {
        let v = Vehicle::PAPER;
        let fourier = Fourier::new(v, 2, false, None);
        let z = vec![1.0, 0.2, 0.0, 0.1, 0.0];
        let b = fourier.breakpoints(&z);
        assert_eq!(b.len(), FOURIER_BREAKPOINTS);
        assert_eq!((b[0].0, b[b.len() - 1].0), (0.0, v.t_burn));
        let free = FreeTable {
            vehicle: v,
            nodes: 5,
            window: 10.0,
            peak: 7000.0,
        };
        let z = vec![1.0, 2.0, -0.5, 0.0, 0.0];
        let b = free.breakpoints(&z);
        assert_eq!(b[1], (2.5, 2.0 * v.neutral_thrust()));
        assert_eq!(b[2].1, 0.0, "as flown: no negative thrust");
        assert_eq!(b[4].0, 10.0);
    }
}
