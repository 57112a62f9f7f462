//! The wind profile: a horizontal wind by height above the pad, from the first `wind_n`
//! points (`wind_h`, `wind_speed`, `wind_from`), scaled and turned as a whole by `wind_scale`
//! and `wind_turn`; its east and north components linear in height between points and
//! constant beyond the ends; calm air when `wind_n` is 0. The flight sees it in the launch
//! frame ([`Frame`]): along the launch azimuth and to its right.

use crate::params::{Params, WIND_POINTS};
use crate::piecewise;

/// The profile's heights and speeds in use.
#[inline]
pub fn table(p: &Params) -> (&[f64], &[f64]) {
    let n = (p.wind_n.max(0) as usize).min(p.wind_h.len());
    (&p.wind_h[..n], &p.wind_speed[..n])
}

/// The wind at height `z` above the pad in the launch frame, (along the azimuth, to its
/// right), m/s: the formula of the segment holding `z` ([`Frame`]). The flight holds its
/// segment between events (`Mode::wind`); this is for a single point.
pub fn at(p: &Params, z: f64) -> (f64, f64) {
    Frame::of(p).segment(segment_of(p, z)).at(z)
}

/// Index of the profile segment that holds height `z` (`piecewise::segment_of`).
#[inline]
pub fn segment_of(p: &Params, z: f64) -> usize {
    piecewise::segment_of(table(p).0, z)
}

/// A direction within this of a quarter turn of the launch azimuth is taken as exactly that,
/// rad: sin(pi) is 1.2e-16, not 0, and the default wind from the south (`wind_from` = pi)
/// would otherwise blow a 1e-16 crosswind that moves the flight out of its plane.
const QUARTER_TURN_SNAP: f64 = 1e-12;

/// Sine and cosine of `angle`, exact at the quarter turns (within [`QUARTER_TURN_SNAP`]).
pub fn sin_cos_snapped(angle: f64) -> (f64, f64) {
    let (mut s, mut c) = angle.sin_cos();
    if s.abs() < QUARTER_TURN_SNAP {
        (s, c) = (0.0, c.signum());
    } else if c.abs() < QUARTER_TURN_SNAP {
        (s, c) = (s.signum(), 0.0);
    }
    (s, c)
}

/// The profile's points as components in the launch frame: `x` along the launch azimuth,
/// `y` to its right (90 degrees clockwise), m/s. A point's wind blows from `wind_from + wind_turn`
/// (clockwise from north) at `wind_speed * wind_scale`; a negative speed blows towards that
/// direction. Interpolating these components is interpolating the wind's east and north
/// components (they differ by a rotation), not its speed and direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    h: [f64; WIND_POINTS],
    x: [f64; WIND_POINTS],
    y: [f64; WIND_POINTS],
    n: usize,
}

impl Frame {
    pub fn of(p: &Params) -> Self {
        let (hs, ws) = table(p);
        let mut f = Self {
            h: [0.0; WIND_POINTS],
            x: [0.0; WIND_POINTS],
            y: [0.0; WIND_POINTS],
            n: hs.len(),
        };
        for k in 0..f.n {
            // Blowing towards wind_from + pi: relative to the azimuth, (-cos, -sin) of
            // beta = wind_from + wind_turn - azimuth.
            let (s, c) = sin_cos_snapped(p.wind_from[k] + p.wind_turn - p.azimuth);
            let speed = ws[k] * p.wind_scale;
            (f.h[k], f.x[k], f.y[k]) = (hs[k], -speed * c, -speed * s);
        }
        f
    }

    /// Whether the wind has a component across the launch plane at some point.
    pub fn crosses(&self) -> bool {
        self.y[..self.n].iter().any(|&y| y != 0.0)
    }

    /// The formula of segment `k` (`piecewise::in_segment`).
    pub fn segment(&self, k: usize) -> Segment {
        let n = self.n;
        if n == 0 {
            return Segment::CALM;
        }
        match k.min(n) {
            0 => Segment::constant(self.x[0], self.y[0]),
            k if k == n => Segment::constant(self.x[n - 1], self.y[n - 1]),
            k => Segment {
                lo: self.h[k - 1],
                hi: self.h[k],
                x: (self.x[k - 1], self.x[k]),
                y: (self.y[k - 1], self.y[k]),
                linear: true,
            },
        }
    }
}

/// The wind of one profile segment in the launch frame, continued past its ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    lo: f64,
    hi: f64,
    x: (f64, f64),
    y: (f64, f64),
    linear: bool,
}

impl Segment {
    pub const CALM: Segment = Segment::constant(0.0, 0.0);

    const fn constant(x: f64, y: f64) -> Self {
        Self {
            lo: 0.0,
            hi: 1.0,
            x: (x, x),
            y: (y, y),
            linear: false,
        }
    }

    /// The wind (x, y) at height `z`, m/s: the same arithmetic as `piecewise::in_segment`.
    #[inline(always)]
    pub fn at(&self, z: f64) -> (f64, f64) {
        if !self.linear {
            return (self.x.0, self.y.0);
        }
        let w = (z - self.lo) / (self.hi - self.lo);
        (
            self.x.0 + w * (self.x.1 - self.x.0),
            self.y.0 + w * (self.y.1 - self.y.0),
        )
    }

    /// d(x, y)/dz, 1/s.
    #[inline]
    pub fn slope(&self) -> (f64, f64) {
        if !self.linear {
            return (0.0, 0.0);
        }
        let dh = self.hi - self.lo;
        ((self.x.1 - self.x.0) / dh, (self.y.1 - self.y.0) / dh)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(points: &[(f64, f64)]) -> Params {
        let mut p = Params {
            wind_n: points.len() as i32,
            ..Params::default()
        };
        for (k, &(h, w)) in points.iter().enumerate() {
            p.wind_h[k] = h;
            p.wind_speed[k] = w;
        }
        p
    }

    #[test]
    fn calm_by_default() {
        let p = Params::default();
        for z in [-10.0, 0.0, 5e3, 1e5] {
            assert_eq!(at(&p, z), (0.0, 0.0));
        }
    }

    #[test]
    fn the_first_wind_n_points_make_the_profile() {
        // From the south (the default wind_from) at azimuth 0: a tailwind, no crosswind.
        let mut p = profile(&[(100.0, 2.0), (1100.0, 12.0), (3100.0, -8.0)]);
        assert_eq!(
            [0.0, 600.0, 5000.0].map(|z| at(&p, z)),
            [(2.0, 0.0), (7.0, 0.0), (-8.0, 0.0)]
        );
        p.wind_n = 2;
        assert_eq!(at(&p, 5000.0), (12.0, 0.0));
        // One point: a uniform wind.
        let p = profile(&[(500.0, 7.5)]);
        assert_eq!([0.0, 500.0, 9e4].map(|z| at(&p, z)), [(7.5, 0.0); 3]);
    }
}
