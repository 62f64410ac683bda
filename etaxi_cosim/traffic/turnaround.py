"""Turnarounds: where a driven polyline turns back on itself within a few metres.

SUMO's routes may turn round through a chain of very short junction lanes and edges (a U-turn
within a few metres) even with ``--no-turnarounds``; no aircraft can follow that on a taxiway
(turn pads need radii of some 20 m). Planning such routes again without the edges concerned
was tried: on the EDDF network nearly all are unavoidable -- stands reachable only that way
under the one-way flows (the schematic network joins some stand links to a taxiway node at a
hairpin, hundreds of metres past the stand). SUMO drives them; the day run's movement paths
put a turn-round loop in place of each forward turnaround (:func:`turn_round_loops`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError

#: Largest change of direction within :data:`WINDOW_M` that is still a turn [deg].
MAX_TURN_DEG = 150.0
#: Chord length over which a turnaround is looked for [m].
WINDOW_M = 10.0
#: A turn through more than a half circle within this chord length is a turnaround too [m]
#: (assumed: a 180 deg turn at the movement paths' smallest radius, 25 m, takes 79 m of
#: arc; GCLP's routes turn through 215 deg within 44 m, which the smoothing cannot follow)
LONG_WINDOW_M = 50.0
#: Radius of the arcs of a turn-round loop [m] (assumed: above the movement paths' smallest
#: radius, 25 m, with room for the smoothing, which tightens a circle a little; an A320 turns
#: round on about 23 m of pavement width, so the loop is a generous stand-in for a turn pad)
LOOP_RADIUS_M = 30.0
#: Smoothing length of a loop in a movement path [m] (the path's own, up to 60 m, would flatten
#: the loop's 30 m arcs; at 10 m they keep 99 % of their radius)
LOOP_SMOOTHING_M = 10.0
#: Spacing of the vertices of a turn-round loop [m].
LOOP_STEP_M = 2.0
#: Length of polyline before the tip over which the approach direction is measured [m].
APPROACH_M = 20.0


def find_turnaround(x, y, reverse=None) -> tuple[int, float, float] | None:
    """The first turnaround of a polyline, or ``None``.

    Changes of direction at cusps (where ``reverse`` flips: pushback ends) are legitimate and
    not counted. A turnaround is a chain of short segments whose directions reverse within
    :data:`WINDOW_M`, or turn through more than a half circle within :data:`LONG_WINDOW_M`;
    a single sharp vertex between long segments is left to the smoothing, like any corner.

    Returns
    -------
    (vertex, angle_deg, within_m)
        Index of the polyline vertex where the reversal completes, the total change of
        direction, and the chord length over which it happens.
    """
    hit = _first_turnaround(x, y, reverse)
    if hit is None:
        return None
    _, vertex, turn, within = hit
    return vertex, math.degrees(abs(turn)), within


def _first_turnaround(x, y, reverse=None) -> tuple[int, int, float, float] | None:
    """``(first_vertex, vertex, signed_turn_rad, within_m)`` of the first turnaround: the
    reversal runs from the segment starting at ``first_vertex`` to the one starting at
    ``vertex`` (see :func:`find_turnaround`; the turn is positive counter-clockwise)."""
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
    for k in range(idx.size):
        for length, limit in ((WINDOW_M, math.radians(MAX_TURN_DEG)), (LONG_WINDOW_M, math.pi)):
            j = int(np.searchsorted(start, start[k] + length, side="right"))
            window = np.abs(cum[k:j] - cum[k])
            if window.size and window.max() > limit:
                m = k + int(np.argmax(window))
                within = float(start[m] - start[min(k + 1, m)])
                return int(idx[k]), int(idx[m]), float(cum[m] - cum[k]), within
    return None


@dataclass(frozen=True)
class TurnRounds:
    """A driven polyline with a turn-round loop in place of each forward turnaround.

    Attributes
    ----------
    x_m, y_m : ndarray
        Vertices of the polyline with its loops [m].
    reverse : ndarray of bool
        Per vertex: the segment leaving it is driven backwards (loop segments are not).
    s_m : ndarray
        Position of each vertex along the looped polyline [m], in the measure of the given
        ``s_m`` (SUMO's along its route) plus the lengths of the loops before it.
    loops : tuple of (at_m, length_m)
        Each loop's place in the given measure (where the route turned back) and its length.
    """

    x_m: np.ndarray
    y_m: np.ndarray
    reverse: np.ndarray
    s_m: np.ndarray
    loops: tuple[tuple[float, float], ...] = ()

    def looped_s(self, s_m) -> np.ndarray:
        """Positions ``s_m`` of the given measure on the looped polyline (:func:`looped_position`)."""
        return looped_position(s_m, self.loops)

    def loop_spans(self) -> list[tuple[float, float]]:
        """Where each loop starts and ends on the looped polyline (its measure) [m]."""
        out, before = [], 0.0
        for at, length in self.loops:
            out.append((at + before, at + before + length))
            before += length
        return out


def looped_position(s_m, loops) -> np.ndarray:
    """Route positions ``s_m`` [m] on the route with its turn-round ``loops`` (``(at_m,
    length_m)`` each, see :class:`TurnRounds`): a position at a loop's place is its start."""
    s = np.asarray(s_m, dtype=float)
    out = s.copy()
    for at, length in loops:
        out = out + np.where(s > at, length, 0.0)
    return out


def route_position(s_looped_m, loops) -> np.ndarray:
    """Inverse of :func:`looped_position`: a position on a loop is its place on the route
    (a route without the loop waits there while the loop is driven)."""
    q = np.asarray(s_looped_m, dtype=float)
    out = q.copy()
    before = 0.0
    for at, length in loops:
        out = out - np.clip(q - (at + before), 0.0, length)
        before += length
    return out


def _arc(x0: float, y0: float, heading: float, kappa: float, length: float, step: float):
    """Points of an arc of constant curvature ``kappa`` from ``(x0, y0)`` at ``heading``
    (the start point excluded), and the heading at its end."""
    n = max(2, int(math.ceil(length / step)))
    s = np.linspace(0.0, length, n + 1)[1:]
    th = heading + kappa * s
    x = x0 + (np.sin(th) - math.sin(heading)) / kappa
    y = y0 - (np.cos(th) - math.cos(heading)) / kappa
    return x, y, heading + kappa * length


def balloon_loop(
    x0: float, y0: float, heading: float, sense: float, radius_m: float = LOOP_RADIUS_M
) -> tuple[np.ndarray, np.ndarray]:
    """A balloon loop from ``(x0, y0)`` heading ``heading`` back to the same point heading the
    other way: arcs of 60 deg one way, 300 deg the other and 60 deg back, all of
    ``radius_m``, the 300 deg one turning to ``sense`` (+1 left, -1 right). Its length is
    7 pi R / 3; it reaches 2.73 R ahead of the point and R to either side.

    Returns the loop's vertices after the start, its last one the start point again.
    """
    sign = 1.0 if sense >= 0 else -1.0
    xs, ys = [], []
    x, y, h = float(x0), float(y0), float(heading)
    for turn in (-sign * math.pi / 3, sign * 5 * math.pi / 3, -sign * math.pi / 3):
        ax, ay, h = _arc(
            x, y, h, math.copysign(1.0 / radius_m, turn), abs(turn) * radius_m, LOOP_STEP_M
        )
        xs.append(ax)
        ys.append(ay)
        x, y = float(ax[-1]), float(ay[-1])
    lx, ly = np.concatenate(xs), np.concatenate(ys)
    lx[-1], ly[-1] = x0, y0  # closes up to rounding
    return lx, ly


def turn_round_loops(
    x, y, reverse=None, s_m=None, *, radius_m: float = LOOP_RADIUS_M, source: str = "polyline"
) -> TurnRounds:
    """The polyline with a balloon loop (:func:`balloon_loop`) in place of each turnaround.

    At a forward turnaround (:func:`find_turnaround`) the aircraft drives on to the tip of
    the U-turn -- the vertex of the reversal farthest along the approach direction, measured
    over the last :data:`APPROACH_M` before it -- turns round there on the loop and drives
    back along the route. The loop turns the way the route turned (a route that turned back
    to the left has a loop whose long arc turns left).

    ``reverse`` flags the segment leaving each vertex as driven backwards (pushback legs);
    ``s_m``: the vertices' positions along the route (default: the chord lengths).

    Raises
    ------
    InputError
        A turnaround within a pushback leg (a reversal driven backwards, which no loop
        replaces), naming the position and the angle.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    rev = np.zeros(x.size, dtype=bool) if reverse is None else np.asarray(reverse, dtype=bool)
    if s_m is None:
        s_m = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    s = np.asarray(s_m, dtype=float)
    loops: list[tuple[float, float]] = []
    shift = 0.0
    parts_x, parts_y, parts_rev, parts_s = [], [], [], []
    while True:
        hit = _first_turnaround(x, y, rev)
        if hit is None:
            break
        first, last, turn, within = hit
        if rev[first : last + 1].any():
            raise InputError(
                f"the SUMO route turns back by {math.degrees(abs(turn)):.0f} deg within "
                f"{within:.0f} m at s = {s[last]:.0f} m on a pushback leg (no aircraft can be "
                "pushed that way)",
                source=source,
            )
        # the approach direction: over the last APPROACH_M of polyline before the reversal
        chord = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
        c_back = max(chord[first + 1] - APPROACH_M, 0.0)
        bx, by = np.interp(c_back, chord, x), np.interp(c_back, chord, y)
        ux, uy = x[first + 1] - bx, y[first + 1] - by
        norm = math.hypot(ux, uy)
        if norm < 1e-9:
            ux, uy, norm = x[first + 1] - x[first], y[first + 1] - y[first], 1.0
        ux, uy = ux / norm, uy / norm
        cand = np.arange(first + 1, last + 1)
        tip = int(cand[np.argmax((x[cand] - x[first + 1]) * ux + (y[cand] - y[first + 1]) * uy)])
        lx, ly = balloon_loop(x[tip], y[tip], math.atan2(uy, ux), turn, radius_m)
        length = 7.0 * math.pi * radius_m / 3.0
        loops.append((float(s[tip]), length))
        # the loop's vertices from the tip (exclusive) back to it (exclusive: the rest of the
        # polyline starts there), at their chord positions scaled onto the arcs' length
        cx, cy = np.concatenate([[x[tip]], lx]), np.concatenate([[y[tip]], ly])
        ds = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(cx), np.diff(cy)))])
        ds = ds * (length / ds[-1])
        parts_x.append(np.concatenate([x[: tip + 1], lx[:-1]]))
        parts_y.append(np.concatenate([y[: tip + 1], ly[:-1]]))
        parts_rev.append(np.concatenate([rev[: tip + 1], np.zeros(lx.size - 1, dtype=bool)]))
        parts_s.append(np.concatenate([s[: tip + 1] + shift, s[tip] + shift + ds[1:-1]]))
        shift += length
        x, y, rev, s = x[tip:], y[tip:], rev[tip:], s[tip:]
    parts_x.append(x)
    parts_y.append(y)
    parts_rev.append(rev)
    parts_s.append(s + shift)
    return TurnRounds(
        np.concatenate(parts_x),
        np.concatenate(parts_y),
        np.concatenate(parts_rev),
        np.concatenate(parts_s),
        tuple(loops),
    )
