import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.sweep import load_sweep, scenario_name


def test_shipped_sweep_expands_to_its_grid():
    scenarios = load_sweep(FLEETS_DIR / "sweeps" / "EDDF-ets-share.toml")
    assert len(scenarios) == 3 * 2
    names = [n for n, _ in scenarios]
    assert len(set(names)) == len(names)  # one folder per scenario
    for _, kw in scenarios:
        assert kw["airport"] == "EDDF" and kw["schedule"].is_file()


def test_unknown_option_is_named(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[base]\nschedule = "x.csv"\n[grid]\nets_shares = [0.1]\n')
    with pytest.raises(InputError, match="ets_shares"):
        load_sweep(p)
    p.write_text('[base]\nschedule = "x.csv"\nout_dir = "elsewhere"\n')
    with pytest.raises(InputError, match="out_dir"):  # a sweep never writes outside its folder
        load_sweep(p)


def test_scenario_names_are_file_safe():
    assert scenario_name({"seed": 1, "ets_share": 0.5}) == "ets_share=0.5,seed=1"
    assert "/" not in scenario_name({"schedule": "a/b.csv"})


def test_taxiway_rules_are_swept(tmp_path):
    """``traffic_rules.<rule>`` keys set one rule each (grid over base); the day gets them."""
    from etaxi_cosim.day import DayConfig

    p = tmp_path / "s.toml"
    p.write_text(
        '[base]\nairport = "EDDF"\nschedule = "x.csv"\n"traffic_rules.follow" = false\n'
        '[grid]\n"traffic_rules.claim_after_s" = [60.0, 600.0]\nseed = [0, 1]\n'
    )
    scenarios = load_sweep(p)
    assert len(scenarios) == 4
    rules = {name: kw["traffic_rules"] for name, kw in scenarios}
    assert rules["seed=0,traffic_rules.claim_after_s=600.0"] == {
        "follow": False,
        "claim_after_s": 600.0,
    }
    for _, kw in scenarios:
        assert not any(k.startswith("traffic_rules.") for k in kw)
        cfg = DayConfig(**kw, out_dir=tmp_path / "out")
        assert cfg.traffic_rules["follow"] is False
    # a [base.traffic_rules] table, overridden by the grid
    p.write_text(
        '[base]\nschedule = "x.csv"\n[base.traffic_rules]\nclaim_after_s = 30.0\n'
        'reservation = "route"\n[grid]\n"traffic_rules.claim_after_s" = [90.0]\n'
    )
    ((_, kw),) = load_sweep(p)
    assert kw["traffic_rules"] == {"claim_after_s": 90.0, "reservation": "route"}


def test_unknown_taxiway_rule_is_named(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[base]\nschedule = "x.csv"\n[grid]\n"traffic_rules.claim_s" = [60.0]\n')
    with pytest.raises(InputError, match=r"traffic_rules\.claim_s.*known: traffic_rules\.claim"):
        load_sweep(p)
