"""Loading of parameter files from ``fleets/`` into frozen dataclasses.

Parameter files are TOML. A file holds named sections (``[geometry]``, ``[tyres]``, ...); each
section maps onto one frozen dataclass owned by the model that uses it, and **must** carry a
``source`` string (thesis table, ICAO databank, or ``"assumed: why"``). A section may also hold
a ``sources`` table giving a source per key where they differ. Keys carry their units
(``mass_kg``, ``rated_torque_nm``). A key the dataclass does not know, or a missing key
without default, is an :class:`~etaxi_cosim.errors.InputError` -- never a silent default.

Layout of ``fleets/``::

    fleets/aircraft/<TYPE>.toml    aircraft types (A320, A319, A321, B738, ...)
    fleets/ets/<VARIANT>.toml      ETS variants (motor, converters, scaling lambda_A)
    fleets/apu/<NAME>.toml         APU-generator models
    fleets/...                     schedules, airline fleets, routes

Example
-------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Demo:
...     mass_kg: float
...     source: str = ""
>>> from_mapping(Demo, {"mass_kg": 1, "source": "assumed: demo"}, where="demo").mass_kg
1.0
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import tomllib
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

from .errors import InputError, UnknownNameError

T = TypeVar("T")

#: Root of the data files shipped with the repository.
REPO_ROOT = Path(__file__).resolve().parent.parent
FLEETS_DIR = REPO_ROOT / "fleets"
SUMO_NETS_DIR = REPO_ROOT / "sumo_nets"

_META_KEYS = {"source", "sources"}


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file, turning syntax errors into :class:`InputError`.

    Parsed documents are kept per file (by path, size and modification time: an edited file
    is read again), and each call returns its own deep copy: a day's worker reads the same
    fleet files for every movement.
    """
    path = Path(path)
    try:
        st = path.stat()
        doc = _parse_toml(str(path.resolve()), st.st_size, st.st_mtime_ns)
    except FileNotFoundError as exc:
        raise InputError("file not found", source=str(path)) from exc
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"invalid TOML: {exc}", source=str(path)) from exc
    return copy.deepcopy(doc)


@functools.lru_cache(maxsize=256)
def _parse_toml(path: str, size: int, mtime_ns: int) -> dict[str, Any]:
    """The parsed document of ``path`` at this size and modification time (kept)."""
    with open(path, "rb") as fh:
        return tomllib.load(fh)


def _coerce(value: Any, annotation: Any, where: str, key: str) -> Any:
    """Coerce a TOML value to the dataclass field type (int -> float, list -> tuple)."""
    origin = typing.get_origin(annotation)
    if annotation is float or annotation == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"expected a number, got {value!r}", source=where, field=key)
        return float(value)
    if annotation is int or annotation == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(f"expected an integer, got {value!r}", source=where, field=key)
        return value
    if annotation is bool or annotation == "bool":
        if not isinstance(value, bool):
            raise InputError(f"expected true/false, got {value!r}", source=where, field=key)
        return value
    if annotation is str or annotation == "str":
        if not isinstance(value, str):
            raise InputError(f"expected a string, got {value!r}", source=where, field=key)
        return value
    if origin is tuple:
        args = typing.get_args(annotation)
        inner = args[0] if args else Any
        if not isinstance(value, list):
            raise InputError(f"expected a list, got {value!r}", source=where, field=key)
        return tuple(_coerce(v, inner, where, key) for v in value)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        if value is None:
            return None
        return _coerce(value, args[0], where, key) if len(args) == 1 else value
    return value


def from_mapping(cls: type[T], data: dict[str, Any], *, where: str) -> T:
    """Build the frozen dataclass ``cls`` from ``data``, strictly.

    Parameters
    ----------
    cls : dataclass type
        Target type. A field named ``source`` receives the section's source string.
    data : dict
        The TOML section.
    where : str
        Human-readable origin for error messages (``"fleets/aircraft/A320.toml [tyres]"``).
    """
    if not dataclasses.is_dataclass(cls):
        raise TypeError(f"{cls!r} is not a dataclass")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields) - _META_KEYS)
    if unknown:
        raise InputError(
            f"unknown key(s) {', '.join(unknown)}; expected some of {', '.join(sorted(fields))}",
            source=where,
        )
    if "source" not in data or not str(data["source"]).strip():
        raise InputError("every parameter section must name its 'source'", source=where)
    kwargs: dict[str, Any] = {}
    for name, f in fields.items():
        if name in data:
            kwargs[name] = _coerce(data[name], hints[name], where, name)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise InputError("missing required key", source=where, field=name)
    return cls(**kwargs)


def data_file(kind: str, name: str, root: Path | None = None) -> Path:
    """Path of ``fleets/<kind>/<name>.toml``; :class:`UnknownNameError` if absent."""
    base = (root or FLEETS_DIR) / kind
    path = base / f"{name}.toml"
    if not path.is_file():
        known = sorted(p.stem for p in base.glob("*.toml")) if base.is_dir() else []
        raise UnknownNameError(
            f"unknown {kind} '{name}'; known: {', '.join(known) or 'none'}", field=kind
        )
    return path


def available(kind: str, root: Path | None = None) -> list[str]:
    """Names of the data files of one kind (e.g. all aircraft types)."""
    base = (root or FLEETS_DIR) / kind
    return sorted(p.stem for p in base.glob("*.toml")) if base.is_dir() else []


def load_section(kind: str, name: str, section: str, cls: type[T], root: Path | None = None) -> T:
    """Load section ``section`` of ``fleets/<kind>/<name>.toml`` into ``cls``.

    >>> load_section("aircraft", "A320", "mass", dict)  # doctest: +SKIP
    """
    path = data_file(kind, name, root)
    data = read_toml(path)
    try:
        block = data[section]
    except KeyError as exc:
        raise InputError(f"section [{section}] missing", source=str(path)) from exc
    return from_mapping(cls, block, where=f"{kind}/{name}.toml [{section}]")
