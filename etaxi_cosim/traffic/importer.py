"""Recognise an airport network file by its content and read it.

- FlightGear groundnet XML (root ``<groundnet>``) -> :mod:`.groundnet`
- OpenStreetMap XML (root ``<osm>``) with ``aeroway`` ways -> :mod:`.osm`
- GraphML (root ``<graphml>``, osmnx style) -> :mod:`.graphml`
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import InputError
from .source import SourceNetwork


def sniff(path: Path) -> str:
    """``groundnet`` | ``osm`` | ``graphml`` from the document's root element."""
    try:
        for _, elem in ET.iterparse(str(path), events=("start",)):
            tag = elem.tag.rsplit("}", 1)[-1]
            if tag == "groundnet":
                return "groundnet"
            if tag == "osm":
                return "osm"
            if tag == "graphml":
                return "graphml"
            break
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    except ET.ParseError as exc:
        raise InputError(f"not well-formed XML: {exc}", source=str(path)) from exc
    raise InputError(
        "not an airport network: expected a FlightGear <groundnet>, an OpenStreetMap <osm> "
        "extract or a <graphml> graph",
        source=str(path),
    )


def read_source(path: str | Path) -> SourceNetwork:
    """Read any supported airport network file."""
    path = Path(path)
    kind = sniff(path)
    if kind == "groundnet":
        from .groundnet import read_groundnet

        return read_groundnet(path)
    if kind == "osm":
        from .osm import read_osm

        return read_osm(path)
    from .graphml import read_graphml

    return read_graphml(path)
