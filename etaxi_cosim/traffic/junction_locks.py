"""Exclusive use of taxiway junctions by one aircraft (or one file of aircraft) at a time.

SUMO's junction model treats vehicles as thin tubes along their lanes: it keeps crossing and
merging links apart at their conflict points, but an aircraft's 34-36 m wingspan overlaps a
crossing or a neighbouring branch long before that point, and an aircraft that turns off
onto one branch is no longer seen by the one behind it taking the other. Ground control
solves this by clearing one aircraft through an intersection at a time; so does this book.

A *passage* is an aircraft's way through one junction: the junction's node, the junction
(internal) lanes it drives, and the stretch of its path from ``pad`` before the junction to
``pad`` after it. An aircraft must hold the node before its nose enters that stretch and
keeps it until its tail has left it. Several aircraft may hold a node at once only if they
take the same passage (one file, one after the other: SUMO keeps their gaps).

Pushbacks have passages of their own (``("pushback", key)``, ``(TAIL_PASSAGE, key)``): an
aircraft pushed back onto a node holds it from its own length before the end of the push
(held up, it must not stand beside passing traffic: stand links may run alongside the
taxiway), and driven off from there keeps through traffic out until its tail has left it; a
tail and another pushback ending on the node may hold it together (neither crosses it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Passage:
    """One junction on an aircraft's path.

    Attributes
    ----------
    node : str
        SUMO junction id.
    lanes : tuple of str
        The junction lanes driven through it (equal tuples: the same way through).
    s_in_m, s_out_m : float
        Path positions [m] where the junction lanes begin and end.
    """

    node: str
    lanes: tuple[str, ...]
    s_in_m: float
    s_out_m: float


def passages(lanes, lane_start_m, lane_length_m) -> list[Passage]:
    """The junction passages of a lane sequence.

    Parameters
    ----------
    lanes : sequence of str
        SUMO lanes in driving order; junction lanes are named ``:<node>_<link>_<lane>``.
    lane_start_m : sequence of float
        Path position of the start of each lane [m].
    lane_length_m : sequence of float
        Length of each lane [m].
    """
    out: list[Passage] = []
    run: list[int] = []
    for k, lane in enumerate([*lanes, ""]):
        if lane.startswith(":"):
            run.append(k)
            continue
        if run:
            node = lanes[run[0]][1:].rsplit("_", 2)[0]
            s_in = float(lane_start_m[run[0]])
            s_out = float(lane_start_m[run[-1]] + lane_length_m[run[-1]])
            out.append(Passage(node, tuple(lanes[i] for i in run), s_in, s_out))
            run = []
    return out


#: first element of the passage of an aircraft driven off from the node where its pushback
#: ended, held until its tail has left the node: it keeps through traffic out, not other
#: pushbacks ending there (``("pushback", key)`` passages; see :meth:`JunctionLocks.may_enter`)
TAIL_PASSAGE = "tail"
PUSHBACK_PASSAGE = "pushback"


def is_pushback_passage(p: Passage) -> bool:
    """Whether ``p`` is a pushback's own passage (its push end, or its tail leaving it)."""
    return bool(p.lanes) and p.lanes[0] in (TAIL_PASSAGE, PUSHBACK_PASSAGE)


def queue_advance_m(gaps_m, bounds_m) -> float:
    """How far an aircraft can advance once the queue ahead of it has closed up [m].

    ``gaps_m[i]`` is the gap behind the i-th aircraft ahead (the first: the one right ahead),
    ``bounds_m[i]`` how far that one advances at most for a reason of its own (0: it stands;
    ``inf``: nothing to stop for). Each advances no further than the one ahead of it lets
    it; the last one given only by its own bound ("keep the junction clear": an aircraft
    enters a junction only if this is enough to clear it).

    >>> queue_advance_m([2.5, 2.5, 3.0], [100.0, 100.0, 20.0])  # closes up from the head
    28.0
    >>> queue_advance_m([], [])  # nobody ahead
    inf
    """
    advance = math.inf
    for gap, bound in zip(reversed(list(gaps_m)), reversed(list(bounds_m)), strict=True):
        advance = gap + min(bound, advance)
    return advance


def _compatible(a: tuple[str, ...], b: tuple[str, ...]) -> bool:
    """Whether two passages may hold a node at once: the same way through (one file), or a
    tail leaving the node and a pushback ending there (neither crosses the node)."""
    if a == b:
        return True
    return bool(a and b) and {a[0], b[0]} == {TAIL_PASSAGE, PUSHBACK_PASSAGE}


@dataclass
class JunctionLocks:
    """Who holds which junction, and by which passage."""

    _held: dict[str, dict[str, tuple[str, ...]]] = field(default_factory=dict)
    _by_holder: dict[str, set[str]] = field(default_factory=dict)

    def may_enter(self, holder: str, node: str, lanes: tuple[str, ...]) -> bool:
        """Whether ``holder`` may take ``node`` by ``lanes`` now (free, one file, or a tail
        and a pushback, :func:`_compatible`)."""
        others = {h: ln for h, ln in self._held.get(node, {}).items() if h != holder}
        return all(_compatible(ln, lanes) for ln in others.values())

    def take(self, holder: str, node: str, lanes: tuple[str, ...]) -> bool:
        """Take ``node`` if :meth:`may_enter`; return whether ``holder`` now holds it."""
        if not self.may_enter(holder, node, lanes):
            return False
        self._held.setdefault(node, {})[holder] = lanes
        self._by_holder.setdefault(holder, set()).add(node)
        return True

    def force(self, holder: str, node: str, lanes: tuple[str, ...]) -> None:
        """Record ``holder`` in ``node`` although another passage holds it (an aircraft
        that could not stop in time; counted by the caller)."""
        self._held.setdefault(node, {})[holder] = lanes
        self._by_holder.setdefault(holder, set()).add(node)

    def holds(self, holder: str, node: str) -> bool:
        return holder in self._held.get(node, {})

    def release(self, holder: str, node: str) -> None:
        h = self._held.get(node)
        if h is not None:
            h.pop(holder, None)
            if not h:
                del self._held[node]
        nodes = self._by_holder.get(holder)
        if nodes is not None:
            nodes.discard(node)

    def release_all(self, holder: str) -> None:
        for node in list(self._by_holder.pop(holder, ())):
            self.release(holder, node)

    def holders(self, node: str) -> dict[str, tuple[str, ...]]:
        return dict(self._held.get(node, {}))

    def conflicts(self) -> list[str]:
        """Nodes held by passages that may not hold them at once (must always be empty)."""
        out = []
        for n, h in self._held.items():
            ways = list(set(h.values()))
            if any(not _compatible(a, b) for i, a in enumerate(ways) for b in ways[i + 1 :]):
                out.append(n)
        return out
