"""``etaxi schedule``: generate a synthetic day or check a schedule file against an airport."""

from __future__ import annotations

import argparse


def configure(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    g = sub.add_parser("generate", help="write a seeded synthetic day (banked hub waves)")
    g.add_argument("--airport", default="EDDF", help="ICAO code of a network in sumo_nets/")
    g.add_argument("--seed", type=int, default=0, help="random seed (same seed, same day)")
    g.add_argument("--out", required=True, help="CSV file to write")
    g.add_argument(
        "--movements", type=int, default=None, help="number of movements (default: airport's day)"
    )
    g.add_argument(
        "--ets-share", type=float, default=0.0, help="fraction of aircraft fitted with an ETS"
    )
    g.add_argument("--ets", default="ETS-1.0", help="ETS variant of fitted aircraft")
    c = sub.add_parser("check", help="validate a schedule; list every invalid row")
    c.add_argument("file", help="schedule CSV")
    c.add_argument("--airport", default="EDDF", help="ICAO code (checks stands and runways)")


def airport_names(icao: str) -> tuple[list[str], list[str], object]:
    """Stand names, runway designators and the metadata of a shipped airport network."""
    from .metadata import load_metadata

    meta = load_metadata(icao)
    runways = [d for r in meta.runways.values() for d in r.designators]
    return list(meta.stands), runways, meta


def run(args: argparse.Namespace) -> int:
    import warnings

    from .generator import RunwayConfig, generate_day, runway_config
    from .schedule import read_schedule, write_schedule

    stands, runways, meta = airport_names(args.airport)
    if args.action == "generate":
        riu = meta.runways_in_use
        cfg = runway_config(
            args.airport,
            runways,
            RunwayConfig(tuple(riu.arrival), tuple(riu.departure), riu.source),
        )
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            day = generate_day(
                args.airport.upper(),
                stands,
                runways,
                seed=args.seed,
                movements=args.movements,
                ets_share=args.ets_share,
                ets_variant=args.ets,
                config=cfg,
            )
        for w in caught:
            print(f"warning: {w.message}")
        path = write_schedule(day, args.out)
        n_dep = sum(m.kind == "departure" for m in day)
        print(f"{path}: {len(day)} movements ({n_dep} departures, {len(day) - n_dep} arrivals)")
        return 0
    schedule = read_schedule(args.file, stands=stands, runways=runways)
    for err in schedule.errors:
        print(f"invalid: {err}")
    print(f"{args.file}: {len(schedule)} valid movements, {len(schedule.errors)} invalid rows")
    return 1 if schedule.errors else 0
