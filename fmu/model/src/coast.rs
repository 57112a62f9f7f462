//! How a flight takes its sensitivities S through its steps (`tangent.rs`), and why after
//! the motor's end it takes a few lanes instead of all of them.
//!
//! Once the motor has ended for good (flamed out, or past t_burn or the table's end), the
//! thrust parameters force nothing: every thrust lane of S follows the same homogeneous
//! variational equations dS/dt = J S, and so does each column of the state transition
//! matrix Phi(t) = dy(t)/dy(t0) from the coast's start t0. The Runge-Kutta stages are linear
//! in S, so the step takes each lane l to Phi S_l(t0) with the Phi that the same stages
//! take from the identity: [`Sensitivities`] then steps Phi's six columns and CD's lane
//! (which its own forcing, df/dCD, keeps apart) in a compact `tangent::Work` of
//! `COMPACT_LANES` lanes, and makes S's changing rows (and the error estimate's rows) from
//! Phi and S(t0). The result is that of the lanes taken one by one, to rounding (the same
//! steps, and the outputs of the paper's and the free formulation's optima within 3e-15 of
//! the lane-by-lane flight's, measured when this came in); the central-difference tests of
//! tests/sensitivities.rs (among them a 24-point table that flames out, in a crosswind) and
//! tests/python/test_sensitivities.py hold it. The free formulation's optimum flies 33 of
//! its 84 steps to apogee after its flame-out, with 64 lanes a step before:
//! `examples/sensitivity_cost.rs` and docs/benchmarks.md give what it saves.
//!
//! Any event (its jump changes S) or restart begins the coast again from the S of then.

use crate::dynamics::{self, Mode};
use crate::integrator::Step;
use crate::params::Params;
use crate::tangent::{self, ErrorRows, Lanes, Work, CD_LANE, COMPACT_LANES, LANES, ROWS, ROW_Z};

/// The sensitivities' stepping of one `Flight::advance`: lane by lane while the thrust
/// parameters may still act, through the transition matrix after ([`Coast`]).
pub struct Sensitivities {
    lanes: Option<Work>,
    coast: Option<Coast>,
    coasting: bool,
    /// Scratch space of the error estimate.
    e: ErrorRows,
}

/// The coast's state: the compact work, its lanes at the step's start, S at the coast's
/// start and at the last step's end.
struct Coast {
    /// Lanes: CD, then the columns of Phi by row of S (x, z, vx, vz, vy, m).
    work: Work,
    /// The compact lanes at the start of the step to take: lane 0 S's CD lane, lane 1 + c
    /// Phi's column c.
    start: Lanes,
    /// S at the coast's start (its CD lane unused: the compact work carries it).
    base: Lanes,
    /// S at the end of the last step.
    end: Lanes,
    /// Lanes of S in use (a multiple of 4).
    lanes: usize,
    /// Scratch space of the error estimate of Phi's columns.
    e: ErrorRows,
}

impl Default for Sensitivities {
    fn default() -> Self {
        Self::new()
    }
}

impl Sensitivities {
    /// Nothing allocated until the first [`Sensitivities::restart`] says which is needed
    /// (each is 24 kB, made once per advance).
    pub fn new() -> Self {
        Self {
            lanes: None,
            coast: None,
            coasting: false,
            e: [[0.0; LANES]; 4],
        }
    }

    /// The next step starts afresh from the sensitivities `s` (an event, a new advance);
    /// `motor_done`: the thrust parameters act no more in this flight. The coast pays only
    /// with more thrust lanes than its own.
    pub fn restart(&mut self, p: &Params, motor_done: bool, s: &Lanes) {
        self.coasting = motor_done && tangent::lanes(p) > COMPACT_LANES;
        if self.coasting {
            let lanes = tangent::lanes(p).next_multiple_of(4);
            self.coast.get_or_insert_with(Coast::new).rebase(s, lanes);
        } else {
            self.lanes.get_or_insert_with(Work::new).restart();
        }
    }

    fn work(&self) -> &Work {
        match (&self.coast, &self.lanes) {
            (Some(c), _) if self.coasting => &c.work,
            (_, Some(w)) => w,
            _ => unreachable!("restart comes before the first step"),
        }
    }

    /// Take S (`s`, at the step's start) through the state step `step` in mode `mode`
    /// (`tangent::step`); the result is [`Sensitivities::end`].
    pub fn step(
        &mut self,
        p: &Params,
        mode: &Mode,
        step: &Step<{ dynamics::N }>,
        forces: &tangent::StageForces,
        s: &Lanes,
    ) {
        if self.coasting {
            let c = self.coast.as_mut().expect("made by restart");
            tangent::step(p, mode, step, forces, &c.start, &mut c.work);
            c.materialize();
        } else {
            let w = self.lanes.as_mut().expect("made by restart");
            tangent::step(p, mode, step, forces, s, w);
        }
    }

    /// S at the end of the last step.
    pub fn end(&self) -> &Lanes {
        match &self.coast {
            Some(c) if self.coasting => &c.end,
            _ => self.work().end(),
        }
    }

    /// [`Sensitivities::end`] into `s` (the lanes in use).
    pub fn copy_end(&self, s: &mut Lanes) {
        match &self.coast {
            Some(c) if self.coasting => tangent::copy_lanes(&c.end, c.lanes, s),
            _ => self.work().copy_end(s),
        }
    }

    /// The error of the last step from `s` (`tangent::error`) at the sensitivities' `rtol`.
    pub fn error(&mut self, h: f64, s: &Lanes, rtol: f64) -> f64 {
        let Some(c) = self.coast.as_mut().filter(|_| self.coasting) else {
            let work = self.lanes.as_ref().expect("made by restart");
            return tangent::error(h, s, rtol, work, &mut self.e);
        };
        tangent::error_rows(h, &c.work, &mut c.e);
        let taken = if c.work.cross() { 4 } else { 2 };
        through(&c.e[..taken], &c.base, c.lanes, &mut self.e[..taken]);
        tangent::error_of(s, &c.end, &self.e, c.lanes, c.work.cross(), rtol)
    }

    /// The next step starts where the last one ended (FSAL, `Work::next_step`).
    pub fn next_step(&mut self) {
        if self.coasting {
            let c = self.coast.as_mut().expect("made by restart");
            tangent::copy_lanes(c.work.end(), COMPACT_LANES, &mut c.start);
            c.work.next_step();
        } else if let Some(w) = self.lanes.as_mut() {
            w.next_step();
        }
    }

    /// The rows `rows` of S at `theta` into the last step, from `s` (`tangent::rows_at`).
    pub fn rows_at(
        &self,
        p: &Params,
        step: &Step<{ dynamics::N }>,
        s: &Lanes,
        theta: f64,
        rows: &[usize],
    ) -> Lanes {
        let Some(c) = self.coast.as_ref().filter(|_| self.coasting) else {
            return tangent::rows_at(p, step, s, theta, self.work(), rows);
        };
        let compact = tangent::rows_at(p, step, &c.start, theta, &c.work, rows);
        let mut out = [[0.0; LANES]; ROWS];
        for &r in rows {
            through(
                std::slice::from_ref(&compact[r]),
                &c.base,
                c.lanes,
                std::slice::from_mut(&mut out[r]),
            );
        }
        out
    }

    /// d(height)/dp at `theta` into the last step, from `s`.
    pub fn height_at(
        &self,
        p: &Params,
        step: &Step<{ dynamics::N }>,
        s: &Lanes,
        theta: f64,
    ) -> [f64; LANES] {
        self.rows_at(p, step, s, theta, &[ROW_Z])[ROW_Z]
    }
}

impl Coast {
    fn new() -> Self {
        Self {
            work: Work::compact(),
            start: [[0.0; LANES]; ROWS],
            base: [[0.0; LANES]; ROWS],
            end: [[0.0; LANES]; ROWS],
            lanes: 0,
            e: [[0.0; LANES]; 4],
        }
    }

    /// Begin the coast at S = `s` (`lanes` of it in use): Phi = I.
    fn rebase(&mut self, s: &Lanes, lanes: usize) {
        self.base = *s;
        self.end = *s;
        self.lanes = lanes;
        self.start = [[0.0; LANES]; ROWS];
        for (r, row) in self.start.iter_mut().enumerate() {
            row[CD_LANE] = s[r][CD_LANE];
            row[1 + r] = 1.0;
        }
        self.work.restart();
    }

    /// S's rows that the step took, from Phi at its end: the others (x off the rail, vy in
    /// the launch plane, m after the motor's end) do not move, in Phi as in S.
    fn materialize(&mut self) {
        let phi = self.work.end();
        for (r, (end, phi)) in self.end.iter_mut().zip(phi).enumerate() {
            if self.work.took_row(r) {
                through(
                    std::slice::from_ref(phi),
                    &self.base,
                    self.lanes,
                    std::slice::from_mut(end),
                );
            }
        }
    }
}

/// Each row of `out` from the same row of compact lanes in `compact` (CD, then Phi's
/// columns): out[l] = sum_c compact[1 + c] base[c][l] for the thrust lanes, out[CD] =
/// compact[CD], over `n` lanes.
fn through(compact: &[[f64; LANES]], base: &Lanes, n: usize, out: &mut [[f64; LANES]]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        unsafe { through_avx2(compact, base, n, out) };
        return;
    }
    through_body(compact, base, n, out);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn through_avx2(compact: &[[f64; LANES]], base: &Lanes, n: usize, out: &mut [[f64; LANES]]) {
    through_body(compact, base, n, out);
}

#[inline(always)]
fn through_body(compact: &[[f64; LANES]], base: &Lanes, n: usize, out: &mut [[f64; LANES]]) {
    let n = n.min(LANES);
    for (m, o) in compact.iter().zip(out.iter_mut()) {
        let column: [f64; ROWS] = std::array::from_fn(|c| m[1 + c]);
        for l in 0..n {
            let mut acc = 0.0;
            for c in 0..ROWS {
                acc += column[c] * base[c][l];
            }
            o[l] = acc;
        }
        o[CD_LANE] = m[CD_LANE];
    }
}

// The compact lanes hold CD and one column per row of S.
const _: () = assert!(COMPACT_LANES > ROWS);
