"""Turnarounds: where a driven polyline turns back on itself within a few metres.

SUMO's routes may turn round through a chain of very short junction lanes and edges (a U-turn
within a few metres) even with ``--no-turnarounds``; no aircraft can follow that on a taxiway
(turn pads need radii of some 20 m). The day run refuses a path with one. (Planning such
routes again without the edges concerned was tried: on the EDDF network nearly all are
unavoidable -- stands reachable only that way under the one-way flows.)
"""

from __future__ import annotations

import math

import numpy as np

#: Largest change of direction within :data:`WINDOW_M` that is still a turn [deg].
MAX_TURN_DEG = 150.0
#: Chord length over which a turnaround is looked for [m].
WINDOW_M = 10.0


def find_turnaround(x, y, reverse=None) -> tuple[int, float, float] | None:
    """The first turnaround of a polyline, or ``None``.

    Changes of direction at cusps (where ``reverse`` flips: pushback ends) are legitimate and
    not counted. A turnaround is a chain of short segments whose directions reverse within
    :data:`WINDOW_M`; a single sharp vertex between long segments is left to the smoothing,
    like any corner.

    Returns
    -------
    (vertex, angle_deg, within_m)
        Index of the polyline vertex where the reversal completes, the total change of
        direction, and the chord length over which it happens.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    rev = np.zeros(x.size, dtype=bool) if reverse is None else np.asarray(reverse, dtype=bool)
    dx, dy = np.diff(x), np.diff(y)
    seg = np.hypot(dx, dy)
    keep = seg > 1e-6
    if keep.sum() < 2:
        return None
    idx = np.flatnonzero(keep)
    head = np.arctan2(dy[idx], dx[idx])
    seg_rev = rev[idx]
    chord = np.concatenate([[0.0], np.cumsum(seg)])
    start = chord[idx]
    turn = np.angle(np.exp(1j * np.diff(head)))
    turn[seg_rev[1:] != seg_rev[:-1]] = 0.0  # cusps
    cum = np.concatenate([[0.0], np.cumsum(turn)])  # direction of each segment from the first
    limit = math.radians(MAX_TURN_DEG)
    for k in range(idx.size):
        j = int(np.searchsorted(start, start[k] + WINDOW_M, side="right"))
        window = np.abs(cum[k:j] - cum[k])
        if window.size and window.max() > limit:
            m = k + int(np.argmax(window))
            within = float(start[m] - start[min(k + 1, m)])
            return int(idx[m]), math.degrees(float(window.max())), within
    return None
