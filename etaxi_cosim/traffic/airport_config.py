"""The project's own data about an airport network: ``sumo_nets/<ICAO>/airport.toml``.

It holds what the source files do not: the runway configuration in use and the documented
repairs of the source network. Every entry names its source or reason. Layout::

    source = "what this file is based on"

    [operations]                      # runway configuration in use
    departure_runways = ["18", "25C"]
    arrival_runways = ["25L", "25C"]
    source = "why these runways"

    [[repairs]]                       # applied in order before the runways are integrated
    action = "remove"                 # remove | add (a two-way arc, or one_way = true)
    begin = "466"                     # source node indices
    end = "287"
    taxiway = ""                      # designator of an added arc
    pushback = false                  # added arc is a stand access (pushback) arc
    reason = "why"

    [[repairs]]
    action = "pushback_end"           # the pushback of stand `stand` ends at node `end`
    stand = "S403"
    end = "197"
    reason = "why"
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..params import SUMO_NETS_DIR, read_toml


@dataclass(frozen=True)
class RepairEntry:
    """One documented repair."""

    action: str
    begin: str = ""
    end: str = ""
    taxiway: str = ""
    pushback: bool = False
    one_way: bool = False
    stand: str = ""
    reason: str = ""


@dataclass(frozen=True)
class AirportConfig:
    """Runway configuration and repairs of one airport."""

    departure_runways: tuple[str, ...] = ()
    arrival_runways: tuple[str, ...] = ()
    operations_source: str = ""
    repairs: tuple[RepairEntry, ...] = ()
    path: str = ""


_OPS_KEYS = {"departure_runways", "arrival_runways", "source"}
_REPAIR_KEYS = {"action", "begin", "end", "taxiway", "pushback", "one_way", "stand", "reason"}


def load_airport_config(path: str | Path) -> AirportConfig:
    """Read an ``airport.toml``; unknown keys and repairs without a reason are errors."""
    path = Path(path)
    doc = read_toml(path)
    where = str(path)
    unknown = set(doc) - {"source", "operations", "repairs"}
    if unknown:
        raise InputError(f"unknown keys {sorted(unknown)}", source=where)
    if not isinstance(doc.get("source"), str):
        raise InputError("missing 'source' string", source=where, field="source")
    ops = doc.get("operations", {})
    bad = set(ops) - _OPS_KEYS
    if bad:
        raise InputError(f"unknown keys {sorted(bad)}", source=where, field="operations")
    repairs = []
    for k, r in enumerate(doc.get("repairs", []), start=1):
        bad = set(r) - _REPAIR_KEYS
        if bad:
            raise InputError(f"repair {k}: unknown keys {sorted(bad)}", source=where)
        if not str(r.get("reason", "")).strip():
            raise InputError(f"repair {k} gives no reason", source=where, field="reason")
        if r.get("action") not in ("add", "remove", "pushback_end"):
            raise InputError(
                f"repair {k}: action must be add, remove or pushback_end", source=where
            )
        repairs.append(
            RepairEntry(
                **{
                    key: (str(v) if isinstance(v, int | float) and not isinstance(v, bool) else v)
                    for key, v in r.items()
                }
            )
        )
    return AirportConfig(
        departure_runways=tuple(str(x) for x in ops.get("departure_runways", ())),
        arrival_runways=tuple(str(x) for x in ops.get("arrival_runways", ())),
        operations_source=str(ops.get("source", "")),
        repairs=tuple(repairs),
        path=where,
    )


def shipped_config_path(icao: str) -> Path:
    """``sumo_nets/<ICAO>/airport.toml`` of the repository."""
    return SUMO_NETS_DIR / icao.upper() / "airport.toml"
