"""``etaxi day``: the airport-day co-simulation (see :mod:`etaxi_cosim.day`)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from .params import FLEETS_DIR
from .traffic.cli import add_rule_options, rule_options


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--airport", default="EDDF", help="ICAO code of a network in sumo_nets/ (default EDDF)"
    )
    parser.add_argument(
        "--schedule",
        type=Path,
        default=FLEETS_DIR / "schedules" / "EDDF-synthetic-day.csv",
        help="schedule CSV, one row per movement (default: the shipped synthetic EDDF day)",
    )
    parser.add_argument(
        "--fleet",
        default=None,
        help="airline fleet of fleets/airlines/ (e.g. HubAir) giving the ETS variant per type "
        "or tail for rows whose 'ets' column is empty",
    )
    parser.add_argument(
        "--ets-share",
        type=float,
        default=None,
        metavar="X",
        help="instead of the per-row 'ets' column: this fraction (0-1) of the movements, drawn "
        "with the seed, carries --ets-variant; the rest taxi conventionally",
    )
    parser.add_argument(
        "--ets-variant",
        default="ETS-1.0",
        help="ETS variant of fleets/ets/ used with --ets-share (default ETS-1.0)",
    )
    parser.add_argument(
        "--out", type=Path, default=Path("runs/day"), help="output folder (default runs/day)"
    )
    parser.add_argument(
        "--workers",
        type=int,
        default=None,
        help="worker processes for the per-movement stages (default: number of cores)",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run the per-movement stages on an existing Dask cluster (tcp://host:port), "
        "or 'local' for a local Dask cluster of --workers processes",
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of SUMO and of --ets-share")
    parser.add_argument(
        "--limit",
        type=int,
        default=None,
        metavar="N",
        help="simulate only the first N movements of the schedule (by time)",
    )
    parser.add_argument(
        "--feedback-rounds",
        type=int,
        default=2,
        help="maximum traffic re-runs with the ETS aircraft's simulated motion imposed "
        "(0: no feedback; default 2)",
    )
    parser.add_argument(
        "--feedback-tol",
        type=float,
        default=2.0,
        metavar="S",
        help="stop the feedback when no holding-point release time moves by more than S "
        "seconds between rounds (default 2)",
    )
    add_rule_options(parser)
    parser.add_argument(
        "--feedback-replan",
        action="store_true",
        help="let every feedback round decide each departure's off-block time afresh from its "
        "scheduled time (default: a departure keeps the off-block time of round 0 as its "
        "earliest in every feedback round, like an A-CDM start-up approval time, and may be "
        "held longer)",
    )
    parser.add_argument(
        "--feedback-motion",
        choices=("own", "planned"),
        default="own",
        help="what the ETS aircraft fly in the feedback rounds' traffic: own = their optimal "
        "driving without minimum passing times, held by SUMO at the holds and behind traffic "
        "like any aircraft (default; converges faster); planned = the profile planned to pass "
        "each hold at the round before's release time (the final round always plans with "
        "the holds)",
    )
    parser.add_argument(
        "--holds-only",
        action="store_true",
        help="give the final round's ETS profiles minimum passing times at the holding points "
        "only (thesis 5.5); default: also where the traffic kept the aircraft waiting "
        "(queues, reserved stretches, junctions), so that an ETS movement takes as long as "
        "its conventional twin on the same trace",
    )
    parser.add_argument(
        "--cost",
        default="fuel",
        help="profile cost: fuel, time or an epsilon in [0, 1] (thesis eq. 5.36)",
    )
    parser.add_argument(
        "--heat-limit",
        type=float,
        default=None,
        help="heating-energy limit E_h,max of each motor (eq. 5.32); default none",
    )
    parser.add_argument(
        "--min-time-method",
        choices=("exact", "thesis"),
        default="exact",
        help="how the profiles meet the holding-point release times (default exact)",
    )
    parser.add_argument(
        "--min-time-tol",
        type=float,
        default=0.5,
        metavar="S",
        help="how late [s] a profile may pass a binding minimum passing time (a hold's "
        "release, the end of a traffic wait) when its minimum-time sequence stops; never "
        "early (default 0.5 s, half the SUMO step those times are known to)",
    )
    parser.add_argument(
        "--backend",
        default="fast",
        help="profile solver backend: fast (direct Clarabel) or cvxpy (reference model)",
    )
    parser.add_argument(
        "--profile-step-m",
        type=float,
        default=10.0,
        help="node spacing the profiles are solved on [m], a multiple of the 5 m path step "
        "(the onboard simulation follows the 5 m path; default 10)",
    )
    parser.add_argument(
        "--profile-straight-step-m",
        type=float,
        default=20.0,
        help="node spacing of the profiles on straights [m], a multiple of --profile-step-m; "
        "curves, their transitions and the 100 m around starts, stops and minimum-time nodes "
        "keep --profile-step-m (thesis Table 5.1: 20 m straights; default 20)",
    )
    parser.add_argument(
        "--warmup-s",
        type=float,
        default=180.0,
        help="engine warm-up before take-off on ETS aircraft [s] (Table 7.7: 180)",
    )
    parser.add_argument(
        "--cooldown-s",
        type=float,
        default=180.0,
        help="engine cool-down after landing on ETS aircraft [s] (Table 7.7: 180)",
    )
    parser.add_argument(
        "--prices",
        default=None,
        help="economics file (default fleets/economics.toml, Table 7.7 prices)",
    )
    parser.add_argument("--no-report", action="store_true", help="skip index.html")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")


def run(args: argparse.Namespace) -> int:
    from .day import DayConfig, run_day
    from .executor import default_workers

    config = DayConfig(
        airport=args.airport,
        schedule=args.schedule,
        out_dir=args.out,
        fleet=args.fleet,
        ets_share=args.ets_share,
        ets_variant=args.ets_variant,
        limit=args.limit,
        seed=args.seed,
        workers=args.workers or default_workers(),
        scheduler=args.scheduler,
        feedback_rounds=args.feedback_rounds,
        feedback_tol_s=args.feedback_tol,
        feedback_keep_plan=not args.feedback_replan,
        traffic_rules=rule_options(args),
        final_waits=not args.holds_only,
        feedback_motion=args.feedback_motion,
        cost=args.cost,
        heat_limit=args.heat_limit,
        min_time_method=args.min_time_method,
        min_time_tol_s=args.min_time_tol,
        backend=args.backend,
        profile_step_m=args.profile_step_m,
        profile_straight_step_m=args.profile_straight_step_m,
        warmup_s=args.warmup_s,
        cooldown_s=args.cooldown_s,
        prices=args.prices,
        report=not args.no_report,
    )
    summary = run_day(config, progress=not args.quiet)
    keys = (
        "movements",
        "ets_movements",
        "completed",
        "reused_movements",
        "ground_fuel_kg",
        "flight_penalty_fuel_kg",
        "block_fuel_balance_kg",
        "cost_balance_usd",
        "feedback_rounds",
        "feedback_residual_s",
        "overheat_events",
        "wall_time_s",
    )
    print(json.dumps({k: summary.get(k) for k in keys}, indent=1, default=str))
    print(f"failed: {len(summary['failed'])} (see {args.out}/failures.jsonl)")
    print(f"wrote {args.out}/ (summary.json, inventory/, index.html)")
    return 0
