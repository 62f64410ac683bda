"""Speed of the onboard simulation (issue 3): simulated seconds per wall second.

Runs the Table 5.1 route (5,457 m) with a fuel-optimal profile from the real optimiser:
one ETS movement, one conventional movement, and a batch of 100 mixed movements through the
parallel batch loop. Goal: >= 10,000x real time, i.e. a 10-minute taxi in under 60 ms.

The machine is shared with other engineers' jobs: figures vary with their load (the load
average is printed). Compilation happens once (numba cache) and is excluded; the first call is
timed separately.
"""

from __future__ import annotations

import os
import time

from etaxi_cosim.onboard.inputs import Movement
from etaxi_cosim.onboard.simulate import simulate, simulate_batch
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile.solve import optimise


def main() -> None:
    print(f"load average: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    path = path_from_route_table(FLEETS_DIR / "routes" / "thesis_table_5_1.csv")
    t0 = time.perf_counter()
    prof = optimise(path, cost="fuel", heat_limit=13.0)
    print(f"profile (not part of the onboard figures): {time.perf_counter() - t0:.2f} s")
    ets = Movement(path=path, profile=prof, mode="ets", phase="out")
    conv = Movement(path=path, profile=prof, mode="conventional", phase="out")
    t0 = time.perf_counter()
    simulate(ets)
    print(f"first call (numba compilation or cache load): {time.perf_counter() - t0:.2f} s")
    for name, mv in (("ETS taxi-out", ets), ("conventional taxi-out", conv)):
        best = float("inf")
        for _ in range(5):
            r = simulate(mv)
            best = min(best, r.wall_time_s)
        ratio = r.taxi_time_s / best
        per10 = 600.0 / ratio * 1e3
        print(
            f"{name:24s} simulated {r.taxi_time_s:7.1f} s in {best * 1e3:7.1f} ms "
            f"(best of 5): {ratio:8.0f}x real time, a 10-min taxi in {per10:5.1f} ms"
        )
    batch = [ets if i % 2 == 0 else conv for i in range(100)]
    simulate_batch(batch[:2])  # compile the parallel loop
    t0 = time.perf_counter()
    res = simulate_batch(batch)
    wall = time.perf_counter() - t0
    sim_s = sum(r.taxi_time_s for r in res)
    print(
        f"batch of 100 (50 ETS + 50 conventional): {sim_s:.0f} simulated s in {wall:.2f} s "
        f"wall (setup and result assembly included): {sim_s / wall:8.0f}x real time"
    )
    print(f"goal: >= 10000x real time; load average now {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
