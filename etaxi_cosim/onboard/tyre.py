"""Tyre forces of the 3-DOF ground model: saturating lateral force, slip angles, static loads.

The thesis' Modelica tyre (section 3.3.2, eqs. 3.1-3.8) is a slip-velocity friction model with
load-dependent parameters identified from measurements that are not public. For the 3-DOF model
of chapters 5 and 6 the thesis uses a linear cornering force with a hard saturation (eq. 5.4,
cornering stiffnesses of Tables 5.2 / 6.1, friction coefficient mu = 0.5 of section 5.4.2). This
module keeps that model but makes the saturation smooth, so that the right-hand side stays
differentiable for integrators and linearisation:

    F_y = F_max * tanh(c * alpha / F_max),      F_max = mu * f_n

which has slope ``c`` at ``alpha = 0`` (the linear model 6.19/6.20 the controller is designed on),
is odd in ``alpha`` and tends to ``+-F_max`` (friction limit). Longitudinally the wheels roll
without slip (thesis section 5.1) except when braked; the braked-wheel slip curve
:func:`longitudinal_force` (same tanh form, slip ratio as argument) is used by
:mod:`etaxi_cosim.onboard.brakes` for the anti-skid model (eqs. 3.15, 3.16).

Kernels are scalar functions compiled with ``numba.njit(cache=True)``; call them from a jitted
loop, or from Python with floats. ``kernel.py_func`` is the same source run by the interpreter.
Parameters travel as one flat ``float64`` array, indexed by the ``TY_*`` constants below and
built by :meth:`Tyre.to_array`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..params import load_section
from ._fleetdata import borrow, check_numbers
from ._jitcache import kernel

#: Standard gravity [m/s^2].
G0_MPS2 = 9.80665

# Index constants of the flat tyre parameter array (Tyre.to_array()).
TY_C_NOSE = 0  #: nose gear cornering stiffness [N/rad] (Table 5.2 / 6.1)
TY_C_MAIN = 1  #: cornering stiffness of ONE main gear (left or right) [N/rad] (Table 5.2)
TY_MU = 2  #: tyre-ground friction coefficient [-] (section 5.4.2)
TY_V_EPS = 3  #: low-speed regularisation speed of the slip angles [m/s] (assumed)
TY_CX_PER_LOAD = 4  #: longitudinal slip stiffness per unit normal load [1/slip] (assumed)
TY_N = 5  #: length of the array


@dataclass(frozen=True)
class TyreModelSection:
    """``[tyre_model]``: parameters the dynamic tyre model adds to ``[tyres]``.

    Attributes
    ----------
    low_speed_regularisation_mps : float
        Speed v_eps [m/s] added in quadrature to the rolling speed in the slip-angle
        denominator, ``alpha = -atan(v_lat / sqrt(v_lon^2 + v_eps^2))``; keeps the lateral force
        finite (a viscous damper) at standstill.
    longitudinal_stiffness_per_load : float
        Longitudinal slip stiffness divided by the normal load [1 per unit slip ratio]; used only
        for braked wheels.
    """

    low_speed_regularisation_mps: float
    longitudinal_stiffness_per_load: float
    source: str = ""


@dataclass(frozen=True)
class Tyre:
    """Tyre parameters of one aircraft type.

    Attributes
    ----------
    nose_cornering_stiffness_npr : float
        Nose gear cornering stiffness c_f [N/rad] (Tables 5.2, 6.1), from ``[tyres]``.
    main_cornering_stiffness_npr : float
        Cornering stiffness c_r of each main gear used by the plant [N/rad] (Table 5.2).
    main_cornering_stiffness_ch6_npr : float
        Main gear cornering stiffness of the chapter 6 controller design [N/rad] (Table 6.1).
    friction_coefficient : float
        Friction coefficient mu [-] (section 5.4.2). The plant uses the full friction limit
        ``mu f_n``; the profile's extra nose-force fraction (section 5.4.2) is a planning margin.
    model : TyreModelSection
        The dynamic-model additions (``[tyre_model]``).
    """

    nose_cornering_stiffness_npr: float
    main_cornering_stiffness_npr: float
    main_cornering_stiffness_ch6_npr: float
    friction_coefficient: float
    model: TyreModelSection

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array indexed by the ``TY_*`` constants."""
        a = np.zeros(TY_N)
        a[TY_C_NOSE] = self.nose_cornering_stiffness_npr
        a[TY_C_MAIN] = self.main_cornering_stiffness_npr
        a[TY_MU] = self.friction_coefficient
        a[TY_V_EPS] = self.model.low_speed_regularisation_mps
        a[TY_CX_PER_LOAD] = self.model.longitudinal_stiffness_per_load
        return a


def load_tyre(aircraft: str = "A320") -> Tyre:
    """Load the tyre parameters of ``fleets/aircraft/<aircraft>.toml``.

    ``[tyre_model]`` is read strictly; the cornering stiffnesses and the friction coefficient
    are borrowed from ``[tyres]``, which the profile layer shares.
    """
    keys = (
        "nose_cornering_stiffness_npr",
        "main_cornering_stiffness_npr",
        "main_cornering_stiffness_ch6_npr",
        "friction_coefficient",
    )
    values = {k: float(v) for k, v in borrow("aircraft", aircraft, "tyres", keys).items()}
    model = load_section("aircraft", aircraft, "tyre_model", TyreModelSection)
    where = f"aircraft/{aircraft}.toml"
    check_numbers(
        model, f"{where} [tyre_model]", positive=tuple(TyreModelSection.__annotations__)[:2]
    )
    out = Tyre(**values, model=model)
    check_numbers(out, f"{where} [tyres]", positive=keys)
    return out


@kernel
def lateral_force(alpha_rad: float, cornering_stiffness_npr: float, force_limit_n: float) -> float:
    """Smooth saturating lateral tyre force.

    Parameters
    ----------
    alpha_rad : float
        Tyre sideslip angle [rad] (eq. 5.5); positive angle gives positive force.
    cornering_stiffness_npr : float
        Cornering stiffness c [N/rad] (Table 5.2 / 6.1).
    force_limit_n : float
        Friction limit F_max = mu * f_n [N]; zero or negative means no contact (no force).

    Returns
    -------
    float
        Lateral force [N], ``F_max * tanh(c * alpha / F_max)``.

    Notes
    -----
    Smooth form of eq. (5.4): slope ``c`` at zero (eqs. 6.19, 6.20), odd, bounded by ``F_max``.

    Examples
    --------
    >>> round(lateral_force(0.001, 4.0e5, 1.0e5), 3)  # linear range: c * alpha
    399.998
    """
    if force_limit_n <= 0.0:
        return 0.0
    return force_limit_n * math.tanh(cornering_stiffness_npr * alpha_rad / force_limit_n)


@kernel
def slip_angle(v_lon_mps: float, v_lat_mps: float, v_eps_mps: float) -> float:
    """Sideslip angle of a wheel from its velocity in the wheel frame.

    Parameters
    ----------
    v_lon_mps, v_lat_mps : float
        Velocity of the wheel centre along and across the wheel plane [m/s].
    v_eps_mps : float
        Low-speed regularisation [m/s].

    Returns
    -------
    float
        ``alpha = -atan(v_lat / sqrt(v_lon^2 + v_eps^2))`` [rad]. For forward rolling
        (``v_lon >> v_eps``) this is the angle of eq. (5.5); using ``|v_lon|`` keeps the force
        opposed to the lateral slip also when rolling backwards (pushback).
    """
    return -math.atan(v_lat_mps / math.sqrt(v_lon_mps * v_lon_mps + v_eps_mps * v_eps_mps))


@kernel
def slip_angles(
    vx_mps: float,
    vy_mps: float,
    yaw_rate_radps: float,
    steer_rad: float,
    half_track_m: float,
    main_behind_cg_m: float,
    nose_ahead_cg_m: float,
    v_eps_mps: float,
) -> tuple[float, float, float]:
    """Slip angles of nose, left main and right main gear (eq. 5.5), body frame.

    Parameters
    ----------
    vx_mps, vy_mps : float
        Body-frame velocity of the centre of gravity [m/s] (x forward, y left).
    yaw_rate_radps : float
        Yaw rate [rad/s], positive counter-clockwise (to the left).
    steer_rad : float
        Nose gear steering angle delta [rad], positive to the left.
    half_track_m : float
        Lateral distance a of each main gear from the centre line [m] (Table 5.2).
    main_behind_cg_m : float
        Distance b_r of the main gear behind the CG [m].
    nose_ahead_cg_m : float
        Distance b_f of the nose gear ahead of the CG [m].
    v_eps_mps : float
        Low-speed regularisation [m/s] (``TY_V_EPS``).

    Returns
    -------
    alpha_f, alpha_l, alpha_r : float
        Sideslip angles [rad]. The nose angle is taken in the steered wheel frame, which for
        forward motion equals ``delta - atan((v_y + b_f r) / v_x)`` of eq. (5.5) exactly.
    """
    # nose wheel centre velocity, rotated into the steered wheel frame
    vnx = vx_mps
    vny = vy_mps + nose_ahead_cg_m * yaw_rate_radps
    c = math.cos(steer_rad)
    s = math.sin(steer_rad)
    alpha_f = slip_angle(c * vnx + s * vny, -s * vnx + c * vny, v_eps_mps)
    v_lat_main = vy_mps - main_behind_cg_m * yaw_rate_radps
    alpha_l = slip_angle(vx_mps - half_track_m * yaw_rate_radps, v_lat_main, v_eps_mps)
    alpha_r = slip_angle(vx_mps + half_track_m * yaw_rate_radps, v_lat_main, v_eps_mps)
    return alpha_f, alpha_l, alpha_r


@kernel
def static_normal_loads(
    mass_kg: float, main_behind_cg_m: float, nose_ahead_cg_m: float
) -> tuple[float, float]:
    """Static vertical loads on the nose gear and on EACH main gear (section 5.4.2).

    Parameters
    ----------
    mass_kg : float
        Aircraft mass [kg].
    main_behind_cg_m, nose_ahead_cg_m : float
        Gear distances b_r and b_f from the CG [m].

    Returns
    -------
    f_nose_n, f_main_each_n : float
        ``m g b_r / (b_f + b_r)`` and ``m g b_f / (2 (b_f + b_r))`` [N]; weight transfer is
        neglected as in the thesis.
    """
    w = mass_kg * G0_MPS2
    base = nose_ahead_cg_m + main_behind_cg_m
    return w * main_behind_cg_m / base, 0.5 * w * nose_ahead_cg_m / base


@kernel
def longitudinal_force(slip_ratio: float, normal_force_n: float, tyre: np.ndarray) -> float:
    """Longitudinal force of a braked wheel as function of its slip ratio.

    Parameters
    ----------
    slip_ratio : float
        ``v_slip,Long / v_G`` [-] (eq. 3.15: ``k_x = 1 - slip_ratio``), 0 free rolling, 1 locked.
    normal_force_n : float
        Vertical load f_n [N].
    tyre : ndarray
        Tyre parameter array (``TY_*``).

    Returns
    -------
    float
        Braking force magnitude [N], ``mu f_n tanh(C_x s / mu)`` with ``C_x`` the slip stiffness
        per unit load; saturates at the friction limit ``mu f_n`` (eq. 3.7 in pure longitudinal
        slip, smooth interpolation of adhesion and sliding).
    """
    mu = tyre[TY_MU]
    if normal_force_n <= 0.0 or mu <= 0.0:
        return 0.0
    return mu * normal_force_n * math.tanh(tyre[TY_CX_PER_LOAD] * slip_ratio / mu)


@kernel
def lateral_force_limit(normal_force_n: float, longitudinal_force_n: float, mu: float) -> float:
    """Lateral friction limit left beside a longitudinal force (friction circle) [N].

    ``sqrt((mu f_n)^2 - F_x^2)``, 0 when the longitudinal force alone uses the whole friction:
    combined slip saturates earlier (thesis section 3.3.1, vector addition of eqs. 3.7/3.8).
    Pass the result as ``force_limit_n`` of :func:`lateral_force` for a braked or driven wheel.
    """
    f_max = mu * normal_force_n
    rest = f_max * f_max - longitudinal_force_n * longitudinal_force_n
    return math.sqrt(rest) if rest > 0.0 else 0.0
