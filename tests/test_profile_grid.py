"""A profile solved on a coarser grid of the same track and carried onto the onboard path.

The day run solves each ETS profile on every second node of the 5 m movement path
(``DayConfig.profile_step_m = 10``) and resamples it onto the 5 m path the onboard simulation
follows (:func:`etaxi_cosim.profile.result.resampled`). These tests check the resampling's
physics (b = v^2 linear in s between solve nodes, eq. 5.41; controls constant per segment; the
finer path's limits respected) and that the coarse solve changes the results little on stored
SUMO movements of the EDDF day: each profile's fuel within 1 %, the onboard fuel within 1.5 %
(the onboard's own sensitivity to small profile changes: engine thrust against the brakes in
the warm-up phase), and their sum over the movements within 0.5 %; the same for the default
grid, which thins the straights to 20 m (``profile_straight_step_m``, as thesis Table 5.1).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from etaxi_cosim.day import PATH_STEP_M, DayConfig, ets_movement_task, movement_path
from etaxi_cosim.errors import InputError
from etaxi_cosim.params import REPO_ROOT
from etaxi_cosim.path import FINE_NEAR_M, STRAIGHT_CURVATURE_1PM, path_from_polyline
from etaxi_cosim.profile.result import resampled
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle
from etaxi_cosim.traffic.trace import read_trace

TRACES = ("DE103-A", "EW120-D", "FR111-D")


def _trace(key: str):
    tr = read_trace(REPO_ROOT / "tests" / "data" / f"trace_eddf_{key}.parquet")
    return tr if tr.ets else dataclasses.replace(tr, ets="ETS-1.0")


def _path(tr):
    s_mt, t_mt = tr.min_times()
    return movement_path(tr, min_times=list(zip(s_mt, t_mt, strict=True)))


def test_thinned_path_keeps_stops_min_times_cusps_and_the_limits_in_between():
    path = _path(_trace("EW120-D"))  # a departure: pushback cusp, holding points
    assert path.min_times and path.stops
    thin = path.thinned(2)
    assert thin.n_nodes < 0.6 * path.n_nodes
    assert thin.length_m == path.length_m
    for s, _ in (*path.min_times, *path.stops):
        thin.node_index(s)  # still on a node
    # both nodes of each change of direction are kept: the legs are the same
    kept_idx = np.searchsorted(path.s_m, thin.s_m)
    np.testing.assert_array_equal(path.s_m[kept_idx], thin.s_m)  # kept nodes are path nodes
    np.testing.assert_array_equal(path.reverse[kept_idx], thin.reverse)
    assert np.diff(thin.reverse.astype(int)).nonzero()[0].size == (
        np.diff(path.reverse.astype(int)).nonzero()[0].size
    )
    # a kept node's limit is no higher than that of any dropped node next to it, so a speed
    # between two kept nodes (b linear) never exceeds a dropped node's limit
    kept = np.isin(path.s_m, thin.s_m)
    left = np.searchsorted(thin.s_m, path.s_m[~kept]) - 1
    bound = np.maximum(thin.speed_limit_mps[left], thin.speed_limit_mps[left + 1])
    assert np.all(bound <= path.speed_limit_mps[~kept] + 1e-12)
    np.testing.assert_array_less(thin.speed_limit_mps - 1e-12, path.speed_limit_mps[kept])


def test_resampled_profile_is_the_coarse_profile_between_its_nodes():
    tr = _trace("FR111-D")
    path = _path(tr)
    veh = dataclasses.replace(load_vehicle(tr.aircraft_type, tr.ets), mass_kg=65000.0)
    coarse = optimise(path.thinned(2), veh, cost="fuel")
    fine = resampled(coarse, path)
    assert np.array_equal(fine.s_m, path.s_m)
    # exact at the solve's nodes
    on = np.searchsorted(path.s_m, coarse.s_m)
    for name in ("v_mps", "t_s", "torque_left_nm", "torque_right_nm", "steer_rad"):
        np.testing.assert_allclose(getattr(fine, name)[on], getattr(coarse, name), atol=1e-9)
    # b = v^2 linear in s between them (eq. 5.41), controls constant per segment
    b_c = np.asarray(coarse.v_mps) ** 2
    np.testing.assert_allclose(
        np.asarray(fine.v_mps) ** 2, np.interp(path.s_m, coarse.s_m, b_c), rtol=1e-9, atol=1e-12
    )
    seg = np.clip(np.searchsorted(coarse.s_m, path.s_m, side="right") - 1, 0, coarse.s_m.size - 1)
    np.testing.assert_array_equal(fine.torque_left_nm, coarse.torque_left_nm[seg])
    # arrival times: the constant-acceleration segment time between consecutive fine nodes
    v = np.abs(np.asarray(fine.v_mps))
    dt = 2.0 * np.diff(path.s_m) / (v[:-1] + v[1:])
    stop_at = np.asarray(fine.stop)[:-1]
    moving = ~stop_at
    np.testing.assert_allclose(np.diff(fine.t_s)[moving], dt[moving], rtol=1e-6, atol=1e-6)
    assert fine.t_s[-1] == pytest.approx(coarse.travel_time_s, rel=1e-9)
    # the finer path's speed limits hold at every node
    assert np.all(v <= path.speed_limit_mps * (1 + 1e-6) + 1e-6)
    # signed like a profile solved on the fine path: negative on pushback nodes
    assert np.all(np.asarray(fine.v_mps)[path.reverse] <= 0.0)


def test_straights_thinned_further_curves_and_starts_stops_keep_the_finer_grid():
    path = _path(_trace("EW120-D"))
    thin = path.thinned(2, 4)
    assert thin.n_nodes < path.thinned(2).n_nodes
    kept = np.searchsorted(path.s_m, thin.s_m)
    np.testing.assert_array_equal(path.s_m[kept], thin.s_m)
    for s, _ in (*path.min_times, *path.stops):
        thin.node_index(s)
    gaps = np.diff(thin.s_m)
    assert gaps.max() <= 4 * PATH_STEP_M + 1e-6
    # a 20 m gap only on a straight, away from starts and stops
    mid = 0.5 * (thin.s_m[:-1] + thin.s_m[1:])
    curv = np.abs(np.interp(mid, path.s_m, path.curvature_1pm))
    wide = gaps > 2 * PATH_STEP_M + 1e-6
    assert wide.any() and (~wide).any()
    assert np.all(curv[wide] <= STRAIGHT_CURVATURE_1PM)
    marks = np.array([0.0, path.length_m, *(s for s, _ in (*path.stops, *path.min_times))])
    near = np.min(np.abs(mid[wide, None] - marks[None, :]), axis=1)
    assert np.all(near > FINE_NEAR_M - 2 * PATH_STEP_M)
    # every corner node of the path (curvature well above the threshold) is still a node
    corner = np.abs(path.curvature_1pm) > 4 * STRAIGHT_CURVATURE_1PM
    on_fine = np.zeros(path.n_nodes, dtype=bool)
    on_fine[::2] = True
    assert np.isin(path.s_m[corner & on_fine], thin.s_m).all()
    # the limits of dropped nodes are kept as in the uniform thinning
    dropped = ~np.isin(path.s_m, thin.s_m)
    left = np.searchsorted(thin.s_m, path.s_m[dropped]) - 1
    bound = np.maximum(thin.speed_limit_mps[left], thin.speed_limit_mps[left + 1])
    assert np.all(bound <= path.speed_limit_mps[dropped] + 1e-12)
    with pytest.raises(InputError):
        path.thinned(2, 3)
    # a path shorter than the straight step keeps its ends
    short = path_from_polyline(np.array([0.0, 30.0]), np.zeros(2), 10.0, step_m=PATH_STEP_M)
    assert short.thinned(2, 4).s_m[[0, -1]].tolist() == [0.0, short.length_m]


def test_coarse_profile_grid_changes_fuel_little_on_sumo_movements(path_grid_day):
    fine_cfg = path_grid_day
    uniform_cfg = dataclasses.replace(fine_cfg, profile_step_m=10.0, profile_straight_step_m=10.0)
    default_cfg = DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT)
    assert (default_cfg.profile_step_m, default_cfg.profile_straight_step_m) == (10.0, 20.0)
    cfgs = (fine_cfg, uniform_cfg, default_cfg)
    totals = np.zeros((2, len(cfgs)))
    for key in TRACES:
        tr = _trace(key)
        recs = [ets_movement_task(tr, c.movement_settings(), 66000.0) for c in cfgs]
        prof = np.array([r["profile"]["fuel_kg"] for r in recs])
        onb = np.array([r["onboard"]["summary"]["fuel_kg"] for r in recs])
        for j in (1, 2):
            assert prof[j] == pytest.approx(prof[0], rel=0.01), (key, j)
            assert onb[j] == pytest.approx(onb[0], rel=0.015), (key, j)
            # a coarser grid can only lose freedom: never cheaper than the fine optimum (its
            # solution is a feasible fine profile), up to the minimum-time sequence's
            # tolerance (COST_RTOL of the exact method)
            assert prof[j] >= prof[0] * (1 - 1e-3), (key, j)
        totals += np.stack([prof, onb])
    for j in (1, 2):
        assert totals[0, j] == pytest.approx(totals[0, 0], rel=0.005)
        assert totals[1, j] == pytest.approx(totals[1, 0], rel=0.005)
