"""The fast path agrees with the cvxpy reference model: objective and profile, every formulation.

Two independent implementations of problem (5.37): :class:`~etaxi_cosim.profile.model.CvxpyModel`
(cvxpy canonicalisation of the readable model) and :mod:`etaxi_cosim.profile.fast` (controls
eliminated, rows pruned, assembled with scipy.sparse), plus the exact LP of the time-optimal case
(:mod:`etaxi_cosim.profile.timeopt`) and the fast minimum-time sequence
(:mod:`etaxi_cosim.profile.mintime_fast`).
"""

from __future__ import annotations

import numpy as np
import pytest

from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile import mintime_fast
from etaxi_cosim.profile.fast import FastModel, solve_fast
from etaxi_cosim.profile.mintime import solve_exact
from etaxi_cosim.profile.model import CvxpyModel, check_solution
from etaxi_cosim.profile.problem import build_problem, cost_terms, heat_integrals
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.timeopt import lattice_rows, solve_time_optimal_lp
from etaxi_cosim.profile.vehicle import load_vehicle

ROUTES = FLEETS_DIR / "routes"
HEADER = "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,stop_s,min_time_s,reverse"
# Both backends solve the same convex problem to Clarabel's 1e-8 gap: objectives agree to 1e-6
# relative (solver tolerances, not model differences, set the margin).
OBJ_RTOL = 1e-6
# The optimal speed profile is unique (strictly convex time cost in b); interior-point
# solutions of the two assemblies agree far below 1e-3 m/s.
V_ATOL_MPS = 1e-3


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def _route(tmp_path_factory, name, rows):
    p = tmp_path_factory.mktemp("routes") / name
    p.write_text(HEADER + "\n" + "\n".join(rows) + "\n")
    return path_from_route_table(p)


@pytest.fixture(scope="module")
def short_route(tmp_path_factory):
    """1.9 km: straights, a left and a right curve with clothoids (both formulations feasible)."""
    return _route(
        tmp_path_factory,
        "short.csv",
        [
            "straight,300,,,20,15,,,",
            "curve,200,250,20,2,10,,,",
            "straight,600,,,20,15,,,",
            "curve,100,-100,30,2,10,,,",
            "straight,300,,,20,15,,,",
            "curve,100,200,20,2,10,,,",
            "straight,200,,,20,15,,,",
        ],
    )


@pytest.fixture(scope="module")
def stop_route(tmp_path_factory):
    """A stop on a straight, a slow tight 40 m turn, a pushback leg first (sideslip only)."""
    return _route(
        tmp_path_factory,
        "stops.csv",
        [
            "straight,40,,,4,2,5,,true",
            "straight,300,,,20,12,30,,",
            "curve,60,40,15,2,4,,,",
            "straight,400,,,20,12,,,",
        ],
    )


def _compare(data, fast_sol, ref_sol, v_atol=V_ATOL_MPS):
    check_solution(data, fast_sol)
    assert fast_sol.objective == pytest.approx(ref_sol.objective, rel=OBJ_RTOL)
    dv = np.abs(np.sqrt(fast_sol.b) - np.sqrt(ref_sol.b))
    assert dv.max() < v_atol
    if v_atol > V_ATOL_MPS:
        return  # flat optimum: torques follow the (non-unique) speed profile
    # the torque sum is fixed by b (longitudinal balance); individual torques are unique in the
    # thesis formulation only (sideslip: F_m trades against differential torque)
    tsum = fast_sol.torque_left_nm + fast_sol.torque_right_nm
    tsum_ref = ref_sol.torque_left_nm + ref_sol.torque_right_nm
    assert np.abs(tsum - tsum_ref).max() < 5.0  # N m: b agrees to ~1e-6, R m a to a few N m
    if data.formulation == "thesis":
        assert np.abs(fast_sol.torque_left_nm - ref_sol.torque_left_nm).max() < 5.0
        assert np.abs(fast_sol.nose_force_n - ref_sol.nose_force_n).max() < 5.0


@pytest.mark.parametrize("formulation", ["thesis", "sideslip"])
@pytest.mark.parametrize(
    "epsilon,heat_fraction", [(1.0, None), (0.0, None), (0.0, 0.8), (1.0, 0.8), (0.5, None)]
)
def test_fast_agrees_with_cvxpy(short_route, vehicle, formulation, epsilon, heat_fraction):
    data = build_problem(short_route, vehicle, formulation=formulation, epsilon=epsilon)
    if heat_fraction is not None:
        # a heat limit that binds: a fraction of the unlimited profile's larger heat integral
        free, _ = FastModel(data).solve()
        limit = heat_fraction * max(heat_integrals(data, free))
        data = build_problem(
            short_route, vehicle, formulation=formulation, epsilon=epsilon, heat_limit=limit
        )
    ref, _ = CvxpyModel(data).solve()
    sol, stats = FastModel(data, min_time_mode="none").solve()
    assert stats.status == "Solved"
    _compare(data, sol, ref)
    if heat_fraction is not None:
        assert max(heat_integrals(data, sol)) == pytest.approx(data.heat_limit, rel=1e-5)
        assert cost_terms(data, sol)["travel_time_s"] > cost_terms(data, free)["travel_time_s"]


@pytest.mark.parametrize("formulation", ["thesis", "sideslip"])
def test_fast_agrees_with_cvxpy_table_5_1_heat_limited(vehicle, formulation):
    path = path_from_route_table(ROUTES / "thesis_table_5_1.csv")
    data = build_problem(path, vehicle, formulation=formulation, epsilon=0.0, heat_limit=13.0)
    ref, _ = CvxpyModel(data).solve()
    sol, _ = solve_fast(data)
    _compare(data, sol, ref)


def test_fast_agrees_with_cvxpy_on_stops_pushback_and_slow_turn(stop_route, vehicle):
    data = build_problem(stop_route, vehicle, formulation="sideslip", epsilon=0.0)
    ref, _ = CvxpyModel(data).solve()
    sol, _ = solve_fast(data)
    _compare(data, sol, ref)
    # stop speeds and the 4 m/s turn are respected
    assert np.sqrt(sol.b[data.b_upper <= 0.01 + 1e-12]).max() <= 0.1 + 1e-9


def test_iterative_refinement_off_changes_nothing(short_route, vehicle):
    data = build_problem(short_route, vehicle, formulation="sideslip", epsilon=0.0, heat_limit=2.0)
    off, _ = FastModel(data).solve()
    on, _ = FastModel(data, settings={"iterative_refinement_enable": True}).solve()
    assert off.objective == pytest.approx(on.objective, rel=1e-8)
    assert np.abs(np.sqrt(off.b) - np.sqrt(on.b)).max() < 1e-4


@pytest.mark.parametrize(
    "route,formulation",
    [("short", "sideslip"), ("table", "thesis"), ("table", "sideslip"), ("stops", "sideslip")],
)
def test_time_optimal_lp_is_the_conic_optimum(short_route, stop_route, vehicle, route, formulation):
    path = {
        "short": short_route,
        "stops": stop_route,
        "table": path_from_route_table(ROUTES / "thesis_table_5_1.csv"),
    }[route]
    data = build_problem(path, vehicle, formulation=formulation, epsilon=1.0)
    _, _, closed = lattice_rows(data)
    assert closed  # the condition holds for these routes (module notes of timeopt)
    lp = solve_time_optimal_lp(data)
    assert lp is not None
    sol, _ = lp
    ref, _ = CvxpyModel(data).solve()
    _compare(data, sol, ref)


def test_time_optimal_lp_fallback_equals_propagation(short_route, vehicle, monkeypatch):
    # the bound propagation finds the greatest element; with no sweeps allowed the LP must
    # return the same profile
    from etaxi_cosim.profile import timeopt

    data = build_problem(short_route, vehicle, formulation="sideslip", epsilon=1.0)
    prop, st = solve_time_optimal_lp(data)
    assert st.status == "Solved (propagation)"
    monkeypatch.setattr(timeopt, "MAX_SWEEPS", 0)
    lp, st_lp = solve_time_optimal_lp(data)
    assert st_lp.status == "Solved"
    assert lp.objective == pytest.approx(prop.objective, rel=OBJ_RTOL)
    assert np.abs(np.sqrt(lp.b) - np.sqrt(prop.b)).max() < V_ATOL_MPS


def test_time_optimal_lp_refuses_rows_with_two_positive_coefficients(short_route, vehicle):
    # thesis formulation, 100 m curve with a 10 m/s limit: the nose-force window bounds the
    # segment MEAN of b at about 65 (m/s)^2 < 100 -- a row with two positive coefficients that
    # is not redundant, so the LP form does not apply ...
    data = build_problem(short_route, vehicle, formulation="thesis", epsilon=1.0)
    _, _, closed = lattice_rows(data)
    assert not closed
    assert solve_time_optimal_lp(data) is None
    # ... and the fast backend falls back to the cone program, still agreeing with cvxpy
    out = mintime_fast.fast_backend(data, "exact")
    ref, _ = CvxpyModel(data).solve()
    _compare(data, out.solution, ref)


def _min_time_path(name):
    return path_from_route_table(ROUTES / name)


@pytest.mark.parametrize("name", ["thesis_5_5_3_two_points.csv", "thesis_5_5_3_three_points.csv"])
def test_fast_min_times_exact(vehicle, name):
    path = _min_time_path(name)
    data = build_problem(path, vehicle, formulation="sideslip", epsilon=0.0)
    out, report = mintime_fast.solve_exact_fast(data)
    check_solution(data, out.solution)
    err = np.array(report.errors_s)
    assert np.all(err >= -1e-3)  # every minimum time met
    # binding ones within 0.1 s: at least the last (the route is too fast for it otherwise)
    assert err[-1] <= 0.1
    # the first solve (the relaxation) bounds the true optimum from below: the returned cost is
    # within 0.1 % of the converged optimum
    assert report.gap <= 1e-3
    assert report.solves <= 3
    # the cvxpy sequence (conservative tangents from the unconstrained profile) converges to the
    # same optimum; both stop within 0.1 % of it (their cost criterion), so they agree to that
    ref = solve_exact(data)
    assert out.solution.objective == pytest.approx(ref.solution.objective, rel=1e-3)
    assert out.solution.objective >= report.lower_bound


def test_min_time_resolve_by_data_update_equals_fresh_model(vehicle):
    path = _min_time_path("thesis_5_5_3_two_points.csv")
    data = build_problem(path, vehicle, formulation="sideslip", epsilon=0.0)
    model = FastModel(data)
    model.solve()
    new_times = data.min_time_s + 20.0
    upd, _ = model.update_min_times(new_times).solve()
    fresh, _ = FastModel(data.with_min_times(data.min_time_nodes, new_times)).solve()
    assert upd.objective == pytest.approx(fresh.objective, rel=1e-7)
    # the relaxation's optimum is flat in where the "fake" time sits: speeds agree loosely
    assert np.abs(np.sqrt(upd.b) - np.sqrt(fresh.b)).max() < 0.05


def test_optimise_with_fast_backend(vehicle):
    path = _min_time_path("thesis_5_5_3_two_points.csv")
    prof = optimise(path, vehicle, cost="fuel", min_time_method="exact", backend="fast")
    assert prof.backend == "fast"
    assert prof.solves <= 3
    assert all(e >= -1e-3 for e in prof.passing_time_errors_s)
    assert prof.solver_time_s <= prof.wall_time_s


def test_fast_tangent_and_surrogate_rows_match_cvxpy(vehicle):
    # the min-time row forms of the cvxpy model, on the fast model: same data, same optimum
    from etaxi_cosim.profile.mintime import passing_time_tangents, segment_time_slopes

    path = _min_time_path("thesis_5_5_3_two_points.csv")
    data = build_problem(path, vehicle, formulation="sideslip", epsilon=0.0)
    free, _ = FastModel(data, min_time_mode="none").solve()
    point = np.maximum(free.b * 0.8, 1e-4)
    times, grad = passing_time_tangents(data, point)
    rhs = data.min_time_s - times + grad @ point
    ref, _ = CvxpyModel(
        data, min_time_mode="exact", linearisation=(*segment_time_slopes(data, point), rhs)
    ).solve()
    # with minimum-time rows the fuel optimum is nearly flat in where the slowdown happens
    # (idle fuel dominates): objectives agree to 1e-6, speeds only to a few cm/s
    v_atol = 0.05
    fast = FastModel(data, min_time_mode="exact")
    fast.set_linearised_min_times(grad, rhs)
    sol, _ = fast.solve()
    _compare(data, sol, ref, v_atol)
    # thesis surrogate (5.43) with the same parameters t*
    t_star = data.min_time_s * 0.97
    cm = CvxpyModel(data, min_time_mode="thesis")
    cm.set_surrogate(t_star)
    ref2, _ = cm.solve()
    fm = FastModel(data, min_time_mode="thesis")
    fm.set_surrogate(t_star)
    sol2, _ = fm.solve()
    _compare(data, sol2, ref2, v_atol)
    # and a re-solve with other parameters by data update
    cm.set_surrogate(t_star * 1.02)
    fm.set_surrogate(t_star * 1.02)
    _compare(data, fm.solve()[0], cm.solve()[0], v_atol)
