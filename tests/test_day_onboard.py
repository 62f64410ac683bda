"""Day-run regressions of the onboard layer on SUMO-like movements (real profile, real simulation)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from etaxi_cosim.onboard.inputs import Movement
from etaxi_cosim.onboard.simulate import simulate
from etaxi_cosim.path import path_from_polyline
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle


def test_short_ets_departure_pushes_back_on_the_ets_while_the_engines_warm_up():
    """A taxi-out shorter than the engine warm-up (3 min, Table 7.7): the engines start during
    the pushback; engine thrust cannot push back, so the ETS must finish the pushback and the
    engines take over on the forward leg (before, the ETS was switched off mid-pushback and the
    aircraft rolled forward until the time limit)."""
    # 120 m pushed south (about 80 s at 1.5 m/s), then 300 m driven east
    x = np.array([0.0, 0.0, 0.0, 150.0, 300.0])
    y = np.array([120.0, 60.0, 0.0, 0.0, 0.0])
    rev = [True, True, False, False, False]
    path = path_from_polyline(
        x,
        y,
        [1.5, 1.5, 8.0, 8.0, 8.0],
        step_m=5.0,
        reverse=rev,
        smoothing_m=15.0,
        smooth_cusps=True,
        source="short departure",
    )
    veh = dataclasses.replace(load_vehicle("A320", "ETS-1.0"), mass_kg=64000.0)
    profile = optimise(path, veh, cost="fuel")
    assert profile.travel_time_s < 180.0  # shorter than the warm-up: engines start at once
    res = simulate(
        Movement(
            path=path,
            profile=profile,
            mode="ets",
            phase="out",
            aircraft="A320",
            ets="ETS-1.0",
            mass_kg=62000.0,
            warmup_s=180.0,
            flight="short departure",
        )
    )
    s = np.asarray(res.series["s_m"])
    assert s[-1] == pytest.approx(path.length_m, abs=2.0)  # it arrived
    s_cusp = path.stops[0][0]
    off = [e for e in res.events if e["event"] == "ETS off"]
    running = [e for e in res.events if e["event"] == "engines running"]
    assert running and off
    # the engines ran before the pushback ended (the case of the regression) ...
    t = np.asarray(res.series["t_s"])
    t_cusp = float(t[np.flatnonzero(s >= s_cusp - 0.5)[0]])
    assert running[0]["t_s"] < t_cusp
    # ... and the ETS handed over only at the end of the pushback (the event's value is the
    # path position; the cusp is a stop, left within the log step)
    assert off[0]["value"] >= s_cusp - 0.5
    assert off[0]["t_s"] >= t_cusp - 0.5
    assert res.fuel_by_source_kg["engines"] > 0.0  # the warm-up is burnt on the engines


def _stored_departure(key: str):
    """A stored SUMO departure trace of the EDDF day, on ETS-1.0."""
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.trace import read_trace

    tr = read_trace(REPO_ROOT / "tests" / "data" / f"trace_eddf_{key}.parquet")
    return dataclasses.replace(tr, ets="ETS-1.0")


def _profile_problem(tr, settings: dict, mass_kg: float):
    """The ETS task's profile problem on ``tr``'s movement path itself: (path, vehicle at
    taxi mass plus ETS, optimiser options)."""
    from etaxi_cosim.day import movement_path
    from etaxi_cosim.fleet.flight_penalty import load_ets_mass_kg

    s_mt, t_mt = tr.min_times()
    path = movement_path(tr, min_times=list(zip(s_mt, t_mt, strict=True)))
    veh = dataclasses.replace(
        load_vehicle(tr.aircraft_type, tr.ets), mass_kg=mass_kg + load_ets_mass_kg(tr.ets)[1]
    )
    opts = {k: settings[k] for k in ("cost", "heat_limit", "formulation", "min_time_method")}
    return path, veh, opts


def _assert_both_arrive_and_ets_burns_less(tr) -> None:
    """The day run's ETS task and conventional twin on ``tr`` (70 t): both arrive, and the
    ETS burns less ground fuel."""
    from etaxi_cosim.day import DayConfig, conventional_task, ets_movement_task
    from etaxi_cosim.params import REPO_ROOT

    settings = DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT).movement_settings()
    ets = ets_movement_task(tr, settings, 70000.0)
    twin = conventional_task(tr, settings, 70000.0)
    assert ets["onboard"]["summary"]["status"] == "arrived"
    assert twin["summary"]["status"] == "arrived"
    assert ets["onboard"]["summary"]["fuel_kg"] < twin["summary"]["fuel_kg"]


def _fast_inaccurate(monkeypatch) -> None:
    """The fast path's Clarabel stopped after 6 interior-point iterations with its reduced
    tolerances loosened: the real solver then reports "AlmostSolved" on every attempt."""
    from etaxi_cosim.profile import fast

    monkeypatch.setitem(fast.SETTINGS, "max_iter", 6)
    for tol in ("gap_abs", "gap_rel", "feas", "ktratio"):
        monkeypatch.setitem(fast.SETTINGS, f"reduced_tol_{tol}", 1e3)


def _fast_sequence_unsettled(monkeypatch) -> None:
    """The fast minimum-time sequence allowed no solve: it raises "not_converged" at once."""
    from etaxi_cosim.profile import mintime_fast

    monkeypatch.setattr(mintime_fast, "MAX_SOLVES", 0)


@pytest.mark.parametrize(
    ("break_fast", "status"),
    [(_fast_inaccurate, "inaccurate"), (_fast_sequence_unsettled, "not_converged")],
    ids=["inaccurate", "sequence-unsettled"],
)
def test_ets_task_solves_the_cvxpy_model_where_the_fast_path_fails(
    path_grid_day, monkeypatch, break_fast, status
):
    """Where the fast path's Clarabel ends "AlmostSolved" (reduced accuracy, even with
    iterative refinement), or its minimum-time sequence does not settle within its solves
    (8 GCLP movements; the cvxpy sequence met their minimum times in 3 to 13 solves), the
    ETS task solves the cvxpy model of the same problem instead.

    A stored SUMO departure (EDDF DE108-D, at 70 t) on its 5 m path. With an earlier install
    of the same Clarabel (0.11) it ended "AlmostSolved" by itself; so sensitive a status does
    not stay put across numpy/scipy builds, so the fast path is broken on purpose here. The
    cvxpy model keeps its own settings."""
    from etaxi_cosim.day import ets_movement_task
    from etaxi_cosim.errors import SolverError

    tr = _stored_departure("DE108-D")
    mass = 70000.0
    # the case is the 5 m problem: solved on the movement path itself (no coarser grid)
    settings = path_grid_day.movement_settings()
    assert tr.min_times()[0].size > 0
    path, veh, opts = _profile_problem(tr, settings, mass)
    ref = optimise(path, veh, backend="cvxpy", **opts)
    break_fast(monkeypatch)
    with pytest.raises(SolverError) as exc:
        optimise(path, veh, backend="fast", **opts)
    assert str(exc.value.status) == status
    rec = ets_movement_task(tr, settings, mass)
    assert rec["profile"]["backend"] == "cvxpy"
    assert rec["profile"]["fuel_kg"] == pytest.approx(ref.fuel_kg, rel=1e-6)
    assert rec["onboard"]["summary"]["status"] == "arrived"
    assert rec["onboard"]["summary"]["fuel_kg"] > 0.0


@pytest.mark.parametrize(
    ("key", "cusp_vertex"),
    [("TK102-D", 1), ("LH407-D", 3)],
    ids=["stand-C2-push-and-pull", "stand-V268-connector"],
)
def test_departures_from_push_and_pull_stands_complete(key, cusp_vertex):
    """Stored SUMO departures from the two EDDF stands whose movements all failed before:
    C2 (pushed 33 m west, then 73 m south-east, then driven south-east: the push now ends at
    its corner) and V268 (two connector segments turning 152 deg in all were both taken as
    pushed). Their paths turn no tighter than the movement paths' 25 m, both tasks arrive,
    and the ETS burns less than its twin."""
    from etaxi_cosim.day import MIN_PATH_RADIUS_M, movement_path, pushback_flags

    tr = _stored_departure(key)
    path = movement_path(tr)
    back = path.reverse
    assert back[0]
    k = int(np.flatnonzero(~back)[0])
    assert path.stop_flags[k]
    # the push ends where the rule puts it: at the corner of C2's pushback route, and at the
    # end of V268's connector (the cusp vertex is pinned by the smoothing)
    assert np.asarray(pushback_flags(tr)).sum() == cusp_vertex + 1
    cx, cy = tr.path_x_m[cusp_vertex], tr.path_y_m[cusp_vertex]
    assert math.hypot(path.x_m[k] - cx, path.y_m[k] - cy) < 0.5
    assert 1.0 / np.abs(path.curvature_1pm).max() > 0.9 * MIN_PATH_RADIUS_M
    _assert_both_arrive_and_ets_burns_less(tr)


def test_departure_whose_pushback_lane_ends_short_of_the_taxiway_completes():
    """A stored SUMO departure (EDDF SN102-D, A321) whose pushback lane ends 16 m short of the
    taxiway node: before the connector was taken as pushed, its twin failed on a 175 deg body
    yaw jump and its profile on a 1.5 m curve. Both tasks now complete, the cusp is a stop at
    the taxiway end of the connector, and the ETS burns less than its twin."""
    from etaxi_cosim.day import movement_path, pushback_flags

    tr = _stored_departure("SN102-D")
    flags = pushback_flags(tr)
    assert flags.sum() == np.asarray(tr.path_reverse).sum() + 1  # the connector joined the push
    path = movement_path(tr)
    assert path.stops and path.reverse[0]
    _assert_both_arrive_and_ets_burns_less(tr)
