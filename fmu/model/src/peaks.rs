//! The largest dynamic pressure, Mach number and g-load of a flight, located inside the
//! integrator's steps rather than only sampled at their ends.
//!
//! Per accepted step the quantities are known at both ends for free (the flight keeps the
//! forces of the right-hand-side evaluations at the step's start and at its end, the FSAL
//! stage), and are evaluated once more on the dense output at mid-step. A parabola through
//! the three values tells whether a maximum may lie inside the step; only when its vertex is
//! inside and above the maximum so far is the step searched by golden section on the dense
//! output (`REFINE_PROBES` evaluations). Where the forces jump (burn end, flame-out, lift-off,
//! rail exit) the step ends there, and both sides are taken: the end of the step before, in
//! the old mode, and the start of the step after, in the new one.
//!
//! Cost, for the default flight at rel_tol 1e-10 to apogee: `cargo run --release -p
//! rocket3dof-model --example flight_cost -- --to-apogee` reports the same 760 right-hand-side
//! evaluations and 115 steps before and after this module (its force evaluations are not
//! counted there, and the default flight needs no golden-section search), and its times
//! (58 to 86 us per flight before, 48 to 94 after, on this project's shared 2-core machine)
//! are too noisy to tell the difference. Counted by `valgrind --tool=cachegrind` over 1000
//! such flights: 450k instructions per flight before, 474k with the wind and drag-model
//! terms of the right-hand side, 543k with the maxima (+15 % for them), 552k with the wind
//! and CD-table segments held between events (flight.rs): +23 % in all.

use crate::atmosphere::G0;
use crate::dynamics::{self, Forces, Mode, Phase, State, M, N};
use crate::integrator::Step;
use crate::params::Params;

/// Golden-section probes per refined step: the bracket shrinks to 0.618^30 = 5e-7 of the
/// step, so the located maximum is within (5e-7 h)^2 |Q''| / 2 of the true one.
const REFINE_PROBES: usize = 30;
/// With sensitivities, the maximum's time to 0.618^60 = 3e-13 of the step: its derivatives
/// are taken there, and the derivative of a harmonic's lane turns with the harmonic's
/// frequency, so a time 5e-7 of the step off moved dg_load_max/da[6] by 1e-5 of itself
/// (a headwind flight whose g-load peaks inside the burn, tests/sensitivities.rs).
const REFINE_PROBES_SENSITIVITIES: usize = 60;

/// The quantities whose maxima are kept: q (Pa), Mach number, g-load.
pub type Quantities = [f64; 3];

/// The quantities at one point from the forces there.
#[inline]
pub fn quantities(mode: &Mode, f: &Forces, y: &State) -> Quantities {
    [f.q, f.mach(), dynamics::specific_force(mode, f, y[M]) / G0]
}

/// Maxima so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Peaks {
    pub q_max: f64,
    pub mach_max: f64,
    pub g_load_max: f64,
}

impl Peaks {
    fn as_array(&self) -> Quantities {
        [self.q_max, self.mach_max, self.g_load_max]
    }

    /// Take the values at one point. A value that overflows (q of a speed near 1e154 m/s,
    /// reachable from a hostile saved state) saturates at the largest finite number, so the
    /// maxima stay finite, as a saved state requires; NaN is ignored (`f64::max`).
    /// Returns which of them are new maxima.
    pub fn note(&mut self, v: Quantities) -> [bool; 3] {
        let before = self.as_array();
        self.q_max = self.q_max.max(v[0].min(f64::MAX));
        self.mach_max = self.mach_max.max(v[1].min(f64::MAX));
        self.g_load_max = self.g_load_max.max(v[2].min(f64::MAX));
        let after = self.as_array();
        std::array::from_fn(|i| after[i] > before[i])
    }

    /// Whether the forces `f` on a mass `m` are at most half of every maximum so far: q and
    /// the Mach number, and the g-load bounded by (thrust + drag + |lift|) / (m g0). A step
    /// whose stages all are holds no new maximum: its search (`over_step`) only raises one
    /// through a parabola whose three values reach above the maximum, a concave parabola
    /// through three values of at most M / 2 stays below 9 / 16 M on the step, and the
    /// value at mid-step lies between stages 0.3 and 0.8 of an accepted step, which resolve
    /// the solution to the tolerance.
    #[inline]
    pub fn far_below_maxima(&self, f: &Forces, m: f64) -> bool {
        f.q <= 0.5 * self.q_max
            && f.mach() <= 0.5 * self.mach_max
            && f.thrust + f.drag + f.lift.abs() <= 0.5 * self.g_load_max * G0 * m
    }

    /// Take an accepted step whose ends have the values `start` and `end`. Returns, for each
    /// quantity whose maximum the step raised, where in the step (a fraction of it) the new
    /// maximum lies.
    pub fn over_step(
        &mut self,
        p: &Params,
        mode: &Mode,
        s: &Step<N>,
        start: Quantities,
        end: Quantities,
    ) -> [Option<f64>; 3] {
        let mut at_theta = [None; 3];
        if mode.phase == Phase::Ended {
            return at_theta;
        }
        let at = |theta: f64| {
            let y = s.at(theta);
            let f = dynamics::forces(p, *mode, s.t + theta * s.h, &y);
            quantities(mode, &f, &y)
        };
        let mut note = |peaks: &mut Self, v: Quantities, theta: f64| {
            for (i, new) in peaks.note(v).into_iter().enumerate() {
                if new {
                    at_theta[i] = Some(theta);
                }
            }
        };
        let mid = at(0.5);
        note(self, start, 0.0);
        note(self, mid, 0.5);
        note(self, end, 1.0);
        for i in 0..3 {
            // P(theta) = q0 + b theta + c theta^2 through the three values.
            let (q0, qm, q1) = (start[i], mid[i], end[i]);
            let c = 2.0 * (q0 - 2.0 * qm + q1);
            let b = -3.0 * q0 + 4.0 * qm - q1;
            // Concave, with its vertex inside the step (NaN fails both tests). With
            // sensitivities also a vertex just beyond an end: a peak that close to the end
            // is then located (at the end, or inside the step), where otherwise neither this
            // step nor the next would search it, and the maximum's derivatives would be
            // taken at a sample a little off the peak (the headwind flight of
            // tests/sensitivities.rs: dg_load_max/da[6] 1e-5 of itself off).
            let vertex = -b / (2.0 * c);
            let reach = if p.sensitivities { 0.25 } else { 0.0 };
            if c >= 0.0 || c.is_nan() || !(vertex > -reach && vertex < 1.0 + reach) {
                continue;
            }
            let vertex = vertex.clamp(0.0, 1.0);
            if q0 + b * vertex + c * vertex * vertex <= self.as_array()[i] {
                continue;
            }
            // Golden section for quantity i on [0, 1]; every probe also counts for the others.
            let r = 0.5 * (5f64.sqrt() - 1.0);
            let (mut a, mut bb) = (0.0, 1.0);
            let (mut x1, mut x2) = (bb - r * (bb - a), a + r * (bb - a));
            let (mut v1, mut v2) = (at(x1), at(x2));
            note(self, v1, x1);
            note(self, v2, x2);
            let probes = if p.sensitivities {
                REFINE_PROBES_SENSITIVITIES
            } else {
                REFINE_PROBES
            };
            for _ in 2..probes {
                if v1[i] > v2[i] {
                    (bb, x2, v2) = (x2, x1, v1);
                    x1 = bb - r * (bb - a);
                    v1 = at(x1);
                    note(self, v1, x1);
                } else {
                    (a, x1, v1) = (x1, x2, v2);
                    x2 = a + r * (bb - a);
                    v2 = at(x2);
                    note(self, v2, x2);
                }
            }
        }
        at_theta
    }
}
