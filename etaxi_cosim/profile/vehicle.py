"""Vehicle parameters of the path-following optimiser (thesis Table 5.2, Table 4.1).

:func:`load_vehicle` reads an aircraft type from ``fleets/aircraft/<TYPE>.toml`` and an ETS variant
from ``fleets/ets/<VARIANT>.toml`` (through :func:`etaxi_cosim.params.load_section`, every section
with its source) into one frozen :class:`Vehicle`. The default, ``A320`` with ``ETS-1.0``, is the
Table 5.2 aircraft with the Table 4.1 motor.

Sections read
-------------
aircraft: ``[mass]`` (taxi_mass_kg), ``[geometry]`` (J_z, a_r, b_r, b_f, R_R), ``[tyres]`` (c_f, c_r,
mu, nose-force fraction), ``[resistance]`` (mu_R), optional ``[profile]`` (APU c0, c1 of Table 5.2,
nose-wheel steering limit). An aircraft without ``[profile]`` takes c0/c1 from the APU file
(``fleets/apu/APU-131-9A.toml``) linearised at its systems load (see :func:`apu_linear_fuel`).
ETS: ``[motor]`` (T_0, P_m0), ``[scaling]`` (lambda_A: T = lambda_A T_0, P = P_m0, eqs. 4.14-4.15),
optional ``[profile]`` (reference torque of the heating integral). Without it the reference is
:data:`HEAT_TORQUE_REFERENCE_NM`, that of the reference system ETS-1.0, so a heat limit means the
same for every variant.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ..errors import InputError
from ..params import data_file, load_section, read_toml

#: reference torque of the heating integral of the reference system (fleets/ets/ETS-1.0.toml
#: [profile]); used for ETS variants whose file has no [profile] section [N m]
HEAT_TORQUE_REFERENCE_NM = 26600.0
#: gravity used by the thesis [m/s^2]: 0.01 * mu * m * g = 3298.6 N of Table 5.2 needs g = 9.81
G_MPS2 = 9.81


# --- file sections (one dataclass per TOML section; fields = keys of the section) -------------
@dataclass(frozen=True)
class _Mass:
    taxi_mass_kg: float
    oew_kg: float = 0.0
    mtow_kg: float = 0.0
    max_payload_kg: float = 0.0
    max_fuel_kg: float = 0.0
    source: str = ""


@dataclass(frozen=True)
class _Geometry:
    yaw_inertia_kgm2: float
    main_gear_half_track_m: float
    main_gear_behind_cg_m: float
    nose_gear_ahead_cg_m: float
    main_wheel_radius_m: float
    length_m: float = 0.0
    wingspan_m: float = 0.0
    source: str = ""


@dataclass(frozen=True)
class _Tyres:
    nose_cornering_stiffness_npr: float
    main_cornering_stiffness_npr: float
    friction_coefficient: float
    nose_force_fraction: float
    main_cornering_stiffness_ch6_npr: float = 0.0
    source: str = ""


@dataclass(frozen=True)
class _Resistance:
    rolling_coefficient: float
    aero_drag_coefficient_ns2pm2: float = 0.0
    source: str = ""


@dataclass(frozen=True)
class _AircraftProfile:
    apu_idle_fuel_flow_kgps: float
    apu_fuel_per_power_kgpj: float
    nose_steer_limit_rad: float = 1.309
    nose_force_limit_n: float | None = None
    source: str = ""


@dataclass(frozen=True)
class _Motor:
    rated_torque_nm: float
    rated_power_w: float
    rated_peak_current_a: float = 0.0
    phase_resistance_ohm: float = 0.0
    phase_inductance_h: float = 0.0
    pm_flux_wb: float = 0.0
    pole_pairs: int = 0
    rotor_inertia_kgm2: float = 0.0
    axial_length_m: float = 0.0
    source: str = ""


@dataclass(frozen=True)
class _Scaling:
    lambda_a: float
    source: str = ""


@dataclass(frozen=True)
class _EtsProfile:
    heat_torque_reference_nm: float
    source: str = ""


@dataclass(frozen=True)
class _ApuFuel:
    fuel_flow_c0_kgph: float
    fuel_flow_c1_kgph_per_kw: float
    fuel_flow_c2_kgph_per_kw2: float
    systems_load_w: float
    engine_start_load_w: float = 0.0
    engine_start_duration_s: float = 0.0
    source: str = ""


# --- the optimiser's parameter record ---------------------------------------------------------
@dataclass(frozen=True)
class Vehicle:
    """Parameters of the chapter 5 vehicle model (Figure 5.1) with its ETS (section 5.2).

    Attributes
    ----------
    name : str
        ``"<aircraft>+<ets>"``.
    mass_kg : float
        Taxi mass m [kg] (Table 5.2: 67,250 kg).
    yaw_inertia_kgm2 : float
        J_z [kg m^2].
    half_track_m : float
        a_r, lateral distance of each main gear from the centre line [m].
    main_gear_behind_cg_m : float
        b_r [m].
    nose_gear_ahead_cg_m : float
        b_f [m].
    wheel_radius_m : float
        Effective main-gear wheel radius R_R [m] (Table 6.1; Table 5.2 gives none).
    nose_cornering_stiffness_npr, main_cornering_stiffness_npr : float
        c_f, c_r [N/rad] per wheel.
    friction_coefficient : float
        mu of the tyre saturation limits (section 5.4.2: 0.5).
    nose_force_fraction : float
        Safety fraction of the nose-gear saturation force (section 5.4.2: 20 %).
    rolling_coefficient : float
        mu_R: F_res = mu_R m g (section 5.1).
    motor_torque_max_nm : float
        T_max per motor [N m] = lambda_A T_0 (eq. 4.14).
    motor_power_max_w : float
        P_max per motor [W] = P_m0 (eq. 4.15).
    apu_idle_fuel_flow_kgps : float
        c_0 [kg/s] (eq. 5.13).
    apu_fuel_per_power_kgpj : float
        c_1 [kg/J] (eq. 5.13).
    heat_torque_reference_nm : float
        T_ref of the heating integral H = int (T/T_ref)^2 dt [s] (eq. 5.32, see ``problem``).
    nose_steer_limit_rad : float
        Largest nose-wheel steering angle [rad].
    nose_force_limit_n : float or None
        Override of the nose-gear lateral force limit [N]; None = formula of section 5.4.2.
    g_mps2 : float
        Gravity [m/s^2].
    """

    name: str
    mass_kg: float
    yaw_inertia_kgm2: float
    half_track_m: float
    main_gear_behind_cg_m: float
    nose_gear_ahead_cg_m: float
    wheel_radius_m: float
    nose_cornering_stiffness_npr: float
    main_cornering_stiffness_npr: float
    friction_coefficient: float
    nose_force_fraction: float
    rolling_coefficient: float
    motor_torque_max_nm: float
    motor_power_max_w: float
    apu_idle_fuel_flow_kgps: float
    apu_fuel_per_power_kgpj: float
    heat_torque_reference_nm: float
    nose_steer_limit_rad: float = 1.309
    nose_force_limit_n: float | None = None
    g_mps2: float = G_MPS2

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name in ("name", "nose_force_limit_n"):
                continue
            if not (isinstance(v, (int, float)) and v > 0):
                raise InputError(f"must be positive, got {v!r}", source=self.name, field=f.name)
        if self.nose_force_limit_n is not None and not self.nose_force_limit_n > 0:
            raise InputError("must be positive", source=self.name, field="nose_force_limit_n")

    def replace(self, **changes) -> Vehicle:
        """A copy with some parameters changed (e.g. ``rolling_coefficient=0.015``)."""
        return dataclasses.replace(self, **changes)

    @property
    def weight_n(self) -> float:
        """m g [N]."""
        return self.mass_kg * self.g_mps2

    @property
    def rolling_force_n(self) -> float:
        """Constant rolling resistance F_res = mu_R m g [N] (section 5.1)."""
        return self.rolling_coefficient * self.weight_n

    @property
    def wheelbase_m(self) -> float:
        """b_f + b_r [m]."""
        return self.nose_gear_ahead_cg_m + self.main_gear_behind_cg_m

    @property
    def nose_force_max_n(self) -> float:
        """Nose-gear lateral force limit F_yf,max [N].

        Section 5.4.2: ``0.2 * b_r / (b_f + b_r) * mu m g`` = 13,038 N for Table 5.2. Table 5.2
        prints 3,298.6 N, which is exactly ``0.01 mu m g``: with it the curve of radius 100 m of
        Table 5.1 could not be driven without differential torque at any speed (the yaw balance
        needs about 3.8 kN at the natural cornering speed), contradicting section 5.4.2's finding
        that no differential torque was applied. The formula is therefore used unless
        ``nose_force_limit_n`` overrides it.
        """
        if self.nose_force_limit_n is not None:
            return self.nose_force_limit_n
        return (
            self.nose_force_fraction
            * self.main_gear_behind_cg_m
            / self.wheelbase_m
            * self.friction_coefficient
            * self.weight_n
        )

    @property
    def main_force_max_n(self) -> float:
        """Saturation force of each main-gear tyre F_yl,max = F_yr,max [N] (section 5.4.2)."""
        return (
            0.5
            * self.nose_gear_ahead_cg_m
            / self.wheelbase_m
            * self.friction_coefficient
            * self.weight_n
        )

    @property
    def rated_speed_mps(self) -> float:
        """Ground speed at which the motor reaches P_max at T_max [m/s] (eq. 4.5 times R_R)."""
        return self.motor_power_max_w / self.motor_torque_max_nm * self.wheel_radius_m


def apu_linear_fuel(apu: str = "APU-131-9A", drive_power_w: float = 150e3) -> tuple[float, float]:
    """Linear APU model (eq. 5.13) from the quadratic of Table 4.5.

    ``c0`` is the fuel flow at the systems load; ``c1`` the secant slope from there to the systems
    load plus ``drive_power_w`` (both motors at rated power by default).

    Returns
    -------
    (c0 [kg/s], c1 [kg/J])
    """
    fuel = load_section("apu", apu, "fuel", _ApuFuel)

    def w_kgps(p_w: float) -> float:
        p = p_w / 1e3
        return (
            fuel.fuel_flow_c0_kgph
            + fuel.fuel_flow_c1_kgph_per_kw * p
            + fuel.fuel_flow_c2_kgph_per_kw2 * p * p
        ) / 3600.0

    c0 = w_kgps(fuel.systems_load_w)
    c1 = (w_kgps(fuel.systems_load_w + drive_power_w) - c0) / drive_power_w
    return c0, c1


def load_vehicle(aircraft: str = "A320", ets: str = "ETS-1.0") -> Vehicle:
    """Load the optimiser's :class:`Vehicle` from ``fleets/`` data files.

    Parameters
    ----------
    aircraft : str
        Aircraft type (``fleets/aircraft/<aircraft>.toml``).
    ets : str
        ETS variant (``fleets/ets/<ets>.toml``).

    Raises
    ------
    UnknownNameError
        Unknown aircraft or ETS name (lists the known ones).
    InputError
        Malformed section, unknown or missing key.
    """
    mass = load_section("aircraft", aircraft, "mass", _Mass)
    geo = load_section("aircraft", aircraft, "geometry", _Geometry)
    tyres = load_section("aircraft", aircraft, "tyres", _Tyres)
    res = load_section("aircraft", aircraft, "resistance", _Resistance)
    if "profile" in read_toml(data_file("aircraft", aircraft)):
        prof = load_section("aircraft", aircraft, "profile", _AircraftProfile)
        c0, c1 = prof.apu_idle_fuel_flow_kgps, prof.apu_fuel_per_power_kgpj
        steer, nose_lim = prof.nose_steer_limit_rad, prof.nose_force_limit_n
    else:
        c0, c1 = apu_linear_fuel()
        steer, nose_lim = _AircraftProfile.nose_steer_limit_rad, None
    motor = load_section("ets", ets, "motor", _Motor)
    scaling = load_section("ets", ets, "scaling", _Scaling)
    if "profile" in read_toml(data_file("ets", ets)):
        heat_ref = load_section("ets", ets, "profile", _EtsProfile).heat_torque_reference_nm
    else:
        heat_ref = HEAT_TORQUE_REFERENCE_NM
    return Vehicle(
        name=f"{aircraft}+{ets}",
        mass_kg=mass.taxi_mass_kg,
        yaw_inertia_kgm2=geo.yaw_inertia_kgm2,
        half_track_m=geo.main_gear_half_track_m,
        main_gear_behind_cg_m=geo.main_gear_behind_cg_m,
        nose_gear_ahead_cg_m=geo.nose_gear_ahead_cg_m,
        wheel_radius_m=geo.main_wheel_radius_m,
        nose_cornering_stiffness_npr=tyres.nose_cornering_stiffness_npr,
        main_cornering_stiffness_npr=tyres.main_cornering_stiffness_npr,
        friction_coefficient=tyres.friction_coefficient,
        nose_force_fraction=tyres.nose_force_fraction,
        rolling_coefficient=res.rolling_coefficient,
        motor_torque_max_nm=scaling.lambda_a * motor.rated_torque_nm,
        motor_power_max_w=motor.rated_power_w,
        apu_idle_fuel_flow_kgps=c0,
        apu_fuel_per_power_kgpj=c1,
        heat_torque_reference_nm=heat_ref,
        nose_steer_limit_rad=steer,
        nose_force_limit_n=nose_lim,
    )
