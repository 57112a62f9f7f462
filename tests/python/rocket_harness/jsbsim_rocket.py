"""JSBSim model of the paper's sounding rocket, and an independent scipy reference.

The paper (section 2.3.2 and its appendix) verified its MATLAB 3-DOF code against JSBSim
with four XML files: the vehicle (metrics, mass balance, drag from CD alone), the solid
rocket engine (Isp and a thrust table over burned propellant), the nozzle (exit area 0)
and the initial conditions (at rest, pitch 89.99 deg). They live in tests/python/jsbsim/,
plus a fifth one the paper did not need to write down but JSBSim does: a
flat, non-rotating planet with g = 9.81 (``jsbsim/planet/flat_earth.xml``).

Public functions

* ``fly(profile, dt, planet='flat'|'default')`` flies JSBSim to apogee and returns a
  ``Flight`` (time series t, h, V, m, F, vz and the apogee).
* ``reference(profile)`` integrates the paper's equations (2.4)-(2.7) with scipy's DOP853
  (rtol 1e-11), in the same units and with the same ISA 1976 atmosphere, to the same
  ``Flight`` shape. It is independent of both JSBSim and the FMU (and agrees with the
  harness's rocket_harness/reference.py to 3 um).
* ``fly_fmu(fmu_path, profile)`` flies the FMU through fmpy to the same shape.
* ``neutral()``, ``linear(ratio)`` build thrust-time profiles with the paper's fuel mass.

Three JSBSim conventions need handling, each documented where it is handled:

1. JSBSim's solid rocket reads thrust from a table over *burned propellant*, not time.
   ``engine_xml`` integrates burned(t) = int F/(g Isp) dt over the time table and
   subdivides each time segment so that JSBSim's linear interpolation in burned
   propellant reproduces a piecewise-linear F(t) closely (see ``SUBDIVISIONS``).
2. JSBSim burns propellant at mdot = F/(g0 Isp) with g0 = 9.80665 (lbf per lbm), the
   paper at mdot = F/(g Isp) with g = 9.81. The engine file therefore carries
   Isp_jsbsim = Isp * g / g0, which gives the paper's mass flow for the same thrust.
3. JSBSim's motor keeps the table thrust for one step after the tank runs dry; the
   table therefore ends with a zero-thrust row (``burned_table``, ``cutoff``).

Run ``python -m rocket_harness.jsbsim_rocket`` for the measurement table (apogee vs dt and planet).
"""

from __future__ import annotations

import math
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from .paths import JSBSIM_MODEL

MODEL_DIR = JSBSIM_MODEL  # tests/python/jsbsim
AIRCRAFT = "Rocket3DOF"
FLAT_PLANET = MODEL_DIR / "planet" / "flat_earth.xml"

# Unit conversions, exact (JSBSim works in ft, lbf, lbm, slug).
FT = 0.3048
LBM = 0.45359237
G0 = 9.80665  # standard gravity: 1 lbf = 1 lbm * G0
LBF = LBM * G0

# The paper's Table 1 (plus the launch conditions of section 2.3.2).
TABLE1 = dict(
    m0=34.68,  # kg, lift-off mass
    m_fuel=10.84,  # kg
    Isp=196.5,  # s
    t_burn=6.16,  # s
    S_ref=0.01348,  # m2 (d = 131 mm)
    CD=0.24059,
    g=9.81,  # m/s2, constant, flat Earth
    gamma0=math.radians(89.99),
    V0=1e-3,  # m/s, "a very low value" (only the reference and the FMU need V0 > 0)
)

# Each segment of a time table becomes this many rows of the burned-propellant table.
# For a linear F(t) between F1 and F2, F(burned) is a square-root curve; JSBSim's linear
# interpolation between rows falls short of it by at most (F2-F1)^2 / (8 F SUBDIVISIONS^2)
# (F = the smaller end thrust). For the +-50 % linear profiles (3392 N swing, F = 1696 N)
# 64 rows gave 0.2 N, whose integral left 6e-4 kg of propellant unburned at 6 s and a
# 0.04 m/s floor in the V comparison; 512 rows give 3 mN, negligible.
SUBDIVISIONS = 512


# --------------------------------------------------------------------------------------
# Thrust profiles
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Profile:
    """A piecewise-linear thrust-time curve F(t) on [t[0], t[-1]], zero outside.

    ``name`` labels plots and tables. ``t`` starts at 0 and ends at the burn time.
    """

    name: str
    t: tuple
    F: tuple

    @property
    def t_burn(self) -> float:
        return self.t[-1]

    def thrust(self, t: float) -> float:
        """F(t), 0 outside [0, t_burn) like the FMU."""
        if t < self.t[0] or t >= self.t[-1]:
            return 0.0
        return float(np.interp(t, self.t, self.F))

    def impulse(self) -> float:
        """Total impulse, N s (exact for a piecewise-linear curve)."""
        return float(np.trapezoid(self.F, self.t))


def mean_thrust(p=TABLE1) -> float:
    """The neutral thrust that burns m_fuel in t_burn: m_fuel g Isp / t_burn (about 3392 N)."""
    return p["m_fuel"] * p["g"] * p["Isp"] / p["t_burn"]


def neutral(p=TABLE1) -> Profile:
    """Constant thrust over the burn (the paper's neutral curve)."""
    f = mean_thrust(p)
    return Profile("neutral", (0.0, p["t_burn"]), (f, f))


def linear(ratio: float, p=TABLE1) -> Profile:
    """Linear thrust from (1+ratio) F_mean down to (1-ratio) F_mean: same fuel as neutral.

    ratio > 0 is regressive, ratio < 0 progressive; |ratio| <= 1 keeps F >= 0.
    """
    f = mean_thrust(p)
    kind = "regressive" if ratio > 0 else "progressive"
    return Profile(
        f"{kind} {abs(ratio):.0%}", (0.0, p["t_burn"]), (f * (1 + ratio), f * (1 - ratio))
    )


# --------------------------------------------------------------------------------------
# JSBSim engine file
# --------------------------------------------------------------------------------------


CUTOFF = 1e-9  # kg: width of the final drop of the thrust table to zero (see burned_table)


def burned_table(profile: Profile, p=TABLE1, subdivisions: int = SUBDIVISIONS,
                 cutoff: bool = True):
    """Rows (burned propellant kg, thrust N) for JSBSim's solid rocket thrust table.

    burned(t) = integral of F/(g Isp) dt: exact here, as F is linear on each refined piece
    (trapezoid rule). Segments with constant thrust need no refinement.

    cutoff=True ends the table with zero thrust, like a measured motor curve (the bundled
    Estes_E9.xml does too): the last row with thrust sits CUTOFF = 1e-9 kg before the
    end, far more than the round-off of JSBSim's running sum of burned propellant (1e-11)
    and far less than one step's burn (1e-4 kg). Without it JSBSim keeps the last table
    thrust for one more step after the tank runs dry (FGRocket evaluates the table before
    FGPropulsion finds the tank empty), a full extra step of impulse: +6.6 m of apogee
    per ms of dt on the neutral curve instead of -0.6 m.
    """
    t_rows, f_rows = [profile.t[0]], [profile.F[0]]
    for (t1, t2), (f1, f2) in zip(
        zip(profile.t[:-1], profile.t[1:]), zip(profile.F[:-1], profile.F[1:])
    ):
        n = 1 if f1 == f2 else subdivisions
        for k in range(1, n + 1):
            s = k / n
            t_rows.append(t1 + s * (t2 - t1))
            f_rows.append(f1 + s * (f2 - f1))
    t_rows, f_rows = np.array(t_rows), np.array(f_rows)
    steps = 0.5 * (f_rows[1:] + f_rows[:-1]) * np.diff(t_rows)
    burned = np.concatenate(([0.0], np.cumsum(steps))) / (p["g"] * p["Isp"])
    if cutoff:
        burned = np.concatenate((burned[:-1], [burned[-1] - CUTOFF, burned[-1]]))
        f_rows = np.concatenate((f_rows, [0.0]))
    return burned, f_rows


def jsbsim_isp(p=TABLE1) -> float:
    """Isp for JSBSim: it burns F/Isp lbm/s = F/(g0 Isp) kg/s; the paper burns F/(g Isp)."""
    return p["Isp"] * p["g"] / G0


def engine_xml(profile: Profile, p=TABLE1, cutoff: bool = True) -> str:
    """The solid rocket engine file for ``profile`` (the paper's second JSBSim file).

    No build-up time (thrust starts at the table value), no variation. JSBSim's table
    is in lbm burned and lbf; the SI values are kept in comments.
    """
    burned, thrust = burned_table(profile, p, cutoff=cutoff)
    rows = "\n".join(
        f"        {b / LBM:.12f}  {f / LBF:.8f}  <!-- {b:.10f} kg  {f:.4f} N -->"
        for b, f in zip(burned, thrust)
    )
    return f"""<?xml version="1.0"?>
<!--
  Solid rocket motor of the sounding rocket, thrust profile "{profile.name}"
  (generated by jsbsim_rocket.engine_xml; do not edit by hand).
  Isp: the paper's {p['Isp']} s times g/g0 = {p['g']}/{G0}, because JSBSim burns
  F/Isp lbm/s, i.e. F/(g0 Isp) kg/s, and the paper burns F/(g Isp) kg/s.
  Table: thrust (lbf) over burned propellant (lbm), burned(t) = integral F/(g Isp) dt.
  Total propellant in the table: {burned[-1]:.8f} kg; burn time {profile.t_burn} s.
  {"The last row drops the thrust to zero when the propellant is gone." if cutoff else ""}
-->
<rocket_engine name="Rocket3DOF motor ({profile.name})">
  <isp> {jsbsim_isp(p):.10f} </isp>
  <thrust_table name="propulsion/thrust_prop_remain" type="internal">
    <tableData>
{rows}
    </tableData>
  </thrust_table>
</rocket_engine>
"""


# --------------------------------------------------------------------------------------
# Flights
# --------------------------------------------------------------------------------------


@dataclass
class Flight:
    """A flight to apogee: time series (SI units) and the apogee.

    ``apogee``/``t_apogee`` are interpolated (parabola through the three samples around
    the highest one), so they do not carry the output-sampling error.
    """

    t: np.ndarray
    h: np.ndarray
    V: np.ndarray
    m: np.ndarray
    F: np.ndarray
    vz: np.ndarray
    apogee: float
    t_apogee: float
    runtime: float = 0.0
    info: dict = field(default_factory=dict)


def parabola_vertex(t3, h3):
    """Vertex (t, h) of the parabola through three (t, h) points around a maximum."""
    c = np.polyfit(np.asarray(t3) - t3[1], h3, 2)
    if c[0] >= 0:  # not a maximum (flat): fall back to the middle sample
        return t3[1], h3[1]
    tv = -c[1] / (2 * c[0])
    return t3[1] + tv, np.polyval(c, tv)


def prepare_root(profile: Profile, p, cutoff: bool) -> tempfile.TemporaryDirectory:
    """A temporary JSBSim root: the committed aircraft and nozzle plus the profile's engine."""
    tmp = tempfile.TemporaryDirectory(prefix="jsbsim_rocket_")
    root = Path(tmp.name)
    shutil.copytree(MODEL_DIR / "aircraft", root / "aircraft")
    (root / "engine").mkdir()
    shutil.copy(MODEL_DIR / "engine" / "rocket_nozzle.xml", root / "engine")
    (root / "engine" / "rocket_motor.xml").write_text(engine_xml(profile, p, cutoff))
    return tmp


def load_fdm(root: Path, dt: float, planet: str, latitude: float, heading: float):
    """Load the rocket, the planet and the launch conditions; return the ready FGFDMExec."""
    import jsbsim

    jsbsim.FGJSBBase().debug_lvl = 0  # silence the start-up banner and echo
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.disable_output()
    if not fdm.load_model(AIRCRAFT):
        raise RuntimeError("JSBSim could not load the rocket")
    if planet != "default":
        path = FLAT_PLANET if planet == "flat" else Path(planet)
        if not path.is_file():
            raise ValueError(f"planet must be 'flat', 'default' or a planet file: {planet!r}")
        if not fdm.load_planet(str(path), False):
            raise RuntimeError(f"JSBSim could not load the planet {path}")
    fdm.set_dt(dt)
    fdm.get_ic().load("launch")
    fdm["ic/lat-geod-deg"] = latitude
    fdm["ic/psi-true-deg"] = heading
    fdm["fcs/throttle-cmd-norm"] = 1.0  # ignition; a solid motor then burns to the end
    if not fdm.run_ic():
        raise RuntimeError("JSBSim run_ic failed")
    return fdm


_PROPS = dict(
    h=("position/h-sl-meters", 1.0),
    V=("velocities/vt-fps", FT),  # air-relative = ground-relative, no wind
    m=("inertia/mass-slugs", LBM * G0 / FT),  # slug -> kg
    F=("propulsion/engine/thrust-lbs", LBF),
    vz=("velocities/v-down-fps", -FT),  # up positive
)


def fly(
    profile: Profile | None = None,
    dt: float = 2e-4,
    planet: str = "flat",
    p=TABLE1,
    latitude: float = 0.0,
    heading: float = 0.0,
    t_max: float = 200.0,
    cutoff: bool = True,
) -> Flight:
    """Fly the rocket in JSBSim from lift-off to apogee.

    profile: a ``Profile`` (default: neutral). dt: JSBSim's fixed step, s.
    planet: 'flat' (the paper's assumptions), 'default' (JSBSim's rotating WGS84 Earth) or
    the path of a <planet> file. The launch is at ``latitude`` deg (geodetic), longitude
    0, pitched toward ``heading`` deg true.
    cutoff: end the thrust table with zero thrust (see ``burned_table``).
    The flight stops at the first step whose altitude is below the previous one.
    """
    profile = profile or neutral(p)
    start = time.perf_counter()
    with prepare_root(profile, p, cutoff) as tmp:
        fdm = load_fdm(Path(tmp), dt, planet, latitude, heading)
        nodes = {
            k: (fdm.get_property_manager().get_node(name), scale)
            for k, (name, scale) in _PROPS.items()
        }
        rows = []

        def sample():
            rows.append(
                [fdm.get_sim_time()] + [n.get_double_value() * s for n, s in nodes.values()]
            )

        sample()
        while True:
            fdm.run()
            sample()
            if len(rows) > 3 and rows[-1][1] < rows[-2][1] and rows[-1][0] > profile.t_burn:
                break
            if rows[-1][0] > t_max:
                raise RuntimeError("no apogee before t_max")
    data = np.array(rows)
    t, h, V, m, F, vz = data.T
    t_ap, h_ap = parabola_vertex(t[-3:], h[-3:])
    return Flight(
        t, h, V, m, F, vz, h_ap, t_ap, time.perf_counter() - start,
        info=dict(dt=dt, planet=planet, profile=profile.name, steps=len(t) - 1,
                  cutoff=cutoff),
    )


# --------------------------------------------------------------------------------------
# Independent reference: the paper's equations with scipy
# --------------------------------------------------------------------------------------

R0_ISA = 6356766.0  # m, ISA 1976 radius for geopotential altitude
R_AIR = 8.31432 / 0.0289644  # J/(kg K), ISA 1976
# ISA 1976 layers: base geopotential altitude (m), base temperature (K), lapse (K/m).
_ISA = [(0.0, 288.15, -0.0065), (11000.0, 216.65, 0.0), (20000.0, 216.65, 0.001),
        (32000.0, 228.65, 0.0028), (47000.0, 270.65, 0.0)]


def _isa_bases():
    """Base pressures of the ISA layers, computed once from p0 = 101325 Pa."""
    p = [101325.0]
    for (hb, tb, lb), (hn, _, _) in zip(_ISA[:-1], _ISA[1:]):
        p.append(_layer_pressure(p[-1], tb, lb, hn - hb))
    return p


def _layer_pressure(pb, tb, lb, dh):
    if lb == 0.0:
        return pb * math.exp(-G0 * dh / (R_AIR * tb))
    return pb * (1.0 + lb * dh / tb) ** (-G0 / (R_AIR * lb))


_ISA_P = _isa_bases()


def isa_density(h: float, geopotential: bool = True) -> float:
    """ISA 1976 density (kg/m3) at geometric altitude h (m), up to 51 km.

    geopotential=True converts h to geopotential altitude first (JSBSim does); False
    feeds h to the table directly (MATLAB's atmosisa(h) convention, the paper's code).
    """
    hg = R0_ISA * h / (R0_ISA + h) if geopotential else h
    hg = max(hg, 0.0)  # below the ground: sea level (only the first microseconds)
    i = max(k for k, layer in enumerate(_ISA) if layer[0] <= hg)
    hb, tb, lb = _ISA[i]
    temp = tb + lb * (hg - hb)
    return _layer_pressure(_ISA_P[i], tb, lb, hg - hb) / (R_AIR * temp)


def _rhs(profile: Profile, p, geopotential: bool, thrust_axis: str):
    """Right-hand side of the paper's equations (2.4)-(2.7) plus mdot, with CL = 0.

    State y = (V, gamma, h, r, m). thrust_axis 'velocity': alpha_T = 0 (the paper, the
    FMU); 'launch': the thrust keeps the launch direction gamma0, alpha_T = gamma0 - gamma
    (what JSBSim does with a body-fixed motor and no moments).
    """
    g, k_drag, c = p["g"], 0.5 * p["S_ref"] * p["CD"], p["g"] * p["Isp"]
    fixed = {"velocity": False, "launch": True}[thrust_axis]

    def rhs(t, y):
        V, gam, h, _, m = y
        F = profile.thrust(t)
        D = k_drag * isa_density(h, geopotential) * V * V
        a_t = p["gamma0"] - gam if fixed else 0.0
        return [
            (F * math.cos(a_t) - D) / m - g * math.sin(gam),
            (F * math.sin(a_t) / m - g * math.cos(gam)) / V,
            V * math.sin(gam),
            V * math.cos(gam),
            -F / c,
        ]

    return rhs


def reference(profile: Profile | None = None, p=TABLE1, geopotential: bool = True,
              thrust_axis: str = "velocity", rtol: float = 1e-11,
              samples_per_s: int = 1000) -> Flight:
    """The paper's 3-DOF equations integrated by scipy DOP853 to apogee.

    The integration restarts at every thrust breakpoint (the thrust kinks or steps there)
    and stops at apogee with an event on dh/dt = V sin(gamma) = 0. rtol 1e-11, atol
    1e-9 give sub-millimetre apogees (checked against rtol 1e-9: agreement to 0.1 mm).
    """
    profile = profile or neutral(p)
    start = time.perf_counter()
    rhs = _rhs(profile, p, geopotential, thrust_axis)
    apogee = lambda t, y: math.sin(y[1])  # noqa: E731  (V > 0: sign of dh/dt)
    apogee.terminal, apogee.direction = True, -1
    y = [p["V0"], p["gamma0"], 0.0, 0.0, p["m0"]]
    edges = list(profile.t) + [10 * profile.t_burn + 1000.0]
    ts, ys = [], []
    for t1, t2 in zip(edges[:-1], edges[1:]):
        sol = solve_ivp(rhs, (t1, t2), y, method="DOP853", rtol=rtol, atol=1e-9,
                        dense_output=True, events=apogee, first_step=1e-7)
        t_end = sol.t[-1]
        tt = np.linspace(t1, t_end, max(3, int((t_end - t1) * samples_per_s) + 1))
        ts.append(tt)
        ys.append(sol.sol(tt))
        y = sol.y[:, -1]
        if sol.status == 1:  # apogee event
            break
    t = np.concatenate(ts)
    V, gam, h, r, m = np.concatenate(ys, axis=1)
    F = np.array([profile.thrust(x) for x in t])
    return Flight(t, h, V, m, F, V * np.sin(gam), float(h[-1]), float(t[-1]),
                  time.perf_counter() - start,
                  info=dict(profile=profile.name, geopotential=geopotential,
                            thrust_axis=thrust_axis))


# --------------------------------------------------------------------------------------
# The FMU through fmpy
# --------------------------------------------------------------------------------------


def fmu_start_values(profile: Profile, p=TABLE1, geopotential: bool = True) -> dict:
    """FMU parameters for ``profile``: Table 1, and the geopotential ISA like JSBSim.

    A one-segment constant profile is the Fourier model with only a0 (thrust_model 1);
    anything else is the time table (thrust_model 2, at most 64 points).
    """
    sv = {k: p[k] for k in ("m0", "m_fuel", "Isp", "t_burn", "S_ref", "CD", "g",
                            "gamma0", "V0")}
    sv.update(d=0.131, L=3.0, CL=0.0, alpha_T=0.0, geopotential=geopotential)
    sv.update({f"a[{i}]": 0.0 for i in range(1, 13)})
    sv.update({f"b[{i}]": 0.0 for i in range(1, 13)})
    sv["omega"] = 2 * math.pi / p["t_burn"]
    if len(profile.t) == 2 and profile.F[0] == profile.F[1]:
        sv.update(thrust_model=1, a0=profile.F[0])
    else:
        if len(profile.t) > 64:
            raise ValueError("the FMU table holds at most 64 points")
        sv.update(thrust_model=2, table_n=len(profile.t), a0=0.0)
        for k, (tk, fk) in enumerate(zip(profile.t, profile.F), start=1):
            sv[f"table_t[{k}]"], sv[f"table_F[{k}]"] = float(tk), float(fk)
    return sv


def fly_fmu(fmu_path: str, profile: Profile | None = None, p=TABLE1,
            stop_time: float = 52.0, output_interval: float = 1e-3) -> Flight:
    """Fly the FMU (co-simulation, fmpy) with ``profile`` to ``stop_time`` (past apogee).

    The series is cut at the FMU's own apogee (its outputs t_apogee and h_max, which the
    FMU locates inside its integrator, not on the output grid).
    """
    from fmpy import read_model_description, simulate_fmu

    profile = profile or neutral(p)
    names = {v.name for v in read_model_description(fmu_path).modelVariables}
    sv = {k: v for k, v in fmu_start_values(profile, p).items() if k in names}
    start = time.perf_counter()
    res = simulate_fmu(fmu_path, start_values=sv, stop_time=stop_time,
                       output_interval=output_interval,
                       output=["h", "V", "vz", "m", "F", "h_max", "t_apogee",
                               "apogee_reached"])
    runtime = time.perf_counter() - start
    t_ap, h_ap = float(res["t_apogee"][-1]), float(res["h_max"][-1])
    if not res["apogee_reached"][-1]:
        raise RuntimeError(f"FMU reached no apogee before t = {stop_time} s")
    sel = res["time"] <= t_ap
    col = lambda k: np.asarray(res[k][sel], float)  # noqa: E731
    return Flight(col("time"), col("h"), col("V"), col("m"), col("F"), col("vz"), h_ap,
                  t_ap, runtime, info=dict(profile=profile.name, start_values=sv))


# --------------------------------------------------------------------------------------
# Comparison helpers and the measurement table
# --------------------------------------------------------------------------------------


def max_differences(a: Flight, b: Flight, t_end: float | None = None):
    """Largest |h_a - h_b| and |V_a - V_b| over common times (b interpolated onto a's times).

    Compared up to the earlier of the two apogees (or ``t_end``).
    """
    t_end = min(a.t[-1], b.t[-1]) if t_end is None else t_end
    sel = a.t <= t_end
    t = a.t[sel]
    dh = np.abs(a.h[sel] - np.interp(t, b.t, b.h))
    dV = np.abs(a.V[sel] - np.interp(t, b.t, b.V))
    return float(dh.max()), float(dV.max())


def measure(dts=(1 / 120, 1e-3, 2e-4), planets=("flat", "default"),
            profiles=None, cutoff: bool = True) -> list[dict]:
    """Apogee of JSBSim vs the scipy reference for every dt, planet and profile.

    max_dh and max_dV compare with the paper's model (thrust along V), so max_dV includes
    the horizontal speed at apogee that JSBSim's body-fixed thrust changes (0.2-1.1 m/s).
    """
    profiles = profiles or [neutral(), linear(0.5), linear(-0.5)]
    out = []
    for prof in profiles:
        ref = reference(prof)
        for planet in planets:
            for dt in dts:
                f = fly(prof, dt, planet, cutoff=cutoff)
                dh, dV = max_differences(f, ref)
                out.append(dict(profile=prof.name, planet=planet, dt=dt, ref=ref.apogee,
                                jsbsim=f.apogee, diff=f.apogee - ref.apogee,
                                t_ap_diff=f.t_apogee - ref.t_apogee, max_dh=dh, max_dV=dV,
                                runtime=f.runtime, steps=f.info["steps"]))
    return out


def planet_decomposition(dt: float = 2e-4, profile: Profile | None = None) -> list[dict]:
    """What the default Earth is made of: apogee minus the flat-planet reference.

    Adds two intermediate planets written on the fly: a round non-rotating Earth with
    R = 6371 km and GM = g R^2 (inverse-square gravity only) and the same sphere rotating
    at the WGS84 rate (plus centrifugal and Coriolis), then the default WGS84 Earth at
    latitudes 0, 45 and 90 deg (heading north).
    """
    profile = profile or neutral()
    ref = reference(profile)
    r = 6371000.0
    sphere = ('<planet name="{n}"><equatorial_radius unit="M">{r}</equatorial_radius>'
              '<polar_radius unit="M">{r}</polar_radius><rotation_rate unit="RAD/SEC">{w}'
              '</rotation_rate><GM unit="M3/SEC2">{gm!r}</GM><J2>0</J2></planet>')
    cases = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, w in (("sphere R=6371 km, GM=gR^2, no rotation", 0.0),
                        ("same sphere, rotating 7.292e-5 rad/s, lat 0", 7.292115e-5)):
            path = Path(tmp) / f"sphere_{w}.xml"
            path.write_text(sphere.format(n="sphere", r=r, w=w, gm=TABLE1["g"] * r * r))
            cases.append((name, fly(profile, dt, str(path))))
        for lat in (0.0, 45.0, 90.0):
            cases.append((f"default WGS84 Earth, lat {lat:g}",
                          fly(profile, dt, "default", latitude=lat)))
    cases.insert(0, ("flat (this model)", fly(profile, dt, "flat")))
    return [dict(planet=n, apogee=f.apogee, diff=f.apogee - ref.apogee) for n, f in cases]


def dt_sweep(dts=(1e-3, 5e-4, 2e-4, 1e-4, 5e-5)) -> list[dict]:
    """JSBSim - reference apogee (flat planet) vs dt: raw neutral table and cutoff tables."""
    cases = [("neutral raw", neutral(), False), ("neutral", neutral(), True),
             ("regressive 50%", linear(0.5), True), ("progressive 50%", linear(-0.5), True)]
    refs = {name: reference(prof) for name, prof, _ in cases}
    return [dict(dt=dt, **{name: fly(prof, dt, "flat", cutoff=cut).apogee - refs[name].apogee
                           for name, prof, cut in cases}) for dt in dts]


def format_table(rows: list[dict]) -> str:
    """Markdown table of ``measure`` rows."""
    head = ("| profile | planet | dt (s) | reference apogee (m) | JSBSim apogee (m) | "
            "JSBSim - ref (m) | t_apogee diff (s) | max abs dh (m) | max abs dV (m/s) | "
            "runtime (s) |\n|---|---|---|---|---|---|---|---|---|---|")
    lines = [head]
    for r in rows:
        dt = "1/120" if abs(r["dt"] - 1 / 120) < 1e-12 else f"{r['dt']:g}"
        lines.append(
            f"| {r['profile']} | {r['planet']} | {dt} | {r['ref']:.3f} | {r['jsbsim']:.3f} | "
            f"{r['diff']:+.3f} | {r['t_ap_diff']:+.4f} | {r['max_dh']:.3f} | "
            f"{r['max_dV']:.4f} | {r['runtime']:.2f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(format_table(measure()))
    print("\nWithout the zero-thrust row at the end of the table (cutoff=False):\n")
    print(format_table(measure(planets=("flat",), profiles=[neutral()], cutoff=False)))
    print()
    print("| planet (neutral, dt 2e-4) | JSBSim apogee (m) | minus flat reference (m) |")
    print("|---|---|---|")
    for row in planet_decomposition():
        print(f"| {row['planet']} | {row['apogee']:.3f} | {row['diff']:+.3f} |")
    print()
    sweep = dt_sweep()
    names = [k for k in sweep[0] if k != "dt"]
    print("| dt (s) | " + " | ".join(names) + " |")
    print("|---" * (len(names) + 1) + "|")
    for row in sweep:
        print(f"| {row['dt']:g} | " + " | ".join(f"{row[k]:+.3f}" for k in names) + " |")
