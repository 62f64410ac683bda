"""Self-contained HTML report of an airport day for an airline or airport analyst (``index.html``).

The report works offline: every figure is a PNG rendered by matplotlib (Agg backend) and inlined
as a base64 ``data:`` URI, the style sheet is inline, and nothing refers to the network. Every
number states its unit and its basis (what it sums, against what it is a difference).

Inputs are plain arrays and DataFrames so that any stage can feed it:

- ``movements``: the per-movement inventory (:func:`etaxi_cosim.fleet.inventory.to_frame`);
- :class:`BalanceMap`: block-fuel balance over lambda_A and flight length (Figures 7.5/7.6);
- :class:`BreakEven`: break-even flight length over lambda_A, energetic and economic (7.19);
- :class:`Trace`: motor coil temperature traces (hottest movements) and speed profiles with their
  SUMO traces;
- :class:`AirportMap`: taxiway polylines and holding points with their mean delays.

Figures that have no input are left out, with a line saying so.
"""

from __future__ import annotations

import base64
import html
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .economics import CostItems, item_labels

#: coil temperature limit drawn in the temperature figure (thesis section 7.3) [degC]
COIL_LIMIT_C = 150.0


@dataclass(frozen=True)
class BalanceMap:
    """Block-fuel balance ETS minus conventional [kg] on a (lambda_A, flight length) grid."""

    lambda_a: np.ndarray
    flight_length_nm: np.ndarray
    balance_kg: np.ndarray  # shape (len(lambda_a), len(flight_length_nm))
    label: str = ""


@dataclass(frozen=True)
class BreakEven:
    """Break-even flight length per ETS size [NM] (nan: none; inf: beyond the plotted range)."""

    lambda_a: np.ndarray
    energetic_nm: np.ndarray
    economic_nm: np.ndarray | None = None
    economic_payload_reduction_nm: np.ndarray | None = None
    label: str = ""
    fit_max_nm: float = math.inf  # upper flight length of the penalty fit; beyond: extrapolated
    search_max_nm: float = math.inf  # upper end of the break-even search


@dataclass(frozen=True)
class Trace:
    """One labelled curve: ``y`` over ``x``, optionally with a reference curve (SUMO trace)."""

    label: str
    x: np.ndarray
    y: np.ndarray
    x_ref: np.ndarray | None = None
    y_ref: np.ndarray | None = None


@dataclass(frozen=True)
class AirportMap:
    """Taxiway polylines [m] and holding points with mean holding delay [s]."""

    lines_xy_m: Sequence[np.ndarray]  # each (n, 2)
    hold_x_m: np.ndarray
    hold_y_m: np.ndarray
    hold_delay_s: np.ndarray
    hold_names: Sequence[str] = ()


@dataclass(frozen=True)
class ReportInputs:
    """Everything the report shows; only ``movements`` is required."""

    movements: pd.DataFrame
    title: str = "Electric taxi day report"
    basis: str = ""
    balance_maps: Sequence[BalanceMap] = ()
    break_even: BreakEven | None = None
    temperature_traces: Sequence[Trace] = ()
    speed_profiles: Sequence[Trace] = ()
    airport_map: AirportMap | None = None
    run_facts: dict = field(default_factory=dict)
    trace_x_label: str = "time since off-block [s]"  # x axis of temperature and speed traces


# --------------------------------------------------------------------------------------------
# figures
# --------------------------------------------------------------------------------------------
def _plt():
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _png(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    _plt().close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def fig_day_totals(df: pd.DataFrame) -> str:
    """Bar chart: ground fuel and emissions of the ETS movements vs their twins [kg]."""
    plt = _plt()
    e = df[df["has_ets"]]
    qty = [("fuel", "fuel_kg"), ("CO2/10", "co2_kg"), ("CO", "co_kg"), ("HC", "hc_kg")]
    qty.append(("NOx", "nox_kg"))
    conv = [float(e[f"conv_{c}"].sum()) for _, c in qty]
    ets = [float(e[f"ets_{c}"].sum()) for _, c in qty]
    conv[1] /= 10
    ets[1] /= 10
    x = np.arange(len(qty))
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.bar(x - 0.2, conv, 0.4, label="conventional twin", color="#888")
    ax.bar(x + 0.2, ets, 0.4, label="ETS", color="#2a7")
    ax.set_xticks(x, [q for q, _ in qty])
    ax.set_ylabel("kg per day (ETS movements)")
    ax.set_title("Ground fuel and emissions: ETS movements vs conventional twins")
    ax.legend()
    return _png(fig)


def fig_cost_breakdown(df: pd.DataFrame) -> str:
    """Cost items summed over the day, both cases (like Figure 7.17) [US$]."""
    plt = _plt()
    labels = item_labels()
    items = list(CostItems.ITEMS) + ["balance_usd"]
    a = [float(df[f"cost_{k}"].sum()) for k in items]
    b = [float(df[f"costpr_{k}"].sum()) for k in items]
    y = np.arange(len(items))
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.barh(y - 0.2, a, 0.4, label="no payload reduction", color="#27a")
    ax.barh(y + 0.2, b, 0.4, label="full payload reduction", color="#c63")
    ax.axvline(0, color="k", lw=0.8)
    ax.set_yticks(y, [labels[k] for k in items])
    ax.invert_yaxis()
    ax.set_xlabel("US$ per day, ETS minus conventional twin (negative = saving)")
    ax.set_title("Operating-cost breakdown")
    ax.legend(loc="best", fontsize=8)
    return _png(fig)


def fig_balance_map(m: BalanceMap) -> str:
    """Contour map of the block-fuel balance over lambda_A and flight length (Fig. 7.5/7.6)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    z = np.asarray(m.balance_kg, dtype=float)
    lim = float(np.nanmax(np.abs(z))) or 1.0
    cs = ax.contourf(
        m.lambda_a, m.flight_length_nm, z.T, levels=21, cmap="RdBu_r", vmin=-lim, vmax=lim
    )
    ax.contour(m.lambda_a, m.flight_length_nm, z.T, levels=[0.0], colors="k", linewidths=1.5)
    fig.colorbar(cs, ax=ax, label="block fuel ETS - conventional [kg per mission]")
    ax.set_xlabel("ETS size lambda_A [-]")
    ax.set_ylabel("flight length [NM]")
    ax.set_title(f"Fuel balance map {m.label}".strip())
    return _png(fig)


def fig_break_even(b: BreakEven) -> str:
    """Break-even flight length over lambda_A: energetic and economic (Figure 7.19)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 3.8))

    def plot(y, style, label):
        if y is None:
            return
        y = np.asarray(y, dtype=float)
        ax.plot(b.lambda_a, np.where(np.isfinite(y), y, np.nan), style, label=label)

    plot(b.energetic_nm, "o-", "energetic (block fuel)")
    plot(b.economic_nm, "s-", "economic, no payload reduction")
    plot(b.economic_payload_reduction_nm, "^-", "economic, full payload reduction")
    ax.set_xlabel("ETS size lambda_A [-]")
    ax.set_ylabel("break-even flight length [NM]")
    ax.set_title(f"Break-even flight length {b.label}".strip())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _png(fig)


def fig_traces(traces: Sequence[Trace], xlabel: str, ylabel: str, title: str, limit=None) -> str:
    """Curves of several movements; reference curves dashed in the same colour."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for i, t in enumerate(traces):
        color = f"C{i % 10}"
        ax.plot(t.x, t.y, color=color, label=t.label)
        if t.x_ref is not None and t.y_ref is not None:
            ax.plot(t.x_ref, t.y_ref, "--", color=color, lw=1, label=f"{t.label} (SUMO)")
    if limit is not None:
        ax.axhline(limit, color="r", ls=":", label=f"limit {limit:g}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return _png(fig)


def fig_airport_map(m: AirportMap) -> str:
    """Taxiways and holding points coloured by mean holding delay [s]."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 6))
    for line in m.lines_xy_m:
        line = np.asarray(line, dtype=float)
        ax.plot(line[:, 0], line[:, 1], color="#bbb", lw=0.8)
    sc = ax.scatter(
        m.hold_x_m,
        m.hold_y_m,
        c=m.hold_delay_s,
        s=30 + 2 * np.sqrt(np.maximum(np.asarray(m.hold_delay_s, float), 0)),
        cmap="magma_r",
        edgecolors="k",
        zorder=3,
    )
    for x, y, name in zip(m.hold_x_m, m.hold_y_m, m.hold_names, strict=False):
        ax.annotate(name, (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
    fig.colorbar(sc, ax=ax, label="mean holding delay [s per movement]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("Airport map: holding points and their delays")
    return _png(fig)


# --------------------------------------------------------------------------------------------
# tables and page
# --------------------------------------------------------------------------------------------
def _fmt(v, digits: int = 1) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "&ndash;"
    if isinstance(v, int | np.integer):
        return f"{int(v):,}"
    return f"{float(v):,.{digits}f}"


def _table(header: Sequence[str], rows: Sequence[Sequence], cls: str = "") -> str:
    h = "".join(f"<th>{html.escape(str(c))}</th>" for c in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows
    )  # cells are pre-formatted/escaped
    return f'<table class="{cls}"><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>'


def day_totals_rows(df: pd.DataFrame) -> list[list[str]]:
    """Rows (quantity, ETS, twin, difference, unit, basis) of the day totals table."""
    e = df[df["has_ets"]]
    n = len(e)
    basis = f"sum over {n} ETS movements and their conventional twins"
    rows = []
    for label, col, unit in (
        ("Ground fuel", "fuel_kg", "kg"),
        ("  of which main engines", "fuel_engine_kg", "kg"),
        ("  of which APU", "fuel_apu_kg", "kg"),
        ("CO2", "co2_kg", "kg"),
        ("CO", "co_kg", "kg"),
        ("HC", "hc_kg", "kg"),
        ("NOx", "nox_kg", "kg"),
        ("Taxi time", "taxi_time_s", "h"),
        ("Holding delay", "holding_delay_s", "h"),
    ):
        k = 1 / 3600 if unit == "h" else 1.0
        a = float(e[f"ets_{col}"].sum()) * k
        c = float(e[f"conv_{col}"].sum()) * k
        rows.append([html.escape(label), _fmt(a), _fmt(c), _fmt(a - c), unit, basis])
    pen = float(e["flight_penalty_fuel_kg"].sum())
    rows.append(
        [
            "Flight-phase fuel penalty",
            _fmt(pen),
            "0.0",
            _fmt(pen),
            "kg",
            "ETS mass carried in flight (eqs. 7.1-7.2), share of each leg attributed to the movement",
        ]
    )
    bal = float(e["block_fuel_balance_kg"].sum())
    rows.append(
        ["Block-fuel balance", "", "", _fmt(bal), "kg", "ground difference + flight penalty"]
    )
    return rows


def cost_rows(df: pd.DataFrame) -> list[list[str]]:
    """Rows (item, case A, case B, unit, basis) of the cost table."""
    n = int(df["has_ets"].sum())
    labels = item_labels()
    rows = []
    for k in list(CostItems.ITEMS) + ["balance_usd"]:
        rows.append(
            [
                html.escape(labels[k]),
                _fmt(float(df[f"cost_{k}"].sum())),
                _fmt(float(df[f"costpr_{k}"].sum())),
                "US$",
                f"sum over {n} ETS movements, ETS minus twin",
            ]
        )
    return rows


_CSS = """
body{font-family:system-ui,Arial,sans-serif;margin:24px auto;max-width:1000px;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:4px;margin-top:2em}
table{border-collapse:collapse;margin:8px 0;font-size:0.9em}
td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
td:first-child,th:first-child{text-align:left}td:last-child{text-align:left;color:#555}
img.fig{max-width:100%;display:block;margin:8px 0}.note{color:#555;font-size:0.9em}
"""


def render_html(inputs: ReportInputs) -> str:
    """The report page as one self-contained HTML string."""
    df = inputs.movements
    parts: list[str] = []
    figures = 0

    def fig(b64: str, alt: str) -> None:
        nonlocal figures
        figures += 1
        parts.append(
            f'<img class="fig" id="fig{figures}" alt="{html.escape(alt)}" '
            f'src="data:image/png;base64,{b64}">'
        )

    n = len(df)
    n_ets = int(df["has_ets"].sum()) if n else 0
    parts.append(f"<h1>{html.escape(inputs.title)}</h1>")
    basis = inputs.basis or "simulated day"
    parts.append(
        f'<p class="note">Basis: {html.escape(basis)}. {n:,} movements, {n_ets:,} with ETS. '
        "Every ETS movement is compared with its conventional twin on the same path and "
        "schedule slot; differences are ETS minus twin, negative = the ETS saves.</p>"
    )
    if inputs.run_facts:
        rows = [[html.escape(str(k)), html.escape(str(v))] for k, v in inputs.run_facts.items()]
        parts.append(_table(["run", "value"], rows))

    parts.append("<h2>Day totals: ETS vs conventional</h2>")
    if n_ets:
        parts.append(
            _table(
                ["quantity", "ETS", "conventional twin", "difference", "unit", "basis"],
                day_totals_rows(df),
            )
        )
        fig(fig_day_totals(df), "day totals ETS vs conventional")
        over = int(df["ets_overheat"].sum())
        tmax = float(df["ets_max_coil_temp_c"].max())
        parts.append(
            f'<p class="note">Overheat events (coil limit {COIL_LIMIT_C:.0f} &deg;C, method 1 of '
            f"section 7.3): {over} of {n_ets} ETS movements; hottest coil {_fmt(tmax)} &deg;C.</p>"
        )
    else:
        parts.append('<p class="note">No ETS movements in this run.</p>')

    parts.append("<h2>Operating costs (thesis 7.4)</h2>")
    if n_ets:
        parts.append(
            _table(
                ["item", "no payload reduction", "full payload reduction", "unit", "basis"],
                cost_rows(df),
            )
        )
        fig(fig_cost_breakdown(df), "cost breakdown")
        parts.append(
            '<p class="note">No payload reduction: the ETS mass is carried on top of the payload '
            "and costs block fuel (Table 7.9). Full payload reduction: the payload is reduced by "
            "the ETS mass, gross mass and flight fuel are unchanged, the payload yield is lost "
            "(Table 7.10). Prices: fleets/economics.toml (Table 7.7).</p>"
        )

    parts.append("<h2>Fuel balance maps (Figures 7.5/7.6)</h2>")
    if inputs.balance_maps:
        for m in inputs.balance_maps:
            fig(fig_balance_map(m), f"fuel balance map {m.label}")
        parts.append(
            '<p class="note">Block fuel per mission (taxi-out + flight + taxi-in), ETS minus '
            "conventional [kg]; the black line is the break-even flight length.</p>"
        )
    else:
        parts.append('<p class="note">No balance map input.</p>')

    parts.append("<h2>Break-even flight length (Figure 7.19)</h2>")
    if inputs.break_even is not None:
        b = inputs.break_even
        fig(fig_break_even(b), "break-even flight lengths")
        rows = []
        for i, lam in enumerate(np.asarray(b.lambda_a, float)):

            def at(arr, i=i):
                if arr is None:
                    return "&ndash;"
                v = float(np.asarray(arr, float)[i])
                if math.isinf(v):
                    return f"&gt; {_fmt(b.search_max_nm, 0)}"
                return _fmt(v, 0) + ("*" if v > b.fit_max_nm else "")

            rows.append(
                [
                    _fmt(lam, 2),
                    at(b.energetic_nm),
                    at(b.economic_nm),
                    at(b.economic_payload_reduction_nm),
                    "NM",
                ]
            )
        parts.append(
            _table(["lambda_A", "energetic", "economic", "economic, payload reduced", "unit"], rows)
        )
        parts.append(
            '<p class="note">Flight lengths below the curve favour the ETS under that criterion. '
            f"* extrapolated beyond the penalty fit's range (up to {_fmt(b.fit_max_nm, 0)} NM); "
            "&gt;: no break-even up to the searched length; &ndash;: no break-even at any "
            "length or not computed.</p>"
        )
    else:
        parts.append('<p class="note">No break-even input.</p>')

    parts.append("<h2>Motor temperatures of the hottest movements</h2>")
    if inputs.temperature_traces:
        fig(
            fig_traces(
                inputs.temperature_traces,
                inputs.trace_x_label,
                "coil temperature [degC]",
                "ETS motor coil temperature",
                limit=COIL_LIMIT_C,
            ),
            "motor temperature traces",
        )
    else:
        parts.append('<p class="note">No temperature traces.</p>')

    parts.append("<h2>Speed profiles vs SUMO traces</h2>")
    if inputs.speed_profiles:
        fig(
            fig_traces(
                inputs.speed_profiles,
                inputs.trace_x_label,
                "speed [m/s]",
                "ETS speed (solid) and SUMO trace (dashed)",
            ),
            "speed profiles",
        )
    else:
        parts.append('<p class="note">No speed profiles.</p>')

    parts.append("<h2>Airport map and holding delays</h2>")
    if inputs.airport_map is not None:
        fig(fig_airport_map(inputs.airport_map), "airport map")
    else:
        parts.append('<p class="note">No airport map.</p>')

    if n:
        parts.append("<h2>Movements with the largest saving</h2>")
        top = df[df["has_ets"]].nsmallest(10, "cost_balance_usd")
        rows = [
            [
                html.escape(str(r.flight)),
                html.escape(str(r.kind)),
                html.escape(str(r.aircraft_type)),
                html.escape(str(r.ets_variant)),
                _fmt(r.ground_fuel_balance_kg),
                _fmt(r.flight_penalty_fuel_kg),
                _fmt(r.cost_balance_usd),
            ]
            for r in top.itertuples()
        ]
        parts.append(
            _table(
                [
                    "flight",
                    "kind",
                    "type",
                    "ETS",
                    "ground fuel diff. [kg]",
                    "flight penalty [kg]",
                    "cost balance [US$]",
                ],
                rows,
            )
        )
    body = "\n".join(parts)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(inputs.title)}</title><style>{_CSS}</style></head>"
        f"<body>\n{body}\n</body></html>\n"
    )


def write_report(inputs: ReportInputs, out_dir: str | Path) -> Path:
    """Write ``out_dir/index.html`` and return its path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "index.html"
    path.write_text(render_html(inputs), encoding="utf-8")
    return path


def thesis_style_inputs(
    movements: pd.DataFrame,
    *,
    fit,
    prices,
    lambda_a: Sequence[float] = (0.8, 0.85, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5),
    mission_ground: dict | None = None,
    flight_length_nm: np.ndarray | None = None,
) -> tuple[BalanceMap, BreakEven]:
    """Balance map and break-even curves from per-ETS-size mission ground differences.

    Parameters
    ----------
    mission_ground : dict of arrays (len(lambda_a),), optional
        Mission (taxi-out + taxi-in) ETS-minus-twin ground differences per ETS size, keyed as
        the ground arguments of :func:`etaxi_cosim.fleet.economics.cost_items`
        (``delta_ground_fuel_kg``, ``delta_nox_kg``, ``delta_apu_time_s``,
        ``delta_engine_time_s``, ``delta_tug_time_s``, ``ets_warmup_s``, ``twin_warmup_s``).
        Default: the mean departure + mean arrival differences of the day's ETS movements,
        the same for every size (the day does not fly every size).
    """
    from .economics import economic_break_even_nm
    from .flight_penalty import ets_mass_kg, fuel_balance_map_kg

    lam = np.asarray(lambda_a, dtype=float)
    default_ground = mission_ground is None
    if mission_ground is None:
        e = movements[movements["has_ets"]]
        g = {}
        for key, col in (
            ("delta_ground_fuel_kg", "fuel_kg"),
            ("delta_nox_kg", "nox_kg"),
            ("delta_apu_time_s", "apu_time_s"),
            ("delta_engine_time_s", "engine_time_s"),
            ("delta_tug_time_s", "tug_time_s"),
        ):
            d = e[f"ets_{col}"] - e[f"conv_{col}"]
            g[key] = sum(float(d[e["kind"] == k].mean()) for k in ("departure", "arrival"))
        dep = e[e["kind"] == "departure"]
        g["ets_warmup_s"] = float(dep["ets_warmup_s"].mean())
        g["twin_warmup_s"] = float(dep["conv_warmup_s"].mean())
        mission_ground = {k: np.full(lam.size, v) for k, v in g.items()}
    fl = (
        np.asarray(flight_length_nm, dtype=float)
        if flight_length_nm is not None
        else np.linspace(fit.flight_length_range_nm[0], fit.flight_length_range_nm[1], 40)
    )
    saving = -np.asarray(mission_ground["delta_ground_fuel_kg"], dtype=float)
    label = fit.aircraft
    if default_ground:
        label += f", ground saving {float(np.mean(saving)):.0f} kg/mission (day mean, all sizes)"
    bmap = BalanceMap(lam, fl, fuel_balance_map_kg(fit, lam, fl, saving), label=label)
    mass = ets_mass_kg(lam)
    be = BreakEven(
        lambda_a=lam,
        energetic_nm=fit.break_even_flight_length_nm(saving, mass),
        economic_nm=economic_break_even_nm(prices, fit, ets_mass_kg=mass, **mission_ground),
        economic_payload_reduction_nm=economic_break_even_nm(
            prices, fit, ets_mass_kg=mass, case="full_payload_reduction", **mission_ground
        ),
        label=fit.aircraft,
        fit_max_nm=float(fit.flight_length_range_nm[1]),
        search_max_nm=2.0 * float(fit.flight_length_range_nm[1]),
    )
    return bmap, be


# --------------------------------------------------------------------------------------------
# command line: rebuild index.html from a written inventory
# --------------------------------------------------------------------------------------------
def configure(parser) -> None:
    """Options of the report command."""
    parser.add_argument("movements", type=Path, help="movements.parquet (or .csv) of a day run")
    parser.add_argument("--out", type=Path, required=True, help="folder that receives index.html")
    parser.add_argument(
        "--aircraft",
        default="A320",
        help="aircraft type whose penalty fit draws the balance map and break-even curves",
    )
    parser.add_argument("--title", default="Electric taxi day report", help="report title")
    parser.add_argument("--basis", default="", help="one line saying what the day is")


def run(args) -> int:
    """Rebuild the report from an inventory file; prints the written path."""
    from .economics import load_prices
    from .flight_penalty import load_fit
    from .inventory import read_movements, to_frame

    df = to_frame(read_movements(args.movements))
    maps: list[BalanceMap] = []
    be = None
    if len(df) and df["has_ets"].any():
        bmap, be = thesis_style_inputs(df, fit=load_fit(args.aircraft), prices=load_prices())
        maps.append(bmap)
    inputs = ReportInputs(
        movements=df,
        title=args.title,
        basis=args.basis or f"inventory {args.movements.name}",
        balance_maps=maps,
        break_even=be,
    )
    print(write_report(inputs, args.out))
    return 0


if __name__ == "__main__":  # pragma: no cover
    import argparse
    import sys

    from ..errors import EtaxiError

    _p = argparse.ArgumentParser(
        prog="python -m etaxi_cosim.fleet.report", description="HTML report of a day inventory"
    )
    configure(_p)
    try:
        sys.exit(run(_p.parse_args()))
    except EtaxiError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
