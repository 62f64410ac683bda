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
