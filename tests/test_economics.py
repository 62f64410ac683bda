"""Operating-cost items of ETS movements against their conventional twins (thesis 7.4)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.fleet import economics as ec
from etaxi_cosim.fleet import flight_penalty as fp


@pytest.fixture(scope="module")
def prices():
    return ec.load_prices()


def _ground(n=1, **over):
    """A typical ETS-vs-twin ground difference (short taxi, thesis 7.2.1 magnitudes)."""
    g = dict(
        delta_ground_fuel_kg=np.full(n, -110.0),
        delta_nox_kg=np.full(n, -0.4),
        delta_apu_time_s=np.full(n, 700.0),
        delta_engine_time_s=np.full(n, -800.0),
        delta_tug_time_s=np.full(n, -1200.0),
        flight_time_s=np.full(n, 5400.0),
        flight_length_nm=np.full(n, 450.0),
        ets_warmup_s=np.full(n, 180.0),
        twin_warmup_s=np.full(n, 600.0),
    )
    g.update(over)
    return g


def test_table_7_7_prices_loaded(prices):
    assert prices.fuel.price_usd_per_gal == 2.20
    # 2.20 US$/gal at 0.8 kg/L = 0.7265 US$/kg
    assert prices.fuel.usd_per_kg == pytest.approx(2.20 / (3.785411784 * 0.8))
    assert prices.tug.rate_usd_per_h == 180.0 and prices.tug.lease_time_conventional_s == 1200
    assert prices.engine.base_rate_usd_per_engine_h == 100.0
    assert prices.apu.rate_usd_per_h == 35.0 and prices.nox.charge_usd_per_kg == 3.5
    assert prices.payload.yield_usd_per_kg_km == 0.00114


def test_item_signs(prices):
    c = ec.cost_items(prices, flight_penalty_fuel_kg=20.0, **_ground())
    assert c.fuel_usd[0] < 0  # 110 kg saved on ground > 20 kg penalty
    assert c.nox_charge_usd[0] < 0
    assert c.apu_maintenance_usd[0] > 0  # APU runs longer
    assert c.engine_maintenance_usd[0] < 0  # fewer running hours outweigh the warm-up
    assert c.tug_usd[0] == pytest.approx(-60.0)  # Table 7.9: -60 US$ (20 min at 180 US$/h)
    assert c.payload_revenue_usd[0] == 0.0
    assert c.balance_usd[0] == pytest.approx(sum(getattr(c, k)[0] for k in ec.CostItems.ITEMS))


def test_items_are_linear_in_quantities_and_prices(prices):
    g1 = _ground()
    g2 = {k: 2 * v for k, v in g1.items() if k.startswith("delta_")}
    g2 = {**g1, **g2}
    c1 = ec.cost_items(prices, flight_penalty_fuel_kg=20.0, **g1)
    c2 = ec.cost_items(prices, flight_penalty_fuel_kg=40.0, **g2)
    for k in ("fuel_usd", "nox_charge_usd", "apu_maintenance_usd", "tug_usd"):
        assert getattr(c2, k)[0] == pytest.approx(2 * getattr(c1, k)[0])
    # doubling the fuel price doubles the fuel item and nothing else
    dear = dataclasses.replace(
        prices, fuel=dataclasses.replace(prices.fuel, price_usd_per_gal=4.40)
    )
    c3 = ec.cost_items(dear, flight_penalty_fuel_kg=20.0, **g1)
    assert c3.fuel_usd[0] == pytest.approx(2 * c1.fuel_usd[0])
    assert c3.tug_usd[0] == c1.tug_usd[0]
    # additive over movements: a batch equals the sum of single movements
    g3 = _ground(3, delta_ground_fuel_kg=np.array([-50.0, -100.0, -150.0]))
    batch = ec.cost_items(prices, flight_penalty_fuel_kg=np.array([10.0, 20.0, 30.0]), **g3)
    singles = [
        ec.cost_items(
            prices,
            flight_penalty_fuel_kg=p,
            **{k: (v[i] if np.ndim(v) else v) for k, v in g3.items()},
        ).balance_usd
        for i, p in enumerate([10.0, 20.0, 30.0])
    ]
    assert batch.totals()["balance_usd"] == pytest.approx(float(np.sum(singles)))


def test_warmup_effect_raises_engine_cost(prices):
    no_warm = ec.engine_maintenance_usd(
        prices, delta_engine_time_s=0.0, flight_time_s=5400.0, ets_warmup_s=600, twin_warmup_s=600
    )
    warm = ec.engine_maintenance_usd(
        prices, delta_engine_time_s=0.0, flight_time_s=5400.0, ets_warmup_s=180, twin_warmup_s=600
    )
    assert no_warm == 0.0 and warm > 0
    # section 7.4.1 / Figure 7.15: a shorter warm-up is always cheaper once its idle fuel counts
    wu = np.array([120.0, 180.0, 300.0, 600.0])
    for ft in (3600.0, 2 * 3600.0, 5 * 3600.0):
        bal = ec.warmup_cost_balance_usd(prices, wu, ft)
        assert np.all(bal < 0) and np.all(np.diff(bal) > 0)
    # shorter flights are more severe (severity factor), so the same hours cost more
    assert prices.severity_factor(3600.0) > prices.severity_factor(4 * 3600.0)


def test_two_cases_differ_as_the_thesis_says(prices):
    fit = fp.load_fit("A320")
    lam = np.array([0.8, 1.0, 1.3, 1.5])
    mass = fp.ets_mass_kg(lam)
    for fl in (450.0, 2100.0):
        g = _ground(lam.size, flight_length_nm=np.full(lam.size, fl))
        cases = ec.both_cases(
            prices, leg_penalty_fuel_kg=fit.penalty_kg(fl, mass), ets_mass_kg=mass, **g
        )
        a, b = cases["no_payload_reduction"], cases["full_payload_reduction"]
        # full payload reduction: no block-fuel penalty, but the payload revenue is lost
        assert np.all(b.fuel_usd < a.fuel_usd)
        assert np.all(b.payload_revenue_usd > 0) and np.all(a.payload_revenue_usd == 0)
        # ... and it costs far more: Table 7.10 balances are all positive, Table 7.9's negative
        # on the short flight
        assert np.all(b.balance_usd > 0)
        assert np.all(b.balance_usd > a.balance_usd)
        # larger ETS cost more in both cases (more mass to fly or more payload lost)
        assert np.all(np.diff(a.balance_usd) > 0) and np.all(np.diff(b.balance_usd) > 0)
        # items that do not depend on the mass are identical in both cases
        for k in ("nox_charge_usd", "apu_maintenance_usd", "engine_maintenance_usd", "tug_usd"):
            np.testing.assert_array_equal(getattr(a, k), getattr(b, k))
        if fl == 450.0:
            assert np.all(a.balance_usd < 0)  # LH908-like short flight: ETS saves money


def test_table_7_10_payload_item_arithmetic(prices):
    # Table 7.10 payload reduction column: 0.00114 US$/(kg km) x m x 833 / 3,889 km, with the
    # thesis's m = lambda_A x 600 kg (480/600/780 kg). Tolerance 0.1 US$: table rounding.
    m = np.array([0.8, 1.0, 1.3]) * 600.0
    for km, ref in ((833.0, [455.8, 569.8, 740.7]), (3889.0, [2128.1, 2660.1, 3458.1])):
        c = ec.cost_items(
            prices,
            flight_penalty_fuel_kg=0.0,
            payload_reduction_kg=m,
            **_ground(3, flight_length_nm=np.full(3, km / ec.KM_PER_NM)),
        )
        np.testing.assert_allclose(c.payload_revenue_usd, ref, atol=0.1)


def test_unknown_case_and_bad_price_file(prices, tmp_path):
    with pytest.raises(InputError, match="cost case"):
        ec.cost_items(prices, flight_penalty_fuel_kg=0.0, case="half", **_ground())
    bad = tmp_path / "economics.toml"
    text = (ec.FLEETS_DIR / "economics.toml").read_text().replace("charge_usd_per_kg", "chrg")
    bad.write_text(text)
    with pytest.raises(InputError, match="chrg"):
        ec.load_prices(bad)


def test_leg_share_halves_leg_items_but_not_the_departure_warmup(prices):
    g = _ground(payload_reduction_kg=600.0)
    whole = ec.cost_items(prices, flight_penalty_fuel_kg=0.0, leg_share=1.0, **g)
    half = ec.cost_items(prices, flight_penalty_fuel_kg=0.0, leg_share=0.5, **g)
    assert half.payload_revenue_usd[0] == pytest.approx(0.5 * whole.payload_revenue_usd[0])
    # engine maintenance (running hours + warm-up of this departure) is the movement's own
    assert half.engine_maintenance_usd[0] == pytest.approx(whole.engine_maintenance_usd[0])
