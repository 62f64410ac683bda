"""``etaxi net``: build SUMO airport networks and check them.

``etaxi net build SOURCE --icao ICAO [--thresholds FILE] --out sumo_nets/ICAO`` converts a
FlightGear groundnet, an OpenStreetMap extract or an osmnx GraphML (recognised by content)
into the SUMO plain files, ``<ICAO>.net.xml``, ``<ICAO>.meta.json`` and ``CREDIT.md``, then
prints the validation. ``etaxi net check ICAO`` validates a built network (a shipped ICAO
code or a network folder).
"""

from __future__ import annotations

import argparse


def configure(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="net_command", metavar="ACTION", required=True)
    b = sub.add_parser("build", help="convert an airport ground network into a SUMO network")
    b.add_argument(
        "source",
        metavar="SOURCE",
        help="FlightGear groundnet XML, OpenStreetMap .osm extract or osmnx GraphML",
    )
    b.add_argument("--icao", required=True, help="ICAO code of the airport (names the files)")
    b.add_argument(
        "--thresholds",
        metavar="FILE",
        help="FlightGear runway threshold XML giving the true runway ends",
    )
    b.add_argument("--out", required=True, metavar="DIR", help="output folder, e.g. sumo_nets/EDDF")
    b.add_argument(
        "--config",
        metavar="FILE",
        help="airport.toml with runways in use and repairs (default: DIR/airport.toml, "
        "else the shipped sumo_nets/ICAO/airport.toml)",
    )
    b.add_argument(
        "--hold-distance",
        type=float,
        default=None,
        metavar="M",
        help="distance of holding points from the runway centreline in m (default 90, ICAO)",
    )
    b.add_argument(
        "--junction-type",
        default="priority",
        choices=("priority", "unregulated"),
        help="SUMO junction type of all nodes (default priority)",
    )
    c = sub.add_parser("check", help="validate a built airport network")
    c.add_argument("airport", metavar="ICAO", help="shipped ICAO code or a network folder")


def _print_report(report) -> None:
    print(report.format())


def run(args: argparse.Namespace) -> int:
    from .metadata import load_metadata
    from .validate import validate_network

    if args.net_command == "build":
        from .netbuild import build_network

        meta = build_network(
            args.source,
            args.icao,
            args.out,
            thresholds_path=args.thresholds,
            config_path=args.config,
            hold_distance_m=args.hold_distance,
            junction_type=args.junction_type,
        )
        print(
            f"{meta.icao}: {len(meta.edges)} edges, {len(meta.stands)} stands, "
            f"{len(meta.runways)} runways, {len(meta.holding_points)} holding points "
            f"-> {meta.net_path}"
        )
        report = validate_network(load_metadata(meta.folder))
    else:
        report = validate_network(load_metadata(args.airport))
    _print_report(report)
    return 0 if report.ok else 1
