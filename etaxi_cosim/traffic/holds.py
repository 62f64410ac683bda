"""Holding points before every runway entry and crossing (step 5 of :mod:`.airport`).

A holding point lies on each taxiway way into a runway at ``dist_m`` from the runway
centreline (ICAO: 90 m for a code-4 precision runway, thesis section 2.2.2). The segment is
split there, so the holding point is the end of a segment -- a SUMO stop at the lane end.
Where the taxiway branches closer to the runway, every branch gets its own holding point at
the distance; where there is no room (a link between two runways, a stand beside a runway)
the hold is half-way along the segment and ``distance_m`` says how far from the runway it
is. A link that leaves a runway and rejoins the same runway (on the runway strip) and a
way already held for the runway upstream get no second holding point. Kind ``crossing``
where taxiways leave the runway on the other side within ``window_m`` along it, else
``entry``.
"""

from __future__ import annotations

import itertools
import math
from collections import defaultdict
from dataclasses import replace

from .airport_model import BuildState, HoldingPoint, Runway, Segment, natural_key, runway_side
from .geometry import split_polyline


def place_holds(
    w: BuildState,
    segments: dict[str, Segment],
    runways: dict[str, Runway],
    dist_m: float,
    window_m: float,
) -> dict[str, HoldingPoint]:
    node_runway = {n: rw for rw in runways.values() for n in rw.nodes}
    # which sides of each runway node have taxiways (for entry/crossing)
    sides: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for s in segments.values():
        if s.kind == "runway":
            continue
        for end, far in ((s.to_node, s.shape[0]), (s.from_node, s.shape[-1])):
            rw = node_runway.get(end)
            if rw is None:
                continue
            t, off = runway_side(rw, far)
            t_n, _ = runway_side(rw, w.xy[end])
            sides[rw.name].append((t_n, math.copysign(1.0, off)))
    holds: dict[str, HoldingPoint] = {}
    counter = 0
    min_piece = 5.0

    def split_at(seg: Segment, rw: Runway) -> float | None:
        """Arc length from ``seg``'s start where the centreline distance reaches dist_m."""
        shape = seg.shape
        cum = [0.0]
        for a, b in itertools.pairwise(shape):
            cum.append(cum[-1] + math.dist(a, b))
        for i in range(len(shape) - 1, 0, -1):
            da = abs(runway_side(rw, shape[i - 1])[1])
            db = abs(runway_side(rw, shape[i])[1])
            if da >= dist_m > db:
                f = (dist_m - db) / (da - db) if da != db else 0.0
                s_split = cum[i] - min(max(f, 0.0), 1.0) * (cum[i] - cum[i - 1])
                if cum[-1] < 2 * min_piece:
                    return None
                # keep both pieces at least min_piece long (moves the hold by < 5 m)
                return min(max(s_split, min_piece), cum[-1] - min_piece)
        return None

    hold_runway: dict[str, str] = {}  # hold node -> runway it holds for

    def plan(seg: Segment, rw: Runway, depth: int, seen: set[str]) -> list[tuple[str, float]]:
        """(segment id, split arc length) for every branch that leads into ``seg``."""
        seen.add(seg.id)
        at = split_at(seg, rw)
        if at is not None:
            return [(seg.id, at)]
        start = seg.from_node
        if node_runway.get(start) is rw or hold_runway.get(start) == rw.name:
            # a link that leaves this runway and rejoins it, or a way already held for this
            # runway upstream: no second holding point
            return []
        ups = [
            x
            for x in segments.values()
            if x.to_node == start and x.id != seg.twin and x.kind != "runway" and x.id not in seen
        ]
        stop = w.kind.get(start) in ("runway", "threshold", "stand", "hold") or depth >= 4
        if ups and not stop:
            out: list[tuple[str, float]] = []
            for up in sorted(ups, key=lambda x: natural_key(x.id)):
                out += plan(up, rw, depth + 1, seen)
            if out:
                return out
        # no room before the runway (a segment between two runways, a stand beside the
        # runway): hold half-way along the segment, its distance reported
        if seg.length_m >= 2 * min_piece:
            return [(seg.id, seg.length_m / 2.0)]
        return []

    def entering() -> list[str]:
        return sorted(
            (
                x.id
                for x in segments.values()
                if x.kind != "runway" and x.to_node in node_runway and x.id not in processed
            ),
            key=natural_key,
        )

    processed: set[str] = set()
    while True:
        todo = entering()
        if not todo:
            break
        sid = todo[0]
        processed.add(sid)
        s = segments[sid]
        rw = node_runway[s.to_node]
        t_n, _ = runway_side(rw, w.xy[s.to_node])
        _, far_off = runway_side(rw, s.shape[0])
        side = math.copysign(1.0, far_off)
        crossing = any(
            sd != side and abs(tn - t_n) <= window_m for tn, sd in sides.get(rw.name, [])
        )
        splits = plan(s, rw, 0, set())
        if not splits:
            w.notes.append(f"no holding point possible before {rw.name} on segment {sid}")
        for seg_id, at in splits:
            seg = segments[seg_id]
            counter += 1
            hid = f"hp{counter}"
            head, tail = split_polyline(list(seg.shape), at)
            w.xy[hid] = head[-1]
            w.kind[hid] = "hold"
            hold_runway[hid] = rw.name
            old_twin = seg.twin
            tail_id, twin_tail_id = split_segment(segments, seg, head, tail, hid)
            if seg_id == sid:
                processed.add(tail_id)  # the piece from the hold into the runway
            # holds at the old ends of the split segments now end the tail pieces
            for hk, hv in list(holds.items()):
                if hv.segment == seg_id:
                    holds[hk] = replace(hv, segment=tail_id)
                elif old_twin is not None and hv.segment == old_twin and twin_tail_id:
                    holds[hk] = replace(hv, segment=twin_tail_id)
            p = w.xy[hid]
            holds[hid] = HoldingPoint(
                id=hid,
                runway=rw.name,
                taxiway=s.taxiway,
                kind="crossing" if crossing else "entry",
                node=hid,
                segment=seg_id,
                runway_node=s.to_node,
                x_m=p[0],
                y_m=p[1],
                distance_m=abs(runway_side(rw, p)[1]),
            )
    return holds


def split_segment(
    segments: dict[str, Segment], s: Segment, head: list, tail: list, hid: str
) -> tuple[str, str | None]:
    """Split ``s`` (and its twin) at node ``hid``: s -> s (to hid) + tail (hid onwards).

    The twin keeps its id for the piece ending at ``hid``. Returns the ids of the tail
    piece and of the twin's tail piece (None without a twin).
    """

    def fresh(base: str) -> str:
        k, cand = 1, f"{base}h"
        while cand in segments:
            k += 1
            cand = f"{base}h{k}"
        return cand

    tail_id = fresh(s.id)
    twin_tail_id = None
    seg_head = replace(s, to_node=hid, shape=tuple(head))
    seg_tail = replace(s, id=tail_id, from_node=hid, shape=tuple(tail))
    if s.twin and s.twin in segments:
        t = segments[s.twin]
        twin_head_id = t.id  # runway -> hold keeps the twin's id
        twin_tail_id = fresh(t.id)
        t_head = replace(t, to_node=hid, shape=tuple(reversed(tail)), twin=tail_id)
        t_tail = replace(t, id=twin_tail_id, from_node=hid, shape=tuple(reversed(head)), twin=s.id)
        seg_head = replace(seg_head, twin=twin_tail_id)
        seg_tail = replace(seg_tail, twin=twin_head_id)
        segments[twin_head_id] = t_head
        segments[twin_tail_id] = t_tail
    segments[s.id] = seg_head
    segments[tail_id] = seg_tail
    return tail_id, twin_tail_id
