"""Chapter 5 reproduction against Table 5.3 and the findings of sections 5.4.3 and 5.5.3."""

from __future__ import annotations

import pytest

from etaxi_cosim.profile import reproduce

pytestmark = pytest.mark.slow  # about 10 s: 8 Table 5.3 solves and four minimum-time sequences


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    out = tmp_path_factory.mktemp("ch5")
    return out, reproduce.run(out)


def test_files_written(result):
    out, _ = result
    for name in (
        "summary.md",
        "table_5_3.csv",
        "min_time_examples.csv",
        "fig_5_4_kinematics.png",
        "fig_5_5_dynamics.png",
        "fig_5_8_speeds.png",
        "fig_5_14_path_time.png",
    ):
        assert (out / name).stat().st_size > 200, name
    text = (out / "summary.md").read_text()
    assert "thesis** formulation" in text and "Parameters the thesis leaves open" in text


def test_table_5_3_within_tolerance(result):
    _, res = result
    rows = [r for r in res["table"] if r["formulation"] == reproduce.TABLE_FORMULATION]
    assert [r["case"] for r in rows] == ["T", "C", "HT", "HC"]
    for r in rows:
        # issue 2 target: 5 % -- the thesis leaves speed limits, mu_R, b_P/k_P and the heat
        # normalisation open, and its fuel sums lack the step length
        assert abs(r["time_dev_pct"]) <= 5.0, r
        assert abs(r["fuel_dev_pct"]) <= 5.0, r


def test_qualitative_findings(result):
    _, res = result
    checks = res["checks"]
    for name in (
        "C only marginally slower than T",
        "idle fuel dominates",
        "heat limit slows both by about 5 %",
    ):
        ok, text = checks[name]
        assert ok, f"{name}: {text}"


@pytest.mark.xfail(
    strict=True,
    reason="with beta = 0 the corners driven above the natural cornering speed need differential "
    "torque, and differential torque is free in the fuel cost while both motors drive: C, HT, HC "
    "use some too (documented in reports/ch5/summary.md)",
)
def test_differential_torque_only_in_case_t(result):
    _, res = result
    ok, text = res["checks"]["differential torque only in case T"]
    assert ok, text


def test_min_time_examples(result):
    _, res = result
    for row in res["min_time"]:
        errors = [float(e) for e in row["errors_s"].split()]
        assert min(errors) >= -1e-3, row  # every minimum time met
        if row["method"] == "exact":
            assert errors[-1] <= 0.1, row  # the binding last waypoint within 0.1 s
            assert row["solves"] <= 10, row
        else:
            assert errors[-1] <= 1.0 + 1e-6, row  # the thesis's [0, 1] s window
        # section 5.5: minimum times cost fuel (idle consumption dominates)
        assert row["fuel_kg"] > row["free_fuel_kg"], row
