"""Exact LP form of the time-optimal profile (epsilon = 1, no heat limit, no minimum times).

With the controls eliminated (:func:`~.fast.control_map`) and, in the ``sideslip``
formulation, the main-gear force projected out per segment (Fourier-Motzkin), every constraint of
problem (5.37) is a row ``c0 b_k + c1 b_{k+1} <= d`` on two neighbouring nodes or a bound on one.
If no row has two positive coefficients, the feasible set is closed under the pointwise maximum:
for two feasible profiles b', b'' and a row whose only positive coefficient is c0,
``c0 max(b'_k, b''_k) + c1 max(b'_{k+1}, b''_{k+1}) <= c0 b'_k + c1 b'_{k+1} <= d`` when b'
attains the maximum at k (c1 <= 0). Being also compact, the set then has a greatest element
b*, and b* minimises EVERY cost that decreases in each b_k -- in particular the travel time
(5.39/5.41) -- while it is the unique maximiser of the linear program ``max sum_k b_k``. So the
second-order-cone problem becomes one LP (no cones), which is what this module solves.

The condition is checked on the actual rows (:func:`lattice_rows`): redundant rows are dropped
first (box test over the bounds of b), and any remaining row with two positive coefficients makes
:func:`solve_time_optimal_lp` return ``None``, so the caller falls back to the conic solve. The
condition typically holds in the ``sideslip`` formulation; in the ``thesis`` formulation the
nose-force window of a curve bounds the segment MEAN ``(b_k + b_{k+1}) / 2`` from above (the
lateral balance uses the segment mean of b, :mod:`.problem`) -- two positive coefficients -- so
curved routes fall back there.

How b* is found: every upper row reads ``b_{k+1} <= a + s b_k`` or ``b_k <= a + s b_{k+1}`` with
``s >= 0``, so repeated forward/backward sweeps ``U <- min(U, a + s U)`` from the speed limits
only lower valid upper bounds of b*; once a sweep changes nothing, U satisfies every row and
hence IS b* (``U >= b*`` and U feasible). Each forward/backward row pair of a segment is first
closed at its fixed point (a curve's steady-state limit, which sweeps would approach only
geometrically); the sweeps then typically stop after two passes (:func:`_propagate`, numba).
If they do not settle within :data:`MAX_SWEEPS`, the LP ``max sum b`` is solved with Clarabel.
This is the greatest-element argument TOPP-RA's greedy pass relies on, without its stage-wise LPs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numba import njit

from .fast import SETTINGS, FastSolveStats, _raise_for_status, box_redundant, control_map
from .problem import ProblemData, Solution

#: a coefficient counts as positive above this (rows are normalised to unit max coefficient)
_POSITIVE_TOL = 1e-9
#: bound propagation: most forward/backward sweep pairs before falling back to the LP
MAX_SWEEPS = 60
#: relative change of an upper bound that still counts as "changed" in the propagation
_SWEEP_RTOL = 1e-13


@njit(cache=True)
def _propagate(upper, a1, s1, a0, s0, max_sweeps, rtol):  # pragma: no cover - numba kernel
    """Greatest fixed point of the upper rows by forward/backward sweeps (in place).

    Rows ``b_{k+1} <= a1[r, k] + s1[r, k] b_k`` (forward, s1 >= 0) and
    ``b_k <= a0[r, k] + s0[r, k] b_{k+1}`` (backward, s0 >= 0); inactive rows have a = +inf.
    Returns the number of sweep pairs to the fixed point, or -1 if not reached.
    """
    n = upper.size
    r1 = a1.shape[0]
    r0 = a0.shape[0]
    for it in range(max_sweeps):
        changed = False
        for k in range(n - 1):
            best = upper[k + 1]
            for r in range(r1):
                v = a1[r, k] + s1[r, k] * upper[k]
                if v < best:
                    best = v
            if best < upper[k + 1] - rtol * (1.0 + abs(upper[k + 1])):
                changed = True
            upper[k + 1] = best
        for k in range(n - 2, -1, -1):
            best = upper[k]
            for r in range(r0):
                v = a0[r, k] + s0[r, k] * upper[k + 1]
                if v < best:
                    best = v
            if best < upper[k] - rtol * (1.0 + abs(upper[k])):
                changed = True
            upper[k] = best
        if not changed:
            return it + 1
    return -1


@dataclass(frozen=True)
class PairRows:
    """Rows ``c0 b_k + c1 b_{k+1} <= d`` per segment k (arrays of shape (R, N))."""

    c0: np.ndarray
    c1: np.ndarray
    d: np.ndarray

    def lines(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Forward (c1 > 0) and backward (c0 > 0) rows as ``y <= a + s x`` (+inf if inactive)."""
        act = np.isfinite(self.d)
        fwd = act & (self.c1 > _POSITIVE_TOL)
        bwd = act & (self.c0 > _POSITIVE_TOL)
        with np.errstate(divide="ignore", invalid="ignore"):
            a1 = np.where(fwd, self.d / np.where(fwd, self.c1, 1.0), np.inf)
            s1 = np.where(fwd, -self.c0 / np.where(fwd, self.c1, 1.0), 0.0)
            a0 = np.where(bwd, self.d / np.where(bwd, self.c0, 1.0), np.inf)
            s0 = np.where(bwd, -self.c1 / np.where(bwd, self.c0, 1.0), 0.0)
        keep1 = np.isfinite(a1).any(axis=1)
        keep0 = np.isfinite(a0).any(axis=1)
        return (
            np.ascontiguousarray(a1[keep1]),
            np.ascontiguousarray(s1[keep1]),
            np.ascontiguousarray(a0[keep0]),
            np.ascontiguousarray(s0[keep0]),
        )


def segment_rows(data: ProblemData):
    """All per-segment rows of (5.37) in (b_k, b_{k+1}, F_m,k), before any elimination.

    Returns
    -------
    c0, c1, cf, d : ndarray (R, N)
        Rows ``c0 b_k + c1 b_{k+1} + cf F_m,k <= d``: torque (5.10) and power (5.30, both ends)
        limits of both motors and both signs, the nose-gear force window, and (sideslip) the
        main-gear force bounds. Rows are scaled to [-]: torques per T_max, forces per limit.
    """
    cmap = control_map(data)
    n = data.n_segments
    tmax = data.torque_max_nm
    fit = data.power
    c0s, c1s, cfs, ds_ = [], [], [], []
    one = np.ones(n)
    zero = np.zeros(n)

    def add(a0, a1, af, d):
        c0s.append(np.broadcast_to(a0, (n,)))
        c1s.append(np.broadcast_to(a1, (n,)))
        cfs.append(np.broadcast_to(af, (n,)))
        ds_.append(np.broadcast_to(d, (n,)))

    for side in (0, 1):
        a0, a1 = cmap.b0[side] / tmax, cmap.b1[side] / tmax
        af, cc = cmap.fm[side] / tmax, cmap.const[side] / tmax
        for sign in (1.0, -1.0):
            add(sign * a0, sign * a1, sign * af, one - sign * cc)
            if fit.k_p > 0:
                kp = fit.k_p / tmax
                off = fit.offset_nm / tmax
                add(sign * a0 + kp, sign * a1, sign * af, off - sign * cc)
                add(sign * a0, sign * a1 + kp, sign * af, off - sign * cc)
    fy = data.nose_force_max_n
    for sign in (1.0, -1.0):
        add(
            sign * cmap.b0[2] / fy,
            sign * cmap.b1[2] / fy,
            sign * cmap.fm[2] / fy,
            one - sign * cmap.const[2] / fy,
        )
    if cmap.main_force_free:
        scale = np.maximum(np.abs(data.main_force_upper), 1.0)
        add(zero, zero, one / scale, data.main_force_upper / scale)
        add(zero, zero, -one / scale, -data.main_force_lower / scale)
    return cmap, np.array(c0s), np.array(c1s), np.array(cfs), np.array(ds_)


def project_main_force(c0, c1, cf, d) -> PairRows:
    """Fourier-Motzkin elimination of F_m,k from the rows of each segment.

    Rows with ``cf = 0`` pass unchanged; every pair of a row with ``cf > 0`` and one with
    ``cf < 0`` gives ``(row_i / cf_i + row_j / |cf_j|)`` without F. Exact projection: (b_k, b_{k+1})
    admits some F_m,k iff all combined rows hold.
    """
    pos = cf > _POSITIVE_TOL
    neg = cf < -_POSITIVE_TOL
    out0, out1, outd = [], [], []
    free = ~(pos | neg)
    # rows whose F coefficient is zero on a segment pass through there (others: inactive +inf)
    out0.append(np.where(free, c0, 0.0))
    out1.append(np.where(free, c1, 0.0))
    outd.append(np.where(free, d, np.inf))
    ip = np.flatnonzero(pos.any(axis=1))
    ineg = np.flatnonzero(neg.any(axis=1))
    for i in ip:
        for j in ineg:
            ok = pos[i] & neg[j]
            wi = np.where(ok, 1.0 / np.where(ok, cf[i], 1.0), 0.0)
            wj = np.where(ok, 1.0 / np.where(ok, -cf[j], 1.0), 0.0)
            out0.append(wi * c0[i] + wj * c0[j])
            out1.append(wi * c1[i] + wj * c1[j])
            outd.append(np.where(ok, wi * d[i] + wj * d[j], np.inf))
    return PairRows(np.vstack(out0), np.vstack(out1), np.vstack(outd))


def _prune_dominated(a: np.ndarray, beta: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rows ``y <= a_i + beta_i x`` (per column = segment) not dominated on ``x in [lo, hi]``.

    Row i is dominated if another row j lies below it at both ends of the interval (lines, so on
    all of it); of equal lines the first is kept. Returns a boolean keep mask of shape (R, N).
    """
    big = 1e300
    keep = np.isfinite(a)
    live = np.flatnonzero(keep.any(axis=1))
    out = np.zeros_like(keep)
    if live.size == 0:
        return out
    a, beta, keep = a[live], beta[live], keep[live]
    at_lo = np.where(keep, a + beta * lo, big)
    at_hi = np.where(keep, a + beta * hi, big)
    tol_lo = 1e-12 * (1 + np.abs(at_lo))
    tol_hi = 1e-12 * (1 + np.abs(at_hi))
    # j (axis 0) dominates i (axis 1)
    le = (at_lo[:, None] <= at_lo[None, :] + tol_lo[None, :]) & (
        at_hi[:, None] <= at_hi[None, :] + tol_hi[None, :]
    )
    strict = (at_lo[:, None] < at_lo[None, :] - tol_lo[None, :]) | (
        at_hi[:, None] < at_hi[None, :] - tol_hi[None, :]
    )
    R = live.size
    first = (np.arange(R)[:, None] < np.arange(R)[None, :])[:, :, None]
    not_self = ~np.eye(R, dtype=bool)[:, :, None]
    dom = keep[:, None, :] & le & (strict | first) & not_self
    out[live] = keep & ~dom.any(axis=0)
    return out


def lattice_rows(
    data: ProblemData, *, prune: bool = True, seg=None
) -> tuple[PairRows, PairRows, bool]:
    """Rows of the time-optimal problem in (b_k, b_{k+1}) and whether they are max-closed.

    Returns
    -------
    upper : PairRows
        Rows with exactly one positive coefficient ("upper" rows: an upper bound on one node
        that increases with the other), pruned: box-redundant rows and rows dominated by another
        row over the box removed (``d`` = +inf). The LP needs only these.
    lower : PairRows
        Rows without a positive coefficient (lower bounds). The greatest element of the upper
        rows satisfies them whenever the full set is non-empty (they increase with b), so they
        are only checked afterwards.
    max_closed : bool
        False iff some non-redundant row has two positive coefficients (module notes).

    ``prune=False`` skips the dominance pruning (not needed by the bound propagation); ``seg``
    passes precomputed :func:`segment_rows`.
    """
    cmap, c0, c1, cf, d = segment_rows(data) if seg is None else seg
    if cmap.main_force_free:
        rows = project_main_force(c0, c1, cf, d)
    else:
        rows = PairRows(c0, c1, d)
    lo, hi = data.b_lower, data.b_upper
    shape = rows.c0.shape
    lo0, hi0 = np.broadcast_to(lo[:-1], shape), np.broadcast_to(hi[:-1], shape)
    lo1, hi1 = np.broadcast_to(lo[1:], shape), np.broadcast_to(hi[1:], shape)
    red = box_redundant([(rows.c0, lo0, hi0), (rows.c1, lo1, hi1)], rows.d)
    active = np.isfinite(rows.d) & ~red
    p0 = rows.c0 > _POSITIVE_TOL
    p1 = rows.c1 > _POSITIVE_TOL
    if bool((p0 & p1 & active).any()):
        return rows, rows, False
    inf = np.inf
    # U1: c1 > 0 >= c0 : b1 <= d/c1 - (c0/c1) b0 ; U0: c0 > 0 >= c1 : b0 <= d/c0 - (c1/c0) b1
    u1 = active & p1
    u0 = active & p0
    with np.errstate(divide="ignore", invalid="ignore"):
        a1 = np.where(u1, rows.d / np.where(u1, rows.c1, 1.0), inf)
        s1 = np.where(u1, -rows.c0 / np.where(u1, rows.c1, 1.0), 0.0)
        a0 = np.where(u0, rows.d / np.where(u0, rows.c0, 1.0), inf)
        s0 = np.where(u0, -rows.c1 / np.where(u0, rows.c0, 1.0), 0.0)
    if prune:
        keep1 = _prune_dominated(a1, s1, lo[:-1], hi[:-1]) & u1
        keep0 = _prune_dominated(a0, s0, lo[1:], hi[1:]) & u0
        keep = keep0 | keep1
    else:
        keep = u0 | u1
    scale = np.maximum(np.maximum(np.abs(rows.c0), np.abs(rows.c1)), 1e-300)
    upper = PairRows(rows.c0 / scale, rows.c1 / scale, np.where(keep, rows.d / scale, inf))
    low = active & ~p0 & ~p1
    lower = PairRows(rows.c0, rows.c1, np.where(low, rows.d, inf))
    return upper, lower, True


def solve_time_optimal_lp(data: ProblemData) -> tuple[Solution, FastSolveStats] | None:
    """The time-optimal profile as the greatest feasible b, or None if not applicable.

    Bound propagation to the greatest element, or the LP if it does not settle (module notes).

    Applicable when ``epsilon == 1``, there is no heat limit and no minimum passing time, and the
    rows are max-closed (:func:`lattice_rows`). Otherwise returns ``None`` (use the conic path).

    Raises
    ------
    InfeasibleError, SolverError
        Clarabel reports the LP infeasible or fails.
    """
    import clarabel

    if data.epsilon != 1.0 or data.heat_limit is not None or data.min_time_nodes.size:
        return None
    t0 = time.perf_counter()
    seg = segment_rows(data)
    rows, lower_rows, closed = lattice_rows(data, prune=False, seg=seg)
    if not closed:
        return None
    n = data.n_nodes
    # exact greatest element by bound propagation (the LP's unique solution) when the sweeps
    # reach their fixed point; else the LP
    upper = data.b_upper.astype(float).copy()
    a1, s1, a0, s0 = rows.lines()
    build = time.perf_counter() - t0
    _close_two_cycles(upper, a1, s1, a0, s0)
    sweeps = _propagate(upper, a1, s1, a0, s0, MAX_SWEEPS, _SWEEP_RTOL)
    if sweeps > 0:
        solve_s = time.perf_counter() - t0 - build
        b = upper
        _check_lower(data, lower_rows, b)
        b = np.maximum(b, data.b_lower)
        sol = _solution_from_b(data, b, seg)
        wall = time.perf_counter() - t0
        return sol, FastSolveStats(
            build_s=build,
            compile_s=max(wall - build - solve_s, 0.0),
            solver_s=solve_s,
            wall_s=wall,
            iterations=sweeps,
            status="Solved (propagation)",
            n_var=n,
            n_rows=int(np.isfinite(rows.d).sum()),
        )
    rows, lower_rows, _ = lattice_rows(data, prune=True, seg=seg)  # fewer LP rows
    act = np.isfinite(rows.d)
    r_idx, k_idx = np.nonzero(act)
    m = r_idx.size
    ar = np.arange(m)
    b_ref = float(max(data.b_upper.max(), 1.0))
    # LP over the upper rows and the upper bounds only; lower bounds and lower rows are checked
    # on the result (the greatest element meets them iff the problem is feasible)
    allnodes = np.arange(n)
    rows_i = np.concatenate([ar, ar, m + allnodes])
    cols_i = np.concatenate([k_idx, k_idx + 1, allnodes])
    vals = np.concatenate(
        [rows.c0[r_idx, k_idx] * b_ref, rows.c1[r_idx, k_idx] * b_ref, np.ones(n)]
    )
    rhs = np.concatenate([rows.d[r_idx, k_idx], data.b_upper / b_ref])
    A = sp.csc_matrix((vals, (rows_i, cols_i)), shape=(rhs.size, n))
    q = -np.ones(n) / n
    cones = [clarabel.NonnegativeConeT(int(rhs.size))]
    settings = clarabel.DefaultSettings()
    for k, v in SETTINGS.items():
        setattr(settings, k, v)
    build = time.perf_counter() - t0
    solver = clarabel.DefaultSolver(sp.csc_matrix((n, n)), q, A, rhs, cones, settings)
    res = solver.solve()
    _raise_for_status(res, data)
    b = np.minimum(np.asarray(res.x) * b_ref, data.b_upper)
    _check_lower(data, lower_rows, b)
    b = np.maximum(b, data.b_lower)
    sol = _solution_from_b(data, b, seg)
    wall = time.perf_counter() - t0
    solver_s = float(res.solve_time)
    stats = FastSolveStats(
        build_s=build,
        compile_s=max(wall - build - solver_s, 0.0),
        solver_s=solver_s,
        wall_s=wall,
        iterations=int(res.iterations),
        status=str(res.status),
        n_var=n,
        n_rows=int(rhs.size),
    )
    return sol, stats


@njit(cache=True)
def _close_two_cycles(upper, a1, s1, a0, s0):  # pragma: no cover - numba kernel
    """Tighten node bounds with the fixed point of each forward/backward row pair of a segment.

    ``b_k <= a0 + s0 b_{k+1}`` and ``b_{k+1} <= a1 + s1 b_k`` imply (if ``s0 s1 < 1``)
    ``b_k <= (a0 + s0 a1) / (1 - s0 s1)`` and ``b_{k+1} <= (a1 + s1 a0) / (1 - s0 s1)``: the
    steady-state limit of a curve, which plain sweeps approach only geometrically.
    """
    n_seg = a1.shape[1]
    for k in range(n_seg):
        for r in range(a1.shape[0]):
            if not np.isfinite(a1[r, k]):
                continue
            for q in range(a0.shape[0]):
                if not np.isfinite(a0[q, k]):
                    continue
                den = 1.0 - s0[q, k] * s1[r, k]
                if den <= 1e-9:
                    continue
                bk = (a0[q, k] + s0[q, k] * a1[r, k]) / den
                bk1 = (a1[r, k] + s1[r, k] * a0[q, k]) / den
                if bk < upper[k]:
                    upper[k] = bk
                if bk1 < upper[k + 1]:
                    upper[k + 1] = bk1


def _check_lower(data: ProblemData, lower: PairRows, b: np.ndarray) -> None:
    """Lower bounds and lower rows at the greatest element: violated means infeasible."""
    from ..errors import InfeasibleError

    tol = 1e-6
    gap = data.b_lower - b
    viol = lower.c0 * b[:-1] + lower.c1 * b[1:] - lower.d
    scale = np.maximum(np.abs(lower.d), 1.0)
    bad_rows = np.isfinite(lower.d) & (viol > tol * scale)
    if np.any(gap > tol * np.maximum(data.b_lower, 1.0)) or bad_rows.any():
        k = (
            int(np.flatnonzero(gap > tol * np.maximum(data.b_lower, 1.0))[0])
            if np.any(gap > tol * np.maximum(data.b_lower, 1.0))
            else int(np.nonzero(bad_rows)[1][0])
        )
        raise InfeasibleError(
            f"{data.path.source}: no admissible time-optimal profile: the largest speeds the "
            f"limits allow violate a lower limit at {data.path.describe_position(k)}"
        )


def _solution_from_b(data: ProblemData, b: np.ndarray, seg=None) -> Solution:
    """Controls for a time-optimal ``b``: unique in the thesis formulation; in the sideslip
    formulation the main-gear force of each segment is the admissible value closest to the one
    that leaves the nose gear unloaded (F_yf = 0)."""
    cmap, c0, c1, cf, d = segment_rows(data) if seg is None else seg
    if cmap.main_force_free:
        slack = d - c0 * b[:-1] - c1 * b[1:]  # cf F <= slack
        with np.errstate(divide="ignore", invalid="ignore"):
            ub = np.where(cf > _POSITIVE_TOL, slack / cf, np.inf).min(axis=0)
            lb = np.where(cf < -_POSITIVE_TOL, slack / cf, -np.inf).max(axis=0)
        k = cmap.fm[2]
        natural = -(cmap.b0[2] * b[:-1] + cmap.b1[2] * b[1:] + cmap.const[2]) / np.where(
            np.abs(k) > 0, k, 1.0
        )
        lb = np.minimum(lb, ub)
        fm = np.clip(natural, lb, ub)
    else:
        fm = cmap.main_force_fixed_n.copy()
    u = cmap.controls(b, fm)
    t = data.segment_times_s(b).sum() + data.stop_time_s
    return Solution(
        b=b,
        torque_left_nm=u[0],
        torque_right_nm=u[1],
        nose_force_n=u[2],
        main_force_n=fm,
        objective=float(t),
    )
