"""Pure parts of the day co-simulation: ETS assignment, feedback residual, configuration."""

import math

import pytest

from etaxi_cosim.day import (
    DayConfig,
    assign_ets,
    feedback_changes_s,
    feedback_moved,
    feedback_residual_s,
    release_times,
    taxi_mass_kg,
)
from etaxi_cosim.errors import InputError
from etaxi_cosim.traffic.schedule import Movement


def _movements(n=40):
    return [
        Movement(
            flight_id=f"XY{i:03d}",
            aircraft_type="A320",
            ets=None,
            kind="departure" if i % 2 else "arrival",
            time_s=3600.0 + 60 * i,
            stand="A16",
            runway="18",
            flight_length_nm=500.0,
            payload_kg=12000.0,
        )
        for i in range(n)
    ]


def _cfg(tmp_path, **kw):
    return DayConfig(airport="EDDF", schedule=tmp_path / "s.csv", out_dir=tmp_path, **kw)


def test_ets_share_is_seeded_and_exact(tmp_path):
    mv = _movements()
    a = assign_ets(mv, _cfg(tmp_path, ets_share=0.25, seed=3))
    b = assign_ets(mv, _cfg(tmp_path, ets_share=0.25, seed=3))
    c = assign_ets(mv, _cfg(tmp_path, ets_share=0.25, seed=4))
    assert [m.ets for m in a] == [m.ets for m in b]  # deterministic
    assert sum(m.ets == "ETS-1.0" for m in a) == 10  # exactly round(0.25 * 40)
    assert [m.ets for m in a] != [m.ets for m in c]  # the seed matters


def test_airline_fleet_fills_empty_rows_only(tmp_path):
    mv = _movements(4)
    mv[0] = Movement(**{**mv[0].__dict__, "ets": "ETS-1.5"})
    out = assign_ets(mv, _cfg(tmp_path, fleet="HubAir"))
    assert out[0].ets == "ETS-1.5"  # a row's own variant wins
    assert all(m.ets == "ETS-1.0" for m in out[1:])  # HubAir: A320 -> ETS-1.0


def test_feedback_residual():
    assert feedback_residual_s({"a": 10.0, "b": 20.0}, {"a": 11.5, "b": 19.0}) == 1.5
    assert feedback_residual_s({}, {}) == 0.0
    assert math.isinf(feedback_residual_s({"a": 1.0}, {"b": 1.0}))  # holds changed
    assert sorted(feedback_changes_s({"a": 1.0, "b": 5.0}, {"a": 4.0, "c": 0.0})) == [3.0]
    # moved by the tolerance or more: two holds of one movement, not the one within it, nor
    # holds only one round has
    prev = {"LH1-D|A|0": 10.0, "LH1-D|B|1": 50.0, "LH2-A|C|0": 30.0, "LH3-D|A|0": 5.0}
    cur = {"LH1-D|A|0": 12.0, "LH1-D|B|1": 40.0, "LH2-A|C|0": 31.9, "LH4-D|A|0": 99.0}
    assert feedback_moved(prev, cur, 2.0) == (2, 1)
    assert feedback_moved(prev, cur, 1.0) == (3, 2)
    assert feedback_moved(prev, prev, 0.0) == (4, 3)  # 4 holds of 3 movements


def test_release_times_relative_to_the_movements_start():
    from types import SimpleNamespace as NS

    def trace(start, releases):
        holds = [NS(name=f"h{k}", clearance_s=r, release_s=r + 1) for k, r in enumerate(releases)]
        return NS(start_s=start, holding_points=holds)

    a = {"X": trace(100.0, [400.0, 700.0])}
    b = {"X": trace(1100.0, [1400.0, 1700.0])}  # a gate hold 1,000 s longer, same taxi
    assert feedback_residual_s(release_times(a), release_times(b)) == 1000.0
    rel_a, rel_b = release_times(a, relative=True), release_times(b, relative=True)
    assert rel_a == rel_b == {"X|h0|0": 300.0, "X|h1|1": 600.0}


def test_taxi_mass_between_oew_and_mtow_and_departures_heavier():
    dep, arr = _movements(2)[1], _movements(2)[0]
    m_dep, m_arr = taxi_mass_kg(dep), taxi_mass_kg(arr)
    assert 41100 + 12000 < m_arr < m_dep <= 73500
    # a longer flight carries more fuel
    longer = Movement(**{**dep.__dict__, "flight_length_nm": 1500.0})
    assert taxi_mass_kg(longer) > m_dep


def test_bad_config_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="ets_share"):
        _cfg(tmp_path, ets_share=1.5)
    with pytest.raises(InputError, match="workers"):
        _cfg(tmp_path, workers=0)
    with pytest.raises(InputError, match="traffic_rules"):
        _cfg(tmp_path, traffic_rules={"follow": False, "max_speed": 9.0})
    # a bad rule value is refused with the config, not in a traffic round
    with pytest.raises(InputError, match="departure_limit"):
        _cfg(tmp_path, traffic_rules={"departure_limit": -1})


def test_traffic_rules_reach_the_traffic_round(tmp_path):
    """A day's taxiway rules are the rules its SUMO rounds run with: on the first 15 movements
    of the small EDDF day, reserving whole routes, aircraft are cleared out behind opposite
    traffic by default, and none with ``follow`` off (stretch by stretch, the default rule,
    none needs to be); with a departure limit of 1 departures wait for metering, with the
    default limit none does."""
    from etaxi_cosim.day import run_traffic_round
    from etaxi_cosim.params import FLEETS_DIR
    from etaxi_cosim.traffic.schedule import read_schedule

    movements = sorted(
        read_schedule(FLEETS_DIR / "schedules" / "EDDF-small.csv").movements,
        key=lambda m: m.time_s,
    )[:15]
    followed, metered = {}, {}
    whole = {"reservation": "deferred"}
    cases = (
        ("default", {}),
        ("whole-routes", whole),
        ("whole-routes-no-follow", {**whole, "follow": False}),
        ("limit-1", {"departure_limit": 1}),
    )
    for name, rules in cases:
        s = run_traffic_round("EDDF", movements, 1, {}, tmp_path / name, rules=rules)
        assert s["completed"] == 15, s["failed"]
        followed[name], metered[name] = s["followed"], s["metered_departures"]
    assert followed["whole-routes"] > 0 and followed["whole-routes-no-follow"] == 0, followed
    assert metered["limit-1"] > 0 and metered["default"] == 0, metered


def test_clear_failures_keeps_the_named_stages(tmp_path):
    from etaxi_cosim.runstore import RunStore

    store = RunStore(tmp_path / "run")
    store.record_failure("schedule", "line 8", "unknown aircraft type 'A999'")
    store.record_failure("traffic", "AB12-D", "did not finish")
    store.record_failure("profile", "CD34-A", "curve too tight")
    store.clear_failures(keep_stages=("schedule",))
    assert [f["stage"] for f in store.failures()] == ["schedule"]
    store.record_failure("traffic", "AB12-D", "standstill")
    assert {f["stage"] for f in store.failures()} == {"schedule", "traffic"}
    store.clear_failures()
    assert store.failures() == []


def test_ets_result_is_kept_only_within_the_feedback_tolerance():
    from etaxi_cosim.day import _within_tolerance

    base = {
        "key": "LH1-D",
        "type": "A320",
        "ets": "ETS-1.0",
        "geometry": "g1",
        "min_times": [[120.0, 300.0], [900.0, 610.0]],
    }
    moved = dict(base, min_times=[[120.0, 301.5], [900.0, 608.1]])
    assert _within_tolerance(base, moved, 2.0)
    assert not _within_tolerance(base, moved, 1.0)  # 1.9 s > 1 s
    assert not _within_tolerance(None, moved, 2.0)  # nothing computed before
    assert not _within_tolerance(base, dict(base, geometry="g2"), 2.0)  # another path
    assert not _within_tolerance(base, dict(base, ets="ETS-1.2"), 2.0)
    assert not _within_tolerance(base, dict(base, min_times=[[120.0, 300.0]]), 2.0)
    # a holding point at another position is another problem, whatever the times
    assert not _within_tolerance(base, dict(base, min_times=[[125.0, 300.0], [900.0, 610.0]]), 2.0)


def test_a_pushback_connector_in_the_push_direction_is_pushed():
    """SUMO's pushback lane may end short of the taxiway node (a zero-length connector that
    goes on in the push's direction): the connector joins the push, so the cusp is at the
    taxiway; a proper cusp (the aircraft drives off the way it came) is left alone."""
    from types import SimpleNamespace as NS

    from etaxi_cosim.day import pushback_flags

    # pushed 30 m south, 7 m gap further south, then driven west
    gap = NS(
        path_x_m=[0.0, 0.0, 0.3, -90.0],
        path_y_m=[30.0, 0.0, -7.0, -40.0],
        path_s_m=[0.0, 30.0, 30.0, 126.0],
        path_reverse=[True, True, False, False],
    )
    assert pushback_flags(gap).tolist() == [True, True, True, False]
    # pushed 30 m south, then driven east and north-east: the travel direction turns > 90 deg
    cusp = NS(
        path_x_m=[0.0, 0.0, 10.0, 100.0],
        path_y_m=[30.0, 0.0, 5.0, 60.0],
        path_s_m=[0.0, 30.0, 30.0, 135.0],
        path_reverse=[True, True, False, False],
    )
    assert pushback_flags(cusp).tolist() == [True, True, False, False]
    # a long first forward segment in the push direction is a route, not a connector
    long = NS(
        path_x_m=[0.0, 0.0, 0.0, -90.0],
        path_y_m=[30.0, 0.0, -60.0, -90.0],
        path_s_m=[0.0, 30.0, 30.0, 125.0],
        path_reverse=[True, True, False, False],
    )
    assert pushback_flags(long).tolist() == [True, True, False, False]
    # a short forward segment in the push direction that SUMO drives (its route position
    # advances) is a lane of the route, not a connector
    lane = NS(
        path_x_m=gap.path_x_m,
        path_y_m=gap.path_y_m,
        path_s_m=[0.0, 30.0, 37.0, 133.0],
        path_reverse=gap.path_reverse,
    )
    assert pushback_flags(lane).tolist() == [True, True, False, False]


def test_a_connector_is_pushed_only_while_it_goes_the_push_way():
    """The connector rule compares each connector segment with the push's own direction of
    travel (EDDF stand V268: two short segments turning 76 deg each were both taken as pushed,
    a 152 deg reversal within the push)."""
    from types import SimpleNamespace as NS

    from etaxi_cosim.day import pushback_flags

    # pushed 40 m south and 2.6 m east, a 5.4 m connector south (SUMO's position does not
    # advance), then a 6.4 m junction lane west-south-west and on west: the junction lane goes
    # on within 90 deg of the connector but not of the push; it is driven
    tr = NS(
        path_x_m=[0.0, 0.0, 2.6, 3.4, -2.5, -80.0],
        path_y_m=[40.0, 0.0, -0.3, -5.6, -8.0, -8.0],
        path_s_m=[0.0, 40.0, 42.6, 42.6, 49.0, 126.5],
        path_reverse=[True, True, True, False, False, False],
    )
    assert pushback_flags(tr).tolist() == [True, True, True, True, False, False]


def test_a_push_that_ends_the_way_the_aircraft_taxis_on_ends_at_its_corner():
    """A pushback route that turns back at a corner and runs on the way the aircraft then
    taxis (EDDF stand C2) would need a body reversal at its end: the push ends at the corner,
    and the rest is driven forward. Without such a corner the flags stay."""
    from types import SimpleNamespace as NS

    from etaxi_cosim.day import pushback_flags

    # pushed 33 m west, then 70 m south-east (a 130 deg corner), then driven on south-east
    pull = NS(
        path_x_m=[0.0, -33.0, 12.0, 120.0],
        path_y_m=[0.0, 0.0, -53.6, -182.0],
        path_s_m=[0.0, 33.0, 103.0, 271.0],
        path_reverse=[True, True, True, False],
    )
    assert pushback_flags(pull).tolist() == [True, True, False, False]
    # the same route without the corner (pushed 70 m south-east, driven on south-east): nothing
    # to end the push at
    straight = NS(
        path_x_m=[0.0, 45.0, 153.0],
        path_y_m=[0.0, -53.6, -182.0],
        path_s_m=[0.0, 70.0, 238.0],
        path_reverse=[True, True, False],
    )
    assert pushback_flags(straight).tolist() == [True, True, False]
    # a corner of the push whose end is a proper cusp (driven off north-west) is kept
    cusp = NS(
        path_x_m=[0.0, -33.0, 12.0, -100.0],
        path_y_m=[0.0, 0.0, -53.6, 80.0],
        path_s_m=[0.0, 33.0, 103.0, 277.0],
        path_reverse=[True, True, True, False],
    )
    assert pushback_flags(cusp).tolist() == [True, True, True, False]


def test_round_traces_are_those_read_during_the_round_or_read_again(tmp_path):
    import dataclasses

    import numpy as np

    from etaxi_cosim.day import _arriving_traces, _round_traces
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.trace import read_trace, read_traces

    base = read_trace(REPO_ROOT / "tests" / "data" / "trace_eddf_DE103-A.parquet")
    for key in ("X1-A", "X1-A-2", "X10-D"):
        dataclasses.replace(base, key=key).to_parquet(tmp_path / f"{key}.parquet")
    arrived: dict = {}
    got = list(_arriving_traces(tmp_path, None, arrived))
    assert sorted(t.key for t in got) == ["X1-A", "X1-A-2", "X10-D"]
    ref = read_traces(tmp_path)
    out = _round_traces(tmp_path, arrived)
    assert list(out) == list(ref)  # same keys in the same order
    assert all(out[k] is arrived[f"{k}.parquet"] for k in out)
    np.testing.assert_array_equal(out["X10-D"].t_s, ref["X10-D"].t_s)
    # a trace not seen during the round: everything is read again
    dataclasses.replace(base, key="X2-A").to_parquet(tmp_path / "X2-A.parquet")
    again = _round_traces(tmp_path, arrived)
    assert list(again) == list(read_traces(tmp_path)) and "X2-A" in again


def test_own_driving_results_stand_only_for_movements_without_minimum_times():
    """With ``feedback_motion="own"`` a feedback round's ETS task plans without minimum
    passing times, and its digest says so: it is kept in the next feedback round whatever the
    release times did, but in the final round (holds and waits) only where the movement has
    no minimum time at all (it is the default; ``"planned"`` plans with the holds)."""
    import dataclasses

    from etaxi_cosim.day import _trace_digest, _within_tolerance, task_min_times
    from etaxi_cosim.params import REPO_ROOT
    from etaxi_cosim.traffic.trace import read_trace

    tr = dataclasses.replace(
        read_trace(REPO_ROOT / "tests" / "data" / "trace_eddf_TK102-D.parquet"), ets="ETS-1.0"
    )
    cfg = DayConfig(airport="EDDF", schedule=REPO_ROOT, out_dir=REPO_ROOT)
    assert cfg.feedback_motion == "own"
    holds = cfg.movement_settings()
    own = {**holds, "own_driving": True}
    assert task_min_times(tr, own, True)[0].size == 0
    assert task_min_times(tr, holds, False)[0].size == tr.min_times()[0].size > 0
    d_own, d_final = _trace_digest(tr, own), _trace_digest(tr, cfg.final_settings())
    assert d_own["min_times"] == [] and d_final["min_times"]
    assert _within_tolerance(d_own, _trace_digest(tr, own), 2.0)
    assert not _within_tolerance(d_own, d_final, 2.0)
    with pytest.raises(InputError, match="feedback_motion"):
        dataclasses.replace(cfg, feedback_motion="fastest")
