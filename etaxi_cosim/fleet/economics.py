"""Operating-cost balance of an ETS movement against its conventional twin (thesis section 7.4).

Cost items (section 7.4.2, Table 7.7), each the ETS value minus the conventional value, in US$:

``fuel_usd``
    fuel price x (ground fuel difference + flight-phase block-fuel penalty);
``nox_charge_usd``
    NOx-related airport charge x ground NOx difference;
``apu_maintenance_usd``
    APU hourly rate x APU running-time difference;
``engine_maintenance_usd``
    per-engine hourly rate x severity factor(flight time) x engine running-time difference on
    the ground, plus the warm-up effect of section 7.4.1: a shorter warm-up before take-off
    lowers the take-off EGT margin, and eq. (7.3) turns each degC into 0.29 % of the flight's
    engine maintenance cost;
``tug_usd``
    pushback tractor rate x lease-time difference (the ETS pushes back on its own);
``payload_revenue_usd``
    payload yield x payload left behind x flight length (the full-payload-reduction case).

Two cases (section 7.4.2): **no payload reduction** -- the ETS mass is carried on top of the
payload and costs block fuel in flight (Table 7.9); **full payload reduction** -- the payload is
reduced by the ETS mass, the gross mass and so the flight fuel are unchanged, and the lost
payload costs revenue (Table 7.10). The thesis's Table 7.10 leaves the ground fuel saving out of
its balance; here it stays in (it is real in both cases) and :func:`cost_items` reports it.

All functions are pure and vectorised over per-movement arrays; prices come from
``fleets/economics.toml`` (:func:`load_prices`).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import InputError
from ..params import FLEETS_DIR, from_mapping, read_toml

#: litres per US gallon
L_PER_GAL = 3.785411784
#: km per NM
KM_PER_NM = 1.852

#: the two cases of section 7.4.2
CASES = ("no_payload_reduction", "full_payload_reduction")


@dataclass(frozen=True)
class FuelPrice:
    """``[fuel]``: Jet A price (Table 7.7) and density."""

    price_usd_per_gal: float
    density_kg_per_l: float
    source: str = ""

    @property
    def usd_per_kg(self) -> float:
        """Price per kilogram [US$/kg] = price per gallon / (3.785 L/gal x density)."""
        return self.price_usd_per_gal / (L_PER_GAL * self.density_kg_per_l)


@dataclass(frozen=True)
class TugCost:
    """``[tug]``: pushback tractor rent (Table 7.7)."""

    rate_usd_per_h: float
    lease_time_conventional_s: float
    source: str = ""


@dataclass(frozen=True)
class EngineCost:
    """``[engine]``: engine maintenance (Table 7.7, section 7.4.1, eq. 7.3)."""

    base_rate_usd_per_engine_h: float
    ets_warmup_s: float
    ets_cooldown_s: float
    cost_fraction_per_degc: float
    source: str = ""
    sources: dict | None = None


@dataclass(frozen=True)
class SeverityTable:
    """``[severity]``: engine maintenance severity factor over flight time [h]."""

    flight_time_h: tuple[float, ...]
    factor: tuple[float, ...]
    source: str = ""


@dataclass(frozen=True)
class WarmupTable:
    """``[warmup]``: take-off EGT-margin gain [degC] over warm-up time [s] (Figure 7.14)."""

    warmup_time_s: tuple[float, ...]
    egt_margin_gain_degc: tuple[float, ...]
    cold_start_fraction: float = 1.0
    source: str = ""


@dataclass(frozen=True)
class RateCost:
    """``[apu]``: hourly maintenance rate."""

    rate_usd_per_h: float
    source: str = ""


@dataclass(frozen=True)
class NoxCharge:
    """``[nox]``: NOx-related airport charge."""

    charge_usd_per_kg: float
    source: str = ""


@dataclass(frozen=True)
class PayloadYield:
    """``[payload]``: revenue per kg of payload and km flown."""

    yield_usd_per_kg_km: float
    source: str = ""


@dataclass(frozen=True)
class Prices:
    """All prices and rates of the cost model (one ``fleets/economics.toml``)."""

    fuel: FuelPrice
    tug: TugCost
    engine: EngineCost
    severity: SeverityTable
    warmup: WarmupTable
    apu: RateCost
    nox: NoxCharge
    payload: PayloadYield
    path: str = ""

    def severity_factor(self, flight_time_s: np.ndarray | float) -> np.ndarray:
        """Engine maintenance severity factor at the given flight time (clamped table)."""
        h = np.asarray(flight_time_s, dtype=float) / 3600.0
        return np.interp(h, self.severity.flight_time_h, self.severity.factor)

    def egt_margin_gain_degc(self, warmup_s: np.ndarray | float) -> np.ndarray:
        """Take-off EGT margin gain of a warm-up time, relative to 2 min (clamped table)."""
        return np.interp(
            np.asarray(warmup_s, dtype=float),
            self.warmup.warmup_time_s,
            self.warmup.egt_margin_gain_degc,
        )


_SECTIONS = {
    "fuel": FuelPrice,
    "tug": TugCost,
    "engine": EngineCost,
    "severity": SeverityTable,
    "warmup": WarmupTable,
    "apu": RateCost,
    "nox": NoxCharge,
    "payload": PayloadYield,
}


def load_prices(path: str | Path | None = None) -> Prices:
    """Read ``fleets/economics.toml`` (or ``path``) strictly into :class:`Prices`."""
    path = Path(path) if path is not None else FLEETS_DIR / "economics.toml"
    data = read_toml(path)
    unknown = sorted(set(data) - set(_SECTIONS))
    if unknown:
        raise InputError(f"unknown section(s) {', '.join(unknown)}", source=str(path))
    parts = {}
    for name, cls in _SECTIONS.items():
        if name not in data:
            raise InputError(f"section [{name}] missing", source=str(path))
        parts[name] = from_mapping(cls, data[name], where=f"{path.name} [{name}]")
    sev = parts["severity"]
    wu = parts["warmup"]
    for tab, x, y, xname in (
        (sev, sev.flight_time_h, sev.factor, "flight_time_h"),
        (wu, wu.warmup_time_s, wu.egt_margin_gain_degc, "warmup_time_s"),
    ):
        if len(x) != len(y) or len(x) < 2 or np.any(np.diff(x) <= 0):
            raise InputError(
                "table needs >= 2 strictly increasing points and equal lengths",
                source=str(path),
                field=xname,
            )
        del tab
    return Prices(**parts, path=str(path))


@dataclass(frozen=True)
class CostItems:
    """Cost differences ETS minus conventional twin, per movement [US$] (arrays).

    Attributes
    ----------
    fuel_usd : ground fuel + flight-phase penalty fuel, at the fuel price
    nox_charge_usd : NOx-related airport charge
    apu_maintenance_usd : APU running hours
    engine_maintenance_usd : engine running hours on the ground + warm-up effect
    tug_usd : pushback tractor rent
    payload_revenue_usd : revenue lost with the payload left behind
    case : "no_payload_reduction" or "full_payload_reduction"
    """

    fuel_usd: np.ndarray
    nox_charge_usd: np.ndarray
    apu_maintenance_usd: np.ndarray
    engine_maintenance_usd: np.ndarray
    tug_usd: np.ndarray
    payload_revenue_usd: np.ndarray
    case: str = CASES[0]

    #: the item names, in report order
    ITEMS = (
        "fuel_usd",
        "nox_charge_usd",
        "apu_maintenance_usd",
        "engine_maintenance_usd",
        "tug_usd",
        "payload_revenue_usd",
    )

    @property
    def balance_usd(self) -> np.ndarray:
        """Sum of all items [US$]; negative = the ETS saves money."""
        return sum(np.asarray(getattr(self, k), dtype=float) for k in self.ITEMS)

    def to_frame(self) -> pd.DataFrame:
        """One row per movement, one labelled column per item [US$] plus ``balance_usd``."""
        d = {k: np.atleast_1d(getattr(self, k)) for k in self.ITEMS}
        d["balance_usd"] = np.atleast_1d(self.balance_usd)
        return pd.DataFrame(d)

    def totals(self) -> dict[str, float]:
        """Item sums over all movements [US$]."""
        out = {k: float(np.sum(getattr(self, k))) for k in self.ITEMS}
        out["balance_usd"] = float(np.sum(self.balance_usd))
        return out


def engine_maintenance_usd(
    prices: Prices,
    *,
    delta_engine_time_s: np.ndarray | float,
    flight_time_s: np.ndarray | float,
    ets_warmup_s: np.ndarray | float,
    twin_warmup_s: np.ndarray | float,
    engine_count: np.ndarray | int = 2,
    leg_share: np.ndarray | float = 1.0,
) -> np.ndarray:
    """Engine maintenance cost difference [US$] (section 7.4.1, eq. 7.3).

    ``n_eng r SF(t_f) Δt_eng / 3600`` for the running hours on the ground (``Δt_eng`` per
    engine, negative on ETS aircraft) plus, for the warm-up before take-off,
    ``f_cold c_EGT (G(t_w,twin) - G(t_w,ETS)) n_eng r SF(t_f) t_f / 3600 x leg_share``
    (``leg_share`` = 1 by default: the warm-up happens once per flight, at its departure):
    the EGT-margin gain ``G`` lost by the shorter warm-up raises the flight's engine maintenance
    cost by ``c_EGT`` = 0.29 %/degC (eq. 7.3). ``SF`` is the severity factor at the flight time.
    Pass ``ets_warmup_s == twin_warmup_s`` (e.g. on arrivals) for no warm-up effect.
    """
    rate = prices.engine.base_rate_usd_per_engine_h
    sf = prices.severity_factor(flight_time_s)
    n = np.asarray(engine_count, dtype=float)
    running = n * rate * sf * np.asarray(delta_engine_time_s, dtype=float) / 3600.0
    lost_margin = prices.egt_margin_gain_degc(twin_warmup_s) - prices.egt_margin_gain_degc(
        ets_warmup_s
    )
    flight_cost = n * rate * sf * np.asarray(flight_time_s, dtype=float) / 3600.0
    warm = (
        prices.warmup.cold_start_fraction
        * prices.engine.cost_fraction_per_degc
        * lost_margin
        * flight_cost
        * np.asarray(leg_share, dtype=float)
    )
    return running + warm


def cost_items(
    prices: Prices,
    *,
    delta_ground_fuel_kg: np.ndarray | float,
    flight_penalty_fuel_kg: np.ndarray | float,
    delta_nox_kg: np.ndarray | float,
    delta_apu_time_s: np.ndarray | float,
    delta_engine_time_s: np.ndarray | float,
    delta_tug_time_s: np.ndarray | float,
    flight_time_s: np.ndarray | float,
    flight_length_nm: np.ndarray | float,
    ets_warmup_s: np.ndarray | float,
    twin_warmup_s: np.ndarray | float,
    payload_reduction_kg: np.ndarray | float = 0.0,
    engine_count: np.ndarray | int = 2,
    leg_share: np.ndarray | float = 1.0,
    case: str = CASES[0],
) -> CostItems:
    """Cost items of ETS movements against their conventional twins (Table 7.7 items).

    All ``delta_*`` are ETS minus twin. ``flight_penalty_fuel_kg`` is the block-fuel increase
    already attributed to this movement (zero in the full-payload-reduction case: the gross mass
    is unchanged). ``payload_reduction_kg`` is the payload left behind; its revenue loss over
    ``flight_length_nm`` is multiplied by ``leg_share`` (the fraction of the leg this movement
    carries: 1 for a whole mission as in section 7.5, 0.5 when a day at one airport holds only
    one of the leg's two movements). The warm-up effect on engine maintenance is not shared:
    it belongs to the departure (arrivals pass equal warm-up times, hence none). Everything
    broadcasts.
    """
    if case not in CASES:
        raise InputError(f"unknown cost case {case!r}; expected one of {', '.join(CASES)}")
    share = np.asarray(leg_share, dtype=float)
    fuel = prices.fuel.usd_per_kg * (
        np.asarray(delta_ground_fuel_kg, float) + np.asarray(flight_penalty_fuel_kg, float)
    )
    items = CostItems(
        fuel_usd=fuel,
        nox_charge_usd=prices.nox.charge_usd_per_kg * np.asarray(delta_nox_kg, float),
        apu_maintenance_usd=prices.apu.rate_usd_per_h * np.asarray(delta_apu_time_s, float) / 3600,
        engine_maintenance_usd=engine_maintenance_usd(
            prices,
            delta_engine_time_s=delta_engine_time_s,
            flight_time_s=flight_time_s,
            ets_warmup_s=ets_warmup_s,
            twin_warmup_s=twin_warmup_s,
            engine_count=engine_count,
        ),
        tug_usd=prices.tug.rate_usd_per_h * np.asarray(delta_tug_time_s, float) / 3600.0,
        payload_revenue_usd=prices.payload.yield_usd_per_kg_km
        * np.asarray(payload_reduction_kg, float)
        * np.asarray(flight_length_nm, float)
        * KM_PER_NM
        * share,
        case=case,
    )
    shape = np.broadcast_shapes(*(np.shape(getattr(items, k)) for k in CostItems.ITEMS))
    return CostItems(
        **{k: np.broadcast_to(getattr(items, k), shape).astype(float) for k in CostItems.ITEMS},
        case=case,
    )


def both_cases(
    prices: Prices,
    *,
    leg_penalty_fuel_kg: np.ndarray | float,
    ets_mass_kg: np.ndarray | float,
    leg_share: np.ndarray | float = 1.0,
    **ground,
) -> dict[str, CostItems]:
    """Cost items in both cases of section 7.4.2 (Tables 7.9 and 7.10).

    Parameters
    ----------
    leg_penalty_fuel_kg : array [kg]
        Block-fuel penalty of the whole leg with the ETS mass carried on top of the payload
        (:meth:`~etaxi_cosim.fleet.flight_penalty.PenaltyFit.penalty_kg`).
    ets_mass_kg : array [kg]
        Mass of the ETS, = payload left behind in the full-reduction case.
    leg_share : array
        Fraction of the leg attributed to the movement (see :func:`cost_items`).
    **ground
        The remaining keyword arguments of :func:`cost_items` (``delta_ground_fuel_kg``,
        ``delta_nox_kg``, times, ``flight_time_s``, ``flight_length_nm``, warm-up times ...).

    Returns
    -------
    dict
        ``{"no_payload_reduction": CostItems, "full_payload_reduction": CostItems}``
    """
    share = np.asarray(leg_share, dtype=float)
    return {
        CASES[0]: cost_items(
            prices,
            flight_penalty_fuel_kg=np.asarray(leg_penalty_fuel_kg, float) * share,
            payload_reduction_kg=0.0,
            leg_share=share,
            case=CASES[0],
            **ground,
        ),
        CASES[1]: cost_items(
            prices,
            flight_penalty_fuel_kg=0.0,
            payload_reduction_kg=ets_mass_kg,
            leg_share=share,
            case=CASES[1],
            **ground,
        ),
    }


def warmup_cost_balance_usd(
    prices: Prices,
    warmup_s: np.ndarray | float,
    flight_time_s: np.ndarray | float,
    *,
    reference_warmup_s: float = 900.0,
    idle_fuel_flow_kgps: float = 0.105,
    engine_count: int = 2,
) -> np.ndarray:
    """Cost of a warm-up time against a reference warm-up (section 7.4.1, Figure 7.15) [US$].

    Idle fuel of the warm-up difference (``n_eng x 0.105 kg/s``, the CFM56-5B average of
    section 7.4.1) at the fuel price, plus the maintenance change of the EGT-margin change
    (eq. 7.3) over the flight; running hours are left out, as in the thesis's Figure 7.15.
    Negative: the shorter warm-up is cheaper.
    """
    dt = np.asarray(warmup_s, dtype=float) - reference_warmup_s
    fuel = prices.fuel.usd_per_kg * engine_count * idle_fuel_flow_kgps * dt
    maint = engine_maintenance_usd(
        prices,
        delta_engine_time_s=0.0,
        flight_time_s=flight_time_s,
        ets_warmup_s=warmup_s,
        twin_warmup_s=reference_warmup_s,
        engine_count=engine_count,
    )
    return fuel + maint


def item_labels() -> dict[str, str]:
    """Human-readable labels of the cost items (report tables, Figure 7.17 style)."""
    return {
        "fuel_usd": "Fuel (ground + flight penalty)",
        "nox_charge_usd": "NOx airport charge",
        "apu_maintenance_usd": "APU maintenance",
        "engine_maintenance_usd": "Engine maintenance",
        "tug_usd": "Pushback tug",
        "payload_revenue_usd": "Payload revenue lost",
        "balance_usd": "Balance",
    }


__all__ = [
    "CASES",
    "CostItems",
    "Prices",
    "both_cases",
    "cost_items",
    "engine_maintenance_usd",
    "item_labels",
    "load_prices",
    "warmup_cost_balance_usd",
]

# keep dataclass field order importable for writers
COST_FIELDS = tuple(f.name for f in fields(CostItems) if f.name != "case")


def economic_break_even_nm(
    prices: Prices,
    fit,
    *,
    ets_mass_kg: np.ndarray,
    case: str = CASES[0],
    max_flight_length_nm: float | None = None,
    **ground,
) -> np.ndarray:
    """Flight length at which the operating-cost balance of a mission is zero [NM].

    The economic break-even of Figure 7.19: with ``ground`` the per-ETS-size mission ground
    differences of :func:`cost_items` (``delta_ground_fuel_kg``, ``delta_nox_kg``, times and
    warm-up times; no ``flight_length_nm``/``flight_time_s``), the balance is evaluated over the
    flight length with the fit's block-fuel penalty and generic-mission flight time, and its
    zero found by bisection (the balance grows with flight length). ``nan``: no length
    breaks even (costlier at any length); ``inf``: cheaper up to ``max_flight_length_nm``.
    """
    from .flight_penalty import bisect_increasing

    mass = np.asarray(ets_mass_kg, dtype=float)
    hi = max_flight_length_nm or 2.0 * fit.flight_length_range_nm[1]

    def balance(fl: np.ndarray) -> np.ndarray:
        penalty = fit.penalty_kg(fl, mass) if case == CASES[0] else 0.0
        c = cost_items(
            prices,
            flight_penalty_fuel_kg=penalty,
            payload_reduction_kg=mass if case == CASES[1] else 0.0,
            flight_length_nm=fl,
            flight_time_s=fit.flight_time_s(fl),
            case=case,
            **ground,
        )
        return c.balance_usd

    return bisect_increasing(balance, 1.0, hi, mass.shape)
