"""Reservation, runway and vehicle-type logic without SUMO (pure functions and state machines)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from etaxi_cosim.traffic.reservation import (
    DirectionalReservation,
    SegmentUse,
    Watchdog,
    two_way_segments,
    wait_explained,
    waits_on_itself,
)
from etaxi_cosim.traffic.runway import (
    RunwayController,
    RunwayParams,
    landing_roll_s,
    overlapping_uses,
    separation_violations,
)
from etaxi_cosim.traffic.speed_limits import lane_speed_limit_mps, min_radius_m
from etaxi_cosim.traffic.standard_flows import against_flow, load_flows
from etaxi_cosim.traffic.trace import HoldingPoint, MovementTrace, Stop, read_trace
from etaxi_cosim.traffic.vehicle_types import (
    G_MPS2,
    STRAIGHT_SPEED_MPS,
    aircraft_vehicle,
    equivalent_accel_mps2,
)

# a corridor A-B-C used both ways, and a one-way spur C->D
NODES = {"ab": ("A", "B"), "ba": ("B", "A"), "bc": ("B", "C"), "cb": ("C", "B"), "cd": ("C", "D")}


def _book():
    return DirectionalReservation(two_way_segments(NODES))


def test_segments_pair_opposite_edges_only():
    seg = two_way_segments(NODES)
    assert set(seg) == {"ab", "ba", "bc", "cb"}
    assert seg["ab"].segment == seg["ba"].segment and seg["ab"].direction == -seg["ba"].direction


def test_same_direction_shares_opposite_waits_until_released_behind():
    r = _book()
    r.request("east1", ["ab", "bc", "cd"], 0.0)
    r.request("east2", ["ab", "bc"], 1.0)
    r.request("west", ["cb", "ba"], 2.0)
    assert r.grant() == ["east1", "east2"]  # followers share a direction
    assert r.waiting() == ["west"]
    r.passed("east1", 1)  # east1 left ab (now on bc)
    r.passed("east2", 2)
    assert r.grant() == []  # bc still held eastbound by east1
    r.passed("east1", 2)
    r.release_all("east2")
    assert r.grant() == ["west"]
    assert r.conflicts() == []


def test_fifo_claims_stop_a_stream_from_starving_the_other_direction():
    r = _book()
    r.request("e1", ["ab"], 0.0)
    assert r.grant() == ["e1"]
    r.request("w1", ["ba"], 1.0)  # must wait for e1
    r.request("e2", ["ab"], 2.0)  # same direction as e1, but w1 asked first
    assert r.grant() == []
    # e2 is held up by w1's claim alone: the book names w1 (whom the watchdog follows)
    assert r.blockers("w1") == {"e1"} and r.blockers("e2") == {"w1"}
    r.release_all("e1")
    assert r.grant() == ["w1"]
    r.release_all("w1")
    assert r.grant() == ["e2"]


def _stream_against_one_waiting(
    first_after_s, holds_back=None, until_s=1200.0, at_stand=False, stand_first_after_s=np.inf
):
    """Eastbound aircraft requesting ab on their way every 60 s, each on it for 90 s (the
    stretch is never free), and one westbound aircraft asking for ba at 5 s, on its way
    (or ``at_stand``). Returns the time west was granted (None: not by ``until_s``) and the
    grants."""
    r = DirectionalReservation(
        two_way_segments(NODES),
        claim_after_s=180.0,
        first_after_s=first_after_s,
        stand_first_after_s=stand_first_after_s,
    )
    on_until: dict[str, float] = {}
    granted: dict[str, float] = {}
    for t in np.arange(0.0, until_s, 1.0):
        if t % 60 == 0:
            r.request(f"e{int(t)}", ["ab"], t, yields=False, claims=True)
        if t == 5.0:
            r.request("west", ["ba"], t, yields=at_stand, claims=True)
        for h, t_off in list(on_until.items()):
            if t >= t_off:
                r.release_all(h)
                del on_until[h]
        for h in r.grant(t, holds_back=holds_back):
            granted[h] = t
            on_until[h] = t + 90.0
        assert r.conflicts() == []
    return granted.get("west"), granted


def test_a_stream_of_requests_on_the_way_does_not_starve_one_the_other_way():
    # requests made on the way ignore claims: west waits as long as the stream goes on
    never, _ = _stream_against_one_waiting(first_after_s=np.inf)
    assert never is None
    # once west has waited first_after_s its claim holds the stream back: the eastbound
    # aircraft on ab leave it (90 s) and west goes; the stream resumes behind it
    t_west, granted = _stream_against_one_waiting(first_after_s=300.0)
    assert t_west is not None and 305.0 <= t_west <= 305.0 + 60.0 + 90.0
    held = [h for h, t in granted.items() if h != "west" and int(h[1:]) >= 305]
    assert held and all(granted[h] >= t_west + 90.0 for h in held)
    # where holding one back would close a cycle (an aircraft west waits for queues behind
    # it), it is not held back: the stream goes on as before
    t_cycle, _ = _stream_against_one_waiting(300.0, holds_back=lambda holder, claimant: False)
    assert t_cycle is None
    # a request at the stand: first_after_s does not apply, stand_first_after_s does
    assert _stream_against_one_waiting(300.0, at_stand=True)[0] is None
    t_stand, _ = _stream_against_one_waiting(300.0, at_stand=True, stand_first_after_s=600.0)
    assert t_stand is not None and 605.0 <= t_stand <= 605.0 + 60.0 + 90.0


def test_waits_are_counted_by_what_held_them_up():
    r = DirectionalReservation(two_way_segments(NODES), claim_after_s=5.0)
    r.request("e1", ["ab", "bc"], 0.0)
    assert r.grant(0.0) == ["e1"]
    r.request("w1", ["cb", "ba"], 1.0)  # held up by e1 on bc (checked first) ...
    r.request("e2", ["ab"], 2.0)
    assert r.grant(2.0) == ["e2"]  # w1 has not waited claim_after_s: e2 overtakes
    r.passed("e1", 1)  # e1 leaves ab: w1 now waits on bc (and on ab behind e2)
    assert r.grant(7.0) == []
    r.release_all("e1")
    r.request("e3", ["ab"], 8.0)  # w1 is now held up by e2 on ab and claims it
    assert r.grant(9.0) == []
    r.release_all("e2")
    assert r.grant(12.0) == ["w1"]  # w1 goes first; e3 waits behind it on ab
    r.release_all("w1")
    assert r.grant(20.0) == ["e3"]
    w = r.wait_by_cause_s
    seg_ab, seg_bc = two_way_segments(NODES)["ab"].segment, two_way_segments(NODES)["bc"].segment
    # w1: 2..9 s on bc (e1), 9..12 s on ab (e2); e3: 9..12 s behind w1's claim, 12..20 s on ab
    assert w[seg_bc] == pytest.approx(7.0)
    assert w[seg_ab] == pytest.approx(3.0 + 8.0)
    assert w["claims"] == pytest.approx(3.0)
    assert sum(w.values()) == pytest.approx((12.0 - 2.0) + (20.0 - 9.0))


def test_exclusive_lock_conflicts_with_everything():
    r = _book()
    lock = [(0, SegmentUse("node:P", 0))]
    r.request("a", ["cd"], 0.0, lock)
    r.request("b", ["cd"], 1.0, lock)
    assert r.grant() == ["a"]
    r.passed("a", 1)
    assert r.grant() == ["b"]


def test_no_two_opposite_holders_under_random_traffic():
    rng = np.random.default_rng(0)
    r = _book()
    routes = [["ab", "bc", "cd"], ["cb", "ba"], ["ab"], ["ba"], ["bc", "cd"]]
    active: dict[str, tuple[list[str], int]] = {}
    for k in range(400):
        if rng.random() < 0.5:
            name = f"v{k}"
            route = routes[rng.integers(len(routes))]
            r.request(name, route, float(k))
            active[name] = (route, -1)
        for name in r.grant():
            active[name] = (active[name][0], 0)
        for name, (route, i) in list(active.items()):
            if i >= 0 and rng.random() < 0.5:
                if i + 1 >= len(route):
                    r.release_all(name)
                    del active[name]
                else:
                    r.passed(name, i + 1)
                    active[name] = (route, i + 1)
        assert r.conflicts() == []


def _always(*_):
    return True


def test_follow_grants_behind_an_opposite_holder_and_gates_until_it_has_left():
    r = _book()
    seg = two_way_segments(NODES)
    r.request("west", ["cb", "ba"], 0.0)
    assert r.grant(0.0) == ["west"]
    r.request("east", ["ab", "bc", "cd"], 1.0, follows=True)
    assert r.grant(1.0, lambda *_: False) == []  # not in time: it waits at its stand
    r.request("spur", ["cd"], 1.5)  # a one-way request: the book is looked at again
    assert r.grant(1.5, _always) == ["east", "spur"]
    assert r.gated("east", seg["ab"].segment) and r.gated("east", seg["bc"].segment)
    assert r.conflicts() == []
    r.request("west2", ["cb"], 2.0)
    assert r.grant(2.0, _always) == []  # the gated use blocks the other way like a held one
    r.passed("west", 1)  # west has left b-c
    assert not r.gated("east", seg["bc"].segment) and r.gated("east", seg["ab"].segment)
    assert r.holders(seg["bc"].segment)[1] == {"east"}
    r.release_all("west")
    assert r.gates("east") == {}
    assert r.holders(seg["ab"].segment)[1] == {"east"}
    assert r.conflicts() == [] and r.followed == 1 and r.gate_overrun == 0


def test_an_aircraft_that_gives_way_at_its_gate_lets_the_other_way_through():
    """The deadlock seen on the full EDDF day: ``east`` is gated behind ``west``; ``west2``,
    the same way as ``west``, waits for ``east``'s gated use (and, on the day, ``west`` waited
    for ``west2`` to move). Giving way, ``east`` turns its gated use into a new request:
    ``west2`` goes, ``east`` keeps waiting at its gate until the segment is free its way."""
    r = _book()
    seg = two_way_segments(NODES)
    bc = seg["bc"].segment
    r.request("west", ["cb", "ba"], 0.0)
    assert r.grant(0.0) == ["west"]
    r.request("east", ["ab", "bc", "cd"], 1.0, follows=True)
    assert r.grant(1.0, _always) == ["east"] and r.gated("east", bc)
    r.request("west2", ["cb"], 2.0)
    assert r.grant(2.0, _always) == []  # held up by east's gated use
    with pytest.raises(ValueError, match="no gated use"):
        r.give_way("west", bc, 3.0)
    r.give_way("east", bc, 3.0)
    assert r.gave_way("east", bc) and r.gated("east", bc)  # it still waits at its gate
    assert r.grant(3.0, _always) == ["west2"]
    assert r.blockers("east") == {"west", "west2"} and r.conflicts() == []
    r.passed("west", 1)  # west has left b-c
    assert r.grant(4.0, _always) == []  # west2 is still on it
    r.release_all("west2")
    assert r.grant(5.0, _always) == ["east"]
    assert not r.gated("east", bc) and not r.gave_way("east", bc)
    assert r.holders(bc)[1] == {"east"} and r.gates("east") == {seg["ab"].segment: 1}
    r.release_all("west")
    assert r.gates("east") == {} and r.conflicts() == []
    assert r.give_ways == 1 and r.gate_overrun == 0


def test_an_aircraft_that_cannot_move_gives_way_of_the_stretches_ahead():
    """The deadlock seen on the full EDDF day (feedback round, ETS aircraft on their own
    driving): ``east`` pushed back and holds its taxi route, but SUMO cannot set its taxi leg
    down (aircraft queue in its place, waiting for ``west``); ``west`` waits on the way for
    b-c, which ``east`` holds. Giving way ahead of its position (route index 1 on), ``east``
    keeps a-b, where it stands, and the lock, turns b-c into a new request and waits before
    it; ``west`` goes, and ``east`` gets b-c back once ``west`` has left it."""
    r = _book()
    seg = two_way_segments(NODES)
    ab, bc = seg["ab"].segment, seg["bc"].segment
    lock = (0, SegmentUse("node:B", 0))
    r.request("east", ["ab", "bc", "cd"], 0.0, extra=[lock])
    assert r.grant(0.0) == ["east"]
    r.request("west", ["cb"], 1.0, yields=False)
    assert r.grant(1.0) == [] and r.blockers("west") == {"east"}
    assert r.give_way_ahead("east", 1, 2.0) == [bc]
    assert r.gated("east", bc) and r.gave_way("east", bc) and not r.gated("east", ab)
    assert r.holders(ab)[1] == {"east"} and r.holders("node:B")[0] == {"east"}
    assert r.grant(2.0) == ["west"]
    assert r.blockers("east") == {"west"} and r.conflicts() == []
    assert r.give_way_ahead("east", 1, 3.0) == []  # nothing held ahead any more
    r.release_all("west")
    assert r.grant(4.0) == ["east"]
    assert not r.gated("east", bc) and not r.gave_way("east", bc)
    assert r.holders(bc)[1] == {"east"} and r.conflicts() == []
    assert r.give_ways == 1 and r.gate_overrun == 0


def test_giving_way_ahead_keeps_a_segment_the_route_uses_again():
    """A route out along b-c and back: its way out and back are one segment held twice, so
    giving way ahead keeps it (the aircraft could not give up one use of it)."""
    r = _book()
    bc = two_way_segments(NODES)["bc"].segment
    r.request("u", ["ab", "bc", "cb"], 0.0)
    assert r.grant(0.0) == ["u"]
    assert r.give_way_ahead("u", 1, 1.0) == []
    assert r.holders(bc)[1] == {"u"} and r.holders(bc)[-1] == {"u"}
    assert not r.is_waiting("u")


def test_a_wait_that_comes_back_to_itself_is_told_from_one_behind_a_cycle():
    waits = {"a": ["b"], "b": ["c", "a"], "c": False, "d": ["b"], "e": ["f"], "f": True}
    assert waits_on_itself("a", waits.get) and waits_on_itself("b", waits.get)
    assert not waits_on_itself("d", waits.get)  # behind the cycle, not in it
    assert not waits_on_itself("e", waits.get) and not waits_on_itself("c", waits.get)
    assert not wait_explained("d", waits.get) and wait_explained("e", waits.get)


def test_a_use_given_way_and_passed_anyway_takes_its_request_with_it():
    r = _book()
    seg = two_way_segments(NODES)
    r.request("west", ["cb", "ba"], 0.0)
    r.grant(0.0)
    r.request("east", ["ab", "bc", "cd"], 1.0, follows=True)
    r.grant(1.0, _always)
    r.give_way("east", seg["bc"].segment, 2.0)
    r.passed("east", 2)  # ran through both gates (it could not stop)
    assert not r.is_waiting("east") and r.gate_overrun == 2
    r.release_all("west")
    r.request("west3", ["cb", "ba"], 3.0)
    assert r.grant(3.0) == ["west3"]  # nothing of east's is left on b-c or a-b
    assert r.conflicts() == []


def test_a_use_without_a_place_to_wait_is_never_followed_and_asked_once():
    """``may_wait`` false: the use is not followable whatever ``may_follow`` says (it is not
    asked); the answer is kept per use, so ``may_wait`` is asked once."""
    r = _book()
    r.request("west", ["cb", "ba"], 0.0)
    assert r.grant(0.0) == ["west"]
    r.request("east", ["ab", "bc", "cd"], 1.0, follows=True)
    asked: list[tuple[str, int]] = []
    followed: list[int] = []

    def may_wait(holder, index):
        asked.append((holder, index))
        return False

    def may_follow(holder, index, segment, others):
        followed.append(index)
        return True

    for k in range(3):
        r.request(f"spur{k}", ["cd"], 1.5 + k)  # keep the book dirty: east is looked at again
        assert r.grant(1.5 + k, may_follow, None, may_wait) == [f"spur{k}"]
        r.release_all(f"spur{k}")
    assert followed == [] and asked == [("east", 0)]  # its hint use (a-b), once
    assert r.waiting() == ["east"]
    # the answer is kept for the request's life; a request with a place to wait follows
    r.request("spur9", ["cd"], 9.0)
    assert r.grant(9.0, may_follow, None, lambda *_: True) == ["spur9"]  # the answer is kept
    assert r.waiting() == ["east"]
    r2 = _book()
    r2.request("west", ["cb", "ba"], 0.0)
    r2.grant(0.0)
    r2.request("east", ["ab", "bc", "cd"], 1.0, follows=True)
    assert r2.grant(1.0, may_follow, None, lambda *_: True) == ["east"]


def test_follow_never_behind_an_aircraft_that_waits_itself():
    r = _book()
    r.request("west", ["cb", "ba"], 0.0)
    r.grant(0.0)
    r.request("east", ["ab", "bc"], 1.0, follows=True)
    assert r.grant(1.0, _always) == ["east"]  # gated behind west
    r.request("west2", ["cb", "ba"], 2.0, follows=True)
    assert r.grant(2.0, _always) == []  # would wait for east, which waits for west
    assert r.blockers("west2") == {"east"}
    r.release_all("west")
    r.release_all("east")
    assert r.grant(3.0, _always) == ["west2"]
    assert r.gates("west2") == {}


def test_a_route_using_a_segment_both_ways_opens_its_own_gate():
    r = _book()
    seg = two_way_segments(NODES)["ab"].segment
    r.request("w", ["ba"], 0.0)
    r.grant(0.0)
    r.request("u", ["ab", "ba"], 1.0, follows=True)  # out along a-b and back
    assert r.grant(1.0, _always) == ["u"] and r.gated("u", seg)
    r.release_all("w")  # only u's own way back is left the other way
    assert not r.gated("u", seg)


def test_a_gate_on_the_way_back_is_that_use_and_survives_the_way_out():
    """A route out along a segment and back (b-c, then c-b), gated on the way back behind an
    aircraft going out: the gate is the use the other way (its route index, where the
    aircraft waits), and passing the way out does not take the gate with it. (On the full
    EDDF day a departure waited for such a gate at the first use, in the place where a
    pushed aircraft's taxi leg was to be set down: both stood still for good.)"""
    r = _book()
    bc = two_way_segments(NODES)["bc"].segment
    r.request("out", ["ab", "bc"], 0.0)
    assert r.grant(0.0) == ["out"]
    r.request("u", ["bc", "cb", "ba"], 1.0, follows=True)
    assert r.grant(1.0, _always) == ["u"]
    assert r.gates("u")[bc] == -1
    assert r.use_index("u", bc) == 0 and r.use_index("u", bc, -1) == 1
    r.passed("u", 1)  # on its way back: its way out is behind it
    assert r.gated("u", bc) and r.gate_overrun == 0
    assert r.opposite_holders("u", bc) == {"out"}
    r.give_way("u", bc, 2.0)
    r.passed("u", 1)
    assert r.gave_way("u", bc) and r.is_waiting("u") and r.gate_overrun == 0
    r.release_all("out")
    assert r.grant(3.0, _always) == ["u"] and not r.gated("u", bc)
    assert r.conflicts() == []


def test_no_two_opposite_holders_under_random_traffic_with_follow():
    rng = np.random.default_rng(1)
    r = _book()
    seg = two_way_segments(NODES)
    routes = [["ab", "bc", "cd"], ["cb", "ba"], ["ab"], ["ba"], ["bc", "cd"], ["cb"]]
    active: dict[str, tuple[list[str], int]] = {}
    followed = 0
    for k in range(600):
        if rng.random() < 0.5:
            name = f"v{k}"
            route = routes[rng.integers(len(routes))]
            r.request(name, route, float(k), follows=True)
            active[name] = (route, -1)
        # as in the day's traffic: never gated on the first edge (it waits at its stand)
        for name in r.grant(float(k), lambda h, i, s, o: i > 0):
            active[name] = (active[name][0], 0)
            followed += bool(r.gates(name))
        for name, (route, i) in list(active.items()):
            if i < 0 or rng.random() >= 0.5:
                continue
            if i + 1 >= len(route):
                r.release_all(name)
                del active[name]
            elif route[i + 1] in seg and r.gated(name, seg[route[i + 1]].segment):
                continue  # stops before a gated segment
            else:
                r.passed(name, i + 1)
                active[name] = (route, i + 1)
        assert r.conflicts() == []
    assert followed > 10 and r.gate_overrun == 0


def test_a_cycle_of_waits_is_a_deadlock_not_a_hold():
    # a waits on its way for a stretch that b holds; b queues behind c, c behind a
    waits = {"a": ["b"], "b": ["c"], "c": ["a"]}
    assert not any(wait_explained(v, waits.get) for v in waits)
    # the same, but b also waits for d, which is at a holding point: the chain goes on
    waits = {"a": ["b"], "b": ["c", "d"], "c": ["a"], "d": True}
    assert all(wait_explained(v, waits.get) for v in waits)
    # two ways to the same unexplained vehicle (a diamond) are not a cycle, and not a hold
    waits = {"a": ["b", "c"], "b": ["d"], "c": ["d"], "d": False}
    assert not wait_explained("a", waits.get)
    # a long queue counts as explained
    waits = {f"q{i}": [f"q{i + 1}"] for i in range(100)} | {"q100": False}
    assert wait_explained("q0", waits.get, max_depth=60)
    assert not wait_explained("q50", waits.get, max_depth=60)


def test_watchdog_reports_only_unexplained_standstill():
    w = Watchdog(limit_s=100.0)
    legit = {"held"}
    flagged = []
    for t in range(0, 301, 10):
        flagged += w.update(float(t), ["mover"], ["held", "stuck"], lambda v: v in legit)
    assert flagged == ["stuck"]


def test_watchdog_keeps_since_when_a_vehicle_stands_through_explained_waits():
    # the standstill check re-arms every limit for a wait at a hold; how long a vehicle has
    # stood (what the gridlock check asks) does not restart with it
    w = Watchdog(limit_s=100.0)
    for t in range(0, 401, 10):
        w.update(float(t), [], ["held"], lambda v: True)
    assert w.stopped_since("held") >= 300.0  # re-armed
    assert w.still_since("held", 400.0) == 0.0
    w.update(410.0, ["held"], [], lambda v: True)
    assert w.still_since("held", 410.0) == 410.0  # it moved
    w.update(420.0, [], ["held"], lambda v: True)
    w.forget("held")
    assert w.still_since("held", 430.0) == 430.0


def test_runway_crossing_waits_for_landing_and_departures_keep_separation():
    p = RunwayParams(
        takeoff_roll_s=40.0,
        departure_separation_s=90.0,
        approach_lock_s=60.0,
        line_up_and_wait=False,  # released only once the runway may be used at once
    )
    c = RunwayController({"07/25": ("07", "25")}, p)
    c.announce_landing("arr", "25", 100.0)
    c.arrive("dep1", "hpA", "07/25", "line_up", 0.0)
    c.arrive("x1", "hpX", "07/25", "crossing", 5.0)
    assert c.release(10.0) == [("x1", "hpX")]  # crossing first; landing still 90 s away
    assert c.release(11.0) == []  # runway occupied by the crosser
    c.vacated("x1", "07/25", 40.0)
    assert c.release(41.0) == []  # landing within the approach lock plus the roll
    assert c.may_land("25", 100.0)
    c.land("arr", "25", 100.0, roll_s=50.0)
    assert c.release(120.0) == [] and not c.may_land("25", 120.0)
    c.vacated("arr", "07/25", 150.0)
    assert c.release(150.0) == [("dep1", "hpA")]
    c.took_off("dep1", "07/25", 170.0)
    c.arrive("dep2", "hpA", "07/25", "line_up", 171.0)
    assert c.release(215.0) == []  # roll in progress (until 210) and separation (until 260)
    assert c.release(260.0) == [("dep2", "hpA")]
    c.took_off("dep2", "07/25", 280.0)
    c.close(400.0)
    assert overlapping_uses(c.uses) == []
    kinds = [u.kind for u in c.uses]
    assert kinds.count("takeoff") == 2 and "landing" in kinds and "crossing" in kinds


def test_line_up_and_wait_behind_a_departing_aircraft():
    p = RunwayParams(takeoff_roll_s=40.0, departure_separation_s=90.0, approach_lock_s=60.0)
    rw = "07/25"
    c = RunwayController({rw: ("07", "25")}, p)
    c.arrive("dep1", "hpA", rw, "line_up", 0.0)
    assert c.release(0.0) == [("dep1", "hpA")] and c.may_roll(rw, 10.0)
    c.took_off("dep1", rw, 10.0)
    c.arrive("dep2", "hpA", rw, "line_up", 11.0)
    c.arrive("x1", "hpX", rw, "crossing", 12.0)
    assert c.release(12.0) == [("dep2", "hpA")]  # lines up behind dep1's roll
    assert c.release(30.0) == []  # the crossing waits: runway taken
    assert not c.may_roll(rw, 49.0)  # dep1 still over the runway (until 50)
    assert not c.may_roll(rw, 99.0)  # separation (until 100)
    assert c.may_roll(rw, 100.0)
    c.took_off("dep2", rw, 100.0)
    assert c.release(139.0) == []  # dep2 rolling
    assert c.release(140.0) == [("x1", "hpX")]
    c.vacated("x1", rw, 160.0)
    c.announce_landing("arr", "25", 300.0)
    c.arrive("dep3", "hpA", rw, "line_up", 201.0)
    assert c.release(201.0) == []  # the landing is due within the approach lock and roll
    c.land("arr", "25", 300.0, roll_s=50.0)
    assert c.release(349.0) == []  # not behind a landing roll
    c.vacated("arr", rw, 350.0)
    assert c.release(350.0) == [("dep3", "hpA")]
    c.took_off("dep3", rw, 380.0)
    c.close(500.0)
    assert overlapping_uses(c.uses) == []
    assert separation_violations(c.uses, p.departure_separation_s) == []
    kinds = [u.kind for u in c.uses]
    assert kinds.count("takeoff") == 3 and kinds.count("line_up") == 3  # release to roll start


def test_runway_log_checks_find_two_line_ups_and_close_rolls():
    from etaxi_cosim.traffic.runway import RunwayUse

    two_line_ups = [RunwayUse("r", "line_up", "a", 0, 30), RunwayUse("r", "line_up", "b", 10, 40)]
    assert len(overlapping_uses(two_line_ups)) == 1
    behind = [RunwayUse("r", "takeoff", "a", 0, 40), RunwayUse("r", "line_up", "b", 5, 60)]
    assert overlapping_uses(behind) == []
    ahead = [RunwayUse("r", "line_up", "b", 0, 60), RunwayUse("r", "takeoff", "a", 5, 40)]
    assert len(overlapping_uses(ahead)) == 1  # a rolled past an aircraft lined up before it
    rolls = [RunwayUse("r", "takeoff", "a", 0, 40), RunwayUse("r", "takeoff", "b", 50, 90)]
    assert separation_violations(rolls, 60.0) == [rolls[1]]
    assert separation_violations(rolls, 50.0) == []


def test_overlap_check_finds_a_conflict():
    from etaxi_cosim.traffic.runway import RunwayUse

    uses = [RunwayUse("r", "landing", "a", 0, 50), RunwayUse("r", "crossing", "b", 40, 60)]
    assert len(overlapping_uses(uses)) == 1
    both_cross = [RunwayUse("r", "crossing", "a", 0, 50), RunwayUse("r", "crossing", "b", 40, 60)]
    assert overlapping_uses(both_cross) == []


def test_landing_roll_grows_with_exit_distance():
    assert landing_roll_s(3000.0) > landing_roll_s(2000.0) > landing_roll_s(1000.0)
    # 2 d / (v_td + v_exit) + 10 s by hand for 1,850 m: 2 * 1500 / 85 + 10
    assert landing_roll_s(1850.0) == pytest.approx(2 * 1500 / 85 + 10)


def test_speed_limits_slow_in_turns():
    t = np.linspace(0, np.pi / 2, 60)
    bend = np.c_[30 * np.cos(t), 30 * np.sin(t)]
    assert min_radius_m(bend) == pytest.approx(30.0, rel=0.02)
    v_bend = lane_speed_limit_mps(bend)
    v_straight = lane_speed_limit_mps(np.array([[0, 0], [500, 0]]))
    assert v_straight == pytest.approx(STRAIGHT_SPEED_MPS)
    assert v_bend == pytest.approx(np.sqrt(0.9 * 30.0), rel=0.02) and v_bend < v_straight


def test_standard_flows_data_and_direction():
    flows = {f.taxiway: f.heading_deg for f in load_flows("EDDF")}
    assert set(flows) >= {"N", "L"}
    west = np.array([[0.0, 0.0], [-500.0, -150.0]])
    assert not against_flow(west, flows["N"]) and against_flow(west, flows["L"])


def test_ets_accelerates_faster_than_idle_thrust_and_scales_with_lambda():
    conv = aircraft_vehicle("A320")
    ets = aircraft_vehicle("A320", "ETS-1.0")
    big = aircraft_vehicle("A320", "ETS-1.5")
    # idle thrust: 2 engines x 7 % of CFM56-5B4 rated 117.9 kN (ICAO databank via openap)
    assert conv.drive_force_n == pytest.approx(2 * 0.07 * 117_900.0)
    assert conv.accel_mps2 == pytest.approx(
        (conv.drive_force_n - 0.01 * conv.mass_kg * G_MPS2) / conv.mass_kg
    )
    # ETS: 2 x 8,250 N m at R_R = 0.5198 m (Table 4.1, 6.1); mass + (300 + 300 lambda) kg
    assert ets.drive_force_n == pytest.approx(2 * 8250.0 / 0.5198)
    assert ets.mass_kg == pytest.approx(conv.mass_kg + 600.0)
    assert big.mass_kg == pytest.approx(conv.mass_kg + 750.0)
    assert big.drive_force_n == pytest.approx(1.5 * ets.drive_force_n)
    assert conv.accel_mps2 < ets.accel_mps2 < big.accel_mps2
    assert (ets.length_m, ets.width_m) == (conv.length_m, conv.width_m)


def test_equivalent_acceleration_of_a_constant_force_is_that_force():
    v = np.linspace(0, 10, 101)
    assert equivalent_accel_mps2(v, np.full_like(v, 0.3), 10.0) == pytest.approx(0.3)


def test_trace_round_trip(tmp_path):
    s = np.linspace(0, 100, 11)
    tr = MovementTrace(
        flight_id="LH1",
        key="LH1-D",
        kind="departure",
        aircraft_type="A320",
        ets=None,
        stand="A16",
        runway="18",
        scheduled_s=100.0,
        start_s=110.0,
        end_s=300.0,
        path_s_m=s,
        path_x_m=s * 2,
        path_y_m=-s,
        path_heading_rad=np.zeros_like(s),
        path_reverse=s < 20,
        t_s=np.array([110.0, 200.0, 300.0]),
        s_m=np.array([0.0, 50.0, 100.0]),
        v_mps=np.array([0.0, 1.0, 0.0]),
        stops=(Stop("tug disconnect", "disconnect", 20.0, 130.0, 220.0),),
        holding_points=(HoldingPoint("hp6", "18/36", "line_up", 90.0, 250.0, 280.0),),
        edges=("a", "b"),
        requested_s=105.0,
    )
    back = read_trace(tr.to_parquet(tmp_path / "LH1-D.parquet"))
    assert back.key == "LH1-D" and back.ets is None and back.stops == tr.stops
    assert back.requested_s == 105.0
    arrival = dataclasses.replace(tr, key="LH2-A", kind="arrival", requested_s=None)
    assert read_trace(arrival.to_parquet(tmp_path / "LH2-A.parquet")).requested_s is None
    assert back.holding_points == tr.holding_points and back.edges == ("a", "b")
    np.testing.assert_array_equal(back.path_reverse, tr.path_reverse)
    np.testing.assert_allclose(back.v_mps, tr.v_mps)
    s_min, t_min = back.min_times()
    assert s_min.tolist() == [90.0] and t_min.tolist() == [280.0 - 110.0]


def _straight_departure(path_s, t_s, s_m, v_mps, holds, *, push_m: float, ets=None):
    """A departure along a straight path on the x axis, pushed back over its first
    ``push_m``, starting at 100 s."""
    return MovementTrace(
        flight_id="LH3",
        key="LH3-D",
        kind="departure",
        aircraft_type="A320",
        ets=ets,
        stand="A1",
        runway="21R",
        scheduled_s=100.0,
        start_s=100.0,
        end_s=float(t_s[-1]),
        path_s_m=path_s,
        path_x_m=path_s,
        path_y_m=0 * path_s,
        path_heading_rad=np.zeros_like(path_s),
        path_reverse=path_s <= push_m,
        t_s=t_s,
        s_m=s_m,
        v_mps=v_mps,
        holding_points=holds,
    )


def test_min_times_leave_out_holds_that_cannot_bind():
    """Minimum passing times along a route must increase: a hold whose clearance is not later
    than an earlier hold's (before the start: 0) binds nothing and is left out (on GCLP the
    profiles of such movements failed)."""
    s = np.array([0.0, 500.0, 1000.0, 1500.0, 2000.0])
    holds = tuple(
        HoldingPoint(f"hp{k}", "03L/21R", "crossing", s_m, arr, rel, clearance_s=clr)
        for k, (s_m, arr, rel, clr) in enumerate(
            [
                (300.0, 150.0, 150.0, 50.0),  # clear before the start: 0
                (600.0, 200.0, 200.0, 80.0),  # 0 again: left out
                (900.0, 400.0, 500.0, 500.0),
                (1200.0, 600.0, 600.0, 350.0),  # clear before the last: left out
                (1800.0, 900.0, 950.0, 940.0),
            ]
        )
    )
    tr = _straight_departure(
        s, np.array([100.0, 1000.0]), np.array([0.0, 2000.0]), np.zeros(2), holds, push_m=0.0
    )
    s_min, t_min = tr.min_times()
    assert s_min.tolist() == [300.0, 900.0, 1800.0]
    assert t_min.tolist() == [0.0, 400.0, 840.0]
    # what a profile path accepts: both increase along the route
    assert np.all(np.diff(s_min) > 0) and np.all(np.diff(t_min) > 0)


def test_traffic_waits_are_where_the_trace_stood_for_the_traffic():
    """Where the SUMO trace stood still 10 s or more, away from the pushback (its end is the
    tug's disconnect) and from the 30 m before a holding point, the aircraft may pass no
    earlier than it moved off there; merged with the holds' clearances, the minimum times
    stay increasing along the route."""
    t = np.arange(100.0, 701.0, 1.0)
    s = np.interp(
        t,
        [100, 130, 150, 200, 260, 300, 305, 400, 460, 500, 560, 700],
        [0, 60, 60, 400, 400, 600, 600, 900, 900, 1170, 1170, 2000],
    )
    v = np.gradient(s, t)
    v[np.abs(v) < 1e-9] = 0.0
    hold = HoldingPoint("hp1", "18", "line_up", 1180.0, 500.0, 560.0, clearance_s=555.0)
    path_s = np.linspace(0.0, 2000.0, 401)
    tr = _straight_departure(path_s, t, s, v, (hold,), push_m=60.0, ets="ETS-1.0")
    s_w, t_w = tr.traffic_waits()
    # 130-150 s at the push's end: the disconnect; 300-305 s: too short; 460 s at 900 m: a
    # queue; 500-560 s at 1,170 m: the hold's own wait
    assert s_w.tolist() == [400.0, 900.0] and t_w.tolist() == [159.0, 359.0]  # last standing
    s_min, t_min = tr.min_times(traffic_waits=True)
    assert s_min.tolist() == [400.0, 900.0, 1180.0]
    assert t_min.tolist() == [159.0, 359.0, 455.0]
    assert tr.min_times()[0].tolist() == [1180.0]  # the holds alone, as before
    # a queue closing up stop by stop (400 m, then 420 m): one wait, the last
    s2 = np.interp(
        t, [100, 130, 150, 200, 260, 270, 330, 700], [0, 60, 60, 400, 400, 420, 420, 2000]
    )
    v2 = np.gradient(s2, t)
    v2[np.abs(v2) < 1e-9] = 0.0
    queue = dataclasses.replace(tr, s_m=s2, v_mps=v2, holding_points=())
    s_q, t_q = queue.traffic_waits()
    assert s_q.tolist() == [420.0] and t_q.tolist() == [229.0]


def _lineup_clearance(arrival_s: float) -> tuple[float, float]:
    """(release, clearance) of a line-up behind a take-off at 100 s (roll 40 s, sep. 90 s),
    released only once it may roll at once (no line up and wait)."""
    p = RunwayParams(
        takeoff_roll_s=40.0,
        departure_separation_s=90.0,
        approach_lock_s=60.0,
        line_up_and_wait=False,
    )
    c = RunwayController({"07/25": ("07", "25")}, p)
    c.arrive("dep1", "hpA", "07/25", "line_up", 90.0)
    released = None
    for t in range(90, 400):  # the simulation steps the controller every second
        if t == int(arrival_s):
            c.arrive("dep2", "hpA", "07/25", "line_up", float(t))
        for veh, _ in c.release(float(t)):
            if veh == "dep1":
                c.took_off("dep1", "07/25", 100.0)
            else:
                released = float(t)
        if released is not None:
            break
    return released, c.clearance_s("dep2")


def test_clearance_is_independent_of_the_aircrafts_own_arrival():
    # the runway allows the next line-up from 190 s (separation after the 100 s take-off)
    early = _lineup_clearance(120.0)
    late = _lineup_clearance(250.0)
    assert early == (190.0, 190.0)  # waited: released when cleared
    assert late[0] == 250.0  # arrived after the clearance: released on arrival ...
    assert late[1] == 190.0  # ... but its clearance (the minimum passing time) did not move


def test_advance_clearance_lets_an_approaching_aircraft_roll_through_in_turn():
    c = RunwayController({"07/25": ("07", "25")}, RunwayParams(departure_separation_s=60.0))
    assert c.clear_ahead("dep1", "07/25", "line_up", 10.0)  # free runway: roll through
    assert not c.clear_ahead("dep2", "07/25", "line_up", 11.0)  # runway now taken by dep1
    c.took_off("dep1", "07/25", 20.0)
    c.arrive("dep3", "hpA", "07/25", "line_up", 30.0)
    assert not c.clear_ahead("dep2", "07/25", "line_up", 90.0)  # dep3 waits: it goes first
    assert c.release(90.0) == [("dep3", "hpA")]
    c.took_off("dep3", "07/25", 95.0)
    c.close(300.0)
    assert overlapping_uses(c.uses) == []
    assert c.clearance_s("dep1") == 10.0 and c.clearance_s("dep2") is None


@pytest.mark.parametrize("limit", [-1, 2.5, True])
def test_departure_limit_must_be_a_count(limit):
    from etaxi_cosim.errors import InputError
    from etaxi_cosim.traffic.simulation import SimulationOptions

    with pytest.raises(InputError, match="departure_limit"):
        SimulationOptions(departure_limit=limit)


def test_sumo_paths_with_a_comma_are_refused(tmp_path):
    """SUMO reads a file option as a comma-separated list: an output folder with a comma in
    its name made it fail to open ``fcd.xml.gz`` deep in a day run; it is refused first."""
    from etaxi_cosim.errors import InputError
    from etaxi_cosim.traffic.sumo_adapter import Sumo, SumoOptions

    net = tmp_path / "net.net.xml"
    assert (
        "--fcd-output" in Sumo(net, SumoOptions(fcd_file=tmp_path / "a" / "fcd.xml.gz")).command()
    )
    with pytest.raises(InputError, match="comma"):
        Sumo(net, SumoOptions(fcd_file=tmp_path / "a,b" / "fcd.xml.gz")).command()


def test_sumo_errors_name_what_failed_and_let_other_errors_through():
    """libsumo's exceptions become :class:`SimulationError` naming the call; others pass."""
    libsumo = pytest.importorskip("libsumo")
    from etaxi_cosim.errors import SimulationError
    from etaxi_cosim.traffic.sumo_adapter import _sumo_errors

    with pytest.raises(SimulationError, match=r"^SUMO: speed of LH1-D: boom"):
        with _sumo_errors("speed of LH1-D"):
            raise libsumo.TraCIException("boom")
    with pytest.raises(SimulationError, match=r"^SUMO fatal error: step: gone"):
        with _sumo_errors("step"):
            raise libsumo.FatalTraCIError("gone")
    with pytest.raises(KeyError):
        with _sumo_errors("step"):
            raise KeyError("not SUMO's")
    with _sumo_errors("step"):
        pass
