"""Airline fleets: which aircraft type or tail carries which ETS variant (``fleets/airlines``).

File layout (every table names its ``source``)::

    [airline]
    source = "..."
    name = "HubAir"
    icao = "HBA"

    [types]            # aircraft type -> ETS variant of fleets/ets ("" = no ETS)
    source = "..."
    A320 = "ETS-1.0"

    [tails]            # registration -> ETS variant; overrides [types]
    source = "..."
    "D-AHBA" = "ETS-1.3"

A schedule row that names its own ETS variant overrides both (the day run decides that).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError, UnknownNameError
from ..params import FLEETS_DIR, available, data_file, read_toml


@dataclass(frozen=True)
class Airline:
    """An airline fleet's ETS assignment.

    Attributes
    ----------
    name, icao : str
    types : tuple of (type, variant)   ETS variant per aircraft type ("" = none)
    tails : tuple of (tail, variant)   ETS variant per registration, overriding the type
    source : str
    """

    name: str
    icao: str
    types: tuple[tuple[str, str], ...]
    tails: tuple[tuple[str, str], ...] = ()
    source: str = ""

    def ets_for(self, aircraft_type: str, tail: str = "") -> str:
        """ETS variant of an aircraft ("" = conventional): tail entry, else type entry."""
        tails = dict(self.tails)
        if tail and tail in tails:
            return tails[tail]
        return dict(self.types).get(aircraft_type, "")


def _assignment(table: dict, where: str, kind: str, root: Path | None) -> tuple:
    if not str(table.get("source", "")).strip():
        raise InputError("every table must name its 'source'", source=where)
    variants = set(available("ets", root))
    types = set(available("aircraft", root))
    out = []
    for key, variant in table.items():
        if key == "source":
            continue
        if not isinstance(variant, str):
            raise InputError(
                f"expected an ETS variant name, got {variant!r}", source=where, field=key
            )
        if variant and variant not in variants:
            raise UnknownNameError(
                f"unknown ETS variant '{variant}'; known: {', '.join(sorted(variants))}",
                source=where,
                field=key,
            )
        if kind == "types" and key not in types:
            raise UnknownNameError(
                f"unknown aircraft type '{key}'; known: {', '.join(sorted(types))}",
                source=where,
                field=key,
            )
        out.append((key, variant))
    return tuple(sorted(out))


def load_airline(name: str, root: Path | None = None) -> Airline:
    """Read ``fleets/airlines/<name>.toml`` strictly (unknown types/variants are errors)."""
    path = data_file("airlines", name, root)
    data = read_toml(path)
    where = f"airlines/{name}.toml"
    unknown = sorted(set(data) - {"airline", "types", "tails"})
    if unknown:
        raise InputError(f"unknown table(s) {', '.join(unknown)}", source=where)
    head = data.get("airline")
    if not head or not str(head.get("source", "")).strip():
        raise InputError("table [airline] with a 'source' is required", source=where)
    extra = sorted(set(head) - {"source", "name", "icao"})
    if extra:
        raise InputError(f"unknown key(s) {', '.join(extra)}", source=f"{where} [airline]")
    return Airline(
        name=str(head.get("name", name)),
        icao=str(head.get("icao", "")),
        types=_assignment(data.get("types", {"source": "none"}), f"{where} [types]", "types", root),
        tails=_assignment(data.get("tails", {"source": "none"}), f"{where} [tails]", "tails", root),
        source=str(head["source"]),
    )


def airlines(root: Path | None = None) -> list[str]:
    """Names of the airline fleet files."""
    return available("airlines", root or FLEETS_DIR)
