"""Wall time of the full synthetic EDDF day in SUMO (libsumo), and simulated s per wall s.

Goal (issue 4): the whole day under 60 s on a 2-core machine. The figure includes network
set-up, route planning and trace building; SUMO's own stepping is timed separately (the
adapter times every ``simulationStep``: ``DayResult.sumo_step_time_s``). The machine may be
shared: the load average is printed beside.

    python benchmarks/bench_traffic.py [SCHEDULE] [--airport ICAO]
"""

from __future__ import annotations

import argparse
import os
import time

from etaxi_cosim.params import FLEETS_DIR


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "schedule", nargs="?", default=str(FLEETS_DIR / "schedules" / "EDDF-synthetic-day.csv")
    )
    ap.add_argument("--airport", default="EDDF")
    args = ap.parse_args()

    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.simulation import SimulationOptions, simulate_day

    meta = load_metadata(args.airport)
    schedule = read_schedule(args.schedule)
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    r = simulate_day(meta, schedule.movements, SimulationOptions(seed=1))
    wall = time.perf_counter() - t0
    s = r.summary()
    first = min(m.time_s for m in schedule.movements)
    simulated = r.sim_end_s - first
    print(f"airport {meta.icao}, schedule {args.schedule}: {s['movements']} movements")
    print(
        f"completed {s['completed']}, failed {len(s['failed'])}, teleports {s['teleports']}, "
        f"collisions {s['collisions']}, standstills {s['standstills']}"
    )
    print(f"wall time of the day: {wall:.1f} s (goal < 60 s)")
    print(
        f"  of which SUMO simulationStep: {r.sumo_step_time_s:.1f} s in {r.sumo_steps} calls "
        f"({1e3 * r.sumo_step_time_s / max(r.sumo_steps, 1):.3f} ms per call)"
    )
    print(f"simulated {simulated:.0f} s -> {simulated / wall:.0f} simulated s per wall s")
    print(
        f"taxi time median {s['taxi_time_median_s']:.0f} s, p95 {s['taxi_time_p95_s']:.0f} s; "
        f"holding-point delay mean {s['hold_delay_mean_s']:.0f} s; "
        f"gate hold mean {s['gate_hold_mean_s']:.0f} s; "
        f"proximity conflicts {s['proximity_conflicts']}"
    )
    top = list(s["reservation_wait_top_s"].items())[:5]
    print(
        f"waiting for segment reservations: {s['reservation_wait_total_s']:.0f} s in all; most "
        "behind: " + ", ".join(f"{k} {v:.0f} s" for k, v in top)
    )
    print(f"load average before/after: {load0:.2f} / {os.getloadavg()[0]:.2f} (2 cores, shared)")


if __name__ == "__main__":
    main()
