"""The cvxpy reference model of eq. 5.37: constraints, time, monotonic effects, formulations."""

from __future__ import annotations

import json

import numpy as np
import pytest

from etaxi_cosim.errors import InfeasibleError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import STOP_SPEED_MPS, path_from_route_table
from etaxi_cosim.profile.model import RESIDUAL_TOLERANCE, CvxpyModel
from etaxi_cosim.profile.problem import build_problem, constraint_residuals
from etaxi_cosim.profile.result import Profile
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle

TABLE_5_1 = FLEETS_DIR / "routes" / "thesis_table_5_1.csv"
HEADER = "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,stop_s,reverse"


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


@pytest.fixture(scope="module")
def table_path():
    return path_from_route_table(TABLE_5_1)


def write(tmp_path, rows, name="route.csv"):
    p = tmp_path / name
    p.write_text(HEADER + "\n" + "\n".join(rows) + "\n")
    return p


@pytest.fixture(scope="module")
def heat_limited(table_path, vehicle):
    """Fuel-optimal profiles with a binding heat limit, both formulations."""
    return {
        f: optimise(table_path, vehicle, cost="fuel", heat_limit=13.0, formulation=f)
        for f in ("thesis", "sideslip")
    }


@pytest.mark.parametrize("formulation", ["thesis", "sideslip"])
def test_constraints_hold_on_returned_solutions(table_path, vehicle, formulation):
    data = build_problem(table_path, vehicle, epsilon=0.0, heat_limit=13.0, formulation=formulation)
    sol, _ = CvxpyModel(data).solve()
    res = constraint_residuals(data, sol)
    for key, value in res.items():
        assert value <= RESIDUAL_TOLERANCE[key], key


@pytest.mark.parametrize("formulation", ["thesis", "sideslip"])
def test_profile_arrays_respect_limits(heat_limited, vehicle, formulation):
    prof = heat_limited[formulation]
    tmax = vehicle.motor_torque_max_nm
    for tq in (prof.torque_left_nm, prof.torque_right_nm):
        assert np.abs(tq).max() <= tmax * (1 + 1e-6)
        # affine power limit (5.30) at the node speeds (controls apply from their node on)
        lim = prof.power_limit
        line = tmax + lim["k_p"] * (lim["b_p"] - prof.v_mps**2)
        assert np.all(np.abs(tq[:-1]) <= line[:-1] + 0.5)
    # the line stays within its stated relative error of the 75 kW hyperbola
    p_motor = np.abs(prof.torque_left_nm) * np.abs(prof.v_mps) / vehicle.wheel_radius_m
    assert (
        p_motor.max() <= vehicle.motor_power_max_w * (1 + prof.power_limit["max_power_excess"]) + 1
    )
    # heat integrals within E_h,max (Clarabel feasibility tolerance)
    assert max(prof.heat_integral) <= 13.0 + 1e-4
    # speed limits and the 0.1 m/s start/end speed
    assert np.all(np.abs(prof.v_mps) <= prof.speed_limit_mps + 1e-4)
    assert prof.v_mps[0] == pytest.approx(STOP_SPEED_MPS, abs=1e-6)
    assert prof.v_mps[-1] == pytest.approx(STOP_SPEED_MPS, abs=1e-6)
    # nose-gear force window
    assert np.abs(prof.nose_force_n).max() <= vehicle.nose_force_max_n + 1.0


def test_time_recomputed_from_speed_matches(heat_limited):
    for prof in heat_limited.values():
        s, v = prof.s_m, np.abs(prof.v_mps)
        # constant acceleration between nodes: b linear in s, a = (v2^2 - v1^2) / (2 ds),
        # dt = (v2 - v1) / a (or ds / v when a = 0) -- written independently of (5.41)
        ds = np.diff(s)
        acc = (v[1:] ** 2 - v[:-1] ** 2) / (2 * ds)
        with np.errstate(divide="ignore", invalid="ignore"):
            dt = np.where(np.abs(acc) > 1e-12, (v[1:] - v[:-1]) / acc, ds / v[:-1])
        total = dt.sum() + sum(d for _, d in prof.stops)
        # rel 1e-6: (v2 - v1) / a loses digits to cancellation on near-constant-speed segments
        assert total == pytest.approx(prof.travel_time_s, rel=1e-6)
        assert prof.t_s[-1] == pytest.approx(prof.travel_time_s, rel=1e-9)
        assert np.all(np.diff(prof.t_s) > 0)


def test_fuel_terms(heat_limited, vehicle):
    for prof in heat_limited.values():
        assert prof.fuel_kg >= vehicle.apu_idle_fuel_flow_kgps * prof.travel_time_s
        assert prof.fuel_idle_kg == pytest.approx(
            vehicle.apu_idle_fuel_flow_kgps * prof.travel_time_s
        )
        assert prof.fuel_kg == pytest.approx(prof.fuel_idle_kg + prof.fuel_power_kg)
        # power fuel = c1 * positive wheel work, at least the rolling-resistance work
        assert prof.drive_energy_j >= vehicle.rolling_force_n * prof.s_m[-1] * (1 - 1e-6)


def test_tighter_heat_limit_never_shortens_time(table_path, vehicle):
    free = optimise(table_path, vehicle, cost="time")
    h_free = max(free.heat_integral)
    times = [free.travel_time_s]
    for frac in (0.97, 0.93, 0.9):
        prof = optimise(table_path, vehicle, cost="time", heat_limit=frac * h_free)
        assert max(prof.heat_integral) <= frac * h_free + 1e-4
        times.append(prof.travel_time_s)
    # each tighter limit is a subset of the feasible set: time cannot decrease (solver tolerance)
    assert all(b >= a - 1e-3 for a, b in zip(times, times[1:], strict=False))
    assert times[-1] > times[0] + 1.0  # and the limit does bind


def test_time_and_fuel_optima_are_consistent(table_path, vehicle):
    t = optimise(table_path, vehicle, cost="time")
    c = optimise(table_path, vehicle, cost="fuel")
    # each profile is optimal for its own cost (to the solver's tolerance)
    assert t.travel_time_s <= c.travel_time_s + 1e-3
    assert c.fuel_kg <= t.fuel_kg + 1e-5
    # thesis 5.4.3: the fuel optimum is only marginally slower
    assert c.travel_time_s < 1.02 * t.travel_time_s


def test_sideslip_solves_slow_tight_turn_with_stop(tmp_path, vehicle):
    route = write(
        tmp_path,
        [
            "straight,100,,,10,8,,",
            "curve,23.56,30,5,1,4,30,",  # 45 deg of a 30 m turn at 4 m/s, then a 30 s stop
            "curve,23.56,30,5,1,4,,",
            "straight,150,,,10,8,,",
        ],
    )
    path = path_from_route_table(route)
    prof = optimise(path, vehicle, cost="fuel")
    k_stop = path.node_index(path.stops[0][0])
    assert abs(prof.v_mps[k_stop]) <= STOP_SPEED_MPS + 1e-6
    assert prof.stop[k_stop]
    assert np.abs(prof.v_mps[(np.abs(prof.curvature_1pm) > 0.03)]).max() <= 4.0 + 1e-4
    # the 30 s stop is part of the travel time and of the passing times after it
    t_move = prof.travel_time_s - 30.0
    assert t_move > 0 and prof.t_s[-1] == pytest.approx(prof.travel_time_s)
    # the main-gear tyres carry the turn: force within saturation, sideslip reported
    assert np.abs(prof.main_force_n).max() <= 2 * vehicle.main_force_max_n + 1
    assert np.abs(prof.sideslip_rad).max() > 0.01
    # steering about the kinematic angle arctan(wheelbase / R) in the arc at low speed
    arc = np.abs(prof.curvature_1pm - 1 / 30) < 1e-9
    assert np.median(prof.steer_rad[arc]) == pytest.approx(np.arctan(12.7 / 30), abs=0.05)
    # the thesis formulation cannot drive this curve at 4 m/s and says where
    with pytest.raises(
        InfeasibleError, match=r"thesis formulation.*curve of radius.*after end of row 2.*sideslip"
    ):
        optimise(path, vehicle, formulation="thesis")


def test_pushback_profile_is_signed(tmp_path, vehicle):
    route = write(
        tmp_path,
        [
            "straight,20,,,2,1.5,,true",
            "curve,31.4159,20,0,1,1.5,10,true",
            "straight,200,,,10,8,,false",
        ],
    )
    path = path_from_route_table(route)
    prof = optimise(path, vehicle)
    rev = prof.reverse
    assert rev.any()
    assert np.all(prof.v_mps[rev] <= 0) and np.all(prof.v_mps[~rev] >= 0)
    # pushing back accelerates backwards: negative torque at the start (section 5.6.4)
    assert prof.torque_left_nm[0] < 0 and prof.torque_right_nm[0] < 0
    assert np.all(np.abs(prof.v_mps[rev]) <= 1.5 + 1e-4)


def test_profile_json_round_trip(heat_limited, tmp_path):
    prof = heat_limited["sideslip"]
    out = tmp_path / "p.json"
    prof.to_json(out)
    d = json.loads(out.read_text())
    for key in (
        "travel_time_s",
        "fuel_kg",
        "fuel_idle_kg",
        "fuel_power_kg",
        "heat_integral",
        "passing_times_s",
        "solves",
        "solver_time_s",
        "wall_time_s",
        "status",
        "profile",
    ):
        assert key in d
    assert len(d["heat_integral"]) == 2
    for arr in ("s_m", "t_s", "v_mps", "torque_left_nm", "torque_right_nm", "steer_rad"):
        assert len(d["profile"][arr]) == len(prof.s_m)
    back = Profile.from_json(out)
    assert back.travel_time_s == prof.travel_time_s
    np.testing.assert_array_equal(back.v_mps, prof.v_mps)
    assert back.to_frame().shape[0] == len(prof.s_m)


def test_stops_survive_replaced_speed_limits(tmp_path, vehicle):
    import dataclasses

    route = write(
        tmp_path,
        ["straight,30,,,2,1.5,,true", "straight,150,,,10,8,,false"],
    )
    path = path_from_route_table(route)
    # a caller (e.g. the day run) may overwrite the limits: the cusp stays a stop
    path = dataclasses.replace(path, speed_limit_mps=np.full(path.n_nodes, 6.0))
    prof = optimise(path, vehicle)
    k = int(np.flatnonzero(prof.stop)[0])
    assert abs(prof.v_mps[k]) <= STOP_SPEED_MPS + 1e-6


def test_polyline_route_with_slow_turn_and_stop(vehicle):
    from etaxi_cosim.path import path_from_polyline

    # an L-shaped taxiway polyline (as from a SUMO lane shape) with a 3 m/s limit in the bend
    x = np.array([0.0, 150.0, 200.0, 200.0])
    y = np.array([0.0, 0.0, 50.0, 200.0])
    path = path_from_polyline(
        x, y, [8.0, 3.0, 3.0, 8.0], step_m=2.0, stops=[(170.0, 20.0)], smoothing_m=8.0
    )
    prof = optimise(path, vehicle)
    assert prof.stop.sum() == 1
    assert np.all(np.abs(prof.v_mps) <= prof.speed_limit_mps + 1e-4)
    assert prof.travel_time_s > 20.0 + path.length_m / 8.0


def test_deterministic(tmp_path, vehicle):
    route = write(tmp_path, ["straight,200,,,10,8,,", "curve,60,-80,10,2,6,,"])
    path = path_from_route_table(route)
    a = optimise(path, vehicle, heat_limit=2.0)
    b = optimise(path, vehicle, heat_limit=2.0)
    np.testing.assert_array_equal(a.v_mps, b.v_mps)
    np.testing.assert_array_equal(a.torque_left_nm, b.torque_left_nm)
    assert a.fuel_kg == b.fuel_kg
