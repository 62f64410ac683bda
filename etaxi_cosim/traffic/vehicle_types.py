"""Aircraft as SUMO vehicle types: size, mass and the acceleration their propulsion allows.

SUMO's car-following model takes one maximum acceleration per vehicle type. It is derived here
from the longitudinal equation of motion (thesis eq. 5.1 with a straight path, no steering force):

    m dv/dt = F_drive(v) - F_res,    F_res = mu_R m g

* conventional aircraft: ``F_drive`` = idle thrust of all engines, constant. The idle thrust is
  7 % of the rated static thrust -- the ICAO LTO cycle's idle setting, to which the engine
  databank's idle fuel flow (``ff_idl``) refers; rated thrust from the databank as shipped in
  ``openap`` (``openap.prop.engine``).
* ETS aircraft: ``F_drive`` = the two main-gear wheel motors, torque-limited at
  ``2 T_hat / R_R`` below the rated speed and power-limited at ``2 P_hat / v`` above it
  (thesis eq. 4.14, 4.15: ``T_hat = lambda_A T_hat_0``, ``P_hat`` kept constant), mass increased
  by the ETS mass (Table 4.6: ``300 kg + 300 kg * lambda_A``).

Where the drive force depends on speed (ETS), SUMO's constant acceleration is the *equivalent*
one that reaches the straight-taxiway speed limit in the same time:
``a_eq = v_lim / integral_0^v_lim dv / a(v)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import data_file, read_toml

G_MPS2 = 9.80665
KNOT_MPS = 0.514444
#: ICAO Annex 16 Vol. II LTO cycle: idle = 7 % of rated thrust.
IDLE_THRUST_FRACTION = 0.07
#: Taxi speed limits (thesis section 2.1.3: 15-25 kt on straights, about 10 kt in corners).
STRAIGHT_SPEED_MPS = 20.0 * KNOT_MPS
TURN_SPEED_MPS = 10.0 * KNOT_MPS
#: Pushback speed behind a tug or on ETS reversing (assumed: walking pace, ~3 kt).
PUSHBACK_SPEED_MPS = 1.5
#: Service braking / emergency braking [m/s^2] (assumed: comfortable taxi braking, and the
#: deceleration a taxiing aircraft can reach with full brakes on dry concrete).
DECEL_MPS2 = 1.2
EMERGENCY_DECEL_MPS2 = 3.0
#: Stand-off kept to the aircraft ahead [m] (assumed: ~ one wingspan-scale jet-blast gap).
MIN_GAP_M = 30.0


@dataclass(frozen=True)
class AircraftVehicle:
    """One SUMO vehicle type: an aircraft type with a propulsion.

    Attributes
    ----------
    type_id : str
        ``"A320"`` or ``"A320+ETS-1.0"``.
    aircraft_type : str
    ets : str or None
    length_m, width_m : float
        Fuselage length and wingspan [m].
    mass_kg : float
        Taxi mass incl. the ETS mass [kg].
    drive_force_n : float
        Drive force from standstill [N].
    accel_mps2 : float
        SUMO's maximum (equivalent) acceleration [m/s^2].
    decel_mps2, emergency_decel_mps2, max_speed_mps, min_gap_m : float
    source : str
    """

    type_id: str
    aircraft_type: str
    ets: str | None
    length_m: float
    width_m: float
    mass_kg: float
    drive_force_n: float
    accel_mps2: float
    decel_mps2: float = DECEL_MPS2
    emergency_decel_mps2: float = EMERGENCY_DECEL_MPS2
    max_speed_mps: float = STRAIGHT_SPEED_MPS
    min_gap_m: float = MIN_GAP_M
    source: str = ""


def constant_force_accel_mps2(force_n: float, mass_kg: float, rolling_coefficient: float) -> float:
    """Acceleration [m/s^2] under a constant drive force: ``(F - mu_R m g) / m`` (eq. 5.1).

    >>> round(constant_force_accel_mps2(16506.0, 67250.0, 0.01), 4)
    0.1474
    """
    return (force_n - rolling_coefficient * mass_kg * G_MPS2) / mass_kg


def motor_drive_force_n(
    speed_mps: np.ndarray, torque_nm: float, power_w: float, wheel_radius_m: float, motors: int = 2
) -> np.ndarray:
    """Drive force of the wheel motors [N]: ``min(n T/R, n P/v)`` (eq. 4.14, 4.15)."""
    v = np.maximum(np.asarray(speed_mps, dtype=float), 1e-9)
    return np.minimum(motors * torque_nm / wheel_radius_m, motors * power_w / v)


def equivalent_accel_mps2(
    speed_mps: np.ndarray, accel_mps2: np.ndarray, target_speed_mps: float
) -> float:
    """Constant acceleration reaching ``target_speed_mps`` in the same time as ``a(v)``.

    ``t = integral dv / a(v)`` (trapezoid rule on the given grid, which must span 0..target).
    """
    v = np.asarray(speed_mps, dtype=float)
    a = np.asarray(accel_mps2, dtype=float)
    if np.any(a <= 0.0):
        raise InputError("the drive cannot accelerate the aircraft to taxi speed")
    inv = 1.0 / a
    t = float(np.sum(0.5 * (inv[1:] + inv[:-1]) * np.diff(v)))
    return target_speed_mps / t


def _section(data: dict, name: str, where: str) -> dict:
    try:
        return data[name]
    except KeyError:
        raise InputError(f"section [{name}] missing", source=where) from None


def aircraft_vehicle(aircraft_type: str, ets: str | None = None) -> AircraftVehicle:
    """The SUMO vehicle type of ``aircraft_type`` with conventional or ETS propulsion.

    Reads ``fleets/aircraft/<type>.toml`` (``identity``, ``mass``, ``geometry``, ``resistance``)
    and, for ETS, ``fleets/ets/<variant>.toml`` (``motor``, ``scaling``, ``mass``).
    """
    import openap  # heavy: only here

    path = data_file("aircraft", aircraft_type)
    ac = read_toml(path)
    where = str(path)
    ident, mass, geom = (_section(ac, s, where) for s in ("identity", "mass", "geometry"))
    mu_r = float(ac.get("resistance", {}).get("rolling_coefficient", 0.01))
    mass_kg = float(mass.get("taxi_mass_kg") or 0.9 * float(mass["mtow_kg"]))
    length_m = float(geom["length_m"])
    width_m = float(geom["wingspan_m"])
    if ets is None:
        try:
            rated_n = float(openap.prop.engine(ident["engine_type"])["max_thrust"])
        except Exception as exc:  # openap raises bare exceptions for unknown engines
            raise InputError(
                f"engine '{ident.get('engine_type')}' not in the engine databank: {exc}",
                source=where,
                field="engine_type",
            ) from None
        force = int(ident.get("engine_count", 2)) * IDLE_THRUST_FRACTION * rated_n
        accel = constant_force_accel_mps2(force, mass_kg, mu_r)
        if accel <= 0.0:
            raise InputError("idle thrust below rolling resistance", source=where)
        source = (
            f"idle thrust 7 % of {ident['engine_type']} rated thrust (ICAO databank via openap)"
        )
        type_id = aircraft_type
    else:
        epath = data_file("ets", ets)
        e = read_toml(epath)
        motor, scaling, emass = (_section(e, s, str(epath)) for s in ("motor", "scaling", "mass"))
        lam = float(scaling["lambda_a"])
        torque = lam * float(motor["rated_torque_nm"])  # eq. 4.14
        power = float(motor["rated_power_w"])  # kept constant when scaling (section 4.4)
        mass_kg += float(emass["fixed_kg"]) + 2.0 * float(emass["motor_kg_per_lambda"]) * lam
        radius = float(geom["main_wheel_radius_m"])
        v = np.linspace(0.0, STRAIGHT_SPEED_MPS, 201)
        a = (motor_drive_force_n(v, torque, power, radius) - mu_r * mass_kg * G_MPS2) / mass_kg
        accel = equivalent_accel_mps2(v, a, STRAIGHT_SPEED_MPS)
        force = float(motor_drive_force_n(np.array([0.0]), torque, power, radius)[0])
        source = (
            f"{ets}: 2 wheel motors, T = {torque:.0f} N m, P = {power / 1e3:.0f} kW (eq. 4.14-4.15)"
        )
        type_id = f"{aircraft_type}+{ets}"
    return AircraftVehicle(
        type_id=type_id,
        aircraft_type=aircraft_type,
        ets=ets,
        length_m=length_m,
        width_m=width_m,
        mass_kg=mass_kg,
        drive_force_n=force,
        accel_mps2=float(accel),
        source=source,
    )
