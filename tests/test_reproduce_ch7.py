"""``etaxi reproduce ch7``: section 7.5 tables beside the thesis's (Tables 7.4, 7.8-7.10)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from etaxi_cosim.fleet import reproduce as r7


@pytest.fixture(scope="module")
def tables():
    return r7.compute()


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro") / "ch7"
    r7.run(out)  # with the taxi legs on the EDDF, EGLL and GCLP networks (real SUMO runs)
    return out


@pytest.mark.slow
def test_run_writes_only_into_out_dir(written):
    out = written
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(
        [
            "ch7.md",
            "summary.json",
            "table_7_4.csv",
            "table_7_8.csv",
            "table_7_8_networks.csv",
            "table_7_9.csv",
            "table_7_10.csv",
        ]
    )
    assert "Table 7.10" in (out / "ch7.md").read_text()
    assert len(json.loads((out / "summary.json").read_text())["table_7_9"]) == 6


@pytest.mark.slow
def test_network_taxi_legs_follow_the_thesis_trends(written):
    import pandas as pd

    t = pd.read_csv(written / "table_7_8_networks.csv")
    assert len(t) == 8 and set(t["flight"]) == {"LH908", "X32259"}
    assert {"EGLL", "GCLP", "EDDF"} <= {s.split()[0] for s in [*t["taxi_out"], *t["taxi_in"]]}
    for _, g in t.groupby("flight"):
        conv = g[g["configuration"] == "conventional"].iloc[0]
        ets = g[g["configuration"] != "conventional"]
        # every ETS size burns less ground fuel than engine taxi on the same legs (7.5)
        assert (ets["taxi_out_kg (network)"] < conv["taxi_out_kg (network)"]).all()
        assert (ets["taxi_in_kg (network)"] < conv["taxi_in_kg (network)"]).all()
        # the heavier the ETS, the more flight fuel and the worse the block balance (Table 7.8)
        assert np.all(np.diff(ets["flight_kg (ours, fit)"].to_numpy()) > 0)
        assert np.all(np.diff(ets["difference_pct (network)"].to_numpy()) > 0)
    # the short flight gains from the ETS over the whole mission (thesis: -1.3 to -1.8 %)
    lh = t[(t["flight"] == "LH908") & (t["configuration"] != "conventional")]
    assert (lh["difference_pct (network)"] < 0).all()


def test_fit_and_direct_openap_agree_on_both_flights(tables):
    t = tables["table_7_8"]
    # stored fit vs direct OpenAP mission: 0.1 % (MF_0 is interpolated between 2,000 and
    # 2,300 NM for X32259; the fit residual is 0.2 kg)
    np.testing.assert_allclose(
        t["flight_kg (ours, fit)"], t["flight_kg (ours, direct OpenAP)"], rtol=1e-3
    )
    # OpenAP's conventional block fuel within 15 % of the thesis's flown profiles
    conv = t[t["configuration"] == "conventional"]
    np.testing.assert_allclose(conv["flight_kg (ours, fit)"], conv["flight_kg (thesis)"], rtol=0.15)


def test_thesis_findings_hold(tables):
    t8, t9, t10 = tables["table_7_8"], tables["table_7_9"], tables["table_7_10"]
    lh = t8[(t8.flight == "LH908") & (t8.configuration != "conventional")]
    # LH908: the ETS saves block fuel with every size (thesis: -1.3 to -1.8 %)
    assert np.all(lh["difference_pct (ours)"] < 0)
    # the short flight saves more than the long one, for every size
    x3 = t8[(t8.flight == "X32259") & (t8.configuration != "conventional")]
    assert np.all(lh["difference_pct (ours)"].to_numpy() < x3["difference_pct (ours)"].to_numpy())
    # Table 7.9: LH908 saves operating cost with every ETS (thesis ~ -140 US$; ours within 30 %)
    lh9 = t9[t9.flight == "LH908"]
    assert np.all(lh9["balance_usd"] < 0)
    np.testing.assert_allclose(lh9["balance_usd"], lh9["balance_usd (thesis)"], rtol=0.3)
    assert np.all(t9["tug_usd"] == -60.0)
    # Table 7.10: with payload reduced the ETS costs money on both flights, more with size
    assert np.all(t10["balance_usd"] > 0)
    for f in ("LH908", "X32259"):
        assert np.all(np.diff(t10[t10.flight == f]["balance_usd"]) > 0)


def test_thesis_arithmetic_reproduced(tables):
    t9, t10 = tables["table_7_9"], tables["table_7_10"]
    # payload column: yield x lambda*600 kg x distance reproduces Table 7.10 to rounding
    # (0.5 US$: the thesis's 833/3,889 km are rounded NM conversions)
    np.testing.assert_allclose(
        t10["payload_reduction_usd (thesis mass rule lambda*600 kg)"],
        t10["payload_reduction_usd (thesis)"],
        atol=0.5,
    )
    # fuel column: Table 7.8 fuel differences x the implied 0.468 US$/kg; 0.1 US$ rounding,
    # except X32259 lambda 0.8 whose Table 7.8 row disagrees with its own +0.91 % (0.94 %)
    ok = ~((t9.flight == "X32259") & (t9.configuration == "ETS lambda_A=0.8"))
    np.testing.assert_allclose(
        t9.loc[ok, "fuel_usd (thesis fuel x thesis-implied price)"],
        t9.loc[ok, "fuel_usd (thesis)"],
        atol=0.1,
    )
