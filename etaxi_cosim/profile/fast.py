"""Fast path of the convex profile optimiser: the conic problem of eq. (5.37) assembled for Clarabel.

The readable reference is the cvxpy model (:mod:`.model`); this module builds the SAME problem
(:class:`~.problem.ProblemData`, module docstring of :mod:`.problem`) directly as Clarabel's

    minimise q' x   subject to   A x + s = b,  s in K

with :mod:`scipy.sparse`, skipping cvxpy's canonicalisation (~0.2 s for Table 5.1). What makes it
small and quick:

* **Controls eliminated.** The three equations of motion fix (T_l, T_r, F_yf) of every segment as
  affine functions of (b_k, b_{k+1}, F_m,k) (:func:`control_map`); in the ``thesis`` formulation
  F_m is fixed too, so b is the only physical variable left.
* **Nose-force window as rows on b.** ``|F_yf| <= F_yf,max`` becomes two rows in (b_k, b_{k+1})
  (and F_m in the ``sideslip`` formulation).
* **Redundant rows dropped.** Rows that cannot bind anywhere in the box of the bounds of b and F_m
  (:func:`box_redundant`), torque rows implied by the power rows (and vice versa) where the
  speed range decides it, and rows duplicated between the motors on straights.
* **Scaled variables** (b / v_ref^2, v / v_ref, times in units of ds / v_ref, torques per T_max),
  which keeps Clarabel at ~20 interior-point iterations.
* **Iterative refinement off** (:data:`SETTINGS`): with it on, the same objective to 1e-9 relative
  in about twice the time (see ``benchmarks/bench_profile.py``).

Conic epigraphs (all 3-dimensional second-order cones, rotated form ``x y >= z^2`` written as
``||(2z, x - y)|| <= x + y``):

* speed: ``v_k^2 <= b_k`` (v_k <= sqrt(b_k); tight at the optimum since every cost falls with v);
* segment time (5.41): ``tau_k (v_k + v_{k+1}) >= 2 ds_k``;
* heating integral (5.32): ``(T_i,k / T_ref)^2 <= h_i,k (v_k + v_{k+1}) / (2 ds_k)``, i.e.
  ``h_i,k >= (T_i,k / T_ref)^2 t_k``, with ``sum_k h_i,k <= E_h,max``;
* driving torque ``p_i,k >= max(T_i,k, 0)`` (two linear rows) for the power fuel (5.40).

Minimum passing times use a cumulative-time chain ``c_{k+1} <= c_k + tau_k`` (sparse, unlike the
dense rows ``sum_{k<j} tau_k``), with ``c_j >= t_min,j - stops before j``. Because ``tau_k`` is an
epigraph variable this is a RELAXATION of the reverse-convex passing-time constraint (exact where
``tau_k`` is tight); :mod:`.mintime_fast` makes it exact by replacing ``tau_k`` of the few slack
segments with the tangent of the convex segment time (5.41) in b (a conservative restriction).
The chain rows carry structural entries for that tangent from the start, so a re-solve only
updates numbers (:meth:`FastModel.update`), never the sparsity pattern.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from ..errors import InfeasibleError, SolverError
from .problem import ProblemData, Solution

#: Clarabel settings of the fast path (set on a fresh ``clarabel.DefaultSettings``).
SETTINGS = {
    "verbose": False,
    "iterative_refinement_enable": False,
    "presolve_enable": False,  # data updates need it off; the problem has no free rows anyway
    "input_sparse_dropzeros": False,
    "max_iter": 200,
}
#: ways the minimum passing times can enter the fast problem (see :func:`assemble`)
MIN_TIME_MODES = ("relaxed", "exact", "thesis", "none")
#: tolerance of the redundancy tests [same units as the scaled rows]
_REDUNDANCY_TOL = 1e-9


# ------------------------------------------------------------------------------ control map
@dataclass(frozen=True)
class ControlMap:
    """Controls of every segment as affine functions of its free variables.

    ``q_k = b0[:, k] b_k + b1[:, k] b_{k+1} + fm[:, k] F_m,k + const[:, k]`` for the three
    controls ``q = (T_l [N m], T_r [N m], F_yf [N])``. In the thesis formulation F_m is fixed:
    ``fm`` is zero and its value is folded into ``const``.
    """

    b0: np.ndarray
    b1: np.ndarray
    fm: np.ndarray
    const: np.ndarray
    main_force_free: bool
    main_force_fixed_n: np.ndarray

    def controls(self, b: np.ndarray, main_force_n: np.ndarray) -> np.ndarray:
        """(3, N) controls (T_l, T_r, F_yf) for node values ``b`` and segment forces F_m."""
        f = main_force_n if self.main_force_free else 0.0
        return self.b0 * b[:-1] + self.b1 * b[1:] + self.fm * f + self.const


def control_map(data: ProblemData) -> ControlMap:
    """Solve the equations of motion of :mod:`.problem` for (T_l, T_r, F_yf).

    ``eom_b0 b_k + eom_b1 b_{k+1} + eom_u[:, :3] (T_l, T_r, F_yf) + eom_u[:, 3] F_m = eom_rhs``
    (eqs. 5.20, 5.25-5.27); ``eom_u[:, :3]`` is constant and invertible (R_R, a_r > 0).
    """
    minv = np.linalg.inv(data.eom_u[:, :3])
    b0 = -minv @ data.eom_b0
    b1 = -minv @ data.eom_b1
    col_f = -minv @ data.eom_u[:, 3]
    const = minv @ data.eom_rhs
    free = bool(np.any(data.main_force_upper > data.main_force_lower))
    n = data.n_segments
    if free:
        fm = np.repeat(col_f[:, None], n, axis=1)
        fixed = np.zeros(n)
    else:
        fixed = np.asarray(data.main_force_lower, dtype=float)
        const = const + col_f[:, None] * fixed
        fm = np.zeros((3, n))
    return ControlMap(b0, b1, fm, const, free, fixed)


# ------------------------------------------------------------------------------ row building
class _Triplets:
    """COO triplets of one constraint block, appended blockwise."""

    def __init__(self) -> None:
        self.rows: list[np.ndarray] = []
        self.cols: list[np.ndarray] = []
        self.vals: list[np.ndarray] = []
        self.rhs: list[np.ndarray] = []
        self.n_rows = 0

    def add(self, local_rows, cols, vals) -> None:
        self.rows.append(np.asarray(local_rows, dtype=np.int64) + self.n_rows)
        self.cols.append(np.asarray(cols, dtype=np.int64))
        self.vals.append(np.asarray(vals, dtype=float))

    def close(self, n_new_rows: int, rhs) -> None:
        self.rhs.append(np.broadcast_to(np.asarray(rhs, dtype=float), (n_new_rows,)).copy())
        self.n_rows += n_new_rows


def box_redundant(coef_lo_hi: list[tuple[np.ndarray, np.ndarray, np.ndarray]], rhs) -> np.ndarray:
    """Rows ``sum_j c_j x_j <= rhs`` that hold for every x in a box.

    Parameters
    ----------
    coef_lo_hi : list of (c, lo, hi)
        Per variable of the row: coefficients and box bounds (arrays over the rows).
    rhs : array

    Returns
    -------
    ndarray of bool
        True where ``max over the box <= rhs`` (the row can be dropped).
    """
    worst = np.zeros_like(np.asarray(rhs, dtype=float))
    for c, lo, hi in coef_lo_hi:
        worst = worst + np.where(c > 0, c * hi, c * lo)
    return worst <= rhs + _REDUNDANCY_TOL


def _half_box_max(c0, c1, lo0, hi0, lo1, hi1, *, start_larger: bool) -> np.ndarray:
    """Max of ``c0 x + c1 y`` over the box ``[lo0, hi0] x [lo1, hi1]`` cut by ``x >= y``
    (``start_larger``) or ``x <= y``; -inf where that part of the box is empty."""
    xs = [lo0, hi0, lo0, hi0, lo0, hi0, lo1, hi1]
    ys = [lo1, lo1, hi1, hi1, lo0, hi0, lo1, hi1]  # corners, then points on the diagonal
    best = np.full(np.shape(c0), -np.inf)
    for x, y in zip(xs, ys, strict=True):
        ok = (x >= lo0 - 1e-12) & (x <= hi0 + 1e-12) & (y >= lo1 - 1e-12) & (y <= hi1 + 1e-12)
        ok &= (x >= y) if start_larger else (x <= y)
        best = np.where(ok, np.maximum(best, c0 * x + c1 * y), best)
    return best


@dataclass(frozen=True)
class Layout:
    """Variable slices of the fast conic problem (scaled variables)."""

    n_var: int
    b: slice
    v: slice
    tau: slice
    fm: slice | None
    p: tuple[np.ndarray, np.ndarray] | None  # per segment: left, right (shared where equal)
    h: tuple[np.ndarray, np.ndarray] | None
    c: slice | None


@dataclass(frozen=True)
class Scales:
    """Reference values of the scaled variables."""

    v_ref_mps: float
    b_ref: float
    f_ref_n: float
    tau_ref_s: np.ndarray  # per segment: ds / v_ref
    c_ref: float  # [s]: route length / v_ref


@dataclass
class Assembly:
    """A conic problem in Clarabel's form plus what is needed to read its solution."""

    P: sp.csc_matrix
    q: np.ndarray
    A: sp.csc_matrix
    b: np.ndarray
    cones: list
    layout: Layout
    scales: Scales
    cmap: ControlMap
    n_linear_rows: int
    n_dropped_rows: int
    #: CSC positions of the chain rows' structural entries (segment k): tau, b_k, b_{k+1}
    chain_pos: dict[str, np.ndarray] = field(default_factory=dict)
    #: positions in ``b`` of the min-time bounds and of the chain rows
    min_time_rows: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    chain_rows: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    #: rows, CSC positions (per row, nodes 0..node_j) and nodes of the exact/thesis min-time rows
    dense_rows: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    dense_pos: list = field(default_factory=list)
    dense_nodes: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    build_time_s: float = 0.0


def assemble(data: ProblemData, *, min_time_mode: str = "relaxed") -> Assembly:
    """Assemble the conic problem of ``data`` for Clarabel.

    Parameters
    ----------
    data : ProblemData
    min_time_mode : {"relaxed", "exact", "thesis", "none"}
        How the minimum passing times enter: ``"relaxed"`` -- the cumulative-time chain on the
        segment-time epigraphs (module notes); ``"exact"`` -- rows ``G b >= g`` whose numbers
        are set later (:meth:`FastModel.set_linearised_min_times`, the tangent rows of
        :class:`~.model.CvxpyModel`); ``"thesis"`` -- the surrogate rows (5.43) ``W b <= q``
        (:meth:`FastModel.set_surrogate`); ``"none"`` -- ignored.

    Returns
    -------
    Assembly
    """
    import clarabel

    t0 = time.perf_counter()
    n = data.n_nodes
    N = data.n_segments
    ds = data.ds_m
    cmap = control_map(data)
    tmax = data.torque_max_nm
    fit = data.power
    v_ref = float(max(np.sqrt(data.b_upper.max()), 1.0))
    b_ref = v_ref**2
    f_ref = float(
        max(np.abs(data.main_force_upper).max(), np.abs(data.main_force_lower).max(), 1.0)
    )
    tau_ref = ds / v_ref
    fuel = data.fuel_weight > 0
    heat = data.heat_limit is not None
    if min_time_mode not in MIN_TIME_MODES:
        raise ValueError(f"unknown min_time_mode {min_time_mode!r}")
    mt_nodes = np.asarray(data.min_time_nodes, dtype=int)
    if min_time_mode != "relaxed":
        mt_nodes_pos = np.zeros(0, dtype=int)
    else:
        mt_nodes_pos = mt_nodes[mt_nodes > 0]
    n_chain = int(mt_nodes_pos.max()) if mt_nodes_pos.size else 0  # chain segments 0..n_chain-1
    n_dense = mt_nodes.size if min_time_mode in ("exact", "thesis") else 0
    length = float(ds.sum())
    c_ref = length / v_ref

    # ---- variable layout
    i = 0

    def take(k: int) -> slice:
        nonlocal i
        s = slice(i, i + k)
        i += k
        return s

    # segments where both motors have the same torque map (straights in the thesis formulation):
    # one driving-torque and one heat variable serve both motors there
    same_motors = (
        np.isclose(cmap.b0[0], cmap.b0[1], rtol=1e-12, atol=1e-12)
        & np.isclose(cmap.b1[0], cmap.b1[1], rtol=1e-12, atol=1e-12)
        & np.isclose(cmap.fm[0], cmap.fm[1], rtol=1e-12, atol=1e-12)
        & np.isclose(cmap.const[0], cmap.const[1], rtol=1e-12, atol=1e-9)
    )
    n_own = int((~same_motors).sum())

    def take_pair() -> tuple[np.ndarray, np.ndarray]:
        left = np.arange(take(N).start, i)
        right = left.copy()
        right[~same_motors] = np.arange(take(n_own).start, i)
        return left, right

    sb, sv, stau = take(n), take(n), take(N)
    sfm = take(N) if cmap.main_force_free else None
    sp_ = take_pair() if fuel else None
    sh = take_pair() if heat else None
    sc = take(n_chain + 1) if n_chain else None
    layout = Layout(i, sb, sv, stau, sfm, sp_, sh, sc)
    ib, iv, itau = sb.start, sv.start, stau.start
    kk = np.arange(N)

    lb_b, ub_b = data.b_lower, data.b_upper
    lo0, hi0 = lb_b[:-1] / b_ref, ub_b[:-1] / b_ref
    lo1, hi1 = lb_b[1:] / b_ref, ub_b[1:] / b_ref
    if cmap.main_force_free:
        flo, fhi = data.main_force_lower / f_ref, data.main_force_upper / f_ref
    else:
        flo = fhi = np.zeros(N)

    # ---- zero cone: fixed b (start, end)
    zero = _Triplets()
    fixed = np.flatnonzero(lb_b >= ub_b)
    zero.add(np.arange(fixed.size), ib + fixed, np.ones(fixed.size))
    zero.close(fixed.size, ub_b[fixed] / b_ref)
    chain_rows_local = None
    if n_chain:
        # c_0 = 0
        zero.add([0], [sc.start], [1.0])
        zero.close(1, 0.0)

    # ---- nonnegative cone
    lin = _Triplets()
    dropped = 0

    def add_rows(coef_b0, coef_b1, coef_f, rhs, extra=None, *, droppable=True):
        """Rows over segments: coef_b0 b~_k + coef_b1 b~_{k+1} + coef_f F~_k (+extra) <= rhs."""
        nonlocal dropped
        keep = np.ones(N, dtype=bool)
        if droppable and extra is None:
            keep = ~box_redundant(
                [(coef_b0, lo0, hi0), (coef_b1, lo1, hi1), (coef_f, flo, fhi)], rhs
            )
            dropped += int(N - keep.sum())
        k = kk[keep]
        m = k.size
        if m == 0:
            return keep
        r = np.arange(m)
        lin.add(r, ib + k, coef_b0[keep])
        lin.add(r, ib + k + 1, coef_b1[keep])
        if sfm is not None:
            lin.add(r, sfm.start + k, coef_f[keep])
        if extra is not None:
            col, val = extra
            lin.add(r, col + k, np.broadcast_to(val, (N,))[keep])
        lin.close(m, np.broadcast_to(rhs, (N,))[keep])
        return keep

    fm_coef = cmap.fm * f_ref
    for side in (0, 1):
        c0 = cmap.b0[side] * b_ref / tmax
        c1 = cmap.b1[side] * b_ref / tmax
        cf = fm_coef[side] / tmax
        cc = cmap.const[side] / tmax
        if side == 1:
            same = (
                np.isclose(c0, cmap.b0[0] * b_ref / tmax, rtol=0, atol=1e-12)
                & np.isclose(c1, cmap.b1[0] * b_ref / tmax, rtol=0, atol=1e-12)
                & np.isclose(cf, fm_coef[0] / tmax, rtol=0, atol=1e-12)
                & np.isclose(cc, cmap.const[0] / tmax, rtol=0, atol=1e-12)
            )
        else:
            same = np.zeros(N, dtype=bool)
        kp = fit.k_p * b_ref / tmax
        off = fit.offset_nm / tmax
        for sign in (1.0, -1.0):
            # torque limit (5.10): drop where a power row implies it (b >= b_P over the box)
            implied = (lb_b[:-1] >= fit.b_p) | (lb_b[1:] >= fit.b_p) if fit.k_p > 0 else same
            rhs = np.where(implied | same, np.inf, 1.0 - sign * cc)
            add_rows(sign * c0, sign * c1, sign * cf, rhs)
            if fit.k_p > 0:
                # power limit (5.30) at both ends of the segment; implied by the torque limit
                # where b <= b_P over the box
                for end in (0, 1):
                    ub_end = ub_b[:-1] if end == 0 else ub_b[1:]
                    r0 = sign * c0 + (kp if end == 0 else 0.0)
                    r1 = sign * c1 + (kp if end == 1 else 0.0)
                    rhs = off - sign * cc
                    # the row at the start end is implied by the one at the far end where
                    # b_k <= b_{k+1}, and vice versa: drop it if it holds on its own half box
                    half = _half_box_max(r0, r1, lo0, hi0, lo1, hi1, start_larger=end == 0)
                    half = half + np.where(sign * cf > 0, sign * cf * fhi, sign * cf * flo)
                    skip = (ub_end <= fit.b_p) | same | (half <= rhs + _REDUNDANCY_TOL)
                    dropped += int(np.sum(skip))
                    add_rows(r0, r1, sign * cf, np.where(skip, np.inf, rhs))
    # nose-gear force window
    fy = data.nose_force_max_n
    for sign in (1.0, -1.0):
        add_rows(
            sign * cmap.b0[2] * b_ref / fy,
            sign * cmap.b1[2] * b_ref / fy,
            sign * fm_coef[2] / fy,
            1.0 - sign * cmap.const[2] / fy,
        )
    # main-gear force bounds (sideslip)
    if sfm is not None:
        lin.add(np.arange(N), sfm.start + kk, np.ones(N))
        lin.close(N, fhi)
        lin.add(np.arange(N), sfm.start + kk, -np.ones(N))
        lin.close(N, -flo)
    # bounds of b (fixed nodes are in the zero cone)
    free = lb_b < ub_b
    idx = np.flatnonzero(free)
    lin.add(np.arange(idx.size), ib + idx, np.ones(idx.size))
    lin.close(idx.size, ub_b[idx] / b_ref)
    idx = np.flatnonzero(free & (lb_b > 0))
    lin.add(np.arange(idx.size), ib + idx, -np.ones(idx.size))
    lin.close(idx.size, -lb_b[idx] / b_ref)
    # driving torque epigraph p >= T, p >= 0
    if sp_ is not None:
        for side in (0, 1):
            ks = kk if side == 0 else kk[~same_motors]
            pcol = sp_[side][ks]
            m_ = ks.size
            r = np.arange(m_)
            lin.add(r, ib + ks, cmap.b0[side][ks] * b_ref / tmax)
            lin.add(r, ib + ks + 1, cmap.b1[side][ks] * b_ref / tmax)
            if sfm is not None:
                lin.add(r, sfm.start + ks, fm_coef[side][ks] / tmax)
            lin.add(r, pcol, -np.ones(m_))
            lin.close(m_, -cmap.const[side][ks] / tmax)
            lin.add(r, pcol, -np.ones(m_))
            lin.close(m_, 0.0)
    # heating integral rows: sum_k (ds_k / L) h~_k <= E v_ref / L
    if sh is not None:
        for side in (0, 1):
            lin.add(np.zeros(N), sh[side], ds / length)
            lin.close(1, data.heat_limit * v_ref / length)
    # minimum-time chain and bounds
    mt_rows = np.zeros(0, dtype=int)
    if n_chain:
        kc = np.arange(n_chain)
        r = np.arange(n_chain)
        base = lin.n_rows
        # c~_{k+1} - c~_k - (tau_ref_k / c_ref) tau~_k + 0 b_k + 0 b_{k+1} <= 0
        lin.add(r, sc.start + kc + 1, np.ones(n_chain))
        lin.add(r, sc.start + kc, -np.ones(n_chain))
        lin.add(r, itau + kc, -tau_ref[kc] / c_ref)
        lin.add(r, ib + kc, np.zeros(n_chain))
        lin.add(r, ib + kc + 1, np.zeros(n_chain))
        lin.close(n_chain, 0.0)
        chain_rows_local = base + r
        base = lin.n_rows
        m = mt_nodes_pos.size
        lin.add(np.arange(m), sc.start + mt_nodes_pos, -np.ones(m))
        t_req = data.min_time_s[mt_nodes > 0] - data.stop_offset_s[mt_nodes_pos]
        lin.close(m, -t_req / c_ref)
        mt_rows = base + np.arange(m)
    dense_local = np.zeros(0, dtype=int)
    dense_entries: list[tuple[np.ndarray, np.ndarray]] = []
    if n_dense:
        base = lin.n_rows
        for j, node in enumerate(mt_nodes):
            cols_j = ib + np.arange(node + 1)
            lin.add(np.zeros(node + 1, dtype=int) + j, cols_j, np.zeros(node + 1))
            dense_entries.append((np.full(node + 1, j), cols_j))
        lin.close(n_dense, 0.0)
        dense_local = base + np.arange(n_dense)
    n_lin = lin.n_rows

    # ---- second-order cones (3-dim each)
    soc = _Triplets()
    # v~^2 <= b~ : s = [b~ + 1, b~ - 1, 2 v~]  (s = rhs - A x)
    j = np.arange(n)
    soc.add(3 * j, ib + j, -np.ones(n))
    soc.add(3 * j + 1, ib + j, -np.ones(n))
    soc.add(3 * j + 2, iv + j, -2.0 * np.ones(n))
    soc.close(3 * n, np.ravel(np.column_stack([np.ones(n), -np.ones(n), np.zeros(n)])))
    # tau~ (v~_k + v~_{k+1}) >= 2 : s = [tau~ + w, tau~ - w, 2 sqrt 2], w = v~_k + v~_{k+1}
    r3 = 3 * kk
    soc.add(r3, itau + kk, -np.ones(N))
    soc.add(r3, iv + kk, -np.ones(N))
    soc.add(r3, iv + kk + 1, -np.ones(N))
    soc.add(r3 + 1, itau + kk, -np.ones(N))
    soc.add(r3 + 1, iv + kk, np.ones(N))
    soc.add(r3 + 1, iv + kk + 1, np.ones(N))
    soc.close(
        3 * N, np.ravel(np.column_stack([np.zeros(N), np.zeros(N), np.full(N, 2 * math.sqrt(2))]))
    )
    n_soc = n + N
    if sh is not None:
        # (T/T_ref)^2 <= h~ (v~_k + v~_{k+1}) / 2 : s = [h~ + w, h~ - w, 2 T/T_ref], w = (v~k+v~k1)/2
        tref = data.heat_torque_reference_nm
        for side in (0, 1):
            ks = kk if side == 0 else kk[~same_motors]
            m_ = ks.size
            hcol = sh[side][ks]
            q3 = 3 * np.arange(m_)
            one = np.ones(m_)
            soc.add(q3, hcol, -one)
            soc.add(q3, iv + ks, -0.5 * one)
            soc.add(q3, iv + ks + 1, -0.5 * one)
            soc.add(q3 + 1, hcol, -one)
            soc.add(q3 + 1, iv + ks, 0.5 * one)
            soc.add(q3 + 1, iv + ks + 1, 0.5 * one)
            soc.add(q3 + 2, ib + ks, -2.0 * cmap.b0[side][ks] * b_ref / tref)
            soc.add(q3 + 2, ib + ks + 1, -2.0 * cmap.b1[side][ks] * b_ref / tref)
            if sfm is not None:
                soc.add(q3 + 2, sfm.start + ks, -2.0 * fm_coef[side][ks] / tref)
            soc.close(
                3 * m_,
                np.ravel(
                    np.column_stack([np.zeros(m_), np.zeros(m_), 2.0 * cmap.const[side][ks] / tref])
                ),
            )
            n_soc += m_

    # ---- stack blocks: zero, nonnegative, SOC
    rows, cols, vals, rhs = [], [], [], []
    offset = 0
    for blk in (zero, lin, soc):
        for r_, c_, v_ in zip(blk.rows, blk.cols, blk.vals, strict=True):
            rows.append(r_ + offset)
            cols.append(c_)
            vals.append(v_)
        rhs.extend(blk.rhs)
        offset += blk.n_rows
    rows_a = np.concatenate(rows)
    cols_a = np.concatenate(cols)
    vals_a = np.concatenate(vals)
    bvec = np.concatenate(rhs)
    # drop rows whose rhs is +inf (marked redundant above)
    keep_rows = np.isfinite(bvec)
    if not keep_rows.all():
        newidx = np.cumsum(keep_rows) - 1
        sel = keep_rows[rows_a]
        rows_a, cols_a, vals_a = newidx[rows_a[sel]], cols_a[sel], vals_a[sel]
        n_removed_lin = int((~keep_rows).sum())
        bvec = bvec[keep_rows]
        shift = newidx
    else:
        n_removed_lin = 0
        shift = np.arange(bvec.size)
    m_total = bvec.size
    # CSC with entry ids to locate structural entries for updates
    ids = np.arange(vals_a.size, dtype=float) + 1.0
    A_ids = sp.csc_matrix((ids, (rows_a, cols_a)), shape=(m_total, layout.n_var))
    A_ids.sort_indices()
    order = A_ids.data.astype(np.int64) - 1
    A = sp.csc_matrix((vals_a[order], A_ids.indices.copy(), A_ids.indptr.copy()), shape=A_ids.shape)
    chain_pos: dict[str, np.ndarray] = {}
    chain_rows = np.zeros(0, dtype=int)
    first = zero.n_rows
    if n_chain:
        chain_rows = shift[first + chain_rows_local]
        mt_rows = shift[first + mt_rows]
        for name, col in (
            ("tau", itau + np.arange(n_chain)),
            ("b0", ib + np.arange(n_chain)),
            ("b1", ib + np.arange(n_chain) + 1),
        ):
            chain_pos[name] = _csc_positions(A, chain_rows, col)
    dense_rows = shift[first + dense_local] if n_dense else np.zeros(0, dtype=int)
    dense_pos = [_csc_positions(A, dense_rows[jj], cc) for jj, cc in dense_entries]
    q = np.zeros(layout.n_var)
    w_time = data.epsilon + data.fuel_weight * data.idle_fuel_kgps
    q[stau] = w_time * tau_ref
    if sp_ is not None:
        w_pow = data.fuel_weight * data.fuel_per_power_kgpj / data.wheel_radius_m * tmax
        np.add.at(q, sp_[0], w_pow * ds)
        np.add.at(q, sp_[1], w_pow * ds)  # doubles the shared variable where motors coincide
    cones = []
    if zero.n_rows:
        cones.append(clarabel.ZeroConeT(zero.n_rows))
    cones.append(clarabel.NonnegativeConeT(n_lin - n_removed_lin))
    cones.extend([clarabel.SecondOrderConeT(3)] * n_soc)
    P = sp.csc_matrix((layout.n_var, layout.n_var))
    scales = Scales(v_ref, b_ref, f_ref, tau_ref, c_ref)
    return Assembly(
        P=P,
        q=q,
        A=A,
        b=bvec,
        cones=cones,
        layout=layout,
        scales=scales,
        cmap=cmap,
        n_linear_rows=n_lin - n_removed_lin,
        n_dropped_rows=dropped,
        chain_pos=chain_pos,
        min_time_rows=mt_rows,
        chain_rows=chain_rows,
        dense_rows=dense_rows,
        dense_pos=dense_pos,
        dense_nodes=mt_nodes.copy() if n_dense else np.zeros(0, dtype=int),
        build_time_s=time.perf_counter() - t0,
    )


def _csc_positions(A: sp.csc_matrix, rows, cols) -> np.ndarray:
    """Index into ``A.data`` of the structural entries at ``(rows[i], cols[i])`` (sorted CSC)."""
    rows = np.broadcast_to(np.asarray(rows, dtype=np.int64), np.shape(cols))
    cols = np.asarray(cols, dtype=np.int64)
    m = A.shape[0]
    col_of = np.repeat(np.arange(A.shape[1], dtype=np.int64), np.diff(A.indptr))
    keys = col_of * m + A.indices
    want = cols * m + rows
    pos = np.searchsorted(keys, want)
    if np.any(pos >= keys.size) or np.any(keys[np.minimum(pos, keys.size - 1)] != want):
        raise RuntimeError("structural entry missing")  # pragma: no cover - assembly bug
    return pos


# ------------------------------------------------------------------------------ solving
@dataclass(frozen=True)
class FastSolveStats:
    """Timings [s] and counts of one fast solve (field names as :class:`~.model.SolveStats`).

    Attributes
    ----------
    build_s : float
        Assembly of the conic problem with scipy.sparse (0 for a re-solve after a data update).
    compile_s : float
        Clarabel set-up outside its own timer plus reading the solution back.
    solver_s : float
        Clarabel's own solve time (its set-up: equilibration, KKT symbolic factorisation; and the
        interior-point iterations).
    wall_s : float
        Everything: build + solver creation or update + solve + reading + checks.
    iterations : int
    status : str
        Clarabel's status.
    n_var, n_rows : int
        Size of the conic problem.
    """

    build_s: float
    compile_s: float
    solver_s: float
    wall_s: float
    iterations: int
    status: str = ""
    n_var: int = 0
    n_rows: int = 0


def _settings(**overrides):
    import clarabel

    st = clarabel.DefaultSettings()
    for k, v in {**SETTINGS, **overrides}.items():
        setattr(st, k, v)
    return st


def _raise_for_status(sol, data: ProblemData) -> None:
    from .problem import Status

    status = str(sol.status)
    if status == "Solved":
        return
    if status in ("PrimalInfeasible", "AlmostPrimalInfeasible"):
        err: Exception = InfeasibleError(
            f"{data.path.source}: no admissible profile ({data.formulation} formulation; "
            f"fast path, Clarabel status {status})"
        )
        err.status = Status.INFEASIBLE
        raise err
    err = SolverError(f"{data.path.source}: Clarabel returned status '{status}' (not optimal)")
    err.status = Status.INACCURATE if status.startswith("Almost") else Status.SOLVER_ERROR
    raise err


class FastModel:
    """A persistent fast model of one :class:`ProblemData`; mirrors :class:`~.model.CvxpyModel`.

    The Clarabel solver is created at the first :meth:`solve` and then kept: later changes of
    the minimum-time data (:meth:`update_min_times`, :meth:`set_tangents`,
    :meth:`set_linearised_min_times`, :meth:`set_surrogate`) only update numbers, so a re-solve
    skips assembly and the symbolic factorisation.

    Parameters
    ----------
    data : ProblemData
    min_time_mode : {"relaxed", "exact", "thesis", "none"}
        See :func:`assemble`. Default ``"relaxed"`` (the first step of :mod:`.mintime_fast`).
    check : bool
        Check the returned solution against the constraints of ``data``
        (:func:`~.model.check_solution`); a violation raises :class:`SolverError`.
    settings : dict, optional
        Overrides of :data:`SETTINGS`.
    """

    def __init__(
        self,
        data: ProblemData,
        *,
        min_time_mode: str = "relaxed",
        check: bool = True,
        settings: dict | None = None,
    ) -> None:
        self.data = data
        self.mode = min_time_mode
        self.check = check
        self.asm = assemble(data, min_time_mode=min_time_mode)
        self._settings = settings or {}
        self._a_data = self.asm.A.data.copy()
        self._b = self.asm.b.copy()
        self.solver = None
        self.last_x: np.ndarray | None = None
        #: solves repeated with iterative refinement after an "AlmostSolved" status
        self.refinement_retries = 0
        self._dirty_a = self._dirty_b = False
        self._pending_build = self.asm.build_time_s
        self.linearised = np.zeros(self.asm.chain_rows.size, dtype=bool)
        #: b at which the tangents of :meth:`set_tangents` were taken (nodes 0..n_chain)
        self.tangent_point: np.ndarray | None = None
        if min_time_mode == "thesis" and self.asm.dense_nodes.size:
            self._set_surrogate_matrix()

    @property
    def build_s(self) -> float:
        """Assembly time of the conic problem [s] (as ``CvxpyModel.build_s``)."""
        return self.asm.build_time_s

    # -- data updates (same sparsity) ---------------------------------------------------------
    def update_min_times(self, times_s) -> FastModel:
        """New minimum passing times at the same nodes (relaxed mode) [s]."""
        nodes = np.asarray(self.data.min_time_nodes, dtype=int)
        times = np.asarray(times_s, dtype=float)
        if times.shape != nodes.shape:
            raise ValueError("update_min_times needs one time per existing minimum-time node")
        self.data = self.data.with_min_times(nodes, times)
        if self.mode == "relaxed":
            pos = nodes > 0
            t_req = times[pos] - self.data.stop_offset_s[nodes[pos]]
            self._b[self.asm.min_time_rows] = -t_req / self.asm.scales.c_ref
            self._dirty_b = True
        return self

    def set_tangents(self, mask, b_ref) -> FastModel:
        """Relaxed mode: use the tangent of (5.41) at ``b_ref`` instead of tau_k on ``mask``.

        The segment time ``t_k(b) = 2 ds_k / (sqrt b_k + sqrt b_{k+1})`` is convex, so its tangent
        under-estimates it everywhere: the chain row ``c_{k+1} - c_k <= tangent_k(b)`` then
        guarantees the true segment time at least the chain increment (a conservative
        restriction, exact at ``b_ref``).
        """
        asm = self.asm
        sc = asm.scales
        nch = asm.chain_rows.size
        mask = np.asarray(mask, dtype=bool)[:nch]
        b_ref = np.asarray(b_ref, dtype=float)
        ds = self.data.ds_m[:nch]
        b0 = np.maximum(b_ref[:nch], 1e-12)
        b1 = np.maximum(b_ref[1 : nch + 1], 1e-12)
        r0, r1 = np.sqrt(b0), np.sqrt(b1)
        t = 2 * ds / (r0 + r1)
        g0 = -ds / ((r0 + r1) ** 2 * r0)  # d t_k / d b_k [s / (m/s)^2]
        g1 = -ds / ((r0 + r1) ** 2 * r1)
        const = t - g0 * b0 - g1 * b1
        a = self._a_data
        a[asm.chain_pos["tau"]] = np.where(mask, 0.0, -sc.tau_ref_s[:nch] / sc.c_ref)
        a[asm.chain_pos["b0"]] = np.where(mask, -g0 * sc.b_ref / sc.c_ref, 0.0)
        a[asm.chain_pos["b1"]] = np.where(mask, -g1 * sc.b_ref / sc.c_ref, 0.0)
        self._b[asm.chain_rows] = np.where(mask, const / sc.c_ref, 0.0)
        self.linearised = mask.copy()
        self.tangent_point = np.concatenate([b0, b1[-1:]]) if nch else None
        self._dirty_a = self._dirty_b = True
        return self

    def set_linearised_min_times(self, gradient, rhs) -> None:
        """Exact mode: rows ``gradient @ b >= rhs`` (as :class:`~.model.CvxpyModel`)."""
        asm, sc = self.asm, self.asm.scales
        g = np.asarray(gradient, dtype=float)
        r = np.asarray(rhs, dtype=float)
        for j, node in enumerate(asm.dense_nodes):
            self._a_data[asm.dense_pos[j]] = -g[j, : node + 1] * sc.b_ref / sc.c_ref
        self._b[asm.dense_rows] = -r / sc.c_ref
        self._dirty_a = self._dirty_b = True

    def _set_surrogate_matrix(self) -> None:
        asm, data = self.asm, self.data
        ds = data.ds_m
        for j, node in enumerate(asm.dense_nodes):
            w = np.zeros(node + 1)
            seg = np.arange(node)
            length = ds[seg].sum()
            np.add.at(w, seg, 0.5 * ds[seg] / length)
            np.add.at(w, seg + 1, 0.5 * ds[seg] / length)
            self._a_data[asm.dense_pos[j]] = w
        self._dirty_a = True

    def set_surrogate(self, t_star_s) -> None:
        """Thesis mode: parameters t* of the surrogate (5.43), ``W b <= (S_j / t*_j)^2``."""
        lengths = self.data.s_m[self.asm.dense_nodes]
        q = (lengths / np.asarray(t_star_s, dtype=float)) ** 2
        self._b[self.asm.dense_rows] = q / self.asm.scales.b_ref
        self._dirty_b = True

    # -- solve ---------------------------------------------------------------------------------
    def solve(self) -> tuple[Solution, FastSolveStats]:
        """Solve; return the :class:`Solution` (physical units) and :class:`FastSolveStats`.

        Raises
        ------
        InfeasibleError
            Clarabel proved the problem infeasible.
        SolverError
            Any other status than ``Solved``, or (``check``) a constraint violated beyond
            :data:`~.model.RESIDUAL_TOLERANCE`.
        """
        import clarabel

        t0 = time.perf_counter()
        asm = self.asm
        t_call = time.perf_counter()
        if self.solver is None:
            asm.A.data[:] = self._a_data
            self.solver = clarabel.DefaultSolver(
                asm.P, asm.q, asm.A, self._b, asm.cones, _settings(**self._settings)
            )
        elif self._dirty_a or self._dirty_b:
            kw = {}
            if self._dirty_a:
                kw["A"] = self._a_data
            if self._dirty_b:
                kw["b"] = self._b
            self.solver.update(**kw)
        self._dirty_a = self._dirty_b = False
        sol = self.solver.solve()
        # Clarabel's solve_time also counts the set-up done when the solver was created, so on a
        # re-solve it over-counts: take the smaller of it and this call's own duration
        solver_s = min(float(sol.solve_time), time.perf_counter() - t_call)
        if str(sol.status) == "AlmostSolved" and not self._settings.get(
            "iterative_refinement_enable", False
        ):
            # reduced accuracy without refinement: solve again with it (rare; same data)
            t_retry = time.perf_counter()
            asm.A.data[:] = self._a_data
            self._settings = {**self._settings, "iterative_refinement_enable": True}
            self.solver = clarabel.DefaultSolver(
                asm.P, asm.q, asm.A, self._b, asm.cones, _settings(**self._settings)
            )
            sol = self.solver.solve()
            solver_s += min(float(sol.solve_time), time.perf_counter() - t_retry)
            self.refinement_retries += 1
        _raise_for_status(sol, self.data)
        self.last_x = np.asarray(sol.x)
        out = self.read(self.last_x, float(sol.obj_val))
        if self.check:
            from .model import check_solution

            check_solution(self.data, out)
        wall = time.perf_counter() - t0 + self._pending_build
        build = self._pending_build
        self._pending_build = 0.0
        stats = FastSolveStats(
            build_s=build,
            compile_s=max(wall - build - solver_s, 0.0),
            solver_s=solver_s,
            wall_s=wall,
            iterations=int(sol.iterations),
            status=str(sol.status),
            n_var=asm.layout.n_var,
            n_rows=int(asm.A.shape[0]),
        )
        return out, stats

    def read(self, x: np.ndarray, objective: float) -> Solution:
        """Physical :class:`Solution` from the scaled solution vector."""
        asm, data = self.asm, self.data
        lay, sc = asm.layout, asm.scales
        b = np.clip(x[lay.b] * sc.b_ref, data.b_lower, data.b_upper)
        if lay.fm is not None:
            fm = np.clip(x[lay.fm] * sc.f_ref_n, data.main_force_lower, data.main_force_upper)
        else:
            fm = asm.cmap.main_force_fixed_n.copy()
        u = asm.cmap.controls(b, fm)
        stop_cost = (data.epsilon + data.fuel_weight * data.idle_fuel_kgps) * data.stop_time_s
        return Solution(
            b=b,
            torque_left_nm=u[0],
            torque_right_nm=u[1],
            nose_force_n=u[2],
            main_force_n=fm,
            objective=objective + stop_cost,
        )

    def epigraph_segment_times_s(self) -> np.ndarray:
        """Segment-time epigraph values tau_k of the last solve [s] (>= the true times 5.41)."""
        if self.last_x is None:
            raise RuntimeError("solve() first")
        return self.last_x[self.asm.layout.tau] * self.asm.scales.tau_ref_s


def solve_fast(data: ProblemData, **settings) -> tuple[Solution, FastSolveStats]:
    """Build and solve ``data`` once with the fast path (minimum times relaxed, module notes)."""
    return FastModel(data, settings=settings or None).solve()
