"""Junction locks and the reservation rules of requests made on the way (pure logic)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from etaxi_cosim.traffic.junction_locks import (
    PUSHBACK_PASSAGE,
    TAIL_PASSAGE,
    JunctionLocks,
    passages,
)
from etaxi_cosim.traffic.reservation import DirectionalReservation, Watchdog, two_way_segments

NODES = {"ab": ("a", "b"), "ba": ("b", "a"), "bc": ("b", "c"), "cb": ("c", "b")}


def test_passages_span_the_junction_lanes_of_a_route():
    lanes = ["e1_0", ":n1_0_0", ":n1_1_0", "e2_0", ":n2_3_0", "e3_0"]
    length = [100.0, 5.0, 7.0, 50.0, 10.0, 30.0]
    start = np.concatenate([[0.0], np.cumsum(length)[:-1]])
    p = passages(lanes, start, length)
    assert [q.node for q in p] == ["n1", "n2"]
    assert p[0].lanes == (":n1_0_0", ":n1_1_0")
    assert (p[0].s_in_m, p[0].s_out_m) == (100.0, 112.0)
    assert (p[1].s_in_m, p[1].s_out_m) == (162.0, 172.0)
    assert passages(["e1_0", "e2_0"], [0.0, 10.0], [10.0, 5.0]) == []


def test_one_way_through_a_junction_at_a_time_but_a_file_may_follow():
    j = JunctionLocks()
    straight, turn = (":n_0_0",), (":n_1_0",)
    assert j.take("a", "n", straight)
    assert j.take("b", "n", straight)  # following a on the same way through
    assert not j.take("c", "n", turn)  # crossing or diverging: waits
    j.release("a", "n")
    assert not j.may_enter("c", "n", turn)  # b still in it
    j.release_all("b")
    assert j.take("c", "n", turn)
    assert j.conflicts() == []
    j.force("d", "n", straight)  # could not stop: recorded, and seen as a conflict
    assert j.conflicts() == ["n"]


def test_a_tail_on_the_node_keeps_through_traffic_out_but_not_a_pushback():
    """An aircraft driven off from the node where its push ended holds it until its tail has
    left: through traffic waits (its wingspan would sweep the tail), another pushback ending
    on the node may come (neither crosses it), and then through traffic waits for both."""
    j = JunctionLocks()
    tail, push, through = (TAIL_PASSAGE, "A-D"), (PUSHBACK_PASSAGE, "B-D"), (":n_0_0",)
    assert j.take("A", "n", tail)
    assert not j.may_enter("C", "n", through)
    assert j.take("B", "n", push)
    assert not j.take("C", "n", through)
    assert not j.take(
        "D", "n", (PUSHBACK_PASSAGE, "D-D")
    )  # two pushbacks ending on it: one at a time
    assert j.conflicts() == []
    j.release_all("A")
    assert not j.may_enter("C", "n", through)  # the pushback still ends there
    j.release_all("B")
    assert j.take("C", "n", through)
    assert not j.may_enter("A", "n", tail) and not j.may_enter("B", "n", push)
    j.force("A", "n", tail)
    assert j.conflicts() == ["n"]


def test_no_two_ways_through_a_junction_under_random_traffic():
    rng = np.random.default_rng(1)
    j = JunctionLocks()
    ways = [(":n_0_0",), (":n_1_0",), (":n_2_0",)]
    inside: dict[str, tuple[str, ...]] = {}
    for k in range(500):
        name = f"v{k % 23}"
        if name in inside:
            if rng.random() < 0.4:
                j.release(name, "n")
                del inside[name]
        elif j.take(name, "n", ways[rng.integers(3)]):
            inside[name] = j.holders("n")[name]
        assert j.conflicts() == []
        assert len(set(inside.values())) <= 1


def test_request_on_the_way_ignores_claims_but_claims_itself():
    r = DirectionalReservation(two_way_segments(NODES), claim_after_s=0.0)
    r.request("east", ["ab"], 0.0)
    assert r.grant(0.0) == ["east"]
    r.request("west", ["ba"], 1.0)  # at a stand: held up by east, so it claims ab
    r.request("moving", ["ab", "bc"], 2.0, yields=False, claims=True)
    # a yielding request would wait on west's claim; one made on the way must not (aircraft
    # may queue behind it), it waits only for holders -- and there are none the other way
    assert r.grant(2.0) == ["moving"]
    r.release_all("east")
    r.release_all("moving")
    assert r.grant(3.0) == ["west"]
    # held up in turn, the request made on the way claims: a later yielding request waits
    r.request("moving2", ["ab"], 4.0, yields=False, claims=True)
    r.request("west2", ["ba"], 5.0)
    assert r.grant(5.0) == []
    r.release_all("west")
    assert r.grant(6.0) == ["moving2"]
    assert r.conflicts() == []


def test_watchdog_waits_a_grace_period_before_it_reports():
    w = Watchdog(limit_s=100.0, grace_s=30.0)
    state = {"x": True}
    flagged = []
    for t in range(0, 300):
        if t == 150:
            state["x"] = False  # what explained the stop ended this step
        if t == 160:
            state["x"] = True  # and a new reason (it queues again) within the grace
        flagged += w.update(float(t), [], ["x"], lambda v: state[v])
    assert flagged == []
    for t in range(300, 400):
        flagged += w.update(float(t), [], ["x"], lambda v: False)
    assert flagged == ["x"]


def test_queue_closing_up_from_its_head_leaves_only_the_room_its_head_allows():
    """Keep the junction clear: three aircraft ahead roll nose to tail (gaps of 2.5-2.8 m)
    towards the stop line of a stretch 100 m ahead of the first two, but the third, at the
    head, stops after 20 m. The one behind can advance 27.9 m, not the 102.5 m the first
    one's own stop line would allow (it then entered junction 281 on the full EDDF day's
    stretch-by-stretch feedback round, stood in it, and the day gridlocked)."""
    from etaxi_cosim.traffic.junction_locks import queue_advance_m

    assert queue_advance_m([2.5, 2.6, 2.8], [100.0, 100.0, 20.0]) == pytest.approx(27.9)
    assert queue_advance_m([2.5], [100.0]) == pytest.approx(102.5)
    # one standing ahead: only the gaps; nobody ahead, or none with a reason to stop: free
    assert queue_advance_m([3.0, 4.0, 5.0], [50.0, 0.0, 80.0]) == pytest.approx(7.0)
    assert queue_advance_m([], []) == math.inf
    assert queue_advance_m([3.0, 4.0], [math.inf, math.inf]) == math.inf
