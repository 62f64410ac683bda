"""The fast onboard simulation: a fixed-step loop compiled with numba, one or many movements.

Each control step of ``dt`` (default 0.05 s, 20 Hz):

1. *measure*: project the centre of gravity on the path (path position ``s``, lateral error),
   read the body states;
2. *reference* (section 6.3.1): advance the desired path position ``s_des`` with the profile
   speed at ``s_des``, through the stop block (hold for the planned stop, then restart) and the
   minimum-time enforcing block; or, on a SUMO trace, with the trace's speed plus a catch-up
   term towards its position, within the path's speed limit and the acceleration limit and at
   most ``TRACE_LEAD_MAX_M`` ahead of the aircraft (it never runs away from a slow aircraft);
   while the lateral errors are large the speed is limited (``RECOVER_*``);
3. *operations* (:mod:`.operations`): power sources, engine start/stop, APU, overheating;
4. *control* (chapter 6): feed-forward torques and steering of the profile at ``s`` plus the
   longitudinal PID and the gain-scheduled lateral state feedback
   (:mod:`.controller`), mapped on motors, engines (``k_eng``), brakes (6.3.3) or the tug;
5. *integrate* the plant (:func:`.plant.plant_rhs`: body, motors, thermal network, APU, engines,
   energy accumulators) over the step with RK4 and the inputs held (zero-order hold), in as
   many equal substeps as the stiffness of the moment needs (:func:`.plant.substeps`).

A batch of movements is a set of flat arrays with offsets (the same model for every aircraft);
:func:`_run_batch` runs them in parallel with ``numba.prange``. Steps 1-4 live in
:func:`step_logic`, shared with the plain ``solve_ivp`` reference of :mod:`.reference`.

Stiffness and step size: the lateral tyre damping near standstill is ``sum(c) / (m v_eps)``
(about 70 1/s at 67.8 t with v_eps = 0.3 m/s) and the brake-force direction smoothing stiffens
similarly; while rolling at taxi speeds the fastest mode is about 10 1/s. RK4 is stable for
``|lambda| h < 2.78``; :func:`.plant.substeps` picks ``h = dt / n`` with ``|lambda| h <= 2``
from the current state, so one substep suffices at speed and two to four near standstill.

Stuck state (``Movement.stiction``, on by default): while the aircraft stands and its brakes
hold the applied forces (:func:`.plant.holds_still`, static friction in the manner of Karnopp's
friction model), step 5 holds the body velocities at exactly zero and integrates only the
slow states -- engine thrust lag, thermal network, APU, fuel, emission and energy integrals --
in one RK4 step (:func:`.plant.rk4_step_stuck`): the stiff modes above belong to the moving
body. The smoothed brake law alone lets a braked aircraft creep under a held drive force
(about 1 cm/s at idle thrust); the stuck state is its static-friction limit. The step after
the brakes are released, or the drive exceeds what they hold, is integrated in full again.
"""

from __future__ import annotations

import math

import numpy as np
from numba import prange

from . import apu as _ap
from . import brakes as _br
from . import controller as _ct
from . import dynamics as _dy
from . import engine as _en
from . import motor as _mo
from . import operations as _op
from . import plant as _pl
from . import rolling as _ro
from ._jitcache import first_dispatch, kernel

# ---- controller state
CS_S_DES, CS_V_CMD, CS_PID_Z, CS_SIGMA, CS_SEG, CS_S, CS_E_LONG, CS_E_LAT = range(8)
CS_E_PSI, CS_STOP_K, CS_HOLD_T0, CS_CREEP_UNTIL, CS_STANDING, CS_SAT, CS_T_CMD = range(8, 15)
CS_LIMITING, CS_HOLDING, CS_DIR, CS_DONE, CS_CUSP_K, CS_TRACE_I, CS_STEER, CS_BRAKE = range(15, 23)
CS_T_GO, CS_T_DONE, CS_HINT_DES, CS_HINT_NOW, CS_V_PREV = 23, 24, 25, 26, 27
CS_N = 28

# ---- controller parameters
(
    CP_KP,
    CP_KI,
    CP_KD,
    CP_KW,
    CP_STEER_LIM,
    CP_V_FREEZE,
    CP_MT_THRESH,
    CP_MT_STOP,
    CP_CREEP_V,
    CP_CREEP_DS,
    CP_HOLD_TOL,
    CP_WHEELBASE,
    CP_K_ENG,
    CP_TUG_MAX,
    CP_FF_MASS,
    CP_FF_MU,
    CP_REF_MODE,
    CP_DT,
    CP_A_UP,
    CP_A_DOWN,
) = range(20)
CP_N = 20
REF_PROFILE, REF_TRACE = 0, 1
#: tolerated speed above the profile's speed at the aircraft's position before the drive cuts out
OVERSPEED_MPS = 0.5
#: largest thrust the taxi controller commands per engine, fraction of the maximum static
#: thrust (assumed: breakaway and acceleration on the ground use a few percent above idle; the
#: engines are never run up to take-off thrust to make up a path error)
TAXI_THRUST_FRACTION = 0.15
#: lateral acceleration the curve guard allows [m/s^2] (assumed, about 0.2 g: passenger comfort
#: and nose-wheel margin; the tyres could give mu g = 4.9 m/s^2) and its braking rate
CURVE_LATERAL_ACCEL_MPS2 = 2.0
CURVE_DECEL_MPS2 = 1.0
#: clipping of the lateral error state fed back (assumed; the linear design holds below)
LAT_CLIP_M = 2.0
PSI_CLIP_RAD = 0.35
LAT_RATE_CLIP_MPS = 2.0
PSI_RATE_CLIP_RADPS = 0.3
#: below this speed a stop target engages the holding brake torque (section 6.3.3, strategy 3)
STOPPING_SPEED_MPS = 1.0
#: nose-wheel steering rate limit [rad/s] (assumed, about 85 deg/s: it keeps the steering from
#: jumping lock to lock within one control step; 0.5 rad/s, the order of a hydraulic actuator,
#: lags the designed loop (poles -3, -4) so much that it oscillated at 1-3 m/s in simulation)
STEER_RATE_RADPS = 1.5
#: heading error the clipped lateral law settles on while it closes a large lateral error
#: [rad] (assumed: an intercept of about 15 deg; the lateral-error clip is scaled with the
#: gains so that the clipped law asks for this heading instead of circling)
APPROACH_HEADING_RAD = 0.25
#: largest steering the lateral integrator may contribute [rad] (anti-windup clamp, assumed:
#: the steady-state bias it removes -- tyre slip in turns -- is a few degrees)
SIGMA_STEER_MAX_RAD = 0.2
#: recovery: while the lateral error exceeds RECOVER_E_LAT_M or the heading error
#: RECOVER_E_PSI_RAD, the commanded speed falls linearly from RECOVER_V_HIGH_MPS to
#: RECOVER_V_LOW_MPS at twice those errors (and to the low value while the steering is
#: saturated): the aircraft straightens up before it accelerates (assumed values; the body yaw
#: in a steady 25 m turn differs from the course by the sideslip, about 0.1 rad)
RECOVER_E_LAT_M = 1.0
RECOVER_E_PSI_RAD = 0.2
RECOVER_V_HIGH_MPS = 8.0
RECOVER_V_LOW_MPS = 1.5
#: trace mode: rate at which the reference catches up with the trace's position [1/s]
#: (a gap of 10 m adds 1 m/s), always within the path's speed limit and the acceleration limit
TRACE_CATCH_UP_PER_S = 0.1
#: trace mode: largest lead of the reference over the aircraft [m] (assumed; about the hold
#: tolerance: the position feedback then asks for at most a few metres of catching up)
TRACE_LEAD_MAX_M = 5.0
#: smallest yaw difference at the end of a tug pushback that the tug turns out [rad]
TUG_TURN_MIN_RAD = 0.02

# ---- options of a run (OPT_STICTION: 1 holds a standing aircraft in the stuck state)
OPT_DT, OPT_T_MAX, OPT_LOG_EVERY, OPT_STICTION = 0, 1, 2, 3
OPT_N = 4

# ---- log channels
LOG_CHANNELS = (
    "t_s",
    "s_m",
    "x_m",
    "y_m",
    "psi_rad",
    "vx_mps",
    "vy_mps",
    "yaw_rate_radps",
    "s_des_m",
    "v_cmd_mps",
    "e_long_m",
    "e_lat_m",
    "torque_left_nm",
    "torque_right_nm",
    "brake_nm",
    "thrust_n",
    "steer_rad",
    "iq_left_a",
    "iq_right_a",
    "coil_left_c",
    "stator_left_c",
    "coil_right_c",
    "stator_right_c",
    "p_ets_w",
    "p_apu_w",
    "fuel_flow_apu_kgps",
    "fuel_flow_engines_kgps",
    "fuel_apu_kg",
    "fuel_engines_kg",
    "propulsion",
    "apu_on",
    "engines_running",
    "tug_force_n",
    "course_rad",
)
N_LOG = len(LOG_CHANNELS)

# ---- run summary
SM_STATUS, SM_T_END, SM_MAX_ELAT, SM_MAX_ELONG, SM_COIL_MAX_L, SM_COIL_MAX_R, SM_N_LOG = range(7)
SM_T_STUCK = 7  #: time spent in the stuck state [s]
SM_N = 8
STATUS_OK, STATUS_TIMEOUT, STATUS_DIVERGED = 0, 1, 2


@kernel
def _interp_seg(xs, ys, x, i):
    """Interpolate ``ys`` at ``x`` within segment ``i`` (clamped)."""
    return _ct.interp_at(xs, ys, x, i)


@kernel
def _interp_speed(xs, vs, x, i):
    """Profile speed at ``x``: ``b = v^2`` is linear in s within a segment (constant acceleration)."""
    x0 = xs[i]
    x1 = xs[i + 1]
    w = min(max((x - x0) / (x1 - x0), 0.0), 1.0)
    b = vs[i] * vs[i] + w * (vs[i + 1] * vs[i + 1] - vs[i] * vs[i])
    return math.sqrt(max(b, 0.0))


@kernel
def _curve_speed_ahead(ps, pkb, seg, s_now, look_m):
    """Lowest ``sqrt(a_lat / |kappa|)`` over the path from ``s_now`` to ``s_now + look_m``."""
    v = np.inf
    i = seg
    n = ps.size
    while i < n and ps[i] <= s_now + look_m:
        k = abs(pkb[i])
        if k > 1e-6:
            vk = math.sqrt(CURVE_LATERAL_ACCEL_MPS2 / k)
            if vk < v:
                v = vk
        i += 1
    return v


@kernel
def _recovery_speed(e_lat, e_psi, steer, steer_lim):
    """Commanded-speed limit while the lateral errors are large or the steering saturates [m/s].

    ``inf`` in normal tracking; see ``RECOVER_*``.
    """
    r = max(abs(e_lat) / RECOVER_E_LAT_M, abs(e_psi) / RECOVER_E_PSI_RAD)
    v = np.inf
    if r > 1.0:
        w = min(r - 1.0, 1.0)
        v = RECOVER_V_HIGH_MPS + w * (RECOVER_V_LOW_MPS - RECOVER_V_HIGH_MPS)
    if abs(steer) >= 0.95 * steer_lim:
        v = min(v, RECOVER_V_LOW_MPS)
    return v


@kernel
def _remaining_stop_time(st_s, st_d, s_from, k0, held_s):
    """Planned stop time at stops ``k >= k0`` beyond ``s_from`` minus what is already held [s]."""
    tot = 0.0
    for k in range(k0, st_s.size):
        if st_s[k] >= s_from - 1e-9:
            tot += st_d[k]
    return max(tot - held_s, 0.0)


@kernel
def _realign(x, cs, os, events, t, ps, pyaw, s_cusp):
    """End of a pushback leg without a reversal of the travelled direction (a SUMO stand edge):
    the tug turns the standing aircraft onto the forward heading (an instantaneous pivot at
    standstill, no energy involved), logged as an event."""
    j = np.searchsorted(ps, s_cusp + 5e-4)
    j = min(max(j, 0), ps.size - 1)
    x[_dy.PSI] = pyaw[j]
    x[_dy.VX] = 0.0
    x[_dy.VY] = 0.0
    x[_dy.R] = 0.0
    cs[CS_SIGMA] = 0.0
    cs[CS_PID_Z] = 0.0
    _op.log_event(os, events, t, _op.EV_REALIGN, s_cusp)


@kernel
def _tug_turns(x, prop, ps, pyaw, s_cusp):
    """True when a tug pushes and the standing aircraft's yaw differs from the forward leg's.

    A tug steers the aircraft onto the forward heading before it disconnects: a kink between
    the pushback leg and the taxiway (a corner of the SUMO lane polyline) is absorbed by the
    push, as with real aircraft; it is applied as the pivot of :func:`_realign`.
    """
    if prop != _op.PROP_TUG:
        return False
    j = np.searchsorted(ps, s_cusp + 5e-4)
    j = min(max(j, 0), ps.size - 1)
    return abs(_ct.wrap_angle(pyaw[j] - x[_dy.PSI])) > TUG_TURN_MIN_RAD


@kernel
def step_logic(
    t,
    x,
    cs,
    os,
    events,
    u,
    ymeas,
    P,
    CP,
    OPS,
    ps,
    px,
    py,
    pyaw,
    pkb,
    psr,
    fs,
    fv,
    ftl,
    ftr,
    fd,
    ftt,
    tt,
    ts,
    tv,
    ta,
    st_s,
    st_d,
    mt_s,
    mt_t,
    cusps,
    cusp_flag,
    grid,
    gains,
    kvec,
):
    """Measurement, reference, operations and control for one step: fills the plant inputs ``u``.

    ``ymeas`` are the plant outputs of the previous step (torque limits at the current speed).
    Returns nothing; updates ``cs`` (controller state), ``os`` (operations) and ``events``.
    """
    pd = P[_pl.OFF_DYN : _pl.OFF_DYN + _dy.N_PARAMS]
    br = pd[_dy.OFF_BRAKE : _dy.OFF_BRAKE + _br.BR_N]
    en = P[_pl.OFF_EN : _pl.OFF_EN + _en.EN_N]
    ap = P[_pl.OFF_AP : _pl.OFF_AP + _ap.AP_N]
    mo = P[_pl.OFF_MO : _pl.OFF_MO + _mo.MO_N]
    dt = CP[CP_DT]
    rad = pd[_dy.DY_RADIUS]
    s_end = ps[ps.size - 1]
    xm = x[_dy.X_M]
    ym = x[_dy.Y_M]
    psi = x[_dy.PSI]
    vx = x[_dy.VX]
    vy = x[_dy.VY]
    r = x[_dy.R]
    # ---------------- 1. measurement: projection within the current leg
    s_prev = cs[CS_S]
    ck = int(cs[CS_CUSP_K])
    lo = s_prev - 5.0
    hi = s_prev + 10.0 + 2.0 * abs(vx) * dt
    if ck > 0:
        lo = max(lo, cusps[ck - 1])
    if ck < cusps.size:
        hi = min(hi, cusps[ck])
    seg, s_now, d_left = _ct.project_on_path(px, py, ps, xm, ym, int(cs[CS_SEG]), lo, hi)
    cs[CS_SEG] = seg
    cs[CS_S] = s_now
    rev = psr[seg] > 0.5
    d = -1.0 if rev else 1.0
    cs[CS_DIR] = d
    # ---------------- 2. reference
    ref_mode = int(CP[CP_REF_MODE])
    k = int(cs[CS_STOP_K])
    s_des = cs[CS_S_DES]
    prop = int(os[_op.OS_PROP])
    next_stop = st_s[k] if k < st_s.size else s_end
    at_stop = s_des >= next_stop - 1e-9
    limiting = False
    if ref_mode == REF_PROFILE:
        jf = _ct.interp_index(fs, s_des, int(cs[CS_HINT_DES]))
        cs[CS_HINT_DES] = jf
        v_cmd = _interp_speed(fs, fv, s_des, jf)
        if s_des < cs[CS_CREEP_UNTIL]:
            v_cmd = max(v_cmd, CP[CP_CREEP_V])
        lim = _ct.min_time_speed_limit(s_des, t, mt_s, mt_t, CP[CP_MT_THRESH], CP[CP_MT_STOP])
        if lim < v_cmd:
            v_cmd = lim
            limiting = True
    else:
        i_tr = _ct.interp_index(tt, t, int(cs[CS_TRACE_I]))
        cs[CS_TRACE_I] = i_tr
        v_tr = max(_interp_seg(tt, tv, t, i_tr), 0.0)
        if t >= tt[tt.size - 1]:
            v_tr = 0.0  # the trace has ended: stop where it ended
        # the reference follows the trace's speed and catches up with its position when it
        # has fallen behind (the aircraft was slower), never above the path's speed limit
        # (fs, fv) and, below, never faster than the aircraft accelerates: it cannot run away
        # the trace's position at the end of this step (the reference advances to it)
        i_nx = _ct.interp_index(tt, t + dt, i_tr)
        s_tr = min(_interp_seg(tt, ts, t + dt, i_nx), s_end)
        gap = max(min(s_tr, next_stop) - s_des - v_tr * dt, 0.0)
        # catch-up speed: proportional to the gap, at least the creep speed beyond 1 m
        v_cmd = v_tr + max(TRACE_CATCH_UP_PER_S * gap, CP[CP_CREEP_V] * min(gap, 1.0))
        jf = _ct.interp_index(fs, s_des, int(cs[CS_HINT_DES]))
        cs[CS_HINT_DES] = jf
        v_cmd = min(v_cmd, _interp_seg(fs, fv, s_des, jf))
        # brake into the next stop (a cusp): the trace's own stop may lie a little further on
        v_cmd = min(v_cmd, math.sqrt(2.0 * CP[CP_A_DOWN] * max(next_stop - s_des, 0.0)))
    # large lateral or heading errors (after a cusp, a stop, a disturbance): slow down and
    # straighten up first (the lateral law is linear only for small errors)
    v_rec = _recovery_speed(cs[CS_E_LAT], cs[CS_E_PSI], cs[CS_STEER], CP[CP_STEER_LIM])
    recovering = v_rec < v_cmd
    if recovering:
        v_cmd = v_rec
        limiting = True
    # the reference accelerates no faster than the aircraft can (after a hold the profile's
    # speed at s_des may be far above the standing aircraft's); it slows down from a
    # minimum-time limit at a braking rate, not in one step
    v_prev = cs[CS_V_PREV]
    a_up = CP[CP_A_UP]
    if prop == _op.PROP_ETS:
        # torque- then power-limited (4.9) at the reference speed, +10 % as in inputs.prepare
        f_drive = 2.0 * _mo.torque_limit_nm(v_prev / rad, mo) / rad
        f_res = CP[CP_FF_MU] * CP[CP_FF_MASS] * 9.80665
        a_up = min(a_up, max(1.1 * (f_drive - f_res) / CP[CP_FF_MASS], 0.05))
    v_cmd = min(v_cmd, v_prev + a_up * dt)
    if limiting:
        v_cmd = max(v_cmd, v_prev - CP[CP_A_DOWN] * dt)
    if prop == _op.PROP_NONE:
        v_cmd = 0.0
    if at_stop:
        v_cmd = 0.0
    cs[CS_V_PREV] = v_cmd
    e_long = s_now - s_des
    if at_stop and e_long < -CP[CP_HOLD_TOL] and prop != _op.PROP_NONE:
        # stopped short of the stop: creep up to it (the schedule waits at the stop); an
        # integral wound up while braking into it must not hold the aircraft back
        v_cmd = min(CP[CP_CREEP_V], 0.2 * (-e_long))
        cs[CS_PID_Z] = min(cs[CS_PID_Z], 0.0)
    standing = abs(vx) < br[_br.BR_HOLD_SPEED_MPS]
    holding = v_cmd <= 0.0 and standing and e_long > -CP[CP_HOLD_TOL]
    if ref_mode == REF_PROFILE:
        s_new = s_des + v_cmd * dt
        if s_new >= next_stop:
            s_new = next_stop
        if at_stop:
            if holding and cs[CS_HOLD_T0] < 0.0:
                cs[CS_HOLD_T0] = t
                if k < st_s.size:
                    _op.log_event(os, events, t, _op.EV_STOP_HOLD, s_des)
            if k < st_s.size:
                if (
                    cs[CS_HOLD_T0] >= 0.0
                    and t - cs[CS_HOLD_T0] >= st_d[k]
                    and prop != _op.PROP_NONE
                ):
                    cs[CS_STOP_K] = k + 1
                    cs[CS_HOLD_T0] = -1.0
                    cs[CS_CREEP_UNTIL] = s_des + CP[CP_CREEP_DS]
                    if ck < cusps.size and abs(cusps[ck] - s_des) < 1e-6:
                        cs[CS_CUSP_K] = ck + 1
                        cs[CS_SIGMA] = 0.0
                        if cusp_flag[ck] > 0.5 or _tug_turns(x, prop, ps, pyaw, cusps[ck]):
                            _realign(x, cs, os, events, t, ps, pyaw, cusps[ck])
            elif cs[CS_HOLD_T0] >= 0.0 and cs[CS_DONE] < 0.5:
                cs[CS_DONE] = 1.0
                cs[CS_T_DONE] = t
                _op.log_event(os, events, t, _op.EV_ARRIVED, s_now)
        cs[CS_S_DES] = s_new
    else:
        i_nx = _ct.interp_index(tt, t + dt, int(cs[CS_TRACE_I]))
        s_tr = min(_interp_seg(tt, ts, t + dt, i_nx), s_end)
        target = min(s_tr, next_stop)
        s_new = s_des + v_cmd * dt
        if target - s_new < 0.01:
            s_new = target  # caught up (the proportional catch-up would only converge)
        # reference governor: the reference waits for an aircraft that has fallen behind
        # (slow engine spool-up, a recovery) instead of running away from it
        cs[CS_S_DES] = max(min(s_new, s_now + TRACE_LEAD_MAX_M), s_des)
        # the movement ends where the trace ends (SUMO may end it rolling, e.g. onto the
        # runway) or where the path ends: arrived once the aircraft has reached that position
        # (or stands near it) after the trace's end
        s_goal = min(ts[ts.size - 1], s_end)
        reached = s_now >= s_goal - CP[CP_HOLD_TOL]
        if t >= tt[tt.size - 1] and (holding or reached) and cs[CS_DONE] < 0.5:
            cs[CS_DONE] = 1.0
            cs[CS_T_DONE] = t
            _op.log_event(os, events, t, _op.EV_ARRIVED, s_now)
        # stops of a trace are in the trace itself; a stop (a cusp) is released once the trace
        # has passed it and the aircraft stands there (within the hold tolerance, so a stop a
        # little short of a cusp releases it too)
        if at_stop and k < st_s.size and s_tr > next_stop + 1e-6 and holding:
            cs[CS_STOP_K] = k + 1
            if ck < cusps.size and abs(cusps[ck] - next_stop) < 1e-6:
                cs[CS_CUSP_K] = ck + 1
                cs[CS_SIGMA] = 0.0  # the lateral integral of the leg before means nothing now
                if cusp_flag[ck] > 0.5 or _tug_turns(x, prop, ps, pyaw, cusps[ck]):
                    _realign(x, cs, os, events, t, ps, pyaw, cusps[ck])
    cs[CS_V_CMD] = v_cmd
    cs[CS_E_LONG] = e_long
    cs[CS_LIMITING] = 1.0 if limiting else 0.0
    cs[CS_HOLDING] = 1.0 if holding else 0.0
    # time to go (engine warm-up trigger)
    if ref_mode == REF_PROFILE:
        jd = _ct.interp_index(fs, s_des, int(cs[CS_HINT_DES]))
        tt_des = _interp_seg(fs, ftt, s_des, jd)
        tt_end = ftt[ftt.size - 1]
        held = t - cs[CS_HOLD_T0] if cs[CS_HOLD_T0] >= 0.0 else 0.0
        t_go = tt_end - tt_des + _remaining_stop_time(st_s, st_d, s_des, int(cs[CS_STOP_K]), held)
        for j in range(mt_s.size):
            if mt_s[j] > s_des:
                jm = _ct.interp_index(fs, mt_s[j], 0)
                cand = (mt_t[j] - t) + tt_end - _interp_seg(fs, ftt, mt_s[j], jm)
                cand += _remaining_stop_time(st_s, st_d, mt_s[j] + 1e-6, 0, 0.0)
                if cand > t_go:
                    t_go = cand
    else:
        t_go = max(tt[tt.size - 1] - t, 0.0)
    cs[CS_T_GO] = t_go
    # ---------------- 3. operations
    coil_max = max(x[_pl.X_COIL_L], x[_pl.X_COIL_R])
    _op.update(os, events, t, dt, OPS, en, ap, t_go, coil_max, rev, s_now)
    prop = int(os[_op.OS_PROP])
    # ---------------- 4a. longitudinal control
    v_travel = d * vx
    de = v_travel - v_cmd
    if holding:
        # standing at a stop: the integrated position error of the leg before means nothing
        # for the restart (and would make the aircraft creep against its brakes); reset it
        u_fb = 0.0
        cs[CS_PID_Z] = 0.0
    else:
        u_fb, z = _ct.pid_update(
            e_long, de, cs[CS_PID_Z], dt, CP[CP_KP], CP[CP_KI], CP[CP_KD], CP[CP_KW], cs[CS_SAT]
        )
        cs[CS_PID_Z] = z
    tff_l = 0.0
    tff_r = 0.0
    if not holding and not limiting and v_cmd > 0.0 and s_now >= cs[CS_CREEP_UNTIL]:
        if ref_mode == REF_PROFILE:
            jn = _ct.interp_index(fs, s_now, int(cs[CS_HINT_NOW]))
            tff_l = ftl[jn]  # controls are constant over each profile segment
            tff_r = ftr[jn]
        else:
            # the reference's own acceleration: the trace's while the reference follows it,
            # not the trace's braking while the reference still catches up
            a_des = min(max((cs[CS_V_PREV] - v_prev) / dt, -CP[CP_A_DOWN]), CP[CP_A_UP])
            f_ff = CP[CP_FF_MASS] * (a_des + CP[CP_FF_MU] * 9.80665)
            tff_l = 0.5 * d * f_ff * rad
            tff_r = tff_l
    t_cmd = tff_l + tff_r + d * u_fb
    cs[CS_T_CMD] = t_cmd
    v_target_body = d * v_cmd
    if v_cmd <= 0.0 and e_long < -CP[CP_HOLD_TOL]:
        # short of the stop: the brakes' holding strategy must not fight the drive
        v_target_body = d * CP[CP_CREEP_V]
    tlim = ymeas[_pl.Y_TLIM_L] + ymeas[_pl.Y_TLIM_R]
    n_eng = en[_en.EN_COUNT]
    u[_pl.U_TCMD_L] = 0.0
    u[_pl.U_TCMD_R] = 0.0
    u[_pl.U_EXT] = 0.0
    u[_pl.U_THRUST_CMD] = 0.0
    brake_max = br[_br.BR_MAX_TORQUE_NM]
    # near standstill the brakes take the direction of the target, not of a creeping speed
    vx_b = vx if abs(vx) > br[_br.BR_HOLD_SPEED_MPS] else 0.0
    # never drive against the direction of travel: once (nearly) stopped, a command to go
    # back is a command to hold, and goes to the brakes (strategy 2 of section 6.3.3)
    no_reverse = d * t_cmd < 0.0 and d * vx < CP[CP_CREEP_V]
    if prop == _op.PROP_ETS:
        if not holding and not no_reverse:
            u[_pl.U_TCMD_L] = tff_l + 0.5 * d * u_fb
            u[_pl.U_TCMD_R] = tff_r + 0.5 * d * u_fb
        if no_reverse:
            brake = _br.brake_command(t_cmd, vx_b, v_target_body, True, 0.0, br)
        else:
            brake = _br.brake_command(t_cmd, vx_b, v_target_body, False, tlim, br)
        drive_cap = tlim
        brake_cap = tlim + brake_max
    elif prop == _op.PROP_ENGINES:
        if not holding:
            u[_pl.U_THRUST_CMD] = min(
                CP[CP_K_ENG] * max(t_cmd, 0.0) / rad / n_eng,
                TAXI_THRUST_FRACTION * en[_en.EN_MAX_THRUST_N],
            )
        brake = _br.brake_command(t_cmd, vx_b, v_target_body, True, 0.0, br)
        drive_cap = n_eng * TAXI_THRUST_FRACTION * en[_en.EN_MAX_THRUST_N] * rad / CP[CP_K_ENG]
        brake_cap = brake_max
    elif prop == _op.PROP_TUG:
        f_tug = t_cmd / rad
        if holding or no_reverse:
            f_tug = 0.0
        u[_pl.U_EXT] = min(max(f_tug, -CP[CP_TUG_MAX]), CP[CP_TUG_MAX])
        brake = _br.brake_command(
            t_cmd, vx_b, v_target_body, no_reverse, 0.0 if no_reverse else CP[CP_TUG_MAX] * rad, br
        )
        drive_cap = CP[CP_TUG_MAX] * rad
        brake_cap = drive_cap + brake_max
    else:
        brake = _br.brake_command(t_cmd, vx_b, v_target_body, True, 0.0, br)
        drive_cap = 0.0
        brake_cap = brake_max
    if holding or (v_cmd <= 0.0 and e_long > -CP[CP_HOLD_TOL] and abs(vx) < STOPPING_SPEED_MPS):
        # strategy 3 of section 6.3.3, also while rolling the last bit into a stop: otherwise
        # idle thrust and a speed-proportional brake can balance at a crawl past the stop
        brake = max(brake, br[_br.BR_HOLD_TORQUE_NM])
    if no_reverse:
        drive_cap = 0.0
    # never faster than planned at the present position: catching up a position error must
    # not carry the aircraft into a curve above its speed (profile mode)
    if d * t_cmd > 0.0:
        if ref_mode == REF_PROFILE:
            jo = _ct.interp_index(fs, s_now, int(cs[CS_HINT_NOW]))
            v_plan = _interp_speed(fs, fv, s_now, jo)
        else:
            v_plan = v_cmd  # the trace speed now
        if d * vx > v_plan + OVERSPEED_MPS:
            drive_cap = 0.0
            u[_pl.U_TCMD_L] = 0.0
            u[_pl.U_TCMD_R] = 0.0
            u[_pl.U_THRUST_CMD] = 0.0
            u[_pl.U_EXT] = 0.0
    # curve guard (the pilot's judgement): brake for a bend ahead that the present speed would
    # take above CURVE_LATERAL_ACCEL_MPS2, whatever the reference says (a SUMO trace may enter
    # a bend faster than the smoothed path allows; a saturated nose wheel cannot recover)
    v_abs = abs(vx)
    if v_abs > 1.0:
        look = v_abs * v_abs / (2.0 * CURVE_DECEL_MPS2) + 10.0
        v_safe = _curve_speed_ahead(ps, pkb, seg, s_now, look)
        if v_abs > v_safe + OVERSPEED_MPS:
            f_need = CP[CP_FF_MASS] * CURVE_DECEL_MPS2 * min((v_abs - v_safe) / 1.0, 1.0)
            brake = max(brake, min(f_need * rad, brake_max))
            drive_cap = 0.0
            u[_pl.U_TCMD_L] = 0.0
            u[_pl.U_TCMD_R] = 0.0
            u[_pl.U_THRUST_CMD] = 0.0
            u[_pl.U_EXT] = 0.0
    u[_pl.U_BRAKE_L] = 0.5 * brake
    u[_pl.U_BRAKE_R] = 0.5 * brake
    cs[CS_BRAKE] = brake
    u_travel = d * t_cmd
    cs[CS_SAT] = 0.0 if holding else min(max(u_travel, -brake_cap), drive_cap) - u_travel
    # ---------------- 4b. lateral control
    yaw_des = _interp_seg(ps, pyaw, s_now, seg)
    kb = _interp_seg(ps, pkb, s_now, seg)
    pxs = px[seg] + (px[seg + 1] - px[seg]) * (s_now - ps[seg]) / (ps[seg + 1] - ps[seg])
    pys = py[seg] + (py[seg + 1] - py[seg]) * (s_now - ps[seg]) / (ps[seg + 1] - ps[seg])
    de_lat, e_lat, de_psi, e_psi, sig = _ct.lateral_errors(
        xm, ym, psi, vx, vy, r, pxs, pys, yaw_des, kb * vx, cs[CS_SIGMA]
    )
    cs[CS_E_LAT] = e_lat
    cs[CS_E_PSI] = e_psi
    _ct.lateral_gain(grid, gains, vx, kvec)
    # the linear law (6.23) holds for small errors; large ones (after a disturbance) are
    # clipped so that the steering does not lock and circle: the lateral-error clip is scaled
    # so that, far from the path, the law balances at the intercept heading
    # APPROACH_HEADING_RAD (d e_lat/dt = v_x e_psi on a straight approach)
    k_head = abs(kvec[3] + kvec[0] * vx)
    lat_clip = LAT_CLIP_M
    if abs(kvec[1]) > 1e-9:
        lat_clip = min(LAT_CLIP_M, APPROACH_HEADING_RAD * k_head / abs(kvec[1]))
    c_elat = min(max(e_lat, -lat_clip), lat_clip)
    c_epsi = min(max(e_psi, -PSI_CLIP_RAD), PSI_CLIP_RAD)
    c_delat = min(max(de_lat, -LAT_RATE_CLIP_MPS), LAT_RATE_CLIP_MPS)
    c_depsi = min(max(de_psi, -PSI_RATE_CLIP_RADPS), PSI_RATE_CLIP_RADPS)
    d_fb = -(
        kvec[0] * c_delat + kvec[1] * c_elat + kvec[2] * c_depsi + kvec[3] * c_epsi + kvec[4] * sig
    )
    if ref_mode == REF_PROFILE:
        jn = _ct.interp_index(fs, s_now, int(cs[CS_HINT_NOW]))
        cs[CS_HINT_NOW] = jn
        d_ff = _interp_seg(fs, fd, s_now, jn)
    else:
        d_ff = math.atan(CP[CP_WHEELBASE] * kb)
    lim_d = CP[CP_STEER_LIM]
    delta = d_ff + d_fb
    # nose-wheel position and rate limits
    d_prev = cs[CS_STEER]
    d_lo = max(-lim_d, d_prev - STEER_RATE_RADPS * dt)
    d_hi = min(lim_d, d_prev + STEER_RATE_RADPS * dt)
    sat_d = delta > d_hi or delta < d_lo
    delta = min(max(delta, d_lo), d_hi)
    # anti-windup: the integrator runs only in the linear range (steering free, error not
    # clipped) and its contribution stays within SIGMA_STEER_MAX_RAD
    if (
        abs(vx) > CP[CP_V_FREEZE]
        and not sat_d
        and not holding
        and abs(e_lat) < lat_clip
        and not recovering
    ):
        sig_new = sig + c_elat * dt
        if abs(kvec[4]) > 1e-9:
            sig_max = SIGMA_STEER_MAX_RAD / abs(kvec[4])
            sig_new = min(max(sig_new, -sig_max), sig_max)
        cs[CS_SIGMA] = sig_new
    cs[CS_STEER] = delta
    u[_pl.U_STEER] = delta
    # ---------------- plant flags
    u[_pl.U_STANDING] = cs[CS_STANDING]
    u[_pl.U_ETS_ON] = 1.0 if prop == _op.PROP_ETS else 0.0
    u[_pl.U_APU_ON] = os[_op.OS_APU_ON]
    u[_pl.U_STARTS] = _op.bleed_starts(os, en, ap)
    for j in range(_pl.N_ENG_MAX):
        u[_pl.U_ENG_MODE + j] = os[_op.OS_ENG_MODE + j]
        u[_pl.U_ENG_TIME + j] = os[_op.OS_ENG_TIME + j]


@kernel
def post_step(x, cs, P, dt):
    """Discrete updates after a step: the standing-time counter of the breakaway model (3.9)."""
    ro = P[_pl.OFF_DYN + _dy.OFF_ROLL : _pl.OFF_DYN + _dy.OFF_ROLL + _ro.RO_N]
    cs[CS_STANDING] = _ro.standing_time_update(cs[CS_STANDING], x[_dy.VX], dt, ro)


@kernel
def write_log(row, t, x, cs, os, u, y, en):
    """Fill one row of the time series (``LOG_CHANNELS``)."""
    row[0] = t
    row[1] = cs[CS_S]
    row[2] = x[_dy.X_M]
    row[3] = x[_dy.Y_M]
    row[4] = x[_dy.PSI]
    row[5] = x[_dy.VX]
    row[6] = x[_dy.VY]
    row[7] = x[_dy.R]
    row[8] = cs[CS_S_DES]
    row[9] = cs[CS_V_CMD]
    row[10] = cs[CS_E_LONG]
    row[11] = cs[CS_E_LAT]
    row[12] = y[_pl.Y_TORQUE_L]
    row[13] = y[_pl.Y_TORQUE_R]
    row[14] = cs[CS_BRAKE]
    row[15] = y[_pl.Y_THRUST]
    row[16] = u[_pl.U_STEER]
    row[17] = y[_pl.Y_IQ_L]
    row[18] = y[_pl.Y_IQ_R]
    row[19] = x[_pl.X_COIL_L]
    row[20] = x[_pl.X_STATOR_L]
    row[21] = x[_pl.X_COIL_R]
    row[22] = x[_pl.X_STATOR_R]
    row[23] = y[_pl.Y_P_SUPPLY]
    row[24] = y[_pl.Y_P_APU]
    row[25] = y[_pl.Y_FF_APU]
    row[26] = y[_pl.Y_FF_ENG]
    row[27] = x[_pl.X_FUEL_APU]
    row[28] = x[_pl.X_FUEL_ENG]
    row[29] = os[_op.OS_PROP]
    row[30] = os[_op.OS_APU_ON]
    n = 0
    for k in range(int(en[_en.EN_COUNT])):
        if int(os[_op.OS_ENG_MODE + k]) == _en.ENGINE_RUNNING:
            n += 1
    row[31] = n
    row[32] = u[_pl.U_EXT]
    # course: direction of the velocity of the centre of gravity (body yaw when standing)
    vx = x[_dy.VX]
    vy = x[_dy.VY]
    row[33] = x[_dy.PSI] + (math.atan2(vy, vx) if vx * vx + vy * vy > 1e-6 else 0.0)


@kernel
def init_controller(cs, x, ps, px, py):
    """Initial controller state: projection of the start position, nothing held."""
    cs[:] = 0.0
    seg, s0, _ = _ct.project_on_path(px, py, ps, x[_dy.X_M], x[_dy.Y_M], 0, -1.0, 20.0)
    cs[CS_SEG] = seg
    cs[CS_S] = s0
    cs[CS_S_DES] = s0
    cs[CS_HOLD_T0] = -1.0
    cs[CS_CREEP_UNTIL] = -1.0
    cs[CS_DIR] = 1.0
    cs[CS_T_DONE] = -1.0


@kernel
def run_one(
    x,
    P,
    CP,
    OPS,
    OPT,
    ps,
    px,
    py,
    pyaw,
    pkb,
    psr,
    fs,
    fv,
    ftl,
    ftr,
    fd,
    ftt,
    tt,
    ts,
    tv,
    ta,
    st_s,
    st_d,
    mt_s,
    mt_t,
    cusps,
    cusp_flag,
    grid,
    gains,
    log,
    events,
    x_final,
    summary,
):
    """Simulate one movement from state ``x`` (modified) until arrival or ``t_max``.

    Writes the time series into ``log`` (rows every ``OPT_LOG_EVERY`` steps), events into
    ``events``, the final plant state into ``x_final`` and the ``SM_*`` summary.

    With ``OPT_STICTION`` set, a control step at which the aircraft stands and static friction
    holds the applied forces (:func:`.plant.holds_still`) is a step of the stuck state: the
    body velocities are set to exactly zero (:func:`.plant.stick`) and only the slow states
    are integrated, in one RK4 step (:func:`.plant.rk4_step_stuck`); the next step whose
    forces exceed the hold is integrated in full again, from rest.
    """
    dt = OPT[OPT_DT]
    t_max = OPT[OPT_T_MAX]
    every = int(OPT[OPT_LOG_EVERY])
    stiction = OPT[OPT_STICTION] > 0.5
    en = P[_pl.OFF_EN : _pl.OFF_EN + _en.EN_N]
    cs = np.zeros(CS_N)
    os = np.zeros(_op.OS_N)
    u = np.zeros(_pl.N_U)
    y = np.zeros(_pl.N_Y)
    y2 = np.zeros(_pl.N_Y)
    aux = np.zeros(_dy.N_AUX)
    aux2 = np.zeros(_dy.N_AUX)
    udyn = np.zeros(_dy.N_INPUTS)
    k1 = np.zeros(_pl.N_X)
    k2 = np.zeros(_pl.N_X)
    k3 = np.zeros(_pl.N_X)
    k4 = np.zeros(_pl.N_X)
    xt = np.zeros(_pl.N_X)
    xt0 = np.zeros(_pl.N_X)
    kvec = np.zeros(5)
    init_controller(cs, x, ps, px, py)
    has_rev = False
    for i in range(psr.size):
        if psr[i] > 0.5:
            has_rev = True
    _op.init_state(os, OPS, en, has_rev)
    # torque limits at the start speed
    _pl.plant_rhs(x, u, P, k1, aux, y, udyn)
    n_log = 0
    max_elat = 0.0
    max_elong = 0.0
    coil_l = x[_pl.X_COIL_L]
    coil_r = x[_pl.X_COIL_R]
    status = STATUS_TIMEOUT
    n_stuck = 0
    n_steps = int(math.ceil(t_max / dt))
    t = 0.0
    for step in range(n_steps + 1):
        t = step * dt
        step_logic(
            t, x, cs, os, events, u, y, P, CP, OPS, ps, px, py, pyaw, pkb, psr, fs, fv, ftl,
            ftr, fd, ftt, tt, ts, tv, ta, st_s, st_d, mt_s, mt_t, cusps, cusp_flag, grid, gains,
            kvec,
        )  # fmt: skip
        if abs(cs[CS_E_LAT]) > max_elat:
            max_elat = abs(cs[CS_E_LAT])
        if abs(cs[CS_E_LONG]) > max_elong:
            max_elong = abs(cs[CS_E_LONG])
        done = cs[CS_DONE] > 0.5
        xt0[:] = x
        if done or step == n_steps:
            _pl.plant_rhs(x, u, P, k1, aux, y, udyn)
            if n_log < log.shape[0]:
                write_log(log[n_log], t, x, cs, os, u, y, en)
                n_log += 1
            if done:
                status = STATUS_OK
            break
        if stiction and _pl.holds_still(x, u, P):
            # stuck: the body stands still, the slow states run on
            if x[_dy.VX] != 0.0 or x[_dy.VY] != 0.0 or x[_dy.R] != 0.0:
                _pl.stick(x, u, P)
                xt0[:] = x
            _pl.rk4_step_stuck(x, u, P, dt, k1, k2, k3, k4, xt, y, y2)
            n_stuck += 1
            if step % every == 0 and n_log < log.shape[0]:
                write_log(log[n_log], t, xt0, cs, os, u, y, en)
                n_log += 1
        else:
            n_sub = _pl.substeps(x, u, P, dt)
            h = dt / n_sub
            _pl.rk4_step(x, u, P, h, k1, k2, k3, k4, xt, aux, y, aux2, y2, udyn)
            # y now holds the outputs at the step start; the log row is the state at t
            if step % every == 0 and n_log < log.shape[0]:
                write_log(log[n_log], t, xt0, cs, os, u, y, en)
                n_log += 1
            for _ in range(n_sub - 1):
                _pl.rk4_step(x, u, P, h, k1, k2, k3, k4, xt, aux2, y2, aux2, y2, udyn)
        post_step(x, cs, P, dt)
        if x[_pl.X_COIL_L] > coil_l:
            coil_l = x[_pl.X_COIL_L]
        if x[_pl.X_COIL_R] > coil_r:
            coil_r = x[_pl.X_COIL_R]
        if not (math.isfinite(x[_dy.VX]) and math.isfinite(x[_dy.X_M])):
            status = STATUS_DIVERGED
            break
    if status == STATUS_TIMEOUT:
        _op.log_event(os, events, t, _op.EV_TIMEOUT, cs[CS_S])
    x_final[:] = x
    summary[SM_STATUS] = status
    summary[SM_T_END] = t
    summary[SM_MAX_ELAT] = max_elat
    summary[SM_MAX_ELONG] = max_elong
    summary[SM_COIL_MAX_L] = coil_l
    summary[SM_COIL_MAX_R] = coil_r
    summary[SM_N_LOG] = n_log
    summary[SM_T_STUCK] = n_stuck * dt


def _run_batch_py(
    X0,
    PP,
    CPP,
    OPSS,
    OPTS,
    path_off,
    ps,
    px,
    py,
    pyaw,
    pkb,
    psr,
    prof_off,
    fs,
    fv,
    ftl,
    ftr,
    fd,
    ftt,
    tr_off,
    tt,
    ts,
    tv,
    ta,
    st_off,
    st_s,
    st_d,
    mt_off,
    mt_s,
    mt_t,
    cu_off,
    cusps,
    cusp_flag,
    grid,
    gains,
    log_off,
    logs,
    events,
    x_final,
    summaries,
):
    """Run many movements in parallel (``prange``); every input is a flat array with offsets.

    Movement ``m`` uses rows ``X0[m]``, ``PP[m]``, ``CPP[m]``, ``OPSS[m]``, ``OPTS[m]`` and the
    slices ``[off[m], off[m + 1])`` of the path, profile, trace, stop, minimum-time and cusp
    arrays and the gain table ``gains[m]``; its log is ``logs[log_off[m]:log_off[m + 1]]``,
    events ``events[m]``.
    """
    n = X0.shape[0]
    for m in prange(n):
        a, b = path_off[m], path_off[m + 1]
        c, e = prof_off[m], prof_off[m + 1]
        g, h = tr_off[m], tr_off[m + 1]
        i, j = st_off[m], st_off[m + 1]
        k, q = mt_off[m], mt_off[m + 1]
        v, w = cu_off[m], cu_off[m + 1]
        log_m = np.zeros((log_off[m + 1] - log_off[m], logs.shape[1]))
        ev_m = np.zeros((events.shape[1], events.shape[2]))
        xf_m = np.zeros(x_final.shape[1])
        sm_m = np.zeros(summaries.shape[1])
        # private copies: array views share their parent's reference count, which the
        # threads would otherwise update concurrently on every call
        x = X0[m].copy()
        run_one(
            x, PP[m].copy(), CPP[m].copy(), OPSS[m].copy(), OPTS[m].copy(), ps[a:b].copy(),
            px[a:b].copy(), py[a:b].copy(), pyaw[a:b].copy(), pkb[a:b].copy(), psr[a:b].copy(),
            fs[c:e].copy(), fv[c:e].copy(), ftl[c:e].copy(), ftr[c:e].copy(), fd[c:e].copy(),
            ftt[c:e].copy(), tt[g:h].copy(), ts[g:h].copy(), tv[g:h].copy(), ta[g:h].copy(),
            st_s[i:j].copy(), st_d[i:j].copy(), mt_s[k:q].copy(), mt_t[k:q].copy(),
            cusps[v:w].copy(), cusp_flag[v:w].copy(), grid.copy(), gains[m].copy(), log_m, ev_m,
            xf_m, sm_m,
        )  # fmt: skip
        logs[log_off[m] : log_off[m + 1]] = log_m
        events[m] = ev_m
        x_final[m] = xf_m
        summaries[m] = sm_m


#: the batch loop, parallel over movements (``prange``) and serial
run_batch = kernel(parallel=True)(_run_batch_py)
run_batch_serial = kernel(_run_batch_py)


# --------------------------------------------------------------------------------------------
# Python API
# --------------------------------------------------------------------------------------------


def _args_one(pr):
    """Positional arguments of :func:`run_one` for a prepared movement (log buffers included)."""
    log = np.zeros((pr.n_log, N_LOG))
    events = np.zeros((_op.N_EVENTS_MAX, 3))
    x_final = np.zeros(_pl.N_X)
    summary = np.zeros(SM_N)
    inputs = (
        pr.P,
        pr.CP,
        pr.OPS,
        pr.OPT,
        *pr.path_arrays,
        *pr.prof_arrays,
        *pr.trace_arrays,
        *pr.stop_arrays,
        *pr.mt_arrays,
        pr.cusps,
        pr.cusp_flag,
        pr.grid,
        pr.gains,
    )
    # numba compiles one loop per argument type, and a read-only array is a type of its own:
    # a day's ETS profile (carried onto the path from the grid it was solved on) came with
    # read-only torques, a conventional run's stand-in profile with writable ones: two
    # compilations of the same loop, the second about 15 CPU-s. All inputs go in writable.
    inputs = tuple(a if a.flags.writeable else a.copy() for a in inputs)
    return (pr.x0.copy(), *inputs, log, events, x_final, summary), (log, events, x_final, summary)


def simulate(movement, *, raise_on_failure: bool = True):
    """Simulate one movement with the compiled fixed-step loop.

    Parameters
    ----------
    movement : etaxi_cosim.onboard.inputs.Movement
    raise_on_failure : bool
        Raise :class:`~etaxi_cosim.errors.SimulationError` when the aircraft does not arrive
        (time limit) or the integration diverges; otherwise return the result with its status.

    Returns
    -------
    etaxi_cosim.onboard.result.OnboardResult
    """
    import time

    from .inputs import prepare
    from .summary import build_result

    pr = prepare(movement)
    args, (log, events, x_final, summary) = _args_one(pr)
    with first_dispatch("run_one"):  # compiled once on the machine, not in every worker
        t0 = time.perf_counter()
        run_one(*args)
        wall = time.perf_counter() - t0
    return build_result(pr, log, events, x_final, summary, wall, raise_on_failure)


def simulate_batch(movements, *, parallel: bool = True):
    """Simulate many movements at once (flat arrays, ``numba.prange``).

    A movement whose input is bad, or that fails to arrive, does not stop the batch: its entry
    in the returned list is the :class:`~etaxi_cosim.errors.EtaxiError` that describes it.

    Returns
    -------
    list of OnboardResult or EtaxiError, in the order of ``movements``
    """
    import time

    from ..errors import EtaxiError
    from .inputs import prepare
    from .summary import build_result

    out: list = [None] * len(movements)
    prepared = []
    for i, m in enumerate(movements):
        try:
            prepared.append((i, prepare(m)))
        except EtaxiError as exc:
            out[i] = exc
    if not prepared:
        return out
    prs = [p for _, p in prepared]

    def cat(getter, k):
        parts = [np.asarray(getter(p)[k], dtype=float) for p in prs]
        off = np.zeros(len(parts) + 1, dtype=np.int64)
        off[1:] = np.cumsum([a.size for a in parts])
        return off, np.concatenate(parts)

    def group(getter, n):
        offs = None
        arrs = []
        for k in range(n):
            off, a = cat(getter, k)
            offs = off
            arrs.append(a)
        return offs, arrs

    path_off, path_a = group(lambda p: p.path_arrays, 6)
    prof_off, prof_a = group(lambda p: p.prof_arrays, 6)
    tr_off, tr_a = group(lambda p: p.trace_arrays, 4)
    st_off, st_a = group(lambda p: p.stop_arrays, 2)
    mt_off, mt_a = group(lambda p: p.mt_arrays, 2)
    cu_off, cu_a = group(lambda p: (p.cusps, p.cusp_flag), 2)
    grids = {p.grid.tobytes() for p in prs}
    if len(grids) != 1:
        raise ValueError("all movements of a batch must share the lateral speed grid")
    gains = np.stack([p.gains for p in prs])
    log_off = np.zeros(len(prs) + 1, dtype=np.int64)
    log_off[1:] = np.cumsum([p.n_log for p in prs])
    logs = np.zeros((int(log_off[-1]), N_LOG))
    events = np.zeros((len(prs), _op.N_EVENTS_MAX, 3))
    x_final = np.zeros((len(prs), _pl.N_X))
    summaries = np.zeros((len(prs), SM_N))
    name = "run_batch" if parallel else "run_batch_serial"
    with first_dispatch(name):  # compiled once on the machine, not in every worker
        fn = run_batch if parallel else run_batch_serial
        t0 = time.perf_counter()
        fn(
            np.stack([p.x0 for p in prs]),
            np.stack([p.P for p in prs]),
            np.stack([p.CP for p in prs]),
            np.stack([p.OPS for p in prs]),
            np.stack([p.OPT for p in prs]),
            path_off,
            *path_a,
            prof_off,
            *prof_a,
            tr_off,
            *tr_a,
            st_off,
            *st_a,
            mt_off,
            *mt_a,
            cu_off,
            *cu_a,
            prs[0].grid,
            gains,
            log_off,
            logs,
            events,
            x_final,
            summaries,
        )
        wall = (time.perf_counter() - t0) / len(prs)
    for j, (i, p) in enumerate(prepared):
        log = logs[log_off[j] : log_off[j + 1]]
        try:
            out[i] = build_result(p, log, events[j], x_final[j], summaries[j], wall, True)
        except EtaxiError as exc:
            out[i] = exc
    return out
