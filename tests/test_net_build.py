"""Building SUMO airport networks with the real netconvert.

A small hand-made OpenStreetMap extract and a GraphML graph of the same layout (written
by hand in osmnx conventions) go through the whole conversion; the two importers must give
the same network. Readers of the FlightGear formats are checked on their own, and the
shipped EDDF network is rebuilt from the shared data (skipped where it is absent).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.traffic.airport_config import load_airport_config
from etaxi_cosim.traffic.geometry import project_on_line
from etaxi_cosim.traffic.groundnet import parse_coordinate
from etaxi_cosim.traffic.importer import sniff
from etaxi_cosim.traffic.metadata import load_metadata
from etaxi_cosim.traffic.netbuild import build_network
from etaxi_cosim.traffic.routes import RouteNetwork
from etaxi_cosim.traffic.thresholds import parse_thresholds
from etaxi_cosim.traffic.validate import validate_network

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def small_osm(tmp_path_factory):
    out = tmp_path_factory.mktemp("xosm")
    meta = build_network(DATA / "small_airport.osm", "XOSM", out)
    return meta


@pytest.fixture(scope="module")
def small_graphml(tmp_path_factory):
    out = tmp_path_factory.mktemp("xgml")
    return build_network(DATA / "small_airport.graphml", "XGML", out)


def test_osm_extract_becomes_a_valid_network(small_osm):
    meta = small_osm
    assert meta.source.kind == "osm"
    assert set(meta.stands) == {"G1", "G2", "S1", "H1"}
    (rw,) = meta.runways.values()
    assert rw.name == "09/27"
    # runway ends from the way: 8.00..8.04 deg E at 50 deg N = 0.04 * 111.32 km * cos(50)
    assert rw.length_m == pytest.approx(0.04 * 111_320 * math.cos(math.radians(50)), rel=0.005)
    taxiways = {e.taxiway for e in meta.edges.values() if e.kind == "taxiway"}
    assert {"A", "A1", "A2", "B", "C", "S", "T"} <= taxiways
    report = validate_network(meta)
    assert report.ok, report.format()
    assert (meta.folder / "XOSM.net.xml").is_file()
    assert "OpenStreetMap contributors" in (meta.folder / "CREDIT.md").read_text()


def test_osm_holding_points_entries_and_crossing(small_osm):
    meta = small_osm
    rw = meta.runways["09/27"]
    a, b = rw.thresholds
    by_taxiway: dict[str, list] = {}
    for h in meta.holding_points.values():
        by_taxiway.setdefault(h.taxiway, []).append(h)
        _, off, _ = project_on_line((h.x_m, h.y_m), (a.x_m, a.y_m), (b.x_m, b.y_m))
        # 0.01 m: the split point lies exactly at the set distance on these straight ways
        assert abs(off) == pytest.approx(90.0, abs=0.01)
    assert {h.kind for h in by_taxiway["B"]} == {"entry"}
    assert {h.kind for h in by_taxiway["A1"]} == {"entry"}
    # C crosses the runway: one crossing hold on each side
    sides = sorted(
        math.copysign(1, project_on_line((h.x_m, h.y_m), (a.x_m, a.y_m), (b.x_m, b.y_m))[1])
        for h in by_taxiway["C"]
    )
    assert sides == [-1.0, 1.0]
    assert {h.kind for h in by_taxiway["C"]} == {"crossing"}


def test_osm_route_crosses_the_runway_at_its_hold(small_osm):
    rn = RouteNetwork(small_osm)
    r = rn.shortest("27", "S1")  # land on 27, vacate, taxi to the south apron
    assert r.taxiways[-1] == "S1"
    r2 = rn.shortest("G1", "S1")  # north apron to south apron: over the runway on C
    crossing = [small_osm.holding_points[h] for h in r2.holds]
    assert [h.kind for h in crossing] == ["crossing"]
    assert "C" in r2.taxiways


def test_graphml_and_osm_importers_agree(small_osm, small_graphml):
    """Same layout via two importers: same stands, holds and route lengths."""
    a, b = small_osm, small_graphml
    assert b.source.kind == "graphml"
    assert set(a.stands) == set(b.stands)
    assert len(a.holding_points) == len(b.holding_points)
    assert sorted(h.kind for h in a.holding_points.values()) == sorted(
        h.kind for h in b.holding_points.values()
    )
    ra, rb = RouteNetwork(a), RouteNetwork(b)
    for o, d in (("G1", "09"), ("S1", "27"), ("27", "G2"), ("09", "S1")):
        la, lb = ra.shortest(o, d), rb.shortest(o, d)
        # 1 cm: identical geometry through different readers
        assert la.length_m == pytest.approx(lb.length_m, abs=0.01), (o, d)
        assert la.taxiways == lb.taxiways


def test_stand_heading_and_pushback_from_osm(small_osm):
    g1 = small_osm.stands["G1"]
    # G1's lead-in runs north from taxiway A: parked nose north
    assert g1.heading_deg == pytest.approx(0.0, abs=0.5)
    assert g1.pushback_edges and g1.taxi_in_edges
    h1 = small_osm.stands["H1"]  # a parking_position node at the end of taxilane T
    assert h1.pushback_edges == () and h1.taxi_in_edges == ()  # left forwards
    net = RouteNetwork(small_osm).net
    stand_node = net.edges[h1.departure_edge].from_node
    assert h1.pushback_end.node == stand_node == net.edges[h1.arrival_edge].to_node
    assert small_osm.edges[h1.departure_edge].taxiway == "T"


def test_groundnet_coordinates():
    assert parse_coordinate("N50 2.846693") == pytest.approx(50 + 2.846693 / 60)
    assert parse_coordinate("S33 56.5") == pytest.approx(-(33 + 56.5 / 60))
    assert parse_coordinate("W0 27.088664") == pytest.approx(-27.088664 / 60)
    for bad in ("50 2.8", "N50 61.0", "X50 1", ""):
        with pytest.raises(InputError):
            parse_coordinate(bad, source="f.xml", field="lat")


def test_threshold_file_in_iso_8859_1():
    text = (
        "<?xml version='1.0' encoding='ISO-8859-1'?>\n<!-- Schiphol \xe9t\xe9 -->\n"
        "<PropertyList><runway>"
        "<threshold><lon>4.78</lon><lat>52.30</lat><rwy>04</rwy><hdg-deg>41.2</hdg-deg>"
        "<displ-m>0.0</displ-m><stopw-m>0.0</stopw-m></threshold>"
        "<threshold><lon>4.80</lon><lat>52.31</lat><rwy>22</rwy><hdg-deg>221.2</hdg-deg>"
        "<displ-m>250</displ-m><stopw-m>279.0</stopw-m></threshold>"
        "</runway></PropertyList>"
    )
    (rw,) = parse_thresholds(text.encode("iso-8859-1"))
    assert rw.name == "04/22"
    assert rw.b.displaced_m == 250 and rw.b.stopway_m == 279
    with pytest.raises(InputError):
        parse_thresholds(
            b"<PropertyList><runway><threshold><rwy>04</rwy></threshold></runway></PropertyList>"
        )


def test_unknown_source_is_rejected(tmp_path):
    p = tmp_path / "x.xml"
    p.write_text("<kml/>")
    with pytest.raises(InputError) as exc:
        sniff(p)
    assert "not an airport network" in str(exc.value)


def test_repair_without_reason_is_rejected(tmp_path):
    p = tmp_path / "airport.toml"
    p.write_text('source = "test"\n[[repairs]]\naction = "remove"\nbegin = "1"\nend = "2"\n')
    with pytest.raises(InputError) as exc:
        load_airport_config(p)
    assert "reason" in str(exc.value)


def test_rebuild_of_shipped_eddf_is_identical(shared_data, tmp_path):
    """The shipped network is what the converter makes of the shared FlightGear files."""
    meta = build_network(
        shared_data / "groundnets" / "EDDF.groundnet.xml",
        "EDDF",
        tmp_path,
        thresholds_path=shared_data / "thresholds" / "EDDF.threshold.xml",
    )
    shipped = load_metadata("EDDF")
    assert meta.folder == tmp_path
    new = json.loads((tmp_path / "EDDF.meta.json").read_text())
    old = json.loads((shipped.folder / "EDDF.meta.json").read_text())
    assert new == old
    assert (tmp_path / "EDDF.edg.xml").read_text() == (shipped.folder / "EDDF.edg.xml").read_text()
    # the repairs of the project's airport.toml were applied and reported
    assert any(r.kind == "remove_arc" for r in meta.repairs)
