"""The complete onboard plant: 3-DOF body, ETS motors and converters, thermal network, APU,
main engines, brakes -- one right-hand side ``plant_rhs(x, u, P)`` over one flat state vector.

This is the model :mod:`etaxi_cosim.onboard.simulate` integrates with a fixed-step RK4 and
:mod:`etaxi_cosim.onboard.reference` with ``scipy.integrate.solve_ivp``. Besides the physical
states it carries energy and mass accumulators, so that the energy balance of the issue and the
fuel/emission totals are integrated with the same accuracy as the motion.

State ``x`` (``X_*``): body (6, :mod:`.dynamics`), engine thrust per engine slot [N] (4), coil
and stator temperatures of the left and right motor [deg C] (4), fuel of APU and engines [kg],
engine emissions CO2/CO/HC/NOx [kg] (APU emissions are fuel times constant indices), and the
energy integrals [J] listed at ``X_E_SUPPLY ... X_E_HEAT_OUT``.

Inputs ``u`` (``U_*``), held constant over a step (zero-order hold of the controller): motor
torque commands, brake torques, tug force, steering, standing time, ETS/APU on flags, number of
engine starts drawing bleed air, thrust command per engine, engine modes and times in mode.
"""

from __future__ import annotations

import numpy as np

from . import apu as _ap
from . import brakes as _br
from . import converter as _cv
from . import dynamics as _dy
from . import engine as _en
from . import motor as _mo
from . import rolling as _ro
from . import thermal as _th
from . import tyre as _ty
from ._jitcache import kernel

N_ENG_MAX = 4

# ---- plant state
X_BODY = 0
X_THRUST = 6  # .. 6 + N_ENG_MAX
X_COIL_L, X_STATOR_L, X_COIL_R, X_STATOR_R = 10, 11, 12, 13
X_FUEL_APU, X_FUEL_ENG = 14, 15
X_ENG_CO2, X_ENG_CO, X_ENG_HC, X_ENG_NOX = 16, 17, 18, 19
X_E_SUPPLY = 20  #: electrical energy drawn from the APU-generator by the ETS (4.31) [J]
X_E_MECH = 21  #: mechanical work of the motors, sum of T omega [J]
X_E_CU = 22  #: copper losses (4.16) [J]
X_E_CONV = 23  #: converter and supply losses (4.30) [J]
X_E_DISS = 24  #: regenerated energy burnt in the braking resistor [J]
X_E_THRUST = 25  #: work of the engine thrust [J]
X_E_EXT = 26  #: work of the tug [J]
X_E_TYRE = 27  #: lateral tyre slip losses [J]
X_E_BRAKE = 28  #: brake (and braked-tyre slip) losses [J]
X_E_RESIST = 29  #: rolling resistance and drag losses [J]
X_E_GRADE = 30  #: work against gravity [J]
X_E_HEAT_OUT = 31  #: heat from both stators to the ambient and the airgap air [J]
N_X = 32

# ---- plant inputs
U_TCMD_L, U_TCMD_R, U_BRAKE_L, U_BRAKE_R, U_EXT, U_STEER, U_STANDING = 0, 1, 2, 3, 4, 5, 6
U_ETS_ON, U_APU_ON, U_STARTS, U_THRUST_CMD = 7, 8, 9, 10
U_ENG_MODE = 11  # .. 11 + N_ENG_MAX
U_ENG_TIME = 15  # .. 15 + N_ENG_MAX
N_U = 19

# ---- plant outputs (algebraic, for logging)
Y_TORQUE_L, Y_TORQUE_R, Y_IQ_L, Y_IQ_R, Y_PE_L, Y_PE_R, Y_PCU_L, Y_PCU_R = range(8)
Y_P_SUPPLY, Y_P_APU, Y_FF_APU, Y_FF_ENG, Y_THRUST, Y_OMEGA_L, Y_OMEGA_R = range(8, 15)
Y_P_CONV, Y_P_DISS, Y_TLIM_L, Y_TLIM_R = 15, 16, 17, 18
N_Y = 19

# ---- parameter blocks of the flat array P
OFF_DYN = 0
OFF_MO = OFF_DYN + _dy.N_PARAMS
OFF_CV = OFF_MO + _mo.MO_N
OFF_TH = OFF_CV + _cv.CV_N
OFF_AP = OFF_TH + _th.TH_N
OFF_EN = OFF_AP + _ap.AP_N
N_P = OFF_EN + _en.EN_N


def pack_plant(
    dyn: np.ndarray,
    motor: np.ndarray,
    converter: np.ndarray,
    thermal: np.ndarray,
    apu: np.ndarray,
    engine: np.ndarray,
) -> np.ndarray:
    """Concatenate the parameter arrays of the component models into ``P``."""
    out = np.concatenate([dyn, motor, converter, thermal, apu, engine]).astype(np.float64)
    assert out.size == N_P
    return out


@kernel(inline="always")
def _drive_and_slow_rhs(x, u, P, dx, y, om_l, om_r):
    """Motors, converters, engines, thermal network, APU and their accumulators.

    The part of :func:`plant_rhs` that does not depend on the body forces, at the rotor speeds
    ``om_l``, ``om_r``: motors (4.2-4.9), converters (4.30, 4.31), thermal network
    (4.16-4.29), APU (Table 4.5) and engines. Writes ``dx`` of the thrust, temperature, fuel,
    emission and electrical / thermal energy states and every output ``y``; returns the
    delivered motor torques and the total engine thrust ``(T_l, T_r, F_thrust)``.
    """
    mo = P[OFF_MO : OFF_MO + _mo.MO_N]
    cv = P[OFF_CV : OFF_CV + _cv.CV_N]
    th = P[OFF_TH : OFF_TH + _th.TH_N]
    ap = P[OFF_AP : OFF_AP + _ap.AP_N]
    en = P[OFF_EN : OFF_EN + _en.EN_N]
    ets_on = u[U_ETS_ON] > 0.5
    if ets_on:
        tl, iql, _, _, pel, _, pcul = _mo.operating_point(u[U_TCMD_L], om_l, 0.0, mo)
        tr, iqr, _, _, per, _, pcur = _mo.operating_point(u[U_TCMD_R], om_r, 0.0, mo)
        sup_l, loss_l, diss_l = _cv.converter_power(pel, cv)
        sup_r, loss_r, diss_r = _cv.converter_power(per, cv)
    else:
        tl = tr = iql = iqr = pel = per = pcul = pcur = 0.0
        sup_l = loss_l = diss_l = sup_r = loss_r = diss_r = 0.0
    # engines: thrust lag per engine, fuel and emissions
    n_eng = int(en[_en.EN_COUNT])
    thrust = 0.0
    ff_eng = 0.0
    e_co2 = e_co = e_hc = e_nox = 0.0
    for k in range(N_ENG_MAX):
        if k < n_eng:
            mode = int(u[U_ENG_MODE + k])
            tim = u[U_ENG_TIME + k]
            f = x[X_THRUST + k]
            target = _en.thrust_target_n(mode, tim, u[U_THRUST_CMD], en)
            dx[X_THRUST + k] = _en.thrust_rate_nps(f, target, en)
            ff = _en.fuel_flow_kgps(mode, tim, f, en)
            c2, c1, h1, n1 = _en.emission_rates_kgps(ff, f, en)
            thrust += f
            ff_eng += ff
            e_co2 += c2
            e_co += c1
            e_hc += h1
            e_nox += n1
        else:
            dx[X_THRUST + k] = 0.0
    # thermal network of both motors
    dcl, dsl = _th.thermal_rhs(x[X_COIL_L], x[X_STATOR_L], pcul, om_l, th)
    dcr, dsr = _th.thermal_rhs(x[X_COIL_R], x[X_STATOR_R], pcur, om_r, th)
    dx[X_COIL_L] = dcl
    dx[X_STATOR_L] = dsl
    dx[X_COIL_R] = dcr
    dx[X_STATOR_R] = dsr
    _, qcl, qrl, qal, _ = _th.heat_flows(x[X_COIL_L], x[X_STATOR_L], th)
    _, qcr, qrr, qar, _ = _th.heat_flows(x[X_COIL_R], x[X_STATOR_R], th)
    # APU
    p_supply = sup_l + sup_r
    if u[U_APU_ON] > 0.5:
        p_apu = _ap.apu_power_w(p_supply, u[U_STARTS], ap)
        ff_apu = _ap.fuel_flow_kgps(p_apu, ap)
    else:
        p_apu = 0.0
        ff_apu = 0.0
    dx[X_FUEL_APU] = ff_apu
    dx[X_FUEL_ENG] = ff_eng
    dx[X_ENG_CO2] = e_co2
    dx[X_ENG_CO] = e_co
    dx[X_ENG_HC] = e_hc
    dx[X_ENG_NOX] = e_nox
    # energy accumulators of the drive and the motors' heat
    dx[X_E_SUPPLY] = p_supply
    dx[X_E_MECH] = tl * om_l + tr * om_r
    dx[X_E_CU] = pcul + pcur
    dx[X_E_CONV] = loss_l + loss_r
    dx[X_E_DISS] = diss_l + diss_r
    dx[X_E_HEAT_OUT] = qcl + qrl + qal + qcr + qrr + qar
    # outputs
    y[Y_TORQUE_L] = tl
    y[Y_TORQUE_R] = tr
    y[Y_IQ_L] = iql
    y[Y_IQ_R] = iqr
    y[Y_PE_L] = pel
    y[Y_PE_R] = per
    y[Y_PCU_L] = pcul
    y[Y_PCU_R] = pcur
    y[Y_P_SUPPLY] = p_supply
    y[Y_P_APU] = p_apu
    y[Y_FF_APU] = ff_apu
    y[Y_FF_ENG] = ff_eng
    y[Y_THRUST] = thrust
    y[Y_OMEGA_L] = om_l
    y[Y_OMEGA_R] = om_r
    y[Y_P_CONV] = loss_l + loss_r
    y[Y_P_DISS] = diss_l + diss_r
    y[Y_TLIM_L] = _mo.torque_limit_nm(om_l, mo)
    y[Y_TLIM_R] = _mo.torque_limit_nm(om_r, mo)
    return tl, tr, thrust


@kernel
def plant_rhs(x, u, P, dx, aux, y, udyn):
    """Time derivative of the plant state (writes ``dx``, dynamics ``aux`` and outputs ``y``).

    Parameters
    ----------
    x : ndarray (N_X,)
        Plant state.
    u : ndarray (N_U,)
        Held inputs.
    P : ndarray (N_P,)
        Parameters (:func:`pack_plant`).
    dx, aux, y : ndarray
        Outputs: derivative (N_X), dynamics forces (``dynamics.N_AUX``), algebraic outputs (N_Y).
    udyn : ndarray (dynamics.N_INPUTS,)
        Work array.

    Notes
    -----
    Motors (4.2-4.9, quasi-static current loop: ``di_q/dt = 0``), converters (4.30, 4.31),
    thermal network (4.16-4.29), APU (Table 4.5), engines (ICAO idle, first-order thrust); the
    body is :func:`etaxi_cosim.onboard.dynamics.rhs_into`. With the ETS switched off the motors
    carry no current and the converters draw nothing.
    """
    pd = P[OFF_DYN : OFF_DYN + _dy.N_PARAMS]
    rad = pd[_dy.DY_RADIUS]
    a_r = pd[_dy.DY_HALF_TRACK]
    vx = x[_dy.VX]
    r = x[_dy.R]
    om_l = (vx - a_r * r) / rad
    om_r = (vx + a_r * r) / rad
    tl, tr, thrust = _drive_and_slow_rhs(x, u, P, dx, y, om_l, om_r)
    # body
    udyn[_dy.U_TORQUE_L] = tl
    udyn[_dy.U_TORQUE_R] = tr
    udyn[_dy.U_BRAKE_L] = u[U_BRAKE_L]
    udyn[_dy.U_BRAKE_R] = u[U_BRAKE_R]
    udyn[_dy.U_THRUST] = thrust
    udyn[_dy.U_EXT_FORCE] = u[U_EXT]
    udyn[_dy.U_STEER] = u[U_STEER]
    udyn[_dy.U_STANDING] = u[U_STANDING]
    _dy.rhs_into(0.0, x[0:6], udyn, pd, dx[0:6], aux)
    # energy accumulators of the body
    dx[X_E_THRUST] = thrust * vx
    dx[X_E_EXT] = u[U_EXT] * vx
    dx[X_E_TYRE] = aux[_dy.A_P_TYRE]
    dx[X_E_BRAKE] = aux[_dy.A_P_BRAKE]
    dx[X_E_RESIST] = aux[_dy.A_P_RESIST]
    dx[X_E_GRADE] = aux[_dy.A_P_GRADE]


@kernel
def plant_rhs_stuck(x, u, P, dx, y):
    """Time derivative of the plant state while the aircraft is stuck (:func:`holds_still`).

    The body stands: its velocities are held at exactly zero, so positions, heading and
    velocities do not change, the wheels and rotors do not turn (``omega = 0``) and no force
    does work -- thrust, tug, tyre, brake, rolling-resistance and slope power are all zero.
    Only the slow states evolve: engine thrust lag, motor currents at standstill and their
    copper losses, the thermal network (4.16-4.29), APU, fuel, emissions and the electrical
    energy integrals, as in :func:`plant_rhs` at ``omega = 0``.
    """
    _drive_and_slow_rhs(x, u, P, dx, y, 0.0, 0.0)
    for i in range(6):
        dx[i] = 0.0
    dx[X_E_THRUST] = 0.0
    dx[X_E_EXT] = 0.0
    dx[X_E_TYRE] = 0.0
    dx[X_E_BRAKE] = 0.0
    dx[X_E_RESIST] = 0.0
    dx[X_E_GRADE] = 0.0


@kernel
def rk4_step(x, u, P, dt, k1, k2, k3, k4, xt, aux, y, aux2, y2, udyn):
    """One classical Runge-Kutta step of :func:`plant_rhs` with the inputs held (in place).

    ``aux`` and ``y`` hold the outputs at the *start* of the step on return (the first stage);
    ``aux2``, ``y2`` are scratch arrays for the other stages.
    """
    n = x.size
    plant_rhs(x, u, P, k1, aux, y, udyn)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k1[i]
    plant_rhs(xt, u, P, k2, aux2, y2, udyn)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k2[i]
    plant_rhs(xt, u, P, k3, aux2, y2, udyn)
    for i in range(n):
        xt[i] = x[i] + dt * k3[i]
    plant_rhs(xt, u, P, k4, aux2, y2, udyn)
    for i in range(n):
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


#: RK4 is stable for real eigenvalues with |lambda| h < 2.78; substeps keep |lambda| h below this
RK4_STABLE_LAMBDA_H = 2.0


@kernel
def stiffness_estimate(x, u, P):
    """Largest decay rate of the fast plant modes at the current state [1/s].

    The modes that limit an explicit step are all dampers that stiffen near standstill:
    lateral tyre damping ``(c_f + 2 c_r) / (m w)`` and yaw damping
    ``(b_f^2 c_f + 2 b_r^2 c_r) / (J_z w)`` with ``w = sqrt(v_x^2 + v_eps^2)`` (the slip-angle
    regularisation of :mod:`.tyre`), the smoothed brake-force direction
    ``F_b v_eps^2 / (m (v^2 + v_eps^2)^1.5)`` of :mod:`.brakes`, and the linear zone of the
    rolling resistance (3.11) ``mu_b g / (omega_r R)``.
    """
    pd = P[OFF_DYN : OFF_DYN + _dy.N_PARAMS]
    m = pd[_dy.DY_MASS]
    ty = pd[_dy.OFF_TYRE : _dy.OFF_TYRE + _ty.TY_N]
    ro = pd[_dy.OFF_ROLL : _dy.OFF_ROLL + _ro.RO_N]
    br = pd[_dy.OFF_BRAKE : _dy.OFF_BRAKE + _br.BR_N]
    vx = x[_dy.VX]
    eps = ty[_ty.TY_V_EPS]
    w = np.sqrt(vx * vx + eps * eps)
    cf = ty[_ty.TY_C_NOSE]
    cr = 2.0 * ty[_ty.TY_C_MAIN]
    bf = pd[_dy.DY_B_F]
    brr = pd[_dy.DY_B_R]
    lam = max((cf + cr) / (m * w), (bf * bf * cf + brr * brr * cr) / (pd[_dy.DY_JZ] * w))
    veps_b = br[_br.BR_V_EPS_MPS]
    f_b = (u[U_BRAKE_L] + u[U_BRAKE_R]) / pd[_dy.DY_RADIUS]
    q = vx * vx + veps_b * veps_b
    lam = max(lam, f_b * veps_b * veps_b / (m * q * np.sqrt(q)))
    v_r = ro[_ro.RO_OMEGA_R] * pd[_dy.DY_RADIUS]
    if abs(vx) < 2.0 * v_r:
        lam = max(lam, ro[_ro.RO_MU_B_MAX] * _ty.G0_MPS2 / v_r)
    return lam


@kernel
def substeps(x, u, P, dt):
    """Number of RK4 substeps for a control step ``dt`` (1 ... 16)."""
    n = int(stiffness_estimate(x, u, P) * dt / RK4_STABLE_LAMBDA_H) + 1
    return min(n, 16)


# --------------------------------------------------------------------------------------------
# stuck state (static friction at standstill)
# --------------------------------------------------------------------------------------------

#: the aircraft counts as standing when every wheel contact moves slower than this fraction of
#: the brake-force smoothing speed ``BR_V_EPS_MPS`` (within that band the smoothed brake law of
#: :mod:`.brakes` is a viscous stand-in for static friction: it lets a held aircraft creep)
STICK_SPEED_FRACTION = 0.5


@kernel
def holds_still(x, u, P):
    """True when the aircraft stands and its brakes hold the applied forces (stuck state).

    The stuck condition of a Karnopp friction model for the brakes, checked at the start of a
    control step with the held inputs ``u``:

    * standing: the wheel contacts move slower than ``STICK_SPEED_FRACTION * BR_V_EPS_MPS``
      (``|v_x| + a_r |r|`` longitudinally, ``|v_y| + max(b_f, b_r) |r|`` laterally);
    * braked and held: on each main gear the brakes are applied and the applied longitudinal
      force -- its motor torque over the wheel radius (4.9 at standstill) plus half of the
      engine thrust, the tug force and the slope force (5.1) -- does not exceed what they hold
      (:func:`.brakes.static_brake_force`).

    Released brakes never hold: the rolling resistance keeps its regularised law (3.11), with
    which the full model sets a standing aircraft in motion. The lateral tyre forces and the
    nose-wheel force vanish at standstill (slip angles 5.5 of a body at rest are zero).
    """
    pd = P[OFF_DYN : OFF_DYN + _dy.N_PARAMS]
    br = pd[_dy.OFF_BRAKE : _dy.OFF_BRAKE + _br.BR_N]
    if u[U_BRAKE_L] <= 0.0 or u[U_BRAKE_R] <= 0.0:
        return False
    v_stick = STICK_SPEED_FRACTION * br[_br.BR_V_EPS_MPS]
    a_r = pd[_dy.DY_HALF_TRACK]
    b_r = pd[_dy.DY_B_R]
    b_f = pd[_dy.DY_B_F]
    r = abs(x[_dy.R])
    if abs(x[_dy.VX]) + a_r * r >= v_stick:
        return False
    if abs(x[_dy.VY]) + max(b_f, b_r) * r >= v_stick:
        return False
    ty = pd[_dy.OFF_TYRE : _dy.OFF_TYRE + _ty.TY_N]
    mo = P[OFF_MO : OFF_MO + _mo.MO_N]
    en = P[OFF_EN : OFF_EN + _en.EN_N]
    m = pd[_dy.DY_MASS]
    rad = pd[_dy.DY_RADIUS]
    tl = 0.0
    tr = 0.0
    if u[U_ETS_ON] > 0.5:
        tl = _mo.operating_point(u[U_TCMD_L], 0.0, 0.0, mo)[0]
        tr = _mo.operating_point(u[U_TCMD_R], 0.0, 0.0, mo)[0]
    thrust = 0.0
    for k in range(int(en[_en.EN_COUNT])):
        thrust += x[X_THRUST + k]
    f_common = 0.5 * (thrust + u[U_EXT] - _ro.grade_force(m, pd[_dy.DY_GRADE]))
    _, f_main = _ty.static_normal_loads(m, b_r, b_f)
    cap_l = _br.static_brake_force(u[U_BRAKE_L], f_main, rad, ty)
    cap_r = _br.static_brake_force(u[U_BRAKE_R], f_main, rad, ty)
    return abs(tl / rad + f_common) <= cap_l and abs(tr / rad + f_common) <= cap_r


@kernel
def stick(x, u, P):
    """Enter the stuck state: the body velocities become exactly zero.

    The little kinetic energy left (the aircraft moved slower than the stick speed of
    :func:`holds_still`) is booked as dissipated in the brakes that hold it, so that the energy
    balance stays closed.
    """
    pd = P[OFF_DYN : OFF_DYN + _dy.N_PARAMS]
    ke = _dy.kinetic_energy(x[0:6], pd)
    x[_dy.VX] = 0.0
    x[_dy.VY] = 0.0
    x[_dy.R] = 0.0
    x[X_E_BRAKE] += ke


@kernel
def rk4_step_stuck(x, u, P, dt, k1, k2, k3, k4, xt, y, y2):
    """One RK4 step of :func:`plant_rhs_stuck` (the slow states of a stuck aircraft, in place).

    No substeps: the stiff modes of :func:`stiffness_estimate` are those of the body, which
    stands still; the slow states (thermal network, engine thrust lag, integrators) have time
    constants far above ``dt``. ``y`` holds the outputs at the step start on return.
    """
    n = x.size
    plant_rhs_stuck(x, u, P, k1, y)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k1[i]
    plant_rhs_stuck(xt, u, P, k2, y2)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k2[i]
    plant_rhs_stuck(xt, u, P, k3, y2)
    for i in range(n):
        xt[i] = x[i] + dt * k3[i]
    plant_rhs_stuck(xt, u, P, k4, y2)
    for i in range(n):
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
