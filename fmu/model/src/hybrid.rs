//! The flight as a hybrid system, for a host that integrates it with its own solver (FMI
//! Model Exchange): the continuous state and its derivatives, the event indicators, the next
//! time event, and what happens at an event. Co-simulation integrates the same equations
//! (`dynamics::rhs` in the same [`Mode`]) with the model's own integrator, `flight.rs`.
//!
//! The state is the flight's `y` ([`STATE_NAMES`]). Between two events the discrete state of
//! [`Flight`] (phase, flame-out, the ISA layer and the wind and CD segments whose formulas are
//! held) does not change, so the right-hand side is smooth there; every place where it
//! would not be smooth is an event:
//!
//! - state events, by the indicators of [`Indicator`]: lift-off, rail exit, flame-out, ground
//!   impact, apogee, ISA layer bases, wind profile heights, CD table Mach numbers, and the
//!   Fourier series' zero crossings (the delivered thrust max(0, command) has a kink there);
//! - time events ([`Flight::next_time_event`]): the burn end, the thrust table's points.
//!
//! An indicator that does not apply in the current phase holds a constant, so it cannot
//! cross zero; it takes its real value from the event at which it starts to apply.

use crate::atmosphere::{layer_base, layer_of, LAYERS};
use crate::dynamics::{self, Mode, Phase, State, M, N, VZ, X, Z};
use crate::flight::Flight;
use crate::params::{AfterImpact, DragModel, Params, ThrustModel};
use crate::{aero, peaks, thrust, wind};

/// Number of continuous states.
pub const STATES: usize = N;

/// The variables that hold the states, in the state vector's order (`dynamics::X` ..).
pub const STATE_NAMES: [&str; N] = ["r", "h", "vx", "vz", "m", "negative_impulse"];

/// The event indicators, in the order a host receives them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Indicator {
    /// On the pad: thrust along the launch direction minus the weight's component, per kg.
    Liftoff,
    /// On the rail: distance travelled along it minus its length.
    RailExit,
    /// While the motor may burn: propellant left (mass minus dry mass).
    FlameOut,
    /// In free flight: height above the pad.
    Impact,
    /// In free flight: vertical velocity.
    Apogee,
    /// Off the pad: ISA altitude minus the next layer's base above.
    LayerAbove,
    /// Off the pad: ISA altitude minus the current layer's base.
    LayerBelow,
    /// Off the pad: height minus the wind profile's next point above.
    WindAbove,
    /// Off the pad: height minus the wind profile's point below.
    WindBelow,
    /// Off the pad, with `drag_model = mach_table`: Mach number minus the table's next point.
    MachAbove,
    /// The same for the table's point below.
    MachBelow,
    /// While a Fourier series drives the motor: its value.
    ThrustZero,
}

impl Indicator {
    pub const ALL: [Indicator; 12] = [
        Indicator::Liftoff,
        Indicator::RailExit,
        Indicator::FlameOut,
        Indicator::Impact,
        Indicator::Apogee,
        Indicator::LayerAbove,
        Indicator::LayerBelow,
        Indicator::WindAbove,
        Indicator::WindBelow,
        Indicator::MachAbove,
        Indicator::MachBelow,
        Indicator::ThrustZero,
    ];

    /// A short name (FMI 3.0 declares each indicator as a variable
    /// `event_indicator.<name>`).
    pub const fn name(self) -> &'static str {
        match self {
            Indicator::Liftoff => "liftoff",
            Indicator::RailExit => "rail_exit",
            Indicator::FlameOut => "flame_out",
            Indicator::Impact => "impact",
            Indicator::Apogee => "apogee",
            Indicator::LayerAbove => "layer_above",
            Indicator::LayerBelow => "layer_below",
            Indicator::WindAbove => "wind_above",
            Indicator::WindBelow => "wind_below",
            Indicator::MachAbove => "mach_above",
            Indicator::MachBelow => "mach_below",
            Indicator::ThrustZero => "thrust_zero",
        }
    }

    /// What it measures, and when it applies (1 when it does not).
    pub const fn description(self) -> &'static str {
        match self {
            Indicator::Liftoff => {
                "on the pad: thrust along the launch direction minus the weight's component, \
                 per kg"
            }
            Indicator::RailExit => "on the rail: distance travelled along it minus its length",
            Indicator::FlameOut => "while the motor may burn: propellant left",
            Indicator::Impact => "in free flight: height above the pad",
            Indicator::Apogee => "in free flight: vertical velocity",
            Indicator::LayerAbove => "off the pad: ISA altitude minus the next layer's base above",
            Indicator::LayerBelow => "off the pad: ISA altitude minus the current layer's base",
            Indicator::WindAbove => "off the pad: height minus the wind profile's next point above",
            Indicator::WindBelow => "off the pad: height minus the wind profile's point below",
            Indicator::MachAbove => {
                "off the pad, with drag_model = mach_table: Mach number minus the table's next \
                 point"
            }
            Indicator::MachBelow => {
                "off the pad, with drag_model = mach_table: Mach number minus the table's point \
                 below"
            }
            Indicator::ThrustZero => "while a Fourier series drives the motor: its value",
        }
    }
}

/// Number of event indicators.
pub const INDICATORS: usize = Indicator::ALL.len();

/// The value of an indicator that does not apply now.
const IDLE: f64 = 1.0;

/// A flight event, as a host's log shows it; times since ignition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Milestone {
    Liftoff { t: f64 },
    RailExit { t: f64, speed: f64 },
    FlameOut { t: f64 },
    BurnEnd { t: f64 },
    Apogee { t: f64, h: f64 },
    Impact { t: f64, speed: f64, rest: bool },
}

impl Milestone {
    /// The same event with its time `t0` later (a host's time, when the flight starts at
    /// `t0`).
    pub fn after(self, t0: f64) -> Self {
        match self {
            Milestone::Liftoff { t } => Milestone::Liftoff { t: t + t0 },
            Milestone::RailExit { t, speed } => Milestone::RailExit { t: t + t0, speed },
            Milestone::FlameOut { t } => Milestone::FlameOut { t: t + t0 },
            Milestone::BurnEnd { t } => Milestone::BurnEnd { t: t + t0 },
            Milestone::Apogee { t, h } => Milestone::Apogee { t: t + t0, h },
            Milestone::Impact { t, speed, rest } => Milestone::Impact {
                t: t + t0,
                speed,
                rest,
            },
        }
    }
}

impl std::fmt::Display for Milestone {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match *self {
            Milestone::Liftoff { t } => write!(f, "lift-off at t = {t} s"),
            Milestone::RailExit { t, speed } => {
                write!(f, "rail exit at t = {t} s at {speed} m/s")
            }
            Milestone::FlameOut { t } => {
                write!(f, "flame-out at t = {t} s: the propellant is gone")
            }
            Milestone::BurnEnd { t } => write!(f, "burn end (t_burn) at t = {t} s"),
            Milestone::Apogee { t, h } => write!(f, "apogee h_max = {h} m at t = {t} s"),
            Milestone::Impact { t, speed, rest } => write!(
                f,
                "ground impact at t = {t} s at {speed} m/s{}",
                if rest {
                    ": the vehicle rests there (after_impact = rest)"
                } else {
                    ": the flight has ended"
                }
            ),
        }
    }
}

/// What an event update did (the host's fmi2EventInfo).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventUpdate {
    /// The continuous state was changed (set to rest at ground impact).
    pub states_changed: bool,
    /// The flight is over: ground impact with `after_impact = end`, or apogee with
    /// `end_at_apogee`.
    pub terminate: bool,
    /// The next time event, time since ignition.
    pub next_time: Option<f64>,
}

impl Flight {
    /// The mode between events: that of [`Flight::mode`], with the motor on or off as at
    /// the last event (`t_event`).
    fn held_mode(&self, p: &Params) -> Mode {
        let mut mode = self.mode(p);
        mode.thrust_on = self.thrust_on_at(p, self.t_event);
        mode
    }

    /// The flight a moment later, one Euler step of 1e-9 (1 + |t|) s along its motion now
    /// (a thousand times a root finder's tolerance, a micrometre at 300 m/s): where an event
    /// that has just been located leads.
    fn ahead(&self, p: &Params) -> Flight {
        let dt = 1e-9 * (1.0 + self.t.abs());
        let dy = self.derivatives(p);
        let mut next = *self;
        next.t += dt;
        for (y, d) in next.y.iter_mut().zip(dy) {
            *y += dt * d;
        }
        next
    }

    /// Distance travelled along the launch rail.
    fn along_rail(&self, p: &Params) -> f64 {
        let a = dynamics::Angles::of(p);
        self.y[X] * a.cos_gamma0 + self.y[Z] * a.sin_gamma0
    }

    /// Take the continuous state from a host's solver.
    pub fn set_states(&mut self, x: &State) {
        if self.phase != Phase::Ended {
            self.y = *x;
        }
    }

    /// dy/dt now. Zero once the flight has ended (the state is frozen there).
    pub fn derivatives(&self, p: &Params) -> State {
        let mut dy = [0.0; N];
        if self.phase != Phase::Ended {
            dynamics::rhs(p, self.held_mode(p), self.t, &self.y, &mut dy);
        }
        dy
    }

    /// The event indicators now, in the order of [`Indicator::ALL`].
    pub fn event_indicators(&self, p: &Params) -> [f64; INDICATORS] {
        let mode = self.held_mode(p);
        let y = &self.y;
        let off_pad = matches!(self.phase, Phase::Rail | Phase::Free);
        let free = self.phase == Phase::Free;
        let f = dynamics::forces(p, mode, self.t, y);
        let isa_h = dynamics::isa_altitude(p, y[Z]);
        let (hs, k_wind) = (wind::table(p).0, mode.wind_segment);
        let (ms, k_cd) = (aero::table(p).0, mode.cd_segment);
        let mach_table = off_pad && p.drag_model == DragModel::MachTable;
        let value =
            |i: Indicator| -> Option<f64> {
                match i {
                    Indicator::Liftoff => (self.phase == Phase::Pad)
                        .then(|| dynamics::liftoff_margin(p, &mode, &f, y[M])),
                    Indicator::RailExit => {
                        (self.phase == Phase::Rail).then(|| self.along_rail(p) - p.rail_length)
                    }
                    Indicator::FlameOut => mode.thrust_on.then(|| y[M] - p.dry_mass()),
                    Indicator::Impact => free.then_some(y[Z]),
                    Indicator::Apogee => free.then_some(y[VZ]),
                    Indicator::LayerAbove => (off_pad && mode.layer + 1 < LAYERS)
                        .then(|| isa_h - layer_base(mode.layer + 1)),
                    Indicator::LayerBelow => {
                        (off_pad && mode.layer > 0).then(|| isa_h - layer_base(mode.layer))
                    }
                    Indicator::WindAbove => (off_pad && hs.len() >= 2)
                        .then(|| hs.get(k_wind).map(|top| y[Z] - top))
                        .flatten(),
                    Indicator::WindBelow => (off_pad && hs.len() >= 2)
                        .then(|| {
                            let bottom = k_wind.checked_sub(1).and_then(|i| hs.get(i));
                            bottom.map(|b| y[Z] - b)
                        })
                        .flatten(),
                    Indicator::MachAbove => mach_table
                        .then(|| ms.get(k_cd).map(|top| f.mach() - top))
                        .flatten(),
                    Indicator::MachBelow => mach_table
                        .then(|| {
                            let bottom = k_cd.checked_sub(1).and_then(|i| ms.get(i));
                            bottom.map(|b| f.mach() - b)
                        })
                        .flatten(),
                    Indicator::ThrustZero => (mode.thrust_on
                        && p.thrust_model == ThrustModel::Fourier)
                        .then_some(f.command),
                }
            };
        Indicator::ALL.map(|i| value(i).unwrap_or(IDLE))
    }

    /// The next time event after now (time since ignition): the burn end, or the thrust
    /// table's next point (its start, where a table that starts late ignites, and its end).
    pub fn next_time_event(&self, p: &Params) -> Option<f64> {
        if self.phase == Phase::Ended || self.flamed_out || self.t >= p.t_burn {
            return None;
        }
        let start = thrust::window(p).start;
        let next = p
            .t_burn
            .min(thrust::next_breakpoint(p, self.t))
            .min(if start > self.t { start } else { f64::INFINITY });
        Some(next)
    }

    /// After a host's integrator step: the highest altitude and the maxima of q, Mach number
    /// and g-load take the values at its end.
    pub fn completed_step(&mut self, p: &Params) {
        if self.phase == Phase::Ended {
            return;
        }
        if self.y[Z] > self.h_max {
            (self.h_max, self.t_h_max) = (self.y[Z], self.t);
        }
        let mode = self.held_mode(p);
        let f = dynamics::forces(p, mode, self.t, &self.y);
        self.peaks.note(peaks::quantities(&mode, &f, &self.y));
    }

    /// The action at an event (a state event a host located, a time event, or the start of
    /// the flight): every change that the state now calls for, in the order the flight meets
    /// them, each reported to `log` once.
    pub fn event_update(&mut self, p: &Params, log: &mut impl FnMut(Milestone)) -> EventUpdate {
        let t = self.t;
        let mut states_changed = false;
        if self.phase != Phase::Ended {
            // The values just before the event, in the mode before it.
            self.completed_step(p);
            self.t_event = t;
            if !self.flamed_out && t >= p.t_burn && t - p.t_burn < 1e-9 * p.t_burn.max(1.0) {
                log(Milestone::BurnEnd { t });
            }
            // A host locates a crossing to within its root tolerance (CVode: about 1e-14 of
            // the time), on either side of it. Each decision is taken a moment later along
            // the motion, `ahead`, so that an event located just short of its crossing
            // still happens: left undone, the host would restart with the indicator a hair
            // from zero and may never see it cross (CVode masks a root at its restart).
            if !self.flamed_out && self.held_mode(p).thrust_on && self.ahead(p).y[M] <= p.dry_mass()
            {
                self.flamed_out = true;
                log(Milestone::FlameOut { t });
            }
            if self.phase == Phase::Pad {
                let next = self.ahead(p);
                let mode = next.held_mode(p);
                let f = dynamics::forces(p, mode, next.t, &next.y);
                if dynamics::liftoff_margin(p, &mode, &f, next.y[M]) > 0.0 {
                    self.lift_off(p);
                    log(Milestone::Liftoff { t });
                }
            }
            if self.phase == Phase::Rail && self.ahead(p).along_rail(p) >= p.rail_length {
                self.phase = Phase::Free;
                self.v_rail = self.ground_speed();
                log(Milestone::RailExit {
                    t,
                    speed: self.v_rail,
                });
            }
            let free = self.phase == Phase::Free;
            if free && !self.apogee_reached && self.y[Z] > 0.0 && self.ahead(p).y[VZ] <= 0.0 {
                self.apogee_reached = true;
                if self.y[Z] >= self.h_max {
                    (self.h_max, self.t_h_max) = (self.y[Z], t);
                }
                log(Milestone::Apogee {
                    t: self.t_h_max,
                    h: self.h_max,
                });
                if p.end_at_apogee {
                    self.phase = Phase::Ended;
                }
            }
            if self.phase == Phase::Free && self.y[VZ] < 0.0 && self.ahead(p).y[Z] <= 0.0 {
                let speed = self.ground_speed();
                self.touch_down(p);
                states_changed = true;
                log(Milestone::Impact {
                    t,
                    speed,
                    rest: p.after_impact == AfterImpact::Rest,
                });
            }
            // The held formulas: those of where the flight goes on from here.
            let next = self.ahead(p);
            self.layer = layer_of(dynamics::isa_altitude(p, next.y[Z]));
            self.wind_segment = wind::segment_of(p, next.y[Z]);
            if p.drag_model == DragModel::MachTable {
                let f = dynamics::forces(p, next.held_mode(p), next.t, &next.y);
                self.cd_segment = aero::segment_of(p, f.mach());
            }
            // The values just after it, in the new mode.
            self.completed_step(p);
        }
        let rest = self.landed && p.after_impact == AfterImpact::Rest;
        EventUpdate {
            states_changed,
            terminate: self.phase == Phase::Ended && !rest,
            next_time: self.next_time_event(p),
        }
    }
}
