"""Benchmark of the profile optimiser (issue 2, section 5): cvxpy reference vs fast path.

Prints, for the Table 5.1 route and a 10.9 km route, per backend and case: model build,
compilation, the solver's own time, the total (wall) and iterations; the re-solve time when only
minimum-time data change; TOPP-RA against our time-optimal profile from the same run; and the
minimum-time sequences of section 5.5.3. Every total is shown beside the solver's own time.

The machine is shared: the load average is printed before and after; fast figures are the median
of several repetitions, with the process CPU time beside them (less sensitive to contention). Run: ``.venv/bin/python benchmarks/bench_profile.py``.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import numpy as np

from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile import mintime_fast
from etaxi_cosim.profile.fast import FastModel
from etaxi_cosim.profile.mintime import solve_exact
from etaxi_cosim.profile.model import CvxpyModel
from etaxi_cosim.profile.problem import build_problem, cost_terms
from etaxi_cosim.profile.timeopt import solve_time_optimal_lp
from etaxi_cosim.profile.vehicle import load_vehicle

HERE = Path(__file__).resolve().parent
ROUTES = {
    "Table 5.1 (5.5 km)": FLEETS_DIR / "routes" / "thesis_table_5_1.csv",
    "10.9 km": HERE / "route_10km.csv",
}
CASES = {  # name: (epsilon, heat limit) -- Table 5.3's cases
    "T": (1.0, None),
    "C": (0.0, None),
    "HT": (1.0, 13.0),
    "HC": (0.0, 13.0),
}
REPEAT = 5


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def row(label, build, compile_, solver, total, iters, extra=""):
    print(
        f"  {label:<28} build {build * 1e3:7.1f} ms  compile {compile_ * 1e3:7.1f} ms  "
        f"solver {solver * 1e3:7.1f} ms  total {total * 1e3:7.1f} ms  "
        f"({total / solver if solver > 0 else float('nan'):4.2f}x solver)  iters {iters:3d}{extra}"
    )


def median_stats(fn, repeat=REPEAT):
    runs = [fn() for _ in range(repeat)]
    key = statistics.median(r[1] for r in runs)
    return min(runs, key=lambda r: abs(r[1] - key))  # the run with the median total


def binding_heat_limit(path, vehicle, formulation, eps, heat):
    """``heat`` if it binds on this route, else 80 % of the heat integral of the unlimited
    fuel-optimal profile (the one with the least torque, so the limit binds for any epsilon)."""
    from etaxi_cosim.profile.problem import heat_integrals

    free = build_problem(path, vehicle, formulation=formulation, epsilon=0.0)
    h = max(heat_integrals(free, mintime_fast.fast_backend(free, "exact").solution))
    return heat if heat < h else round(0.8 * h, 3)


def bench_cases(path, vehicle, formulation):
    for case, (eps, heat) in CASES.items():
        if heat is not None:
            used = binding_heat_limit(path, vehicle, formulation, eps, heat)
            if used != heat:
                print(f"  ({case}: E_h,max = {heat:g} does not bind here; using {used:g})")
            heat = used
        data = build_problem(path, vehicle, formulation=formulation, epsilon=eps, heat_limit=heat)
        t0 = time.perf_counter()
        model = CvxpyModel(data)
        sol, st = model.solve()
        total = time.perf_counter() - t0
        obj_ref = sol.objective
        row(f"{case} cvxpy", st.build_s, st.compile_s, st.solver_s, total, st.iterations)

        def fast_once(data=data):
            c0 = time.process_time()
            t0 = time.perf_counter()
            out = mintime_fast.fast_backend(data, "exact")
            total = time.perf_counter() - t0
            return out, total, time.process_time() - c0

        out, total, cpu = median_stats(fast_once)
        kind = _kind(data)
        rel = abs(out.solution.objective - obj_ref) / abs(obj_ref)
        row(
            f"{case} fast ({kind})",
            out.build_time_s,
            out.compile_time_s,
            out.solver_time_s,
            total,
            out.iterations,
            f"  |obj - cvxpy| {rel:.1e}  cpu {cpu * 1e3:.1f} ms",
        )


def _kind(data):
    res = solve_time_optimal_lp(data)
    if res is None:
        return "cone"
    return "propagation" if "propagation" in res[1].status else "LP"


def bench_resolve(path, vehicle):
    """Re-solve when only minimum-time data change (two minimum times on the route)."""
    s = path.s_m
    nodes = [int(np.argmin(np.abs(s - f * s[-1]))) for f in (0.3, 0.7)]
    base = build_problem(path, vehicle, formulation="sideslip", epsilon=0.0)
    free, _ = FastModel(base).solve()
    t_free = base.passing_times_s(free.b)[nodes]
    times = t_free + np.array([20.0, 40.0])
    data = base.with_min_times(nodes, times)
    # fast: relaxed chain, data update of the bounds
    model = FastModel(data)
    _, st0 = model.solve()
    upd = []
    for k in range(REPEAT):
        t0 = time.perf_counter()
        _, st = model.update_min_times(times + 5.0 * (k + 1)).solve()
        upd.append((time.perf_counter() - t0, st))
    tot, st = sorted(upd, key=lambda x: x[0])[len(upd) // 2]
    row("fast first solve", st0.build_s, st0.compile_s, st0.solver_s, st0.wall_s, st0.iterations)
    row("fast re-solve (new t_min)", st.build_s, st.compile_s, st.solver_s, tot, st.iterations)
    # cvxpy, thesis surrogate (5.43): only a Parameter changes -> compiled problem re-used
    cm = CvxpyModel(data, min_time_mode="thesis")
    cm.set_surrogate(times)
    t0 = time.perf_counter()
    _, c0 = cm.solve()
    first = time.perf_counter() - t0
    cm.set_surrogate(times + 5.0)
    t0 = time.perf_counter()
    _, c1 = cm.solve()
    again = time.perf_counter() - t0
    row(
        "cvxpy first solve (surrogate)", cm.build_s, c0.compile_s, c0.solver_s, first, c0.iterations
    )
    row("cvxpy re-solve (new t*)", 0.0, c1.compile_s, c1.solver_s, again, c1.iterations)
    # cvxpy, exact tangents: a new model per linearisation (model.py: cheaper than DPP here)
    from etaxi_cosim.profile.mintime import passing_time_tangents, segment_time_slopes

    bt = np.maximum(free.b, 1e-4)
    tt, grad = passing_time_tangents(data, bt)
    t0 = time.perf_counter()
    cm = CvxpyModel(
        data,
        min_time_mode="exact",
        linearisation=(*segment_time_slopes(data, bt), times + 5.0 - tt + grad @ bt),
    )
    _, c2 = cm.solve()
    row(
        "cvxpy exact re-solve (new model)",
        cm.build_s,
        c2.compile_s,
        c2.solver_s,
        time.perf_counter() - t0,
        c2.iterations,
    )


def bench_toppra(path, vehicle):
    try:
        from etaxi_cosim.profile.topp import toppra_time_optimal
    except ImportError:  # pragma: no cover - dev dependency
        print("  toppra not installed (dev dependency): skipped")
        return
    data = build_problem(path, vehicle, formulation="thesis", epsilon=1.0)
    tp, ours = [], []
    for _ in range(REPEAT):
        r = toppra_time_optimal(
            data.path, vehicle, power_b_p_m2ps2=data.power.b_p, power_k_p_nmspm2=data.power.k_p
        )
        tp.append(r.wall_time_s)
        t0 = time.perf_counter()
        out = mintime_fast.fast_backend(data, "exact")
        ours.append((time.perf_counter() - t0, out))
    t_ours = cost_terms(data, ours[-1][1].solution)["travel_time_s"] - data.stop_time_s
    kind = _kind(data)
    med = statistics.median(x[0] for x in ours)
    solver = statistics.median(x[1].solver_time_s for x in ours)
    print(
        f"  TOPP-RA (seidel)          wall {statistics.median(tp) * 1e3:7.1f} ms "
        f"(min {min(tp) * 1e3:.1f})  travel time {r.travel_time_s:.3f} s"
    )
    print(
        f"  ours, time-optimal {kind:<7} wall {med * 1e3:7.1f} ms (min "
        f"{min(x[0] for x in ours) * 1e3:.1f}, solver {solver * 1e3:.1f})  travel time "
        f"{t_ours:.3f} s  (rel diff {abs(t_ours - r.travel_time_s) / r.travel_time_s:.1e})"
    )


def bench_min_times(vehicle):
    for name in ("thesis_5_5_3_two_points.csv", "thesis_5_5_3_three_points.csv"):
        path = path_from_route_table(FLEETS_DIR / "routes" / name)
        for formulation in ("sideslip", "thesis"):
            data = build_problem(path, vehicle, formulation=formulation, epsilon=0.0)
            t0 = time.perf_counter()
            ref = solve_exact(data)
            t_ref = time.perf_counter() - t0
            t0 = time.perf_counter()
            out, rep = mintime_fast.solve_exact_fast(data)
            t_fast = time.perf_counter() - t0
            rel = (out.solution.objective - ref.solution.objective) / ref.solution.objective
            print(
                f"  {name[:-4]:<30} {formulation:<8} cvxpy: {ref.solves} solves "
                f"{t_ref * 1e3:7.0f} ms (solver {ref.solver_time_s * 1e3:6.0f}) errors "
                f"{np.round(ref.history[-1], 3)}"
            )
            print(
                f"  {'':<30} {'':<8} fast : {rep.solves} solves {t_fast * 1e3:7.0f} ms "
                f"(solver {out.solver_time_s * 1e3:6.0f}) errors {np.round(rep.errors_s, 3)} "
                f"gap to lower bound {rep.gap:.1e}, obj vs cvxpy {rel:+.1e}"
            )


def main() -> None:
    vehicle = load_vehicle()
    print(f"load average (1, 5, 15 min) at start: {load()}  (machine shared with other work)")
    # warm-up: imports and first-call costs are not part of the figures
    warm = build_problem(path_from_route_table(ROUTES["Table 5.1 (5.5 km)"]), vehicle)
    mintime_fast.fast_backend(warm, "exact")
    for label, csv in ROUTES.items():
        path = path_from_route_table(csv)
        print(f"\n== {label}: {path.n_nodes} nodes")
        for formulation in ("thesis", "sideslip"):
            print(f" -- {formulation} formulation (T/C/HT/HC of Table 5.3, E_h,max = 13)")
            bench_cases(path, vehicle, formulation)
        print(" -- re-solve when only minimum-time data change (sideslip, fuel)")
        bench_resolve(path, vehicle)
        print(" -- time-optimal without heat limit, thesis formulation: TOPP-RA vs ours")
        bench_toppra(path, vehicle)
    print("\n== minimum-time sequences (exact method), section 5.5.3 routes, fuel cost")
    bench_min_times(vehicle)
    print(f"\nload average at end: {load()}")


if __name__ == "__main__":
    main()
