"""``etaxi traffic``: move a daily schedule through an airport in SUMO.

Writes into ``--out``:

- ``movements/<flight>-<D|A>.parquet``: one :class:`~.trace.MovementTrace` per completed
  movement (written the moment it completes: an interrupted run keeps what it finished);
- ``fcd.xml.gz``: SUMO floating-car data of the day, for replay and analysis with SUMO's tools;
- ``traffic_map.png``: the airport with the day's traffic density and holding delays;
- ``summary.json``: movements, completed, failed (flight, reason), teleports, collisions,
  taxi-time median / 95th percentile, mean holding delay, wall time, and more.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path


def add_rule_options(parser: argparse.ArgumentParser) -> None:
    """The taxiway rules of the traffic (also options of ``etaxi day``); see
    :func:`rule_options`."""
    from .simulation import SimulationOptions

    default = SimulationOptions()
    parser.add_argument(
        "--claim-after",
        type=float,
        default=None,
        metavar="S",
        help="a departure or arrival waiting S seconds for a two-way taxiway segment blocks "
        "later requests the other way (before, they may overtake it; 0: strict first come, "
        f"first served; default {default.claim_after_s:g})",
    )
    parser.add_argument(
        "--no-follow",
        action="store_true",
        help="do not clear an aircraft out of its stand or runway exit behind aircraft still "
        "coming the other way on its route (default: cleared when they will have left before "
        "it gets there; it stops short if they have not)",
    )
    parser.add_argument(
        "--reservation",
        choices=("deferred", "route", "progressive"),
        default=None,
        help="when an aircraft reserves its route's two-way segments: 'progressive' stretch "
        "by stretch on the way, each on the one-way stretch before it; 'deferred' all at "
        "once, on the last one-way stretch before the first of them (a departure: before its "
        "pushback; gate holds of hours on busy days); 'route' all before it starts; "
        f"default '{default.reservation}'",
    )
    parser.add_argument(
        "--departure-limit",
        type=int,
        default=None,
        metavar="N",
        help="departure metering: at most N departures per runway between their release from "
        "the stand and take-off; later ones wait at their stands, engines off, first scheduled "
        f"first released (0: no metering; default {default.departure_limit})",
    )
    parser.add_argument(
        "--departure-sequencing",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="pre-departure sequencing (A-CDM): plan each runway's take-offs first come first "
        "served on off-block time plus expected taxi-out time, one departure separation "
        "apart and clear of the scheduled landings, and hold each departure at its stand "
        "until its target start-up approval time instead of in the runway queue (default "
        f"{'on' if default.departure_sequencing else 'off'})",
    )
    parser.add_argument(
        "--first-after",
        type=float,
        default=None,
        metavar="S",
        help="an aircraft that has waited S seconds on its way for a two-way taxiway segment "
        "holds back every later request the other way, also from aircraft on their way "
        "(unless that would close a cycle of waits), so that a stream one way cannot starve "
        f"it ('inf': never; default {default.first_after_s:g})",
    )
    parser.add_argument(
        "--stand-first-after",
        type=float,
        default=None,
        metavar="S",
        help="the same for a departure waiting S seconds at its stand (or an arrival at its "
        f"runway exit) for its first two-way segments (default {default.stand_first_after_s:g})",
    )
    parser.add_argument(
        "--gridlock",
        type=float,
        default=None,
        metavar="S",
        help="end a traffic round in which no aircraft on the taxiways has moved for S "
        "seconds (a gridlock): its unfinished movements fail, saying so (0: off, they stand "
        f"until the day's end; default {default.gridlock_s:g})",
    )


def rule_options(args: argparse.Namespace) -> dict:
    """The :class:`~.simulation.SimulationOptions` fields the rule options set (only those
    given: the rest keep the traffic layer's defaults)."""
    rules: dict = {}
    if args.claim_after is not None:
        if not args.claim_after >= 0.0:
            from ..errors import InputError

            raise InputError(f"must be >= 0 s, got {args.claim_after:g}", field="--claim-after")
        rules["claim_after_s"] = float(args.claim_after)
    if args.no_follow:
        rules["follow"] = False
    if args.reservation is not None:
        rules["reservation"] = args.reservation
    if args.departure_limit is not None:
        rules["departure_limit"] = args.departure_limit  # checked by SimulationOptions
    if args.departure_sequencing is not None:
        rules["departure_sequencing"] = bool(args.departure_sequencing)
    if args.first_after is not None:
        rules["first_after_s"] = float(args.first_after)  # checked by SimulationOptions
    if args.stand_first_after is not None:
        rules["stand_first_after_s"] = float(args.stand_first_after)
    if args.gridlock is not None:
        rules["gridlock_s"] = float(args.gridlock)  # checked by SimulationOptions
    return rules


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--airport", default="EDDF", help="ICAO code of a network in sumo_nets/")
    parser.add_argument("--schedule", required=True, help="schedule CSV (see 'etaxi schedule')")
    parser.add_argument("--out", required=True, help="output folder (created)")
    parser.add_argument("--seed", type=int, default=0, help="SUMO seed (same seed, same day)")
    parser.add_argument("--step-length", type=float, default=1.0, help="SUMO step [s]")
    parser.add_argument(
        "--fcd-period", type=float, default=5.0, help="sampling period of fcd.xml.gz [s]"
    )
    parser.add_argument("--no-fcd", action="store_true", help="do not write SUMO fcd output")
    add_rule_options(parser)
    parser.add_argument("--no-map", action="store_true", help="do not draw traffic_map.png")
    parser.add_argument("--quiet", action="store_true", help="no progress bar (summary line only)")


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from .metadata import load_metadata
    from .schedule import read_schedule
    from .simulation import RULE_OPTIONS, SimulationOptions, simulate_day

    meta = load_metadata(args.airport)
    runways = [d for r in meta.runways.values() for d in r.designators]
    schedule = read_schedule(args.schedule, stands=list(meta.stands), runways=runways)
    for err in schedule.errors:
        print(f"skipped: {err}")
    if not schedule.movements:
        raise InputError("no valid movement in the schedule", source=args.schedule)
    out = Path(args.out)
    fcd = None if args.no_fcd else out / "fcd.xml.gz"
    opts = SimulationOptions(
        seed=args.seed,
        step_length_s=args.step_length,
        fcd_file=fcd,
        fcd_period_s=args.fcd_period,
        **rule_options(args),
    )  # a bad rule fails here, before anything is written
    (out / "movements").mkdir(parents=True, exist_ok=True)

    def save(trace) -> None:
        trace.to_parquet(out / "movements" / f"{trace.key}.parquet")

    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=len(schedule.movements), unit="mvt", desc=f"{meta.icao} day")

    def progress(t_s: float, done: int, total: int) -> None:
        if bar is not None:
            bar.n = done
            bar.set_postfix_str(f"t={int(t_s) // 3600:02d}:{int(t_s) % 3600 // 60:02d}")
            bar.refresh()

    try:
        result = simulate_day(meta, schedule.movements, opts, on_trace=save, progress=progress)
    finally:
        if bar is not None:
            bar.close()
    summary = result.summary()
    summary["schedule"] = str(args.schedule)
    summary["seed"] = args.seed
    summary["options"] = {
        "step_length_s": opts.step_length_s,
        **{name: getattr(opts, name) for name in RULE_OPTIONS},
    }
    summary["skipped_rows"] = [str(e) for e in schedule.errors]
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n", encoding="utf-8")
    if not args.no_map:
        from .traffic_map import draw_traffic_map

        draw_traffic_map(meta, result, out / "traffic_map.png")
    print(
        f"{meta.icao}: {summary['completed']}/{summary['movements']} movements, "
        f"{len(summary['failed'])} failed, teleports {summary['teleports']}, "
        f"collisions {summary['collisions']}, taxi time median {summary['taxi_time_median_s']} s, "
        f"mean hold {summary['hold_delay_mean_s']:.1f} s, wall {summary['wall_time_s']:.1f} s "
        f"-> {out}"
    )
    return 0
