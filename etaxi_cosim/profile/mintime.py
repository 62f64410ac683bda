"""Minimum passing times (thesis section 5.5) as sequences of convex problems.

The passing time of waypoint j (eq. 5.41),
``t_j(b) = sum_{k<j} 2 ds_k / (sqrt(b_k) + sqrt(b_{k+1})) + stops before j``, is convex in b
(Remark 1), so ``t_j(b) >= t_min,j`` is reverse-convex and cannot enter a convex problem as is.
Two methods, selectable by name (:data:`METHODS`):

``"exact"``
    Sequential convex restriction. A convex function lies above its tangent, so
    ``t_j(b~) + grad t_j(b~) . (b - b~) >= t_min,j`` implies ``t_j(b) >= t_min,j``: every
    iterate is feasible for the true constraint. Start from the problem without minimum times; while
    some waypoint passes early, re-linearise at the current solution and re-solve. Stop when every
    minimum time is met (error >= 0) and each is either within :data:`EXACT_TOLERANCE_S` (0.1 s)
    or not binding, and the objective changed by less than :data:`COST_RTOL` relative to the
    previous solve. The tangent is taken at ``max(b, B_FLOOR)`` so stop nodes with b -> 0 give
    finite slopes (still a tangent of t_j, so still conservative).
``"thesis"``
    The surrogate (5.43) -- the length-weighted mean of b over section j bounded by
    ``(S_j / t*_j)^2`` -- with the parameter search of section 5.5.2 / Figure 5.11: parameters
    start at 1 s (inactive); sections are tuned backwards from the last; a parameter is moved by the
    passing-time error until the error lies in [0, 1] s; later sections are re-checked after each
    change and a parameter whose section's time did not react is deactivated again.

Both report the number of solves and the passing-time errors after each solve.
"""

from __future__ import annotations

import numpy as np

from ..errors import SolverError
from .model import CvxpyModel
from .problem import ProblemData, Solution, SolveOutcome, Status

METHODS = ("exact", "thesis")
#: exact method: a minimum time counts as met when passed no later than this after it [s]
EXACT_TOLERANCE_S = 0.1
#: exact method: relative objective change below which the sequence has converged
COST_RTOL = 1e-3
#: thesis method: target window of the passing-time error [s] (section 5.5.2)
THESIS_WINDOW_S = (0.0, 1.0)
#: floor of b where the passing time is linearised [m^2/s^2]
B_FLOOR = 1e-4
#: most solves of one sequence before giving up (reported as not converged)
MAX_SOLVES = {"exact": 30, "thesis": 40}
#: thesis method: value of a deactivated parameter t* [s] (section 5.5.2)
INACTIVE_S = 1.0


def passing_time_tangents(data: ProblemData, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Passing times of the minimum-time nodes and their gradient in b.

    Returns
    -------
    times : ndarray (r,) [s]
        ``t_j(b~)`` including earlier stops, at ``b~ = max(b, B_FLOOR)``.
    gradient : ndarray (r, N+1) [s / (m^2/s^2)]
        ``d t_j / d b_i`` at ``b~`` (eq. 5.41 differentiated).
    """
    bt = np.maximum(np.asarray(b, dtype=float), B_FLOOR)
    v = np.sqrt(bt)
    vs = v[:-1] + v[1:]
    seg_t = 2.0 * data.ds_m / vs
    # d t_k / d b_k = d t_k / d b_{k+1} * (v_{k+1}/v_k) ... = -ds_k / (vs_k^2 v_i)
    d_left = -data.ds_m / (vs**2 * v[:-1])
    d_right = -data.ds_m / (vs**2 * v[1:])
    nodes = data.min_time_nodes
    r = nodes.size
    grad = np.zeros((r, data.n_nodes))
    times = np.zeros(r)
    cum = np.concatenate([[0.0], np.cumsum(seg_t)])
    for j, node in enumerate(nodes):
        seg = np.arange(node)
        np.add.at(grad[j], seg, d_left[seg])
        np.add.at(grad[j], seg + 1, d_right[seg])
        times[j] = cum[node] + data.stop_offset_s[node]
    return times, grad


def _errors(data: ProblemData, b: np.ndarray) -> np.ndarray:
    return data.passing_times_s(b)[data.min_time_nodes] - data.min_time_s


class _Run:
    """Bookkeeping of one solve sequence."""

    def __init__(self, model: CvxpyModel, method: str) -> None:
        self.model = model
        self.method = method
        self.solves = 0
        self.solver_s = 0.0
        self.compile_s = 0.0
        self.iterations = 0
        self.history: list[tuple[float, ...]] = []

    def solve(self) -> Solution:
        if self.solves >= MAX_SOLVES.get(self.method, 30):
            err = SolverError(
                f"minimum-time sequence ({self.method}) did not converge in {self.solves} solves; "
                f"last passing-time errors {self.history[-1] if self.history else ()} s"
            )
            err.status = Status.NOT_CONVERGED
            raise err
        sol, st = self.model.solve()
        self.solves += 1
        self.solver_s += st.solver_s
        self.compile_s += st.compile_s
        self.iterations += st.iterations
        if self.model.data.min_time_nodes.size:
            self.history.append(tuple(float(e) for e in _errors(self.model.data, sol.b)))
        return sol

    def outcome(self, sol: Solution, params: tuple[float, ...] = ()) -> SolveOutcome:
        return SolveOutcome(
            solution=sol,
            solves=self.solves,
            solver_time_s=self.solver_s,
            build_time_s=self.model.build_s,
            compile_time_s=self.compile_s,
            iterations=self.iterations,
            min_time_method=self.method,
            min_time_parameters=params,
            history=tuple(self.history),
            backend="cvxpy",
        )


def solve_exact(data: ProblemData) -> SolveOutcome:
    """Minimum times met within 0.1 s by sequential conservative linearisation (module notes)."""
    model = CvxpyModel(data, min_time_mode="exact")
    run = _Run(model, "exact")
    r = data.min_time_nodes.size
    if r == 0:
        return run.outcome(run.solve())
    model.set_linearised_min_times(np.zeros((r, data.n_nodes)), np.zeros(r))
    sol = run.solve()
    err = _errors(data, sol.b)
    if np.all(err >= -1e-6):
        return run.outcome(sol)
    prev_obj = None
    while True:
        times, grad = passing_time_tangents(data, sol.b)
        bt = np.maximum(sol.b, B_FLOOR)
        rhs = data.min_time_s - times + grad @ bt
        model.set_linearised_min_times(grad, rhs)
        sol = run.solve()
        err = _errors(data, sol.b)
        slack = grad @ sol.b - rhs
        binding = slack <= 1e-6 * np.maximum(1.0, np.abs(rhs))
        met = np.all(err >= -1e-3)
        tight = np.all((err <= EXACT_TOLERANCE_S) | ~binding)
        cost_ok = prev_obj is not None and abs(sol.objective - prev_obj) <= COST_RTOL * abs(
            sol.objective
        )
        if met and tight and (cost_ok or np.all(err <= EXACT_TOLERANCE_S)):
            return run.outcome(sol)
        prev_obj = sol.objective


def solve_thesis(data: ProblemData) -> SolveOutcome:
    """Surrogate (5.43) with the parameter search of section 5.5.2 / Figure 5.11."""
    model = CvxpyModel(data, min_time_mode="thesis")
    run = _Run(model, "thesis")
    r = data.min_time_nodes.size
    if r == 0:
        return run.outcome(run.solve())
    lo, hi = THESIS_WINDOW_S
    tstar = np.full(r, INACTIVE_S)
    required = data.min_time_s

    def solve_now() -> np.ndarray:
        model.set_surrogate(tstar)
        nonlocal sol
        sol = run.solve()
        return _errors(data, sol.b)

    def ok(j: int, e: np.ndarray) -> bool:
        if tstar[j] == INACTIVE_S:
            return e[j] >= lo
        return lo <= e[j] <= hi

    def adapt(j: int, e: np.ndarray) -> None:
        if tstar[j] == INACTIVE_S:
            tstar[j] = required[j] - data.stop_offset_s[data.min_time_nodes[j]]
        else:
            tstar[j] = max(tstar[j] - e[j], INACTIVE_S + 1e-3)

    sol: Solution | None = None
    e = solve_now()
    k = r - 1
    while k >= 0:
        while not ok(k, e):
            adapt(k, e)
            e = solve_now()
        restart = False
        for j in range(r - 1, k, -1):
            if ok(j, e):
                continue
            before = e[j]
            adapt(j, e)
            e = solve_now()
            if abs(e[j] - before) < 1e-3:
                tstar[j] = INACTIVE_S
                e = solve_now()
                continue
            restart = True
            break
        if restart:
            continue
        k -= 1
    if not all(ok(j, e) for j in range(r)):  # pragma: no cover - the loop ensures it
        raise SolverError("thesis minimum-time search ended with unmet minimum times")
    return run.outcome(sol, tuple(float(x) for x in tstar))


#: min-time method name -> solve sequence (cvxpy backend)
SEQUENCES = {"exact": solve_exact, "thesis": solve_thesis}


def solve_cvxpy(data: ProblemData, min_time_method: str = "exact") -> SolveOutcome:
    """The cvxpy backend: one solve, or the named minimum-time sequence."""
    return SEQUENCES[min_time_method](data)
