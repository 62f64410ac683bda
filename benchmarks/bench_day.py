"""Benchmark of the airport-day co-simulation (``etaxi day``).

Prints the wall time of a synthetic EDDF day (default: the shipped ~1,400-movement day, half of
the movements with an ETS) split by stage, with the profile solver's own time and the onboard
simulations' own time beside the totals so that the orchestration overhead is visible.

``--dask`` also runs the Dask comparison of issue 5: two days at once on a 2-worker local Dask
cluster against one day on a 1-worker cluster (goal: the two days at least 1.7x faster than two
single-worker days one after the other, i.e. ``2 * t_one / t_two >= 1.7``).

    python benchmarks/bench_day.py [--movements N] [--ets-share X] [--feedback-rounds R]
                                   [--feedback-replan] [--dask] [--seed S]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from etaxi_cosim.day import DayConfig, run_day
from etaxi_cosim.params import FLEETS_DIR


def _cpu_s() -> np.ndarray:
    """CPU time of this process and of its reaped children (worker pools shut down first) [s]."""
    from etaxi_cosim.executor import shutdown_pools

    shutdown_pools()
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return np.array([own.ru_utime + own.ru_stime, kids.ru_utime + kids.ru_stime])


def _day(out: Path, args, **kw) -> dict:
    cpu0 = _cpu_s()
    cfg = DayConfig(
        airport="EDDF",
        schedule=args.schedule,
        out_dir=out,
        ets_share=args.ets_share,
        limit=args.movements,
        feedback_rounds=args.feedback_rounds,
        feedback_keep_plan=not args.feedback_replan,
        report=False,
        **kw,
    )
    s = run_day(cfg, progress=False)
    own, kids = _cpu_s() - cpu0
    # each traffic round's own record: its wall time and SUMO's own stepping in it
    s["traffic_round_timing"] = []
    for f in sorted((out / "traffic").glob("round_*/summary.json")):
        t = json.loads(f.read_text()).get("summary", {})
        s["traffic_round_timing"].append(
            (f.parent.name, t.get("wall_time_s"), t.get("sumo_step_time_s"), t.get("sumo_steps"))
        )
    s["cpu_time_s"] = own + kids
    s["cpu_time_own_s"] = own
    s["load_average_after"] = os.getloadavg()[0]
    return s


def _print(label: str, s: dict) -> None:
    print(f"\n{label}")
    print(
        f"  movements {s['movements']} (ETS {s['ets_movements']}), completed {s['completed']}, "
        f"failed {len(s['failed'])}, feedback rounds {s['feedback_rounds']} "
        f"(residual {s['feedback_residual_s']} s, p95 {s.get('feedback_residual_p95_s')} s; "
        f"relative to each movement's start: max {s.get('feedback_residual_relative_s')} s, "
        f"p95 {s.get('feedback_residual_relative_p95_s')} s)"
    )
    for h in s.get("feedback_history", []):

        def f(x, fmt=".0f"):
            return "-" if x is None else format(x, fmt)

        print(
            f"    round {h['round']}: traffic completed {h['traffic_completed']}, mean gate hold "
            f"{f(h['gate_hold_mean_s'])} s; ETS completed {h['ets_completed']}, their ground "
            f"fuel {f(h['ets_ground_fuel_kg'], '.1f')} kg; residual {f(h.get('residual_s'))} s "
            f"(over the holds both rounds have {f(h.get('residual_common_s'))} s, p95 "
            f"{f(h.get('residual_p95_s'))} s; holds that came or went "
            f"{h.get('holds_changed', '-')}; moved by the tolerance or more "
            f"{h.get('holds_moved', '-')} of {h.get('holds_compared', '-')})"
        )
    print(
        f"  wall time {s['wall_time_s']:.1f} s; CPU time {s.get('cpu_time_s', float('nan')):.1f} s "
        f"(this process {s.get('cpu_time_own_s', float('nan')):.1f} s, its workers and SUMO "
        f"rounds the rest; load average after {s.get('load_average_after', 0):.2f})"
    )
    print(
        f"  movements computed {s.get('computed_movements')}, reused {s.get('reused_movements')}"
        f"; ETS results kept in the last feedback round (within tolerance) "
        f"{s.get('feedback_kept_movements')}"
    )
    print("  stage wall times (tasks start while a traffic round runs: a stage's time is what it")
    print("  added after the stage before it ended)")
    tasks = s.get("task_time_s", {})
    for stage, t in s["stage_wall_time_s"].items():
        own = ""
        if stage in tasks:
            own = f"   (its tasks' own time {tasks[stage]:.1f} s, summed over workers and rounds)"
        print(f"    {stage:16s} {t:8.1f} s{own}")
    print(
        f"  profile solver's own time {s['profile_solver_time_s']:.1f} s "
        f"({s['profile_solves']} solves); onboard simulations' own time "
        f"{s['onboard_sim_wall_time_s']:.1f} s (summed over workers)"
    )
    for name, wall, step, n in s.get("traffic_round_timing", []):
        if wall is None or step is None or not n:
            continue  # a round run before SUMO's stepping was recorded
        print(
            f"  traffic {name}: {wall:.1f} s, of which SUMO's own stepping {step:.1f} s "
            f"({1e3 * step / n:.3f} ms per step; the machine's speed, to compare runs)"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--schedule", type=Path, default=FLEETS_DIR / "schedules" / "EDDF-synthetic-day.csv"
    )
    ap.add_argument("--movements", type=int, default=None, help="first N movements only")
    ap.add_argument("--ets-share", type=float, default=0.5)
    ap.add_argument("--feedback-rounds", type=int, default=1)
    ap.add_argument(
        "--feedback-replan",
        action="store_true",
        help="feedback rounds re-decide the off-block times (etaxi day --feedback-replan)",
    )
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--dask", action="store_true", help="also run the 2-worker Dask comparison")
    ap.add_argument(
        "--seed",
        type=int,
        default=0,
        help="seed of every day of the Dask comparison (the same day each time, in its own "
        "folder: equal work, so that the speed-up measures the parallelism, not the traffic)",
    )
    ap.add_argument(
        "--out",
        type=Path,
        default=None,
        help="keep the day's output folder here (default: a temporary folder, removed after)",
    )
    args = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or Path(tmp) / "day"
        s = _day(out, args, workers=args.workers, seed=args.seed)
        _print(f"EDDF day, {args.workers} local worker processes", s)
        if args.dask:
            _dask_comparison(Path(tmp), args)


def _dask_comparison(tmp: Path, args) -> None:
    """One day on a 1-worker Dask cluster against two days at once on a 2-worker cluster.

    The clusters are started before the clock starts (a sweep keeps its cluster); every day is
    the same day (same seed, own folder), so both sides do equal work per day. The traffic
    rounds and the per-movement tasks all run on the cluster's workers.
    """
    from concurrent.futures import ThreadPoolExecutor

    from distributed import LocalCluster

    def cluster(n: int):
        return LocalCluster(
            n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None
        )

    with cluster(1) as c1:
        t0 = time.perf_counter()
        one = _day(tmp / "one", args, workers=1, seed=args.seed, scheduler=c1.scheduler_address)
        t_one = time.perf_counter() - t0
    with cluster(2) as c2, ThreadPoolExecutor(2) as pool:
        t0 = time.perf_counter()
        days = [
            pool.submit(
                _day,
                tmp / f"two{i}",
                args,
                workers=2,
                seed=args.seed,
                scheduler=c2.scheduler_address,
            )
            for i in range(2)
        ]
        two = [d.result() for d in days]
        t_two = time.perf_counter() - t0
    _print("one day on a 1-worker Dask cluster (CPU time: without the Dask workers)", one)
    _print("one of two days run at once on a 2-worker Dask cluster", two[0])
    print(
        f"\ntwo days at once on a 2-worker Dask cluster: {t_two:.1f} s; one day on a 1-worker "
        f"cluster: {t_one:.1f} s (load average now {os.getloadavg()[0]:.2f})"
    )
    print(f"speed-up of two days vs 2 x one day: {2 * t_one / t_two:.2f}x (goal >= 1.7x)")


if __name__ == "__main__":
    main()
