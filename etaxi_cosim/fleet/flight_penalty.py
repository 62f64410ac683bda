"""Flight-phase block-fuel penalty of the ETS mass (thesis section 7.2.2-7.2.4, eqs. 7.1-7.2).

The extra mass of an on-board electric taxi system has to be carried on every leg. This module

1. flies a generic gate-to-gate mission (take-off roll, climb, cruise, descent to touch-down) with
   the ``openap`` performance model: trajectory from ``openap.gen.FlightGenerator`` (WRAP
   kinematic model, no noise), fuel flow from ``openap.FuelFlow.enroute`` (drag polar + ICAO
   engine fuel-flow model) at the current mass, integrated in time while the mass decreases;
2. finds the mission block fuel iteratively as in section 7.2.2: the aircraft takes off with the
   block fuel, a reserve of 5 % of the block fuel and a fixed alternate fuel (AEA rule);
3. fits, per aircraft type, the functional form of eq. (7.1) to the increase of block fuel per
   nautical mile caused by an added mass, and keeps the zero-added-mass block fuel ``MF_0(FL)``
   as an interpolation table (eq. 7.2);
4. stores the fit in ``fleets/flight_penalty/<TYPE>.toml`` (coefficients, grid, residuals, source)
   and evaluates it vectorised: penalty per leg, payload-reduction case (section 7.4.2) and the
   break-even flight length for a given ground fuel saving (section 7.2.4).

Every data file OpenAP reads here (aircraft, drag polar, engine, fuel model, WRAP kinematic
tables) ships inside the ``openap`` wheel; nothing is fetched at run time.

Units: SI inside, except where the thesis's fit is defined in nautical miles (flight length
``FL`` [NM]) and kilograms (added weight ``AW`` [kg], ``ΔSMF`` [kg/NM]); names carry units.
"""

from __future__ import annotations

import argparse
import dataclasses
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..errors import InputError, SimulationError
from ..params import FLEETS_DIR, from_mapping, load_section, read_toml

#: metres per nautical mile
M_PER_NM = 1852.0
#: feet per metre
FT_PER_M = 1.0 / 0.3048
#: (ft/min) per (m/s)
FPM_PER_MPS = 60.0 / 0.3048
#: knots per (m/s)
KT_PER_MPS = 3600.0 / 1852.0

FIT_DIR_NAME = "flight_penalty"


# --------------------------------------------------------------------------------------------
# parameter records
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class AircraftIdentity:
    """``[identity]`` of ``fleets/aircraft/<TYPE>.toml`` (the keys this module reads)."""

    name: str
    openap_type: str
    engine_type: str
    engine_count: int
    source: str = ""


@dataclass(frozen=True)
class AircraftMass:
    """``[mass]`` of ``fleets/aircraft/<TYPE>.toml`` [kg]."""

    oew_kg: float
    mtow_kg: float
    max_payload_kg: float
    max_fuel_kg: float
    taxi_mass_kg: float
    source: str = ""


@dataclass(frozen=True)
class MissionSpec:
    """The generic mission of section 7.2.2.

    Attributes
    ----------
    baseline_payload_kg : float
        Payload of the baseline mission (thesis: 15,000 kg for the A320, i.e. 10/11 of the
        16,500 kg maximum payload; other types keep that fraction).
    reserve_fraction : float
        Reserve fuel as a fraction of the block fuel (AEA: 5 %).
    alternate_fuel_kg : float
        Alternate fuel carried (thesis: 2,300 kg).
    cruise_mach : float
        Cruise Mach number (OpenAP WRAP default of the type when ``nan``).
    cruise_alt_ft : float
        Cruise altitude [ft] (OpenAP WRAP default of the type when ``nan``). Missions too
        short for a climb to it cruise at the highest flight level that fits.
    dt_climb_s, dt_cruise_s : float
        Integration step in climb/descent and in cruise [s].
    """

    baseline_payload_kg: float
    reserve_fraction: float = 0.05
    alternate_fuel_kg: float = 2300.0
    cruise_mach: float = float("nan")
    cruise_alt_ft: float = float("nan")
    dt_climb_s: float = 10.0
    dt_cruise_s: float = 60.0
    source: str = "thesis section 7.2.2 (baseline payload, 5 % reserve, 2,300 kg alternate)"


@dataclass(frozen=True)
class FlightProfile:
    """A flown trajectory sampled for fuel integration (arrays of equal length).

    Attributes
    ----------
    dt_s : array [s]       duration of each sample interval
    tas_mps : array [m/s]  true airspeed
    alt_m : array [m]      altitude
    vs_mps : array [m/s]   vertical speed
    acc_mps2 : array [m/s^2] along-track acceleration
    flight_length_m : float  ground distance from brake release to touch-down
    cruise_alt_ft : float  cruise altitude actually flown
    """

    dt_s: np.ndarray
    tas_mps: np.ndarray
    alt_m: np.ndarray
    vs_mps: np.ndarray
    acc_mps2: np.ndarray
    flight_length_m: float
    cruise_alt_ft: float

    @property
    def flight_time_s(self) -> float:
        return float(np.sum(self.dt_s))


# --------------------------------------------------------------------------------------------
# mission simulation with OpenAP
# --------------------------------------------------------------------------------------------
@lru_cache(maxsize=32)
def _generator(openap_type: str):
    from openap.gen import FlightGenerator

    return FlightGenerator(ac=openap_type, random_seed=0)


@lru_cache(maxsize=32)
def _fuel_flow(openap_type: str, engine_type: str):
    import openap

    return openap.FuelFlow(ac=openap_type, eng=engine_type)


def _segment_arrays(df, dt_s: float) -> tuple[np.ndarray, ...]:
    """(dt, v, h, vs, acc) of one FlightGenerator segment; acc from the speed increments."""
    v = df["v"].to_numpy(dtype=float)
    h = df["h"].to_numpy(dtype=float)
    vs = df["vs"].to_numpy(dtype=float)
    acc = np.zeros_like(v)
    acc[:-1] = np.diff(v) / dt_s
    return np.full(v.shape, dt_s), v, h, vs, acc


def mission_profile(openap_type: str, flight_length_nm: float, spec: MissionSpec) -> FlightProfile:
    """Generic climb-cruise-descent mission of a given length (thesis Figure 7.3).

    The climb and descent come from ``openap.gen.FlightGenerator`` with the type's WRAP
    defaults; the cruise fills the remaining distance at constant Mach and altitude, so a
    longer flight differs only by a longer cruise (as in section 7.2.2). If the flight is
    too short to climb to the cruise altitude, the highest flight level (1,000 ft steps) whose
    climb and descent fit is flown instead.

    Parameters
    ----------
    openap_type : str
        OpenAP aircraft code (``"a320"``).
    flight_length_nm : float
        Ground distance from brake release to touch-down [NM].
    spec : MissionSpec

    Returns
    -------
    FlightProfile
    """
    if not np.isfinite(flight_length_nm) or flight_length_nm <= 0:
        raise InputError(
            f"flight length must be a positive number of NM, got {flight_length_nm!r}",
            field="flight_length_nm",
        )
    gen = _generator(openap_type)
    mach = spec.cruise_mach if np.isfinite(spec.cruise_mach) else gen.wrap.cruise_mach()["default"]
    alt0 = (
        spec.cruise_alt_ft
        if np.isfinite(spec.cruise_alt_ft)
        else gen.wrap.cruise_alt()["default"] * 1000.0 * FT_PER_M
    )
    total_m = flight_length_nm * M_PER_NM
    dtc = spec.dt_climb_s
    for alt_ft in np.arange(np.round(alt0, -2), 4999.0, -1000.0):
        cl = gen.climb(dt=dtc, alt_cr=alt_ft, mach_const_cl=mach)
        de = gen.descent(dt=dtc, alt_cr=alt_ft, mach_const_de=mach)
        s_cl = float(cl["s"].iloc[-1])
        s_de = float(de["s"].iloc[-1])
        if s_cl + s_de <= total_m:
            break
    else:
        raise InputError(
            f"flight length {flight_length_nm:.0f} NM is too short for a climb to 5,000 ft and "
            "descent",
            field="flight_length_nm",
        )
    parts = [_segment_arrays(cl, dtc)]
    cruise_m = total_m - s_cl - s_de
    if cruise_m > 0:
        v_cr = float(cl["v"].iloc[-1])
        h_cr = float(cl["h"].iloc[-1])
        t_cr = cruise_m / v_cr
        n = max(1, int(np.ceil(t_cr / spec.dt_cruise_s)))
        dt = np.full(n, t_cr / n)
        parts.append((dt, np.full(n, v_cr), np.full(n, h_cr), np.zeros(n), np.zeros(n)))
    parts.append(_segment_arrays(de, dtc))
    dt_s, v, h, vs, acc = (np.concatenate(x) for x in zip(*parts, strict=True))
    # the last sample of each generator segment ends the segment: no time is spent in it
    return FlightProfile(
        dt_s=dt_s,
        tas_mps=v,
        alt_m=h,
        vs_mps=vs,
        acc_mps2=acc,
        flight_length_m=total_m,
        cruise_alt_ft=float(alt_ft),
    )


def trip_fuel_kg(
    profile: FlightProfile, openap_type: str, engine_type: str, takeoff_mass_kg: np.ndarray
) -> np.ndarray:
    """Fuel burnt along ``profile`` for each take-off mass (vectorised over masses).

    Explicit time marching: at each sample the OpenAP fuel flow ``FuelFlow.enroute(mass, tas,
    alt, vs, acc)`` [kg/s] at the current mass is burnt for the sample's duration and the mass
    is reduced accordingly.

    Parameters
    ----------
    profile : FlightProfile
    openap_type, engine_type : str
        OpenAP aircraft code and engine name (ICAO engine databank, as shipped in openap).
    takeoff_mass_kg : array [kg]

    Returns
    -------
    array [kg]
        Trip fuel from brake release to touch-down, same shape as ``takeoff_mass_kg``.
    """
    ff = _fuel_flow(openap_type, engine_type)
    m0 = np.atleast_1d(np.asarray(takeoff_mass_kg, dtype=float))
    mass = m0.copy()
    tas_kt = profile.tas_mps * KT_PER_MPS
    alt_ft = profile.alt_m * FT_PER_M
    vs_fpm = profile.vs_mps * FPM_PER_MPS
    # Ground rolls: OpenAP's clean drag polar is singular at low airspeed, so the take-off roll
    # (before the first airborne sample) burns take-off fuel flow (FuelFlow.takeoff, full
    # throttle) and the landing roll (after the last airborne sample) idle fuel flow.
    airborne = np.flatnonzero(profile.alt_m > 0.0)
    if airborne.size == 0:
        raise SimulationError("flight profile never leaves the ground")
    first, last = airborne[0], airborne[-1]
    ff_to = np.asarray(ff.takeoff(tas=np.maximum(tas_kt[:first], 1.0), alt=0.0), dtype=float)
    mass = mass - np.sum(np.atleast_1d(ff_to) * profile.dt_s[:first])
    ff_idle = float(ff.at_thrust(0.0))
    mass = mass - ff_idle * np.sum(profile.dt_s[last + 1 :])
    for k in range(first, last + 1):
        f = ff.enroute(
            mass=mass, tas=tas_kt[k], alt=alt_ft[k], vs=vs_fpm[k], acc=profile.acc_mps2[k]
        )
        mass = mass - np.asarray(f, dtype=float) * profile.dt_s[k]
    if not np.all(np.isfinite(mass)):
        raise SimulationError(f"OpenAP fuel flow not finite for {openap_type}/{engine_type}")
    burn = m0 - mass
    return burn.reshape(np.shape(takeoff_mass_kg)) if np.ndim(takeoff_mass_kg) else burn[0]


def mission_block_fuel_kg(
    aircraft: str,
    flight_length_nm: float,
    added_mass_kg: np.ndarray | float = 0.0,
    spec: MissionSpec | None = None,
    *,
    root: Path | None = None,
    tol_kg: float = 0.5,
    max_iter: int = 30,
) -> np.ndarray:
    """Mission block fuel found iteratively, as in section 7.2.2 (direct OpenAP computation).

    Take-off mass = OEW + baseline payload + added mass + block fuel + reserve
    (``reserve_fraction`` x block fuel) + alternate fuel; the block fuel is iterated until it
    equals the trip fuel burnt with that take-off mass (fixed point, to ``tol_kg``).

    Parameters
    ----------
    aircraft : str
        Type name of ``fleets/aircraft/<TYPE>.toml``.
    flight_length_nm : float [NM]
    added_mass_kg : array [kg]
        Mass added to the baseline mission (ETS mass, extra payload).
    spec : MissionSpec, optional
        Default: :func:`default_mission_spec` of the type.

    Returns
    -------
    array [kg]
        Block fuel, shape of ``added_mass_kg``.
    """
    ident, mass = load_aircraft(aircraft, root=root)
    spec = spec or default_mission_spec(aircraft, root=root)
    aw = np.atleast_1d(np.asarray(added_mass_kg, dtype=float))
    profile = mission_profile(ident.openap_type, flight_length_nm, spec)
    zfw = mass.oew_kg + spec.baseline_payload_kg + aw
    block = np.full_like(aw, 0.0)
    for _ in range(max_iter):
        tow = zfw + spec.alternate_fuel_kg + (1.0 + spec.reserve_fraction) * block
        new = trip_fuel_kg(profile, ident.openap_type, ident.engine_type, tow)
        done = np.max(np.abs(new - block)) < tol_kg
        block = new
        if done:
            break
    else:
        raise SimulationError(
            f"block fuel iteration for {aircraft} at {flight_length_nm} NM did not converge"
        )
    return block.reshape(np.shape(added_mass_kg)) if np.ndim(added_mass_kg) else block[0]


# --------------------------------------------------------------------------------------------
# data loading
# --------------------------------------------------------------------------------------------
def load_aircraft(name: str, root: Path | None = None) -> tuple[AircraftIdentity, AircraftMass]:
    """``[identity]`` and ``[mass]`` of ``fleets/aircraft/<name>.toml``."""
    return (
        load_section("aircraft", name, "identity", AircraftIdentity, root=root),
        load_section("aircraft", name, "mass", AircraftMass, root=root),
    )


def default_mission_spec(aircraft: str, root: Path | None = None) -> MissionSpec:
    """Section 7.2.2 mission for a type: baseline payload 15/16.5 of the maximum payload."""
    _, mass = load_aircraft(aircraft, root=root)
    return MissionSpec(baseline_payload_kg=mass.max_payload_kg * 15000.0 / 16500.0)


@dataclass(frozen=True)
class EtsMass:
    """``[mass]`` of ``fleets/ets/<VARIANT>.toml`` (thesis Table 4.6)."""

    motor_kg_per_lambda: float
    fixed_kg: float
    source: str = ""


@dataclass(frozen=True)
class EtsScaling:
    """``[scaling]`` of ``fleets/ets/<VARIANT>.toml`` (thesis eqs. 4.10-4.15)."""

    lambda_a: float
    source: str = ""


def ets_mass_kg(
    lambda_a: np.ndarray | float, motor_kg_per_lambda: float = 150.0, fixed_kg: float = 300.0
) -> np.ndarray:
    """Total ETS mass (thesis Table 4.6, eq. 4.32): ``fixed + 2 * lambda_A * m_mot0``.

    >>> float(ets_mass_kg(1.0))
    600.0
    """
    return fixed_kg + 2.0 * motor_kg_per_lambda * np.asarray(lambda_a, dtype=float)


def load_ets_mass_kg(variant: str, root: Path | None = None) -> tuple[float, float]:
    """``(lambda_A, total mass [kg])`` of ``fleets/ets/<variant>.toml``."""
    m = load_section("ets", variant, "mass", EtsMass, root=root)
    s = load_section("ets", variant, "scaling", EtsScaling, root=root)
    return s.lambda_a, float(ets_mass_kg(s.lambda_a, m.motor_kg_per_lambda, m.fixed_kg))


# --------------------------------------------------------------------------------------------
# the fit of eqs. (7.1)-(7.2)
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PenaltyFit:
    """Fitted block-fuel model of one aircraft type (eqs. 7.1-7.2).

    ``ΔSMF(AW, FL) = AW (p1 + p2 FL + p3 FL^2) + AW^2 (p4 + p5 FL + p6 FL^2)`` [kg/NM] and
    ``MF(FL, AW) = MF_0(FL) + FL ΔSMF`` [kg], with ``FL`` [NM] and ``AW`` [kg] the mass added to
    the baseline mission. ``MF_0`` is interpolated linearly in the table
    (``mf0_flight_length_nm``, ``mf0_block_fuel_kg``).

    Attributes
    ----------
    aircraft : str
    coefficients : tuple of 6 floats
        ``p1 .. p6`` of eq. (7.1) in kg/NM/kg^i/NM^j.
    baseline_payload_kg : float
    flight_length_range_nm, added_mass_range_kg : (float, float)
        Domain of the fit data.
    mf0_flight_length_nm, mf0_block_fuel_kg : tuple
        Baseline block fuel table.
    rms_residual_kg, max_residual_kg, max_relative_residual : float
        Residual of the fitted penalty ``FL ΔSMF`` against the simulated one over the grid
        (relative: to the simulated penalty, points with penalty > 10 kg).
    source : str
    """

    aircraft: str
    coefficients: tuple[float, ...]
    baseline_payload_kg: float
    flight_length_range_nm: tuple[float, ...]
    added_mass_range_kg: tuple[float, ...]
    mf0_flight_length_nm: tuple[float, ...]
    mf0_block_fuel_kg: tuple[float, ...]
    rms_residual_kg: float
    max_residual_kg: float
    max_relative_residual: float
    mf0_flight_time_s: tuple[float, ...] = ()
    source: str = ""

    def flight_time_s(self, flight_length_nm: np.ndarray | float) -> np.ndarray:
        """Airborne time of the generic mission [s] (table of the fit, linear beyond it)."""
        if len(self.mf0_flight_time_s) != len(self.mf0_flight_length_nm):
            raise InputError(
                "fit has no flight-time table; refit it", source=self.aircraft, field="time"
            )
        fl = np.asarray(flight_length_nm, dtype=float)
        x = np.asarray(self.mf0_flight_length_nm)
        y = np.asarray(self.mf0_flight_time_s)
        slope_lo = (y[1] - y[0]) / (x[1] - x[0])
        slope_hi = (y[-1] - y[-2]) / (x[-1] - x[-2])
        return np.where(
            fl < x[0],
            y[0] + (fl - x[0]) * slope_lo,
            np.where(fl > x[-1], y[-1] + (fl - x[-1]) * slope_hi, np.interp(fl, x, y)),
        )

    def delta_smf_kg_per_nm(
        self, added_mass_kg: np.ndarray | float, flight_length_nm: np.ndarray | float
    ) -> np.ndarray:
        """Increase of block fuel per NM flown, eq. (7.1) [kg/NM] (broadcasts)."""
        p = self.coefficients
        aw = np.asarray(added_mass_kg, dtype=float)
        fl = np.asarray(flight_length_nm, dtype=float)
        return aw * (p[0] + p[1] * fl + p[2] * fl**2) + aw**2 * (p[3] + p[4] * fl + p[5] * fl**2)

    def baseline_block_fuel_kg(self, flight_length_nm: np.ndarray | float) -> np.ndarray:
        """``MF_0(FL)`` [kg] by interpolation of the baseline missions (section 7.2.3)."""
        fl = np.asarray(flight_length_nm, dtype=float)
        x = np.asarray(self.mf0_flight_length_nm)
        y = np.asarray(self.mf0_block_fuel_kg)
        # linear extrapolation beyond the table from its end slopes
        lo = y[0] + (fl - x[0]) * (y[1] - y[0]) / (x[1] - x[0])
        hi = y[-1] + (fl - x[-1]) * (y[-1] - y[-2]) / (x[-1] - x[-2])
        return np.where(fl < x[0], lo, np.where(fl > x[-1], hi, np.interp(fl, x, y)))

    def block_fuel_kg(
        self, flight_length_nm: np.ndarray | float, added_mass_kg: np.ndarray | float = 0.0
    ) -> np.ndarray:
        """Mission block fuel, eq. (7.2): ``MF_0(FL) + FL ΔSMF(AW, FL)`` [kg]."""
        fl = np.asarray(flight_length_nm, dtype=float)
        return self.baseline_block_fuel_kg(fl) + fl * self.delta_smf_kg_per_nm(added_mass_kg, fl)

    def penalty_kg(
        self,
        flight_length_nm: np.ndarray | float,
        ets_mass_kg: np.ndarray | float,
        payload_kg: np.ndarray | float | None = None,
        payload_reduction_kg: np.ndarray | float = 0.0,
    ) -> np.ndarray:
        """Block-fuel increase caused by the ETS mass on one leg [kg] (vectorised).

        ``FL (ΔSMF(AW0 + m_ETS - ΔPL) - ΔSMF(AW0))`` with ``AW0 = payload - baseline payload``
        (section 7.2.4: 16,500 kg payload gives ``AW0`` = 1,500 kg on the A320).

        Parameters
        ----------
        flight_length_nm : array [NM]
        ets_mass_kg : array [kg]
        payload_kg : array [kg], optional
            Payload of the conventional twin; default: the maximum payload implied by the fit's
            baseline (``baseline * 16.5/15``), as in section 7.2.4.
        payload_reduction_kg : array [kg]
            Payload left behind to carry the ETS (section 7.4.2). ``= ets_mass_kg`` is the
            full-payload-reduction case: the gross mass is unchanged and the penalty is zero.
        """
        fl = np.asarray(flight_length_nm, dtype=float)
        pl = self.baseline_payload_kg * 16500.0 / 15000.0 if payload_kg is None else payload_kg
        aw0 = np.asarray(pl, dtype=float) - self.baseline_payload_kg
        added = np.asarray(ets_mass_kg, dtype=float) - np.asarray(payload_reduction_kg, float)
        return fl * (self.delta_smf_kg_per_nm(aw0 + added, fl) - self.delta_smf_kg_per_nm(aw0, fl))

    def break_even_flight_length_nm(
        self,
        ground_fuel_saving_kg: np.ndarray | float,
        ets_mass_kg: np.ndarray | float,
        payload_kg: np.ndarray | float | None = None,
        max_flight_length_nm: float | None = None,
    ) -> np.ndarray:
        """Flight length at which the flight penalty equals the ground saving [NM].

        Solves ``penalty_kg(FL, m) = saving`` by vectorised bisection (the penalty grows
        monotonically with FL, see the tests). Below it the ETS aircraft burns less block fuel
        than its conventional twin (section 7.2, 'break-even flight length'). ``nan`` where the
        saving is not positive; ``inf`` where the saving exceeds the penalty at
        ``max_flight_length_nm`` (default: twice the fit's upper flight length).
        """
        saving = np.asarray(ground_fuel_saving_kg, dtype=float)
        m = np.asarray(ets_mass_kg, dtype=float)
        saving, m = np.broadcast_arrays(saving, m)
        hi_fl = max_flight_length_nm or 2.0 * self.flight_length_range_nm[1]
        lo = np.zeros(saving.shape)
        hi = np.full(saving.shape, float(hi_fl))
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            over = self.penalty_kg(mid, m, payload_kg) > saving
            hi = np.where(over, mid, hi)
            lo = np.where(over, lo, mid)
        out = 0.5 * (lo + hi)
        out = np.where(self.penalty_kg(hi_fl, m, payload_kg) < saving, np.inf, out)
        return np.where(saving > 0, out, np.nan)


def fuel_balance_map_kg(
    fit: PenaltyFit,
    lambda_a: np.ndarray,
    flight_length_nm: np.ndarray,
    ground_fuel_saving_kg: np.ndarray,
    *,
    motor_kg_per_lambda: float = 150.0,
    fixed_kg: float = 300.0,
    payload_kg: float | None = None,
) -> np.ndarray:
    """Mission block-fuel difference ETS minus conventional over (lambda_A, FL) [kg].

    The fuel balance maps of Figures 7.5/7.6: ``penalty(FL, m(lambda_A)) - saving(lambda_A)``
    with the ETS mass of Table 4.6. Negative = the ETS aircraft burns less over the mission.

    Parameters
    ----------
    lambda_a : array (n,)
    flight_length_nm : array (k,) [NM]
    ground_fuel_saving_kg : array (n,) [kg]
        Ground (taxi-out + taxi-in) fuel saved by each ETS size against conventional taxi.

    Returns
    -------
    array (n, k) [kg]
    """
    lam = np.asarray(lambda_a, dtype=float)[:, None]
    fl = np.asarray(flight_length_nm, dtype=float)[None, :]
    mass = ets_mass_kg(lam, motor_kg_per_lambda, fixed_kg)
    saving = np.asarray(ground_fuel_saving_kg, dtype=float)[:, None]
    return fit.penalty_kg(fl, mass, payload_kg) - saving


def bisect_increasing(func, lo: float, hi: float, shape, iterations: int = 60) -> np.ndarray:
    """Vectorised root of an increasing function ``func(x) -> array(shape)`` on [lo, hi].

    Returns ``nan`` where ``func(lo) > 0`` (no root: positive everywhere) and ``inf`` where
    ``func(hi) < 0`` (negative up to ``hi``).
    """
    a = np.full(shape, float(lo))
    b = np.full(shape, float(hi))
    for _ in range(iterations):
        mid = 0.5 * (a + b)
        pos = func(mid) > 0
        b = np.where(pos, mid, b)
        a = np.where(pos, a, mid)
    x = 0.5 * (a + b)
    x = np.where(func(np.full(shape, float(hi))) < 0, np.inf, x)
    return np.where(func(np.full(shape, float(lo))) > 0, np.nan, x)


def _design_matrix(aw: np.ndarray, fl: np.ndarray) -> np.ndarray:
    """Columns ``AW^i FL^j`` (i = 1, 2; j = 0, 1, 2) of eq. (7.1), FL in NM."""
    return np.stack([aw**i * fl**j for i in (1, 2) for j in (0, 1, 2)], axis=-1)


def fit_penalty(
    aircraft: str,
    flight_lengths_nm: np.ndarray | None = None,
    added_masses_kg: np.ndarray | None = None,
    spec: MissionSpec | None = None,
    *,
    root: Path | None = None,
) -> PenaltyFit:
    """Simulate the mission grid with OpenAP and fit eq. (7.1) (least squares).

    Parameters
    ----------
    aircraft : str
        Type of ``fleets/aircraft/<TYPE>.toml``.
    flight_lengths_nm : array [NM], optional
        Default 300-2,600 NM (the thesis fitted 528-1,133 NM; the range is widened so that
        the section 7.5 flights, 450 and 2,100 NM, are inside it).
    added_masses_kg : array [kg], optional
        Default 0-3,000 kg as in section 7.2.2.
    spec : MissionSpec, optional

    Returns
    -------
    PenaltyFit
    """
    fls = np.asarray(
        flight_lengths_nm
        if flight_lengths_nm is not None
        else [300, 400, 500, 650, 800, 1000, 1200, 1450, 1700, 2000, 2300, 2600],
        dtype=float,
    )
    aws = np.asarray(
        added_masses_kg if added_masses_kg is not None else [0, 500, 1000, 1500, 2000, 3000],
        dtype=float,
    )
    if aws[0] != 0.0:
        aws = np.concatenate([[0.0], aws])
    spec = spec or default_mission_spec(aircraft, root=root)
    mf = np.stack([mission_block_fuel_kg(aircraft, fl, aws, spec, root=root) for fl in fls])
    mf0 = mf[:, 0]
    aw_g, fl_g = np.meshgrid(aws[1:], fls)
    dsmf = (mf[:, 1:] - mf0[:, None]) / fl_g  # [kg/NM]
    a = _design_matrix(aw_g.ravel(), fl_g.ravel())
    # scale columns for conditioning
    scale = np.max(np.abs(a), axis=0)
    coef_s, *_ = np.linalg.lstsq(a / scale, dsmf.ravel(), rcond=None)
    coef = coef_s / scale
    pen_sim = (mf[:, 1:] - mf0[:, None]).ravel()
    pen_fit = (fl_g.ravel()) * (a @ coef)
    res = pen_fit - pen_sim
    big = pen_sim > 10.0
    ident, _ = load_aircraft(aircraft, root=root)
    from importlib.metadata import version

    return PenaltyFit(
        aircraft=aircraft,
        coefficients=tuple(float(c) for c in coef),
        baseline_payload_kg=float(spec.baseline_payload_kg),
        flight_length_range_nm=(float(fls.min()), float(fls.max())),
        added_mass_range_kg=(float(aws.min()), float(aws.max())),
        mf0_flight_length_nm=tuple(float(x) for x in fls),
        mf0_block_fuel_kg=tuple(float(round(x, 2)) for x in mf0),
        rms_residual_kg=float(np.sqrt(np.mean(res**2))),
        max_residual_kg=float(np.max(np.abs(res))),
        max_relative_residual=float(np.max(np.abs(res[big] / pen_sim[big]))) if big.any() else 0.0,
        mf0_flight_time_s=tuple(
            float(round(mission_profile(ident.openap_type, fl, spec).flight_time_s, 1))
            for fl in fls
        ),
        source=(
            f"fitted by etaxi_cosim.fleet.flight_penalty.fit_penalty: openap "
            f"{version('openap')} FlightGenerator "
            f"(WRAP defaults) + FuelFlow.enroute, type {ident.openap_type}, engine "
            f"{ident.engine_type}; mission of thesis section 7.2.2 (baseline payload "
            f"{spec.baseline_payload_kg:.0f} kg, reserve {spec.reserve_fraction:.0%} of block "
            f"fuel, alternate {spec.alternate_fuel_kg:.0f} kg); least squares of eq. (7.1) on "
            f"{fls.size} flight lengths x {aws.size - 1} added masses"
        ),
    )


# --------------------------------------------------------------------------------------------
# storage
# --------------------------------------------------------------------------------------------
def fit_path(aircraft: str, root: Path | None = None) -> Path:
    """``fleets/flight_penalty/<TYPE>.toml``."""
    return (root or FLEETS_DIR) / FIT_DIR_NAME / f"{aircraft}.toml"


def _toml_value(v) -> str:
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, tuple | list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def write_fit(fit: PenaltyFit, path: Path) -> Path:
    """Write ``fit`` as TOML section ``[fit]`` (round-trips through :func:`load_fit`)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [
        f"# Block-fuel penalty fit of the {fit.aircraft} (thesis eqs. 7.1-7.2).",
        f"# Regenerate with: python -m etaxi_cosim.fleet.flight_penalty refit {fit.aircraft}",
        "# dSMF [kg/NM] = AW*(p1 + p2*FL + p3*FL^2) + AW^2*(p4 + p5*FL + p6*FL^2); "
        "AW [kg], FL [NM]",
        "",
        "[fit]",
    ]
    d = dataclasses.asdict(fit)
    order = ["source"] + [k for k in d if k != "source"]
    lines += [f"{k} = {_toml_value(d[k])}" for k in order]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def load_fit(aircraft: str, root: Path | None = None) -> PenaltyFit:
    """The stored fit of a type from ``fleets/flight_penalty/<TYPE>.toml``."""
    path = fit_path(aircraft, root)
    if not path.is_file():
        raise InputError(
            f"no flight-penalty fit for aircraft type '{aircraft}'; create it with "
            f"'python -m etaxi_cosim.fleet.flight_penalty refit {aircraft}'",
            source=str(path),
        )
    data = read_toml(path)
    if "fit" not in data:
        raise InputError("section [fit] missing", source=str(path))
    fit = from_mapping(PenaltyFit, data["fit"], where=f"{FIT_DIR_NAME}/{aircraft}.toml [fit]")
    if len(fit.coefficients) != 6:
        raise InputError("expected 6 coefficients p1..p6", source=str(path), field="coefficients")
    return fit


def refit(aircraft: str, root: Path | None = None) -> PenaltyFit:
    """Re-run the OpenAP missions for ``aircraft``, fit eq. (7.1) and store the result."""
    fit = fit_penalty(aircraft, root=root)
    write_fit(fit, fit_path(aircraft, root))
    return fit


# --------------------------------------------------------------------------------------------
# command line: python -m etaxi_cosim.fleet.flight_penalty refit A320 [A319 ...]
# --------------------------------------------------------------------------------------------
def configure(parser: argparse.ArgumentParser) -> None:
    """Options of the flight-penalty command (``refit`` or ``show``)."""
    parser.add_argument("action", choices=["refit", "show"], help="refit and store, or print")
    parser.add_argument("types", nargs="+", help="aircraft types of fleets/aircraft (A320 ...)")


def run(args: argparse.Namespace) -> int:
    """Refit or show the stored fits."""
    for t in args.types:
        fit = refit(t) if args.action == "refit" else load_fit(t)
        print(
            f"{t}: p = {', '.join(f'{c:.4e}' for c in fit.coefficients)}; residual rms "
            f"{fit.rms_residual_kg:.2f} kg, max {fit.max_residual_kg:.2f} kg "
            f"({fit.max_relative_residual:.1%}); 600 kg at 450/2100 NM: "
            f"{float(fit.penalty_kg(450, 600)):.1f}/{float(fit.penalty_kg(2100, 600)):.1f} kg"
        )
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m etaxi_cosim.fleet.flight_penalty",
        description="block-fuel penalty fits of thesis eqs. 7.1-7.2 from OpenAP missions",
    )
    configure(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
