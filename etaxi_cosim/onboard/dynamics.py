"""Three-degree-of-freedom ground dynamics of the taxiing aircraft (thesis eqs. 5.1-5.3).

The aircraft is a rigid body on flat (optionally uniformly sloped) ground with a steerable nose
wheel and two main gears (thesis Figure 5.1). States, in the body frame of the centre of
gravity (x forward, y left, z up; yaw counter-clockwise):

====  =========  ==========================================
idx   name       meaning [unit]
====  =========  ==========================================
0     ``x_m``    position, global x [m]
1     ``y_m``    position, global y [m]
2     ``psi``    body yaw [rad]
3     ``vx``     body longitudinal speed v_x [m/s]
4     ``vy``     body lateral speed v_y [m/s]
5     ``r``      yaw rate [rad/s]
====  =========  ==========================================

Inputs ``u`` (index constants ``U_*``): motor torque at the left/right main wheel [N m] (signed,
positive drives forward), brake torque magnitude left/right [N m] (>= 0, acts against the wheel
rotation, per main gear), engine thrust [N] (total, along body x), an external longitudinal force [N] (a
pushback tug), the nose-wheel steering angle [rad] and the standing time [s] of the breakaway
model.

Equations (5.1)-(5.3), with the *real* slip angles (5.5) of all three tyres (no ``beta = 0``
shortcut; :func:`etaxi_cosim.onboard.tyre.slip_angles`), smooth saturating lateral forces
(:func:`etaxi_cosim.onboard.tyre.lateral_force`, friction limit ``mu f_n`` from the static
loads), rolling resistance with breakaway (3.9-3.11), aerodynamic drag (6.5) and slope
(:mod:`etaxi_cosim.onboard.rolling`)::

    (m + 2 J_rot/R^2) dv_x/dt = m r v_y + F_x
    m dv_y/dt                 = -m r v_x + F_y
    (J_z + 2 a^2 J_rot/R^2) dr/dt = M_z

    F_x = -F_cf sin(delta) + (T_l + T_r)/R - F_brake - F_res + F_thrust + F_ext
    F_y = F_yl + F_yr + F_cf cos(delta)
    M_z = b_f F_cf cos(delta) + a (F_xr - F_xl) - b_r (F_yl + F_yr)

The main wheels roll without longitudinal slip (section 5.1), so each direct-drive rotor turns
at its wheel speed ``omega_l,r = (v_x -+ a r)/R``; its inertia ``J_rot`` enters as the added
mass and yaw inertia above (the cross terms cancel between the two sides). Braked wheels are
solved quasi-statically with the anti-skid law (3.15, 3.16) of
:func:`etaxi_cosim.onboard.brakes.braked_wheel_force`; near standstill the brake force direction
is smoothed, a stiff viscous hold.

``psi`` is the *body* yaw: on a pushback leg it differs by pi from the travelled course.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import brakes as _br
from . import rolling as _ro
from . import tyre as _ty
from ._jitcache import kernel


def _inline(compiled):
    """The same kernel source compiled for inlining into the callers of this module (numba
    ``inline="always"``): the component models stay in their modules, the hot loop avoids the
    call and reference-count overhead of passing parameter arrays between compiled functions."""
    return kernel(inline="always")(compiled.py_func)


_slip_angles = _inline(_ty.slip_angles)
_lateral_force = _inline(_ty.lateral_force)
_static_normal_loads = _inline(_ty.static_normal_loads)
_rolling_force = _inline(_ro.rolling_force)
_aero_drag_force = _inline(_ro.aero_drag_force)
_grade_force = _inline(_ro.grade_force)

# ---- states
X_M, Y_M, PSI, VX, VY, R = 0, 1, 2, 3, 4, 5
N_STATES = 6
STATE_NAMES = ("x_m", "y_m", "psi_rad", "vx_mps", "vy_mps", "yaw_rate_radps")

# ---- inputs
U_TORQUE_L, U_TORQUE_R, U_BRAKE_L, U_BRAKE_R, U_THRUST, U_EXT_FORCE, U_STEER, U_STANDING = range(8)
N_INPUTS = 8
INPUT_NAMES = (
    "torque_left_nm",
    "torque_right_nm",
    "brake_left_nm",
    "brake_right_nm",
    "thrust_n",
    "external_force_n",
    "steer_rad",
    "standing_time_s",
)

# ---- parameters (flat array: DY_* block, then the tyre block, then the rolling block)
DY_MASS = 0  #: aircraft mass m [kg]
DY_JZ = 1  #: yaw inertia J_z [kg m^2]
DY_HALF_TRACK = 2  #: a_r [m]
DY_B_R = 3  #: b_r, main gear behind CG [m]
DY_B_F = 4  #: b_f, nose gear ahead of CG [m]
DY_RADIUS = 5  #: R_R main wheel radius [m]
DY_J_ROTOR = 6  #: rotor (+ wheel) inertia per main gear [kg m^2]
DY_GRADE = 7  #: constant slope along body x, rise/run [-]
DY_N = 8
OFF_TYRE = DY_N
OFF_ROLL = OFF_TYRE + _ty.TY_N
OFF_BRAKE = OFF_ROLL + _ro.RO_N
N_PARAMS = OFF_BRAKE + _br.BR_N

# ---- auxiliary outputs of forces()
A_FCF, A_FYL, A_FYR = 0, 1, 2  #: nose cornering force, main lateral forces [N]
A_ALPHA_F, A_ALPHA_L, A_ALPHA_R = 3, 4, 5  #: slip angles [rad]
A_F_ROLL, A_F_AERO, A_F_GRADE = 6, 7, 8  #: resistances along x [N] (sign of v_x)
A_F_BRAKE_L, A_F_BRAKE_R = 9, 10  #: brake forces at the contact [N] (sign of wheel speed)
A_OMEGA_L, A_OMEGA_R = 11, 12  #: main wheel (= rotor) speeds [rad/s]
A_P_TYRE = 13  #: power dissipated by lateral tyre slip [W] (>= 0)
A_P_BRAKE = 14  #: power dissipated in the brakes [W] (>= 0)
A_P_RESIST = 15  #: power of rolling resistance + drag [W] (>= 0)
A_P_GRADE = 16  #: power against gravity [W]
N_AUX = 17


@dataclass(frozen=True)
class BodyParameters:
    """Rigid-body data of the 3-DOF model (thesis Tables 5.2 / 6.1).

    Attributes
    ----------
    mass_kg : float
        Aircraft mass including the ETS [kg].
    yaw_inertia_kgm2 : float
        J_z [kg m^2].
    main_gear_half_track_m, main_gear_behind_cg_m, nose_gear_ahead_cg_m : float
        a_r, b_r, b_f [m].
    wheel_radius_m : float
        R_R [m].
    rotor_inertia_kgm2 : float
        Inertia turning with each driven main wheel [kg m^2] (Table 4.1 rotor, 0 without ETS).
    grade : float
        Constant slope along the body x axis (rise/run) [-], positive uphill.
    """

    mass_kg: float
    yaw_inertia_kgm2: float
    main_gear_half_track_m: float
    main_gear_behind_cg_m: float
    nose_gear_ahead_cg_m: float
    wheel_radius_m: float
    rotor_inertia_kgm2: float = 0.0
    grade: float = 0.0


def pack_parameters(
    body: BodyParameters, tyre: np.ndarray, rolling: np.ndarray, brakes: np.ndarray
) -> np.ndarray:
    """The flat parameter array of :func:`rhs` (``DY_*``, tyre, rolling and brake blocks).

    Parameters
    ----------
    body : BodyParameters
    tyre : ndarray
        :meth:`etaxi_cosim.onboard.tyre.Tyre.to_array`.
    rolling : ndarray
        :meth:`etaxi_cosim.onboard.rolling.Rolling.to_array`.
    brakes : ndarray
        :meth:`etaxi_cosim.onboard.brakes.BrakesSection.to_array`.
    """
    p = np.zeros(N_PARAMS)
    p[DY_MASS] = body.mass_kg
    p[DY_JZ] = body.yaw_inertia_kgm2
    p[DY_HALF_TRACK] = body.main_gear_half_track_m
    p[DY_B_R] = body.main_gear_behind_cg_m
    p[DY_B_F] = body.nose_gear_ahead_cg_m
    p[DY_RADIUS] = body.wheel_radius_m
    p[DY_J_ROTOR] = body.rotor_inertia_kgm2
    p[DY_GRADE] = body.grade
    p[OFF_TYRE : OFF_TYRE + _ty.TY_N] = tyre
    p[OFF_ROLL : OFF_ROLL + _ro.RO_N] = rolling
    p[OFF_BRAKE : OFF_BRAKE + _br.BR_N] = brakes
    return p


@kernel(inline="always")
def forces(x, u, p, aux):
    """Tyre, resistance and brake forces of the state ``x`` under inputs ``u``.

    Writes the ``A_*`` entries of ``aux`` (length :data:`N_AUX`) and returns nothing; see
    :func:`rhs_into` for the equations. Pure function of its arguments.
    """
    m = p[DY_MASS]
    a_r = p[DY_HALF_TRACK]
    b_r = p[DY_B_R]
    b_f = p[DY_B_F]
    rad = p[DY_RADIUS]
    ty = p[OFF_TYRE : OFF_TYRE + _ty.TY_N]
    ro = p[OFF_ROLL : OFF_ROLL + _ro.RO_N]
    vx = x[VX]
    vy = x[VY]
    r = x[R]
    delta = u[U_STEER]
    # slip angles (5.5) and saturating lateral forces (5.4, smooth)
    alpha_f, alpha_l, alpha_r = _slip_angles(vx, vy, r, delta, a_r, b_r, b_f, ty[_ty.TY_V_EPS])
    f_nose, f_main = _static_normal_loads(m, b_r, b_f)
    mu = ty[_ty.TY_MU]
    fcf = _lateral_force(alpha_f, ty[_ty.TY_C_NOSE], mu * f_nose)
    fyl = _lateral_force(alpha_l, ty[_ty.TY_C_MAIN], mu * f_main)
    fyr = _lateral_force(alpha_r, ty[_ty.TY_C_MAIN], mu * f_main)
    # resistances along body x (3.9-3.11, 6.5, slope)
    grade = p[DY_GRADE]
    cos_t = 1.0 / math.sqrt(1.0 + grade * grade)
    f_n = m * _ty.G0_MPS2 * cos_t
    f_roll = _rolling_force(vx, u[U_STANDING], f_n, ro)
    f_aero = _aero_drag_force(vx, ro)
    f_grade = _grade_force(m, grade)
    # brakes with anti-skid (3.15, 3.16), quasi-static braked wheel (brakes.braked_wheel_force);
    # its force is negative when rolling forwards, stored here as a resisting force
    om_l = (vx - a_r * r) / rad
    om_r = (vx + a_r * r) / rad
    br = p[OFF_BRAKE : OFF_BRAKE + _br.BR_N]
    fbl = -_br.braked_wheel_force(u[U_BRAKE_L], om_l * rad, f_main, rad, ty, br)[0]
    fbr = -_br.braked_wheel_force(u[U_BRAKE_R], om_r * rad, f_main, rad, ty, br)[0]
    # dissipated powers (for the energy balance)
    c = math.cos(delta)
    s = math.sin(delta)
    v_lat_nose = -s * vx + c * (vy + b_f * r)
    v_lat_main = vy - b_r * r
    aux[A_FCF] = fcf
    aux[A_FYL] = fyl
    aux[A_FYR] = fyr
    aux[A_ALPHA_F] = alpha_f
    aux[A_ALPHA_L] = alpha_l
    aux[A_ALPHA_R] = alpha_r
    aux[A_F_ROLL] = f_roll
    aux[A_F_AERO] = f_aero
    aux[A_F_GRADE] = f_grade
    aux[A_F_BRAKE_L] = fbl
    aux[A_F_BRAKE_R] = fbr
    aux[A_OMEGA_L] = om_l
    aux[A_OMEGA_R] = om_r
    aux[A_P_TYRE] = -(fcf * v_lat_nose + (fyl + fyr) * v_lat_main)
    aux[A_P_BRAKE] = fbl * om_l * rad + fbr * om_r * rad
    aux[A_P_RESIST] = (f_roll + f_aero) * vx
    aux[A_P_GRADE] = f_grade * vx


@kernel
def rhs_into(t, x, u, p, dx, aux):
    """Right-hand side of (5.1)-(5.3) plus kinematics, written into ``dx`` (and ``aux``).

    Parameters
    ----------
    t : float
        Time [s] (the model is autonomous; kept for the ``rhs(t, x, u, p)`` convention).
    x : ndarray, shape (6,)
        State (``X_M .. R``).
    u : ndarray, shape (8,)
        Inputs (``U_*``).
    p : ndarray
        Parameters from :func:`pack_parameters`.
    dx : ndarray, shape (6,)
        Output: time derivative of ``x``.
    aux : ndarray, shape (N_AUX,)
        Output: forces and powers (``A_*``).
    """
    forces(x, u, p, aux)
    m = p[DY_MASS]
    rad = p[DY_RADIUS]
    a_r = p[DY_HALF_TRACK]
    jrot = p[DY_J_ROTOR]
    m_x = m + 2.0 * jrot / (rad * rad)
    j_z = p[DY_JZ] + 2.0 * a_r * a_r * jrot / (rad * rad)
    delta = u[U_STEER]
    c = math.cos(delta)
    s = math.sin(delta)
    fcf = aux[A_FCF]
    fy_main = aux[A_FYL] + aux[A_FYR]
    fxl = u[U_TORQUE_L] / rad - aux[A_F_BRAKE_L]
    fxr = u[U_TORQUE_R] / rad - aux[A_F_BRAKE_R]
    f_res = aux[A_F_ROLL] + aux[A_F_AERO] + aux[A_F_GRADE]
    fx = -fcf * s + fxl + fxr - f_res + u[U_THRUST] + u[U_EXT_FORCE]
    fy = fy_main + fcf * c
    mz = p[DY_B_F] * fcf * c + a_r * (fxr - fxl) - p[DY_B_R] * fy_main
    vx = x[VX]
    vy = x[VY]
    r = x[R]
    cp = math.cos(x[PSI])
    sp = math.sin(x[PSI])
    dx[X_M] = vx * cp - vy * sp
    dx[Y_M] = vx * sp + vy * cp
    dx[PSI] = r
    dx[VX] = (m * r * vy + fx) / m_x
    dx[VY] = -r * vx + fy / m
    dx[R] = mz / j_z


@kernel
def rhs(t, x, u, p):
    """``dx/dt = f(t, x, u, p)`` of the 3-DOF model (python-control ``NonlinearIOSystem`` style).

    Same as :func:`rhs_into`, allocating the result. See the module docstring for states and
    inputs.
    """
    dx = np.empty(N_STATES)
    aux = np.empty(N_AUX)
    rhs_into(t, x, u, p, dx, aux)
    return dx


@kernel
def kinetic_energy(x, p):
    """Kinetic energy [J] of body and rotors: ``m_x v_x^2/2 + m v_y^2/2 + J_z' r^2/2``."""
    m = p[DY_MASS]
    rad = p[DY_RADIUS]
    jrot = p[DY_J_ROTOR]
    a_r = p[DY_HALF_TRACK]
    m_x = m + 2.0 * jrot / (rad * rad)
    j_z = p[DY_JZ] + 2.0 * a_r * a_r * jrot / (rad * rad)
    return 0.5 * (m_x * x[VX] ** 2 + m * x[VY] ** 2 + j_z * x[R] ** 2)
