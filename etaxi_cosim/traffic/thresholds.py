"""Reader of FlightGear runway threshold files (``<ICAO>.threshold.xml``).

A threshold file is a ``PropertyList`` of ``<runway>`` elements, each holding two
``<threshold>`` children with ``lon``, ``lat`` (decimal degrees, WGS84), ``rwy``
(designator), ``hdg-deg`` (true heading of the runway direction), ``displ-m`` (displaced
threshold length) and ``stopw-m`` (stopway length). Several files declare ISO-8859-1
encoding; the XML parser honours the declaration, so they are read as bytes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError


@dataclass(frozen=True)
class Threshold:
    """One runway end.

    Attributes
    ----------
    designator : str
        Runway designator of the direction that starts here (``"18"``, ``"25C"``).
    lat_deg, lon_deg : float
        Position of the runway end, WGS84 decimal degrees.
    heading_deg : float
        True heading of the runway direction starting at this end.
    displaced_m : float
        Displaced threshold length (landing threshold this far down the runway).
    stopway_m : float
        Stopway length beyond the opposite end.
    """

    designator: str
    lat_deg: float
    lon_deg: float
    heading_deg: float
    displaced_m: float = 0.0
    stopway_m: float = 0.0


@dataclass(frozen=True)
class RunwayEnds:
    """A physical runway: its two ends, in file order."""

    a: Threshold
    b: Threshold

    @property
    def name(self) -> str:
        """``"07C/25C"``: both designators, lower heading first as in the file."""
        return f"{self.a.designator}/{self.b.designator}"


def _float(elem: ET.Element, tag: str, source: str, default: float | None = None) -> float:
    text = elem.findtext(tag)
    if text is None or not text.strip():
        if default is not None:
            return default
        raise InputError(f"threshold without <{tag}>", source=source, field=tag)
    try:
        return float(text)
    except ValueError as exc:
        raise InputError(f"<{tag}> is not a number: {text!r}", source=source, field=tag) from exc


def parse_thresholds(data: bytes, source: str = "<thresholds>") -> tuple[RunwayEnds, ...]:
    """Parse the bytes of a threshold file (encoding from its XML declaration)."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise InputError(f"not well-formed XML: {exc}", source=source) from exc
    runways = []
    for k, rwy in enumerate(root.iter("runway")):
        ends = []
        for thr in rwy.findall("threshold"):
            des = (thr.findtext("rwy") or "").strip()
            if not des:
                raise InputError(f"runway {k + 1}: threshold without <rwy>", source=source)
            ends.append(
                Threshold(
                    designator=des,
                    lat_deg=_float(thr, "lat", source),
                    lon_deg=_float(thr, "lon", source),
                    heading_deg=_float(thr, "hdg-deg", source, 0.0),
                    displaced_m=_float(thr, "displ-m", source, 0.0),
                    stopway_m=_float(thr, "stopw-m", source, 0.0),
                )
            )
        if len(ends) != 2:
            raise InputError(
                f"runway {k + 1} has {len(ends)} thresholds, expected 2", source=source
            )
        runways.append(RunwayEnds(ends[0], ends[1]))
    if not runways:
        raise InputError("no <runway> elements", source=source)
    return tuple(runways)


def read_thresholds(path: str | Path) -> tuple[RunwayEnds, ...]:
    """Read a threshold file from disk."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    return parse_thresholds(data, source=str(path))
