"""Per-movement results of a day and their per-aircraft and per-day totals (thesis chapter 7).

One :class:`MovementResult` per movement of the day holds the ground run of the movement with its
ETS (:class:`GroundRun` ``ets``) and of its conventional twin on the same path and schedule slot
(``conventional``), the flight-phase penalty attributed to it and the cost items of both cases of
section 7.4.2. Movements of aircraft without an ETS carry only ``conventional`` and zero
balances. Every balance is ETS minus conventional twin (negative = the ETS saves).

:func:`to_frame` flattens the records into one labelled row per movement (``ets_*`` and
``conv_*`` columns, cost items ``cost_*`` for the no-payload-reduction case and ``costpr_*`` for
the full-payload-reduction case); :func:`per_aircraft` and :func:`per_day` sum them, and every
total equals the sum of its movements by construction (sums only; maxima are labelled ``max``).
:func:`write_inventory` writes CSV and Parquet; :func:`read_movements` reads them back (resume).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError
from .economics import CASES, CostItems

#: movement kinds
KINDS = ("departure", "arrival")


@dataclass(frozen=True)
class GroundRun:
    """One simulated taxi movement (ETS or conventional) [SI units, fuel and emissions in kg].

    Attributes
    ----------
    taxi_time_s : float [s]
        Off-block (pushback start) to take-off hold release, or runway exit to on-block.
    holding_delay_s : float [s]
        Time spent standing at holding points / in queues.
    fuel_engine_kg, fuel_apu_kg : float [kg]
        Fuel burnt on the ground by the main engines and by the APU (fuel by source).
    co2_kg, co_kg, hc_kg, nox_kg : float [kg]
        Ground emissions (engines + APU).
    engine_time_s : float [s]
        Main-engine running time per engine on the ground.
    apu_time_s : float [s]
        APU running time.
    tug_time_s : float [s]
        Pushback tractor lease time charged to the movement.
    warmup_s : float [s]
        Engine running time before take-off (departures; 0 for arrivals).
    max_coil_temp_c : float [degC]
        Hottest ETS motor coil temperature (nan for conventional taxi).
    overheat : bool
        The coil limit was reached (method 1 of section 7.3 then switched to the engines).
    """

    taxi_time_s: float
    holding_delay_s: float
    fuel_engine_kg: float
    fuel_apu_kg: float
    co2_kg: float
    co_kg: float
    hc_kg: float
    nox_kg: float
    engine_time_s: float
    apu_time_s: float
    tug_time_s: float = 0.0
    warmup_s: float = 0.0
    max_coil_temp_c: float = math.nan
    overheat: bool = False

    @property
    def fuel_kg(self) -> float:
        """Total ground fuel [kg]."""
        return self.fuel_engine_kg + self.fuel_apu_kg


_RUN_FIELDS = tuple(f.name for f in dataclasses.fields(GroundRun))


@dataclass(frozen=True)
class Costs:
    """Cost items of one movement in one case [US$] (ETS minus twin, see economics.CostItems)."""

    fuel_usd: float = 0.0
    nox_charge_usd: float = 0.0
    apu_maintenance_usd: float = 0.0
    engine_maintenance_usd: float = 0.0
    tug_usd: float = 0.0
    payload_revenue_usd: float = 0.0

    @property
    def balance_usd(self) -> float:
        return float(sum(getattr(self, k) for k in CostItems.ITEMS))

    @classmethod
    def from_items(cls, items: CostItems, i: int = 0) -> Costs:
        """Row ``i`` of a vectorised :class:`~etaxi_cosim.fleet.economics.CostItems`."""
        return cls(**{k: float(np.atleast_1d(getattr(items, k))[i]) for k in CostItems.ITEMS})


@dataclass(frozen=True)
class MovementResult:
    """Everything the day run knows about one movement.

    Attributes
    ----------
    flight : str             flight identifier (schedule row)
    aircraft_type : str      type of ``fleets/aircraft``
    kind : str               "departure" or "arrival"
    ets_variant : str        ETS variant of ``fleets/ets`` ("" for a conventional aircraft)
    tail : str               registration ("" if unknown; aggregation then uses the flight)
    flight_length_nm : float [NM]  length of the leg flown
    flight_time_s : float [s]      airborne time of the leg
    ets_mass_kg : float [kg]       mass of the ETS (0 without)
    leg_share : float              fraction of the leg attributed to this movement
    flight_penalty_fuel_kg : float [kg]  block-fuel penalty attributed to this movement
        (no-payload-reduction case; already multiplied by ``leg_share``)
    conventional : GroundRun       the conventional twin (or the movement itself without ETS)
    ets : GroundRun | None         the ETS movement
    costs : Costs                  cost items, no payload reduction (Table 7.9 case)
    costs_payload_reduction : Costs  cost items, full payload reduction (Table 7.10 case)
    """

    flight: str
    aircraft_type: str
    kind: str
    conventional: GroundRun
    ets: GroundRun | None = None
    ets_variant: str = ""
    tail: str = ""
    flight_length_nm: float = math.nan
    flight_time_s: float = math.nan
    ets_mass_kg: float = 0.0
    leg_share: float = 0.5
    flight_penalty_fuel_kg: float = 0.0
    costs: Costs = field(default_factory=Costs)
    costs_payload_reduction: Costs = field(default_factory=Costs)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(
                f"kind must be one of {', '.join(KINDS)}, got {self.kind!r}",
                flight=self.flight,
                field="kind",
            )
        if (self.ets is None) != (self.ets_variant == ""):
            raise InputError(
                "an ETS movement needs both its ETS run and its ETS variant",
                flight=self.flight,
                field="ets_variant",
            )

    @property
    def ground_fuel_balance_kg(self) -> float:
        """ETS minus twin ground fuel [kg] (0 without ETS)."""
        return 0.0 if self.ets is None else self.ets.fuel_kg - self.conventional.fuel_kg

    @property
    def block_fuel_balance_kg(self) -> float:
        """Ground balance + attributed flight penalty [kg] (no payload reduction)."""
        return self.ground_fuel_balance_kg + self.flight_penalty_fuel_kg

    def to_record(self) -> dict:
        """Flat labelled record (one row of :func:`to_frame`)."""
        rec: dict = {
            "flight": self.flight,
            "tail": self.tail,
            "aircraft_type": self.aircraft_type,
            "kind": self.kind,
            "ets_variant": self.ets_variant,
            "has_ets": self.ets is not None,
            "flight_length_nm": self.flight_length_nm,
            "flight_time_s": self.flight_time_s,
            "ets_mass_kg": self.ets_mass_kg,
            "leg_share": self.leg_share,
        }
        for prefix, run in (("conv", self.conventional), ("ets", self.ets)):
            for k in _RUN_FIELDS:
                if run is None:
                    rec[f"{prefix}_{k}"] = False if k == "overheat" else math.nan
                else:
                    rec[f"{prefix}_{k}"] = getattr(run, k)
            rec[f"{prefix}_fuel_kg"] = math.nan if run is None else run.fuel_kg
        rec["ground_fuel_balance_kg"] = self.ground_fuel_balance_kg
        rec["flight_penalty_fuel_kg"] = self.flight_penalty_fuel_kg
        rec["block_fuel_balance_kg"] = self.block_fuel_balance_kg
        for prefix, c in (("cost", self.costs), ("costpr", self.costs_payload_reduction)):
            for k in CostItems.ITEMS:
                rec[f"{prefix}_{k}"] = getattr(c, k)
            rec[f"{prefix}_balance_usd"] = c.balance_usd
        return rec

    @classmethod
    def from_record(cls, rec: dict) -> MovementResult:
        """Inverse of :meth:`to_record` (used to resume from a written inventory)."""

        def run(prefix: str) -> GroundRun | None:
            vals = {k: rec[f"{prefix}_{k}"] for k in _RUN_FIELDS}
            if prefix == "ets" and not bool(rec["has_ets"]):
                return None
            vals["overheat"] = bool(vals["overheat"])
            return GroundRun(**{k: (v if k == "overheat" else float(v)) for k, v in vals.items()})

        def costs(prefix: str) -> Costs:
            return Costs(**{k: float(rec[f"{prefix}_{k}"]) for k in CostItems.ITEMS})

        def s(v) -> str:
            return "" if v is None or (isinstance(v, float) and math.isnan(v)) else str(v)

        return cls(
            flight=str(rec["flight"]),
            tail=s(rec.get("tail")),
            aircraft_type=str(rec["aircraft_type"]),
            kind=str(rec["kind"]),
            ets_variant=s(rec.get("ets_variant")),
            conventional=run("conv"),
            ets=run("ets"),
            flight_length_nm=float(rec["flight_length_nm"]),
            flight_time_s=float(rec["flight_time_s"]),
            ets_mass_kg=float(rec["ets_mass_kg"]),
            leg_share=float(rec["leg_share"]),
            flight_penalty_fuel_kg=float(rec["flight_penalty_fuel_kg"]),
            costs=costs("cost"),
            costs_payload_reduction=costs("costpr"),
        )


def with_costs(
    movements: Sequence[MovementResult], prices, penalty_fit_for
) -> list[MovementResult]:
    """Fill flight penalty and both cost cases of ETS movements (vectorised per batch).

    Parameters
    ----------
    movements : sequence of MovementResult
        ETS movements need ``ets``, ``ets_mass_kg``, ``flight_length_nm``, ``flight_time_s``.
    prices : economics.Prices
    penalty_fit_for : callable
        ``aircraft_type -> PenaltyFit`` (e.g. :func:`~etaxi_cosim.fleet.flight_penalty.load_fit`).

    Returns
    -------
    list of MovementResult
        Copies with ``flight_penalty_fuel_kg``, ``costs`` and ``costs_payload_reduction`` set;
        conventional-only movements are returned unchanged (zero balances).
    """
    from .economics import both_cases

    out = list(movements)
    idx = [i for i, m in enumerate(out) if m.ets is not None]
    by_type: dict[str, list[int]] = {}
    for i in idx:
        by_type.setdefault(out[i].aircraft_type, []).append(i)
    for actype, ii in by_type.items():
        fit = penalty_fit_for(actype)
        ms = [out[i] for i in ii]
        a = {
            "fl": np.array([m.flight_length_nm for m in ms]),
            "ft": np.array([m.flight_time_s for m in ms]),
            "mass": np.array([m.ets_mass_kg for m in ms]),
            "share": np.array([m.leg_share for m in ms]),
        }
        if not np.all(np.isfinite(a["fl"]) & (a["fl"] > 0)):
            bad = ms[int(np.argmin(np.isfinite(a["fl"]) & (a["fl"] > 0)))]
            raise InputError(
                "ETS movement needs a positive flight length", flight=bad.flight, field="length"
            )
        leg_penalty = fit.penalty_kg(a["fl"], a["mass"])
        cases = both_cases(
            prices,
            leg_penalty_fuel_kg=leg_penalty,
            ets_mass_kg=a["mass"],
            leg_share=a["share"],
            delta_ground_fuel_kg=np.array([m.ets.fuel_kg - m.conventional.fuel_kg for m in ms]),
            delta_nox_kg=np.array([m.ets.nox_kg - m.conventional.nox_kg for m in ms]),
            delta_apu_time_s=np.array([m.ets.apu_time_s - m.conventional.apu_time_s for m in ms]),
            delta_engine_time_s=np.array(
                [m.ets.engine_time_s - m.conventional.engine_time_s for m in ms]
            ),
            delta_tug_time_s=np.array([m.ets.tug_time_s - m.conventional.tug_time_s for m in ms]),
            flight_time_s=a["ft"],
            flight_length_nm=a["fl"],
            ets_warmup_s=np.array([m.ets.warmup_s for m in ms]),
            twin_warmup_s=np.array([m.conventional.warmup_s for m in ms]),
        )
        for j, i in enumerate(ii):
            out[i] = dataclasses.replace(
                out[i],
                flight_penalty_fuel_kg=float(leg_penalty[j] * a["share"][j]),
                costs=Costs.from_items(cases[CASES[0]], j),
                costs_payload_reduction=Costs.from_items(cases[CASES[1]], j),
            )
    return out


def to_frame(movements: Iterable[MovementResult]) -> pd.DataFrame:
    """One labelled row per movement (columns of :meth:`MovementResult.to_record`)."""
    recs = [m.to_record() for m in movements]
    if not recs:
        cols = list(_empty_record().keys())
        return pd.DataFrame(columns=cols)
    return pd.DataFrame.from_records(recs)


def _empty_record() -> dict:
    dummy = GroundRun(*([0.0] * 10))
    return MovementResult("x", "A320", "departure", conventional=dummy).to_record()


#: columns that are summed in totals (all extensive quantities)
def additive_columns(df: pd.DataFrame) -> list[str]:
    """Numeric columns that add up over movements (not temperatures, lengths or shares)."""
    skip = {"flight_length_nm", "flight_time_s", "ets_mass_kg", "leg_share"}
    cols = []
    for c in df.columns:
        if c in skip or c.endswith("max_coil_temp_c"):
            continue
        if pd.api.types.is_bool_dtype(df[c]) or pd.api.types.is_numeric_dtype(df[c]):
            cols.append(c)
    return cols


def _totals(g: pd.DataFrame | pd.core.groupby.DataFrameGroupBy, df: pd.DataFrame) -> pd.DataFrame:
    cols = additive_columns(df)
    summed = g[cols].sum(min_count=0)
    summed = summed.rename(
        columns={c: f"{c}_count" for c in cols if pd.api.types.is_bool_dtype(df[c])}
    )
    return summed


def per_aircraft(df: pd.DataFrame) -> pd.DataFrame:
    """Totals per aircraft (tail, or flight where the tail is unknown) [sums of movements].

    Extensive columns are summed (NaN counts as 0, e.g. the ETS columns of conventional
    aircraft), booleans are counted (``*_count``); ``movements`` counts the rows and
    ``max_coil_temp_c`` is the hottest ETS coil of the aircraft's movements.
    """
    d = df.copy()
    d["aircraft"] = np.where(d["tail"].astype(str) != "", d["tail"].astype(str), d["flight"])
    keys = ["aircraft", "aircraft_type", "ets_variant"]
    g = d.groupby(keys, sort=True, dropna=False)
    out = _totals(g, d)
    out.insert(0, "movements", g.size())
    out["max_coil_temp_c"] = g["ets_max_coil_temp_c"].max()
    return out.reset_index()


def per_day(df: pd.DataFrame) -> pd.DataFrame:
    """One-row totals of the day [sums of movements], with ``movements``/``ets_movements``."""
    cols = additive_columns(df)
    row = {"movements": len(df), "ets_movements": int(df["has_ets"].sum()) if len(df) else 0}
    for c in cols:
        if c == "has_ets":
            continue
        name = f"{c}_count" if pd.api.types.is_bool_dtype(df[c]) else c
        row[name] = float(df[c].fillna(0).sum()) if name == c else int(df[c].fillna(0).sum())
    row["max_coil_temp_c"] = (
        float(df["ets_max_coil_temp_c"].max()) if len(df) and df["has_ets"].any() else math.nan
    )
    return pd.DataFrame([row])


def write_inventory(movements: Sequence[MovementResult], out_dir: str | Path) -> dict[str, Path]:
    """Write ``movements``, ``aircraft`` and ``day`` tables as CSV and Parquet into ``out_dir``.

    Returns the written paths by name (``movements_csv``, ``movements_parquet``, ...). Nothing
    is written outside ``out_dir``.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    df = to_frame(movements)
    tables = {"movements": df, "aircraft": per_aircraft(df), "day": per_day(df)}
    paths: dict[str, Path] = {}
    for name, t in tables.items():
        p_csv = out / f"{name}.csv"
        p_pq = out / f"{name}.parquet"
        t.to_csv(p_csv, index=False, float_format="%.6g")
        t.to_parquet(p_pq, index=False)
        paths[f"{name}_csv"] = p_csv
        paths[f"{name}_parquet"] = p_pq
    return paths


def read_movements(path: str | Path) -> list[MovementResult]:
    """Movement records from a ``movements.parquet`` (or ``.csv``) written by this module."""
    path = Path(path)
    if not path.is_file():
        raise InputError("inventory file not found", source=str(path))
    if path.suffix == ".parquet":
        df = pd.read_parquet(path)
    else:
        df = pd.read_csv(path, keep_default_na=True, dtype={"tail": str, "ets_variant": str})
    out = []
    for row, rec in enumerate(df.to_dict(orient="records"), start=1):
        try:
            out.append(MovementResult.from_record(rec))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(f"bad movement record: {exc}", source=str(path), row=row) from exc
    return out


def day_summary(df: pd.DataFrame) -> dict:
    """The fleet fields of the day's ``summary.json`` (sums over the movements of ``df``).

    Ground fuel and emissions are summed over the ETS movements and over their conventional
    twins (like-for-like); ``all_movements_ground_fuel_kg`` adds the conventional-only
    movements to both sides (the airport's day as flown vs the day with no ETS at all).
    Cost balances are given for both cases of section 7.4.2 [US$].
    """
    e = df[df["has_ets"]] if len(df) else df
    conv_only = df[~df["has_ets"]] if len(df) else df

    def s(frame, col) -> float:
        return float(frame[col].fillna(0).sum()) if len(frame) else 0.0

    return {
        "movements": int(len(df)),
        "ets_movements": int(len(e)),
        "ground_fuel_kg": {"ets": s(e, "ets_fuel_kg"), "conventional_twin": s(e, "conv_fuel_kg")},
        "all_movements_ground_fuel_kg": {
            "as_flown": s(e, "ets_fuel_kg") + s(conv_only, "conv_fuel_kg"),
            "all_conventional": s(df, "conv_fuel_kg"),
        },
        "flight_penalty_fuel_kg": s(df, "flight_penalty_fuel_kg"),
        "block_fuel_balance_kg": s(df, "block_fuel_balance_kg"),
        "emissions_kg": {
            gas: {"ets": s(e, f"ets_{gas}_kg"), "conventional_twin": s(e, f"conv_{gas}_kg")}
            for gas in ("co2", "co", "hc", "nox")
        },
        "cost_balance_usd": s(df, "cost_balance_usd"),
        "cost_balance_payload_reduction_usd": s(df, "costpr_balance_usd"),
        "overheat_events": int(e["ets_overheat"].sum()) if len(e) else 0,
        "max_coil_temp_c": float(e["ets_max_coil_temp_c"].max()) if len(e) else math.nan,
    }


def _on_time_s(t_s: np.ndarray, flow: np.ndarray) -> float:
    """Time [s] during which a logged fuel flow is positive (left-rectangle rule)."""
    t = np.asarray(t_s, dtype=float)
    f = np.asarray(flow, dtype=float)
    if t.size < 2:
        return 0.0
    dt = np.diff(t)
    return float(np.sum(dt[f[:-1] > 0.0]))


def ground_run_from_onboard(
    result, *, holding_delay_s: float = 0.0, tug_time_s: float = 0.0, flight: str | None = None
) -> GroundRun:
    """A :class:`GroundRun` from an onboard-layer ``OnboardResult`` (duck-typed).

    Reads ``taxi_time_s``, ``fuel_by_source_kg`` (``apu``, ``engines``), ``emissions_kg``
    (``co2``, ``co``, ``hc``, ``nox``), ``coil_temp_max_c``, ``overheated``,
    ``warmup_achieved_s``, ``mode`` ("ets"/"conventional"), ``phase`` ("out"/"in") and the
    logged series ``t_s``,
    ``fuel_flow_engines_kgps``, ``fuel_flow_apu_kgps`` (engine and APU running times are the
    times with positive fuel flow). Holding delay and tug time come from the traffic layer.
    """
    series = getattr(result, "series", None) or {}
    for key in ("t_s", "fuel_flow_engines_kgps", "fuel_flow_apu_kgps"):
        if key not in series:
            raise InputError(
                f"onboard result lacks the logged series '{key}'", flight=flight, field=key
            )
    fuel = result.fuel_by_source_kg
    em = result.emissions_kg
    is_ets = str(getattr(result, "mode", "")) == "ets"
    coil = [float(c) for c in (result.coil_temp_max_c or ()) if c is not None]
    departure = str(getattr(result, "phase", "")) in ("out", "departure")
    warm = result.warmup_achieved_s if departure else 0.0
    return GroundRun(
        taxi_time_s=float(result.taxi_time_s),
        holding_delay_s=float(holding_delay_s),
        fuel_engine_kg=float(fuel["engines"]),
        fuel_apu_kg=float(fuel["apu"]),
        co2_kg=float(em["co2"]),
        co_kg=float(em["co"]),
        hc_kg=float(em["hc"]),
        nox_kg=float(em["nox"]),
        engine_time_s=_on_time_s(series["t_s"], series["fuel_flow_engines_kgps"]),
        apu_time_s=_on_time_s(series["t_s"], series["fuel_flow_apu_kgps"]),
        tug_time_s=float(tug_time_s),
        warmup_s=float(warm or 0.0),
        max_coil_temp_c=max(coil) if (is_ets and coil) else math.nan,
        overheat=bool(result.overheated),
    )
