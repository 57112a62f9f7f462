//! One flight from ignition to ground impact: the integrator loop, the events that end a
//! step (lift-off, rail exit, burn end, flame-out, ISA layer bases, wind profile points, CD
//! table Mach numbers, thrust table points, impact),
//! apogee location, and the outputs. Plain data (`Copy`): a saved state is a copy of it.

use std::cell::RefCell;

use crate::atmosphere::{layer_base, layer_of, LAYERS};
use crate::coast::Sensitivities;
use crate::dynamics::{self, Forces, Mode, Phase, State, M, N, NEG_IMPULSE, VX, VY, VZ, X, Y, Z};
use crate::hybrid::{Event, Milestone};
use crate::integrator::{self, Step, Tolerance};
use crate::params::{
    AfterImpact, ChuteTrigger, DragModel, Params, ThrustModel, CD_TABLE_POINTS, CHUTES, WIND_POINTS,
};
use crate::peaks::{self, Peaks};
use crate::recovery::Chutes;
use crate::tangent::{self, Tangent, LANES};
use crate::{aero, maxima, piecewise, thrust, wind};

/// The largest step the integrator may take, s. The coast is smooth; this only keeps an
/// event function from changing sign twice inside one step.
const MAX_STEP: f64 = 10.0;

/// The most integrator steps (accepted and rejected) one `advance` may take: one to two
/// seconds of CPU. A flight needs a few hundred; without a bound a host's single step request
/// could run for days (a Fourier series at omega = 1e6 rad/s over a long burn, or a
/// vacuum coast of 1e12 s at `MAX_STEP`), which to the host is a hang.
pub const MAX_STEPS_PER_ADVANCE: u64 = 2_000_000;

/// Work counters, for benchmarks and for the integrator's accuracy-versus-cost curve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub rhs_evaluations: u64,
    pub accepted_steps: u64,
    pub rejected_steps: u64,
}

/// How `advance` ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The requested time was reached.
    Reached,
    /// The flight ended at `Flight::t`, before the requested time: ground impact (with
    /// `after_impact = end`), or apogee with `end_at_apogee`.
    Ended,
}

/// Why a flight ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// Ground impact (with `after_impact = end`; with `rest` the flight goes on in time).
    Impact,
    /// The apogee, with `end_at_apogee`.
    Apogee,
}

impl std::fmt::Display for End {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            End::Impact => "ground impact",
            End::Apogee => "apogee (end_at_apogee)",
        })
    }
}

/// Why the integration could not continue.
#[derive(Clone, Debug, PartialEq)]
pub enum FlightError {
    StepSizeUnderflow {
        t: f64,
        h: f64,
    },
    NotFinite {
        t: f64,
    },
    /// `MAX_STEPS_PER_ADVANCE` steps did not reach the requested time.
    TooManySteps {
        t: f64,
        t_end: f64,
    },
}

impl std::fmt::Display for FlightError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Self::StepSizeUnderflow { t, h } => write!(
                f,
                "the integrator's step size fell to {h:e} s at t = {t} s (tolerance too tight \
                 for double precision, or the equations are not smooth there)"
            ),
            Self::NotFinite { t } => write!(f, "the state became NaN or infinite at t = {t} s"),
            Self::TooManySteps { t, t_end } => write!(
                f,
                "{MAX_STEPS_PER_ADVANCE} integrator steps reached only t = {t} s of the \
                 requested {t_end} s (the thrust varies too fast for the integrator, e.g. a \
                 large omega; or the communication step is far longer than the flight): use \
                 shorter communication steps"
            ),
        }
    }
}

/// The parts of a [`Mode`] that depend on the parameters alone, computed once per `advance`
/// (two `sin_cos` and a scan of the harmonics were 5 % of a flight's instructions when they
/// were taken at every step, callgrind on the `profile_flight` example; the wind's points in
/// the launch frame take a `sin_cos` each).
pub(crate) struct Setup {
    angles: dynamics::Angles,
    harmonics: usize,
    wind: wind::Frame,
    /// The wind crosses the launch plane somewhere.
    cross: bool,
}

impl Setup {
    pub(crate) fn of(p: &Params) -> Self {
        let wind = wind::Frame::of(p);
        Self {
            angles: dynamics::Angles::of(p),
            harmonics: thrust::harmonics_in_use(p),
            cross: wind.crosses(),
            wind,
        }
    }
}

/// The values a host reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    pub h: f64,
    pub altitude: f64,
    /// Horizontal distance from the pad, m.
    pub r: f64,
    /// Position from the pad, m: east and north, and along the launch azimuth and to its
    /// right.
    pub east: f64,
    pub north: f64,
    pub downrange: f64,
    pub crossrange: f64,
    /// Velocity to the right of the launch azimuth, m/s.
    pub vy: f64,
    /// East and north of the highest point so far, m.
    pub apogee_east: f64,
    pub apogee_north: f64,
    /// Deployment time of each recovery device (0 before), s; how many have deployed.
    pub t_deploy: [f64; CHUTES],
    pub chutes_deployed: i32,
    pub v: f64,
    pub gamma: f64,
    pub vx: f64,
    pub vz: f64,
    pub m: f64,
    pub f: f64,
    pub d: f64,
    pub q: f64,
    pub rho: f64,
    pub mach: f64,
    pub accel: f64,
    pub h_max: f64,
    pub t_apogee: f64,
    pub apogee_reached: bool,
    pub fuel_used: f64,
    pub fuel_remaining: f64,
    pub impulse: f64,
    pub negative_impulse: f64,
    pub q_max: f64,
    pub mach_max: f64,
    pub g_load_max: f64,
    pub v_rail: f64,
    pub landed: bool,
    /// Time of ground contact and the speed then; 0 before.
    pub t_impact: f64,
    pub v_impact: f64,
    /// dh_max/dp, dq_max/dp and dg_load_max/dp, with `sensitivities` on (zero otherwise).
    pub dh_max: tangent::Gradient,
    pub dq_max: tangent::Gradient,
    pub dg_load_max: tangent::Gradient,
    /// The state's time derivatives (`hybrid::STATE_NAMES`); zero once the flight has ended.
    pub der: State,
}

impl Outputs {
    /// At rest on the ground: no speed and no forces (the position, the maxima and the
    /// impact's time and speed stay).
    fn at_rest_if(mut self, rest: bool) -> Self {
        if rest {
            (self.f, self.d, self.q, self.mach, self.accel) = (0.0, 0.0, 0.0, 0.0, 0.0);
            (self.v, self.vx, self.vz, self.vy, self.gamma) = (0.0, 0.0, 0.0, 0.0, 0.0);
        }
        self
    }
}

/// Values of a step that the event search would otherwise evaluate again: the Mach number at
/// its two ends, and the thrust command at every stage.
struct StepEnds {
    mach: (f64, f64),
    command: [f64; integrator::STAGES],
}

/// The forces of the right-hand side's evaluations at each stage of the step being taken:
/// the last one gives the maxima's values at a step's end without another evaluation
/// (peaks.rs), the thrust commands the series' zero crossings, and the sensitivities need
/// them all (recomputing them cost a pow per stage). `next` is the stage the next
/// evaluation fills (evaluations beyond the step's stages, such as `initial_step`'s trial,
/// go to the last slot).
#[derive(Default)]
struct StageRecord {
    forces: [Option<Forces>; integrator::STAGES],
    next: usize,
}

impl StageRecord {
    fn note(&mut self, forces: Forces) {
        self.forces[self.next.min(integrator::STAGES - 1)] = Some(forces);
        self.next += 1;
    }

    /// Before a step: its first stage is k1, whose forces are `k1`.
    fn begin_step(&mut self, k1: Forces) {
        (self.forces[0], self.next) = (Some(k1), 1);
    }

    /// The forces of the last evaluation.
    fn last(&self) -> Forces {
        let i = self.next.clamp(1, integrator::STAGES) - 1;
        self.forces[i].expect("set by the last evaluation")
    }

    fn commands(&self) -> [f64; integrator::STAGES] {
        self.forces.map(|f| f.map_or(0.0, |f| f.command))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flight {
    /// Time since ignition, s.
    pub t: f64,
    pub y: State,
    pub phase: Phase,
    pub flamed_out: bool,
    /// ISA layer the air formula is held to.
    pub layer: usize,
    /// Step size the controller proposes next; 0 before the first step.
    pub h_next: f64,
    /// The step-size controller's history (kept across calls of `advance`, so that a host's
    /// communication points change only the steps they shorten).
    pub controller: integrator::Controller,
    /// Highest altitude so far and when it was reached.
    pub h_max: f64,
    pub t_h_max: f64,
    /// The vertical velocity has crossed zero downwards in free flight.
    pub apogee_reached: bool,
    pub stats: Stats,
    /// Largest q, Mach number and g-load so far.
    pub peaks: Peaks,
    /// Speed at rail exit (without a rail: at lift-off), m/s; 0 before.
    pub v_rail: f64,
    /// The vehicle has hit the ground.
    pub landed: bool,
    /// Time of ground contact (since ignition) and the speed then; 0 before.
    pub t_impact: f64,
    pub v_impact: f64,
    /// Downrange and crossrange of the highest point so far, m.
    pub apogee_xy: (f64, f64),
    /// The recovery devices' trigger and deployment times.
    pub chutes: Chutes,
    /// Wind profile segment and CD table segment the wind and CD formulas are held to.
    pub wind_segment: usize,
    pub cd_segment: usize,
    /// The sensitivities dy/dp and dh_max/dp (`tangent.rs`); zero unless `sensitivities`.
    pub tangent: Tangent,
    /// Time of the last event a Model Exchange host let the flight handle (`hybrid.rs`):
    /// there, between events, the motor is on or off as it was at that time, as the
    /// standard's frozen relations require (a host evaluates the right-hand side at a time
    /// event's time before it handles the event). Unused by co-simulation, which holds the
    /// whole mode over each step.
    pub t_event: f64,
}

impl Flight {
    /// At ignition: on the pad, velocity V0 along gamma0 (used from lift-off on).
    pub fn new(p: &Params) -> Self {
        let (s, c) = p.gamma0.sin_cos();
        Self {
            t: 0.0,
            y: [0.0, 0.0, p.v0 * c, p.v0 * s, p.m0, 0.0, 0.0, 0.0],
            phase: Phase::Pad,
            flamed_out: false,
            layer: layer_of(dynamics::isa_altitude(p, 0.0)),
            h_next: 0.0,
            controller: integrator::Controller::default(),
            h_max: 0.0,
            t_h_max: 0.0,
            apogee_reached: false,
            stats: Stats::default(),
            peaks: Peaks::default(),
            v_rail: 0.0,
            landed: false,
            t_impact: 0.0,
            v_impact: 0.0,
            apogee_xy: (0.0, 0.0),
            chutes: Chutes::default(),
            wind_segment: wind::segment_of(p, 0.0),
            cd_segment: 0,
            tangent: Tangent::default(),
            t_event: 0.0,
        }
        .with_cd_segment(p)
    }

    fn with_cd_segment(mut self, p: &Params) -> Self {
        let f = dynamics::forces(p, self.mode(p), self.t, &self.y);
        self.cd_segment = aero::segment_of(p, f.mach());
        self
    }

    /// What is switched on from now until the next event.
    pub fn mode(&self, p: &Params) -> Mode {
        self.mode_with(p, &Setup::of(p))
    }

    /// [`Flight::mode`] with the parts that depend on the parameters only computed once.
    pub(crate) fn mode_with(&self, p: &Params, setup: &Setup) -> Mode {
        Mode {
            phase: self.phase,
            thrust_on: self.thrust_on_at(p, self.t),
            layer: self.layer,
            angles: setup.angles,
            harmonics: setup.harmonics,
            wind_segment: self.wind_segment,
            wind: setup.wind.segment(self.wind_segment),
            chute_area: self.chutes.area(p, self.t),
            cross: setup.cross || self.y[VY] != 0.0,
            cd_segment: self.cd_segment,
        }
    }

    /// The motor will not burn again: it flamed out, or the burn window or the table has
    /// ended.
    pub(crate) fn motor_done(&self, p: &Params) -> bool {
        self.flamed_out || self.t >= p.t_burn || self.t >= thrust::window(p).end
    }

    /// The motor may burn at time `t`: inside the burn window, propellant left.
    pub(crate) fn thrust_on_at(&self, p: &Params, t: f64) -> bool {
        !self.flamed_out && t < p.t_burn && thrust::window(p).contains(&t)
    }

    /// The end of the current smooth stretch in time: burn end, a table point, or a change
    /// of the recovery devices' drag area.
    fn time_limit(&self, p: &Params, t_end: f64) -> f64 {
        let t_end = if p.chute_n > 0 {
            t_end.min(self.chutes.next_time(p, self.t))
        } else {
            t_end
        };
        // After a flame-out the motor stays off: t_burn and the table's points change
        // nothing (a neutral curve flames out within rounding before t_burn, and the limit
        // then cost a step of 4e-15 s).
        if self.flamed_out || self.t >= p.t_burn {
            return t_end;
        }
        t_end.min(p.t_burn).min(thrust::next_breakpoint(p, self.t))
    }

    /// The motor's end (flame-out, or the burn end first): devices waiting for it are
    /// triggered.
    pub(crate) fn motor_ends(&mut self, p: &Params, log: &mut impl FnMut(Milestone)) {
        if p.chute_n > 0 {
            self.chutes.trigger_all(p, ChuteTrigger::Burnout, self.t);
            self.deploy_due(p, log);
        }
    }

    /// Deploy the devices whose delay has run out now; whether any did.
    pub(crate) fn deploy_due(&mut self, p: &Params, log: &mut impl FnMut(Milestone)) -> bool {
        let (t, h, speed) = (self.t, self.y[Z], self.ground_speed());
        self.chutes.deploy_due(p, t, |k| {
            log(Milestone::Deploy {
                device: k + 1,
                t,
                h,
                speed,
            })
        })
    }

    /// The apogee's position is the current one (with the highest altitude just set).
    fn note_apogee_position(&mut self, y: &State) {
        self.apogee_xy = (y[X], y[Y]);
    }

    /// Lift off now if the thrust already exceeds the weight (checked at every step start,
    /// so a host may change the thrust parameters before the first step).
    fn check_liftoff_now(&mut self, p: &Params, log: &mut impl FnMut(Milestone)) {
        if self.phase == Phase::Pad {
            let mode = self.mode(p);
            let f = dynamics::forces(p, mode, self.t, &self.y);
            if dynamics::liftoff_margin(p, &mode, &f, self.y[M]) > 0.0 {
                self.lift_off(p);
                log(Milestone::Liftoff { t: self.t });
            }
        }
    }

    /// An event leaves the state within rounding of a layer base, on either side. Should the
    /// flight then turn around there, the directional crossing would never be seen: take the
    /// layer from the altitude once it is clearly (1 mm) inside another one.
    fn resync_layer(&mut self, p: &Params) -> bool {
        let h = dynamics::isa_altitude(p, self.y[Z]);
        let actual = layer_of(h);
        if actual != self.layer && (h - layer_base(actual.max(self.layer))).abs() > 1e-3 {
            self.layer = actual;
            return true;
        }
        false
    }

    /// The same for the wind profile's segment (1 mm, `piecewise::resync`).
    fn resync_wind(&mut self, p: &Params) -> bool {
        let fresh = piecewise::resync(wind::table(p).0, self.y[Z], self.wind_segment, 1e-3);
        fresh.map(|k| self.wind_segment = k).is_some()
    }

    /// The same for the CD table's segment, from the Mach number now (1e-9).
    fn resync_cd(&mut self, p: &Params, mach: f64) -> bool {
        if p.drag_model != DragModel::MachTable {
            return false;
        }
        let fresh = piecewise::resync(aero::table(p).0, mach, self.cd_segment, 1e-9);
        fresh.map(|k| self.cd_segment = k).is_some()
    }

    /// A recovery device has deployed: the flight is under a canopy, with the tolerance
    /// [`descent_rtol`] and its steps held inside DOPRI5's stability interval.
    pub(crate) fn under_canopy(&self, p: &Params) -> bool {
        p.chute_n > 0 && self.chutes.count() > 0
    }

    pub(crate) fn lift_off(&mut self, p: &Params) {
        self.phase = if p.rail_length > 0.0 {
            Phase::Rail
        } else {
            self.v_rail = self.ground_speed();
            Phase::Free
        };
    }

    pub(crate) fn ground_speed(&self) -> f64 {
        let y = &self.y;
        (y[VX] * y[VX] + y[VZ] * y[VZ] + y[VY] * y[VY]).sqrt()
    }

    /// Integrate to `t_end` (time since ignition), or to ground impact if that comes first.
    /// After ground impact with `after_impact = rest` the flight stays at the impact (its
    /// time too, so the outputs are those of the impact) and every later `advance` has
    /// reached its time.
    pub fn advance(&mut self, p: &Params, rtol: f64, t_end: f64) -> Result<Outcome, FlightError> {
        self.advance_logged(p, rtol, t_end, &mut |_| {})
    }

    /// [`Flight::advance`], reporting every flight event to `log` once, in time order.
    pub fn advance_logged(
        &mut self,
        p: &Params,
        rtol: f64,
        t_end: f64,
        log: &mut impl FnMut(Milestone),
    ) -> Result<Outcome, FlightError> {
        let setup = Setup::of(p);
        // Under a canopy the tolerance is `descent_tol_factor` times looser (`descent_rtol`):
        // both error weights made once, the step's picked by the phase.
        let rtol_canopy = descent_rtol(p, rtol);
        let (tol_flight, tol_canopy) = (tolerance(p, rtol), tolerance(p, rtol_canopy));
        let mut k1 = [0.0; N];
        let mut k1_valid = false;
        let mut rejected = false;
        let mut steps = 0u64;
        let mut start = [0.0; 3];
        // The sensitivities' stepping, only when they are on (its 24 kB works are made at the
        // first restart that needs each, once per call, not per step).
        let mut work = p.sensitivities.then(Sensitivities::new);
        // The forces at every stage of the step being taken, and those of k1.
        let record = RefCell::new(StageRecord::default());
        let mut k1_forces = None::<Forces>;
        loop {
            if self.phase == Phase::Ended {
                if self.landed && p.after_impact == AfterImpact::Rest {
                    return Ok(Outcome::Reached);
                }
                return Ok(Outcome::Ended);
            }
            if t_end - self.t <= 1e-12 * (1.0 + self.t.abs()) {
                self.t = self.t.max(t_end);
                return Ok(Outcome::Reached);
            }
            if !self.flamed_out && self.y[M] <= p.dry_mass() {
                // The tank is empty already (m_fuel = 0, or a restored state): no thrust.
                // The flame-out event only sees the mass cross the dry mass.
                self.flamed_out = true;
                log(Milestone::FlameOut { t: self.t });
                self.motor_ends(p, log);
            }
            if p.chute_n > 0 && self.deploy_due(p, log) {
                k1_valid = false;
            }
            let phase_before = self.phase;
            self.check_liftoff_now(p, log);
            if self.resync_layer(p) | self.resync_wind(p) {
                k1_valid = false;
            }
            if self.phase != phase_before {
                k1_valid = false;
            }
            let mode = self.mode_with(p, &setup);
            let canopy = self.under_canopy(p);
            let (rtol_now, tol) = if canopy {
                (rtol_canopy, &tol_canopy)
            } else {
                (rtol, &tol_flight)
            };
            if mode.phase == Phase::Pad && !mode.thrust_on {
                // Resting on the pad with the motor off, nothing changes (every derivative
                // is zero): jump, rather than walk a long wait in steps of MAX_STEP, to the
                // time the motor starts (a table that starts late), if it will.
                let start = thrust::window(p).start;
                if !self.flamed_out && self.t < start && start < p.t_burn && start < t_end {
                    self.t = start;
                    k1_valid = false;
                    continue;
                }
                self.t = t_end;
                return Ok(Outcome::Reached);
            }
            steps += 1;
            if steps > MAX_STEPS_PER_ADVANCE {
                return Err(FlightError::TooManySteps { t: self.t, t_end });
            }
            let mut f = |t: f64, y: &State, dy: &mut State| {
                let forces = dynamics::rhs_and_forces(p, mode, t, y, dy).1;
                record.borrow_mut().note(forces);
            };
            let begin_step = |k1_forces: Option<Forces>| {
                record
                    .borrow_mut()
                    .begin_step(k1_forces.expect("k1 is evaluated before any step"));
            };
            let quantities = |y: &State| peaks::quantities(&mode, &record.borrow().last(), y);
            if !k1_valid {
                f(self.t, &self.y, &mut k1);
                k1_forces = Some(record.borrow().last());
                if let Some(w) = work.as_mut() {
                    w.restart(p, self.motor_done(p), &self.tangent.s);
                }
                self.stats.rhs_evaluations += 1;
                k1_valid = true;
                start = quantities(&self.y);
                if self.resync_cd(p, start[1]) {
                    k1_valid = false;
                    continue;
                }
                // The values at the step's start; after an event, on its far side.
                let new = self.peaks.note(start);
                if p.sensitivities && (new[0] || new[2]) {
                    let (t, y, s) = (self.t, self.y, self.tangent.s);
                    let f = k1_forces.expect("k1 is evaluated");
                    self.take_maxima(p, &mode, t, &y, &f, &s, [new[0], new[2]]);
                }
            } else if self.resync_cd(p, start[1]) {
                k1_valid = false;
                continue;
            }
            if self.h_next <= 0.0 {
                self.h_next = integrator::initial_step(&mut f, self.t, &self.y, &k1, tol, MAX_STEP);
                self.stats.rhs_evaluations += 1;
            }
            let t_limit = self.time_limit(p, t_end);
            let mut h_wanted = self.h_next.min(MAX_STEP);
            if canopy {
                // Under a canopy the velocity relaxes to the terminal one at the rate
                // `dynamics::drag_relaxation_rate`, and a step beyond DOPRI5's real
                // stability interval over it grows that mode until the error estimate rejects
                // the step: the controller, which only sees the error, then cycled through
                // steps of 0.9, 0.9, 1.27 and 1.29 s (the last rejected) under the recovery
                // example's main at the descent's 1e-6. Held inside the interval, the steps
                // stay where they are stable: from the main's deployment to the ground
                // 539 -> 490 RHS, 16.9 -> 5.0 rejected steps (`examples/landing_cost.rs`,
                // 100 samples; docs/benchmarks.md).
                let f = k1_forces.expect("k1 is evaluated before any step");
                let rate = dynamics::drag_relaxation_rate(&f, self.y[M]);
                if rate > 0.0 {
                    h_wanted = h_wanted.min(STABLE_FRACTION * integrator::REAL_STABILITY / rate);
                }
            }
            let to_limit = h_wanted >= t_limit - self.t;
            let h = if to_limit { t_limit - self.t } else { h_wanted };
            // A step too short to move the time (h = 0 from `initial_step` when the
            // right-hand side overflows, e.g. g Isp ~ 1e-298 m/s; or h below the rounding of
            // a huge t) would be accepted with zero error and the loop would never end.
            if !to_limit && (h.is_nan() || h <= 1e-14 * (1.0 + self.t.abs())) {
                return Err(FlightError::StepSizeUnderflow { t: self.t, h });
            }
            begin_step(k1_forces);
            let s = integrator::step(&mut f, self.t, &self.y, &k1, h, tol);
            self.stats.rhs_evaluations += 6;
            // With sensitivities, their error counts too (a higher harmonic's sensitivity
            // oscillates where the state may be smooth: with the state's error alone a[6]'s
            // was 1.7 % off at rel_tol 1e-10, tests/sensitivities.rs).
            // (A step the state's error rejects is not taken through them.)
            let mut sens_error = None;
            if let Some(w) = work.as_mut().filter(|_| s.error <= 1.0) {
                w.step(p, &mode, &s, &record.borrow().forces, &self.tangent.s);
                let rtol_s = tangent::tolerance(rtol_now);
                sens_error = Some(w.error(h, &self.tangent.s, rtol_s));
            }
            let error = s.error.max(sens_error.unwrap_or(0.0));
            // Each error proposes a step size, the smaller one is taken: the state's through
            // the controller (whose history is the state's errors), the sensitivities' by
            // their own rule (`tangent::next_step_size`).
            let sens_limit = |h_state: f64, rejected: bool| {
                sens_error.map_or(h_state, |e| {
                    h_state.min(tangent::next_step_size(h, e, rejected))
                })
            };
            if error > 1.0 {
                self.stats.rejected_steps += 1;
                self.h_next = sens_limit(self.controller.rejected(h, s.error), true);
                // (The root only when the flight ends there.)
                let apogee = p.end_at_apogee.then(|| self.apogee_inside(mode, &s));
                if let Some(theta) = apogee.flatten() {
                    // The flight ends at the apogee: no need to retry beyond just past it.
                    // What lies beyond (the velocity's turn through its smallest size) is
                    // what such a step's error estimate pays for, and the flight never uses
                    // it. (At least 1e-3 of the step: an apogee within rounding of the step's
                    // start must not make the retry too short to move the time.)
                    self.h_next = self.h_next.min((1.05 * theta * h).max(1e-3 * h));
                }
                rejected = true;
                if self.h_next < 1e-14 * (1.0 + self.t.abs()) {
                    return Err(FlightError::StepSizeUnderflow {
                        t: self.t,
                        h: self.h_next,
                    });
                }
                continue;
            }
            let end = quantities(&s.y_new);
            let ends = StepEnds {
                mach: (start[1], end[1]),
                command: record.borrow().commands(),
            };
            if let Some((theta, event)) = self.first_event(p, mode, &s, &ends) {
                // Take the step again, exactly to the event, so the state there has the
                // method's full order; keep the controller's proposal for after it.
                let mut h_event = theta * h;
                begin_step(k1_forces);
                let mut s_event = integrator::step(&mut f, self.t, &self.y, &k1, h_event, tol);
                self.stats.rhs_evaluations += 6;
                if let Event::ChuteAltitude(k) = event {
                    // A deployment's height is an output: once more to where this step's
                    // own end crosses it (a Newton step on the end's height). The root lies
                    // on the continuous extension, which differs from the step's end by about
                    // the tolerance: the main of tests/simulate.rs opened 4.3e-5 m above its
                    // 300 m under the drogue at the descent's 1e-6, 3e-12 m after this step.
                    let (miss, rate) = (s_event.y_new[Z] - p.chute_altitude[k], s_event.k_new[Z]);
                    if miss != 0.0 && rate < 0.0 {
                        h_event = (h_event - miss / rate).min(h);
                        begin_step(k1_forces);
                        s_event = integrator::step(&mut f, self.t, &self.y, &k1, h_event, tol);
                        self.stats.rhs_evaluations += 6;
                    }
                }
                let end = quantities(&s_event.y_new);
                if let Some(w) = work.as_mut() {
                    let forces = record.borrow().forces;
                    w.step(p, &mode, &s_event, &forces, &self.tangent.s);
                }
                let at = self.maxima_over_step(p, &mode, &s_event, start, end, canopy, &record);
                if let Some(w) = work.as_ref() {
                    self.maxima_in_step(p, &mode, &s_event, w, at);
                }
                self.accept(p, mode, &s_event, self.t + h_event, work.as_ref(), log)?;
                self.apply(p, event, log);
                self.controller.forget();
                if p.sensitivities {
                    self.jump(p, mode, event, &s_event.k_new, &setup, at);
                }
                k1_valid = false;
            } else {
                // A step shortened to meet a time limit says nothing about the step the
                // solution allows: keep the larger proposal, and the controller's history
                // of the steps it chose.
                self.h_next = if to_limit {
                    let h_proposed = integrator::next_step_size(h, error, rejected);
                    self.h_next.max(h_proposed)
                } else {
                    sens_limit(self.controller.accepted(h, s.error, rejected), rejected)
                };
                let at = self.maxima_over_step(p, &mode, &s, start, end, canopy, &record);
                if let Some(w) = work.as_ref() {
                    self.maxima_in_step(p, &mode, &s, w, at);
                }
                start = end;
                let t_new = if to_limit { t_limit } else { self.t + h };
                self.accept(p, mode, &s, t_new, work.as_ref(), log)?;
                if to_limit && t_limit == p.t_burn && !self.flamed_out {
                    log(Milestone::BurnEnd { t: self.t });
                    self.motor_ends(p, log);
                }
                if to_limit && p.chute_n > 0 {
                    self.deploy_due(p, log);
                }
                k1 = s.k_new;
                k1_forces = record.borrow().forces[integrator::STAGES - 1];
                if let Some(w) = work.as_mut() {
                    w.next_step();
                }
                if to_limit && t_limit < t_end {
                    k1_valid = false; // burn end or table point: the right-hand side changes
                    self.controller.forget();
                }
            }
            rejected = false;
            self.stats.accepted_steps += 1;
        }
    }

    /// Move to the end of an accepted step, locating an apogee inside it on the way; with
    /// `sens` (sensitivities on: the step's stages, taken by `tangent::step`), the
    /// sensitivities too.
    fn accept(
        &mut self,
        p: &Params,
        mode: Mode,
        s: &Step<N>,
        t_new: f64,
        sens: Option<&Sensitivities>,
        log: &mut impl FnMut(Milestone),
    ) -> Result<(), FlightError> {
        if !s.y_new.iter().all(|v| v.is_finite()) {
            return Err(FlightError::NotFinite { t: self.t });
        }
        if let Some(theta) = self.apogee_inside(mode, s) {
            let top = s.at(theta);
            let h_top = top[Z];
            if h_top > self.h_max {
                self.h_max = h_top;
                self.t_h_max = self.t + theta * s.h;
                self.note_apogee_position(&top);
                if let Some(w) = sens {
                    self.tangent.h_max = w.height_at(p, s, &self.tangent.s, theta);
                }
            }
            if !self.apogee_reached {
                log(Milestone::Apogee {
                    t: self.t + theta * s.h,
                    h: h_top,
                });
            }
            self.apogee_reached = true;
        }
        self.t = t_new;
        self.y = s.y_new;
        if let Some(w) = sens {
            w.copy_end(&mut self.tangent.s);
        }
        if self.y[Z] > self.h_max {
            self.h_max = self.y[Z];
            self.t_h_max = self.t;
            self.apogee_xy = (self.y[X], self.y[Y]);
            // (Only with sensitivities: the 544-byte copy at every step of the ascent was 1 %
            // of a plain flight's instructions.)
            if sens.is_some() {
                self.tangent.h_max = self.tangent.s[tangent::ROW_Z];
            }
        }
        Ok(())
    }

    /// The maxima over the accepted step `s` whose ends have the values `start` and `end`
    /// (`Peaks::over_step`). Under a canopy, a step whose every stage (their forces in
    /// `record`) is far below the maxima (`Peaks::far_below_maxima`) is not searched: there the
    /// quantities stay a small fraction of their maxima (the recovery example descends at
    /// 19 Pa under its main, against a q_max of 24 kPa), and the search's value at mid-step
    /// cost a dense-output evaluation and the forces there (docs/benchmarks.md).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn maxima_over_step(
        &mut self,
        p: &Params,
        mode: &Mode,
        s: &Step<N>,
        start: peaks::Quantities,
        end: peaks::Quantities,
        canopy: bool,
        record: &RefCell<StageRecord>,
    ) -> [Option<f64>; 3] {
        if canopy {
            let record = record.borrow();
            let far = (0..integrator::STAGES).all(|i| {
                record.forces[i]
                    .as_ref()
                    .is_some_and(|f| self.peaks.far_below_maxima(f, s.stages[i][M]))
            });
            if far {
                return [None; 3];
            }
        }
        self.peaks.over_step(p, mode, s, start, end)
    }

    /// Where in the step `s` from the current state (a fraction of it) an apogee lies, if one
    /// does: the vertical velocity crosses zero downwards in free flight, located on the
    /// step's continuous extension.
    fn apogee_inside(&self, mode: Mode, s: &Step<N>) -> Option<f64> {
        let crosses = mode.phase == Phase::Free && self.y[VZ] > 0.0 && s.y_new[VZ] <= 0.0;
        crosses.then(|| find_root(|th| s.at(th)[VZ], self.y[VZ], s.y_new[VZ]))
    }

    /// The sensitivities' jump at an event just applied whose time tau moves with the
    /// parameters: S += (f- - f+) dtau/dp, where dtau/dp = -(dg/dy S + dg/dp) / (dg/dt)
    /// for the event function g (see `first_event`) and f- (`before`) is the right-hand side
    /// at the event in the mode before it (`mode`).
    fn jump(
        &mut self,
        p: &Params,
        mode: Mode,
        event: Event,
        before: &State,
        setup: &Setup,
        maxima_at: [Option<f64>; 3],
    ) {
        let harmonics = setup.harmonics;
        use tangent::{ROW_M, ROW_VZ, ROW_X, ROW_Z};
        let s = &self.tangent.s;
        let (sg0, cg0) = (mode.angles.sin_gamma0, mode.angles.cos_gamma0);
        // dg/dt along the flight, and dg/dy S + dg/dp per lane.
        let (rate, dg): (f64, [f64; LANES]) = match event {
            Event::Liftoff => {
                // g = F cos(alpha_T) / m - g sin(gamma0).
                let f = dynamics::forces(p, mode, self.t, &self.y);
                let lin = crate::linearization::linearize(p, &mode, &f, &self.y);
                let ca = mode.angles.cos_alpha;
                let m = self.y[M];
                // (The delivered thrust is thrust_scale times the command.)
                let f_rate = if lin.delivers {
                    p.thrust_scale * thrust::rate(p, self.t, harmonics)
                } else {
                    0.0
                };
                let mut g_f = [0.0; LANES];
                tangent::thrust_gradient(p, self.t, lin.delivers, &mut g_f);
                if p.thrust_scale != 1.0 {
                    g_f = g_f.map(|x| x * p.thrust_scale);
                }
                let rate = ca * (f_rate / m - f.thrust * before[M] / (m * m));
                let dg =
                    std::array::from_fn(|l| ca * (g_f[l] / m - f.thrust * s[ROW_M][l] / (m * m)));
                (rate, dg)
            }
            Event::RailExit => (
                cg0 * before[X] + sg0 * before[Z],
                std::array::from_fn(|l| cg0 * s[ROW_X][l] + sg0 * s[ROW_Z][l]),
            ),
            Event::FlameOut => (before[M], s[ROW_M]),
            Event::Apogee => {
                self.tangent.h_max = s[ROW_Z];
                (before[VZ], s[ROW_VZ])
            }
            Event::Impact => (before[Z], s[ROW_Z]),
            Event::ChuteAltitude(_) => (before[Z], s[ROW_Z]),
            // The right-hand side is continuous across these: no jump.
            Event::Layer(_) | Event::Wind(_) | Event::Mach(_) | Event::ThrustZero => return,
        };
        if rate == 0.0 || !rate.is_finite() {
            return;
        }
        let mut after = [0.0; N];
        dynamics::rhs(p, self.mode_with(p, setup), self.t, &self.y, &mut after);
        let dtau: [f64; LANES] = std::array::from_fn(|l| -dg[l] / rate);
        tangent::jump(&mut self.tangent.s, before, &after, &dtau);
        // A maximum at the event (the end of the step to it, in the mode before it) moves
        // with its time: dQ/dt(tau-) dtau/dp more (`maxima.rs`).
        let (at_q, at_g) = (maxima_at[0] == Some(1.0), maxima_at[2] == Some(1.0));
        if at_q || at_g {
            let f = dynamics::forces(p, mode, self.t, &self.y);
            let df = if mode.thrust_on && f.command >= 0.0 {
                p.thrust_scale * thrust::rate(p, self.t, harmonics)
            } else {
                0.0
            };
            let (q_rate, g_rate) = maxima::Point::new(p, &mode, &self.y, &f).rates(before, df);
            let t = &mut self.tangent;
            for (l, d) in dtau.iter().enumerate() {
                if at_q {
                    t.q_max[l] += q_rate * d;
                }
                if at_g {
                    t.g_load_max[l] += g_rate * d;
                }
            }
        }
    }

    /// The derivatives of the new maxima of q and the g-load (`which`) at time `t` in state
    /// `y` with forces `f` and sensitivities `s`.
    #[allow(clippy::too_many_arguments)]
    fn take_maxima(
        &mut self,
        p: &Params,
        mode: &Mode,
        t: f64,
        y: &State,
        f: &Forces,
        s: &tangent::Lanes,
        which: [bool; 2],
    ) {
        let (q, g) = maxima::Point::new(p, mode, y, f).gradients(t, s);
        if which[0] {
            self.tangent.q_max = q;
        }
        if which[1] {
            self.tangent.g_load_max = g;
        }
    }

    /// The derivatives of the maxima that the step `s` just taken (from the current state,
    /// its sensitivities through `w`) raised, at the fractions `at` of it (`Peaks::over_step`).
    fn maxima_in_step(
        &mut self,
        p: &Params,
        mode: &Mode,
        s: &Step<N>,
        w: &Sensitivities,
        at: [Option<f64>; 3],
    ) {
        let (q, g) = (at[0], at[2]);
        let points = match (q, g) {
            (Some(a), Some(b)) if a == b => [q, None],
            _ => [q, g],
        };
        for theta in points.into_iter().flatten() {
            let which = [q == Some(theta), g == Some(theta)];
            let y = s.at(theta);
            let f = dynamics::forces(p, *mode, s.t + theta * s.h, &y);
            let sens = if theta == 1.0 {
                *w.end()
            } else {
                w.rows_at(p, s, &self.tangent.s, theta, &maxima::ROWS)
            };
            self.take_maxima(p, mode, s.t + theta * s.h, &y, &f, &sens, which);
        }
    }

    /// The earliest state event inside the step, as a fraction of the step: the crossings of
    /// `hybrid::Indicator`'s functions on the step's continuous extension, written out per
    /// event for speed (see there).
    fn first_event(
        &self,
        p: &Params,
        mode: Mode,
        s: &Step<N>,
        ends: &StepEnds,
    ) -> Option<(f64, Event)> {
        let mach = ends.mach;
        let mut best: Option<(f64, Event)> = None;
        // Directional crossings only: an event whose function starts on the far side of
        // zero (where the step before it ended) is not found again. `ends`: g(0) and g(1)
        // when known.
        let mut consider_with =
            |g: &dyn Fn(f64) -> f64, ends: Option<(f64, f64)>, rising: bool, event: Event| {
                let (g0, g1) = ends.unwrap_or_else(|| (g(0.0), g(1.0)));
                let crosses = if rising {
                    g0 <= 0.0 && g1 > 0.0
                } else {
                    g0 >= 0.0 && g1 < 0.0
                };
                if !crosses {
                    return;
                }
                let theta = find_root(g, g0, g1);
                if best.is_none_or(|(b, _)| theta < b) {
                    best = Some((theta, event));
                }
            };
        let mut consider = |g: &dyn Fn(f64) -> f64, rising: bool, event: Event| {
            consider_with(g, None, rising, event)
        };
        let margin = |th: f64| {
            let y = s.at(th);
            let f = dynamics::forces(p, mode, s.t + th * s.h, &y);
            dynamics::liftoff_margin(p, &mode, &f, y[M])
        };
        let (sg0, cg0) = (mode.angles.sin_gamma0, mode.angles.cos_gamma0);
        let rail = |th: f64| {
            let y = s.at(th);
            y[X] * cg0 + y[Z] * sg0 - p.rail_length
        };
        let fuel = |th: f64| s.at(th)[M] - p.dry_mass();
        let altitude = |th: f64| s.at(th)[Z];
        match mode.phase {
            Phase::Pad => consider(&margin, true, Event::Liftoff),
            Phase::Rail => consider(&rail, true, Event::RailExit),
            Phase::Free => {
                consider(&altitude, false, Event::Impact);
                if p.end_at_apogee || self.chutes.any_waits_for(p, ChuteTrigger::Apogee) {
                    consider(&|th| s.at(th)[VZ], false, Event::Apogee);
                }
                for k in p.chutes() {
                    if self.chutes.waits_for(p, k, ChuteTrigger::Altitude) {
                        let h = p.chute_altitude[k];
                        consider(&|th| s.at(th)[Z] - h, false, Event::ChuteAltitude(k));
                    }
                }
            }
            Phase::Ended => {}
        }
        if mode.thrust_on {
            consider(&fuel, false, Event::FlameOut);
        }
        if matches!(mode.phase, Phase::Rail | Phase::Free) {
            let isa_h = |th: f64| dynamics::isa_altitude(p, s.at(th)[Z]);
            if mode.layer + 1 < LAYERS {
                let top = layer_base(mode.layer + 1);
                consider(&|th| isa_h(th) - top, true, Event::Layer(mode.layer + 1));
            }
            if mode.layer > 0 {
                let bottom = layer_base(mode.layer);
                consider(
                    &|th| isa_h(th) - bottom,
                    false,
                    Event::Layer(mode.layer - 1),
                );
            }
            // The wind's and CD's kinks: the points above and below the held segment.
            let (hs, k) = (wind::table(p).0, mode.wind_segment);
            if hs.len() >= 2 {
                if let Some(&top) = hs.get(k) {
                    consider(&|th| s.at(th)[Z] - top, true, Event::Wind(k + 1));
                }
                if let Some(&bottom) = k.checked_sub(1).and_then(|i| hs.get(i)) {
                    consider(&|th| s.at(th)[Z] - bottom, false, Event::Wind(k - 1));
                }
            }
            let (ms, k) = (aero::table(p).0, mode.cd_segment);
            if p.drag_model == DragModel::MachTable {
                let mach_at = |th: f64| {
                    let y = s.at(th);
                    dynamics::forces(p, mode, s.t + th * s.h, &y).mach()
                };
                if let Some(&top) = ms.get(k) {
                    let ends = Some((mach.0 - top, mach.1 - top));
                    consider_with(&|th| mach_at(th) - top, ends, true, Event::Mach(k + 1));
                }
                if let Some(&bottom) = k.checked_sub(1).and_then(|i| ms.get(i)) {
                    let ends = Some((mach.0 - bottom, mach.1 - bottom));
                    consider_with(&|th| mach_at(th) - bottom, ends, false, Event::Mach(k - 1));
                }
            }
        }
        if mode.thrust_on && p.thrust_model == ThrustModel::Fourier {
            // The first zero of the command: the stages sample it (it depends on time only),
            // so a dip below zero and back inside the step is seen too when a stage falls in
            // it. A step that starts exactly on a zero (where the last one ended) has its
            // kink at its start: looking for it again would find it at theta = 0 forever.
            let c = &ends.command;
            let other_side = |x: f64| x != 0.0 && (x < 0.0) != (c[0] < 0.0);
            if let Some(i) = (1..integrator::STAGES).find(|&i| c[0] != 0.0 && other_side(c[i])) {
                let (a, b) = (integrator::STAGE_TIMES[i - 1], integrator::STAGE_TIMES[i]);
                let command =
                    |u: f64| thrust::command(p, s.t + (a + u * (b - a)) * s.h, mode.harmonics);
                let theta = a + find_root(command, c[i - 1], c[i]) * (b - a);
                if best.is_none_or(|(t, _)| theta < t) {
                    best = Some((theta, Event::ThrustZero));
                }
            }
        }
        best
    }

    pub(crate) fn apply(&mut self, p: &Params, event: Event, log: &mut impl FnMut(Milestone)) {
        let t = self.t;
        match event {
            Event::Liftoff => {
                self.lift_off(p);
                log(Milestone::Liftoff { t });
            }
            Event::RailExit => {
                self.phase = Phase::Free;
                self.v_rail = self.ground_speed();
                log(Milestone::RailExit {
                    t,
                    speed: self.v_rail,
                });
            }
            Event::FlameOut => {
                self.flamed_out = true;
                log(Milestone::FlameOut { t });
                self.motor_ends(p, log);
            }
            Event::ChuteAltitude(k) => {
                self.chutes.trigger(k, t);
                self.deploy_due(p, log);
            }
            Event::Layer(i) => self.layer = i,
            Event::Wind(k) => self.wind_segment = k,
            Event::Mach(k) => self.cd_segment = k,
            Event::ThrustZero => {}
            Event::Impact => {
                log(Milestone::Impact {
                    t,
                    speed: self.ground_speed(),
                    rest: p.after_impact == AfterImpact::Rest,
                });
                self.touch_down(p);
            }
            Event::Apogee => {
                if self.y[Z] >= self.h_max {
                    (self.h_max, self.t_h_max) = (self.y[Z], self.t);
                    self.apogee_xy = (self.y[X], self.y[Y]);
                }
                if !self.apogee_reached {
                    log(Milestone::Apogee {
                        t: self.t_h_max,
                        h: self.h_max,
                    });
                }
                self.apogee_reached = true;
                if p.end_at_apogee {
                    self.phase = Phase::Ended;
                } else {
                    self.chutes.trigger_all(p, ChuteTrigger::Apogee, t);
                    self.deploy_due(p, log);
                }
            }
        }
    }

    /// Why the flight is over, once it is.
    pub fn end(&self) -> Option<End> {
        match self.phase {
            Phase::Ended if self.landed => Some(End::Impact),
            Phase::Ended => Some(End::Apogee),
            _ => None,
        }
    }

    /// Whether the parameters may change from `old` to `new` in the middle of this flight:
    /// they must be consistent with each other, and propellant already burned cannot be
    /// taken back (a lower `m_fuel` would put the mass below the new dry mass). The message
    /// names the variables and the rule.
    pub fn retune(&self, old: &Params, new: &Params) -> Result<(), String> {
        new.check_consistency()?;
        let burned = self.burned(new);
        if new.m_fuel < old.m_fuel && new.m_fuel < burned {
            return Err(format!(
                "m_fuel = {} kg must not be less than the {burned} kg of propellant already \
                 burned",
                new.m_fuel
            ));
        }
        Ok(())
    }

    /// Mass now, kg.
    pub fn mass(&self) -> f64 {
        self.y[M]
    }

    /// Altitude now, m.
    pub fn altitude(&self) -> f64 {
        self.y[Z]
    }

    /// Propellant burned so far, kg.
    pub fn burned(&self, p: &Params) -> f64 {
        p.m0 - self.y[M]
    }

    /// Number of words of [`Flight::to_words`].
    pub const WORDS: usize = 1 + N + 4 + 3 + 3 + 7 + 2 + 3 + 2 + 2 * CHUTES + TANGENT_WORDS;

    /// The flight as numbers (a saved state written to bytes). Counts and flags are exact in
    /// an f64.
    pub fn to_words(&self) -> [f64; Self::WORDS] {
        let mut w = [0.0; Self::WORDS];
        w[0] = self.t;
        w[1..1 + N].copy_from_slice(&self.y);
        let [last_h, last_error] = self.controller.to_words();
        let rest = [
            self.phase as u8 as f64,
            self.flamed_out as u8 as f64,
            self.layer as f64,
            self.apogee_reached as u8 as f64,
            self.h_next,
            self.h_max,
            self.t_h_max,
            self.stats.rhs_evaluations as f64,
            self.stats.accepted_steps as f64,
            self.stats.rejected_steps as f64,
            self.peaks.q_max,
            self.peaks.mach_max,
            self.peaks.g_load_max,
            self.v_rail,
            self.landed as u8 as f64,
            self.wind_segment as f64,
            self.cd_segment as f64,
            last_h,
            last_error,
            self.t_event,
            self.t_impact,
            self.v_impact,
            self.apogee_xy.0,
            self.apogee_xy.1,
        ];
        w[1 + N..1 + N + rest.len()].copy_from_slice(&rest);
        let chutes = 1 + N + rest.len();
        w[chutes..chutes + 2 * CHUTES].copy_from_slice(&self.chutes.to_words());
        let tangent = &mut w[Self::WORDS - TANGENT_WORDS..];
        for (chunk, row) in tangent.chunks_mut(LANES).zip(&self.tangent.s) {
            chunk.copy_from_slice(row);
        }
        let r = tangent::ROWS * LANES;
        tangent[r..r + LANES].copy_from_slice(&self.tangent.h_max);
        tangent[r + LANES..r + 2 * LANES].copy_from_slice(&self.tangent.q_max);
        tangent[r + 2 * LANES..].copy_from_slice(&self.tangent.g_load_max);
        w
    }

    /// The flight of [`Flight::to_words`]; any value it cannot have is an error that says
    /// which.
    pub fn from_words(w: &[f64; Self::WORDS]) -> Result<Self, String> {
        if let Some(k) = w.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "the flight state holds a non-finite number ({} in word {k})",
                w[k]
            ));
        }
        let whole = |x: f64, what: &str, below: f64| {
            if x.fract() == 0.0 && (0.0..below).contains(&x) {
                Ok(x)
            } else {
                Err(format!("{what} = {x} is not possible"))
            }
        };
        let flag = |x: f64, what: &str| whole(x, what, 2.0).map(|x| x == 1.0);
        let r = &w[1 + N..];
        let count = |x: f64, what: &str| whole(x, what, 2f64.powi(53)).map(|x| x as u64);
        let f = Self {
            t: w[0],
            y: w[1..1 + N].try_into().expect("N words"),
            phase: Phase::from_u8(whole(r[0], "flight phase", 4.0)? as u8).expect("0..4"),
            flamed_out: flag(r[1], "flamed_out")?,
            layer: whole(r[2], "ISA layer", LAYERS as f64)? as usize,
            apogee_reached: flag(r[3], "apogee_reached")?,
            h_next: r[4],
            h_max: r[5],
            t_h_max: r[6],
            stats: Stats {
                rhs_evaluations: count(r[7], "RHS evaluations")?,
                accepted_steps: count(r[8], "accepted steps")?,
                rejected_steps: count(r[9], "rejected steps")?,
            },
            peaks: Peaks {
                q_max: r[10],
                mach_max: r[11],
                g_load_max: r[12],
            },
            v_rail: r[13],
            landed: flag(r[14], "landed")?,
            wind_segment: whole(r[15], "wind segment", (WIND_POINTS + 1) as f64)? as usize,
            cd_segment: whole(r[16], "CD table segment", (CD_TABLE_POINTS + 1) as f64)? as usize,
            controller: integrator::Controller::from_words([r[17], r[18]])?,
            t_event: r[19],
            t_impact: r[20],
            v_impact: r[21],
            apogee_xy: (r[22], r[23]),
            chutes: Chutes::from_words(&r[24..24 + 2 * CHUTES])?,
            tangent: {
                let words = &w[Self::WORDS - TANGENT_WORDS..];
                let lanes = |k: usize| -> [f64; LANES] {
                    words[k * LANES..(k + 1) * LANES]
                        .try_into()
                        .expect("LANES words")
                };
                Tangent {
                    s: std::array::from_fn(lanes),
                    h_max: lanes(tangent::ROWS),
                    q_max: lanes(tangent::ROWS + 1),
                    g_load_max: lanes(tangent::ROWS + 2),
                }
            },
        };
        if f.h_next < 0.0 {
            return Err(format!("the next step size {} s is negative", f.h_next));
        }
        for (what, x) in [
            ("q_max", r[10]),
            ("mach_max", r[11]),
            ("g_load_max", r[12]),
            ("v_rail", r[13]),
        ] {
            if x < 0.0 {
                return Err(format!("{what} = {x} is negative"));
            }
        }
        Ok(f)
    }

    /// The outputs at the current time.
    pub fn outputs(&self, p: &Params) -> Outputs {
        let mode = self.mode(p);
        let mut dy = [0.0; N];
        let accel = dynamics::rhs(p, mode, self.t, &self.y, &mut dy);
        if self.phase == Phase::Ended {
            dy = [0.0; N];
        }
        let f = dynamics::forces(p, mode, self.t, &self.y);
        let fuel_used = p.m0 - self.y[M];
        let (sin_az, cos_az) = wind::sin_cos_snapped(p.azimuth);
        let east_north = |(x, y): (f64, f64)| (x * sin_az + y * cos_az, x * cos_az - y * sin_az);
        let (east, north) = east_north((self.y[X], self.y[Y]));
        let (apogee_east, apogee_north) = east_north(self.apogee_xy);
        let t_deploy = std::array::from_fn(|k| self.chutes.deployed[k].max(0.0));
        Outputs {
            h: self.y[Z],
            altitude: p.h0 + self.y[Z],
            r: self.y[X].hypot(self.y[Y]),
            east,
            north,
            downrange: self.y[X],
            crossrange: self.y[Y],
            vy: self.y[VY],
            apogee_east,
            apogee_north,
            t_deploy,
            chutes_deployed: self.chutes.count() as i32,
            v: self.ground_speed(),
            gamma: self.y[VZ].atan2(self.y[VX]),
            vx: self.y[VX],
            vz: self.y[VZ],
            m: self.y[M],
            f: f.thrust,
            d: f.drag,
            q: f.q,
            rho: f.air.density,
            mach: f.mach(),
            accel,
            h_max: self.h_max,
            t_apogee: self.t_h_max,
            apogee_reached: self.apogee_reached,
            fuel_used,
            fuel_remaining: self.y[M] - p.dry_mass(),
            impulse: fuel_used * p.exhaust_velocity(),
            negative_impulse: self.y[NEG_IMPULSE],
            q_max: self.peaks.q_max,
            mach_max: self.peaks.mach_max,
            g_load_max: self.peaks.g_load_max,
            v_rail: self.v_rail,
            landed: self.landed,
            t_impact: self.t_impact,
            v_impact: self.v_impact,
            dh_max: tangent::Gradient::of(p, &self.tangent.h_max),
            dq_max: tangent::Gradient::of(p, &self.tangent.q_max),
            dg_load_max: tangent::Gradient::of(p, &self.tangent.g_load_max),
            der: dy,
        }
        .at_rest_if(self.landed && p.after_impact == AfterImpact::Rest)
    }

    /// Ground contact: the vehicle is on the ground, and with `after_impact = rest` at rest
    /// there (the speed at contact is kept in `v_impact`).
    pub(crate) fn touch_down(&mut self, p: &Params) {
        self.phase = Phase::Ended;
        self.landed = true;
        self.t_impact = self.t;
        self.v_impact = self.ground_speed();
        self.y[Z] = 0.0;
        if p.after_impact == AfterImpact::Rest {
            (self.y[VX], self.y[VZ], self.y[VY]) = (0.0, 0.0, 0.0);
        }
    }
}

/// The state's error weights at relative tolerance `rtol`.
///
/// Absolute floors per component (m, m, m/s, m/s, kg, N s). The velocity floor is scaled by
/// the launch speed: just after lift-off vx is V0 cos(gamma0) ~ 1.7e-7 m/s and its direction
/// is still turning fast, so a 1e-10 m/s floor let the launch transient through with a 6 cm
/// downrange error at 30 s (found against the scipy reference); scaled, it is below 1 mm.
///
/// The relative part weighs position and velocity as vectors (by |r| and |v|), not per
/// component: in a near-vertical flight vx stays ~1e-4 of V, and weighting it by its own size
/// made the integrator resolve it to 1e-10 of itself for the whole flight.
///
/// The crossrange pair (y, vy) joins the position and the velocity vectors; it is not counted
/// in the norm's mean, so a flight in the launch plane takes the steps it took before the
/// third dimension.
fn tolerance(p: &Params, rtol: f64) -> Tolerance<N> {
    let v_scale = p.v0.clamp(1e-6, 1.0);
    let (vtol, rtol8) = (rtol * v_scale, rtol);
    Tolerance {
        rtol,
        atol: [rtol8, rtol8, vtol, vtol, rtol8, rtol8, rtol8, vtol],
        group: [0, 0, 1, 1, 2, 3, 0, 1],
        count: 6.0,
    }
}

/// The relative tolerance under a canopy (once a recovery device has deployed): the flight's
/// `rtol` times `descent_tol_factor`, at most 1e-2 (`rel_tol`'s own limit) and never tighter
/// than `rtol`.
///
/// Why looser there: under a canopy the velocity relaxes to the terminal one within
/// v_t / (2 g) (0.3 s under the recovery example's main, 1.3 s under its drogue), so its
/// errors decay instead of accumulating, and the landing point, which is what the descent
/// is flown for, needs centimetres, not the apogee's micrometres. At the default tolerance the
/// integrator resolved the velocity to 6e-8 m/s per step there.
pub fn descent_rtol(p: &Params, rtol: f64) -> f64 {
    (rtol * p.descent_tol_factor).min(1e-2).max(rtol)
}

/// The fraction of DOPRI5's real stability interval a step under a canopy may take
/// (`Flight::advance_logged`): |R| = 0.65 per step there for the relaxing mode, a margin for
/// a rate estimated at the step's start. 0.907 and 0.97 of it took 495 and 480 RHS from the
/// recovery example's main to the ground, 0.93 took 490.
const STABLE_FRACTION: f64 = 0.93;

/// Words of the sensitivities in [`Flight::to_words`]: S, dh_max/dp, dq_max/dp and
/// dg_load_max/dp.
const TANGENT_WORDS: usize = (tangent::ROWS + 3) * LANES;

/// A root of `g` on [0, 1], where g(0) = g0 and g(1) = g1 have opposite signs, by the
/// Illinois variant of regula falsi. Returns the end of the final bracket on the far side of
/// the crossing, so that the event has happened at the returned point.
fn find_root(g: impl Fn(f64) -> f64, g0: f64, g1: f64) -> f64 {
    let (mut a, mut b, mut ga, mut gb) = (0.0, 1.0, g0, g1);
    let mut side = 0;
    for _ in 0..100 {
        if b - a < 1e-15 {
            break;
        }
        let c = (a * gb - b * ga) / (gb - ga);
        let c = if c.is_finite() && c > a && c < b {
            c
        } else {
            0.5 * (a + b)
        };
        let gc = g(c);
        if gc == 0.0 {
            return c;
        }
        if (gc <= 0.0) == (ga <= 0.0) {
            a = c;
            ga = gc;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            b = c;
            gb = gc;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fly(p: &Params, rtol: f64) -> Flight {
        let mut fl = Flight::new(p);
        assert_eq!(fl.advance(p, rtol, 1000.0), Ok(Outcome::Ended));
        fl
    }

    #[test]
    fn default_rocket_reaches_about_12_7_km_and_lands() {
        let p = Params::default();
        let fl = fly(&p, 1e-10);
        assert!(fl.apogee_reached);
        assert!((fl.h_max - 12_700.0).abs() < 300.0, "apogee {}", fl.h_max);
        assert!(fl.flamed_out || fl.t > p.t_burn);
        // All the fuel is burned (the neutral series burns exactly m_fuel by t_burn).
        assert!((fl.y[M] - p.dry_mass()).abs() < 1e-6);
        assert_eq!(fl.y[Z], 0.0);
    }

    #[test]
    fn apogee_converges_with_the_tolerance() {
        let p = Params::default();
        let reference = fly(&p, 1e-12).h_max;
        let e8 = (fly(&p, 1e-8).h_max - reference).abs();
        let e10 = (fly(&p, 1e-10).h_max - reference).abs();
        assert!(e10 < 1e-3, "rtol 1e-10: {e10} m");
        assert!(e8 < 2e-2, "rtol 1e-8: {e8} m");
    }

    #[test]
    fn apogee_does_not_depend_on_where_the_host_stops() {
        let p = Params::default();
        let whole = fly(&p, 1e-10);
        let mut chopped = Flight::new(&p);
        let mut t = 0.0;
        while chopped.advance(&p, 1e-10, t) == Ok(Outcome::Reached) {
            t += 0.37;
        }
        assert!((whole.h_max - chopped.h_max).abs() < 1e-5);
        assert!((whole.t_h_max - chopped.t_h_max).abs() < 1e-7);
    }

    #[test]
    fn a_step_rejected_across_the_apogee_is_retried_to_just_past_it() {
        // The default rocket at rel_tol 1e-8: the step over the apogee fails three times with
        // the controller's sizes alone (6 rejected steps in all), once with the retry (4);
        // the apogee stays as accurate (1.1 um from the converged one).
        let p = Params {
            end_at_apogee: true,
            ..Params::default()
        };
        let f = fly(&p, 1e-8);
        assert!(f.stats.rejected_steps <= 4, "{:?}", f.stats);
        assert!((f.h_max - fly(&p, 1e-13).h_max).abs() < 5e-6);
    }

    #[test]
    fn end_at_apogee_stops_exactly_there() {
        let full = fly(&Params::default(), 1e-10);
        let p = Params {
            end_at_apogee: true,
            ..Params::default()
        };
        let short = fly(&p, 1e-10);
        assert!((short.h_max - full.h_max).abs() < 1e-6);
        assert!((short.t - full.t_h_max).abs() < 1e-6);
        assert!(short.y[VZ].abs() < 1e-6 && short.y[Z] == short.h_max);
        assert!(short.stats.rhs_evaluations < full.stats.rhs_evaluations);
    }

    #[test]
    fn words_round_trip_and_refuse_what_cannot_be() {
        let p = Params::default();
        let mut fl = Flight::new(&p);
        fl.advance(&p, 1e-10, 20.0).unwrap();
        let w = fl.to_words();
        assert_eq!(Flight::from_words(&w).unwrap(), fl);
        for (k, bad) in [(1 + N, 4.0), (2 + N, 0.5), (3 + N, 8.0), (0, f64::NAN)] {
            let mut v = w;
            v[k] = bad;
            assert!(Flight::from_words(&v).is_err(), "word {k} = {bad}");
        }
    }

    #[test]
    fn heavy_vehicle_stays_on_the_pad() {
        let p = Params {
            a0: 100.0,
            ..Params::default()
        };
        let mut fl = Flight::new(&p);
        assert_eq!(fl.advance(&p, 1e-10, 50.0), Ok(Outcome::Reached));
        assert_eq!(fl.phase, Phase::Pad);
        assert_eq!(fl.y[Z], 0.0);
        assert!(fl.y[M] < p.m0);
    }

    #[test]
    fn late_ignition_lifts_off_when_thrust_exceeds_weight() {
        // A table that ramps from 0 at t = 0 to 1000 N at t = 1 s: lift-off when
        // F = m g sin(gamma0), i.e. at F ~ 340 N, t ~ 0.34 s.
        let mut p = Params {
            thrust_model: crate::params::ThrustModel::Table,
            table_n: 3,
            ..Params::default()
        };
        p.table_t[..3].copy_from_slice(&[0.0, 1.0, 6.0]);
        p.table_f[..3].copy_from_slice(&[0.0, 1000.0, 1000.0]);
        let mut fl = Flight::new(&p);
        fl.advance(&p, 1e-10, 0.335).unwrap();
        assert_eq!(fl.phase, Phase::Pad);
        assert_eq!(fl.y[Z], 0.0);
        fl.advance(&p, 1e-10, 0.34).unwrap();
        assert_eq!(fl.phase, Phase::Free);
        // Without a rail, a point mass that leaves the pad this slowly is turned over by
        // gravity (gamma-dot = -g cos(gamma) / V with V ~ V0) and falls back: the model's
        // physics, and the reason for `rail_length`.
        assert_eq!(fl.advance(&p, 1e-10, 100.0), Ok(Outcome::Ended));
        assert!(fl.h_max < 1.0);
        // On a 3 m rail the same motor flies.
        p.rail_length = 3.0;
        let mut fl = Flight::new(&p);
        assert_eq!(fl.advance(&p, 1e-10, 1000.0), Ok(Outcome::Ended));
        assert!(fl.h_max > 500.0, "apogee {}", fl.h_max);
    }

    #[test]
    fn rail_holds_the_launch_angle() {
        let p = Params {
            rail_length: 5.0,
            gamma0: 80_f64.to_radians(),
            ..Params::default()
        };
        let mut fl = Flight::new(&p);
        fl.advance(&p, 1e-10, 0.05).unwrap();
        assert_eq!(fl.phase, Phase::Rail);
        assert!((fl.y[VZ].atan2(fl.y[VX]) - p.gamma0).abs() < 1e-12);
        fl.advance(&p, 1e-10, 1.0).unwrap();
        assert_eq!(fl.phase, Phase::Free);
    }

    /// A table that ends before t_burn cuts the thrust at its last point, and one that starts
    /// late ignites at its first: no step sees both sides of either jump (before the window
    /// was part of the mode, the cut at the end cost a 2.2 mm apogee error at rel_tol 1e-9).
    #[test]
    fn table_ends_are_exact() {
        let mut p = Params {
            thrust_model: crate::params::ThrustModel::Table,
            table_n: 4,
            ..Params::default()
        };
        p.table_f[..4].copy_from_slice(&[5000.0, 4000.0, 3500.0, 3000.0]);
        for times in [[0.0, 1.0, 3.0, 5.0], [0.5, 1.0, 3.0, 5.0]] {
            p.table_t[..4].copy_from_slice(&times);
            let reference = fly(&p, 1e-13).h_max;
            assert!(reference > 5000.0);
            let error = (fly(&p, 1e-9).h_max - reference).abs();
            assert!(error < 2e-5, "table {times:?}: {error} m at rel_tol 1e-9");
        }
    }

    #[test]
    fn flame_out_when_the_series_would_burn_more_than_the_fuel() {
        let p = Params {
            a0: 2.0 * Params::default().a0,
            ..Params::default()
        };
        let mut fl = Flight::new(&p);
        fl.advance(&p, 1e-10, p.t_burn).unwrap();
        assert!(fl.flamed_out);
        assert!((fl.y[M] - p.dry_mass()).abs() < 1e-9);
        assert_eq!(fl.outputs(&p).f, 0.0);
    }
}
