"""Schedule reading/validation and the synthetic day generator."""

from __future__ import annotations

import datetime as dt

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.traffic.generator import (
    MIN_LANDING_INTERVAL_S,
    STAND_BUFFER_S,
    generate_day,
    runway_config,
    stand_occupancy,
)
from etaxi_cosim.traffic.schedule import (
    COLUMNS,
    parse_schedule,
    parse_time_s,
    read_schedule,
    schedule_csv,
)

STANDS = [f"S{i}" for i in range(120)]
RUNWAYS = ["18", "36", "07C", "25C", "07R", "25L", "07L", "25R"]

GOOD = "LH100,A320,,departure,06:15,S1,18,500,15000"
HEADER = ",".join(COLUMNS)


def _parse(*rows: str):
    return parse_schedule(
        "\n".join([HEADER, *rows]) + "\n", source="t.csv", stands=STANDS, runways=RUNWAYS
    )


def test_valid_row_parses_to_si_units():
    s = _parse(GOOD, "LH101,A321,ETS-1.0,arrival,2026-06-01T07:30:05,S2,25C,800,12000")
    assert s.errors == ()
    a, b = s.movements
    assert (a.time_s, a.ets, a.kind) == (6 * 3600 + 15 * 60, None, "departure")
    assert b.time_s == 7 * 3600 + 30 * 60 + 5 and b.ets == "ETS-1.0" and b.line == 3
    assert s.day == dt.date(2026, 6, 1)


@pytest.mark.parametrize(
    "row, field, words",
    [
        (
            "LH1,A999,,departure,06:00,S1,18,500,1000",
            "aircraft_type",
            "unknown aircraft type 'A999'",
        ),
        ("LH1,A320,ETS-9,departure,06:00,S1,18,500,1000", "ets", "unknown ETS variant 'ETS-9'"),
        ("LH1,A320,,landing,06:00,S1,18,500,1000", "kind", "departure or arrival"),
        ("LH1,A320,,departure,25:99,S1,18,500,1000", "time", "ISO 8601"),
        ("LH1,A320,,departure,06:00,Z9,18,500,1000", "stand", "unknown stand 'Z9'"),
        ("LH1,A320,,departure,06:00,S1,09,500,1000", "runway", "unknown runway '09'"),
        ("LH1,A320,,departure,06:00,S1,18,-5,1000", "flight_length_nm", "> 0"),
        ("LH1,A320,,departure,06:00,S1,18,500,abc", "payload_kg", "not a number"),
        ("LH1,A320,,departure,06:00,S1,18,500,99000", "payload_kg", "outside"),
        (",A320,,departure,06:00,S1,18,500,1000", "flight_id", "empty flight_id"),
    ],
)
def test_invalid_rows_are_reported_with_line_and_skipped(row, field, words):
    s = _parse(GOOD, row, "LH200,A320,,arrival,08:00,S3,25C,500,1000")
    assert [m.flight_id for m in s.movements] == ["LH100", "LH200"]  # the batch goes on
    (err,) = s.errors
    assert err.row == 3 and err.field == field  # line 3 of the file (header is line 1)
    assert words in str(err) and "row 3" in str(err)


def test_duplicate_flight_and_ragged_row_are_errors():
    s = _parse(GOOD, GOOD, "LH300,A320,,arrival,08:00,S3,25C,500,1000,extra")
    assert len(s.movements) == 1
    assert [e.row for e in s.errors] == [3, 4]
    assert "first on line 2" in str(s.errors[0])


def test_missing_column_is_a_file_error(tmp_path):
    p = tmp_path / "bad.csv"
    p.write_text("flight_id,aircraft_type\nLH1,A320\n")
    with pytest.raises(InputError, match="missing column"):
        read_schedule(p)
    with pytest.raises(InputError, match="not found"):
        read_schedule(tmp_path / "none.csv")


def test_time_formats():
    assert parse_time_s("3600")[0] == 3600.0
    assert parse_time_s("23:59:59")[0] == 86399.0
    t, day = parse_time_s("2026-06-02T00:30:00", dt.date(2026, 6, 1))
    assert t == 88200.0 and day == dt.date(2026, 6, 1)


def _day(seed: int, n: int = 400):
    return generate_day("EDDF", STANDS, RUNWAYS, seed=seed, movements=n, ets_share=0.5)


def test_generator_is_deterministic_and_counts():
    a, b, c = _day(7), _day(7), _day(8)
    assert a == b
    assert a != c
    assert len(a) == 400
    keys = [m.key for m in a]
    assert len(set(keys)) == len(keys)
    n_dep = sum(m.kind == "departure" for m in a)
    assert abs(n_dep - 200) <= 1  # rotations: one arrival per departure, night-stops balance
    cfg = runway_config("EDDF", RUNWAYS)
    assert {m.runway for m in a if m.kind == "arrival"} <= set(cfg.arrivals)
    assert {m.runway for m in a if m.kind == "departure"} <= set(cfg.departures)
    assert {m.aircraft_type for m in a} == {"A319", "A320", "A321", "B738"}
    assert 0.35 < np.mean([m.ets is not None for m in a]) < 0.65


def test_generator_round_trips_through_the_validator():
    day = _day(3)
    s = parse_schedule(schedule_csv(day), stands=STANDS, runways=RUNWAYS)
    assert s.errors == ()
    assert [(m.key, m.time_s, m.stand) for m in s.movements] == [
        (m.key, m.time_s, m.stand) for m in day
    ]


def test_no_stand_is_double_booked_and_turnarounds_hold():
    stands = [f"S{i}" for i in range(192)]  # EDDF's network has 192 stands
    day = generate_day("EDDF", stands, RUNWAYS, seed=11, movements=1400)
    assert len(day) == 1400
    for stand, intervals in stand_occupancy(day).items():
        iv = sorted(intervals)
        for (a0, a1), (b0, b1) in zip(iv, iv[1:], strict=False):
            assert b0 >= a1 + STAND_BUFFER_S - 1, f"stand {stand}: {a0}-{a1} overlaps {b0}-{b1}"
        for start, end in iv:
            assert end > start
    # landing interval per arrival runway (rounded to 1 s in the file)
    for rwy in {m.runway for m in day if m.kind == "arrival"}:
        t = np.sort([m.time_s for m in day if m.kind == "arrival" and m.runway == rwy])
        assert np.all(np.diff(t) >= MIN_LANDING_INTERVAL_S - 1)


def test_banked_waves_show_in_the_hourly_profile():
    day = generate_day("EDDF", STANDS, RUNWAYS, seed=5, movements=1400)
    arr = np.array([m.time_s for m in day if m.kind == "arrival"])
    counts = np.histogram(arr, bins=np.arange(5, 24, 0.5) * 3600)[0]
    # banks: the busiest half hours carry several times the quietest ones
    assert counts.max() >= 2.5 * max(np.sort(counts)[3], 1)
    assert 5 * 3600 <= min(m.time_s for m in day) and max(m.time_s for m in day) < 23 * 3600


def test_shipped_schedules_validate():
    for name, lo, hi in (("EDDF-synthetic-day.csv", 1300, 1500), ("EDDF-small.csv", 30, 60)):
        path = FLEETS_DIR / "schedules" / name
        s = read_schedule(path)
        assert s.errors == (), s.errors[:3]
        assert lo <= len(s) <= hi
