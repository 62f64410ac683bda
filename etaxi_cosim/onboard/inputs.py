"""What one movement needs to be simulated, and its translation into the compiled loop's arrays.

:class:`Movement` names the inputs (path, profile or SUMO trace, mode, aircraft, ETS, options);
:func:`prepare` loads the models from ``fleets/``, checks the input (NaNs, motor limits,
unknown names) and returns a :class:`Prepared` bundle of flat ``float64`` arrays in the layout of
:func:`etaxi_cosim.onboard.simulate.run_one`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..params import data_file
from ..path import Path
from . import controller as _ct
from . import operations as _op
from . import plant as _pl
from . import simulate as _sim
from ._fleetdata import borrow
from .apu import load_apu
from .brakes import load_brakes
from .dynamics import BodyParameters, pack_parameters
from .engine import load_engine
from .ets import load_ets
from .motor import MO_TORQUE_MAX_NM
from .rolling import RO_MU_B_MAX, RO_MU_R_MIN, load_rolling
from .thermal import TH_T_AMB_C, TH_T_LIMIT_C
from .tyre import load_tyre

#: defaults of the controller's run-time blocks (section 6.3); see :class:`Movement`
MIN_TIME_THRESHOLD_M = 150.0  #: distance below which the minimum-time block limits the speed
MIN_TIME_STOP_M = 10.0  #: thesis section 6.3.1: stop completely closer than 10 m
CREEP_SPEED_MPS = 0.5  #: restart speed after a stop (section 6.3.1 "small non-zero speed")
CREEP_DISTANCE_M = 2.0
HOLD_TOLERANCE_M = 3.0  #: a stop is accepted this far short of its position
K_ENG = 0.3  #: torque signal -> thrust gain (section 6.3.3, "heuristically determined"): below 1
#: because the 2 s thrust lag (fleets engines) eats the phase margin of the designed loop
TUG_MAX_FORCE_N = 150e3  #: assumed drawbar pull of a narrow-body tug
TORQUE_TOLERANCE = 1.02  #: a profile may exceed the motor limits by 2 % (rounding)
REFERENCE_ACCEL_ENGINES_MPS2 = 0.5  #: reference acceleration limit on engine thrust (assumed)
REFERENCE_DECEL_MPS2 = 1.0  #: reference deceleration into a minimum-time limit (assumed)
MAX_YAW_STEP_RAD = 1.0  #: largest body-yaw change between two path nodes the model accepts
#: a trace's standstill is matched with a cusp of the path within this fraction of the cusp's
#: position (+ 5 m): the smoothed path cuts the corners of the lane polyline (a few per cent)
TRACE_ANCHOR_TOLERANCE = 0.15


@dataclass(frozen=True)
class Movement:
    """One aircraft movement to simulate.

    Attributes
    ----------
    path : Path
        The taxi path (geometry, reverse legs, planned stops, minimum times).
    profile : object, optional
        A :class:`etaxi_cosim.profile.result.Profile` (or any object with ``s_m``, ``v_mps``,
        ``torque_left_nm``, ``torque_right_nm``, ``steer_rad`` arrays): speeds by path position
        and the feed-forward torques and steering.
    trace : tuple of ndarray, optional
        ``(t_s, s_m, v_mps)`` along ``path`` (a SUMO trace), instead of a profile.
    mode : str
        ``"ets"`` or ``"conventional"``.
    phase : str
        ``"out"`` (taxi-out) or ``"in"`` (taxi-in).
    aircraft, ets : str
        Aircraft type and ETS variant (``fleets/``).
    lambda_a : float, optional
        Overrides the variant's sizing parameter (``--ets-scale``).
    start_temp_c : float, optional
        Initial motor temperatures [deg C] (default: the ambient of Table 4.2).
    mass_kg : float, optional
        Taxi mass without ETS [kg] (default: ``[mass] taxi_mass_kg``); the ETS mass
        (Table 4.6) is added in ETS mode.
    min_times : tuple of (s_m, t_min_s), optional
        Holds the simulation enforces (minimum-time block, section 6.3.1); default: the path's.
    warmup_s, cooldown_s : float
        Engine warm-up before the end of taxi-out, cool-down after landing [s].
    overheat_method : int
        1: method 1 of section 7.3 on overheating; 0: only record it.
    grade : float
        Constant slope along the body axis (rise/run) [-].
    dt_s, log_dt_s : float
        Control step (the plant is integrated in stable substeps of it) and logging interval [s].
    t_max_s : float, optional
        Time limit [s] (default: generous multiple of the planned time).
    flight : str, optional
        Flight identifier (error messages).
    stiction : bool
        Hold a standing aircraft in the stuck state while its brakes hold the applied forces
        (static friction, :func:`.plant.holds_still`): velocities exactly zero, only the slow
        states integrated. ``False`` integrates the full
        smoothed-friction model through every standstill (the reference of the stuck state).
    """

    path: Path
    profile: object | None = None
    trace: tuple | None = None
    mode: str = "ets"
    phase: str = "out"
    aircraft: str = "A320"
    ets: str = "ETS-1.0"
    lambda_a: float | None = None
    start_temp_c: float | None = None
    mass_kg: float | None = None
    min_times: tuple | None = None
    warmup_s: float = 180.0
    cooldown_s: float = 180.0
    overheat_method: int = 1
    grade: float = 0.0
    dt_s: float = 0.05
    log_dt_s: float = 0.5
    t_max_s: float | None = None
    flight: str | None = None
    stiction: bool = True


@dataclass(frozen=True)
class AircraftModels:
    """Models of one aircraft type that do not depend on the movement (cached)."""

    name: str
    taxi_mass_kg: float
    yaw_inertia_kgm2: float
    geometry: _ct.AircraftGeometry
    steer_limit_rad: float
    tyre: np.ndarray
    rolling: np.ndarray
    brakes: np.ndarray
    engine: np.ndarray
    design: _ct.ControllerDesign


@functools.lru_cache(maxsize=16)
def aircraft_models(aircraft: str) -> AircraftModels:
    """Load the aircraft's data and design its controller (once per type)."""
    data_file("aircraft", aircraft)  # UnknownNameError listing the known types
    geo = borrow(
        "aircraft",
        aircraft,
        "geometry",
        (
            "yaw_inertia_kgm2",
            "main_gear_half_track_m",
            "main_gear_behind_cg_m",
            "nose_gear_ahead_cg_m",
            "main_wheel_radius_m",
        ),
    )
    mass = borrow("aircraft", aircraft, "mass", ("taxi_mass_kg", "mtow_kg"))
    k_aero = borrow("aircraft", aircraft, "resistance", ("aero_drag_coefficient_ns2pm2",))
    try:
        steer = float(
            borrow("aircraft", aircraft, "profile", ("nose_steer_limit_rad",))[
                "nose_steer_limit_rad"
            ]
        )
    except InputError:
        steer = 1.309  # 75 deg, the A320 tiller authority
    g = _ct.AircraftGeometry(
        nose_gear_ahead_cg_m=float(geo["nose_gear_ahead_cg_m"]),
        main_gear_behind_cg_m=float(geo["main_gear_behind_cg_m"]),
        main_gear_half_track_m=float(geo["main_gear_half_track_m"]),
        wheel_radius_m=float(geo["main_wheel_radius_m"]),
        aero_drag_coefficient_ns2pm2=float(k_aero["aero_drag_coefficient_ns2pm2"]),
    )
    tyre = load_tyre(aircraft)
    cfg = _ct.load_controller_config(aircraft)
    design = _ct.design_controller(g, cfg, tyre.model.low_speed_regularisation_mps)
    return AircraftModels(
        name=aircraft,
        taxi_mass_kg=float(mass["taxi_mass_kg"]),
        yaw_inertia_kgm2=float(geo["yaw_inertia_kgm2"]),
        geometry=g,
        steer_limit_rad=steer,
        tyre=tyre.to_array(),
        rolling=load_rolling(aircraft).to_array(),
        brakes=load_brakes(aircraft).to_array(),
        engine=load_engine(aircraft).to_array(),
        design=design,
    )


@functools.lru_cache(maxsize=64)
def _ets(variant: str, lambda_a: float | None):
    return load_ets(variant, lambda_a)


@functools.lru_cache(maxsize=8)
def _apu_array(name: str = "APU-131-9A") -> np.ndarray:
    a = load_apu(name).to_array()
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Prepared:
    """Flat arrays of one movement for :func:`etaxi_cosim.onboard.simulate.run_one`."""

    movement: Movement
    x0: np.ndarray
    P: np.ndarray
    CP: np.ndarray
    OPS: np.ndarray
    OPT: np.ndarray
    path_arrays: tuple
    prof_arrays: tuple
    trace_arrays: tuple
    stop_arrays: tuple
    mt_arrays: tuple
    cusps: np.ndarray
    cusp_flag: np.ndarray
    grid: np.ndarray
    gains: np.ndarray
    n_log: int
    mass_kg: float
    lambda_a: float
    ets_name: str
    body_params: np.ndarray = field(repr=False)


def _where(m: Movement) -> dict:
    return {"flight": m.flight, "source": getattr(m.path, "source", None)}


def _finite(name: str, a: np.ndarray, m: Movement) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    bad = ~np.isfinite(a)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise InputError(f"{name} is not a finite number at node {k}", field=name, **_where(m))
    return a


def _profile_arrays(m: Movement, motor_arr: np.ndarray, radius_m: float):
    """Speeds, torques, steering and cumulative running time of the profile (checked)."""
    from .motor import MO_LAMBDA, MO_POWER_MAX_W

    pr = m.profile
    s = _finite("s_m", pr.s_m, m)
    v = np.abs(_finite("v_mps", pr.v_mps, m))
    tl = _finite("torque_left_nm", pr.torque_left_nm, m)
    tr = _finite("torque_right_nm", pr.torque_right_nm, m)
    st = _finite("steer_rad", pr.steer_rad, m)
    if s.size < 2 or np.any(np.diff(s) <= 0):
        raise InputError("profile s_m must increase strictly", field="s_m", **_where(m))
    if abs(s[-1] - m.path.length_m) > 1.0:
        raise InputError(
            f"profile length {s[-1]:.1f} m differs from the path length {m.path.length_m:.1f} m",
            field="s_m",
            **_where(m),
        )
    if m.mode == "ets":
        # the rated torque (5.10) is a hard limit of the optimiser; the power limit is planned
        # with the affine approximation (5.30), which may exceed the hyperbola (4.9) by the
        # profile's own max_power_excess (the motors then clip and the feedback makes up)
        t_max = motor_arr[MO_TORQUE_MAX_NM]
        p_max = motor_arr[MO_POWER_MAX_W]
        excess = 0.15
        pl = getattr(pr, "power_limit", None)
        if isinstance(pl, dict) and pl.get("max_power_excess") is not None:
            excess = float(pl["max_power_excess"])
        v_seg = np.maximum(v, np.r_[v[1:], v[-1]])  # controls hold over [s_k, s_k+1)
        omega = v_seg / radius_m
        for name, tq in (("torque_left_nm", tl), ("torque_right_nm", tr)):
            checks = (
                (np.abs(tq), TORQUE_TOLERANCE * t_max, "rated torque (5.10)"),
                (
                    np.abs(tq) * omega,
                    (TORQUE_TOLERANCE + excess) * p_max,
                    f"rated power (4.9, with the profile's {excess:.0%} planning excess)",
                ),
            )
            for value, lim, what in checks:
                over = value > lim
                if over.any():
                    k = int(np.flatnonzero(over)[0])
                    raise InputError(
                        f"torque {tq[k]:.0f} N m at s = {s[k]:.1f} m exceeds the motor's {what} "
                        f"for lambda_A = {motor_arr[MO_LAMBDA]:g} -- was the profile made for "
                        "another ETS?",
                        field=name,
                        row=k + 1,
                        **_where(m),
                    )
    # running time without stops: b = v^2 linear in s (constant acceleration per segment)
    ds = np.diff(s)
    vv = np.maximum(v, 0.05)
    tt = np.concatenate([[0.0], np.cumsum(2.0 * ds / (vv[:-1] + vv[1:]))])
    return s, v, tl, tr, st, tt


def _anchor_trace(s: np.ndarray, v: np.ndarray, cusps_m: np.ndarray) -> np.ndarray:
    """Map the trace's path positions onto the path's at the changes of direction.

    A SUMO trace measures its position along the lane polyline; the path is the smoothed track,
    which cuts corners, so a pushback leg may end a few metres earlier on the path than in the
    trace. The trace stands still where it reverses: each cusp of the path is matched with the
    trace's standstill position nearest to it (within ``TRACE_ANCHOR_TOLERANCE``) and positions
    are mapped piecewise linearly between the matches (shifted beyond the last one). Without it
    the reference would reach the cusp of the path at pushback speed and release it while the
    trace still pushes back.
    """
    still = np.unique(s[v < 0.01])
    src = [0.0]
    dst = [0.0]
    for c in cusps_m:
        if still.size == 0:
            break
        j = int(np.argmin(np.abs(still - c)))
        p = float(still[j])
        if abs(p - c) <= TRACE_ANCHOR_TOLERANCE * c + 5.0 and p > src[-1] and c > dst[-1]:
            src.append(p)
            dst.append(float(c))
    if len(src) == 1:
        return s
    out = np.interp(s, src, dst)
    beyond = s > src[-1]
    out[beyond] = s[beyond] - src[-1] + dst[-1]
    return out


def _trace_arrays(m: Movement, cusps_m: np.ndarray):
    t, s, v = (np.asarray(a, dtype=float) for a in m.trace)
    for name, a in (("t_s", t), ("s_m", s), ("v_mps", v)):
        _finite(name, a, m)
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise InputError("trace times must increase strictly", field="t_s", **_where(m))
    if np.any(np.diff(s) < -1e-6):
        raise InputError("trace positions must not decrease", field="s_m", **_where(m))
    s_path = _anchor_trace(s, np.abs(v), cusps_m)
    # speeds scaled with the local stretch of the mapping
    ds = np.diff(s)
    ratio = np.ones_like(ds)
    ok = ds > 1e-9
    ratio[ok] = np.diff(s_path)[ok] / ds[ok]
    stretch = np.concatenate([ratio[:1], np.maximum(ratio[:-1], ratio[1:]), ratio[-1:]])
    v_path = np.abs(v) * stretch
    a = np.gradient(v_path, t)
    return t - t[0], s_path, v_path, a


def _speed_limit_arrays(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """The path's speed limit by path position, for the trace reference (section 5.6.1).

    The quasi-zero limit at stops, start and end is the optimiser's way of saying "stop here";
    the reference has its own stop block, so those nodes take the limit of their neighbours.
    """
    s = np.asarray(path.s_m, dtype=float)
    v = np.asarray(path.speed_limit_mps, dtype=float).copy()
    stop = np.asarray(path.stop_flags, dtype=bool).copy()
    stop[0] = stop[-1] = True
    if stop.all():
        return s, np.maximum(v, CREEP_SPEED_MPS)
    v[stop] = np.interp(s[stop], s[~stop], v[~stop])
    return s, np.maximum(v, CREEP_SPEED_MPS)


def prepare(m: Movement) -> Prepared:
    """Load models and build the arrays of one movement; clear errors for bad input."""
    if m.mode not in ("ets", "conventional"):
        raise InputError(
            f"unknown mode '{m.mode}' (ets or conventional)", field="mode", **_where(m)
        )
    if m.phase not in ("out", "in"):
        raise InputError(f"unknown phase '{m.phase}' (out or in)", field="phase", **_where(m))
    if (m.profile is None) == (m.trace is None):
        raise InputError("give either a profile or a trace", **_where(m))
    if not (m.dt_s > 0 and m.log_dt_s >= m.dt_s):
        raise InputError("need 0 < dt_s <= log_dt_s", field="dt_s", **_where(m))
    if m.phase == "in" and bool(np.any(np.asarray(m.path.reverse))):
        raise InputError(
            "a taxi-in route cannot contain pushback (reverse) legs: the engines that taxi the "
            "first minutes after landing cannot drive backwards",
            field="reverse",
            **_where(m),
        )
    ac = aircraft_models(m.aircraft)
    ets = _ets(m.ets, None if m.lambda_a is None else float(m.lambda_a))
    path = m.path
    # ---- body and plant parameters
    base_mass = ac.taxi_mass_kg if m.mass_kg is None else float(m.mass_kg)
    if not (math.isfinite(base_mass) and base_mass > 0):
        raise InputError(f"mass {base_mass} must be positive", field="mass_kg", **_where(m))
    has_ets = m.mode == "ets"
    mass = base_mass + (ets.mass_kg if has_ets else 0.0)
    jz = ac.yaw_inertia_kgm2 * mass / ac.taxi_mass_kg  # J_z proportional to mass (6.2.3)
    g = ac.geometry
    body = BodyParameters(
        mass_kg=mass,
        yaw_inertia_kgm2=jz,
        main_gear_half_track_m=g.main_gear_half_track_m,
        main_gear_behind_cg_m=g.main_gear_behind_cg_m,
        nose_gear_ahead_cg_m=g.nose_gear_ahead_cg_m,
        wheel_radius_m=g.wheel_radius_m,
        rotor_inertia_kgm2=ets.rotor_inertia_kgm2 if has_ets else 0.0,
        grade=float(m.grade),
    )
    pdyn = pack_parameters(body, ac.tyre, ac.rolling, ac.brakes)
    motor_arr = ets.motor_array()
    th = ets.thermal_array()
    P = _pl.pack_plant(pdyn, motor_arr, ets.converter_array(), th, _apu_array(), ac.engine)
    # ---- reference
    if m.profile is not None:
        prof = _profile_arrays(m, motor_arr, g.wheel_radius_m)
        ref_mode = _sim.REF_PROFILE
        trace = (np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2))
        planned = float(prof[5][-1])
    else:
        cusp_pos = [
            float(path.s_m[i + 1] if path.reverse[i] else path.s_m[i])
            for i in np.flatnonzero(np.asarray(path.reverse[:-1]) != np.asarray(path.reverse[1:]))
        ]
        trace = _trace_arrays(m, np.array(sorted(cusp_pos)))
        # in trace mode the "profile" arrays carry the path's speed limit by position (fs, fv);
        # the feed-forward torques and steering of a profile are not used
        s_lim, v_lim = _speed_limit_arrays(path)
        z = np.zeros(s_lim.size)
        prof = (s_lim, v_lim, z, z, z, np.linspace(0.0, 1.0, s_lim.size))
        ref_mode = _sim.REF_TRACE
        planned = float(trace[0][-1])
    # ---- path
    ps = _finite("s_m", path.s_m, m)
    px = _finite("x_m", path.x_m, m)
    py = _finite("y_m", path.y_m, m)
    by = _finite("heading_rad", path.body_yaw_rad, m).copy()
    kb = _finite("curvature_1pm", path.forward_curvature_1pm(), m)
    rev = np.asarray(path.reverse, dtype=bool)
    # changes of direction: reverse -> forward at node i + 1 (flagged forward), forward ->
    # reverse at node i. The body yaw is continuous there when the travelled direction reverses
    # (a cusp). A SUMO stand edge flagged as pushback continues in the same travelled direction:
    # there the body yaw jumps by pi, and the tug is taken to turn the standing aircraft onto
    # the forward heading (``realign``); the node is doubled so each leg keeps its own yaw.
    jump = np.abs(np.angle(np.exp(1j * np.diff(by))))
    cusp_s: list[float] = []
    realign: list[float] = []
    dup: list[int] = []
    for i in np.flatnonzero(rev[:-1] != rev[1:]):
        k = int(i + 1 if rev[i] else i)
        cusp_s.append(float(ps[k]))
        if rev[i] and jump[i] > MAX_YAW_STEP_RAD:
            realign.append(float(ps[k]))
            dup.append(k)
    bad = [int(i) for i in np.flatnonzero(jump > MAX_YAW_STEP_RAD) if int(i + 1) not in dup]
    if bad:
        k = bad[0]
        raise InputError(
            f"the body yaw jumps by {np.degrees(jump[k]):.0f} deg between nodes {k} and {k + 1} "
            f"(s = {ps[k]:.1f} m): a kink the aircraft cannot follow",
            field="heading_rad",
            **_where(m),
        )
    seg_rev = np.zeros(ps.size)
    seg_rev[:-1] = (rev[:-1] | rev[1:]).astype(float)
    seg_rev[-1] = seg_rev[-2]
    for k in sorted(dup, reverse=True):
        # node k closes the pushback leg (reverse yaw), its twin 1 mm on opens the forward leg
        yaw_rev = by[k - 1] + np.angle(np.exp(1j * (by[k] + np.pi - by[k - 1])))
        ps = np.insert(ps, k + 1, ps[k] + 1e-3)
        px = np.insert(px, k + 1, px[k])
        py = np.insert(py, k + 1, py[k])
        by = np.insert(by, k + 1, by[k])
        by[k] = yaw_rev
        kb = np.insert(kb, k + 1, kb[k])
        seg_rev = np.insert(seg_rev, k + 1, 0.0)
        seg_rev[k - 1] = 1.0  # the last pushback segment ends at node k
        seg_rev[k] = 0.0  # the 1 mm twin segment already belongs to the forward leg
    path_arrays = (ps, px, py, by, kb, seg_rev)
    stops = sorted(path.stops)
    st_s = np.array([s for s, _ in stops], dtype=float)
    st_d = np.array([d for _, d in stops], dtype=float)
    # a stop at the very end is the arrival
    keep = st_s < path.length_m - 1e-6
    st_s, st_d = st_s[keep], st_d[keep]
    cusps = np.array(sorted(set(cusp_s)), dtype=float)
    cusp_flag = np.array([1.0 if any(abs(c - r) < 1e-6 for r in realign) else 0.0 for c in cusps])
    for c in cusps:
        if not np.any(np.abs(st_s - c) < 1e-6):
            st_s = np.append(st_s, c)
            st_d = np.append(st_d, 0.0)
    order = np.argsort(st_s)
    st_s, st_d = st_s[order], st_d[order]
    mts = path.min_times if m.min_times is None else tuple(m.min_times)
    mt_s = np.array([s for s, _ in mts], dtype=float)
    mt_t = np.array([t for _, t in mts], dtype=float)
    _finite("min_time_s", mt_t, m)
    # ---- controller parameters
    d = ac.design
    lon = d.longitudinal
    CP = np.zeros(_sim.CP_N)
    CP[_sim.CP_KP] = lon.kp_nm_per_m
    CP[_sim.CP_KI] = lon.ki_nm_per_ms
    CP[_sim.CP_KD] = lon.kd_nm_s_per_m
    CP[_sim.CP_KW] = lon.kw_per_s
    CP[_sim.CP_STEER_LIM] = ac.steer_limit_rad
    CP[_sim.CP_V_FREEZE] = d.integrator_freeze_speed_mps
    CP[_sim.CP_MT_THRESH] = MIN_TIME_THRESHOLD_M
    CP[_sim.CP_MT_STOP] = MIN_TIME_STOP_M
    CP[_sim.CP_CREEP_V] = CREEP_SPEED_MPS
    CP[_sim.CP_CREEP_DS] = CREEP_DISTANCE_M
    CP[_sim.CP_HOLD_TOL] = HOLD_TOLERANCE_M
    CP[_sim.CP_WHEELBASE] = g.nose_gear_ahead_cg_m + g.main_gear_behind_cg_m
    CP[_sim.CP_K_ENG] = K_ENG
    CP[_sim.CP_TUG_MAX] = TUG_MAX_FORCE_N
    CP[_sim.CP_FF_MASS] = mass
    CP[_sim.CP_FF_MU] = float(ac.rolling[RO_MU_R_MIN])  # high-speed rolling coefficient (3.10)
    CP[_sim.CP_REF_MODE] = ref_mode
    CP[_sim.CP_DT] = m.dt_s
    # reference acceleration limit: what the drive can do on level ground (+10 %: the profile
    # plans with the affine power limit), engines: REFERENCE_ACCEL_ENGINES_MPS2
    if has_ets:
        f_drive = 2.0 * motor_arr[MO_TORQUE_MAX_NM] / g.wheel_radius_m
        f_res = float(ac.rolling[RO_MU_B_MAX]) * mass * 9.80665
        CP[_sim.CP_A_UP] = max(1.1 * (f_drive - f_res) / mass, 0.05)
    else:
        CP[_sim.CP_A_UP] = REFERENCE_ACCEL_ENGINES_MPS2
    CP[_sim.CP_A_DOWN] = REFERENCE_DECEL_MPS2
    op_mode = _op.OPERATION_NAMES[(m.mode, m.phase)]
    OPS = _op.make_settings(op_mode, m.warmup_s, m.cooldown_s, m.overheat_method, th[TH_T_LIMIT_C])
    t_max = m.t_max_s
    if t_max is None:
        t_max = 2.0 * planned + float(st_d.sum()) + (float(mt_t.max()) if mt_t.size else 0.0)
        t_max += 900.0
    OPT = np.array(
        [m.dt_s, t_max, max(1, round(m.log_dt_s / m.dt_s)), 1.0 if m.stiction else 0.0],
        dtype=float,
    )
    n_log = int(t_max / (OPT[2] * m.dt_s)) + 8
    # ---- initial state
    x0 = np.zeros(_pl.N_X)
    x0[0] = path_arrays[1][0]
    x0[1] = path_arrays[2][0]
    x0[2] = path_arrays[3][0]
    t0 = th[TH_T_AMB_C] if m.start_temp_c is None else float(m.start_temp_c)
    if not math.isfinite(t0):
        raise InputError("start temperature is not finite", field="start_temp_c", **_where(m))
    x0[_pl.X_COIL_L : _pl.X_STATOR_R + 1] = t0
    return Prepared(
        movement=m,
        x0=x0,
        P=P,
        CP=CP,
        OPS=OPS,
        OPT=OPT,
        path_arrays=path_arrays,
        prof_arrays=prof,
        trace_arrays=trace,
        stop_arrays=(st_s, st_d),
        mt_arrays=(mt_s, mt_t),
        cusps=cusps,
        cusp_flag=cusp_flag,
        grid=np.ascontiguousarray(d.lateral.speed_grid_mps, dtype=float),
        gains=np.ascontiguousarray(d.lateral.gains, dtype=float),
        n_log=n_log,
        mass_kg=mass,
        lambda_a=ets.lambda_a,
        ets_name=ets.name if has_ets else "none",
        body_params=pdyn,
    )
