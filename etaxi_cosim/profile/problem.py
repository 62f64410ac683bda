"""Problem data of the discrete path-following problem (thesis eq. 5.37): the shared definition.

Every backend (the readable cvxpy model in :mod:`.model`, a fast direct assembly) builds the SAME
problem from a :class:`ProblemData`, returns a :class:`Solution`, and :func:`constraint_residuals`
checks any solution against it. This module is pure numpy: no solver.

Discretisation (section 5.4.1, made consistent)
-----------------------------------------------
Nodes ``k = 0..N`` at path positions ``s_k`` carry ``b_k = v_k^2`` (eq. 5.18). Segment ``k``
(from node ``k`` to ``k+1``, length ``ds_k``) carries the controls ``T_l,k``, ``T_r,k`` (motor
torques), ``F_yf,k`` (nose-gear lateral force) and ``F_m,k`` (sum of the main-gear lateral forces
F_yl + F_yr), constant over the segment. ``b`` is linear in ``s`` on a segment, i.e. the
acceleration ``a_k = (b_{k+1} - b_k) / (2 ds_k)`` (eq. 5.19, forward difference of 5.37) is
constant, and the segment time is exactly

    t_k = 2 ds_k / (sqrt(b_k) + sqrt(b_{k+1}))                    (eq. 5.41)

This ONE time measure is used for the time cost (5.39), the idle fuel (5.40), the heating integral
(5.32) and the passing times (5.41). The thesis's trapezoid (5.39) overstates the time of a segment
next to a near-zero speed (by a factor ~5 for 0.1 -> 1 m/s), so a minimum-time iteration mixing the
two measures could "buy" passing time by crawling through the first metres; with one measure it
cannot. The thesis's sums (5.37) and (5.40) also lack the step ``ds``; here every sum over the path
is weighted by its segment length (or time), so results do not depend on the discretisation step.

Equations of motion per segment (5.20 with 5.25-5.27, beta = 0, v_x = sqrt(b), yaw rate = kappa v),
with ``b_bar = (b_k + b_{k+1})/2`` and curvature ``kappa`` and ``kappa'`` of the segment
(mean curvature = heading change / length, and the slope of the node curvatures; exact for the
piecewise-linear clothoid curvature)::

    longitudinal  m a                          = (T_l + T_r) / R_R - F_res
    lateral       m kappa b_bar                = F_yf + F_m
    yaw           J_z (kappa' b_bar + kappa a) = b_f F_yf + a_r (T_r - T_l) / R_R - b_r F_m

written as ``eom_b0[e,k] b_k + eom_b1[e,k] b_{k+1} + eom_u[e] @ (T_l, T_r, F_yf, F_m)_k =
eom_rhs[e,k]`` for e = 0 (longitudinal), 1 (lateral), 2 (yaw). The F_cf sin(delta) term of (5.1)
is neglected as in (5.25).

Sign conventions: x forward, y left, yaw and curvature positive to the left; torques positive
driving forward; lateral forces positive to the left; steering angle positive to the left.

Main-gear lateral forces: the two formulations
----------------------------------------------
* ``"thesis"`` (section 5.3.3): with beta = 0 the main-gear slip angles are fixed by the path.
  Eq. (5.5) gives ``alpha_l = arctan(b_r kappa / (1 - a_r kappa))`` and
  ``alpha_r = arctan(b_r kappa / (1 + a_r kappa))``: the main-gear axle, behind the centre of
  gravity, slides outward and its tyres push INTO the turn. Eqs. (5.23)/(5.24) drop the leading
  minus of (5.5) and would make the tyres push out of the turn -- unphysical (a rear axle sliding
  outward is pushed inward) and, for Table 5.1, infeasible in every corner (the nose gear would
  need tens of kN). The sign of (5.5) is used: ``F_m = c_r (alpha_l + alpha_r) ~ 2 c_r b_r kappa``
  (each tyre saturated at F_yi,max, eq. 5.4) -- whatever the speed. The lateral balance then
  admits only speeds near ``sqrt(2 c_r b_r / m)`` (about 6.8 m/s for Table 5.2) in a curve, the
  nose-gear force window allowing a band around it: a lower speed limit or a stop in a curve is
  infeasible (checked before solving, naming the waypoint).
* ``"sideslip"`` (default): the aircraft takes up the small sideslip that supplies whatever
  main-gear force is needed, so ``F_m`` is a decision variable bounded by the tyre saturation
  ``|F_m| <= 2 F_yi,max``. The implied sideslip (``tan beta = b_r kappa - tan(F_m / (2 c_r))``) is
  reported and used for the steering angle; its effect on the force directions (cos beta ~ 1) is
  neglected. Slow tight turns and stops anywhere are feasible.

Other constraints (eq. 5.37): ``|T_i,k| <= T_max``; the affine power limit (5.30)
``|T_i,k| <= T_max - k_P (b_j - b_P)`` at both ends j = k, k+1 of the segment (b is linear, so it
then holds along the segment), with (b_P, k_P) fitted by :func:`fit_power_limit`; ``|F_yf,k| <=
F_yf,max``; ``0 <= b_k <= v_lim,k^2``, ``b_0 = b_N = (0.1 m/s)^2`` (section 5.4.2); the heating
integral (5.32) per motor ``H_i = sum_k (T_i,k / T_ref)^2 t_k <= E_h,max`` [s] (the time integral of
the squared per-unit torque; T_ref is the "torque scaling" the thesis leaves open).

Costs: ``C_T = sum_k t_k + sum(stops)`` [s] (5.39), ``C_F = c_0 C_T + c_1 / R_R sum_k ds_k
(T_l,k^+ + T_r,k^+)`` [kg] (5.40: driving power times time = driving force times distance; braking
energy is lost), objective ``epsilon C_T + (1 - epsilon) C_F`` (5.36).

Minimum passing times (5.41): the passing time of node j is ``sum_{k<j} t_k`` plus the stops at
nodes before j (a stop at j itself is not counted: the passing time is the arrival there).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from ..errors import InfeasibleError, InputError
from ..path import STOP_SPEED_MPS, Path
from .vehicle import Vehicle

#: names of the formulations of the main-gear lateral forces
FORMULATIONS = ("thesis", "sideslip")
#: index of the control columns in ``eom_u``
CONTROLS = ("torque_left_nm", "torque_right_nm", "nose_force_n", "main_force_n")
#: names of the three equations of motion
EQUATIONS = ("longitudinal", "lateral", "yaw")


class Status(StrEnum):
    """Outcome of a solve (toppra-style return code). Only OPTIMAL results are returned;
    the others are raised as :class:`~etaxi_cosim.errors.SolverError` /
    :class:`~etaxi_cosim.errors.InfeasibleError` carrying the status."""

    OPTIMAL = "optimal"
    INFEASIBLE = "infeasible"
    INACCURATE = "inaccurate"
    SOLVER_ERROR = "solver_error"
    NOT_CONVERGED = "not_converged"


@dataclass(frozen=True)
class PowerLimitFit:
    """Affine approximation (eq. 5.30) of the motor power hyperbola (5.29).

    ``limit(b) = T_max - k_P (b - b_P) = offset_nm - k_P b`` [N m].

    Attributes
    ----------
    torque_max_nm : float
        T_max [N m].
    k_p : float
        Slope k_P [N m / (m^2/s^2)].
    b_p : float
        b_P [m^2/s^2]: where the line reaches T_max.
    v_lo_mps, v_hi_mps : float
        Speed range of the fit [m/s] (rated speed to the route's highest speed limit).
    max_power_excess : float
        Largest relative excess of ``limit(b) sqrt(b) / R_R`` over P_max in the fitted range
        (the line overshoots the hyperbola in the middle of the range).
    max_power_shortfall : float
        Largest relative shortfall in the range.
    """

    torque_max_nm: float
    k_p: float
    b_p: float
    v_lo_mps: float
    v_hi_mps: float
    max_power_excess: float
    max_power_shortfall: float

    @property
    def offset_nm(self) -> float:
        """``T_max + k_P b_P`` [N m]."""
        return self.torque_max_nm + self.k_p * self.b_p

    def limit_nm(self, b):
        """Torque limit of the power constraint at squared speed ``b`` [N m]."""
        return self.offset_nm - self.k_p * np.asarray(b, dtype=float)


def fit_power_limit(vehicle: Vehicle, v_max_mps: float, n: int = 200) -> PowerLimitFit:
    """Fit (b_P, k_P) of eq. (5.30) to the power hyperbola over the route's speeds.

    The torque limit ``P_max R_R / sqrt(b)`` (5.29) is fitted with a line in ``b`` minimising the
    largest relative torque error (a Chebyshev fit, solved as a small LP) over speeds sampled
    uniformly from the rated speed (where the hyperbola meets T_max) to ``v_max_mps``; the line
    overshoots the hyperbola in the middle of the range and undershoots at both ends by the same
    relative amount. Below the rated speed T_max binds anyway. If the route never exceeds the rated
    speed the power limit cannot bind: ``k_P = 0`` and the line equals T_max.

    Parameters
    ----------
    vehicle : Vehicle
    v_max_mps : float
        Highest speed the route allows [m/s].
    n : int
        Number of sample speeds.

    >>> from etaxi_cosim.profile.vehicle import load_vehicle
    >>> fit = fit_power_limit(load_vehicle(), 15.0)
    >>> round(fit.v_lo_mps, 2), fit.k_p > 0
    (4.73, True)
    """
    tmax = vehicle.motor_torque_max_nm
    v_lo = vehicle.rated_speed_mps
    if v_max_mps <= v_lo * 1.001:
        return PowerLimitFit(tmax, 0.0, 0.0, v_lo, v_max_mps, 0.0, 0.0)
    v = np.linspace(v_lo, v_max_mps, n)
    b = v**2
    target = vehicle.motor_power_max_w * vehicle.wheel_radius_m / v
    # Chebyshev fit of the relative error: min e s.t. |c - k b_i - f_i| <= e f_i  (an LP)
    from scipy.optimize import linprog

    a_ub = np.block(
        [
            [np.ones((n, 1)), -b[:, None], -target[:, None]],
            [-np.ones((n, 1)), b[:, None], -target[:, None]],
        ]
    )
    b_ub = np.concatenate([target, -target])
    lp = linprog([0.0, 0.0, 1.0], A_ub=a_ub, b_ub=b_ub, bounds=[(None, None), (0, None), (0, None)])
    if lp.status != 0:  # pragma: no cover - a 3-variable LP
        raise InfeasibleError(f"power-limit fit failed: {lp.message}")
    intercept, k_p = float(lp.x[0]), float(lp.x[1])
    b_p = (intercept - tmax) / k_p
    line = intercept - k_p * b
    ratio = line / target
    return PowerLimitFit(
        tmax,
        k_p,
        b_p,
        v_lo,
        float(v_max_mps),
        float(max(0.0, ratio.max() - 1.0)),
        float(max(0.0, 1.0 - ratio.min())),
    )


def main_gear_force_thesis(vehicle: Vehicle, kappa_1pm) -> np.ndarray:
    """Main-gear lateral force F_yl + F_yr fixed by the path with beta = 0 [N] (section 5.3.3).

    Slip angles of eq. (5.5) with v_y = 0, yaw rate = kappa v (the sign of 5.5, see module notes),
    linear tyre saturated at F_yi,max (eq. 5.4).

    >>> from etaxi_cosim.profile.vehicle import load_vehicle
    >>> v = load_vehicle()
    >>> f = main_gear_force_thesis(v, [0.01])[0]
    >>> round(float(f / (2 * v.main_cornering_stiffness_npr * v.main_gear_behind_cg_m * 0.01)), 2)
    1.0
    """
    k = np.asarray(kappa_1pm, dtype=float)
    a, br, cr = (
        vehicle.half_track_m,
        vehicle.main_gear_behind_cg_m,
        vehicle.main_cornering_stiffness_npr,
    )
    fmax = vehicle.main_force_max_n
    alpha_l = np.arctan2(br * k, 1.0 - a * k)
    alpha_r = np.arctan2(br * k, 1.0 + a * k)
    return np.clip(cr * alpha_l, -fmax, fmax) + np.clip(cr * alpha_r, -fmax, fmax)


@dataclass(frozen=True, eq=False)
class ProblemData:
    """Coefficient arrays of the discrete problem (5.37) for one path, vehicle and setting.

    Node arrays have ``n_nodes = N + 1`` values, segment arrays ``N``. See the module docstring
    for the equations; every backend must implement exactly these.

    Attributes
    ----------
    path : Path
        The forward-driven equivalent path (pushback legs mirrored, section 5.6.1).
    vehicle : Vehicle
    formulation : str
        ``"thesis"`` or ``"sideslip"``.
    epsilon : float
        Weight of C_T in ``epsilon C_T + (1 - epsilon) C_F`` (5.36): 1 = time, 0 = fuel.
    heat_limit : float or None
        E_h,max per motor [s of per-unit torque squared]; None = no limit.
    s_m, ds_m : ndarray [m]
        Node positions and segment lengths.
    b_lower, b_upper : ndarray [m^2/s^2]
        Bounds of b per node (speed limits; start/end fixed at (0.1 m/s)^2).
    kappa_1pm, dkappa_1pm2 : ndarray
        Segment curvature (mid-point) [1/m] and its slope [1/m^2] (forward-equivalent signs).
    eom_b0, eom_b1 : ndarray (3, N)
        Coefficients of b_k and b_{k+1} in the three equations of motion.
    eom_u : ndarray (3, 4)
        Coefficients of (T_l, T_r, F_yf, F_m) in the equations of motion.
    eom_rhs : ndarray (3, N)
        Right-hand sides.
    torque_max_nm : float
        T_max [N m].
    power : PowerLimitFit
    nose_force_max_n : float
        F_yf,max [N].
    main_force_lower, main_force_upper : ndarray (N) [N]
        Bounds of F_m (equal in the thesis formulation: the force is fixed).
    heat_torque_reference_nm : float
        T_ref of the heating integral [N m].
    idle_fuel_kgps, fuel_per_power_kgpj, wheel_radius_m : float
        c_0 [kg/s], c_1 [kg/J], R_R [m].
    stop_offset_s : ndarray (N+1) [s]
        Stop time planned at nodes before node j (added to passing times).
    stop_time_s : float
        All planned stop time [s].
    min_time_nodes : ndarray of int, min_time_s : ndarray [s]
        Minimum passing times (5.41) at nodes, in route order.
    min_time_tol_s : float or None
        How late a binding minimum time may be passed for the minimum-time sequences to stop
        [s] (never early); None: each method's own default (0.1 s). Minimum times known only
        to a coarser precision (a SUMO step) need not be met finer than that.
    """

    path: Path
    vehicle: Vehicle
    formulation: str
    epsilon: float
    heat_limit: float | None
    s_m: np.ndarray
    ds_m: np.ndarray
    b_lower: np.ndarray
    b_upper: np.ndarray
    kappa_1pm: np.ndarray
    dkappa_1pm2: np.ndarray
    eom_b0: np.ndarray
    eom_b1: np.ndarray
    eom_u: np.ndarray
    eom_rhs: np.ndarray
    torque_max_nm: float
    power: PowerLimitFit
    nose_force_max_n: float
    main_force_lower: np.ndarray
    main_force_upper: np.ndarray
    heat_torque_reference_nm: float
    idle_fuel_kgps: float
    fuel_per_power_kgpj: float
    wheel_radius_m: float
    stop_offset_s: np.ndarray
    stop_time_s: float
    min_time_nodes: np.ndarray
    min_time_s: np.ndarray
    notes: tuple[str, ...] = field(default=())
    min_time_tol_s: float | None = None

    @property
    def n_nodes(self) -> int:
        return int(self.s_m.size)

    @property
    def n_segments(self) -> int:
        return int(self.ds_m.size)

    @property
    def fuel_weight(self) -> float:
        """1 - epsilon."""
        return 1.0 - self.epsilon

    def segment_times_s(self, b) -> np.ndarray:
        """Segment times t_k = 2 ds_k / (sqrt(b_k) + sqrt(b_{k+1})) [s] (eq. 5.41)."""
        v = np.sqrt(np.maximum(np.asarray(b, dtype=float), 0.0))
        with np.errstate(divide="ignore"):
            return 2.0 * self.ds_m / (v[:-1] + v[1:])

    def passing_times_s(self, b) -> np.ndarray:
        """Passing time of every node from the route start, including earlier stops [s]."""
        t = np.concatenate([[0.0], np.cumsum(self.segment_times_s(b))])
        return t + self.stop_offset_s

    def with_min_times(self, nodes, times_s) -> ProblemData:
        """The same problem with other minimum passing times (only data changes)."""
        import dataclasses

        return dataclasses.replace(
            self,
            min_time_nodes=np.asarray(nodes, dtype=int),
            min_time_s=np.asarray(times_s, dtype=float),
        )

    def describe_segment(self, k: int) -> str:
        """Where segment ``k`` is, for error messages."""
        return self.path.describe_position(k)


@dataclass(frozen=True, eq=False)
class Solution:
    """Optimal values of the decision variables (one backend's raw answer).

    Attributes
    ----------
    b : ndarray (N+1) [m^2/s^2]
    torque_left_nm, torque_right_nm, nose_force_n, main_force_n : ndarray (N)
        Segment controls [N m], [N].
    objective : float
        Value of the objective of the last solve.
    """

    b: np.ndarray
    torque_left_nm: np.ndarray
    torque_right_nm: np.ndarray
    nose_force_n: np.ndarray
    main_force_n: np.ndarray
    objective: float = math.nan

    def controls(self) -> np.ndarray:
        """(4, N) array of (T_l, T_r, F_yf, F_m)."""
        return np.vstack(
            [self.torque_left_nm, self.torque_right_nm, self.nose_force_n, self.main_force_n]
        )


def build_problem(
    path: Path,
    vehicle: Vehicle,
    *,
    epsilon: float = 0.0,
    heat_limit: float | None = None,
    formulation: str = "sideslip",
) -> ProblemData:
    """Discretise the path-following problem (5.37) for ``path`` and ``vehicle``.

    Parameters
    ----------
    path : Path
        The taxi path; pushback legs are mirrored (:meth:`Path.forward_equivalent`).
    vehicle : Vehicle
    epsilon : float
        Cost weight in [0, 1] (5.36): 1 = time, 0 = fuel.
    heat_limit : float or None
        E_h,max per motor [s]; None = no limit.
    formulation : {"sideslip", "thesis"}
        Treatment of the main-gear lateral forces (module docstring).

    Raises
    ------
    InputError
        Bad setting (epsilon outside [0, 1], unknown formulation, non-positive heat limit).
    InfeasibleError
        A curve that no admissible speed can follow (named by waypoint): tighter than the nose-wheel
        steering or the main-gear track allow at any speed, or -- thesis formulation -- a speed
        limit or stop outside the narrow band of speeds the fixed main-gear forces admit.
    """
    if formulation not in FORMULATIONS:
        raise InputError(
            f"unknown formulation {formulation!r}; expected one of {', '.join(FORMULATIONS)}",
            field="formulation",
        )
    if not (math.isfinite(epsilon) and 0.0 <= epsilon <= 1.0):
        raise InputError(f"epsilon must be in [0, 1], got {epsilon}", field="epsilon")
    if heat_limit is not None and not (heat_limit > 0):
        raise InputError(f"heat limit must be positive, got {heat_limit}", field="heat_limit")
    if heat_limit is not None and math.isinf(heat_limit):
        heat_limit = None
    fwd = path.forward_equivalent()
    veh = vehicle
    s = fwd.s_m
    ds = fwd.ds_m
    kn = fwd.curvature_1pm
    # segment curvature = heading change over the segment / its length: the exact mean curvature,
    # also where the curvature steps (an arc without transition)
    kappa = np.diff(fwd.heading_rad) / ds
    dkappa = np.diff(kn) / ds
    n_seg = ds.size

    b_upper = fwd.speed_limit_mps.astype(float) ** 2
    b_lower = np.zeros_like(b_upper)
    b_end = STOP_SPEED_MPS**2
    # stops (and changes of direction) get the quasi-zero limit of section 5.6.1 even when a
    # caller replaced the path's speed limits
    for s_stop, _ in fwd.stops:
        k = fwd.node_index(s_stop)
        b_upper[k] = min(b_upper[k], b_end)
    b_upper[0] = b_upper[-1] = b_end
    b_lower[0] = b_lower[-1] = b_end

    m, jz = veh.mass_kg, veh.yaw_inertia_kgm2
    rr, ar, br, bf = (
        veh.wheel_radius_m,
        veh.half_track_m,
        veh.main_gear_behind_cg_m,
        veh.nose_gear_ahead_cg_m,
    )
    eom_b0 = np.vstack([-m / (2 * ds), 0.5 * m * kappa, jz * (0.5 * dkappa - kappa / (2 * ds))])
    eom_b1 = np.vstack([m / (2 * ds), 0.5 * m * kappa, jz * (0.5 * dkappa + kappa / (2 * ds))])
    eom_u = np.array(
        [
            [-1.0 / rr, -1.0 / rr, 0.0, 0.0],
            [0.0, 0.0, -1.0, -1.0],
            [ar / rr, -ar / rr, -bf, br],
        ]
    )
    eom_rhs = np.vstack([np.full(n_seg, -veh.rolling_force_n), np.zeros(n_seg), np.zeros(n_seg)])

    notes: list[str] = []
    _check_geometry(fwd, veh, kappa)
    if formulation == "thesis":
        fm = main_gear_force_thesis(veh, kappa)
        f_lo, f_hi = fm.copy(), fm.copy()
        _check_thesis_window(fwd, veh, kappa, fm, b_upper)
    else:
        fmax = 2.0 * veh.main_force_max_n
        f_lo, f_hi = np.full(n_seg, -fmax), np.full(n_seg, fmax)

    v_max = float(np.sqrt(b_upper.max()))
    power = fit_power_limit(veh, v_max)
    if power.limit_nm(b_upper.max()) <= 0:
        raise InfeasibleError(
            f"the affine power limit fitted up to {v_max:.1f} m/s gives no torque at that speed"
        )
    notes.append(
        f"power limit (5.30): k_P = {power.k_p:.2f} N m/(m/s)^2, b_P = {power.b_p:.2f} (m/s)^2 "
        f"fitted over {power.v_lo_mps:.2f}-{power.v_hi_mps:.2f} m/s "
        f"(power within +{100 * power.max_power_excess:.1f}/-{100 * power.max_power_shortfall:.1f} %)"
    )

    stop_offset = np.zeros(s.size)
    for s_stop, dur in fwd.stops:
        k = fwd.node_index(s_stop)
        stop_offset[k + 1 :] += dur
    stop_time = float(sum(d for _, d in fwd.stops))
    mt_nodes = np.array([fwd.node_index(sm) for sm, _ in fwd.min_times], dtype=int)
    mt_s = np.array([t for _, t in fwd.min_times], dtype=float)
    for j, t in zip(mt_nodes, mt_s, strict=True):
        if j == 0 and t > 0:
            raise InputError(
                f"minimum time {t:g} s at the route start cannot be met",
                source=path.source,
                field="min_time_s",
            )

    return ProblemData(
        path=fwd,
        vehicle=veh,
        formulation=formulation,
        epsilon=float(epsilon),
        heat_limit=None if heat_limit is None else float(heat_limit),
        s_m=s,
        ds_m=ds,
        b_lower=b_lower,
        b_upper=b_upper,
        kappa_1pm=kappa,
        dkappa_1pm2=dkappa,
        eom_b0=eom_b0,
        eom_b1=eom_b1,
        eom_u=eom_u,
        eom_rhs=eom_rhs,
        torque_max_nm=veh.motor_torque_max_nm,
        power=power,
        nose_force_max_n=veh.nose_force_max_n,
        main_force_lower=f_lo,
        main_force_upper=f_hi,
        heat_torque_reference_nm=veh.heat_torque_reference_nm,
        idle_fuel_kgps=veh.apu_idle_fuel_flow_kgps,
        fuel_per_power_kgpj=veh.apu_fuel_per_power_kgpj,
        wheel_radius_m=rr,
        stop_offset_s=stop_offset,
        stop_time_s=stop_time,
        min_time_nodes=mt_nodes,
        min_time_s=mt_s,
        notes=tuple(notes),
    )


def _check_geometry(path: Path, veh: Vehicle, kappa: np.ndarray) -> None:
    """Curves no speed can follow: inner main wheel rolling backwards, steering beyond its limit."""
    ak = np.abs(kappa)
    bad = np.flatnonzero(ak * veh.half_track_m >= 1.0)
    if bad.size:
        k = int(bad[0])
        raise InfeasibleError(
            f"{path.source}: curve of radius {1 / ak[k]:.1f} m at {path.describe_position(k + 1)} is "
            f"tighter than the main-gear half track {veh.half_track_m:.2f} m: the inner wheel would "
            "roll backwards at any speed"
        )
    # kinematic steering at zero speed: the nose wheel points at the instantaneous centre on the
    # main-gear axle line (sideslip formulation) -- the least steering any speed needs
    steer = np.arctan(veh.wheelbase_m * ak)
    bad = np.flatnonzero(steer > veh.nose_steer_limit_rad)
    if bad.size:
        k = int(bad[0])
        raise InfeasibleError(
            f"{path.source}: curve of radius {1 / ak[k]:.1f} m at {path.describe_position(k + 1)} needs "
            f"a nose-wheel angle of {math.degrees(steer[k]):.0f} deg at any speed; the limit is "
            f"{math.degrees(veh.nose_steer_limit_rad):.0f} deg"
        )


def _check_thesis_window(
    path: Path, veh: Vehicle, kappa: np.ndarray, fm: np.ndarray, b_upper: np.ndarray
) -> None:
    """Thesis formulation: the lateral balance m kappa b = F_yf + F_m(kappa) with |F_yf| <= max
    admits only a window of b in each curve; check it against the speed limits."""
    fy = veh.nose_force_max_n
    m = veh.mass_kg
    curved = np.abs(kappa) > 1e-9
    with np.errstate(divide="ignore", invalid="ignore"):
        lo = np.where(curved, np.minimum((fm - fy) / (m * kappa), (fm + fy) / (m * kappa)), -np.inf)
        hi = np.where(curved, np.maximum((fm - fy) / (m * kappa), (fm + fy) / (m * kappa)), np.inf)
    # the largest b the torque limit lets the aircraft reach from the speed limits and stops
    # around (forward: accelerating at full torque; backward: braking at full torque)
    f_drive = 2.0 * veh.motor_torque_max_nm / veh.wheel_radius_m
    acc, dec = (f_drive - veh.rolling_force_n) / m, (f_drive + veh.rolling_force_n) / m
    ds = np.diff(path.s_m)
    cap = b_upper.copy()
    for k in range(ds.size):
        cap[k + 1] = min(cap[k + 1], cap[k] + 2.0 * ds[k] * acc)
    for k in range(ds.size - 1, -1, -1):
        cap[k] = min(cap[k], cap[k + 1] + 2.0 * ds[k] * dec)
    seg_cap = 0.5 * (cap[:-1] + cap[1:])
    bad = np.flatnonzero((lo > seg_cap + 1e-9) | (hi < 0))
    if bad.size:
        k = int(bad[0])
        vlo = math.sqrt(max(lo[k], 0.0))
        vhi = math.sqrt(max(hi[k], 0.0))
        raise InfeasibleError(
            f"{path.source}: thesis formulation (beta = 0, main-gear forces fixed by the path): the "
            f"curve of radius {1 / abs(kappa[k]):.1f} m at {path.describe_position(k + 1)} admits only "
            f"speeds of {vlo:.1f}-{vhi:.1f} m/s (nose-gear force limit {fy:.0f} N), but the speed "
            f"limit or a stop allows at most {math.sqrt(seg_cap[k]):.1f} m/s there; use the "
            "'sideslip' formulation"
        )


def constraint_residuals(data: ProblemData, sol: Solution) -> dict[str, float]:
    """Largest violation of each constraint group of ``data`` by ``sol`` (0 = satisfied).

    Equations of motion are scaled to [N] (longitudinal, lateral) and [N m] (yaw); bounds in
    their own units; the heat integral in [s]. Used by the tests and after every solve.
    """
    b = sol.b
    u = sol.controls()
    eom = data.eom_b0 * b[:-1] + data.eom_b1 * b[1:] + data.eom_u @ u - data.eom_rhs
    res = {
        "eom_longitudinal_n": float(np.abs(eom[0]).max()),
        "eom_lateral_n": float(np.abs(eom[1]).max()),
        "eom_yaw_nm": float(np.abs(eom[2]).max()),
        "speed_upper": float(np.max(b - data.b_upper)),
        "speed_lower": float(np.max(data.b_lower - b)),
        "torque_nm": float(np.max(np.abs(u[:2]) - data.torque_max_nm)),
    }
    lim = np.minimum(data.power.limit_nm(b[:-1]), data.power.limit_nm(b[1:]))
    res["power_nm"] = float(np.max(np.abs(u[:2]) - lim))
    res["nose_force_n"] = float(np.max(np.abs(u[2]) - data.nose_force_max_n))
    res["main_force_n"] = float(
        max(np.max(u[3] - data.main_force_upper), np.max(data.main_force_lower - u[3]))
    )
    if data.heat_limit is not None:
        h = heat_integrals(data, sol)
        res["heat"] = float(max(h) - data.heat_limit)
    if data.min_time_nodes.size:
        t = data.passing_times_s(b)[data.min_time_nodes]
        res["min_time_s"] = float(np.max(data.min_time_s - t))
    return {k: max(v, 0.0) for k, v in res.items()}


def heat_integrals(data: ProblemData, sol: Solution) -> tuple[float, float]:
    """Heating integrals (5.32) of the left and right motor, sum (T/T_ref)^2 t_k [s]."""
    t = data.segment_times_s(sol.b)
    ref = data.heat_torque_reference_nm
    return (
        float(np.sum((sol.torque_left_nm / ref) ** 2 * t)),
        float(np.sum((sol.torque_right_nm / ref) ** 2 * t)),
    )


def cost_terms(data: ProblemData, sol: Solution) -> dict[str, float]:
    """Cost terms of a solution: travel time, idle/power/total fuel, objective (5.36, 5.39, 5.40)."""
    t = data.segment_times_s(sol.b)
    travel = float(t.sum() + data.stop_time_s)
    drive = np.maximum(sol.torque_left_nm, 0.0) + np.maximum(sol.torque_right_nm, 0.0)
    energy_j = float(np.sum(drive / data.wheel_radius_m * data.ds_m))
    idle = data.idle_fuel_kgps * travel
    power = data.fuel_per_power_kgpj * energy_j
    return {
        "travel_time_s": travel,
        "fuel_idle_kg": idle,
        "fuel_power_kg": power,
        "fuel_kg": idle + power,
        "drive_energy_j": energy_j,
        "objective": data.epsilon * travel + (1 - data.epsilon) * (idle + power),
    }


@dataclass(frozen=True, eq=False)
class SolveOutcome:
    """What a backend returns for one :class:`ProblemData`: the final solution of a solve sequence.

    Attributes
    ----------
    solution : Solution
        The last (accepted) solve's solution.
    solves : int
        Number of solver calls in the sequence.
    solver_time_s : float
        The solver's own time, summed over the solves [s].
    build_time_s, compile_time_s : float
        Model construction and problem compilation/canonicalisation (summed) [s].
    iterations : int
        Solver iterations, summed.
    min_time_method : str
        ``"none"``, ``"exact"`` or ``"thesis"``.
    min_time_parameters : tuple of float
        Thesis method: the final surrogate parameters t* [s] (1 = inactive, section 5.5.2).
    history : tuple of tuple of float
        Passing-time errors t_j - t_min_j [s] after each solve (Figures 5.13/5.16).
    backend : str
    """

    solution: Solution
    solves: int
    solver_time_s: float
    build_time_s: float = 0.0
    compile_time_s: float = 0.0
    iterations: int = 0
    min_time_method: str = "none"
    min_time_parameters: tuple[float, ...] = ()
    history: tuple[tuple[float, ...], ...] = ()
    backend: str = ""
