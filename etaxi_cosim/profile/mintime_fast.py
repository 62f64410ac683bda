"""Minimum passing times in at most a few fast solves, and the ``"fast"`` backend.

The passing time of node j, ``t_j(b) = sum_{k<j} t_k(b) + stops``, with the exact segment time
(5.41) ``t_k = 2 ds_k / (sqrt b_k + sqrt b_{k+1})``, is convex in b, so ``t_j(b) >= t_min,j`` is
reverse-convex. Written in the slowness ``sigma = 1 / sqrt(b)``, the segment time is
``ds_k * H(sigma_k, sigma_{k+1})`` with H the harmonic mean -- CONCAVE -- so "time at least" is a
convex constraint in slowness. The fast model (:mod:`.fast`) uses exactly that: its segment-time
variable ``tau_k >= 2 ds_k / (v_k + v_{k+1})`` (v <= sqrt b) is the harmonic mean of the node
slownesses bounded from below, ``tau_k / ds_k >= H(1/v_k, 1/v_{k+1})``, a second-order cone, and the
minimum times are linear rows on the cumulative sums of tau. That is a RELAXATION:

* it is exact wherever ``tau_k`` is tight (``tau_k = t_k(b)``), because then the row bounds the
  true passing time; tau is costly (idle fuel, time), so it is tight unless raising it is the
  cheapest way to "buy" passing time -- typically at segments next to near-zero speeds (the start,
  stops), where b is pinned and the bound cannot be met by real slowing;
* its optimum is a lower bound of the true optimum (every truly feasible profile is feasible for
  it with tau = t(b)).

:func:`solve_exact_fast` solves the relaxation; if some passing time is short because of slack
segments, it replaces tau_k of just those segments by the tangent of t_k(b) at the current
solution (a conservative restriction: the true time is above its tangent), re-solves by a data
update (same sparsity, no re-assembly) and re-linearises until every minimum time is met within
:data:`TOLERANCE_S` and the objective has settled. The first solve's objective bounds the true
optimum from below, so the final gap to it bounds the distance to the converged optimum.
"""

from __future__ import annotations

import dataclasses
import inspect
import time
from dataclasses import dataclass

import numpy as np

from ..errors import SolverError
from .fast import FastModel, FastSolveStats
from .problem import ProblemData, Solution, SolveOutcome, Status

#: a minimum time counts as met when passed no later than this after it (binding rows) [s]
TOLERANCE_S = 0.1
#: a passing time counts as not early when at most this before the minimum time [s]
EARLY_TOLERANCE_S = 1e-3
#: relative objective change below which the sequence has converged
COST_RTOL = 1e-3
#: tau_k counts as slack above the true segment time by more than this [s] (+ relative 1e-5)
SLACK_S = 1e-4
#: floor of b where segment times are linearised [m^2/s^2]: the quasi-zero stop speed squared
#: (section 5.6.1). Any point gives a valid (conservative) tangent of the convex segment time;
#: a lower floor only makes the slopes near stops huge and the solve ill-conditioned.
B_FLOOR = 0.01
#: most solves of one sequence before reporting "not converged"
MAX_SOLVES = 8


@dataclass(frozen=True)
class MinTimeReport:
    """Diagnostics of one :func:`solve_exact_fast` sequence.

    Attributes
    ----------
    solves : int
    lower_bound : float
        Objective of the relaxation (first solve): no admissible profile is cheaper.
    objective : float
        Objective of the returned (admissible) profile.
    gap : float
        ``(objective - lower_bound) / |objective|``: the returned cost is within this fraction
        of the true optimum.
    errors_s : tuple of float
        Final passing-time errors t_j - t_min,j [s].
    linearised_segments : int
        Segments whose time entered through its tangent in the last solve.
    """

    solves: int
    lower_bound: float
    objective: float
    gap: float
    errors_s: tuple[float, ...]
    linearised_segments: int


class _Sequence:
    """Bookkeeping of one fast solve sequence (mirrors :mod:`.mintime`)."""

    def __init__(self, model: FastModel, method: str) -> None:
        self.model = model
        self.method = method
        self.solves = 0
        self.solver_s = 0.0
        self.compile_s = 0.0
        self.build_s = 0.0
        self.iterations = 0
        self.history: list[tuple[float, ...]] = []

    def add(self, sol: Solution, st: FastSolveStats) -> Solution:
        self.solves += 1
        self.solver_s += st.solver_s
        self.compile_s += st.compile_s
        self.build_s += st.build_s
        self.iterations += st.iterations
        data = self.model.data
        if data.min_time_nodes.size:
            self.history.append(tuple(float(e) for e in _errors(data, sol.b)))
        return sol

    def solve(self) -> Solution:
        if self.solves >= MAX_SOLVES:
            err = SolverError(
                f"minimum-time sequence (fast, {self.method}) did not converge in {self.solves} "
                f"solves; last passing-time errors {self.history[-1] if self.history else ()} s"
            )
            err.status = Status.NOT_CONVERGED
            raise err
        return self.add(*self.model.solve())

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
            backend="fast",
        )


def _binding(model: FastModel, data: ProblemData, b: np.ndarray) -> np.ndarray:
    """Which minimum-time rows hold with equality in the last solve.

    The model's own passing time -- the tangent of each linearised segment's time at the new b,
    tau for the others, plus earlier stops -- equals the minimum time on a binding row (the chain
    variables themselves are not unique, so they cannot tell).
    """
    nch = model.asm.chain_rows.size
    tau = model.epigraph_segment_times_s()[:nch]
    mask = model.linearised
    pt = model.tangent_point
    if mask.any() and pt is not None:
        r0, r1 = np.sqrt(pt[:nch]), np.sqrt(pt[1 : nch + 1])
        ds = data.ds_m[:nch]
        t0 = 2 * ds / (r0 + r1)
        g0 = -ds / ((r0 + r1) ** 2 * r0)
        g1 = -ds / ((r0 + r1) ** 2 * r1)
        tangent = t0 + g0 * (b[:nch] - pt[:nch]) + g1 * (b[1 : nch + 1] - pt[1 : nch + 1])
        seg = np.where(mask, tangent, tau)
    else:
        seg = tau
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    nodes = data.min_time_nodes
    model_t = (
        np.where(nodes <= nch, cum[np.minimum(nodes, nch)], np.inf) + data.stop_offset_s[nodes]
    )
    return model_t <= data.min_time_s + 1e-3


def _realised_guess(data: ProblemData, b: np.ndarray) -> np.ndarray:
    """A linearisation point near the admissible optimum, from the relaxation's ``b``.

    The relaxation meets early minimum times with "fake" time (tau above the true segment time).
    Realise it: on the stretch before each early node (from the previous minimum-time node),
    scale the speeds by ``alpha = t / (t + deficit)`` (segment times scale with 1/speed), so the
    passing time there equals the minimum time. Only the point of the tangent moves; the tangent
    rows keep every iterate admissible.
    """
    guess = np.asarray(b, dtype=float).copy()
    free = data.b_lower < data.b_upper
    start = 0
    for node, t_min in zip(data.min_time_nodes, data.min_time_s, strict=True):
        node = int(node)
        if node <= start:
            continue
        passing = data.passing_times_s(guess)[node]
        deficit = t_min - passing
        if deficit > 0:
            seg_t = data.segment_times_s(guess)[start:node].sum()
            alpha = seg_t / (seg_t + deficit)
            idx = np.arange(start + 1, node + 1)
            idx = idx[free[idx]]
            guess[idx] = np.maximum(guess[idx] * alpha**2, data.b_lower[idx])
        start = node
    return guess


def _errors(data: ProblemData, b: np.ndarray) -> np.ndarray:
    return data.passing_times_s(b)[data.min_time_nodes] - data.min_time_s


def solve_exact_fast(data: ProblemData) -> tuple[SolveOutcome, MinTimeReport]:
    """Minimum passing times met within :data:`TOLERANCE_S` (or the problem's
    ``min_time_tol_s``) by relaxation + selective tangents.

    Returns
    -------
    outcome : SolveOutcome
        The admissible profile (every minimum time met, see module notes).
    report : MinTimeReport

    Raises
    ------
    InfeasibleError, SolverError
        As :meth:`FastModel.solve`; ``SolverError`` with status ``NOT_CONVERGED`` after
        :data:`MAX_SOLVES` solves.
    """
    tol_s = TOLERANCE_S if data.min_time_tol_s is None else data.min_time_tol_s
    model = FastModel(data, min_time_mode="relaxed")
    run = _Sequence(model, "exact")
    sol = run.solve()
    lower_bound = sol.objective
    nch = model.asm.chain_rows.size
    mask = np.zeros(nch, dtype=bool)
    prev_obj = None
    while data.min_time_nodes.size and nch:
        err = _errors(data, sol.b)
        met = np.all(err >= -EARLY_TOLERANCE_S)
        if not mask.any():
            if met:
                break  # the relaxation is tight where it matters: exact optimum in one solve
            # fake time: tau above the true segment time somewhere in a section that passes
            # early. The relaxation is degenerate there (only the sum of the slack is fixed),
            # so every segment up to the last early node enters through its tangent.
            last_early = int(data.min_time_nodes[err < -EARLY_TOLERANCE_S].max())
            mask[: min(last_early, nch)] = True
        else:
            binding = _binding(model, data, sol.b)
            tight = np.all((err <= tol_s) | ~binding)
            settled = prev_obj is not None and abs(sol.objective - prev_obj) <= COST_RTOL * abs(
                sol.objective
            )
            if met and tight and (settled or np.all(err <= tol_s)):
                break
            early = err < -EARLY_TOLERANCE_S
            if early.any():
                mask[: min(int(data.min_time_nodes[early].max()), nch)] = True
        point = sol.b if run.solves > 1 else _realised_guess(data, sol.b)
        model.set_tangents(mask, np.maximum(point, B_FLOOR))
        prev_obj = sol.objective
        sol = run.solve()
    err = _errors(data, sol.b)
    gap = (sol.objective - lower_bound) / max(abs(sol.objective), 1e-12)
    report = MinTimeReport(
        solves=run.solves,
        lower_bound=float(lower_bound),
        objective=float(sol.objective),
        gap=float(gap),
        errors_s=tuple(float(e) for e in err),
        linearised_segments=int(mask.sum()),
    )
    return run.outcome(sol), report


def solve_thesis_fast(data: ProblemData) -> SolveOutcome:
    """The thesis surrogate search (5.43, Figure 5.11) of :mod:`.mintime` on the fast model.

    Uses :func:`.mintime.solve_thesis` with a :class:`FastModel` in ``"thesis"`` mode when that
    function accepts a ``model`` argument; otherwise runs it on its cvxpy model.
    """
    from . import mintime

    if "model" in inspect.signature(mintime.solve_thesis).parameters:
        outcome = mintime.solve_thesis(data, model=FastModel(data, min_time_mode="thesis"))
        return dataclasses.replace(outcome, backend="fast")
    return mintime.solve_thesis(data)


def solve_once_fast(data: ProblemData) -> SolveOutcome:
    """One fast solve without minimum times: the exact LP when it applies, else the cone program."""
    from .timeopt import solve_time_optimal_lp  # numba: imported only where needed

    t0 = time.perf_counter()
    lp = solve_time_optimal_lp(data)
    if lp is not None:
        from .model import check_solution

        sol, st = lp
        check_solution(data, sol)
        st = dataclasses.replace(st, wall_s=time.perf_counter() - t0)
        model = None
    else:
        model = FastModel(data, min_time_mode="none")
        sol, st = model.solve()
    return SolveOutcome(
        solution=sol,
        solves=1,
        solver_time_s=st.solver_s,
        build_time_s=st.build_s,
        compile_time_s=st.compile_s,
        iterations=st.iterations,
        min_time_method="none",
        backend="fast",
    )


def fast_backend(data: ProblemData, min_time_method: str = "exact") -> SolveOutcome:
    """The ``"fast"`` backend of :func:`~.solve.optimise` (same contract as ``"cvxpy"``)."""
    if data.min_time_nodes.size == 0:
        return solve_once_fast(data)
    if min_time_method == "exact":
        return solve_exact_fast(data)[0]
    return solve_thesis_fast(data)


def register() -> None:
    """Register :func:`fast_backend` as ``"fast"`` in :data:`~.solve.BACKENDS`."""
    from .solve import register_backend

    register_backend("fast", fast_backend)


register()
