"""The readable reference model: problem (5.37) of :mod:`.problem` written in cvxpy, solved by Clarabel.

:class:`CvxpyModel` builds the problem ONCE for a :class:`~.problem.ProblemData`; only the
surrogate parameters of the thesis minimum-time method are :class:`cvxpy.Parameter` s (DPP), so
the repeated solves of that search (:mod:`.mintime`) re-use the compiled problem. The exact
method's tangent rows change their coefficients of b; compiling those as parameters costs more
than compiling each linearised problem afresh (measured), so that sequence builds a model per step.

Variables (scaled for the solver: torques in kN m, forces in kN)
-----------------------------------------------------------------
``b`` (N+1) squared speed [m^2/s^2]; ``w`` (N+1) speed with ``w <= sqrt(b)``; ``tl, tr`` (N)
motor torques [kN m]; ``fyf`` (N) nose-gear lateral force [kN]; ``fm`` (N) main-gear lateral
force sum [kN] (fixed by bounds in the ``thesis`` formulation); ``t`` (N) segment times [s] with
``t_k >= 2 ds_k / (w_k + w_{k+1})`` (eq. 5.41) -- ``t`` bounds the true segment time from above
and is tight at the optimum because time is costly; ``h`` (2, N) heating terms with
``h_ik >= (T_ik / T_ref)^2 t_k`` as rotated second-order cones (eq. 5.32).

Minimum-time constraints are written in ``b`` itself (never in the relaxed ``t``):

* exact method: ``sum_{k<j} (dl_k b_k + dr_k b_{k+1}) >= h_j`` -- a first-order (tangent) under-estimate of the convex passing
  time (5.41) at the current iterate, a conservative restriction;
* thesis method: ``W @ b <= q`` -- the surrogate (5.43), ``q_j = (S_j / t*_j)^2``.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass

import cvxpy as cp
import numpy as np

from ..errors import InfeasibleError, SolverError
from .problem import ProblemData, Solution, Status, constraint_residuals

#: scale of torques and forces in the solver's variables (kN m, kN)
_SCALE = 1e3
#: Clarabel settings (passed through cvxpy). Tight enough that the constraint residuals stay far
#: below the checks of :func:`check_solution`.
CLARABEL_OPTIONS: dict[str, float | int | bool] = {
    "max_iter": 200,
    "tol_gap_abs": 1e-8,
    "tol_gap_rel": 1e-8,
    "tol_feas": 1e-8,
}
#: largest constraint violation accepted from a solver (units of each residual, see
#: :func:`~.problem.constraint_residuals`): 1 N / 1 N m on the equations of motion (0.001 % of
#: the forces involved), 1e-3 (m/s)^2 on b, 0.5 N m on torques, 1 N on forces, 1e-4 s on heat
#: and 1e-3 s on minimum times.
RESIDUAL_TOLERANCE = {
    "eom_longitudinal_n": 1.0,
    "eom_lateral_n": 1.0,
    "eom_yaw_nm": 1.0,
    "speed_upper": 1e-3,
    "speed_lower": 1e-3,
    "torque_nm": 0.5,
    "power_nm": 0.5,
    "nose_force_n": 1.0,
    "main_force_n": 1.0,
    "heat": 1e-4,
    "min_time_s": 1e-3,
}


@dataclass(frozen=True)
class SolveStats:
    """Timings of one solve [s] and the solver's iteration count."""

    build_s: float
    compile_s: float
    solver_s: float
    wall_s: float
    iterations: int


def check_solution(data: ProblemData, sol: Solution) -> dict[str, float]:
    """Residuals of ``sol``; :class:`SolverError` if any exceeds :data:`RESIDUAL_TOLERANCE`."""
    res = constraint_residuals(data, sol)
    # minimum times are the business of the solve sequence (mintime), not of one solve
    res.pop("min_time_s", None)
    bad = {k: v for k, v in res.items() if v > RESIDUAL_TOLERANCE.get(k, 1e-3)}
    if bad:
        raise SolverError(
            "solver returned an inaccurate solution: "
            + ", ".join(f"{k} violated by {v:.3g}" for k, v in bad.items())
        )
    return res


class CvxpyModel:
    """Problem (5.37) for one :class:`ProblemData`, compiled once, re-solved with new min times.

    Parameters
    ----------
    data : ProblemData
    min_time_mode : {"none", "exact", "thesis"}
        Which form of minimum-time rows to include (one row per minimum time of ``data``).
    linearisation : (dl, dr, rhs), exact mode only
        Rows ``sum_{k<j} (dl_k b_k + dr_k b_{k+1}) >= rhs_j``: ``dl``/``dr`` are the derivatives
        of each segment time (5.41) with respect to the b at its ends
        (:func:`.mintime.segment_time_slopes`).
    """

    def __init__(
        self,
        data: ProblemData,
        *,
        min_time_mode: str = "none",
        linearisation: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
    ) -> None:
        t0 = time.perf_counter()
        self.data = data
        self.mode = min_time_mode if data.min_time_nodes.size else "none"
        n_nodes, n_seg = data.n_nodes, data.n_segments
        sc = _SCALE
        ds = data.ds_m
        b = cp.Variable(n_nodes, name="b")
        w = cp.Variable(n_nodes, name="w")
        tl = cp.Variable(n_seg, name="torque_left_knm")
        tr = cp.Variable(n_seg, name="torque_right_knm")
        fyf = cp.Variable(n_seg, name="nose_force_kn")
        fm = cp.Variable(n_seg, name="main_force_kn")
        t = cp.Variable(n_seg, name="segment_time_s")
        cons = []
        # equations of motion (5.20, 5.25-5.27), rows scaled to kN / kN m
        u = [tl, tr, fyf, fm]
        for e in range(3):
            lhs = cp.multiply(data.eom_b0[e] / sc, b[:-1]) + cp.multiply(data.eom_b1[e] / sc, b[1:])
            for c in range(4):
                if data.eom_u[e, c] != 0.0:
                    lhs = lhs + data.eom_u[e, c] * u[c]
            cons.append(lhs == data.eom_rhs[e] / sc)
        # speed limits, start/end speed (section 5.4.2); w <= sqrt(b)
        cons += [b >= data.b_lower, b <= data.b_upper, w >= 0, w <= cp.sqrt(b)]
        # segment times (5.41): t_k >= 2 ds_k / (w_k + w_{k+1})
        speed_sum = (w[:-1] + w[1:]) / (2.0 * ds)
        cons.append(t >= cp.inv_pos(speed_sum))
        # torque limits (5.10) and affine power limit (5.30) at both ends of each segment
        tmax = data.torque_max_nm / sc
        pw = data.power
        for tq in (tl, tr):
            cons += [cp.abs(tq) <= tmax]
            if pw.k_p > 0:
                cons += [
                    cp.abs(tq) <= (pw.offset_nm - pw.k_p * b[:-1]) / sc,
                    cp.abs(tq) <= (pw.offset_nm - pw.k_p * b[1:]) / sc,
                ]
        # nose-gear force limit, main-gear force bounds (fixed in the thesis formulation)
        cons += [cp.abs(fyf) <= data.nose_force_max_n / sc]
        fixed = np.allclose(data.main_force_lower, data.main_force_upper)
        if fixed:
            cons.append(fm == data.main_force_lower / sc)
        else:
            cons += [fm >= data.main_force_lower / sc, fm <= data.main_force_upper / sc]
        # heating integrals (5.32): h_k >= (T_k/T_ref)^2 t_k  <=>  (T_k/T_ref)^2 <= h_k / t_k ...
        # written as the rotated cone  (T_k/T_ref)^2 <= h_k * z_k  with z_k = 1/t_k >= ...:
        # use y_k = T_k / T_ref and  y_k^2 <= h_k * speed_sum_k  (speed_sum_k = 1/t_true,k >=
        # 1/t_k), a conservative and, at the optimum, tight form.
        self._heat = None
        if data.heat_limit is not None:
            ref = data.heat_torque_reference_nm / sc
            h = cp.Variable((2, n_seg), name="heat_terms_s")
            for i, tq in enumerate((tl, tr)):
                y = tq / ref
                # rotated SOC: ||(2 y, h - z)|| <= h + z  <=>  y^2 <= h z, h, z >= 0
                cons.append(cp.SOC(h[i] + speed_sum, cp.vstack([2 * y, h[i] - speed_sum]), axis=0))
                cons.append(cp.sum(h[i]) <= data.heat_limit)
            self._heat = h
        # minimum-time rows (Parameters: only their data change between solves)
        r = data.min_time_nodes.size
        self.q_param = None
        if self.mode == "exact":
            # tangent of each segment time: t_k ~ c_k + dl_k b_k + dr_k b_{k+1}; the rows sum the
            # segments before each waypoint. Constants, not Parameters: the DPP compilation of a
            # parameter-times-variable product costs ~1.4 s here against ~0.04 s for compiling
            # the problem afresh, so the exact sequence builds one model per linearisation.
            if linearisation is None:
                raise ValueError("exact min-time mode needs a linearisation")
            dl, dr, rhs = (np.asarray(x, dtype=float) for x in linearisation)
            before = np.zeros((r, n_seg))
            for j, node in enumerate(data.min_time_nodes):
                before[j, :node] = 1.0
            lin = cp.multiply(dl, b[:-1]) + cp.multiply(dr, b[1:])
            cons.append(before @ lin >= rhs)
        elif self.mode == "thesis":
            wmat = np.zeros((r, n_nodes))
            for j, node in enumerate(data.min_time_nodes):
                seg = np.arange(node)
                length = ds[seg].sum()
                wmat[j, seg] += 0.5 * ds[seg] / length
                wmat[j, seg + 1] += 0.5 * ds[seg] / length
            self.surrogate_matrix = wmat
            self.q_param = cp.Parameter(r, name="surrogate_rhs", nonneg=True)
            cons.append(wmat @ b <= self.q_param)
        # costs (5.39), (5.40), weighted (5.36)
        travel = cp.sum(t) + data.stop_time_s
        drive_knm = cp.pos(tl) + cp.pos(tr)
        power_fuel = data.fuel_per_power_kgpj / data.wheel_radius_m * sc * (ds @ drive_knm)
        fuel = data.idle_fuel_kgps * travel + power_fuel
        objective = data.epsilon * travel + (1.0 - data.epsilon) * fuel
        self.problem = cp.Problem(cp.Minimize(objective), cons)
        self._vars = (b, w, tl, tr, fyf, fm, t)
        self.build_s = time.perf_counter() - t0
        self._compiled = False

    # -------------------------------------------------------------------------------- data
    def set_surrogate(self, t_star_s: np.ndarray) -> None:
        """Thesis method: parameters t* of the surrogate (5.43), ``q_j = (S_j / t*_j)^2``."""
        lengths = self.data.s_m[self.data.min_time_nodes]
        q = (lengths / np.asarray(t_star_s, dtype=float)) ** 2
        # a mean of b never exceeds the largest b allowed: cap the (inactive) rows there, which
        # leaves the feasible set unchanged and keeps the rows well scaled for the solver
        self.q_param.value = np.minimum(q, 1.01 * float(self.data.b_upper.max()))

    # -------------------------------------------------------------------------------- solve
    def solve(self) -> tuple[Solution, SolveStats]:
        """Solve with Clarabel; return the checked solution and its timings.

        Raises
        ------
        InfeasibleError
            The solver proved the problem infeasible.
        SolverError
            Any other non-optimal status (inaccurate, iteration limit, numerical failure), or a
            returned solution violating a constraint beyond :data:`RESIDUAL_TOLERANCE`.
        """
        t0 = time.perf_counter()
        try:
            with warnings.catch_warnings():
                # an inaccurate status is raised below as SolverError, not printed as a warning
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.solve(solver=cp.CLARABEL, **CLARABEL_OPTIONS)
        except cp.error.SolverError as exc:
            raise SolverError(f"Clarabel failed: {exc}") from exc
        wall = time.perf_counter() - t0
        status = self.problem.status
        stats = self.problem.solver_stats
        solver_s = float(stats.solve_time or 0.0) if stats is not None else 0.0
        iters = int(stats.num_iters or 0) if stats is not None else 0
        if status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE):
            err = InfeasibleError(
                f"no admissible profile ({self.data.formulation} formulation): "
                + _infeasibility_hint(self.data)
            )
            err.status = Status.INFEASIBLE
            raise err
        if status != cp.OPTIMAL:
            err = SolverError(f"Clarabel returned status '{status}' (not optimal)")
            err.status = Status.INACCURATE if "inaccurate" in str(status) else Status.SOLVER_ERROR
            raise err
        b, _w, tl, tr, fyf, fm, _t = self._vars
        sol = Solution(
            b=np.clip(b.value, self.data.b_lower, self.data.b_upper),
            torque_left_nm=tl.value * _SCALE,
            torque_right_nm=tr.value * _SCALE,
            nose_force_n=fyf.value * _SCALE,
            main_force_n=fm.value * _SCALE,
            objective=float(self.problem.value),
        )
        check_solution(self.data, sol)
        compile_s = max(wall - solver_s, 0.0)
        self._compiled = True
        return sol, SolveStats(self.build_s, compile_s, solver_s, wall, iters)


def _feasible(data: ProblemData) -> bool:
    """Whether a relaxed variant of the problem solves (for the diagnosis of infeasibility)."""
    try:
        CvxpyModel(data).solve()
    except (InfeasibleError, SolverError):
        return False
    return True


def _infeasibility_hint(data: ProblemData) -> str:
    """Name the constraint group that makes ``data`` infeasible, by relaxing one at a time."""
    import dataclasses

    if data.min_time_nodes.size:
        return "the linearised minimum-time rows cannot be met"
    if data.heat_limit is not None and _feasible(dataclasses.replace(data, heat_limit=None)):
        return (
            f"the heat limit E_h,max = {data.heat_limit:g} cannot be met on this route (without it "
            "a profile exists): every profile heats the motors more"
        )
    if data.formulation == "thesis":
        relaxed = dataclasses.replace(
            data,
            main_force_lower=np.full(data.n_segments, -2.0 * data.vehicle.main_force_max_n),
            main_force_upper=np.full(data.n_segments, 2.0 * data.vehicle.main_force_max_n),
            heat_limit=None,
        )
        if _feasible(relaxed):
            return (
                "with beta = 0 the main-gear lateral forces fixed by the path cannot be balanced by "
                "the nose gear and differential torque within their limits; the 'sideslip' "
                "formulation solves this route"
            )
    return "the torque, power, nose-force and speed limits cannot all be met"
