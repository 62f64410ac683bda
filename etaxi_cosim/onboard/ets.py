"""The electric taxi system assembly: two wheel motors, their converters, thermal networks, mass.

Architecture of thesis section 4.1 (Figure 4.2): one direct-drive PMSM in the outer wheel of each
main gear (:mod:`.motor`), one AC/AC converter per motor supplied by an APU-driven generator
(:mod:`.converter`), a two-node thermal network per motor (:mod:`.thermal`). Regenerated power
is dissipated (no storage). Mass ``300 + 300 lambda_A`` kg (Table 4.6, eq. 4.32).

A variant is a file ``fleets/ets/<VARIANT>.toml`` (``ETS-0.8`` ... ``ETS-1.5``, the family of
section 7.2.4); :func:`load_ets` reads it, optionally overriding lambda_A (``etaxi taxi
--ets-scale``).

:func:`ets_drive` evaluates both motors and converters for the two torque commands in one call
(numba-compiled) and returns the delivered torques, currents, powers and losses the simulation
and its energy balance need.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel
from .converter import ConverterSection, converter_power, load_converter
from .motor import Motor, load_motor, operating_point
from .thermal import Thermal, load_thermal


@dataclass(frozen=True)
class EtsMassSection:
    """``[mass]`` of ``fleets/ets/<VARIANT>.toml`` (Table 4.6).

    Attributes
    ----------
    motor_kg_per_lambda : float
        Mass of one motor per unit lambda_A [kg] (150 kg, eq. 4.32).
    fixed_kg : float
        Generator, converters, cabling and other parts [kg] (300 kg).
    """

    motor_kg_per_lambda: float
    fixed_kg: float
    source: str = ""


@dataclass(frozen=True)
class Ets:
    """One ETS variant: motor (scaled), converter, thermal network and mass data.

    Attributes
    ----------
    name : str
        Variant name (file stem), e.g. ``"ETS-1.0"``.
    motor : Motor
        The scaled wheel motor (both motors are identical).
    converter : ConverterSection
        Loss coefficients of each motor converter (Table 4.4).
    thermal : Thermal
        Thermal network of each motor at this lambda_A.
    mass : EtsMassSection
        Mass data (Table 4.6).
    """

    name: str
    motor: Motor
    converter: ConverterSection
    thermal: Thermal
    mass: EtsMassSection

    @property
    def lambda_a(self) -> float:
        """Sizing parameter lambda_A [-]."""
        return self.motor.lambda_a

    @property
    def mass_kg(self) -> float:
        """Installed ETS mass ``fixed + 2 * 150 lambda_A`` [kg] (Table 4.6: 300 + 300 lambda_A)."""
        return self.mass.fixed_kg + 2.0 * self.mass.motor_kg_per_lambda * self.lambda_a

    @property
    def rotor_inertia_kgm2(self) -> float:
        """Rotor inertia of one motor [kg m^2] (scaled with lambda_A)."""
        return self.motor.lambda_a * self.motor.reference.rotor_inertia_kgm2

    def motor_array(self) -> np.ndarray:
        """Scaled motor parameter array (``motor.MO_*``)."""
        return self.motor.to_array()

    def converter_array(self) -> np.ndarray:
        """Converter parameter array (``converter.CV_*``)."""
        return self.converter.to_array()

    def thermal_array(self, ambient_temp_c: float | None = None) -> np.ndarray:
        """Thermal parameter array (``thermal.TH_*``)."""
        return self.thermal.to_array(ambient_temp_c)


def load_ets(variant: str = "ETS-1.0", lambda_a: float | None = None) -> Ets:
    """Load ETS variant ``fleets/ets/<variant>.toml``; ``lambda_a`` overrides its scaling.

    Raises
    ------
    UnknownNameError
        If the variant file does not exist (the message lists the known variants).
    InputError
        For a malformed file or a non-positive lambda_A.
    """
    motor = load_motor(variant, lambda_a)
    mass = load_section("ets", variant, "mass", EtsMassSection)
    check_numbers(
        mass, f"ets/{variant}.toml [mass]", nonnegative=("motor_kg_per_lambda", "fixed_kg")
    )
    return Ets(
        name=variant,
        motor=motor,
        converter=load_converter(variant),
        thermal=load_thermal(variant, motor.lambda_a),
        mass=mass,
    )


# Indices of the result tuple of ets_drive (documented there).
ED_TORQUE_L, ED_TORQUE_R = 0, 1
ED_IQ_L, ED_IQ_R = 2, 3
ED_PE_L, ED_PE_R = 4, 5
ED_PCU_L, ED_PCU_R = 6, 7
ED_P_SUPPLY, ED_P_LOSS, ED_P_DISSIPATED = 8, 9, 10
ED_N = 11


@kernel
def ets_drive(
    torque_cmd_left_nm: float,
    torque_cmd_right_nm: float,
    omega_left_radps: float,
    omega_right_radps: float,
    motor: np.ndarray,
    converter: np.ndarray,
) -> tuple[float, float, float, float, float, float, float, float, float, float, float]:
    """Both motors and converters for one pair of torque commands (quasi-static currents).

    Parameters
    ----------
    torque_cmd_left_nm, torque_cmd_right_nm : float
        Commanded wheel torques [N m] (positive drives forward).
    omega_left_radps, omega_right_radps : float
        Wheel (= rotor) speeds [rad/s].
    motor, converter : ndarray
        Scaled motor (``MO_*``) and converter (``CV_*``) parameter arrays.

    Returns
    -------
    tuple of 11 floats, indexed by ``ED_*``
        Delivered torques left/right [N m] (after eq. 4.9), quadrature currents [A], electrical
        powers P_e [W] (4.4), copper losses [W] (4.16), and for the whole ETS: power drawn from
        the APU-generator [W] (4.31 summed), supply losses [W] (4.30 summed), regenerated power
        dissipated [W]. Energy identity per time step:
        ``p_supply = sum(T omega) + sum(p_cu) + p_loss + p_dissipated``.
    """
    t_l, iq_l, _vd, _vq, pe_l, _pm, pcu_l = operating_point(
        torque_cmd_left_nm, omega_left_radps, 0.0, motor
    )
    t_r, iq_r, _vd, _vq, pe_r, _pm, pcu_r = operating_point(
        torque_cmd_right_nm, omega_right_radps, 0.0, motor
    )
    s_l, loss_l, diss_l = converter_power(pe_l, converter)
    s_r, loss_r, diss_r = converter_power(pe_r, converter)
    return (
        t_l,
        t_r,
        iq_l,
        iq_r,
        pe_l,
        pe_r,
        pcu_l,
        pcu_r,
        s_l + s_r,
        loss_l + loss_r,
        diss_l + diss_r,
    )
