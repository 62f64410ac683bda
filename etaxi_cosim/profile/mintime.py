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


def segment_time_slopes(data: ProblemData, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Derivatives of the segment times (5.41) with respect to b at each segment's ends.

    ``d t_k / d b_k = -ds_k / ((v_k + v_{k+1})^2 v_k)`` and likewise for ``b_{k+1}``, evaluated
    at ``b~ = max(b, B_FLOOR)`` [s / (m^2/s^2)].
    """
    v = np.sqrt(np.maximum(np.asarray(b, dtype=float), B_FLOOR))
    vs = v[:-1] + v[1:]
    return -data.ds_m / (vs**2 * v[:-1]), -data.ds_m / (vs**2 * v[1:])


def passing_time_tangents(data: ProblemData, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Passing times of the minimum-time nodes and their gradient in b (dense, for analysis).

    Returns
    -------
    times : ndarray (r,) [s]
        ``t_j(b~)`` including earlier stops, at ``b~ = max(b, B_FLOOR)``.
    gradient : ndarray (r, N+1) [s / (m^2/s^2)]
        ``d t_j / d b_i`` at ``b~`` (eq. 5.41 differentiated).
    """
    bt = np.maximum(np.asarray(b, dtype=float), B_FLOOR)
    d_left, d_right = segment_time_slopes(data, bt)
    nodes = data.min_time_nodes
    grad = np.zeros((nodes.size, data.n_nodes))
    times = data.passing_times_s(bt)[nodes]
    for j, node in enumerate(nodes):
        seg = np.arange(node)
        np.add.at(grad[j], seg, d_left[seg])
        np.add.at(grad[j], seg + 1, d_right[seg])
    return times, grad


def _errors(data: ProblemData, b: np.ndarray) -> np.ndarray:
    return data.passing_times_s(b)[data.min_time_nodes] - data.min_time_s


class _Run:
    """Bookkeeping of one solve sequence."""

    def __init__(self, model: CvxpyModel, method: str, data: ProblemData | None = None) -> None:
        self.model = model
        self.data = data if data is not None else model.data
        self.method = method
        self.build_s = 0.0
        self._counted: set[int] = set()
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
        if id(self.model) not in self._counted:  # each model's build counts once
            self._counted.add(id(self.model))
            self.build_s += self.model.build_s
        self.solves += 1
        self.solver_s += st.solver_s
        self.compile_s += st.compile_s
        self.iterations += st.iterations
        if self.data.min_time_nodes.size:
            self.history.append(tuple(float(e) for e in _errors(self.data, sol.b)))
        return sol

    def outcome(self, sol: Solution, params: tuple[float, ...] = ()) -> SolveOutcome:
        return SolveOutcome(
            solution=sol,
            solves=self.solves,
            solver_time_s=self.solver_s,
            build_time_s=self.build_s,
            compile_time_s=self.compile_s,
            iterations=self.iterations,
            min_time_method=self.method,
            min_time_parameters=params,
            history=tuple(self.history),
            backend="cvxpy",
        )


def solve_exact(data: ProblemData) -> SolveOutcome:
    """Minimum times met within 0.1 s (or the problem's ``min_time_tol_s``) by sequential
    conservative linearisation (module notes)."""
    tol_s = EXACT_TOLERANCE_S if data.min_time_tol_s is None else data.min_time_tol_s
    model = CvxpyModel(data.with_min_times([], []))
    run = _Run(model, "exact", data)
    sol = run.solve()
    if data.min_time_nodes.size == 0:
        return run.outcome(sol)
    err = _errors(data, sol.b)
    if np.all(err >= -1e-6):
        return run.outcome(sol)
    prev_obj = None
    point = _slowed(data, sol.b)
    while True:
        bt = np.maximum(point, B_FLOOR)
        times, grad = passing_time_tangents(data, bt)
        rhs = data.min_time_s - times + grad @ bt
        run.model = CvxpyModel(
            data, min_time_mode="exact", linearisation=(*segment_time_slopes(data, bt), rhs)
        )
        sol = run.solve()
        err = _errors(data, sol.b)
        slack = grad @ sol.b - rhs
        binding = slack <= 1e-6 * np.maximum(1.0, np.abs(rhs))
        met = np.all(err >= -1e-3)
        tight = np.all((err <= tol_s) | ~binding)
        cost_ok = prev_obj is not None and abs(sol.objective - prev_obj) <= COST_RTOL * abs(
            sol.objective
        )
        if met and tight and (cost_ok or np.all(err <= tol_s)):
            return run.outcome(sol)
        prev_obj = sol.objective
        point = sol.b


def _slowed(data: ProblemData, b: np.ndarray) -> np.ndarray:
    """First linearisation point: ``b`` with the speeds between consecutive minimum-time
    waypoints scaled down uniformly so that each early waypoint would be passed on time.

    Linearising at the unconstrained (fast) profile makes the first tangent very conservative
    and costs solves; this guess lies close to the constrained optimum. It only chooses where the
    tangent is taken, so every iterate stays feasible for the true constraints.
    """
    b = np.asarray(b, dtype=float).copy()
    t = data.passing_times_s(b)
    start_node, start_time = 0, 0.0
    for node, t_min in zip(data.min_time_nodes, data.min_time_s, strict=True):
        travel = t[node] - t[start_node]
        need = max(
            t_min - start_time - (data.stop_offset_s[node] - data.stop_offset_s[start_node]), 0.0
        )
        moving = travel - (data.stop_offset_s[node] - data.stop_offset_s[start_node])
        if need > moving > 0:
            f = moving / need
            b[start_node + 1 : node + 1] *= f * f
        start_node, start_time = int(node), max(float(t_min), start_time + travel)
    return b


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
