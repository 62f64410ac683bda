"""The shipped SUMO airport networks (sumo_nets/), from the repository alone.

Every stand reaches every runway in use and back from the runway exits; holding points
exist before every runway entry and crossing (EHAM has crossings, EDDF runway-18 entries);
the metadata agrees with the .net.xml as read by sumolib (an independent reader).
"""

from __future__ import annotations

import itertools
import math
import xml.etree.ElementTree as ET

import networkx as nx
import pytest
import sumolib

from etaxi_cosim.traffic.geometry import project_on_line
from etaxi_cosim.traffic.metadata import load_metadata
from etaxi_cosim.traffic.projection import LocalProjection
from etaxi_cosim.traffic.routes import route_network
from etaxi_cosim.traffic.validate import validate_network

AIRPORTS = ("EDDF", "EHAM", "EGLL", "GCLP")


@pytest.fixture(scope="module", params=AIRPORTS)
def airport(request):
    meta = load_metadata(request.param)
    return meta, route_network(request.param)


def test_every_stand_reaches_every_runway_in_use(airport):
    meta, rn = airport
    report = validate_network(meta, rn)
    for name in ("consistency", "departures", "arrivals", "holding points"):
        check = report.check(name)
        assert check.ok, f"{meta.icao} {name}: {check.findings[:5]}"
    assert report.ok


def test_departure_routes_end_at_a_holding_point_of_the_runway(airport):
    """An independent path: Dijkstra from a few stands; the route ends at a hold of the
    requested runway, which leads onto that runway's edges."""
    meta, rn = airport
    for d in meta.runways_in_use.departure:
        rw = meta.runway(d)
        for stand in sorted(meta.stands)[:: max(1, len(meta.stands) // 7)]:
            r = rn.shortest(stand, d)
            hold = meta.holding_points[r.holds[-1]]
            assert hold.runway == rw.name
            assert r.edges[-1] == hold.edge and r.end_pos_m == pytest.approx(hold.pos_m)
            assert d in hold.runway_edges, "the hold does not lead onto the runway direction"
            # from the hold, the runway edge of direction d is a few segments ahead
            ahead = nx.single_source_shortest_path_length(rn.graph, hold.edge, cutoff=6)
            assert hold.runway_edges[d] in ahead


def test_holding_points_before_every_runway_entry(airport):
    """Every way into a runway passes a holding point (walked backwards over sumolib's
    connections, an independent reader); holds lie at the set distance from the threshold
    centreline, or say why not."""
    meta, rn = airport
    net = sumolib.net.readNet(str(meta.net_path))
    node_runway = {}
    for rw in meta.runways.values():
        for edges in rw.edges.values():
            for e in edges:
                node_runway[net.getEdge(e).getFromNode().getID()] = rw.name
                node_runway[net.getEdge(e).getToNode().getID()] = rw.name
    runway_nodes = set(node_runway)
    hold_edges = {h.edge for h in meta.holding_points.values()}
    plain = {}
    for edge in ET.parse(meta.folder / f"{meta.icao}.edg.xml").getroot().iter("edge"):
        pts = [tuple(map(float, p.split(","))) for p in edge.get("shape").split()]
        plain[edge.get("id")] = sum(math.dist(a, b) for a, b in itertools.pairwise(pts))
    entering = [
        e
        for e in net.getEdges()
        if meta.edges[e.getID()].kind != "runway" and e.getToNode().getID() in runway_nodes
    ]
    assert entering
    for e in entering:
        target = node_runway[e.getToNode().getID()]
        frontier, seen = [(e, 0)], {e.getID()}
        while frontier:
            cur, depth = frontier.pop()
            if cur.getID() in hold_edges:
                continue
            incoming = list(cur.getIncoming())
            off_runway = {
                meta.edges[x.getID()].runway
                for x in incoming
                if meta.edges[x.getID()].kind == "runway"
            }
            # a way may come off the same runway (a link on its strip), never off another
            assert off_runway <= {target}, f"{e.getID()}: way off {off_runway} unheld"
            preds = [p for p in incoming if meta.edges[p.getID()].kind != "runway"]
            assert incoming, f"{e.getID()}: way from {cur.getID()} (a stand/dead end) unheld"
            assert depth < 6, f"{e.getID()}: no holding point within 6 segments"
            for p in preds:
                if p.getID() not in seen:
                    seen.add(p.getID())
                    frontier.append((p, depth + 1))
    for h in meta.holding_points.values():
        rw = meta.runways[h.runway]
        a, b = rw.thresholds
        _, off, _ = project_on_line((h.x_m, h.y_m), (a.x_m, a.y_m), (b.x_m, b.y_m))
        assert abs(off) == pytest.approx(h.distance_m, abs=0.01)
        # 5 m: the hold is kept >= 5 m from a segment end (the set distance is otherwise
        # met exactly on straight pieces)
        if abs(h.distance_m - meta.hold_distance_m) <= 5.0:
            continue
        # otherwise the taxiway branches, or reaches another runway or its holding point,
        # closer than the set distance: the hold sits there / half-way
        node = net.getEdge(h.edge).getToNode()
        nbrs = {e.getFromNode().getID() for e in node.getIncoming()} | {
            e.getToNode().getID() for e in node.getOutgoing()
        }
        before = net.getEdge(h.edge).getFromNode().getID()
        hold_nodes = {net.getEdge(x.edge).getToNode().getID() for x in meta.holding_points.values()}
        if len(nbrs) >= 3 or before in runway_nodes | hold_nodes:
            continue
        # or no branch upstream had room: the hold halves its segment (node-to-node lengths)
        onward = [x.getID() for x in node.getOutgoing() if x.getToNode().getID() != before]
        assert any(plain[h.edge] == pytest.approx(plain[x], abs=0.5) for x in onward), (
            h.id,
            h.distance_m,
        )


def test_metadata_consistent_with_net_read_by_sumolib(airport):
    meta, _ = airport
    net = sumolib.net.readNet(str(meta.net_path), withInternal=False)
    ids = {e.getID() for e in net.getEdges()}
    assert ids == set(meta.edges)
    for eid, em in meta.edges.items():
        lane = net.getEdge(eid).getLane(0)
        # 1 mm: the metadata stores lengths rounded to mm
        assert lane.getLength() == pytest.approx(em.length_m, abs=1e-3)
        assert lane.allows("aircraft")
    for h in meta.holding_points.values():
        lane = net.getLane(h.lane)
        assert 0.0 < h.pos_m <= lane.getLength() + 1e-3
        # the lane ends within the junction circle (12 m) of the holding point's node
        assert math.dist(lane.getShape()[-1], (h.x_m, h.y_m)) < 13.0
    for st in meta.stands.values():
        dep = net.getEdge(st.departure_edge)
        arr = net.getEdge(st.arrival_edge)
        assert dep.getFromNode().getID() == arr.getToNode().getID()
        x, y = dep.getFromNode().getCoord()
        assert (x, y) == pytest.approx((st.x_m, st.y_m), abs=0.01)
    for rw in meta.runways.values():
        a, b = rw.thresholds
        assert math.dist((a.x_m, a.y_m), (b.x_m, b.y_m)) == pytest.approx(rw.length_m, abs=0.01)
        for d, edges in rw.edges.items():
            total = sum(net.getEdge(e).getLength() for e in edges)
            # runway lanes are cut back only inside the junction circles (<= 12 m each)
            assert rw.length_m - 12.0 * 2 * len(edges) <= total <= rw.length_m + 0.1, d


def test_net_is_georeferenced_with_the_metadata_projection(airport):
    """The net's <location> projection, rebuilt from its PROJ string, maps the threshold
    lon/lat of the metadata onto their x, y (an independent re-projection)."""
    meta, _ = airport
    loc = ET.parse(meta.net_path).getroot().find("location")
    params = dict(p.lstrip("+").split("=", 1) for p in loc.get("projParameter").split() if "=" in p)
    assert params["proj"] == "tmerc" and params["ellps"] == "WGS84"
    proj = LocalProjection(float(params["lat_0"]), float(params["lon_0"]))
    assert loc.get("netOffset") == "0.00,0.00"
    for rw in meta.runways.values():
        for t in rw.thresholds:
            # 1 cm: same projection, coordinates stored to mm
            assert proj.point(t.lat_deg, t.lon_deg) == pytest.approx((t.x_m, t.y_m), abs=0.01)


def test_eham_routes_cross_active_runways():
    meta = load_metadata("EHAM")
    rn = route_network("EHAM")
    crossings = [h for h in meta.holding_points.values() if h.kind == "crossing"]
    assert len(crossings) >= 10
    active = set(meta.runways_in_use.departure) | set(meta.runways_in_use.arrival)
    active_runways = {meta.runway(d).name for d in active}
    crossed = set()
    for exit_rwy in meta.runways_in_use.arrival:
        for stand in sorted(meta.stands)[::10]:
            r = rn.shortest(exit_rwy, stand)
            net_edges = rn.net.edges
            for hid in r.holds:
                h = meta.holding_points[hid]
                if h.kind == "crossing" and h.runway in active_runways:
                    # the route reaches the runway node after the hold, may follow the
                    # runway briefly (staggered crossing) and leaves it on a taxiway
                    k = r.edges.index(h.edge)
                    after = r.edges[k + 1 :]
                    nodes = [net_edges[e].to_node for e in after]
                    assert h.runway_node in nodes
                    j = nodes.index(h.runway_node) + 1
                    along = 0.0
                    while j < len(after) and meta.edges[after[j]].kind == "runway":
                        along += meta.edges[after[j]].length_m
                        j += 1
                    assert j < len(after), "route ends on the runway"
                    assert along < 500.0, "a crossing, not a runway backtrack"
                    crossed.add(h.runway)
    assert crossed, "no arrival route crosses an active runway"


def test_eddf_runway_18_entries():
    meta = load_metadata("EDDF")
    holds = meta.holds_for("18", kind="entry")
    assert {h.taxiway for h in holds} >= {"N", "L"}
    assert "18" in meta.runways_in_use.departure
    rw = meta.runway("18")
    assert rw.length_m == pytest.approx(4000, abs=10)  # runway 18 is 4,000 m long


def test_credit_and_licence_beside_every_network(airport):
    meta, _ = airport
    credit = (meta.folder / "CREDIT.md").read_text(encoding="utf-8")
    assert "GNU General Public License version 2 or later" in credit
    assert meta.licence == "GPL-2.0-or-later"
    root = ET.parse(meta.net_path).getroot()
    assert root.find("location").get("projParameter").startswith("+proj=tmerc")


@pytest.mark.parametrize(
    ("icao", "origin", "destination"),
    [("EDDF", "A16", "18"), ("EDDF", "25L", "V166"), ("EHAM", "18R", "D07")],
)
def test_router_routes_are_drivable_in_sumo(tmp_path, icao, origin, destination):
    """SUMO itself (the sumo binary of the eclipse-sumo wheel) drives a route of the router
    to its end: the connections the router used exist, no teleport, arrival at the end."""
    import os
    import subprocess

    import sumo

    rn = route_network(icao)
    if destination not in rn.meta.stands:
        destination = sorted(rn.meta.stands)[0]
    r = rn.shortest(origin, destination)
    routes = tmp_path / "r.rou.xml"
    routes.write_text(
        '<routes><vType id="a320" vClass="aircraft" length="37.6" width="34.1" '
        'maxSpeed="15" accel="0.5" decel="1.5"/>'
        f'<vehicle id="ac" type="a320" depart="0" departPos="{r.start_pos_m:.2f}" '
        f'arrivalPos="{max(r.end_pos_m - 0.5, 0.1):.2f}"><route edges="{" ".join(r.edges)}"/>'
        "</vehicle></routes>"
    )
    tripinfo = tmp_path / "trip.xml"
    proc = subprocess.run(
        [
            os.path.join(sumo.SUMO_HOME, "bin", "sumo"),
            "-n",
            str(rn.meta.net_path),
            "-r",
            str(routes),
            "--tripinfo-output",
            str(tripinfo),
            "--no-step-log",
            "--time-to-teleport",
            "-1",
            "-e",
            "3600",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-500:]
    trip = ET.parse(tripinfo).getroot().find("tripinfo")
    assert trip is not None, "the aircraft did not arrive"
    # the driven length equals the router's length (arrival 0.5 m before the end)
    assert float(trip.get("routeLength")) == pytest.approx(r.length_m - 0.5, abs=1.0)
