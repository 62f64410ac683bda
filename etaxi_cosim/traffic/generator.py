"""A seeded synthetic day of narrow-body traffic at a hub airport.

The day is built from aircraft *rotations* (an arrival, a turnaround at a stand, a departure)
plus night-stoppers (a morning departure of an aircraft parked overnight, an evening arrival that
stays). Arrivals come in banks (hub waves) over a base level of point-to-point traffic;
departures follow their arrival after the type's minimum turnaround plus a random extra time, so
the departure waves trail the arrival waves by about an hour, as at a hub. Stands are assigned so
that no two aircraft occupy one stand at once (with a buffer either side); arrival runways keep a
minimum landing interval. The runway configuration in use is a table per airport (the most
common one), reduced to the runways the airport's network has.

All figures below that are not measured data say ``assumed`` and why; EDDF's day of about 1,400
movements (Fraport traffic figures: about 1,300-1,500 movements on a busy day) is the default.
"""

from __future__ import annotations

import warnings
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import available
from .schedule import Movement, max_payload_kg

#: Aircraft type mix of a narrow-body day (assumed: share typical of a European hub's
#: narrow-body fleet, A320 family dominant).
DEFAULT_MIX: Mapping[str, float] = {"A320": 0.40, "A321": 0.25, "A319": 0.20, "B738": 0.15}

#: Minimum turnaround (on-block to off-block) per type [s] (assumed: airline ground-handling
#: minimum turnaround times for narrow-bodies, 35-50 min).
MIN_TURNAROUND_S: Mapping[str, float] = {
    "A319": 2400.0,
    "A320": 2700.0,
    "A321": 3000.0,
    "B738": 2700.0,
}

#: Fallback maximum payload [kg] where a type file gives none (assumed: manufacturer data,
#: rounded).
FALLBACK_MAX_PAYLOAD_KG: Mapping[str, float] = {
    "A319": 15000.0,
    "A320": 16500.0,
    "A321": 22000.0,
    "B738": 20000.0,
}


@dataclass(frozen=True)
class RunwayConfig:
    """Runway configuration in use: which runways take arrivals and which departures."""

    arrivals: tuple[str, ...]
    departures: tuple[str, ...]
    source: str = ""
    arrival_weights: tuple[float, ...] | None = None
    departure_weights: tuple[float, ...] | None = None

    def weights(self, kind: str) -> np.ndarray:
        """Shares of the runways for ``kind`` ("arrival" | "departure"), normalised."""
        names = self.arrivals if kind == "arrival" else self.departures
        w = self.arrival_weights if kind == "arrival" else self.departure_weights
        if w is None or len(w) != len(names):
            w = (1.0,) * len(names)
        a = np.asarray(w, dtype=float)
        return a / a.sum()


#: Most common configuration per airport (assumed from the airports' published runway use:
#: EDDF west operation BR25 with runway 18 departures only; EHAM south-west flow; EGLL westerly;
#: GCLP north-east flow).
RUNWAY_CONFIGS: Mapping[str, RunwayConfig] = {
    "EDDF": RunwayConfig(
        ("25L", "25R", "25C"),
        ("18", "25C"),
        "assumed: BR25 west operation; 25C mixed mode takes the smaller share",
        (0.42, 0.43, 0.15),
        (0.8, 0.2),
    ),
    "EHAM": RunwayConfig(("18R", "06"), ("24", "18L", "36L"), "assumed: south-west flow"),
    "EGLL": RunwayConfig(("27L", "27R"), ("27R", "27L"), "assumed: westerly, mixed"),
    "GCLP": RunwayConfig(("03L", "03R"), ("03R", "03L"), "assumed: north-east flow"),
}

#: Movements of a typical busy day (assumed: published daily movement figures, rounded).
DEFAULT_MOVEMENTS: Mapping[str, int] = {"EDDF": 1400, "EHAM": 1300, "EGLL": 1300, "GCLP": 300}

#: Airlines and their share (assumed: hub carrier dominant); flight numbers are synthetic.
AIRLINES: tuple[tuple[str, float], ...] = (
    ("LH", 0.55),
    ("EW", 0.10),
    ("DE", 0.08),
    ("U2", 0.07),
    ("FR", 0.06),
    ("TK", 0.05),
    ("OS", 0.05),
    ("SN", 0.04),
)

OPEN_S = 5.0 * 3600.0  #: first movement (EDDF night curfew 23:00-05:00)
CLOSE_S = 23.0 * 3600.0  #: last movement
TAXI_IN_ESTIMATE_S = 600.0  #: landing to on-block, for stand planning (assumed)
STAND_BUFFER_S = 600.0  #: free time kept on a stand between two aircraft (assumed)
MIN_LANDING_INTERVAL_S = 100.0  #: per arrival runway (assumed: ~2.5 NM at 140 kt, medium/medium)
ARRIVAL_BANKS_H = (5.9, 7.6, 9.4, 11.2, 13.0, 14.8, 16.6, 18.4, 20.2)  #: hub wave centres (assumed)
BANK_SPREAD_S = 1200.0  #: standard deviation of a bank (assumed)
BANKED_SHARE = 0.65  #: share of rotations arriving in banks (assumed)
NIGHT_STOP_SHARE = 0.12  #: share of movements by aircraft that stay overnight (assumed)


def runway_config(
    icao: str, runways: Collection[str], in_use: RunwayConfig | None = None
) -> RunwayConfig:
    """The configuration in use at ``icao``, reduced to the runways the network has.

    Order of preference: the table :data:`RUNWAY_CONFIGS` (with runway shares), then
    ``in_use`` (e.g. the network metadata's runways in use), then every runway of the network
    in mixed mode (stated as the source).
    """
    have = set(runways)
    for cfg in (RUNWAY_CONFIGS.get(icao.upper()), in_use):
        if cfg is None:
            continue
        arr = tuple(r for r in cfg.arrivals if r in have)
        dep = tuple(r for r in cfg.departures if r in have)
        if arr and dep:
            wa = tuple(
                w for r, w in zip(cfg.arrivals, cfg.weights("arrival"), strict=True) if r in have
            )
            wd = tuple(
                w
                for r, w in zip(cfg.departures, cfg.weights("departure"), strict=True)
                if r in have
            )
            return RunwayConfig(arr, dep, cfg.source, wa, wd)
    if not have:
        raise InputError("the airport has no runways", source=icao)
    names = tuple(sorted(have))
    return RunwayConfig(names, names, "fallback: every runway of the network, mixed mode")


def aircraft_mix(mix: Mapping[str, float] | None = None) -> dict[str, float]:
    """Normalised type mix restricted to types that have a file in ``fleets/aircraft/``."""
    mix = dict(mix or DEFAULT_MIX)
    have = set(available("aircraft"))
    missing = sorted(t for t in mix if t not in have)
    if missing:
        warnings.warn(
            f"aircraft type(s) {', '.join(missing)} have no fleets/aircraft file; left out of the mix",
            stacklevel=2,
        )
    mix = {t: w for t, w in mix.items() if t in have and w > 0}
    if not mix:
        raise InputError("no aircraft type of the mix is defined in fleets/aircraft")
    total = sum(mix.values())
    return {t: w / total for t, w in sorted(mix.items())}


def _arrival_times(rng: np.random.Generator, n: int, lo: float, hi: float) -> np.ndarray:
    """Landing times [s]: banked Gaussian waves over a uniform base, within [lo, hi]."""
    out = np.empty(n)
    banked = rng.random(n) < BANKED_SHARE
    centres = np.array(ARRIVAL_BANKS_H) * 3600.0
    k = rng.integers(0, len(centres), n)
    out[banked] = centres[k[banked]] + rng.normal(0.0, BANK_SPREAD_S, banked.sum())
    out[~banked] = rng.uniform(lo, hi, (~banked).sum())
    return np.clip(out, lo, hi)


def _spread_runway(times: np.ndarray, interval_s: float) -> np.ndarray:
    """Push landing times later so that consecutive ones are at least ``interval_s`` apart."""
    order = np.argsort(times, kind="stable")
    out = times.copy()
    last = -np.inf
    for i in order:
        out[i] = max(out[i], last + interval_s)
        last = out[i]
    return out


@dataclass
class _Rotation:
    aircraft_type: str
    ets: str | None
    airline: str
    arrival_s: float | None  # landing
    departure_s: float | None  # off-block
    on_block_s: float
    off_block_s: float
    stand: str = ""


def generate_day(
    icao: str,
    stands: Sequence[str],
    runways: Collection[str],
    *,
    seed: int = 0,
    movements: int | None = None,
    mix: Mapping[str, float] | None = None,
    ets_share: float = 0.0,
    ets_variant: str = "ETS-1.0",
    config: RunwayConfig | None = None,
) -> list[Movement]:
    """A synthetic day of movements at ``icao``, deterministic for ``seed``.

    Parameters
    ----------
    icao : str
        Airport code (selects the runway configuration and default day size).
    stands : sequence of str
        Stand names of the airport network.
    runways : collection of str
        Runway designators of the network.
    seed : int
        Random seed; the same seed and inputs give the same day.
    movements : int, optional
        Number of movements (default: :data:`DEFAULT_MOVEMENTS` of the airport, else 600).
    mix : mapping, optional
        Aircraft type shares (default :data:`DEFAULT_MIX`).
    ets_share : float
        Fraction of aircraft (rotations) fitted with ``ets_variant``.
    config : RunwayConfig, optional
        Runway use; default :func:`runway_config`.

    Returns
    -------
    list of Movement
        Sorted by time. Exactly ``movements`` long unless the stands cannot hold that many
        aircraft (then as many as fit, with a warning).
    """
    if not stands:
        raise InputError("the airport has no stands", source=icao)
    n_total = int(movements if movements is not None else DEFAULT_MOVEMENTS.get(icao.upper(), 600))
    if n_total < 1:
        raise InputError("movements must be >= 1", field="movements")
    if not 0.0 <= ets_share <= 1.0:
        raise InputError("ets share must be within 0..1", field="ets_share")
    if ets_share > 0 and ets_variant not in available("ets"):
        raise InputError(f"unknown ETS variant '{ets_variant}'", field="ets")
    cfg = config or runway_config(icao, runways)
    types_w = aircraft_mix(mix)
    rng = np.random.default_rng(seed)
    type_names = list(types_w)
    type_p = np.array([types_w[t] for t in type_names])
    air_names = [a for a, _ in AIRLINES]
    air_p = np.array([w for _, w in AIRLINES])
    air_p /= air_p.sum()

    n_night = int(round(NIGHT_STOP_SHARE * n_total / 2.0))  # morning departures = evening arrivals
    n_rot = (n_total - 2 * n_night) // 2
    extra_arrival = (n_total - 2 * n_night) % 2

    def new(kind_arr: float | None, kind_dep: float | None) -> _Rotation:
        ac = type_names[rng.choice(len(type_names), p=type_p)]
        ets = ets_variant if rng.random() < ets_share else None
        al = air_names[rng.choice(len(air_names), p=air_p)]
        return _Rotation(ac, ets, al, kind_arr, kind_dep, 0.0, 0.0)

    rotations: list[_Rotation] = []
    # turnarounds: arrival, minimum turnaround + extra, departure before closing
    tries = 0
    n_spare = n_rot + max(3, n_rot // 25)  # spares replace rotations lost to the closing time
    while len(rotations) < n_spare and tries < 20 * n_spare + 100:
        tries += 1
        t_arr = float(_arrival_times(rng, 1, OPEN_S + 600.0, CLOSE_S - 5400.0)[0])
        r = new(t_arr, None)
        on_block = t_arr + TAXI_IN_ESTIMATE_S
        t_dep = on_block + MIN_TURNAROUND_S[r.aircraft_type] + float(rng.gamma(2.0, 900.0))
        if t_dep > CLOSE_S - 300.0:
            continue
        r.departure_s, r.on_block_s, r.off_block_s = t_dep, on_block, t_dep
        rotations.append(r)
    for _ in range(n_night):  # aircraft parked overnight, first wave out
        t_dep = float(np.clip(rng.normal(6.6 * 3600.0, 2700.0), OPEN_S + 300.0, 9.5 * 3600.0))
        r = new(None, t_dep)
        r.on_block_s, r.off_block_s = -np.inf, t_dep
        rotations.append(r)
    for _ in range(n_night + extra_arrival):  # last wave in, staying overnight
        t_arr = float(np.clip(rng.normal(21.8 * 3600.0, 1800.0), 19 * 3600.0, CLOSE_S - 60.0))
        r = new(t_arr, None)
        r.on_block_s, r.off_block_s = t_arr + TAXI_IN_ESTIMATE_S, np.inf
        rotations.append(r)

    # arrival runways and minimum landing intervals
    arr_idx = [i for i, r in enumerate(rotations) if r.arrival_s is not None]
    arr_rwy = rng.choice(len(cfg.arrivals), size=len(arr_idx), p=cfg.weights("arrival"))
    for k in range(len(cfg.arrivals)):
        sel = [arr_idx[j] for j in np.flatnonzero(arr_rwy == k)]
        times = _spread_runway(
            np.array([rotations[i].arrival_s for i in sel]), MIN_LANDING_INTERVAL_S
        )
        for i, t in zip(sel, times, strict=True):
            r = rotations[i]
            shift = t - r.arrival_s
            r.arrival_s = float(t)
            r.on_block_s += shift
            if r.departure_s is not None:  # keep the turnaround: departure moves as well
                r.departure_s += shift
                r.off_block_s += shift
    rot_rwy = dict(zip(arr_idx, (cfg.arrivals[k] for k in arr_rwy), strict=True))
    keep = [
        i
        for i, r in enumerate(rotations)
        if (r.departure_s is None or r.departure_s < CLOSE_S)
        and (r.arrival_s is None or r.arrival_s < CLOSE_S)
    ]

    # stands: interval assignment without overlaps, earliest occupancy first
    free_at = {s: -np.inf for s in stands}
    stand_names = list(stands)
    placed: list[int] = []
    for i in sorted(keep, key=lambda i: (rotations[i].on_block_s, i)):
        r = rotations[i]
        free = [s for s in stand_names if free_at[s] + STAND_BUFFER_S <= r.on_block_s]
        if not free:
            continue
        s = free[int(rng.integers(0, len(free)))]
        r.stand = s
        free_at[s] = r.off_block_s
        placed.append(i)

    # trim the spares: drop the last-placed full rotations (a night-stop for an odd excess)
    def size(i: int) -> int:
        return len(_t(rotations[i]))

    excess = sum(size(i) for i in placed) - n_total
    for want in (2, 1):
        for i in sorted(placed, reverse=True):
            if excess >= want and size(i) == want:
                placed.remove(i)
                excess -= want
    if excess < 0:
        warnings.warn(
            f"{icao}: {-excess} movements found no free stand or slot; the day is smaller",
            stacklevel=2,
        )

    out: list[Movement] = []
    numbers: dict[str, int] = {}
    for i in sorted(placed, key=lambda i: (min(_t(rotations[i])), i)):
        r = rotations[i]
        limit = max_payload_kg(r.aircraft_type) or FALLBACK_MAX_PAYLOAD_KG.get(
            r.aircraft_type, 15000.0
        )
        length_nm = float(np.clip(rng.lognormal(np.log(550.0), 0.55), 150.0, 2500.0))
        load = float(rng.uniform(0.55, 0.95))
        for kind, t in (("arrival", r.arrival_s), ("departure", r.departure_s)):
            if t is None:
                continue
            numbers[r.airline] = numbers.get(r.airline, 100) + 1
            rwy = (
                rot_rwy[i]
                if kind == "arrival"
                else cfg.departures[
                    int(rng.choice(len(cfg.departures), p=cfg.weights("departure")))
                ]
            )
            out.append(
                Movement(
                    flight_id=f"{r.airline}{numbers[r.airline]}",
                    aircraft_type=r.aircraft_type,
                    ets=r.ets,
                    kind=kind,
                    time_s=float(np.round(t)),
                    stand=r.stand,
                    runway=rwy,
                    flight_length_nm=round(length_nm),
                    payload_kg=round(load * limit, -1),
                )
            )
    out.sort(key=lambda m: (m.time_s, m.key))
    return out


def _t(r: _Rotation) -> list[float]:
    return [t for t in (r.arrival_s, r.departure_s) if t is not None]


def stand_occupancy(movements: Sequence[Movement]) -> dict[str, list[tuple[float, float]]]:
    """Per stand, the intervals (on-block estimate, off-block) [s] the schedule implies.

    An arrival occupies its stand from landing + :data:`TAXI_IN_ESTIMATE_S` until the next
    departure from that stand (or the end of the day); a departure without an earlier arrival
    occupies it from the start of the day.
    """
    by_stand: dict[str, list[Movement]] = {}
    for m in movements:
        by_stand.setdefault(m.stand, []).append(m)
    out: dict[str, list[tuple[float, float]]] = {}
    for stand, ms in by_stand.items():
        ms = sorted(
            ms, key=lambda m: m.time_s + (TAXI_IN_ESTIMATE_S if m.kind == "arrival" else 0.0)
        )
        intervals = []
        start: float | None = None
        for m in ms:
            if m.kind == "arrival":
                if start is not None:  # the stand was still occupied: open interval
                    intervals.append((start, np.inf))
                start = m.time_s + TAXI_IN_ESTIMATE_S
            else:
                intervals.append((start if start is not None else -np.inf, m.time_s))
                start = None
        if start is not None:
            intervals.append((start, np.inf))
        out[stand] = intervals
    return out
