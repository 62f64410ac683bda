"""What the traffic layer hands on for each movement: its path, its SUMO trace, its holds.

A :class:`MovementTrace` is the joint between the traffic and the profile layers
(``ARCHITECTURE.md``: *Path* and *MinTimes*). The holding points' release times are the
minimum passing times the profile optimiser respects (thesis section 5.5, eq. 5.41-5.43):
:meth:`MovementTrace.min_times` gives them as ``(s_m, t_min_s)`` from the movement's start.

Each trace is stored as a one-row Parquet file (list columns for the arrays) and read back
with :func:`read_trace`; nothing is pickled.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError

#: A standstill of a SUMO trace at least this long, away from holding points and the
#: pushback, is a wait the traffic imposed (a queue, a reserved stretch, a junction) [s]
#: (assumed: longer than SUMO's stop-and-go in a closing queue).
TRAFFIC_WAIT_MIN_S = 10.0
#: ... not counted within this distance before a holding point (the hold's clearance is the
#: minimum time there) [m].
HOLD_WAIT_ZONE_M = 30.0
#: Standstill speed [m/s].
STANDSTILL_MPS = 0.1
#: Waits less than this far apart are one (a queue closing up stop by stop): the last of
#: them counts, where and when the aircraft moved off for good [m] (also keeps the minimum
#: times apart on the profile's grid, and few: each is a constraint of the profile).
WAIT_MERGE_M = 50.0

_ARRAYS_PATH = ("s_m", "x_m", "y_m", "heading_rad", "reverse")
_ARRAYS_TRACE = ("t_s", "s_m", "v_mps")


@dataclass(frozen=True)
class Stop:
    """A stop of the movement along its path.

    Attributes
    ----------
    name : str
        ``"tug disconnect"``, ``"holding point 18-N"``, ...
    kind : str
        ``"disconnect"``, ``"holding_point"``, ``"crossing"``, ``"gate_hold"``, ``"exit_hold"``.
    s_m : float
        Path position [m].
    start_s, end_s : float
        Start and end [s of day].
    """

    name: str
    kind: str
    s_m: float
    start_s: float
    end_s: float

    @property
    def duration_s(self) -> float:
        return self.end_s - self.start_s


@dataclass(frozen=True)
class HoldingPoint:
    """A holding point on the path: arrival, clearance and release by the runway logic.

    Attributes
    ----------
    arrival_s : float
        When the aircraft reached the point [s of day] (stopped there, or rolled through it).
    release_s : float
        When it actually passed (never before ``arrival_s``).
    clearance_s : float, optional
        The earliest time the runway logic would have let *this* aircraft pass given the
        other traffic (runway free, separation, no landing due) -- independent of when the
        aircraft itself got there; at most ``release_s``. This is the minimum passing time
        of the point (thesis 5.5). None in traces written before it was recorded.
    """

    name: str
    runway: str
    purpose: str  # "line_up" | "crossing"
    s_m: float
    arrival_s: float
    release_s: float
    clearance_s: float | None = None

    @property
    def min_time_s(self) -> float:
        """Minimum passing time [s of day]: the clearance (the release in old traces)."""
        return self.release_s if self.clearance_s is None else self.clearance_s

    @property
    def delay_s(self) -> float:
        return self.release_s - self.arrival_s


@dataclass(frozen=True)
class MovementTrace:
    """One simulated movement.

    Attributes
    ----------
    flight_id, key, kind, aircraft_type, stand, runway : str
    ets : str or None
    scheduled_s : float
        Off-block (departure) or landing (arrival) time of the schedule [s of day].
    start_s, end_s : float
        First and last sample of the ground movement [s of day] (departure: pushback start;
        arrival: runway exit).
    path_s_m, path_x_m, path_y_m, path_heading_rad : ndarray
        Path geometry along the route (junction curves included); heading is the aircraft's
        nose direction [rad, from east, counter-clockwise], i.e. reversed on pushback legs.
    path_reverse : ndarray of bool
        True where the aircraft moves backwards (pushback).
    t_s, s_m, v_mps : ndarray
        SUMO trace: time [s of day], path position [m], speed [m/s].
    stops : tuple of Stop
    holding_points : tuple of HoldingPoint
    requested_s : float, optional
        Departure: when it left its stand's queue (its aircraft there, its departure metering
        place taken) and requested its start [s of day]; None for arrivals and old traces.
    """

    flight_id: str
    key: str
    kind: str
    aircraft_type: str
    ets: str | None
    stand: str
    runway: str
    scheduled_s: float
    start_s: float
    end_s: float
    path_s_m: np.ndarray
    path_x_m: np.ndarray
    path_y_m: np.ndarray
    path_heading_rad: np.ndarray
    path_reverse: np.ndarray
    t_s: np.ndarray
    s_m: np.ndarray
    v_mps: np.ndarray
    stops: tuple[Stop, ...] = ()
    holding_points: tuple[HoldingPoint, ...] = ()
    edges: tuple[str, ...] = field(default=(), compare=False)
    requested_s: float | None = None

    @property
    def taxi_time_s(self) -> float:
        """Ground time from first to last sample [s]."""
        return float(self.end_s - self.start_s)

    @property
    def length_m(self) -> float:
        return float(self.path_s_m[-1]) if len(self.path_s_m) else 0.0

    @property
    def hold_delay_s(self) -> float:
        """Total time waited at holding points [s]."""
        return float(sum(h.delay_s for h in self.holding_points))

    def min_times(self, traffic_waits: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Minimum passing times ``(s_m, t_min_s)`` from the movement's start (thesis 5.5.1).

        The times are the holding points' clearance times (:attr:`HoldingPoint.clearance_s`),
        not the actual releases: an aircraft that arrives late at a hold that was already
        clear must not push its own minimum time later (the feedback loop would drift).
        Clearances before the movement's start are given as 0 (they do not bind). A hold
        whose time is not later than an earlier hold's is left out: the aircraft passes it
        after the earlier one anyway, so it does not bind either (on GCLP a runway crossed
        after a line-up hold of the other runway may have been clear since long before).

        With ``traffic_waits`` the waits the other traffic imposed elsewhere count too
        (:meth:`traffic_waits`): the aircraft passes where it stood no earlier than it moved
        off there.
        """
        s = np.array([h.s_m for h in self.holding_points], dtype=float)
        t = np.array([h.min_time_s - self.start_s for h in self.holding_points], dtype=float)
        if traffic_waits:
            s_w, t_w = self.traffic_waits()
            s, t = np.concatenate([s, s_w]), np.concatenate([t, t_w])
            order = np.lexsort((-t, s))  # along the path; at one place the latest first
            s, t = s[order], t[order]
        t = np.maximum(t, 0.0)
        if t.size > 1:
            before = np.maximum.accumulate(np.concatenate([[-np.inf], t[:-1]]))
            binding = t > before
            s, t = s[binding], t[binding]
        return s, t

    def traffic_waits(self) -> tuple[np.ndarray, np.ndarray]:
        """Where the SUMO trace stood still for the traffic, and when it moved off there:
        ``(s_m, t_s)``, the time from the movement's start.

        Standstills of at least :data:`TRAFFIC_WAIT_MIN_S` count, except on the pushback leg
        and at its end (the tug's disconnect) and within :data:`HOLD_WAIT_ZONE_M` before a
        holding point (its clearance is the minimum time there); of waits closer together
        than :data:`WAIT_MERGE_M`, the last. The end of a wait behind other traffic is set by
        that traffic, not by when this aircraft got there.
        """
        t, s_tr, v = self.t_s, self.s_m, self.v_mps
        still = np.concatenate([[False], v <= STANDSTILL_MPS, [False]])
        starts = np.flatnonzero(~still[:-1] & still[1:])
        ends = np.flatnonzero(still[:-1] & ~still[1:]) - 1  # the last sample standing
        long_enough = (t[ends] - t[starts]) >= TRAFFIC_WAIT_MIN_S
        s_w, t_w = s_tr[ends[long_enough]], t[ends[long_enough]]
        if self.path_reverse.any():  # the pushback and its end (the disconnect)
            s_push = float(self.path_s_m[np.flatnonzero(self.path_reverse)[-1]])
            after = s_w > s_push + 1.0
            s_w, t_w = s_w[after], t_w[after]
        for h in self.holding_points:
            away = (s_w < h.s_m - HOLD_WAIT_ZONE_M) | (s_w > h.s_m + 1.0)
            s_w, t_w = s_w[away], t_w[away]
        if s_w.size > 1:  # of waits closer than WAIT_MERGE_M, the last one
            last = np.concatenate([np.diff(s_w) >= WAIT_MERGE_M, [True]])
            s_w, t_w = s_w[last], t_w[last]
        return s_w.astype(float), (t_w - self.start_s).astype(float)

    def position_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) [m] at path positions ``s_m`` (linear interpolation)."""
        return (
            np.interp(s_m, self.path_s_m, self.path_x_m),
            np.interp(s_m, self.path_s_m, self.path_y_m),
        )

    def to_frame(self):
        """The SUMO trace as a DataFrame (``t_s``, ``s_m``, ``v_mps``, ``x_m``, ``y_m``)."""
        import pandas as pd

        x, y = self.position_at(self.s_m)
        return pd.DataFrame(
            {"t_s": self.t_s, "s_m": self.s_m, "v_mps": self.v_mps, "x_m": x, "y_m": y}
        )

    # -- storage -------------------------------------------------------------------------
    def to_parquet(self, path: str | Path) -> Path:
        """Write this trace as a one-row Parquet file (arrays as list columns)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        row = {
            "flight_id": [self.flight_id],
            "key": [self.key],
            "kind": [self.kind],
            "aircraft_type": [self.aircraft_type],
            "ets": [self.ets],
            "stand": [self.stand],
            "runway": [self.runway],
            "scheduled_s": [float(self.scheduled_s)],
            "start_s": [float(self.start_s)],
            "end_s": [float(self.end_s)],
            "requested_s": [None if self.requested_s is None else float(self.requested_s)],
            "edges": [list(self.edges)],
        }
        for name in _ARRAYS_PATH:
            arr = getattr(self, f"path_{name}")
            row[f"path_{name}"] = [np.asarray(arr, dtype=bool if name == "reverse" else float)]
        for name in _ARRAYS_TRACE:
            row[name] = [np.asarray(getattr(self, name), dtype=float)]
        row["stops"] = [[s.__dict__ for s in self.stops]]
        row["holding_points"] = [[h.__dict__ for h in self.holding_points]]
        stop_t = pa.struct(
            [("name", pa.string()), ("kind", pa.string()), ("s_m", pa.float64())]
            + [("start_s", pa.float64()), ("end_s", pa.float64())]
        )
        hp_t = pa.struct(
            [("name", pa.string()), ("runway", pa.string()), ("purpose", pa.string())]
            + [("s_m", pa.float64()), ("arrival_s", pa.float64()), ("release_s", pa.float64())]
            + [("clearance_s", pa.float64())]
        )
        schema = pa.schema(
            [
                (k, pa.string())
                for k in ("flight_id", "key", "kind", "aircraft_type", "ets", "stand", "runway")
            ]
            + [(k, pa.float64()) for k in ("scheduled_s", "start_s", "end_s", "requested_s")]
            + [("edges", pa.list_(pa.string()))]
            + [
                (f"path_{n}", pa.list_(pa.bool_() if n == "reverse" else pa.float64()))
                for n in _ARRAYS_PATH
            ]
            + [(n, pa.list_(pa.float64())) for n in _ARRAYS_TRACE]
            + [("stops", pa.list_(stop_t)), ("holding_points", pa.list_(hp_t))]
        )
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".tmp")
        pq.write_table(pa.Table.from_pydict(row, schema=schema), tmp)
        tmp.replace(path)  # atomic: a reader never sees half a file
        return path


def read_trace(path: str | Path) -> MovementTrace:
    """Read a trace written by :meth:`MovementTrace.to_parquet`."""
    import pyarrow.parquet as pq

    path = Path(path)
    try:
        table = pq.ParquetFile(path).read()
    except FileNotFoundError as exc:
        raise InputError("trace file not found", source=str(path)) from exc
    except Exception as exc:  # noqa: BLE001 - pyarrow raises many kinds for a corrupt file
        raise InputError(f"not a movement trace Parquet file: {exc}", source=str(path)) from None
    if table.num_rows != 1:
        raise InputError("a trace file holds exactly one movement", source=str(path))
    arrays = {f"path_{n}" for n in _ARRAYS_PATH} | set(_ARRAYS_TRACE)
    # the numeric list columns straight to numpy (no Python list of floats in between)
    r = {
        k: (
            table.column(k).combine_chunks().flatten().to_numpy(zero_copy_only=False)
            if k in arrays
            else table.column(k)[0].as_py()
        )
        for k in table.column_names
    }
    try:
        return MovementTrace(
            flight_id=r["flight_id"],
            key=r["key"],
            kind=r["kind"],
            aircraft_type=r["aircraft_type"],
            ets=r["ets"],
            stand=r["stand"],
            runway=r["runway"],
            scheduled_s=r["scheduled_s"],
            start_s=r["start_s"],
            end_s=r["end_s"],
            edges=tuple(r["edges"]),
            requested_s=r.get("requested_s"),
            **{
                f"path_{n}": np.asarray(r[f"path_{n}"], dtype=bool if n == "reverse" else float)
                for n in _ARRAYS_PATH
            },
            **{n: np.asarray(r[n], dtype=float) for n in _ARRAYS_TRACE},
            stops=tuple(Stop(**s) for s in r["stops"]),
            holding_points=tuple(HoldingPoint(**h) for h in r["holding_points"]),
        )
    except KeyError as exc:
        raise InputError(f"trace file lacks column {exc}", source=str(path)) from None


def read_traces(folder: str | Path) -> dict[str, MovementTrace]:
    """All traces ``<key>.parquet`` of a folder, by movement key."""
    return {p.stem: read_trace(p) for p in sorted(Path(folder).glob("*.parquet"))}
