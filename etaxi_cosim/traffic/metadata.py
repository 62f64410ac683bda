"""Airport metadata beside a SUMO network: frozen dataclasses and JSON load/save.

``sumo_nets/<ICAO>/<ICAO>.meta.json`` describes what a SUMO ``.net.xml`` alone does not say:
which edge is which taxiway, where stands, runways and holding points are. Coordinates are
the SUMO network's own x, y (local metres, transverse Mercator about ``projection``; the
``.net.xml`` is not re-offset, so they are identical). Lengths in metres, headings in degrees
true (0 = north, clockwise), positions on lanes in metres from the lane start.

Schema (``schema = "etaxi-airport-meta/1"``)::

    icao            str     ICAO code
    net_file        str     SUMO network file name (same folder)
    source          {file, kind, thresholds}  what the network was built from
                            (kind: groundnet | osm | graphml)
    credit          str     credit and licence note of the source data
    licence         str     licence of the source data (SPDX)
    projection      {lat0_deg, lon0_deg, proj}  origin of the local metres; proj = PROJ string
    hold_distance_m float   holding point distance from the runway centreline
    runways_in_use  {departure: [designator], arrival: [designator], source}
    stands          [Stand]
        name, x_m, y_m, heading_deg (parked, may be null),
        pushback_end {node, x_m, y_m}   where the pushback (reverse leg) ends,
        pushback_edges [edge]  reverse leg stand -> pushback end (empty: leaves forwards),
        taxi_in_edges [edge]   pushback end -> stand,
        departure_edge, departure_lane, departure_pos_m   where a departure is inserted
                               (first pushback edge, at the stand),
        arrival_edge, arrival_lane, arrival_pos_m   where an arrival ends (at the stand)
    runways         [Runway]
        name ("07C/25C"), designators [d1, d2], length_m,
        thresholds [{designator, lat_deg, lon_deg, x_m, y_m, heading_deg, displaced_m,
                     stopway_m}],   the two physical ends, in designator order,
        edges {designator: [edge]}  runway edges in the direction of the designator,
                                     from its threshold to the far end,
        exits {designator: [{edge, node, taxiway, distance_m, hold}]}  taxiway edges
                               leaving the runway, ordered by distance from the threshold
                               of the landing direction; hold = holding point passed when
                               vacating (the runway is clear behind it),
        entries [hold id]      holding points before this runway
    holding_points  [Hold]
        id, runway, taxiway, kind (entry | crossing), edge, lane, pos_m (stop position on
        the lane: its end), x_m, y_m, distance_m (from the centreline), runway_node,
        runway_edges {designator: edge}  runway edge entered at runway_node per direction
    edges           {edge id: {taxiway, kind (taxiway | stand | runway), length_m
                               (lane length in the .net.xml), twin (opposite edge or null),
                               runway (runway name or null)}}
    repairs         [{kind, detail, reason, origin}]  what was changed in the source data
    notes           [str]   findings of the import
    dead_ends       [{node, kind (pushback_stub | stub), x_m, y_m}]  dead-end nodes that
                            are neither stands nor runway ends

traffic-sim reads it with :func:`load_metadata`.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError, UnknownNameError
from ..params import SUMO_NETS_DIR

SCHEMA = "etaxi-airport-meta/1"


@dataclass(frozen=True)
class PushbackEnd:
    node: str
    x_m: float
    y_m: float


@dataclass(frozen=True)
class StandMeta:
    name: str
    x_m: float
    y_m: float
    heading_deg: float | None
    pushback_end: PushbackEnd
    pushback_edges: tuple[str, ...]
    taxi_in_edges: tuple[str, ...]
    departure_edge: str
    departure_lane: str
    departure_pos_m: float
    arrival_edge: str
    arrival_lane: str
    arrival_pos_m: float


@dataclass(frozen=True)
class ThresholdMeta:
    designator: str
    lat_deg: float
    lon_deg: float
    x_m: float
    y_m: float
    heading_deg: float
    displaced_m: float
    stopway_m: float


@dataclass(frozen=True)
class ExitMeta:
    edge: str
    node: str
    taxiway: str
    distance_m: float
    hold: str | None


@dataclass(frozen=True)
class RunwayMeta:
    name: str
    designators: tuple[str, str]
    length_m: float
    thresholds: tuple[ThresholdMeta, ThresholdMeta]
    edges: dict[str, tuple[str, ...]]
    exits: dict[str, tuple[ExitMeta, ...]]
    entries: tuple[str, ...]


@dataclass(frozen=True)
class HoldMeta:
    id: str
    runway: str
    taxiway: str
    kind: str
    edge: str
    lane: str
    pos_m: float
    x_m: float
    y_m: float
    distance_m: float
    runway_node: str
    runway_edges: dict[str, str]


@dataclass(frozen=True)
class EdgeMeta:
    taxiway: str
    kind: str
    length_m: float
    twin: str | None
    runway: str | None


@dataclass(frozen=True)
class DeadEndMeta:
    node: str
    kind: str  # pushback_stub | stub
    x_m: float
    y_m: float


@dataclass(frozen=True)
class RepairMeta:
    kind: str
    detail: str
    reason: str
    origin: str


@dataclass(frozen=True)
class RunwaysInUse:
    departure: tuple[str, ...]
    arrival: tuple[str, ...]
    source: str = ""


@dataclass(frozen=True)
class Projection:
    lat0_deg: float
    lon0_deg: float
    proj: str


@dataclass(frozen=True)
class SourceMeta:
    file: str
    kind: str
    thresholds: str | None


@dataclass(frozen=True)
class AirportMeta:
    """Everything about one airport network that the ``.net.xml`` does not say."""

    icao: str
    net_file: str
    source: SourceMeta
    credit: str
    licence: str
    projection: Projection
    hold_distance_m: float
    runways_in_use: RunwaysInUse
    stands: dict[str, StandMeta]
    runways: dict[str, RunwayMeta]
    holding_points: dict[str, HoldMeta]
    edges: dict[str, EdgeMeta]
    repairs: tuple[RepairMeta, ...] = ()
    notes: tuple[str, ...] = ()
    dead_ends: tuple[DeadEndMeta, ...] = ()
    folder: Path | None = field(default=None, compare=False)

    @property
    def net_path(self) -> Path:
        """Path of the ``.net.xml`` (relative to the folder the metadata was loaded from)."""
        return (self.folder or Path(".")) / self.net_file

    def stand(self, name: str) -> StandMeta:
        try:
            return self.stands[name]
        except KeyError:
            raise UnknownNameError(
                f"unknown stand {name!r} at {self.icao}", field="stand"
            ) from None

    def runway(self, designator: str) -> RunwayMeta:
        """The runway one of whose designators is ``designator`` (or its name)."""
        for rw in self.runways.values():
            if designator in rw.designators or designator == rw.name:
                return rw
        raise UnknownNameError(f"unknown runway {designator!r} at {self.icao}", field="runway")

    def holds_for(self, designator: str, kind: str | None = None) -> tuple[HoldMeta, ...]:
        """Holding points before the runway of ``designator`` (optionally of one kind)."""
        rw = self.runway(designator)
        return tuple(
            h
            for h in self.holding_points.values()
            if h.runway == rw.name and (kind is None or h.kind == kind)
        )


# ---------------------------------------------------------------------------------------
# JSON
# ---------------------------------------------------------------------------------------


def _to_jsonable(obj: Any, key: str = "") -> Any:
    """Plain JSON types; metres rounded to mm, geographic degrees to 1e-9 (0.1 mm)."""
    if isinstance(obj, dict):
        return {k: _to_jsonable(v, k) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_to_jsonable(v, key) for v in obj]
    if isinstance(obj, float):
        return round(obj, 9 if key.startswith(("lat", "lon")) else 3)
    return obj


def save_metadata(meta: AirportMeta, path: str | Path) -> Path:
    """Write ``meta`` as JSON (stable key order, floats to mm)."""
    path = Path(path)
    data = asdict(meta)
    data.pop("folder", None)
    for key in ("stands", "runways", "holding_points"):
        data[key] = list(data[key].values())
    doc = {"schema": SCHEMA, **_to_jsonable(data)}
    path.write_text(json.dumps(doc, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    return path


def _req(d: dict, key: str, where: str) -> Any:
    if key not in d:
        raise InputError(f"missing key '{key}'", source=where, field=key)
    return d[key]


def metadata_from_dict(doc: dict, where: str = "<metadata>", folder: Path | None = None):
    """Build :class:`AirportMeta` from a parsed JSON document."""
    if doc.get("schema") != SCHEMA:
        raise InputError(f"schema is {doc.get('schema')!r}, expected {SCHEMA!r}", source=where)
    try:
        stands = {
            s["name"]: StandMeta(
                **{
                    **s,
                    "pushback_end": PushbackEnd(**s["pushback_end"]),
                    "pushback_edges": tuple(s["pushback_edges"]),
                    "taxi_in_edges": tuple(s["taxi_in_edges"]),
                }
            )
            for s in _req(doc, "stands", where)
        }
        runways = {
            r["name"]: RunwayMeta(
                name=r["name"],
                designators=tuple(r["designators"]),
                length_m=r["length_m"],
                thresholds=tuple(ThresholdMeta(**t) for t in r["thresholds"]),
                edges={k: tuple(v) for k, v in r["edges"].items()},
                exits={k: tuple(ExitMeta(**e) for e in v) for k, v in r["exits"].items()},
                entries=tuple(r["entries"]),
            )
            for r in _req(doc, "runways", where)
        }
        holds = {h["id"]: HoldMeta(**h) for h in _req(doc, "holding_points", where)}
        edges = {k: EdgeMeta(**v) for k, v in _req(doc, "edges", where).items()}
        riu = _req(doc, "runways_in_use", where)
        return AirportMeta(
            icao=_req(doc, "icao", where),
            net_file=_req(doc, "net_file", where),
            source=SourceMeta(**_req(doc, "source", where)),
            credit=_req(doc, "credit", where),
            licence=_req(doc, "licence", where),
            projection=Projection(**_req(doc, "projection", where)),
            hold_distance_m=_req(doc, "hold_distance_m", where),
            runways_in_use=RunwaysInUse(
                tuple(riu["departure"]), tuple(riu["arrival"]), riu.get("source", "")
            ),
            stands=stands,
            runways=runways,
            holding_points=holds,
            edges=edges,
            repairs=tuple(RepairMeta(**r) for r in doc.get("repairs", [])),
            notes=tuple(doc.get("notes", [])),
            dead_ends=tuple(DeadEndMeta(**d) for d in doc.get("dead_ends", [])),
            folder=folder,
        )
    except (KeyError, TypeError) as exc:
        raise InputError(f"malformed airport metadata: {exc}", source=where) from exc


def metadata_path(icao_or_path: str | Path) -> Path:
    """``sumo_nets/<ICAO>/<ICAO>.meta.json`` for an ICAO code, else the path given
    (a folder holding ``<NAME>.meta.json`` or the JSON file itself)."""
    p = Path(icao_or_path)
    if p.suffix == ".json":
        return p
    if p.is_dir():
        found = sorted(p.glob("*.meta.json"))
        if found:
            return found[0]
        return p / f"{p.name}.meta.json"
    code = str(icao_or_path).upper()
    return SUMO_NETS_DIR / code / f"{code}.meta.json"


def load_metadata(icao_or_path: str | Path) -> AirportMeta:
    """Load the metadata of a shipped airport (``"EDDF"``) or of a network folder/file."""
    path = metadata_path(icao_or_path)
    if not path.is_file():
        raise UnknownNameError(
            f"no airport network metadata at {path} (build it with 'etaxi net build')",
            field="airport",
        )
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise InputError(f"invalid JSON: {exc}", source=str(path)) from exc
    return metadata_from_dict(doc, where=str(path), folder=path.parent)


# ---------------------------------------------------------------------------------------
# from a built network
# ---------------------------------------------------------------------------------------


def lane_lengths(net_path: str | Path) -> dict[str, float]:
    """Lane id -> length [m] of every lane (internal ones included) of a ``.net.xml``."""
    out = {}
    for _, elem in ET.iterparse(str(net_path), events=("end",)):
        if elem.tag == "lane":
            out[elem.get("id")] = float(elem.get("length"))
        elif elem.tag == "edge":
            elem.clear()
    return out


def metadata_from_graph(
    g,
    net_path: Path,
    runways_in_use: RunwaysInUse,
    credit: str,
    licence: str,
    thresholds_file: str | None,
    hold_distance_m: float,
) -> AirportMeta:
    """Metadata of an :class:`~.airport.AirportGraph` converted into ``net_path``."""
    from .geometry import project_on_line

    lanes = lane_lengths(net_path)

    def length(edge: str) -> float:
        lane = f"{edge}_0"
        if lane not in lanes:
            raise InputError(f"edge {edge} missing from {net_path.name}", source=str(net_path))
        return lanes[lane]

    segs = g.segments
    stands = {}
    for st in g.stands.values():
        dep = st.departure
        arr = st.arrival
        end = g.nodes[st.pushback_end]
        stands[st.name] = StandMeta(
            name=st.name,
            x_m=st.x_m,
            y_m=st.y_m,
            heading_deg=st.heading_deg,
            pushback_end=PushbackEnd(end.id, end.x_m, end.y_m),
            pushback_edges=st.pushback,
            taxi_in_edges=st.taxi_in,
            departure_edge=dep,
            departure_lane=f"{dep}_0",
            departure_pos_m=0.0,
            arrival_edge=arr,
            arrival_lane=f"{arr}_0",
            arrival_pos_m=length(arr),
        )
    holds = {}
    hold_by_exit: dict[str, str] = {}
    for h in g.holds.values():
        rw = g.runways[h.runway]
        into = {}
        for d, ids in rw.directions.items():
            for sid in ids:
                if segs[sid].from_node == h.runway_node:
                    into[d] = sid
        holds[h.id] = HoldMeta(
            id=h.id,
            runway=h.runway,
            taxiway=h.taxiway,
            kind=h.kind,
            edge=h.segment,
            lane=f"{h.segment}_0",
            pos_m=length(h.segment),
            x_m=h.x_m,
            y_m=h.y_m,
            distance_m=h.distance_m,
            runway_node=h.runway_node,
            runway_edges=into,
        )
        seg = segs[h.segment]
        if seg.to_node == h.node:
            # the edge from the runway node to the hold node vacates the runway
            for s in segs.values():
                if s.from_node == h.runway_node and s.to_node == h.node:
                    hold_by_exit[s.id] = h.id
    runways = {}
    for rw in g.runways.values():
        ths = []
        for thr, (x, y) in zip(rw.thresholds, rw.ends_xy, strict=True):
            ths.append(
                ThresholdMeta(
                    thr.designator,
                    thr.lat_deg,
                    thr.lon_deg,
                    x,
                    y,
                    thr.heading_deg,
                    thr.displaced_m,
                    thr.stopway_m,
                )
            )
        exits: dict[str, list[ExitMeta]] = {}
        nodes_on = set(rw.nodes)
        for k, d in enumerate(rw.designators):
            start = rw.ends_xy[k]
            other = rw.ends_xy[1 - k]
            lst = []
            for s in segs.values():
                if s.kind == "runway" or s.from_node not in nodes_on:
                    continue
                n = g.nodes[s.from_node]
                t, _, _ = project_on_line((n.x_m, n.y_m), start, other)
                lst.append(ExitMeta(s.id, s.from_node, s.taxiway, t, hold_by_exit.get(s.id)))
            exits[d] = sorted(lst, key=lambda e: (e.distance_m, e.edge))
        runways[rw.name] = RunwayMeta(
            name=rw.name,
            designators=rw.designators,
            length_m=rw.length_m,
            thresholds=tuple(ths),
            edges=dict(rw.directions),
            exits={d: tuple(v) for d, v in exits.items()},
            entries=tuple(h.id for h in g.holds.values() if h.runway == rw.name),
        )
    edges = {
        s.id: EdgeMeta(s.taxiway, s.kind, length(s.id), s.twin, s.runway) for s in segs.values()
    }
    nbrs: dict[str, set[str]] = {}
    kinds_at: dict[str, set[str]] = {}
    for s in segs.values():
        for a, b in ((s.from_node, s.to_node), (s.to_node, s.from_node)):
            nbrs.setdefault(a, set()).add(b)
            kinds_at.setdefault(a, set()).add(s.kind)
    pb_ends = {st.pushback_end for st in g.stands.values()}
    dead_ends = []
    for nid, nb in sorted(nbrs.items()):
        node = g.nodes[nid]
        if len(nb) != 1 or node.kind in ("stand", "threshold"):
            continue
        stub = nid in g.pushback_holds or nid in pb_ends or "stand" in kinds_at[nid]
        dead_ends.append(DeadEndMeta(nid, "pushback_stub" if stub else "stub", node.x_m, node.y_m))
    return AirportMeta(
        icao=g.icao,
        net_file=net_path.name,
        source=SourceMeta(g.source, g.source_kind, thresholds_file),
        credit=credit,
        licence=licence,
        projection=Projection(
            g.projection.lat0_deg, g.projection.lon0_deg, g.projection.proj_string
        ),
        hold_distance_m=hold_distance_m,
        runways_in_use=runways_in_use,
        stands=stands,
        runways=runways,
        holding_points=holds,
        edges=edges,
        repairs=tuple(RepairMeta(r.kind, r.detail, r.reason, r.origin) for r in g.repairs),
        notes=tuple(g.notes),
        dead_ends=tuple(dead_ends),
        folder=net_path.parent,
    )
