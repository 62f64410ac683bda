"""Wheel brakes: the three command strategies of thesis 6.3.3 and the anti-skid of 3.4.2.

Brake command (section 6.3.3), from the longitudinal controller's total torque signal ``T``
(positive = forward, the sum ``T_l + T_r`` of eq. 6.6):

1. ETS mode: the part of the *braking* moment (signal opposed to the speed) exceeding what the
   motors can deliver; zero otherwise (:func:`brake_torque_ets`).
2. Engine mode: the whole braking moment; zero when the signal drives (:func:`brake_torque_engines`).
3. In both modes: a preset holding torque when the target speed is zero and the aircraft is
   (nearly) standing (:func:`hold_torque`).

Anti-skid (eqs. 3.15, 3.16): skid coefficient ``k_x = 1 - v_slip,Long / v_G`` and torque factor
``q = 1/2 + atan(500 (k_x - 0.85)) / pi``. The wheel's inertia is negligible on the time scale of
the aircraft motion, so the braked wheel is solved quasi-statically: the slip ratio ``s`` settles
where the modulated brake torque equals the tyre force times the radius,
``q(1 - s) T_cmd = R F_x(s)`` (:func:`braked_wheel_force`, safeguarded Newton; ``F_x`` from
:func:`etaxi_cosim.onboard.tyre.longitudinal_force`). Below ``antiskid_min_speed_mps`` the anti-skid
is inactive (as on aircraft, where it is disabled at low speed); a torque above the friction
limit then locks the wheel, which slides with the friction force.

The brake force opposes the motion; near standstill its direction is smoothed as
``v / sqrt(v^2 + v_eps^2)`` (a stiff viscous hold), avoiding a discontinuous friction law.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel
from .tyre import TY_CX_PER_LOAD, TY_MU, longitudinal_force

BR_HOLD_TORQUE_NM = 0  #: preset holding torque, total over all braked wheels [N m]
BR_HOLD_SPEED_MPS = 1  #: |v| below which the holding torque is applied [m/s]
BR_TARGET_ZERO_MPS = 2  #: |v_target| below which the target counts as zero [m/s]
BR_MAX_TORQUE_NM = 3  #: maximum brake torque, total [N m]
BR_V_EPS_MPS = 4  #: direction smoothing speed near standstill [m/s]
BR_ANTISKID_GAIN = 5  #: slope of the arctangent of eq. 3.16 (500)
BR_ANTISKID_KX0 = 6  #: skid coefficient where q = 1/2 (0.85)
BR_ANTISKID_MIN_SPEED_MPS = 7  #: anti-skid inactive below this ground speed [m/s]
BR_N = 8


@dataclass(frozen=True)
class BrakesSection:
    """``[brakes]`` of ``fleets/aircraft/<TYPE>.toml``.

    Attributes
    ----------
    hold_torque_nm : float
        Preset torque keeping the aircraft stopped (strategy 3), total [N m].
    hold_speed_mps : float
        Speed below which the holding torque is applied [m/s].
    target_zero_speed_mps : float
        Target speed below which the target counts as a stop [m/s].
    max_torque_nm : float
        Maximum total brake torque [N m].
    direction_smoothing_mps : float
        v_eps of the smoothed force direction [m/s].
    antiskid_gain : float
        500 in eq. (3.16).
    antiskid_skid_coefficient : float
        0.85 in eq. (3.16).
    antiskid_min_speed_mps : float
        Anti-skid inactive below this ground speed [m/s].
    """

    hold_torque_nm: float
    hold_speed_mps: float
    target_zero_speed_mps: float
    max_torque_nm: float
    direction_smoothing_mps: float
    antiskid_gain: float = 500.0
    antiskid_skid_coefficient: float = 0.85
    antiskid_min_speed_mps: float = 2.0
    source: str = ""

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by ``BR_*``."""
        a = np.zeros(BR_N)
        a[BR_HOLD_TORQUE_NM] = self.hold_torque_nm
        a[BR_HOLD_SPEED_MPS] = self.hold_speed_mps
        a[BR_TARGET_ZERO_MPS] = self.target_zero_speed_mps
        a[BR_MAX_TORQUE_NM] = self.max_torque_nm
        a[BR_V_EPS_MPS] = self.direction_smoothing_mps
        a[BR_ANTISKID_GAIN] = self.antiskid_gain
        a[BR_ANTISKID_KX0] = self.antiskid_skid_coefficient
        a[BR_ANTISKID_MIN_SPEED_MPS] = self.antiskid_min_speed_mps
        return a


def load_brakes(aircraft: str = "A320") -> BrakesSection:
    """Load ``[brakes]`` of an aircraft type."""
    b = load_section("aircraft", aircraft, "brakes", BrakesSection)
    check_numbers(
        b,
        f"aircraft/{aircraft}.toml [brakes]",
        positive=("direction_smoothing_mps", "antiskid_gain"),
        nonnegative=tuple(
            f
            for f in BrakesSection.__annotations__
            if f not in ("source", "direction_smoothing_mps", "antiskid_gain")
        ),
    )
    return b


@kernel
def motion_direction(speed_mps: float, target_speed_mps: float) -> float:
    """+1 or -1: sign of the speed, of the target speed when standing, else forward."""
    if speed_mps != 0.0:
        return math.copysign(1.0, speed_mps)
    if target_speed_mps != 0.0:
        return math.copysign(1.0, target_speed_mps)
    return 1.0


@kernel
def brake_torque_ets(
    torque_cmd_nm: float, speed_mps: float, target_speed_mps: float, motor_torque_max_nm: float
) -> float:
    """Strategy 1 (ETS active): braking moment beyond the motors' capability [N m], >= 0.

    Parameters
    ----------
    torque_cmd_nm : float
        Controller torque signal, total over both motors [N m].
    speed_mps, target_speed_mps : float
        Actual and target longitudinal speed [m/s] (direction of motion).
    motor_torque_max_nm : float
        Torque the motors can deliver now, total [N m] (eq. 4.9 at the current speed).
    """
    braking = -torque_cmd_nm * motion_direction(speed_mps, target_speed_mps)
    return max(braking - motor_torque_max_nm, 0.0)


@kernel
def brake_torque_engines(torque_cmd_nm: float, speed_mps: float, target_speed_mps: float) -> float:
    """Strategy 2 (engines active): the whole braking moment [N m], >= 0."""
    return max(-torque_cmd_nm * motion_direction(speed_mps, target_speed_mps), 0.0)


@kernel
def hold_torque(speed_mps: float, target_speed_mps: float, b: np.ndarray) -> float:
    """Strategy 3: preset holding torque when the target is a stop and the aircraft stands [N m]."""
    if abs(target_speed_mps) < b[BR_TARGET_ZERO_MPS] and abs(speed_mps) < b[BR_HOLD_SPEED_MPS]:
        return b[BR_HOLD_TORQUE_NM]
    return 0.0


@kernel
def brake_command(
    torque_cmd_nm: float,
    speed_mps: float,
    target_speed_mps: float,
    engines_drive: bool,
    motor_torque_max_nm: float,
    b: np.ndarray,
) -> float:
    """Total brake torque command [N m] of section 6.3.3, limited to the maximum.

    ``max(strategy 1 or 2, strategy 3)``; strategy 2 when ``engines_drive`` else strategy 1.
    """
    if engines_drive:
        t = brake_torque_engines(torque_cmd_nm, speed_mps, target_speed_mps)
    else:
        t = brake_torque_ets(torque_cmd_nm, speed_mps, target_speed_mps, motor_torque_max_nm)
    t = max(t, hold_torque(speed_mps, target_speed_mps, b))
    return min(t, b[BR_MAX_TORQUE_NM])


@kernel
def antiskid_factor(skid_coefficient: float, b: np.ndarray) -> float:
    """Brake torque factor ``q = 1/2 + atan(500 (k_x - 0.85)) / pi`` (eq. 3.16)."""
    return 0.5 + math.atan(b[BR_ANTISKID_GAIN] * (skid_coefficient - b[BR_ANTISKID_KX0])) / math.pi


@kernel
def skid_coefficient(slip_speed_mps: float, ground_speed_mps: float) -> float:
    """``k_x = 1 - v_slip,Long / v_G`` (eq. 3.15): 1 rolling freely, 0 locked."""
    if ground_speed_mps == 0.0:
        return 1.0
    return 1.0 - slip_speed_mps / ground_speed_mps


@kernel
def braked_wheel_force(
    torque_cmd_nm: float,
    speed_mps: float,
    normal_force_n: float,
    wheel_radius_m: float,
    tyre: np.ndarray,
    b: np.ndarray,
) -> tuple[float, float, float]:
    """Quasi-static force of braked wheels with anti-skid (eqs. 3.15, 3.16).

    Parameters
    ----------
    torque_cmd_nm : float
        Brake torque commanded on these wheels [N m], >= 0.
    speed_mps : float
        Ground speed of the wheels along their plane [m/s] (signed).
    normal_force_n : float
        Vertical load on these wheels [N].
    wheel_radius_m : float
        Wheel radius [m].
    tyre, b : ndarray
        Tyre (``TY_*``) and brake (``BR_*``) parameter arrays.

    Returns
    -------
    force_n : float
        Longitudinal force on the aircraft [N], opposed to the speed (negative when rolling
        forwards).
    slip_ratio : float
        Equilibrium slip ``v_slip / v_G`` [-] (1 = locked).
    q : float
        Anti-skid torque factor applied (1 when inactive).
    """
    t_cmd = max(torque_cmd_nm, 0.0)
    if t_cmd == 0.0 or normal_force_n <= 0.0:
        return 0.0, 0.0, 1.0
    v = abs(speed_mps)
    direction = speed_mps / math.sqrt(speed_mps * speed_mps + b[BR_V_EPS_MPS] ** 2)
    antiskid = v >= b[BR_ANTISKID_MIN_SPEED_MPS]
    f_lock = longitudinal_force(1.0, normal_force_n, tyre)
    q_lock = antiskid_factor(0.0, b) if antiskid else 1.0
    if q_lock * t_cmd >= wheel_radius_m * f_lock:
        return -f_lock * direction, 1.0, q_lock  # locked wheel slides
    mu = tyre[TY_MU]
    cx = tyre[TY_CX_PER_LOAD]
    if not antiskid:
        # F_x(s) = T / R in closed form
        s = mu / cx * math.atanh(t_cmd / (wheel_radius_m * mu * normal_force_n))
        return -t_cmd / wheel_radius_m * direction, s, 1.0
    # g(s) = q(1 - s) T - R F_x(s) decreases in s; g(0) > 0 > g(1): safeguarded Newton
    lo = 0.0
    hi = 1.0
    s = 0.0
    gain = b[BR_ANTISKID_GAIN]
    for _ in range(60):
        q = antiskid_factor(1.0 - s, b)
        th = math.tanh(cx * s / mu)
        g = q * t_cmd - wheel_radius_m * mu * normal_force_n * th
        if g > 0.0:
            lo = s
        else:
            hi = s
        x = gain * (1.0 - s - b[BR_ANTISKID_KX0])
        dg = -t_cmd * gain / (math.pi * (1.0 + x * x)) - wheel_radius_m * cx * normal_force_n * (
            1.0 - th * th
        )
        s_new = s - g / dg
        if not (lo < s_new < hi):
            s_new = 0.5 * (lo + hi)
        if abs(s_new - s) < 1e-13:
            s = s_new
            break
        s = s_new
    q = antiskid_factor(1.0 - s, b)
    return -longitudinal_force(s, normal_force_n, tyre) * direction, s, q


@kernel
def static_brake_force(
    torque_cmd_nm: float,
    normal_force_n: float,
    wheel_radius_m: float,
    tyre: np.ndarray,
) -> float:
    """Largest force braked wheels at standstill hold without sliding [N], >= 0.

    The standing limit of :func:`braked_wheel_force` (the anti-skid is inactive at zero speed):
    ``min(T / R, F_x(1))``, the brake torque over the radius up to the locked-tyre friction force
    ``mu f_n tanh(C_x / mu)``. Friction of the brakes is static here: an applied force below it
    is held, one above it turns (or slides) the wheels.

    Parameters
    ----------
    torque_cmd_nm : float
        Brake torque commanded on these wheels [N m].
    normal_force_n : float
        Vertical load on these wheels [N].
    wheel_radius_m : float
        Wheel radius [m].
    tyre : ndarray
        Tyre parameter array (``TY_*``).
    """
    t_cmd = max(torque_cmd_nm, 0.0)
    if t_cmd == 0.0 or normal_force_n <= 0.0:
        return 0.0
    return min(t_cmd / wheel_radius_m, longitudinal_force(1.0, normal_force_n, tyre))
