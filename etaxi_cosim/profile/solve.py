"""Public entry point of the profile layer: :func:`optimise` a path into a :class:`~.result.Profile`.

Backends are a name -> function table (:data:`BACKENDS`); each takes a
:class:`~.problem.ProblemData` and a minimum-time method name and returns a
:class:`~.problem.SolveOutcome`. ``"cvxpy"`` is the readable reference model (:mod:`.model`,
:mod:`.mintime`); a faster backend registers itself with :func:`register_backend`.

Failures are never passed off as results: a non-optimal solver status raises
:class:`~etaxi_cosim.errors.SolverError` (inaccurate, iteration limit, not converged) or
:class:`~etaxi_cosim.errors.InfeasibleError` (named waypoint/constraint where known); both carry a
``status`` attribute (:class:`~.problem.Status`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

import numpy as np

from ..errors import InputError, UnknownNameError
from ..path import Path
from .problem import (
    ProblemData,
    SolveOutcome,
    Status,
    build_problem,
    cost_terms,
    heat_integrals,
)
from .result import Profile
from .vehicle import Vehicle, load_vehicle

Backend = Callable[[ProblemData, str], SolveOutcome]


def _cvxpy_backend(data: ProblemData, min_time_method: str) -> SolveOutcome:
    from .mintime import solve_cvxpy

    return solve_cvxpy(data, min_time_method)


#: backend name -> function(problem data, min-time method) -> SolveOutcome
BACKENDS: dict[str, Backend] = {"cvxpy": _cvxpy_backend}
#: backends that register themselves when their module is imported (imported on first use)
OPTIONAL_BACKENDS: dict[str, str] = {"fast": "etaxi_cosim.profile.mintime_fast"}
#: min-time method names
MIN_TIME_METHODS = ("exact", "thesis")
#: cost names -> epsilon of (5.36)
COSTS = {"fuel": 0.0, "time": 1.0}


def register_backend(name: str, function: Backend) -> None:
    """Add (or replace) a backend under ``name``."""
    BACKENDS[name] = function


def get_backend(name: str) -> Backend:
    """The backend called ``name``, importing a self-registering module if needed."""
    if name not in BACKENDS and name in OPTIONAL_BACKENDS:
        import importlib

        importlib.import_module(OPTIONAL_BACKENDS[name])
    if name not in BACKENDS:
        known = sorted(set(BACKENDS) | set(OPTIONAL_BACKENDS))
        raise UnknownNameError(
            f"unknown backend {name!r}; known: {', '.join(known)}", field="backend"
        )
    return BACKENDS[name]


def epsilon_of(cost: str | float) -> float:
    """epsilon of (5.36) for ``"fuel"`` (0), ``"time"`` (1) or a number in [0, 1]."""
    if isinstance(cost, str):
        if cost in COSTS:
            return COSTS[cost]
        raise InputError(f"unknown cost {cost!r}; expected fuel, time or a number", field="cost")
    eps = float(cost)
    if not (math.isfinite(eps) and 0.0 <= eps <= 1.0):
        raise InputError(f"epsilon must be in [0, 1], got {cost}", field="epsilon")
    return eps


def optimise(
    path: Path,
    vehicle: Vehicle | None = None,
    *,
    cost: str | float = "fuel",
    heat_limit: float | None = None,
    formulation: str = "sideslip",
    min_time_method: str = "exact",
    backend: str = "cvxpy",
    min_time_tol_s: float | None = None,
) -> Profile:
    """Energetically optimal way of following ``path`` (thesis chapter 5).

    Parameters
    ----------
    path : Path
        Route with speed limits, stops and minimum passing times.
    vehicle : Vehicle, optional
        Default: :func:`~.vehicle.load_vehicle` (A320 of Table 5.2 with the Table 4.1 motor).
    cost : "fuel", "time" or float
        ``"fuel"`` (epsilon = 0), ``"time"`` (epsilon = 1) or epsilon in [0, 1] (eq. 5.36).
    heat_limit : float, optional
        E_h,max per motor [s] (eq. 5.32 as defined in :mod:`.problem`); None = no limit.
    formulation : {"sideslip", "thesis"}
        Main-gear lateral forces free within saturation (default) or fixed by the path (5.3.3).
    min_time_method : {"exact", "thesis"}
        How minimum passing times are met (:mod:`.mintime`).
    backend : str
        Name in :data:`BACKENDS`.
    min_time_tol_s : float, optional
        How late a binding minimum time may be passed when the exact method stops [s]
        (default: the method's 0.1 s). Minimum times from a SUMO run are known to its step
        only: meeting them to a tenth of a second costs solves and buys nothing.

    Returns
    -------
    Profile

    Raises
    ------
    InputError, UnknownNameError
        Bad settings or names.
    InfeasibleError, SolverError
        No admissible profile, or the solver did not return an optimal, accurate solution.
    """
    t0 = time.perf_counter()
    solve_backend = get_backend(backend)
    if min_time_method not in MIN_TIME_METHODS:
        raise InputError(
            f"unknown minimum-time method {min_time_method!r}; expected exact or thesis",
            field="min_time_method",
        )
    if min_time_tol_s is not None and not (math.isfinite(min_time_tol_s) and min_time_tol_s > 0):
        raise InputError(
            f"minimum-time tolerance must be a positive number of seconds, got {min_time_tol_s!r}",
            field="min_time_tol_s",
        )
    veh = vehicle if vehicle is not None else load_vehicle()
    data = build_problem(
        path, veh, epsilon=epsilon_of(cost), heat_limit=heat_limit, formulation=formulation
    )
    if min_time_tol_s is not None:
        data = dataclasses.replace(data, min_time_tol_s=float(min_time_tol_s))
    outcome = solve_backend(data, min_time_method)
    return make_profile(path, data, outcome, wall_time_s=time.perf_counter() - t0)


def make_profile(
    path: Path, data: ProblemData, outcome: SolveOutcome, *, wall_time_s: float
) -> Profile:
    """Assemble the :class:`Profile` of a solved problem (exports of section 5.6.4)."""
    sol = outcome.solution
    veh = data.vehicle
    n = data.n_nodes
    b = sol.b
    v = np.sqrt(np.maximum(b, 0.0))
    terms = cost_terms(data, sol)
    t_nodes = data.passing_times_s(b)

    def nodes(seg: np.ndarray) -> np.ndarray:
        return np.concatenate([seg, seg[-1:]])

    kappa = data.kappa_1pm
    # sideslip implied by the main-gear force: mean slip alpha_m = F_m / (2 c_r);
    # (5.5) with v_y = v tan(beta): tan(-alpha_m) = tan(beta) - b_r kappa
    if data.formulation == "sideslip":
        alpha_m = sol.main_force_n / (2.0 * veh.main_cornering_stiffness_npr)
        tan_beta = veh.main_gear_behind_cg_m * kappa - np.tan(alpha_m)
    else:
        tan_beta = np.zeros_like(kappa)
    # steering from the inverse nose tyre model: delta = alpha_f + arctan(tan beta + b_f kappa)
    alpha_f = sol.nose_force_n / veh.nose_cornering_stiffness_npr
    steer = alpha_f + np.arctan(tan_beta + veh.nose_gear_ahead_cg_m * kappa)
    sign = np.where(path.reverse, -1.0, 1.0)
    # a segment is driven backwards if either end node is a pushback node (the cusp node itself
    # is flagged forward)
    seg_sign = nodes(np.where(path.reverse[:-1] | path.reverse[1:], -1.0, 1.0))
    passing = t_nodes[data.min_time_nodes] if data.min_time_nodes.size else np.zeros(0)
    arrays = {
        "s_m": path.s_m,
        "t_s": t_nodes,
        "v_mps": sign * v,
        "torque_left_nm": seg_sign * nodes(sol.torque_left_nm),
        "torque_right_nm": seg_sign * nodes(sol.torque_right_nm),
        "steer_rad": nodes(steer),
        "course_rad": path.heading_rad,
        "yaw_rad": path.body_yaw_rad,
        "x_m": path.x_m,
        "y_m": path.y_m,
        "curvature_1pm": path.curvature_1pm,
        "nose_force_n": nodes(sol.nose_force_n),
        "main_force_n": nodes(sol.main_force_n),
        "sideslip_rad": nodes(np.arctan(tan_beta)),
        "stop": path.stop_flags,
        "reverse": path.reverse,
        "speed_limit_mps": path.speed_limit_mps,
    }
    assert all(np.size(a) == n for a in arrays.values())
    pw = data.power
    return Profile(
        travel_time_s=terms["travel_time_s"],
        fuel_kg=terms["fuel_kg"],
        fuel_idle_kg=terms["fuel_idle_kg"],
        fuel_power_kg=terms["fuel_power_kg"],
        drive_energy_j=terms["drive_energy_j"],
        heat_integral=heat_integrals(data, sol),
        heat_limit=data.heat_limit,
        passing_times_s=tuple(float(x) for x in passing),
        min_times_s=tuple(float(x) for x in data.min_time_s),
        min_time_positions_m=tuple(float(data.s_m[j]) for j in data.min_time_nodes),
        passing_time_errors_s=tuple(float(x) for x in passing - data.min_time_s),
        min_time_method=outcome.min_time_method if data.min_time_nodes.size else "none",
        min_time_parameters_s=outcome.min_time_parameters,
        min_time_history_s=outcome.history,
        solves=outcome.solves,
        solver_time_s=outcome.solver_time_s,
        build_time_s=outcome.build_time_s,
        compile_time_s=outcome.compile_time_s,
        wall_time_s=wall_time_s,
        iterations=outcome.iterations,
        status=Status.OPTIMAL.value,
        formulation=data.formulation,
        backend=outcome.backend,
        epsilon=data.epsilon,
        cost_terms=terms,
        vehicle=veh.name,
        route=path.source,
        stops=path.stops,
        power_limit={
            "k_p": pw.k_p,
            "b_p": pw.b_p,
            "v_lo_mps": pw.v_lo_mps,
            "v_hi_mps": pw.v_hi_mps,
            "max_power_excess": pw.max_power_excess,
            "max_power_shortfall": pw.max_power_shortfall,
        },
        nose_force_max_n=data.nose_force_max_n,
        notes=data.notes,
        arrays=arrays,
    )
