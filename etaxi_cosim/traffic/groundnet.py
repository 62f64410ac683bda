"""Reader of FlightGear ground networks (``<ICAO>.groundnet.xml``).

Format (FlightGear AI traffic groundnet, version 1):

- ``<parkingList><Parking index name lat lon heading radius pushBackRoute .../>``: stands.
  ``lat``/``lon`` are hemisphere + degrees + decimal minutes (``"N50 2.846693"`` =
  50 + 2.846693/60 degrees, ``S``/``W`` negative). ``pushBackRoute`` is the index of the
  taxi node where a pushback from the stand ends (``-1`` or absent: none).
- ``<TaxiNodes><node index lat lon isOnRunway holdPointType/>``: network nodes.
- ``<TaxiWaySegments><arc begin end isPushBackRoute name/>``: directed segments between
  node or parking indices (the two share one index space); ``name`` is the taxiway
  designator; two-way taxiways are two opposite arcs.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import InputError
from .source import SourceArc, SourceNetwork, SourceNode, SourceStand


def parse_coordinate(text: str, *, source: str = "", field: str = "") -> float:
    """Hemisphere + degrees + decimal minutes -> signed decimal degrees.

    >>> round(parse_coordinate("N50 2.846693"), 8)
    50.04744488
    >>> parse_coordinate("W0 30")
    -0.5
    """
    s = (text or "").strip()
    try:
        hemi = s[0].upper()
        if hemi not in "NSEW":
            raise ValueError("no hemisphere letter")
        parts = s[1:].split()
        deg = float(parts[0])
        minutes = float(parts[1]) if len(parts) > 1 else 0.0
        if len(parts) > 2 or not 0.0 <= minutes < 60.0 or deg < 0:
            raise ValueError("bad degrees/minutes")
    except (IndexError, ValueError) as exc:
        raise InputError(
            f"coordinate {text!r} is not 'N|S|E|W<deg> <decimal minutes>'",
            source=source or None,
            field=field or None,
        ) from exc
    value = deg + minutes / 60.0
    return -value if hemi in "SW" else value


def looks_like_groundnet(root: ET.Element) -> bool:
    """True for a FlightGear groundnet document."""
    return root.tag == "groundnet" or (
        root.find("TaxiNodes") is not None and root.find("TaxiWaySegments") is not None
    )


def _attr(elem: ET.Element, name: str, source: str, what: str) -> str:
    value = elem.get(name)
    if value is None:
        raise InputError(f"{what} without attribute '{name}'", source=source, field=name)
    return value


def parse_groundnet(root: ET.Element, source: str = "<groundnet>") -> SourceNetwork:
    """Turn a parsed groundnet document into a :class:`SourceNetwork`."""
    nodes: dict[str, SourceNode] = {}
    stands: list[SourceStand] = []
    for p in root.iter("Parking"):
        idx = _attr(p, "index", source, "Parking")
        what = f"Parking {idx}"
        lat = parse_coordinate(_attr(p, "lat", source, what), source=source, field=f"{what} lat")
        lon = parse_coordinate(_attr(p, "lon", source, what), source=source, field=f"{what} lon")
        name = (p.get("name") or "").strip() or f"P{idx}"
        number = (p.get("number") or "").strip()
        if number and not name.endswith(number):
            name = f"{name}{number}"
        pb = (p.get("pushBackRoute") or "").strip()
        heading = p.get("heading")
        radius = p.get("radius")
        nodes[idx] = SourceNode(idx, lat, lon, False)
        stands.append(
            SourceStand(
                name=name,
                node=idx,
                lat_deg=lat,
                lon_deg=lon,
                heading_deg=float(heading) % 360.0 if heading not in (None, "") else None,
                pushback_end=pb if pb not in ("", "-1") else None,
                radius_m=float(radius) if radius not in (None, "") else None,
            )
        )
    for n in root.iter("node"):
        idx = _attr(n, "index", source, "node")
        what = f"node {idx}"
        if idx in nodes:
            raise InputError(f"index {idx} used twice", source=source, field="index")
        nodes[idx] = SourceNode(
            idx,
            parse_coordinate(_attr(n, "lat", source, what), source=source, field=f"{what} lat"),
            parse_coordinate(_attr(n, "lon", source, what), source=source, field=f"{what} lon"),
            (n.get("isOnRunway") or "0").strip() == "1",
            (n.get("holdPointType") or "").strip().lower() == "pushback",
        )
    arcs = []
    for a in root.iter("arc"):
        b = _attr(a, "begin", source, "arc")
        e = _attr(a, "end", source, "arc")
        for end in (b, e):
            if end not in nodes:
                raise InputError(f"arc {b}->{e} names unknown node {end}", source=source)
        if b == e:
            continue
        arcs.append(
            SourceArc(
                begin=b,
                end=e,
                taxiway=(a.get("name") or "").strip(),
                pushback=(a.get("isPushBackRoute") or "0").strip() == "1",
            )
        )
    if not arcs:
        raise InputError("groundnet has no <arc> segments", source=source)
    # names of stands must be unique: disambiguate repeats by index
    seen: dict[str, int] = {}
    for s in stands:
        seen[s.name] = seen.get(s.name, 0) + 1
    stands = [
        s if seen[s.name] == 1 else SourceStand(**{**s.__dict__, "name": f"{s.name}#{s.node}"})
        for s in stands
    ]
    return SourceNetwork("groundnet", source, nodes, tuple(arcs), tuple(stands))


def read_groundnet(path: str | Path) -> SourceNetwork:
    """Read a FlightGear groundnet file."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    except ET.ParseError as exc:
        raise InputError(f"not well-formed XML: {exc}", source=str(path)) from exc
    if not looks_like_groundnet(root):
        raise InputError("not a FlightGear groundnet (no <groundnet>)", source=str(path))
    return parse_groundnet(root, source=path.name)
