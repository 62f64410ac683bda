"""Minimum passing times (thesis 5.5): exact sequential linearisation and the thesis search."""

from __future__ import annotations

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile.mintime import EXACT_TOLERANCE_S, THESIS_WINDOW_S, passing_time_tangents
from etaxi_cosim.profile.problem import build_problem
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle

TWO = FLEETS_DIR / "routes" / "thesis_5_5_3_two_points.csv"


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


@pytest.fixture(scope="module")
def two_points(vehicle):
    path = path_from_route_table(TWO)
    return {
        "path": path,
        "free": optimise(path.with_min_times([]), vehicle),
        "exact": optimise(path, vehicle, min_time_method="exact"),
        "thesis": optimise(path, vehicle, min_time_method="thesis"),
    }


def test_unconstrained_profile_passes_too_early(two_points):
    free, path = two_points["free"], two_points["path"]
    # the examples make sense only if the minimum times bind
    for s, t_min in path.min_times:
        assert free.t_s[path.node_index(s)] < t_min - 10


def test_exact_meets_every_minimum_time_within_tolerance(two_points):
    prof = two_points["exact"]
    errors = np.array(prof.passing_time_errors_s)
    assert np.all(errors >= -1e-3)  # conservative linearisation: never early
    # the last waypoint binds (it fixes the pace); it is met within 0.1 s
    assert errors[-1] <= EXACT_TOLERANCE_S
    # reported: one history row per solve, ending at the final errors
    assert prof.solves == len(prof.min_time_history_s) >= 2
    np.testing.assert_allclose(prof.min_time_history_s[-1], errors, atol=1e-9)
    # passing times are the profile's times at the waypoints
    for s, t in zip(prof.min_time_positions_m, prof.passing_times_s, strict=True):
        assert prof.t_s[np.argmin(np.abs(prof.s_m - s))] == pytest.approx(t)


def test_thesis_method_window(two_points):
    prof = two_points["thesis"]
    lo, hi = THESIS_WINDOW_S
    for e, t_star in zip(prof.passing_time_errors_s, prof.min_time_parameters_s, strict=True):
        # section 5.5.2: error within [0, 1] s, or met anyway with the parameter deactivated
        assert (lo - 1e-6 <= e <= hi + 1e-6) or (t_star == 1.0 and e >= lo - 1e-6)
    assert prof.solves == len(prof.min_time_history_s)


def test_minimum_times_cost_fuel_and_exact_is_not_worse(two_points):
    free, exact, thesis = two_points["free"], two_points["exact"], two_points["thesis"]
    # slowing down to meet the minimum times costs idle fuel (section 5.5: APU idle dominates)
    assert exact.fuel_kg > free.fuel_kg
    assert exact.travel_time_s > free.travel_time_s
    # the exact method reaches the minimum times with less margin, so at most the thesis's fuel
    # (0.05 %: both are solutions of different restrictions of the same non-convex problem)
    assert exact.fuel_kg <= thesis.fuel_kg * (1 + 5e-4)


def test_tangent_is_a_lower_bound_of_the_passing_time(two_points, vehicle):
    data = build_problem(two_points["path"], vehicle)
    b0 = np.abs(two_points["free"].v_mps) ** 2
    t0, grad = passing_time_tangents(data, b0)
    rng = np.random.default_rng(1)
    for _ in range(5):
        b = np.clip(b0 * rng.uniform(0.3, 1.5, b0.size), 1e-4, None)
        t = data.passing_times_s(b)[data.min_time_nodes]
        # convexity of (5.41): the tangent never overestimates
        assert np.all(t >= t0 + grad @ (b - np.maximum(b0, 1e-4)) - 1e-9)


def test_stop_time_counts_towards_later_minimum_times(tmp_path, vehicle):
    route = tmp_path / "r.csv"
    route.write_text(
        "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,stop_s,min_time_s\n"
        "straight,200,,,10,8,40,\n"
        "straight,300,,,10,8,,160\n"
        "straight,100,,,10,8,,\n"
    )
    path = path_from_route_table(route)
    prof = optimise(path, vehicle)
    free = optimise(path.with_min_times([]), vehicle)
    k = path.node_index(500.0)
    assert free.t_s[k] < 150  # the minimum time binds
    # the stop's 40 s count inside the 160 s: met within the tolerance, not 40 s late
    assert prof.passing_times_s[0] >= 160 - 1e-3
    assert prof.passing_times_s[0] <= 160 + EXACT_TOLERANCE_S
    assert prof.t_s[k] == pytest.approx(prof.passing_times_s[0])


def test_exact_stopping_rule_is_within_0_1_percent_of_converged(two_points, vehicle, monkeypatch):
    from etaxi_cosim.profile import mintime

    # iterate much further: errors within 1 ms and objective changes below 1e-7
    monkeypatch.setattr(mintime, "EXACT_TOLERANCE_S", 1e-3)
    monkeypatch.setattr(mintime, "COST_RTOL", 1e-7)
    converged = optimise(two_points["path"], vehicle, min_time_method="exact")
    assert converged.solves >= two_points["exact"].solves
    # issue 2 goal: the default stopping rule costs at most 0.1 % against the converged optimum
    assert two_points["exact"].fuel_kg <= converged.fuel_kg * (1 + 1e-3)
    assert np.all(np.array(converged.passing_time_errors_s) >= -1e-3)


@pytest.mark.parametrize("backend", ["cvxpy", "fast"])
def test_min_time_tolerance_is_how_late_a_binding_time_may_be_passed(two_points, vehicle, backend):
    """``min_time_tol_s`` replaces the exact sequences' 0.1 s: a finer one iterates longer
    and meets the binding time within it, a coarser one stops sooner within it; none passes a
    minimum time early, and stopping sooner costs less than 0.1 % fuel here."""
    path = two_points["path"]

    def run(tol):
        return optimise(path, vehicle, min_time_method="exact", backend=backend, min_time_tol_s=tol)

    default, fine, loose = run(None), run(1e-3), run(0.5)
    assert loose.solves <= default.solves <= fine.solves
    assert loose.solves < fine.solves
    for prof, tol in ((fine, 1e-3), (default, 0.1), (loose, 0.5)):
        err = np.array(prof.passing_time_errors_s)
        assert np.all(err >= -1e-3)
        assert err.min() <= tol  # the binding one
    assert loose.fuel_kg == pytest.approx(fine.fuel_kg, rel=1e-3)
    with pytest.raises(InputError, match="minimum-time tolerance"):
        run(-1.0)
