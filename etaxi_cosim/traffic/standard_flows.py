"""One-way standard taxi flows of an airport (``fleets/flows/<ICAO>.toml``).

A flow names a taxiway and the compass heading traffic on it keeps. An edge of that taxiway
whose chord points against the heading (negative dot product) is *against the flow*; the
router avoids such edges wherever another way exists, so that opposing streams use parallel
taxiways instead of meeting head-on (where the two-way reservation would make one wait).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import FLEETS_DIR, read_toml


@dataclass(frozen=True)
class Flow:
    """Traffic on ``taxiway`` keeps ``heading_deg`` (true, clockwise from north)."""

    taxiway: str
    heading_deg: float


def load_flows(icao: str, root=None) -> tuple[Flow, ...]:
    """The standard flows of an airport; none if it has no flows file."""
    path = (root or FLEETS_DIR) / "flows" / f"{icao.upper()}.toml"
    if not path.is_file():
        return ()
    data = read_toml(path)
    if not str(data.get("source", "")).strip():
        raise InputError("a flows file must name its 'source'", source=str(path))
    out = []
    for k, f in enumerate(data.get("flow", [])):
        try:
            out.append(Flow(str(f["taxiway"]), float(f["heading_deg"])))
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError(
                f"flow {k + 1}: needs taxiway and heading_deg ({exc})", source=str(path)
            ) from None
    return tuple(out)


def against_flow(shape: np.ndarray, heading_deg: float) -> bool:
    """Whether a polyline (x east, y north [m]) runs against a compass heading.

    >>> against_flow(np.array([[0.0, 0.0], [-100.0, -10.0]]), 250.0)
    False
    >>> against_flow(np.array([[0.0, 0.0], [100.0, 10.0]]), 250.0)
    True
    """
    p = np.asarray(shape, dtype=float).reshape(-1, 2)
    chord = p[-1] - p[0]
    h = math.radians(heading_deg)
    return float(chord[0] * math.sin(h) + chord[1] * math.cos(h)) < 0.0


def edges_against_flows(
    edge_taxiway: Mapping[str, str], edge_shape, flows: tuple[Flow, ...]
) -> set[str]:
    """Edges of flow taxiways that point against their flow.

    ``edge_shape(edge) -> (n, 2) array`` gives an edge's centre line.
    """
    by_tw = {f.taxiway: f for f in flows}
    return {
        e
        for e, tw in edge_taxiway.items()
        if tw in by_tw and against_flow(edge_shape(e), by_tw[tw].heading_deg)
    }
