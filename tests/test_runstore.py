import json

import pytest

from etaxi_cosim.executor import run_tasks
from etaxi_cosim.runstore import RunStore, input_key, safe_name


def test_result_is_reused_only_for_identical_inputs(tmp_path):
    store = RunStore(tmp_path / "run")
    k1 = input_key({"flight": "LH1", "release_s": [10.0, 20.0]})
    k2 = input_key({"flight": "LH1", "release_s": [10.0, 21.0]})
    store.put("onboard", "LH1", k1, {"fuel_kg": 12.5})
    assert store.get("onboard", "LH1", k1) == {"fuel_kg": 12.5}
    assert store.get("onboard", "LH1", k2) is None  # changed inputs: recompute
    store.put("onboard", "LH1", k2, {"fuel_kg": 13.0})
    assert store.get("onboard", "LH1", k1) == {"fuel_kg": 12.5}  # both inputs' results kept
    # a new store object on the same folder (a restarted run) sees the result
    assert RunStore(tmp_path / "run").get("onboard", "LH1", k1) == {"fuel_kg": 12.5}


def test_key_is_order_independent_and_deterministic():
    assert input_key({"a": 1, "b": [1, 2]}) == input_key({"b": [1, 2], "a": 1})
    assert input_key({"a": 1}) != input_key({"a": 1.5})


def test_half_written_result_is_not_taken_for_a_finished_one(tmp_path):
    store = RunStore(tmp_path)
    p = store.result_path("profile", "X1", "abc")
    p.parent.mkdir(parents=True)
    p.write_text('{"key": "abc", "result": {"fuel')  # interrupted write
    assert store.get("profile", "X1", "abc") is None


def test_failures_are_recorded_per_flight_and_stage(tmp_path):
    store = RunStore(tmp_path)
    store.record_failure("profile", "AB12", "infeasible: curve too tight")
    store.record_failure("profile", "AB12", "infeasible again")
    store.record_failure("onboard", "CD34", "NaN in trace")
    f = {(d["flight"], d["stage"]): d["reason"] for d in store.failures()}
    assert f == {("AB12", "profile"): "infeasible again", ("CD34", "onboard"): "NaN in trace"}
    assert (tmp_path / "failures.jsonl").read_text().count("\n") == 3


def test_failures_are_listed_in_the_same_order_whatever_order_they_came_in(tmp_path):
    rows = [("onboard", "CD34", "NaN"), ("profile", "AB12", "infeasible"), ("traffic", "AB12", "x")]
    lists = []
    for order, name in ((rows, "a"), (rows[::-1], "b")):
        store = RunStore(tmp_path / name)
        for stage, flight, reason in order:
            store.record_failure(stage, flight, reason)
        lists.append(store.failures())
    assert lists[0] == lists[1]
    assert [(d["flight"], d["stage"]) for d in lists[0]] == [
        ("AB12", "profile"),
        ("AB12", "traffic"),
        ("CD34", "onboard"),
    ]


def test_store_refuses_paths_outside_its_folder(tmp_path):
    store = RunStore(tmp_path / "out")
    with pytest.raises(ValueError):
        store.path("..", "evil.txt")
    assert safe_name("../../etc/passwd") == "_.._etc_passwd"
    assert store.result_path("x", "../../a", "k").parent == store.path("results", "x")


def test_inputs_are_recorded(tmp_path):
    store = RunStore(tmp_path)
    store.record_inputs({"seed": 3, "schedule_sha256": "ab"})
    doc = json.loads((tmp_path / "inputs.json").read_text())
    assert doc["seed"] == 3 and "recorded_utc" in doc


def _square_or_fail(x):
    if x == 3:
        raise ValueError("bad movement 3")
    return x * x


@pytest.mark.parametrize("workers", [1, 2])
def test_one_failing_task_does_not_stop_the_batch(workers):
    outcomes = {
        o.task_id: o
        for o in run_tasks(_square_or_fail, [(str(i), (i,)) for i in range(6)], workers=workers)
    }
    assert set(outcomes) == {str(i) for i in range(6)}
    assert not outcomes["3"].ok and "ValueError: bad movement 3" == str(outcomes["3"].error)
    assert [outcomes[str(i)].result for i in (0, 1, 2, 4, 5)] == [0, 1, 4, 16, 25]


@pytest.mark.slow
def test_local_dask_cluster_gives_the_same_outcomes():
    outcomes = {
        o.task_id: o
        for o in run_tasks(
            _square_or_fail, [(str(i), (i,)) for i in range(5)], workers=2, scheduler="local"
        )
    }
    assert outcomes["4"].result == 16 and not outcomes["3"].ok


def _blocking_tasks(seen: list, timeout_s: float = 20.0):
    """Yields task "a", then waits until its outcome has arrived before it yields "b": only an
    executor that starts tasks while their iterable still runs gets past it."""
    import time

    yield "a", (2,)
    t0 = time.monotonic()
    while "a" not in seen:
        if time.monotonic() - t0 > timeout_s:
            raise RuntimeError("task a was not run while its iterable was still open")
        time.sleep(0.02)
    yield "b", (4,)


@pytest.mark.parametrize("scheduler", [None, pytest.param("local", marks=pytest.mark.slow)])
def test_tasks_start_while_their_iterable_still_produces(scheduler):
    seen: list[str] = []
    got = {}
    for o in run_tasks(_square_or_fail, _blocking_tasks(seen), workers=2, scheduler=scheduler):
        seen.append(o.task_id)
        got[o.task_id] = o.result
    assert seen == ["a", "b"] and got == {"a": 4, "b": 16}


def _broken_tasks():
    yield "a", (2,)
    raise OSError("trace file unreadable")


def test_an_error_of_the_task_iterable_is_raised_not_swallowed():
    with pytest.raises(OSError, match="trace file unreadable"):
        list(run_tasks(_square_or_fail, _broken_tasks(), workers=2))


def test_model_digest_changes_with_a_parameter_file(tmp_path, monkeypatch):
    """Stored results are keyed by the code and parameter files too: editing a fleet file
    changes the digest, so a resumed run recomputes instead of mixing two models."""
    import shutil

    from etaxi_cosim import params, provenance

    repo = tmp_path / "repo"
    shutil.copytree(params.REPO_ROOT / "fleets" / "ets", repo / "fleets" / "ets")
    (repo / "etaxi_cosim").mkdir()
    (repo / "etaxi_cosim" / "a.py").write_text("x = 1\n")
    monkeypatch.setattr(params, "REPO_ROOT", repo)
    provenance.model_digest.cache_clear()
    try:
        before = provenance.model_digest()
        assert provenance.model_digest() == before  # deterministic
        ets = sorted((repo / "fleets" / "ets").glob("*.toml"))[0]
        ets.write_text(ets.read_text() + "\n# edited\n")
        provenance.model_digest.cache_clear()
        assert provenance.model_digest() != before
    finally:
        provenance.model_digest.cache_clear()
