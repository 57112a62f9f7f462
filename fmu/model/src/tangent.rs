//! Forward sensitivities of the flight: S = dy/dp for the thrust parameters and CD, carried
//! beside the state when the parameter `sensitivities` is on.
//!
//! Between events S follows the variational equations dS/dt = J S + df/dp, with J and df/dp
//! from `linearization.rs`; every thrust parameter acts through the delivered thrust alone,
//! so df/dp = (df/dF) (dF/dp) with dF/dp from `thrust::gradient`. They are taken through the
//! very Runge-Kutta stages of each state step ([`step`], with the tableau of
//! `integrator.rs`), the series' harmonics with their forcing integrated in closed form over
//! the step (`Forcing`): S is a solution of the variational equations of the method's
//! order, no longer the derivative of the computed flight. Their own error estimate
//! ([`error`], [`tolerance`]) proposes a step size of its own ([`next_step_size`]) beside the
//! state's, and the smaller one is taken, so the steps (and h_max, within the integrator's
//! accuracy) differ from a flight without sensitivities. At an event whose time
//! tau moves with the parameters (lift-off from the pad, rail exit, flame-out, the apogee
//! stop) the right-hand side jumps from f- to f+ and S jumps by (f- - f+) dtau/dp (see
//! `Flight::jump`); an event at a fixed time (burn end, a table point) moves nothing. At the
//! apogee vz = 0, so dh_max/dp is S's height row there.
//!
//! Lanes: lane 0 is CD, lanes 1.. the thrust parameters in the order of
//! `thrust::gradient` (a0, a[1..12], b[1..12] for the series; table_F[1..table_n] for the
//! table). The rows are the state components x, z, vx, vz, vy, m. The crossrange velocity's
//! row is taken only out of the launch plane (`Mode::cross`); in the plane it neither moves
//! nor feeds the others. No row is needed for the crossrange position: nothing depends on it.

use crate::dynamics::{self, Forces, Mode, Phase, State, M, VX, VY, VZ, X, Z};
use crate::integrator::{Step, DENSE_WEIGHTS, ERROR_WEIGHTS, STAGES, STAGE_TIMES, TABLEAU};
use crate::linearization;
use crate::params::{Params, ThrustModel, HARMONICS, TABLE_POINTS};
use crate::thrust;

/// Rows of S: the state components that the parameters move (the negative-impulse
/// integral is not among them).
pub const ROWS: usize = 6;
/// The state component of each row.
pub const ROW_OF: [usize; ROWS] = [X, Z, VX, VZ, VY, M];
/// The most lanes: CD and the 64 table values (the series needs 25), padded to a multiple
/// of 4 so that the lane loops run whole AVX2 vectors (lanes beyond those in use stay 0).
pub const LANES: usize = (1 + TABLE_POINTS).next_multiple_of(4);
/// The lane of CD.
pub const CD_LANE: usize = 0;
/// The lanes of a compact [`Work`]: CD and one per row of S (the columns of the state
/// transition matrix, `coast.rs`), padded to a whole AVX2 vector.
pub const COMPACT_LANES: usize = (1 + ROWS).next_multiple_of(4);

/// The forces at each stage of a state step, where the flight recorded them.
pub type StageForces = [Option<Forces>; STAGES];

/// S, rows by lanes (of which the first `lanes(p)` are in use).
pub type Lanes = [[f64; LANES]; ROWS];

/// Scratch space of [`step`]: the stage derivatives and the stage values. Kept across steps
/// by the caller: it is large (24 kB), and zeroing it per step would cost more than the step.
#[repr(align(64))]
pub struct Work {
    k: [Lanes; STAGES],
    stage: Lanes,
    /// dF/dp at the current stage (lanes beyond those in use stay 0); the series' basis
    /// unclipped while [`Forcing`] is on.
    thrust: [f64; LANES],
    /// `k[0]` holds dS/dt at the start of the step about to be taken: after an accepted step
    /// it is that step's last stage (FSAL, [`Work::next_step`]); after a rejected one it is
    /// still right. [`Work::restart`] says it is not (a new start: an event, a jump).
    start_valid: bool,
    forcing: Forcing,
    /// The lanes the last [`step`] took (a multiple of 4, [`Work::lanes_for`]); those beyond
    /// are zero in `k` and `stage`.
    lanes: usize,
    /// A compact work (`coast.rs`): [`COMPACT_LANES`] lanes whatever the thrust model.
    compact: bool,
    /// The mass row of `k[0]`, and of the last stage, is zero: with the closed-form forcing
    /// on, S's mass row is all in G and the stages need not combine it.
    start_mass_zero: bool,
    last_mass_zero: bool,
    /// The last step took the crossrange velocity's row (`Mode::cross`), and the x row (on
    /// the rail).
    cross: bool,
    x_row: bool,
}

/// The part of the thrust lanes' forcing integrated in closed form over the current step.
///
/// A harmonic's lane is forced by b(t) cos(i omega t), with b = df/dF: for the twelfth
/// harmonic of the paper's burn that oscillates with a period of 0.51 s, where the default
/// flight's steps in the burn are 0.3 to 0.5 s long. Over a step from t0, with
/// b0 = b(t0), the steps take S~ = S - G instead of S, where
///
///   G = (b0_vx Psi, b0_vz Psi, b0_vx Phi, b0_vz Phi, b0_vy Phi, b0_m Phi)
///                                                     (rows x, z, vx, vz, vy, m)
///
/// and Phi, Psi are the basis integrated once and twice from t0 (`thrust::basis_integrals`,
/// exact). G(t0) = 0, so S~ = S at the step's start, and S = S~ + G at every stage. S~ is
/// forced by (b(t) - b0) phi(t) and J G alone: b moves slowly (the mass, the flight path),
/// and J G is 1 / (i omega) of the forcing; the mass row, whose b is constant, is then
/// exact. The Runge-Kutta stages are those of the state's step, for S~: S is a consistent
/// approximation of the variational equations' solution of the method's order (no longer
/// the exact derivative of the computed flight).
struct Forcing {
    /// b0 = d(dvx/dt, dvz/dt, dm/dt, dvy/dt)/dF at the step's start; zero when off (the
    /// table, the input, a motor that does not deliver there, omega = 0).
    b0: [f64; 4],
    on: bool,
    /// The basis at the step's start.
    basis0: [f64; LANES],
    /// Phi and Psi at the current stage.
    phi: [f64; LANES],
    psi: [f64; LANES],
    /// 1 / (i omega), i = 1..12.
    inverse_frequency: [f64; HARMONICS],
    /// b at the last stage where the thrust delivers there (else 0): the next step's b0.
    b_last: [f64; 4],
}

impl Forcing {
    fn off() -> Self {
        Self {
            b0: [0.0; 4],
            on: false,
            basis0: [0.0; LANES],
            phi: [0.0; LANES],
            psi: [0.0; LANES],
            inverse_frequency: [0.0; HARMONICS],
            b_last: [0.0; 4],
        }
    }

    /// The closed form is for the series' basis (with a frequency to integrate).
    fn applies(p: &Params) -> bool {
        p.thrust_model == ThrustModel::Fourier && p.omega > 0.0
    }

    /// b where the thrust delivers, else 0.
    fn b(p: &Params, lin: &linearization::Linearization) -> [f64; 4] {
        if Self::applies(p) && lin.delivers {
            [lin.thrust[0], lin.thrust[1], lin.mass_thrust, lin.thrust[2]]
        } else {
            [0.0; 4]
        }
    }

    /// A step that starts afresh, at a point with linearization `lin` and the basis `basis`.
    fn start(&mut self, p: &Params, lin: &linearization::Linearization, basis: &[f64; LANES]) {
        self.b0 = Self::b(p, lin);
        self.on = self.b0 != [0.0; 4];
        (self.phi, self.psi) = ([0.0; LANES], [0.0; LANES]);
        self.basis0 = *basis;
        if Self::applies(p) {
            self.inverse_frequency = std::array::from_fn(|i| 1.0 / ((i + 1) as f64 * p.omega));
        }
    }

    /// Phi and Psi at `tau` into the step (the basis there in `basis`).
    #[inline(always)]
    fn integrate(&mut self, p: &Params, basis: &[f64; LANES], tau: f64) {
        let Self {
            basis0,
            inverse_frequency,
            phi,
            psi,
            ..
        } = self;
        integrals(p, basis0, inverse_frequency, basis, tau, phi, psi);
    }

    /// The forcing's coefficient at a stage with linearization `lin`: b - b0.
    fn coefficient(&self, p: &Params, lin: &linearization::Linearization) -> [f64; 4] {
        let b = Self::b(p, lin);
        if self.on || b != [0.0; 4] {
            std::array::from_fn(|r| b[r] - self.b0[r])
        } else {
            // Off, and the lane forcing as the table's or input's: b dF/dp.
            [lin.thrust[0], lin.thrust[1], lin.mass_thrust, lin.thrust[2]]
        }
    }
}

impl Work {
    pub fn new() -> Self {
        Self {
            k: [[[0.0; LANES]; ROWS]; STAGES],
            stage: [[0.0; LANES]; ROWS],
            thrust: [0.0; LANES],
            start_valid: false,
            forcing: Forcing::off(),
            lanes: 0,
            compact: false,
            start_mass_zero: false,
            last_mass_zero: false,
            cross: false,
            x_row: false,
        }
    }

    /// A work of [`COMPACT_LANES`] lanes, for the transition matrix of `coast.rs`.
    pub fn compact() -> Self {
        Self {
            compact: true,
            ..Self::new()
        }
    }

    /// The lanes a step that ends at `t_end` takes, a multiple of 4: a compact work's
    /// [`COMPACT_LANES`]; else CD's and those of the thrust parameters begun by then
    /// (`thrust::parameters_begun`). The others' sensitivities are zero, and stay zero
    /// until their parameter acts: a table's point acts only from the segment that ends at
    /// it, and the free formulation's 61 points are begun one by one over its burn.
    fn lanes_for(&self, p: &Params, t_end: f64) -> usize {
        if self.compact {
            COMPACT_LANES
        } else {
            (1 + thrust::parameters_begun(p, t_end)).next_multiple_of(4)
        }
    }

    /// S at the end of the last [`step`] into `s`, over the lanes it took (those beyond are
    /// zero in both: a 3 kB copy of all of them at every step was 2 % of a flight).
    pub fn copy_end(&self, s: &mut Lanes) {
        copy_lanes(&self.stage, self.lanes, s);
    }

    /// The last step took the crossrange velocity's row.
    pub fn cross(&self) -> bool {
        self.cross
    }

    /// Whether the last step moved row `r` of S (the others it left as they were): x only
    /// on the rail, vy only out of the launch plane, m not in a compact work (whose lanes
    /// no thrust forces: their mass rows have no derivative).
    pub fn took_row(&self, r: usize) -> bool {
        match r {
            ROW_X => self.x_row,
            ROW_VY => self.cross,
            ROW_M => !self.compact,
            _ => true,
        }
    }

    /// The next step starts where the last one taken by [`step`] ended, in the same mode:
    /// its first stage is that step's last (FSAL), as for the state.
    pub fn next_step(&mut self) {
        let n = self.lanes;
        let (first, rest) = self.k.split_at_mut(1);
        for (first, last) in first[0].iter_mut().zip(&rest[STAGES - 2]) {
            first[..n].copy_from_slice(&last[..n]);
        }
        self.start_valid = true;
        // k[0] was dS~/dt with the step's G; the next step's G starts from zero there, with
        // b0 the last stage's b: dS~/dt differs by the step's dG/dt and the change of b0.
        self.start_mass_zero = self.last_mass_zero;
        let f = &mut self.forcing;
        if f.on || f.b_last != [0.0; 4] {
            let [kx, kz, kvx, kvz, kvy, km] = &mut self.k[0];
            let (phi, basis) = (&f.phi, &self.thrust);
            let d = [0, 1, 2, 3].map(|r| f.b0[r] - f.b_last[r]);
            self.start_mass_zero &= d[2] == 0.0;
            for l in 0..n {
                kx[l] += f.b0[0] * phi[l];
                kz[l] += f.b0[1] * phi[l];
                kvx[l] += d[0] * basis[l];
                kvz[l] += d[1] * basis[l];
                km[l] += d[2] * basis[l];
            }
            if d[3] != 0.0 {
                for l in 0..n {
                    kvy[l] += d[3] * basis[l];
                }
            }
            f.b0 = f.b_last;
            f.on = f.b0 != [0.0; 4];
            f.basis0[..n].copy_from_slice(&basis[..n]);
            f.phi[..n].fill(0.0);
            f.psi[..n].fill(0.0);
        }
    }

    /// The next step starts afresh (its first stage is evaluated).
    pub fn restart(&mut self) {
        self.start_valid = false;
    }

    /// S at the end of the last [`step`] (FSAL: its last stage).
    pub fn end(&self) -> &Lanes {
        &self.stage
    }
}

impl Default for Work {
    fn default() -> Self {
        Self::new()
    }
}

/// The sensitivities of a flight.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(64))]
pub struct Tangent {
    /// S: d(state row) / d(lane), now.
    pub s: Lanes,
    /// d(h_max) / d(lane).
    pub h_max: [f64; LANES],
    /// d(q_max) / d(lane) and d(g_load_max) / d(lane) (`maxima.rs`).
    pub q_max: [f64; LANES],
    pub g_load_max: [f64; LANES],
}

impl Default for Tangent {
    fn default() -> Self {
        Self {
            s: [[0.0; LANES]; ROWS],
            h_max: [0.0; LANES],
            q_max: [0.0; LANES],
            g_load_max: [0.0; LANES],
        }
    }
}

/// Lanes in use for the parameters `p`: CD and the thrust model's parameters.
pub fn lanes(p: &Params) -> usize {
    1 + thrust::parameter_count(p)
}

/// The sensitivity outputs by parameter, from `h_max` in lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gradient {
    pub a0: f64,
    pub a: [f64; HARMONICS],
    pub b: [f64; HARMONICS],
    pub table_f: [f64; TABLE_POINTS],
    pub cd: f64,
}

impl Gradient {
    /// The derivatives by parameter of a quantity whose derivatives by lane are `lanes`;
    /// zero for the parameters the thrust model does not use.
    pub fn of(p: &Params, lanes_of: &[f64; LANES]) -> Self {
        let mut g = Gradient {
            a0: 0.0,
            a: [0.0; HARMONICS],
            b: [0.0; HARMONICS],
            table_f: [0.0; TABLE_POINTS],
            cd: lanes_of[CD_LANE],
        };
        let thrust = &lanes_of[1..lanes(p)];
        match p.thrust_model {
            ThrustModel::Fourier => {
                g.a0 = thrust[0];
                g.a.copy_from_slice(&thrust[1..1 + HARMONICS]);
                g.b.copy_from_slice(&thrust[1 + HARMONICS..]);
            }
            ThrustModel::Table => g.table_f[..thrust.len()].copy_from_slice(thrust),
            ThrustModel::Input => {}
        }
        g
    }
}

/// dF/dp (delivered thrust) per thrust lane at time `t` into `out` (lanes 1..`lanes(p)`):
/// the command's gradient where the thrust follows the command (`delivers`, from the
/// linearization), else 0. Lane 0 (CD) is not written.
#[inline]
pub fn thrust_gradient(p: &Params, t: f64, delivers: bool, out: &mut [f64; LANES]) {
    let n = lanes(p);
    if delivers {
        thrust::gradient(p, t, &mut out[1..n]);
    } else {
        out[1..n].fill(0.0);
    }
}

/// Phi and Psi (into `phi`, `psi`) of the thrust lanes at `tau` into a step whose basis was
/// `basis0` at its start and is `basis` there (`thrust::basis_integrals`).
#[inline(always)]
fn integrals(
    p: &Params,
    basis0: &[f64; LANES],
    inverse_frequency: &[f64; HARMONICS],
    basis: &[f64; LANES],
    tau: f64,
    phi: &mut [f64; LANES],
    psi: &mut [f64; LANES],
) {
    let n = lanes(p);
    thrust::basis_integrals(
        &basis0[1..n],
        &basis[1..n],
        inverse_frequency,
        tau,
        &mut phi[1..n],
        &mut psi[1..n],
    );
}

/// What a stage writes into the thrust lanes' dF/dp.
#[derive(Clone, Copy)]
enum Basis {
    /// dF/dp of the delivered thrust (0 where the motor does not deliver).
    Delivered,
    /// The series' basis, unclipped (the closed-form forcing is on).
    Unclipped,
    /// Nothing: the stage before was at the same time and wrote the unclipped basis.
    Kept,
}

/// What the variational equations need at one stage: the partial derivatives, and dF/dp
/// (written into `thrust`, the lanes in use).
struct Stage {
    lin: linearization::Linearization,
}

impl Stage {
    /// `basis`: what to write into `thrust`.
    fn at(
        p: &Params,
        mode: &Mode,
        t: f64,
        y: &State,
        forces: &Forces,
        basis: Basis,
        thrust: &mut [f64; LANES],
    ) -> Self {
        let lin = linearization::linearize(p, mode, forces, y);
        match basis {
            Basis::Kept => {}
            Basis::Unclipped => thrust_gradient(p, t, true, thrust),
            Basis::Delivered => thrust_gradient(p, t, lin.delivers, thrust),
        }
        Self { lin }
    }

    /// dS~/dt = J S + (b - b0) dF/dp - (the position rows) b0 Phi (+ df/dCD in the CD lane)
    /// at the stage values `s` over `n` lanes (a multiple of 4: the padding lanes are 0 and
    /// stay 0); `coefficient` is b - b0 (`Forcing::coefficient`). With `CLOSED` (the
    /// closed-form forcing `f` is on) `s` holds S~ and is left holding S = S~ + G; without,
    /// S~ = S. The x row (needed only on the rail, for the rail exit's jump) with `x_row`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn derivative<const CLOSED: bool>(
        &self,
        thrust: &[f64; LANES],
        coefficient: [f64; 4],
        f: &Forcing,
        s: &mut Lanes,
        n: usize,
        (x_row, cross): (bool, bool),
        k: &mut Lanes,
    ) {
        let lin = &self.lin;
        let moves = lin.moves;
        let [kx, kz, kvx, kvz, kvy, km] = k;
        let [sx, sz, svx, svz, svy, sm] = s;
        let (b0, phi, psi) = (f.b0, &f.phi[..n], &f.psi[..n]);
        // d(S - G)/dt = moves S_v - b0 Phi = moves S~_v + (moves - 1) b0 Phi: the second
        // term only where the rocket stops moving (against the rail's foot) while it burns.
        let (gx, gz) = ((moves - 1.0) * b0[0], (moves - 1.0) * b0[1]);
        if x_row {
            for l in 0..n {
                kx[l] = moves * svx[l];
                if CLOSED {
                    kx[l] += gx * phi[l];
                    sx[l] += b0[0] * psi[l];
                }
            }
        }
        let (j, c, g) = (&lin.accel, coefficient, &thrust[..n]);
        let (sz, svx, svz, sm) = (&mut sz[..n], &mut svx[..n], &mut svz[..n], &mut sm[..n]);
        if cross {
            // Out of the launch plane: the crossrange velocity's row and column too.
            let svy = &mut svy[..n];
            for l in 0..n {
                let (mut z, mut vx, mut vz, mut m, mut vy) = (sz[l], svx[l], svz[l], sm[l], svy[l]);
                kz[l] = moves * vz;
                if CLOSED {
                    kz[l] += gz * phi[l];
                    z += b0[1] * psi[l];
                    vx += b0[0] * phi[l];
                    vz += b0[1] * phi[l];
                    m += b0[2] * phi[l];
                    vy += b0[3] * phi[l];
                    (sz[l], svx[l], svz[l], sm[l], svy[l]) = (z, vx, vz, m, vy);
                }
                let row = |r: usize| {
                    j[r][0] * z + j[r][1] * vx + j[r][2] * vz + j[r][3] * m + j[r][4] * vy
                };
                kvx[l] = row(0) + c[0] * g[l];
                kvz[l] = row(1) + c[1] * g[l];
                kvy[l] = row(2) + c[3] * g[l];
                km[l] = c[2] * g[l];
            }
            kvx[CD_LANE] += lin.cd[0];
            kvz[CD_LANE] += lin.cd[1];
            kvy[CD_LANE] += lin.cd[2];
            return;
        }
        for l in 0..n {
            let (mut z, mut vx, mut vz, mut m) = (sz[l], svx[l], svz[l], sm[l]);
            kz[l] = moves * vz;
            if CLOSED {
                kz[l] += gz * phi[l];
                z += b0[1] * psi[l];
                vx += b0[0] * phi[l];
                vz += b0[1] * phi[l];
                m += b0[2] * phi[l];
                (sz[l], svx[l], svz[l], sm[l]) = (z, vx, vz, m);
            }
            kvx[l] = j[0][0] * z + j[0][1] * vx + j[0][2] * vz + j[0][3] * m + c[0] * g[l];
            kvz[l] = j[1][0] * z + j[1][1] * vx + j[1][2] * vz + j[1][3] * m + c[1] * g[l];
            km[l] = c[2] * g[l];
        }
        kvx[CD_LANE] += lin.cd[0];
        kvz[CD_LANE] += lin.cd[1];
    }
}

/// out = s + h sum_j row[j] k[j], row by row (`rows`) over the lanes in use: the stage
/// values of the tableau row `row` (`J` its nonzero coefficients).
#[inline(always)]
fn combine<const J: usize>(
    s: &Lanes,
    k: &[Lanes; STAGES],
    row: &[f64],
    h: f64,
    n: usize,
    rows: std::ops::Range<usize>,
    out: &mut Lanes,
) {
    // (Plain loops over the fixed-size arrays, not `array::from_fn` of slices: in the FMU's
    // build, with whole-program LTO, those were not inlined, and the loop below then ran
    // with bounds checks and without vectors: 30 % more instructions in this kernel.)
    let mut c = [0.0; J];
    for j in 0..J {
        c[j] = h * row[j];
    }
    let n = n.min(LANES);
    for r in rows {
        for l in 0..n {
            let mut acc = s[r][l];
            for j in 0..J {
                acc += c[j] * k[j][r][l];
            }
            out[r][l] = acc;
        }
    }
}

/// Take the sensitivities `s` through the state step `step` (taken in mode `mode`): the
/// result is `work.end()`.
///
/// The lane loops are most of a flight with sensitivities: on a CPU with AVX2 they run in a
/// copy of this function compiled for it (4 lanes per instruction instead of SSE2's 2; the
/// FMU is built for baseline x86-64, so the choice is made at run time).
pub fn step(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        unsafe { step_avx2(p, mode, step, forces, s, work) };
        return;
    }
    step_body(p, mode, step, forces, s, work);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn step_avx2(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    step_body(p, mode, step, forces, s, work);
}

/// The same Runge-Kutta stages as the state's step, for the linear system of S: the stage
/// values S_i = S + h sum_j a_ij K_j and derivatives K_i at the state's stage points; the
/// result is the derivative of the step's result (for its step size).
#[inline(always)]
fn step_body(
    p: &Params,
    mode: &Mode,
    step: &Step<{ dynamics::N }>,
    forces: &StageForces,
    s: &Lanes,
    work: &mut Work,
) {
    let n = work.lanes_for(p, step.t + step.h);
    let Work {
        k,
        stage: si,
        thrust,
        start_valid,
        forcing,
        lanes: lanes_taken,
        start_mass_zero,
        last_mass_zero,
        cross: cross_taken,
        x_row: x_row_taken,
        compact: _,
    } = work;
    if n < *lanes_taken {
        // Fewer lanes than the last step: not expected (steps end at the table's points, so
        // the lanes only grow), but then the lanes it leaves are zero again, as S is there.
        for rows in k.iter_mut().chain(std::iter::once(&mut *si)) {
            for row in rows.iter_mut() {
                row[n..*lanes_taken].fill(0.0);
            }
        }
    }
    *lanes_taken = n;
    *cross_taken = mode.cross;
    let stage = |i: usize, basis: Basis, thrust: &mut [f64; LANES]| {
        let t = step.t + STAGE_TIMES[i] * step.h;
        let y = &step.stages[i];
        // The forces the state's step computed there (recomputed if it did not say).
        let f = forces[i].unwrap_or_else(|| dynamics::forces(p, *mode, t, y));
        Stage::at(p, mode, t, y, &f, basis, thrust)
    };
    let h = step.h;
    // S's x row matters only on the rail (its exit's time depends on it); elsewhere it is
    // left as it was, and four rows are taken through the stages. The vy row only out of the
    // launch plane.
    let x_row = mode.phase == Phase::Rail;
    let cross = mode.cross;
    *x_row_taken = x_row;
    let first_row = if x_row { ROW_X } else { ROW_Z };
    if !x_row {
        si[ROW_X] = s[ROW_X];
    }
    if !cross {
        si[ROW_VY] = s[ROW_VY];
    }
    let rows = (x_row, cross);
    if !*start_valid {
        // The basis at the start, unclipped, in case the closed form is on (it is not where
        // the motor does not deliver: then dF/dp, which is 0).
        let applies = Forcing::applies(p);
        let basis = if applies {
            Basis::Unclipped
        } else {
            Basis::Delivered
        };
        let at = stage(0, basis, thrust);
        forcing.start(p, &at.lin, thrust);
        if applies && !forcing.on {
            thrust_gradient(p, step.t, at.lin.delivers, thrust);
        }
        // (A copy of S as the first stage's values: only after an event.)
        *si = *s;
        let c = forcing.coefficient(p, &at.lin);
        at.derivative::<false>(thrust, c, forcing, si, n, rows, &mut k[0]);
        *start_valid = true;
        *start_mass_zero = c[2] == 0.0;
    }
    // While the mass rows of the stages so far are zero, the stage's mass row is S's.
    let mut mass_zero = *start_mass_zero;
    for i in 1..STAGES {
        let row = &TABLEAU[i - 1];
        // The rows taken: from the first to vz, vy out of the plane, m unless it is S's.
        // (A loop, not a closure: a closure inside `step_avx2` is compiled without AVX2,
        // which cost a quarter more instructions per flight with sensitivities.)
        let last = if cross { ROW_VY + 1 } else { ROW_VY };
        let ranges = if mass_zero || cross {
            [first_row..if mass_zero { last } else { ROWS }, 0..0]
        } else {
            [first_row..ROW_VY, ROW_M..ROWS]
        };
        for rows in ranges.into_iter().filter(|r| !r.is_empty()) {
            match i {
                1 => combine::<1>(s, k, row, h, n, rows, si),
                2 => combine::<2>(s, k, row, h, n, rows, si),
                3 => combine::<3>(s, k, row, h, n, rows, si),
                4 => combine::<4>(s, k, row, h, n, rows, si),
                5 => combine::<5>(s, k, row, h, n, rows, si),
                _ => combine::<6>(s, k, row, h, n, rows, si),
            }
        }
        if mass_zero {
            si[ROW_M][..n].copy_from_slice(&s[ROW_M][..n]);
        }
        let (_, rest) = k.split_at_mut(i);
        // The last two stages are both at the step's end: their basis and integrals agree.
        let same_time = STAGE_TIMES[i] == STAGE_TIMES[i - 1];
        let basis = match (forcing.on, same_time) {
            (false, _) => Basis::Delivered,
            (true, false) => Basis::Unclipped,
            (true, true) => Basis::Kept,
        };
        let at = stage(i, basis, thrust);
        let c = forcing.coefficient(p, &at.lin);
        if forcing.on {
            if !same_time {
                forcing.integrate(p, thrust, STAGE_TIMES[i] * h);
            }
            at.derivative::<true>(thrust, c, forcing, si, n, rows, &mut rest[0]);
        } else {
            at.derivative::<false>(thrust, c, forcing, si, n, rows, &mut rest[0]);
        }
        mass_zero &= c[2] == 0.0;
        if i == STAGES - 1 {
            forcing.b_last = Forcing::b(p, &at.lin);
            *last_mass_zero = c[2] == 0.0;
        }
    }
}

/// The relative tolerance of the sensitivities' error control for the state's `rtol`:
/// 3e5 rtol, at most 1e-2. Looser than the state's because only h_max's derivatives are
/// published and an optimizer needs them to a few digits. Measured with
/// `examples/accuracy_sweep.rs --sensitivities` (the paper's rocket at 0.99 of the neutral a0,
/// against rel_tol 1e-13) at the default rel_tol 1e-8: the thrust derivatives within 5.4e-5
/// of the largest in 48 steps (40 without sensitivities); 5e5 rtol gave 7.5e-5 in 45 steps,
/// 1e6 5.2e-4 in 44. Before the closed-form forcing, 1e6 rtol gave 7.9e-5 in 56 steps. At
/// 1e-13 the tolerance is 3e-8, and the central-difference tests agree to 1e-6
/// (tests/sensitivities.rs, docs/sensitivities.md).
pub fn tolerance(rtol: f64) -> f64 {
    (3e5 * rtol).min(1e-2)
}

/// The step size the sensitivities' error `error` (scaled to their tolerance) proposes after
/// a step of size `h`: the elementary rule h (0.8 / error)^(1/5), within 0.2 h and 10 h (at
/// most h after a rejection; `integrator::elementary_step_size`). Their safety factor is 0.8, not the state's 0.9: the error of
/// a harmonic's lane whose forcing the step does not resolve varies with the phase, not
/// only with h, and the state's predictive controller, fed with it, had the default flight
/// reject 5 steps in the burn (2 with this rule; `examples/accuracy_sweep.rs`).
pub fn next_step_size(h: f64, error: f64, after_rejection: bool) -> f64 {
    crate::integrator::elementary_step_size(0.8, h, error, after_rejection)
}

/// The error estimate of the sensitivities' step from `s` (after [`step`]), on the scale
/// of `rtol`, for the rows of height and vertical velocity (the apogee's sensitivity is the
/// height row; the other rows feed it through the vertical velocity): relative to each
/// lane's own size, per group of rows (position, velocity, mass: a vector's rows weighted by
/// its length, as the state's), with a floor of 1e-3 of the largest lane of its kind (thrust
/// parameters, CD) so that a sensitivity a thousand times smaller than the others is not
/// resolved to rtol of itself.
/// `e` is scratch space (kept by the caller: zeroing it per step was 3 % of a flight).
pub fn error(h: f64, s: &Lanes, rtol: f64, work: &Work, e: &mut ErrorRows) -> f64 {
    error_rows(h, work, e);
    error_of(s, work.end(), e, work.lanes, work.cross, rtol)
}

/// The rows of the error estimate, h sum_j e_j K_j, lane by lane: z, vz, and out of the
/// launch plane (`Work::cross`) vy and vx (the rows [`error_of`] weighs).
pub type ErrorRows = [[f64; LANES]; 4];

/// The rows of [`error_of`] of the step just taken by `work` into `e`, over its lanes (the
/// others, and the rows out of the plane in it, are left as they were).
pub fn error_rows(h: f64, work: &Work, e: &mut ErrorRows) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        unsafe { error_rows_avx2(h, work, e) };
        return;
    }
    error_rows_body(h, work, e);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn error_rows_avx2(h: f64, work: &Work, e: &mut ErrorRows) {
    error_rows_body(h, work, e);
}

#[inline(always)]
fn error_rows_body(h: f64, work: &Work, e: &mut ErrorRows) {
    let n = work.lanes.min(LANES);
    let mut w = [0.0; STAGES];
    for (w, e) in w.iter_mut().zip(ERROR_WEIGHTS) {
        *w = h * e;
    }
    let taken = if work.cross { 4 } else { 2 };
    for (e, &row) in e.iter_mut().zip(&ERROR_ROWS).take(taken) {
        let e = &mut e[..n];
        e.fill(0.0);
        for (j, k) in work.k.iter().enumerate() {
            for (e, k) in e.iter_mut().zip(&k[row][..n]) {
                *e += w[j] * k;
            }
        }
    }
}

/// The rows of S that [`error_rows`] holds, in its order.
const ERROR_ROWS: [usize; 4] = [ROW_Z, ROW_VZ, ROW_VY, ROW_VX];

/// The error of [`error`] from its rows `e` (of the step from `s` to `s_new`) over the
/// first `n` lanes (a multiple of 4), `cross` out of the launch plane.
pub fn error_of(s: &Lanes, s_new: &Lanes, e: &ErrorRows, n: usize, cross: bool, rtol: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above.
        return unsafe { error_of_avx2(s, s_new, e, n, cross, rtol) };
    }
    error_of_body(s, s_new, e, n, cross, rtol)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn error_of_avx2(
    s: &Lanes,
    s_new: &Lanes,
    e: &ErrorRows,
    n: usize,
    cross: bool,
    rtol: f64,
) -> f64 {
    error_of_body(s, s_new, e, n, cross, rtol)
}

#[inline(always)]
#[allow(clippy::needless_range_loop)] // lane l of several arrays, in chunks of 4 (a vector)
fn error_of_body(s: &Lanes, s_new: &Lanes, e: &ErrorRows, n: usize, cross: bool, rtol: f64) -> f64 {
    const V: usize = 4;
    let n = n.min(LANES);
    // 1 for the thrust lanes, 0 for CD's: the floors differ by kind.
    let thrust = |l: usize| f64::from(u8::from(l != CD_LANE));
    // The size of each lane's position and velocity vectors (rows x, z and vx, vz): the
    // largest component at either end of the step; and the largest thrust lane's.
    let mut sizes = [[0.0; LANES]; 2];
    let mut largest = [[0.0f64; V]; 2];
    for (g, (a, b)) in [(ROW_X, ROW_Z), (ROW_VX, ROW_VZ)].into_iter().enumerate() {
        for c in 0..n / V {
            for i in 0..V {
                let l = c * V + i;
                let start = s[a][l].abs().max(s[b][l].abs());
                let end = s_new[a][l].abs().max(s_new[b][l].abs());
                let size = start.max(end);
                sizes[g][l] = size;
                largest[g][i] = at_least(largest[g][i], size * thrust(l));
            }
        }
    }
    // Floors: 1e-3 of the largest lane of each kind (CD, thrust parameters). With 1e-2 the
    // default flight took 144 steps instead of 156 at rel_tol 1e-10, but a clipped curve that
    // flames out had derivatives 1e-3 of the largest 2.5e-5 of it off
    // (tests/python/test_sensitivities.py).
    let mut floors = [0.0; 2];
    for (floor, m) in floors.iter_mut().zip(&largest) {
        *floor = 1e-3 * at_least(at_least(m[0], m[1]), at_least(m[2], m[3]));
    }
    let mut worst = [0.0f64; V];
    // Out of the launch plane the crossrange velocity's row too, weighted as the velocity's:
    // the path maxima depend on it (with the planar rows alone a turning crosswind's
    // dg_load_max/da[9] was 2.7e-5 off at rel_tol 1e-13, tests/sensitivities.rs).
    let groups = [0, 1, 1, 1];
    let taken = if cross { 4 } else { 2 };
    for c in 0..n / V {
        for i in 0..V {
            let l = c * V + i;
            let mut q = 0.0;
            for (e, &g) in e.iter().zip(&groups).take(taken) {
                let size = sizes[g][l];
                let floor = thrust(l) * floors[g] + (1.0 - thrust(l)) * 1e-3 * size;
                let e = e[l] / (rtol * (size + floor) + f64::MIN_POSITIVE);
                q += e * e;
            }
            worst[i] = at_least(worst[i], q);
        }
    }
    // (The sum of squares over the rows, the largest over the lanes, halved: in the plane
    // the mean over z and vz. NaN stays NaN.)
    let error = (worst.into_iter().fold(0.0, at_least) / 2.0).sqrt();
    if error.is_nan() {
        f64::INFINITY
    } else {
        error
    }
}

/// The larger of `a` and `b`, `b` if it is NaN: a compare and a blend, which run in vectors
/// (a fold of `f64::max` over the lanes was a chain of scalar compares, a third of [`error`]'s
/// time under perf).
#[inline(always)]
fn at_least(a: f64, b: f64) -> f64 {
    if b <= a {
        a
    } else {
        b
    }
}

/// The rows `rows` of S at `t + theta h` inside the step just taken from `s` by [`step`]
/// (the others zero): the continuous extension of `Step::at`, lane by lane. Only rows the
/// step took (z, vx, vz always; vy out of the launch plane; m) are right; the x row is not.
pub fn rows_at(
    p: &Params,
    step: &Step<{ dynamics::N }>,
    s: &Lanes,
    theta: f64,
    work: &Work,
    rows: &[usize],
) -> Lanes {
    let (k, h, t1) = (&work.k, step.h, 1.0 - theta);
    // The interpolant is S~'s; S = S~ + G (`Forcing`): rows z of b0_vz Psi, vx, vz, vy and m
    // of b0 Phi.
    let f = &work.forcing;
    let (mut phi, mut psi) = ([0.0; LANES], [0.0; LANES]);
    if f.on {
        let mut basis = [0.0; LANES];
        thrust_gradient(p, step.t + theta * h, true, &mut basis);
        let tau = theta * h;
        integrals(
            p,
            &f.basis0,
            &f.inverse_frequency,
            &basis,
            tau,
            &mut phi,
            &mut psi,
        );
    }
    let mut out = [[0.0; LANES]; ROWS];
    let n = work.lanes.min(LANES);
    for &r in rows {
        // G's coefficient and basis integral for this row, at theta and at the step's end.
        let (b, g, g_end) = match r {
            ROW_Z => (f.b0[1], &psi, &f.psi),
            ROW_VX => (f.b0[0], &phi, &f.phi),
            ROW_VZ => (f.b0[1], &phi, &f.phi),
            ROW_VY => (f.b0[3], &phi, &f.phi),
            ROW_M => (f.b0[2], &phi, &f.phi),
            _ => (0.0, &phi, &f.phi),
        };
        for l in 0..n {
            let y0 = s[r][l];
            let y1 = work.end()[r][l] - b * g_end[l];
            let dy = y1 - y0;
            let bspl = h * k[0][r][l] - dy;
            let r4 = dy - h * k[STAGES - 1][r][l] - bspl;
            let r5 = h
                * (0..STAGES)
                    .map(|j| DENSE_WEIGHTS[j] * k[j][r][l])
                    .sum::<f64>();
            out[r][l] = y0 + theta * (dy + t1 * (bspl + theta * (r4 + t1 * r5))) + b * g[l];
        }
    }
    out
}

/// The first `n` lanes of every row of `from` into `to`.
pub fn copy_lanes(from: &Lanes, n: usize, to: &mut Lanes) {
    let n = n.min(LANES);
    for (to, from) in to.iter_mut().zip(from) {
        to[..n].copy_from_slice(&from[..n]);
    }
}

/// S += (f- - f+) dtau/dp, the jump at an event at time tau(p), lane by lane.
pub fn jump(s: &mut Lanes, before: &State, after: &State, dtau: &[f64; LANES]) {
    for (row, &i) in s.iter_mut().zip(&ROW_OF) {
        let df = before[i] - after[i];
        for (x, d) in row.iter_mut().zip(dtau) {
            *x += df * d;
        }
    }
}

/// Rows used by the event functions.
pub const ROW_X: usize = 0;
pub const ROW_Z: usize = 1;
pub const ROW_VX: usize = 2;
pub const ROW_VZ: usize = 3;
pub const ROW_VY: usize = 4;
pub const ROW_M: usize = 5;

const _: () = assert!(ROW_OF[ROW_X] == X && ROW_OF[ROW_Z] == Z && ROW_OF[ROW_M] == M);
const _: () = assert!(ROW_OF[ROW_VX] == VX && ROW_OF[ROW_VZ] == VZ && ROW_OF[ROW_VY] == VY);
