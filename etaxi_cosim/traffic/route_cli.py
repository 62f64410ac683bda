"""``etaxi route``: shortest or named taxi routes on an airport network.

``etaxi route --airport EDDF A16 18`` prints the shortest route from stand A16 to the
holding point of runway 18; ``etaxi route --airport EDDF --named "A16 N7 N 18"`` the route
along the named taxiways in order; ``etaxi route --airport EDDF --thesis`` the thesis's
standard and short routes (section 7.2.1) as far as the network represents them.
"""

from __future__ import annotations

import argparse
import json


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--airport", default="EDDF", help="shipped ICAO code or network folder (default EDDF)"
    )
    parser.add_argument(
        "endpoints",
        nargs="*",
        metavar="FROM TO",
        help="origin and destination: stand, runway designator, holding point id or edge",
    )
    parser.add_argument(
        "--named",
        metavar="DESIGNATORS",
        help='designators in order, e.g. "A16 N7 N 18" (stand, taxiways, runway)',
    )
    parser.add_argument(
        "--thesis",
        action="store_true",
        help="report the thesis's EDDF taxi routes (section 7.2.1)",
    )
    parser.add_argument(
        "--edges", action="store_true", help="also print the SUMO edge list of the route"
    )
    parser.add_argument("--json", metavar="FILE", help="write the route (with polyline) as JSON")


def _print_route(r, show_edges: bool) -> None:
    print(
        f"{r.origin} -> {r.destination}: {r.length_m:.0f} m via {r.designators}"
        + (f"; holding points {', '.join(r.holds)}" if r.holds else "")
    )
    if show_edges:
        print("  edges: " + " ".join(r.edges))


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from .routes import route_network, thesis_routes

    rn = route_network(args.airport)
    if args.thesis:
        for res in thesis_routes(rn):
            if res.route is not None:
                dev = 100.0 * (res.route.length_m / res.thesis_length_m - 1.0)
                print(
                    f"{res.name:18s} {res.designators:28s} thesis ~{res.thesis_length_m:.0f} m, "
                    f"network {res.route.length_m:.0f} m ({dev:+.1f} %)"
                )
            else:
                print(
                    f"{res.name:18s} {res.designators:28s} thesis ~{res.thesis_length_m:.0f} m, "
                    f"not represented: {res.reason}"
                )
                if res.substitute is not None:
                    sub = res.substitute
                    print(
                        f"{'':18s} {'':28s} shortest {sub.origin}->{sub.destination} instead: "
                        f"{sub.length_m:.0f} m via {sub.designators}"
                    )
        return 0
    if args.named:
        route = rn.named(args.named)
    elif len(args.endpoints) == 2:
        route = rn.shortest(*args.endpoints)
    else:
        raise InputError("give FROM and TO, or --named DESIGNATORS, or --thesis", field="route")
    _print_route(route, args.edges)
    if args.json:
        doc = {
            "airport": rn.meta.icao,
            "origin": route.origin,
            "destination": route.destination,
            "length_m": round(route.length_m, 2),
            "taxiways": list(route.taxiways),
            "holding_points": list(route.holds),
            "edges": list(route.edges),
            "start_pos_m": route.start_pos_m,
            "end_pos_m": route.end_pos_m,
            "polyline": [[round(x, 2), round(y, 2)] for x, y in route.polyline],
        }
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1)
    return 0
