"""Main engines on the ground: idle thrust, thrust response, fuel flow, emissions, start/stop.

Fuel flows and emission indices are those of the ICAO Aircraft Engine Emissions Databank for the
aircraft's engine type, read at load time from the copy shipped with ``openap``
(``openap.prop.engine(name)``: ``ff_idl``, ``ff_app``, ``ff_co``, ``ff_to`` in kg/s per engine,
``ei_*_idl`` ... in g/kg, ``max_thrust`` in N). Nothing is copied by hand.

Thrust: on the ground the engines run at idle most of the time (thesis section 2.1.2). The
databank's idle mode is defined at 7 % of rated thrust; the actual ground idle thrust of a
modern turbofan is lower, and the aircraft file gives it as a fraction of the maximum static
thrust (``idle_thrust_fraction``, assumed 5 % for the A320's CFM56-5B4: about 5.9 kN per engine,
so that two engines exceed the rolling resistance -- the thesis' "idle thrust can even be
excessive", section 2.1.2 -- and brakes are needed to hold the taxi speed). The thrust follows
its command (clipped to idle ... maximum) with a first-order lag. Fuel flow and emission indices
are interpolated linearly in thrust fraction between the ICAO modes, with the ICAO idle values
placed at the ground idle thrust, so an engine at idle burns exactly ``ff_idl``.

Start and shut-down: a start lasts ``start_duration_s``; fuel is introduced at
``start_fuel_on_s`` (light-off) and ramps linearly to idle fuel flow at the end, thrust ramps
with it; then the engine runs. At shut-down the fuel is cut at once and the thrust decays with
the same time constant. Warm-up and cool-down times belong to the operations logic.

Kernels are ``numba.njit(cache=True)`` scalar functions per engine over the array of
:meth:`Engine.to_array` (``EN_*``); multiply by ``EN_COUNT`` engines for the aircraft.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, UnknownNameError
from ..params import load_section
from ._fleetdata import borrow, check_numbers
from ._jitcache import kernel

#: Engine modes (float-coded in the simulation state).
ENGINE_OFF = 0
ENGINE_STARTING = 1
ENGINE_RUNNING = 2

#: Thrust fractions of the ICAO LTO modes above idle: approach, climb-out, take-off.
ICAO_THRUST_FRACTIONS = (0.30, 0.85, 1.00)

EN_FRAC = 0  #: 4 thrust-fraction nodes [-]: ground idle, 0.30, 0.85, 1.0 (indices 0..3)
EN_FF = 4  #: 4 fuel flows per engine at the nodes [kg/s] (4..7): ff_idl, ff_app, ff_co, ff_to
EN_EI_CO = 8  #: 4 CO indices at the nodes [kg/kg] (8..11)
EN_EI_HC = 12  #: 4 HC indices [kg/kg] (12..15)
EN_EI_NOX = 16  #: 4 NOx indices [kg/kg] (16..19)
EN_MAX_THRUST_N = 20  #: maximum static thrust per engine [N] (ICAO rated output)
EN_TAU_S = 21  #: thrust time constant [s]
EN_START_S = 22  #: start duration [s]
EN_FUEL_ON_S = 23  #: time into the start when fuel is introduced [s]
EN_COUNT = 24  #: number of engines [-]
EN_EI_CO2 = 25  #: CO2 per fuel [kg/kg]
EN_N = 26


@dataclass(frozen=True)
class EnginesSection:
    """``[engines]`` of ``fleets/aircraft/<TYPE>.toml``: ground behaviour of the engines.

    Attributes
    ----------
    idle_thrust_fraction : float
        Ground idle thrust per engine / maximum static thrust [-].
    thrust_time_constant_s : float
        First-order thrust lag [s].
    start_duration_s : float
        From start command to stabilised idle [s].
    start_fuel_on_s : float
        Time into the start when fuel is introduced [s].
    co2_per_fuel_kgpkg : float
        CO2 emitted per kg of jet fuel [kg/kg].
    """

    idle_thrust_fraction: float
    thrust_time_constant_s: float
    start_duration_s: float
    start_fuel_on_s: float
    co2_per_fuel_kgpkg: float = 3.16
    source: str = ""


@dataclass(frozen=True)
class IcaoEngine:
    """ICAO databank values of one engine type, as shipped in ``openap`` (per engine).

    Fuel flows in kg/s, emission indices in g/kg (databank units), thrust in N.
    """

    name: str
    uid: str
    max_thrust_n: float
    ff_idl_kgps: float
    ff_app_kgps: float
    ff_co_kgps: float
    ff_to_kgps: float
    ei_co_gpkg: tuple[float, float, float, float]
    ei_hc_gpkg: tuple[float, float, float, float]
    ei_nox_gpkg: tuple[float, float, float, float]


def icao_engine(name: str) -> IcaoEngine:
    """Read the databank values of engine type ``name`` from ``openap`` (idle, app, co, to)."""
    from openap import prop

    try:
        e = prop.engine(name)
    except Exception as exc:  # openap raises a bare exception for unknown names
        raise UnknownNameError(f"unknown engine type '{name}' in openap's ICAO databank") from exc
    try:
        modes = ("idl", "app", "co", "to")
        return IcaoEngine(
            name=str(e["name"]),
            uid=str(e.get("uid", "")),
            max_thrust_n=float(e["max_thrust"]),
            ff_idl_kgps=float(e["ff_idl"]),
            ff_app_kgps=float(e["ff_app"]),
            ff_co_kgps=float(e["ff_co"]),
            ff_to_kgps=float(e["ff_to"]),
            ei_co_gpkg=tuple(float(e[f"ei_co_{m}"]) for m in modes),
            ei_hc_gpkg=tuple(float(e[f"ei_hc_{m}"]) for m in modes),
            ei_nox_gpkg=tuple(float(e[f"ei_nox_{m}"]) for m in modes),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"incomplete ICAO data for engine '{name}': {exc}") from exc


@dataclass(frozen=True)
class Engine:
    """Main engines of one aircraft type: ICAO data + ground behaviour + count."""

    icao: IcaoEngine
    ground: EnginesSection
    count: int

    @property
    def idle_thrust_n(self) -> float:
        """Ground idle thrust of ONE engine [N]."""
        return self.ground.idle_thrust_fraction * self.icao.max_thrust_n

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by ``EN_*``."""
        i, g = self.icao, self.ground
        a = np.zeros(EN_N)
        a[EN_FRAC : EN_FRAC + 4] = (g.idle_thrust_fraction, *ICAO_THRUST_FRACTIONS)
        a[EN_FF : EN_FF + 4] = (i.ff_idl_kgps, i.ff_app_kgps, i.ff_co_kgps, i.ff_to_kgps)
        a[EN_EI_CO : EN_EI_CO + 4] = np.asarray(i.ei_co_gpkg) * 1e-3
        a[EN_EI_HC : EN_EI_HC + 4] = np.asarray(i.ei_hc_gpkg) * 1e-3
        a[EN_EI_NOX : EN_EI_NOX + 4] = np.asarray(i.ei_nox_gpkg) * 1e-3
        a[EN_MAX_THRUST_N] = i.max_thrust_n
        a[EN_TAU_S] = g.thrust_time_constant_s
        a[EN_START_S] = g.start_duration_s
        a[EN_FUEL_ON_S] = g.start_fuel_on_s
        a[EN_COUNT] = float(self.count)
        a[EN_EI_CO2] = g.co2_per_fuel_kgpkg
        return a


def load_engine(aircraft: str = "A320", engine_type: str | None = None) -> Engine:
    """Engines of an aircraft type: ``[engines]`` (strict), engine type and count from
    ``[identity]``, databank values from ``openap``; ``engine_type`` overrides the type."""
    ident = borrow("aircraft", aircraft, "identity", ("engine_type", "engine_count"))
    ground = load_section("aircraft", aircraft, "engines", EnginesSection)
    check_numbers(
        ground,
        f"aircraft/{aircraft}.toml [engines]",
        positive=("thrust_time_constant_s", "start_duration_s"),
        nonnegative=("co2_per_fuel_kgpkg",),
    )
    if not 0.0 < ground.idle_thrust_fraction < ICAO_THRUST_FRACTIONS[0]:
        raise InputError(
            "idle_thrust_fraction must lie between 0 and the approach fraction 0.30",
            source=f"aircraft/{aircraft}.toml [engines]",
            field="idle_thrust_fraction",
        )
    if not 0.0 <= ground.start_fuel_on_s < ground.start_duration_s:
        raise InputError(
            "start_fuel_on_s must lie in [0, start_duration_s)",
            source=f"aircraft/{aircraft}.toml [engines]",
            field="start_fuel_on_s",
        )
    name = engine_type or str(ident["engine_type"])
    return Engine(icao=icao_engine(name), ground=ground, count=int(ident["engine_count"]))


@kernel
def _segment(frac: float, e: np.ndarray) -> tuple[int, float]:
    """Node ``k`` and weight ``w`` of thrust fraction ``frac`` in the 4 thrust nodes: the value
    is ``v[k] + w (v[k+1] - v[k])``; ``w = 0`` below the first and at/after the last node."""
    if frac <= e[EN_FRAC]:
        return 0, 0.0
    for k in range(1, 4):
        x1 = e[EN_FRAC + k]
        if frac <= x1:
            x0 = e[EN_FRAC + k - 1]
            return k - 1, (frac - x0) / (x1 - x0)
    return 3, 0.0


@kernel
def _at(k: int, w: float, e: np.ndarray, base: int) -> float:
    """Interpolated node value of the block ``e[base:base+4]`` (see :func:`_segment`)."""
    if w == 0.0:
        return e[base + k]
    return e[base + k] + w * (e[base + k + 1] - e[base + k])


@kernel
def _interp4(frac: float, e: np.ndarray, base: int) -> float:
    """Piecewise-linear value at thrust fraction ``frac`` of the 4 nodes at ``e[base:base+4]``,
    held constant outside the node range."""
    k, w = _segment(frac, e)
    return _at(k, w, e, base)


@kernel
def idle_thrust_n(e: np.ndarray) -> float:
    """Ground idle thrust of one engine [N]."""
    return e[EN_FRAC] * e[EN_MAX_THRUST_N]


@kernel
def start_progress(time_in_mode_s: float, e: np.ndarray) -> float:
    """Fraction 0..1 of idle fuel flow (and thrust) reached ``time_in_mode_s`` into a start."""
    t_on = e[EN_FUEL_ON_S]
    return min(max((time_in_mode_s - t_on) / (e[EN_START_S] - t_on), 0.0), 1.0)


@kernel
def mode_update(
    mode: int, time_in_mode_s: float, dt_s: float, start_cmd: bool, stop_cmd: bool, e: np.ndarray
) -> tuple[int, float]:
    """Advance the engine mode by one step.

    OFF --start_cmd--> STARTING --(start_duration elapsed)--> RUNNING --stop_cmd--> OFF;
    ``stop_cmd`` also aborts a start. Returns ``(mode, time_in_mode_s)`` after the step.
    """
    if stop_cmd and mode != ENGINE_OFF:
        return ENGINE_OFF, 0.0
    if mode == ENGINE_OFF:
        if start_cmd:
            return ENGINE_STARTING, 0.0
        return ENGINE_OFF, time_in_mode_s + dt_s
    t = time_in_mode_s + dt_s
    if mode == ENGINE_STARTING and t >= e[EN_START_S]:
        return ENGINE_RUNNING, t - e[EN_START_S]
    return mode, t


@kernel
def thrust_target_n(mode: int, time_in_mode_s: float, thrust_cmd_n: float, e: np.ndarray) -> float:
    """Thrust the engine is heading for [N]: 0 off, ramp to idle while starting, else the
    command clipped to [idle, max]."""
    if mode == ENGINE_OFF:
        return 0.0
    t_idle = idle_thrust_n(e)
    if mode == ENGINE_STARTING:
        return t_idle * start_progress(time_in_mode_s, e)
    return min(max(thrust_cmd_n, t_idle), e[EN_MAX_THRUST_N])


@kernel
def thrust_rate_nps(thrust_n: float, target_n: float, e: np.ndarray) -> float:
    """First-order thrust response ``(target - thrust) / tau`` [N/s]."""
    return (target_n - thrust_n) / e[EN_TAU_S]


@kernel
def fuel_flow_kgps(mode: int, time_in_mode_s: float, thrust_n: float, e: np.ndarray) -> float:
    """Fuel flow of one engine [kg/s].

    0 when off; ``ff_idl * start_progress`` while starting; when running, interpolated in the
    actual thrust fraction between the ICAO modes (``ff_idl`` at and below ground idle).
    """
    if mode == ENGINE_OFF:
        return 0.0
    if mode == ENGINE_STARTING:
        return e[EN_FF] * start_progress(time_in_mode_s, e)
    return _interp4(thrust_n / e[EN_MAX_THRUST_N], e, EN_FF)


@kernel
def emission_rates_kgps(
    fuel_flow: float, thrust_n: float, e: np.ndarray
) -> tuple[float, float, float, float]:
    """Emission mass flows ``(co2, co, hc, nox)`` [kg/s] of one engine.

    The indices are interpolated at the thrust fraction like the fuel flow (idle indices at and
    below ground idle and during the start).
    """
    k, w = _segment(thrust_n / e[EN_MAX_THRUST_N], e)
    return (
        fuel_flow * e[EN_EI_CO2],
        fuel_flow * _at(k, w, e, EN_EI_CO),
        fuel_flow * _at(k, w, e, EN_EI_HC),
        fuel_flow * _at(k, w, e, EN_EI_NOX),
    )
