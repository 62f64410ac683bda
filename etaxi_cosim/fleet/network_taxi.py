"""The taxi legs of the section 7.5 flights taxied on the shipped airport networks.

Each leg of ``fleets/routes/ch7_legs.toml`` (LH908: taxi-out at EDDF, taxi-in at EGLL;
X32259: taxi-out at GCLP, taxi-in at EDDF) is run as a one-movement day: SUMO moves the
aircraft from stand to runway (or runway exit to stand) on the airport's network, then the
day run's own tasks give the ETS movement its optimal profile and onboard simulation
(:func:`etaxi_cosim.day.ets_movement_task`) and the conventional twin its idle-thrust taxi
along the SUMO trace (:func:`etaxi_cosim.day.conventional_task`), for every ETS size of
Table 7.8. No other traffic: the legs show what the networks and the models give, beside the
thesis's taxi fuel of Table 7.8.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import EtaxiError, InputError
from ..params import FLEETS_DIR, read_toml

#: ETS variant per lambda_A of Table 7.8 (``fleets/ets``).
VARIANTS = {0.8: "ETS-0.8", 1.0: "ETS-1.0", 1.3: "ETS-1.3"}
#: Payload of the section 7.5 flights [kg] (full payload, section 7.2.4).
PAYLOAD_KG = 16500.0


@dataclass(frozen=True)
class Leg:
    """One taxi leg of a section 7.5 flight."""

    flight: str
    kind: str  # departure | arrival
    airport: str
    stand: str
    runway: str
    source: str


def load_legs(path: Path | None = None) -> tuple[Leg, ...]:
    """The legs of ``fleets/routes/ch7_legs.toml`` (each names its source)."""
    path = path or FLEETS_DIR / "routes" / "ch7_legs.toml"
    data = read_toml(path)
    out = []
    for i, row in enumerate(data.get("leg", [])):
        try:
            leg = Leg(**row)
        except TypeError as exc:
            raise InputError(f"leg {i + 1}: {exc}", source=str(path)) from None
        if leg.kind not in ("departure", "arrival"):
            raise InputError(f"leg {i + 1}: kind must be departure or arrival", field="kind")
        out.append(leg)
    return tuple(out)


def _trace(leg: Leg, ets: str | None, flight_length_nm: float):
    """The leg's SUMO trace as a one-movement day (raises :class:`EtaxiError` on failure)."""
    from ..traffic.metadata import load_metadata
    from ..traffic.schedule import Movement
    from ..traffic.simulation import SimulationOptions, simulate_day

    m = Movement(
        flight_id=leg.flight,
        aircraft_type="A320",
        ets=ets,
        kind=leg.kind,
        time_s=10 * 3600.0,
        stand=leg.stand,
        runway=leg.runway,
        flight_length_nm=flight_length_nm,
        payload_kg=PAYLOAD_KG,
    )
    r = simulate_day(load_metadata(leg.airport), [m], SimulationOptions(seed=1))
    if not r.traces:
        reason = r.failures[0].reason if r.failures else "no trace"
        raise EtaxiError(f"{leg.flight} {leg.kind} at {leg.airport}: {reason}")
    return m, r.traces[0]


def taxi_leg_fuel(leg: Leg, flight_length_nm: float) -> dict:
    """Taxi fuel [kg] and times [s] of one leg: conventional twin and each ETS size.

    Returns a dict with ``length_m``, ``conventional`` and one entry per lambda_A, each with
    ``fuel_kg``, ``taxi_time_s`` and (ETS) ``overheated``.
    """
    from ..day import DayConfig, conventional_task, ets_movement_task, taxi_mass_kg

    # the day run's default per-movement options (nothing is written: no output folder used)
    settings = DayConfig(leg.airport, Path("-"), Path("-")).movement_settings()
    m, conv = _trace(leg, None, flight_length_nm)
    mass = taxi_mass_kg(m)
    twin = conventional_task(conv, settings, mass)["summary"]
    out: dict = {
        "airport": leg.airport,
        "stand": leg.stand,
        "runway": leg.runway,
        "length_m": float(conv.path_s_m[-1]),
        "conventional": {"fuel_kg": twin["fuel_kg"], "taxi_time_s": twin["taxi_time_s"]},
    }
    for lam, variant in VARIANTS.items():
        _, tr = _trace(leg, variant, flight_length_nm)
        rec = ets_movement_task(tr, settings, mass)["onboard"]["summary"]
        out[lam] = {
            "fuel_kg": rec["fuel_kg"],
            "taxi_time_s": rec["taxi_time_s"],
            "overheated": bool(rec["overheated"]),
        }
    return out


def network_table(flights):
    """Table 7.8 with the taxi phases taxied on the networks (one row per flight and ETS size).

    ``flights``: objects with ``name`` and ``flight_length_nm`` (the section 7.5 flights).
    Flight fuel: the A320 penalty fit (eqs. 7.1-7.2) at full payload with the ETS mass of
    Table 4.6. Difference: block fuel (taxi-out + flight + taxi-in) against the conventional
    aircraft on the same legs.
    """
    import numpy as np
    import pandas as pd

    from . import flight_penalty as fp
    from .reproduce import FULL_PAYLOAD_AW_KG, THESIS_7_8

    fit = fp.load_fit("A320")
    legs = load_legs()
    rows = []
    for f in flights:
        res = {}
        for leg in (x for x in legs if x.flight == f.name):
            res[leg.kind] = taxi_leg_fuel(leg, f.flight_length_nm)
        if set(res) != {"departure", "arrival"}:
            raise InputError(f"flight {f.name} needs a departure and an arrival leg")
        out, inn = res["departure"], res["arrival"]
        conv_total = 0.0
        for config in ("conventional", *VARIANTS):  # the conventional aircraft first
            mass = 0.0 if config == "conventional" else float(fp.ets_mass_kg(np.array([config]))[0])
            flight = float(fit.block_fuel_kg(f.flight_length_nm, FULL_PAYLOAD_AW_KG + mass))
            total = out[config]["fuel_kg"] + flight + inn[config]["fuel_kg"]
            if config == "conventional":
                conv_total = total
            thesis = THESIS_7_8[f.name][config]
            rows.append(
                {
                    "flight": f.name,
                    "configuration": config if config == "conventional" else f"ETS {config}",
                    "taxi_out": f"{out['airport']} {out['stand']}->{out['runway']}",
                    "taxi_out_m": out["length_m"],
                    "taxi_out_kg (network)": out[config]["fuel_kg"],
                    "taxi_out_kg (thesis)": thesis[0],
                    "taxi_in": f"{inn['airport']} {inn['runway']}->{inn['stand']}",
                    "taxi_in_m": inn["length_m"],
                    "taxi_in_kg (network)": inn[config]["fuel_kg"],
                    "taxi_in_kg (thesis)": thesis[2],
                    "flight_kg (ours, fit)": flight,
                    "overheated": bool(out[config].get("overheated", False))
                    or bool(inn[config].get("overheated", False)),
                    "difference_pct (network)": np.nan
                    if config == "conventional"
                    else 100.0 * (total / conv_total - 1.0),
                }
            )
    return pd.DataFrame(rows)
