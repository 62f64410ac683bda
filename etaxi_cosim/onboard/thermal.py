"""Two-node thermal network of an ETS wheel motor (thesis section 4.5, eqs. 4.16-4.29).

Nodes: the copper of all slots (``theta_coil``) and the stator steel (``theta_stator``). Heat
enters the coil as the resistive losses (4.16), crosses the slot insulation by conduction
(4.17, 4.25), and leaves the stator by natural convection with doubled resistance (4.18, 4.19),
radiation (4.20) and forced convection into the airgap flow (4.21-4.24, 4.27), whose mean
temperature rises with the heat it takes up (4.28, 4.29). Rotor and iron losses are neglected as
in the thesis.

Geometry (Table 4.2) and air data (Table 4.3) are given for the reference machine; surfaces
and masses scale with the axial length ``l_A = lambda_A l_A0`` (4.10); the airgap flow section,
hence its heat capacity rate, does not.

The mean airgap temperature (4.28) depends on the heat flow (4.27), which depends on it; solving
the two linear equations gives an effective airgap conductance
``G_sa,eff = 2 W G_sa / (2 W + G_sa)`` with ``W = rho c_p V_dot`` (closed form, no iteration).

Temperatures are in degrees Celsius (the thesis' unit; radiation converts to kelvin inside).
Kernels are ``numba.njit(cache=True)`` scalar functions over the array of
:meth:`Thermal.to_array`, indexed by the ``TH_*`` constants. The state is ``(theta_coil_c,
theta_stator_c)`` per motor.

Notes
-----
Eq. (4.21) writes ``Re = t v rho / mu`` with the value of Table 4.3 labelled *kinematic*
viscosity (1.8e-5, which is the kinematic viscosity of air at 50 deg C in m^2/s). The formula
is implemented as printed (Re = 1472 for the reference machine, Ta = 236 > 100: turbulent); with
the kinematic reading Re would be 6 % lower and the airgap conductance 3 % lower.

The slots are taken on the airgap (inner) side of the stator, since the outer surface faces the
ambient (4.18). This layout reproduces the steel mass of Table 4.2 (67.78 kg) with a steel
density of 7950 kg/m^3, but the slot volume it implies (1.61 l) holds only 14.4 kg of copper,
not the 22.594 kg of the table (perhaps end windings are included there). The heat capacities use
the masses of Table 4.2 as printed; the insulation surface uses the slot geometry.

The reference machine's conductances: G_cs = 109 W/K, G_se = 1.04 W/K, G_se,r = 2.1-3.4 W/K
(50-150 deg C), G_sa = 9.64 W/K (8.41 W/K effective); so the coil reaches 150 deg C from 30 deg C
at a continuous copper loss of about 1.4 kW per motor, against 25.5 kW at the rated current:
the motor is thermally a short-time machine, as section 7.3 finds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..params import load_section
from ._fleetdata import check_numbers
from ._jitcache import kernel

#: Stefan-Boltzmann constant [W/(m^2 K^4)].
STEFAN_BOLTZMANN = 5.670374419e-8
#: 0 deg C in kelvin.
ZERO_C_K = 273.15

TH_C_COIL = 0  #: heat capacity of the copper [J/K]
TH_C_STATOR = 1  #: heat capacity of the stator steel [J/K]
TH_G_CS = 2  #: coil-stator conductance through the insulation [W/K] (4.17)
TH_G_SE = 3  #: natural convection conductance, doubled resistance [W/K] (4.19)
TH_RAD = 4  #: S_so * emissivity * C_s [W/K^4] (4.20)
TH_G_SA = 5  #: airgap convection conductance h_sa S_si [W/K] (4.24)
TH_W_AIR = 6  #: heat capacity rate of the airgap flow rho c_p V_dot [W/K] (4.28, 4.29)
TH_T_AMB_C = 7  #: ambient temperature [deg C] (Table 4.2)
TH_T_LIMIT_C = 8  #: coil temperature limit [deg C] (section 7.3)
TH_N = 9


@dataclass(frozen=True)
class ThermalSection:
    """``[thermal]`` of ``fleets/ets/<VARIANT>.toml``: Tables 4.2, 4.3 for the reference machine.

    Attributes
    ----------
    outer_stator_radius_m, inner_stator_radius_m : float
        r_so, r_si [m].
    slot_depth_m : float
        Depth of the winding slots [m].
    slot_to_tooth_width_ratio : float
        Slot width / tooth width at half the slot depth [-].
    slot_perimeter_to_width_ratio : float
        Perimeter of one slot (insulated surface) / its width [-].
    airgap_m : float
        t_airgap [m].
    insulation_thickness_m : float
        t_mica [m].
    insulation_conductivity_wpmk : float
        k_mica [W/(m K)].
    steel_mass_kg, copper_mass_kg : float
        Masses of the reference machine [kg] (scaled with lambda_A).
    steel_specific_heat_jpkgk, copper_specific_heat_jpkgk : float
        Specific heats [J/(kg K)].
    ambient_temp_c : float
        theta_amb [deg C].
    emissivity : float
        epsilon_stator [-] (varnished stator surface).
    natural_convection_coefficient : float
        Factor of eq. (4.18), ``R_se = coeff * S_so^-exponent`` [K/W with S in m^2].
    natural_convection_exponent : float
        Exponent of eq. (4.18) [-].
    natural_convection_resistance_factor : float
        Multiplier on R_se for the impeded airflow in the rim (2 in eq. 4.19).
    air_conductivity_wpmk, air_viscosity_m2ps, air_prandtl, air_density_kgpm3,
    air_specific_heat_jpkgk, airgap_flow_speed_mps : float
        Air data of Table 4.3.
    coil_limit_c : float
        Coil temperature limit [deg C] (section 7.3).
    """

    outer_stator_radius_m: float
    inner_stator_radius_m: float
    slot_depth_m: float
    slot_to_tooth_width_ratio: float
    slot_perimeter_to_width_ratio: float
    airgap_m: float
    insulation_thickness_m: float
    insulation_conductivity_wpmk: float
    steel_mass_kg: float
    copper_mass_kg: float
    steel_specific_heat_jpkgk: float
    copper_specific_heat_jpkgk: float
    ambient_temp_c: float
    emissivity: float
    natural_convection_coefficient: float
    natural_convection_exponent: float
    natural_convection_resistance_factor: float
    air_conductivity_wpmk: float
    air_viscosity_m2ps: float
    air_prandtl: float
    air_density_kgpm3: float
    air_specific_heat_jpkgk: float
    airgap_flow_speed_mps: float
    coil_limit_c: float
    source: str = ""


@dataclass(frozen=True)
class Thermal:
    """Thermal network of one scaled motor: derived conductances and capacities.

    Build with :func:`thermal_from_geometry`. All attributes in SI units (temperatures deg C).
    """

    coil_heat_capacity_jpk: float
    stator_heat_capacity_jpk: float
    coil_stator_conductance_wpk: float
    natural_convection_conductance_wpk: float
    outer_surface_m2: float
    inner_surface_m2: float
    insulation_surface_m2: float
    emissivity: float
    airgap_conductance_wpk: float
    airgap_flow_capacity_rate_wpk: float
    reynolds: float
    taylor: float
    nusselt: float
    ambient_temp_c: float
    coil_limit_c: float
    lambda_a: float

    @property
    def airgap_effective_conductance_wpk(self) -> float:
        """``2 W G_sa / (2 W + G_sa)`` [W/K]: eqs. (4.27), (4.28) solved together."""
        w, g = self.airgap_flow_capacity_rate_wpk, self.airgap_conductance_wpk
        return 2.0 * w * g / (2.0 * w + g)

    def to_array(self, ambient_temp_c: float | None = None) -> np.ndarray:
        """Flat ``float64`` array indexed by ``TH_*`` (optionally another ambient temperature)."""
        a = np.zeros(TH_N)
        a[TH_C_COIL] = self.coil_heat_capacity_jpk
        a[TH_C_STATOR] = self.stator_heat_capacity_jpk
        a[TH_G_CS] = self.coil_stator_conductance_wpk
        a[TH_G_SE] = self.natural_convection_conductance_wpk
        a[TH_RAD] = self.outer_surface_m2 * self.emissivity * STEFAN_BOLTZMANN
        a[TH_G_SA] = self.airgap_conductance_wpk
        a[TH_W_AIR] = self.airgap_flow_capacity_rate_wpk
        a[TH_T_AMB_C] = self.ambient_temp_c if ambient_temp_c is None else ambient_temp_c
        a[TH_T_LIMIT_C] = self.coil_limit_c
        return a


def thermal_from_geometry(g: ThermalSection, lambda_a: float, axial_length0_m: float) -> Thermal:
    """Conductances and heat capacities of a motor of sizing parameter ``lambda_a``.

    Parameters
    ----------
    g : ThermalSection
        Reference geometry, materials and air data (Tables 4.2, 4.3).
    lambda_a : float
        Sizing parameter [-] (4.10).
    axial_length0_m : float
        Reference axial length l_A0 [m] (section 4.4, ``[motor] axial_length_m``).

    Notes
    -----
    Insulation surface: at half the slot depth the slots take ``r / (1 + r)`` of the
    circumference (r = slot-to-tooth width ratio); each slot's insulated perimeter is
    ``slot_perimeter_to_width_ratio`` times its width, so
    ``S_mica = ratio_p * r/(1+r) * 2 pi (r_si + d/2) * l_A`` independent of the slot count
    (4.17). S_so = 2 pi r_so l_A (4.18), S_si = 2 pi r_si l_A (4.24). Airgap flow
    ``V_dot = v pi (r_si^2 - (r_si - t)^2)`` (4.29). Masses scale with lambda_A.
    """
    if not lambda_a > 0.0:
        raise InputError(f"lambda_A must be positive, got {lambda_a}", field="lambda_a")
    l_a = lambda_a * axial_length0_m
    r_so, r_si, t = g.outer_stator_radius_m, g.inner_stator_radius_m, g.airgap_m
    slot_fraction = g.slot_to_tooth_width_ratio / (1.0 + g.slot_to_tooth_width_ratio)
    slot_width_total = slot_fraction * 2.0 * math.pi * (r_si + 0.5 * g.slot_depth_m)
    s_mica = g.slot_perimeter_to_width_ratio * slot_width_total * l_a
    g_cs = g.insulation_conductivity_wpmk * s_mica / g.insulation_thickness_m
    s_so = 2.0 * math.pi * r_so * l_a
    r_se = g.natural_convection_coefficient * s_so ** (-g.natural_convection_exponent)
    g_se = 1.0 / (g.natural_convection_resistance_factor * r_se)
    re = t * g.airgap_flow_speed_mps * g.air_density_kgpm3 / g.air_viscosity_m2ps
    ta = re * math.sqrt(t / (r_si - t))
    if ta <= 100.0:
        raise InputError(
            f"airgap flow is not turbulent (Ta = {ta:.0f} <= 100): eq. (4.22) does not apply",
            field="airgap_flow_speed_mps",
        )
    nu = 0.386 * math.sqrt(ta) * g.air_prandtl**0.27
    h_sa = nu * g.air_conductivity_wpmk / t
    s_si = 2.0 * math.pi * r_si * l_a
    v_dot = g.airgap_flow_speed_mps * math.pi * (r_si**2 - (r_si - t) ** 2)
    return Thermal(
        coil_heat_capacity_jpk=lambda_a * g.copper_mass_kg * g.copper_specific_heat_jpkgk,
        stator_heat_capacity_jpk=lambda_a * g.steel_mass_kg * g.steel_specific_heat_jpkgk,
        coil_stator_conductance_wpk=g_cs,
        natural_convection_conductance_wpk=g_se,
        outer_surface_m2=s_so,
        inner_surface_m2=s_si,
        insulation_surface_m2=s_mica,
        emissivity=g.emissivity,
        airgap_conductance_wpk=h_sa * s_si,
        airgap_flow_capacity_rate_wpk=g.air_density_kgpm3 * g.air_specific_heat_jpkgk * v_dot,
        reynolds=re,
        taylor=ta,
        nusselt=nu,
        ambient_temp_c=g.ambient_temp_c,
        coil_limit_c=g.coil_limit_c,
        lambda_a=lambda_a,
    )


def load_thermal(variant: str = "ETS-1.0", lambda_a: float | None = None) -> Thermal:
    """Thermal network of the motors of ETS variant ``variant`` (``lambda_a`` overrides)."""
    from .motor import load_motor

    motor = load_motor(variant, lambda_a)
    g = load_section("ets", variant, "thermal", ThermalSection)
    names = tuple(
        f for f in ThermalSection.__annotations__ if f not in ("source", "ambient_temp_c")
    )
    check_numbers(g, f"ets/{variant}.toml [thermal]", positive=names)
    if g.inner_stator_radius_m >= g.outer_stator_radius_m or g.airgap_m >= g.inner_stator_radius_m:
        raise InputError(
            "need airgap < inner radius < outer radius",
            source=f"ets/{variant}.toml [thermal]",
            field="inner_stator_radius_m",
        )
    return thermal_from_geometry(g, motor.lambda_a, motor.reference.axial_length_m)


@kernel
def radiation_conductance_wpk(theta_stator_c: float, p: np.ndarray) -> float:
    """``G_se,r = S_so eps C_s (T_s^4 - T_a^4) / (T_s - T_a)`` [W/K] (4.20), kelvin inside.

    Written as ``S_so eps C_s (T_s^2 + T_a^2)(T_s + T_a)``, finite at ``T_s = T_a``.
    """
    ts = theta_stator_c + ZERO_C_K
    ta = p[TH_T_AMB_C] + ZERO_C_K
    return p[TH_RAD] * (ts * ts + ta * ta) * (ts + ta)


@kernel
def heat_flows(
    theta_coil_c: float, theta_stator_c: float, p: np.ndarray
) -> tuple[float, float, float, float, float]:
    """Heat flows of the network at the given node temperatures.

    Returns
    -------
    q_cs_w : float
        Coil to stator through the insulation (4.25) [W].
    q_conv_w : float
        Stator to ambient by natural convection (part of 4.26) [W].
    q_rad_w : float
        Stator to ambient by radiation (part of 4.26) [W].
    q_sa_w : float
        Stator to the airgap flow (4.27) [W].
    theta_air_out_c : float
        Airgap air outlet temperature ``theta_amb + q_sa / W`` [deg C] (the mean of 4.28 is
        halfway between inlet and outlet).
    """
    t_amb = p[TH_T_AMB_C]
    q_cs = p[TH_G_CS] * (theta_coil_c - theta_stator_c)
    d_s = theta_stator_c - t_amb
    q_conv = p[TH_G_SE] * d_s
    q_rad = radiation_conductance_wpk(theta_stator_c, p) * d_s
    w = p[TH_W_AIR]
    g_sa = p[TH_G_SA]
    q_sa = 2.0 * w * g_sa / (2.0 * w + g_sa) * d_s
    return q_cs, q_conv, q_rad, q_sa, t_amb + q_sa / w


@kernel
def thermal_rhs(
    theta_coil_c: float, theta_stator_c: float, p_copper_w: float, omega_radps: float, p: np.ndarray
) -> tuple[float, float]:
    """Right-hand side ``d(theta_coil, theta_stator)/dt`` [K/s] of the two-node network.

    Parameters
    ----------
    theta_coil_c, theta_stator_c : float
        Node temperatures [deg C].
    p_copper_w : float
        Resistive losses of the motor [W] (eq. 4.16; :func:`etaxi_cosim.onboard.motor.copper_loss_w`).
    omega_radps : float
        Rotor speed [rad/s]. Not used by the thesis model: the airgap flow is driven by a
        cooling fan at constant speed (Table 4.3); kept in the signature for a speed-dependent
        airgap flow.
    p : ndarray
        Thermal parameter array (``TH_*``).

    Returns
    -------
    dtheta_coil_dt, dtheta_stator_dt : float
        ``(P_cu - Q_cs) / C_coil`` and ``(Q_cs - Q_se - Q_sa) / C_stator`` [K/s].
    """
    q_cs, q_conv, q_rad, q_sa, _ = heat_flows(theta_coil_c, theta_stator_c, p)
    return (
        (p_copper_w - q_cs) / p[TH_C_COIL],
        (q_cs - q_conv - q_rad - q_sa) / p[TH_C_STATOR],
    )


def steady_state_c(p_copper_w: float, thermal: Thermal) -> tuple[float, float]:
    """Steady coil and stator temperatures under constant losses [deg C].

    Solves ``(G_se + G_se,r(theta_s) + G_sa,eff)(theta_s - theta_amb) = P`` for the stator (the
    left side increases monotonically) and ``theta_c = theta_s + P / G_cs``; i.e. the coil
    rise is the losses times the total resistance ``1/G_cs + 1/(G_se + G_se,r + G_sa,eff)``.
    """
    from scipy.optimize import brentq

    p = thermal.to_array()
    t_amb = float(p[TH_T_AMB_C])
    if p_copper_w <= 0.0:
        return t_amb, t_amb
    g_lin = p[TH_G_SE] + thermal.airgap_effective_conductance_wpk

    def residual(ts: float) -> float:
        return (g_lin + radiation_conductance_wpk(ts, p)) * (ts - t_amb) - p_copper_w

    hi = t_amb + p_copper_w / g_lin  # upper bound: radiation only helps
    ts = brentq(residual, t_amb, hi, xtol=1e-10, rtol=1e-14)
    return float(ts + p_copper_w / p[TH_G_CS]), float(ts)


#: State, input and output names of :func:`thermal_io_system`.
THERMAL_STATES = ("theta_coil_c", "theta_stator_c")
THERMAL_INPUTS = ("p_copper_w", "omega_radps")
THERMAL_OUTPUTS = ("theta_coil_c", "theta_stator_c", "q_out_w")


def thermal_io_system(thermal: Thermal, name: str = "motor_thermal"):
    """The network as a ``control.NonlinearIOSystem`` (for linearisation and analysis).

    States ``theta_coil_c, theta_stator_c`` [deg C]; inputs ``p_copper_w`` [W] and
    ``omega_radps`` [rad/s]; outputs both temperatures and the heat rejected to the ambient and
    the airgap air ``q_out_w`` [W]. Same right-hand side as :func:`thermal_rhs`.
    """
    import control as ct

    p = thermal.to_array()

    def updfcn(t, x, u, params):
        return np.array(thermal_rhs(x[0], x[1], u[0], u[1], p))

    def outfcn(t, x, u, params):
        _, q_conv, q_rad, q_sa, _ = heat_flows(x[0], x[1], p)
        return np.array([x[0], x[1], q_conv + q_rad + q_sa])

    return ct.nlsys(
        updfcn,
        outfcn,
        inputs=THERMAL_INPUTS,
        outputs=THERMAL_OUTPUTS,
        states=THERMAL_STATES,
        name=name,
    )
