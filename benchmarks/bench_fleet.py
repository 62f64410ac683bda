"""Fleet layer timings: penalty evaluation, cost items, inventory totals, report, one refit.

Prints wall times for a synthetic day of 1,400 movements (half with ETS). The machine is shared:
run it twice and take the lower figure when other jobs are running.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from etaxi_cosim.fleet import economics as ec  # noqa: E402
from etaxi_cosim.fleet import flight_penalty as fp  # noqa: E402
from etaxi_cosim.fleet import inventory as inv  # noqa: E402
from etaxi_cosim.fleet import report as rp  # noqa: E402


def timed(label: str, fn, repeat: int = 1):
    best = float("inf")
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    print(f"{label:<55s} {best * 1e3:10.2f} ms")
    return out


def main() -> None:
    from test_inventory import synthetic_day

    fit = fp.load_fit("A320")
    prices = ec.load_prices()
    n = 1400
    rng = np.random.default_rng(0)
    fl = rng.uniform(300, 2500, n)
    m = fp.ets_mass_kg(rng.choice([0.8, 1.0, 1.3], n))
    timed(f"penalty_kg, {n} legs (vectorised)", lambda: fit.penalty_kg(fl, m), repeat=20)
    timed(
        f"break_even_flight_length_nm, {n} sizes",
        lambda: fit.break_even_flight_length_nm(rng.uniform(50, 250, n), m),
        repeat=5,
    )
    timed(
        "direct OpenAP mission, 1 length x 4 masses (fixed point)",
        lambda: fp.mission_block_fuel_kg("A320", 1000.0, np.array([0, 600, 1200, 1800.0])),
        repeat=3,
    )
    day = timed(f"synthetic day {n} movements + with_costs", lambda: synthetic_day(n))
    df = timed("to_frame", lambda: inv.to_frame(day))
    timed("per_aircraft + per_day", lambda: (inv.per_aircraft(df), inv.per_day(df)), repeat=3)
    with tempfile.TemporaryDirectory() as tmp:
        timed("write_inventory (CSV + Parquet, 3 tables)", lambda: inv.write_inventory(day, tmp))
        bmap, be = timed(
            "balance map + break-even curves",
            lambda: rp.thesis_style_inputs(df, fit=fit, prices=prices),
        )
        timed(
            "write_report (index.html, 4 figures)",
            lambda: rp.write_report(
                rp.ReportInputs(movements=df, balance_maps=[bmap], break_even=be), tmp
            ),
        )
    timed("fit_penalty A320 (12 x 6 OpenAP missions, not stored)", lambda: fp.fit_penalty("A320"))


if __name__ == "__main__":
    main()
