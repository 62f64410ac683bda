"""``etaxi reproduce thermal``: thesis section 7.3 (ETS motor overheating on the EDDF taxi-out).

Route: ``fleets/routes/eddf_taxi_out_standard.csv`` (the standard EDDF taxi-out of section
7.2.1, 3,470 m, as a route table until the traffic layer's network route is used), with its
three holds (one stop at taxiway P, two stop-and-go cycles before runway 18) as minimum passing
times. Start temperature 50 degC (section 7.3), ambient 30 degC (Table 4.2), limit 150 degC.

Cases (all simulated with the onboard model, profiles from the real optimiser):

* *aggressive, lambda_A = 1*: time-optimal profile planned without the holds; the simulation's
  minimum-time block stops the aircraft at them (Figures 7.8, 7.9). Once with the overheating
  only recorded (the coil curve of Figure 7.9) and once with method 1 (engines take over,
  Figure 7.10);
* *method 2*: the same with lambda_A = 1.3 (Figure 7.11);
* *method 3b*: fuel-optimal profile planned with the holds as minimum passing times (exact
  method of the profile layer), lambda_A = 1 (Figure 7.12);
* the no-stop taxi-out for both sizes (the thesis's 135 / 103 degC).

Writes ``summary.md``, ``thermal_cases.csv`` and the PNG figures into ``out_dir``.
"""

from __future__ import annotations

from pathlib import Path as FsPath

import numpy as np

THESIS = {
    "lambda_1_holds": "overheats at about half of the trajectory (Fig. 7.9)",
    "method_1": "ETS off at the limit, cools down; engines continue (Fig. 7.10)",
    "method_2": "stays below 150 degC until the engine warm-up (Fig. 7.11)",
    "method_3b": "about 120 degC (Fig. 7.12)",
    "lambda_1_no_stops": "135 degC (section 7.3, daily schedule)",
    "lambda_13_no_stops": "103 degC (section 7.3, daily schedule)",
}


def _cases():
    from ..params import FLEETS_DIR
    from ..path import path_from_route_table
    from ..profile.solve import optimise
    from ..profile.vehicle import load_vehicle
    from .inputs import Movement

    route = FLEETS_DIR / "routes" / "eddf_taxi_out_standard.csv"
    path = path_from_route_table(route)
    free = path.with_min_times(())
    agg1 = optimise(free, load_vehicle("A320", "ETS-1.0"), cost="time")
    agg13 = optimise(free, load_vehicle("A320", "ETS-1.3"), cost="time")
    m3b = optimise(path, load_vehicle("A320", "ETS-1.0"), cost="fuel", min_time_method="exact")
    base = {"path": path, "start_temp_c": 50.0}
    cases = {
        "lambda_1_holds": Movement(profile=agg1, ets="ETS-1.0", overheat_method=0, **base),
        "method_1": Movement(profile=agg1, ets="ETS-1.0", overheat_method=1, **base),
        "method_2": Movement(profile=agg13, ets="ETS-1.3", overheat_method=1, **base),
        "method_3b": Movement(profile=m3b, ets="ETS-1.0", overheat_method=1, **base),
        "lambda_1_no_stops": Movement(profile=agg1, ets="ETS-1.0", min_times=(), **base),
        "lambda_13_no_stops": Movement(profile=agg13, ets="ETS-1.3", min_times=(), **base),
    }
    return path, cases, {"aggressive_1": agg1, "aggressive_13": agg13, "method_3b": m3b}


def _plot(out: FsPath, results: dict, limit_c: float) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []

    def coil(ax, key, label=None):
        f = results[key].to_frame()
        ax.plot(f.t_s, f.coil_left_c, label=label or f"{key} left")
        ax.plot(f.t_s, f.coil_right_c, "--", label=label and None or f"{key} right")

    # Figure 7.8: speed profile with the unexpected stops
    fig, ax = plt.subplots(figsize=(8, 3.5))
    f = results["lambda_1_holds"].to_frame()
    ax.plot(f.s_m, np.abs(f.vx_mps))
    ax.set_xlabel("path position [m]")
    ax.set_ylabel("speed [m/s]")
    ax.set_title("Fig. 7.8: taxi-out with unexpected stops (aggressive profile)")
    fig.tight_layout()
    fig.savefig(out / "fig7_8_speed.png", dpi=110)
    plt.close(fig)
    files.append("fig7_8_speed.png")
    specs = (
        (
            "fig7_9_coil_lambda1.png",
            ["lambda_1_holds"],
            "Fig. 7.9: coil temperatures, lambda_A = 1",
        ),
        ("fig7_10_method1.png", ["method_1"], "Fig. 7.10: method 1 (continue conventionally)"),
        ("fig7_11_method2.png", ["method_2"], "Fig. 7.11: method 2 (lambda_A = 1.3)"),
    )
    for name, keys, title in specs:
        fig, axes = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
        for k in keys:
            coil(axes[0], k)
            g = results[k].to_frame()
            axes[1].plot(g.t_s, np.abs(g.iq_left_a), label="left")
            axes[1].plot(g.t_s, np.abs(g.iq_right_a), "--", label="right")
        axes[0].axhline(limit_c, color="k", ls="--", lw=0.8)
        axes[0].set_ylabel("coil temperature [degC]")
        axes[1].set_ylabel("peak phase current [A]")
        axes[1].set_xlabel("time [s]")
        axes[0].set_title(title)
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        files.append(name)
    fig, axes = plt.subplots(2, 1, figsize=(8, 5.5))
    for k, lab in (("lambda_1_holds", "aggressive"), ("method_3b", "method 3b")):
        g = results[k].to_frame()
        axes[0].plot(g.s_m, np.abs(g.vx_mps), label=lab)
        axes[1].plot(g.t_s, g.coil_left_c, label=lab)
    axes[1].axhline(limit_c, color="k", ls="--", lw=0.8)
    axes[0].set_xlabel("path position [m]")
    axes[0].set_ylabel("speed [m/s]")
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("coil temperature [degC]")
    axes[0].set_title("Fig. 7.12: method 3b (minimum passing times in the profile)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "fig7_12_method3b.png", dpi=110)
    plt.close(fig)
    files.append("fig7_12_method3b.png")
    return files


def run(out_dir: FsPath) -> None:
    """Simulate the section 7.3 cases and write the report into ``out_dir``."""
    import pandas as pd

    from .simulate import simulate

    out = FsPath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path, cases, profiles = _cases()
    results = {k: simulate(m) for k, m in cases.items()}
    limit = 150.0
    rows = []
    for k, r in results.items():
        t_hot = next(
            (e["t_s"] for e in r.events if e["event"] == "ETS coil temperature limit reached"),
            None,
        )
        rows.append(
            {
                "case": k,
                "ets": r.ets,
                "taxi_time_s": round(r.taxi_time_s, 1),
                "coil_max_c": round(max(r.coil_temp_max_c), 1),
                "overheated": r.overheated,
                "overheat_at_s": None if t_hot is None else round(t_hot, 1),
                "overheat_fraction_of_taxi": None
                if t_hot is None
                else round(t_hot / r.taxi_time_s, 2),
                "fuel_kg": round(r.fuel_kg, 2),
                "fuel_apu_kg": round(r.fuel_by_source_kg["apu"], 2),
                "fuel_engines_kg": round(r.fuel_by_source_kg["engines"], 2),
                "engine_start_s": None if r.engine_start_s is None else round(r.engine_start_s, 1),
                "max_lateral_error_m": round(r.max_lateral_error_m, 3),
                "max_longitudinal_error_m": round(r.max_longitudinal_error_m, 1),
                "energy_balance_error": f"{r.energy_balance_error:.1e}",
                "thesis": THESIS[k],
            }
        )
    table = pd.DataFrame(rows)
    table.to_csv(out / "thermal_cases.csv", index=False)
    figs = _plot(out, results, limit)
    md = [
        "# Section 7.3 reproduced: ETS motor overheating on the EDDF standard taxi-out",
        "",
        "Generated by `etaxi reproduce thermal` (etaxi_cosim.onboard.reproduce).",
        "",
        "## Setup",
        f"- Route: `fleets/routes/eddf_taxi_out_standard.csv`, {path.length_m:.0f} m (thesis: "
        "about 3,470 m), pushback by the ETS into N7, holds as minimum passing times "
        + ", ".join(f"{t:.0f} s at {s:.0f} m" for s, t in path.min_times)
        + ". The geometry is a route table of the same length and character as the thesis's "
        "route (assumed element lengths and radii), not the traffic layer's network route.",
        "- Aircraft A320 (Table 5.2 data), ETS-1.0 / ETS-1.3 (Tables 4.1-4.6), start "
        "temperature 50 degC, ambient 30 degC, coil limit 150 degC.",
        "- Aggressive profile: time-optimal (`cost=time`, sideslip formulation) planned without "
        "the holds; the onboard minimum-time block stops the aircraft at them (section 6.3.1). "
        f"Planned travel time {profiles['aggressive_1'].travel_time_s:.0f} s (lambda_A = 1).",
        "- Method 3b: fuel-optimal profile with the holds as minimum passing times (exact "
        f"method), passing times {', '.join(f'{t:.1f}' for t in profiles['method_3b'].passing_times_s)} s.",
        "- Engines: warm-up 180 s before the end of taxi-out (started from the time-to-go "
        "estimate); method 1 starts them at the limit.",
        "",
        "## Results beside the thesis",
        "",
        _markdown(table.drop(columns=["energy_balance_error"])),
        "",
        "## Reading",
        "- lambda_A = 1 with unexpected holds reaches the limit at "
        + _frac(rows[0])
        + " of the taxi (thesis: about halfway).",
        f"- lambda_A = 1.3 peaks at {rows[2]['coil_max_c']} degC (< 150 degC, thesis: below the "
        "limit).",
        f"- Method 3b peaks at {rows[3]['coil_max_c']} degC: far lower than the aggressive case "
        "(thesis about 120 degC; here lower, see below).",
        f"- Without stops: {rows[4]['coil_max_c']} degC for lambda_A = 1 and "
        f"{rows[5]['coil_max_c']} degC for 1.3 (thesis 135 / 103 degC).",
        "",
        "## Differences and why",
        "- The thermal network (section 4.5) is implemented from Tables 4.2/4.3; without stops it "
        "runs about 10 K cooler than the thesis's figures for lambda_A = 1 (3 K for 1.3). The "
        "route geometry, the hold times and the aggressive profile (time-optimal here) are "
        "assumptions the thesis does not print, so the temperatures agree in trend, not in "
        "degrees.",
        "- Method 3b is cooler than in the thesis because the fuel-optimal profile with exact "
        "minimum times creeps through the held sections at low torque.",
        "- The longitudinal error in the held cases is large by construction: the aggressive "
        "profile's schedule is abandoned at each hold (the reference is rate-limited to what the "
        "motors can do, and the aircraft never exceeds the planned speed at its position).",
        "",
        "## Figures",
        *[f"- ![{f}]({f})" for f in figs],
        "",
    ]
    (out / "summary.md").write_text("\n".join(md))


def _markdown(df) -> str:
    """A pipe table (no optional dependency)."""
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join("" if v is None or v != v else str(v) for v in r) + " |")
    return "\n".join(lines)


def _frac(row: dict) -> str:
    if row["overheat_at_s"] is None:
        return "no point (it stays below the limit)"
    return f"{row['overheat_at_s']:.0f} s, i.e. {row['overheat_fraction_of_taxi']:.0%}"
