"""Motion resistances: tyre rolling resistance with breakaway, aerodynamic drag, slope.

Rolling resistance follows thesis section 3.3.3: the breakaway coefficient grows with the
standing time along a logistic curve (eq. 3.9), the rolling coefficient falls from the current
breakaway value to its high-speed asymptote as the wheels speed up (eq. 3.10), and the resisting
force is regularised linearly below a small wheel speed (eq. 3.11). The standing time counts while
``|v| < 0.1 m/s`` (the *Stopped* flag) and resets when the aircraft moves. Aerodynamic drag is
the quadratic term of eq. (6.5); an optional constant grade adds ``m g sin(theta)``.

The thesis' tuned values (Figures 3.5, 3.6) are not printed; the ``[rolling]`` section of each
aircraft file gives documented, plausible values: a breakaway force of about 6 kN for an
A319-size aircraft (section 2.2.2) and a lower rolling resistance once moving.

Kernels are ``numba.njit(cache=True)`` scalar functions; parameters are the flat array of
:meth:`Rolling.to_array`, indexed by the ``RO_*`` constants.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import load_section
from ._fleetdata import borrow_float, check_numbers
from ._jitcache import kernel
from .tyre import G0_MPS2

# Index constants of the flat rolling-resistance parameter array.
RO_MU_B_MIN = 0  #: breakaway coefficient after a short stop [-] (eq. 3.9)
RO_MU_B_MAX = 1  #: asymptotic breakaway coefficient after a long stop [-]
RO_M_B = 2  #: logistic slope m_b of eq. 3.9 [1/min^p_b]
RO_P_B = 3  #: exponent p_b of the standing time [-]
RO_A_B = 4  #: logistic offset a_b of eq. 3.9 [min^p_b]
RO_MU_R_MIN = 5  #: rolling coefficient at high speed [-] (eq. 3.10)
RO_M_R = 6  #: logistic slope m_r of eq. 3.10 [s/rad]
RO_A_R = 7  #: logistic offset a_r of eq. 3.10 [-]
RO_OMEGA_R = 8  #: regularisation wheel speed omega_r of eq. 3.11 [rad/s]
RO_V_STOP = 9  #: speed below which the aircraft counts as stopped [m/s]
RO_K_AERO = 10  #: quadratic resistance coefficient k_aero [N s^2/m^2] (eq. 6.5, Table 6.1)
RO_WHEEL_RADIUS = 11  #: main wheel radius used to convert speed to wheel speed [m]
RO_N = 12


@dataclass(frozen=True)
class RollingSection:
    """``[rolling]`` of ``fleets/aircraft/<TYPE>.toml``: eqs. (3.9)-(3.11) parameters.

    Attributes
    ----------
    breakaway_min : float
        mu_b,min [-], breakaway coefficient right after stopping.
    breakaway_max : float
        mu_b,max [-], breakaway coefficient after a long stop.
    breakaway_slope_per_min : float
        m_b [1/min^p_b].
    breakaway_exponent : float
        p_b [-].
    breakaway_offset_min : float
        a_b [min^p_b]; the breakaway coefficient is half-way at ``t = a_b^(1/p_b)`` minutes.
    rolling_min : float
        mu_r,min [-], rolling coefficient at high speed.
    rolling_slope_s_per_rad : float
        m_r [s/rad].
    rolling_offset : float
        a_r [-].
    regularisation_wheel_speed_radps : float
        omega_r [rad/s] of eq. (3.11).
    stopped_speed_mps : float
        Stopped-flag threshold [m/s] (0.1 m/s in the thesis).
    """

    breakaway_min: float
    breakaway_max: float
    breakaway_slope_per_min: float
    breakaway_exponent: float
    breakaway_offset_min: float
    rolling_min: float
    rolling_slope_s_per_rad: float
    rolling_offset: float
    regularisation_wheel_speed_radps: float
    stopped_speed_mps: float = 0.1
    source: str = ""


@dataclass(frozen=True)
class Rolling:
    """Resistance parameters of one aircraft type.

    Attributes
    ----------
    rolling : RollingSection
        ``[rolling]``, eqs. (3.9)-(3.11).
    aero_drag_coefficient_ns2pm2 : float
        k_aero of eq. (6.5) [N s^2/m^2], borrowed from ``[resistance]`` (Table 6.1). The constant
        ``rolling_coefficient`` mu_R of that section is what the convex profile plans with; the
        dynamic model replaces it by eqs. (3.9)-(3.11).
    wheel_radius_m : float
        Main wheel radius [m] (``[geometry]``, Table 6.1), converts speed to wheel speed.
    """

    rolling: RollingSection
    aero_drag_coefficient_ns2pm2: float
    wheel_radius_m: float

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by the ``RO_*`` constants."""
        r = self.rolling
        a = np.zeros(RO_N)
        a[RO_MU_B_MIN] = r.breakaway_min
        a[RO_MU_B_MAX] = r.breakaway_max
        a[RO_M_B] = r.breakaway_slope_per_min
        a[RO_P_B] = r.breakaway_exponent
        a[RO_A_B] = r.breakaway_offset_min
        a[RO_MU_R_MIN] = r.rolling_min
        a[RO_M_R] = r.rolling_slope_s_per_rad
        a[RO_A_R] = r.rolling_offset
        a[RO_OMEGA_R] = r.regularisation_wheel_speed_radps
        a[RO_V_STOP] = r.stopped_speed_mps
        a[RO_K_AERO] = self.aero_drag_coefficient_ns2pm2
        a[RO_WHEEL_RADIUS] = self.wheel_radius_m
        return a


def load_rolling(aircraft: str = "A320") -> Rolling:
    """Load ``[rolling]`` (strict) plus k_aero and the wheel radius (borrowed) of a type."""
    where = f"aircraft/{aircraft}.toml"
    sec = load_section("aircraft", aircraft, "rolling", RollingSection)
    check_numbers(
        sec,
        f"{where} [rolling]",
        positive=("regularisation_wheel_speed_radps", "stopped_speed_mps", "breakaway_exponent"),
        nonnegative=("breakaway_min", "breakaway_max", "rolling_min"),
    )
    if sec.breakaway_max < sec.breakaway_min:
        raise InputError(
            "breakaway_max must not be below breakaway_min",
            source=f"{where} [rolling]",
            field="breakaway_max",
        )
    out = Rolling(
        rolling=sec,
        aero_drag_coefficient_ns2pm2=borrow_float(
            "aircraft", aircraft, "resistance", "aero_drag_coefficient_ns2pm2"
        ),
        wheel_radius_m=borrow_float("aircraft", aircraft, "geometry", "main_wheel_radius_m"),
    )
    check_numbers(
        out, where, positive=("wheel_radius_m",), nonnegative=("aero_drag_coefficient_ns2pm2",)
    )
    return out


@kernel
def breakaway_coefficient(standing_time_s: float, p: np.ndarray) -> float:
    """Breakaway resistance coefficient after standing ``standing_time_s`` (eq. 3.9).

    ``mu_b = mu_b,min + (mu_b,max - mu_b,min) / (1 + exp(m_b (-t^p_b + a_b)))``, ``t`` in
    minutes (the thesis' unit; converted here).

    Parameters
    ----------
    standing_time_s : float
        Time since the aircraft stopped [s]; 0 while moving.
    p : ndarray
        Rolling parameter array (``RO_*``).

    Returns
    -------
    float
        mu_b [-], increasing in the standing time towards mu_b,max.
    """
    t_min = max(standing_time_s, 0.0) * (1.0 / 60.0)
    t_p = t_min if p[RO_P_B] == 1.0 else t_min ** p[RO_P_B]
    x = p[RO_M_B] * (p[RO_A_B] - t_p)
    return p[RO_MU_B_MIN] + (p[RO_MU_B_MAX] - p[RO_MU_B_MIN]) / (1.0 + math.exp(x))


@kernel
def rolling_coefficient(wheel_speed_radps: float, mu_b: float, p: np.ndarray) -> float:
    """Rolling resistance coefficient at wheel speed ``omega`` (eq. 3.10).

    ``mu_r = mu_r,min + (mu_b - mu_r,min) / (1 + exp(m_r |omega| - a_r))``.

    Parameters
    ----------
    wheel_speed_radps : float
        Wheel rotational speed omega [rad/s].
    mu_b : float
        Current breakaway coefficient from :func:`breakaway_coefficient`.
    p : ndarray
        Rolling parameter array.
    """
    x = p[RO_M_R] * abs(wheel_speed_radps) - p[RO_A_R]
    if x > 40.0:  # exp(-40) = 4e-18: the logistic term is below double rounding of mu_r,min
        return p[RO_MU_R_MIN]
    return p[RO_MU_R_MIN] + (mu_b - p[RO_MU_R_MIN]) / (1.0 + math.exp(x))


@kernel
def rolling_force(
    speed_mps: float, standing_time_s: float, normal_force_n: float, p: np.ndarray
) -> float:
    """Rolling resistance force on wheels carrying ``normal_force_n`` (eqs. 3.9-3.11).

    Parameters
    ----------
    speed_mps : float
        Longitudinal rolling speed [m/s] (signed).
    standing_time_s : float
        Standing time [s] (see :func:`standing_time_update`).
    normal_force_n : float
        Total vertical load of the wheels concerned [N] (``m g cos(theta)`` for all wheels).
    p : ndarray
        Rolling parameter array.

    Returns
    -------
    float
        Resisting force [N], with the sign of the speed (to be *subtracted* from the driving
        force, as F_res in eq. 5.1). Below ``omega_r`` it is linear in the wheel speed, eq. (3.11);
        the thesis' torque ``mu_r f_n`` is the force at the contact times the wheel radius.
    """
    omega = speed_mps / p[RO_WHEEL_RADIUS]
    mu_b = breakaway_coefficient(standing_time_s, p)
    mu_r = rolling_coefficient(omega, mu_b, p)
    omega_r = p[RO_OMEGA_R]
    if abs(omega) < omega_r:
        return mu_r * normal_force_n * omega / omega_r
    return mu_r * normal_force_n * math.copysign(1.0, omega)


@kernel
def aero_drag_force(speed_mps: float, p: np.ndarray) -> float:
    """Quadratic motion resistance ``k_aero v |v|`` [N] (eq. 6.5, Table 6.1), sign of the speed."""
    return p[RO_K_AERO] * speed_mps * abs(speed_mps)


@kernel
def grade_force(mass_kg: float, grade: float) -> float:
    """Weight component along a constant slope [N]: ``m g sin(atan(grade))``.

    ``grade`` is rise over run in the direction of the body x axis (0.015 = the ICAO maximum
    taxiway slope of 1.5 %, section 2.2.2); positive uphill, resists forward motion.
    """
    return mass_kg * G0_MPS2 * grade / math.sqrt(1.0 + grade * grade)


@kernel
def resistance_force(
    speed_mps: float, standing_time_s: float, mass_kg: float, grade: float, p: np.ndarray
) -> float:
    """Total motion resistance F_res [N] of eq. (5.1): rolling + drag + slope.

    Parameters
    ----------
    speed_mps : float
        Longitudinal speed v_x [m/s].
    standing_time_s : float
        Standing time [s].
    mass_kg : float
        Aircraft mass [kg].
    grade : float
        Constant slope, rise over run along x [-].
    p : ndarray
        Rolling parameter array.

    Returns
    -------
    float
        ``F_roll(v) + k_aero v|v| + m g sin(theta)`` [N]; subtract it from the driving force.
    """
    cos_t = 1.0 / math.sqrt(1.0 + grade * grade)
    f_n = mass_kg * G0_MPS2 * cos_t
    return (
        rolling_force(speed_mps, standing_time_s, f_n, p)
        + aero_drag_force(speed_mps, p)
        + grade_force(mass_kg, grade)
    )


@kernel
def standing_time_update(
    standing_time_s: float, speed_mps: float, dt_s: float, p: np.ndarray
) -> float:
    """Advance the standing-time counter by one step (the thesis' *Stopped* flag, 3.3.3).

    Returns ``standing_time_s + dt_s`` while ``|speed| < stopped_speed`` and 0 otherwise.
    """
    if abs(speed_mps) < p[RO_V_STOP]:
        return standing_time_s + dt_s
    return 0.0


def breakaway_force_n(mass_kg: float, standing_time_s: float, rolling: Rolling) -> float:
    """Force needed to set the aircraft in motion after a stop [N] (flat ground).

    The rolling resistance just above the regularisation speed ``omega_r``, i.e. eq. (3.10) at
    ``|omega| = omega_r`` with the breakaway coefficient of eq. (3.9).
    """
    p = rolling.to_array()
    v = p[RO_OMEGA_R] * p[RO_WHEEL_RADIUS]
    return float(rolling_force(v, standing_time_s, mass_kg * G0_MPS2, p))
