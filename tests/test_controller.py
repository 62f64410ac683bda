"""Chapter 6 controller: design specifications met, robustness of sections 6.1.3 and 6.2.3,
and the linear error model (6.21) against the nonlinear 3-DOF dynamics."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from etaxi_cosim.onboard import controller as c
from etaxi_cosim.onboard import dynamics as dy
from etaxi_cosim.onboard.inputs import aircraft_models

GEOM = c.AircraftGeometry(10.19, 2.51, 3.795, 0.5198, 1.297)  # Table 6.1
OEW, MTOW = 41100.0, 73500.0
ROBUST_SPEEDS = (-1.0, 1.0, 8.0, 16.0)  # the speeds of Figures 6.4, 6.6, 6.7


@pytest.fixture(scope="module")
def design():
    return c.design_controller(GEOM, c.load_controller_config("A320"))


def test_longitudinal_crossover_and_phase_margin(design):
    lon = design.longitudinal
    # independent check with python-control on the design plant (MTOW, 5 m/s)
    pid = ct.tf([lon.kd_nm_s_per_m, lon.kp_nm_per_m, lon.ki_nm_per_ms], [1.0, 0.0])
    _, pm, _, wcp = ct.margin(pid * c.longitudinal_plant(MTOW, GEOM, 5.0))
    assert wcp == pytest.approx(0.75, rel=1e-6)
    assert pm == pytest.approx(45.0, abs=1e-6)


def test_longitudinal_gains_close_to_thesis(design):
    # eq. (6.12): [k_d, k_p, k_i] = [20600, 15200, 196]; k_p and k_d follow from the two
    # specifications alone (1 %: rounding of the printed gains); k_i depends on the chosen
    # integral corner (crossover/60), 5 %
    lon = design.longitudinal
    assert lon.kd_nm_s_per_m == pytest.approx(20600, rel=0.01)
    assert lon.kp_nm_per_m == pytest.approx(15200, rel=0.01)
    assert lon.ki_nm_per_ms == pytest.approx(196, rel=0.05)


@pytest.mark.parametrize("speed", ROBUST_SPEEDS)
def test_longitudinal_robust_to_mass(design, speed):
    # section 6.1.3: closed-loop poles in the left half-plane for OEW ... MTOW
    for m in np.linspace(OEW, MTOW, 9):
        poles = c.longitudinal_closed_loop_poles(design.longitudinal, m, GEOM, speed)
        assert np.all(poles.real < 0), (m, speed, poles)


def test_longitudinal_crossover_rises_as_mass_falls(design):
    # Figure 6.3: the error-rejection bandwidth grows from MTOW to OEW
    lon = design.longitudinal
    pid = ct.tf([lon.kd_nm_s_per_m, lon.kp_nm_per_m, lon.ki_nm_per_ms], [1.0, 0.0])
    wc = [ct.margin(pid * c.longitudinal_plant(m, GEOM, 5.0))[3] for m in (MTOW, OEW)]
    assert wc[1] > wc[0]


def _k_at(design, v):
    k = np.zeros(5)
    c.lateral_gain(design.lateral.speed_grid_mps, design.lateral.gains, v, k)
    return k


@pytest.mark.parametrize("speed", (-2.0, -1.0, -0.5, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0))
def test_lateral_poles_placed_at_design_point(design, speed):
    dp = design.config.design_point
    k = _k_at(design, speed)
    poles = c.lateral_closed_loop_poles(
        k,
        speed,
        dp.mass_kg,
        dp.yaw_inertia_kgm2,
        dp.nose_cornering_stiffness_npr,
        dp.main_cornering_stiffness_npr,
        GEOM,
    )
    # the thesis poles from about 4 m/s on; at low speed the slow poles scaled with |v|/2 and
    # the faster natural tyre damping kept (LateralSpec.poles_at, fleets/controller/default.toml)
    i = int(np.flatnonzero(design.lateral.speed_grid_mps == speed)[0])
    want = design.lateral.poles[i]
    if abs(speed) >= 4.0:
        assert np.allclose(np.sort_complex(want), np.sort_complex(design.config.lateral.poles))
    assert np.allclose(np.sort_complex(poles), np.sort_complex(want), atol=1e-6)


@pytest.mark.parametrize("speed", ROBUST_SPEEDS)
def test_lateral_robust_to_mass_and_inertia(design, speed):
    # section 6.2.3, Figure 6.6: J_z varied in proportion to the mass, OEW ... MTOW
    dp = design.config.design_point
    k = _k_at(design, speed)
    for m in np.linspace(OEW, MTOW, 9):
        jz = dp.yaw_inertia_kgm2 * m / dp.mass_kg
        poles = c.lateral_closed_loop_poles(
            k,
            speed,
            m,
            jz,
            dp.nose_cornering_stiffness_npr,
            dp.main_cornering_stiffness_npr,
            GEOM,
        )
        assert np.all(poles.real < 0), (m, speed, poles)


@pytest.mark.parametrize(
    ("speed", "lowest"),
    [
        (1.0, 0.4),
        (8.0, 0.4),
        (16.0, 0.4),
        # Reversing: Figure 6.7 shows -1 m/s stable down to 40 %, but there (6.21) is used with
        # a signed v_x in the tyre terms, i.e. tyre forces that push along the lateral sliding
        # (open-loop poles at +13 and +5 1/s). With tyre forces that oppose the sliding in
        # either direction (this model) the reverse loop stays stable only down to about 70 %
        # (at 60 % the dominant pole is at +0.09 1/s for -0.5 m/s). Pushback is slow and
        # short, so this is reported rather than redesigned.
        (-1.0, 0.7),
    ],
)
def test_lateral_robust_to_cornering_stiffness(design, speed, lowest):
    # section 6.2.3, Figure 6.7: both stiffnesses 40 ... 120 % of nominal
    dp = design.config.design_point
    k = _k_at(design, speed)
    for f in np.linspace(lowest, 1.2, 9):
        poles = c.lateral_closed_loop_poles(
            k,
            speed,
            dp.mass_kg,
            dp.yaw_inertia_kgm2,
            f * dp.nose_cornering_stiffness_npr,
            f * dp.main_cornering_stiffness_npr,
            GEOM,
        )
        assert np.all(poles.real < 0), (f, speed, poles)


def test_dominant_poles_drift_right_as_stiffness_falls(design):
    # Figure 6.7 remark: lower cornering stiffness moves the dominant poles towards the axis
    dp = design.config.design_point
    k = _k_at(design, 16.0)

    def dominant(f):
        p = c.lateral_closed_loop_poles(
            k,
            16.0,
            dp.mass_kg,
            dp.yaw_inertia_kgm2,
            f * dp.nose_cornering_stiffness_npr,
            f * dp.main_cornering_stiffness_npr,
            GEOM,
        )
        return p.real.max()

    assert dominant(0.4) > dominant(1.0)


def test_lateral_model_matches_linearised_dynamics():
    """(6.21) is the linearisation of the nonlinear 3-DOF rhs (5.1)-(5.3) in error coordinates.

    Finite differences of :func:`dynamics.rhs` on a straight path (psi_des = 0, no
    disturbances) map onto ``d/dt [de_lat, e_lat, de_psi, e_psi]`` through
    ``v_y = v_x e_psi - de_lat`` and ``r = -de_psi``.
    """
    ac = aircraft_models("A320")
    m, jz, v = 67250.0, 3.75e6, 6.0
    from etaxi_cosim.onboard.dynamics import BodyParameters, pack_parameters

    body = BodyParameters(m, jz, 3.795, 2.51, 10.19, 0.5198)
    p = pack_parameters(body, ac.tyre, ac.rolling, ac.brakes)
    cf = ac.tyre[0]
    cr = ac.tyre[1]
    v_eps = ac.tyre[3]
    a, b1, _ = c.lateral_error_model(v, m, jz, cf, cr, GEOM, v_eps)

    def err_rates(e, delta):
        de_lat, _e_lat, de_psi, e_psi = e
        vy = v * e_psi - de_lat
        r = -de_psi
        x = np.array([0.0, 0.0, -e_psi, v, vy, r])
        u = np.zeros(dy.N_INPUTS)
        u[dy.U_STEER] = delta
        f = dy.rhs(0.0, x, u, p)
        # e_psi = -psi, de_lat = -vy + vx e_psi (6.14); (6.16) neglects dv_x/dt * e_psi
        dvy, dr = f[dy.VY], f[dy.R]
        dde_lat = -dvy + v * (-r)
        return np.array([dde_lat, de_lat, -dr, de_psi])

    h = 1e-6
    jac = np.zeros((4, 4))
    for i in range(4):
        e = np.zeros(4)
        e[i] = h
        jac[:, i] = (err_rates(e, 0.0) - err_rates(-e, 0.0)) / (2 * h)
    jb = (err_rates(np.zeros(4), h) - err_rates(np.zeros(4), -h)) / (2 * h)
    # the rhs has no yaw-rate-dependent wheel-speed terms at first order, rolling resistance
    # does not enter the lateral rows: agreement to finite-difference accuracy
    assert np.allclose(jac, a, rtol=1e-4, atol=1e-6)
    assert np.allclose(jb, b1.ravel(), rtol=1e-4, atol=1e-6)


def test_gains_tabulated_for_every_aircraft():
    # an aircraft without its own controller file is designed from its own data
    for name in ("A319", "A321", "B738"):
        d = aircraft_models(name).design
        assert np.all(np.isfinite(d.lateral.gains))
        assert d.longitudinal.phase_margin_deg == pytest.approx(45.0, abs=1e-6)
