"""Time-optimal path following with TOPP-RA: an independent reference for the convex optimiser.

TOPP-RA (Pham & Pham, "A new approach to time-optimal path parameterization based on reachability
analysis", IEEE T-RO 2018; the ``toppra`` package) parametrises a fixed path in time under
constraints that are linear in the path acceleration ``u = s''`` and the squared path speed
``x = s'^2`` -- exactly the variables ``a`` and ``b`` of thesis eq. (5.18). Its discretisation
(``x_{k+1} = x_k + 2 Delta s_k u_k``, constraints collocated at node ``k`` with ``(u_k, x_k)``) is
the thesis's discretisation (5.37), and its greedy forward pass returns the pointwise largest
admissible profile, hence the minimum travel time.

This module derives the constraint coefficients itself from the :class:`~etaxi_cosim.path.Path`
(curvature and its derivative) and the :class:`~etaxi_cosim.profile.vehicle.Vehicle`, in the
thesis formulation (main-gear lateral forces fixed by the path, section 5.3.3), without using the
coefficient arrays of :mod:`etaxi_cosim.profile.problem`, so that agreement of the two travel
times checks both. It is a development tool: ``toppra`` is a dev dependency, imported lazily.

Model (thesis eqs. 5.19-5.27 with beta = 0, v_x = s', yaw rate = kappa s')
------------------------------------------------------------------------
* longitudinal (5.1, 5.25): ``T_l + T_r = R_R (m a + F_res)``
* lateral (5.2, 5.26): ``F_yf = m kappa b - F_ym``
* yaw (5.3, 5.27): ``T_r - T_l = R_R / a_r [J_z (kappa' b + kappa a) - b_f F_yf + b_r F_ym]``

with ``F_ym = F_yl + F_yr`` the main-gear lateral forces of eq. (5.4) at the slip angles
``alpha_{l,r} = arctan(b_r kappa / (1 -/+ a_r kappa))`` (eq. 5.5 sign: for a left turn the main
gear slides outwards and its tyres push towards the centre of the turn, F_ym > 0), saturated at
F_yi,max each. Limits: torque (5.10), affine power limit (5.30), nose-gear force, speed limits.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleError, SolverError
from ..path import Path
from .vehicle import Vehicle


@dataclass(frozen=True)
class ToppResult:
    """A TOPP-RA time-optimal profile.

    Attributes
    ----------
    s_m : ndarray [m]
        Path positions (the path's nodes, TOPP-RA grid points).
    v_mps : ndarray [m/s]
        Optimal speed at each node.
    travel_time_s : float
        Travel time [s], sum of the segment times ``2 Delta s / (v_k + v_{k+1})`` (eq. 5.41; exact
        for the piecewise-constant path acceleration of the discretisation).
    wall_time_s : float
        Wall time of constraint set-up plus the TOPP-RA solve [s].
    return_code : str
        ``toppra``'s ``ParameterizationReturnCode`` as text.
    """

    s_m: np.ndarray
    v_mps: np.ndarray
    travel_time_s: float
    wall_time_s: float
    return_code: str


def main_gear_force_n(curvature_1pm: np.ndarray, vehicle: Vehicle) -> np.ndarray:
    """Sum of the main-gear lateral forces fixed by the path, thesis formulation [N].

    Parameters
    ----------
    curvature_1pm : array [1/m]
        Curvature of the (forward-driven) path; positive = left turn.
    vehicle : Vehicle

    Returns
    -------
    ndarray [N]
        ``F_yl + F_yr`` with ``F_yi = sat(c_r alpha_i)`` (eq. 5.4), ``alpha_{l,r} =
        arctan(b_r kappa / (1 -/+ a_r kappa))`` (eqs. 5.5, 5.23, 5.24 with beta = 0).
    """
    k = np.asarray(curvature_1pm, dtype=float)
    br, ar = vehicle.main_gear_behind_cg_m, vehicle.half_track_m
    fmax = vehicle.main_force_max_n
    cr = vehicle.main_cornering_stiffness_npr
    alpha_l = np.arctan(br * k / (1.0 - ar * k))
    alpha_r = np.arctan(br * k / (1.0 + ar * k))
    return np.clip(cr * alpha_l, -fmax, fmax) + np.clip(cr * alpha_r, -fmax, fmax)


def actuator_coefficients(
    path: Path, vehicle: Vehicle, *, discretisation: str = "segment"
) -> dict[str, tuple[np.ndarray, ...]]:
    """Affine maps ``q = A u + B x + C`` of the actuator forces at each TOPP-RA grid point.

    ``u`` = path acceleration a, ``x`` = b at the grid point (TOPP-RA's canonical variables).

    Parameters
    ----------
    path : Path
    vehicle : Vehicle
    discretisation : {"segment", "node"}
        ``"segment"``: controls constant on the segment from node k to k+1, lateral and yaw
        balance on the segment mean ``b_bar = x + ds u`` with the segment's mean curvature
        (heading change / length) and curvature slope -- the discretisation of
        :mod:`.problem`. ``"node"``: everything collocated at node k with ``b_k = x`` and the
        node curvature, as printed in thesis eq. (5.37).

    Returns
    -------
    dict
        ``"torque_left"``, ``"torque_right"`` [N m] and ``"nose_force"`` [N], each a tuple
        ``(A, B, C)`` of arrays with units [N m / (m/s^2)], [N m / (m/s)^2], [N m] (resp. N).
    """
    m, jz = vehicle.mass_kg, vehicle.yaw_inertia_kgm2
    rr, ar = vehicle.wheel_radius_m, vehicle.half_track_m
    bf, br = vehicle.nose_gear_ahead_cg_m, vehicle.main_gear_behind_cg_m
    ds = np.diff(path.s_m)
    if discretisation == "node":
        k = path.forward_curvature_1pm()
        dk = path.forward_dcurvature_1pm2()
        shift = np.zeros_like(k)  # b at the node: x
    elif discretisation == "segment":
        seg_k = np.diff(path.heading_rad) / ds
        seg_dk = np.diff(path.forward_curvature_1pm()) / ds
        k = np.append(seg_k, seg_k[-1])
        dk = np.append(seg_dk, seg_dk[-1])
        shift = np.append(ds, ds[-1])  # segment mean b_bar = x + ds u
    else:
        raise ValueError(f"unknown discretisation {discretisation!r}")
    fym = main_gear_force_n(k, vehicle)
    zero = np.zeros_like(k)
    # b-dependent terms act on b_bar = x + shift u
    lat = m * k
    yaw_b = jz * dk - bf * m * k
    sum_abc = (np.full_like(k, rr * m), zero, np.full_like(k, rr * vehicle.rolling_force_n))
    # T_r - T_l = R/a_r [J_z k' b + J_z k a - b_f (m k b - F_ym) + b_r F_ym]
    diff_abc = (
        rr / ar * (jz * k + yaw_b * shift),
        rr / ar * yaw_b,
        rr / ar * (bf + br) * fym,
    )
    left = tuple(0.5 * (s_ - d) for s_, d in zip(sum_abc, diff_abc, strict=True))
    right = tuple(0.5 * (s_ + d) for s_, d in zip(sum_abc, diff_abc, strict=True))
    nose = (lat * shift, lat, -fym)
    return {"torque_left": left, "torque_right": right, "nose_force": nose, "step_m": (shift,)}


def toppra_time_optimal(
    path: Path,
    vehicle: Vehicle,
    *,
    power_b_p_m2ps2: float,
    power_k_p_nmspm2: float,
    start_speed_mps: float | None = None,
    end_speed_mps: float | None = None,
    discretisation: str = "segment",
) -> ToppResult:
    """Time-optimal speed profile with TOPP-RA under torque, power and nose-force limits.

    Parameters
    ----------
    path : Path
        The taxi path; pushback legs are driven as their forward equivalent (section 5.6.1).
    vehicle : Vehicle
    power_b_p_m2ps2 : float
        b_P of the affine power limit (5.30) [(m/s)^2] -- the same value the convex problem uses.
    power_k_p_nmspm2 : float
        k_P of (5.30) [N m / (m/s)^2].
    start_speed_mps, end_speed_mps : float, optional
        Boundary speeds [m/s]; default: the path's speed limit at the first / last node (the
        quasi-zero 0.1 m/s of section 5.4.2).
    discretisation : {"segment", "node"}
        See :func:`actuator_coefficients`. With ``"segment"`` the power limit also holds at the
        segment's far end, ``b_{k+1} = x + 2 ds u`` (as in :mod:`.problem`).

    Returns
    -------
    ToppResult

    Raises
    ------
    InfeasibleError
        TOPP-RA finds the path not controllable (no admissible profile).
    SolverError
        TOPP-RA fails numerically.

    Notes
    -----
    The constraint vector of the canonical form ``v = a_k u + b_k x + c_k, F v <= g`` is
    ``v = (T_l/T_max, T_r/T_max, F_yf/F_yf,max, b_k, b_{k+1})``; the last two let the power
    limit ``|T_i| <= T_max - k_P (b - b_P)`` be written with a constant ``F``. Speed limits are bounds
    on ``x``. The seidel solver wrapper (exact 2-variable LPs) is used.
    """
    import toppra
    import toppra.algorithm as talgo
    from toppra.constraint import LinearConstraint

    t0 = time.perf_counter()
    coef = actuator_coefficients(path, vehicle, discretisation=discretisation)
    step = coef["step_m"][0]
    tmax = vehicle.motor_torque_max_nm
    fmax = vehicle.nose_force_max_n
    n = path.n_nodes
    # v = (T_l/T_max, T_r/T_max, F_yf/F_yf,max, b at the near end, b at the far end)
    a = np.zeros((n, 5))
    b = np.zeros((n, 5))
    c = np.zeros((n, 5))
    for j, (key, scale) in enumerate(
        (("torque_left", tmax), ("torque_right", tmax), ("nose_force", fmax))
    ):
        a[:, j], b[:, j], c[:, j] = (arr / scale for arr in coef[key])
    b[:, 3] = 1.0
    b[:, 4] = 1.0
    a[:, 4] = 2.0 * step if discretisation == "segment" else 0.0
    kp = power_k_p_nmspm2 / tmax
    cap = 1.0 + kp * power_b_p_m2ps2
    rows = []
    rhs = []
    for j in range(2):  # torque and power limit of each motor, both signs, both ends
        for sign in (1.0, -1.0):
            e = np.zeros(5)
            e[j] = sign
            rows.append(e.copy())
            rhs.append(1.0)
            for end in (3, 4):
                e2 = e.copy()
                e2[end] = kp
                rows.append(e2)
                rhs.append(cap)
    for sign in (1.0, -1.0):
        e = np.zeros(5)
        e[2] = sign
        rows.append(e)
        rhs.append(1.0)
    F = np.array(rows)
    g = np.array(rhs)
    xbound = np.column_stack([np.zeros(n), path.speed_limit_mps**2])

    class _ThesisConstraint(LinearConstraint):
        """Precomputed canonical linear constraint (collocation)."""

        def __init__(self) -> None:
            super().__init__()
            self.identical = True
            self._format_string = "    ETS thesis formulation (torque, power, nose force)\n"

        def compute_constraint_params(self, path_, gridpoints, *args, **kwargs):
            return a, b, c, F, g, None, xbound

    geometric = toppra.SplineInterpolator(
        path.s_m, np.column_stack([path.x_m, path.y_m, path.heading_rad])
    )
    instance = talgo.TOPPRA(
        [_ThesisConstraint()], geometric, gridpoints=np.asarray(path.s_m), solver_wrapper="seidel"
    )
    v0 = float(path.speed_limit_mps[0]) if start_speed_mps is None else start_speed_mps
    v1 = float(path.speed_limit_mps[-1]) if end_speed_mps is None else end_speed_mps
    _, sd, _ = instance.compute_parameterization(v0, v1)
    wall = time.perf_counter() - t0
    code = instance.problem_data.return_code
    if sd is None:
        raise InfeasibleError(f"TOPP-RA: path not controllable ({code})")
    if np.any(~np.isfinite(sd)):
        raise SolverError(f"TOPP-RA failed: {code}")
    v = np.asarray(sd, dtype=float)
    seg = 2.0 * path.ds_m / (v[:-1] + v[1:])
    return ToppResult(
        s_m=np.asarray(path.s_m),
        v_mps=v,
        travel_time_s=float(seg.sum()),
        wall_time_s=wall,
        return_code=str(code),
    )
