"""Discretised taxi paths (thesis section 5.6.1): the ``Path`` contract shared by all layers.

A :class:`Path` is a sequence of nodes along the ground track of the aircraft's centre of gravity,
indexed by the path position ``s_m`` (eq. 5.53). Every array has one value per node.

Conventions
-----------
* ``x_m``, ``y_m``: planar coordinates [m] of a right-handed frame seen from above (y is x turned
  90 deg counter-clockwise, e.g. SUMO's x = east, y = north); ``heading_rad`` is the **direction of
  travel** (course), the angle from the x axis, counter-clockwise positive, so left turns have
  positive curvature as in Table 5.1. (The thesis draws x = north, y = east, the mirror image of
  this frame; its sign rule for curves -- R > 0 is a left turn -- is the one kept here.)
* ``curvature_1pm`` = d(heading)/ds [1/m] of the travelled track (positive = left turn as seen in
  the direction of travel), ``dcurvature_1pm2`` = d(curvature)/ds [1/m^2].
* ``reverse``: True on nodes of pushback legs. There the aircraft moves tail first: its body yaw
  is ``heading_rad + pi`` (:attr:`Path.body_yaw_rad`). At a change of direction the travelled
  heading jumps by pi (a cusp) and the node is a stop.
* ``speed_limit_mps`` is a magnitude (> 0) whatever the direction; stops carry the thesis's
  quasi-zero limit of 0.1 m/s (section 5.6.1, "Zero speed").
* ``stops``: ``(s_m, duration_s)`` pairs at nodes; ``min_times``: ``(s_m, t_min_s)`` pairs, the
  earliest time the node may be passed, measured from the route start (section 5.5.1);
  ``waypoints``: ``(name, s_m)`` pairs (holding points, stands, element ends).

Pushback legs are handled as in section 5.6.1 / Figure 5.20 by :meth:`Path.forward_equivalent`,
which mirrors each reverse leg about the axis through its reversal point perpendicular to the
forward track. The mirror image has the opposite curvature, so the forward-driven equivalent keeps
the steering direction; the optimiser uses its curvature (``curvature_1pm`` with the sign flipped on
reverse nodes) and exporters flip the sign of speed and torque there (section 5.6.4).

Two constructors:

* :func:`path_from_route_table` -- a CSV of route elements in the shape of Table 5.1, with
  clothoid transitions (eqs. 5.44-5.52).
* :func:`path_from_polyline` -- a polyline (e.g. a SUMO lane shape), smoothed by a cubic smoothing
  spline so heading, curvature and its derivative carry no spikes at the polyline's vertices.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path as FsPath

import numpy as np
from scipy.integrate import cumulative_simpson

from .errors import InputError

#: quasi-zero speed limit at stops, start and end of a route [m/s] (thesis section 5.6.1)
STOP_SPEED_MPS = 0.1
#: tolerance for placing a position on a node [m]
_NODE_TOL_M = 1e-6
#: Curvature below which :meth:`Path.thinned` counts a node as on a straight [1/m] (radius
#: above 2 km; assumed: the thesis discretises straights coarser than corners and their
#: transitions, 20 m against 2 m in Table 5.1)
STRAIGHT_CURVATURE_1PM = 5e-4
#: :meth:`Path.thinned` keeps the finer grid this close to starts, stops and minimum-time nodes
#: [m] (assumed: an A320 accelerates from rest to taxi speed within about 100 m)
FINE_NEAR_M = 100.0

_ARRAY_FIELDS = (
    "s_m",
    "x_m",
    "y_m",
    "heading_rad",
    "curvature_1pm",
    "dcurvature_1pm2",
    "speed_limit_mps",
    "reverse",
)


@dataclass(frozen=True, eq=False)
class Path:
    """A discretised taxi path (thesis eq. 5.38, 5.53).

    Attributes
    ----------
    s_m : ndarray [m]
        Path position of each node, strictly increasing, starting at 0.
    x_m, y_m : ndarray [m]
        Node coordinates of the centre of gravity.
    heading_rad : ndarray [rad]
        Direction of travel (course) at the node, unwrapped.
    curvature_1pm : ndarray [1/m]
        d(heading)/ds; positive = left turn in the direction of travel.
    dcurvature_1pm2 : ndarray [1/m^2]
        d(curvature)/ds at the node (mean of the adjacent segment slopes).
    speed_limit_mps : ndarray [m/s]
        Upper bound of the speed magnitude at the node (> 0).
    reverse : ndarray of bool
        True on pushback nodes (travel tail first).
    stops : tuple of (s_m, duration_s)
        Planned stops at nodes; the speed limit there is :data:`STOP_SPEED_MPS`.
    min_times : tuple of (s_m, t_min_s)
        Minimum passing times from the route start, in increasing order of s and t.
    waypoints : tuple of (name, s_m)
        Named positions (element ends, holding points, stands).
    source : str
        Where the path came from (file name), for error messages.
    """

    s_m: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    heading_rad: np.ndarray
    curvature_1pm: np.ndarray
    dcurvature_1pm2: np.ndarray
    speed_limit_mps: np.ndarray
    reverse: np.ndarray
    stops: tuple[tuple[float, float], ...] = ()
    min_times: tuple[tuple[float, float], ...] = ()
    waypoints: tuple[tuple[str, float], ...] = ()
    source: str = field(default="path")

    def __post_init__(self) -> None:
        n = None
        for name in _ARRAY_FIELDS:
            dtype = bool if name == "reverse" else float
            arr = np.array(getattr(self, name), dtype=dtype)
            if arr.ndim != 1:
                raise InputError(f"{name} must be one-dimensional", source=self.source)
            n = arr.size if n is None else n
            if arr.size != n:
                raise InputError(
                    f"{name} has {arr.size} values, s_m has {n}", source=self.source, field=name
                )
            if dtype is float and not np.all(np.isfinite(arr)):
                k = int(np.flatnonzero(~np.isfinite(arr))[0])
                raise InputError(f"{name} is not finite at node {k}", source=self.source)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        if n is None or n < 2:
            raise InputError("a path needs at least two nodes", source=self.source)
        if abs(self.s_m[0]) > _NODE_TOL_M or np.any(np.diff(self.s_m) <= 0):
            raise InputError("s_m must start at 0 and increase strictly", source=self.source)
        if np.any(self.speed_limit_mps <= 0):
            k = int(np.flatnonzero(self.speed_limit_mps <= 0)[0])
            raise InputError(
                f"speed limit must be positive (node {k}, s = {self.s_m[k]:.1f} m)",
                source=self.source,
                field="speed_limit_mps",
            )
        object.__setattr__(self, "stops", tuple((float(s), float(d)) for s, d in self.stops))
        object.__setattr__(
            self, "min_times", tuple((float(s), float(t)) for s, t in self.min_times)
        )
        object.__setattr__(
            self, "waypoints", tuple((str(n_), float(s)) for n_, s in self.waypoints)
        )
        for s, d in self.stops:
            self.node_index(s, what="stop")
            if not (math.isfinite(d) and d >= 0):
                raise InputError(
                    f"stop duration {d} at s = {s:.1f} m must be >= 0", source=self.source
                )
        last_s, last_t = -1.0, -math.inf
        for s, t in self.min_times:
            self.node_index(s, what="minimum time")
            if not (math.isfinite(t) and t >= 0):
                raise InputError(
                    f"minimum time {t} at s = {s:.1f} m must be >= 0", source=self.source
                )
            if s <= last_s or t <= last_t:
                raise InputError(
                    f"minimum times out of order: {t:g} s at s = {s:.1f} m follows {last_t:g} s "
                    f"at s = {last_s:.1f} m (both must increase along the route)",
                    source=self.source,
                    field="min_time_s",
                )
            last_s, last_t = s, t

    # ------------------------------------------------------------------ derived quantities
    @property
    def n_nodes(self) -> int:
        """Number of nodes."""
        return int(self.s_m.size)

    @property
    def length_m(self) -> float:
        """Total path length [m]."""
        return float(self.s_m[-1])

    @property
    def ds_m(self) -> np.ndarray:
        """Segment lengths Delta s_k [m] (n_nodes - 1 values, eq. 5.38)."""
        return np.diff(self.s_m)

    @property
    def body_yaw_rad(self) -> np.ndarray:
        """Body yaw angle [rad]: the heading, plus pi on reverse (tail-first) nodes."""
        return self.heading_rad + np.pi * self.reverse

    @property
    def stop_flags(self) -> np.ndarray:
        """Boolean per node: True where a planned stop is (section 5.6.4, "Zero speed")."""
        flags = np.zeros(self.n_nodes, dtype=bool)
        for s, _ in self.stops:
            flags[self.node_index(s)] = True
        return flags

    def node_index(self, s_m: float, *, what: str = "position") -> int:
        """Index of the node at path position ``s_m`` (must coincide with a node)."""
        if not math.isfinite(s_m) or s_m < -_NODE_TOL_M or s_m > self.length_m + 1e-6:
            raise InputError(
                f"{what} at s = {s_m:.1f} m lies outside the route (length {self.length_m:.1f} m)",
                source=self.source,
            )
        k = int(np.argmin(np.abs(self.s_m - s_m)))
        if abs(self.s_m[k] - s_m) > 1e-3:
            raise InputError(
                f"{what} at s = {s_m:.3f} m is not on a node (nearest {self.s_m[k]:.3f} m)",
                source=self.source,
            )
        return k

    def waypoint_name_at(self, s_m: float, tol_m: float = 1e-3) -> str | None:
        """Name of the waypoint at ``s_m``, if any."""
        for name, s in self.waypoints:
            if abs(s - s_m) <= tol_m:
                return name
        return None

    def describe_position(self, k: int) -> str:
        """Human-readable description of node ``k`` for error messages."""
        s = float(self.s_m[k])
        names = [n for n, ws in self.waypoints if abs(ws - s) < 1e-3]
        prev = [n for n, ws in self.waypoints if ws <= s + 1e-3]
        where = f"s = {s:.1f} m"
        if names:
            where += f" ({names[-1]})"
        elif prev:
            where += f" (after {prev[-1]})"
        return where

    def forward_curvature_1pm(self) -> np.ndarray:
        """Curvature of the forward-driven equivalent (Figure 5.20): sign flipped on reverse nodes.

        Notes
        -----
        Mirroring a curve flips the sign of its curvature; the mirrored pushback leg is driven
        nose first, so the body-frame yaw rate per unit speed -- what the dynamics see -- is
        ``-curvature`` there. The steering direction is unchanged (thesis section 5.6.1).
        """
        return np.where(self.reverse, -self.curvature_1pm, self.curvature_1pm)

    def forward_dcurvature_1pm2(self) -> np.ndarray:
        """d(curvature)/ds of the forward-driven equivalent (sign flipped on reverse nodes)."""
        return np.where(self.reverse, -self.dcurvature_1pm2, self.dcurvature_1pm2)

    def forward_equivalent(self) -> Path:
        """The forward-driven equivalent path of section 5.6.1 / Figure 5.20.

        Every reverse leg is mirrored about the axis through its reversal point (the node where
        the direction changes to forward) perpendicular to the forward track there; the heading
        becomes continuous, the curvature of the mirrored nodes changes sign, and ``reverse`` flags
        are kept so that results can be mapped back (speed and torques change sign, steering does
        not; section 5.6.4). A path without reverse nodes is returned unchanged.

        The geometry is rebuilt from the heading increments of the travelled track (sign flipped on
        pushback segments), anchored at the first reversal point; coordinates are integrated with
        the mid-segment heading, so several reverse legs are handled alike.
        """
        if not np.any(self.reverse):
            return self
        kappa = self.forward_curvature_1pm()
        ds = self.ds_m
        # heading increments of the travelled track without the pi turns at cusps (a segment
        # never turns by more than pi/2), sign flipped on pushback segments (mirror image)
        dpsi = np.diff(self.heading_rad)
        dpsi = dpsi - np.pi * np.round(dpsi / np.pi)
        seg_rev = self.reverse[:-1] | self.reverse[1:]
        dpsi = np.where(seg_rev, -dpsi, dpsi)
        psi = np.concatenate([[0.0], np.cumsum(dpsi)])
        # anchor: first node after a reverse leg that is driven forward (the reversal point)
        changes = np.flatnonzero(self.reverse[:-1] & ~self.reverse[1:])
        anchor = int(changes[0] + 1) if changes.size else 0
        # at the anchor node (forward side) the real heading is the forward heading
        psi = psi - psi[anchor] + self.heading_rad[anchor]
        # coordinates by integrating cos/sin of the heading with the midpoint heading per segment
        mid = 0.5 * (psi[:-1] + psi[1:])
        # chord of an arc with constant curvature change: use the midpoint rule
        dx = np.cos(mid) * ds
        dy = np.sin(mid) * ds
        x = np.concatenate([[0.0], np.cumsum(dx)])
        y = np.concatenate([[0.0], np.cumsum(dy)])
        x = x - x[anchor] + self.x_m[anchor]
        y = y - y[anchor] + self.y_m[anchor]
        return Path(
            s_m=self.s_m,
            x_m=x,
            y_m=y,
            heading_rad=psi,
            curvature_1pm=kappa,
            dcurvature_1pm2=self.forward_dcurvature_1pm2(),
            speed_limit_mps=self.speed_limit_mps,
            reverse=self.reverse,
            stops=self.stops,
            min_times=self.min_times,
            waypoints=self.waypoints,
            source=self.source + " (forward equivalent)",
        )

    def thinned(
        self,
        every: int,
        straight_every: int | None = None,
        straight_curvature_1pm: float = STRAIGHT_CURVATURE_1PM,
        fine_near_m: float = FINE_NEAR_M,
    ) -> Path:
        """A coarser discretisation of the same track: every ``every``-th node, and all that matter.

        Kept besides every ``every``-th node: the first and last node, stops, minimum-time
        nodes, named waypoints on nodes, and both nodes of every change of direction (cusp), so
        that stops, minimum times and pushback legs are where they were. Geometry arrays are the
        kept nodes' own values (the track is the same); the speed limit of a kept node is the
        least over the dropped nodes of its two adjacent segments, so that a profile whose ``b``
        is linear between kept nodes (eq. 5.41) also respects the limits of the dropped nodes.

        With ``straight_every`` (a multiple of ``every``), straights keep only every
        ``straight_every``-th node; curves (``|curvature| > straight_curvature_1pm``), their
        transitions (``straight_every`` nodes either side) and the nodes within ``fine_near_m``
        of the kept ones named above (where the speed changes most: starting, stopping) keep
        every ``every``-th node. The thesis discretises its test track alike: 20 m on
        straights, 2 m in corners and transitions (Table 5.1).

        Used to solve a profile on a coarser grid than the one the onboard simulation follows
        (:func:`etaxi_cosim.profile.result.resampled`).
        """
        if every < 1:
            raise InputError(f"every must be >= 1, got {every}", source=self.source)
        n = self.n_nodes
        step = every if straight_every is None else straight_every
        if step < every or step % every:
            raise InputError(
                f"straight_every ({step}) must be a multiple of every ({every})", source=self.source
            )
        if step == 1 or n <= 2:
            return self
        # nodes that must stay: both ends, stops, minimum-time nodes, waypoints, cusps
        must = np.zeros(n, dtype=bool)
        must[[0, -1]] = True
        must |= self.stop_flags
        for s, _ in self.min_times:
            must[self.node_index(s)] = True
        for _, s in self.waypoints:
            k = int(np.searchsorted(self.s_m, s))
            if k < n and abs(self.s_m[k] - s) <= _NODE_TOL_M:
                must[k] = True
        cusp = np.flatnonzero(self.reverse[:-1] != self.reverse[1:])
        must[cusp] = True
        must[cusp + 1] = True
        keep = must.copy()
        keep[::step] = True
        if step > every:
            # the finer grid in curves and their transitions (nodes within ``step`` nodes of
            # one whose curvature exceeds the straight threshold), and where the speed changes
            # most: within ``fine_near_m`` of the nodes that must stay (starts and stops)
            n_curved = np.concatenate(  # curved nodes before each node
                [[0], np.cumsum(np.abs(self.curvature_1pm) > straight_curvature_1pm)]
            )
            k = np.arange(n)
            near = n_curved[np.minimum(k + step + 1, n)] > n_curved[np.maximum(k - step, 0)]
            marks = self.s_m[must]
            pos = np.searchsorted(marks, self.s_m)
            lo = marks[np.clip(pos - 1, 0, marks.size - 1)]
            hi = marks[np.clip(pos, 0, marks.size - 1)]
            gap = np.minimum(np.abs(self.s_m - lo), np.abs(hi - self.s_m))
            near |= gap <= fine_near_m
            keep[::every] |= near[::every]
        idx = np.flatnonzero(keep)
        # least limit of each kept node and the dropped nodes of its two adjacent segments
        dropped = np.where(keep, np.inf, self.speed_limit_mps)
        seg_min = np.minimum.reduceat(dropped, idx)  # dropped nodes after each kept node
        lim = np.minimum(self.speed_limit_mps[idx], seg_min)
        lim[1:] = np.minimum(lim[1:], seg_min[:-1])
        return Path(
            s_m=self.s_m[idx],
            x_m=self.x_m[idx],
            y_m=self.y_m[idx],
            heading_rad=self.heading_rad[idx],
            curvature_1pm=self.curvature_1pm[idx],
            dcurvature_1pm2=self.dcurvature_1pm2[idx],
            speed_limit_mps=lim,
            reverse=self.reverse[idx],
            stops=self.stops,
            min_times=self.min_times,
            waypoints=self.waypoints,
            source=self.source,
        )

    def with_min_times(self, min_times: Sequence[tuple[float, float]]) -> Path:
        """A copy with other minimum passing times ``(s_m, t_min_s)`` (e.g. from traffic)."""
        return _replace(self, min_times=tuple(min_times))

    def with_speed_limits(self, speed_limit_mps: np.ndarray) -> Path:
        """A copy with other per-node speed limits [m/s] (e.g. from the traffic layer's rule)."""
        return _replace(self, speed_limit_mps=np.asarray(speed_limit_mps, dtype=float))

    def to_frame(self):
        """The node arrays as a :class:`pandas.DataFrame` (one row per node, unit-named columns).

        Adds ``stop`` (bool) and ``stop_duration_s``, ``min_time_s`` (NaN where none) and
        ``waypoint`` (name or empty string) columns.
        """
        import pandas as pd

        data = {name: getattr(self, name) for name in _ARRAY_FIELDS}
        df = pd.DataFrame(data)
        df["stop"] = self.stop_flags
        dur = np.zeros(self.n_nodes)
        for s, d in self.stops:
            dur[self.node_index(s)] += d
        df["stop_duration_s"] = dur
        mt = np.full(self.n_nodes, np.nan)
        for s, t in self.min_times:
            mt[self.node_index(s)] = t
        df["min_time_s"] = mt
        wp = [""] * self.n_nodes
        for name, s in self.waypoints:
            k = int(np.argmin(np.abs(self.s_m - s)))
            wp[k] = name if not wp[k] else wp[k] + ";" + name
        df["waypoint"] = wp
        return df


def _replace(path: Path, **changes) -> Path:
    import dataclasses

    return dataclasses.replace(path, **changes)


# ---------------------------------------------------------------------- route element tables
_TRUE = {"true", "1", "yes", "y", "t"}
_FALSE = {"false", "0", "no", "n", "f", ""}
_REQUIRED = ("element", "length_m", "step_m", "speed_limit_mps")
_OPTIONAL = ("radius_m", "transition_m", "min_time_s", "stop_s", "reverse", "name")


@dataclass(frozen=True)
class _Piece:
    """One constant-step piece of the track: curvature linear from k0 to k1 over ``length_m``."""

    length_m: float
    step_m: float
    k0_1pm: float
    k1_1pm: float
    speed_limit_mps: float
    reverse: bool
    row: int


def _number(value: str, *, source: str, row: int, field_: str, default: float | None = None):
    text = (value or "").strip()
    if text == "":
        if default is None:
            raise InputError("missing value", source=source, row=row, field=field_)
        return default
    try:
        x = float(text)
    except ValueError as exc:
        raise InputError(f"not a number: {text!r}", source=source, row=row, field=field_) from exc
    if not math.isfinite(x):
        raise InputError(f"not a finite number: {text!r}", source=source, row=row, field=field_)
    return x


def path_from_route_table(csv_path: str | FsPath, *, start_heading_rad: float = 0.0) -> Path:
    """Build a :class:`Path` from a route element table (the shape of thesis Table 5.1).

    Parameters
    ----------
    csv_path : str or path
        CSV file, one row per element, with columns ``element`` (``straight`` | ``curve``),
        ``length_m`` (length of the straight, or arc length of the constant-radius part of a curve)
        [m], ``radius_m`` (curves only; > 0 left, < 0 right) [m], ``transition_m`` (curves only:
        clothoid length on each side, default 0) [m], ``step_m`` (discretisation step) [m],
        ``speed_limit_mps`` [m/s]; optional ``min_time_s`` (minimum passing time from the route
        start at the element's end) [s], ``stop_s`` (planned stop at the element's end) [s],
        ``reverse`` (``true`` for pushback legs), ``name`` (waypoint name of the element's end).
        Lines starting with ``#`` are comments.
    start_heading_rad : float
        Initial direction of travel [rad].

    Returns
    -------
    Path

    Raises
    ------
    InputError
        Naming the row (1-based line number in the file) and field: unknown element, zero or
        negative length/step/speed limit, missing or NaN values, radius on a straight or missing on
        a curve, minimum times out of order, a stop or minimum time beyond the route.

    Notes
    -----
    Each element of length ``L`` is split into ``w = ceil(L / step_m)`` equal steps
    ``Delta s = L / w`` (eq. 5.44). A curve with transitions is a clothoid from curvature 0 to
    ``1/R`` (eqs. 5.46-5.50, Table 5.4), the arc (eqs. 5.51-5.52) and a clothoid back to 0; the
    curvature is continuous and piecewise linear in s. Coordinates are integrated from the exact
    heading on a fine sub-grid (the thesis's forward-Euler recursion 5.45/5.50 is first-order; the
    nodes are the same). The start, the end and every stop and change of direction get the
    quasi-zero speed limit of 0.1 m/s (section 5.6.1); a change of direction is a stop (of the
    given ``stop_s``, else 0 s).
    """
    source = FsPath(csv_path).name
    try:
        with open(csv_path, newline="") as fh:
            lines = [(i + 1, line) for i, line in enumerate(fh)]
    except FileNotFoundError as exc:
        raise InputError("route file not found", source=str(csv_path)) from exc
    body = [(i, line) for i, line in lines if line.strip() and not line.lstrip().startswith("#")]
    if not body:
        raise InputError("route table is empty", source=source)
    header_row, header_line = body[0]
    header = [h.strip() for h in next(csv.reader([header_line]))]
    missing = [c for c in _REQUIRED if c not in header]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}", source=source, row=header_row)
    unknown = [c for c in header if c not in _REQUIRED + _OPTIONAL]
    if unknown:
        raise InputError(
            f"unknown column(s) {', '.join(unknown)}; known: {', '.join(_REQUIRED + _OPTIONAL)}",
            source=source,
            row=header_row,
        )
    pieces: list[_Piece] = []
    ends: list[tuple[int, float, dict]] = []  # (row, s_end, info) per element
    s_total = 0.0
    for row, line in body[1:]:
        values = next(csv.reader([line]))
        if len(values) > len(header):
            raise InputError(
                f"{len(values)} values for {len(header)} columns", source=source, row=row
            )
        rec = dict(
            zip(
                header,
                [v.strip() for v in values] + [""] * (len(header) - len(values)),
                strict=True,
            )
        )
        kind = rec["element"].lower()
        if kind not in ("straight", "curve"):
            raise InputError(
                f"unknown element {rec['element']!r} (expected straight or curve)",
                source=source,
                row=row,
                field="element",
            )
        length = _number(rec["length_m"], source=source, row=row, field_="length_m")
        step = _number(rec["step_m"], source=source, row=row, field_="step_m")
        vlim = _number(rec["speed_limit_mps"], source=source, row=row, field_="speed_limit_mps")
        for fname, val in (("length_m", length), ("step_m", step), ("speed_limit_mps", vlim)):
            if val <= 0:
                raise InputError(
                    f"must be positive, got {val:g}", source=source, row=row, field=fname
                )
        radius_txt = rec.get("radius_m", "")
        trans = _number(
            rec.get("transition_m", ""), source=source, row=row, field_="transition_m", default=0.0
        )
        if trans < 0:
            raise InputError(
                f"must be >= 0, got {trans:g}", source=source, row=row, field="transition_m"
            )
        rev_txt = rec.get("reverse", "").lower()
        if rev_txt not in _TRUE | _FALSE:
            raise InputError(
                f"expected true/false, got {rev_txt!r}", source=source, row=row, field="reverse"
            )
        reverse = rev_txt in _TRUE
        if kind == "straight":
            if radius_txt:
                raise InputError(
                    "a straight has no radius", source=source, row=row, field="radius_m"
                )
            if trans:
                raise InputError(
                    "a straight has no transition", source=source, row=row, field="transition_m"
                )
            pieces.append(_Piece(length, step, 0.0, 0.0, vlim, reverse, row))
        else:
            radius = _number(radius_txt, source=source, row=row, field_="radius_m")
            if radius == 0:
                raise InputError(
                    "curve radius must be non-zero", source=source, row=row, field="radius_m"
                )
            kappa = 1.0 / radius
            if trans > 0:
                pieces.append(_Piece(trans, step, 0.0, kappa, vlim, reverse, row))
            pieces.append(_Piece(length, step, kappa, kappa, vlim, reverse, row))
            if trans > 0:
                pieces.append(_Piece(trans, step, kappa, 0.0, vlim, reverse, row))
            length = length + 2 * trans
        s_total += length
        info = {
            "min_time": _number(
                rec.get("min_time_s", ""),
                source=source,
                row=row,
                field_="min_time_s",
                default=math.nan,
            )
            if rec.get("min_time_s", "")
            else None,
            "stop": _number(
                rec.get("stop_s", ""), source=source, row=row, field_="stop_s", default=0.0
            )
            if rec.get("stop_s", "")
            else None,
            "name": rec.get("name", "") or f"end of row {row}",
            "reverse": reverse,
        }
        if info["stop"] is not None and info["stop"] < 0:
            raise InputError(
                f"must be >= 0, got {info['stop']:g}", source=source, row=row, field="stop_s"
            )
        if info["min_time"] is not None and info["min_time"] < 0:
            raise InputError(
                f"must be >= 0, got {info['min_time']:g}",
                source=source,
                row=row,
                field="min_time_s",
            )
        ends.append((row, s_total, info))
    if not pieces:
        raise InputError("route table has no elements", source=source)

    path_arrays = _discretise(pieces, start_heading_rad)
    s = path_arrays["s_m"]
    reverse = path_arrays["reverse"]
    vlim = path_arrays["speed_limit_mps"]

    def node_of(s_end: float) -> int:
        return int(np.argmin(np.abs(s - s_end)))

    stops: list[tuple[float, float]] = []
    min_times: list[tuple[float, float]] = []
    waypoints: list[tuple[str, float]] = [("start", 0.0)]
    last_mt: tuple[int, float, float] | None = None
    for idx, (row, s_end, info) in enumerate(ends):
        k = node_of(s_end)
        waypoints.append((info["name"], float(s[k])))
        next_reverse = ends[idx + 1][2]["reverse"] if idx + 1 < len(ends) else info["reverse"]
        cusp = next_reverse != info["reverse"]
        if info["stop"] is not None or cusp:
            stops.append((float(s[k]), float(info["stop"] or 0.0)))
        if info["min_time"] is not None:
            t = info["min_time"]
            if last_mt is not None and t <= last_mt[2]:
                raise InputError(
                    f"minimum times out of order: {t:g} s is not later than {last_mt[2]:g} s "
                    f"required at row {last_mt[0]}",
                    source=source,
                    row=row,
                    field="min_time_s",
                )
            min_times.append((float(s[k]), t))
            last_mt = (row, float(s[k]), t)
    total_stop = sum(d for _, d in stops)
    if min_times and total_stop > 0:
        # a minimum time earlier than the stops planned before it is a contradiction only if it
        # cannot be met, which never happens (stops only delay); nothing to check here.
        pass
    for s_stop, _ in stops:
        vlim[node_of(s_stop)] = min(vlim[node_of(s_stop)], STOP_SPEED_MPS)
    vlim[0] = min(vlim[0], STOP_SPEED_MPS)
    vlim[-1] = min(vlim[-1], STOP_SPEED_MPS)
    # nodes at a change of direction belong to both legs; flag them as forward (the stop is there)
    del reverse
    return Path(
        **path_arrays,
        stops=tuple(stops),
        min_times=tuple(min_times),
        waypoints=tuple(waypoints),
        source=source,
    )


def _discretise(pieces: list[_Piece], heading0: float) -> dict[str, np.ndarray]:
    """Nodes, exact heading/curvature and integrated coordinates of a list of pieces."""
    s_nodes = [0.0]
    k_nodes = [pieces[0].k0_1pm]
    v_nodes = [pieces[0].speed_limit_mps]
    r_nodes = [pieces[0].reverse]
    psi_nodes = [heading0]
    x_nodes = [0.0]
    y_nodes = [0.0]
    s0, psi0, x0, y0 = 0.0, heading0, 0.0, 0.0
    prev_rev = pieces[0].reverse
    for p in pieces:
        if p.reverse != prev_rev:
            # change of direction: the travelled heading turns by pi at the cusp
            psi0 += math.pi
            psi_nodes[-1] = psi0
            r_nodes[-1] = False  # the reversal node is driven forward from (and stopped at)
            prev_rev = p.reverse
        w = max(1, math.ceil(p.length_m / p.step_m - 1e-9))
        ds = p.length_m / w
        # fine sub-grid for the coordinates
        sub = max(4, math.ceil(ds / 0.25))
        u = np.linspace(0.0, p.length_m, w * sub + 1)
        dk = (p.k1_1pm - p.k0_1pm) / p.length_m
        psi = psi0 + p.k0_1pm * u + 0.5 * dk * u**2  # eq. 5.47 / 5.51
        # Simpson's rule on the sub-grid: error ~ (sub-step)^4, far below a millimetre
        x = x0 + cumulative_simpson(np.cos(psi), x=u, initial=0.0)
        y = y0 + cumulative_simpson(np.sin(psi), x=u, initial=0.0)
        idx = np.arange(1, w + 1) * sub
        s_nodes.extend((s0 + u[idx]).tolist())
        k_nodes.extend((p.k0_1pm + dk * u[idx]).tolist())
        # the boundary node between two pieces keeps the lower speed limit of both
        v_nodes[-1] = min(v_nodes[-1], p.speed_limit_mps)
        v_nodes.extend([p.speed_limit_mps] * w)
        r_nodes.extend([p.reverse] * w)
        psi_nodes.extend(psi[idx].tolist())
        x_nodes.extend(x[idx].tolist())
        y_nodes.extend(y[idx].tolist())
        s0, psi0, x0, y0 = s0 + p.length_m, float(psi[-1]), float(x[-1]), float(y[-1])
    s = np.asarray(s_nodes)
    kappa = np.asarray(k_nodes)
    return {
        "s_m": s,
        "x_m": np.asarray(x_nodes),
        "y_m": np.asarray(y_nodes),
        "heading_rad": np.asarray(psi_nodes),
        "curvature_1pm": kappa,
        "dcurvature_1pm2": _node_slope(s, kappa),
        "speed_limit_mps": np.asarray(v_nodes, dtype=float),
        "reverse": np.asarray(r_nodes, dtype=bool),
    }


def _node_slope(s: np.ndarray, y: np.ndarray) -> np.ndarray:
    """dy/ds at nodes: mean of the adjacent segment slopes (one-sided at the ends)."""
    seg = np.diff(y) / np.diff(s)
    out = np.empty_like(y)
    out[0] = seg[0]
    out[-1] = seg[-1]
    out[1:-1] = 0.5 * (seg[:-1] + seg[1:])
    return out


# ---------------------------------------------------------------------- polylines
def path_from_polyline(
    x_m: Sequence[float] | np.ndarray,
    y_m: Sequence[float] | np.ndarray,
    speed_limit_mps: float | Sequence[float] | np.ndarray,
    *,
    step_m: float,
    reverse: Sequence[bool] | np.ndarray | None = None,
    waypoints: Sequence[tuple[str, float]] = (),
    stops: Sequence[tuple[float, float]] = (),
    min_times: Sequence[tuple[float, float]] = (),
    smoothing_m: float = 6.0,
    smooth_cusps: bool = False,
    smoothing_spans: Sequence[tuple[float, float, float]] = (),
    source: str = "polyline",
) -> Path:
    """Build a :class:`Path` from a polyline (e.g. a SUMO lane shape).

    Parameters
    ----------
    x_m, y_m : array [m]
        Polyline vertices (at least two, consecutive duplicates are dropped).
    speed_limit_mps : float or array [m/s]
        Speed limit, scalar or one per vertex; a node takes the lower limit of the polyline
        segment it lies on (conservative).
    step_m : float [m]
        Discretisation step (the nodes are equally spaced along the smoothed track).
    reverse : array of bool, optional
        One per vertex: True on pushback vertices. The polyline is split where the flag changes
        (a cusp, which becomes a stop) and each leg is smoothed on its own.
    waypoints, stops, min_times :
        ``(name, s_m)``, ``(s_m, duration_s)`` and ``(s_m, t_min_s)`` along the polyline's
        **chord** length (the cumulated vertex distances); they are moved to the nearest node of
        the smoothed track.
    smoothing_m : float [m]
        Smoothing length scale. Each coordinate is fitted, as a function of chord length sampled
        every ``h = clip(smoothing_m / 8, 0.5, 2)`` m, by a cubic smoothing spline
        (:func:`smoothing_spline`, the criterion of
        :func:`scipy.interpolate.make_smoothing_spline`) with penalty
        ``lam = smoothing_m**4 / h``, which acts like a low-pass filter of
        bandwidth ``smoothing_m``: a sharp vertex becomes a bend of about that length, the
        curvature and its derivative are continuous, and the track stays within a fraction of a
        metre of the polyline for ordinary taxiway bends.
    smooth_cusps : bool
        False: each leg is smoothed on its own, both meeting at the cusp vertex in whatever
        directions the polyline has there (the body yaw may kink at the cusp). True: the legs are
        fitted as one curve through the cusps (:func:`_smooth_chain`), so that each leg leaves a
        cusp in exactly the opposite direction of the one it arrived in -- a pushback that ends
        aligned with the taxiway it is driven off on, as a tug leaves it -- and the polyline's
        corner at the cusp is spread over both legs like any other corner.
    smoothing_spans : sequence of (from_m, to_m, smoothing_m)
        Stretches of the polyline (chord positions) smoothed with their own, shorter length:
        their samples weigh ``(smoothing_m / span_smoothing_m)**4`` in the fit, which gives them
        that bandwidth (e.g. a loop whose curves the path's length would flatten).

    Notes
    -----
    Heading, curvature and dκ/ds are evaluated analytically from the spline derivatives on a fine
    grid, then re-sampled at equal steps of true arc length of the smoothed track. Vertex-by-vertex
    finite differences would put curvature spikes of size (turn angle)/(vertex spacing) at each
    vertex; the smoothing spline spreads a turn over the bandwidth instead.
    """
    return _path_from_polyline(
        x_m,
        y_m,
        speed_limit_mps,
        step_m=step_m,
        reverse=reverse,
        waypoints=waypoints,
        stops=stops,
        min_times=min_times,
        smoothing_m=smoothing_m,
        smooth_cusps=smooth_cusps,
        smoothing_spans=smoothing_spans,
        source=source,
    )


def _path_from_polyline(
    x_m: Sequence[float] | np.ndarray,
    y_m: Sequence[float] | np.ndarray,
    speed_limit_mps: float | Sequence[float] | np.ndarray,
    *,
    step_m: float,
    reverse: Sequence[bool] | np.ndarray | None = None,
    waypoints: Sequence[tuple[str, float]] = (),
    stops: Sequence[tuple[float, float]] = (),
    min_times: Sequence[tuple[float, float]] = (),
    smoothing_m: float = 6.0,
    smooth_cusps: bool = False,
    smoothing_spans: Sequence[tuple[float, float, float]] = (),
    source: str = "polyline",
    reject_above_1pm: float | None = None,
) -> Path | None:
    """:func:`path_from_polyline`; None where ``reject_above_1pm`` rejects the smoothed track
    (:func:`_smooth_chain`)."""
    x = np.asarray(x_m, dtype=float)
    y = np.asarray(y_m, dtype=float)
    if x.shape != y.shape or x.ndim != 1:
        raise InputError("x_m and y_m must be 1-D arrays of equal length", source=source)
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise InputError("polyline coordinates must be finite", source=source)
    if not (math.isfinite(step_m) and step_m > 0):
        raise InputError(f"step must be positive, got {step_m}", source=source, field="step_m")
    vl = np.broadcast_to(np.asarray(speed_limit_mps, dtype=float), x.shape).copy()
    if not np.all(np.isfinite(vl)) or np.any(vl <= 0):
        k = int(np.flatnonzero(~(np.isfinite(vl) & (vl > 0)))[0])
        raise InputError(
            f"speed limit must be positive and finite (vertex {k}: {vl[k]})",
            source=source,
            field="speed_limit_mps",
        )
    rev = np.zeros(x.shape, dtype=bool) if reverse is None else np.asarray(reverse, dtype=bool)
    if rev.shape != x.shape:
        raise InputError("reverse needs one flag per vertex", source=source, field="reverse")
    keep = np.concatenate([[True], np.hypot(np.diff(x), np.diff(y)) > 1e-9])
    x, y, vl, rev = x[keep], y[keep], vl[keep], rev[keep]
    if x.size < 2:
        raise InputError("a polyline needs at least two distinct vertices", source=source)
    chord = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    # legs split at changes of direction; the cusp vertex belongs to both legs
    change = np.flatnonzero(rev[1:] != rev[:-1])
    bounds = [0, *(change + 1).tolist(), x.size - 1]
    # a vertex's flag is the direction of the segment leaving it, so the cusp is the first vertex
    # with the new flag: legs are [b_i .. b_{i+1}] and share exactly that vertex (each segment
    # belongs to one leg only)
    legs = [(bounds[i], bounds[i + 1]) for i in range(len(bounds) - 1)]
    s_parts, x_parts, y_parts, psi_parts, k_parts, dk_parts, v_parts, r_parts = (
        [] for _ in range(8)
    )
    chord_map_s: list[np.ndarray] = []
    chord_map_c: list[np.ndarray] = []
    s_off = 0.0
    psi_prev_end: float | None = None
    if smooth_cusps:
        fitted = _smooth_chain(
            x,
            y,
            legs,
            step_m,
            smoothing_m,
            source,
            reject_above_1pm=reject_above_1pm,
            spans=smoothing_spans,
        )
        if fitted is None:
            return None
    else:
        fitted = []
        for leg_no, (a, b) in enumerate(legs):
            leg = _smooth_leg(
                x[a : b + 1],
                y[a : b + 1],
                step_m,
                smoothing_m,
                source,
                pin_start=leg_no > 0,
                pin_end=leg_no < len(legs) - 1,
                reject_above_1pm=reject_above_1pm,
                spans=[(a0 - chord[a], b0 - chord[a], sm) for a0, b0, sm in smoothing_spans],
            )
            if leg is None:
                return None
            fitted.append(leg)
    for leg_no, (a, b) in enumerate(legs):
        leg_rev = bool(rev[a])  # the flag of the segment leaving the leg's first vertex
        sl, xl, yl, psil, kl, dkl, cl = fitted[leg_no]
        # unwrap the heading against the previous leg (a cusp turns the travel direction by pi)
        if psi_prev_end is not None:
            target = psi_prev_end + math.pi
            psil = psil + 2 * math.pi * round((target - psil[0]) / (2 * math.pi))
        psi_prev_end = float(psil[-1])
        c0 = chord[a]
        vseg = np.minimum(vl[a : b + 1][:-1], vl[a : b + 1][1:])
        seg_idx = np.clip(
            np.searchsorted(chord[a : b + 1] - c0, cl, side="right") - 1, 0, vseg.size - 1
        )
        vnode = vseg[seg_idx]
        start = 0 if leg_no == 0 else 1
        s_parts.append(s_off + sl[start:])
        x_parts.append(xl[start:])
        y_parts.append(yl[start:])
        psi_parts.append(psil[start:])
        k_parts.append(kl[start:])
        dk_parts.append(dkl[start:])
        v_parts.append(vnode[start:])
        r_parts.append(np.full(sl.size - start, leg_rev))
        chord_map_s.append(s_off + sl[start:])
        chord_map_c.append(c0 + cl[start:])
        if leg_no > 0:
            # cusp node: a stop, driven away from in the new direction; it takes the new leg's
            # direction of travel, so that the body yaw stays continuous through the cusp
            r_parts[-2][-1] = leg_rev
            psi_parts[-2][-1] = psil[0]
            k_parts[-2][-1] = kl[0]
            dk_parts[-2][-1] = dkl[0]
        s_off += float(sl[-1])
    s = np.concatenate(s_parts)
    cmap_s = np.concatenate(chord_map_s)
    cmap_c = np.concatenate(chord_map_c)

    def to_s(c: float, what: str) -> float:
        if not math.isfinite(c) or c < -1e-6 or c > chord[-1] + 1e-6:
            raise InputError(
                f"{what} at {c:.1f} m lies outside the polyline (length {chord[-1]:.1f} m)",
                source=source,
            )
        k = int(np.argmin(np.abs(cmap_c - c)))
        return float(cmap_s[k])

    vlim = np.concatenate(v_parts)
    stops_s = [(to_s(c, "stop"), d) for c, d in stops]
    cusps = np.cumsum([p.size for p in s_parts])[:-1] - 1
    stops_s.extend((float(s[k]), 0.0) for k in cusps)
    stops_s.sort()
    for s_stop, _ in stops_s:
        k = int(np.argmin(np.abs(s - s_stop)))
        vlim[k] = min(vlim[k], STOP_SPEED_MPS)
    vlim[0] = min(vlim[0], STOP_SPEED_MPS)
    vlim[-1] = min(vlim[-1], STOP_SPEED_MPS)
    return Path(
        s_m=s,
        x_m=np.concatenate(x_parts),
        y_m=np.concatenate(y_parts),
        heading_rad=np.concatenate(psi_parts),
        curvature_1pm=np.concatenate(k_parts),
        dcurvature_1pm2=np.concatenate(dk_parts),
        speed_limit_mps=vlim,
        reverse=np.concatenate(r_parts),
        stops=tuple(stops_s),
        min_times=tuple((to_s(c, "minimum time"), t) for c, t in min_times),
        waypoints=tuple((n, to_s(c, f"waypoint {n!r}")) for n, c in waypoints),
        source=source,
    )


#: relative margin of the early rejection in :func:`smoothest_path`: a smoothed track whose
#: nodes' curvature, linearly interpolated, exceeds the limit by more than this is given up
#: before it is finished (the nodes' cubic interpolant differs from it by orders of magnitude
#: less); tracks within the margin are finished and checked exactly
REJECT_MARGIN = 0.01


def smoothest_path(
    x_m: Sequence[float] | np.ndarray,
    y_m: Sequence[float] | np.ndarray,
    speed_limit_mps: float | Sequence[float] | np.ndarray,
    *,
    smoothing_ladder_m: Sequence[float],
    max_curvature_1pm: float,
    **kwargs,
) -> Path:
    """The path of the first smoothing length in ``smoothing_ladder_m`` whose nodes turn no
    tighter than ``max_curvature_1pm``, or that of the last one.

    The same path as calling :func:`path_from_polyline` with each length in turn until
    ``max |curvature_1pm| <= max_curvature_1pm``; a length whose track turns too tight by more
    than :data:`REJECT_MARGIN` is given up as soon as the curvature of a leg is known, before
    the heading, positions and dκ/ds are computed (most SUMO polylines need two or three
    lengths). ``kwargs`` are those of :func:`path_from_polyline`.
    """
    ladder = [float(v) for v in smoothing_ladder_m]
    if not ladder:
        raise InputError("the smoothing ladder is empty", field="smoothing_ladder_m")
    for k, smoothing_m in enumerate(ladder):
        last = k == len(ladder) - 1
        path = _path_from_polyline(
            x_m,
            y_m,
            speed_limit_mps,
            smoothing_m=smoothing_m,
            reject_above_1pm=None if last else max_curvature_1pm,
            **kwargs,
        )
        if path is not None and (last or np.max(np.abs(path.curvature_1pm)) <= max_curvature_1pm):
            return path
    raise AssertionError("unreachable: the last length is never rejected")  # pragma: no cover


def smoothing_spline(u: np.ndarray, y: np.ndarray, w: np.ndarray, lam: float):
    """Natural cubic smoothing spline of samples ``y(u)``, fitted in O(n) (Reinsch's algorithm).

    Minimises ``sum_i w_i |y_i - f(u_i)|^2 + lam * integral |f''(u)|^2 du`` -- the criterion of
    :func:`scipy.interpolate.make_smoothing_spline` -- over all C2 functions. The minimiser is
    the natural cubic spline through fitted values ``g`` with second derivatives ``gamma``
    (``gamma`` = 0 at both ends), found from the banded system
    ``(R + lam Q^T W^-1 Q) gamma = Q^T y``, ``g = y - lam W^-1 Q gamma`` (Reinsch 1967; Green &
    Silverman 1994, section 2.3.3). Vectorised over the columns of ``y``; one banded Cholesky
    solve instead of scipy's per-sample Python loop.

    Parameters
    ----------
    u : array (n,)
        Strictly increasing sample positions (n >= 3).
    y : array (n,) or (n, d)
        Sample values (d columns are fitted independently with the same ``w`` and ``lam``).
    w : array (n,)
        Positive weights.
    lam : float
        Penalty on the integrated squared second derivative (> 0).

    Returns
    -------
    scipy.interpolate.PPoly
        The fitted spline (evaluate derivatives with ``f(u, nu)``).
    """
    from scipy.interpolate import PPoly
    from scipy.linalg import solveh_banded

    u = np.asarray(u, dtype=float)
    y = np.asarray(y, dtype=float)
    one_d = y.ndim == 1
    y2 = y[:, None] if one_d else y
    h = np.diff(u)
    n = u.size
    if n < 3 or np.any(h <= 0):
        raise ValueError("need at least three strictly increasing sample positions")
    dinv = 1.0 / np.asarray(w, dtype=float)
    # Q (n x n-2): column j has 1/h_j, -(1/h_j + 1/h_{j+1}), 1/h_{j+1} at rows j, j+1, j+2
    qa = 1.0 / h[:-1]
    qc = 1.0 / h[1:]
    qb = -(qa + qc)
    # R (n-2 x n-2), tridiagonal: (h_j + h_{j+1}) / 3 on the diagonal, h_{j+1} / 6 beside it
    d0 = (h[:-1] + h[1:]) / 3.0 + lam * (dinv[:-2] * qa**2 + dinv[1:-1] * qb**2 + dinv[2:] * qc**2)
    d1 = h[1:-1] / 6.0 + lam * (dinv[1:-2] * qb[:-1] * qa[1:] + dinv[2:-1] * qc[:-1] * qb[1:])
    d2 = lam * dinv[2:-2] * qc[:-2] * qa[2:]
    m = n - 2
    ab = np.zeros((3, m))
    ab[2] = d0
    ab[1, 1:] = d1
    ab[0, 2:] = d2
    qty = qa[:, None] * y2[:-2] + qb[:, None] * y2[1:-1] + qc[:, None] * y2[2:]
    gamma = solveh_banded(ab, qty)
    qg = np.zeros_like(y2)
    qg[:-2] += qa[:, None] * gamma
    qg[1:-1] += qb[:, None] * gamma
    qg[2:] += qc[:, None] * gamma
    g = y2 - lam * dinv[:, None] * qg
    mm = np.zeros_like(y2)
    mm[1:-1] = gamma
    hh = h[:, None]
    c = np.empty((4, n - 1, y2.shape[1]))
    c[0] = (mm[1:] - mm[:-1]) / (6.0 * hh)
    c[1] = 0.5 * mm[:-1]
    c[2] = (g[1:] - g[:-1]) / hh - hh * (2.0 * mm[:-1] + mm[1:]) / 6.0
    c[3] = g[:-1]
    return PPoly(c[:, :, 0] if one_d else c, u)


def _smooth_leg(
    x,
    y,
    step_m,
    smoothing_m,
    source,
    pin_start=False,
    pin_end=False,
    reject_above_1pm=None,
    spans=(),
):
    """Smoothed, equally stepped track of one polyline leg (see :func:`_smooth_chain`).

    ``pin_start``/``pin_end`` hold the leg's first/last vertex exactly (cusps shared with the
    neighbouring leg); free ends are smoothed like any vertex.

    Returns s, x, y, heading, curvature, dcurvature, chord position of each node (None where
    ``reject_above_1pm`` rejects it).
    """
    n = x.size
    out = _smooth_chain(
        x,
        y,
        [(0, n - 1)],
        step_m,
        smoothing_m,
        source,
        pin_start=pin_start,
        pin_end=pin_end,
        reject_above_1pm=reject_above_1pm,
        end_replaced=pin_end,  # a pinned end is a cusp: the next leg's first node replaces it
        spans=spans,
    )
    return None if out is None else out[0]


def _smooth_chain(
    x,
    y,
    legs,
    step_m,
    smoothing_m,
    source,
    pin_start=False,
    pin_end=False,
    reject_above_1pm=None,
    end_replaced=False,
    spans=(),
):
    """Smoothed, equally stepped tracks of consecutive legs joined at cusps, fitted as one curve.

    Legs meet at cusps (a change of direction of travel). Each leg before the last is mapped by
    point reflections through the cusps that follow it (``p -> 2 c - p``; two reflections make a
    translation), so that the chain becomes one polyline travelled in one direction; it is fitted
    by one smoothing spline with every cusp vertex pinned, and each leg is mapped back. The
    fitted curve is C2 through each cusp, so the legs meet there with exactly opposite
    directions of travel (the heading turns by pi, the body yaw is continuous): a pushback ends
    aligned with the taxiway it is driven off on, as a tug leaves it (thesis 5.6.1, Figure 5.20).
    Point reflection keeps the curvature of the reflected leg (in its own direction of travel).

    Parameters
    ----------
    x, y : array [m]
        Polyline vertices.
    legs : list of (a, b)
        Vertex index ranges ``[a, b]`` of the legs; consecutive legs share a cusp vertex.
    step_m, smoothing_m, source :
        As :func:`path_from_polyline`.
    pin_start, pin_end : bool
        Also pin the chain's first/last vertex.
    reject_above_1pm : float, optional
        Give up (return None) as soon as a leg's nodes turn tighter than this by more than
        :data:`REJECT_MARGIN` (see :func:`smoothest_path`). The last node of a leg before the
        last is not looked at (the next leg's first node replaces it in the path), nor, with
        ``end_replaced``, the chain's own last node.
    spans : sequence of (from_m, to_m, smoothing_m)
        Chord-position stretches fitted with their own, shorter smoothing length (see
        :func:`path_from_polyline`).

    Returns
    -------
    list of tuples or None
        Per leg: s, x, y, heading, curvature, dcurvature, chord position of each node (s and
        chord measured from the leg's start).
    """
    from scipy.interpolate import CubicSpline

    # samples of the polyline: 0.5 m, coarser for long smoothing lengths (the spline's bandwidth
    # is smoothing_m; 8 samples per bandwidth resolve it)
    h = min(max(0.5, smoothing_m / 8.0), 2.0)
    k_last = len(legs) - 1
    sign = np.ones(len(legs))
    off = np.zeros((len(legs), 2))
    for i in range(k_last - 1, -1, -1):
        cusp = np.array([x[legs[i][1]], y[legs[i][1]]])
        sign[i] = -sign[i + 1]
        off[i] = sign[i + 1] * 2.0 * cusp + off[i + 1]
    u_parts, p_parts, totals, n_leg = [], [], [], []
    u0 = 0.0
    for i, (a, b) in enumerate(legs):
        xl, yl = x[a : b + 1], y[a : b + 1]
        chord = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(xl), np.diff(yl)))])
        total = float(chord[-1])
        n = max(int(math.ceil(total / h)), 4)
        ul = np.linspace(0.0, total, n + 1)
        pts = np.column_stack([np.interp(ul, chord, xl), np.interp(ul, chord, yl)])
        pts = sign[i] * pts + off[i]
        first = 0 if i == 0 else 1
        u_parts.append(u0 + ul[first:])
        p_parts.append(pts[first:])
        totals.append(total)
        n_leg.append(n)
        u0 += total
    u = np.concatenate(u_parts)
    pts = np.concatenate(p_parts)
    du = u[-1] / (u.size - 1)
    lam = smoothing_m**4 / du
    # cusp vertices (and pinned ends) get a heavy weight: the legs meet exactly there, whatever
    # the smoothing length
    wts = np.ones(u.size)
    for a, b, span_m in spans:
        if 0.0 < span_m < smoothing_m:
            inside = (u >= a) & (u <= b)
            wts[inside] = np.maximum(wts[inside], (smoothing_m / span_m) ** 4)
    pinned = np.cumsum([p.shape[0] for p in p_parts])[:-1] - 1
    wts[pinned] = 1e6 * max(1.0, lam)
    if pin_start:
        wts[0] = 1e6 * max(1.0, lam)
    if pin_end:
        wts[-1] = 1e6 * max(1.0, lam)
    try:
        spl = smoothing_spline(u, pts, wts, lam)
    except ValueError as exc:  # pragma: no cover - degenerate input
        raise InputError(f"cannot smooth polyline: {exc}", source=source) from exc
    out = []
    u0 = 0.0
    for i, total in enumerate(totals):
        # fine evaluation grid of the leg, in its own direction of travel
        uf = u0 + np.linspace(0.0, total, max(8 * n_leg[i], 64) + 1)
        d1 = sign[i] * spl(uf, 1)
        d2 = sign[i] * spl(uf, 2)
        x1, y1, x2, y2 = d1[:, 0], d1[:, 1], d2[:, 0], d2[:, 1]
        speed = np.hypot(x1, y1)
        if np.any(speed < 1e-6):
            raise InputError("smoothed polyline degenerates (zero tangent)", source=source)
        arc = np.concatenate([[0.0], np.cumsum(0.5 * (speed[:-1] + speed[1:]) * np.diff(uf))])
        w = max(1, math.ceil(arc[-1] / step_m - 1e-9))
        s_nodes = np.linspace(0.0, arc[-1], w + 1)
        kappa_f = (x1 * y2 - y1 * x2) / speed**3
        if reject_above_1pm is not None:
            # the nodes' curvature is the cubic interpolant of kappa_f (below); its linear
            # interpolant differs from it by orders of magnitude less than the margin
            seen = s_nodes if i == k_last and not end_replaced else s_nodes[:-1]
            k_nodes = np.abs(np.interp(seen, arc, kappa_f))
            if k_nodes.size and k_nodes.max() > reject_above_1pm * (1.0 + REJECT_MARGIN):
                return None
        u_nodes = np.interp(s_nodes, arc, uf)
        xy = sign[i] * (spl(u_nodes) - off[i])
        psi_f = np.unwrap(np.arctan2(y1, x1))
        # d(kappa)/ds from a cubic spline of kappa over arc length on the fine grid
        kspline = CubicSpline(arc, kappa_f)
        out.append(
            (
                s_nodes,
                xy[:, 0],
                xy[:, 1],
                np.interp(s_nodes, arc, psi_f),
                kspline(s_nodes),
                kspline(s_nodes, 1),
                u_nodes - u0,
            )
        )
        u0 += total
    return out
