"""Taxi routes on the shipped EDDF network: named-route parsing, errors, thesis lengths."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from etaxi_cosim.errors import InputError, UnknownNameError
from etaxi_cosim.traffic.routes import THESIS_ROUTES, route_network, thesis_routes


@pytest.fixture(scope="module")
def eddf():
    return route_network("EDDF")


def _plain_lengths(rn) -> dict[str, float]:
    """Edge lengths from the plain edge file (node to node, no junction cut-back)."""
    root = ET.parse(rn.meta.folder / f"{rn.meta.icao}.edg.xml").getroot()
    out = {}
    for e in root.iter("edge"):
        pts = [tuple(map(float, p.split(","))) for p in e.get("shape").split()]
        out[e.get("id")] = sum(math.dist(a, b) for a, b in zip(pts, pts[1:], strict=False))
    return out


def test_named_route_follows_the_designators_in_order(eddf):
    r = eddf.named("A16 N7 N 18")
    assert r.taxiways == ("A16", "N7", "N")
    assert r.edges[0] == eddf.meta.stands["A16"].departure_edge
    last_hold = eddf.meta.holding_points[r.holds[-1]]
    assert last_hold.runway == "18/36" and last_hold.taxiway == "N"
    assert r.edges[-1] == last_hold.edge and r.end_pos_m == pytest.approx(last_hold.pos_m)
    via_n8 = eddf.named("A16 N8 N 18")
    assert via_n8.taxiways == ("A16", "N8", "N")
    assert set(via_n8.edges) != set(r.edges)


def test_shortest_route_is_never_longer_than_a_named_one(eddf):
    for text in ("A16 N7 N 18", "A16 N8 N 18", "V166 N11 N 18"):
        named = eddf.named(text)
        tokens = text.split()
        shortest = eddf.shortest(tokens[0], tokens[-1])
        # cost includes a runway penalty; neither route drives on a runway here
        assert shortest.length_m <= named.length_m + 1e-6


def test_route_length_includes_junction_curves(eddf):
    """Lane lengths alone understate the driven length; the route with its internal
    (junction) lanes is close to the node-to-node polyline, and equals the length of its own
    polyline (two independent sums)."""
    r = eddf.named("A16 N7 N 18")
    lanes_only = sum(eddf.net.edges[e].length_m for e in r.edges)
    plain = _plain_lengths(eddf)
    node_to_node = sum(plain[e] for e in r.edges)
    assert lanes_only < 0.95 * r.length_m  # the junction curves are > 5 % of the route
    # 3 %: curves cut the polyline corners inside the 12 m junction circles
    assert r.length_m == pytest.approx(node_to_node, rel=0.03)
    poly = sum(math.dist(a, b) for a, b in zip(r.polyline, r.polyline[1:], strict=False))
    # 0.5 %: lane and internal lane lengths as netconvert states them vs their shapes
    assert poly == pytest.approx(r.length_m, rel=0.005)


def test_thesis_taxi_out_routes(eddf):
    """Thesis section 7.2.1: standard taxi-out A16-N7-N-18 about 3,470 m, short taxi-out
    V166-N11-N-18 about 2,095 m."""
    results = {r.name: r for r in thesis_routes(eddf)}
    std = results["standard taxi-out"].route
    short = results["short taxi-out"].route
    assert std is not None and short is not None
    # 5 %: the groundnet is schematic (straight pieces between nodes, no fillets)
    assert std.length_m == pytest.approx(3470.0, rel=0.05)
    # the short route is much shorter, as in the thesis (2,095 / 3,470 = 0.60); the network
    # gives 0.53: V166's pushback ends right on the N11/N junction, so N11 has zero length
    assert short.length_m < 0.75 * std.length_m
    assert "N" in short.taxiways and short.taxiways[0] == "V166"


def test_thesis_taxi_in_routes_are_not_represented(eddf):
    """The EDDF groundnet lacks M23, M30 and L17 (SOURCE.md): the report says so and
    offers the network's own route between the same ends."""
    results = {r.name: r for r in thesis_routes(eddf)}
    for name in ("standard taxi-in", "short taxi-in"):
        res = results[name]
        assert res.route is None
        assert set(res.missing) == {"M23", "M30", "L17"}
        assert "M23" in res.reason
        assert res.substitute is not None
        assert res.substitute.origin == "25L"
    assert [r[0] for r in THESIS_ROUTES] == list(results)


@pytest.mark.parametrize(
    ("text", "token"),
    [
        ("A99 N7 N 18", "A99"),
        ("A16 N7 M23 18", "M23"),
        ("A16 N7 N 19", "19"),
        ("A16 Q9 N 18", "Q9"),
    ],
)
def test_named_route_unknown_token_is_named(eddf, text, token):
    with pytest.raises(UnknownNameError) as exc:
        eddf.named(text)
    assert repr(token) in str(exc.value)


def test_named_route_without_path_says_which_taxiways(eddf):
    # N7 and L1 both exist but L1 does not follow N7 (it leads to 25C from the east)
    with pytest.raises(InputError) as exc:
        eddf.named("A16 L1 N7 18")
    assert "L1 -> N7" in str(exc.value)


def test_named_route_needs_two_ends(eddf):
    with pytest.raises(InputError):
        eddf.named("A16")


def test_arrival_route_starts_on_a_runway_exit(eddf):
    r = eddf.shortest("25L", "A16")
    exits = {e.edge for e in eddf.meta.runways["07R/25L"].exits["25L"]}
    assert r.edges[0] in exits
    assert r.edges[-1] == eddf.meta.stands["A16"].arrival_edge
    assert r.end_pos_m == pytest.approx(eddf.meta.stands["A16"].arrival_pos_m)
    assert r.taxiways[-1] == "A16"


def test_route_between_holding_points(eddf):
    (hold,) = [h for h in eddf.meta.holds_for("18") if h.taxiway == "N"]
    r = eddf.shortest("A16", hold.id)
    assert r.edges[-1] == hold.edge and r.holds[-1] == hold.id
    back = eddf.shortest(hold.id, "A16")
    assert back.start_pos_m == pytest.approx(eddf.net.edges[back.edges[0]].length_m)
    assert back.length_m > 0


def test_cli_route_and_net_check(capsys):
    from etaxi_cosim.cli import main

    assert main(["route", "--airport", "EDDF", "--named", "A16 N7 N 18"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("A16 -> 18:") and "via A16 N7 N" in out
    assert main(["route", "--airport", "EDDF", "--named", "A16 N7 M23 18"]) == 2
    assert "'M23'" in capsys.readouterr().err
    assert main(["net", "check", "EDDF"]) == 0
    assert "[ok] departures" in capsys.readouterr().out
