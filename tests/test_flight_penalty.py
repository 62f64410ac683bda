"""Flight-phase block-fuel penalty (thesis 7.2.2-7.2.4, eqs. 7.1-7.2) from OpenAP missions."""

from __future__ import annotations

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.fleet import flight_penalty as fp
from etaxi_cosim.params import available

TYPES = ["A320", "A319", "A321", "B738"]


@pytest.fixture(scope="module")
def a320():
    return fp.load_fit("A320")


def test_every_aircraft_type_has_a_stored_fit():
    for t in available("aircraft"):
        fit = fp.load_fit(t)
        assert fit.aircraft == t
        assert "openap" in fit.source and "eq. (7.1)" in fit.source


@pytest.mark.parametrize("t", TYPES)
def test_stored_fit_residual_small(t):
    fit = fp.load_fit(t)
    # eq. (7.1) has only 6 terms for a 12 x 5 grid over 300-2,600 NM: a few % is what the
    # functional form allows; more would mean the fit (or the mission model) broke.
    assert fit.max_relative_residual < 0.05
    assert fit.rms_residual_kg < 3.0


@pytest.mark.parametrize("t", TYPES)
def test_penalty_increases_with_mass_and_flight_length(t):
    fit = fp.load_fit(t)
    fl = np.linspace(300, 2600, 24)
    m = np.linspace(100, 1500, 15)
    pen = fit.penalty_kg(fl[:, None], m[None, :])
    assert np.all(pen > 0)
    assert np.all(np.diff(pen, axis=0) > 0)  # longer flight, more fuel
    assert np.all(np.diff(pen, axis=1) > 0)  # heavier ETS, more fuel
    # the baseline block fuel grows with flight length too
    assert np.all(np.diff(fit.baseline_block_fuel_kg(fl)) > 0)


def test_fit_agrees_with_direct_openap_mission(a320):
    # Off-grid points (450 and 2,100 NM are not grid lengths; 600/690 kg on top of the
    # 1,500 kg full-payload offset are not grid masses). Tolerance: 3 % or 1.5 kg -- the
    # stored fit's own max residual is 0.2 kg; interpolation between grid nodes adds a little.
    for fl_nm in (450.0, 2100.0):
        aw = np.array([1500.0, 2100.0, 2190.0])
        mf = fp.mission_block_fuel_kg("A320", fl_nm, aw)
        direct = mf[1:] - mf[0]
        fitted = a320.penalty_kg(fl_nm, aw[1:] - 1500.0)
        np.testing.assert_allclose(fitted, direct, rtol=0.03, atol=1.5)
        # eq. (7.2) block fuel itself: MF_0 interpolated linearly between grid lengths
        np.testing.assert_allclose(a320.block_fuel_kg(fl_nm, 1500.0), mf[0], rtol=0.01)


def test_thesis_order_of_magnitude(a320):
    # Table 7.8: flight fuel ETS minus conventional, LH908 450 NM and X32259 2,100 NM, for
    # lambda_A = 0.8/1/1.3. The thesis's Table 7.10 used m = lambda_A * 600 kg (480/600/780 kg);
    # Table 4.6 gives 540/600/690 kg. OpenAP's A320 burns about 1/3 of the thesis's per-kg
    # penalty (its drag-mass elasticity at M 0.78 is ~0.6, the thesis's Modelica model implies
    # ~1.4): we assert the order of magnitude -- within a factor of 4 -- and the same ratio
    # between the two flights within 35 %.
    thesis = {450.0: [43.9, 50.9, 63.9], 2100.0: [204.0, 256.0, 334.0]}
    mass = fp.ets_mass_kg(np.array([0.8, 1.0, 1.3]))
    ours = {fl: a320.penalty_kg(fl, mass) for fl in thesis}
    for fl, ref in thesis.items():
        ratio = ours[fl] / np.asarray(ref)
        assert np.all((ratio > 0.25) & (ratio < 4.0)), (fl, ours[fl], ref)
    long_short_ours = ours[2100.0][1] / ours[450.0][1]
    long_short_thesis = 256.0 / 50.9
    assert abs(long_short_ours / long_short_thesis - 1.0) < 0.35
    # and 300-750 kg at 450 NM costs tens of kg, at 2,100 NM around a hundred
    assert 5 < float(a320.penalty_kg(450, 300)) < float(a320.penalty_kg(450, 750)) < 60
    assert 30 < float(a320.penalty_kg(2100, 300)) < float(a320.penalty_kg(2100, 750)) < 300


def test_full_payload_reduction_has_no_fuel_penalty(a320):
    m = fp.ets_mass_kg(np.array([0.8, 1.0, 1.5]))
    assert np.allclose(a320.penalty_kg(800, m, payload_reduction_kg=m), 0.0)
    half = a320.penalty_kg(800, m, payload_reduction_kg=m / 2)
    assert np.all((half > 0) & (half < a320.penalty_kg(800, m)))


def test_break_even_length_inverts_the_penalty(a320):
    mass = fp.ets_mass_kg(np.array([0.8, 1.0, 1.3, 1.5]))
    saving = np.array([60.0, 60.0, 60.0, 60.0])
    fl = a320.break_even_flight_length_nm(saving, mass)
    np.testing.assert_allclose(a320.penalty_kg(fl, mass), saving, rtol=1e-6)
    # heavier systems break even earlier (section 7.2.5)
    assert np.all(np.diff(fl) < 0)
    # more saving on the ground -> longer break-even flight
    assert np.all(a320.break_even_flight_length_nm(120.0, mass) > fl)
    assert np.isnan(a320.break_even_flight_length_nm(-5.0, 600.0))
    assert np.isinf(a320.break_even_flight_length_nm(1e6, 600.0))


def test_vectorised_equals_scalar(a320):
    fl = np.array([320.0, 777.0, 1999.0])
    m = np.array([540.0, 600.0, 750.0])
    vec = a320.penalty_kg(fl, m)
    assert np.allclose(vec, [float(a320.penalty_kg(a, b)) for a, b in zip(fl, m, strict=True)])


def test_refit_roundtrip(tmp_path):
    # a small refit into a scratch fleets folder reproduces the stored coefficients' physics
    import shutil

    root = tmp_path / "fleets"
    shutil.copytree(fp.FLEETS_DIR / "aircraft", root / "aircraft")
    fit = fp.fit_penalty("A320", [400, 900, 1600], [0, 800, 1600], root=root)
    path = fp.write_fit(fit, fp.fit_path("A320", root))
    back = fp.load_fit("A320", root=root)
    assert back == fit and path.is_file()
    stored = fp.load_fit("A320")
    # coarse grid vs the stored fine one: same penalty within 3 %
    np.testing.assert_allclose(back.penalty_kg(900, 600), stored.penalty_kg(900, 600), rtol=0.03)


def test_ets_mass_table_4_6():
    assert float(fp.ets_mass_kg(1.0)) == 600.0
    lam, m = fp.load_ets_mass_kg("ETS-1.3")
    assert lam == 1.3 and m == pytest.approx(690.0)


def test_bad_flight_length_is_an_input_error():
    spec = fp.default_mission_spec("A320")
    with pytest.raises(InputError, match="flight_length_nm"):
        fp.mission_profile("a320", -3.0, spec)
    with pytest.raises(InputError, match="no flight-penalty fit"):
        fp.load_fit("A999")


def test_openap_needs_no_network(monkeypatch):
    # every OpenAP model used here is file-shipped: a mission must run with sockets forbidden
    import socket

    fp._generator.cache_clear()
    fp._fuel_flow.cache_clear()

    def no_network(*args, **kwargs):
        raise AssertionError("network access attempted")

    monkeypatch.setattr(socket, "socket", no_network)
    monkeypatch.setattr(socket, "create_connection", no_network)
    mf = fp.mission_block_fuel_kg("B738", 600.0, np.array([0.0, 600.0]))
    assert 3000 < mf[0] < mf[1]
