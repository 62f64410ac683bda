"""The airport day in real SUMO (libsumo): small EDDF day, full EDDF day, busy EHAM period.

Each test runs SUMO in a subprocess: libsumo is one global instance per process, and a crash
of one run must not take the test session with it.
"""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from etaxi_cosim.params import FLEETS_DIR, REPO_ROOT, SUMO_NETS_DIR

pytestmark = pytest.mark.skipif(
    not (SUMO_NETS_DIR / "EDDF" / "EDDF.meta.json").is_file(), reason="EDDF network not built"
)

_RUN = textwrap.dedent(
    """
    import json, sys
    import numpy as np
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.generator import generate_day, runway_config
    from etaxi_cosim.traffic.runway import overlapping_uses, separation_violations
    from etaxi_cosim.traffic.simulation import SimulationOptions, simulate_day
    from etaxi_cosim.traffic.trace import read_trace

    icao, schedule, n, t0, t1, out, ets_share, seed, rules = sys.argv[1:10]
    meta = load_metadata(icao)
    if schedule != "-" and float(ets_share) > 0:
        # half of the day on ETS, drawn as a day run draws it (DayConfig.ets_share)
        from pathlib import Path
        from etaxi_cosim.day import DayConfig, assign_ets
        cfg = DayConfig(airport=icao, schedule=Path(schedule), out_dir=Path(out),
                        ets_share=float(ets_share), seed=int(seed))
        mv = assign_ets(read_schedule(schedule).sorted(), cfg)
    elif schedule != "-":
        mv = list(read_schedule(schedule).movements)
    else:
        rws = [d for r in meta.runways.values() for d in r.designators]
        mv = generate_day(icao, list(meta.stands), rws, seed=3, movements=int(n))
        mv = [m for m in mv if float(t0) <= m.time_s < float(t1)]
    saved = []
    def keep(tr):
        if len(saved) < 3:
            tr.to_parquet(f"{out}/{tr.key}.parquet"); saved.append(tr.key)
    opts = SimulationOptions(seed=int(seed), **json.loads(rules))
    r = simulate_day(meta, mv, opts, on_trace=keep)
    s = r.summary()
    ok_rel, ok_clear = [], []
    for tr in r.traces:
        for h in tr.holding_points:
            ok_rel.append(h.release_s >= h.arrival_s)
            ok_clear.append(h.clearance_s is not None and tr.start_s <= h.clearance_s <= h.release_s)
    def push_turn_deg(tr, d=15.0):
        # travel direction over the last 15 m pushed and the first 15 m taxied forward
        i = int(np.flatnonzero(tr.path_reverse)[-1])
        s_pb, s_f = tr.path_s_m[i], tr.path_s_m[i + 1]
        p = lambda s: np.array(tr.position_at(np.array([s])))[:, 0]
        a, b = p(s_pb) - p(s_pb - d), p(s_f + d) - p(s_f)
        c = a @ b / np.linalg.norm(a) / np.linalg.norm(b)
        return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))
    turns = {tr.key: push_turn_deg(tr) for tr in r.traces
             if tr.kind == "departure" and tr.path_reverse.any()}
    def u_turn(tr):
        # an edge followed by its twin in a forward leg (the push's own end, and a push
        # extended by one edge, excepted)
        pb = len(meta.stand(tr.stand).pushback_edges) if tr.kind == "departure" else 0
        pairs = list(zip(tr.edges, tr.edges[1:]))[pb + 1 :]
        return any(meta.edges[a].twin == b for a, b in pairs)
    back = [read_trace(f"{out}/{k}.parquet").key for k in saved]
    s.update(
        n_in=len(mv),
        n_dep_in=sum(m.kind == "departure" for m in mv),
        n_dep_out=sum(t.kind == "departure" for t in r.traces)
        + sum(f.key.endswith("-D") for f in r.failures),
        n_out=len(r.traces) + len(r.failures),
        overlaps=len(overlapping_uses(list(r.runway_uses))),
        separation_violations=len(
            separation_violations(list(r.runway_uses), opts.runway.departure_separation_s)
        ),
        takeoffs=sum(u.kind == "takeoff" for u in r.runway_uses),
        crossings=sum(u.kind == "crossing" for u in r.runway_uses),
        release_ok=all(ok_rel),
        clearance_ok=all(ok_clear),
        push_turns=turns,
        u_turns=[t.key for t in r.traces if u_turn(t)],
        taxi=[t.taxi_time_s for t in r.traces],
        holds=[h.delay_s for t in r.traces for h in t.holding_points],
        s_monotone=all(bool(np.all(np.diff(t.s_m) >= -1e-6)) for t in r.traces),
        v_max=max((float(t.v_mps.max()) for t in r.traces if len(t.v_mps)), default=0.0),
        reverse_first=all(bool(t.path_reverse[0]) for t in r.traces if t.kind == "departure"
                          and any(st.kind == "disconnect" for st in t.stops)),
        min_times_ok=all(bool(np.all(t.min_times()[1] >= 0)) for t in r.traces),
        reread=back == saved,
        keys=[t.key for t in r.traces],
        dep_spans=[[t.runway, t.start_s, t.end_s] for t in r.traces if t.kind == "departure"],
    )
    print("RESULT" + json.dumps(s))
    """
)


def _run(
    tmp_path,
    icao: str,
    schedule: str = "-",
    n: int = 0,
    t0: float = 0,
    t1: float = 1e9,
    ets_share: float = 0.0,
    seed: int = 1,
    rules: dict | None = None,
):
    args = (str(n), str(t0), str(t1), str(tmp_path), str(ets_share), str(seed))
    return _script_result(_RUN, icao, schedule, *args, json.dumps(rules or {}))


def _script_result(script: str, *args: str, timeout_s: float = 900) -> dict:
    """Run ``script`` in a fresh interpreter (its own libsumo) and return its RESULT line."""
    cmd = [sys.executable, "-c", script, *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
    line = next((x for x in proc.stdout.splitlines() if x.startswith("RESULT")), None)
    assert line is not None, proc.stderr[-3000:]
    return json.loads(line[len("RESULT") :])


def _report(name: str, s: dict) -> None:
    taxi = np.array(s["taxi"])
    holds = np.array(s["holds"]) if s["holds"] else np.zeros(1)
    q = np.percentile(taxi, [5, 25, 50, 75, 95]) if len(taxi) else []
    print(
        f"\n{name}: {s['completed']}/{s['movements']} completed, failed {len(s['failed'])}, "
        f"teleports {s['teleports']}, collisions {s['collisions']}, "
        f"proximity {s['proximity_conflicts']}, standstills {s['standstills']}, "
        f"wall {s['wall_time_s']:.1f} s"
    )
    print(f"  taxi time p5/p25/p50/p75/p95 [s]: {np.round(q, 0)}")
    print(
        f"  holding delays: n={len(s['holds'])}, mean {holds.mean():.1f} s, "
        f"max {holds.max():.1f} s; gate hold mean {s['gate_hold_mean_s']:.1f} s, "
        f"airborne hold mean {s['airborne_hold_mean_s']:.1f} s; crossings {s['crossings']}"
    )


def _assert_clean(s: dict) -> None:
    assert s["n_in"] == s["movements"] == s["n_out"]  # movements in = out (done or failed)
    assert s["n_dep_in"] == s["n_dep_out"]
    assert s["failed"] == []
    assert s["teleports"] == 0
    assert s["collisions"] == 0
    assert s["standstills"] == 0
    assert s["gate_overruns"] == 0  # nobody entered a gated segment before it was clear
    assert s["overlaps"] == 0  # no two aircraft used one runway at once (crossings together ok)
    # roll starts kept their separation (the next one lines up behind a departure rolling)
    assert (
        s["separation_violations"] == 0 and s["takeoffs"] == s["by_kind"]["departure"]["completed"]
    )
    assert s["release_ok"]  # no holding point released before it was reached
    assert s["clearance_ok"]  # clearance between the movement's start and the release
    assert s["s_monotone"] and s["min_times_ok"]
    # taxi speeds stay within the straight-taxiway limit (20 kt) except towing on stand links
    assert s["v_max"] <= 20 * 0.514444 + 1e-6


def test_small_eddf_day(tmp_path):
    s = _run(tmp_path, "EDDF", str(FLEETS_DIR / "schedules" / "EDDF-small.csv"))
    _report("EDDF small day", s)
    _assert_clean(s)
    assert s["reread"] and s["reverse_first"]
    # after the pushback the aircraft taxis off the way its nose points: the travel direction
    # reverses (> 90 deg; not ~180 where a stand link meets the taxiway square)
    n_dep = sum(1 for k in s["keys"] if k.endswith("-D"))
    assert len(s["push_turns"]) == n_dep > 20
    bad = {k: round(a) for k, a in s["push_turns"].items() if a <= 90.0}
    assert not bad, f"pushback then forward in the direction pushed: {bad}"
    assert s["holding_point_passes"] > 20 and max(s["holds"]) > 0  # the runways were busy
    # the path geometry built from SUMO's lane shapes agrees with SUMO's own positions
    assert s["path_deviation_max_m"] < 30.0  # front vs. path point at the same s; junction lanes
    # SUMO's own stepping is recorded beside the wall time (the rest is this layer's work)
    assert s["sumo_steps"] > 0 and 0.0 < s["sumo_step_time_s"] < s["wall_time_s"]


def test_small_day_has_no_close_encounters(tmp_path):
    # was a known failure while departures taxied on in the direction they were pushed
    # (a pushback ended on a node through traffic was passing); holds since the fix
    s = _run(tmp_path, "EDDF", str(FLEETS_DIR / "schedules" / "EDDF-small.csv"))
    assert s["proximity_conflicts"] == 0


def test_small_day_is_deterministic(tmp_path):
    a = _run(tmp_path, "EDDF", str(FLEETS_DIR / "schedules" / "EDDF-small.csv"))
    b = _run(tmp_path, "EDDF", str(FLEETS_DIR / "schedules" / "EDDF-small.csv"))
    assert a["taxi"] == b["taxi"] and a["holds"] == b["holds"] and a["keys"] == b["keys"]


def test_departure_metering_keeps_one_departure_per_runway_out(tmp_path):
    """Departure metering with a limit of one: a departure leaves its stand only after the
    one before it to the same runway has taken off, the waits show as gate holds and as
    metering waits, and the day stays clean."""
    small = str(FLEETS_DIR / "schedules" / "EDDF-small.csv")
    free = _run(tmp_path, "EDDF", small, rules={"departure_limit": 0})
    s = _run(tmp_path, "EDDF", small, rules={"departure_limit": 1})
    _assert_clean(s)
    assert free["metered_departures"] == 0 and free["metering_wait_total_s"] == 0.0
    assert s["metered_departures"] > 5 and s["metering_wait_total_s"] > 0.0
    by_rwy: dict[str, list[tuple[float, float]]] = {}
    for rwy, t0, t1 in s["dep_spans"]:
        by_rwy.setdefault(rwy, []).append((t0, t1))
    assert sum(len(v) for v in by_rwy.values()) == s["by_kind"]["departure"]["completed"] > 20
    for rwy, spans in by_rwy.items():
        spans.sort()
        overlap = [(a, b) for a, b in itertools.pairwise(spans) if b[0] < a[1]]
        assert not overlap, f"runway {rwy}: pushback before the one ahead took off: {overlap}"
    assert s["gate_hold_mean_s"] > free["gate_hold_mean_s"]


_GRIDLOCK = textwrap.dedent(
    """
    import json, sys
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.runway import RunwayParams
    from etaxi_cosim.traffic.simulation import SimulationOptions, simulate_day

    schedule, gridlock_s = sys.argv[1], float(sys.argv[2])
    mv = list(read_schedule(schedule).movements)
    last = max(m.time_s for m in mv)
    # one take-off per runway, then none: the departures behind it queue at the holds
    opts = SimulationOptions(seed=1, runway=RunwayParams(departure_separation_s=1e6),
                             departure_sequencing=False, gridlock_s=gridlock_s,
                             max_day_s=last + 6 * 3600.0)
    r = simulate_day(load_metadata("EDDF"), mv, opts)
    s = r.summary()
    s.update(n_in=len(mv), last_s=last, max_day_s=opts.max_day_s,
             # (the next departure lines up and waits on the runway for ever)
             takeoffs=sum(u.kind == "takeoff" and u.end_s < r.sim_end_s for u in r.runway_uses),
             arrivals_in=sum(m.kind == "arrival" for m in mv))
    print("RESULT" + json.dumps(s))
    """
)


def test_a_gridlocked_day_ends_when_nothing_has_moved_for_the_gridlock_time():
    """A runway that never lets a second departure go: once the arrivals are in, the
    departures stand in their queues at the holds (a wait the standstill watchdog accepts).
    The round ends ``gridlock_s`` after the last aircraft stopped, every unfinished movement
    failing with the gridlock named, instead of standing on until ``max_day_s``."""
    small = str(FLEETS_DIR / "schedules" / "EDDF-small.csv")
    s = _script_result(_GRIDLOCK, small, "900")
    assert s["completed"] + len(s["failed"]) == s["n_in"]  # movements in = out
    # (an arrival to a runway a departure lined up on, or to a stand a departure standing in
    # a queue has not left, fails too)
    assert s["by_kind"]["arrival"]["completed"] >= s["arrivals_in"] - 3
    assert s["by_kind"]["departure"]["completed"] == s["takeoffs"] > 0
    assert len(s["failed"]) > 10 and s["standstills"] == 0
    assert all(f["reason"].startswith("gridlock: ") for f in s["failed"])
    t = s["gridlock_at_s"]
    assert t is not None and s["sim_end_s"] == t and t < s["last_s"] + 3600.0
    # the same day with the check off stands until the day's end
    off = _script_result(_GRIDLOCK, small, "0")
    assert off["gridlock_at_s"] is None and off["sim_end_s"] > s["max_day_s"]
    assert [f["reason"] for f in off["failed"]] == [
        f"did not finish by {s['max_day_s']:.0f} s"
    ] * len(s["failed"])


@pytest.mark.slow
@pytest.mark.parametrize(
    ("reservation", "sequencing"),
    [("progressive", True), ("deferred", False), ("deferred", True)],
)
def test_full_eddf_day_with_half_the_aircraft_on_ets(tmp_path, reservation, sequencing):
    """The full synthetic day as a day run's first round drives it: half of the aircraft on
    ETS (drawn with seed 0), the other half conventional, with either reservation rule (the
    whole-route rule, no longer the default, with and without the pre-departure sequence).
    With the sequence, the whole-route rule stood still twice: a departure whose route runs
    out along N.17 and back waited for its gate on the way back at the way out, where a
    pushed aircraft's taxi leg was to be set down; a gate is now the use in its direction.

    Pushbacks that end on junction 326 used to leave a tail in it when the next aircraft came
    through (a collision per round); the tail passage and the clear-out rule keep the day
    clean. Reserving stretch by stretch ("progressive"), arrivals that waited for their next
    stretch right at a node where pushbacks end kept the pushed aircraft's taxi leg from being
    set down (17 standstills); they now wait a length back. (The same day without ETS is
    measured by ``benchmarks/bench_traffic.py``.)"""
    s = _run(
        tmp_path,
        "EDDF",
        str(FLEETS_DIR / "schedules" / "EDDF-synthetic-day.csv"),
        ets_share=0.5,
        seed=0,
        rules={"reservation": reservation, "departure_sequencing": sequencing},
    )
    _report(f"EDDF synthetic day, half ETS, {reservation} reservation, seq. {sequencing}", s)
    assert s["movements"] >= 1300
    _assert_clean(s)
    if reservation == "deferred":
        # departures were cleared out behind aircraft coming the other way (gated segments),
        # and none of them entered such a segment early (in _assert_clean)
        assert s["followed"] > 50
    else:
        # stretch by stretch, departures leave their stands within the hour on average (the
        # whole-route rule holds them about 1.6 h); fewer need to be cleared out behind opposite
        # traffic, but some are, none early
        assert s["gate_hold_mean_s"] < 3600.0
        assert s["followed"] > 20


def test_gclp_day_keeps_its_holds_and_breaks_its_runway_deadlocks(tmp_path):
    """A generated GCLP day (300 movements). Its routes hold at runway crossings on pushback
    legs and cross one runway on the way to the other's line-up. An advance clearance used to
    cancel the aircraft's next SUMO stop whatever it was: a hold on a pushback leg (no stop
    is set there) took the next hold's stop, and so on, until a clearance found none left (23
    departures failed; the others drove through holds they had no stop for). Cancelling the
    stop of that hold, the day then stood still for good: an aircraft crossing one runway
    waited for a junction held by a departure waiting at its hold to line up on that runway
    for the crossing aircraft to leave it (waiting for a runway counted as explained; 261
    movements "did not finish"). A runway wait now waits for the aircraft on the runway: the
    watchdog sees the cycle, reports it and fails one movement. Five such cycles were left
    (295 of 300): a departure crossing 03L/21R stopped on it for the reserved stretch beyond,
    held by a departure waiting to line up on 03L/21R. A crossing is now asked for only with
    every stretch the aircraft would stop for before it has vacated the runway granted: the
    whole day completes."""
    if not (SUMO_NETS_DIR / "GCLP" / "GCLP.meta.json").is_file():
        pytest.skip("GCLP network not built")
    s = _run(tmp_path, "GCLP", "-", n=300)
    _report("GCLP generated day, 300 movements", s)
    assert s["n_in"] == s["movements"] == s["n_out"] == 300
    assert s["completed"] == s["movements"], s["failed"]
    assert s["standstills"] == 0
    assert s["overlaps"] == 0 and s["separation_violations"] == 0
    assert s["release_ok"] and s["clearance_ok"]
    assert s["crossings"] > 50 and s["holding_point_passes"] > 300
    assert s["teleports"] == 0 and s["collisions"] == 0
    assert s["u_turns"] == []


def test_eham_day_routes_make_no_u_turns(tmp_path):
    """A generated EHAM day (300 movements). Its S stands' pushbacks end in stubs beyond a
    junction, and the router turned arrivals round in such stubs (connections that exist for
    the pushback's cusp): 105 of 150 arrivals made a U-turn no forward-taxiing aircraft can
    make, and the profile and twin of 72 failed on it. Routes now avoid dead ends and drop
    any route that turns back onto the segment it came by; an arrival turns into its stand
    where the stand's taxi-in edges are first reached without one."""
    if not (SUMO_NETS_DIR / "EHAM" / "EHAM.meta.json").is_file():
        pytest.skip("EHAM network not built")
    s = _run(tmp_path, "EHAM", "-", n=300)
    _report("EHAM generated day, 300 movements", s)
    assert s["u_turns"] == []
    _assert_clean(s)  # every movement completes


@pytest.mark.slow
@pytest.mark.parametrize("reservation", ["deferred", "progressive"])
def test_busy_eham_period_crosses_runways(tmp_path, reservation):
    """The first morning bank of a generated EHAM day (06:00-08:00). Reserved stretch by
    stretch, it had 8 standstills: aircraft waiting for their next stretch with their tails
    in a junction crossing traffic needed, or holding a junction they stood short of."""
    if not (SUMO_NETS_DIR / "EHAM" / "EHAM.meta.json").is_file():
        pytest.skip("EHAM network not built")
    rules = {"reservation": reservation}
    s = _run(tmp_path, "EHAM", "-", n=1300, t0=6 * 3600, t1=8 * 3600, rules=rules)
    _report(f"EHAM 06-08, {reservation} reservation", s)
    assert s["movements"] > 100
    assert s["crossings"] > 0  # EHAM's routes cross active runways
    assert s["overlaps"] == 0 and s["release_ok"]  # crossings only on a free runway
    _assert_clean(s)


def test_egll_day_lines_up_on_short_runway_edges(tmp_path):
    """A generated EGLL day (300 movements). Some of its line-up holds lead onto runway edges
    of a few metres (4 m at 27R): a departure told there to stop for its roll ran off its
    route's end within the step and failed as having left the network. It now stands lined
    up at the route's end until it may roll; the roll keeps its separation."""
    if not (SUMO_NETS_DIR / "EGLL" / "EGLL.meta.json").is_file():
        pytest.skip("EGLL network not built")
    s = _run(tmp_path, "EGLL", "-", n=300)
    _report("EGLL generated day, 300 movements", s)
    _assert_clean(s)


_WATCH = textwrap.dedent(
    """
    import json, sys
    import etaxi_cosim.traffic.simulation as sim
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.reservation import wait_explained
    from etaxi_cosim.traffic.schedule import read_schedule

    reports = []
    fail = sim._Day.fail
    def watched_fail(self, move, reason):
        # at each standstill report: the aircraft ahead within 1 km, and whether it waits
        # for something the watchdog understands
        if reason.startswith("standstill"):
            lead = self.sumo.leader(move.leg.veh, 1000.0)
            reports.append([move.key, lead and lead[0], lead and lead[1],
                            lead is not None and wait_explained(lead[0], self._waits_for)])
        return fail(self, move, reason)
    sim._Day.fail = watched_fail
    mv = list(read_schedule(sys.argv[1]).movements)
    r = sim.simulate_day(load_metadata("EHAM"), mv, sim.SimulationOptions(seed=1))
    print("RESULT" + json.dumps(dict(completed=r.completed, movements=r.movements,
                                     reports=reports)))
    """
)


@pytest.mark.slow
def test_full_eham_day_reports_no_wait_behind_a_queue_as_a_standstill(tmp_path):
    """A generated full EHAM day (1,300 movements, the schedule generator's seed 1). SUMO lets
    no vehicle stop inside a junction; where the lanes between junctions are shorter than
    the aircraft (chains of 16-25 m edges against 38 m), an aircraft stays short of the
    first junction behind a queue standing some hundred metres ahead. With the leader looked
    for within 300 m, LH482-D, 331 m behind a queue waiting for runway 24, was reported as an
    unexplained standstill and failed. No standstill is now reported whose leader within 1 km
    waits for something understood (a hold, a runway, a reservation)."""
    if not (SUMO_NETS_DIR / "EHAM" / "EHAM.meta.json").is_file():
        pytest.skip("EHAM network not built")
    schedule = tmp_path / "eham.csv"
    gen = [sys.executable, "-m", "etaxi_cosim.cli", "schedule", "generate", "--airport"]
    gen += ["EHAM", "--seed", "1", "--movements", "1300", "--out", str(schedule)]
    subprocess.run(gen, check=True, capture_output=True, timeout=300)
    s = _script_result(_WATCH, str(schedule), timeout_s=900)
    assert s["movements"] == 1300
    explained = [r for r in s["reports"] if r[3]]
    assert explained == [], f"reported though the aircraft ahead waits explainedly: {explained}"
    assert s["completed"] >= 0.99 * s["movements"]


_IMPOSE = textwrap.dedent(
    """
    import json, sys
    import numpy as np
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.simulation import ImposedMotion, SimulationOptions, simulate_day

    meta = load_metadata("EDDF")
    mv = list(read_schedule(sys.argv[1]).movements)
    base = {t.key: t for t in simulate_day(meta, mv, SimulationOptions(seed=1)).traces}
    key = next(k for k, t in base.items() if t.kind == "departure" and t.length_m > 2000)
    tr = base[key]
    slow = ImposedMotion(np.array([0.0, tr.length_m]), np.array([4.0, 4.0]))
    fed = ImposedMotion.from_time_trace(tr.t_s, tr.s_m)
    r1 = {t.key: t for t in simulate_day(meta, mv, SimulationOptions(seed=1), imposed={key: slow}).traces}
    r2 = {t.key: t for t in simulate_day(meta, mv, SimulationOptions(seed=1), imposed={key: fed}).traces}
    print("RESULT" + json.dumps(dict(
        base_time=tr.taxi_time_s, slow_time=r1[key].taxi_time_s,
        slow_vmax=float(r1[key].v_mps.max()), fed_time=r2[key].taxi_time_s,
        same_len=abs(r1[key].length_m - tr.length_m) < 1e-6, n=len(r1))))
    """
)


def test_imposed_motion_hook_slows_one_movement():
    s = _script_result(_IMPOSE, str(FLEETS_DIR / "schedules" / "EDDF-small.csv"), timeout_s=600)
    assert s["same_len"]  # same path, only the speed changed
    assert s["slow_vmax"] <= 4.0 + 0.05  # SUMO follows the imposed speed where traffic allows
    assert s["slow_time"] > s["base_time"] + 60.0
    # feeding the movement's own s(t) back in reproduces its taxi time closely (within 10 %:
    # the profile is a speed-vs-path law; traffic met in the re-run may shift the holds)
    assert abs(s["fed_time"] - s["base_time"]) <= 0.1 * s["base_time"]


def test_traffic_cli_writes_outputs(tmp_path):
    out = tmp_path / "day"
    sched = tmp_path / "s.csv"
    rows = (FLEETS_DIR / "schedules" / "EDDF-small.csv").read_text().splitlines()
    sched.write_text("\n".join([*rows[:16], "BAD1,A320,,departure,07:40,NOPE,18,500,1000"]) + "\n")
    proc = subprocess.run(
        [sys.executable, "-m", "etaxi_cosim.cli", "traffic", "--schedule", str(sched)]
        + ["--out", str(out), "--quiet", "--no-follow", "--claim-after", "60"]
        + ["--reservation", "deferred"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    for key in ("movements", "completed", "failed", "teleports", "collisions"):
        assert key in s
    for key in ("taxi_time_median_s", "taxi_time_p95_s", "hold_delay_mean_s", "wall_time_s"):
        assert key in s
    assert s["movements"] == 15 and len(s["skipped_rows"]) == 1 and "NOPE" in s["skipped_rows"][0]
    assert len(list((out / "movements").glob("*.parquet"))) == s["completed"]
    assert (out / "fcd.xml.gz").stat().st_size > 1000
    assert (out / "traffic_map.png").read_bytes()[:4] == b"\x89PNG"
    # the traffic rules asked for are the ones the day ran with
    assert s["options"]["follow"] is False and s["options"]["claim_after_s"] == 60.0
    assert s["options"]["reservation"] == "deferred" and s["followed"] == 0


_FEEDBACK = textwrap.dedent(
    """
    import json, sys
    import numpy as np
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.simulation import ImposedMotion, SimulationOptions, simulate_day

    meta = load_metadata("EDDF")
    mv = list(read_schedule(sys.argv[1]).movements)
    opt = SimulationOptions(seed=1)
    base = {t.key: t for t in simulate_day(meta, mv, opt).traces}
    own = {k: ImposedMotion.from_time_trace(t.t_s, t.s_m, t.start_s)
           for k, t in base.items() if t.ets}
    fed = {t.key: t for t in simulate_day(meta, mv, opt, imposed=own).traces}
    err = []
    for k, im in own.items():
        for h in fed[k].holding_points:
            t_imposed = float(im.t_s[np.searchsorted(im.s_m, h.s_m)])
            err.append(h.release_s - fed[k].start_s - t_imposed)
    # the first departure, its imposed motion delayed by 60 s (standing at the start)
    key = min((t for t in base.values() if t.kind == "departure" and t.ets),
              key=lambda t: t.start_s).key
    im = own[key]
    late = ImposedMotion.from_time_trace(np.r_[0.0, im.t_s + 60.0], np.r_[0.0, im.s_m], 0.0)
    rl = {t.key: t for t in simulate_day(meta, mv, opt, imposed={**own, key: late}).traces}
    hb = [h for h in fed[key].holding_points if h.purpose == "line_up"][0]
    hl = [h for h in rl[key].holding_points if h.purpose == "line_up"][0]
    print("RESULT" + json.dumps(dict(
        n_fed=len(own), n_holds=len(err), err=err, key=key,
        start_moved=rl[key].start_s - fed[key].start_s,
        release_moved=hl.release_s - hb.release_s,
        clearance_moved=hl.clearance_s - hb.clearance_s)))
    """
)


def test_feedback_reproduces_own_motion_and_clearance_ignores_own_delay():
    """The day loop's fixed point: an ETS movement fed its own s(t) passes its holds when
    the imposed motion says; the minimum passing time (clearance) does not follow the
    aircraft's own lateness."""
    s = _script_result(
        _FEEDBACK, str(REPO_ROOT / "tests" / "data" / "day_small.csv"), timeout_s=600
    )
    assert s["n_fed"] >= 2 and s["n_holds"] >= 2
    # within 2 s: one SUMO step of insertion plus one of speed lag
    assert max(abs(e) for e in s["err"]) <= 2.0, s["err"]
    assert abs(s["start_moved"]) < 1e-6
    assert s["release_moved"] >= 50.0  # the aircraft really got there ~60 s later ...
    assert s["clearance_moved"] < 10.0  # ... but its clearance did not move with it


_PLANNED = textwrap.dedent(
    """
    import json, sys
    import numpy as np
    from etaxi_cosim.traffic.metadata import load_metadata
    from etaxi_cosim.traffic.schedule import read_schedule
    from etaxi_cosim.traffic.simulation import ImposedMotion, SimulationOptions, simulate_day

    meta = load_metadata("EDDF")
    mv = list(read_schedule(sys.argv[1]).movements)
    opt = SimulationOptions(seed=1)
    r0 = simulate_day(meta, mv, opt)
    base = {t.key: t for t in r0.traces}
    plan = {k: t.start_s for k, t in base.items() if t.kind == "departure"}
    same = {t.key: t for t in simulate_day(meta, mv, opt, not_before=plan).traces}
    key = min((t for t in base.values() if t.kind == "departure"), key=lambda t: t.start_s).key
    later = {**plan, key: plan[key] + 300.0}
    r = simulate_day(meta, mv, opt, not_before=later)
    late = {t.key: t for t in r.traces}
    def holds(tr):
        return [(h.name, h.clearance_s, h.release_s) for h in tr.holding_points]
    # a long taxi-out imposed at 4 m/s, held 120 s past its plan: with the planned start it
    # catches up (reaches its first hold when planned), without it it is 120 s late there
    k2 = max((t for t in base.values() if t.kind == "departure" and t.holding_points),
             key=lambda t: t.holding_points[0].s_m).key
    s_h = base[k2].holding_points[0].s_m
    t4 = np.linspace(0.0, base[k2].length_m / 4.0, 200)
    held = {**plan, k2: plan[k2] + 120.0}
    first = {}
    for name, start in (("planned", plan[k2]), ("own", None)):
        im = ImposedMotion.from_time_trace(t4, 4.0 * t4, 0.0, planned_start_s=start)
        tr = {t.key: t for t in simulate_day(meta, mv, opt, imposed={k2: im},
                                              not_before=held).traces}[k2]
        first[name] = tr.holding_points[0].arrival_s - (plan[k2] + s_h / 4.0)
    # the same with departure metering that holds departures back (a limit of 2 per runway)
    opt2 = SimulationOptions(seed=1, departure_limit=2)
    r2 = simulate_day(meta, mv, opt2)
    base2 = {t.key: t for t in r2.traces}
    plan2 = {k: t.start_s for k, t in base2.items() if t.kind == "departure"}
    same2 = {t.key: t for t in simulate_day(meta, mv, opt2, not_before=plan2).traces}
    # ... and given also the times the departures requested their starts (left the stand's
    # queue, took their metering place); then with one plan 300 s later, no departure
    # requests before its time
    req2 = {k: t.requested_s for k, t in base2.items() if t.kind == "departure"}
    same3 = {t.key: t for t in simulate_day(meta, mv, opt2, not_before=plan2,
                                            request_from=req2).traces}
    early = min(plan2, key=plan2.get)
    r4 = simulate_day(meta, mv, opt2, not_before={**plan2, early: plan2[early] + 300.0},
                      request_from=req2)
    late4 = {t.key: t for t in r4.traces}
    print("RESULT" + json.dumps(dict(
        n_metered=r2.summary()["metered_departures"],
        metered_same=set(same2) == set(base2)
        and all(same2[k].start_s == base2[k].start_s for k in base2)
        and all(holds(same2[k]) == holds(base2[k]) for k in base2),
        requested_same=set(same3) == set(base2)
        and all(same3[k].start_s == base2[k].start_s for k in base2)
        and all(same3[k].requested_s == base2[k].requested_s for k in base2)
        and all(holds(same3[k]) == holds(base2[k]) for k in base2),
        requests_ordered=all(
            t.scheduled_s <= t.requested_s <= t.start_s for t in base2.values()
            if t.kind == "departure"
        ) and all(t.requested_s is None for t in base2.values() if t.kind == "arrival"),
        requests_kept=len(late4) == len(base2)
        and all(late4[k].requested_s >= req2[k] for k in req2),
        first_moved=late4[early].start_s - base2[early].start_s,
        n_sequenced=len(r0.sequence_wait_s),
        tsat_kept=all(base[k].requested_s >= base[k].scheduled_s + w - 1e-6
                      for k, w in r0.sequence_wait_s.items()),
        hold_s=s_h, first_late=first,
        n=len(mv), n_dep=len(plan), n_same=len(same), n_late=len(late),
        same_starts=all(same[k].start_s == base[k].start_s for k in base),
        same_holds=all(holds(same[k]) == holds(base[k]) for k in base),
        floors_kept=all(late[k].start_s >= later[k] for k in later),
        key_start=late[key].start_s, key_floor=later[key], key_sched=late[key].scheduled_s,
        key_hold=r.gate_hold_s.get(key),
        key_stop=[[s.start_s, s.end_s] for s in late[key].stops if s.kind == "gate_hold"])))
    """
)


def test_planned_off_block_times():
    """Earliest off-block times (the feedback rounds' planned starts): a day run with its own
    starts as the plan is the same day, with departure metering holding departures back or
    not (under the stretch-by-stretch rule it was not while a planned departure entered the
    sequence only at its planned start: 4 movements started 29-44 s later), also given the
    times its departures requested their starts, which a planned departure then does not
    request before, nor before its target start-up approval time (the pre-departure
    sequence); a departure planned later starts no earlier than planned, and its gate hold
    counts from its scheduled time. An imposed motion with a planned start is followed at the planned times
    of day by an aircraft held longer."""
    s = _script_result(_PLANNED, str(FLEETS_DIR / "schedules" / "EDDF-small.csv"), timeout_s=600)
    assert s["n"] == s["n_same"] == s["n_late"] and s["n_dep"] > 20
    assert s["same_starts"] and s["same_holds"]  # its own plan is a fixed point
    assert s["n_metered"] > 5 and s["metered_same"]  # also where metering holds departures
    assert s["requested_same"] and s["requests_ordered"]  # also given its request times
    assert s["requests_kept"] and s["first_moved"] >= 300.0
    # the pre-departure sequence (on by default) holds some at their stands, to their TSAT
    assert s["n_sequenced"] >= 5 and s["tsat_kept"]
    assert s["floors_kept"]
    assert s["key_start"] >= s["key_floor"] >= s["key_sched"] + 300.0
    assert s["key_hold"] == pytest.approx(s["key_start"] - s["key_sched"])
    assert s["key_stop"] == [[s["key_sched"], s["key_start"]]]
    assert s["hold_s"] > 1000.0  # room to catch up 120 s at 4 m/s against up to 20 kt
    assert abs(s["first_late"]["planned"]) <= 10.0, s["first_late"]
    assert s["first_late"]["own"] >= 110.0, s["first_late"]
