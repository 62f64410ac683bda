"""The airport-day co-simulation end to end: real SUMO, real solver, real onboard simulation.

One small EDDF day (``tests/data/day_small.csv``: six movements around runway 18 and 25L/25C in
a few minutes, three of them with an ETS, and one row with an unknown aircraft type) is run once
per session with two feedback rounds; the tests read its output folder. A second run on the same
folder must reuse every movement (resume).
"""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest

from etaxi_cosim.day import DayConfig, run_day
from etaxi_cosim.params import REPO_ROOT

pytestmark = pytest.mark.slow

SCHEDULE = REPO_ROOT / "tests" / "data" / "day_small.csv"


@pytest.fixture(scope="module")
def day(tmp_path_factory):
    out = tmp_path_factory.mktemp("day")
    cfg = DayConfig(
        airport="EDDF", schedule=SCHEDULE, out_dir=out, workers=2, feedback_rounds=4, seed=1
    )
    summary = run_day(cfg, progress=False)
    return cfg, summary, out


def test_broken_row_is_reported_and_skipped(day):
    _, summary, _ = day
    bad = [f for f in summary["failed"] if f["stage"] == "schedule"]
    assert len(bad) == 1 and "A999" in bad[0]["reason"] and "row 8" in bad[0]["reason"]
    assert summary["movements"] == 6  # the six valid rows


def test_movements_in_equal_movements_out(day):
    _, summary, _ = day
    failed_movements = {f["flight"] for f in summary["failed"] if f["stage"] != "schedule"}
    assert summary["completed"] + len(failed_movements) == summary["movements"]
    assert summary["completed"] >= 5, summary["failed"]  # at most one movement may fail


def test_totals_are_the_sum_of_the_movements(day):
    _, summary, out = day
    mv = pd.read_parquet(out / summary["inventory_files"]["movements_parquet"])
    assert len(mv) == summary["completed"]
    e = mv[mv["has_ets"]]
    assert summary["ground_fuel_kg"]["ets"] == pytest.approx(e["ets_fuel_kg"].sum())
    assert summary["ground_fuel_kg"]["conventional_twin"] == pytest.approx(e["conv_fuel_kg"].sum())
    assert summary["block_fuel_balance_kg"] == pytest.approx(mv["block_fuel_balance_kg"].sum())
    for gas in ("co2", "nox"):
        assert summary["emissions_kg"][gas]["ets"] == pytest.approx(e[f"ets_{gas}_kg"].sum())
    # fuel by source adds up per movement
    assert (e["ets_fuel_kg"] - e["ets_fuel_engine_kg"] - e["ets_fuel_apu_kg"]).abs().max() < 1e-9


def test_ets_burns_less_ground_fuel_than_its_twin(day):
    _, summary, out = day
    mv = pd.read_parquet(out / summary["inventory_files"]["movements_parquet"])
    e = mv[mv["has_ets"]]
    assert len(e) >= 2
    # thesis ch. 7: APU-powered ETS taxi needs far less fuel than engines at idle on the same path
    assert (e["ets_fuel_kg"] < e["conv_fuel_kg"]).all(), e[
        ["flight", "ets_fuel_kg", "conv_fuel_kg"]
    ]
    # a departure's ETS still warms its engines up before take-off (Table 7.7: 3 min)
    dep = e[e["kind"] == "departure"]
    assert (dep["ets_fuel_engine_kg"] > 0).all()


def test_feedback_loop_converges(day):
    cfg, summary, _ = day
    assert summary["feedback_rounds"] >= 2  # the traffic was re-run with the ETS motion imposed
    assert summary["feedback_converged"], summary["feedback_residual_s"]
    assert summary["feedback_residual_s"] < cfg.feedback_tol_s
    # every round is recorded; the last one's residual is the day's
    hist = summary["feedback_history"]
    assert [h["round"] for h in hist] == list(range(summary["feedback_rounds"]))
    assert "residual_s" not in hist[0]  # round 0 has nothing to compare with
    assert hist[-1]["residual_s"] == summary["feedback_residual_s"]
    assert all(h["ets_completed"] >= 2 and h["ets_ground_fuel_kg"] > 0 for h in hist)
    # converged: no hold moved by the tolerance
    assert summary["feedback_holds_moved"] == summary["feedback_movements_moved"] == 0
    assert hist[-1]["holds_moved"] == 0 < hist[-1]["holds_compared"]
    assert all(h["movements_moved"] <= h["holds_moved"] for h in hist[1:])


def test_feedback_keeps_the_off_block_plan(day):
    """A feedback round is given the off-block times of the round before as the departures'
    earliest (``tests/test_traffic_sim.py`` checks that the traffic keeps them)."""
    cfg, summary, out = day
    from etaxi_cosim.traffic.trace import read_traces

    assert cfg.feedback_keep_plan
    starts = {
        k: tr.start_s
        for k, tr in read_traces(out / "traffic" / "round_0" / "traces").items()
        if tr.kind == "departure"
    }
    round_1 = json.loads((out / "traffic" / "round_1" / "summary.json").read_text())
    assert len(starts) >= 2 and round_1["not_before"] == starts
    requested = {
        k: tr.requested_s
        for k, tr in read_traces(out / "traffic" / "round_0" / "traces").items()
        if tr.kind == "departure"
    }
    assert round_1["request_from"] == requested  # ... and the times they requested them
    round_0 = json.loads((out / "traffic" / "round_0" / "summary.json").read_text())
    assert round_0["not_before"] == {}  # round 0 starts every departure at its scheduled time


def _bank(out, **options) -> DayConfig:
    """The shipped 57-movement bank (``make demo``'s day) into ``out``, without the report."""
    from etaxi_cosim.params import FLEETS_DIR

    return DayConfig(
        airport="EDDF",
        schedule=FLEETS_DIR / "schedules" / "EDDF-small.csv",
        fleet="HubAir",
        out_dir=out,
        workers=2,
        report=False,
        **options,
    )


def test_every_feedback_round_keeps_round_0s_plan(tmp_path):
    """The shipped 57-movement bank (``make demo``'s day) through two feedback rounds (a
    tolerance no round meets, so both run): the first feedback round starts some departures
    later than round 0 did, and the second is given round 0's starts and request times
    again, not the first feedback round's (a plan taken from the round before only ever
    moves starts later: each round's delays were carried into the next). With the ETS
    aircraft on their planned profiles (``feedback_motion="planned"``; the default, their own
    driving, runs in the convergence test below)."""
    from etaxi_cosim.traffic.trace import read_traces

    cfg = _bank(tmp_path, feedback_rounds=2, feedback_tol_s=1e-6, feedback_motion="planned")
    summary = run_day(cfg, progress=False)
    assert summary["feedback_rounds"] == 3
    traces = [read_traces(tmp_path / "traffic" / f"round_{r}" / "traces") for r in range(2)]
    deps = [k for k, tr in traces[0].items() if tr.kind == "departure"]
    later = [k for k in deps if traces[1][k].start_s > traces[0][k].start_s + 1.0]
    assert later  # the first feedback round moved starts: the two plans differ
    plans = [
        json.loads((tmp_path / "traffic" / f"round_{r}" / "summary.json").read_text())
        for r in (1, 2)
    ]
    for plan in plans:
        assert plan["not_before"] == {k: traces[0][k].start_s for k in deps}
        assert plan["request_from"] == {
            k: traces[0][k].requested_s for k in deps if traces[0][k].requested_s is not None
        }


def test_bank_feedback_converges_with_the_ets_aircrafts_own_driving(tmp_path):
    """The 57-movement bank with ``feedback_motion="own"`` (the default): in the feedback
    rounds each ETS aircraft flies its own optimal driving (no minimum passing times; SUMO
    holds it where it holds any aircraft), so a round's release times are not carried into
    the next round's motion, and the loop reaches the 2 s tolerance within four feedback
    rounds (with ``"planned"``, planned to each round before's release times, it still moved
    them by 21 s in the fifth and 3 s in the sixth). The final round's profiles plan with the
    holds."""
    cfg = _bank(tmp_path, feedback_rounds=4, feedback_motion="own")
    summary = run_day(cfg, progress=False)
    assert summary["completed"] == summary["movements"] == 57
    assert summary["feedback_converged"], summary["feedback_residual_s"]
    assert summary["feedback_residual_s"] < cfg.feedback_tol_s
    assert summary["feedback_rounds"] <= 5
    records = [
        json.loads(p.read_text())["result"] for p in (tmp_path / "results" / "ets").glob("*")
    ]
    own = [r for r in records if r["profile"]["own_driving"]]
    final = [r for r in records if not r["profile"]["own_driving"]]
    assert own and all(r["profile"]["min_times_s"] == [] for r in own)
    assert any(r["profile"]["min_times_s"] for r in final)


def test_outputs_are_written(day):
    _, summary, out = day
    for name in ("summary.json", "inputs.json", "run.log", "index.html"):
        assert (out / name).is_file(), name
    doc = json.loads((out / "summary.json").read_text())
    for key in (
        "movements",
        "ets_movements",
        "completed",
        "failed",
        "reused_movements",
        "ground_fuel_kg",
        "flight_penalty_fuel_kg",
        "block_fuel_balance_kg",
        "emissions_kg",
        "cost_balance_usd",
        "feedback_rounds",
        "feedback_residual_s",
        "overheat_events",
        "wall_time_s",
        "stage_wall_time_s",
    ):
        assert key in doc, key
    assert json.loads((out / "inputs.json").read_text())["versions"]["eclipse-sumo"]
    # where the traffic waited: the largest causes are part of the total, and the report
    # names them beside the mean gate hold; the first round decides where the day waits (the
    # feedback rounds keep its off-block times and wait only beyond them)
    traffic, first = doc["traffic"], doc["feedback_history"][0]
    assert traffic["gate_hold_mean_s"] >= 0.0
    for rnd in (traffic, first):
        top = rnd["reservation_wait_top_s"]
        assert 0.0 <= sum(top.values()) <= rnd["reservation_wait_total_s"] + 1e-6
        assert all(v > 0.0 for v in top.values())
    assert first["reservation_wait_top_s"]
    html = (out / "index.html").read_text()
    assert "mean gate hold of the departures held" in html
    assert "in the first traffic round, largest causes" in html
    for cause in list(first["reservation_wait_top_s"])[:5]:
        assert cause in html
    # the tasks' own time contains the onboard simulations they ran (a fresh run: none reused)
    tasks = doc["task_time_s"]
    assert tasks["profile_onboard"] > 0.0 and tasks["twins"] > 0.0
    assert tasks["profile_onboard"] + tasks["twins"] >= doc["onboard_sim_wall_time_s"]


def test_resume_recomputes_nothing(day, tmp_path):
    cfg, summary, out = day
    copy = tmp_path / "resumed"
    shutil.copytree(out, copy)
    again = run_day(DayConfig(**{**cfg.__dict__, "out_dir": copy}), progress=False)
    # only the movements that failed are tried again; everything that succeeded is reused
    failed = {f["flight"] for f in summary["failed"] if f["stage"] != "schedule"}
    assert again["computed_movements"] == len(failed)
    assert again["reused_movements"] >= summary["completed"]
    assert again["stage_wall_time_s"]["traffic"] < 5.0  # no SUMO re-run
    assert again["block_fuel_balance_kg"] == pytest.approx(summary["block_fuel_balance_kg"])
    assert again["completed"] == summary["completed"]


def test_same_inputs_give_the_same_numbers(day):
    """One ETS movement computed again from its stored trace gives identical numbers."""
    from etaxi_cosim.day import ets_movement_task
    from etaxi_cosim.traffic.trace import read_trace

    cfg, summary, out = day
    mv = pd.read_parquet(out / summary["inventory_files"]["movements_parquet"])
    done = mv.loc[mv["has_ets"], "flight"].tolist()  # ETS movements that completed
    rounds = sorted((out / "traffic").glob("round_*"))
    tr = read_trace(rounds[-1] / "traces" / f"{done[0]}.parquet")
    mass = 65000.0
    a = ets_movement_task(tr, cfg.movement_settings(), mass)
    b = ets_movement_task(tr, cfg.movement_settings(), mass)
    assert a["onboard"]["summary"]["fuel_kg"] == b["onboard"]["summary"]["fuel_kg"]
    assert a["profile"]["travel_time_s"] == b["profile"]["travel_time_s"]


def test_report_names_units(day):
    _, _, out = day
    html = (out / "index.html").read_text()
    assert "kg" in html and "US$" in html and "data:image/png;base64" in html
    assert "http://" not in html and "https://" not in html  # works offline


def test_a_dask_cluster_gives_the_same_day(day, tmp_path):
    """The same day on a local Dask cluster -- its traffic rounds run on the cluster too, and
    come back as files -- gives the same traffic and the same numbers as the process pool."""
    cfg, summary, _ = day
    on_dask = run_day(
        DayConfig(**{**cfg.__dict__, "out_dir": tmp_path / "dask", "scheduler": "local"}),
        progress=False,
    )
    assert on_dask["traffic"] == summary["traffic"]
    assert on_dask["feedback_rounds"] == summary["feedback_rounds"]
    assert on_dask["completed"] == summary["completed"]
    assert on_dask["block_fuel_balance_kg"] == pytest.approx(summary["block_fuel_balance_kg"])
    assert (tmp_path / "dask" / "traffic" / "round_0" / "fcd.xml.gz").is_file()
