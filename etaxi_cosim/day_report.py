"""The day run's ``index.html``: the fleet report fed with the day's stored results.

Feeds :func:`etaxi_cosim.fleet.report.write_report` with the inventory, the balance maps and
break-even curves of every ETS-equipped type of the day, the motor temperature traces of the
hottest movements, ETS speed profiles against their SUMO traces, and the airport map with the
day's paths and mean holding delays.
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np

#: how many movements the temperature and speed figures show
N_TRACES = 6


def _temperature_traces(ets_results: dict) -> list:
    from .fleet.report import Trace

    hottest = sorted(
        ets_results.items(),
        key=lambda kv: -max(kv[1]["onboard"]["summary"].get("coil_temp_max_c") or [0.0]),
    )[:N_TRACES]
    out = []
    for key, rec in hottest:
        ser = rec["onboard"]["series"]
        if "coil_left_c" not in ser:
            continue
        coil = np.maximum(np.asarray(ser["coil_left_c"]), np.asarray(ser["coil_right_c"]))
        out.append(Trace(label=key, x=np.asarray(ser["t_s"]), y=coil))
    return out


def _speed_profiles(ets_results: dict, traces: dict) -> list:
    from .fleet.report import Trace

    keys = sorted(ets_results, key=lambda k: -traces[k].hold_delay_s if k in traces else 0.0)
    out = []
    for key in keys[:N_TRACES]:
        ser = ets_results[key]["onboard"]["series"]
        tr = traces.get(key)
        if tr is None or "vx_mps" not in ser:
            continue
        out.append(
            Trace(
                label=f"{key} (ETS simulated; SUMO dashed)",
                x=np.asarray(ser["t_s"]),
                y=np.abs(np.asarray(ser["vx_mps"])),
                x_ref=np.asarray(tr.t_s) - tr.start_s,
                y_ref=np.asarray(tr.v_mps),
            )
        )
    return out


def _airport_map(traces: dict):
    from .fleet.report import AirportMap

    lines = [np.c_[tr.path_x_m, tr.path_y_m] for tr in traces.values()]
    delays: dict[str, list[float]] = defaultdict(list)
    where: dict[str, tuple[float, float]] = {}
    for tr in traces.values():
        for h in tr.holding_points:
            delays[h.name].append(h.delay_s)
            if h.name not in where:
                x, y = tr.position_at(np.array([h.s_m]))
                where[h.name] = (float(x[0]), float(y[0]))
    names = sorted(delays)
    if not lines:
        return None
    return AirportMap(
        lines_xy_m=lines,
        hold_x_m=np.array([where[n][0] for n in names]),
        hold_y_m=np.array([where[n][1] for n in names]),
        hold_delay_s=np.array([float(np.mean(delays[n])) for n in names]),
        hold_names=names,
    )


def _causes_text(top: dict | None) -> str | None:
    """The five largest causes of waiting for reservations in one line."""
    return ", ".join(f"{k} {v:.0f}" for k, v in list((top or {}).items())[:5]) or None


def _rounds_text(history: list) -> str | None:
    """The feedback rounds in one line: ETS ground fuel, mean gate hold, residual."""

    def num(x) -> str:
        return "-" if x is None else f"{x:.0f}"

    parts = [
        f"round {h['round']}: {num(h['ets_ground_fuel_kg'])} / {num(h['gate_hold_mean_s'])} / "
        f"{num(h.get('residual_s'))}"
        for h in history
    ]
    return "; ".join(parts) or None


def write_day_report(root: Path, inventory, traces, ets_results, twin_results, summary) -> Path:
    """Write ``root/index.html``; returns its path."""
    from .fleet.economics import load_prices
    from .fleet.flight_penalty import load_fit
    from .fleet.inventory import to_frame
    from .fleet.report import ReportInputs, thesis_style_inputs, write_report

    df = to_frame(inventory)
    prices = load_prices()
    maps, break_even = [], None
    if len(df) and df["has_ets"].any():
        e = df[df["has_ets"]]
        # the type with most ETS movements draws the break-even curves
        for actype in e["aircraft_type"].value_counts().index:
            sub = df[df["aircraft_type"] == actype]
            if not (sub["has_ets"] & (sub["kind"] == "departure")).any():
                continue
            if not (sub["has_ets"] & (sub["kind"] == "arrival")).any():
                continue
            bmap, be = thesis_style_inputs(sub, fit=load_fit(actype), prices=prices)
            maps.append(bmap)
            break_even = break_even or be
    first = (summary.get("feedback_history") or [{}])[0]
    facts = {
        "airport": summary.get("airport"),
        "schedule": summary.get("schedule"),
        "movements simulated": summary.get("movements"),
        "ETS movements": summary.get("ets_movements"),
        "completed (ETS + twin, or conventional)": summary.get("completed"),
        "feedback rounds (traffic re-runs)": summary.get("feedback_rounds"),
        "feedback residual: largest release-time change [s]": summary.get("feedback_residual_s"),
        "per feedback round: ETS ground fuel [kg] / mean gate hold [s] / residual [s]": (
            _rounds_text(summary.get("feedback_history", []))
        ),
        "movements reused from an earlier run": summary.get("reused_movements"),
        "SUMO teleports / collisions": (
            f"{summary['traffic'].get('teleports')} / {summary['traffic'].get('collisions')}"
        ),
        "taxi time median / p95 [s]": (
            f"{summary['traffic'].get('taxi_time_median_s')} / "
            f"{summary['traffic'].get('taxi_time_p95_s')}"
        ),
        "mean holding delay [s]": summary["traffic"].get("hold_delay_mean_s"),
        "mean gate hold of the departures held [s]": summary["traffic"].get("gate_hold_mean_s"),
        "departures held by departure metering / their wait at the stands [s]": (
            f"{summary['traffic'].get('metered_departures')} / "
            f"{summary['traffic'].get('metering_wait_total_s')}"
        ),
        # the first round decides where the day waits; the feedback rounds keep its
        # off-block times as their plan and wait only beyond it
        "waiting for taxiway reservations in the first traffic round, largest causes [s]": (
            _causes_text(first.get("reservation_wait_top_s"))
        ),
        (
            "... in the last round, beyond the planned off-block times [s]"
            if summary.get("feedback_keep_plan")
            else "... in the last round [s]"
        ): _causes_text(summary["traffic"].get("reservation_wait_top_s")),
        "overheat events (method 1 of 7.3)": summary.get("overheat_events"),
    }
    inputs = ReportInputs(
        movements=df,
        title=f"Electric taxi day report: {summary.get('airport')}",
        basis=(
            "Ground values are simulated (SUMO traffic, optimal ETS profiles, onboard "
            "simulation); the flight-phase penalty of the ETS mass is attributed half to each "
            "end of the leg"
        ),
        balance_maps=maps,
        break_even=break_even,
        temperature_traces=_temperature_traces(ets_results),
        speed_profiles=_speed_profiles(ets_results, traces),
        airport_map=_airport_map(traces),
        run_facts=facts,
    )
    return write_report(inputs, root)
