"""``etaxi reproduce ch7``: section 7.5 (LH908, X32259) and the break-even of Table 7.4.

What is the project's own and what is taken from the thesis
-----------------------------------------------------------
- **Flight phase: ours.** Block fuel of the conventional flight and the ETS penalty come from the
  stored OpenAP fit of the A320 (eqs. 7.1-7.2, ``fleets/flight_penalty/A320.toml``), for the
  thesis's flight lengths 450 NM (LH908 FRA-LHR) and 2,100 NM (X32259 LPA-FRA) on the generic
  mission of section 7.2.2 with full payload (16,500 kg). A direct OpenAP mission computation
  is shown beside the fit. The thesis flew the recorded ADS-B profiles instead.
- **Taxi phases: the thesis's figures.** The EGLL and GCLP networks and the onboard layer's own
  runs of these routes are not used here: the taxi-out/taxi-in fuel of Table 7.8 is taken as
  printed. The times the cost items need (taxi-out/-in duration, engine and APU running time)
  are recovered from those fuel figures with this project's engine and APU fuel models (ICAO
  idle fuel flow of the CFM56-5B4 from openap, APU fuel of Table 4.5 at the systems load) and
  the operating rules of section 7.2.4 (conventional: APU during a 2-min pushback, then the
  engines; ETS: engines for the last 3 min of taxi-out and the first 3 min of taxi-in, APU
  otherwise). Ground NOx follows from those fuels with the ICAO idle EI (openap) and the APU EI
  of Table 4.5.
- **Taxi phases on the networks: ours**, beside Table 7.8 (``table_7_8_networks``): the four
  taxi legs (LH908 out of EDDF A16 to 18 and into EGLL 27R to Terminal 2; X32259 out of GCLP to
  03L and into EDDF 25L to V166, ``fleets/routes/ch7_legs.toml``) taxied in SUMO on the shipped
  networks and simulated by the day run's own tasks: the ETS on its optimal profile, the
  conventional aircraft at engine idle thrust along its SUMO trace
  (:mod:`etaxi_cosim.fleet.network_taxi`). No other traffic.
- **Economics: ours** (``fleets/economics.toml``, Table 7.7 prices), both payload cases.
- **ETS mass: ours**, Table 4.6 (540/600/690 kg for lambda_A = 0.8/1/1.3). Table 7.10 of the
  thesis used lambda_A x 600 kg (480/600/780 kg); its payload column is reproduced with that rule
  as an arithmetic check.

Outputs in ``out_dir``: ``table_7_8.csv``, ``table_7_9.csv``, ``table_7_10.csv``,
``table_7_4.csv``, ``ch7.md`` (the tables beside the thesis's) and ``summary.json``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from . import economics as ec
from . import flight_penalty as fp

#: Table 7.8 of the thesis: taxi-out, flight, taxi-in fuel [kg] per configuration
THESIS_7_8 = {
    "LH908": {
        "conventional": (92.0, 3686.1, 118.1),
        0.8: (48.5, 3730.0, 48.0),
        1.0: (47.8, 3737.0, 48.1),
        1.3: (46.9, 3750.0, 48.5),
    },
    "X32259": {
        "conventional": (79.6, 14038.0, 122.5),
        0.8: (77.5, 14242.0, 54.1),  # overheated: engines started early (method 1)
        1.0: (52.0, 14294.0, 49.9),
        1.3: (49.7, 14372.0, 49.9),
    },
}
#: Table 7.8 last column: total fuel difference with conventional [%]
THESIS_7_8_PCT = {"LH908": (-1.79, -1.63, -1.30), "X32259": (0.91, 1.09, 1.63)}
#: Table 7.9: fuel, NOx fee, APU, engines, tug, balance [US$]
THESIS_7_9 = {
    "LH908": {
        0.8: (-32.6, -15.2, 7.4, -47.1, -60, -147.5),
        1.0: (-29.6, -15.2, 7.4, -47.1, -60, -144.6),
        1.3: (-23.8, -15.1, 7.3, -47.1, -60, -138.7),
    },
    "X32259": {
        0.8: (60.5, -9.6, 6.6, -23.9, -60, -26.3),
        1.0: (72.9, -12.1, 6.5, -23.9, -60, -16.6),
        1.3: (108.3, -12.7, 6.5, -23.9, -60, 18.2),
    },
}
#: Table 7.10: payload reduction and balance [US$] (other items as Table 7.9)
THESIS_7_10 = {
    "LH908": {0.8: (455.8, 340.9), 1.0: (569.8, 454.9), 1.3: (740.7, 625.8)},
    "X32259": {0.8: (2128.1, 2041.2), 1.0: (2660.1, 2570.6), 1.3: (3458.1, 3367.9)},
}
#: Table 7.4: fuel saved on ground [kg] and break-even flight length [NM] per thermal method
THESIS_7_4 = {
    "1. Partly conventional": (161.4, 848.1, 1.0),
    "2. Larger ETS": (216.2, 955.4, 1.3),
    "3a. Thermal constraints": (221.8, 1083.6, 1.0),
    "3b. Minimum-time constraints": (233.0, 1124.5, 1.0),
}


@dataclass(frozen=True)
class Flight:
    """One of the section 7.5 flights."""

    name: str
    route: str
    flight_length_nm: float


FLIGHTS = (
    Flight("LH908", "FRA-LHR", 450.0),
    Flight("X32259", "LPA-FRA", 2100.0),
)
LAMBDAS = (0.8, 1.0, 1.3)
PUSHBACK_S = 120.0  # assumed pushback duration (APU only on the conventional aircraft)
FULL_PAYLOAD_AW_KG = 1500.0  # 16,500 kg payload on the 15,000 kg baseline (section 7.2.4)


@dataclass(frozen=True)
class GroundModel:
    """Fuel flows used to turn the thesis's taxi fuel into running times."""

    engine_idle_kgps: float  # per engine, ICAO databank (openap)
    engine_ei_nox: float  # kg/kg, ICAO idle
    apu_kgps: float  # APU at the systems load (Table 4.5)
    apu_ei_nox: float  # kg/kg (Table 4.5)
    engines: int = 2


def _ground_model() -> GroundModel:
    import openap

    from ..params import read_toml

    ident, _ = fp.load_aircraft("A320")
    eng = openap.prop.engine(ident.engine_type)
    apu = read_toml(fp.FLEETS_DIR / "apu" / "APU-131-9A.toml")
    f = apu["fuel"]
    p_kw = f["systems_load_w"] / 1000.0
    apu_kgph = (
        f["fuel_flow_c0_kgph"]
        + f["fuel_flow_c1_kgph_per_kw"] * p_kw
        + f["fuel_flow_c2_kgph_per_kw2"] * p_kw**2
    )
    return GroundModel(
        engine_idle_kgps=float(eng["ff_idl"]),
        engine_ei_nox=float(eng["ei_nox_idl"]) / 1000.0,
        apu_kgps=apu_kgph / 3600.0,
        apu_ei_nox=float(apu["emissions"]["ei_nox_gpkg"]) / 1000.0,
        engines=ident.engine_count,
    )


def ground_timeline(taxi_out_kg, taxi_in_kg, ets: bool, g: GroundModel, warmup_s: float) -> dict:
    """Engine/APU times, fuel split and NOx recovered from a taxi-out + taxi-in fuel pair.

    Conventional (section 7.2.4, assumption 5): taxi-out = APU for the pushback, then all
    engines; taxi-in = all engines. ETS (assumption 4): engines for the last ``warmup_s`` of
    taxi-out and the first ``warmup_s`` of taxi-in, APU for the rest. The APU's fuel flow on an
    ETS run is whatever the remaining fuel implies (it carries the ETS load).
    """
    n = g.engines
    if not ets:
        eng_out_kg = taxi_out_kg - g.apu_kgps * PUSHBACK_S
        eng_out_s = eng_out_kg / (n * g.engine_idle_kgps)
        eng_in_s = taxi_in_kg / (n * g.engine_idle_kgps)
        engine_fuel = eng_out_kg + taxi_in_kg
        apu_fuel = taxi_out_kg - eng_out_kg
        return {
            "taxi_out_s": PUSHBACK_S + eng_out_s,
            "taxi_in_s": eng_in_s,
            "engine_time_s": eng_out_s + eng_in_s,
            "apu_time_s": PUSHBACK_S,
            "warmup_s": eng_out_s,
            "engine_fuel_kg": engine_fuel,
            "apu_fuel_kg": apu_fuel,
            "nox_kg": g.engine_ei_nox * engine_fuel + g.apu_ei_nox * apu_fuel,
        }
    eng_fuel_each = n * g.engine_idle_kgps * warmup_s
    engine_fuel = 2 * eng_fuel_each
    apu_fuel = taxi_out_kg + taxi_in_kg - engine_fuel
    return {
        "engine_time_s": 2 * warmup_s,
        "warmup_s": warmup_s,
        "engine_fuel_kg": engine_fuel,
        "apu_fuel_kg": apu_fuel,
        "nox_kg": g.engine_ei_nox * engine_fuel + g.apu_ei_nox * apu_fuel,
    }


def compute(prices: ec.Prices | None = None) -> dict[str, pd.DataFrame]:
    """The reproduced tables as DataFrames (ours beside the thesis's)."""
    prices = prices or ec.load_prices()
    fit = fp.load_fit("A320")
    g = _ground_model()
    warm = prices.engine.ets_warmup_s
    rows_8, rows_9, rows_10 = [], [], []
    for f in FLIGHTS:
        th = THESIS_7_8[f.name]
        conv_flight = float(fit.block_fuel_kg(f.flight_length_nm, FULL_PAYLOAD_AW_KG))
        masses = fp.ets_mass_kg(np.array(LAMBDAS))
        direct = fp.mission_block_fuel_kg(
            "A320", f.flight_length_nm, FULL_PAYLOAD_AW_KG + np.concatenate([[0.0], masses])
        )
        conv_total = th["conventional"][0] + conv_flight + th["conventional"][2]
        thesis_conv_total = sum(th["conventional"])
        rows_8.append(
            {
                "flight": f.name,
                "configuration": "conventional",
                "ets_mass_kg": 0.0,
                "taxi_out_kg (thesis)": th["conventional"][0],
                "flight_kg (ours, fit)": conv_flight,
                "flight_kg (ours, direct OpenAP)": float(direct[0]),
                "flight_kg (thesis)": th["conventional"][1],
                "taxi_in_kg (thesis)": th["conventional"][2],
                "difference_pct (ours)": np.nan,
                "difference_pct (thesis)": np.nan,
            }
        )
        conv_t = ground_timeline(th["conventional"][0], th["conventional"][2], False, g, warm)
        flight_time = float(fit.flight_time_s(f.flight_length_nm))
        for k, (lam, m) in enumerate(zip(LAMBDAS, masses, strict=True)):
            t_out, t_flight, t_in = th[lam]
            penalty = float(fit.penalty_kg(f.flight_length_nm, m))
            total = t_out + conv_flight + penalty + t_in
            rows_8.append(
                {
                    "flight": f.name,
                    "configuration": f"ETS lambda_A={lam:g}",
                    "ets_mass_kg": float(m),
                    "taxi_out_kg (thesis)": t_out,
                    "flight_kg (ours, fit)": conv_flight + penalty,
                    "flight_kg (ours, direct OpenAP)": float(direct[k + 1]),
                    "flight_kg (thesis)": t_flight,
                    "taxi_in_kg (thesis)": t_in,
                    "difference_pct (ours)": 100.0 * (total - conv_total) / conv_total,
                    "difference_pct (thesis)": THESIS_7_8_PCT[f.name][k],
                    "difference_pct (thesis, recomputed)": 100.0
                    * (t_out + t_flight + t_in - thesis_conv_total)
                    / thesis_conv_total,
                }
            )
            ets_t = ground_timeline(t_out, t_in, True, g, warm)
            ground = dict(
                delta_ground_fuel_kg=(t_out + t_in)
                - (th["conventional"][0] + th["conventional"][2]),
                delta_nox_kg=ets_t["nox_kg"] - conv_t["nox_kg"],
                delta_apu_time_s=(
                    conv_t["taxi_out_s"] + conv_t["taxi_in_s"] - ets_t["engine_time_s"]
                )
                - conv_t["apu_time_s"],
                delta_engine_time_s=ets_t["engine_time_s"] - conv_t["engine_time_s"],
                delta_tug_time_s=-prices.tug.lease_time_conventional_s,
                flight_time_s=flight_time,
                flight_length_nm=f.flight_length_nm,
                ets_warmup_s=warm,
                twin_warmup_s=conv_t["warmup_s"],
            )
            cases = ec.both_cases(prices, leg_penalty_fuel_kg=penalty, ets_mass_kg=m, **ground)
            a, b = cases["no_payload_reduction"], cases["full_payload_reduction"]
            t9 = THESIS_7_9[f.name][lam]
            rows_9.append(
                {
                    "flight": f.name,
                    "configuration": f"ETS lambda_A={lam:g}",
                    "fuel_usd": float(a.fuel_usd),
                    "fuel_usd (thesis)": t9[0],
                    "nox_fee_usd": float(a.nox_charge_usd),
                    "nox_fee_usd (thesis)": t9[1],
                    "apu_usd": float(a.apu_maintenance_usd),
                    "apu_usd (thesis)": t9[2],
                    "engines_usd": float(a.engine_maintenance_usd),
                    "engines_usd (thesis)": t9[3],
                    "tug_usd": float(a.tug_usd),
                    "tug_usd (thesis)": t9[4],
                    "balance_usd": float(a.balance_usd),
                    "balance_usd (thesis)": t9[5],
                    "fuel_usd (thesis fuel x thesis-implied price)": (
                        (t_out + t_flight + t_in - thesis_conv_total) * THESIS_IMPLIED_USD_PER_KG
                    ),
                }
            )
            t10 = THESIS_7_10[f.name][lam]
            thesis_rule = ec.cost_items(
                prices,
                flight_penalty_fuel_kg=0.0,
                payload_reduction_kg=lam * 600.0,
                **ground,
            )
            rows_10.append(
                {
                    "flight": f.name,
                    "configuration": f"ETS lambda_A={lam:g}",
                    "payload_reduction_usd": float(b.payload_revenue_usd),
                    "payload_reduction_usd (thesis)": t10[0],
                    "payload_reduction_usd (thesis mass rule lambda*600 kg)": float(
                        thesis_rule.payload_revenue_usd
                    ),
                    "ground_fuel_usd": float(b.fuel_usd),
                    "nox_fee_usd": float(b.nox_charge_usd),
                    "apu_usd": float(b.apu_maintenance_usd),
                    "engines_usd": float(b.engine_maintenance_usd),
                    "tug_usd": float(b.tug_usd),
                    "balance_usd": float(b.balance_usd),
                    "balance_usd without ground fuel (thesis basis)": float(
                        b.balance_usd - b.fuel_usd
                    ),
                    "balance_usd (thesis)": t10[1],
                }
            )
    rows_4 = []
    for method, (saving, be_thesis, lam) in THESIS_7_4.items():
        m = float(fp.ets_mass_kg(lam))
        rows_4.append(
            {
                "method": method,
                "lambda_a": lam,
                "ets_mass_kg": m,
                "fuel_saved_on_ground_kg (thesis)": saving,
                "break_even_nm (ours, OpenAP fit)": float(
                    fit.break_even_flight_length_nm(saving, m)
                ),
                "break_even_nm (thesis)": be_thesis,
            }
        )
    return {
        "table_7_8": pd.DataFrame(rows_8),
        "table_7_9": pd.DataFrame(rows_9),
        "table_7_10": pd.DataFrame(rows_10),
        "table_7_4": pd.DataFrame(rows_4),
    }


#: The fuel price Table 7.9 implies: 2.20 US$/gal / 3.785 L/gal x 0.8047 kg/L = 0.4676 US$/kg
#: (fitted to the six Table 7.9 fuel figures against Table 7.8). The correct conversion
#: divides by the density: 2.20 / (3.785 x 0.8) = 0.727 US$/kg, used everywhere else.
THESIS_IMPLIED_USD_PER_KG = 2.20 / 3.785411784 * 0.8047


def _md_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    out = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for r in df.itertuples(index=False):
        cells = []
        for v in r:
            if isinstance(v, float):
                cells.append("" if np.isnan(v) else (f"{v:,.0f}" if abs(v) >= 1000 else f"{v:.2f}"))
            else:
                cells.append(str(v))
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def run(out_dir: Path, networks: bool = True) -> None:
    """Write the section 7.5 reproduction into ``out_dir`` (tables, ch7.md, summary.json).

    ``networks``: also taxi the four legs on the EDDF, EGLL and GCLP networks (SUMO, profile
    and onboard runs, about 10 s).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    tables = compute()
    if networks:
        from .network_taxi import network_table

        tables["table_7_8_networks"] = network_table(FLIGHTS)
    for name, df in tables.items():
        df.to_csv(out_dir / f"{name}.csv", index=False, float_format="%.4g")
    prices = ec.load_prices()
    fit = fp.load_fit("A320")
    pen_450 = float(fit.penalty_kg(450.0, 600.0))
    per_t_ours = pen_450 / 450.0 / 0.6
    per_t_thesis = (3737.0 - 3686.1) / 450.0 / 0.6
    text = [
        "# Thesis chapter 7 reproduced: section 7.5 (LH908, X32259) and Table 7.4",
        "",
        __doc__.split("What is the project's own", 1)[1].split("Outputs in", 1)[0].strip(),
        "",
        f"Fuel price: {prices.fuel.usd_per_kg:.4f} US$/kg ({prices.fuel.price_usd_per_gal} US$/gal,"
        f" {prices.fuel.density_kg_per_l} kg/L). Table 7.9 implies "
        f"{THESIS_IMPLIED_USD_PER_KG:.4f} US$/kg (2.20 US$/gal / 3.785 L/gal x 0.80 kg/L: the "
        "density multiplied instead of divided); the column 'fuel_usd (thesis fuel x "
        "thesis-implied price)' reproduces the thesis's fuel figures from its Table 7.8.",
        "",
        f"Flight penalty fit: {fit.source}. Residual max {fit.max_residual_kg:.2f} kg.",
        "",
        "## Table 7.8: energetic assessment [kg]",
        "",
        _md_table(tables["table_7_8"]),
        "",
        "## Table 7.9: economic assessment, no payload reduction [US$, ETS minus conventional]",
        "",
        _md_table(tables["table_7_9"]),
        "",
        "## Table 7.10: economic assessment, full payload reduction [US$]",
        "",
        "The thesis's balance leaves out the ground fuel saving; ours keeps it "
        "('balance_usd'), and also gives the thesis basis.",
        "",
        _md_table(tables["table_7_10"]),
        "",
        *(
            [
                "## Table 7.8 with the taxi phases on the networks [kg]",
                "",
                "The taxi legs taxied in SUMO on the shipped networks (stands and runways in "
                "`fleets/routes/ch7_legs.toml`), without other traffic; flight fuel from the fit.",
                "",
                _md_table(tables["table_7_8_networks"]),
                "",
            ]
            if "table_7_8_networks" in tables
            else []
        ),
        "## Table 7.4: break-even flight length of the thermal methods [NM]",
        "",
        _md_table(tables["table_7_4"]),
        "",
        "## Why the flight penalty differs",
        "",
        f"OpenAP's A320 (drag polar, {fp.load_aircraft('A320')[0].engine_type} fuel flow) burns "
        f"{per_t_ours:.3f} kg per NM per tonne of ETS mass over 450 NM (600 kg: "
        f"{pen_450:.1f} kg); the thesis's Modelica aircraft {per_t_thesis:.3f} (Table 7.8: "
        "+50.9 kg), about "
        f"{per_t_thesis / per_t_ours:.1f} times more. Table 7.5 even gives +84.8 kg for 600 kg "
        "over 500 NM, which does not agree with Table 7.8. A Breguet estimate (L/D ~ 17, TSFC ~ "
        "1.6e-5 kg/(N s), V = 230 m/s) gives about 13 kg of cruise penalty plus ~4 kg of climb "
        "energy for 600 kg over 450 NM, close to OpenAP. Break-even flight lengths are therefore "
        "longer here than in the thesis; values above the fit's "
        f"{fit.flight_length_range_nm[1]:,.0f} NM are extrapolations of eq. (7.1) and lie beyond "
        "the A320's range.",
        "",
    ]
    (out_dir / "ch7.md").write_text("\n".join(text), encoding="utf-8")
    summary = {name: json.loads(df.to_json(orient="records")) for name, df in tables.items()}
    summary["basis"] = {
        "taxi": "thesis Table 7.8 taxi fuel; times recovered with ICAO idle fuel flow and Table 4.5"
        + ("; table_7_8_networks: legs taxied on the networks" if networks else ""),
        "flight": "OpenAP generic mission fit fleets/flight_penalty/A320.toml",
        "prices": prices.path,
        "ets_mass": "Table 4.6: 300 + 300 lambda_A kg",
    }
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
