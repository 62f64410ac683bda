"""SUMO network from an :class:`~.airport.AirportGraph`: plain XML files and ``netconvert``.

Writes ``<ICAO>.nod.xml``, ``<ICAO>.edg.xml`` and ``<ICAO>.con.xml`` (SUMO's plain XML
format) and runs ``netconvert`` from the ``eclipse-sumo`` wheel on them:

- one lane per edge, vehicle class ``aircraft`` only, ``spreadType="center"`` so the lane
  lies on the taxiway centreline (opposite edges of a two-way taxiway overlap, as the
  taxiway does);
- junction geometry is kept (internal lanes with ``--junctions.corner-detail`` points), so
  route lengths include the turn curves -- the plain edge lengths alone understate them;
- ``--no-turnarounds``: no U-turns at ordinary junctions; the genuine cusps at the end of a
  pushback (reverse leg, then forward in the opposite direction, thesis section 2.1.3) are
  given explicitly in the connection file, as netconvert drops them otherwise;
- connections that turn by more than ``max_turn_deg`` (an aircraft cannot turn that
  sharply at a junction) are deleted explicitly;
- ``--geometry.avoid-overlap false``: by default netconvert pushes the end points of the two
  directions of a two-way segment apart by half a lane width even with ``spreadType
  center``, moving straight taxiways and runways ~11-22 m off their centreline;
- coordinates are not re-normalised (``--offset.disable-normalization``): SUMO x, y equal the
  airport graph's local metres, and ``<location>`` carries the projection.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError, SimulationError
from .airport import AirportGraph, Segment
from .geometry import heading_deg, turn_deg

#: Speed limits written to the SUMO edges [m/s]: taxiway straights 25 kn (thesis 2.1.3:
#: 15-25 kn on straights), stand access 10 kn, runways 80 m/s (landing/take-off rolls).
SPEED_MPS = {"taxiway": 25 * 0.514444, "stand": 10 * 0.514444, "runway": 80.0}
#: Lane widths [m]: ICAO code C taxiway 15 m (A320 family), runway 45 m. Wider lanes make
#: netconvert's junctions eat the short segments of dense groundnets.
WIDTH_M = {"taxiway": 15.0, "stand": 15.0, "runway": 45.0}
#: Vehicle width netconvert assumes when it places the conflict points of crossing and merging
#: junction links [m]: the wingspan of the largest narrow-body of the fleets (B737-800 35.8 m;
#: netconvert's default is a 1.8 m car).
INTERNAL_JUNCTION_WIDTH_M = 36.0
#: Heading change above which a junction connection is removed [deg]. The schematic
#: polylines meet at junctions more sharply than the real fillets (EDDF N7 joins N westbound
#: at 147 deg in the file), so only near-U-turns are removed.
MAX_TURN_DEG = 150.0
#: Radius of the circular junction shapes [m]: lanes are cut back by this much at a junction
#: and the turn curve lies inside the circle.
JUNCTION_RADIUS_M = 12.0


@dataclass(frozen=True)
class NetFiles:
    """Paths of the files of one built network."""

    nodes: Path
    edges: Path
    connections: Path
    net: Path


def netconvert_binary() -> str:
    """The ``netconvert`` executable of the installed ``eclipse-sumo`` wheel.

    Looked up via the ``sumo`` package's ``SUMO_HOME``, then beside the running Python
    (virtual environment ``bin``), then ``$SUMO_HOME/bin`` and the ``PATH``.
    """
    candidates = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(Path(sumo.SUMO_HOME) / "bin" / "netconvert")
    except ImportError:
        pass
    candidates.append(Path(sys.executable).parent / "netconvert")
    if os.environ.get("SUMO_HOME"):
        candidates.append(Path(os.environ["SUMO_HOME"]) / "bin" / "netconvert")
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c)
    found = shutil.which("netconvert")
    if found:
        return found
    raise SimulationError("netconvert not found: install the 'eclipse-sumo' package")


def junction_radius(shortest_segment_m: float, kind: str) -> float:
    """Radius of the circular junction shape of a node [m].

    netconvert's own junction shapes grow without bound where segments meet at small
    angles (stand fans, parallel taxiways): 15 m wide lanes at 10 deg need ~90 m to
    separate, which swallows whole segments. A fixed circle cuts every lane back by the
    same radius and leaves the turn curve (internal lane) inside it:
    ``JUNCTION_RADIUS_M``, at most 40 % of the shortest segment at the node, at least 1 m.
    """
    r = min(JUNCTION_RADIUS_M, 0.4 * shortest_segment_m)
    return max(r, 1.0)


def _circle(x: float, y: float, r: float, n: int = 12) -> str:
    pts = []
    for k in range(n):
        a = 2.0 * math.pi * k / n
        pts.append(f"{_fmt(x + r * math.cos(a))},{_fmt(y + r * math.sin(a))}")
    return " ".join(pts)


def _fmt(v: float) -> str:
    return f"{v:.2f}"


def _shape(seg: Segment) -> str:
    return " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in seg.shape)


def _end_heading(seg: Segment) -> float:
    return heading_deg(seg.shape[-2], seg.shape[-1])


def _start_heading(seg: Segment) -> float:
    return heading_deg(seg.shape[0], seg.shape[1])


def connection_plan(
    g: AirportGraph, max_turn_deg: float = MAX_TURN_DEG
) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    """(explicit connections, deleted connections) as (from edge, to edge) pairs.

    Explicit: at every stand's pushback end, from the last pushback segment into every
    segment leaving that node except those into a stand (the cusp of a reverse leg; where
    the pushback ends in a dead-end stub, the way out is the pushback segment's twin). Deleted: U-turns onto the twin segment (``--no-turnarounds`` misses those netconvert
    does not classify as the turning direction) and turns between taxiway or runway segments
    sharper than ``max_turn_deg``; stand lead-ins are exempt (schematic stand links meet the
    taxiway at any angle).
    """
    out_of: dict[str, list[Segment]] = {}
    into: dict[str, list[Segment]] = {}
    for s in g.segments.values():
        out_of.setdefault(s.from_node, []).append(s)
        into.setdefault(s.to_node, []).append(s)
    explicit: set[tuple[str, str]] = set()
    for st in g.stands.values():
        if not st.pushback:
            continue
        last = g.segments[st.pushback[-1]]
        for nxt in out_of.get(last.to_node, []):
            # the twin is the forward way out of a pushback ending in a dead-end stub
            if g.nodes[nxt.to_node].kind == "stand":
                continue  # not from one stand's pushback straight into another stand
            explicit.add((last.id, nxt.id))
    has_explicit = {a for a, _ in explicit}
    deleted: set[tuple[str, str]] = set()
    for node, ins in into.items():
        for a in ins:
            if a.id in has_explicit:
                continue  # netconvert guesses nothing for an edge with explicit connections
            for b in out_of.get(node, []):
                if b.id == a.twin:
                    deleted.add((a.id, b.id))  # no U-turn on a two-way segment
                elif (
                    a.kind != "stand"
                    and b.kind != "stand"
                    and turn_deg(_end_heading(a), _start_heading(b)) > max_turn_deg
                ):
                    deleted.add((a.id, b.id))
    return sorted(explicit), sorted(deleted)


def write_plain(g: AirportGraph, out_dir: Path, junction_type: str = "priority") -> NetFiles:
    """Write the plain XML files of ``g`` into ``out_dir``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    base = out_dir / g.icao
    files = NetFiles(
        Path(f"{base}.nod.xml"),
        Path(f"{base}.edg.xml"),
        Path(f"{base}.con.xml"),
        Path(f"{base}.net.xml"),
    )
    xs = [n.x_m for n in g.nodes.values()]
    ys = [n.y_m for n in g.nodes.values()]
    lat_lo, lon_lo = g.projection.to_latlon(min(xs), min(ys))
    lat_hi, lon_hi = g.projection.to_latlon(max(xs), max(ys))

    nodes = ET.Element("nodes", version="1.20")
    ET.SubElement(
        nodes,
        "location",
        netOffset="0.00,0.00",
        convBoundary=f"{_fmt(min(xs))},{_fmt(min(ys))},{_fmt(max(xs))},{_fmt(max(ys))}",
        origBoundary=f"{float(lon_lo):.6f},{float(lat_lo):.6f},{float(lon_hi):.6f},{float(lat_hi):.6f}",
        projParameter=g.projection.proj_string,
    )
    shortest: dict[str, float] = {}
    degree: dict[str, set[str]] = {}
    for s in g.segments.values():
        for end in (s.from_node, s.to_node):
            shortest[end] = min(shortest.get(end, math.inf), s.length_m)
        degree.setdefault(s.from_node, set()).add(s.to_node)
        degree.setdefault(s.to_node, set()).add(s.from_node)
    for n in g.nodes.values():
        attrs = {"id": n.id, "x": _fmt(n.x_m), "y": _fmt(n.y_m), "type": junction_type}
        if len(degree.get(n.id, ())) > 1:
            r = junction_radius(shortest.get(n.id, math.inf), n.kind)
            attrs["shape"] = _circle(n.x_m, n.y_m, r)
        ET.SubElement(nodes, "node", attrs)
    edges = ET.Element("edges", version="1.20")
    for s in g.segments.values():
        attrs = {
            "id": s.id,
            "from": s.from_node,
            "to": s.to_node,
            "name": s.taxiway,
        }
        if not s.taxiway:
            del attrs["name"]
        ET.SubElement(
            edges,
            "edge",
            {
                **attrs,
                "priority": "3" if s.kind == "runway" else ("1" if s.kind == "stand" else "2"),
                "numLanes": "1",
                "speed": _fmt(SPEED_MPS[s.kind]),
                "width": _fmt(WIDTH_M[s.kind]),
                "allow": "aircraft",
                "spreadType": "center",
                "shape": _shape(s),
            },
        )
    explicit, deleted = connection_plan(g)
    cons = ET.Element("connections", version="1.20")
    for a, b in explicit:
        ET.SubElement(cons, "connection", {"from": a, "to": b, "fromLane": "0", "toLane": "0"})
    for a, b in deleted:
        ET.SubElement(cons, "delete", {"from": a, "to": b, "fromLane": "0", "toLane": "0"})
    for tree, path in ((nodes, files.nodes), (edges, files.edges), (cons, files.connections)):
        ET.indent(tree, space="    ")
        ET.ElementTree(tree).write(path, encoding="UTF-8", xml_declaration=True)
    return files


def run_netconvert(files: NetFiles, corner_detail: int = 5, timeout_s: float = 300.0) -> str:
    """Run netconvert on the plain files; returns its warnings (stderr)."""
    cmd = [
        netconvert_binary(),
        "--node-files",
        files.nodes.name,
        "--edge-files",
        files.edges.name,
        "--connection-files",
        files.connections.name,
        "--output-file",
        files.net.name,
        "--no-turnarounds",
        "true",
        "--junctions.corner-detail",
        str(corner_detail),
        "--offset.disable-normalization",
        "true",
        "--geometry.remove",
        "false",
        "--geometry.avoid-overlap",
        "false",  # else the two directions of a taxiway are pushed apart by half a width
        "--junctions.join",
        "false",
        # conflict points inside junctions for aircraft, not cars: SUMO's junction model
        # places the waiting positions of crossing and merging links for this width
        "--internal-junctions.vehicle-width",
        _fmt(INTERNAL_JUNCTION_WIDTH_M),
        "--tls.guess",
        "false",
        "--no-warnings",
        "false",
        "--aggregate-warnings",
        "5",
        "--output.street-names",
        "true",
        "--xml-validation",
        "never",
    ]
    try:
        proc = subprocess.run(
            cmd,
            capture_output=True,
            text=True,
            timeout=timeout_s,
            check=False,
            cwd=files.net.parent,  # relative names: no machine paths in the written net
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise SimulationError(f"netconvert could not run: {exc}") from exc
    if proc.returncode != 0 or not files.net.is_file():
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-5:]
        raise SimulationError("netconvert failed: " + " | ".join(tail))
    return proc.stderr


def build_sumo_net(g: AirportGraph, out_dir: Path, junction_type: str = "priority") -> NetFiles:
    """Write the plain files and convert them into ``<ICAO>.net.xml`` in ``out_dir``."""
    files = write_plain(g, out_dir, junction_type=junction_type)
    run_netconvert(files)
    return files


FLIGHTGEAR_CREDIT = (
    "Derived from the FlightGear airport ground network and runway threshold data of {icao} "
    "({files}), (c) the FlightGear scenery contributors, distributed under the GNU General "
    "Public License version 2 or later. This derived network is distributed under the same "
    "licence."
)
OSM_CREDIT = (
    "Derived from OpenStreetMap data ({files}), (c) OpenStreetMap contributors, available "
    "under the Open Database License (ODbL) 1.0."
)


def credit_for(kind: str, icao: str, files: list[str]) -> tuple[str, str]:
    """(credit text, SPDX licence) of a network derived from a source of ``kind``."""
    names = ", ".join(files)
    if kind == "groundnet":
        return FLIGHTGEAR_CREDIT.format(icao=icao, files=names), "GPL-2.0-or-later"
    return OSM_CREDIT.format(files=names), "ODbL-1.0"


def _write_credit(out_dir: Path, meta) -> Path:
    path = out_dir / "CREDIT.md"
    lines = [
        f"# {meta.icao} airport network: credit and licence",
        "",
        meta.credit,
        "",
        f"Licence: {meta.licence}.",
        "",
        "Generated by `etaxi net build` (etaxi-cosim): the source network was read, its runways "
        "rebuilt between the ends of the threshold file, holding points derived and the result "
        "converted with SUMO's netconvert. The source files themselves are not included.",
        "",
        "Repairs applied to the source data (see `airport.toml` and the metadata JSON):",
        "",
    ]
    for r in meta.repairs:
        lines.append(f"- {r.kind}: {r.detail} -- {r.reason} ({r.origin})")
    if not meta.repairs:
        lines.append("- none")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def build_network(
    source_path: str | Path,
    icao: str,
    out_dir: str | Path,
    thresholds_path: str | Path | None = None,
    config_path: str | Path | None = None,
    hold_distance_m: float | None = None,
    junction_type: str = "priority",
):
    """The whole conversion: read, build the airport graph, write SUMO files and metadata.

    Parameters
    ----------
    source_path : path
        Groundnet XML, OSM extract or GraphML (recognised by content).
    icao : str
        ICAO code; names the output files ``<ICAO>.*``.
    out_dir : path
        Folder to write into (created).
    thresholds_path : path, optional
        FlightGear threshold file with the runway ends.
    config_path : path, optional
        ``airport.toml`` with runways in use and repairs; default ``out_dir/airport.toml``
        if present, else the repository's ``sumo_nets/<ICAO>/airport.toml`` if present.

    Returns
    -------
    AirportMeta
        The metadata written to ``out_dir/<ICAO>.meta.json``.
    """
    from .airport import HOLD_DISTANCE_M, build_airport
    from .airport_config import AirportConfig, load_airport_config, shipped_config_path
    from .importer import read_source
    from .metadata import RunwaysInUse, metadata_from_graph, save_metadata
    from .thresholds import read_thresholds

    icao = icao.upper()
    out = Path(out_dir)
    src = read_source(source_path)
    ths = read_thresholds(thresholds_path) if thresholds_path else ()
    if config_path is None:
        for cand in (out / "airport.toml", shipped_config_path(icao)):
            if cand.is_file():
                config_path = cand
                break
    cfg = load_airport_config(config_path) if config_path else AirportConfig()
    dist = HOLD_DISTANCE_M if hold_distance_m is None else float(hold_distance_m)
    graph = build_airport(
        src,
        icao,
        thresholds=ths,
        repairs=cfg.repairs,
        repairs_origin=Path(config_path).name if config_path else "",
        hold_distance_m=dist,
    )
    out.mkdir(parents=True, exist_ok=True)
    if config_path and Path(config_path).resolve() != (out / "airport.toml").resolve():
        shutil.copyfile(config_path, out / "airport.toml")
    files = build_sumo_net(graph, out, junction_type=junction_type)
    all_designators = tuple(d for rw in graph.runways.values() for d in rw.designators)
    in_use = RunwaysInUse(
        cfg.departure_runways or all_designators,
        cfg.arrival_runways or all_designators,
        cfg.operations_source or "all runways (no [operations] given)",
    )
    for d in (*in_use.departure, *in_use.arrival):
        if d not in all_designators:
            raise InputError(
                f"runway {d!r} in use is not a runway of {icao} ({', '.join(all_designators)})",
                source=str(config_path),
                field="operations",
            )
    used_files = [Path(source_path).name] + (
        [Path(thresholds_path).name] if thresholds_path else []
    )
    credit, licence = credit_for(src.kind, icao, used_files)
    meta = metadata_from_graph(
        graph,
        files.net,
        in_use,
        credit,
        licence,
        Path(thresholds_path).name if thresholds_path else None,
        dist,
    )
    save_metadata(meta, out / f"{icao}.meta.json")
    _write_credit(out, meta)
    return meta
