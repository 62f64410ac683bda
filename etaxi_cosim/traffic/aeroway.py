"""OpenStreetMap ``aeroway`` ways -> :class:`~.source.SourceNetwork` (shared by OSM and GraphML).

Tag conventions (OSM wiki, *Aeroways*):

- ``aeroway=taxiway`` / ``taxilane``: taxi paths; designator from ``ref`` (else ``name``);
  two-way unless ``oneway=yes`` (``-1``: against the way direction);
- ``aeroway=runway`` with ``ref="07C/25C"``: the runway centreline; its nodes shared with
  taxiways are on-runway nodes, its end nodes the runway ends (used when no threshold file
  is given);
- ``aeroway=parking_position``: a stand, either a node (on a taxi path) or a way (the stand's
  lead-in line); name from ``ref`` (else ``name``). A way's free end is the stand, its end
  on the taxi network the pushback end; its arcs are stand access (pushback) arcs.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass

from ..errors import InputError
from .source import SourceArc, SourceNetwork, SourceNode, SourceRunway, SourceStand

TAXI = {"taxiway", "taxilane"}


@dataclass(frozen=True)
class Way:
    """An OSM way (or a GraphML edge) as node ids and tags."""

    id: str
    nodes: tuple[str, ...]
    tags: dict[str, str]


def _designator(tags: dict[str, str]) -> str:
    return (tags.get("ref") or tags.get("name") or "").strip()


def _bearing_deg(a: tuple[float, float], b: tuple[float, float]) -> float:
    """Initial compass bearing from a to b, both (lat, lon) in degrees."""
    la1, lo1, la2, lo2 = map(math.radians, (*a, *b))
    y = math.sin(lo2 - lo1) * math.cos(la2)
    x = math.cos(la1) * math.sin(la2) - math.sin(la1) * math.cos(la2) * math.cos(lo2 - lo1)
    return math.degrees(math.atan2(y, x)) % 360.0


def network_from_ways(
    kind: str,
    source: str,
    coords: dict[str, tuple[float, float]],
    ways: list[Way],
    node_tags: dict[str, dict[str, str]] | None = None,
) -> SourceNetwork:
    """Build a source network from aeroway ways; ``coords`` maps node id -> (lat, lon)."""
    node_tags = node_tags or {}
    arcs: dict[tuple[str, str], SourceArc] = {}
    runway_ways = []
    stand_ways = []
    taxi_nodes: set[str] = set()
    for w in ways:
        aeroway = w.tags.get("aeroway", "")
        for n in w.nodes:
            if n not in coords:
                raise InputError(f"way {w.id} refers to missing node {n}", source=source)
        if aeroway in TAXI:
            taxi_nodes.update(w.nodes)
            oneway = w.tags.get("oneway", "no").strip().lower()
            seq = list(w.nodes)
            if oneway == "-1":
                seq.reverse()
            pairs = list(zip(seq[:-1], seq[1:], strict=True))
            des = _designator(w.tags)
            for a, b in pairs:
                if a == b:
                    continue
                arcs[(a, b)] = SourceArc(a, b, des)
                if oneway not in ("yes", "true", "1", "-1"):
                    arcs[(b, a)] = SourceArc(b, a, des)
        elif aeroway == "runway":
            runway_ways.append(w)
        elif aeroway == "parking_position":
            stand_ways.append(w)
    stands: list[SourceStand] = []
    used_names: set[str] = set()

    def add_stand(name: str, node: str, heading: float | None, end: str | None) -> None:
        base = name or f"P{node}"
        name = base
        k = 1
        while name in used_names:
            k += 1
            name = f"{base}#{k}"
        used_names.add(name)
        lat, lon = coords[node]
        stands.append(SourceStand(name, node, lat, lon, heading, end))

    for w in stand_ways:
        if len(w.nodes) < 2:
            continue
        first, last = w.nodes[0], w.nodes[-1]
        # the end on the taxi network is where the pushback ends; the other is the stand
        if last in taxi_nodes and first not in taxi_nodes:
            seq = list(w.nodes)
        elif first in taxi_nodes and last not in taxi_nodes:
            seq = list(reversed(w.nodes))
        else:
            seq = list(w.nodes)
        stand, end = seq[0], seq[-1]
        des = _designator(w.tags)
        for a, b in zip(seq[:-1], seq[1:], strict=True):
            arcs[(a, b)] = SourceArc(a, b, des, pushback=True)
            arcs[(b, a)] = SourceArc(b, a, des, pushback=True)
        # parked nose-in: heading from the taxi network towards the stand
        heading = _bearing_deg(coords[seq[1]], coords[stand])
        add_stand(des, stand, round(heading, 2), end if end in taxi_nodes else None)
    for nid, tags in sorted(node_tags.items()):
        if tags.get("aeroway") == "parking_position" and nid in taxi_nodes:
            add_stand(_designator(tags), nid, None, None)
    runways = []
    on_runway: set[str] = set()
    by_ref: dict[str, list[Way]] = defaultdict(list)
    for w in runway_ways:
        by_ref[_designator(w.tags)].append(w)
    for ref, ws in sorted(by_ref.items()):
        parts = [p.strip() for p in ref.split("/")]
        if len(parts) != 2 or not all(parts):
            raise InputError(
                f"runway way {ws[0].id}: ref {ref!r} is not 'D1/D2'", source=source, field="ref"
            )
        nodes = [n for w in ws for n in w.nodes]
        # the runway ends: the two nodes farthest apart
        best = (0.0, nodes[0], nodes[-1])
        for i, a in enumerate(nodes):
            for b in nodes[i + 1 :]:
                d = math.dist(coords[a], coords[b])
                if d > best[0]:
                    best = (d, a, b)
        _, a, b = best
        # first designator's threshold: the end the runway heading of D1 starts from
        hdg = _bearing_deg(coords[a], coords[b])
        try:
            d1 = int("".join(ch for ch in parts[0] if ch.isdigit())) * 10.0
        except ValueError:
            d1 = hdg
        if abs((hdg - d1 + 180.0) % 360.0 - 180.0) > 90.0:
            a, b = b, a
        runways.append(
            SourceRunway((parts[0], parts[1]), (coords[a], coords[b]), tuple(dict.fromkeys(nodes)))
        )
        on_runway.update(n for n in nodes if n in taxi_nodes)
    used = {n for p in arcs for n in p}
    nodes_out = {n: SourceNode(n, coords[n][0], coords[n][1], n in on_runway) for n in sorted(used)}
    if not arcs:
        raise InputError("no aeroway=taxiway|taxilane ways found", source=source)
    return SourceNetwork(
        kind, source, nodes_out, tuple(arcs.values()), tuple(stands), tuple(runways)
    )
