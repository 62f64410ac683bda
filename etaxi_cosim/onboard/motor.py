"""Direct-drive PMSM wheel motor under i_d = 0 control, with axial scaling (thesis 4.2-4.4).

Electrical model (eq. 4.1) in the rotor d-q frame, torque (4.2), mechanical and electrical power
(4.3, 4.4). The controller keeps ``i_d = 0`` and limits ``|i_q|`` to the rated peak current below
the rated speed and to the rated mechanical power above it (4.9), so the torque-speed envelope
is a constant-torque line up to ``omega_hat = P_hat / T_hat`` (4.5) and a power hyperbola beyond.
No flux weakening: the voltage rises with speed and is only reported (4.6-4.8).

Axial scaling by lambda_A = l_A / l_A0 (4.10): R_s, L_s, psi_PM and the rated torque scale with
lambda_A (4.11-4.14); the rated current and the rated power stay, so the rated speed scales as
1/lambda_A (4.15). The rotor inertia is taken proportional to the axial length too (assumed:
the rotor is lengthened with the stack; the thesis gives only the reference value, Table 4.1).

Kernels are ``numba.njit(cache=True)`` scalar functions over the flat array of
:meth:`Motor.to_array` (the already-scaled machine), indexed by the ``MO_*`` constants.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel

# Index constants of the flat (scaled) motor parameter array.
MO_TORQUE_MAX_NM = 0  #: rated torque T_hat = lambda_A T_hat0 [N m] (4.14)
MO_POWER_MAX_W = 1  #: rated mechanical power P_hat = P_hat0 [W]
MO_CURRENT_MAX_A = 2  #: rated peak phase current I_hat = I_hat0 [A]
MO_R_OHM = 3  #: phase resistance R_s = lambda_A R_s0 [ohm] (4.11)
MO_L_H = 4  #: phase inductance L_s = lambda_A L_s0 [H] (4.12)
MO_PSI_WB = 5  #: permanent magnet flux psi_PM = lambda_A psi_PM0 [Wb] (4.13)
MO_POLE_PAIRS = 6  #: pole pairs p [-]
MO_J_ROTOR = 7  #: rotor inertia [kg m^2]
MO_LAMBDA = 8  #: sizing parameter lambda_A [-]
MO_OMEGA_RATED = 9  #: rated speed omega_hat = P_hat / T_hat [rad/s] (4.5, 4.15)
MO_KT = 10  #: torque constant 3/2 p psi_PM [N m/A] (4.2)
MO_INV_KT = 11  #: its inverse [A/(N m)] (saves a division per call)
MO_N = 12


@dataclass(frozen=True)
class MotorSection:
    """``[motor]`` of ``fleets/ets/<VARIANT>.toml``: the reference machine, Table 4.1.

    Attributes
    ----------
    rated_torque_nm : float
        T_hat0 [N m].
    rated_power_w : float
        P_hat_m0 [W].
    rated_peak_current_a : float
        I_hat0 [A].
    phase_resistance_ohm : float
        R_s0 [ohm].
    phase_inductance_h : float
        L_s0 [H].
    pm_flux_wb : float
        psi_PM0 [Wb].
    pole_pairs : int
        p [-].
    rotor_inertia_kgm2 : float
        Rotor inertia of the reference machine [kg m^2].
    axial_length_m : float
        l_A0 [m] (section 4.4).
    """

    rated_torque_nm: float
    rated_power_w: float
    rated_peak_current_a: float
    phase_resistance_ohm: float
    phase_inductance_h: float
    pm_flux_wb: float
    pole_pairs: int
    rotor_inertia_kgm2: float
    axial_length_m: float
    source: str = ""


@dataclass(frozen=True)
class ScalingSection:
    """``[scaling]``: sizing parameter lambda_A = l_A / l_A0 [-] (eq. 4.10)."""

    lambda_a: float
    source: str = ""


@dataclass(frozen=True)
class Motor:
    """One scaled ETS wheel motor: the reference machine and lambda_A.

    Attributes
    ----------
    reference : MotorSection
        Reference machine (Table 4.1).
    lambda_a : float
        Sizing parameter [-] (eq. 4.10).
    """

    reference: MotorSection
    lambda_a: float

    def __post_init__(self) -> None:
        if not (self.lambda_a > 0.0 and math.isfinite(self.lambda_a)):
            raise InputError(f"lambda_A must be positive, got {self.lambda_a}", field="lambda_a")

    @property
    def rated_torque_nm(self) -> float:
        """T_hat = lambda_A T_hat0 [N m] (4.14)."""
        return self.lambda_a * self.reference.rated_torque_nm

    @property
    def rated_speed_radps(self) -> float:
        """omega_hat = P_hat0 / (lambda_A T_hat0) [rad/s] (4.15)."""
        return self.reference.rated_power_w / self.rated_torque_nm

    @property
    def axial_length_m(self) -> float:
        """l_A = lambda_A l_A0 [m] (4.10)."""
        return self.lambda_a * self.reference.axial_length_m

    def to_array(self) -> np.ndarray:
        """Flat ``float64`` array of the scaled machine, indexed by ``MO_*``."""
        r = self.reference
        lam = self.lambda_a
        a = np.zeros(MO_N)
        a[MO_TORQUE_MAX_NM] = lam * r.rated_torque_nm
        a[MO_POWER_MAX_W] = r.rated_power_w
        a[MO_CURRENT_MAX_A] = r.rated_peak_current_a
        a[MO_R_OHM] = lam * r.phase_resistance_ohm
        a[MO_L_H] = lam * r.phase_inductance_h
        a[MO_PSI_WB] = lam * r.pm_flux_wb
        a[MO_POLE_PAIRS] = float(r.pole_pairs)
        a[MO_J_ROTOR] = lam * r.rotor_inertia_kgm2
        a[MO_LAMBDA] = lam
        a[MO_OMEGA_RATED] = r.rated_power_w / (lam * r.rated_torque_nm)
        a[MO_KT] = 1.5 * r.pole_pairs * lam * r.pm_flux_wb
        a[MO_INV_KT] = 1.0 / a[MO_KT]
        return a


def load_motor(variant: str = "ETS-1.0", lambda_a: float | None = None) -> Motor:
    """Load the motor of ETS variant ``variant``; ``lambda_a`` overrides its ``[scaling]``."""
    ref = load_section("ets", variant, "motor", MotorSection)
    check_numbers(
        ref,
        f"ets/{variant}.toml [motor]",
        positive=tuple(f for f in MotorSection.__annotations__ if f != "source"),
    )
    lam = load_section("ets", variant, "scaling", ScalingSection).lambda_a
    return Motor(reference=ref, lambda_a=lam if lambda_a is None else float(lambda_a))


@kernel
def torque_constant_nm_per_a(p: np.ndarray) -> float:
    """``dT/di_q = 3/2 p psi_PM`` [N m/A] (eq. 4.2)."""
    return p[MO_KT]


@kernel
def current_limit_a(omega_radps: float, p: np.ndarray) -> float:
    """Admissible ``|i_q|`` at rotor speed omega [A] (eq. 4.9).

    ``I_hat`` for ``|omega| <= omega_hat``; ``2/3 P_hat / (p |omega| psi_PM)`` above.
    """
    w = abs(omega_radps)
    if w <= p[MO_OMEGA_RATED]:
        return p[MO_CURRENT_MAX_A]
    return p[MO_POWER_MAX_W] / (w * torque_constant_nm_per_a(p))


@kernel
def torque_limit_nm(omega_radps: float, p: np.ndarray) -> float:
    """Maximum torque magnitude at rotor speed omega [N m]: T_hat, then P_hat/|omega|."""
    return torque_constant_nm_per_a(p) * current_limit_a(omega_radps, p)


@kernel
def quadrature_current_a(torque_cmd_nm: float, omega_radps: float, p: np.ndarray) -> float:
    """Quadrature current for a torque command, clipped to the limit (4.2, 4.9) [A]."""
    i_cmd = torque_cmd_nm * p[MO_INV_KT]
    i_lim = current_limit_a(omega_radps, p)
    return min(max(i_cmd, -i_lim), i_lim)


@kernel
def dq_voltages(
    i_q_a: float, omega_radps: float, di_q_dt_aps: float, p: np.ndarray
) -> tuple[float, float]:
    """Stator voltages with ``i_d = 0`` (eq. 4.1) [V].

    ``v_d = -p omega L_s i_q``, ``v_q = R_s i_q + L_s di_q/dt + psi_PM p omega``.
    ``omega`` is the mechanical rotor speed; ``p omega`` the electrical angular speed.
    """
    pw = p[MO_POLE_PAIRS] * omega_radps
    v_d = -pw * p[MO_L_H] * i_q_a
    v_q = p[MO_R_OHM] * i_q_a + p[MO_L_H] * di_q_dt_aps + p[MO_PSI_WB] * pw
    return v_d, v_q


@kernel
def copper_loss_w(i_q_a: float, p: np.ndarray) -> float:
    """Resistive (copper) losses ``3/2 R_s i_q^2`` [W] = ``3 R_s I_rms^2`` (eq. 4.16)."""
    return 1.5 * p[MO_R_OHM] * i_q_a * i_q_a


@kernel
def operating_point(
    torque_cmd_nm: float, omega_radps: float, di_q_dt_aps: float, p: np.ndarray
) -> tuple[float, float, float, float, float, float, float]:
    """Motor response to a torque command at rotor speed omega.

    Parameters
    ----------
    torque_cmd_nm : float
        Commanded torque [N m] (positive drives in the positive rotation direction).
    omega_radps : float
        Rotor (= wheel, direct drive) speed [rad/s].
    di_q_dt_aps : float
        Rate of the quadrature current [A/s]; pass 0 for the quasi-static model (the current
        loop settles far below 1 s, chapter 4 introduction).
    p : ndarray
        Scaled motor parameter array (``MO_*``).

    Returns
    -------
    torque_nm, i_q_a, v_d_v, v_q_v, p_e_w, p_m_w, p_cu_w : float
        Delivered torque (after the limits of 4.9) [N m], quadrature current [A], d-q voltages
        [V] (4.1), electrical power ``3/2 i_q v_q`` [W] (4.4), mechanical power ``T omega`` [W]
        (4.3), copper losses [W] (4.16). With ``di_q/dt = 0``, ``p_e - p_m = p_cu`` exactly.
    """
    i_q = quadrature_current_a(torque_cmd_nm, omega_radps, p)
    torque = torque_constant_nm_per_a(p) * i_q
    v_d, v_q = dq_voltages(i_q, omega_radps, di_q_dt_aps, p)
    p_e = 1.5 * i_q * v_q
    p_m = torque * omega_radps
    return torque, i_q, v_d, v_q, p_e, p_m, copper_loss_w(i_q, p)


@kernel
def peak_voltage_v(v_d_v: float, v_q_v: float) -> float:
    """Peak phase voltage ``sqrt(v_d^2 + v_q^2)`` [V] (eq. 4.8)."""
    return math.sqrt(v_d_v * v_d_v + v_q_v * v_q_v)


def rated_voltage_v(motor: Motor) -> float:
    """Rated peak phase voltage at rated current and speed [V] (eqs. 4.6-4.8)."""
    p = motor.to_array()
    v_d, v_q = dq_voltages(p[MO_CURRENT_MAX_A], p[MO_OMEGA_RATED], 0.0, p)
    return float(peak_voltage_v(v_d, v_q))


def torque_speed_envelope(omega_radps: np.ndarray, motor: Motor) -> np.ndarray:
    """Maximum torque [N m] over an array of speeds (vectorised eq. 4.9 times eq. 4.2)."""
    p = motor.to_array()
    w = np.abs(np.asarray(omega_radps, dtype=float))
    k = 1.5 * p[MO_POLE_PAIRS] * p[MO_PSI_WB]
    with np.errstate(divide="ignore"):
        i_lim = np.where(w <= p[MO_OMEGA_RATED], p[MO_CURRENT_MAX_A], p[MO_POWER_MAX_W] / (k * w))
    return k * i_lim
