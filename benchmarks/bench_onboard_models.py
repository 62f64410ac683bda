"""Cost per call of the onboard component kernels inside a numba loop.

Prints nanoseconds per call for each model kernel and for one full set of model evaluations
(what one right-hand-side evaluation of the plant needs), plus the implied budget: a 10-minute
taxi in 60 ms at 4 RK4 stages per step leaves ``60 ms / (4 * steps)`` per evaluation.

Run: ``.venv/bin/python benchmarks/bench_onboard_models.py``. Figures depend on machine load
(the development machine is shared; take the minimum of the repeats).
"""

from __future__ import annotations

import time

import numpy as np
from numba import njit

from etaxi_cosim.onboard import apu, brakes, engine, ets, rolling, thermal, tyre

N_CALLS = 2_000_000
REPEATS = 5


@njit(cache=True)
def _loop_tyre(n, ty):
    acc = 0.0
    for i in range(n):
        v = 1.0 + 1e-6 * i
        af, al, ar = tyre.slip_angles(v, 0.01, 0.02, 0.05, 3.795, 2.51, 10.19, ty[tyre.TY_V_EPS])
        acc += tyre.lateral_force(af, ty[tyre.TY_C_NOSE], 3e4)
        acc += tyre.lateral_force(al, ty[tyre.TY_C_MAIN], 1.3e5)
        acc += tyre.lateral_force(ar, ty[tyre.TY_C_MAIN], 1.3e5)
    return acc


@njit(cache=True)
def _loop_rolling(n, ro):
    acc = 0.0
    for i in range(n):
        acc += rolling.resistance_force(1.0 + 1e-6 * i, 0.0, 67250.0, 0.0, ro)
    return acc


@njit(cache=True)
def _loop_ets(n, mo, cv):
    acc = 0.0
    for i in range(n):
        w = 1.0 + 1e-5 * i
        out = ets.ets_drive(5000.0, 5100.0, w, w, mo, cv)
        acc += out[ets.ED_P_SUPPLY]
    return acc


@njit(cache=True)
def _loop_thermal(n, th):
    acc = 0.0
    for i in range(n):
        dc, ds = thermal.thermal_rhs(80.0 + 1e-6 * i, 60.0, 5000.0, 10.0, th)
        acc += dc + ds
    return acc


@njit(cache=True)
def _loop_apu_engine(n, ap, en):
    acc = 0.0
    for i in range(n):
        ff = apu.fuel_flow_kgps(60e3 + 1e-3 * i, ap)
        c2, c1, h1, n1 = apu.emission_rates_kgps(ff, ap)
        fe = engine.fuel_flow_kgps(2, 0.0, 6000.0 + 1e-3 * i, en)
        e2, e1, g1, m1 = engine.emission_rates_kgps(fe, 6000.0, en)
        acc += c2 + c1 + h1 + n1 + e2 + e1 + g1 + m1
    return acc


@njit(cache=True)
def _loop_brake_command(n, br):
    acc = 0.0
    for i in range(n):
        acc += brakes.brake_command(-2e4 - 1e-3 * i, 5.0, 5.0, False, 16500.0, br)
    return acc


@njit(cache=True)
def _loop_brakes(n, ty, br):
    acc = 0.0
    for i in range(n):
        t = brakes.brake_command(-2e4 - 1e-3 * i, 5.0, 5.0, False, 16500.0, br)
        f, s, q = brakes.braked_wheel_force(0.5 * t, 5.0, 2.6e5, 0.5198, ty, br)
        acc += f
    return acc


def _time(fn, *args) -> float:
    fn(1000, *args)  # compile / load from cache
    best = np.inf
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        fn(N_CALLS, *args)
        best = min(best, time.perf_counter() - t0)
    return best / N_CALLS * 1e9


def main() -> None:
    ty = tyre.load_tyre().to_array()
    ro = rolling.load_rolling().to_array()
    e = ets.load_ets()
    ap = apu.load_apu().to_array()
    en = engine.load_engine().to_array()
    br = brakes.load_brakes().to_array()
    rows = [
        ("tyre: 3 slip angles + 3 lateral forces", _time(_loop_tyre, ty)),
        ("rolling: resistance_force (3.9-3.11, 6.5)", _time(_loop_rolling, ro)),
        (
            "ets: ets_drive (2 motors + 2 converters)",
            _time(_loop_ets, e.motor_array(), e.converter_array()),
        ),
        ("thermal: thermal_rhs (one motor)", _time(_loop_thermal, e.thermal_array())),
        ("apu + engine: fuel and emissions", _time(_loop_apu_engine, ap, en)),
        ("brakes: brake_command (6.3.3)", _time(_loop_brake_command, br)),
        ("brakes: command + braked wheel (anti-skid)", _time(_loop_brakes, ty, br)),
    ]
    # one plant right-hand side: all kernels once, the thermal network twice (two motors), the
    # brake command but not the quasi-static anti-skid wheel (only needed when braking hard)
    total = sum(ns for _, ns in rows[:6]) + rows[3][1]
    print(f"onboard model kernels, {N_CALLS:,} calls, best of {REPEATS}")
    for name, ns in rows:
        print(f"  {name:46s} {ns:8.1f} ns/call")
    print(f"  {'one plant evaluation (models only)':46s} {total:8.1f} ns")
    for dt in (0.025, 0.01):
        steps = 600.0 / dt
        print(
            f"  10-min taxi at dt = {dt * 1e3:g} ms, RK4: {4 * steps * total * 1e-6:6.1f} ms in "
            f"the models (goal < 60 ms for everything)"
        )


if __name__ == "__main__":
    main()
