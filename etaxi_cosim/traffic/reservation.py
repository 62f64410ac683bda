"""Directional reservation of two-way taxiway segments, and a standstill watchdog.

SUMO alone cannot run two-way taxiways: with ``bidi`` edges opposing aircraft meet nose to nose
and deadlock (then teleport); with two plain opposite edges they pass through each other. The
project's own rule: a *segment* is a taxiway stretch used in both directions (an edge and its
reverse). An aircraft may enter a segment only in a direction it holds; any number of aircraft
may hold the same direction (they follow each other, SUMO keeps the gaps), none may hold the
opposite direction meanwhile. Each aircraft requests all segments of its route at once before it
moves (pushback, or taxi-in from the runway exit) and releases each segment behind it as it
leaves it.

Requests are granted first come, first served with overtaking: a request is granted when none of
its segments is held *or claimed by an earlier waiting request* in the opposite direction. Only a
request that a holder holds up claims (a request waiting on a claim does not claim in turn, so
one long taxi cannot stall the airport through a chain of claims), and only once it has waited
``claim_after_s``. A waiting request holds nothing, so there is no hold-and-wait cycle and no
deadlock among reservations; the claims keep a stream of one direction from starving the other.

A request may also be granted *behind* the aircraft that hold some of its segments the other
way (:meth:`DirectionalReservation.grant` with ``may_follow``): when they will have cleared those
segments before it gets there, the request need not wait for them at its stand. Such a use is
*gated*: it blocks later opposite requests like a held one, and the aircraft must stop before
the segment until the gate opens (:meth:`DirectionalReservation.gated`), which it does when the
last aircraft the other way has left the segment. A request is only granted behind holders that
have no gates themselves, so a gated aircraft waits only for aircraft that wait for nobody: the
waits cannot form a cycle. It is how a controller clears a departure out while an arrival is
still coming in the other way on the far side of the apron.

Optional one-way standard flows (``one_way``: segment -> allowed direction) reject routes
against the flow before they start.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from ..errors import InputError


@dataclass(frozen=True)
class SegmentUse:
    """Use of a segment by a route: segment id and direction (+1 or -1)."""

    segment: str
    direction: int


def two_way_segments(edge_nodes: Mapping[str, tuple[str, str]]) -> dict[str, SegmentUse]:
    """Segments of a network: every edge whose reverse edge exists.

    Parameters
    ----------
    edge_nodes : mapping edge -> (from node, to node)

    Returns
    -------
    dict edge -> SegmentUse
        The segment id is ``"a|b"`` with ``a < b``; direction +1 for ``a -> b``. Parallel edges
        between the same nodes share the segment.
    """
    pairs = {}
    for e, (a, b) in edge_nodes.items():
        pairs.setdefault((a, b), []).append(e)
    out = {}
    for (a, b), edges in pairs.items():
        if (b, a) not in pairs or a == b:
            continue
        lo, hi = (a, b) if a < b else (b, a)
        for e in edges:
            out[e] = SegmentUse(f"{lo}|{hi}", 1 if (a, b) == (lo, hi) else -1)
    return out


@dataclass
class _Request:
    holder: str
    uses: list[SegmentUse]
    time_s: float
    yields: bool = True  # respects claims
    priority: int = 1  # lower first (0: arrivals vacating a runway)
    claims: bool = True  # makes claims once held up by a holder
    hint: int = 0  # the use that held it up last time: checked first
    index: list[int] = field(default_factory=list)  # route index of each use
    follows: bool = False  # may be granted behind opposite holders (gated uses)
    #: (segment, directions it conflicts with) of each use (see _against)
    against: list[tuple[str, tuple[int, ...]]] = field(default_factory=list)
    #: when a holder last held it up (see _held_up): the book's count of cancellations and
    #: of removals from the segment that held it up
    blocked_at: tuple[int, int] = (-1, -1)
    #: the book's count of additions when no holder held it up (see _held_up)
    free_at: int = -1
    #: use -> whether its aircraft has a place to wait for it gated (see WaitRule)
    can_wait: dict[int, bool] = field(default_factory=dict)
    #: not granted before this time [s] (a planned start), though it claims as any other
    not_before_s: float = -math.inf

    #: (segment, direction) of each use, and of every use it conflicts with: claims are
    #: made and checked as sets of these
    keys: frozenset[tuple[str, int]] = frozenset()
    conflict_keys: frozenset[tuple[str, int]] = frozenset()
    segments: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        self.against = [(u.segment, _against(u.direction)) for u in self.uses]
        self.keys = frozenset((u.segment, u.direction) for u in self.uses)
        self.conflict_keys = frozenset((seg, d) for seg, dirs in self.against for d in dirs)
        self.segments = frozenset(u.segment for u in self.uses)


def _against(direction: int) -> tuple[int, ...]:
    """The directions a use of a segment conflicts with: the other one and exclusive use
    (0); an exclusive use conflicts with every use."""
    return (1, -1, 0) if direction == 0 else (-direction, 0)


#: ``may_follow(holder, route_index, segment, opposite_holders) -> bool``: whether ``holder``
#: may be granted the segment at ``route_index`` of its route behind ``opposite_holders``
#: (they will have left it before it gets there).
FollowRule = Callable[[str, int, str, frozenset[str]], bool]
#: ``may_wait(holder, route_index) -> bool``: whether ``holder`` has a place to wait for a gated
#: segment at ``route_index`` of its route at all (a property of its route alone, asked once per
#: use): where it has none, ``FollowRule`` is not asked.
WaitRule = Callable[[str, int], bool]
#: ``queued(holder) -> bool``: whether a request made on the way stands queued behind an
#: aircraft that waits itself; it is not granted before that one (:meth:`grant`).
QueueRule = Callable[[str], bool]
#: ``holds_back(holder, claimant) -> bool``: whether the claim of ``claimant``, a request made
#: on the way that has waited ``first_after_s``, may hold back ``holder``'s request: not where
#: an aircraft that holds ``claimant`` up waits on ``holder``'s aircraft (a cycle).
HoldBackRule = Callable[[str, str], bool]


@dataclass
class DirectionalReservation:
    """Reservation book of the two-way segments.

    Parameters
    ----------
    segment_of : mapping edge -> SegmentUse
        From :func:`two_way_segments`; edges not in it are one-way and need no reservation.
    one_way : mapping segment -> direction, optional
        Standard flows: routes using a segment against it are rejected.
    """

    segment_of: Mapping[str, SegmentUse]
    one_way: Mapping[str, int] = field(default_factory=dict)
    claim_after_s: float = 0.0
    #: a request made on the way that has waited this long holds back every later request
    #: with its claim, also those made on the way (:meth:`grant`)
    first_after_s: float = math.inf
    #: ... and so a request made at the stand (or runway exit) that has waited this long
    stand_first_after_s: float = math.inf
    _held: dict[str, dict[int, dict[str, int]]] = field(default_factory=dict, init=False)
    _pending: list[_Request] = field(default_factory=list, init=False)
    _route_uses: dict[str, list[tuple[int, SegmentUse]]] = field(default_factory=dict, init=False)
    _dirty: bool = field(default=False, init=False)
    _pending_segments: set[str] = field(default_factory=set, init=False)
    #: waiting time of the requests by what held them up [s]: a segment (or exclusive lock)
    #: another aircraft held, or ``"claims"`` (earlier requests waiting for it); counted
    #: between the timed :meth:`grant` calls
    wait_by_cause_s: dict[str, float] = field(default_factory=dict, init=False)
    _cause: dict[str, tuple[str, float]] = field(default_factory=dict, init=False)
    #: requests held up by claims only: the earlier requests whose claims hold them up
    _claimants: dict[str, set[str]] = field(default_factory=dict, init=False)
    #: gated uses: segment -> direction -> holders granted behind the other way
    _gated: dict[str, dict[int, set[str]]] = field(default_factory=dict, init=False)
    _gates: dict[str, dict[str, int]] = field(default_factory=dict, init=False)
    #: requests granted behind opposite holders (gated), for the day's figures
    followed: int = field(default=0, init=False)
    #: gated uses passed before their gate opened (must stay 0)
    gate_overrun: int = field(default=0, init=False)
    #: how often a holder left each segment (or its gate), and how often a movement was
    #: cancelled (it leaves every segment): only that can end a hold-up on the segment
    _removed_on: dict[str, int] = field(default_factory=dict, init=False)
    _cancels: int = field(default=0, init=False)
    #: how often holders were added to the book: only that can hold up a request anew
    _adds: int = field(default=0, init=False)
    #: gated uses given up to break a deadlock (:meth:`give_way`): holder -> segment ->
    #: direction, requested anew
    _given_way: dict[str, dict[str, int]] = field(default_factory=dict, init=False)
    #: how often a gated use was given up so (:meth:`give_way`)
    give_ways: int = field(default=0, init=False)

    def uses(self, edges: Sequence[str]) -> list[tuple[int, SegmentUse]]:
        """(route index, segment use) of every two-way edge of a route."""
        return [(i, self.segment_of[e]) for i, e in enumerate(edges) if e in self.segment_of]

    def check_flow(self, holder: str, edges: Sequence[str]) -> None:
        """Raise :class:`InputError` if the route runs against a one-way standard flow."""
        for _, u in self.uses(edges):
            want = self.one_way.get(u.segment)
            if want is not None and want != u.direction:
                raise InputError(
                    f"route against the one-way flow on segment {u.segment}", flight=holder
                )

    def request(
        self,
        holder: str,
        edges: Sequence[str],
        time_s: float,
        extra: Sequence[tuple[int, SegmentUse]] = (),
        span: tuple[int, int] | None = None,
        yields: bool = True,
        priority: int = 1,
        claims: bool | None = None,
        follows: bool = False,
        not_before_s: float = -math.inf,
    ) -> None:
        """Queue ``holder``'s request for all two-way segments of ``edges`` (a route).

        ``extra`` adds resources held until the route index given, e.g. an exclusive lock
        (direction 0) of a pushback-end node that several stands share. ``span`` = (first,
        last) route index restricts the request to one stretch of the route (a *chunk*).
        ``yields=False``: a request made on the way by an aircraft that already holds other
        resources; it ignores claims and makes none (so it can never wait on a request that
        waits on it), and waits only for holders. ``claims`` (default: ``yields``) lets a
        non-yielding request still claim against later yielding ones: an aircraft that
        requests on the way, standing on a taxiway, must neither wait on a claim (those who
        claim may be held up by aircraft queued behind it) nor starve. ``priority`` 0 requests
        (aircraft that must clear a runway exit) are considered before priority 1 ones
        (aircraft that can wait at their stand) and claim at once. ``follows``: a yielding
        request that may be granted behind opposite holders (see :meth:`grant`).
        ``not_before_s``: the request is not granted before this time (a planned start) but
        is otherwise looked at, claims and is held up as any other; whoever makes it calls
        :meth:`wake` at that time.
        """
        if holder in self._route_uses or any(r.holder == holder for r in self._pending):
            raise ValueError(f"{holder} already has a reservation or request")
        self.check_flow(holder, edges)
        uses = self.uses(edges)
        if span is not None:
            uses = [(i, u) for i, u in uses if span[0] <= i <= span[1]]
        uses = sorted([*uses, *extra], key=lambda iu: iu[0])
        self._route_uses[holder] = uses
        self._pending_segments.update(u.segment for _, u in uses)
        self._pending.append(
            _Request(
                holder,
                [u for _, u in uses],
                time_s,
                yields,
                priority,
                yields if claims is None else claims,
                index=[i for i, _ in uses],
                follows=follows and yields,
                not_before_s=not_before_s,
            )
        )
        self._dirty = True

    def wake(self) -> None:
        """Look at the book again at the next :meth:`grant` (a request's ``not_before_s``
        has come)."""
        self._dirty = True

    def give_way(self, holder: str, segment: str, time_s: float) -> None:
        """``holder`` gives up its gated use of ``segment`` and requests it anew.

        A gated use (granted behind opposite holders, :meth:`_followable`) blocks requests in
        the direction of those it waits for. Where one of them cannot move until such a
        request is granted -- e.g. it waits to be set down where an aircraft that requests
        the segment the same way stands queued -- the wait is a cycle; the aircraft at the
        gate then gives way, as a controller would tell it to: the use becomes a request
        made on the way (it waits only for holders and claims against later requests, so it
        is granted once the segment is free its way, and does not starve). Until then
        :meth:`gated` stays true, so the aircraft keeps waiting at its gate.
        """
        direction = self._gates.get(holder, {}).get(segment)
        if direction is None:
            raise ValueError(f"{holder} has no gated use of {segment}")
        del self._gates[holder][segment]
        if not self._gates[holder]:
            del self._gates[holder]
        self._gated[segment][direction].discard(holder)
        self._removed(segment)
        index = self.use_index(holder, segment, direction)
        self._request_anew(
            holder, SegmentUse(segment, direction), -1 if index is None else index, time_s
        )
        self.give_ways += 1
        self._dirty = True

    def _request_anew(self, holder: str, u: SegmentUse, index: int, time_s: float) -> None:
        """``holder`` gave up its use ``u`` (route ``index``) to break a deadlock: it is
        requested anew as a request made on the way (it waits only for holders and claims
        against later requests), and :meth:`gated` stays true for it until granted."""
        self._given_way.setdefault(holder, {})[u.segment] = u.direction
        self._pending_segments.add(u.segment)
        self._pending.append(
            _Request(holder, [u], time_s, yields=False, claims=True, index=[index])
        )

    def give_way_ahead(self, holder: str, from_index: int, time_s: float) -> list[str]:
        """``holder`` gives up the two-way segments it holds from route index ``from_index``
        on and requests each anew, as :meth:`give_way` does a gated use; returns them.

        For an aircraft that holds stretches ahead it cannot reach: one pushed back whose taxi
        leg SUMO cannot set down behind aircraft queued in its place, those aircraft waiting
        (through others) for one of those stretches. Each becomes a request made on the way
        (waiting only for holders, claiming against later requests), and :meth:`gated` stays
        true for it until it is granted, so the aircraft waits before it. Left alone: locks
        (direction 0), gated uses, segments the route uses more than once from its current
        position on."""
        uses = self._route_uses.get(holder, [])
        count: dict[str, int] = {}
        for _, u in uses:
            count[u.segment] = count.get(u.segment, 0) + 1
        given = []
        for i, u in uses:
            if i < from_index or u.direction == 0 or count[u.segment] > 1:
                continue
            d = self._held.get(u.segment, {}).get(u.direction)
            if not d or d.get(holder) != 1:
                continue  # gated (not held yet) or given up already
            del d[holder]
            self._removed(u.segment)
            self._open_gates(u.segment)
            self._request_anew(holder, u, i, time_s)
            given.append(u.segment)
        if given:
            self.give_ways += 1
            self._dirty = True
        return given

    def gave_way(self, holder: str, segment: str) -> bool:
        """Whether ``holder`` gave up its gated use of ``segment`` and waits for it anew."""
        return segment in self._given_way.get(holder, ())

    def cancel(self, holder: str) -> None:
        """Drop a holder's request and everything it holds (a movement that failed)."""
        self._given_way.pop(holder, None)
        self._pending = [r for r in self._pending if r.holder != holder]
        self._cause.pop(holder, None)
        self._claimants.pop(holder, None)
        self._cancels += 1
        for seg in self._gates.pop(holder, {}):
            for g in self._gated.get(seg, {}).values():
                g.discard(holder)
        for seg in list(self._held):
            for d in (1, -1, 0):
                self._held[seg][d].pop(holder, None)
            self._open_gates(seg)
        self._route_uses.pop(holder, None)
        self._dirty = True

    def waiting(self) -> list[str]:
        return [r.holder for r in self._pending]

    def is_waiting(self, holder: str) -> bool:
        return any(r.holder == holder for r in self._pending)

    def _others(self, seg: str, direction: int, holder: str) -> bool:
        """Whether others hold (or hold gated) ``seg`` in ``direction``."""
        h = self._held.get(seg)
        if h is not None:
            h = h.get(direction)
            if h and (len(h) > 1 or holder not in h):
                return True
        g = self._gated.get(seg)
        if g is not None:
            g = g.get(direction)
            return bool(g) and (len(g) > 1 or holder not in g)
        return False

    def gated(self, holder: str, segment: str) -> bool:
        """Whether ``holder``'s use of ``segment`` still waits behind opposite holders (or,
        given up, :meth:`give_way`, for its new request)."""
        return segment in self._gates.get(holder, ()) or self.gave_way(holder, segment)

    def use_index(self, holder: str, segment: str, direction: int | None = None) -> int | None:
        """Route index of ``holder``'s first remaining use of ``segment`` (in ``direction``, if
        given: a route may use a segment out and back, and a gate is one of those uses)."""
        for i, u in self._route_uses.get(holder, ()):
            if u.segment == segment and (direction is None or u.direction == direction):
                return i
        return None

    def blockers(self, holder: str) -> set[str]:
        """Who holds a segment (or lock) of ``holder``'s waiting request against it, and,
        where only claims hold it up, the earlier waiting requests that claimed them (as of
        the last :meth:`grant`)."""
        r = next((r for r in self._pending if r.holder == holder), None)
        if r is None:
            return set()
        out: set[str] = set(self._claimants.get(holder, ()))
        for u in r.uses:
            against = (1, -1, 0) if u.direction == 0 else (-u.direction, 0)
            for book in (self._held, self._gated):
                h = book.get(u.segment, {})
                for d in against:
                    out.update(h.get(d, ()))
        out.discard(holder)
        return out

    def opposite_holders(self, holder: str, segment: str) -> set[str]:
        """Who holds ``segment`` against ``holder``'s gated use of it."""
        d = self._gates.get(holder, {}).get(segment)
        if d is None:
            return set()
        return set(self._held.get(segment, {}).get(-d, {})) - {holder}

    def gates(self, holder: str) -> dict[str, int]:
        """``holder``'s gated segments (segment -> direction)."""
        return dict(self._gates.get(holder, {}))

    def _followable(
        self,
        r: _Request,
        k: int,
        may_follow: FollowRule | None,
        may_wait: WaitRule | None = None,
    ) -> bool:
        """Whether use ``k`` of ``r``, held up by holders, may be granted behind them: only
        by holders that wait for nobody (no gates of their own), on a segment with no gated
        or exclusive use the other way, where ``may_follow`` says they will be gone in time
        (and ``may_wait``, if given, that the aircraft has a place to wait for it: asked
        once, a use without one is never followable)."""
        if may_follow is None:
            return False
        u = r.uses[k]
        if u.direction == 0:
            return False
        if may_wait is not None:
            ok = r.can_wait.get(k)
            if ok is None:
                ok = r.can_wait[k] = may_wait(r.holder, r.index[k])
            if not ok:
                return False
        seg = u.segment
        g = self._gated.get(seg)
        if g is not None and (g.get(-u.direction) or g.get(0)):
            return False
        h = self._held.get(seg, {})
        if h.get(0):
            return False
        opp = frozenset(x for x in h.get(-u.direction, {}) if x != r.holder)
        if not opp or any(x in self._gates for x in opp):
            return False
        return may_follow(r.holder, r.index[k], seg, opp)

    def _open_gates(self, seg: str) -> None:
        """Open the gates on ``seg`` whose opposite holders have all left it."""
        g = self._gated.get(seg)
        if not g:
            return
        h = self._held.get(seg, {})
        for d in (1, -1):
            opp = h.get(-d, {})
            # a route may use the segment both ways: its own other use does not count
            opened = [x for x in g.get(d, ()) if not opp or (len(opp) == 1 and x in opp)]
            for holder in opened:
                self._removed(seg)
                self._adds += 1  # the gated use becomes a held one
                g[d].discard(holder)
                gates = self._gates.get(holder)
                if gates is None:
                    continue
                gates.pop(seg, None)
                if not gates:
                    del self._gates[holder]
                held = self._held.setdefault(seg, {1: {}, -1: {}, 0: {}})[d]
                held[holder] = held.get(holder, 0) + 1

    def _use_held_up(self, u: SegmentUse, holder: str) -> bool:
        """Whether others hold ``u``'s segment in a way it conflicts with (direction 0 is
        exclusive: it conflicts with any other use of the segment)."""
        return any(self._others(u.segment, d, holder) for d in _against(u.direction))

    def _removed(self, seg: str) -> None:
        self._removed_on[seg] = self._removed_on.get(seg, 0) + 1

    def _still_held_up(self, r: _Request) -> bool:
        """Whether the segment that held ``r`` up last time still does: no holder has left
        it since, nor was any movement cancelled (holders only block more until one leaves)."""
        if r.blocked_at[0] != self._cancels:
            return False
        return r.blocked_at[1] == self._removed_on.get(r.against[r.hint][0], 0)

    def _still_free(self, r: _Request) -> bool:
        """Whether no holder held ``r`` up last time and none was added since (a holder
        leaving never holds a request up)."""
        return r.free_at == self._adds

    def _held_up(self, r: _Request) -> bool:
        """Whether a use of ``r`` conflicts with what others hold (claims aside).

        The same answer as checking every use in order; the check starts at the use that held
        the request up last time, which mostly still does (a request waits at its stand for
        many grant rounds while one segment of its route stays taken). It records when it
        found the request held up (:attr:`_Request.blocked_at`) or free
        (:attr:`_Request.free_at`): until a holder leaves that segment, or one is added
        anywhere, the answer stands (:meth:`_still_held_up`, :meth:`_still_free`).
        """
        # _use_held_up written out: this runs for every waiting request at every grant round
        # (the day's hottest loop)
        held, gated, holder = self._held, self._gated, r.holder
        against, n = r.against, len(r.against)
        for j in range(n):
            k = (r.hint + j) % n
            seg, dirs = against[k]
            for book in (held.get(seg), gated.get(seg)):
                if book is None:
                    continue
                for d in dirs:
                    x = book.get(d)
                    if x and (len(x) > 1 or holder not in x):
                        r.hint = k
                        r.blocked_at = (self._cancels, self._removed_on.get(seg, 0))
                        return True
        r.free_at = self._adds
        return False

    def grant(
        self,
        time_s: float | None = None,
        may_follow: FollowRule | None = None,
        queued: QueueRule | None = None,
        may_wait: WaitRule | None = None,
        holds_back: HoldBackRule | None = None,
    ) -> list[str]:
        """Grant every waiting request that may go now (FIFO with overtaking); return holders.

        A blocked request claims its segments against later requests once it has waited
        ``claim_after_s`` (0: at once, strict first come first served); before that, later
        requests may overtake it. Nothing changes between two calls unless a request, a
        release or a cancellation happened (a claim coming of age only ever blocks more), so
        the call is then free.

        With ``may_follow``, a ``follows`` request held up only by holders it may follow
        (:meth:`_followable`) is granted with those uses gated (:meth:`gated`); ``may_wait``
        answers the part of ``may_follow`` that never changes, once per use (a use where
        ``may_wait`` is false must be one where ``may_follow`` is false).

        With ``queued``, a request made on the way (not ``yields``) whose aircraft stands
        queued behind one that waits itself is not granted before that one: granted, it
        could not move anyway, and the stretch it holds could be what the one ahead waits
        for (a deadlock). While such a request waits, the whole book is looked at again at
        every call (and with it ``may_follow``, whose answer changes as aircraft move).

        A request made on the way ignores claims (those who claim may be held up by
        aircraft queued behind it), so a stream of them one way could starve a request the
        other way for ever (on the full EDDF day, an arrival stood 89 minutes on L for the
        arrivals coming off the runways over N11): one that has waited ``first_after_s``
        (a request made at the stand or runway exit: ``stand_first_after_s``) claims so
        that it holds back every later request, also those made on the way, except where
        ``holds_back`` says that would close a cycle (an aircraft holding it up queues
        behind the one held back). Requests of priority 0 (arrivals clearing a runway exit)
        are looked at first and are not held back: they must leave the runway free.
        """
        if not self._dirty:
            return []
        self._dirty = False
        granted = []
        claimed: dict[tuple[str, int], str] = {}  # (segment, direction) -> first claimant
        # ... of requests waiting first_after_s or longer: these hold back every later
        # request, also one made on the way
        starving: dict[tuple[str, int], str] = {}
        self._claimants = {}
        still = []
        deferred = False

        def late(r: _Request) -> bool:
            limit = self.stand_first_after_s if r.yields else self.first_after_s
            return time_s is not None and time_s - r.time_s >= limit

        for r in sorted(self._pending, key=lambda r: r.priority):  # stable: FIFO within
            if queued is not None and not r.yields and queued(r.holder):
                if time_s is not None:
                    self._account(r.holder, "queue", time_s)
                deferred = True
                still.append(r)
                continue
            # the last answer while it stands, else a look at the book
            by_holder = self._still_held_up(r) or (not self._still_free(r) and self._held_up(r))
            follow: list[int] = []
            # the use that held it up (r.hint) decides most cases: look at it first
            if by_holder and r.follows and self._followable(r, r.hint, may_follow, may_wait):
                # every other use held up must be followable too: stop at the first that is not
                follow = [r.hint]
                for k, u in enumerate(r.uses):
                    if k == r.hint or not self._use_held_up(u, r.holder):
                        continue
                    if not self._followable(r, k, may_follow, may_wait):
                        follow = []
                        break
                    follow.append(k)
                by_holder = not follow
            # not held up by a holder (or only where it follows): only claims may stop it
            stop: set[str] = set()
            if not by_holder:
                keys = r.conflict_keys
                soft = {claimed[k] for k in keys if k in claimed} if r.yields else set()
                hard = {starving[k] for k in keys if k in starving}
                if hard and holds_back is not None:
                    cycle = {c for c in hard if not holds_back(r.holder, c)}
                    soft -= cycle
                    hard -= cycle
                stop = soft | hard
            ok = not by_holder and not stop
            if stop:
                self._claimants[r.holder] = stop
            early = time_s is not None and time_s < r.not_before_s
            if time_s is not None:
                # before its planned start a request does not wait for the book
                cause = None if ok or early else (r.uses[r.hint].segment if by_holder else "claims")
                self._account(r.holder, cause, time_s)
            ok = ok and not early
            if ok:
                gated = set(follow)
                for k, u in enumerate(r.uses):
                    if k in gated:
                        self._gated.setdefault(u.segment, {1: set(), -1: set(), 0: set()})[
                            u.direction
                        ].add(r.holder)
                        self._gates.setdefault(r.holder, {})[u.segment] = u.direction
                        continue
                    d = self._held.setdefault(u.segment, {1: {}, -1: {}, 0: {}})[u.direction]
                    d[r.holder] = d.get(r.holder, 0) + 1
                self._adds += 1
                if follow:
                    self.followed += 1
                given = self._given_way.get(r.holder)
                if given is not None:
                    for u in r.uses:
                        given.pop(u.segment, None)
                    if not given:
                        del self._given_way[r.holder]
                granted.append(r.holder)
            else:
                # only a request held up by a holder claims (no chains of claims); it does so
                # once it has waited claim_after_s
                old = time_s is None or r.priority == 0 or time_s - r.time_s >= self.claim_after_s
                if by_holder and r.claims and old:
                    for k in r.keys:
                        claimed.setdefault(k, r.holder)
                    if late(r):
                        for k in r.keys:
                            starving.setdefault(k, r.holder)
                still.append(r)
        self._pending = still
        self._pending_segments = set().union(*(r.segments for r in still))
        self._dirty = self._dirty or deferred
        return granted

    def _account(self, holder: str, cause: str | None, time_s: float) -> None:
        """Close the waiting spell of ``holder`` under its previous cause, open one under
        ``cause`` (``None``: it no longer waits)."""
        prev = self._cause.get(holder)
        if prev is not None and prev[0] == cause:
            return
        if prev is not None:
            w = self.wait_by_cause_s
            w[prev[0]] = w.get(prev[0], 0.0) + time_s - prev[1]
        if cause is None:
            self._cause.pop(holder, None)
        else:
            self._cause[holder] = (cause, time_s)

    def close_waits(self, time_s: float) -> None:
        """End of the run: count the waits still open up to ``time_s``."""
        for holder in list(self._cause):
            self._account(holder, None, time_s)

    def passed(self, holder: str, route_index: int) -> None:
        """``holder`` is on route edge ``route_index``: release every segment behind it."""
        uses = self._route_uses.get(holder)
        if not uses:
            return
        while uses and uses[0][0] < route_index:
            _, u = uses.pop(0)
            self._release(holder, u)

    def release_all(self, holder: str) -> None:
        """``holder`` left the network: release what it still holds."""
        for _, u in self._route_uses.pop(holder, []):
            self._release(holder, u)

    def _release(self, holder: str, u: SegmentUse) -> None:
        # (a gate, given up or not, is the use in its own direction: a route that uses the
        # segment out and back passes the other use first)
        if self._given_way.get(holder, {}).get(u.segment) == u.direction:
            # passed while its new request still waited (it could not stop): the request
            # goes with the use
            del self._given_way[holder][u.segment]
            if not self._given_way[holder]:
                del self._given_way[holder]
            self._pending = [
                r
                for r in self._pending
                if not (r.holder == holder and [x.segment for x in r.uses] == [u.segment])
            ]
            self.gate_overrun += 1
            return
        gates = self._gates.get(holder)
        if gates is not None and gates.get(u.segment) == u.direction:
            # passed while still gated (it could not stop): the gate goes with the use
            del gates[u.segment]
            if not gates:
                del self._gates[holder]
            self._gated[u.segment][u.direction].discard(holder)
            self.gate_overrun += 1
            self._removed(u.segment)
            return
        d = self._held.get(u.segment, {}).get(u.direction)
        if d and holder in d:
            d[holder] -= 1
            if d[holder] <= 0:
                del d[holder]
                self._removed(u.segment)
                self._open_gates(u.segment)
                # only a waiting request on this segment can be granted because of it
                if u.segment in self._pending_segments:
                    self._dirty = True

    def holders(self, segment: str) -> dict[int, set[str]]:
        """Current holders of a segment by direction."""
        h = self._held.get(segment, {})
        return {d: set(h.get(d, {})) for d in (1, -1, 0)}

    def conflicts(self) -> list[str]:
        """Segments held in conflicting ways by different holders (must always be empty)."""
        bad = []
        for seg, h in self._held.items():
            a, b, x0 = set(h.get(1, {})), set(h.get(-1, {})), set(h.get(0, {}))
            if any(x != y for x in a for y in b) or len(x0) > 1 or (x0 and (a | b) - x0):
                bad.append(seg)
        return bad


#: What a stopped vehicle waits for (:func:`wait_explained`): ``True`` (a hold explains it, or
#: it moves), ``False`` (nothing does), or the vehicles it waits for (any one going will do).
WaitStep = Callable[[str], "bool | Sequence[str]"]


def wait_explained(vehicle: str, step: WaitStep, max_depth: int = 60) -> bool:
    """Whether ``vehicle``'s stop is explained: following what each vehicle waits for, some
    chain ends at a vehicle on the move or at a hold.

    A chain that comes back to a vehicle already on it is a deadlock (e.g. an aircraft waiting
    on its way for a stretch that an aircraft queued behind it holds): not explained. Chains
    longer than ``max_depth`` count as explained (a long queue).

    >>> waits = {"a": ["b"], "b": ["a"], "c": ["d"], "d": True}
    >>> wait_explained("a", waits.get), wait_explained("c", waits.get)
    (False, True)
    """
    seen: set[str] = set()

    def go(v: str, depth: int) -> bool:
        if v in seen:
            # on the current chain: a cycle; done before: it was not explained either (an
            # explained vehicle ends the whole search)
            return False
        if depth > max_depth:
            return True
        seen.add(v)
        w = step(v)
        if isinstance(w, bool):
            return w
        return any(go(x, depth + 1) for x in w)

    return go(vehicle, 0)


def waits_on_itself(vehicle: str, step: WaitStep, max_depth: int = 60) -> bool:
    """Whether some chain of what ``vehicle`` waits for (:func:`wait_explained`'s steps)
    comes back to ``vehicle`` itself: it is part of a cycle, not only stuck behind one.

    >>> waits = {"a": ["b"], "b": ["c", "a"], "c": False, "d": ["b"]}
    >>> waits_on_itself("a", waits.get), waits_on_itself("d", waits.get)
    (True, False)
    """
    return waits_on(vehicle, vehicle, step, max_depth)


def waits_on(vehicle: str, target: str, step: WaitStep, max_depth: int = 60) -> bool:
    """Whether some chain of what ``vehicle`` waits for (:func:`wait_explained`'s steps)
    reaches ``target``.

    >>> waits = {"a": ["b"], "b": ["c"], "c": True, "d": ["a"]}
    >>> waits_on("d", "c", waits.get), waits_on("a", "d", waits.get)
    (True, False)
    """
    seen: set[str] = set()

    def go(v: str, depth: int) -> bool:
        if depth > max_depth:
            return False
        w = step(v)
        if isinstance(w, bool):
            return False
        for x in w:
            if x == target:
                return True
            if x not in seen:
                seen.add(x)
                if go(x, depth + 1):
                    return True
        return False

    return go(vehicle, 0)


@dataclass(frozen=True)
class Standstill:
    """A vehicle stopped longer than the watchdog allows without a hold explaining it."""

    vehicle: str
    edge: str
    since_s: float
    reported_s: float
    blocked_by: str = ""


@dataclass
class Watchdog:
    """Reports vehicles standing still for longer than ``limit_s`` without a reason.

    A vehicle waits *legitimately* while it is at a project hold (holding point, disconnect
    stop) or queues behind one (its leader chain ends at such a vehicle). Everything else --
    a junction gridlock, a nose-to-nose standoff -- is a standstill, once it has stayed
    unexplained for ``grace_s``.
    """

    limit_s: float = 300.0
    grace_s: float = 60.0
    _since: dict[str, float] = field(default_factory=dict, init=False)
    _suspect: dict[str, float] = field(default_factory=dict, init=False)
    #: since when each vehicle stands, not re-armed by an explained wait
    _still: dict[str, float] = field(default_factory=dict, init=False)
    reported: list[Standstill] = field(default_factory=list, init=False)
    _flagged: set[str] = field(default_factory=set, init=False)

    def update(
        self,
        time_s: float,
        moving: Iterable[str],
        stopped: Iterable[str],
        legitimate,
    ) -> list[str]:
        """Update with this step's vehicles; return vehicles newly found standing still.

        ``legitimate(vehicle) -> bool`` decides (lazily, only for long stops) whether a stop
        is explained by a hold.
        """
        for v in moving:
            self._since.pop(v, None)
            self._suspect.pop(v, None)
            self._still.pop(v, None)
        new = []
        for v in stopped:
            self._still.setdefault(v, time_s)
            t0 = self._since.setdefault(v, time_s)
            if time_s - t0 >= self.limit_s and v not in self._flagged:
                if legitimate(v):
                    self._since[v] = time_s  # re-arm: check again one limit later
                    self._suspect.pop(v, None)
                    continue
                # unexplained: flag it if it stays so for grace_s (the hold that explained
                # it may just have ended, e.g. the aircraft ahead took off this step)
                if time_s - self._suspect.setdefault(v, time_s) < self.grace_s:
                    continue
                self._flagged.add(v)
                new.append(v)
        return new

    def stopped_since(self, vehicle: str) -> float | None:
        """Since when ``vehicle`` stands still [s] (None: it moves, or is not watched)."""
        return self._since.get(vehicle)

    def still_since(self, vehicle: str, time_s: float) -> float:
        """Since when ``vehicle`` has stood still, explained waits included [s]
        (``time_s``: it moves, or is not watched)."""
        return self._still.get(vehicle, time_s)

    def forget(self, vehicle: str) -> None:
        self._still.pop(vehicle, None)
        self._since.pop(vehicle, None)
        self._suspect.pop(vehicle, None)
        self._flagged.discard(vehicle)
