"""Independent reference model of the Rocket3DOF FMU (plain numpy + scipy).

This module re-implements, from the written specification only (no code shared
with the Rust FMU, and nothing imported from the FMU side of this package: it
needs numpy and scipy only), the 3-DOF point-mass sounding-rocket model of the
paper (Abdulkerim 2022, Simulating Rocket Trajectory Using JSBSim and Optimal
Thrust Profile for Maximizing Altitude of a Sounding Rocket): flat
non-rotating Earth, constant g, ISA 1976 atmosphere, thrust from a Fourier series, a table or a constant input, mass
flow F/(g*Isp), optional skin friction and geopotential altitude conversion.
It is integrated with scipy's DOP853 (rtol=1e-10, atol=1e-13 by default; see
RTOL/ATOL for why atol is tighter than 1e-10) with event location for the
apogee, ground impact, flame-out and lift-off.

Public API (used by test_fmu_fmpy.py, the JSBSim comparison tests and
scripts/bench.py):

    Rocket                 dataclass of all FMU parameters (FMU names, SI units),
                           defaults = paper Table 1 with neutral thrust.
    Rocket.start_values()  dict {FMU variable name: value} for fmpy.
    Rocket.thrust(t, m)    thrust F [N] at time t with current mass m.
    isa(H)                 ISA 1976 (T, P, rho, a) at geopotential altitude H.
    atmosphere(z, geopotential)  same, for geometric altitude z and the FMU flag.
    simulate(rocket, ...)  -> Trajectory (dense states, h_max, t_apogee, t_impact).
    apogee(rocket)         -> (h_max, t_apogee), stopping at the apogee.

State vector (same order everywhere): y = [x, z, vx, vz, m]
(x = downrange r [m], z = altitude h [m], velocities [m/s], mass [kg]).

Phases: the rocket rests on the pad (only the mass changes) until
F*cos(alpha_T) > m*g*sin(gamma0); then, if rail_length > 0, it slides along the
launch direction (no motion normal to the rail; this rail model is this
module's interpretation, the FMU spec only defines rail_length = 0) until it
has travelled rail_length; then free flight until ground impact (z = 0 going
down).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
from scipy.integrate import solve_ivp

__all__ = [
    "N_FOURIER",
    "TABLE_MAX",
    "FOURIER",
    "TABLE",
    "INPUT",
    "Rocket",
    "Trajectory",
    "isa",
    "atmosphere",
    "geopotential_altitude",
    "dynamic_viscosity",
    "skin_friction_drag",
    "simulate",
    "apogee",
    "aero",
    "derivatives",
    "RTOL",
    "ATOL",
]

# ---------------------------------------------------------------------------
# Constants
# ---------------------------------------------------------------------------

N_FOURIER = 12  #: number of Fourier harmonics a[1..12], b[1..12]
TABLE_MAX = 64  #: maximum number of thrust table points

FOURIER, TABLE, INPUT = 1, 2, 3  #: thrust_model enumeration values

# ISA 1976 (molecular-scale temperature, geopotential altitude)
ISA_G0 = 9.80665  # m/s^2
ISA_R = 8314.32 / 28.9644  # J/(kg K)
ISA_GAMMA = 1.4
ISA_T0 = 288.15  # K
ISA_P0 = 101325.0  # Pa
ISA_H_BASE = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0])
ISA_LAPSE = np.array([-6.5, 0.0, 1.0, 2.8, 0.0, -2.8, -2.0, 0.0]) * 1e-3  # K/m; last: isothermal
EARTH_R0 = 6356766.0  # m, radius for the geopotential conversion

# Integration tolerances.  rtol = 1e-10 as specified.  atol is 1e-13, not
# 1e-10: the launch speed V0 = 1e-3 m/s makes the first ~1e-4 s a fast
# gravity turn (dgamma/dt = -g*cos(gamma)/V ~ -1700 rad/s at gamma0 = 80 deg),
# and atol = 1e-10 is only 1e-7 relative on that velocity.  Measured: with
# atol = 1e-10 the apogee is off by 3.8 cm (gamma0 = 80 deg) and 4.3 cm
# (alpha_T = 0.02 rad) against rtol = atol = 1e-13; with atol = 1e-13 the
# error is below 2e-5 m for every test case (and 1e-5 m for the default).
RTOL = 1e-10
ATOL = 1e-13


def _isa_base_values() -> Tuple[np.ndarray, np.ndarray]:
    """Temperature and pressure at the base of each ISA layer (chained from sea level)."""
    t_base = [ISA_T0]
    p_base = [ISA_P0]
    for i in range(len(ISA_H_BASE) - 1):
        dh = ISA_H_BASE[i + 1] - ISA_H_BASE[i]
        tb, pb, lapse = t_base[i], p_base[i], ISA_LAPSE[i]
        t_top = tb + lapse * dh
        if lapse == 0.0:
            p_top = pb * math.exp(-ISA_G0 * dh / (ISA_R * tb))
        else:
            p_top = pb * (tb / t_top) ** (ISA_G0 / (ISA_R * lapse))
        t_base.append(t_top)
        p_base.append(p_top)
    return np.array(t_base), np.array(p_base)


ISA_T_BASE, ISA_P_BASE = _isa_base_values()


def isa(H: float) -> Tuple[float, float, float, float]:
    """ISA 1976 at geopotential altitude H [m]: (T [K], P [Pa], rho [kg/m^3], a [m/s]).

    Layers as in the US Standard Atmosphere 1976 up to 84852 m, isothermal
    above.  Below 0 m the troposphere formula is extrapolated.
    """
    i = int(np.searchsorted(ISA_H_BASE, H, side="right")) - 1
    i = min(max(i, 0), len(ISA_H_BASE) - 1)
    tb, pb, lapse = ISA_T_BASE[i], ISA_P_BASE[i], ISA_LAPSE[i]
    dh = H - ISA_H_BASE[i]
    if lapse == 0.0:
        T = tb
        P = pb * math.exp(-ISA_G0 * dh / (ISA_R * tb))
    else:
        T = tb + lapse * dh
        P = pb * (tb / T) ** (ISA_G0 / (ISA_R * lapse))
    rho = P / (ISA_R * T)
    a = math.sqrt(ISA_GAMMA * ISA_R * T)
    return T, P, rho, a


def geopotential_altitude(z: float) -> float:
    """Geopotential altitude H = r0*z/(r0+z) for geometric altitude z [m]."""
    return EARTH_R0 * z / (EARTH_R0 + z)


def atmosphere(z: float, geopotential: bool = False) -> Tuple[float, float, float, float]:
    """ISA at altitude z as the FMU uses it.

    geopotential=False (FMU default, MATLAB atmosisa(h) convention): z is fed
    to the ISA directly.  geopotential=True: z is geometric and converted first.
    """
    return isa(geopotential_altitude(z) if geopotential else z)


def dynamic_viscosity(T: float) -> float:
    """Sutherland's law, mu = 1.458e-6 T^1.5 / (T + 110.4) [Pa s]."""
    return 1.458e-6 * T**1.5 / (T + 110.4)


def skin_friction_drag(rho: float, V: float, T: float, L: float, d: float) -> float:
    """Skin-friction drag [N]: Cf*q*S_wet with S_wet = pi*d*L.

    Cf = 0.664/sqrt(Re) (Blasius, Re < 5e5) or 0.027/Re^(1/7) (Prandtl),
    Re = rho*V*L/mu.  Zero at V = 0.
    """
    if V <= 0.0 or rho <= 0.0:
        return 0.0
    re = rho * V * L / dynamic_viscosity(T)
    cf = 0.664 / math.sqrt(re) if re < 5e5 else 0.027 / re ** (1.0 / 7.0)
    return cf * 0.5 * rho * V * V * math.pi * d * L


# ---------------------------------------------------------------------------
# Vehicle / parameters
# ---------------------------------------------------------------------------


def _zeros() -> List[float]:
    return [0.0] * N_FOURIER


@dataclass
class Rocket:
    """All FMU parameters, FMU variable names, SI units (angles in rad).

    Defaults are the paper's Table 1 with neutral thrust: a0 = None means
    a0 = m_fuel*g*Isp/t_burn, omega = None means 2*pi/t_burn (both resolved
    against the *current* m_fuel, g, Isp, t_burn).  a and b hold a[1..12] and
    b[1..12] (Python index 0 is harmonic 1).  table_t/table_F hold table_n
    points (table_n = len(table_t)).  F_in is the FMU input, held constant
    here unless F_in_fn (a function of t) is given.
    """

    m0: float = 34.68
    m_fuel: float = 10.84
    Isp: float = 196.5
    t_burn: float = 6.16
    S_ref: float = 0.01348
    d: float = 0.131
    L: float = 3.0
    CD: float = 0.24059
    CL: float = 0.0
    alpha_T: float = 0.0
    g: float = 9.81
    gamma0: float = math.radians(89.99)
    V0: float = 1e-3
    rail_length: float = 0.0
    skin_friction: bool = False
    geopotential: bool = False
    thrust_model: int = FOURIER
    a0: Optional[float] = None
    a: List[float] = field(default_factory=_zeros)
    b: List[float] = field(default_factory=_zeros)
    omega: Optional[float] = None
    table_t: List[float] = field(default_factory=list)
    table_F: List[float] = field(default_factory=list)
    F_in: float = 0.0
    F_in_fn: Optional[Callable[[float], float]] = None
    # The vehicle, site and wind of issue 11 (FMU names; the defaults change nothing).
    drag_model: str = "constant"  #: "constant" (CD) or "mach_table" (cd_table_*)
    cd_table_mach: List[float] = field(default_factory=list)
    cd_table_cd: List[float] = field(default_factory=list)
    h0: float = 0.0  #: launch-site elevation above sea level, m
    wind_h: List[float] = field(default_factory=list)  #: heights above the pad, m
    wind_speed: List[float] = field(default_factory=list)  #: m/s, blowing towards +x

    # -- air data ------------------------------------------------------------

    def wind(self, z: float) -> float:
        """Horizontal wind at height z above the pad: linear in z, constant beyond the ends."""
        if not self.wind_h:
            return 0.0
        return float(np.interp(z, self.wind_h, self.wind_speed))

    def drag_coefficient(self, mach: float) -> float:
        """CD: constant, or linear in the Mach number from the table, constant beyond its ends."""
        if self.drag_model == "mach_table":
            return float(np.interp(mach, self.cd_table_mach, self.cd_table_cd))
        return self.CD

    # -- derived quantities -------------------------------------------------

    @property
    def m_dry(self) -> float:
        """Mass when all fuel is burned [kg]."""
        return self.m0 - self.m_fuel

    @property
    def a0_value(self) -> float:
        """Fourier mean a0 [N] (neutral thrust m_fuel*g*Isp/t_burn if a0 is None)."""
        return self.m_fuel * self.g * self.Isp / self.t_burn if self.a0 is None else self.a0

    @property
    def omega_value(self) -> float:
        """Fourier base frequency [rad/s] (2*pi/t_burn if omega is None)."""
        return 2.0 * math.pi / self.t_burn if self.omega is None else self.omega

    @property
    def table_n(self) -> int:
        return len(self.table_t)

    def replace(self, **changes) -> "Rocket":
        """Copy with some fields changed (dataclasses.replace)."""
        return dataclasses.replace(self, **changes)

    # -- thrust --------------------------------------------------------------

    def fourier_raw(self, t: float) -> float:
        """Unclipped Fourier series a0 + sum a_i cos(i w t) + b_i sin(i w t) [N]."""
        w = self.omega_value
        f = self.a0_value
        for i in range(N_FOURIER):
            k = i + 1
            if self.a[i]:
                f += self.a[i] * math.cos(k * w * t)
            if self.b[i]:
                f += self.b[i] * math.sin(k * w * t)
        return f

    def table_thrust(self, t: float) -> float:
        """Linear interpolation in the table, zero outside [table_t[1], table_t[n]]."""
        tt, ff = self.table_t, self.table_F
        if not tt or t < tt[0] or t > tt[-1]:
            return 0.0
        return float(np.interp(t, tt, ff))

    def commanded_thrust(self, t: float) -> float:
        """Thrust of the selected model, before the burn-window and fuel cut-offs."""
        if self.thrust_model == FOURIER:
            return max(0.0, self.fourier_raw(t))
        if self.thrust_model == TABLE:
            return self.table_thrust(t)
        if self.thrust_model == INPUT:
            f_in = self.F_in_fn(t) if self.F_in_fn is not None else self.F_in
            return max(0.0, f_in)
        raise ValueError(f"thrust_model must be 1, 2 or 3, got {self.thrust_model}")

    def thrust(self, t: float, m: float, burned_out: bool = False) -> float:
        """Thrust F [N]: commanded thrust for 0 <= t < t_burn while fuel remains, else 0."""
        if burned_out or not (0.0 <= t < self.t_burn) or m <= self.m_dry:
            return 0.0
        return self.commanded_thrust(t)

    def segment_thrust(self, t0: float, t1: float, burned_out: bool) -> Callable[[float], float]:
        """F(t) valid on one integration segment [t0, t1] that contains no breakpoint.

        The on/off decisions (burn window, table range, fuel) are taken once
        for the segment (at its midpoint), so the integrator's stages at the
        segment ends see the smooth one-sided thrust, not a jump.  The fuel
        cut-off is an event that ends the segment, so no mass test here.
        """
        tm = 0.5 * (t0 + t1)
        if burned_out or not (0.0 <= tm < self.t_burn):
            return lambda t: 0.0
        if self.thrust_model == TABLE:
            if not self.table_t or not (self.table_t[0] <= tm <= self.table_t[-1]):
                return lambda t: 0.0
            tt, ff = np.asarray(self.table_t, float), np.asarray(self.table_F, float)
            return lambda t: float(np.interp(t, tt, ff))
        return self.commanded_thrust

    def time_breakpoints(self) -> List[float]:
        """Times where F(t) has a jump or a kink the integrator should stop at."""
        pts = [self.t_burn]
        if self.thrust_model == TABLE:
            pts += list(self.table_t)
        return sorted({p for p in pts if p > 0.0})

    # -- FMU start values ----------------------------------------------------

    def start_values(self, include_defaults: bool = True) -> Dict[str, object]:
        """{FMU variable name: value} for fmpy (arrays as 'a[1]'..., 'table_t[k]'...).

        a0 and omega are always written explicitly (resolved values) so the
        FMU and this reference agree even if the FMU's own defaulting differs.
        With include_defaults=False only fields that differ from Rocket() are
        written (a0 and omega still always are).
        """
        base = Rocket()
        sv: Dict[str, object] = {}
        scalars = [
            "m0", "m_fuel", "Isp", "t_burn", "S_ref", "d", "L", "CD", "CL",
            "alpha_T", "g", "gamma0", "V0", "rail_length", "skin_friction",
            "geopotential", "thrust_model",
        ]
        for name in scalars:
            value = getattr(self, name)
            if include_defaults or value != getattr(base, name):
                sv[name] = value
        sv["a0"] = self.a0_value
        sv["omega"] = self.omega_value
        for i in range(N_FOURIER):
            if include_defaults or self.a[i]:
                sv[f"a[{i + 1}]"] = float(self.a[i])
            if include_defaults or self.b[i]:
                sv[f"b[{i + 1}]"] = float(self.b[i])
        if self.table_t:
            sv["table_n"] = self.table_n
            for k, (tk, fk) in enumerate(zip(self.table_t, self.table_F), start=1):
                sv[f"table_t[{k}]"] = float(tk)
                sv[f"table_F[{k}]"] = float(fk)
        if self.thrust_model == INPUT:
            sv["F_in"] = float(self.F_in)
        if include_defaults or self.drag_model != base.drag_model:
            sv["drag_model"] = self.drag_model
        if self.cd_table_mach:
            sv["cd_table_n"] = len(self.cd_table_mach)
            for k, (mk, ck) in enumerate(zip(self.cd_table_mach, self.cd_table_cd), start=1):
                sv[f"cd_table_mach[{k}]"] = float(mk)
                sv[f"cd_table_cd[{k}]"] = float(ck)
        if include_defaults or self.h0 != base.h0:
            sv["h0"] = float(self.h0)
        if self.wind_h:
            sv["wind_n"] = len(self.wind_h)
            for k, (hk, wk) in enumerate(zip(self.wind_h, self.wind_speed), start=1):
                sv[f"wind_h[{k}]"] = float(hk)
                sv[f"wind_speed[{k}]"] = float(wk)
        return sv


# ---------------------------------------------------------------------------
# Dynamics
# ---------------------------------------------------------------------------

PAD, RAIL, FLIGHT = "pad", "rail", "flight"


def aero(rocket: Rocket, z: float, V: float) -> Dict[str, float]:
    """Atmosphere (at h0 + z) and aerodynamic forces at height z above the pad and air speed V."""
    T, P, rho, a_snd = atmosphere(rocket.h0 + z, rocket.geopotential)
    q = 0.5 * rho * V * V
    mach = V / a_snd
    D = q * rocket.S_ref * rocket.drag_coefficient(mach)
    if rocket.skin_friction:
        D += skin_friction_drag(rho, V, T, rocket.L, rocket.d)
    Lift = q * rocket.S_ref * rocket.CL
    return {"T": T, "P": P, "rho": rho, "a": a_snd, "q": q, "D": D, "L": Lift, "mach": mach}


def forces(rocket: Rocket, z: float, vx: float, vz: float, F: float, phase: str):
    """Thrust and aerodynamic force vectors [N] and the air data, in a phase.

    The air-relative velocity is (vx - w(z), vz). In free flight the thrust acts along it,
    rotated by alpha_T; on the pad and the rail along the launch direction (at alpha_T).
    Drag opposes the air-relative velocity, lift is normal to it (to its upper side).
    """
    ax_, az_ = vx - rocket.wind(z), vz
    V_air = math.hypot(ax_, az_)
    ae = aero(rocket, z, V_air)
    ex, ez = math.cos(rocket.gamma0), math.sin(rocket.gamma0)
    if V_air > 0.0:
        ux, uz = ax_ / V_air, az_ / V_air
    else:
        ux, uz = ex, ez
    nx, nz = -uz, ux
    if phase == FLIGHT:
        dx, dz = ux, uz
    else:
        dx, dz = ex, ez
    ca, sa = math.cos(rocket.alpha_T), math.sin(rocket.alpha_T)
    thrust = (F * (ca * dx - sa * dz), F * (ca * dz + sa * dx))
    aero_force = (-ae["D"] * ux + ae["L"] * nx, -ae["D"] * uz + ae["L"] * nz)
    return thrust, aero_force, ae, V_air


def derivatives(rocket: Rocket, t: float, y: Sequence[float], phase: str = FLIGHT,
                F: Optional[float] = None) -> np.ndarray:
    """dy/dt for y = [x, z, vx, vz, m] in the given phase.

    F is the thrust [N]; if None it is rocket.thrust(t, m). On the rail only the force
    components along the rail move the vehicle (the rail takes the normal ones); at the
    rail's foot it cannot slide back.
    """
    x, z, vx, vz, m = y
    if F is None:
        F = rocket.thrust(t, m)
    mdot = -F / (rocket.g * rocket.Isp)
    if phase == PAD:
        return np.array([0.0, 0.0, 0.0, 0.0, mdot])
    thrust, aero_force, _, _ = forces(rocket, z, vx, vz, F, phase)
    fx, fz = thrust[0] + aero_force[0], thrust[1] + aero_force[1]
    if phase == RAIL:
        ex, ez = math.cos(rocket.gamma0), math.sin(rocket.gamma0)
        along = (fx * ex + fz * ez) / m - rocket.g * ez
        s_along, v_along = x * ex + z * ez, vx * ex + vz * ez
        if s_along <= 0.0 and v_along <= 0.0 and along < 0.0:
            along = 0.0
        return np.array([vx, vz, along * ex, along * ez, mdot])
    return np.array([vx, vz, fx / m, fz / m - rocket.g, mdot])


def g_load(rocket: Rocket, t: float, y: Sequence[float], phase: str, F: float) -> float:
    """|thrust + aerodynamic force| / (m g0): what an accelerometer in the payload reads,
    without the pad's and the rail's reactions."""
    x, z, vx, vz, m = y
    thrust, aero_force, _, _ = forces(rocket, z, vx, vz, F, phase)
    return math.hypot(thrust[0] + aero_force[0], thrust[1] + aero_force[1]) / (m * ISA_G0)


# ---------------------------------------------------------------------------
# Integration
# ---------------------------------------------------------------------------


@dataclass
class Segment:
    """One solve_ivp piece: [t0, t1], its phase, and its dense output."""

    t0: float
    t1: float
    phase: str
    burned_out: bool
    sol: object  # scipy OdeSolution


@dataclass
class Trajectory:
    """Result of simulate().

    h_max, t_apogee: first downward zero crossing of vz in free flight
    (None if not reached).  t_impact: ground impact time (None if not
    reached).  t_liftoff, t_flameout: phase changes (None if none).
    t_end: last integrated time.  Use state(t) / outputs(t) for values.
    """

    rocket: Rocket
    segments: List[Segment]
    t_end: float
    h_max: Optional[float] = None
    t_apogee: Optional[float] = None
    t_impact: Optional[float] = None
    t_liftoff: Optional[float] = None
    t_flameout: Optional[float] = None
    t_rail_exit: Optional[float] = None

    def _segment(self, t: float) -> Segment:
        if t < self.segments[0].t0 - 1e-12 or t > self.t_end + 1e-12:
            raise ValueError(f"t={t} outside the integrated interval [0, {self.t_end}]")
        for seg in self.segments:
            if t <= seg.t1:
                return seg
        return self.segments[-1]

    def state(self, t: float) -> np.ndarray:
        """y = [x, z, vx, vz, m] at time t (dense output, rtol-level accuracy)."""
        seg = self._segment(t)
        if seg.t1 == seg.t0:
            return np.asarray(seg.sol(seg.t0), dtype=float)
        return np.asarray(seg.sol(min(max(t, seg.t0), seg.t1)), dtype=float)

    def outputs(self, t: float) -> Dict[str, float]:
        """FMU-named outputs at time t: h, altitude, downrange, crossrange, r, V, gamma, vx, vz,
        m, F, D, q, rho, mach, fuel_used, fuel_remaining (D, q and mach from the air-relative
        speed). The flight is planar: downrange is x (signed), crossrange 0, and r, the
        horizontal distance from the pad, |x|."""
        seg = self._segment(t)
        x, z, vx, vz, m = self.state(t)
        V = math.hypot(vx, vz)
        ae = aero(self.rocket, z, math.hypot(vx - self.rocket.wind(z), vz))
        F = self.rocket.thrust(t, m, seg.burned_out)
        return {
            "h": z, "altitude": self.rocket.h0 + z, "downrange": x, "crossrange": 0.0,
            "r": abs(x), "V": V,
            "gamma": math.atan2(vz, vx), "vx": vx, "vz": vz,
            "m": m, "F": F, "D": ae["D"], "q": ae["q"], "rho": ae["rho"],
            "mach": ae["mach"], "fuel_used": self.rocket.m0 - m,
            "fuel_remaining": m - self.rocket.m_dry,
        }

    def maxima(self, t_to: Optional[float] = None, samples: int = 400) -> Dict[str, float]:
        """q_max [Pa], mach_max, g_load_max over [0, t_to] (default: the whole flight).

        Each segment is sampled at `samples` points, and the largest sample of each quantity
        is refined by golden-section search on the dense output between its neighbours; the
        values just before and after every segment boundary count (the thrust jumps there).
        """
        t_to = self.t_end if t_to is None else t_to
        best = {"q_max": 0.0, "mach_max": 0.0, "g_load_max": 0.0}
        r = self.rocket
        for seg in self.segments:
            if seg.t0 >= t_to:
                break
            t1 = min(seg.t1, t_to)
            F_of = r.segment_thrust(seg.t0, seg.t1, seg.burned_out)

            def values(t, seg=seg, F_of=F_of):
                y = np.asarray(seg.sol(t), dtype=float) if seg.t1 > seg.t0 else np.asarray(seg.sol(seg.t0))
                x, z, vx, vz, m = y
                F = F_of(t) if not seg.burned_out and m > r.m_dry - 1e-12 else 0.0
                thrust, aero_force, ae, _ = forces(r, z, vx, vz, F, seg.phase)
                g = math.hypot(thrust[0] + aero_force[0], thrust[1] + aero_force[1]) / (m * ISA_G0)
                return {"q_max": ae["q"], "mach_max": ae["mach"], "g_load_max": g}

            if t1 <= seg.t0:
                for k, v in values(seg.t0).items():
                    best[k] = max(best[k], v)
                continue
            ts = np.linspace(seg.t0, t1, samples)
            table = [values(t) for t in ts]
            for key in best:
                col = [row[key] for row in table]
                j = int(np.argmax(col))
                lo, hi = ts[max(j - 1, 0)], ts[min(j + 1, len(ts) - 1)]
                gr = 0.5 * (math.sqrt(5.0) - 1.0)
                a, b = lo, hi
                for _ in range(60):
                    c, d = b - gr * (b - a), a + gr * (b - a)
                    if values(c)[key] > values(d)[key]:
                        b = d
                    else:
                        a = c
                best[key] = max(best[key], col[j], values(0.5 * (a + b))[key], col[0], col[-1])
        return best

    def v_rail(self) -> Optional[float]:
        """Speed at rail exit, or at lift-off without a rail [m/s]."""
        t = self.t_rail_exit if self.rocket.rail_length > 0.0 else self.t_liftoff
        if t is None:
            return None
        y = self.state(t)
        return math.hypot(y[2], y[3])


def _event(fun, terminal: bool, direction: float):
    fun.terminal = terminal
    fun.direction = direction
    return fun


def simulate(rocket: Rocket, t_end: float = 1000.0, stop_at_apogee: bool = False,
             rtol: float = RTOL, atol: float = ATOL, max_step: float = np.inf) -> Trajectory:
    """Fly `rocket` from t=0 to ground impact, the apogee (stop_at_apogee) or t_end.

    Integrated piecewise with DOP853: segments end at the thrust breakpoints
    (t_burn, table times) and at terminal events (lift-off, rail exit,
    flame-out m = m0 - m_fuel, apogee when stopping there, ground impact),
    so that no step straddles a thrust discontinuity.  The apogee is the
    downward root of vz, located by solve_ivp's event finder on the dense
    output (Brent's method; its time error is far below 1e-9 s).
    """
    y = np.array([0.0, 0.0, rocket.V0 * math.cos(rocket.gamma0),
                  rocket.V0 * math.sin(rocket.gamma0), rocket.m0])
    t = 0.0
    burned_out = False
    phase = PAD
    traj = Trajectory(rocket=rocket, segments=[], t_end=0.0)
    breakpoints = [p for p in rocket.time_breakpoints() if p < t_end] + [t_end]
    ca, sg = math.cos(rocket.alpha_T), math.sin(rocket.gamma0)
    after_pad = RAIL if rocket.rail_length > 0.0 else FLIGHT

    while t < t_end:
        # Lift-off can happen at a segment start, where the thrust may jump.
        if phase == PAD and rocket.thrust(t, y[4], burned_out) * ca > y[4] * rocket.g * sg:
            phase = after_pad
            traj.t_liftoff = t
        t_next = next(p for p in breakpoints if p > t)
        F_of_t = rocket.segment_thrust(t, t_next, burned_out)

        events, kinds = [], []
        if phase == PAD:
            events.append(_event(lambda tt, yy: F_of_t(tt) * ca - yy[4] * rocket.g * sg, True, 1.0))
            kinds.append("liftoff")
        if phase == RAIL:
            events.append(_event(lambda tt, yy: math.hypot(yy[0], yy[1]) - rocket.rail_length, True, 1.0))
            kinds.append("rail_exit")
        if not burned_out:
            events.append(_event(lambda tt, yy: yy[4] - rocket.m_dry, True, -1.0))
            kinds.append("flameout")
        if phase == FLIGHT and traj.t_apogee is None:
            events.append(_event(lambda tt, yy: yy[3], stop_at_apogee, -1.0))
            kinds.append("apogee")
        if phase != PAD:
            events.append(_event(lambda tt, yy: yy[1], True, -1.0))
            kinds.append("impact")

        ph = phase
        sol = solve_ivp(lambda tt, yy: derivatives(rocket, tt, yy, ph, F_of_t(tt)), (t, t_next), y,
                        method="DOP853", rtol=rtol, atol=atol, events=events or None,
                        dense_output=True, max_step=max_step)
        if sol.status == -1:
            raise RuntimeError(f"solve_ivp failed at t={sol.t[-1]}: {sol.message}")

        # First hit of each event strictly after the segment start.
        fired = {}
        for kind, te, ye in zip(kinds, sol.t_events or [], sol.y_events or []):
            hits = [(float(tk), np.asarray(yk)) for tk, yk in zip(te, ye) if tk > t]
            if hits:
                fired[kind] = hits[0]
        if "apogee" in fired:
            traj.t_apogee = fired["apogee"][0]
            traj.h_max = float(fired["apogee"][1][1])

        t_stop = float(sol.t[-1])
        traj.segments.append(Segment(t, t_stop, ph, burned_out, sol.sol))
        y = np.array(sol.y[:, -1], dtype=float)
        t = traj.t_end = t_stop
        if sol.status != 1:
            continue  # reached the breakpoint

        # A terminal event ended the segment: the one that fired at t_stop.
        terminal = [k for k in fired if (k != "apogee" or stop_at_apogee)
                    and abs(fired[k][0] - t_stop) <= 1e-12 * max(1.0, t_stop)]
        if "impact" in terminal:
            traj.t_impact = t
            break
        if "apogee" in terminal:
            break
        if "flameout" in terminal:
            burned_out = True
            traj.t_flameout = t
            y[4] = rocket.m_dry
        if "liftoff" in terminal:
            phase = after_pad
            traj.t_liftoff = t
        if "rail_exit" in terminal:
            phase = FLIGHT
            traj.t_rail_exit = t
    return traj


def apogee(rocket: Rocket, rtol: float = RTOL, atol: float = ATOL) -> Tuple[float, float]:
    """(h_max [m], t_apogee [s]) of `rocket`, integrating only up to the apogee."""
    traj = simulate(rocket, stop_at_apogee=True, rtol=rtol, atol=atol)
    if traj.t_apogee is None:
        raise RuntimeError("apogee not reached (ground impact or t_end first)")
    return traj.h_max, traj.t_apogee


if __name__ == "__main__":  # quick look: python -m rocket_harness.reference
    tr = simulate(Rocket())
    print(f"default rocket: h_max = {tr.h_max:.4f} m at t = {tr.t_apogee:.6f} s, "
          f"impact at {tr.t_impact:.4f} s")
