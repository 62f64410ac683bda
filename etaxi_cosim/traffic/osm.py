"""Reader of OpenStreetMap XML extracts (``.osm``) of an airport.

Uses the ``aeroway=taxiway|taxilane|runway|parking_position`` ways and
``aeroway=parking_position`` nodes (see :mod:`.aeroway` for the tag conventions); all
other elements are ignored. OSM data is (c) OpenStreetMap contributors, ODbL 1.0.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import InputError
from .aeroway import TAXI, Way, network_from_ways
from .source import SourceNetwork

_WANTED = TAXI | {"runway", "parking_position"}


def parse_osm(root: ET.Element, source: str = "<osm>") -> SourceNetwork:
    """Turn a parsed ``<osm>`` document into a :class:`SourceNetwork`."""
    coords: dict[str, tuple[float, float]] = {}
    node_tags: dict[str, dict[str, str]] = {}
    for n in root.iter("node"):
        nid = n.get("id")
        try:
            coords[nid] = (float(n.get("lat")), float(n.get("lon")))
        except (TypeError, ValueError) as exc:
            raise InputError(f"node {nid} without valid lat/lon", source=source) from exc
        tags = {t.get("k"): t.get("v", "") for t in n.findall("tag")}
        if tags.get("aeroway"):
            node_tags[nid] = tags
    ways = []
    for w in root.iter("way"):
        tags = {t.get("k"): t.get("v", "") for t in w.findall("tag")}
        if tags.get("aeroway") not in _WANTED:
            continue
        refs = tuple(nd.get("ref") for nd in w.findall("nd"))
        if len(refs) >= 2:
            ways.append(Way(w.get("id", "?"), refs, tags))
    if not ways:
        raise InputError("no aeroway taxiway/runway/parking_position ways", source=source)
    return network_from_ways("osm", source, coords, ways, node_tags)


def read_osm(path: str | Path) -> SourceNetwork:
    """Read an OpenStreetMap XML extract."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    except ET.ParseError as exc:
        raise InputError(f"not well-formed XML: {exc}", source=str(path)) from exc
    if root.tag != "osm":
        raise InputError("not an OpenStreetMap extract (no <osm>)", source=str(path))
    return parse_osm(root, source=path.name)
