"""``etaxi profile ROUTE.csv``: optimal ETS speed/torque profile along a route (thesis ch. 5).

Prints a short summary; ``--json OUT.json`` writes the full :class:`~.result.Profile` (layout in
:mod:`etaxi_cosim.profile.result`).
"""

from __future__ import annotations

import argparse
from pathlib import Path


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "route",
        type=Path,
        help="route element table (CSV in the shape of thesis Table 5.1, e.g. "
        "fleets/routes/thesis_table_5_1.csv)",
    )
    cost = parser.add_mutually_exclusive_group()
    cost.add_argument(
        "--cost",
        choices=("time", "fuel"),
        default=None,
        help="minimise travel time (epsilon = 1) or APU fuel (epsilon = 0, the default)",
    )
    cost.add_argument(
        "--epsilon",
        type=float,
        default=None,
        help="weight of time against fuel in [0, 1] (eq. 5.36)",
    )
    parser.add_argument(
        "--heat-limit",
        type=float,
        default=None,
        help="heating-energy limit E_h,max per motor (eq. 5.32; Table 5.2 uses 13); default none",
    )
    parser.add_argument(
        "--min-time-method",
        choices=("exact", "thesis"),
        default="exact",
        help="how min_time_s rows are met: exact (within 0.1 s, sequential linearisation; "
        "default) or thesis (surrogate 5.43 with the search of section 5.5.2)",
    )
    parser.add_argument(
        "--formulation",
        choices=("sideslip", "thesis"),
        default="sideslip",
        help="main-gear lateral forces: free within tyre saturation (sideslip, default) or fixed "
        "by the path with zero sideslip (thesis section 5.3.3)",
    )
    parser.add_argument(
        "--aircraft", default="A320", help="aircraft type in fleets/aircraft (default A320)"
    )
    parser.add_argument(
        "--ets", default="ETS-1.0", help="ETS variant in fleets/ets (default ETS-1.0)"
    )
    parser.add_argument(
        "--backend",
        default="cvxpy",
        help="solver backend: cvxpy (the readable reference model, default) or fast (direct "
        "sparse assembly for Clarabel)",
    )
    parser.add_argument(
        "--json", type=Path, default=None, metavar="OUT.json", help="write the profile as JSON"
    )


def run(args: argparse.Namespace) -> int:
    from ..path import path_from_route_table
    from . import solve as solve_mod
    from .vehicle import load_vehicle

    path = path_from_route_table(args.route)
    vehicle = load_vehicle(args.aircraft, args.ets)
    cost = args.epsilon if args.epsilon is not None else (args.cost or "fuel")
    prof = solve_mod.optimise(
        path,
        vehicle,
        cost=cost,
        heat_limit=args.heat_limit,
        formulation=args.formulation,
        min_time_method=args.min_time_method,
        backend=args.backend,
    )
    print(
        f"{path.source}: {path.length_m:.0f} m, {vehicle.name}, {prof.formulation} formulation, "
        f"epsilon {prof.epsilon:g}"
    )
    print(
        f"  travel time {prof.travel_time_s:.1f} s, fuel {prof.fuel_kg:.2f} kg "
        f"(idle {prof.fuel_idle_kg:.2f}, power {prof.fuel_power_kg:.2f}), heat integral "
        f"{prof.heat_integral[0]:.2f} / {prof.heat_integral[1]:.2f}"
    )
    for s, tmin, tp in zip(
        prof.min_time_positions_m, prof.min_times_s, prof.passing_times_s, strict=True
    ):
        print(f"  min time {tmin:.1f} s at {s:.0f} m: passed at {tp:.2f} s ({tp - tmin:+.2f} s)")
    print(
        f"  {prof.solves} solve(s), solver {prof.solver_time_s:.3f} s, total "
        f"{prof.wall_time_s:.3f} s, status {prof.status}"
    )
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        prof.to_json(args.json)
        print(f"  written {args.json}")
    return 0
