"""The daily schedule: one row per movement (departure or arrival), read and validated.

A schedule is a CSV file with the columns

========================  =================================================================
``flight_id``             flight identifier, unique per kind (``LH1234``)
``aircraft_type``         a type defined in ``fleets/aircraft/`` (``A320``)
``ets``                   an ETS variant in ``fleets/ets/`` (``ETS-1.0``), empty: conventional
``kind``                  ``departure`` or ``arrival``
``time``                  off-block (departure) or landing (arrival): ISO 8601 date-time or
                          time of day (``2026-06-01T06:15:00``, ``06:15``), or seconds of day
``stand``                 stand name of the airport network (``A16``)
``runway``                runway designator in use (``18``, ``25C``)
``flight_length_nm``      great-circle length of the flight leg [NM], > 0
``payload_kg``            payload [kg], >= 0 and not above the type's maximum payload
========================  =================================================================

Invalid rows are reported with their line number and reason (:class:`~etaxi_cosim.errors.InputError`
with ``row`` = the 1-based line of the file) and skipped; the valid rows make the schedule. A
missing column or an unreadable file is an error for the whole file.
"""

from __future__ import annotations

import csv
import datetime as dt
import functools
import io
import math
from collections.abc import Collection, Iterable
from dataclasses import asdict, dataclass, field
from pathlib import Path

from ..errors import InputError
from ..params import FLEETS_DIR, available, read_toml

COLUMNS: tuple[str, ...] = (
    "flight_id",
    "aircraft_type",
    "ets",
    "kind",
    "time",
    "stand",
    "runway",
    "flight_length_nm",
    "payload_kg",
)
KINDS: tuple[str, ...] = ("departure", "arrival")
SECONDS_PER_DAY = 86400.0
#: Latest accepted time: a schedule may run past midnight into the next morning.
MAX_TIME_S = 2 * SECONDS_PER_DAY


@dataclass(frozen=True)
class Movement:
    """One scheduled movement.

    Attributes
    ----------
    flight_id : str
    aircraft_type : str
    ets : str or None
        ETS variant name, ``None`` for a conventional aircraft.
    kind : str
        ``"departure"`` or ``"arrival"``.
    time_s : float
        Off-block (departure) or landing (arrival) time [s of the schedule day].
    stand, runway : str
    flight_length_nm : float
        Flight leg length [NM] (the ETS mass penalty depends on it, thesis 7.2.3).
    payload_kg : float
    line : int
        Line of the source file (0 if generated).
    """

    flight_id: str
    aircraft_type: str
    ets: str | None
    kind: str
    time_s: float
    stand: str
    runway: str
    flight_length_nm: float
    payload_kg: float
    line: int = 0

    @functools.cached_property
    def key(self) -> str:
        """Identifier unique within a schedule: ``<flight_id>-<D|A>`` (computed once: the
        traffic loop asks for it for every aircraft at every step)."""
        return f"{self.flight_id}-{'D' if self.kind == 'departure' else 'A'}"


@dataclass(frozen=True)
class Schedule:
    """Valid movements of a schedule file, in file order, and the rows that were skipped.

    Attributes
    ----------
    movements : tuple of Movement
    errors : tuple of InputError
        One per skipped row, each naming line, flight, field and reason.
    source : str
    """

    movements: tuple[Movement, ...]
    errors: tuple[InputError, ...] = ()
    source: str = ""
    day: dt.date | None = field(default=None, compare=False)

    def __len__(self) -> int:
        return len(self.movements)

    def to_frame(self):
        """The movements as a :class:`pandas.DataFrame` (one row per movement, ``time_s`` in s)."""
        import pandas as pd

        return pd.DataFrame(
            [asdict(m) for m in self.movements], columns=list(Movement.__dataclass_fields__)
        )

    def sorted(self) -> tuple[Movement, ...]:
        """Movements ordered by time, then flight (the order the day is simulated in)."""
        return tuple(sorted(self.movements, key=lambda m: (m.time_s, m.key)))


def parse_time_s(text: str, day: dt.date | None = None) -> tuple[float, dt.date | None]:
    """Seconds of the schedule day from an ISO 8601 date-time, a time of day, or seconds.

    Parameters
    ----------
    text : str
        ``"2026-06-01T06:15:00"``, ``"06:15"``, ``"06:15:30"`` or ``"22500"``.
    day : datetime.date, optional
        Schedule day (date of the first date-time in the file); date-times on later dates count
        from it (a departure at ``T00:30`` the next day is 88,200 s).

    Returns
    -------
    (float, date or None)
        Time [s] and the schedule day (set from ``text`` if it was ``None``).

    >>> parse_time_s("06:15")[0]
    22500.0
    >>> parse_time_s("2026-06-02T00:30:00", dt.date(2026, 6, 1))[0]
    88200.0
    """
    text = text.strip()
    if not text:
        raise ValueError("empty")
    try:
        value = float(text)
    except ValueError:
        pass
    else:
        if not math.isfinite(value):
            raise ValueError(f"not a finite number of seconds: {text!r}")
        return value, day
    if "T" in text or " " in text or len(text) == 10:
        stamp = dt.datetime.fromisoformat(text)
        if day is None:
            day = stamp.date()
        midnight = dt.datetime.combine(day, dt.time(0), tzinfo=stamp.tzinfo)
        return (stamp - midnight).total_seconds(), day
    clock = dt.time.fromisoformat(text)
    return clock.hour * 3600.0 + clock.minute * 60.0 + clock.second + clock.microsecond * 1e-6, day


def format_time(time_s: float, day: dt.date | None = None) -> str:
    """ISO 8601 text of a schedule time (date-time if ``day`` is given, else ``HH:MM:SS``)."""
    whole = int(round(time_s))
    if day is not None:
        return (dt.datetime.combine(day, dt.time(0)) + dt.timedelta(seconds=whole)).isoformat()
    h, rem = divmod(whole, 3600)
    return f"{h:02d}:{rem // 60:02d}:{rem % 60:02d}"


def max_payload_kg(aircraft_type: str, root: Path | None = None) -> float | None:
    """Maximum payload of a type from ``fleets/aircraft/<type>.toml`` ``[mass] max_payload_kg``."""
    path = (root or FLEETS_DIR) / "aircraft" / f"{aircraft_type}.toml"
    try:
        value = read_toml(path).get("mass", {}).get("max_payload_kg")
    except InputError:
        return None
    return float(value) if isinstance(value, (int, float)) else None


def _number(text: str, field_name: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"'{text}' is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"'{text}' is not finite")
    return value


def _row_movement(
    row: dict[str, str],
    line: int,
    day: dt.date | None,
    *,
    source: str,
    aircraft_types: Collection[str],
    ets_variants: Collection[str],
    stands: Collection[str] | None,
    runways: Collection[str] | None,
    payload_limits: dict[str, float | None],
) -> tuple[Movement, dt.date | None]:
    """One CSV row to a Movement; :class:`InputError` naming the first wrong field."""
    flight = (row.get("flight_id") or "").strip()

    def bad(reason: str, fld: str) -> InputError:
        return InputError(reason, source=source, row=line, field=fld, flight=flight or None)

    if not flight:
        raise bad("empty flight_id", "flight_id")
    ac = (row.get("aircraft_type") or "").strip()
    if ac not in aircraft_types:
        raise bad(
            f"unknown aircraft type '{ac}'; known: {', '.join(sorted(aircraft_types))}",
            "aircraft_type",
        )
    ets = (row.get("ets") or "").strip() or None
    if ets is not None and ets not in ets_variants:
        raise bad(
            f"unknown ETS variant '{ets}'; known: {', '.join(sorted(ets_variants)) or 'none'}",
            "ets",
        )
    kind = (row.get("kind") or "").strip().lower()
    if kind not in KINDS:
        raise bad(f"kind must be departure or arrival, got '{kind}'", "kind")
    try:
        time_s, day = parse_time_s(row.get("time") or "", day)
    except ValueError as exc:
        raise bad(f"time is not ISO 8601 or seconds of day ({exc})", "time") from None
    if not 0.0 <= time_s < MAX_TIME_S:
        raise bad(f"time {time_s:.0f} s outside the schedule day (0 to 172800 s)", "time")
    stand = (row.get("stand") or "").strip()
    if not stand or (stands is not None and stand not in stands):
        raise bad(f"unknown stand '{stand}' at this airport", "stand")
    runway = (row.get("runway") or "").strip().upper()
    if not runway or (runways is not None and runway not in runways):
        known = f"; known: {', '.join(sorted(runways))}" if runways is not None else ""
        raise bad(f"unknown runway '{runway}'{known}", "runway")
    try:
        length_nm = _number(row.get("flight_length_nm") or "", "flight_length_nm")
    except ValueError as exc:
        raise bad(str(exc), "flight_length_nm") from None
    if length_nm <= 0.0:
        raise bad(f"flight length must be > 0 NM, got {length_nm:g}", "flight_length_nm")
    try:
        payload = _number(row.get("payload_kg") or "", "payload_kg")
    except ValueError as exc:
        raise bad(str(exc), "payload_kg") from None
    limit = payload_limits.get(ac)
    if payload < 0.0 or (limit is not None and payload > limit):
        raise bad(f"payload {payload:g} kg outside 0..{limit or 'inf'} kg for {ac}", "payload_kg")
    mov = Movement(flight, ac, ets, kind, time_s, stand, runway, length_nm, payload, line)
    return mov, day


def parse_schedule(
    text: str,
    *,
    source: str = "<schedule>",
    stands: Collection[str] | None = None,
    runways: Collection[str] | None = None,
    aircraft_types: Collection[str] | None = None,
    ets_variants: Collection[str] | None = None,
    fleets_root: Path | None = None,
) -> Schedule:
    """Parse and validate schedule CSV text.

    Parameters
    ----------
    text : str
        CSV with a header row holding (at least) :data:`COLUMNS`.
    source : str
        Name used in error messages.
    stands, runways : collection of str, optional
        Names the airport knows (from its network metadata); ``None`` skips that check.
    aircraft_types, ets_variants : collection of str, optional
        Defaults: the files in ``fleets/aircraft/`` and ``fleets/ets/``.

    Returns
    -------
    Schedule
        Valid movements; ``errors`` lists every skipped row with its line number.

    Raises
    ------
    InputError
        No header, or a required column missing (the file cannot be read at all).
    """
    aircraft_types = set(
        aircraft_types if aircraft_types is not None else available("aircraft", fleets_root)
    )
    ets_variants = set(ets_variants if ets_variants is not None else available("ets", fleets_root))
    payload_limits = {t: max_payload_kg(t, fleets_root) for t in aircraft_types}
    reader = csv.DictReader(io.StringIO(text, newline=""))
    header = [h.strip() for h in (reader.fieldnames or [])]
    if not header:
        raise InputError("empty schedule (no header row)", source=source, row=1)
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise InputError(f"missing column(s): {', '.join(missing)}", source=source, row=1)
    reader.fieldnames = header
    movements: list[Movement] = []
    errors: list[InputError] = []
    seen: dict[tuple[str, str], int] = {}
    day: dt.date | None = None
    for row in reader:
        line = reader.line_num
        if all(not (v or "").strip() for k, v in row.items() if k is not None):
            continue  # blank line
        if None in row:
            errors.append(InputError("more fields than columns", source=source, row=line))
            continue
        try:
            mov, day = _row_movement(
                row,
                line,
                day,
                source=source,
                aircraft_types=aircraft_types,
                ets_variants=ets_variants,
                stands=stands,
                runways=runways,
                payload_limits=payload_limits,
            )
        except InputError as exc:
            errors.append(exc)
            continue
        previous = seen.get((mov.flight_id, mov.kind))
        if previous is not None:
            errors.append(
                InputError(
                    f"duplicate {mov.kind} of this flight (first on line {previous})",
                    source=source,
                    row=line,
                    field="flight_id",
                    flight=mov.flight_id,
                )
            )
            continue
        seen[(mov.flight_id, mov.kind)] = line
        movements.append(mov)
    return Schedule(tuple(movements), tuple(errors), source, day)


def read_schedule(path: str | Path, **names) -> Schedule:
    """Read and validate a schedule file; see :func:`parse_schedule` for ``names``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError as exc:
        raise InputError("schedule file not found", source=str(path)) from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read schedule: {exc}", source=str(path)) from exc
    return parse_schedule(text, source=str(path), **names)


def schedule_csv(movements: Iterable[Movement], day: dt.date | None = None) -> str:
    """CSV text of movements (times as ISO 8601 if ``day`` is given, else ``HH:MM:SS``)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for m in movements:
        writer.writerow(
            [
                m.flight_id,
                m.aircraft_type,
                m.ets or "",
                m.kind,
                format_time(m.time_s, day),
                m.stand,
                m.runway,
                f"{m.flight_length_nm:.0f}",
                f"{m.payload_kg:.0f}",
            ]
        )
    return out.getvalue()


def write_schedule(
    movements: Iterable[Movement], path: str | Path, day: dt.date | None = None
) -> Path:
    """Write movements as a schedule CSV file (see :func:`schedule_csv`)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(schedule_csv(movements, day), encoding="utf-8")
    return path
