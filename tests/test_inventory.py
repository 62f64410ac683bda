"""Per-movement inventory: totals equal the sum of movements; files round-trip."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.fleet import economics as ec
from etaxi_cosim.fleet import flight_penalty as fp
from etaxi_cosim.fleet import inventory as inv


def synthetic_day(n: int = 24, seed: int = 3) -> list[inv.MovementResult]:
    """A small day of ETS and conventional movements with physically plausible numbers."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        kind = inv.KINDS[i % 2]
        taxi = float(rng.uniform(400, 1400))
        hold = float(rng.uniform(0, 300))
        eng_t = taxi
        conv = inv.GroundRun(
            taxi_time_s=taxi,
            holding_delay_s=hold,
            fuel_engine_kg=2 * 0.107 * eng_t,
            fuel_apu_kg=0.03 * (300 if kind == "departure" else 0),
            co2_kg=3.16 * (2 * 0.107 * eng_t),
            co_kg=0.0319 * 2 * 0.107 * eng_t,
            hc_kg=0.00387 * 2 * 0.107 * eng_t,
            nox_kg=0.0043 * 2 * 0.107 * eng_t,
            engine_time_s=eng_t,
            apu_time_s=300.0 if kind == "departure" else 0.0,
            tug_time_s=1200.0 if kind == "departure" else 0.0,
            warmup_s=eng_t if kind == "departure" else 0.0,
        )
        has_ets = i % 3 != 0
        ets = None
        variant = ""
        if has_ets:
            variant = ["ETS-0.8", "ETS-1.0", "ETS-1.3"][i % 3]
            apu_f = 0.026 * taxi
            eng_f = 2 * 0.107 * 180
            ets = inv.GroundRun(
                taxi_time_s=taxi + 10,
                holding_delay_s=hold,
                fuel_engine_kg=eng_f,
                fuel_apu_kg=apu_f,
                co2_kg=3.16 * (eng_f + apu_f),
                co_kg=0.0319 * eng_f + 0.00867 * apu_f,
                hc_kg=0.00387 * eng_f + 0.00071 * apu_f,
                nox_kg=0.0043 * eng_f + 0.0068 * apu_f,
                engine_time_s=180.0,
                apu_time_s=taxi,
                tug_time_s=0.0,
                warmup_s=180.0 if kind == "departure" else 0.0,
                max_coil_temp_c=float(rng.uniform(80, 160)),
                overheat=bool(i % 7 == 0),
            )
        lam = {"ETS-0.8": 0.8, "ETS-1.0": 1.0, "ETS-1.3": 1.3}.get(variant, 0.0)
        out.append(
            inv.MovementResult(
                flight=f"XX{100 + i}",
                tail=f"D-A{i % 5:03d}",
                aircraft_type=["A320", "A319", "B738"][i % 3],
                kind=kind,
                conventional=conv,
                ets=ets,
                ets_variant=variant,
                flight_length_nm=float(rng.uniform(300, 2000)),
                flight_time_s=float(rng.uniform(3600, 15000)),
                ets_mass_kg=float(fp.ets_mass_kg(lam)) if has_ets else 0.0,
            )
        )
    return inv.with_costs(out, ec.load_prices(), fp.load_fit)


@pytest.fixture(scope="module")
def day():
    return synthetic_day()


def test_costs_filled_for_ets_movements_only(day):
    for m in day:
        if m.ets is None:
            assert m.costs.balance_usd == 0 and m.flight_penalty_fuel_kg == 0
        else:
            assert m.flight_penalty_fuel_kg > 0
            assert m.costs.tug_usd == (-60.0 if m.kind == "departure" else 0.0)
            assert m.costs_payload_reduction.payload_revenue_usd > 0
            # leg share 0.5: half the leg's penalty on this movement
            fit = fp.load_fit(m.aircraft_type)
            full = float(fit.penalty_kg(m.flight_length_nm, m.ets_mass_kg))
            assert m.flight_penalty_fuel_kg == pytest.approx(0.5 * full)


def test_totals_equal_sum_of_movements(day):
    df = inv.to_frame(day)
    total = inv.per_day(df).iloc[0]
    per_ac = inv.per_aircraft(df)
    assert total["movements"] == len(day) == per_ac["movements"].sum()
    assert total["ets_movements"] == sum(m.ets is not None for m in day)
    fuel_ets = sum(m.ets.fuel_kg for m in day if m.ets is not None)
    fuel_conv = sum(m.conventional.fuel_kg for m in day)
    assert total["ets_fuel_kg"] == pytest.approx(fuel_ets)
    assert total["conv_fuel_kg"] == pytest.approx(fuel_conv)
    assert total["block_fuel_balance_kg"] == pytest.approx(
        sum(m.block_fuel_balance_kg for m in day)
    )
    assert total["cost_balance_usd"] == pytest.approx(sum(m.costs.balance_usd for m in day))
    assert total["costpr_balance_usd"] == pytest.approx(
        sum(m.costs_payload_reduction.balance_usd for m in day)
    )
    assert total["ets_overheat_count"] == sum(bool(m.ets and m.ets.overheat) for m in day)
    # every additive column: day total = sum over aircraft = sum over movements
    for c in inv.additive_columns(df):
        name = f"{c}_count" if pd.api.types.is_bool_dtype(df[c]) else c
        if c == "has_ets":
            continue
        assert per_ac[name].sum() == pytest.approx(total[name]), c
        assert df[c].fillna(0).sum() == pytest.approx(total[name]), c
    assert total["max_coil_temp_c"] == pytest.approx(
        max(m.ets.max_coil_temp_c for m in day if m.ets is not None)
    )


def test_write_and_read_back(day, tmp_path):
    paths = inv.write_inventory(day, tmp_path / "out")
    for p in paths.values():
        assert p.is_file() and p.parent == tmp_path / "out"
    back = inv.read_movements(paths["movements_parquet"])
    # NaN (conventional coil temperature) != NaN, so compare the labelled frames
    pd.testing.assert_frame_equal(inv.to_frame(back), inv.to_frame(day))
    back_csv = inv.read_movements(paths["movements_csv"])
    assert [m.flight for m in back_csv] == [m.flight for m in day]
    for a, b in zip(back_csv, day, strict=True):
        assert a.costs.balance_usd == pytest.approx(b.costs.balance_usd, rel=1e-5)
        assert (a.ets is None) == (b.ets is None)
    day_csv = pd.read_csv(paths["day_csv"])
    assert int(day_csv["movements"].iloc[0]) == len(day)


def test_bad_records_are_input_errors(day):
    with pytest.raises(InputError, match="kind"):
        inv.MovementResult("X1", "A320", "landing", conventional=day[0].conventional)
    with pytest.raises(InputError, match="ETS variant"):
        inv.MovementResult(
            "X1", "A320", "arrival", conventional=day[0].conventional, ets=day[1].ets
        )
    bad = [
        inv.MovementResult(
            "X2",
            "A320",
            "arrival",
            conventional=day[0].conventional,
            ets=day[1].ets,
            ets_variant="ETS-1.0",
            ets_mass_kg=600.0,
        )
    ]
    with pytest.raises(InputError, match="X2"):
        inv.with_costs(bad, ec.load_prices(), fp.load_fit)


def test_empty_inventory(tmp_path):
    paths = inv.write_inventory([], tmp_path)
    assert pd.read_parquet(paths["day_parquet"])["movements"].iloc[0] == 0


def test_day_summary_matches_movements(day):
    df = inv.to_frame(day)
    s = inv.day_summary(df)
    ets = [m for m in day if m.ets is not None]
    assert s["movements"] == len(day) and s["ets_movements"] == len(ets)
    assert s["ground_fuel_kg"]["ets"] == pytest.approx(sum(m.ets.fuel_kg for m in ets))
    assert s["ground_fuel_kg"]["conventional_twin"] == pytest.approx(
        sum(m.conventional.fuel_kg for m in ets)
    )
    assert s["emissions_kg"]["nox"]["ets"] == pytest.approx(sum(m.ets.nox_kg for m in ets))
    assert s["block_fuel_balance_kg"] == pytest.approx(
        s["ground_fuel_kg"]["ets"]
        - s["ground_fuel_kg"]["conventional_twin"]
        + s["flight_penalty_fuel_kg"]
    )
    flown = s["all_movements_ground_fuel_kg"]
    assert flown["all_conventional"] - flown["as_flown"] == pytest.approx(
        s["ground_fuel_kg"]["conventional_twin"] - s["ground_fuel_kg"]["ets"]
    )
    assert s["cost_balance_usd"] == pytest.approx(sum(m.costs.balance_usd for m in day))


def test_ground_run_from_onboard_result():
    result_mod = pytest.importorskip("etaxi_cosim.onboard.result")
    t = np.arange(0.0, 601.0, 1.0)
    eng = np.where(t >= 420, 2 * 0.107, 0.0)  # engines for the last 180 s (warm-up)
    apu = np.where(t < 420, 0.03, 0.0)
    res = result_mod.OnboardResult(
        taxi_time_s=600.0,
        fuel_kg=float(np.sum(eng[:-1] + apu[:-1])),
        fuel_by_source_kg={"apu": float(np.sum(apu[:-1])), "engines": float(np.sum(eng[:-1]))},
        emissions_kg={"co2": 130.0, "co": 1.3, "hc": 0.15, "nox": 0.25},
        emissions_by_source_kg={},
        coil_temp_max_c=(121.0, 124.5),
        overheated=False,
        engine_start_s=420.0,
        engines_running_s=450.0,
        warmup_achieved_s=180.0,
        max_lateral_error_m=0.1,
        max_longitudinal_error_m=0.5,
        energy_balance_error=0.0,
        energy_j={},
        heat_balance_error=0.0,
        events=(),
        mode="ets",
        phase="out",
        aircraft="A320",
        ets="ETS-1.0",
        lambda_a=1.0,
        mass_kg=67250.0,
        status="ok",
        dt_s=1.0,
        wall_time_s=0.1,
        series={"t_s": t, "fuel_flow_engines_kgps": eng, "fuel_flow_apu_kgps": apu},
    )
    run = inv.ground_run_from_onboard(res, holding_delay_s=40.0)
    assert run.engine_time_s == pytest.approx(180.0)
    assert run.apu_time_s == pytest.approx(420.0)
    assert run.fuel_kg == pytest.approx(res.fuel_kg)
    assert run.warmup_s == 180.0 and run.max_coil_temp_c == 124.5 and run.holding_delay_s == 40
    with pytest.raises(InputError, match="series"):
        import dataclasses

        inv.ground_run_from_onboard(dataclasses.replace(res, series={}), flight="LH1")
