"""Independent reference of the Rocket3DOF FMU in three dimensions, with a wind that has a
direction and recovery devices (parachutes) -- plain numpy + scipy, written from the written
specification (issue 18), not from the Rust code.

It extends ``reference`` (whose ISA atmosphere, thrust models and parameter names it reuses):

* Frame: flat non-rotating Earth, constant ``g``, position (east, north, up) from the pad,
  the launch direction e = (cos gamma0 sin azimuth, cos gamma0 cos azimuth, sin gamma0),
  ``azimuth`` clockwise from north.
* Wind: profile points k at heights ``wind_h[k]`` above the pad, speed ``wind_speed[k] *
  wind_scale`` blowing FROM ``wind_from[k] + wind_turn`` (clockwise from north; default pi,
  from the south, towards north). Its east and north components (not the speed and
  direction) are linear in height between the points and constant beyond the ends.
* Forces: thrust ``thrust_scale`` times the commanded thrust (mass flow -F/(g Isp)); drag
  D = q (S_ref CD + sum of the deployed canopies' areas), q = rho |v - w|^2 / 2. In free
  flight thrust and drag act along u = (v - w)/|v - w|: a = (F - D)/m u - g e_up (CL = 0,
  alpha_T = 0 only). On the pad nothing moves until F > m g sin(gamma0); on the rail only the
  force components along it act, the vehicle cannot slide back below the rail's foot; the rail
  ends when the distance from the foot is ``rail_length``.
* Parachutes: device k deploys ``delay`` s after its trigger (``apogee``: the first downward
  zero of the vertical speed; ``altitude``: descending through ``altitude`` m above the pad;
  ``burnout``: flame-out or t_burn, whichever is first); its drag area grows linearly from 0
  to ``cds`` over ``fill`` s. Deployed areas add to each other and to the body's S_ref CD.

Integration: scipy DOP853 piecewise; segments end at terminal events (lift-off, rail exit,
flame-out, apogee, a chute's altitude, every wind point's and ISA layer base's height --
where the right-hand side has a kink -- and ground impact) and at time breakpoints (t_burn,
table points, each deployment and the end of each fill), so that no step straddles a jump or
a kink.

State vector: y = [east, north, up, v_east, v_north, v_up, m].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
from scipy.integrate import solve_ivp

from .reference import ISA_H_BASE, Rocket, atmosphere

__all__ = ["Chute", "Rocket3D", "Flight3D", "simulate", "RTOL", "ATOL", "TRIGGERS"]

RTOL = 1e-11
ATOL = 1e-10  # m, m/s, kg: with a rail there is no V0-sized gravity turn to resolve

TRIGGERS = {"apogee": 1, "altitude": 2, "burnout": 3}
PAD, RAIL, FLIGHT = "pad", "rail", "flight"


@dataclass
class Chute:
    """One recovery device: drag area ``cds`` (m2, CD times area), what triggers it, the
    height (``altitude`` trigger), the delay after the trigger and the fill time (s)."""

    cds: float
    trigger: str = "apogee"
    altitude: float = 0.0
    delay: float = 0.0
    fill: float = 0.0

    def area(self, t: float, t_deploy: float, filling: bool) -> float:
        """Drag area at t (>= t_deploy): linear from 0 over the fill time while ``filling``."""
        if filling and self.fill > 0.0:
            return self.cds * (t - t_deploy) / self.fill
        return self.cds


@dataclass
class Rocket3D(Rocket):
    """``reference.Rocket`` plus the parameters of issue 18 (FMU names, SI units, rad).

    ``wind_from`` has one direction per ``wind_h`` point (empty: pi for all, the FMU's default).
    ``after_impact`` is 2 (rest) so that a long run keeps the landing values.
    """

    rail_length: float = 5.0
    gamma0: float = math.radians(85.0)
    azimuth: float = 0.0
    wind_from: List[float] = field(default_factory=list)
    wind_scale: float = 1.0
    wind_turn: float = 0.0
    thrust_scale: float = 1.0
    chutes: List[Chute] = field(default_factory=list)
    after_impact: int = 2

    def __post_init__(self):
        if self.CL != 0.0 or self.alpha_T != 0.0 or self.skin_friction:
            raise ValueError("reference3d models CL = 0, alpha_T = 0 and no skin friction only")
        if self.wind_from and len(self.wind_from) != len(self.wind_h):
            raise ValueError("wind_from needs one direction per wind_h point")
        if len(self.chutes) > 4:
            raise ValueError("at most 4 recovery devices")

    # -- geometry and air --------------------------------------------------------------------
    @property
    def launch_direction(self) -> np.ndarray:
        cg = math.cos(self.gamma0)
        return np.array([cg * math.sin(self.azimuth), cg * math.cos(self.azimuth),
                         math.sin(self.gamma0)])

    def wind_components(self):
        """(heights, east components, north components) of the profile points."""
        frm = self.wind_from or [math.pi] * len(self.wind_h)
        speed = [s * self.wind_scale for s in self.wind_speed]
        # Blowing FROM direction f: towards f + pi, i.e. -speed * (sin f, cos f).
        east = [-s * math.sin(f + self.wind_turn) for s, f in zip(speed, frm)]
        north = [-s * math.cos(f + self.wind_turn) for s, f in zip(speed, frm)]
        return list(self.wind_h), east, north

    def wind_en(self, z: float):
        """(east, north) wind at height z above the pad [m/s]."""
        if not self.wind_h:
            return 0.0, 0.0
        h, e, n = self.wind_components()
        return float(np.interp(z, h, e)), float(np.interp(z, h, n))

    def canopy_area(self, t: float, parts) -> float:
        """The canopies' drag area at t; ``parts`` lists the deployed devices as (Chute,
        t_deploy, filling) in deployment order. They add (the drogue stays attached)."""
        return sum(c.area(t, td, filling) for c, td, filling in parts)

    def drag_area(self, mach: float, cda_chutes: float) -> float:
        """The drag area [m2] at a Mach number with the canopies' area: the body's S_ref CD
        keeps acting under the canopies."""
        return self.S_ref * self.drag_coefficient(mach) + cda_chutes

    def levels(self) -> List[float]:
        """Heights above the pad where the right-hand side has a kink: wind points and the
        ISA layer bases (the atmosphere is evaluated at h0 + h)."""
        out = set(float(h) for h in self.wind_h)
        out |= {float(hb) - self.h0 for hb in ISA_H_BASE[1:]}
        return sorted(h for h in out if h > 0.0)

    # -- FMU start values ----------------------------------------------------------------------
    def start_values(self, include_defaults: bool = False) -> Dict[str, object]:
        """The FMI 2.0 start values (element names ``wind_from[k]``, ``chute_cds[k]``...)."""
        sv = Rocket.start_values(self, include_defaults=include_defaults)
        # Rocket.start_values omits values equal to ITS defaults; ours differ: write them.
        for name in ("rail_length", "gamma0"):
            sv[name] = float(getattr(self, name))
        sv.update({"azimuth": self.azimuth, "wind_scale": self.wind_scale,
                   "wind_turn": self.wind_turn, "thrust_scale": self.thrust_scale,
                   "after_impact": self.after_impact, "chute_n": len(self.chutes)})
        for k, f in enumerate(self.wind_from, start=1):
            sv[f"wind_from[{k}]"] = float(f)
        for k, c in enumerate(self.chutes, start=1):
            sv[f"chute_cds[{k}]"] = float(c.cds)
            sv[f"chute_trigger[{k}]"] = TRIGGERS[c.trigger]
            sv[f"chute_altitude[{k}]"] = float(c.altitude)
            sv[f"chute_delay[{k}]"] = float(c.delay)
            sv[f"chute_fill[{k}]"] = float(c.fill)
        return sv


# ---------------------------------------------------------------------------------------------
# Dynamics
# ---------------------------------------------------------------------------------------------


def air(rocket: Rocket3D, y: Sequence[float], cda_chutes: float):
    """(air-relative velocity, its magnitude, q, drag D [N], rho)."""
    E, N, U, vE, vN, vU, m = y
    wE, wN = rocket.wind_en(U)
    va = np.array([vE - wE, vN - wN, vU])
    V = float(np.linalg.norm(va))
    T, P, rho, a_snd = atmosphere(rocket.h0 + U, rocket.geopotential)
    q = 0.5 * rho * V * V
    D = q * rocket.drag_area(V / a_snd, cda_chutes)
    return va, V, q, D, rho


def derivatives(rocket: Rocket3D, t: float, y: Sequence[float], phase: str, F: float,
                cda_chutes: float) -> np.ndarray:
    """dy/dt in a phase, for thrust F [N] and the canopies' drag area [m2]."""
    m = y[6]
    mdot = -F / (rocket.g * rocket.Isp)
    if phase == PAD:
        return np.array([0.0] * 6 + [mdot])
    va, V, q, D, rho = air(rocket, y, cda_chutes)
    e = rocket.launch_direction
    u = va / V if V > 0.0 else e
    vel = np.asarray(y[3:6], dtype=float)
    if phase == RAIL:
        force = F * e - D * u
        along = float(force @ e) / m - rocket.g * e[2]
        s, v_along = float(np.asarray(y[0:3]) @ e), float(vel @ e)
        if s <= 0.0 and v_along <= 0.0 and along < 0.0:
            along = 0.0  # resting on the rail's foot
        return np.concatenate([vel, along * e, [mdot]])
    acc = (F - D) / m * u
    acc[2] -= rocket.g
    return np.concatenate([vel, acc, [mdot]])


# ---------------------------------------------------------------------------------------------
# Integration
# ---------------------------------------------------------------------------------------------


@dataclass
class Segment:
    t0: float
    t1: float
    phase: str
    sol: object


@dataclass
class Flight3D:
    """Result of ``simulate``: event times and the landing, and the dense trajectory."""

    rocket: Rocket3D
    segments: List[Segment] = field(default_factory=list)
    t_end: float = 0.0
    t_liftoff: Optional[float] = None
    t_rail_exit: Optional[float] = None
    t_burnout: Optional[float] = None
    t_flameout: Optional[float] = None
    t_apogee: Optional[float] = None
    h_max: Optional[float] = None
    apogee_east: Optional[float] = None
    apogee_north: Optional[float] = None
    t_trigger: List[Optional[float]] = field(default_factory=list)
    t_deploy: List[Optional[float]] = field(default_factory=list)
    t_impact: Optional[float] = None
    east: Optional[float] = None
    north: Optional[float] = None
    v_impact: Optional[float] = None
    n_segments: int = 0

    @property
    def chutes_deployed(self) -> int:
        return sum(1 for td in self.t_deploy if td is not None and td <= self.t_end)

    def state(self, t: float) -> np.ndarray:
        for seg in self.segments:
            if t <= seg.t1:
                return np.asarray(seg.sol(min(max(t, seg.t0), seg.t1)), dtype=float)
        return np.asarray(self.segments[-1].sol(self.segments[-1].t1), dtype=float)

    def outputs(self) -> Dict[str, float]:
        """The FMU-named results the tests compare."""
        out = {"east": self.east, "north": self.north, "t_impact": self.t_impact,
               "v_impact": self.v_impact, "h_max": self.h_max, "t_apogee": self.t_apogee,
               "apogee_east": self.apogee_east, "apogee_north": self.apogee_north,
               "chutes_deployed": self.chutes_deployed}
        for k in range(1, 5):  # as the FMU: 0 for a device not deployed (or not in use)
            td = self.t_deploy[k - 1] if k <= len(self.t_deploy) else None
            out[f"t_deploy[{k}]"] = 0.0 if td is None or td > self.t_end else td
        return out


def _event(fun, direction: float):
    fun.terminal = True
    fun.direction = direction
    return fun


def _chute_area_function(rocket: Rocket3D, t_deploy: List[Optional[float]], t0: float,
                         t1: float) -> Callable[[float], float]:
    """The canopies' total drag area on [t0, t1] (no deployment or fill end inside it)."""
    tm = 0.5 * (t0 + t1)
    parts = []
    for c, td in sorted(((c, td) for c, td in zip(rocket.chutes, t_deploy) if td is not None),
                        key=lambda ct: ct[1]):
        if td <= tm:
            parts.append((c, td, c.fill > 0.0 and tm < td + c.fill))
    if not parts:
        return lambda t: 0.0
    return lambda t: rocket.canopy_area(t, parts)


def simulate(rocket: Rocket3D, t_end: float = 5000.0, rtol: float = RTOL,
             atol: float = ATOL, retuned: Optional[Tuple[float, Rocket3D]] = None) -> Flight3D:
    """Fly ``rocket`` to ground impact (or t_end).

    ``retuned = (t, other)``: from time t on the air is ``other``'s (its wind: a host that sets
    the tunable wind parameters between two communication points); t is a segment boundary,
    so no integration step straddles the change. Everything else stays ``rocket``'s."""
    e = rocket.launch_direction
    y = np.concatenate([[0.0, 0.0, 0.0], rocket.V0 * e, [rocket.m0]])
    t = 0.0
    phase = PAD
    burned_out = False  # the propellant is gone (flame-out): no thrust any more
    fl = Flight3D(rocket=rocket, t_trigger=[None] * len(rocket.chutes),
                  t_deploy=[None] * len(rocket.chutes))
    after_pad = RAIL if rocket.rail_length > 0.0 else FLIGHT
    sg = math.sin(rocket.gamma0)
    breakpoints = set(p for p in rocket.time_breakpoints() if p < t_end)
    breakpoints.add(t_end)
    if retuned is not None and 0.0 < retuned[0] < t_end:
        breakpoints.add(retuned[0])
    scale = rocket.thrust_scale
    levels = rocket.levels()

    def trigger(k: int, when: float) -> None:
        if fl.t_trigger[k] is not None:
            return
        fl.t_trigger[k] = when
        td = when + rocket.chutes[k].delay
        fl.t_deploy[k] = td
        breakpoints.add(td)
        if rocket.chutes[k].fill > 0.0:
            breakpoints.add(td + rocket.chutes[k].fill)

    def burnout(when: float) -> None:
        if fl.t_burnout is None:
            fl.t_burnout = when
            for k, c in enumerate(rocket.chutes):
                if c.trigger == "burnout":
                    trigger(k, when)

    guard = 0
    while t < t_end:
        guard += 1
        if guard > 10000:
            raise RuntimeError("reference3d: too many segments")
        if phase == PAD:
            F0 = scale * rocket.thrust(t, y[6], burned_out)
            if F0 > y[6] * rocket.g * sg:
                phase = after_pad
                fl.t_liftoff = t
        t_next = min(p for p in breakpoints if p > t)
        raw = rocket.segment_thrust(t, t_next, burned_out)
        F_of = (lambda tt: scale * raw(tt))
        cda_of = _chute_area_function(rocket, fl.t_deploy, t, t_next)

        events, kinds = [], []
        if phase == PAD:
            events.append(_event(lambda tt, yy: F_of(tt) - yy[6] * rocket.g * sg, 1.0))
            kinds.append(("liftoff", None))
        if phase == RAIL:
            events.append(_event(lambda tt, yy: math.sqrt(yy[0] ** 2 + yy[1] ** 2 + yy[2] ** 2)
                                 - rocket.rail_length, 1.0))
            kinds.append(("rail_exit", None))
        if not burned_out:
            events.append(_event(lambda tt, yy: yy[6] - rocket.m_dry, -1.0))
            kinds.append(("flameout", None))
        if phase == FLIGHT:
            if fl.t_apogee is None:
                events.append(_event(lambda tt, yy: yy[5], -1.0))
                kinds.append(("apogee", None))
            for k, c in enumerate(rocket.chutes):
                if c.trigger == "altitude" and fl.t_trigger[k] is None and y[2] > c.altitude:
                    events.append(_event(lambda tt, yy, h=c.altitude: yy[2] - h, -1.0))
                    kinds.append(("altitude", k))
            z0 = y[2]
            for h in levels:
                if abs(h - z0) > 1e-9 * max(1.0, h):
                    events.append(_event(lambda tt, yy, h=h: yy[2] - h, 1.0 if h > z0 else -1.0))
                    kinds.append(("level", h))
            events.append(_event(lambda tt, yy: yy[2], -1.0))
            kinds.append(("impact", None))

        ph = phase
        air_of = retuned[1] if retuned is not None and t >= retuned[0] else rocket
        sol = solve_ivp(lambda tt, yy: derivatives(air_of, tt, yy, ph, F_of(tt), cda_of(tt)),
                        (t, t_next), y, method="DOP853", rtol=rtol, atol=atol,
                        events=events or None, dense_output=True)
        if sol.status == -1:
            raise RuntimeError(f"solve_ivp failed at t={sol.t[-1]}: {sol.message}")
        t_stop = float(sol.t[-1])
        fl.segments.append(Segment(t, t_stop, ph, sol.sol))
        fl.n_segments += 1
        y = np.array(sol.y[:, -1], dtype=float)
        fired = set()
        if sol.status == 1:
            for kind, te in zip(kinds, sol.t_events):
                if len(te) and abs(float(te[-1]) - t_stop) <= 1e-12 * max(1.0, t_stop):
                    fired.add(kind)
        t = fl.t_end = t_stop
        if sol.status == 0 and rocket.t_burn == t_stop:
            burnout(t_stop)
        if ("impact", None) in fired:
            fl.t_impact = t
            fl.east, fl.north = float(y[0]), float(y[1])
            fl.v_impact = float(np.linalg.norm(y[3:6]))
            break
        if ("flameout", None) in fired:
            burned_out = True
            fl.t_flameout = t
            y[6] = rocket.m_dry
            burnout(t)
        if ("liftoff", None) in fired:
            phase = after_pad
            fl.t_liftoff = t
        if ("rail_exit", None) in fired:
            phase = FLIGHT
            fl.t_rail_exit = t
        if ("apogee", None) in fired:
            fl.t_apogee, fl.h_max = t, float(y[2])
            fl.apogee_east, fl.apogee_north = float(y[0]), float(y[1])
            for k, c in enumerate(rocket.chutes):
                if c.trigger == "apogee":
                    trigger(k, t)
        for kind, k in fired:
            if kind == "altitude":
                trigger(k, t)
    return fl


if __name__ == "__main__":  # quick look: python -m rocket_harness.reference3d
    r = Rocket3D(wind_h=[0.0, 1000.0], wind_speed=[3.0, 10.0], wind_from=[math.radians(270)] * 2,
                 chutes=[Chute(0.8, "apogee", delay=1.0), Chute(6.0, "altitude", 300.0, fill=2.0)])
    f = simulate(r)
    print(f.outputs(), f.n_segments)
