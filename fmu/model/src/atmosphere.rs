//! U.S. Standard Atmosphere 1976 (identical to ISA up to 86 km), in the molecular-scale
//! temperature form: seven layers of constant lapse rate over geopotential altitude.
//!
//! Above the last tabulated level (84 852 m geopotential, 86 km geometric) the model is
//! continued as an isothermal layer at 186.946 K with hydrostatic pressure decay. That is not
//! the 1976 standard's upper model (it has no single temperature profile there), but it is
//! continuous, finite and monotone at any altitude, which is what a flight that leaves the
//! atmosphere needs: density falls below 1e-20 kg/m3 by about 500 km and never becomes NaN.

/// Standard gravity used by the atmosphere's hydrostatic equation (not the flight's `g`).
pub const G0: f64 = 9.80665;
/// Specific gas constant of air, R* / M0 = 8314.32 / 28.9644 J/(kg K).
pub const R_AIR: f64 = 8314.32 / 28.9644;
/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;
/// Effective Earth radius for the geometric-to-geopotential conversion, m.
pub const R_EARTH: f64 = 6_356_766.0;

/// Geopotential altitudes of the layer bases, m, and the lapse rates above them, K/m.
const BASE_H: [f64; 8] = [
    0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0, 84_852.0,
];
const LAPSE: [f64; 8] = [-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3, 0.0];
const T0: f64 = 288.15;
const P0: f64 = 101_325.0;

/// Number of layers (the last one is the isothermal extension above 84 852 m).
pub const LAYERS: usize = BASE_H.len();

/// Base temperature (K) and pressure (Pa) of each layer: the lapse rates integrated from sea
/// level by [`layer_state`], layer by layer, so the profile is continuous to rounding
/// (`bases_are_the_lapse_rates_integrated` recomputes them). A table rather than a value
/// computed on first use: the check of a lazily computed one at every right-hand side was
/// 1 % of a flight's instructions (callgrind).
const BASES: [(f64, f64); LAYERS] = [
    (T0, P0),
    (216.64999999999998, 22632.063973462926),
    (216.64999999999998, 5474.888669677776),
    (228.64999999999998, 868.0186847552287),
    (270.65, 110.90630555496607),
    (270.65, 66.93887311868737),
    (214.64999999999998, 3.9564204280407314),
    (186.94599999999997, 0.3733835899762156),
];

/// Temperature and pressure `dh` metres above the base of a layer with lapse rate `lapse`.
#[inline]
fn layer_state(t_b: f64, p_b: f64, lapse: f64, dh: f64) -> (f64, f64) {
    if lapse == 0.0 {
        (t_b, p_b * (-G0 * dh / (R_AIR * t_b)).exp())
    } else {
        let t = t_b + lapse * dh;
        // (t / t_b)^k as exp(k ln(t / t_b)): glibc's pow is correctly rounded and costs
        // about 130 instructions, exp and ln together about 60 (callgrind, profile_flight);
        // the result differs from pow's by a few ulp (5e-16), far inside the standard's
        // printed digits.
        (t, p_b * ((-G0 / (R_AIR * lapse)) * (t / t_b).ln()).exp())
    }
}

/// The atmosphere at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// Temperature, K.
    pub temperature: f64,
    /// Static pressure, Pa.
    pub pressure: f64,
    /// Density, kg/m3.
    pub density: f64,
}

impl Air {
    /// Speed of sound, m/s (a method: the equations of motion do not need it).
    pub fn speed_of_sound(&self) -> f64 {
        (GAMMA_AIR * R_AIR * self.temperature).sqrt()
    }

    /// Dynamic viscosity by Sutherland's law, Pa s.
    pub fn viscosity(&self) -> f64 {
        1.458e-6 * self.temperature.powf(1.5) / (self.temperature + 110.4)
    }
}

/// Geopotential altitude of a geometric altitude, m.
#[inline]
pub fn geopotential(z: f64) -> f64 {
    R_EARTH * z / (R_EARTH + z)
}

/// Geometric altitude of a geopotential altitude, m (the inverse of [`geopotential`]).
#[inline]
pub fn geometric(h: f64) -> f64 {
    R_EARTH * h / (R_EARTH - h)
}

/// Index of the layer that holds geopotential altitude `h` (layer 0 below sea level too).
#[inline]
pub fn layer_of(h: f64) -> usize {
    // Linear scan: the rocket spends its time in the first two layers.
    let mut i = 0;
    while i + 1 < LAYERS && h >= BASE_H[i + 1] {
        i += 1;
    }
    i
}

/// Geopotential altitude of the base of layer `i`, m.
pub fn layer_base(i: usize) -> f64 {
    BASE_H[i]
}

/// The atmosphere at geopotential altitude `h`, m. Below sea level the troposphere is
/// extrapolated (the ISA defines it down to -5 km); a flight never gets far below 0 m
/// because ground impact ends it.
pub fn isa(h: f64) -> Air {
    isa_in_layer(h, layer_of(h))
}

/// The atmosphere at geopotential altitude `h` by the formula of layer `i`, continued past
/// the layer's ends. The integrator holds the layer fixed between two crossings of a layer
/// base (a state event), so the density it sees is smooth within every step.
#[inline]
pub fn isa_in_layer(h: f64, i: usize) -> Air {
    let (t_b, p_b) = BASES[i];
    let (temperature, pressure) = layer_state(t_b, p_b, LAPSE[i], h - BASE_H[i]);
    Air {
        temperature,
        pressure,
        density: pressure / (R_AIR * temperature),
    }
}

/// Logarithmic slopes of temperature and density over geopotential altitude in layer `i`,
/// at the air `air` of that layer, 1/m: (d ln T / dh, d ln rho / dh). From T = T_b + L (h -
/// h_b) and the hydrostatic d ln p / dh = -g0 / (R T), with rho = p / (R T).
#[inline]
pub fn log_slopes_in_layer(air: &Air, i: usize) -> (f64, f64) {
    let t = air.temperature;
    let dln_t = LAPSE[i] / t;
    (dln_t, -G0 / (R_AIR * t) - dln_t)
}

/// d(geopotential)/dz at geometric altitude `z`: (R / (R + z))^2.
#[inline]
pub fn geopotential_slope(z: f64) -> f64 {
    let r = R_EARTH / (R_EARTH + z);
    r * r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bases_are_the_lapse_rates_integrated() {
        let mut base = (T0, P0);
        assert_eq!(BASES[0], base);
        for i in 1..LAYERS {
            base = layer_state(base.0, base.1, LAPSE[i - 1], BASE_H[i] - BASE_H[i - 1]);
            // Within a few ulp (another libm's exp and ln may round differently).
            assert!(rel(BASES[i].0, base.0) < 1e-15, "T of layer {i}: {base:?}");
            assert!(rel(BASES[i].1, base.1) < 4e-15, "p of layer {i}: {base:?}");
        }
    }

    #[test]
    fn log_slopes_match_central_differences() {
        for (h, i) in [(3_000.0, 0), (15_000.0, 1), (25_000.0, 2), (60_000.0, 5)] {
            let (dt, dr) = log_slopes_in_layer(&isa_in_layer(h, i), i);
            let d = 1e-2;
            let (lo, hi) = (isa_in_layer(h - d, i), isa_in_layer(h + d, i));
            let fd_t = (hi.temperature.ln() - lo.temperature.ln()) / (2.0 * d);
            let fd_r = (hi.density.ln() - lo.density.ln()) / (2.0 * d);
            assert!(
                (dt - fd_t).abs() < 1e-10 && (dr - fd_r).abs() < 1e-10,
                "{h}"
            );
        }
        let z = 12_000.0;
        let fd = (geopotential(z + 1.0) - geopotential(z - 1.0)) / 2.0;
        assert!((geopotential_slope(z) - fd).abs() < 1e-10);
    }

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// U.S. Standard Atmosphere 1976, Table I (geopotential altitude): temperature K,
    /// pressure Pa, density kg/m3, speed of sound m/s, printed to 5 or 6 significant figures.
    #[test]
    fn matches_the_1976_standard_tables() {
        let table = [
            (0.0, 288.150, 1.01325e5, 1.2250, 340.294),
            (5_000.0, 255.650, 5.4020e4, 7.3612e-1, 320.529),
            (11_000.0, 216.650, 2.2632e4, 3.6392e-1, 295.070),
            (15_000.0, 216.650, 1.2045e4, 1.9367e-1, 295.070),
            (20_000.0, 216.650, 5.4748e3, 8.8035e-2, 295.070),
            (32_000.0, 228.650, 8.6801e2, 1.3225e-2, 303.131),
            (47_000.0, 270.650, 1.1090e2, 1.4275e-3, 329.799),
            (51_000.0, 270.650, 6.6938e1, 8.6160e-4, 329.799),
            (71_000.0, 214.650, 3.9564, 6.4211e-5, 293.704),
        ];
        for (h, t, p, rho, a) in table {
            let air = isa(h);
            assert!((air.temperature - t).abs() < 1e-3, "T at {h}");
            assert!(rel(air.pressure, p) < 1e-4, "p at {h}: {}", air.pressure);
            assert!(rel(air.density, rho) < 1e-4, "rho at {h}: {}", air.density);
            assert!(rel(air.speed_of_sound(), a) < 1e-5, "a at {h}");
        }
    }

    #[test]
    fn is_continuous_at_every_layer_base() {
        for &h in &BASE_H[1..] {
            let below = isa(h - 1e-7);
            let above = isa(h + 1e-7);
            assert!(rel(below.pressure, above.pressure) < 1e-9, "p jumps at {h}");
            assert!((below.temperature - above.temperature).abs() < 1e-6);
        }
    }

    #[test]
    fn extension_above_86_km_is_finite_and_decreasing() {
        let mut last = isa(84_852.0).density;
        for k in 1..=100 {
            let air = isa(84_852.0 + 10_000.0 * k as f64);
            assert!(air.density.is_finite() && air.density >= 0.0);
            assert!(air.density < last);
            assert_eq!(air.temperature, isa(84_852.0).temperature);
            last = air.density;
        }
    }

    #[test]
    fn geopotential_round_trip() {
        for z in [0.0, 1_000.0, 12_700.0, 86_000.0] {
            assert!((geometric(geopotential(z)) - z).abs() < 1e-8);
        }
        // 86 km geometric is the standard's 84 852 m geopotential.
        assert!((geopotential(86_000.0) - 84_852.0).abs() < 0.5);
    }

    #[test]
    fn sutherland_viscosity_at_sea_level() {
        assert!(rel(isa(0.0).viscosity(), 1.7894e-5) < 1e-4);
    }
}
