"""Source-independent description of an airport ground network, as read from a file.

Every importer (:mod:`.groundnet`, :mod:`.osm`, :mod:`.graphml`) returns a
:class:`SourceNetwork`: WGS84 nodes, directed arcs with their taxiway designator, stands and,
where the source has them, runway centrelines. :func:`etaxi_cosim.traffic.airport.build_airport`
turns it into the projected airport graph.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class SourceNode:
    """A network node. ``on_runway`` marks nodes the source places on a runway."""

    id: str
    lat_deg: float
    lon_deg: float
    on_runway: bool = False
    pushback_hold: bool = False  # FlightGear holdPointType="PushBack"


@dataclass(frozen=True)
class SourceArc:
    """A directed straight segment ``begin -> end``; two-way taxiways are two opposite arcs.

    ``pushback`` marks stand access arcs (used backwards by a pushback and forwards by a
    taxi-in). Curved ways are given as chains of arcs through shape nodes.
    """

    begin: str
    end: str
    taxiway: str = ""
    pushback: bool = False


@dataclass(frozen=True)
class SourceStand:
    """A parking position at node ``node``.

    ``heading_deg`` is the aircraft's true heading when parked; ``pushback_end`` is the
    node where a pushback from the stand ends (None: the stand is left forwards).
    """

    name: str
    node: str
    lat_deg: float
    lon_deg: float
    heading_deg: float | None = None
    pushback_end: str | None = None
    radius_m: float | None = None


@dataclass(frozen=True)
class SourceRunway:
    """A runway centreline from the source (OSM ``aeroway=runway``), ends in way order."""

    designators: tuple[str, str]
    ends: tuple[tuple[float, float], tuple[float, float]]  # (lat, lon) of each end
    nodes: tuple[str, ...] = ()


@dataclass(frozen=True)
class SourceNetwork:
    """What an importer read from one file."""

    kind: str  # "groundnet" | "osm" | "graphml"
    source: str  # file name it came from
    nodes: dict[str, SourceNode]
    arcs: tuple[SourceArc, ...]
    stands: tuple[SourceStand, ...]
    runways: tuple[SourceRunway, ...] = ()
    notes: tuple[str, ...] = field(default=())
