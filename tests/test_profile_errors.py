"""Bad input and failed solves give clear errors, never a solver traceback or a fake result."""

from __future__ import annotations

import numpy as np
import pytest

from etaxi_cosim import cli
from etaxi_cosim.errors import InfeasibleError, InputError, SolverError, UnknownNameError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile import model as model_mod
from etaxi_cosim.profile.model import CvxpyModel, check_solution
from etaxi_cosim.profile.problem import Solution, build_problem
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle

HEADER = "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,stop_s"


def route(tmp_path, rows):
    p = tmp_path / "r.csv"
    p.write_text(HEADER + "\n" + "\n".join(rows) + "\n")
    return p


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def test_unknown_aircraft_and_ets():
    with pytest.raises(UnknownNameError, match=r"unknown aircraft 'A999'.*A320"):
        load_vehicle("A999")
    with pytest.raises(UnknownNameError, match="unknown ets"):
        load_vehicle("A320", "ETS-9")


def test_curve_tighter_than_the_tyres_allow(tmp_path, vehicle):
    path = path_from_route_table(route(tmp_path, ["straight,50,,,5,5,", "curve,5,3,,0.5,2,"]))
    with pytest.raises(InfeasibleError, match=r"radius 3\.0 m.*after end of row 2.*any speed"):
        optimise(path, vehicle)


def test_thesis_formulation_stop_in_curve_is_named(tmp_path, vehicle):
    path = path_from_route_table(
        route(tmp_path, ["straight,100,,,10,8,", "curve,50,150,10,2,8,20", "curve,50,150,10,2,8,"])
    )
    with pytest.raises(InfeasibleError, match=r"thesis formulation.*radius 150\.0 m.*sideslip"):
        optimise(path, vehicle, formulation="thesis")
    # the default formulation stops there
    prof = optimise(path, vehicle)
    assert prof.stop.sum() == 1


def test_heat_limit_too_tight_is_reported(tmp_path, vehicle):
    path = path_from_route_table(route(tmp_path, ["straight,400,,,20,8,"]))
    with pytest.raises(InfeasibleError, match="heat limit"):
        optimise(path, vehicle, heat_limit=1e-3)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"cost": "speed"}, "cost"),
        ({"cost": 1.5}, "epsilon"),
        ({"formulation": "magic"}, "formulation"),
        ({"min_time_method": "guess"}, "min_time_method"),
        ({"heat_limit": -1.0}, "heat_limit"),
    ],
)
def test_bad_settings(tmp_path, vehicle, kwargs, field):
    path = path_from_route_table(route(tmp_path, ["straight,100,,,10,8,"]))
    with pytest.raises(InputError) as exc:
        optimise(path, vehicle, **kwargs)
    assert exc.value.field == field


def test_unknown_backend(tmp_path, vehicle):
    path = path_from_route_table(route(tmp_path, ["straight,100,,,10,8,"]))
    with pytest.raises(UnknownNameError, match="cvxpy"):
        optimise(path, vehicle, backend="nope")


def test_solver_iteration_limit_is_not_passed_off(tmp_path, vehicle, monkeypatch):
    path = path_from_route_table(route(tmp_path, ["straight,300,,,10,8,", "curve,100,200,20,2,8,"]))
    monkeypatch.setitem(model_mod.CLARABEL_OPTIONS, "max_iter", 3)
    with pytest.raises(SolverError, match="not optimal") as exc:
        optimise(path, vehicle)
    assert exc.value.status.value in ("inaccurate", "solver_error")


def test_residual_check_rejects_violations(tmp_path, vehicle):
    path = path_from_route_table(route(tmp_path, ["straight,100,,,10,8,"]))
    data = build_problem(path, vehicle)
    sol, _ = CvxpyModel(data).solve()
    bad = Solution(
        b=sol.b,
        torque_left_nm=sol.torque_left_nm + 50.0,  # breaks the longitudinal balance by ~100 N
        torque_right_nm=sol.torque_right_nm,
        nose_force_n=sol.nose_force_n,
        main_force_n=sol.main_force_n,
    )
    with pytest.raises(SolverError, match="eom_longitudinal"):
        check_solution(data, bad)


def test_cli_reports_one_line(tmp_path, capsys):
    bad = route(tmp_path, ["straight,100,,,0,8,"])
    assert cli.main(["profile", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "row 2" in err and "step_m" in err and "Traceback" not in err


def test_cli_writes_json(tmp_path, capsys):
    good = route(tmp_path, ["straight,200,,,10,8,", "curve,60,-80,10,2,6,"])
    out = tmp_path / "out" / "p.json"
    assert cli.main(["profile", str(good), "--cost", "time", "--json", str(out)]) == 0
    from etaxi_cosim.profile.result import Profile

    prof = Profile.from_json(out)
    assert prof.epsilon == 1.0 and np.all(np.abs(prof.v_mps) <= prof.speed_limit_mps + 1e-4)


def test_cli_unknown_aircraft(tmp_path, capsys):
    good = route(tmp_path, ["straight,200,,,10,8,"])
    assert cli.main(["profile", str(good), "--aircraft", "Concorde"]) == 2
    assert "unknown aircraft" in capsys.readouterr().err


def test_table_5_1_route_has_no_problem():
    # the shipped route is valid (guards the data file)
    path = path_from_route_table(FLEETS_DIR / "routes" / "thesis_table_5_1.csv")
    assert path.n_nodes > 700


def test_infeasible_thesis_balance_is_named(vehicle):
    path = path_from_route_table(FLEETS_DIR / "routes" / "thesis_table_5_1.csv")
    weak_nose = vehicle.replace(nose_force_limit_n=500.0)
    # the speed window passes the pre-check; the yaw balance cannot: the solver proves
    # infeasibility and the relaxation names the fixed main-gear forces
    with pytest.raises(InfeasibleError, match="main-gear lateral forces fixed by the path"):
        optimise(path, weak_nose, formulation="thesis")
