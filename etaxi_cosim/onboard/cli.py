"""``etaxi taxi``: simulate an aircraft taxiing a profile (or a SUMO trace) onboard.

Examples
--------
ETS taxi-out along a profile from ``etaxi profile``::

    etaxi taxi PROFILE.json --json out.json --csv trace.csv

Conventional taxi along a route with a SUMO trace (CSV with columns t_s, s_m, v_mps)::

    etaxi taxi --mode conventional --path ROUTE.csv --trace SUMO.csv
"""

from __future__ import annotations

import argparse
from pathlib import Path as FsPath


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "profile",
        nargs="?",
        type=FsPath,
        help="profile JSON written by 'etaxi profile' (its path geometry is used unless --path)",
    )
    parser.add_argument(
        "--mode", choices=("ets", "conventional"), default="ets", help="propulsion (default ets)"
    )
    parser.add_argument(
        "--phase", choices=("out", "in"), default="out", help="taxi-out or taxi-in (default out)"
    )
    parser.add_argument("--aircraft", default="A320", help="aircraft type in fleets/aircraft")
    parser.add_argument("--ets", default="ETS-1.0", help="ETS variant in fleets/ets")
    parser.add_argument(
        "--ets-scale", type=float, default=None, help="sizing parameter lambda_A (eq. 4.10)"
    )
    parser.add_argument(
        "--start-temp-c",
        type=float,
        default=None,
        help="initial motor temperature [degC] (default: ambient, Table 4.2)",
    )
    parser.add_argument(
        "--path",
        type=FsPath,
        default=None,
        help="route table CSV (Table 5.1 shape) for the geometry, stops and holds",
    )
    parser.add_argument(
        "--trace",
        type=FsPath,
        default=None,
        help="SUMO trace CSV with columns t_s, s_m, v_mps along --path (instead of a profile)",
    )
    parser.add_argument(
        "--holds",
        choices=("route", "none"),
        default="route",
        help="enforce the route's minimum passing times in the simulation (default) or not",
    )
    parser.add_argument(
        "--warmup-s", type=float, default=180.0, help="engine warm-up before the end [s]"
    )
    parser.add_argument(
        "--cooldown-s", type=float, default=180.0, help="engine cool-down after landing [s]"
    )
    parser.add_argument(
        "--on-overheat",
        choices=("engines", "ignore"),
        default="engines",
        help="at the coil limit start the engines (method 1 of 7.3) or only record it",
    )
    parser.add_argument("--mass-kg", type=float, default=None, help="taxi mass without ETS [kg]")
    parser.add_argument("--dt-s", type=float, default=0.05, help="control step [s]")
    parser.add_argument("--log-dt-s", type=float, default=0.5, help="time series interval [s]")
    parser.add_argument("--json", type=FsPath, default=None, help="write the summary JSON here")
    parser.add_argument("--csv", type=FsPath, default=None, help="write the time series CSV here")


def _read_trace(path: FsPath):
    import numpy as np
    import pandas as pd

    from ..errors import InputError

    try:
        df = pd.read_csv(path, comment="#")
    except FileNotFoundError as exc:
        raise InputError("trace file not found", source=str(path)) from exc
    missing = [c for c in ("t_s", "s_m", "v_mps") if c not in df.columns]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", source=str(path))
    out = []
    for c in ("t_s", "s_m", "v_mps"):
        a = pd.to_numeric(df[c], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(a)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise InputError("not a finite number", source=str(path), row=k + 2, field=c)
        out.append(a)
    return tuple(out)


def path_from_profile(profile, source: str):
    """The :class:`~etaxi_cosim.path.Path` a profile JSON carries (nodes, course, stops)."""
    import numpy as np

    from ..path import Path

    a = profile.arrays
    s = np.asarray(a["s_m"], dtype=float)
    k = np.asarray(a["curvature_1pm"], dtype=float)
    dk = np.gradient(k, s) if s.size > 2 else np.zeros_like(s)
    mts = tuple(zip(profile.min_time_positions_m, profile.min_times_s, strict=True))
    return Path(
        s_m=s,
        x_m=a["x_m"],
        y_m=a["y_m"],
        heading_rad=a["course_rad"],
        curvature_1pm=k,
        dcurvature_1pm2=dk,
        speed_limit_mps=a["speed_limit_mps"],
        reverse=a["reverse"],
        stops=tuple(tuple(x) for x in profile.stops),
        min_times=mts,
        source=source,
    )


def run(args: argparse.Namespace) -> int:
    from ..errors import InputError
    from ..path import path_from_route_table
    from .inputs import Movement
    from .simulate import simulate

    profile = None
    if args.profile is not None:
        from ..profile.result import Profile

        profile = Profile.from_json(args.profile)
    if args.path is not None:
        path = path_from_route_table(args.path)
    elif profile is not None:
        path = path_from_profile(profile, str(args.profile))
    else:
        raise InputError("give a profile JSON or --path ROUTE.csv with --trace")
    trace = _read_trace(args.trace) if args.trace is not None else None
    if trace is not None and profile is not None:
        raise InputError("give either a profile or --trace, not both")
    if trace is None and profile is None:
        raise InputError("a route alone cannot be taxied: give a profile or --trace")
    mv = Movement(
        path=path,
        profile=profile,
        trace=trace,
        mode=args.mode,
        phase=args.phase,
        aircraft=args.aircraft,
        ets=args.ets,
        lambda_a=args.ets_scale,
        start_temp_c=args.start_temp_c,
        mass_kg=args.mass_kg,
        min_times=None if args.holds == "route" else (),
        warmup_s=args.warmup_s,
        cooldown_s=args.cooldown_s,
        overheat_method=1 if args.on_overheat == "engines" else 0,
        dt_s=args.dt_s,
        log_dt_s=args.log_dt_s,
    )
    r = simulate(mv)
    if args.json is not None:
        r.to_json(args.json)
    if args.csv is not None:
        r.to_csv(args.csv)
    print(
        f"{r.mode} taxi-{r.phase}: {r.taxi_time_s:.1f} s, fuel {r.fuel_kg:.2f} kg "
        f"(APU {r.fuel_by_source_kg['apu']:.2f}, engines {r.fuel_by_source_kg['engines']:.2f}), "
        f"coil max {max(r.coil_temp_max_c):.1f} degC{' OVERHEATED' if r.overheated else ''}, "
        f"errors lat {r.max_lateral_error_m:.2f} m / long {r.max_longitudinal_error_m:.2f} m, "
        f"energy balance {r.energy_balance_error:.1e}"
    )
    return 0
