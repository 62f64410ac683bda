"""The convex time-optimal profile agrees with TOPP-RA (an independent, specialised algorithm).

TOPP-RA (:mod:`etaxi_cosim.profile.topp`) derives its constraints itself from the path and the
vehicle (not from :mod:`etaxi_cosim.profile.problem`'s coefficient arrays), either with the
segment discretisation of the convex problem (controls on segments, lateral and yaw balance on
the segment mean of b, power limit at both ends) or collocated at the nodes as printed in thesis
eq. (5.37). Same torque, power (same b_P, k_P) and nose-force limits, thesis formulation, no heat
limit. Issue 2, section 5: the travel times agree within 1 %.
"""

from __future__ import annotations

import numpy as np
import pytest

from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile.mintime_fast import fast_backend
from etaxi_cosim.profile.problem import build_problem, cost_terms
from etaxi_cosim.profile.vehicle import load_vehicle

pytest.importorskip("toppra", reason="toppra is a development dependency (pip install -e .[dev])")

from etaxi_cosim.profile.topp import toppra_time_optimal  # noqa: E402

HEADER = "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,stop_s"


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def _routes(tmp_path_factory):
    d = tmp_path_factory.mktemp("topp")
    stop = d / "stop.csv"
    stop.write_text(
        HEADER
        + "\n"
        + "\n".join(
            [
                "straight,400,,,20,12,20",
                # (TOPP-RA's seidel wrapper finds a stop directly at a clothoid start
                # "not controllable"; a straight between them avoids that numerical failure)
                "straight,200,,,20,12,",
                "curve,150,300,25,2,9,",
                "straight,500,,,20,12,",
                "curve,80,-150,30,2,8,",
                "straight,300,,,10,12,",
            ]
        )
        + "\n"
    )
    return {
        "table_5_1": FLEETS_DIR / "routes" / "thesis_table_5_1.csv",
        "stop_and_curves": stop,
    }


@pytest.fixture(scope="module")
def routes(tmp_path_factory):
    return _routes(tmp_path_factory)


def _ours_and_toppra(path, vehicle, discretisation):
    data = build_problem(path, vehicle, formulation="thesis", epsilon=1.0)
    ours = fast_backend(data, "exact").solution
    ours_time = cost_terms(data, ours)["travel_time_s"] - data.stop_time_s
    ref = toppra_time_optimal(
        data.path,
        vehicle,
        power_b_p_m2ps2=data.power.b_p,
        power_k_p_nmspm2=data.power.k_p,
        discretisation=discretisation,
    )
    assert "Ok" in ref.return_code
    return data, ours, ours_time, ref


@pytest.mark.parametrize("name", ["table_5_1", "stop_and_curves"])
def test_time_optimal_travel_time_agrees_with_toppra(routes, vehicle, name):
    path = path_from_route_table(routes[name])
    data, ours, ours_time, ref = _ours_and_toppra(path, vehicle, "segment")
    assert ours_time == pytest.approx(ref.travel_time_s, rel=0.01)  # issue 2's criterion
    # with TOPP-RA given the segment discretisation of problem.py, the two independent
    # implementations solve the same discrete problem: only solver tolerances separate them
    assert ours_time == pytest.approx(ref.travel_time_s, rel=1e-5)
    assert np.abs(np.sqrt(ours.b) - ref.v_mps).max() < 1e-3  # m/s


def test_node_collocated_toppra_within_one_percent_on_table_5_1(routes, vehicle):
    # TOPP-RA collocated at the nodes as printed in (5.37): a different discretisation of the
    # same continuous problem, O(step) apart
    path = path_from_route_table(routes["table_5_1"])
    _, _, ours_time, ref = _ours_and_toppra(path, vehicle, "node")
    assert ours_time == pytest.approx(ref.travel_time_s, rel=0.01)


def test_toppra_respects_the_speed_limits(routes, vehicle):
    path = path_from_route_table(routes["stop_and_curves"])
    data = build_problem(path, vehicle, formulation="thesis", epsilon=1.0)
    ref = toppra_time_optimal(
        data.path, vehicle, power_b_p_m2ps2=data.power.b_p, power_k_p_nmspm2=data.power.k_p
    )
    assert np.all(ref.v_mps <= path.speed_limit_mps + 1e-6)
    assert ref.v_mps[0] == pytest.approx(0.1) and ref.v_mps[-1] == pytest.approx(0.1, abs=1e-3)
