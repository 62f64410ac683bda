from dataclasses import dataclass

import pytest

from etaxi_cosim.errors import InputError, UnknownNameError
from etaxi_cosim.params import available, from_mapping, load_section


@dataclass(frozen=True)
class _Mass:
    oew_kg: float
    mtow_kg: float
    max_payload_kg: float
    max_fuel_kg: float
    taxi_mass_kg: float
    source: str = ""


def test_shipped_aircraft_loads_with_source():
    m = load_section("aircraft", "A320", "mass", _Mass)
    assert m.oew_kg < m.taxi_mass_kg <= m.mtow_kg
    assert "Table 7.1" in m.source


def test_unknown_key_is_an_error():
    with pytest.raises(InputError, match="unknown key"):
        from_mapping(
            _Mass,
            {
                "oew_kg": 1,
                "mtow_kg": 2,
                "max_payload_kg": 1,
                "max_fuel_kg": 1,
                "taxi_mass_kg": 1,
                "oew": 3,
                "source": "x",
            },
            where="t",
        )


def test_missing_key_and_missing_source_are_errors():
    with pytest.raises(InputError, match="missing required key"):
        from_mapping(_Mass, {"oew_kg": 1, "source": "x"}, where="t")
    with pytest.raises(InputError, match="source"):
        from_mapping(
            _Mass,
            {"oew_kg": 1, "mtow_kg": 2, "max_payload_kg": 1, "max_fuel_kg": 1, "taxi_mass_kg": 1},
            where="t",
        )


def test_unknown_aircraft_names_the_known_ones():
    with pytest.raises(UnknownNameError, match="A320"):
        load_section("aircraft", "A999", "mass", _Mass)
    assert "A320" in available("aircraft")
