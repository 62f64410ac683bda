"""Fleet data files share their schema: aircraft types like A320, ETS variants like ETS-1.0."""

from __future__ import annotations

import pytest

from etaxi_cosim.fleet.ets_variants import FAMILY, variant_text
from etaxi_cosim.params import FLEETS_DIR, available, read_toml


def _schema(d: dict) -> dict:
    return {sec: sorted(k for k in v if k not in ("source", "sources")) for sec, v in d.items()}


@pytest.mark.parametrize("name", [t for t in available("aircraft") if t != "A320"])
def test_aircraft_types_have_the_a320_schema(name):
    ref = read_toml(FLEETS_DIR / "aircraft" / "A320.toml")
    data = read_toml(FLEETS_DIR / "aircraft" / f"{name}.toml")
    assert _schema(data) == _schema(ref)
    for sec, block in data.items():
        assert str(block.get("source", "")).strip(), f"{name} [{sec}] names no source"
    assert data["identity"]["name"] == name


def test_ets_family_is_complete_and_differs_only_in_lambda():
    ref_text = (FLEETS_DIR / "ets" / "ETS-1.0.toml").read_text(encoding="utf-8")
    ref = read_toml(FLEETS_DIR / "ets" / "ETS-1.0.toml")
    for lam in FAMILY:
        path = FLEETS_DIR / "ets" / f"ETS-{lam:g}.toml"
        data = read_toml(path)
        assert data["scaling"]["lambda_a"] == pytest.approx(lam)
        data["scaling"]["lambda_a"] = 1.0
        assert data == ref, f"{path.name} drifted from ETS-1.0.toml: regenerate the variants"
        assert path.read_text(encoding="utf-8") == variant_text(ref_text, lam)


def test_airline_fleets_assign_known_variants():
    from etaxi_cosim.fleet.airline import airlines, load_airline

    names = airlines()
    assert "HubAir" in names
    for n in names:
        a = load_airline(n)
        assert a.types, n
    hub = load_airline("HubAir")
    assert hub.ets_for("A320") == "ETS-1.0"
    assert hub.ets_for("A320", tail="D-AHBA") == "ETS-1.3"  # tail overrides type
    assert hub.ets_for("B738") == ""  # conventional
    assert hub.ets_for("E190") == ""  # not in the fleet


def test_airline_with_unknown_variant_is_rejected(tmp_path):
    import shutil

    from etaxi_cosim.errors import UnknownNameError
    from etaxi_cosim.fleet.airline import load_airline

    root = tmp_path / "fleets"
    for kind in ("ets", "aircraft"):
        shutil.copytree(FLEETS_DIR / kind, root / kind)
    (root / "airlines").mkdir()
    (root / "airlines" / "Bad.toml").write_text(
        '[airline]\nsource = "test"\nname = "Bad"\n\n[types]\nsource = "test"\nA320 = "ETS-9"\n'
    )
    with pytest.raises(UnknownNameError, match="ETS-9"):
        load_airline("Bad", root=root)
