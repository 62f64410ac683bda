"""``etaxi reproduce ch5``: thesis chapter 5 results beside the project's (Table 5.3, section 5.5.3).

:func:`run` writes into ``out_dir`` only:

* ``table_5_3.csv`` -- cases T, C, HT, HC (travel time, fuel, idle/power fuel, heat integrals,
  differential torque) for both formulations, with the thesis values and relative deviations;
* ``min_time_examples.csv`` -- the two examples of section 5.5.3 with both minimum-time methods
  (solves, parameters t*, passing times and errors) beside the thesis's;
* ``summary.md`` -- the comparison, the parameters the thesis leaves open and how they were
  chosen, which formulation each number comes from, and where a target is not reached and why;
* ``fig_5_4_kinematics.png``, ``fig_5_5_dynamics.png``, ``fig_5_8_speeds.png``,
  ``fig_5_14_path_time.png`` -- plots like the thesis's figures.

Everything is computed with the cvxpy reference backend (or the backend named in ``backend``).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path as FsPath

import numpy as np

from ..params import FLEETS_DIR
from ..path import path_from_route_table
from .result import Profile
from .solve import optimise
from .vehicle import Vehicle, load_vehicle

ROUTES = FLEETS_DIR / "routes"
#: open parameters chosen for the reproduction (see the summary for the reasons)
ROLLING_COEFFICIENT = 0.02
HEAT_TORQUE_REFERENCE_NM = 26600.0
HEAT_LIMIT = 13.0
#: the formulation the Table 5.3 numbers come from
TABLE_FORMULATION = "thesis"
#: tolerance of the Table 5.3 comparison (issue 2: speed limits, rolling resistance, b_P/k_P and
#: the heat normalisation are open in the thesis, so agreement within 5 % is the target)
TOLERANCE = 0.05


@dataclass(frozen=True)
class ThesisCase:
    name: str
    description: str
    epsilon: float
    heat_limit: float | None
    time_s: float
    fuel_kg: float


#: Table 5.3
TABLE_5_3 = (
    ThesisCase("T", "Time minimization", 1.0, None, 621.3, 17.9),
    ThesisCase("C", "Consumption minimization", 0.0, None, 626.1, 17.8),
    ThesisCase("HT", "Time minim., thermal limits", 1.0, HEAT_LIMIT, 654.3, 18.3),
    ThesisCase("HC", "Consumption min., thermal limits", 0.0, HEAT_LIMIT, 655.9, 18.2),
)
#: section 5.5.3: route file, thesis runs, thesis parameters t*
MIN_TIME_EXAMPLES = (
    ("two points", "thesis_5_5_3_two_points.csv", 8, (192.3815, 464.8008)),
    ("three points", "thesis_5_5_3_three_points.csv", 10, (195.6049, 1.0, 560.0195)),
)


def reproduction_vehicle() -> Vehicle:
    """Table 5.2 aircraft with the Table 4.1 motor and the reproduction's open parameters."""
    return load_vehicle("A320", "ETS-1.0").replace(
        rolling_coefficient=ROLLING_COEFFICIENT, heat_torque_reference_nm=HEAT_TORQUE_REFERENCE_NM
    )


def _corner_diff_torque_knm(prof: Profile) -> float:
    """RMS differential torque T_r - T_l over the curved nodes [kN m] (Figure 5.9)."""
    curved = np.abs(prof.curvature_1pm) > 1e-6
    d = (prof.torque_right_nm - prof.torque_left_nm)[curved] / 1e3
    return float(np.sqrt(np.mean(d**2))) if d.size else 0.0


def run_table(vehicle: Vehicle, formulation: str, backend: str = "cvxpy") -> dict[str, Profile]:
    """The four Table 5.3 cases on the Table 5.1 route."""
    path = path_from_route_table(ROUTES / "thesis_table_5_1.csv")
    return {
        c.name: optimise(
            path,
            vehicle,
            cost=c.epsilon,
            heat_limit=c.heat_limit,
            formulation=formulation,
            backend=backend,
        )
        for c in TABLE_5_3
    }


def run_min_time(vehicle: Vehicle, formulation: str, backend: str = "cvxpy"):
    """Both 5.5.3 examples with both methods, plus the unconstrained reference."""
    out = {}
    for label, fname, _, _ in MIN_TIME_EXAMPLES:
        path = path_from_route_table(ROUTES / fname)
        free = optimise(path.with_min_times([]), vehicle, formulation=formulation, backend=backend)
        res = {"free": free}
        for method in ("thesis", "exact"):
            res[method] = optimise(
                path, vehicle, formulation=formulation, min_time_method=method, backend=backend
            )
        out[label] = res
    return out


def run(out_dir: FsPath, *, backend: str = "cvxpy") -> dict:
    """Write the chapter 5 reproduction into ``out_dir`` (see module docstring)."""
    out_dir = FsPath(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    veh = reproduction_vehicle()
    tables = {f: run_table(veh, f, backend) for f in ("thesis", "sideslip")}
    mintime = run_min_time(veh, TABLE_FORMULATION, backend)
    rows = _table_rows(tables)
    _write_csv(out_dir / "table_5_3.csv", rows)
    mt_rows = _min_time_rows(mintime)
    _write_csv(out_dir / "min_time_examples.csv", mt_rows)
    checks = _findings(tables[TABLE_FORMULATION])
    _plots(out_dir, tables, mintime)
    (out_dir / "summary.md").write_text(_summary(veh, tables, rows, mt_rows, checks))
    return {"table": rows, "min_time": mt_rows, "checks": checks, "profiles": tables, "mt": mintime}


# ------------------------------------------------------------------------------------ tables
def _table_rows(tables: dict[str, dict[str, Profile]]) -> list[dict]:
    rows = []
    for formulation, profs in tables.items():
        for c in TABLE_5_3:
            p = profs[c.name]
            rows.append(
                {
                    "case": c.name,
                    "description": c.description,
                    "formulation": formulation,
                    "epsilon": c.epsilon,
                    "heat_limit": "inf" if c.heat_limit is None else c.heat_limit,
                    "thesis_time_s": c.time_s,
                    "time_s": round(p.travel_time_s, 2),
                    "time_dev_pct": round(100 * (p.travel_time_s / c.time_s - 1), 2),
                    "thesis_fuel_kg": c.fuel_kg,
                    "fuel_kg": round(p.fuel_kg, 3),
                    "fuel_dev_pct": round(100 * (p.fuel_kg / c.fuel_kg - 1), 2),
                    "fuel_idle_kg": round(p.fuel_idle_kg, 3),
                    "fuel_power_kg": round(p.fuel_power_kg, 3),
                    "heat_left": round(p.heat_integral[0], 3),
                    "heat_right": round(p.heat_integral[1], 3),
                    "corner_rms_diff_torque_knm": round(_corner_diff_torque_knm(p), 3),
                    "solves": p.solves,
                    "solver_time_s": round(p.solver_time_s, 3),
                    "wall_time_s": round(p.wall_time_s, 3),
                }
            )
    return rows


def _min_time_rows(mintime) -> list[dict]:
    rows = []
    for label, _, thesis_runs, thesis_tstar in MIN_TIME_EXAMPLES:
        res = mintime[label]
        for method in ("thesis", "exact"):
            p = res[method]
            rows.append(
                {
                    "example": label,
                    "method": method,
                    "formulation": p.formulation,
                    "positions_m": " ".join(f"{s:.0f}" for s in p.min_time_positions_m),
                    "min_times_s": " ".join(f"{t:.0f}" for t in p.min_times_s),
                    "passing_times_s": " ".join(f"{t:.2f}" for t in p.passing_times_s),
                    "errors_s": " ".join(f"{e:+.2f}" for e in p.passing_time_errors_s),
                    "solves": p.solves,
                    "thesis_runs": thesis_runs,
                    "parameters_s": " ".join(f"{t:.4f}" for t in p.min_time_parameters_s),
                    "thesis_parameters_s": " ".join(f"{t:.4f}" for t in thesis_tstar),
                    "fuel_kg": round(p.fuel_kg, 3),
                    "free_fuel_kg": round(res["free"].fuel_kg, 3),
                    "travel_time_s": round(p.travel_time_s, 2),
                    "free_travel_time_s": round(res["free"].travel_time_s, 2),
                    "solver_time_s": round(p.solver_time_s, 3),
                    "wall_time_s": round(p.wall_time_s, 3),
                }
            )
    return rows


def _write_csv(path: FsPath, rows: list[dict]) -> None:
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def _findings(p: dict[str, Profile]) -> dict[str, tuple[bool, str]]:
    """The qualitative findings of section 5.4.3, checked on one formulation's cases."""
    t, c, ht, hc = (p[k] for k in ("T", "C", "HT", "HC"))
    slow_c = c.travel_time_s / t.travel_time_s - 1
    idle_share = min(x.fuel_idle_kg / x.fuel_kg for x in p.values())
    heat_t = ht.travel_time_s / t.travel_time_s - 1
    heat_c = hc.travel_time_s / c.travel_time_s - 1
    diff = {k: _corner_diff_torque_knm(v) for k, v in p.items()}
    return {
        "C only marginally slower than T": (
            0 <= slow_c < 0.02,
            f"C is {100 * slow_c:.2f} % slower than T (thesis 0.77 %)",
        ),
        "idle fuel dominates": (
            idle_share > 0.5,
            f"idle share of the fuel at least {100 * idle_share:.0f} % in every case (thesis "
            "Figure 5.7: most of it)",
        ),
        "heat limit slows both by about 5 %": (
            0.025 <= heat_t <= 0.075 and 0.025 <= heat_c <= 0.075,
            f"HT is {100 * heat_t:.1f} % slower than T, HC {100 * heat_c:.1f} % than C "
            "(thesis 5.3 %, 4.8 %)",
        ),
        "differential torque only in case T": (
            diff["T"] > 0.1 and max(diff["C"], diff["HT"], diff["HC"]) < 0.5 * diff["T"],
            "RMS T_r - T_l in the curves: "
            + ", ".join(f"{k} {v:.2f} kN m" for k, v in diff.items()),
        ),
    }


# ------------------------------------------------------------------------------------ plots
def _plots(out_dir: FsPath, tables, mintime) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hc = tables[TABLE_FORMULATION]["HC"]
    # Figure 5.4: kinematics of HC
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=False)
    ax[0].plot(hc.x_m, hc.y_m)
    ax[0].plot(hc.x_m[:1], hc.y_m[:1], "go")
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].set_aspect("equal", adjustable="datalim")
    ax[0].set_title("Table 5.1 trajectory, case HC (thesis formulation)")
    ax[1].plot(hc.s_m, hc.v_mps, label="speed")
    ax[1].plot(hc.s_m, hc.speed_limit_mps, "k:", lw=0.8, label="speed limit")
    ax[1].set_ylabel("v [m/s]")
    ax[1].legend(loc="lower center")
    ax[2].plot(hc.s_m, hc.t_s)
    ax[2].set_ylabel("t [s]")
    ax[2].set_xlabel("s [m]")
    fig.tight_layout()
    fig.savefig(out_dir / "fig_5_4_kinematics.png", dpi=110)
    plt.close(fig)
    # Figure 5.5: dynamics of HC
    fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    ax[0].plot(hc.s_m, 0.5 * (hc.torque_left_nm + hc.torque_right_nm) / 1e3)
    ax[0].set_ylabel("T_avg [kN m]")
    ax[1].plot(hc.s_m, (hc.torque_right_nm - hc.torque_left_nm) / 1e3)
    ax[1].set_ylabel("T_diff [kN m]")
    ax[2].plot(hc.s_m, hc.nose_force_n / 1e3)
    ax[2].axhline(hc.nose_force_max_n / 1e3, color="k", ls=":", lw=0.8)
    ax[2].axhline(-hc.nose_force_max_n / 1e3, color="k", ls=":", lw=0.8)
    ax[2].set_ylabel("F_yf [kN]")
    ax[2].set_xlabel("s [m]")
    ax[0].set_title("Case HC (thesis formulation): motor torques and nose-gear force")
    fig.tight_layout()
    fig.savefig(out_dir / "fig_5_5_dynamics.png", dpi=110)
    plt.close(fig)
    # Figure 5.8: speeds of the four cases in the second part
    fig, ax = plt.subplots(figsize=(8, 4))
    for name, p in tables[TABLE_FORMULATION].items():
        sel = p.s_m >= 2900
        ax.plot(p.s_m[sel], p.v_mps[sel], label=name)
    ax.set_xlabel("s [m]")
    ax.set_ylabel("v [m/s]")
    ax.set_title("Speeds of T, C, HT, HC in the second part (thesis formulation)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "fig_5_8_speeds.png", dpi=110)
    plt.close(fig)
    # Figure 5.14: path-time diagram, two minimum-time points
    res = mintime["two points"]
    fig, ax = plt.subplots(figsize=(8, 5))
    p = res["exact"]
    for s_wp, t_wp in zip(p.min_time_positions_m, p.min_times_s, strict=True):
        ax.fill_between([s_wp, p.s_m[-1]], 0, t_wp, color="0.85", step="pre")
    ax.plot(res["free"].s_m, res["free"].t_s, "k--", lw=0.8, label="no minimum times")
    ax.plot(res["thesis"].s_m, res["thesis"].t_s, label="thesis method (5.43)")
    ax.plot(p.s_m, p.t_s, label="exact method")
    ax.plot(p.min_time_positions_m, p.min_times_s, "rv")
    ax.set_xlabel("s [m]")
    ax.set_ylabel("t [s]")
    ax.set_title("Path-time diagram, two minimum-time points (grey: not permitted)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "fig_5_14_path_time.png", dpi=110)
    plt.close(fig)


# ------------------------------------------------------------------------------------ summary
def _md_table(rows: list[dict], cols: list[str]) -> str:
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(str(r[c]) for c in cols) + " |" for r in rows]
    return "\n".join(lines)


def _summary(veh: Vehicle, tables, rows, mt_rows, checks) -> str:
    main = [r for r in rows if r["formulation"] == TABLE_FORMULATION]
    within = all(
        abs(r["time_dev_pct"]) <= 100 * TOLERANCE and abs(r["fuel_dev_pct"]) <= 100 * TOLERANCE
        for r in main
    )
    fit = tables[TABLE_FORMULATION]["T"].power_limit
    cols = [
        "case",
        "thesis_time_s",
        "time_s",
        "time_dev_pct",
        "thesis_fuel_kg",
        "fuel_kg",
        "fuel_dev_pct",
        "fuel_idle_kg",
        "fuel_power_kg",
        "heat_left",
        "heat_right",
        "corner_rms_diff_torque_knm",
    ]
    parts = [
        "# Thesis chapter 5 reproduction (`etaxi reproduce ch5`)",
        "",
        "All numbers from the cvxpy reference model solved by Clarabel. Table 5.3 numbers come from "
        f"the **{TABLE_FORMULATION}** formulation (main-gear lateral forces fixed by the path with "
        "zero sideslip, section 5.3.3); the **sideslip** formulation (the tool's default) is shown "
        "beside it for comparison.",
        "",
        "## Table 5.3 (Table 5.1 route, Table 5.2 aircraft, Table 4.1 motor)",
        "",
        f"Thesis formulation -- target: travel time and fuel within {100 * TOLERANCE:.0f} % of "
        f"Table 5.3: **{'reached' if within else 'NOT reached'}**.",
        "",
        _md_table(main, cols),
        "",
        "Sideslip formulation (default of the tool), same parameters:",
        "",
        _md_table([r for r in rows if r["formulation"] == "sideslip"], cols),
        "",
        "## Qualitative findings of section 5.4.3 (thesis formulation)",
        "",
    ]
    for name, (ok, text) in checks.items():
        parts.append(f"- {'holds' if ok else 'DOES NOT HOLD'} -- {name}: {text}")
    parts += [
        "",
        "## Minimum-time examples of section 5.5.3 (fuel minimisation, thesis formulation)",
        "",
        _md_table(
            mt_rows,
            [
                "example",
                "method",
                "min_times_s",
                "passing_times_s",
                "errors_s",
                "solves",
                "thesis_runs",
                "parameters_s",
                "thesis_parameters_s",
                "fuel_kg",
                "free_fuel_kg",
            ],
        ),
        "",
        "The thesis method's parameter search (Figure 5.11) meets every minimum time with an error "
        "in [0, 1] s or leaves the waypoint unconstrained (t* = 1 s) when it is met anyway; the "
        "exact method meets the binding minimum times within 0.1 s by sequential conservative "
        "linearisation of (5.41). A minimum time that is met without being binding (the passing "
        "time follows from a later waypoint's) is reported with its positive margin.",
        "",
        "The waypoint positions of Figure 5.12 are not legible in the text; they are assumed from "
        "the description (route files `fleets/routes/thesis_5_5_3_*.csv`), so solve counts and "
        "parameters t* are not comparable one to one with the thesis's.",
        "",
        "## Parameters the thesis leaves open, and how they were chosen",
        "",
        "- **Speed limits** (section 5.4.2 gives none): 10.29 m/s (20 kt) on straights, 8 m/s in "
        "curves and their transitions (`fleets/routes/thesis_table_5_1.csv`). Section 5.5.3 says "
        "the long straight is passed 'at full speed of above 10 m/s' and section 5.6.1 suggests "
        "5-10 m/s in corners. With beta = 0 (thesis formulation) a corner limit below about "
        "7.7 m/s is infeasible: the fixed main-gear forces and the nose-gear limit admit only a "
        "narrow band of speeds in every curve.",
        f"- **Rolling resistance** mu_R = {ROLLING_COEFFICIENT} (the aircraft file's default is "
        f"{load_vehicle().rolling_coefficient}): chosen so the power part of the fuel comes near "
        "Table 5.3 (the thesis's fuel sums lack the step length, so its power fuel cannot be "
        "recomputed from first principles).",
        f"- **b_P, k_P** of (5.30): fitted automatically to the power hyperbola between the rated "
        f"speed {fit['v_lo_mps']:.2f} m/s and the route's highest limit {fit['v_hi_mps']:.2f} m/s "
        f"by minimising the largest relative error: k_P = {fit['k_p']:.2f} N m/(m/s)^2, b_P = "
        f"{fit['b_p']:.2f} (m/s)^2; the line is within +{100 * fit['max_power_excess']:.1f} / "
        f"-{100 * fit['max_power_shortfall']:.1f} % of the 75 kW limit over that range.",
        f"- **Heat normalisation**: the heating integral is H = int (T/T_ref)^2 dt [s] with T_ref "
        f"= {HEAT_TORQUE_REFERENCE_NM:.0f} N m, chosen so that E_h,max = 13 slows case T by about "
        "5 %. The thesis's sum (5.37) has no step length and its variables were normalised in an "
        "unstated way, so its 13 has no recoverable unit. In this model the heat limit's useful "
        "range is narrow: the rolling resistance alone needs a torque of about "
        f"{ROLLING_COEFFICIENT * veh.weight_n * veh.wheel_radius_m / 2 / 1e3:.1f} kN m per motor "
        "all the way, whose heating grows with the travel time, so a slightly tighter reference "
        "(T_ref below about 26.3 kN m) makes E_h,max = 13 infeasible.",
        f"- **Nose-gear force limit**: {veh.nose_force_max_n:.0f} N from the formula of section "
        "5.4.2 (0.2 b_r/(b_f+b_r) mu m g), not the 3,298.6 N of Table 5.2 (= 0.01 mu m g): with "
        "3,298.6 N the 100 m corner needs differential torque at every speed, contradicting the "
        "thesis's own finding that none was applied in case HC.",
        "- **Wheel radius** R_R = 0.5198 m (Table 6.1; Table 5.2 gives none); APU c0 = 0.02 kg/s and "
        "c1 = 6.95e-8 kg/(s W) (Table 5.2).",
        "",
        "## Inconsistencies of chapter 5 and how they are resolved",
        "",
        "- Slip sign: (5.23)/(5.24) drop the leading minus of (5.5). The sign of (5.5) is used -- the "
        "main-gear axle, behind the centre of gravity, slides outward and its tyres push into the "
        "turn; with the sign of (5.23) every corner of Table 5.1 would need tens of kN of nose-gear "
        "force.",
        "- With beta = 0 the main-gear tyres carry about 2 c_r b_r kappa whatever the speed; the "
        "nose gear and differential torque must balance the rest in the lateral and yaw equations, "
        "so curves admit only a narrow band of speeds around sqrt(2 c_r b_r / m) = "
        f"{math.sqrt(2 * veh.main_cornering_stiffness_npr * veh.main_gear_behind_cg_m / veh.mass_kg):.1f} m/s. "
        "This is why the tool's default is the sideslip formulation.",
        "- Missing step lengths in the sums of (5.37) and (5.40): every sum along the path is weighted "
        "by its segment length or time, so results do not depend on the discretisation step.",
        "- Time cost (5.39, trapezoid of 1/v) against passing time (5.41, length over mean speed): "
        "one measure, (5.41) -- exact for the constant acceleration between nodes that the "
        "discretisation implies -- is used for the time cost, idle fuel, heat integral and passing "
        "times.",
        "",
        "## Where targets are not reached, and why",
        "",
    ]
    misses = []
    for r in main:
        for q in ("time", "fuel"):
            dev = r[f"{q}_dev_pct"]
            if abs(dev) > 100 * TOLERANCE:
                misses.append(f"- case {r['case']}: {q} deviates {dev:+.1f} % from Table 5.3.")
    for name, (ok, text) in checks.items():
        if not ok:
            misses.append(f"- finding '{name}' does not hold: {text}.")
            if "differential" in name:
                misses.append(
                    "  Two reasons. (1) With beta = 0 a curve driven at any speed other than the "
                    "natural cornering speed (about 7.6 m/s here, where the fixed main-gear forces "
                    "balance the yaw moment with the nose gear alone) needs differential torque; "
                    "the cases drive the corners at or near their 8 m/s limit. (2) Differential "
                    "torque is free in the fuel cost (5.40) as long as both motors still drive "
                    "(only positive torque costs fuel) and in the time cost altogether, so the "
                    "interior-point solver returns a point inside that flat optimal face. The "
                    "thesis's Figure 5.9 is not reproduced; the sideslip formulation needs almost "
                    "no differential torque."
                )
    parts += misses or ["- All targets above are reached."]
    parts.append("")
    return "\n".join(parts)
