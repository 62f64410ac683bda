"""Data model of an airport ground network in local metres (built by :mod:`.airport`).

Frozen dataclasses for nodes, directed segments (future SUMO edges), stands, runways,
holding points and repairs, the :class:`AirportGraph` holding them, and the mutable
:class:`BuildState` the build steps share.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..errors import InputError
from .geometry import Point, polyline_length, project_on_line
from .projection import LocalProjection
from .source import SourceArc
from .thresholds import Threshold

#: ICAO distance of a holding position from a code-4 precision runway centreline [m]
#: (thesis section 2.2.2, [40]).
HOLD_DISTANCE_M = 90.0
#: An on-runway node farther than this from every runway centreline is not on a runway [m].
RUNWAY_SNAP_MAX_M = 120.0
#: Unflagged nodes closer than this to a centreline lie on the runway pavement [m]
#: (half a 45 m runway plus a margin; taxiway centrelines keep >= 90 m, ICAO).
RUNWAY_PAVEMENT_HALF_M = 25.0
#: Runway nodes closer than this along the centreline are merged [m].
RUNWAY_MERGE_M = 3.0


@dataclass(frozen=True)
class Node:
    """A network node in local metres; ``kind`` is taxi|stand|runway|threshold|hold."""

    id: str
    x_m: float
    y_m: float
    kind: str = "taxi"

    @property
    def xy(self) -> Point:
        return (self.x_m, self.y_m)


@dataclass(frozen=True)
class Segment:
    """A directed segment (a future SUMO edge).

    ``kind`` is ``taxiway``, ``stand`` (stand access, pushback and taxi-in) or ``runway``;
    ``taxiway`` is the designator (runway segments: the direction's designator, e.g.
    ``"18"``); ``shape`` runs from ``from_node`` to ``to_node`` inclusive; ``twin`` is the
    opposite segment of a two-way taxiway.
    """

    id: str
    from_node: str
    to_node: str
    taxiway: str
    kind: str
    shape: tuple[Point, ...]
    twin: str | None = None
    runway: str | None = None  # runway name ("18/36") for runway segments

    @property
    def length_m(self) -> float:
        return polyline_length(self.shape)


@dataclass(frozen=True)
class Stand:
    """A parking position.

    ``pushback`` lists the segments of the reverse leg from the stand to ``pushback_end``
    (empty if the stand is left forwards: then ``pushback_end`` is the stand's own node);
    ``taxi_in`` the segments from the pushback end into the stand.
    """

    name: str
    node: str
    x_m: float
    y_m: float
    heading_deg: float | None
    pushback_end: str
    pushback: tuple[str, ...]
    taxi_in: tuple[str, ...]
    departure: str  # segment a departure starts on (at the stand)
    arrival: str  # segment an arrival ends on (at the stand)


@dataclass(frozen=True)
class Runway:
    """A physical runway with both ends and the segments on it per direction.

    ``directions[d]`` lists the segment ids from threshold ``d`` to the opposite end.
    """

    name: str
    designators: tuple[str, str]
    thresholds: tuple[Threshold, Threshold]
    end_nodes: tuple[str, str]
    ends_xy: tuple[Point, Point]
    length_m: float
    nodes: tuple[str, ...]  # runway nodes from end a to end b
    directions: dict[str, tuple[str, ...]]


@dataclass(frozen=True)
class HoldingPoint:
    """A runway holding position at the end of ``segment`` (a segment into the runway).

    ``runway_node`` is where the taxiway reaches the runway; ``distance_m`` the actual
    perpendicular distance of the holding point from the centreline.
    """

    id: str
    runway: str
    taxiway: str
    kind: str  # "entry" | "crossing"
    node: str
    segment: str
    runway_node: str
    x_m: float
    y_m: float
    distance_m: float


@dataclass(frozen=True)
class Repair:
    """A change to the source data: ``kind`` (add_arc, remove_arc, snap, crossing_node,
    runway_arcs_replaced, ...), what it touched and why."""

    kind: str
    detail: str
    reason: str
    origin: str = "auto"  # "auto" (runway integration) or the repairs file


@dataclass(frozen=True)
class AirportGraph:
    """The projected airport network."""

    icao: str
    source: str
    source_kind: str
    projection: LocalProjection
    nodes: dict[str, Node]
    segments: dict[str, Segment]
    stands: dict[str, Stand]
    runways: dict[str, Runway]
    holds: dict[str, HoldingPoint]
    repairs: tuple[Repair, ...] = ()
    notes: tuple[str, ...] = field(default=())
    pushback_holds: frozenset[str] = frozenset()  # source nodes marked as pushback holds

    def runway_of_designator(self, designator: str) -> Runway:
        for rw in self.runways.values():
            if designator in rw.designators:
                return rw
        raise InputError(f"unknown runway {designator!r}", field="runway")


_SAFE = re.compile(r"[^A-Za-z0-9_.+-]")


def safe_id(text: str) -> str:
    """A SUMO-safe id fragment (no spaces, commas, slashes, ...)."""
    return _SAFE.sub("_", text) or "TW"


def natural_key(s: str) -> tuple:
    """Sort key that orders embedded numbers numerically (``N2`` before ``N10``)."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", s))


@dataclass
class BuildState:
    """Mutable state shared by the build steps (positions, node kinds, arcs, findings)."""

    xy: dict[str, Point]
    kind: dict[str, str]
    arcs: dict[tuple[str, str], SourceArc]
    repairs: list[Repair]
    notes: list[str]


def runway_side(rw: Runway, p: Point) -> tuple[float, float]:
    """(distance along the runway from its first end, signed offset left of it) [m]."""
    t, off, _ = project_on_line(p, rw.ends_xy[0], rw.ends_xy[1])
    return t, off
