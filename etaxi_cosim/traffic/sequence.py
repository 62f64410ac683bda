"""Pre-departure sequencing: target take-off and start-up approval times (A-CDM).

An airport that runs Airport Collaborative Decision Making does not let every departure push
back at its off-block time and queue at the runway: a departure manager plans the take-off
sequence per runway and gives each departure a *target start-up approval time* (TSAT), so that
it waits at its stand with its engines off instead of in the runway queue (EUROCONTROL,
*Airport CDM Implementation Manual*, milestones TOBT, TSAT, TTOT and the expected taxi-out
time EXOT). :func:`departure_sequence` is that plan:

* a departure's earliest take-off is its off-block time (TOBT) plus its expected taxi-out
  time (EXOT; the day's traffic round takes its route at its vehicle's free taxi speed);
* per runway, first come first served on earliest take-off, its *target take-off time*
  (TTOT) is the first time at or after it that keeps ``separation_s`` after the departure
  before and lies outside every landing's block on that runway (from ``approach_lock_s``
  before the landing until the landing roll has vacated the runway);
* ``TSAT = TTOT - EXOT``, never before the TOBT.

The plan depends on the schedule and the aircraft only, not on how the traffic of a run went:
the same schedule gives the same TSATs in every round of the feedback loop.
"""

from __future__ import annotations

import bisect
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from ..errors import InputError


@dataclass(frozen=True)
class SequencedDeparture:
    """A departure for the sequence: what the departure manager knows of it.

    Attributes
    ----------
    key : str
        Movement key.
    runway : str
        Physical runway (both its directions: one queue).
    off_block_s : float
        Target off-block time (TOBT) [s of day]: its scheduled off-block time.
    exot_s : float
        Expected taxi-out time [s]: off-block to the runway's line-up holding point.
    """

    key: str
    runway: str
    off_block_s: float
    exot_s: float


@dataclass(frozen=True)
class Slot:
    """A departure's place in the sequence [s of day].

    Attributes
    ----------
    key, runway : str
    ttot_s : float
        Target take-off time: when it is due at its line-up holding point.
    tsat_s : float
        Target start-up approval time: its earliest off-block time (at least its TOBT).
    """

    key: str
    runway: str
    ttot_s: float
    tsat_s: float


def departure_sequence(
    departures: Iterable[SequencedDeparture],
    landings: Mapping[str, Sequence[tuple[float, float]]] | None = None,
    *,
    separation_s: float,
    approach_lock_s: float,
) -> dict[str, Slot]:
    """Target take-off and start-up approval times of ``departures`` (see the module).

    Parameters
    ----------
    departures : iterable of SequencedDeparture
    landings : mapping runway -> sequence of (touchdown time [s of day], landing roll [s])
        Scheduled landings on each physical runway (a runway that only takes departures has
        none).
    separation_s : float
        Minimum interval between two take-offs on one runway [s].
    approach_lock_s : float
        No take-off within this long before a landing [s].

    Returns
    -------
    dict movement key -> Slot

    Examples
    --------
    Two departures due at the same time leave one separation apart, the later one held at
    its stand; a landing blocks the third's take-off until it has vacated the runway:

    >>> deps = [SequencedDeparture(k, "18", 0.0, 600.0) for k in ("a", "b")]
    >>> deps.append(SequencedDeparture("c", "18", 100.0, 600.0))
    >>> s = departure_sequence(deps, {"18": [(800.0, 45.0)]}, separation_s=60.0,
    ...                        approach_lock_s=90.0)
    >>> [(k, s[k].ttot_s, s[k].tsat_s) for k in "abc"]
    [('a', 600.0, 0.0), ('b', 660.0, 60.0), ('c', 845.0, 245.0)]
    """
    if not separation_s >= 0.0 or not approach_lock_s >= 0.0:
        raise InputError(
            f"separation {separation_s} s and approach lock {approach_lock_s} s must be >= 0",
            field="runway",
        )
    blocks: dict[str, list[tuple[float, float]]] = {}
    for runway, items in (landings or {}).items():
        spans = sorted((t - approach_lock_s, t + roll) for t, roll in items)
        merged: list[tuple[float, float]] = []
        for a, b in spans:  # overlapping blocks merge, so one look finds the way out
            if merged and a <= merged[-1][1]:
                merged[-1] = (merged[-1][0], max(merged[-1][1], b))
            else:
                merged.append((a, b))
        blocks[runway] = merged
    starts = {r: [a for a, _ in b] for r, b in blocks.items()}
    by_runway: dict[str, list[SequencedDeparture]] = {}
    for d in departures:
        if not d.exot_s >= 0.0:
            raise InputError(f"expected taxi-out time {d.exot_s} s must be >= 0", field=d.key)
        by_runway.setdefault(d.runway, []).append(d)
    out: dict[str, Slot] = {}
    for runway, deps in by_runway.items():
        merged = blocks.get(runway, [])
        first = starts.get(runway, [])
        last = -float("inf")
        for d in sorted(deps, key=lambda d: (d.off_block_s + d.exot_s, d.key)):
            t = max(d.off_block_s + d.exot_s, last + separation_s)
            i = bisect.bisect_right(first, t) - 1  # the block starting at or before t
            if i >= 0 and t < merged[i][1]:
                t = merged[i][1]  # merged blocks: the next one starts after this one ends
            last = t
            out[d.key] = Slot(d.key, runway, t, max(t - d.exot_s, d.off_block_s))
    return out
