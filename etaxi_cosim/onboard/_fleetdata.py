"""Reading single values from parameter sections another model owns.

A model loads its OWN sections strictly through :func:`etaxi_cosim.params.load_section`. Where it
only needs a few values of a section owned by someone else (``[geometry]``, ``[tyres]``,
``[identity]``), it borrows them here by name, so that keys added to that section later do not
break it; a missing or non-numeric key is still an :class:`~etaxi_cosim.errors.InputError`.
"""

from __future__ import annotations

from typing import Any

from ..errors import InputError
from ..params import data_file, read_toml


def borrow(kind: str, name: str, section: str, keys: tuple[str, ...]) -> dict[str, Any]:
    """Values of ``keys`` in ``[section]`` of ``fleets/<kind>/<name>.toml``.

    Numbers come back as ``float``, strings and integers unchanged.
    """
    path = data_file(kind, name)
    data = read_toml(path)
    where = f"{kind}/{name}.toml [{section}]"
    if section not in data:
        raise InputError(f"section [{section}] missing", source=str(path))
    block = data[section]
    out: dict[str, Any] = {}
    for key in keys:
        if key not in block:
            raise InputError("missing required key", source=where, field=key)
        value = block[key]
        if isinstance(value, bool):
            raise InputError(f"expected a number or name, got {value!r}", source=where, field=key)
        out[key] = float(value) if isinstance(value, float) else value
    return out


def borrow_float(kind: str, name: str, section: str, key: str) -> float:
    """One numeric value of another model's section (see :func:`borrow`)."""
    value = borrow(kind, name, section, (key,))[key]
    if not isinstance(value, (int, float)):
        where = f"{kind}/{name}.toml [{section}]"
        raise InputError(f"expected a number, got {value!r}", source=where, field=key)
    return float(value)


def check_numbers(
    obj: Any,
    where: str,
    *,
    positive: tuple[str, ...] = (),
    nonnegative: tuple[str, ...] = (),
) -> None:
    """Reject non-finite numbers in a parameter record, and signs that make no physical sense.

    Parameters
    ----------
    obj : dataclass instance
        Loaded parameter record.
    where : str
        Origin for the message (``"aircraft/A320.toml [rolling]"``).
    positive, nonnegative : tuple of str
        Fields that must be > 0 respectively >= 0.
    """
    import dataclasses
    import math

    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, float) and not math.isfinite(v):
            raise InputError(f"must be a finite number, got {v!r}", source=where, field=f.name)
    for name in positive:
        if not getattr(obj, name) > 0:
            raise InputError(
                f"must be positive, got {getattr(obj, name)!r}", source=where, field=name
            )
    for name in nonnegative:
        if not getattr(obj, name) >= 0:
            raise InputError(
                f"must not be negative, got {getattr(obj, name)!r}", source=where, field=name
            )
