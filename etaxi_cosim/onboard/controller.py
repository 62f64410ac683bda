"""Path-following ground controller (thesis chapter 6): design and run-time kernels.

Two independent loops act on the aircraft (thesis Figure 6.13):

* **longitudinal**: feed-forward torques of the profile plus a PID on the path error
  ``e_long = s - s_des`` (eqs. 6.1-6.6) with back-calculation anti-windup (section 6.3.3); in
  conventional mode the same signal drives the engine thrust through ``k_eng`` and the brakes;
* **lateral**: feed-forward steering of the profile plus gain-scheduled state feedback
  ``delta = -K(v_x) e`` on ``e = [de_lat, e_lat, de_psi, e_psi, sigma_lat]`` (eqs. 6.21-6.25)
  with the poles of section 6.2.2, the integrator frozen near standstill.

The *design* (this module's pure-Python part) runs once per aircraft and speed grid with
python-control; its result, :class:`ControllerDesign`, is a table of gains the compiled
simulation loop interpolates (:func:`lateral_gain`). The *run-time* part is a set of
``numba.njit`` kernels (feed-forward look-up, stop block, minimum-time block, PID) called by
:mod:`etaxi_cosim.onboard.simulate` once per fixed step (zero-order hold, like the
discrete controller of a real aircraft).

Sign conventions (SI, right-handed, z up): x forward, y left, yaw ``psi`` counter-clockwise;
steering ``delta > 0`` turns left; ``e_psi = psi_des - psi`` (6.13); ``e_lat`` is the
displacement of the centre of gravity to the *right* of the path, so that
``de_lat/dt = -v_y + v_x e_psi`` (6.14) holds; ``e_long = s - s_des`` (6.1) is positive when
the aircraft is ahead of its schedule.

Reversing (pushback): tyre forces oppose the lateral sliding velocity whatever the direction
of travel, so the tyre terms of (6.21) depend on ``|v_x|`` while the kinematic terms keep the
sign of ``v_x``; for ``v_x > 0`` the model is exactly (6.21). The thesis grid contains negative
speeds, so the same design covers pushback by the ETS. (The thesis evaluates (6.21) with a
signed ``v_x`` in the tyre terms, which makes the tyres push along the sliding; with the
physical reverse model the loop is robust down to about 70 % cornering stiffness in reverse,
not 40 % as in Figure 6.7 -- see tests/test_controller.py.)

Deviations from section 6.2.2, both at low speed only (``LateralSpec.poles_at``): below 2 m/s
the three slow poles are scaled with ``|v_x|/2``, and where the open-loop tyre damping is faster
than the poles -3 and -4 (below about 4 m/s) it is kept; above 4 m/s the thesis poles are placed
exactly. Placing the thesis poles at 0.5-1 m/s needs several radians of steering per metre of
error and the saturated loop oscillated in simulation. Across standstill the gains fade to zero
(no steering authority at ``v_x = 0``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..params import load_section
from ._jitcache import kernel

# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DesignPoint:
    """Aircraft data the controller is designed for (thesis Table 6.1).

    Attributes
    ----------
    mass_kg : float
        Design mass [kg] (MTOW in the thesis).
    yaw_inertia_kgm2 : float
        Yaw inertia at the design mass [kg m^2].
    nose_cornering_stiffness_npr, main_cornering_stiffness_npr : float
        Cornering stiffness of the nose tyre and of each main-gear tyre [N/rad].
    reference_speed_mps : float
        Linearisation speed of the longitudinal loop [m/s].
    """

    mass_kg: float
    yaw_inertia_kgm2: float
    nose_cornering_stiffness_npr: float
    main_cornering_stiffness_npr: float
    reference_speed_mps: float
    source: str = ""


@dataclass(frozen=True)
class LongitudinalSpec:
    """Design specification of the longitudinal PID (section 6.1.2).

    Attributes
    ----------
    crossover_rad_ps : float
        Open-loop gain crossover frequency [rad/s].
    phase_margin_deg : float
        Phase margin at the crossover [deg].
    integral_zero_ratio : float
        Crossover divided by the integral corner ``k_i/k_p`` [-]; fixes the third PID degree of
        freedom (60 reproduces the ratio of eq. 6.12).
    """

    crossover_rad_ps: float
    phase_margin_deg: float
    integral_zero_ratio: float
    source: str = ""


@dataclass(frozen=True)
class LateralSpec:
    """Design specification of the lateral state feedback (section 6.2.2).

    Attributes
    ----------
    poles_real, poles_imag : tuple of float
        Desired closed-loop poles [1/s] (real and imaginary parts).
    speed_grid_mps : tuple of float
        Speeds at which gains are placed [m/s]; linear interpolation in between (6.25).
    integrator_freeze_speed_mps : float
        Below this ``|v_x|`` the lateral-error integrator is frozen [m/s] (section 6.3.3).
    full_pole_speed_mps : float
        Below this ``|v_x|`` the poles are scaled by ``|v_x| / full_pole_speed_mps`` [m/s]: the
        convergence per metre travelled stays that of the design, instead of the time-domain
        poles, which near standstill need gains growing like ``1/v_x^2`` and steering far
        beyond the nose-wheel limit. 0 places the thesis poles at every speed.
    """

    poles_real: tuple[float, ...]
    poles_imag: tuple[float, ...]
    speed_grid_mps: tuple[float, ...]
    integrator_freeze_speed_mps: float
    full_pole_speed_mps: float = 0.0
    source: str = ""

    @property
    def poles(self) -> np.ndarray:
        """The design poles [1/s] (section 6.2.2)."""
        return np.asarray(self.poles_real) + 1j * np.asarray(self.poles_imag)

    def poles_at(self, speed_mps: float, open_loop: np.ndarray | None = None) -> np.ndarray:
        """The poles placed at ``speed_mps`` [1/s].

        The three slow design poles are scaled by ``|v_x| / full_pole_speed_mps`` below that
        speed (constant convergence per metre travelled). The two fast design poles (-3, -4)
        replace the two damped open-loop modes of the tyres; where those are already faster
        (below about 4 m/s, where the tyre damping ``sum(c)/(m |v_x|)`` grows), they are kept:
        slowing them down would need steering gains far beyond the nose-wheel limit.
        """
        p = self.poles.copy()
        v_full = self.full_pole_speed_mps
        if v_full > 0.0 and abs(speed_mps) < v_full:
            order = np.argsort(-p.real)
            p[order[:3]] *= abs(speed_mps) / v_full
        if open_loop is not None and v_full > 0.0:
            fast_ol = np.sort(np.asarray(open_loop).real)[:2]
            order = np.argsort(p.real)[:2]  # the two fastest design poles
            for j, lam in zip(order, fast_ol, strict=True):
                if lam < p[j].real:
                    p[j] = lam
            if abs(p[order[0]] - p[order[1]]) < 1e-3:
                p[order[0]] -= 0.01
        return p


@dataclass(frozen=True)
class ControllerConfig:
    """Everything the controller design reads (see :func:`load_controller_config`)."""

    design_point: DesignPoint
    longitudinal: LongitudinalSpec
    lateral: LateralSpec


def load_controller_config(aircraft: str = "A320") -> ControllerConfig:
    """Controller design data of ``aircraft``.

    The specifications come from ``fleets/controller/default.toml``; the design point from
    ``fleets/controller/<aircraft>.toml`` if it exists (the A320: Table 6.1), otherwise from the
    aircraft's own file: MTOW, ``J_z`` scaled from the taxi mass in proportion to the mass
    (as in section 6.2.3), the nose stiffness and the chapter 6 main-gear stiffness of
    ``[tyres]`` (the chapter 5 value where that is absent), 5 m/s.
    """
    from ..params import FLEETS_DIR
    from ._fleetdata import borrow

    if (FLEETS_DIR / "controller" / f"{aircraft}.toml").is_file():
        dp = load_section("controller", aircraft, "design_point", DesignPoint)
    else:
        mass = borrow("aircraft", aircraft, "mass", ("mtow_kg", "taxi_mass_kg"))
        jz = borrow("aircraft", aircraft, "geometry", ("yaw_inertia_kgm2",))["yaw_inertia_kgm2"]
        tyres = borrow(
            "aircraft",
            aircraft,
            "tyres",
            ("nose_cornering_stiffness_npr", "main_cornering_stiffness_npr"),
        )
        try:
            c_r = borrow("aircraft", aircraft, "tyres", ("main_cornering_stiffness_ch6_npr",))[
                "main_cornering_stiffness_ch6_npr"
            ]
        except InputError:
            c_r = tyres["main_cornering_stiffness_npr"]
        dp = DesignPoint(
            mass_kg=float(mass["mtow_kg"]),
            yaw_inertia_kgm2=float(jz) * float(mass["mtow_kg"]) / float(mass["taxi_mass_kg"]),
            nose_cornering_stiffness_npr=float(tyres["nose_cornering_stiffness_npr"]),
            main_cornering_stiffness_npr=float(c_r),
            reference_speed_mps=5.0,
            source=f"derived from fleets/aircraft/{aircraft}.toml (MTOW, J_z scaled with mass)",
        )
    return ControllerConfig(
        design_point=dp,
        longitudinal=load_section("controller", "default", "longitudinal", LongitudinalSpec),
        lateral=load_section("controller", "default", "lateral", LateralSpec),
    )


@dataclass(frozen=True)
class AircraftGeometry:
    """The geometric data the lateral model needs (thesis Table 6.1 symbols).

    Attributes
    ----------
    nose_gear_ahead_cg_m : float
        ``b_f`` [m].
    main_gear_behind_cg_m : float
        ``b_r`` (``b_h`` in Table 6.1) [m].
    main_gear_half_track_m : float
        ``a_r`` [m].
    wheel_radius_m : float
        ``R_R`` [m].
    aero_drag_coefficient_ns2pm2 : float
        ``k_aero`` of eq. (6.5) [N s^2/m^2].
    """

    nose_gear_ahead_cg_m: float
    main_gear_behind_cg_m: float
    main_gear_half_track_m: float
    wheel_radius_m: float
    aero_drag_coefficient_ns2pm2: float


# --------------------------------------------------------------------------------------------
# Longitudinal loop (section 6.1)
# --------------------------------------------------------------------------------------------


def longitudinal_plant(mass_kg: float, geometry: AircraftGeometry, speed_mps: float):
    """Transfer function from total wheel torque ``T = T_l + T_r`` [N m] to ``e_long`` [m].

    Linearisation (6.7)-(6.9) of (5.1) with the resistance (6.5) about ``speed_mps``:
    ``e_long(s) / T(s) = 1 / (m R_R s (s + k/m))`` with ``k = dF_res/dv = 2 k_aero |v|``.

    Returns
    -------
    control.TransferFunction
    """
    import control as ct

    k = 2.0 * geometry.aero_drag_coefficient_ns2pm2 * abs(speed_mps)
    m = mass_kg
    return ct.tf([1.0 / (m * geometry.wheel_radius_m)], [1.0, k / m, 0.0])


@dataclass(frozen=True)
class LongitudinalGains:
    """PID gains of eq. (6.6) and the anti-windup gain (section 6.3.3).

    Attributes
    ----------
    kp_nm_per_m, ki_nm_per_ms, kd_nm_s_per_m : float
        ``k_p`` [N m/m], ``k_i`` [N m/(m s)], ``k_d`` [N m s/m].
    kw_per_s : float
        Back-calculation gain ``k_w`` [1/s]: the integrator receives ``k_w (T_applied -
        T_commanded)/k_i`` when the actuators saturate.
    crossover_rad_ps, phase_margin_deg : float
        Achieved loop crossover and phase margin at the design point (python-control).
    """

    kp_nm_per_m: float
    ki_nm_per_ms: float
    kd_nm_s_per_m: float
    kw_per_s: float
    crossover_rad_ps: float
    phase_margin_deg: float


def design_longitudinal_pid(
    mass_kg: float, geometry: AircraftGeometry, speed_mps: float, spec: LongitudinalSpec
) -> LongitudinalGains:
    """Design the PID (6.6) for a given crossover frequency and phase margin (section 6.1.2).

    With ``C(jw) = k_p + j(k_d w - k_i/w)`` the two specifications fix the complex value of the
    controller at the crossover: ``|C P| = 1`` and ``arg C P = -180 deg + PM``. The third degree
    of freedom is the integral corner ``k_i/k_p = w_c / integral_zero_ratio``. The plant's
    frequency response and the achieved margins are computed with python-control (``evalfr``,
    ``margin``), not hand-tuned.

    Examples
    --------
    Table 6.1 at MTOW gives gains close to (6.12), ``[k_d, k_p, k_i] = [20600, 15200, 196]``:

    >>> g = AircraftGeometry(10.19, 2.51, 3.795, 0.5198, 1.297)
    >>> spec = LongitudinalSpec(0.75, 45.0, 60.0)
    >>> pid = design_longitudinal_pid(73500.0, g, 5.0, spec)
    >>> round(pid.kd_nm_s_per_m, -2), round(pid.kp_nm_per_m, -2), round(pid.ki_nm_per_ms)
    (20600.0, 15200.0, 190)
    """
    import control as ct

    wc = spec.crossover_rad_ps
    plant = longitudinal_plant(mass_kg, geometry, speed_mps)
    p_jw = complex(ct.evalfr(plant, 1j * wc))
    c_mag = 1.0 / abs(p_jw)
    c_phase = math.radians(-180.0 + spec.phase_margin_deg) - np.angle(p_jw)
    c_phase = (c_phase + math.pi) % (2.0 * math.pi) - math.pi
    re, im = c_mag * math.cos(c_phase), c_mag * math.sin(c_phase)
    if re <= 0.0:
        raise InputError(
            f"phase margin {spec.phase_margin_deg} deg not reachable with a PID at "
            f"{wc} rad/s (needs negative proportional gain)",
            field="phase_margin_deg",
        )
    kp = re
    ki = kp * wc / spec.integral_zero_ratio
    kd = (im + ki / wc) / wc
    if kd < 0.0:
        raise InputError("derivative gain would be negative", field="integral_zero_ratio")
    pid = ct.tf([kd, kp, ki], [1.0, 0.0])
    _, pm, _, wcp = ct.margin(pid * plant)
    ti, td = kp / ki, kd / kp
    kw = 1.0 / math.sqrt(ti * td)
    return LongitudinalGains(kp, ki, kd, kw, float(wcp), float(pm))


def longitudinal_closed_loop_poles(
    gains: LongitudinalGains, mass_kg: float, geometry: AircraftGeometry, speed_mps: float
) -> np.ndarray:
    """Closed-loop poles of the PID on the linearised plant (6.9) (section 6.1.3, Fig. 6.1)."""
    import control as ct

    pid = ct.tf([gains.kd_nm_s_per_m, gains.kp_nm_per_m, gains.ki_nm_per_ms], [1.0, 0.0])
    loop = ct.feedback(pid * longitudinal_plant(mass_kg, geometry, speed_mps), 1)
    return np.asarray(ct.poles(loop))


# --------------------------------------------------------------------------------------------
# Lateral loop (section 6.2)
# --------------------------------------------------------------------------------------------


def lateral_error_model(
    speed_mps: float,
    mass_kg: float,
    yaw_inertia_kgm2: float,
    nose_cornering_stiffness_npr: float,
    main_cornering_stiffness_npr: float,
    geometry: AircraftGeometry,
    slip_speed_floor_mps: float = 0.0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linear lateral/yaw error dynamics ``A, B1, B2`` of eq. (6.21).

    State ``[de_lat, e_lat, de_psi, e_psi]``, input ``delta`` [rad], disturbances
    ``[dd_psi_des, d_psi_des]``. ``c_r`` is per main-gear tyre (two tyres), as in (6.21) with
    ``S_vy = 2/v_x`` and ``S_psi = -2 b_r / v_x``.

    Parameters
    ----------
    speed_mps : float
        Longitudinal speed ``v_x`` [m/s], nonzero; negative when reversing.
    slip_speed_floor_mps : float
        Low-speed regularisation of the slip angles used by the plant
        (:mod:`etaxi_cosim.onboard.dynamics`): the tyre terms use
        ``w = sqrt(v_x^2 + v_floor^2)`` instead of ``|v_x|``; 0 gives exactly (6.21).

    Notes
    -----
    With ``sigma = sign(v_x)`` and ``w = |v_x|`` (tyre forces oppose the lateral sliding
    velocity in either direction of travel)::

        A = [[-(c_f+2c_r)/(m w),          0, -(b_f c_f-2 b_r c_r)/(m w),     sigma (c_f+2c_r)/m],
             [1,                          0, 0,                               0],
             [-(b_f c_f-2 b_r c_r)/(J w), 0, -(b_f^2 c_f+2 b_r^2 c_r)/(J w), sigma (b_f c_f-2 b_r c_r)/J],
             [0,                          0, 1,                               0]]
        B1 = [-sigma c_f/m, 0, -sigma b_f c_f/J, 0]
    """
    v = float(speed_mps)
    if v == 0.0:
        raise InputError("the lateral error model is singular at standstill", field="speed_mps")
    sig = 1.0 if v > 0.0 else -1.0
    w = math.sqrt(v * v + slip_speed_floor_mps**2)
    m, jz = mass_kg, yaw_inertia_kgm2
    cf, cr = nose_cornering_stiffness_npr, 2.0 * main_cornering_stiffness_npr
    bf, br = geometry.nose_gear_ahead_cg_m, geometry.main_gear_behind_cg_m
    # sigma*v/w = |v|/w: the e_psi terms enter through v_y = v_x e_psi, divided by w
    kin = abs(v) / w
    a = np.array(
        [
            [-(cf + cr) / (m * w), 0.0, -(bf * cf - br * cr) / (m * w), sig * kin * (cf + cr) / m],
            [1.0, 0.0, 0.0, 0.0],
            [
                -(bf * cf - br * cr) / (jz * w),
                0.0,
                -(bf * bf * cf + br * br * cr) / (jz * w),
                sig * kin * (bf * cf - br * cr) / jz,
            ],
            [0.0, 0.0, 1.0, 0.0],
        ]
    )
    b1 = np.array([[-sig * kin * cf / m], [0.0], [-sig * kin * bf * cf / jz], [0.0]])
    b2 = np.array(
        [
            [0.0, v + (bf * cf - br * cr) / (m * w)],
            [0.0, 0.0],
            [1.0, (bf * bf * cf + br * br * cr) / (jz * w)],
            [0.0, 0.0],
        ]
    )
    return a, b1, b2


def augmented_lateral_model(a: np.ndarray, b1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Augment (6.21) with the integral of the lateral error, eq. (6.22)."""
    n = a.shape[0]
    abar = np.zeros((n + 1, n + 1))
    abar[:n, :n] = a
    abar[n, 1] = 1.0
    bbar = np.zeros((n + 1, 1))
    bbar[:n, :] = b1
    return abar, bbar


@dataclass(frozen=True)
class LateralGains:
    """Gain schedule of eq. (6.25).

    Attributes
    ----------
    speed_grid_mps : numpy.ndarray, shape (n,)
        Scheduling speeds [m/s], increasing.
    gains : numpy.ndarray, shape (n, 5)
        ``K`` for the state ``[de_lat, e_lat, de_psi, e_psi, sigma_lat]`` [rad/(m/s), rad/m,
        rad/(rad/s), rad/rad, rad/(m s)].
    poles : numpy.ndarray, shape (n, 5), complex
        The closed-loop poles placed at each speed (:meth:`LateralSpec.poles_at`).
    """

    speed_grid_mps: np.ndarray
    gains: np.ndarray
    poles: np.ndarray | None = None


def design_lateral_gains(
    dp: DesignPoint,
    geometry: AircraftGeometry,
    spec: LateralSpec,
    slip_speed_floor_mps: float = 0.0,
) -> LateralGains:
    """Place the closed-loop poles of (6.24) at every speed of the grid (``control.place``)."""
    import control as ct

    grid = np.asarray(sorted(spec.speed_grid_mps), dtype=float)
    if np.any(grid == 0.0):
        raise InputError("the lateral speed grid must not contain 0 m/s", field="speed_grid_mps")
    ks = np.zeros((grid.size, 5))
    placed = np.zeros((grid.size, 5), dtype=complex)
    for i, v in enumerate(grid):
        a, b1, _ = lateral_error_model(
            v,
            dp.mass_kg,
            dp.yaw_inertia_kgm2,
            dp.nose_cornering_stiffness_npr,
            dp.main_cornering_stiffness_npr,
            geometry,
            slip_speed_floor_mps,
        )
        abar, bbar = augmented_lateral_model(a, b1)
        placed[i] = spec.poles_at(v, np.linalg.eigvals(a))
        ks[i] = np.asarray(ct.place(abar, bbar, placed[i])).ravel()
    return LateralGains(grid, ks, placed)


def lateral_closed_loop_poles(
    k: np.ndarray,
    speed_mps: float,
    mass_kg: float,
    yaw_inertia_kgm2: float,
    nose_cornering_stiffness_npr: float,
    main_cornering_stiffness_npr: float,
    geometry: AircraftGeometry,
    slip_speed_floor_mps: float = 0.0,
) -> np.ndarray:
    """Eigenvalues of ``Abar - Bbar K`` (6.24) for a plant that may differ from the design."""
    a, b1, _ = lateral_error_model(
        speed_mps,
        mass_kg,
        yaw_inertia_kgm2,
        nose_cornering_stiffness_npr,
        main_cornering_stiffness_npr,
        geometry,
        slip_speed_floor_mps,
    )
    abar, bbar = augmented_lateral_model(a, b1)
    return np.linalg.eigvals(abar - bbar @ np.asarray(k).reshape(1, -1))


# --------------------------------------------------------------------------------------------
# The complete design
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ControllerDesign:
    """Gains of both loops for one aircraft, as tabulated for the compiled loop.

    Attributes
    ----------
    longitudinal : LongitudinalGains
    lateral : LateralGains
    integrator_freeze_speed_mps : float
    config : ControllerConfig
    """

    longitudinal: LongitudinalGains
    lateral: LateralGains
    integrator_freeze_speed_mps: float
    config: ControllerConfig = field(repr=False)


def design_controller(
    geometry: AircraftGeometry,
    config: ControllerConfig | None = None,
    slip_speed_floor_mps: float = 0.0,
) -> ControllerDesign:
    """Design both loops (sections 6.1.2 and 6.2.2) for the aircraft ``geometry``."""
    cfg = config or load_controller_config()
    dp = cfg.design_point
    lon = design_longitudinal_pid(dp.mass_kg, geometry, dp.reference_speed_mps, cfg.longitudinal)
    lat = design_lateral_gains(dp, geometry, cfg.lateral, slip_speed_floor_mps)
    return ControllerDesign(lon, lat, cfg.lateral.integrator_freeze_speed_mps, cfg)


# --------------------------------------------------------------------------------------------
# Run-time kernels (numba)
# --------------------------------------------------------------------------------------------


@kernel
def interp_index(xs, x, hint):
    """Index ``i`` with ``xs[i] <= x < xs[i+1]`` (clamped to ``[0, n-2]``).

    Checks the interval ``hint`` and its successor first (the usual case in a time loop), then
    falls back to bisection.
    """
    n = xs.size
    if 0 <= hint < n - 1 and xs[hint] <= x:
        if x < xs[hint + 1] or hint == n - 2:
            return hint
        if hint + 2 < n and x < xs[hint + 2]:
            return hint + 1
    i = np.searchsorted(xs, x, side="right") - 1
    return min(max(i, 0), n - 2)


@kernel
def interp_at(xs, ys, x, i):
    """Linear interpolation of ``ys`` at ``x`` in the interval ``i`` (clamped at the ends)."""
    x0 = xs[i]
    x1 = xs[i + 1]
    if x <= x0:
        return ys[i]
    if x >= x1:
        return ys[i + 1]
    w = (x - x0) / (x1 - x0)
    return ys[i] + w * (ys[i + 1] - ys[i])


@kernel
def lateral_gain(grid, gains, speed, out):
    """Interpolated gain vector ``K(v_x)`` of eq. (6.25), clamped outside the grid.

    Between the smallest reverse and forward grid speeds the gains fade linearly to zero at
    standstill instead of interpolating between the two (opposite-signed) sets.
    """
    n = grid.size
    if speed <= grid[0]:
        for j in range(out.size):
            out[j] = gains[0, j]
        return
    if speed >= grid[n - 1]:
        for j in range(out.size):
            out[j] = gains[n - 1, j]
        return
    i = 0
    while speed >= grid[i + 1]:
        i += 1
    if grid[i] < 0.0 < grid[i + 1]:
        # across standstill the gains of forward and reverse travel differ in sign; the
        # steering has no authority at v_x = 0, so the gains fade to zero there
        if speed >= 0.0:
            w = speed / grid[i + 1]
            for j in range(out.size):
                out[j] = w * gains[i + 1, j]
        else:
            w = speed / grid[i]
            for j in range(out.size):
                out[j] = w * gains[i, j]
        return
    w = (speed - grid[i]) / (grid[i + 1] - grid[i])
    for j in range(out.size):
        out[j] = gains[i, j] + w * (gains[i + 1, j] - gains[i, j])


@kernel
def min_time_speed_limit(s_m, t_s, wp_s, wp_t, threshold_m, stop_m):
    """Speed limit of the minimum-time enforcing block (section 6.3.1).

    For each waypoint ahead (``wp_s > s``) whose passing time ``wp_t`` has not yet elapsed and
    that lies closer than ``threshold_m``, the commanded speed is limited to remaining path over
    remaining time; closer than ``stop_m`` (10 m in the thesis) the aircraft is stopped.

    Returns
    -------
    float
        The limit [m/s]; ``inf`` where no waypoint constrains.
    """
    lim = np.inf
    for j in range(wp_s.size):
        ds = wp_s[j] - s_m
        dt = wp_t[j] - t_s
        if ds <= 0.0 or dt <= 0.0 or ds > threshold_m:
            continue
        if ds < stop_m:
            return 0.0
        v = ds / dt
        if v < lim:
            lim = v
    return lim


@kernel
def project_on_path(px, py, ps, x_m, y_m, hint, s_lo, s_hi):
    """Foot of the perpendicular from ``(x_m, y_m)`` onto the path polyline (section 6.3.2).

    Only the segments from the one containing ``s_lo`` up to the one ending at ``s_hi`` are
    searched (a window around the previous position; a segment starting at ``s_hi`` is not), so
    that a pushback leg and the forward leg laid over it are
    never confused: after a change of direction ``s_lo`` is the reversal point.

    Returns
    -------
    i : int
        Segment index.
    s_m : float
        Path position of the foot [m].
    d_left_m : float
        Signed distance of the point to the LEFT of the segment's direction [m].
    """
    n = ps.size
    best_i = min(max(hint, 0), n - 2)
    best_d2 = np.inf
    best_s = ps[best_i]
    best_left = 0.0
    # first segment: the one containing s_lo (at a reversal point s_lo is a node, and the
    # segment starting there is the forward one)
    i0 = np.searchsorted(ps, s_lo, side="right") - 1
    i0 = min(max(i0, 0), n - 2)
    i = i0
    while i < n - 1 and (ps[i] < s_hi or i == i0):
        dxs = px[i + 1] - px[i]
        dys = py[i + 1] - py[i]
        seg2 = dxs * dxs + dys * dys
        w = ((x_m - px[i]) * dxs + (y_m - py[i]) * dys) / seg2 if seg2 > 0.0 else 0.0
        w = min(max(w, 0.0), 1.0)
        fx = px[i] + w * dxs
        fy = py[i] + w * dys
        d2 = (x_m - fx) ** 2 + (y_m - fy) ** 2
        if d2 < best_d2:
            best_d2 = d2
            best_i = i
            best_s = ps[i] + w * (ps[i + 1] - ps[i])
            seg = math.sqrt(seg2) if seg2 > 0.0 else 1.0
            best_left = (dxs * (y_m - fy) - dys * (x_m - fx)) / seg
        i += 1
    return best_i, best_s, best_left


@kernel
def wrap_angle(a):
    """Angle wrapped to ``(-pi, pi]`` [rad]."""
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))


@kernel
def pid_update(e_m, de_mps, integral, dt_s, kp, ki, kd, kw, t_sat_minus_cmd):
    """Longitudinal PID (6.6) with back-calculation anti-windup (section 6.3.3).

    Parameters
    ----------
    e_m, de_mps : float
        Path error ``e_long = s - s_des`` [m] and its rate [m/s] (travel direction).
    integral : float
        Integrator state ``z = int e dt`` [m s] before the step.
    t_sat_minus_cmd : float
        Saturated minus commanded total torque of the previous step [N m] (0 when unsaturated);
        fed back with ``k_w / k_i`` so that the integrator stops winding up.

    Returns
    -------
    u_nm : float
        Feedback torque along the travel direction [N m]: ``-(k_p e + k_d de + k_i z)``.
    integral : float
        Integrator state after the step.
    """
    integral = integral + dt_s * (e_m - kw * t_sat_minus_cmd / ki)
    return -(kp * e_m + kd * de_mps + ki * integral), integral


@kernel
def lateral_errors(x_m, y_m, psi, vx, vy, r, path_x, path_y, body_yaw_des, yaw_rate_des, sigma):
    """Error state ``[de_lat, e_lat, de_psi, e_psi, sigma_lat]`` of (6.22) (section 6.3.2).

    ``e_lat`` is the displacement to the right of the desired body heading, measured from the
    path point ``(path_x, path_y)`` (the foot of the perpendicular); ``de_lat`` from (6.14) with
    the exact trigonometry, ``de_psi = dpsi_des/dt - r``.
    """
    e_psi = wrap_angle(body_yaw_des - psi)
    nx = -math.sin(body_yaw_des)
    ny = math.cos(body_yaw_des)
    e_lat = (path_x - x_m) * nx + (path_y - y_m) * ny
    de_lat = vx * math.sin(e_psi) - vy * math.cos(e_psi)
    de_psi = yaw_rate_des - r
    return de_lat, e_lat, de_psi, e_psi, sigma
