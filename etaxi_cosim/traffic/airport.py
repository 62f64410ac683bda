"""Source-independent airport graph: nodes, directed segments, stands, runways, holding points.

:func:`build_airport` turns what an importer read (:class:`~.source.SourceNetwork`) into an
:class:`AirportGraph` in local metres:

1. **Projection** to a transverse Mercator plane about the airport origin (:mod:`.projection`).
2. **Repairs** from the project's own data (``sumo_nets/<ICAO>/airport.toml``): added or
   removed arcs, each with its reason; they are recorded in :attr:`AirportGraph.repairs`.
3. **Runways** from the threshold file (or, for OSM sources without one, from the runway
   ways): the true runway ends. Source nodes flagged on-runway are snapped onto the nearest
   centreline, arcs lying along a runway are replaced by runway segments, and every taxiway
   arc that crosses a centreline gets a node on it. Each runway becomes a chain of directed
   segments per direction (designator ``"18"`` runs from threshold 18 towards 36).
4. **Chains**: runs of arcs between decision nodes (junctions, stands, runway nodes,
   pushback ends, designator changes) are merged into one segment with a polyline, so the
   SUMO network has few, long edges and junctions only where there is a choice.
5. **Holding points** before every runway entry and crossing (:mod:`.holds`).
6. **Stands** with their pushback leg (segments from the stand to the pushback end, driven
   backwards, thesis section 2.1.3) and their taxi-in leg (:mod:`.stands`).

The data model is in :mod:`.airport_model`.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field, replace

from ..errors import InputError
from .airport_config import RepairEntry
from .airport_model import (
    HOLD_DISTANCE_M,
    RUNWAY_MERGE_M,
    RUNWAY_PAVEMENT_HALF_M,
    RUNWAY_SNAP_MAX_M,
    AirportGraph,
    BuildState,
    HoldingPoint,
    Node,
    Repair,
    Runway,
    Segment,
    Stand,
    natural_key,
    safe_id,
)
from .geometry import Point, heading_deg, point_at, project_on_line, segment_intersection
from .holds import place_holds
from .projection import LocalProjection
from .source import SourceArc, SourceNetwork
from .stands import stand_legs
from .thresholds import RunwayEnds, Threshold

# ---------------------------------------------------------------------------------------
# build steps
# ---------------------------------------------------------------------------------------


def _origin(net: SourceNetwork, runways: tuple[RunwayEnds, ...]) -> LocalProjection:
    if runways:
        lats = [t.lat_deg for r in runways for t in (r.a, r.b)]
        lons = [t.lon_deg for r in runways for t in (r.a, r.b)]
    else:
        lats = [n.lat_deg for n in net.nodes.values()]
        lons = [n.lon_deg for n in net.nodes.values()]
    return LocalProjection(round(sum(lats) / len(lats), 5), round(sum(lons) / len(lons), 5))


def _apply_manual(w: BuildState, repairs: tuple[RepairEntry, ...], origin: str) -> None:
    for r in repairs:
        if r.action == "pushback_end":
            continue  # applied to the stands
        for n in (r.begin, r.end):
            if n not in w.xy:
                raise InputError(f"repair names unknown node {n!r}", source=origin)
        pairs = [(r.begin, r.end)] if r.one_way else [(r.begin, r.end), (r.end, r.begin)]
        if r.action == "add":
            for b, e in pairs:
                w.arcs[(b, e)] = SourceArc(b, e, r.taxiway, pushback=r.pushback)
            gap = math.dist(w.xy[r.begin], w.xy[r.end])
            w.repairs.append(
                Repair(
                    "add_arc",
                    f"{r.begin}-{r.end} ({r.taxiway or 'unnamed'}, {gap:.1f} m)",
                    r.reason,
                    origin,
                )
            )
        elif r.action == "remove":
            found = [p for p in pairs if p in w.arcs]
            if not found:
                raise InputError(f"repair removes missing arc {r.begin}-{r.end}", source=origin)
            for p in found:
                del w.arcs[p]
            w.repairs.append(Repair("remove_arc", f"{r.begin}-{r.end}", r.reason, origin))
        else:
            raise InputError(f"unknown repair action {r.action!r}", source=origin, field="action")


@dataclass
class _RunwayWork:
    ends: RunwayEnds
    a: Point
    b: Point
    nodes: dict[str, float] = field(default_factory=dict)  # node -> t along a->b

    @property
    def length(self) -> float:
        return math.dist(self.a, self.b)


def _runway_defs(
    net: SourceNetwork, thresholds: tuple[RunwayEnds, ...], proj: LocalProjection
) -> list[_RunwayWork]:
    if not thresholds:
        derived = []
        for r in net.runways:
            (la1, lo1), (la2, lo2) = r.ends
            h = heading_deg(proj.point(la1, lo1), proj.point(la2, lo2))
            derived.append(
                RunwayEnds(
                    Threshold(r.designators[0], la1, lo1, round(h, 2)),
                    Threshold(r.designators[1], la2, lo2, round((h + 180) % 360, 2)),
                )
            )
        thresholds = tuple(derived)
    if not thresholds:
        raise InputError(
            "the source gives no runways: pass a threshold file (--thresholds)",
            source=net.source,
        )
    out = []
    for r in thresholds:
        out.append(
            _RunwayWork(
                r, proj.point(r.a.lat_deg, r.a.lon_deg), proj.point(r.b.lat_deg, r.b.lon_deg)
            )
        )
    return out


def _integrate_runways(w: BuildState, rws: list[_RunwayWork], on_runway: set[str]) -> None:
    """Snap on-runway nodes, replace along-runway arcs, insert crossing nodes."""
    node_rw: dict[str, int] = {}
    for rw in rws:
        for end, thr in ((rw.a, rw.ends.a), (rw.b, rw.ends.b)):
            nid = f"thr{safe_id(thr.designator)}"
            w.xy[nid] = end
            w.kind[nid] = "threshold"
        rw.nodes[f"thr{safe_id(rw.ends.a.designator)}"] = 0.0
        rw.nodes[f"thr{safe_id(rw.ends.b.designator)}"] = rw.length
    merged: dict[str, str] = {}
    for nid in sorted(on_runway, key=natural_key):
        best = None
        for k, rw in enumerate(rws):
            t, off, length = project_on_line(w.xy[nid], rw.a, rw.b)
            if -150.0 <= t <= length + 150.0 and abs(off) <= RUNWAY_SNAP_MAX_M:
                if best is None or abs(off) < best[2]:
                    best = (k, t, abs(off))
        if best is None:
            w.notes.append(
                f"node {nid} is marked on-runway but lies on no runway of the thresholds"
            )
            continue
        k, t, off = best
        rw = rws[k]
        t_c = min(max(t, 0.0), rw.length)
        foot = point_at(rw.a, rw.b, t_c)
        moved = math.dist(foot, w.xy[nid])
        # a node at a runway end becomes that end
        end_id = None
        if t_c <= RUNWAY_MERGE_M:
            end_id = f"thr{safe_id(rw.ends.a.designator)}"
        elif t_c >= rw.length - RUNWAY_MERGE_M:
            end_id = f"thr{safe_id(rw.ends.b.designator)}"
        if end_id is not None:
            merged[nid] = end_id
            w.repairs.append(
                Repair(
                    "snap",
                    f"node {nid} -> runway end {end_id} ({moved:.1f} m)",
                    f"on-runway node at the end of runway {rw.ends.name}",
                )
            )
            continue
        if moved > 1.0:
            w.repairs.append(
                Repair(
                    "snap",
                    f"node {nid} onto {rw.ends.name} centreline ({moved:.1f} m)",
                    "on-runway node moved onto the centreline of the threshold file",
                )
            )
        w.xy[nid] = foot
        w.kind[nid] = "runway"
        rw.nodes[nid] = t_c
        node_rw[nid] = k
    if merged:
        new_arcs = {}
        for (b, e), arc in w.arcs.items():
            b2, e2 = merged.get(b, b), merged.get(e, e)
            if b2 != e2:
                new_arcs[(b2, e2)] = replace(arc, begin=b2, end=e2)
        w.arcs = new_arcs
        for nid in merged:
            w.xy.pop(nid, None)
            w.kind.pop(nid, None)
    for k, rw in enumerate(rws):
        for end in (f"thr{safe_id(rw.ends.a.designator)}", f"thr{safe_id(rw.ends.b.designator)}"):
            node_rw[end] = k
    # intersecting runways share a node where their centrelines cross
    for i, ra in enumerate(rws):
        for rb in rws[i + 1 :]:
            hit = segment_intersection(ra.a, ra.b, rb.a, rb.b)
            if hit is None:
                continue
            nid = f"xr{safe_id(ra.ends.a.designator)}_{safe_id(rb.ends.a.designator)}"
            w.xy[nid] = point_at(ra.a, ra.b, hit[0] * ra.length)
            w.kind[nid] = "runway"
            ra.nodes[nid] = hit[0] * ra.length
            rb.nodes[nid] = hit[1] * rb.length
            w.repairs.append(
                Repair(
                    "runway_intersection",
                    f"{nid}: {ra.ends.name} x {rb.ends.name}",
                    "intersecting runways share a node where their centrelines cross",
                )
            )
    # arcs along a runway are replaced by the runway's own segments
    along = [p for p in w.arcs if p[0] in node_rw and node_rw.get(p[0]) == node_rw.get(p[1])]
    for p in along:
        del w.arcs[p]
    if along:
        w.repairs.append(
            Repair(
                "runway_arcs_replaced",
                f"{len(along)} arcs along runways",
                "runways rebuilt between the thresholds of the threshold file",
            )
        )
    # taxiway arcs crossing a centreline get a node on it
    counter = 0
    done: set[frozenset[str]] = set()
    for (b, e), _arc in sorted(w.arcs.items()):
        key = frozenset((b, e))
        if key in done:
            continue
        done.add(key)
        for k, rw in enumerate(rws):
            if node_rw.get(b) == k or node_rw.get(e) == k:
                continue
            hit = segment_intersection(w.xy[b], w.xy[e], rw.a, rw.b)
            if hit is None:
                continue
            counter += 1
            nid = f"x{counter}"
            w.xy[nid] = point_at(rw.a, rw.b, hit[1] * rw.length)
            w.kind[nid] = "runway"
            rw.nodes[nid] = hit[1] * rw.length
            node_rw[nid] = k
            for p, q in ((b, e), (e, b)):
                if (p, q) in w.arcs:
                    arc = w.arcs.pop((p, q))
                    w.arcs[(p, nid)] = replace(arc, begin=p, end=nid)
                    w.arcs[(nid, q)] = replace(arc, begin=nid, end=q)
            w.repairs.append(
                Repair(
                    "crossing_node",
                    f"{nid} on {rw.ends.name} between {b} and {e}",
                    "taxiway arc crosses the runway centreline without a node",
                )
            )
            break


def _chains(
    w: BuildState, stand_nodes: set[str], keep: set[str]
) -> list[tuple[list[str], SourceArc]]:
    """Maximal node chains between decision nodes; one entry per undirected chain."""
    nbrs: dict[str, set[str]] = defaultdict(set)
    for b, e in w.arcs:
        nbrs[b].add(e)
        nbrs[e].add(b)

    def sig(u: str, v: str) -> tuple:
        f, r = w.arcs.get((u, v)), w.arcs.get((v, u))
        arc = f or r
        return (arc.taxiway, arc.pushback, f is not None, r is not None)

    def is_break(n: str) -> bool:
        if n in stand_nodes or n in keep or w.kind.get(n) in ("runway", "threshold"):
            return True
        if len(nbrs[n]) != 2:
            return True
        p, q = sorted(nbrs[n])
        s1, s2 = sig(p, n), sig(n, q)
        return s1 != s2

    visited: set[frozenset[str]] = set()
    chains = []
    for start in sorted(nbrs, key=natural_key):
        if not is_break(start):
            continue
        for nxt in sorted(nbrs[start], key=natural_key):
            if frozenset((start, nxt)) in visited:
                continue
            path = [start, nxt]
            visited.add(frozenset((start, nxt)))
            while not is_break(path[-1]):
                cur = path[-1]
                step = [n for n in nbrs[cur] if frozenset((cur, n)) not in visited]
                if not step:
                    break
                visited.add(frozenset((cur, step[0])))
                path.append(step[0])
            arc = w.arcs.get((path[0], path[1])) or w.arcs[(path[1], path[0])]
            chains.append((path, arc))
    # isolated rings without any decision node
    for b, e in sorted(w.arcs):
        if frozenset((b, e)) not in visited:
            keep.add(b)
            return _chains(w, stand_nodes, keep)
    return chains


def build_airport(
    net: SourceNetwork,
    icao: str,
    thresholds: tuple[RunwayEnds, ...] = (),
    repairs: tuple[RepairEntry, ...] = (),
    repairs_origin: str = "repairs",
    hold_distance_m: float = HOLD_DISTANCE_M,
    crossing_window_m: float = 60.0,
) -> AirportGraph:
    """Build the projected airport graph from an imported source network.

    Parameters
    ----------
    net : SourceNetwork
        What an importer read.
    icao : str
        ICAO code of the airport.
    thresholds : tuple of RunwayEnds
        Runway ends from the threshold file; empty to use the source's runway ways.
    repairs : tuple of RepairEntry
        The project's documented repairs of this source.
    hold_distance_m : float
        Distance of holding points from the runway centreline [m].
    crossing_window_m : float
        Taxiways meeting a runway within this distance along it on both sides make a
        crossing [m].
    """
    proj = _origin(net, thresholds)
    xy = {nid: proj.point(n.lat_deg, n.lon_deg) for nid, n in net.nodes.items()}
    stand_nodes = {s.node for s in net.stands}
    kind = {nid: ("stand" if nid in stand_nodes else "taxi") for nid in net.nodes}
    arcs: dict[tuple[str, str], SourceArc] = {}
    for a in net.arcs:
        arcs.setdefault((a.begin, a.end), a)
    w = BuildState(xy, kind, arcs, [], list(net.notes))
    _apply_manual(w, repairs, repairs_origin)
    net = _apply_stand_repairs(net, repairs, repairs_origin, w)
    rws = _runway_defs(net, thresholds, proj)
    on_runway = {nid for nid, n in net.nodes.items() if n.on_runway and nid not in stand_nodes}
    # nodes on the runway pavement that the source does not flag (paths along the runway)
    for nid in sorted(set(w.xy) - on_runway - stand_nodes, key=natural_key):
        for rw in rws:
            t, off, length = project_on_line(w.xy[nid], rw.a, rw.b)
            if abs(off) <= RUNWAY_PAVEMENT_HALF_M and -60.0 <= t <= length + 60.0:
                on_runway.add(nid)
                w.repairs.append(
                    Repair(
                        "on_runway",
                        f"node {nid} ({abs(off):.1f} m from the {rw.ends.name} centreline)",
                        "node on the runway pavement not flagged on-runway by the source",
                    )
                )
                break
    _integrate_runways(w, rws, on_runway)
    pushback_ends = {s.pushback_end for s in net.stands if s.pushback_end in w.xy}

    segments: dict[str, Segment] = {}
    counters: dict[str, int] = defaultdict(int)

    def new_id(prefix: str) -> str:
        counters[prefix] += 1
        return f"{prefix}.{counters[prefix]}"

    for path, arc in _chains(w, stand_nodes, set(pushback_ends)):
        shape = tuple(w.xy[n] for n in path)
        fwd = all((p, q) in w.arcs for p, q in zip(path[:-1], path[1:], strict=True))
        rev = all((q, p) in w.arcs for p, q in zip(path[:-1], path[1:], strict=True))
        kind_s = "stand" if arc.pushback else "taxiway"
        base = new_id(("S_" if arc.pushback else "") + safe_id(arc.taxiway or "TW"))
        fid = base if fwd else None
        rid = f"-{base}" if rev else None
        if fid:
            segments[fid] = Segment(fid, path[0], path[-1], arc.taxiway, kind_s, shape, rid)
        if rid:
            segments[rid] = Segment(
                rid, path[-1], path[0], arc.taxiway, kind_s, tuple(reversed(shape)), fid
            )

    runways: dict[str, Runway] = {}
    for rw in rws:
        order = sorted(rw.nodes.items(), key=lambda kv: kv[1])
        # merge runway nodes that coincide along the centreline
        chain: list[str] = []
        for nid, t in order:
            if chain and t - rw.nodes[chain[-1]] < RUNWAY_MERGE_M and w.kind[nid] != "threshold":
                _merge_node(segments, nid, chain[-1])
                w.repairs.append(
                    Repair("merge", f"runway node {nid} into {chain[-1]}", "coincident on runway")
                )
                continue
            chain.append(nid)
        da, db = rw.ends.a.designator, rw.ends.b.designator
        fwd_ids, rev_ids = [], []
        for p, q in zip(chain[:-1], chain[1:], strict=True):
            sid_f = new_id(f"RWY{safe_id(da)}")
            sid_r = new_id(f"RWY{safe_id(db)}")
            shape = (w.xy[p], w.xy[q])
            segments[sid_f] = Segment(sid_f, p, q, da, "runway", shape, sid_r, rw.ends.name)
            segments[sid_r] = Segment(
                sid_r, q, p, db, "runway", (shape[1], shape[0]), sid_f, rw.ends.name
            )
            fwd_ids.append(sid_f)
            rev_ids.append(sid_r)
        runways[rw.ends.name] = Runway(
            name=rw.ends.name,
            designators=(da, db),
            thresholds=(rw.ends.a, rw.ends.b),
            end_nodes=(chain[0], chain[-1]),
            ends_xy=(rw.a, rw.b),
            length_m=rw.length,
            nodes=tuple(chain),
            directions={da: tuple(fwd_ids), db: tuple(reversed(rev_ids))},
        )
        for nid in chain:
            if w.kind[nid] != "threshold":
                w.kind[nid] = "runway"

    attached = {
        rw.name
        for rw in runways.values()
        if any(
            seg.kind != "runway" and (seg.to_node in rw.nodes or seg.from_node in rw.nodes)
            for seg in segments.values()
        )
    }
    if not attached:
        raise InputError(
            "no taxiway of the network reaches any runway"
            + (" of the threshold file (thresholds of another airport?)" if thresholds else ""),
            source=net.source,
        )
    for name in sorted(set(runways) - attached):
        w.notes.append(f"runway {name} is not connected to any taxiway")
    holds = place_holds(w, segments, runways, hold_distance_m, crossing_window_m)
    nodes = {nid: Node(nid, p[0], p[1], w.kind.get(nid, "taxi")) for nid, p in w.xy.items()}
    used = {s.from_node for s in segments.values()} | {s.to_node for s in segments.values()}
    nodes = {nid: n for nid, n in nodes.items() if nid in used}
    stands = stand_legs(net, nodes, segments, w)
    return AirportGraph(
        icao=icao,
        source=net.source,
        source_kind=net.kind,
        projection=proj,
        nodes=nodes,
        segments=segments,
        stands=stands,
        runways=runways,
        holds=holds,
        repairs=tuple(w.repairs),
        notes=tuple(w.notes),
        pushback_holds=frozenset(nid for nid, n in net.nodes.items() if n.pushback_hold),
    )


def _apply_stand_repairs(
    net: SourceNetwork, repairs: tuple[RepairEntry, ...], origin: str, w: BuildState
) -> SourceNetwork:
    by_name = {s.name: s for s in net.stands}
    changed = dict(by_name)
    for r in repairs:
        if r.action != "pushback_end":
            continue
        if r.stand not in by_name:
            raise InputError(f"repair names unknown stand {r.stand!r}", source=origin)
        if r.end not in w.xy:
            raise InputError(f"repair names unknown node {r.end!r}", source=origin)
        changed[r.stand] = replace(changed[r.stand], pushback_end=r.end)
        w.repairs.append(
            Repair(
                "pushback_end",
                f"stand {r.stand}: {by_name[r.stand].pushback_end} -> {r.end}",
                r.reason,
                origin,
            )
        )
    return replace(net, stands=tuple(changed[s.name] for s in net.stands))


def _merge_node(segments: dict[str, Segment], old: str, new: str) -> None:
    for sid, s in list(segments.items()):
        if s.from_node == old or s.to_node == old:
            segments[sid] = replace(
                s,
                from_node=new if s.from_node == old else s.from_node,
                to_node=new if s.to_node == old else s.to_node,
            )


__all__ = [
    "HOLD_DISTANCE_M",
    "AirportGraph",
    "HoldingPoint",
    "Node",
    "Repair",
    "Runway",
    "Segment",
    "Stand",
    "build_airport",
    "safe_id",
]
