"""Runway occupancy: take-off and landing rolls, crossings, departure separation.

The runway logic owns the holding points. An aircraft that reaches a holding point stops there
(a SUMO stop); this controller releases it when its runway may be used:

* **Landing** occupies the runway from touchdown until the aircraft has vacated at its exit
  (the landing roll, :func:`landing_roll_s`); no line-up or crossing is released within
  :attr:`RunwayParams.approach_lock_s` before a landing that is due. A landing that is due while
  the runway is in use waits (airborne holding) and is recorded as such.
* **Take-off**: a departure released from its line-up holding point occupies the runway from
  its release until its take-off roll has ended; departures on one runway keep
  :attr:`RunwayParams.departure_separation_s` between roll starts. With
  :attr:`RunwayParams.line_up_and_wait` (default), the next departure is released to line up
  as soon as the one before has started its roll (ICAO Doc 4444 chapter 7, "line up and wait"),
  waits on the runway, and starts its roll once the separation has passed and the one before
  has left the runway (:meth:`RunwayController.may_roll`); without it, it is released only
  once the roll before has ended and the separation has passed, and then still has to taxi
  from the holding point onto the runway.
* **Crossing**: released only when the runway is free (no roll in progress, no line-up, no
  landing due); several aircraft may cross at once; each occupies the runway until it has left
  the runway strip on the far side.

Clearance times: each step the controller notes, per runway and purpose, since when a line-up
or a crossing would be allowed (:meth:`RunwayController.update`). A release's *clearance time*
(:meth:`RunwayController.clearance_s`) is the start of that allowed stretch: the earliest time
this aircraft could have passed given the other traffic, independent of when it arrived -- the
minimum passing time handed to the profile optimiser. An aircraft approaching a hold that is
clear may be cleared in advance and roll through (:meth:`RunwayController.clear_ahead`).

Every use is logged as an interval (:class:`RunwayUse`), so that a test can check -- from the
log, independently of the release rule -- that no two uses of different aircraft overlapped on
a runway, except simultaneous crossings and a line-up behind a departure already rolling
(:func:`overlapping_uses`), and that roll starts kept their separation
(:func:`separation_violations`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

#: Touchdown speed, runway exit speed [m/s] (assumed: A320 approach ~135 kt; rapid-exit
#: taxiway design speed ~ 50 kt, slower exits ~ 20 kt).
TOUCHDOWN_SPEED_MPS = 70.0
EXIT_SPEED_MPS = 15.0
#: Touchdown point past the threshold [m] (assumed: ICAO aiming point ~ 300-400 m).
TOUCHDOWN_DISTANCE_M = 350.0


def landing_roll_s(exit_distance_m: float) -> float:
    """Touchdown to runway exit [s] for an exit ``exit_distance_m`` past the threshold.

    Constant deceleration from :data:`TOUCHDOWN_SPEED_MPS` to :data:`EXIT_SPEED_MPS`:
    ``t = 2 d / (v_td + v_exit)``, plus 10 s to turn off and clear the runway strip
    (assumed). The roll distance is at least 800 m (a deceleration below 3 m/s^2).

    >>> round(landing_roll_s(1850.0), 1)
    45.4
    """
    d = max(exit_distance_m - TOUCHDOWN_DISTANCE_M, 800.0)
    return 2.0 * d / (TOUCHDOWN_SPEED_MPS + EXIT_SPEED_MPS) + 10.0


@dataclass(frozen=True)
class RunwayParams:
    """Runway procedure times [s] (assumed unless stated).

    Attributes
    ----------
    takeoff_roll_s : float
        Runway occupancy of a take-off after the aircraft has lined up (A320: ~35 s roll plus
        the climb-out over the runway end).
    departure_separation_s : float
        Minimum interval between take-off roll starts on one runway (ICAO Doc 4444 1-2 min for
        medium behind medium on diverging routes; 60 s used).
    approach_lock_s : float
        No line-up or crossing is released this long before a due landing (aircraft on
        ~ 3 NM final).
    landing_interval_s : float
        Minimum interval between landings on one runway (~ 2.5 NM at 140 kt).
    line_up_and_wait : bool
        Release the next departure to line up while the one before rolls (ICAO Doc 4444
        chapter 7, "line up and wait"); it starts its roll when
        :meth:`RunwayController.may_roll` says so.
    """

    takeoff_roll_s: float = 45.0
    departure_separation_s: float = 60.0
    approach_lock_s: float = 90.0
    landing_interval_s: float = 90.0
    line_up_and_wait: bool = True


@dataclass(frozen=True)
class RunwayUse:
    """One use of a runway by one aircraft [s of day]."""

    runway: str
    kind: str  # "landing" | "line_up" (released, not rolling yet) | "takeoff" | "crossing"
    vehicle: str
    start_s: float
    end_s: float


@dataclass
class _Hold:
    vehicle: str
    hold_id: str
    runway: str
    purpose: str  # "line_up" | "crossing"
    arrival_s: float


@dataclass
class _Runway:
    name: str
    occupants: dict[str, str] = field(default_factory=dict)  # vehicle -> kind
    landing_until_s: float = -1e9  # landing roll
    roll_until_s: float = -1e9  # take-off roll (until the aircraft has left the runway)
    last_takeoff_s: float = -1e9
    last_landing_s: float = -1e9
    due_landings: dict[str, float] = field(default_factory=dict)  # vehicle -> landing time

    @property
    def busy_until_s(self) -> float:
        """End of the time-based occupancy (the last landing or take-off roll)."""
        return max(self.landing_until_s, self.roll_until_s)


class RunwayController:
    """Decides landings and holding-point releases for the runways of one airport.

    Parameters
    ----------
    runways : mapping runway name -> designators
        e.g. ``{"18/36": ("18", "36"), "07C/25C": ("07C", "25C")}``.
    params : RunwayParams
    """

    def __init__(self, runways: Mapping[str, tuple[str, ...]], params: RunwayParams | None = None):
        self.params = params or RunwayParams()
        self._rw = {name: _Runway(name) for name in runways}
        self._by_designator = {d: name for name, ds in runways.items() for d in ds}
        for name in runways:
            self._by_designator.setdefault(name, name)
        self._holds: list[_Hold] = []
        self._open: dict[tuple[str, str], tuple[str, float]] = {}  # (runway, veh) -> kind, start
        self.uses: list[RunwayUse] = []
        # (runway, purpose) -> since when a release of that purpose is allowed (None: not now)
        self._ok_since: dict[tuple[str, str], float | None] = {}
        self._clearance: dict[str, float] = {}  # vehicle -> clearance time of its release

    def runway_name(self, designator: str) -> str:
        """The physical runway of a designator (``"25C"`` -> ``"07C/25C"``)."""
        return self._by_designator[designator]

    # -- state ---------------------------------------------------------------------------
    def is_free(self, runway: str, time_s: float) -> bool:
        """No aircraft on the runway and no roll in progress."""
        r = self._rw[runway]
        return not r.occupants and time_s >= r.busy_until_s

    def occupants(self, runway: str) -> dict[str, str]:
        """Who is on ``runway`` now (vehicle -> landing | crossing | takeoff)."""
        return dict(self._rw[runway].occupants)

    def _landing_soon(self, r: _Runway, time_s: float, window_s: float) -> bool:
        return any(t - time_s < window_s for t in r.due_landings.values())

    def _begin(self, runway: str, vehicle: str, kind: str, time_s: float) -> None:
        self._rw[runway].occupants[vehicle] = kind
        self._open[(runway, vehicle)] = (kind, time_s)

    def _end(self, runway: str, vehicle: str, time_s: float) -> None:
        r = self._rw[runway]
        r.occupants.pop(vehicle, None)
        kind, start = self._open.pop((runway, vehicle), ("", time_s))
        if kind:
            self.uses.append(RunwayUse(runway, kind, vehicle, start, time_s))

    # -- landings ------------------------------------------------------------------------
    def announce_landing(self, vehicle: str, designator: str, time_s: float) -> None:
        """A landing is expected at ``time_s``: no releases within the approach lock before it."""
        self._rw[self.runway_name(designator)].due_landings[vehicle] = time_s

    def may_land(self, designator: str, time_s: float) -> bool:
        """Whether a due landing may touch down now (runway free, landing interval kept)."""
        r = self._rw[self.runway_name(designator)]
        return (
            self.is_free(r.name, time_s)
            and time_s - r.last_landing_s >= self.params.landing_interval_s
        )

    def land(self, vehicle: str, designator: str, time_s: float, roll_s: float) -> None:
        """Touchdown now; the runway stays occupied until :meth:`vacated` (after ``roll_s``)."""
        r = self._rw[self.runway_name(designator)]
        r.due_landings.pop(vehicle, None)
        r.last_landing_s = time_s
        r.landing_until_s = max(r.landing_until_s, time_s + roll_s)
        self._begin(r.name, vehicle, "landing", time_s)

    def vacated(self, vehicle: str, runway: str, time_s: float) -> None:
        """``vehicle`` (landing or crossing) has left the runway strip."""
        self._end(runway, vehicle, time_s)

    def cancel(self, vehicle: str, time_s: float) -> None:
        """A failed movement: forget its holds, landings and occupancy."""
        self._holds = [h for h in self._holds if h.vehicle != vehicle]
        for r in self._rw.values():
            r.due_landings.pop(vehicle, None)
            if vehicle in r.occupants:
                self._end(r.name, vehicle, time_s)

    # -- holding points ------------------------------------------------------------------
    def arrive(self, vehicle: str, hold_id: str, runway: str, purpose: str, time_s: float) -> None:
        """``vehicle`` stopped at holding point ``hold_id`` of ``runway`` (line_up|crossing)."""
        self._holds.append(_Hold(vehicle, hold_id, runway, purpose, time_s))

    def waiting(self) -> list[str]:
        return [h.vehicle for h in self._holds]

    def _allowed(self, r: _Runway, purpose: str, time_s: float) -> bool:
        """Whether a release of ``purpose`` (line_up|crossing) onto ``r`` is allowed now."""
        p = self.params
        rolling = time_s < r.busy_until_s
        if purpose == "crossing":
            return (
                not rolling
                and all(k == "crossing" for k in r.occupants.values())
                and not self._landing_soon(r, time_s, p.approach_lock_s)
            )
        if p.line_up_and_wait:
            # behind a departure that has started its roll, not behind a landing; clear of
            # the next landing with the wait for the separation included
            wait = self._earliest_roll_s(r) - time_s
            window = p.approach_lock_s + p.takeoff_roll_s + max(wait, 0.0)
            return (
                not r.occupants
                and time_s >= r.landing_until_s
                and not self._landing_soon(r, time_s, window)
            )
        return (
            not rolling
            and not r.occupants
            and time_s - r.last_takeoff_s >= p.departure_separation_s
            and not self._landing_soon(r, time_s, p.approach_lock_s + p.takeoff_roll_s)
        )

    def may_roll(self, runway: str, time_s: float) -> bool:
        """Whether a departure lined up on ``runway`` may start its roll now: the separation
        since the last roll start has passed and that aircraft has left the runway."""
        return time_s >= self._earliest_roll_s(self._rw[runway])

    def _earliest_roll_s(self, r: _Runway) -> float:
        """When the next roll on ``r`` may start: the separation after the last roll start,
        and that aircraft off the runway."""
        return max(r.last_takeoff_s + self.params.departure_separation_s, r.roll_until_s)

    def update(self, time_s: float) -> None:
        """Note since when each runway allows a line-up and a crossing (call once a step,
        before any release of the step)."""
        for r in self._rw.values():
            for purpose in ("line_up", "crossing"):
                k = (r.name, purpose)
                if self._allowed(r, purpose, time_s):
                    if self._ok_since.get(k) is None:
                        self._ok_since[k] = time_s
                else:
                    self._ok_since[k] = None

    def _grant(self, r: _Runway, vehicle: str, purpose: str, time_s: float) -> None:
        since = self._ok_since.get((r.name, purpose))
        self._clearance[vehicle] = time_s if since is None else min(since, time_s)
        self._begin(r.name, vehicle, "crossing" if purpose == "crossing" else "takeoff", time_s)

    def clearance_s(self, vehicle: str) -> float | None:
        """Clearance time of ``vehicle``'s last release or advance clearance [s of day]: the
        start of the stretch in which its runway allowed it to pass (independent of its own
        arrival), or None if it was never released."""
        return self._clearance.get(vehicle)

    def clear_ahead(self, vehicle: str, runway: str, purpose: str, time_s: float) -> bool:
        """Advance clearance for an aircraft approaching a holding point (it has not stopped).

        Granted -- and the runway marked in use -- when the hold is clear now and nobody is
        waiting at a hold of the same purpose on that runway (they go first, FIFO); then the
        aircraft rolls through without stopping (an ATC line-up or crossing clearance given
        before the aircraft reaches the holding line).
        """
        r = self._rw[runway]
        if any(h.runway == runway and h.purpose == purpose for h in self._holds):
            return False
        if purpose != "crossing" and any(h.runway == runway for h in self._holds):
            return False
        if not self._allowed(r, purpose, time_s):
            return False
        self._grant(r, vehicle, purpose, time_s)
        return True

    def release(self, time_s: float) -> list[tuple[str, str]]:
        """Holding-point releases now, as (vehicle, hold id); the runway is marked in use."""
        self.update(time_s)
        out = []
        keep = []
        # crossings first (they block taxiway flow), then one line-up per runway, FIFO
        for h in sorted(
            self._holds, key=lambda h: (h.purpose != "crossing", h.arrival_s, h.vehicle)
        ):
            r = self._rw[h.runway]
            if self._allowed(r, h.purpose, time_s):
                self._grant(r, h.vehicle, h.purpose, time_s)
                out.append((h.vehicle, h.hold_id))
            else:
                keep.append(h)
        self._holds = keep
        return out

    def took_off(self, vehicle: str, runway: str, time_s: float) -> None:
        """The released departure has lined up and starts its roll now."""
        r = self._rw[runway]
        roll_end = time_s + self.params.takeoff_roll_s
        r.last_takeoff_s = time_s
        r.roll_until_s = roll_end
        r.occupants.pop(vehicle, None)
        kind, start = self._open.pop((runway, vehicle), ("takeoff", time_s))
        if self.params.line_up_and_wait:
            if time_s > start:
                self.uses.append(RunwayUse(runway, "line_up", vehicle, start, time_s))
            self.uses.append(RunwayUse(runway, "takeoff", vehicle, time_s, roll_end))
        else:
            self.uses.append(RunwayUse(runway, kind, vehicle, start, roll_end))

    def close(self, time_s: float) -> None:
        """End of the run: close open uses at ``time_s``."""
        for runway, vehicle in list(self._open):
            self._end(runway, vehicle, time_s)


def overlapping_uses(uses: list[RunwayUse]) -> list[tuple[RunwayUse, RunwayUse]]:
    """Pairs of uses of one runway by different aircraft that overlap in time.

    Simultaneous crossings are allowed and not returned, and so is a line-up that begins
    while an earlier departure rolls (line up and wait behind it).
    """
    bad = []
    by_rw: dict[str, list[RunwayUse]] = {}
    for u in uses:
        by_rw.setdefault(u.runway, []).append(u)
    for us in by_rw.values():
        us = sorted(us, key=lambda u: u.start_s)
        for i, a in enumerate(us):
            for b in us[i + 1 :]:
                if b.start_s >= a.end_s:
                    break
                if a.vehicle == b.vehicle or a.kind == b.kind == "crossing":
                    continue
                if a.kind == "takeoff" and b.kind == "line_up":
                    continue  # sorted by start: b lined up behind a's roll
                bad.append((a, b))
    return bad


def separation_violations(uses: list[RunwayUse], separation_s: float) -> list[RunwayUse]:
    """Take-offs that started their roll less than ``separation_s`` after the one before on
    the same runway."""
    bad = []
    by_rw: dict[str, list[RunwayUse]] = {}
    for u in uses:
        if u.kind == "takeoff":
            by_rw.setdefault(u.runway, []).append(u)
    for us in by_rw.values():
        us.sort(key=lambda u: u.start_s)
        bad += [
            b
            for a, b in zip(us[:-1], us[1:], strict=True)
            if b.start_s - a.start_s < separation_s - 1e-9
        ]
    return bad
