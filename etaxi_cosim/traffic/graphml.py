"""Reader of osmnx-style GraphML airport graphs.

As written by ``osmnx.save_graphml`` for ``custom_filter='["aeroway"]'``: nodes carry ``x``
(longitude) and ``y`` (latitude); edges carry ``aeroway``, ``ref``/``name``, ``oneway`` and,
where the way is not straight, ``geometry`` as ``LINESTRING (lon lat, lon lat, ...)``. A
two-way way appears as two opposite edges. Every edge becomes a chain of arcs through its
geometry points (shared by the two directions), then :mod:`.aeroway` applies the OSM
conventions.
"""

from __future__ import annotations

import re
from pathlib import Path

from ..errors import InputError
from .aeroway import TAXI, Way, network_from_ways
from .source import SourceNetwork

_WANTED = TAXI | {"runway", "parking_position"}
_LINESTRING = re.compile(r"^\s*LINESTRING\s*\((.*)\)\s*$", re.IGNORECASE)


def parse_linestring(text: str, *, source: str = "") -> list[tuple[float, float]]:
    """``"LINESTRING (lon lat, lon lat)"`` -> [(lat, lon), ...].

    >>> parse_linestring("LINESTRING (8.5 50.0, 8.6 50.1)")
    [(50.0, 8.5), (50.1, 8.6)]
    """
    m = _LINESTRING.match(text or "")
    if not m:
        raise InputError(f"geometry {text[:40]!r} is not a LINESTRING", source=source or None)
    pts = []
    for part in m.group(1).split(","):
        xy = part.split()
        if len(xy) < 2:
            raise InputError(f"bad LINESTRING point {part!r}", source=source or None)
        pts.append((float(xy[1]), float(xy[0])))
    return pts


def read_graphml(path: str | Path) -> SourceNetwork:
    """Read an osmnx GraphML file with aeroway edges."""
    import networkx as nx

    path = Path(path)
    source = path.name
    try:
        g = nx.read_graphml(path, force_multigraph=True)
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    except Exception as exc:  # networkx raises several types on malformed GraphML
        raise InputError(f"not a readable GraphML graph: {exc}", source=str(path)) from exc
    coords: dict[str, tuple[float, float]] = {}
    node_tags: dict[str, dict[str, str]] = {}
    for n, data in g.nodes(data=True):
        try:
            coords[str(n)] = (float(data["y"]), float(data["x"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"node {n} without x/y", source=source) from exc
        if data.get("aeroway"):
            node_tags[str(n)] = {k: str(v) for k, v in data.items()}
    ways: list[Way] = []
    shape_ids: dict[tuple[str, str, tuple], list[str]] = {}
    seen: set[tuple] = set()
    for k, (u, v, data) in enumerate(g.edges(data=True)):
        u, v = str(u), str(v)
        tags = {key: str(val) for key, val in data.items() if val is not None}
        if tags.get("aeroway") not in _WANTED:
            continue
        pts = parse_linestring(tags["geometry"], source=source) if "geometry" in tags else []
        inner = [tuple(p) for p in pts[1:-1]]
        # shape nodes shared by both directions of a two-way way
        key = (min(u, v), max(u, v), tuple(inner if u <= v else reversed(inner)))
        if key not in shape_ids:
            ids = []
            canonical = list(key[2])
            for j, p in enumerate(canonical):
                sid = f"{key[0]}~{key[1]}~{len(shape_ids)}~{j}"
                coords[sid] = p
                ids.append(sid)
            shape_ids[key] = ids
        ids = shape_ids[key] if u <= v else list(reversed(shape_ids[key]))
        seq = (u, *ids, v)
        # an osmnx two-way way is two opposite edges: one way per direction
        tags = dict(tags)
        if (v, u, key) in seen or (u, v, key) in seen:
            continue
        twin = g.has_edge(v, u)
        if not twin:
            tags["oneway"] = "yes"
        elif tags.get("oneway", "").lower() in ("true", "yes", "1"):
            tags["oneway"] = "yes"
        else:
            tags["oneway"] = "no"
        seen.add((u, v, key))
        ways.append(Way(f"e{k}", seq, tags))
    if not ways:
        raise InputError("no edges with aeroway taxiway/runway/parking_position", source=source)
    return network_from_ways("graphml", source, coords, ways, node_tags)
