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
    from etaxi_cosim.day import movement_path, optimiser_options
    from etaxi_cosim.fleet.flight_penalty import load_ets_mass_kg

    s_mt, t_mt = tr.min_times()
    path = movement_path(tr, min_times=list(zip(s_mt, t_mt, strict=True)))
    veh = dataclasses.replace(
        load_vehicle(tr.aircraft_type, tr.ets), mass_kg=mass_kg + load_ets_mass_kg(tr.ets)[1]
    )
    return path, veh, optimiser_options(settings)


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


def _gclp_arrival():
    """A stored SUMO arrival of a generated GCLP day (LH157-A, B737-800 on ETS-1.0, 4.2 km,
    three minimum times) and its taxi mass [kg] as the day run computed it."""
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.trace import read_trace

    return read_trace(
        REPO_ROOT / "tests" / "data" / "trace_gclp_LH157-A.parquet"
    ), 55511.439260131614


def test_ets_task_completes_a_profile_clarabel_solved_inaccurately_on_its_grid():
    """On its default grid (10 m in curves, 20 m on straights) Clarabel solved this arrival
    only "AlmostSolved", with the fast path and the cvxpy model alike, and the movement
    failed; its uniform 10 m grid solves. The task completes, within 1 % of the profile
    fuel solved on the 5 m path itself (the grid tolerance of ``test_profile_grid.py``)."""
    from etaxi_cosim.day import DayConfig, _optimise, ets_movement_task
    from etaxi_cosim.errors import SolverError
    from etaxi_cosim.params import REPO_ROOT

    tr, mass = _gclp_arrival()
    settings = DayConfig(airport="GCLP", schedule=REPO_ROOT, out_dir=REPO_ROOT).movement_settings()
    path, veh, opts = _profile_problem(tr, settings, mass)
    coarse = path.thinned(settings["profile_node_every"], settings["profile_straight_every"])
    try:  # the fast path, then the cvxpy model (as the task tries them)
        _optimise(coarse, veh, settings["backend"], opts)
    except SolverError as exc:
        assert str(exc.status) == "inaccurate"
    else:  # so sensitive a status may not stay put across solver builds
        pytest.skip("this solver build solves the default grid of the case accurately")
    rec = ets_movement_task(tr, settings, mass)
    fine = DayConfig(
        airport="GCLP",
        schedule=REPO_ROOT,
        out_dir=REPO_ROOT,
        profile_step_m=5.0,
        profile_straight_step_m=5.0,
    ).movement_settings()
    ref = ets_movement_task(tr, fine, mass)
    assert ref["profile"]["grid_m"] == [5.0, 5.0]
    assert rec["profile"]["status"] == "optimal"
    assert rec["profile"]["fuel_kg"] == pytest.approx(ref["profile"]["fuel_kg"], rel=0.01)
    assert rec["onboard"]["summary"]["status"] == "arrived"


@pytest.mark.parametrize(
    ("fails_on", "grid_m"),
    [({(2, 4)}, [10.0, 10.0]), ({(2, 4), (2, 2)}, [5.0, 5.0])],
    ids=["default-grid", "default-and-uniform-grid"],
)
def test_ets_task_solves_a_finer_grid_where_a_grid_solves_only_inaccurately(
    monkeypatch, fails_on, grid_m
):
    """Where both models solve a grid only inaccurately, the task solves the next finer grid
    of the same track: uniform at the curves' spacing, then the path's own 5 m. Here the
    chosen grids are made to fail (an "inaccurate" SolverError before any solve); the grid
    that follows is solved by the real solver."""
    from etaxi_cosim import day
    from etaxi_cosim.errors import SolverError
    from etaxi_cosim.params import REPO_ROOT

    tr, mass = _gclp_arrival()
    settings = day.DayConfig(
        airport="GCLP", schedule=REPO_ROOT, out_dir=REPO_ROOT
    ).movement_settings()
    assert (settings["profile_node_every"], settings["profile_straight_every"]) == (2, 4)
    real = day._optimise
    tried = []

    def flaky(path, vehicle, backend, options):
        # which grid: the thinned paths' node counts of the task's three grids
        grid = next(g for g in ((2, 4), (2, 2), (1, 1)) if path.n_nodes == counts[g])
        tried.append(grid)
        if grid in fails_on:
            err = SolverError("Clarabel returned status 'optimal_inaccurate' (not optimal)")
            err.status = "inaccurate"
            raise err
        return real(path, vehicle, backend, options)

    p = day.movement_path(tr, min_times=list(zip(*tr.min_times(), strict=True)))
    counts = {g: p.thinned(*g).n_nodes for g in ((2, 4), (2, 2), (1, 1))}
    assert counts[(1, 1)] == p.n_nodes and len(set(counts.values())) == 3
    monkeypatch.setattr(day, "_optimise", flaky)
    rec = day.ets_movement_task(tr, settings, mass)
    assert tried == [(2, 4), (2, 2), (1, 1)][: len(fails_on) + 1]
    assert rec["profile"]["grid_m"] == grid_m
    assert rec["onboard"]["summary"]["status"] == "arrived"

    # any other solver failure is the profile's failure, not retried
    def broken(path, vehicle, backend, options):
        err = SolverError("Clarabel failed: numerical error")
        err.status = "solver_error"
        raise err

    monkeypatch.setattr(day, "_optimise", broken)
    with pytest.raises(day.StageError, match="numerical error"):
        day.ets_movement_task(tr, settings, mass)


def test_final_ets_profile_waits_where_the_traffic_kept_the_aircraft_waiting(monkeypatch):
    """A stored EDDF arrival (LH831-A) stood 10 s or more in its SUMO trace at 737 m, no hold
    there, and moved off 158 s after its start. With the traffic's waits (the final round's
    setting) its profile passes there no earlier, and the ETS movement takes longer than with
    the holds alone, closer to its twin on the trace. Where the waits make the profile fail,
    the holds alone are its minimum times."""
    from etaxi_cosim import day
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.trace import read_trace

    tr = dataclasses.replace(
        read_trace(REPO_ROOT / "tests" / "data" / "trace_eddf_LH831-A.parquet"), ets="ETS-1.0"
    )
    s_w, t_w = tr.traffic_waits()
    assert tr.min_times()[0].size == 0 and s_w.size == 1 and t_w[0] > 100.0
    cfg = day.DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT)
    holds = day.ets_movement_task(tr, cfg.movement_settings(), 60000.0)
    waits = day.ets_movement_task(tr, cfg.final_settings(), 60000.0)
    assert holds["profile"]["traffic_waits"] is False
    assert waits["profile"]["traffic_waits"] is True
    assert waits["profile"]["min_times_s"] == pytest.approx([t_w[0]])
    assert min(waits["profile"]["passing_time_errors_s"]) > -1.0  # not passed early
    t_holds = holds["onboard"]["summary"]["taxi_time_s"]
    t_waits = waits["onboard"]["summary"]["taxi_time_s"]
    assert t_holds < t_waits <= tr.taxi_time_s + 60.0
    assert waits["onboard"]["summary"]["status"] == "arrived"

    real = day._movement_profile

    def infeasible_with_waits(trace, settings, mass_kg, traffic_waits):
        if traffic_waits:
            raise day.StageError("profile", "no admissible profile (sideslip formulation)")
        return real(trace, settings, mass_kg, traffic_waits)

    monkeypatch.setattr(day, "_movement_profile", infeasible_with_waits)
    back = day.ets_movement_task(tr, cfg.final_settings(), 60000.0)
    assert back["profile"]["traffic_waits"] is False
    assert back["onboard"]["summary"]["fuel_kg"] == pytest.approx(
        holds["onboard"]["summary"]["fuel_kg"]
    )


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


@pytest.mark.parametrize("key", ["EW120-D", "TK102-D"])
def test_day_min_time_tolerance_of_half_a_sumo_step_saves_solves_not_fuel(key):
    """The day's minimum times (holds' releases, the ends of traffic waits) come from SUMO at a
    1 s step. With the day's tolerance (half a step) the fast minimum-time sequence of these
    two stored EDDF departures stops where, held to the optimiser's own 0.1 s, it did not
    settle within its solves and the cvxpy model was solved instead. Every minimum time is
    still passed no earlier, the binding one at most the tolerance late, and the profile's fuel
    stays within 0.5 % of the tight solve's."""
    from etaxi_cosim import day
    from etaxi_cosim.params import REPO_ROOT

    tr = _stored_departure(key)
    cfg = day.DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT)
    assert cfg.min_time_tol_s == 0.5
    tight_cfg = dataclasses.replace(cfg, min_time_tol_s=0.1)
    _, tight, _, _ = day._movement_profile(tr, tight_cfg.final_settings(), 60e3, True)
    _, loose, loose_backend, _ = day._movement_profile(tr, cfg.final_settings(), 60e3, True)
    # (with this solver build both ended on the cvxpy model at 0.1 s; that is the case, not
    # the behaviour: a build whose fast sequence settled there would still count more solves)
    assert loose_backend == "fast"
    assert loose.solves < tight.solves
    err = np.asarray(loose.passing_time_errors_s)
    assert err.size >= 2 and np.all(err >= -1e-3)
    assert err.min() <= cfg.min_time_tol_s  # the binding one
    assert loose.fuel_kg == pytest.approx(tight.fuel_kg, rel=5e-3)
    with pytest.raises(day.InputError, match="positive"):
        dataclasses.replace(cfg, min_time_tol_s=0.0)


def test_ets_and_conventional_day_tasks_share_one_compiled_loop():
    """numba compiles the onboard loop once per argument types, and a read-only array is a
    type of its own: a day's ETS profile (solved on a coarser grid and carried onto the path)
    came with read-only torques, a conventional run's stand-in profile with writable ones,
    so every worker of a fresh install compiled the same loop twice (about 15 CPU-s more).
    Both tasks now dispatch one specialisation."""
    from etaxi_cosim import day
    from etaxi_cosim.onboard.simulate import run_one
    from etaxi_cosim.params import REPO_ROOT

    tr = _stored_departure("TK102-D")
    settings = day.DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT)
    ets = day.ets_movement_task(tr, settings.final_settings(), 60e3)
    twin = day.conventional_task(tr, settings.movement_settings(), 60e3)
    assert ets["onboard"]["summary"]["status"] == twin["summary"]["status"] == "arrived"
    assert len(run_one.signatures) == 1
