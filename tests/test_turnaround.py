"""Turn-round loops in place of SUMO's U-turns: geometry, the measure along the route, and
the day run's movements on them (real profile, real onboard simulation)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.traffic.turnaround import (
    LOOP_RADIUS_M,
    balloon_loop,
    find_turnaround,
    looped_position,
    route_position,
    turn_round_loops,
)

# SUMO-like turnaround at a lane end: 170 deg within 3 m, then back along the lane
HAIRPIN_X = np.array([0.0, 100.0, 104.2, 105.6, 105.5, 101.0, 0.0])
HAIRPIN_Y = np.array([0.0, 0.0, 1.3, 2.0, 3.6, 5.0, 6.0])


def _chord(x, y) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])


@pytest.mark.parametrize("sense", [1.0, -1.0])
def test_balloon_loop_closes_reversed_on_arcs_of_its_radius(sense):
    r = 30.0
    x, y = balloon_loop(10.0, -5.0, math.radians(30.0), sense, r)
    px = np.concatenate([[10.0], x])
    py = np.concatenate([[-5.0], y])
    assert (px[-1], py[-1]) == (10.0, -5.0)  # back at its start
    # chords of 2 m arcs: 7 pi R / 3 to within the chord error
    assert _chord(px, py)[-1] == pytest.approx(7.0 * math.pi * r / 3.0, rel=2e-3)
    head = np.arctan2(np.diff(py), np.diff(px))
    # leaves along its heading and comes back the other way (to the chords' half angle)
    assert abs(np.angle(np.exp(1j * (head[0] - math.radians(30.0))))) < 0.05
    assert abs(np.angle(np.exp(1j * (head[-1] - math.radians(210.0))))) < 0.05
    # every vertex on one of the three circles of radius r: the discrete curvature is 1/r but
    # at the two vertices where the arcs meet (the curvature changes sign there)
    seg = np.hypot(np.diff(px), np.diff(py))
    turn = np.angle(np.exp(1j * np.diff(head)))
    kappa = turn / (0.5 * (seg[1:] + seg[:-1]))
    assert np.sum(~np.isclose(np.abs(kappa), 1.0 / r, rtol=0.02)) <= 2
    # the long arc turns to ``sense``; the loop turns round by 180 deg that way
    assert np.sign(np.median(kappa)) == np.sign(sense)
    assert np.sum(turn) == pytest.approx(sense * math.pi, abs=2.0 / r)  # chords of 2 m
    # it reaches 2.73 R ahead of the start and R to either side
    u = np.array([math.cos(math.radians(30.0)), math.sin(math.radians(30.0))])
    ahead = (px - 10.0) * u[0] + (py + 5.0) * u[1]
    side = -(px - 10.0) * u[1] + (py + 5.0) * u[0]
    assert ahead.max() == pytest.approx((1.0 + math.sqrt(3.0)) * r, rel=1e-3)
    assert np.abs(side).max() == pytest.approx(r, rel=1e-3)


def test_hairpin_becomes_a_loop_at_its_tip_and_the_measures_map_both_ways():
    assert find_turnaround(HAIRPIN_X, HAIRPIN_Y) is not None
    r = turn_round_loops(HAIRPIN_X, HAIRPIN_Y)
    assert find_turnaround(r.x_m, r.y_m) is None  # nothing left to turn back on
    assert not r.reverse.any()
    ((at, length),) = r.loops
    assert length == pytest.approx(7.0 * math.pi * LOOP_RADIUS_M / 3.0)
    chord = _chord(HAIRPIN_X, HAIRPIN_Y)
    # at the tip: the vertex of the U-turn farthest along the approach (here along +x)
    tip = int(np.flatnonzero(np.isclose(chord, at))[0])
    assert 2 < tip < 5 and HAIRPIN_X[tip] >= HAIRPIN_X[2:6].max() - 0.2
    # the loop is driven from the tip back to it, before the rest of the route
    i = int(np.flatnonzero(np.isclose(r.s_m, at))[0])
    assert (r.x_m[i], r.y_m[i]) == (HAIRPIN_X[tip], HAIRPIN_Y[tip])
    assert r.x_m.max() == pytest.approx(HAIRPIN_X[tip] + 2.73 * LOOP_RADIUS_M, abs=3.0)  # ahead
    assert np.all(np.diff(r.s_m) >= 0.0)
    assert r.s_m[-1] == pytest.approx(chord[-1] + length)
    # the looped polyline's chords follow its measure (the loop's chords scaled onto its arcs)
    assert _chord(r.x_m, r.y_m)[-1] == pytest.approx(r.s_m[-1], rel=2e-3)
    s = np.array([0.0, 50.0, at, at + 1.0, chord[-1]])
    assert np.allclose(route_position(looped_position(s, r.loops), r.loops), s)
    # a position on the loop is its place on the route (a route without it waits there)
    on_loop = at + np.array([0.0, 10.0, length])
    assert np.allclose(route_position(on_loop, r.loops), at)
    assert looped_position([at], r.loops)[0] == at  # its place is the loop's start


def test_two_hairpins_two_loops_and_a_plain_route_is_left_alone():
    # back along the lane and round a second U-turn at its other end (a zig-zag)
    x = np.concatenate([HAIRPIN_X, -HAIRPIN_X[1:]])
    y = np.concatenate([HAIRPIN_Y, HAIRPIN_Y[1:] + 6.0])
    assert find_turnaround(x, y) is not None
    r = turn_round_loops(x, y)
    assert len(r.loops) == 2 and find_turnaround(r.x_m, r.y_m) is None
    chord = _chord(x, y)
    assert r.s_m[-1] == pytest.approx(chord[-1] + sum(L for _, L in r.loops))
    plain = turn_round_loops([0.0, 100.0, 100.0], [0.0, 0.0, 100.0])  # a 90 deg corner
    assert plain.loops == () and plain.x_m.tolist() == [0.0, 100.0, 100.0]
    # a pushback cusp (push 60 m, drive back over it) is no turnaround either
    cusp = turn_round_loops(
        [0.0, 0.0, 0.0, 0.0], [60.0, 0.0, 30.0, 200.0], [True, False, False, False]
    )
    assert cusp.loops == ()


def _arc_polyline(turn_deg: float, arc_m: float, step_m: float = 4.0):
    """100 m east, an arc turning left by ``turn_deg`` over ``arc_m`` in ``step_m`` chords,
    then 100 m straight on."""
    n = max(int(round(arc_m / step_m)), 1)
    heads = np.radians(np.linspace(0.0, turn_deg, n + 1))
    x, y = [0.0, 100.0], [0.0, 0.0]
    for h in heads[1:]:
        x.append(x[-1] + step_m * math.cos(h))
        y.append(y[-1] + step_m * math.sin(h))
    x.append(x[-1] + 100.0 * math.cos(heads[-1]))
    y.append(y[-1] + 100.0 * math.sin(heads[-1]))
    return np.array(x), np.array(y)


def test_a_turn_through_more_than_a_half_circle_within_50_m_is_a_turnaround():
    """A chain of short lanes turning 215 deg within 44 m (GCLP): no corner of the movement
    paths' 25 m radius follows it, so it turns round on a loop; 170 deg over the same length,
    or 215 deg over 120 m, are turns the smoothing can take."""
    x, y = _arc_polyline(215.0, 44.0)
    hit = find_turnaround(x, y)
    assert hit is not None and 180.0 < hit[1] <= 215.0 + 1e-9 and hit[2] <= 50.0
    r = turn_round_loops(x, y)
    assert len(r.loops) == 1 and find_turnaround(r.x_m, r.y_m) is None
    for turn, arc in ((170.0, 44.0), (215.0, 120.0)):
        assert find_turnaround(*_arc_polyline(turn, arc)) is None


def test_reversal_within_a_pushback_leg_is_refused_with_its_place():
    rev = np.array([True] * 6 + [False])
    with pytest.raises(
        InputError, match=r"turns back by 1[5-8]\d deg within \d m at s = 1\d\d m on a pushback leg"
    ):
        turn_round_loops(HAIRPIN_X, HAIRPIN_Y, rev, source="movement X")


def test_arrival_whose_route_turns_back_at_its_stand_link_completes_on_a_loop():
    """A stored SUMO arrival (EDDF LH831-A to V266): its route passes the stand, turns back
    within 3 m at the node its stand link joins and drives back 20 m. Before the loop, the
    movement and its twin failed; now both complete on a path with the loop, the twin
    follows the SUMO trace with the loop's time added, and the ETS motion carried back onto
    SUMO's route waits at the loop's place while it is driven."""
    from etaxi_cosim.day import (
        DayConfig,
        conventional_task,
        ets_movement_task,
        imposed_motion,
        movement_path,
        route_geometry,
        trace_on_path,
    )
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.speed_limits import MIN_TURN_SPEED_MPS
    from etaxi_cosim.traffic.trace import read_trace

    tr = read_trace(REPO_ROOT / "tests" / "data" / "trace_eddf_LH831-A.parquet")
    tr = dataclasses.replace(tr, ets="ETS-1.0")
    assert find_turnaround(tr.path_x_m, tr.path_y_m) is not None
    geo = route_geometry(tr)
    ((at, length),) = geo.loops
    path = movement_path(tr)
    # the loop survives the path's smoothing: its curves stay near 30 m, within the path's
    # smallest radius (25 m), and the path turns round there
    assert np.max(np.abs(path.curvature_1pm)) <= 1.0 / 25.0 + 1e-9
    psi = np.unwrap(np.asarray(path.heading_rad))
    assert psi.max() - psi.min() > math.radians(240.0)  # the long arc, 300 deg
    # the twin's SUMO trace drives the loop at SUMO's speed at the U-turn
    t, s, v = trace_on_path(tr, path)
    assert np.all(np.diff(t) > 0.0) and np.all(np.diff(s) >= -1e-9)
    added = (t[-1] - t[0]) - (tr.t_s[-1] - tr.t_s[0])
    assert length / max(np.max(v), 1e-9) <= added <= length / MIN_TURN_SPEED_MPS + 1e-6
    settings = DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT).movement_settings()
    ets = ets_movement_task(tr, settings, 62000.0)
    twin = conventional_task(tr, settings, 62000.0)
    assert ets["onboard"]["summary"]["status"] == "arrived"
    assert twin["summary"]["status"] == "arrived"
    assert ets["onboard"]["summary"]["fuel_kg"] < twin["summary"]["fuel_kg"]
    assert ets["turn_round_loops"] == [[at, length]]
    # carried back onto SUMO's route: never past its end, standing at the loop's place for
    # as long as the loop takes
    motion = imposed_motion(ets)
    assert motion.s_m[-1] <= tr.path_s_m[-1] + 1.0
    s_ets = np.asarray(ets["onboard"]["series"]["s_m"])
    on_loop = (s_ets > at + 1.0) & (s_ets < at + length - 1.0)
    assert on_loop.sum() > 10
    assert np.allclose(motion.s_m[on_loop], at)


@pytest.mark.parametrize(
    ("t", "s", "v"),
    [
        # passes the place between two samples
        ([0.0, 10.0, 20.0, 30.0], [0.0, 90.0, 110.0, 200.0], [9.0, 2.0, 2.0, 9.0]),
        # stands right at it for 10 s first
        (
            [0.0, 10.0, 20.0, 30.0, 40.0],
            [0.0, 100.0, 100.0, 150.0, 200.0],
            [10.0, 0.0, 0.0, 5.0, 5.0],
        ),
    ],
)
def test_trace_drives_the_loop_and_the_rest_comes_later(t, s, v):
    """The conventional twin's SUMO trace on a looped route: the loop driven where SUMO
    turned back, at SUMO's speed there but never below the slowest turn speed, every later
    sample later by the loop's time, positions past it longer by its length."""
    from etaxi_cosim.day import _through_loops
    from etaxi_cosim.traffic.speed_limits import MIN_TURN_SPEED_MPS
    from etaxi_cosim.traffic.turnaround import TurnRounds

    at, length = 100.0, 220.0
    geo = TurnRounds(np.zeros(2), np.zeros(2), np.zeros(2, bool), np.zeros(2), ((at, length),))
    t2, s2, v2 = _through_loops(np.array(t), np.array(s), np.array(v), geo)
    assert np.all(np.diff(t2) > 0.0) and np.all(np.diff(s2) >= 0.0)
    start = int(np.flatnonzero(s2 == at)[-1])
    end = start + 1
    assert s2[end] == at + length
    v_loop = max(np.interp(at, s, v) if s[1] != at else v[1], MIN_TURN_SPEED_MPS)
    assert t2[end] - t2[start] == pytest.approx(length / v_loop)
    assert np.allclose(v2[start : end + 1], v_loop)
    # the rest of the trace: as SUMO's, later by the loop's time and further by its length
    after = np.asarray(s) > at
    assert np.allclose(t2[end + 1 :], np.asarray(t)[after] + length / v_loop)
    assert np.allclose(s2[end + 1 :], np.asarray(s)[after] + length)
