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
//!   impact, apogee, ISA layer bases, wind profile heights, CD table Mach numbers, the
//!   Fourier series' zero crossings (the delivered thrust max(0, command) has a kink there),
//!   and the recovery devices' trigger altitudes;
//! - time events ([`Flight::next_time_event`]): the burn end, the thrust table's points, the
//!   recovery devices' deployments and ends of fill.
//!
//! An indicator that does not apply in the current phase holds a constant, so it cannot
//! cross zero; it takes its real value from the event at which it starts to apply.

use crate::atmosphere::{layer_base, layer_of, LAYERS};
use crate::dynamics::{self, Forces, Mode, Phase, State, M, N, VZ, X, Z};
use crate::flight::Flight;
use crate::params::{AfterImpact, ChuteTrigger, DragModel, Params, ThrustModel};
use crate::{aero, peaks, thrust, wind};

/// Number of continuous states.
pub const STATES: usize = N;

/// The variables that hold the states, in the state vector's order (`dynamics::X` ..).
pub const STATE_NAMES: [&str; N] = [
    "downrange",
    "h",
    "vx",
    "vz",
    "m",
    "negative_impulse",
    "crossrange",
    "vy",
];

/// The event indicators, in the order a host receives them, each with its function
/// ([`Indicator::value`]), the direction of the crossing that is the event
/// ([`Indicator::rising`]) and what the flight does then ([`Indicator::event`]: one
/// [`Event`], whose action, sensitivity jump and log line `flight.rs` gives, for both
/// interfaces). Model exchange hands the indicators to the host. Co-simulation looks for the
/// same crossings on its own steps in `Flight::first_event`, written out per event rather than
/// as a loop over these functions: the loop cost 7 % more instructions per flight (callgrind,
/// 199,837 against 186,181). `fmu/model/tests/hybrid.rs` holds the two to the same events in
/// the same order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Indicator {
    /// On the pad: thrust along the launch direction minus the weight's component, per kg.
    Liftoff,
    /// On the rail: distance travelled along it minus its length.
    RailExit,
    /// While the motor may burn: propellant left (mass minus dry mass).
    FlameOut,
    /// In free flight: vertical velocity.
    Apogee,
    /// In free flight: height above the pad.
    Impact,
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
    /// While recovery device `0` waits for its trigger altitude: height minus it.
    ChuteAltitude(usize),
}

/// What happens at an event: the flight's discrete change (`Flight::apply`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Event {
    Liftoff,
    RailExit,
    FlameOut,
    /// Crossing into ISA layer `0`.
    Layer(usize),
    /// Crossing into wind profile segment `0`.
    Wind(usize),
    /// Crossing into CD table segment `0`.
    Mach(usize),
    /// The Fourier series crosses zero: the delivered thrust max(0, command) has a kink
    /// there (and the sensitivities' right-hand side a jump), so a step ends on it.
    ThrustZero,
    Impact,
    /// The apogee: the end with `end_at_apogee`; else the trigger of the devices that wait
    /// for it (co-simulation ends a step on it only then; elsewhere the apogee is located
    /// inside a step without a change of mode).
    Apogee,
    /// Descending through recovery device `0`'s trigger altitude.
    ChuteAltitude(usize),
}

impl Indicator {
    pub const ALL: [Indicator; 16] = [
        Indicator::Liftoff,
        Indicator::RailExit,
        Indicator::FlameOut,
        Indicator::Apogee,
        Indicator::Impact,
        Indicator::LayerAbove,
        Indicator::LayerBelow,
        Indicator::WindAbove,
        Indicator::WindBelow,
        Indicator::MachAbove,
        Indicator::MachBelow,
        Indicator::ThrustZero,
        Indicator::ChuteAltitude(0),
        Indicator::ChuteAltitude(1),
        Indicator::ChuteAltitude(2),
        Indicator::ChuteAltitude(3),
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
            Indicator::ChuteAltitude(0) => "chute_altitude_1",
            Indicator::ChuteAltitude(1) => "chute_altitude_2",
            Indicator::ChuteAltitude(2) => "chute_altitude_3",
            Indicator::ChuteAltitude(_) => "chute_altitude_4",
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
            Indicator::ChuteAltitude(_) => {
                "while the recovery device waits for its trigger altitude (in free flight): \
                 height minus chute_altitude"
            }
        }
    }
    /// Whether the event is the indicator's rising crossing (else its falling one); None for
    /// the series' zero crossings, which are kinks both ways.
    pub fn rising(self) -> Option<bool> {
        use Indicator::*;
        match self {
            Liftoff | RailExit | LayerAbove | WindAbove | MachAbove => Some(true),
            FlameOut | Apogee | Impact | LayerBelow | WindBelow | MachBelow | ChuteAltitude(_) => {
                Some(false)
            }
            ThrustZero => None,
        }
    }

    /// Whether the indicator applies in `mode` (a phase, a burning motor, a table with a
    /// point beyond the held segment).
    pub(crate) fn applies(self, p: &Params, mode: &Mode, flight: &Flight) -> bool {
        let off_pad = matches!(mode.phase, Phase::Rail | Phase::Free);
        let free = mode.phase == Phase::Free;
        let has = |xs: &[f64], k: usize| xs.len() >= 2 && k < xs.len();
        let winds = || wind::table(p).0;
        let machs = || aero::table(p).0;
        let mach_table = off_pad && p.drag_model == DragModel::MachTable;
        match self {
            Indicator::Liftoff => mode.phase == Phase::Pad,
            Indicator::RailExit => mode.phase == Phase::Rail,
            Indicator::FlameOut => mode.thrust_on,
            Indicator::Apogee | Indicator::Impact => free,
            Indicator::LayerAbove => off_pad && mode.layer + 1 < LAYERS,
            Indicator::LayerBelow => off_pad && mode.layer > 0,
            Indicator::WindAbove => off_pad && has(winds(), mode.wind_segment),
            Indicator::WindBelow => {
                off_pad && mode.wind_segment >= 1 && has(winds(), mode.wind_segment - 1)
            }
            Indicator::MachAbove => mach_table && machs().get(mode.cd_segment).is_some(),
            Indicator::MachBelow => {
                mach_table && mode.cd_segment >= 1 && machs().get(mode.cd_segment - 1).is_some()
            }
            Indicator::ThrustZero => mode.thrust_on && p.thrust_model == ThrustModel::Fourier,
            Indicator::ChuteAltitude(k) => {
                free && flight.chutes.waits_for(p, k, ChuteTrigger::Altitude)
            }
        }
    }

    /// The indicator at time `t` and state `y` in `mode`, where it [`applies`](Self::applies).
    /// `forces` gives the forces there (evaluated only by the indicators that need them).
    pub(crate) fn value(
        self,
        p: &Params,
        mode: &Mode,
        t: f64,
        y: &State,
        forces: impl Fn() -> Forces,
    ) -> f64 {
        let at = |xs: &[f64], k: usize| xs[k];
        match self {
            Indicator::Liftoff => dynamics::liftoff_margin(p, mode, &forces(), y[M]),
            Indicator::RailExit => {
                let a = &mode.angles;
                y[X] * a.cos_gamma0 + y[Z] * a.sin_gamma0 - p.rail_length
            }
            Indicator::FlameOut => y[M] - p.dry_mass(),
            Indicator::Apogee => y[VZ],
            Indicator::Impact => y[Z],
            Indicator::LayerAbove => dynamics::isa_altitude(p, y[Z]) - layer_base(mode.layer + 1),
            Indicator::LayerBelow => dynamics::isa_altitude(p, y[Z]) - layer_base(mode.layer),
            Indicator::WindAbove => y[Z] - at(wind::table(p).0, mode.wind_segment),
            Indicator::WindBelow => y[Z] - at(wind::table(p).0, mode.wind_segment - 1),
            Indicator::MachAbove => forces().mach() - at(aero::table(p).0, mode.cd_segment),
            Indicator::MachBelow => forces().mach() - at(aero::table(p).0, mode.cd_segment - 1),
            Indicator::ThrustZero => thrust::command(p, t, mode.harmonics),
            Indicator::ChuteAltitude(k) => y[Z] - p.chute_altitude[k],
        }
    }

    /// What the flight does at the event, in `mode`.
    pub(crate) fn event(self, mode: &Mode) -> Option<Event> {
        Some(match self {
            Indicator::Liftoff => Event::Liftoff,
            Indicator::RailExit => Event::RailExit,
            Indicator::FlameOut => Event::FlameOut,
            Indicator::Apogee => Event::Apogee,
            Indicator::Impact => Event::Impact,
            Indicator::LayerAbove => Event::Layer(mode.layer + 1),
            Indicator::LayerBelow => Event::Layer(mode.layer.checked_sub(1)?),
            Indicator::WindAbove => Event::Wind(mode.wind_segment + 1),
            Indicator::WindBelow => Event::Wind(mode.wind_segment.checked_sub(1)?),
            Indicator::MachAbove => Event::Mach(mode.cd_segment + 1),
            Indicator::MachBelow => Event::Mach(mode.cd_segment.checked_sub(1)?),
            Indicator::ThrustZero => Event::ThrustZero,
            Indicator::ChuteAltitude(k) => Event::ChuteAltitude(k),
        })
    }
}

/// Number of event indicators.
pub const INDICATORS: usize = Indicator::ALL.len();

/// The value of an indicator that does not apply now.
const IDLE: f64 = 1.0;

/// A flight event, as a host's log shows it; times since ignition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Milestone {
    Liftoff {
        t: f64,
    },
    RailExit {
        t: f64,
        speed: f64,
    },
    FlameOut {
        t: f64,
    },
    BurnEnd {
        t: f64,
    },
    Apogee {
        t: f64,
        h: f64,
    },
    Impact {
        t: f64,
        speed: f64,
        rest: bool,
    },
    /// Recovery device `device` (1-based) deploys at height `h` above the pad and ground
    /// speed `speed`.
    Deploy {
        device: usize,
        t: f64,
        h: f64,
        speed: f64,
    },
}

impl Milestone {
    /// When it happens.
    pub fn t(&self) -> f64 {
        match *self {
            Milestone::Liftoff { t }
            | Milestone::RailExit { t, .. }
            | Milestone::FlameOut { t }
            | Milestone::BurnEnd { t }
            | Milestone::Apogee { t, .. }
            | Milestone::Impact { t, .. }
            | Milestone::Deploy { t, .. } => t,
        }
    }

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
            Milestone::Deploy {
                device,
                t,
                h,
                speed,
            } => Milestone::Deploy {
                device,
                t: t + t0,
                h,
                speed,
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
            Milestone::Deploy {
                device,
                t,
                h,
                speed,
            } => write!(
                f,
                "recovery device {device} deploys at t = {t} s at h = {h} m, {speed} m/s"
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
        let forces = || dynamics::forces(p, mode, self.t, &self.y);
        Indicator::ALL.map(|i| {
            if i.applies(p, &mode, self) {
                i.value(p, &mode, self.t, &self.y, forces)
            } else {
                IDLE
            }
        })
    }

    /// The next time event after now (time since ignition): the burn end, the thrust
    /// table's next point (its start, where a table that starts late ignites, and its end),
    /// a recovery device's deployment or end of fill.
    pub fn next_time_event(&self, p: &Params) -> Option<f64> {
        if self.phase == Phase::Ended {
            return None;
        }
        let chutes = self.chutes.next_time(p, self.t);
        if self.flamed_out || self.t >= p.t_burn {
            return chutes.is_finite().then_some(chutes);
        }
        let start = thrust::window(p).start;
        let next = p
            .t_burn
            .min(thrust::next_breakpoint(p, self.t))
            .min(if start > self.t { start } else { f64::INFINITY })
            .min(chutes);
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
                self.motor_ends(p, log);
            }
            self.deploy_due(p, log);
            // A host locates a crossing to within its root tolerance (CVode: about 1e-14 of
            // the time), on either side of it. Each decision is taken a moment later along
            // the motion, `ahead`, so that an event located just short of its crossing
            // still happens: left undone, the host would restart with the indicator a hair
            // from zero and may never see it cross (CVode masks a root at its restart).
            // Where the flight leads, found again only after an event changed it.
            let mut next = self.ahead(p);
            for indicator in Indicator::ALL {
                if self.phase == Phase::Ended {
                    break;
                }
                let mode = next.held_mode(p);
                let forces = || dynamics::forces(p, mode, next.t, &next.y);
                if !indicator.applies(p, &mode, &next) {
                    continue;
                }
                let v = indicator.value(p, &mode, next.t, &next.y, forces);
                let crossed = match indicator.rising() {
                    Some(true) => v > 0.0,
                    Some(false) => v <= 0.0,
                    None => false,
                };
                let happens = crossed
                    && match indicator {
                        // Through zero from above only: not at lift-off, nor a second time.
                        Indicator::Impact => self.y[VZ] < 0.0,
                        Indicator::Apogee => !self.apogee_reached && self.y[Z] > 0.0,
                        // Descending through it, from above it.
                        Indicator::ChuteAltitude(k) => {
                            self.y[VZ] < 0.0 && self.h_max > p.chute_altitude[k]
                        }
                        _ => true,
                    };
                if !happens {
                    continue;
                }
                if let Some(event) = indicator.event(&self.held_mode(p)) {
                    states_changed |= event == Event::Impact;
                    self.apply(p, event, log);
                }
                next = self.ahead(p);
            }
            // The held formulas: those of where the flight goes on from here (the events
            // above have set them; this also puts right a state a host set far away).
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
