"""Speed of the onboard simulation (issue 3): simulated seconds per wall second.

Runs the Table 5.1 route (5,457 m) with a fuel-optimal profile from the real optimiser:
one ETS movement, one conventional movement, and a batch of 100 mixed movements through the
parallel batch loop. Goal: >= 10,000x real time, i.e. a 10-minute taxi in under 60 ms.

Stop-heavy case: a SUMO-like trace along the EDDF standard taxi-out (tug pushback, then two
holds of 600 s and 500 s, a runway queue; about 1,750 s with 1,100 s standing), conventional
and ETS, with the full integration through every standstill (``stiction=False``) and with the
stuck state. Goal: >= 2x faster with the stuck state.

The machine is shared with other engineers' jobs: figures vary with their load (the load
average is printed). Compilation happens once (numba cache) and is excluded; the first call is
timed separately.
"""

from __future__ import annotations

import dataclasses
import os
import time

import numpy as np

from etaxi_cosim.onboard.inputs import Movement
from etaxi_cosim.onboard.simulate import simulate, simulate_batch
from etaxi_cosim.onboard.traces import stop_and_go_trace
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile.solve import optimise


def stop_heavy_trace(path, holds=((0.4, 600.0), (0.8, 500.0))):
    """Trace (t, s, v) along ``path``: pushback at 1 m/s to the first stop (the cusp), a 20 s
    disconnect stop, then about 6 m/s with the ``holds`` (fraction of the way on, duration)."""
    s_cusp = path.stops[0][0]
    legs = [(s_cusp, 1.0, 20.0)]
    legs += [(s_cusp + frac * (path.length_m - s_cusp), 6.0, d) for frac, d in holds]
    legs.append((path.length_m, 6.0, 0.0))
    return stop_and_go_trace(legs)[0]


def stop_heavy() -> None:
    """Full integration through the standstills against the stuck state (best of 5)."""
    path = path_from_route_table(FLEETS_DIR / "routes" / "eddf_taxi_out_standard.csv")
    trace = stop_heavy_trace(path)
    print(
        f"stop-heavy trace: {trace[0][-1]:.0f} s, {np.sum(np.diff(trace[0])[trace[2][:-1] == 0.0]):.0f} s standing"
    )
    for mode in ("conventional", "ets"):
        mv = Movement(path=path, trace=trace, mode=mode, phase="out")
        out = {}
        for stiction in (False, True):
            m = dataclasses.replace(mv, stiction=stiction)
            simulate(m)  # compilation or cache load
            best = float("inf")
            for _ in range(5):
                r = simulate(m)
                best = min(best, r.wall_time_s)
            out[stiction] = (r, best)
        (rf, wf), (rs, ws) = out[False], out[True]
        print(
            f"{mode:12s} full {wf * 1e3:6.1f} ms, stuck {ws * 1e3:6.1f} ms ({wf / ws:.2f}x; "
            f"{rs.stuck_time_s:.0f} s stuck); fuel {rf.fuel_kg:.3f} -> {rs.fuel_kg:.3f} kg "
            f"({100.0 * (rs.fuel_kg / rf.fuel_kg - 1.0):+.3f} %), coil max "
            f"{max(rf.coil_temp_max_c):.2f} -> {max(rs.coil_temp_max_c):.2f} C, taxi time "
            f"{rf.taxi_time_s:.2f} -> {rs.taxi_time_s:.2f} s, energy balance "
            f"{rf.energy_balance_error:.1e} -> {rs.energy_balance_error:.1e}"
        )
    print(f"goal: stuck >= 2x faster; load average now {os.getloadavg()[0]:.2f}")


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
    stop_heavy()


if __name__ == "__main__":
    main()
