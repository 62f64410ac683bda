"""The airport day in SUMO: every movement of a schedule, from stand to runway and back.

Departure
    off-block time -> (stand free of the inbound aircraft, route reserved) -> **pushback**: a
    reverse leg along the stand's pushback edges at pushback speed, behind a tug or on the ETS,
    ending with the tug-disconnect stop (a separate SUMO vehicle, so the cusp at the pushback end
    is a point, not a junction loop) -> **taxi-out** to the line-up holding point of the
    runway, stopping at every crossing holding point until the runway logic releases it ->
    queue at the holding point -> **line-up** when released -> take-off roll (the aircraft
    leaves SUMO when it enters the runway; the runway stays occupied for the roll).
Arrival
    landing time -> touchdown when the runway is free (else airborne holding) -> **landing
    roll** to the first suitable exit (the runway is occupied meanwhile) -> the aircraft enters
    SUMO at the exit, beyond the holding line -> **taxi-in** to the stand (crossings as
    above).

Segments used in both directions are reserved per direction (:mod:`.reservation`): a
departure before its pushback, an arrival on its way in, before the first of them; junctions
are taken by one aircraft (or one file of aircraft on the same way through) at a time
(:mod:`.junction_locks`); holding points are SUMO stops released by :mod:`.runway`. A movement
that fails (no route, SUMO error, standstill past the watchdog) is reported, removed, and the
day goes on; every completed movement is handed to ``on_trace`` as soon as it ends, so nothing
simulated is lost when a later one fails. The run is deterministic for a schedule and seed.

Feedback hook: ``imposed`` maps movement keys to :class:`ImposedMotion`, a speed-vs-path
profile (e.g. an ETS movement's simulated motion from the onboard layer); those aircraft follow
it wherever traffic and holding points let them (SUMO keeps the safe gaps and the stops).
"""

from __future__ import annotations

import functools
import heapq
import math
import time as _time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import EtaxiError, InputError, SimulationError
from .junction_locks import (
    PUSHBACK_PASSAGE,
    TAIL_PASSAGE,
    JunctionLocks,
    Passage,
    is_pushback_passage,
    passages,
    queue_advance_m,
)
from .metadata import AirportMeta, HoldMeta
from .reservation import (
    DirectionalReservation,
    SegmentUse,
    Standstill,
    Watchdog,
    wait_explained,
    waits_on,
    waits_on_itself,
)
from .runway import RunwayController, RunwayParams, RunwayUse, landing_roll_s
from .schedule import Movement
from .sequence import SequencedDeparture, departure_sequence
from .speed_limits import lane_speed_limit_mps
from .standard_flows import Flow, edges_against_flows, load_flows
from .sumo_adapter import Collision, Sumo, SumoOptions
from .trace import HoldingPoint, MovementTrace, Stop
from .vehicle_types import PUSHBACK_SPEED_MPS, AircraftVehicle, aircraft_vehicle

#: An aircraft waiting this long at a gate in a cycle of waits gives way
#: (:meth:`_Day.give_way`) [s] (assumed: a controller resolves a standoff within half a
#: minute; less than the watchdog's grace, as the others in the cycle may have stood for
#: long already); looked for every GIVE_WAY_CHECK_S.
GIVE_WAY_AFTER_S = 30.0
GIVE_WAY_CHECK_S = 10.0
#: Tug disconnect stop at the end of the pushback [s] (assumed: tug: disconnect, bypass pin
#: and hand signals, engines started during the pushback; ETS: no tug, only the check that the
#: area is clear).
DISCONNECT_S = {"tug": 90.0, "ets": 20.0}
#: Pushback distance at pushback speed [m]; a longer reverse leg (a schematic stand link of the
#: source network) is towed at :data:`TOW_SPEED_MPS` beyond it (assumed: tugs tow at ~8 kt).
PUSHBACK_LENGTH_M = 100.0
TOW_SPEED_MPS = 4.0
#: Shortest one-way stretch between two reserved chunks in which an aircraft may wait for the
#: next one [m]; closer chunks are reserved together (aircraft length + braking from taxi speed).
MIN_WAIT_STRETCH_M = 200.0
#: Margin beyond the braking distance within which an aircraft approaching a holding point
#: may be cleared in advance and roll through [m] (assumed: ATC clears the line-up or
#: crossing when the aircraft is about to reach the holding line).
ADVANCE_MARGIN_M = 30.0
#: A junction passage (:mod:`.junction_locks`) extends this far before and after the
#: junction lanes [m] (assumed: about half a wingspan, where wings still overlap a crossing).
JUNCTION_PAD_M = 12.0
#: Beyond the braking distance, a junction is requested this far ahead [m].
JUNCTION_LOOKAHEAD_M = 10.0
#: An aircraft waiting for a reserved stretch stops this far before its junction [m].
_CHUNK_STOP_M = JUNCTION_PAD_M + 3.0
#: The keep-clear check before a junction follows the queue ahead this many aircraft and
#: this far beyond what it needs [m] (:meth:`_Day._room_after`).
_QUEUE_LOOKAHEAD = 6
_QUEUE_LOOKAHEAD_M = 50.0
#: An aircraft is cleared out behind one coming the other way (a *gated* segment,
#: :mod:`.reservation`) only if that one has this much less way to go to clear the segment
#: than it has to reach it [m] (assumed: a minute of taxi at walking pace to spare, so that
#: it rarely has to stop at the gate).
FOLLOW_MARGIN_M = 150.0
#: ... and only where it can wait for the gate on its taxi leg with this much taxiway behind
#: its tail (not on the pushback, not across the stand's exit) [m].
FOLLOW_MIN_TAXI_M = 50.0
#: An aircraft requesting its next stretch on the way is *queued* behind one that waits if
#: that one is among the next :data:`QUEUE_LOOKAHEAD_N` vehicles ahead, each within
#: :data:`QUEUE_LOOKAHEAD_M` of the one behind [m] (a queue of standing or closing aircraft).
QUEUE_LOOKAHEAD_M = 150.0
QUEUE_LOOKAHEAD_N = 8
#: Departure metering: departures per runway between their release from the stand and their
#: take-off (:attr:`SimulationOptions.departure_limit`). Assumed: a runway takes a departure
#: a minute (60 s between roll starts) after an unimpeded taxi-out of about 15 minutes (the
#: full EDDF day's median), so about 15 are on their way at the runway's rate; 5 more keep
#: its queue from running dry. On the full EDDF day, half on ETS, the first round's gate
#: holds summed 0.55 million aircraft-seconds with 20, 1.8 with 16, 6.1 with 8 (the runway
#: then waits for departures) and 0.82 without metering.
DEPARTURE_LIMIT = 20
#: Landing announced to the runway logic this long before touchdown [s].
ANNOUNCE_S = 240.0
#: Preferred minimum distance of the landing exit from the threshold [m] (assumed: A320
#: family landing roll to a rapid exit ~ 1,500-2,000 m).
MIN_EXIT_DISTANCE_M = 1500.0
#: Router weight added to runway and stand edges (they are used only where they must be) [s].
_RUNWAY_PENALTY_S = 1e6
_STAND_PENALTY_S = 1e5
_AGAINST_FLOW_PENALTY_S = 2e4
#: ... and to an edge into a dead end (a pushback stub, a stand): a route goes on from it only
#: by turning back onto its twin, a U-turn no aircraft taxiing forward makes (on EHAM the
#: router otherwise turned 105 of 150 arrivals round in another stand's pushback stub).
_DEAD_END_PENALTY_S = 1e7
#: How far ahead a stopped aircraft's leader may stand and still explain its wait [m].
#: SUMO lets no vehicle stop inside a junction: where the lanes between junctions are
#: shorter than the aircraft (EHAM's chains of 16-25 m edges, against 38 m), it stays short
#: of the first junction behind a queue that stands some hundred metres ahead (331 m seen on
#: EHAM, reported as an unexplained standstill with 300 m).
WAIT_LEADER_LOOKAHEAD_M = 1000.0
#: Router weight of a pushback extended along a taxiway edge, per metre (pushing is slow
#: and blocks the taxiway: the stand's own pushback is preferred where the route fits it).
_PUSH_EXTENSION_WEIGHT = 10.0


#: The :class:`SimulationOptions` fields that are taxiway rules (``etaxi traffic`` and
#: ``etaxi day`` options; :attr:`etaxi_cosim.day.DayConfig.traffic_rules`).
RULE_OPTIONS = (
    "claim_after_s",
    "follow",
    "reservation",
    "departure_limit",
    "departure_sequencing",
    "gridlock_s",
    "first_after_s",
    "stand_first_after_s",
)


@dataclass(frozen=True)
class SimulationOptions:
    """Options of a day run.

    Attributes
    ----------
    seed : int
        SUMO's seed (results are deterministic for schedule + seed).
    step_length_s : float
        SUMO step [s].
    watchdog_s : float
        A vehicle standing still this long without a hold explaining it is reported as a
        standstill and its movement fails (removed; the day goes on).
    proximity_m : float
        Two aircraft whose centres come closer than this count as a conflict (an independent
        check of what SUMO's collision detection cannot see, e.g. opposite lanes).
    runway : RunwayParams
    fcd_file : Path, optional
        SUMO fcd output (``.xml.gz`` compresses) for replay in ``sumo-gui``.
    fcd_period_s : float
    max_day_s : float
        Movements not finished by then fail ("did not finish").
    gridlock_s : float
        A day on which no aircraft on the taxiways has moved for this long, with aircraft
        on them, is gridlocked: the round ends there and every unfinished movement fails
        (``"gridlock: ..."``, the time in :attr:`DayResult.gridlock_at_s`) instead of
        standing on to ``max_day_s``. Waits the standstill watchdog accepts (at holds, in
        a queue behind one) count as standing: nothing at an airport waits an hour with
        nothing else moving. 0: off. Default 3600 s.
    claim_after_s : float
        A waiting segment request blocks later opposite requests once it has waited this long
        (before, they may overtake it): throughput first, no starvation.
    first_after_s : float
        A request made on the way (its aircraft stands on a taxiway) ignores claims, so
        that it never waits on aircraft queued behind it; one that has waited this long
        holds back every later request the other way, those made on the way too, unless
        holding one back would close a cycle of waits
        (:meth:`.reservation.DirectionalReservation.grant`, :meth:`_Day.may_hold_back`).
        Without it, streams of arrivals coming off the runways starved aircraft waiting
        the other way. First rounds (``inf`` against the default 900 s): full EDDF day,
        stops longer than 15 minutes 228 -> 95 (0.46 million -> 0.11 million
        aircraft-seconds, the longest 89 -> 28 minutes), the day's taxi times 515 -> 421 h;
        EHAM's 1,300 movements (generator seed 1) 334 -> 213 stops (0.77 -> 0.33 million
        aircraft-seconds, the longest 128 -> 49 minutes), taxi times 652 -> 486 h, two
        standstills -> none. At 300 s EDDF did as well, but EHAM's queues grew into the
        day (metering waits 1.5 million aircraft-seconds); 600 and 1,200 s did about as
        well as 900 s there. ``inf``: off.
    stand_first_after_s : float
        The same for a departure's request at its stand (and an arrival's at its runway
        exit). Default ``inf`` (off): tried at 900 s (with ``first_after_s`` 300 s), no
        departure of the full EDDF day's first round waited more than an hour at its stand
        for a gap in the arrivals' stream, but the waits moved onto the taxiways
        (arrivals' taxi-time p95 2,114 -> 2,735 s), more departures were out at once, and
        the feedback rounds closed a ring of queues on the loop N.17-N.21 (4 standstills).
    reservation : str
        When a movement reserves its two-way segments (:meth:`_Day.setup_reservation`):
        ``"progressive"`` (default) stretch by stretch on the way: each run of two-way
        segments is requested when the aircraft enters the one-way stretch before it, where
        it waits for it clear of junctions and of nodes where pushbacks end
        (:meth:`_Day._chunk_wait_s`); with departure metering (``departure_limit``) the full
        EDDF day stayed clean over two feedback rounds, its first round with a quarter of the
        gate holds of ``"deferred"``; ``"deferred"`` all of them in one request, made when
        the aircraft enters the last one-way stretch before the first of them (at the stand
        or runway exit if there is none long enough to wait in): a departure holds its whole
        route from its pushback, which on the full EDDF day keeps departures at their stands
        for hours; ``"route"`` all of them before it starts.
    flows : tuple of Flow, optional
        One-way standard flows; default: ``fleets/flows/<ICAO>.toml`` if it exists.
    orient_rounds : int
        Rounds of the day's flow orientation (:meth:`_Day.orient`): taxiway segments the
        planned routes use in both directions get the direction most routes use, and routes
        against it are re-planned where a way within ``orient_detour`` exists. 0: off.
    orient_detour : float
        Router weight factor of an edge against its day's orientation (a route accepts a
        detour up to this many times the length it avoids).
    follow : bool
        Clear an aircraft out of its stand or runway exit behind aircraft still coming the
        other way on some of its two-way segments when they will have left them before it gets
        there (:data:`FOLLOW_MARGIN_M`); it stops before such a segment if they have not
        (:meth:`_Day.may_follow`), and is never cleared out behind an aircraft still pushing
        back to the node where it would wait. False: it waits until they have left.
    departure_limit : int
        Departure metering (*N-control*, as airports sequence off-block times from the
        departure queue): at most this many departures per runway between their release
        from the stand and their take-off; a departure beyond it waits at its stand with its
        engines off, first scheduled first released (the wait counts in its gate hold and
        in the summary's ``metering_wait_total_s``). 0: no metering. Default
        :data:`DEPARTURE_LIMIT`. Without it, the stretch-by-stretch rule let so many
        departures out at the banks that queues on the one-way loops closed into a ring
        (three standstills in the full EDDF day's second feedback round).
    departure_sequencing : bool
        Pre-departure sequencing (A-CDM, :mod:`etaxi_cosim.traffic.sequence`): before the
        day starts, each runway's take-offs are planned first come first served on each
        departure's off-block time plus its expected taxi-out time (its route at its
        vehicle's free taxi speed, :meth:`_Day.expected_taxi_out_s`), one
        ``runway.departure_separation_s`` apart and clear of the scheduled landings; a
        departure does not request its start before its target start-up approval time
        (TSAT): it waits at its stand, engines off, instead of in the runway queue (counted
        in its gate hold and in the summary's ``sequence_wait_total_s``). The plan depends
        on the schedule and the aircraft only, so every round of the feedback loop gets the
        same TSATs. Default True.
    """

    seed: int = 0
    step_length_s: float = 1.0
    watchdog_s: float = 600.0
    proximity_m: float = 15.0
    runway: RunwayParams = field(default_factory=RunwayParams)
    fcd_file: Path | None = None
    fcd_period_s: float = 5.0
    max_day_s: float = 2 * 86400.0
    gridlock_s: float = 3600.0
    flows: tuple[Flow, ...] | None = None
    claim_after_s: float = 180.0
    first_after_s: float = 900.0
    stand_first_after_s: float = math.inf
    reservation: str = "progressive"
    orient_rounds: int = 4
    orient_detour: float = 4.0
    follow: bool = True
    departure_limit: int = DEPARTURE_LIMIT
    departure_sequencing: bool = True

    def __post_init__(self) -> None:
        if not isinstance(self.departure_sequencing, bool):
            raise InputError(
                f"must be true or false, got {self.departure_sequencing!r}",
                field="departure_sequencing",
            )
        for name in ("first_after_s", "stand_first_after_s"):
            if not getattr(self, name) >= 0.0:
                raise InputError(
                    f"must be >= 0 s (inf: off), got {getattr(self, name)}", field=name
                )
        if not self.gridlock_s >= 0.0:
            raise InputError(f"must be >= 0 s (0: off), got {self.gridlock_s}", field="gridlock_s")
        limit = self.departure_limit
        if isinstance(limit, bool) or not isinstance(limit, int) or limit < 0:
            raise InputError(
                f"must be >= 0 (0: no metering), got {self.departure_limit}",
                field="departure_limit",
            )


@dataclass(frozen=True)
class ImposedMotion:
    """A motion an aircraft follows where traffic allows: ``s(t)`` in time, or ``v(s)``.

    Attributes
    ----------
    s_m, v_mps : ndarray
        Path position [m] from the movement's start and speed [m/s]; ``s_m`` increasing.
    min_speed_mps : float
        Floor of the commanded speed once the imposed motion has run out (or, for a
        speed-vs-path profile, everywhere), so that the aircraft never stays pinned where the
        traffic of this run no longer stops it.
    t_s : ndarray, optional
        Time [s] from the movement's start of each ``s_m`` sample (a position-over-time
        trace, :meth:`from_time_trace`). Then the aircraft follows ``s(t)`` in time
        (:meth:`speed_command`): it is where the trace says at the trace's time unless
        traffic or a holding point keeps it back, and the delay SUMO's speed lag would add
        is corrected. Without it, ``v(s)`` is imposed as a speed-vs-path law.
    planned_start_s : float, optional
        Time of day [s] the motion was planned to start at (with ``t_s``). An aircraft that
        starts later follows the planned times of day instead of shifting them all by its
        lateness: it catches up within its speed limits, as an aircraft given a target time
        at the runway would (it does not wait for the plan when it starts earlier). Without
        it, ``t_s`` counts from the aircraft's actual start.
    """

    s_m: np.ndarray
    v_mps: np.ndarray
    min_speed_mps: float = 0.5
    t_s: np.ndarray | None = None
    planned_start_s: float | None = None

    #: Time constant of the position correction of :meth:`speed_command` [s].
    CORRECTION_S = 3.0

    def speed_at(self, s_m: float) -> float:
        """Speed-vs-path law [m/s] at path position ``s_m``."""
        return max(float(np.interp(s_m, self.s_m, self.v_mps)), self.min_speed_mps)

    def time_origin_s(self, start_s: float) -> float:
        """The time of day ``t_s`` counts from for an aircraft that started at ``start_s``."""
        if self.planned_start_s is None:
            return start_s
        return min(start_s, self.planned_start_s)

    def speed_command(self, t_rel_s: float, s_m: float, v_max_mps: float) -> float:
        """Speed to command now [m/s], ``t_rel_s`` after the movement's start at ``s_m``.

        Time-following (``t_s`` given): feed-forward of the trace's speed at ``t_rel_s``
        plus the correction ``(s_target(t_rel_s) - s_m) / CORRECTION_S``, clipped to
        ``[0, v_max_mps]``; past the trace's end at least :attr:`min_speed_mps`. Callers
        pass ``t_rel_s`` one step ahead (SUMO applies a commanded speed in the next step).
        """
        if self.t_s is None:
            return min(self.speed_at(s_m), v_max_mps)
        s_target = float(np.interp(t_rel_s, self.t_s, self.s_m))
        v_ff = float(np.interp(t_rel_s, self.t_s, self.v_mps))
        v = v_ff + (s_target - s_m) / self.CORRECTION_S
        if t_rel_s >= self.t_s[-1]:
            v = max(v, self.min_speed_mps)
        return float(min(max(v, 0.0), v_max_mps))

    @classmethod
    def from_time_trace(
        cls,
        t_s: np.ndarray,
        s_m: np.ndarray,
        t0_s: float | None = None,
        *,
        planned_start_s: float | None = None,
    ) -> ImposedMotion:
        """From a position-over-time trace ``s(t)`` (e.g. a simulated ETS movement).

        ``t_s`` is taken relative to ``t0_s``, the movement's start (default: the first
        sample; pass ``trace.start_s`` for a SUMO trace, whose first sample is one step after
        the start); the speed is
        ``ds/dt``. Samples where ``s`` goes back (noise) are dropped so that ``s`` never
        decreases; standing still is kept (the aircraft then waits as the trace did).
        """
        t = np.asarray(t_s, dtype=float)
        s = np.asarray(s_m, dtype=float)
        if len(t) < 2 or len(t) != len(s):
            raise SimulationError("an imposed motion needs matching t and s with >= 2 samples")
        if not np.all(np.diff(t) > 0):
            raise SimulationError("an imposed motion needs strictly increasing times")
        s = np.maximum.accumulate(s)
        v = np.maximum(np.gradient(s, t), 0.0)
        return cls(
            s, v, t_s=t - (t[0] if t0_s is None else float(t0_s)), planned_start_s=planned_start_s
        )


@dataclass(frozen=True)
class Failure:
    """A movement that could not be simulated, with the reason."""

    flight_id: str
    key: str
    reason: str
    time_s: float


@dataclass(frozen=True)
class DayResult:
    """Everything a day run produced.

    Attributes
    ----------
    movements : int
        Movements handed in (valid schedule rows).
    traces : tuple of MovementTrace
        Completed movements.
    failures : tuple of Failure
    runway_uses : tuple of RunwayUse
    standstills : tuple of Standstill
    collisions : tuple of Collision
        As detected by SUMO, one per step and pair while they overlap (the summary counts
        each pair once).
    proximity_conflicts : tuple of (t_s, vehicle_a, vehicle_b, distance_m)
    teleports : int
    airborne_hold_s : dict
        Landing delay per arrival (touchdown later than scheduled) [s].
    gate_hold_s : dict
        Off-block delay per departure [s].
    path_deviation_max_m : float
        Largest distance between SUMO's position and the path geometry at the same ``s``.
    sim_end_s, wall_time_s : float
    gridlock_at_s : float or None
        When the day was found gridlocked (``SimulationOptions.gridlock_s``) and ended;
        None: it was not.
    sumo_step_time_s, sumo_steps :
        Wall time of SUMO's own stepping (``simulationStep``) and its number of calls: the rest
        of ``wall_time_s`` is this layer's own work.
    reservation_wait_s : dict
        Time the movements waited for their segment reservations, by what held them up: a
        two-way segment (``"-S.2|S.2"``: SUMO edges ``-S.2`` and ``S.2``) or a pushback-end
        lock (``"node:209"``) that aircraft the other way held, or ``"claims"`` (earlier
        requests waiting for it) [s]. The summary names the ten largest: where the day's
        gate and exit holds come from.
    followed : int
        Movements cleared out behind aircraft still coming the other way on some of their
        two-way segments (``SimulationOptions.follow``).
    gate_overruns : int
        Of those, segments entered before the aircraft the other way had left (must be 0).
    give_ways : tuple of (t_s, movement key, segment)
        Deadlocks broken by giving way: at a gate, the aircraft waiting there gave up its
        grant behind the aircraft coming the other way and requested the segment anew
        (:meth:`_Day.give_way`); or a taxi leg SUMO could not set down gave up a stretch it
        held ahead (:meth:`_Day.give_way_ahead`), one entry per segment.
    metering_wait_s : dict
        Time each departure waited at its stand for departure metering
        (``SimulationOptions.departure_limit``), ready to go otherwise [s].
    sequence_wait_s : dict
        Target start-up approval time minus scheduled off-block time of each departure the
        pre-departure sequence holds at its stand (``SimulationOptions.departure_sequencing``)
        [s].
    """

    airport: str
    movements: int
    traces: tuple[MovementTrace, ...]
    failures: tuple[Failure, ...]
    runway_uses: tuple[RunwayUse, ...]
    standstills: tuple[Standstill, ...]
    collisions: tuple[Collision, ...]
    proximity_conflicts: tuple[tuple[float, str, str, float], ...]
    teleports: int
    airborne_hold_s: dict[str, float]
    gate_hold_s: dict[str, float]
    path_deviation_max_m: float
    sim_end_s: float
    wall_time_s: float
    junction_forced: int = 0  # entries into a junction another way through held
    reservation_wait_s: dict[str, float] = field(default_factory=dict)
    followed: int = 0
    gate_overruns: int = 0
    sumo_step_time_s: float = 0.0
    sumo_steps: int = 0
    metering_wait_s: dict[str, float] = field(default_factory=dict)
    sequence_wait_s: dict[str, float] = field(default_factory=dict)
    give_ways: tuple[tuple[float, str, str], ...] = ()
    gridlock_at_s: float | None = None

    @property
    def completed(self) -> int:
        return len(self.traces)

    def summary(self) -> dict:
        """The figures of ``summary.json`` (times in s)."""
        taxi = np.array([t.taxi_time_s for t in self.traces]) if self.traces else np.zeros(0)
        holds = [h.delay_s for t in self.traces for h in t.holding_points]

        def stat(a, f) -> float | None:
            return float(f(a)) if len(a) else None

        by_kind = {}
        for kind in ("departure", "arrival"):
            k = np.array([t.taxi_time_s for t in self.traces if t.kind == kind])
            by_kind[kind] = {
                "completed": int(len(k)),
                "taxi_time_median_s": stat(k, np.median),
                "taxi_time_p95_s": stat(k, lambda a: np.percentile(a, 95)),
            }
        return {
            "airport": self.airport,
            "movements": self.movements,
            "completed": self.completed,
            "failed": [
                {"flight": f.flight_id, "key": f.key, "reason": f.reason} for f in self.failures
            ],
            "teleports": self.teleports,
            "collisions": len({frozenset((c.collider, c.victim)) for c in self.collisions}),
            "proximity_conflicts": len(self.proximity_conflicts),
            "junction_forced_entries": self.junction_forced,
            "followed": self.followed,
            "gate_overruns": self.gate_overruns,
            "give_ways": len(self.give_ways),
            "standstills": len(self.standstills),
            "gridlock_at_s": self.gridlock_at_s,
            "taxi_time_median_s": stat(taxi, np.median),
            "taxi_time_p95_s": stat(taxi, lambda a: np.percentile(a, 95)),
            "hold_delay_mean_s": float(np.mean(holds)) if holds else 0.0,
            "holding_point_passes": len(holds),
            "airborne_hold_mean_s": float(np.mean(list(self.airborne_hold_s.values())))
            if self.airborne_hold_s
            else 0.0,
            "gate_hold_mean_s": float(np.mean(list(self.gate_hold_s.values())))
            if self.gate_hold_s
            else 0.0,
            "by_kind": by_kind,
            "runway_uses": len(self.runway_uses),
            "path_deviation_max_m": self.path_deviation_max_m,
            "reservation_wait_total_s": float(sum(self.reservation_wait_s.values())),
            "reservation_wait_top_s": dict(
                sorted(self.reservation_wait_s.items(), key=lambda kv: (-kv[1], kv[0]))[:10]
            ),
            "metered_departures": len(self.metering_wait_s),
            "metering_wait_total_s": float(sum(self.metering_wait_s.values())),
            "sequenced_departures": len(self.sequence_wait_s),
            "sequence_wait_total_s": float(sum(self.sequence_wait_s.values())),
            "sim_end_s": self.sim_end_s,
            "wall_time_s": self.wall_time_s,
            "sumo_step_time_s": self.sumo_step_time_s,
            "sumo_steps": self.sumo_steps,
        }


# ---------------------------------------------------------------------------------------
# planning
# ---------------------------------------------------------------------------------------


@dataclass
class _Hold:
    index: int  # route index (whole movement) of the holding-point edge
    meta: HoldMeta
    purpose: str  # line_up | crossing
    s_m: float = 0.0
    s_vacate_m: float = 0.0
    arrival_s: float | None = None
    release_s: float | None = None
    clearance_s: float | None = None
    cleared_ahead: bool = False  # advance clearance: the aircraft rolls through


@dataclass
class _Leg:
    veh: str
    edges: list[str]
    offset: int  # index of the leg's first edge in the movement's edge list
    reverse: bool
    lanes: list[str] = field(default_factory=list)
    lane_s0: list[float] = field(default_factory=list)
    s0_m: float = 0.0  # path position of the leg start
    length_m: float = 0.0
    depart_pos_m: float = 0.0
    arrival_pos_m: float | None = None
    passages: list[Passage] = field(default_factory=list)  # path positions
    passed_j: int = 0  # passages before this one are left behind


#: prefix of a waiting request in the watchdog's chains (its aircraft is not on the network)
_REQUEST = "request:"


@dataclass
class _Move:
    m: Movement
    vtype: AircraftVehicle
    legs: list[_Leg]
    holds: list[_Hold]
    extra_locks: list[tuple[int, SegmentUse]]
    runway_name: str
    roll_s: float = 0.0
    disconnect_s: float = 0.0
    phase: str = "scheduled"
    leg_i: int = 0
    next_hold: int = 0
    start_s: float | None = None
    requested_s: float | None = None  # departure: released from its stand's queue to request
    end_s: float | None = None
    t: list[float] = field(default_factory=list)
    s: list[float] = field(default_factory=list)
    v: list[float] = field(default_factory=list)
    stops: list[Stop] = field(default_factory=list)
    wait_from_s: float = 0.0
    land_s: float | None = None
    vacate_pending: list[_Hold] = field(default_factory=list)
    stopped_since: float | None = None
    last_index: int = -1
    deviation_m: float = 0.0
    imposed: ImposedMotion | None = None
    towing: bool = False
    chunks: list[tuple[int, int, int, float]] = field(default_factory=list)
    next_chunk: int = 0
    waiting_chunk: int | None = None
    junction_wait: str | None = None  # node it stops before until the junction is free
    #: gated segments ahead: (stop position [m], holder, segment), in route order
    gates: list[tuple[float, str, str]] = field(default_factory=list)
    gate_wait: bool = False  # braking for a gate
    lined_up: bool = False  # on the runway, waiting to start its roll
    edge_s: list[float] | None = None  # path position of each route edge's start [m]
    #: route index -> where it would wait for a gated segment there [m] (None: it may not)
    follow_stop: dict[int, float | None] = field(default_factory=dict)

    @property
    def key(self) -> str:
        return self.m.key

    @functools.cached_property
    def edges(self) -> list[str]:
        # the legs are fixed once planned
        return [e for leg in self.legs for e in leg.edges]

    @property
    def leg(self) -> _Leg:
        return self.legs[self.leg_i]


class _Day:
    def __init__(
        self,
        meta: AirportMeta,
        movements: Sequence[Movement],
        options: SimulationOptions,
        imposed: Mapping[str, ImposedMotion],
        on_trace: Callable[[MovementTrace], None] | None,
        progress: Callable[[float, int, int], None] | None,
        not_before: Mapping[str, float] | None = None,
        request_from: Mapping[str, float] | None = None,
    ) -> None:
        self.meta = meta
        self.movements = sorted(movements, key=lambda m: (m.time_s, m.key))
        self.opt = options
        self.flows = options.flows if options.flows is not None else load_flows(meta.icao)
        self.imposed = dict(imposed)
        self.not_before = dict(not_before or {})
        self.request_from = dict(request_from or {})
        self.on_trace = on_trace
        self.progress = progress
        self.moves: dict[str, _Move] = {}
        self.failures: list[Failure] = []
        self.traces: list[MovementTrace] = []
        self.by_veh: dict[str, _Move] = {}
        self.events: list[tuple[float, int, str, str]] = []
        self._seq = 0
        self.hold_by_edge = {h.edge: h for h in meta.holding_points.values()}
        self.vtypes: dict[str, AircraftVehicle] = {}
        self.proximity: list[tuple[float, str, str, float]] = []
        self._prox_pairs: set[tuple[str, str]] = set()
        self.airborne: dict[str, float] = {}
        self.gate: dict[str, float] = {}
        self.lane_len: dict[str, float] = {}
        self.lane_shape: dict[str, np.ndarray] = {}
        self.lane_geo: dict[str, np.ndarray] = {}
        self.lane_scaled: dict[str, np.ndarray] = {}
        self.route_cache: dict[tuple[str, str], tuple[str, ...]] = {}
        self._limits: dict[str, float] = {}  # lane -> its speed limit [m/s]
        self.waiting_stand: list[_Move] = []
        self.landing_wait: list[_Move] = []
        self.exit_wait: list[_Move] = []
        #: departures lined up at the end of their route, off SUMO's network (see
        #: :meth:`leg_arrived`), until they may roll
        self.roll_wait: list[_Move] = []
        # stand sequencing: the aircraft of a departure must have arrived; an arrival's stand
        # must have been left by every departure scheduled before it
        self.stand_seq: dict[str, list[Movement]] = {}
        for m in self.movements:
            self.stand_seq.setdefault(m.stand, []).append(m)
        self.done_keys: set[str] = set()
        self.started_keys: set[str] = set()
        # stand readiness changes only when a movement starts, ends or begins to wait
        self._stands_dirty = False
        self.jlocks = JunctionLocks()
        self._triu: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.junction_forced = 0  # entries into a junction another passage held
        #: node -> room a taxi leg starting there after a pushback needs behind it [m]
        self._push_room: dict[str, float] = {}
        #: departure metering: runway -> departures released from their stands that have
        #: not taken off; departure -> since when metering holds it at its stand [s]
        self.metered: dict[str, set[str]] = {}
        self._metered_since: dict[str, float] = {}
        self.metering_wait: dict[str, float] = {}
        #: deadlocks broken by giving way (:meth:`give_way`, :meth:`give_way_ahead`):
        #: (time, movement, segment)
        self.gave_way: list[tuple[float, str, str]] = []
        self._next_give_way_s = -math.inf
        #: when the day was found gridlocked (:meth:`check_gridlock`)
        self.gridlock_at: float | None = None
        #: legs SUMO has not set down yet: vehicle -> since when [s] (:meth:`give_way_ahead`)
        self._pending_since: dict[str, float] = {}
        #: pre-departure sequence: departure -> TSAT minus its scheduled off-block time [s]
        self.sequence_wait: dict[str, float] = {}

    # -- helpers -------------------------------------------------------------------------
    def push(self, t: float, key: str, action: str) -> None:
        self._seq += 1
        heapq.heappush(self.events, (t, self._seq, key, action))

    def length(self, lane: str) -> float:
        if lane not in self.lane_len:
            self.lane_len[lane] = self.sumo.lane_length_m(lane)
        return self.lane_len[lane]

    def shape(self, lane: str) -> np.ndarray:
        if lane not in self.lane_shape:
            self.lane_shape[lane] = self.sumo.lane_shape(lane)
        return self.lane_shape[lane]

    def lane_arc(self, lane: str) -> np.ndarray:
        """:func:`_arc_length` of the lane's shape (computed once per lane)."""
        if lane not in self.lane_geo:
            self.lane_geo[lane] = _arc_length(self.shape(lane))
        return self.lane_geo[lane]

    def lane_s(self, lane: str) -> np.ndarray:
        """Position [m] of each point of the lane's shape from its start: its arc lengths
        scaled to SUMO's lane length (computed once per lane)."""
        if lane not in self.lane_scaled:
            geo = self.lane_arc(lane)
            scale = self.length(lane) / geo[-1] if geo[-1] > 0 else 0.0
            self.lane_scaled[lane] = geo * scale
        return self.lane_scaled[lane]

    def lane_point(self, lane: str, frac: float) -> tuple[float, float]:
        """:func:`_point_along` the lane's shape, its arc lengths computed once."""
        return _point_along(self.shape(lane), frac, self.lane_arc(lane))

    def route(self, a: str, b: str, vtype: str) -> tuple[str, ...]:
        k = (a, b)
        if k not in self.route_cache:
            self.route_cache[k] = self.sumo.find_route(a, b, vtype)
        return self.route_cache[k]

    def _dead_end(self, node: str, twin: str | None) -> bool:
        """Whether no edge but ``twin`` leaves ``node``: an edge ending there is left only by
        a U-turn onto its twin."""
        return all(e == twin for e in self._node_edges[0].get(node, []))

    def _u_turn(self, edges: Sequence[str]) -> str | None:
        """The first edge of a forward route after which it turns back onto the same
        segment (its twin), or ``None``: a U-turn no aircraft taxiing forward makes (the
        cusp at a pushback's end lies between two legs, never inside one)."""
        for a, b in zip(edges, edges[1:], strict=False):
            if self.meta.edges[a].twin == b:
                return a
        return None

    # -- set-up --------------------------------------------------------------------------
    def setup_network(self) -> None:
        sumo = self.sumo
        taxiways = {e: em.taxiway for e, em in self.meta.edges.items() if em.kind == "taxiway"}
        self.against = edges_against_flows(taxiways, lambda e: self.shape(f"{e}_0"), self.flows)
        self.minority: dict[str, float] = {}  # edge -> extra planning cost [m], see orient()
        self.base_weight: dict[str, float] = {}
        for e, em in self.meta.edges.items():
            penalty = {"runway": _RUNWAY_PENALTY_S, "stand": _STAND_PENALTY_S}.get(em.kind, 0.0)
            if e in self.against:
                penalty += _AGAINST_FLOW_PENALTY_S
            if self._dead_end(sumo.edge_nodes(e)[1], em.twin):
                penalty += _DEAD_END_PENALTY_S
            self.base_weight[e] = em.length_m / 10.0 + penalty
            sumo.set_travel_time(e, self.base_weight[e])
        for lane in sumo.lane_ids():
            edge = lane.rsplit("_", 1)[0]
            em = self.meta.edges.get(edge)
            if em is not None and em.kind == "runway":
                continue  # rolls are not driven in SUMO
            sumo.set_lane_max_speed(lane, self._lane_limit(lane))

    def vtype(self, m: Movement) -> AircraftVehicle:
        k = f"{m.aircraft_type}+{m.ets}" if m.ets else m.aircraft_type
        if k not in self.vtypes:
            vt = aircraft_vehicle(m.aircraft_type, m.ets)
            self.sumo.add_vehicle_type(vt)
            self.vtypes[k] = vt
        return self.vtypes[k]

    def plan(self, m: Movement) -> _Move:
        meta = self.meta
        vt = self.vtype(m)
        stand = meta.stand(m.stand)
        rw = meta.runway(m.runway)
        if m.kind == "departure":
            entries = [
                h for h in meta.holds_for(m.runway, "entry") if m.runway in h.runway_edges
            ] or [h for h in meta.holds_for(m.runway) if m.runway in h.runway_edges]
            if not entries:
                raise SimulationError(f"runway {m.runway} has no entry holding point")
            thr = next(t for t in rw.thresholds if t.designator == m.runway)
            entries.sort(key=lambda h: (math.hypot(h.x_m - thr.x_m, h.y_m - thr.y_m), h.id))
            d0 = math.hypot(entries[0].x_m - thr.x_m, entries[0].y_m - thr.y_m)
            near = [
                h for h in entries if math.hypot(h.x_m - thr.x_m, h.y_m - thr.y_m) <= d0 + 400.0
            ]
            options = []
            last_err: Exception | None = None
            pushes = self.pushback_options(stand) if stand.pushback_edges else [((), [None])]
            for h in near:  # full-length entries: the one with the shortest route
                for pb, firsts in pushes:
                    for first in firsts:
                        try:
                            if first is not None:
                                taxi = list(self.route(first, h.edge, vt.type_id))
                            else:
                                taxi = list(self.route(stand.departure_edge, h.edge, vt.type_id))
                            taxi += list(
                                self.route(h.edge, h.runway_edges[m.runway], vt.type_id)[1:]
                            )
                        except SimulationError as exc:
                            last_err = exc
                            continue
                        turn = self._u_turn(taxi)
                        if turn is not None:
                            last_err = SimulationError(
                                f"the route makes a U-turn at the end of {turn}"
                            )
                            continue
                        cost = sum(self.meta.edges[e].length_m for e in taxi[:-1])
                        cost += sum(_AGAINST_FLOW_PENALTY_S for e in taxi if e in self.against)
                        cost += sum(self.minority.get(e, 0.0) for e in taxi)
                        extra = pb[len(stand.pushback_edges) :]
                        cost += _PUSH_EXTENSION_WEIGHT * sum(
                            self.meta.edges[e].length_m for e in extra
                        )
                        options.append((cost, h.id, tuple(pb), taxi))
            if not options and stand.pushback_edges:
                # no forward edge that fits the pushback leads to the runway (the network
                # lacks the turn): taxi off as the network allows (the travelled direction
                # then does not reverse at the pushback end; the onboard layer turns the
                # standing aircraft)
                pb = tuple(stand.pushback_edges)
                for h in near:
                    try:
                        taxi = list(self.route(pb[-1], h.edge, vt.type_id)[1:])
                        taxi += list(self.route(h.edge, h.runway_edges[m.runway], vt.type_id)[1:])
                    except SimulationError as exc:
                        last_err = exc
                        continue
                    turn = self._u_turn(taxi)
                    if turn is not None:
                        last_err = SimulationError(f"the route makes a U-turn at the end of {turn}")
                        continue
                    options.append((sum(self.meta.edges[e].length_m for e in taxi), h.id, pb, taxi))
            if not options:
                raise SimulationError(
                    f"no route from stand {m.stand} to runway {m.runway}: {last_err}"
                )
            _, _, pb, taxi = min(options)
            legs = []
            if stand.pushback_edges:
                legs.append(_Leg(f"{m.key}~pushback", list(pb), 0, True))
            legs.append(_Leg(m.key, taxi, sum(len(leg.edges) for leg in legs), False))
            lock_node = stand.pushback_end.node
            first_taxi = legs[-1].offset + 1  # lock held until the first taxi edge is left
            locks = [(first_taxi, SegmentUse(f"node:{lock_node}", 0))]
            move = _Move(m, vt, legs, [], locks, rw.name)
            move.disconnect_s = (
                DISCONNECT_S["ets" if m.ets else "tug"] if stand.pushback_edges else 0.0
            )
        else:
            exits = list(rw.exits.get(m.runway, ()))
            exits = [
                e for e in exits if meta.edges.get(e.edge) and meta.edges[e.edge].kind != "runway"
            ]
            if not exits:
                raise SimulationError(f"runway {m.runway} has no exit")
            order = [e for e in exits if e.distance_m >= MIN_EXIT_DISTANCE_M] + sorted(
                (e for e in exits if e.distance_m < MIN_EXIT_DISTANCE_M),
                key=lambda e: -e.distance_m,
            )
            # into the stand along its taxi-in edges (its pushback's twins) from the first of
            # them the route reaches without a U-turn: where the pushback went on through a
            # junction into a stub (EHAM's S stands), the arrival turns in at that junction
            # instead of driving into the stub to turn round
            taxi_in = list(stand.taxi_in_edges) or [stand.arrival_edge]
            last_err = None
            for ex in order:
                for k, target in enumerate(taxi_in):
                    try:
                        route = list(self.route(ex.edge, target, vt.type_id)) + taxi_in[k + 1 :]
                    except SimulationError as exc:
                        last_err = exc
                        continue
                    turn = self._u_turn(route)
                    if turn is None:
                        break
                    last_err = SimulationError(
                        f"the route from exit {ex.edge} makes a U-turn at the end of {turn}"
                    )
                else:
                    continue
                break
            else:
                raise SimulationError(
                    f"no route from runway {m.runway} to stand {m.stand}: {last_err}"
                )
            leg = _Leg(m.key, route, 0, False)
            exit_lane_len = self.length(f"{ex.edge}_0")
            leg.depart_pos_m = min(exit_lane_len, meta.hold_distance_m)
            leg.arrival_pos_m = self.length(f"{route[-1]}_0")
            # no node lock: holding one for the whole taxi-in would serialise every stand of a
            # shared pushback end; the taxi-in edges themselves are reserved against pushbacks
            move = _Move(m, vt, [leg], [], [], rw.name)
            move.roll_s = landing_roll_s(ex.distance_m)
        self._geometry(move)
        self._holds(move)
        move.imposed = self.imposed.get(m.key)
        return move

    @functools.cached_property
    def _node_edges(self) -> tuple[dict[str, list[str]], dict[str, list[str]]]:
        """(node -> the edges leaving it, node -> the edges leading into it, its own junction
        lanes' internal edges ``:node_i`` among them), looked at once per day."""
        out: dict[str, list[str]] = {}
        into: dict[str, list[str]] = {}
        for e in self.meta.edges:
            a, b = self.sumo.edge_nodes(e)
            out.setdefault(a, []).append(e)
            into.setdefault(b, []).append(e)
        for e in self.sumo.edge_ids(internal=True):
            if e.startswith(":"):
                into.setdefault(e[1:].rsplit("_", 1)[0], []).append(e)
        return out, into

    def _edges_from(self, node: str) -> list[str]:
        return self._node_edges[0].get(node, [])

    def _forward_starts(self, push_edges: Sequence[str]) -> list[str]:
        """Edges leaving the end of ``push_edges`` against the push's travel direction."""
        last = push_edges[-1]
        node = self.sumo.edge_nodes(last)[1]
        push = _end_direction(self.shape(f"{last}_0"), at_start=False)
        out = []
        for e in self._edges_from(node):
            if self.meta.edges[e].kind == "stand" or e in push_edges:
                continue
            d = _end_direction(self.shape(f"{e}_0"), at_start=True)
            if float(np.dot(push, d)) < 0.0:  # travel direction turns by more than 90 deg
                out.append(e)
        return sorted(out)

    def pushback_options(self, stand) -> list[tuple[tuple[str, ...], list[str]]]:
        """Pushback legs and the edges a departure may then taxi forward on (thesis 2.2).

        The nose points against the pushback's travel direction, so the first forward edge
        must leave the pushback end within 90 deg of the reversed push direction (taxiing on
        in the direction pushed is impossible). The stand's own pushback edges come first;
        where no forward edge fits their end (schematic stand links converging on one
        taxiway node), the push goes on along one taxiway edge that continues the push
        (direction change under 90 deg, connected in SUMO) and the aircraft taxis forward
        from its end. If nothing fits, the stand's own pushback with every forward edge
        (the travelled direction then does not reverse: reported by the path check).
        """
        base = tuple(stand.pushback_edges)
        out = []
        firsts = self._forward_starts(base)
        if firsts:
            out.append((base, firsts))
        last = base[-1]
        push = _end_direction(self.shape(f"{last}_0"), at_start=False)
        for e in self._edges_from(self.sumo.edge_nodes(last)[1]):
            if self.meta.edges[e].kind != "taxiway":
                continue
            if float(np.dot(push, _end_direction(self.shape(f"{e}_0"), at_start=True))) <= 0:
                continue
            try:
                self.sumo.route_lanes([last, e])
            except SimulationError:
                continue  # not connected in SUMO
            ext = (*base, e)
            f = self._forward_starts(ext)
            if f:
                out.append((ext, f))
        if not out:
            node = self.sumo.edge_nodes(last)[1]
            out.append(
                (
                    base,
                    sorted(e for e in self._edges_from(node) if self.meta.edges[e].kind != "stand"),
                )
            )
        return out

    def _geometry(self, move: _Move) -> None:
        s = 0.0
        cusp: tuple[str, float] | None = None  # node and path position where a push ended
        for leg in move.legs:
            leg.lanes = self.sumo.route_lanes(leg.edges)
            leg.s0_m = s
            acc = 0.0
            leg.lane_s0 = []
            for lane in leg.lanes:
                leg.lane_s0.append(acc)
                acc += self.length(lane)
            leg.length_m = acc - leg.depart_pos_m
            x0 = s - leg.depart_pos_m
            leg.passages = passages(
                leg.lanes,
                [x0 + a for a in leg.lane_s0],
                [self.length(lane) for lane in leg.lanes],
            )
            if leg.reverse:
                # the pushback ends at a node through traffic passes: the aircraft holds it
                # from its own length before the end of the push to the end of its
                # disconnect stop (stand links may run alongside the taxiway: one halted
                # for the node must stand a length back from passing traffic) ...
                node = self.sumo.edge_nodes(leg.edges[-1])[1]
                end = s + acc - leg.depart_pos_m
                ask = max(end - move.vtype.length_m, s + JUNCTION_PAD_M + 1.0)
                ask = min(ask, end)
                leg.passages.append(Passage(node, (PUSHBACK_PASSAGE, move.key), ask, end))
                cusp = (node, end)
            elif cusp is not None:
                # ... and, driven off from there, keeps through traffic out of it until its
                # tail has left it (:meth:`_junction_cap`)
                node, end = cusp
                leg.passages.insert(0, Passage(node, (TAIL_PASSAGE, move.key), end, end))
                cusp = None
            if leg.arrival_pos_m is not None:
                leg.length_m -= self.length(leg.lanes[-1]) - leg.arrival_pos_m
            s += leg.length_m

    def _edge_start_s(self, move: _Move, index: int) -> float:
        """Path position [m] of the start of movement edge ``index``."""
        for leg in move.legs:
            if leg.offset <= index < leg.offset + len(leg.edges):
                lane = f"{leg.edges[index - leg.offset]}_0"
                k = leg.lanes.index(lane)
                return leg.s0_m + leg.lane_s0[k] - leg.depart_pos_m
        raise IndexError(index)

    def _holds(self, move: _Move) -> None:
        edges = move.edges
        on_route = [i for i, e in enumerate(edges) if e in self.hold_by_edge]
        line_up = None
        if move.m.kind == "departure":
            own = [i for i in on_route if self.hold_by_edge[edges[i]].runway == move.runway_name]
            line_up = own[-1] if own else None
            if line_up is None:
                raise SimulationError(f"route to runway {move.m.runway} passes no holding point")
        for i in on_route:
            e = edges[i]
            h = self.hold_by_edge[e]
            last = i == line_up
            s_hold = self._edge_start_s(move, i) + self.length(f"{e}_0")
            j = i + 1
            while j < len(edges) and self.meta.edges[edges[j]].kind == "runway":
                j += 1
            if last:
                s_vac = float("inf")
            elif j < len(edges):
                s_vac = self._edge_start_s(move, j) + h.distance_m + move.vtype.length_m
            else:
                s_vac = s_hold
            if not last:
                # hold edge, then "h" continuation to the runway node: clear beyond far side
                s_vac = max(s_vac, s_hold + 2.0 * h.distance_m + move.vtype.length_m)
            move.holds.append(_Hold(i, h, "line_up" if last else "crossing", s_hold, s_vac))

    # -- run -----------------------------------------------------------------------------
    def run(self) -> DayResult:
        wall0 = _time.perf_counter()
        so = SumoOptions(
            step_length_s=self.opt.step_length_s,
            seed=self.opt.seed,
            fcd_file=self.opt.fcd_file,
            fcd_period_s=self.opt.fcd_period_s,
        )
        self.ctl = RunwayController(
            {r.name: r.designators for r in self.meta.runways.values()}, self.opt.runway
        )
        self.watch = Watchdog(self.opt.watchdog_s)
        first = self.movements[0].time_s if self.movements else 0.0
        with Sumo(self.meta.net_path, so) as sumo:
            self.sumo = sumo
            self.setup_network()
            for m in self.movements:
                try:
                    move = self.plan(m)
                except EtaxiError as exc:
                    self.failures.append(Failure(m.flight_id, m.key, f"planning: {exc}", m.time_s))
                    continue
                self.moves[m.key] = move
            self.orient()
            if self.opt.departure_sequencing:
                self.sequence_departures()
            for m in self.movements:
                if m.key not in self.moves:
                    continue
                if m.kind == "arrival":
                    self.push(max(m.time_s - ANNOUNCE_S, 0.0), m.key, "announce")
                    self.push(m.time_s, m.key, "due")
                else:
                    # in the departure sequence from its scheduled time, also when planned
                    # later (:meth:`request`)
                    self.push(m.time_s, m.key, "due")
            self.setup_reservation()
            t0 = max(math.floor(first - ANNOUNCE_S) - 1.0, 0.0)
            if t0 > 0:
                sumo.step(t0)
            self.loop()
            self.ctl.close(sumo.time_s)
            end = sumo.time_s
            self.res.close_waits(end)
            teleports = sumo.teleports
            collisions = tuple(sumo.collisions)
        dev = max((m.deviation_m for m in self.moves.values()), default=0.0)
        return DayResult(
            airport=self.meta.icao,
            movements=len(self.movements),
            traces=tuple(self.traces),
            failures=tuple(self.failures),
            runway_uses=tuple(self.ctl.uses),
            standstills=tuple(self.watch.reported),
            collisions=collisions,
            proximity_conflicts=tuple(self.proximity),
            teleports=teleports,
            airborne_hold_s=self.airborne,
            gate_hold_s=self.gate,
            path_deviation_max_m=float(dev),
            sim_end_s=float(end),
            wall_time_s=_time.perf_counter() - wall0,
            junction_forced=self.junction_forced,
            reservation_wait_s=dict(self.res.wait_by_cause_s),
            followed=self.res.followed,
            gate_overruns=self.res.gate_overrun,
            give_ways=tuple(self.gave_way),
            gridlock_at_s=self.gridlock_at,
            sumo_step_time_s=sumo.step_time_s,
            sumo_steps=sumo.steps,
            metering_wait_s=dict(self.metering_wait),
            sequence_wait_s=dict(self.sequence_wait),
        )

    def expected_taxi_out_s(self, move: _Move) -> float:
        """Expected taxi-out time (A-CDM EXOT) of a planned departure [s]: off-block to its
        line-up holding point with nobody in the way -- its pushback at the pushback speed,
        the disconnect stop, a start from standstill, and the route at the lower of its
        vehicle's top speed and each lane's speed limit."""
        vt = move.vtype
        line_up = [h for h in move.holds if h.purpose == "line_up"]
        end_s = line_up[-1].s_m if line_up else math.inf
        t = move.disconnect_s
        started = False
        for leg in move.legs:
            if leg.reverse:
                t += leg.length_m / PUSHBACK_SPEED_MPS
                continue
            if not started:
                t += vt.max_speed_mps / (2.0 * vt.accel_mps2)  # the start, at full drive
                started = True
            for lane, a in zip(leg.lanes, leg.lane_s0, strict=True):
                lo = leg.s0_m + a - leg.depart_pos_m
                hi = min(lo + self.length(lane), leg.s0_m + leg.length_m, end_s)
                lo = max(lo, leg.s0_m)
                if hi > lo:
                    v = min(vt.max_speed_mps, self._lane_limit(lane))
                    t += (hi - lo) / v
        return t

    def _lane_limit(self, lane: str) -> float:
        """The lane's speed limit [m/s] (:func:`lane_speed_limit_mps`, computed once)."""
        if lane not in self._limits:
            self._limits[lane] = lane_speed_limit_mps(self.shape(lane))
        return self._limits[lane]

    def sequence_departures(self) -> None:
        """Pre-departure sequencing (``SimulationOptions.departure_sequencing``): every planned
        departure's target start-up approval time from :func:`departure_sequence`, kept as
        the earliest time it requests its start (:attr:`request_from`; a later one given from
        outside stays): a request is never granted before it is made."""
        rw_name = {d: r.name for r in self.meta.runways.values() for d in r.designators}
        deps, landings = [], {}
        for m in self.movements:
            move = self.moves.get(m.key)
            if move is None:
                continue
            name = rw_name.get(m.runway, m.runway)
            if m.kind == "arrival":
                landings.setdefault(name, []).append((m.time_s, move.roll_s))
            else:
                deps.append(
                    SequencedDeparture(m.key, name, m.time_s, self.expected_taxi_out_s(move))
                )
        rp = self.opt.runway
        slots = departure_sequence(
            deps,
            landings,
            separation_s=rp.departure_separation_s,
            approach_lock_s=rp.approach_lock_s,
        )
        for key, slot in slots.items():
            wait = slot.tsat_s - self.moves[key].m.time_s
            if wait > 0.5:
                self.sequence_wait[key] = wait
                self.request_from[key] = max(self.request_from.get(key, -math.inf), slot.tsat_s)

    def orient(self) -> None:
        """Orient the day's two-way taxiway segments by their use (a day's standard flows).

        Controllers run a busy airport on one-way flows so that aircraft do not meet nose to
        nose; the source networks do not say which. Each round counts, per taxiway segment
        (an edge and its twin), the planned routes in each direction; the direction fewer
        routes use is weighted ``orient_detour`` times its length in the router, and the
        movements that use it are re-planned. A direction once weighted stays so (the rounds
        converge); segments no route can avoid (a stand's own link, a dead end) stay two-way
        and are reserved (:meth:`setup_reservation`).
        """
        factor = self.opt.orient_detour
        for _ in range(self.opt.orient_rounds):
            count: dict[str, int] = {}
            for move in self.moves.values():
                for e in set(move.edges):
                    count[e] = count.get(e, 0) + 1
            new = []
            for e, n in count.items():
                em = self.meta.edges[e]
                if em.kind != "taxiway" or e in self.minority or not em.twin:
                    continue
                if n < count.get(em.twin, 0):
                    new.append(e)
            if not new:
                break
            for e in sorted(new):
                self.minority[e] = (factor - 1.0) * self.meta.edges[e].length_m
                self.sumo.set_travel_time(e, self.base_weight[e] * factor)
            self.route_cache.clear()
            hit = set(new)
            for key, move in list(self.moves.items()):
                if hit.isdisjoint(move.edges):
                    continue
                try:
                    self.moves[key] = self.plan(move.m)
                except EtaxiError as exc:
                    m = move.m
                    del self.moves[key]
                    self.failures.append(Failure(m.flight_id, m.key, f"planning: {exc}", m.time_s))

    def setup_reservation(self) -> None:
        """Reserve only the segments that planned routes use in both directions, per chunk.

        A *chunk* is a maximal run of such segments along a route; between chunks the route
        runs on edges nobody uses the other way, where an aircraft can wait for its next chunk
        without blocking anyone coming the other way. Each chunk is requested when the
        aircraft enters the one-way stretch before it (the first at off-block or at the runway
        exit); until it is granted, the aircraft brakes to stop before the chunk.
        """
        dirs: dict[str, set[int]] = {}
        segs_all = {}
        for e, em in self.meta.edges.items():
            if em.twin and em.twin in self.meta.edges:
                a, b = sorted((e, em.twin))
                segs_all[e] = SegmentUse(f"{a}|{b}", 1 if e == a else -1)
        for move in self.moves.values():
            for e in move.edges:
                u = segs_all.get(e)
                if u is not None:
                    dirs.setdefault(u.segment, set()).add(u.direction)
        segs = {e: u for e, u in segs_all.items() if len(dirs.get(u.segment, ())) > 1}
        self.res = DirectionalReservation(
            segs,
            claim_after_s=self.opt.claim_after_s,
            first_after_s=self.opt.first_after_s,
            stand_first_after_s=self.opt.stand_first_after_s,
        )
        for move in self.moves.values():
            node = self._push_end_node(move)
            if node is not None:
                room = move.vtype.length_m + move.vtype.min_gap_m
                self._push_room[node] = max(self._push_room.get(node, 0.0), room)
        mode = self.opt.reservation
        if mode not in ("deferred", "route", "progressive"):
            raise ValueError(f"unknown reservation mode {mode!r}")
        for move in self.moves.values():
            if mode == "progressive":
                self._chunks(move, segs)
            elif mode == "deferred":
                self._deferred_chunk(move, segs)
            else:  # the whole route at once: no hold-and-wait at all
                move.chunks = [(0, len(move.edges) - 1, -1, 0.0)]

    def _deferred_chunk(self, move: _Move, segs) -> None:
        """One request for every two-way segment of the route, made as late as is safe.

        An arrival taxis from its runway exit on edges nobody uses the other way up to its
        first two-way segment; it requests everything from there to its stand in one request
        when it enters the last one-way stretch before that segment that is long enough to
        wait in (:data:`MIN_WAIT_STRETCH_M`), and stops before the segment until granted
        (with no such stretch: at the runway exit). A departure requests at off-block (its
        stand link is two-way, and the pushback-end lock goes with it). Either holds no
        reservation while it waits for one, so reservations never wait on each other; the
        request made on the way ignores claims (aircraft may queue behind it) but claims
        itself, so it does not starve.
        """
        edges = move.edges
        first = next((i for i, e in enumerate(edges) if e in segs), None)
        whole = [(0, len(edges) - 1, -1, 0.0)]
        if first is None or move.m.kind == "departure" or first == 0:
            move.chunks = whole
            return
        s_first = self._edge_start_s(move, first)
        j = first - 1  # the waiting stretch: route edges j .. first-1
        while j > 0 and s_first - self._edge_start_s(move, j) < MIN_WAIT_STRETCH_M:
            j -= 1
        if s_first - self._edge_start_s(move, j) < MIN_WAIT_STRETCH_M:
            move.chunks = whole
            return
        s_wait = self._chunk_wait_s(move, first - 1, self._edge_start_s(move, j))
        move.chunks = [(first, len(edges) - 1, j, s_wait)]

    def _chunk_wait_s(self, move: _Move, index: int, s_floor_m: float) -> float:
        """Where ``move`` waits for the chunk after route edge ``index`` (path position of
        its stop line plus :data:`_CHUNK_STOP_M`).

        At the end of the edge, but

        - where pushbacks end at the node there, the length and gap of the longest aircraft
          pushed there before it: the taxi leg of a pushed aircraft starts at that node, and
          SUMO sets it down only with that room free behind it on the lanes leading there
          (an aircraft waiting at the node would keep it off the network for good while it
          holds what the waiting one needs);
        - not with its tail in a junction it has just passed (within :data:`JUNCTION_PAD_M`
          of its lanes): it waits before that junction instead, so that the aircraft
          crossing there, which may be what it waits for, can pass.

        Never so far back that the aircraft would not stand wholly in its stretch, which
        starts at ``s_floor_m``.
        """
        edge = move.edges[index]
        length = move.vtype.length_m
        s_end = self._edge_start_s(move, index) + self.length(f"{edge}_0")
        lowest = min(s_floor_m + length, s_end) - _CHUNK_STOP_M  # stop line, furthest back
        room = self._push_room.get(self.sumo.edge_nodes(edge)[1], 0.0)
        stop = max(s_end - room - _CHUNK_STOP_M, lowest)
        zones = sorted(
            (p.s_in_m - JUNCTION_PAD_M, p.s_out_m + JUNCTION_PAD_M)
            for leg in move.legs
            for p in leg.passages
            if not is_pushback_passage(p)
        )
        for z_in, z_out in reversed(zones):
            if z_in >= stop:
                continue  # the junction into the chunk, or one beyond it
            if stop - length >= z_out:
                break  # wholly past the last junction behind it
            if z_in - 1.0 < lowest:
                break  # no room before it within the stretch: it waits where it is
            stop = z_in - 1.0
        return stop + _CHUNK_STOP_M

    def _chunks(self, move: _Move, segs) -> None:
        """The route's runs of two-way segments, each requested on its own ("progressive").

        Runs whose one-way gap is too short to wait in (:data:`MIN_WAIT_STRETCH_M`) are
        merged; a departure's first chunk takes everything up to the first such gap after
        its pushback and is requested at off-block. Every later chunk is requested when the
        aircraft enters the one-way stretch before it, and it brakes to stop at the end of
        that stretch (:meth:`_chunk_wait_s`) until the chunk is granted.
        """
        edges = move.edges
        two = [e in segs for e in edges]
        runs = []
        i = 0
        while i < len(edges):
            if two[i]:
                j = i
                while j + 1 < len(edges) and two[j + 1]:
                    j += 1
                runs.append((i, j))
                i = j + 1
            else:
                i += 1
        first_taxi = move.legs[-1].offset

        def s_start(i: int) -> float:
            return self._edge_start_s(move, i)

        # merge runs whose one-way gap is too short to stop in (an aircraft waiting there
        # would still stand in the previous run): they are reserved together
        merged: list[list[int]] = []
        for a, b in runs:
            if merged and s_start(a) - s_start(merged[-1][1] + 1) < MIN_WAIT_STRETCH_M:
                merged[-1][1] = b
            else:
                merged.append([a, b])
        start_end = first_taxi if move.m.kind == "departure" else -1
        chunks = []
        for a, b in merged:
            if (
                s_start(a) - (s_start(start_end + 1) if start_end >= 0 else 0.0)
                < MIN_WAIT_STRETCH_M
                or a <= start_end + 1
            ):
                start_end = max(start_end, b)
            else:
                chunks.append((a, b))
        out = []
        prev_end = start_end
        if start_end >= 0:
            out.append((0, start_end, -1, 0.0))
        for a, b in chunks:
            req = prev_end + 1  # entering the one-way stretch before the chunk
            # wait before the junction that leads into the chunk, not inside it
            s_wait = self._chunk_wait_s(move, a - 1, s_start(req))
            out.append((a, b, req, s_wait))
            prev_end = b
        move.chunks = out

    def unfinished(self) -> int:
        return len(self.moves) - len(self.done_keys)

    def loop(self) -> None:
        sumo = self.sumo
        dt = self.opt.step_length_s
        n_total = len(self.moves)
        next_progress = 0.0
        while self.unfinished() > 0:
            t_now = sumo.time_s
            if t_now > self.opt.max_day_s:
                self.fail_unfinished(f"did not finish by {self.opt.max_day_s:.0f} s")
                break
            if self.gridlock_at is not None:
                t = self.gridlock_at
                self.fail_unfinished(
                    f"gridlock: no aircraft on the taxiways moved from "
                    f"{t - self.opt.gridlock_s:.0f} to {t:.0f} s of day; the traffic round "
                    "ended there"
                )
                break
            idle = not self.by_veh and not self.waiting_stand and not self.landing_wait
            idle = idle and not self.exit_wait and not self.res.waiting() and not self.ctl.waiting()
            idle = idle and not self.roll_wait
            if idle and self.events and self.events[0][0] > t_now + dt:
                sumo.step(math.floor(self.events[0][0] / dt) * dt)  # jump over an empty sky
            ev = sumo.step()
            t = sumo.time_s
            states = sumo.states()
            for veh in ev.arrived:
                move = self.by_veh.pop(veh, None)
                self.jlocks.release_all(veh)
                if move is not None:
                    self.leg_arrived(move, t)
            self.track(states, t)
            for veh, hold_id in self.ctl.release(t):
                self.released(veh, hold_id, t)
            self.fire_events(t)
            self.check_waits(t)
            if self.roll_wait:
                self.check_rolls(t)
            for holder in self.res.grant(
                t,
                self.may_follow if self.opt.follow else None,
                self.queued_behind_waiting,
                self.may_wait_for_gate,
                self.may_hold_back,
            ):
                self.chunk_granted(holder, t)
            self.check_watchdog(states, t)
            if self.progress is not None and t >= next_progress:
                self.progress(t, len(self.done_keys), n_total)
                next_progress = t + 600.0

    # -- per step ------------------------------------------------------------------------
    def track(self, states, t: float) -> None:
        xs, ys, ids = [], [], []
        for veh, st in states.items():
            move = self.by_veh.get(veh)
            if move is None:
                continue
            leg = move.leg
            s = leg.s0_m + st.distance_m
            move.t.append(t)
            move.s.append(s)
            move.v.append(st.speed_mps)
            ids.append(veh)
            xs.append(st.x_m - 0.5 * move.vtype.length_m * math.cos(st.heading_rad))
            ys.append(st.y_m - 0.5 * move.vtype.length_m * math.sin(st.heading_rad))
            index = leg.offset + st.route_index
            if index != move.last_index:
                move.last_index = index
                for holder in self.holders_of(move):
                    self.res.passed(holder, index)
                while (
                    move.next_chunk < len(move.chunks) and index >= move.chunks[move.next_chunk][2]
                ):
                    k = move.next_chunk
                    move.next_chunk += 1
                    move.waiting_chunk = k
                    self._request_chunk(move, k, t)
                    if move.m.key in self.done_keys:
                        break
            cap = self._junction_cap(move, veh, st, s)
            if move.gates and not leg.reverse:
                cap = min(cap, self._gate_cap(move, s))
            if move.waiting_chunk is not None:
                # brake to stop clear of the junction into the chunk until it is granted
                v = self._stop_speed(move, self._stop_line_m(move, move.waiting_chunk) - s)
                self.sumo.set_speed(veh, min(v, move.vtype.max_speed_mps, cap))
            elif move.imposed is not None:
                dt = self.opt.step_length_s
                v_max = TOW_SPEED_MPS if leg.reverse else move.vtype.max_speed_mps
                if move.imposed.t_s is None:
                    v = min(move.imposed.speed_at(s + st.speed_mps * dt), v_max)
                else:  # s(t) in time; SUMO applies the command in the next step
                    t0 = move.imposed.time_origin_s(move.start_s)
                    v = move.imposed.speed_command(t + dt - t0, s, v_max)
                self.sumo.set_speed(veh, min(v, cap))
            elif cap < math.inf:
                self.sumo.set_speed(veh, cap)
            elif move.junction_wait is not None or move.gate_wait:
                # the junction or gate is free again: back to the leg's own speed
                if leg.reverse:
                    back = TOW_SPEED_MPS if move.towing else PUSHBACK_SPEED_MPS
                else:
                    back = -1.0
                self.sumo.set_speed(veh, back)
            if cap == math.inf:
                move.junction_wait = None
                move.gate_wait = False
            # pushback leg: the disconnect stop
            if leg.reverse:
                if st.stopped and move.stopped_since is None:
                    move.stopped_since = t
                if move.imposed is None and not move.towing and st.distance_m > PUSHBACK_LENGTH_M:
                    move.towing = True  # a long schematic stand link: towed, not pushed
                    self.sumo.set_speed(veh, TOW_SPEED_MPS)
                continue
            # holding points
            if move.next_hold < len(move.holds):
                self._hold_step(move, st, s, index, t)
            for h in [h for h in move.vacate_pending if s >= h.s_vacate_m]:
                self.ctl.vacated(move.key, h.meta.runway, t)
                move.vacate_pending.remove(h)
            # departure enters the runway: take-off (lined up, it waits for its roll)
            if move.m.kind == "departure" and index == len(move.edges) - 1:
                if not self.ctl.may_roll(move.runway_name, t):
                    move.lined_up = True
                    self.sumo.set_speed(veh, 0.0)  # over any speed command of this step
                    continue
                self.ctl.took_off(move.key, move.runway_name, t)
                self.sumo.remove(veh)
                self.by_veh.pop(veh, None)
                self.jlocks.release_all(veh)
                self.finish(move, t)
            # path check: SUMO's position against the path geometry at the same s
            if len(move.t) % 30 == 0:
                px, py = self._path_xy(move, s)
                move.deviation_m = max(move.deviation_m, math.hypot(px - st.x_m, py - st.y_m))
        if len(ids) > 1:
            self.check_proximity(t, ids, np.array(xs), np.array(ys))

    def _hold_step(self, move: _Move, st, s: float, index: int, t: float) -> None:
        """The next holding point of ``move``: arrival, advance clearance, rolling through.

        While the aircraft approaches (within its braking distance plus a margin) and the
        runway logic clears it in advance, its SUMO stop is cancelled and it rolls through;
        its arrival and release are then the time it passes the holding line.
        """
        h = move.holds[move.next_hold]
        if h.cleared_ahead:
            if s >= h.s_m - 0.5 or index > h.index:
                h.arrival_s = h.release_s = t
                move.next_hold += 1
            return
        if h.arrival_s is not None:
            return
        if st.stopped and index == h.index:
            if not self._may_cross(move, h, t):
                return  # it waits at the hold for the stretch beyond the runway
            h.arrival_s = t
            self.ctl.arrive(move.key, h.meta.id, h.meta.runway, h.purpose, t)
            return
        if h.s_m - s > self._reach_m(move, st.speed_mps, ADVANCE_MARGIN_M) or st.stopped:
            return
        if not self._may_cross(move, h, t):
            return
        if not self.ctl.clear_ahead(move.key, h.meta.runway, h.purpose, t):
            return
        h.cleared_ahead = True
        h.clearance_s = self.ctl.clearance_s(move.key)
        if h.purpose == "crossing":
            move.vacate_pending.append(h)
        try:
            self.sumo.cancel_stop_on(move.leg.veh, h.meta.edge)
        except SimulationError as exc:
            self.fail(move, f"advance clearance at {h.meta.id}: {exc}")

    def _may_cross(self, move: _Move, h: _Hold, t: float) -> bool:
        """Whether ``move`` may ask to cross the runway at its hold ``h``: it holds every
        reserved stretch it would otherwise stop for before it is wholly off the runway (a
        crossing is cleared only when the aircraft can vacate). The first such stretch not
        requested yet is requested now, from the hold; until it is granted the aircraft waits
        there. (On a GCLP day a departure crossing 03L/21R stopped on it for the stretch
        beyond, which a departure waiting to line up on 03L/21R held: both stood still.)
        Line-up holds and crossings with nothing to stop for beyond go on at once."""
        if h.purpose != "crossing":
            return True
        if move.waiting_chunk is not None:
            return False
        clear_m = h.s_vacate_m + move.vtype.length_m
        k = move.next_chunk
        if k < len(move.chunks) and h.s_m < self._stop_line_m(move, k) < clear_m:
            move.next_chunk += 1
            move.waiting_chunk = k
            self._request_chunk(move, k, t)
            return False
        return True

    def _path_xy(self, move: _Move, s: float) -> tuple[float, float]:
        for leg in move.legs:
            if s <= leg.s0_m + leg.length_m + 1e-6 or leg is move.legs[-1]:
                x = s - leg.s0_m + leg.depart_pos_m
                k = max(int(np.searchsorted(leg.lane_s0, x, side="right")) - 1, 0)
                return self.lane_point(
                    leg.lanes[k], (x - leg.lane_s0[k]) / max(self.length(leg.lanes[k]), 1e-9)
                )
        raise IndexError(s)

    def check_proximity(self, t: float, ids: list[str], x: np.ndarray, y: np.ndarray) -> None:
        iu = self._triu.get(len(ids))
        if iu is None:
            iu = self._triu[len(ids)] = np.triu_indices(len(ids), 1)
        d = np.hypot(x[iu[0]] - x[iu[1]], y[iu[0]] - y[iu[1]])  # every pair once
        close = np.flatnonzero(d < self.opt.proximity_m)
        for k in close:
            a, b = ids[iu[0][k]], ids[iu[1][k]]
            ma, mb = self.by_veh.get(a), self.by_veh.get(b)
            if ma is mb:
                continue  # one movement's two legs at the hand-over step
            pair = (min(a, b), max(a, b))
            if pair not in self._prox_pairs:
                self._prox_pairs.add(pair)
                self.proximity.append((t, pair[0], pair[1], float(d[k])))

    def _reach_m(self, move: _Move, v_mps: float, margin_m: float) -> float:
        """How far ahead an aircraft at ``v_mps`` must decide to stop [m]: its braking
        distance, two steps of travel (SUMO applies a command a step late) and a margin."""
        v = v_mps
        return v * v / (2.0 * move.vtype.decel_mps2) + 2.0 * v * self.opt.step_length_s + margin_m

    @staticmethod
    def _stop_line_m(move: _Move, k: int) -> float:
        """Path position where ``move``'s front stops while it waits for its chunk ``k``."""
        return move.chunks[k][3] - _CHUNK_STOP_M

    def _stop_speed(self, move: _Move, gap_m: float) -> float:
        """Speed command that stops ``gap_m`` ahead (half the service deceleration and half
        the gap per step: SUMO applies a commanded speed a step late)."""
        gap = max(gap_m, 0.0)
        return min(math.sqrt(move.vtype.decel_mps2 * gap), 0.5 * gap / self.opt.step_length_s)

    def _gate_cap(self, move: _Move, s: float) -> float:
        """The speed that stops before the first gated segment ahead (``inf``: none, or
        far enough ahead not to matter yet)."""
        while move.gates and not self.res.gated(move.gates[0][1], move.gates[0][2]):
            move.gates.pop(0)
        if not move.gates:
            return math.inf
        stop = move.gates[0][0]
        if stop - s > self._reach_m(move, move.vtype.max_speed_mps, JUNCTION_LOOKAHEAD_M):
            return math.inf
        move.gate_wait = True
        return self._stop_speed(move, stop - s)

    def _held_back(self, move: _Move, s_in_m: float) -> bool:
        """Whether the aircraft will stop before a junction at ``s_in_m`` anyway (holding
        point not yet released, reserved stretch not yet granted): it asks for the junction
        only once it may go on."""
        if move.next_hold < len(move.holds):
            h = move.holds[move.next_hold]
            if not h.cleared_ahead and h.release_s is None and h.s_m <= s_in_m + 1.0:
                return True
        if move.waiting_chunk is not None:
            return self._stop_line_m(move, move.waiting_chunk) <= s_in_m + 1.0
        if move.gates:
            return move.gates[0][0] <= s_in_m + 1.0
        return False

    def _junction_cap(self, move: _Move, veh: str, st, s: float) -> float:
        """Take the junctions ahead, release those behind; the speed that stops before
        the first one it may not enter yet (``inf``: none).

        The junction is taken when the aircraft is within its braking distance plus
        :data:`JUNCTION_LOOKAHEAD_M` of the passage (:data:`JUNCTION_PAD_M` before the
        junction lanes), provided it is free (or held by aircraft on the same way through)
        and, if the aircraft ahead stands still, there is room behind it to clear the
        junction ("keep the junction clear").
        """
        leg = move.leg
        length = move.vtype.length_m
        pad = JUNCTION_PAD_M
        while leg.passed_j < len(leg.passages):
            p = leg.passages[leg.passed_j]
            if s - length <= p.s_out_m + pad:
                break
            self.jlocks.release(veh, p.node)
            leg.passed_j += 1
        reach = self._reach_m(move, st.speed_mps, JUNCTION_LOOKAHEAD_M)
        brake = self._reach_m(move, st.speed_mps, 0.0)
        for p in leg.passages[leg.passed_j :]:
            start = p.s_in_m - pad
            if s < start - reach:
                break
            if self.jlocks.holds(veh, p.node):
                if (
                    s < start - brake
                    and not is_pushback_passage(p)
                    and not self._room_after(veh, p, s, length)
                ):
                    # the queue ahead closed up: it could not clear the junction now, and
                    # can still stop before it: it gives the junction back until it can (a
                    # junction held by an aircraft standing short of it stops all crossing
                    # traffic, which may be what the queue ahead waits for)
                    self.jlocks.release(veh, p.node)
                    move.junction_wait = p.node
                    return self._stop_speed(move, start - 1.0 - s)
                continue
            if p.lanes[0] == TAIL_PASSAGE:
                # standing on the node where its push ended: taken once the vehicle is on the
                # network (SUMO may hold back its insertion), if no one came through meanwhile
                self.jlocks.take(veh, p.node, p.lanes)
                continue
            if self._held_back(move, p.s_in_m):
                break  # it stops before the junction anyway; asks once it may go on
            if s >= start:  # inside already (could not stop): take it even if held
                if not self.jlocks.take(veh, p.node, p.lanes):
                    self.junction_forced += 1
                    self.jlocks.force(veh, p.node, p.lanes)
                continue
            if self._room_after(veh, p, s, length) and self.jlocks.take(veh, p.node, p.lanes):
                continue
            move.junction_wait = p.node
            return self._stop_speed(move, start - 1.0 - s)
        return math.inf

    def _room_after(self, veh: str, p: Passage, s: float, length_m: float) -> bool:
        """Whether the queue ahead leaves room to clear the junction ("keep the junction
        clear").

        Each aircraft ahead (up to :data:`_QUEUE_LOOKAHEAD` of them) advances until it stops
        behind the one ahead of it or for a reason of its own: it stands already, brakes for
        a stretch not yet granted, a junction or a gate, or would wait for its next stretch,
        which it has not asked for yet. Once they have all closed up, this one must still get
        clear of the junction; an aircraft ahead with nothing to stop for within reach
        leaves room. (The aircraft behind a braking one advance no further than it does:
        counting only the first one's own stop would let a queue that closes up from its
        head be joined through a junction, the tail then standing in it.)
        """
        need = p.s_out_m + JUNCTION_PAD_M + length_m - s  # advance that clears the junction
        gaps: list[float] = []  # the gap behind each aircraft ahead
        bounds: list[float] = []  # how far each may advance for a reason of its own
        free = 0.0
        v = veh
        for _ in range(_QUEUE_LOOKAHEAD):
            lead = self.sumo.leader(v, max(need - free, 0.0) + _QUEUE_LOOKAHEAD_M)
            if lead is None:
                break
            other, gap = lead
            free += gap
            if free >= need:
                return True  # room even if all ahead stopped now
            gaps.append(gap)
            move = self.by_veh.get(other)
            speed = self.sumo.speed_mps(other)
            if speed <= 0.5 or move is None:
                bounds.append(0.0)
                break
            if move.waiting_chunk is not None:
                bound = self._stop_line_m(move, move.waiting_chunk) - move.s[-1]
            elif move.junction_wait is not None or move.gate_wait:
                bound = speed * speed / (2.0 * move.vtype.decel_mps2)
            elif move.next_chunk < len(move.chunks) and move.s:
                bound = self._stop_line_m(move, move.next_chunk) - move.s[-1]
            else:
                bound = math.inf
            bounds.append(max(bound, 0.0))
            v = other
        return queue_advance_m(gaps, bounds) >= need

    def leg_arrived(self, move: _Move, t: float) -> None:
        """SUMO says the vehicle of the current leg reached its route end."""
        leg = move.leg
        if leg.reverse:
            since = move.stopped_since if move.stopped_since is not None else t
            move.stops.append(
                Stop(
                    "tug disconnect" if not move.m.ets else "ETS pushback end",
                    "disconnect",
                    leg.s0_m + leg.length_m,
                    since,
                    t,
                )
            )
            move.stopped_since = None
            move.leg_i += 1
            self.start_leg(move, t)
        elif move.m.kind == "arrival":
            self.finish(move, t)
        elif move.next_hold == len(move.holds) and (
            self.meta.edges[move.edges[-1]].kind == "runway"
        ):
            # on its runway: where the edge after the line-up hold is only a few metres long
            # (EGLL: 4 m), SUMO's vehicle, told to stop for its roll, ran off the route's end
            # within the step; it stands lined up there, off the network, until it may roll
            move.lined_up = True
            self.roll_wait.append(move)
            self.check_rolls(t)
        else:
            self.fail(move, "departure left the network before reaching its runway")

    def check_rolls(self, t: float) -> None:
        """Departures lined up off the network (:attr:`roll_wait`) roll when they may."""
        for move in list(self.roll_wait):
            if self.ctl.may_roll(move.runway_name, t):
                self.roll_wait.remove(move)
                self.ctl.took_off(move.key, move.runway_name, t)
                self.finish(move, t)

    def released(self, veh: str, hold_id: str, t: float) -> None:
        move = self.moves.get(veh)
        if move is None:
            return
        h = move.holds[move.next_hold]
        h.release_s = t
        h.clearance_s = self.ctl.clearance_s(move.key)
        move.stops.append(
            Stop(
                f"holding point {hold_id}",
                "holding_point" if h.purpose == "line_up" else "crossing",
                h.s_m,
                h.arrival_s or t,
                t,
            )
        )
        move.next_hold += 1
        if h.purpose == "crossing":
            move.vacate_pending.append(h)
        try:
            self.sumo.release(move.leg.veh)
        except SimulationError as exc:
            self.fail(move, f"release at {hold_id}: {exc}")

    def fire_events(self, t: float) -> None:
        while self.events and self.events[0][0] <= t:
            _, _, key, action = heapq.heappop(self.events)
            move = self.moves.get(key)
            if move is None or move.key in self.done_keys:
                continue
            if action == "announce":
                self.ctl.announce_landing(key, move.m.runway, move.m.time_s)
            elif action == "due" and move.m.kind == "departure":
                move.phase = "waiting_stand"
                # at the stand since its off-block time, also when held to a planned one
                move.wait_from_s = move.m.time_s
                self.waiting_stand.append(move)
                self._stands_dirty = True
                if self.request_from.get(key, -math.inf) > t:
                    self.push(self.request_from[key], key, "requestable")
            elif action == "requestable":
                self._stands_dirty = True  # its stand queue may release it from now on
            elif action == "planned":
                self.res.wake()  # its stand request may be granted from now on
            elif action == "go" and move.start_s is None:
                self.granted(move, t)  # nothing to reserve, its planned start reached
            elif action == "due":
                move.phase = "landing"
                self.landing_wait.append(move)
            elif action == "exit":
                self.ctl.vacated(key, move.runway_name, t)
                move.phase = "exit_wait"
                move.wait_from_s = t
                self.exit_wait.append(move)
                self._stands_dirty = True

    def stand_ready(self, move: _Move) -> bool:
        """Departure: its aircraft is on the stand. Arrival: earlier departures have left."""
        for other in self.stand_seq.get(move.m.stand, ()):
            if other.key == move.key:
                return True
            if move.m.kind == "departure" and other.kind == "arrival":
                if other.key not in self.done_keys and other.key in self.moves:
                    return False
            if move.m.kind == "arrival" and other.kind == "departure":
                if other.key not in self.started_keys and other.key in self.moves:
                    if other.key not in self.done_keys:
                        return False
        return True

    def check_waits(self, t: float) -> None:
        stands = self._stands_dirty
        self._stands_dirty = False
        for move in list(self.waiting_stand) if stands else ():
            if self.request_from.get(move.key, -math.inf) > t:
                continue  # planned: not before the time it requested in the planning round
            if self.stand_ready(move) and self._metering_lets_go(move, t):
                self.waiting_stand.remove(move)
                self.request(move, t)
        for move in list(self.landing_wait):
            if self.ctl.may_land(move.m.runway, t):
                self.landing_wait.remove(move)
                self.ctl.land(move.key, move.m.runway, t, move.roll_s)
                move.land_s = t
                if t - move.m.time_s > 0.5:
                    self.airborne[move.key] = t - move.m.time_s
                self.push(t + move.roll_s, move.key, "exit")
        for move in list(self.exit_wait) if stands else ():
            if self.stand_ready(move):
                self.exit_wait.remove(move)
                self.request(move, t)

    def _metering_lets_go(self, move: _Move, t: float) -> bool:
        """Departure metering (``SimulationOptions.departure_limit``): whether ``move``, ready
        at its stand, may be released now; if so it takes its runway's place until take-off
        (:meth:`_unmeter`). Asked in schedule order, so the first scheduled goes first, in
        every round: a departure with a planned start (a feedback round) is released as in
        the round that planned it and waits for its plan in the book. Counted only from its
        planned start instead, the metering hardly held anyone back in the full EDDF day's
        first feedback round (12 departures), and its queues stood still (4 movements)."""
        limit = self.opt.departure_limit
        if limit <= 0:
            return True
        out = self.metered.setdefault(move.m.runway, set())
        if len(out) >= limit:
            self._metered_since.setdefault(move.key, t)
            return False
        out.add(move.key)
        since = self._metered_since.pop(move.key, None)
        if since is not None:
            self.metering_wait[move.key] = t - since
        return True

    def _unmeter(self, move: _Move) -> None:
        """``move`` took off or failed: its runway's metering place is free (the caller marks
        the stands for a look, :meth:`check_waits`)."""
        self.metered.get(move.m.runway, set()).discard(move.key)
        self._metered_since.pop(move.key, None)

    def request(self, move: _Move, t: float) -> None:
        """``move``, ready to go, requests what it reserves before it starts (or starts).

        A departure with a planned start (``not_before``) requests from its scheduled time,
        as in the round that planned it, but is not granted before the planned time: its
        request claims and yields exactly as it did there, so a day given its own starts as
        the plan is the same day (an A-CDM departure keeps its place in the sequence until
        its start-up approval time)."""
        move.phase = "reserving"
        if move.requested_s is None:
            move.requested_s = t
        planned = (
            self.not_before.get(move.key, -math.inf) if move.m.kind == "departure" else -math.inf
        )
        if not move.chunks or move.chunks[0][2] != -1:
            if planned > t:
                self.push(planned, move.key, "go")
            else:
                self.granted(move, t)  # nothing to reserve before starting
            return
        move.next_chunk = 1
        self._request_chunk(move, 0, t, planned)
        if planned > t:
            self.push(planned, move.key, "planned")

    def _request_chunk(
        self, move: _Move, k: int, t: float, not_before_s: float = -math.inf
    ) -> None:
        a, b, req_index, _ = move.chunks[k]
        req_at_start = req_index == -1
        locks = move.extra_locks if k == 0 else []
        try:
            self.res.request(
                f"{move.key}#{k}",
                move.edges,
                t,
                locks,
                span=(a, b),
                # an arrival waiting at its runway exit goes first (it blocks the exit)
                priority=0 if move.m.kind == "arrival" and k == 0 and req_at_start else 1,
                # a request made on the way (the aircraft stands on a taxiway, maybe with
                # others queued behind) never waits on a claim, but claims itself
                yields=req_at_start,
                claims=True,
                follows=req_at_start,
                not_before_s=not_before_s,
            )
        except EtaxiError as exc:
            self.fail(move, str(exc))

    def edge_starts(self, move: _Move) -> list[float]:
        """Path position [m] of the start of every route edge, and the path's end."""
        if move.edge_s is None:
            n = len(move.edges)
            move.edge_s = [self._edge_start_s(move, i) for i in range(n)]
            move.edge_s.append(sum(leg.length_m for leg in move.legs))
        return move.edge_s

    def may_follow(self, holder: str, index: int, segment: str, others: frozenset[str]) -> bool:
        """Whether ``holder`` (not started yet) may be cleared out behind ``others`` on the
        segment at its route ``index``: it can wait for them on its taxi leg, none of them
        still pushes back to the node where it would wait, and each of them has
        :data:`FOLLOW_MARGIN_M` less way to go to clear the segment than it has to reach it."""
        move = self._move_of(holder)
        if move is None or move.start_s is not None:
            return False
        stop = self._cached_follow_stop(move, index)
        if stop is None:
            return False
        t_now = self.sumo.time_s
        wait_node = self.sumo.edge_nodes(move.edges[index])[0]
        against = -self.res.segment_of[move.edges[index]].direction
        for other in others:
            om = self._move_of(other)
            j = self.res.use_index(other, segment, against)
            if om is None or om.start_s is None or j is None:
                return False
            pushing = om.leg.reverse or not om.t or om.t[-1] < t_now  # or not yet set down
            if pushing and self._push_end_node(om) == wait_node:
                # it still pushes back to the node where this one would wait for it: SUMO
                # could not set its taxi leg down there
                return False
            s_now = om.s[-1] if om.s else 0.0
            clear = self.edge_starts(om)[j + 1] + om.vtype.length_m - s_now
            if clear + FOLLOW_MARGIN_M > stop:
                return False
        return True

    def _push_end_node(self, move: _Move) -> str | None:
        """The node where the movement's pushback ends (None: no pushback)."""
        for leg in move.legs:
            if leg.reverse:
                return self.sumo.edge_nodes(leg.edges[-1])[1]
        return None

    def may_wait_for_gate(self, holder: str, index: int) -> bool:
        """The part of :meth:`may_follow` that never changes: whether ``holder`` has a place on
        its taxi leg to wait for a gated segment at route ``index`` (the reservation asks it
        once per use)."""
        move = self._move_of(holder)
        return move is not None and self._cached_follow_stop(move, index) is not None

    def _cached_follow_stop(self, move: _Move, index: int) -> float | None:
        if index not in move.follow_stop:  # the route is fixed: looked at once
            move.follow_stop[index] = self._follow_stop(move, index)
        return move.follow_stop[index]

    def _follow_stop(self, move: _Move, index: int) -> float | None:
        """Where ``move`` would wait on its taxi leg for a gated segment at route ``index``
        (:meth:`may_follow`), or ``None`` if it may not wait for it there."""
        if index == 0:
            return None
        stop = self._gate_stop_s(move, index)
        if stop < move.legs[-1].s0_m + move.vtype.length_m + FOLLOW_MIN_TAXI_M:
            return None
        # it waits on the edge before the segment, clear of the junction behind it
        if stop - move.vtype.length_m - JUNCTION_PAD_M < self.edge_starts(move)[index - 1]:
            return None
        return stop

    def _move_of(self, holder: str) -> _Move | None:
        """The movement of a reservation holder (``"<key>#<chunk>"``)."""
        return self.moves.get(holder.rsplit("#", 1)[0])

    def queued_behind_waiting(self, holder: str) -> bool:
        """Whether the aircraft of an on-the-way request stands in a queue (within
        :data:`QUEUE_LOOKAHEAD_M` of each other) behind one waiting for its own reserved
        stretch or gate."""
        move = self._move_of(holder)
        veh = move.leg.veh if move is not None else None
        for _ in range(QUEUE_LOOKAHEAD_N):
            if veh not in self.by_veh:
                return False
            lead = self.sumo.leader(veh, QUEUE_LOOKAHEAD_M)
            if lead is None:
                return False
            veh = lead[0]
            ahead = self.by_veh.get(veh)
            if ahead is not None and (ahead.waiting_chunk is not None or ahead.gate_wait):
                return True
        return False

    def _gate_stop_s(self, move: _Move, index: int) -> float:
        """Where an aircraft waits for the gated segment at route ``index``: clear of the
        junction into it, as for a reserved stretch."""
        return (
            self.edge_starts(move)[index - 1]
            + self.length(f"{move.edges[index - 1]}_0")
            - _CHUNK_STOP_M
        )

    def chunk_granted(self, holder: str, t: float) -> None:
        key, k = holder.rsplit("#", 1)
        move = self.moves.get(key)
        if move is None or move.key in self.done_keys:
            return
        gates = self.res.gates(holder)
        if gates:
            # (keeping its other chunks' gates still closed, e.g. stretches it gave way of
            # ahead, :meth:`give_way_ahead`)
            move.gates = sorted(
                {
                    *(g for g in move.gates if self.res.gated(g[1], g[2])),
                    *(
                        (self._gate_stop_s(move, self.res.use_index(holder, seg, d)), holder, seg)
                        for seg, d in gates.items()
                    ),
                }
            )
        if int(k) == 0 and move.start_s is None:
            self.granted(move, t)
        elif move.waiting_chunk == int(k):
            move.waiting_chunk = None
            try:
                self.sumo.set_speed(move.leg.veh, -1.0)  # SUMO's own speed again
            except SimulationError as exc:
                self.fail(move, f"resume after reservation: {exc}")

    def holders_of(self, move: _Move) -> list[str]:
        return [f"{move.key}#{k}" for k in range(len(move.chunks))]

    def granted(self, move: _Move, t: float) -> None:
        wait = t - move.wait_from_s
        if move.m.kind == "departure":
            if t - move.m.time_s > 0.5:
                self.gate[move.key] = t - move.m.time_s
            if wait > 0.5:
                move.stops.append(Stop("gate hold", "gate_hold", 0.0, move.wait_from_s, t))
        elif wait > 0.5:
            move.stops.append(Stop("runway exit hold", "exit_hold", 0.0, move.wait_from_s, t))
        move.start_s = t
        self.started_keys.add(move.key)
        self._stands_dirty = True
        self.start_leg(move, t)

    def start_leg(self, move: _Move, t: float) -> None:
        leg = move.leg
        rid = f"r:{leg.veh}"
        try:
            self.sumo.add_route(rid, leg.edges)
            self.sumo.add_vehicle(
                leg.veh,
                rid,
                move.vtype.type_id,
                depart_pos_m=leg.depart_pos_m,
                depart_speed_mps=0.0,
                arrival_pos_m=leg.arrival_pos_m
                if leg.arrival_pos_m is not None
                else (self.length(leg.lanes[-1]) if leg.reverse else None),
            )
            if leg.reverse:
                end_lane = leg.lanes[-1]
                self.sumo.set_hold(leg.veh, leg.edges[-1], self.length(end_lane), move.disconnect_s)
                if move.imposed is None:
                    self.sumo.set_speed(leg.veh, PUSHBACK_SPEED_MPS)
            else:
                for h in move.holds:
                    if leg.offset <= h.index < leg.offset + len(leg.edges):
                        # the holding point is the end of its lane (metadata pos_m)
                        self.sumo.set_hold(leg.veh, h.meta.edge, self.length(f"{h.meta.edge}_0"))
        except SimulationError as exc:
            self.fail(move, f"start in SUMO: {exc}")
            return
        self.by_veh[leg.veh] = move
        move.phase = "pushback" if leg.reverse else "taxi"

    def check_watchdog(self, states, t: float) -> None:
        moving, stopped = [], []
        for veh, st in states.items():
            (stopped if st.speed_mps < 0.05 else moving).append(veh)
        if t >= self._next_give_way_s:
            self._next_give_way_s = t + GIVE_WAY_CHECK_S
            self.give_way(stopped, t)
            self.give_way_ahead(t)
        if not moving and self.opt.gridlock_s > 0.0:
            self.check_gridlock(stopped, t)
        for veh in self.watch.update(
            t, moving, stopped, lambda v: wait_explained(v, self._waits_for)
        ):
            move = self.by_veh.get(veh)
            if move is None:
                continue
            blocker = self.sumo.leader(veh)
            st = states[veh]
            self.watch.reported.append(
                Standstill(veh, st.edge, t - self.opt.watchdog_s, t, blocker[0] if blocker else "")
            )
            self.fail(move, f"standstill on {st.edge} for {self.opt.watchdog_s:.0f} s")

    def check_gridlock(self, stopped: Sequence[str], t: float) -> None:
        """No aircraft moves this step: the day is gridlocked if every aircraft on the
        taxiways has stood still for ``SimulationOptions.gridlock_s`` (explained waits
        included, :meth:`.reservation.Watchdog.still_since`). Seen on the EHAM day's
        feedback round: 692 movements "did not finish by 172800 s", simulated for a day
        after nothing had moved, no cycle of waits to see."""
        ours = [v for v in stopped if v in self.by_veh]
        if not ours:
            return
        latest = max(self.watch.still_since(v, t) for v in ours)
        if t - latest >= self.opt.gridlock_s:
            self.gridlock_at = t

    def fail_unfinished(self, reason: str) -> None:
        """End the day: every movement not finished yet fails with ``reason``."""
        for move in list(self.moves.values()):
            if move.key not in self.done_keys:
                self.fail(move, reason)

    def may_hold_back(self, holder: str, claimant: str) -> bool:
        """Whether the claim of ``claimant``, an aircraft that has waited
        ``SimulationOptions.first_after_s`` on its way (or ``stand_first_after_s`` at its
        stand), may hold back ``holder``'s request
        (:meth:`.reservation.DirectionalReservation.grant`): not if an aircraft holding the
        claimant up waits, through any chain, on ``holder``'s aircraft (e.g. it queues
        behind it): holding that one back would close a cycle."""
        move = self._move_of(holder)
        if move is None or move.leg.veh not in self.by_veh:
            return True  # at its stand: nothing waits on it
        target = move.leg.veh
        vehicles = self._vehicles_of(self.res.blockers(claimant))
        if isinstance(vehicles, bool):
            return True  # held up by aircraft that go on
        return not any(b == target or waits_on(b, target, self._waits_for) for b in vehicles)

    def give_way(self, stopped: Sequence[str], t: float) -> None:
        """Break deadlocks at gates: an aircraft stopped :data:`GIVE_WAY_AFTER_S` at the gate
        of a segment it was granted behind aircraft coming the other way, whose wait comes
        back to itself (:func:`.reservation.wait_explained`), gives up that grant and
        requests the segment anew (:meth:`.reservation.DirectionalReservation.give_way`).
        Seen on the full EDDF day: a departure gated on N11.2 behind one that could not be
        set down at the end of its pushback, where the queue stood whose head waited for N11.2
        the other way."""
        for veh in stopped:
            move = self.by_veh.get(veh)
            if move is None or not (move.gate_wait and move.gates):
                continue
            since = self.watch.stopped_since(veh)
            if since is None or t - since < GIVE_WAY_AFTER_S:
                continue
            _, holder, seg = move.gates[0]
            if self.res.gave_way(holder, seg) or not self.res.gated(holder, seg):
                continue
            if wait_explained(veh, self._waits_for):
                continue
            self.res.give_way(holder, seg, t)
            self.gave_way.append((t, move.key, seg))

    def give_way_ahead(self, t: float) -> None:
        """Break deadlocks through a leg SUMO cannot set down: a taxi leg not on the network
        :data:`GIVE_WAY_AFTER_S` after it was added (aircraft stand queued where its pushback
        ended), whose wait comes back to itself, gives up the stretches it holds ahead
        (:meth:`.reservation.DirectionalReservation.give_way_ahead`) and waits before each
        until it is granted again. Seen on the full EDDF day: a departure pushed back onto
        L.4 behind arrivals queued there; it held N11.2, which a departure coming the other
        way waited for, on N11.1, which the head of the arrivals' queue waited for."""
        pending = {v for v in self.sumo.pending_ids() if v in self.by_veh}
        for veh in list(self._pending_since):
            if veh not in pending:
                del self._pending_since[veh]
        for veh in sorted(pending):
            since = self._pending_since.setdefault(veh, t)
            move = self.by_veh[veh]
            if t - since < GIVE_WAY_AFTER_S or move.leg.reverse:
                continue
            if wait_explained(veh, self._waits_for) or not waits_on_itself(veh, self._waits_for):
                continue
            for holder in self.holders_of(move):
                given = self.res.give_way_ahead(holder, move.leg.offset + 1, t)
                for seg in given:
                    stop = self._gate_stop_s(move, self.res.use_index(holder, seg))
                    move.gates.append((stop, holder, seg))
                    self.gave_way.append((t, move.key, seg))
                move.gates.sort()

    def _waits_for(self, veh: str) -> bool | list[str]:
        """What a stopped vehicle waits for (:func:`.reservation.wait_explained`): a hold
        (holding point, disconnect stop: ``True``), the vehicles that hold the reservation
        or junction it waits for, or the vehicle ahead in its queue; ``False``: nothing.
        Vehicles on the move, or not on the network, count as going (``True``)."""
        if veh.startswith(_REQUEST):
            # a request whose aircraft is not on the network (at its stand): as long as
            # those who hold it up go on
            return self._vehicles_of(self.res.blockers(veh[len(_REQUEST) :]))
        move = self.by_veh.get(veh)
        if move is None:
            return True
        if veh in self.sumo.pending_ids():
            # a leg not set down yet (SUMO waits for room): waits for those in its place
            return self._insertion_blockers(move) or True
        if self.sumo.speed_mps(veh) > 0.05:
            return True
        if move.leg.reverse and move.stopped_since is not None:
            return True  # tug disconnect stop
        if move.lined_up:
            return True  # on the runway, waiting for the separation
        if move.waiting_chunk is not None:
            # waiting for a reserved stretch ahead: as long as those who hold it (or whose
            # earlier claims hold it up) go on; a request deferred because the aircraft
            # queues behind one that waits: as long as that one goes on
            blockers = self.res.blockers(f"{move.key}#{move.waiting_chunk}")
            if blockers:
                return self._vehicles_of(blockers)
            lead = self.sumo.leader(veh, 300.0)
            return [lead[0]] if lead is not None else True
        if move.gate_wait and move.gates:
            # waiting for aircraft the other way to leave a segment: as long as they go on
            # (having given way: as long as those who hold up its new request go on)
            _, holder, seg = move.gates[0]
            if self.res.gave_way(holder, seg):
                return self._vehicles_of(self.res.blockers(holder))
            return self._vehicles_of(self.res.opposite_holders(holder, seg))
        out: list[str] = []
        if move.junction_wait is not None:  # waiting for a junction to clear
            out = [
                o for o in self.jlocks.holders(move.junction_wait) if o != veh and o in self.by_veh
            ]
            # (none on the network: waiting for room behind the aircraft ahead, below)
        if move.next_hold < len(move.holds) and move.holds[move.next_hold].arrival_s is not None:
            # waiting for the runway: as long as the aircraft on it go on (a landing, a roll
            # or the approach lock ends by itself; an aircraft crossing may stand still on it,
            # waiting in turn -- on GCLP, for a junction held by this aircraft at its hold)
            on_it = [
                self.moves[k].leg.veh
                for k in self.ctl.occupants(move.holds[move.next_hold].meta.runway)
                if k != move.key and k in self.moves and self.moves[k].leg.veh in self.by_veh
            ]
            return on_it or True
        lead = self.sumo.leader(veh, WAIT_LEADER_LOOKAHEAD_M)
        if lead is not None:
            out.append(lead[0])
        return out or False

    def _insertion_blockers(self, move: _Move) -> list[str]:
        """The vehicles in the place of ``move``'s leg that SUMO has not set down yet: it
        inserts a vehicle only with the vehicle's length and gap free behind its front (on
        the lanes into the node the leg starts from) and its gap free ahead."""
        leg = move.leg
        first = leg.edges[0]
        node = self.sumo.edge_nodes(first)[0]
        room = move.vtype.length_m + move.vtype.min_gap_m + JUNCTION_PAD_M
        out = [v for v, pos in self.sumo.vehicles_on(first) if pos - leg.depart_pos_m < 2 * room]
        for e in self._node_edges[1].get(node, []):
            end = self.length(f"{e}_0")
            out += [v for v, pos in self.sumo.vehicles_on(e) if e[0] == ":" or pos > end - room]
        return [v for v in out if v != leg.veh and v in self.by_veh]

    def _vehicles_of(self, holders: set[str]) -> bool | list[str]:
        """The vehicles of reservation ``holders``; a holder whose aircraft is not on the
        network but whose request waits in the book stands for that request (its own
        blockers, see :meth:`_waits_for`). ``True``: one of them is neither (it goes on), or
        none is left."""
        vehs = []
        for other in sorted(holders):
            om = self._move_of(other)
            veh = om.leg.veh if om is not None else None
            if veh in self.by_veh:
                vehs.append(veh)
            elif self.res.is_waiting(other):
                vehs.append(f"{_REQUEST}{other}")
            else:
                return True
        return vehs or True

    # -- end of a movement ---------------------------------------------------------------
    def finish(self, move: _Move, t: float) -> None:
        move.end_s = t
        move.phase = "done"
        self.done_keys.add(move.key)
        self._stands_dirty = True
        self._unmeter(move)
        for holder in self.holders_of(move):
            self.res.release_all(holder)
        for leg in move.legs:
            self.watch.forget(leg.veh)
        trace = self.build_trace(move)
        self.traces.append(trace)
        if self.on_trace is not None:
            self.on_trace(trace)

    def fail(self, move: _Move, reason: str) -> None:
        t = self.sumo.time_s
        for leg in move.legs:
            if self.by_veh.get(leg.veh) is move:
                self.by_veh.pop(leg.veh, None)
                self.jlocks.release_all(leg.veh)
                try:
                    self.sumo.remove(leg.veh)
                except SimulationError:
                    pass
            self.watch.forget(leg.veh)
        for lst in (self.waiting_stand, self.landing_wait, self.exit_wait, self.roll_wait):
            if move in lst:
                lst.remove(move)
        for holder in self.holders_of(move):
            self.res.cancel(holder)
        self.ctl.cancel(move.key, t)
        move.phase = "failed"
        self.done_keys.add(move.key)
        self._stands_dirty = True
        self._unmeter(move)
        self.failures.append(Failure(move.m.flight_id, move.key, reason, t))

    def build_trace(self, move: _Move) -> MovementTrace:
        xs, ys, ss, rev, legi = [], [], [], [], []
        for i_leg, leg in enumerate(move.legs):
            if not leg.lanes:
                continue
            # the leg's lane shapes end to end, each point at its position s along the path
            shapes = [self.shape(lane) for lane in leg.lanes]
            base = leg.s0_m - leg.depart_pos_m
            s_lane = np.concatenate(
                [base + leg.lane_s0[k] + self.lane_s(lane) for k, lane in enumerate(leg.lanes)]
            )
            shape = np.concatenate(shapes)
            # each leg's points within its own stretch of s (leg ends meet exactly)
            own = (s_lane >= leg.s0_m - 1e-6) & (s_lane <= leg.s0_m + leg.length_m + 1e-6)
            n_own = int(own.sum())
            xs.append(shape[own, 0])
            ys.append(shape[own, 1])
            ss.append(np.clip(s_lane[own], leg.s0_m, leg.s0_m + leg.length_m))
            rev.append(np.full(n_own, leg.reverse))
            legi.append(np.full(n_own, i_leg))
        s = np.concatenate(ss)
        x, y, r = np.concatenate(xs), np.concatenate(ys), np.concatenate(rev)
        li = np.concatenate(legi)
        # increasing s; at a hand-over between legs (pushback end -> taxi start: two points,
        # no junction lane between them) both points are kept, in leg order, 1 mm apart,
        # unless they coincide (the taxi leg starts where the pushback ended)
        order = np.lexsort((li, s))
        s, x, y, r, li = s[order], x[order], y[order], r[order], li[order]
        for i in np.flatnonzero((np.diff(s) <= 1e-6) & (np.diff(li) != 0)) + 1:
            if math.hypot(x[i] - x[i - 1], y[i] - y[i - 1]) > 0.5:
                s[i] = s[i - 1] + 1e-3
        uniq = np.concatenate([[True], np.diff(s) > 1e-6])
        s, x, y, r = s[uniq], x[uniq], y[uniq], r[uniq]
        heading = np.arctan2(np.gradient(y), np.gradient(x)) if len(s) > 1 else np.zeros(len(s))
        heading = np.where(r, heading + np.pi, heading)
        heading = (heading + np.pi) % (2 * np.pi) - np.pi
        t0 = move.start_s if move.start_s is not None else (move.t[0] if move.t else 0.0)
        holds = tuple(
            HoldingPoint(
                h.meta.id,
                h.meta.runway,
                h.purpose,
                float(h.s_m),
                float(h.arrival_s),
                float(h.release_s),
                # a clearance before off-block means "clear whenever it comes"
                float(
                    min(
                        max(h.clearance_s if h.clearance_s is not None else h.release_s, t0),
                        h.release_s,
                    )
                ),
            )
            for h in move.holds
            if h.arrival_s is not None and h.release_s is not None
        )
        return MovementTrace(
            flight_id=move.m.flight_id,
            key=move.key,
            kind=move.m.kind,
            aircraft_type=move.m.aircraft_type,
            ets=move.m.ets,
            stand=move.m.stand,
            runway=move.m.runway,
            scheduled_s=move.m.time_s,
            start_s=float(t0),
            end_s=float(move.end_s),
            path_s_m=s - s[0] if len(s) else s,
            path_x_m=x,
            path_y_m=y,
            path_heading_rad=heading,
            path_reverse=r.astype(bool),
            t_s=np.asarray(move.t, dtype=float),
            s_m=np.asarray(move.s, dtype=float),
            v_mps=np.asarray(move.v, dtype=float),
            stops=tuple(sorted(move.stops, key=lambda st: st.start_s)),
            holding_points=holds,
            edges=tuple(move.edges),
            requested_s=move.requested_s if move.m.kind == "departure" else None,
        )


def _end_direction(shape: np.ndarray, at_start: bool, length_m: float = 15.0) -> np.ndarray:
    """Unit travel direction over the first (``at_start``) or last ``length_m`` of a lane."""
    seg = np.hypot(*np.diff(shape, axis=0).T)
    total = float(seg.sum())
    if total <= 0:
        return np.array([1.0, 0.0])
    f = min(length_m / total, 1.0)
    a, b = (0.0, f) if at_start else (1.0 - f, 1.0)
    p, q = np.array(_point_along(shape, a)), np.array(_point_along(shape, b))
    d = q - p
    return d / max(float(np.hypot(*d)), 1e-9)


def _arc_length(shape: np.ndarray) -> np.ndarray:
    """Arc length [m] of a polyline at each of its points."""
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])


def _point_along(
    shape: np.ndarray, frac: float, geo: np.ndarray | None = None
) -> tuple[float, float]:
    """Point at fraction ``frac`` of a polyline's length (``geo``: its :func:`_arc_length`)."""
    geo = _arc_length(shape) if geo is None else geo
    target = min(max(frac, 0.0), 1.0) * geo[-1]
    return float(np.interp(target, geo, shape[:, 0])), float(np.interp(target, geo, shape[:, 1]))


def simulate_day(
    meta: AirportMeta,
    movements: Sequence[Movement],
    options: SimulationOptions | None = None,
    *,
    imposed: Mapping[str, ImposedMotion] | None = None,
    not_before: Mapping[str, float] | None = None,
    request_from: Mapping[str, float] | None = None,
    on_trace: Callable[[MovementTrace], None] | None = None,
    progress: Callable[[float, int, int], None] | None = None,
) -> DayResult:
    """Run a day of ``movements`` at the airport ``meta`` in SUMO.

    Parameters
    ----------
    meta : AirportMeta
        The airport network (``load_metadata("EDDF")``).
    movements : sequence of Movement
        The schedule (valid rows).
    options : SimulationOptions
    imposed : mapping movement key -> ImposedMotion, optional
        Speed-vs-path profiles to impose (the day co-simulation's feedback loop).
    not_before : mapping movement key -> time [s of day], optional
        Earliest off-block time of a departure, later than its scheduled one: a planned
        start (in A-CDM terms a target start-up approval time, TSAT), e.g. the start the
        departure got in the feedback loop's round before. It may still be held longer; its
        gate hold is counted from its scheduled time.
    request_from : mapping movement key -> time [s of day], optional
        Earliest time a planned departure leaves its stand's queue to take its place in the
        departure metering and request its start: the time it did so in the round that
        planned it (:attr:`MovementTrace.requested_s`). Without it a planned departure that
        was metered there would take its metering place earlier and hold it while it waits
        for its plan, so each round would meter the others more (on the full EDDF day the
        second feedback round's mean gate hold was 10 % longer so). A day given its own
        starts and request times is the same day.
    on_trace : callable, optional
        Called with each movement's trace as soon as it completes.
    progress : callable, optional
        ``progress(sim_time_s, finished, total)`` every 10 simulated minutes.

    Returns
    -------
    DayResult

    Notes
    -----
    One SUMO session per process (libsumo); run days in parallel in separate processes.
    """
    day = _Day(
        meta,
        movements,
        options or SimulationOptions(),
        imposed or {},
        on_trace,
        progress,
        not_before,
        request_from,
    )
    return day.run()
