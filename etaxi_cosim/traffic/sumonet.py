"""Compact reader of a SUMO ``.net.xml``: edges, internal lanes and connections.

Only what routing and validation need: each normal edge's first lane (shape, length), each
internal lane (the junction curves), the connections with their chain of internal lanes,
and the junctions (type, position). Parsed with ``xml.etree`` in one pass.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError

Point = tuple[float, float]


def _shape(text: str | None) -> tuple[Point, ...]:
    if not text:
        return ()
    pts = []
    for p in text.split():
        x, y = p.split(",")[:2]
        pts.append((float(x), float(y)))
    return tuple(pts)


@dataclass(frozen=True)
class NetEdge:
    id: str
    from_node: str
    to_node: str
    lane: str
    length_m: float
    shape: tuple[Point, ...]
    allow: str


@dataclass(frozen=True)
class NetConnection:
    from_edge: str
    to_edge: str
    via: tuple[str, ...]  # internal lanes passed, in order
    via_length_m: float


@dataclass(frozen=True)
class SumoNet:
    edges: dict[str, NetEdge]
    internal: dict[str, tuple[float, tuple[Point, ...]]]  # internal lane -> (length, shape)
    connections: tuple[NetConnection, ...]
    junctions: dict[str, tuple[str, float, float]]  # id -> (type, x, y)

    def successors(self) -> dict[str, list[NetConnection]]:
        out: dict[str, list[NetConnection]] = {}
        for c in self.connections:
            out.setdefault(c.from_edge, []).append(c)
        return out


def read_sumo_net(path: str | Path) -> SumoNet:
    """Read ``path`` (a SUMO network) into a :class:`SumoNet`."""
    path = Path(path)
    if not path.is_file():
        raise InputError("SUMO network not found", source=str(path))
    edges: dict[str, NetEdge] = {}
    internal: dict[str, tuple[float, tuple[Point, ...]]] = {}
    raw_cons: list[tuple[str, str, str | None]] = []
    junctions: dict[str, tuple[str, float, float]] = {}
    try:
        for _, el in ET.iterparse(str(path), events=("end",)):
            tag = el.tag
            if tag == "edge":
                lanes = el.findall("lane")
                if not lanes:
                    continue
                lane = lanes[0]
                if el.get("function") == "internal":
                    for ln in lanes:
                        internal[ln.get("id")] = (
                            float(ln.get("length")),
                            _shape(ln.get("shape")),
                        )
                else:
                    edges[el.get("id")] = NetEdge(
                        el.get("id"),
                        el.get("from"),
                        el.get("to"),
                        lane.get("id"),
                        float(lane.get("length")),
                        _shape(lane.get("shape")),
                        lane.get("allow", ""),
                    )
                el.clear()
            elif tag == "connection":
                raw_cons.append((el.get("from"), el.get("to"), el.get("via")))
            elif tag == "junction":
                junctions[el.get("id")] = (
                    el.get("type", ""),
                    float(el.get("x")),
                    float(el.get("y")),
                )
                el.clear()
    except ET.ParseError as exc:
        raise InputError(f"not well-formed SUMO network: {exc}", source=str(path)) from exc
    # internal connections continue a via chain: ":J_3" -> next via lane
    internal_next: dict[str, str] = {}
    for frm, _to, via in raw_cons:
        if frm.startswith(":") and via:
            internal_next[frm] = via
    cons = []
    for frm, to, via in raw_cons:
        if frm.startswith(":") or frm not in edges or to not in edges:
            continue
        chain: list[str] = []
        lane = via
        while lane:
            chain.append(lane)
            lane = internal_next.get(lane.rsplit("_", 1)[0])
            if lane in chain:
                break
        length = sum(internal[v][0] for v in chain if v in internal)
        cons.append(NetConnection(frm, to, tuple(chain), length))
    return SumoNet(edges, internal, tuple(cons), junctions)
