"""Pre-departure sequencing (A-CDM TSAT/TTOT): the plan's rules, checked on random days."""

import doctest

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.traffic import sequence
from etaxi_cosim.traffic.sequence import SequencedDeparture, departure_sequence

SEP_S, LOCK_S = 60.0, 90.0


def _random_day(seed: int, n: int = 300):
    rng = np.random.default_rng(seed)
    deps = [
        SequencedDeparture(
            f"D{i}",
            str(rng.choice(["18", "07C"])),
            float(rng.uniform(0.0, 3600.0 * 4)),
            float(rng.uniform(300.0, 1500.0)),
        )
        for i in range(n)
    ]
    landings = {"07C": [(float(t), 45.0) for t in np.sort(rng.uniform(0.0, 3600.0 * 4, 80))]}
    return deps, landings


def test_docstring_example_holds():
    assert doctest.testmod(sequence).failed == 0


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sequence_keeps_separation_landings_and_never_starts_early(seed):
    deps, landings = _random_day(seed)
    slots = departure_sequence(deps, landings, separation_s=SEP_S, approach_lock_s=LOCK_S)
    assert set(slots) == {d.key for d in deps}
    for d in deps:
        s = slots[d.key]
        assert s.tsat_s >= d.off_block_s  # never asked to start before it is ready
        assert s.ttot_s >= d.off_block_s + d.exot_s - 1e-9  # nor to take off before it can
        assert s.tsat_s == pytest.approx(max(s.ttot_s - d.exot_s, d.off_block_s))
    for runway in ("18", "07C"):
        t = np.sort([s.ttot_s for s in slots.values() if s.runway == runway])
        assert np.all(np.diff(t) >= SEP_S - 1e-9)  # one separation apart
        for touchdown, roll in landings.get(runway, []):
            inside = (t > touchdown - LOCK_S + 1e-9) & (t < touchdown + roll - 1e-9)
            assert not inside.any()  # no take-off in a landing's block


def test_sequence_is_first_come_first_served_and_holds_only_what_it_must():
    deps, landings = _random_day(3)
    slots = departure_sequence(deps, landings, separation_s=SEP_S, approach_lock_s=LOCK_S)
    for runway in ("18", "07C"):
        mine = sorted(
            (d for d in deps if d.runway == runway), key=lambda d: d.off_block_s + d.exot_s
        )
        ttot = [slots[d.key].ttot_s for d in mine]
        assert ttot == sorted(ttot)  # earliest take-off first
        # a departure is held only behind the one before it or a landing
        blocks = landings.get(runway, [])
        for prev, d in zip(mine, mine[1:], strict=False):
            t, ready = slots[d.key].ttot_s, d.off_block_s + d.exot_s
            if t > ready + 1e-6:
                behind = abs(t - (slots[prev.key].ttot_s + SEP_S)) < 1e-6
                after_landing = any(abs(t - (td + roll)) < 1e-6 for td, roll in blocks)
                assert behind or after_landing, d


def test_an_empty_runway_holds_nobody_and_bad_times_are_refused():
    deps = [SequencedDeparture(f"D{i}", "18", 600.0 * i, 500.0) for i in range(5)]
    slots = departure_sequence(deps, separation_s=SEP_S, approach_lock_s=LOCK_S)
    assert all(slots[d.key].tsat_s == d.off_block_s for d in deps)
    with pytest.raises(InputError, match="D9"):
        departure_sequence(
            [SequencedDeparture("D9", "18", 0.0, -1.0)], separation_s=SEP_S, approach_lock_s=0.0
        )
