"""Physics checks of the onboard component models (thesis chapters 3, 4; issue 3 "Models")."""

from __future__ import annotations

import math

import numpy as np
import pytest

from etaxi_cosim.errors import InputError, UnknownNameError
from etaxi_cosim.onboard import apu, brakes, converter, engine, ets, motor, rolling, thermal, tyre

# ----------------------------------------------------------------------------------------- APU


@pytest.fixture(scope="module")
def apu_p():
    return apu.load_apu("APU-131-9A").to_array()


def test_apu_fuel_flow_matches_section_2_3_2(apu_p):
    """78 kg/h idle, 95 kg/h at the full 85 kW generator, about 130 kg/h at full load (~300 kW).

    Tolerance 5 %: section 2.3.2 gives 'about' values and the parabola of Table 4.5 / Figure 4.5
    is a fit through them (its vertex is 126 kg/h, so 130 kg/h is never reached exactly).
    """
    kgph = [apu.fuel_flow_kgps(p_w, apu_p) * 3600.0 for p_w in (0.0, 85e3, 300e3)]
    for got, ref in zip(kgph, (78.0, 95.0, 130.0), strict=True):
        assert got == pytest.approx(ref, rel=0.05)
    assert kgph[0] < kgph[1] < kgph[2]


def test_apu_printed_coefficient_cannot_be_right(apu_p):
    """With the printed 3.5e4 the parabola peaks at a few microwatts: 95 kg/h is unreachable."""
    typo = apu_p.copy()
    typo[apu.AP_C2_KGPH_PER_KW2] = -3.5e4
    assert apu.fuel_flow_kgps(85e3, typo) * 3600.0 == pytest.approx(75.0, abs=1e-3)
    assert (75.0 + 0.2675 * 85.0 - 3.5e4 * 85.0**2) < 0.0  # the unclamped formula as printed


def test_apu_power_adds_systems_and_engine_start_bleed(apu_p):
    assert apu.apu_power_w(0.0, 0.0, apu_p) == pytest.approx(25e3)
    assert apu.apu_power_w(50e3, 1.0, apu_p) == pytest.approx(50e3 + 25e3 + 105e3)
    # fuel flow never decreases with power (held at the parabola's vertex beyond it)
    p = np.linspace(0.0, 600e3, 601)
    ff = np.array([apu.fuel_flow_kgps(x, apu_p) for x in p])
    assert np.all(np.diff(ff) >= 0.0)


def test_apu_emissions_are_indices_times_fuel(apu_p):
    co2, co, hc, nox = apu.emission_rates_kgps(0.025, apu_p)
    assert co2 == pytest.approx(0.025 * 3.16)
    assert (co, hc, nox) == pytest.approx((0.025 * 8.67e-3, 0.025 * 0.71e-3, 0.025 * 6.8e-3))


# --------------------------------------------------------------------------------------- motor


@pytest.fixture(scope="module")
def motor_ref():
    return motor.load_motor("ETS-1.0")


def test_reference_motor_is_consistent_with_table_4_1(motor_ref):
    p = motor_ref.to_array()
    # T_hat0 = 3/2 p psi I_hat (eq. 4.2 at rated current): 1.5 * 20 * 1 Wb * 275 A = 8250 N m
    assert motor.torque_limit_nm(0.0, p) == pytest.approx(8250.0)
    assert motor_ref.rated_speed_radps == pytest.approx(75e3 / 8250.0)  # eq. 4.5


def test_torque_speed_envelope_constant_torque_then_power_hyperbola(motor_ref):
    p = motor_ref.to_array()
    w_hat = p[motor.MO_OMEGA_RATED]
    below = np.linspace(0.0, w_hat, 20)
    above = np.linspace(w_hat * 1.01, 5.0 * w_hat, 20)
    t_below = np.array([motor.torque_limit_nm(w, p) for w in below])
    t_above = np.array([motor.torque_limit_nm(w, p) for w in above])
    assert np.allclose(t_below, p[motor.MO_TORQUE_MAX_NM])
    assert np.allclose(t_above * above, p[motor.MO_POWER_MAX_W])  # eq. 4.9 power limit
    assert np.all(np.diff(t_above) < 0.0)
    # symmetric in the direction of rotation
    assert motor.torque_limit_nm(-2.0 * w_hat, p) == pytest.approx(
        motor.torque_limit_nm(2.0 * w_hat, p)
    )


@pytest.mark.parametrize("lam", [0.8, 1.0, 1.3, 1.5])
def test_rated_speed_scales_inverse_with_lambda(motor_ref, lam):
    scaled = motor.Motor(reference=motor_ref.reference, lambda_a=lam)
    p = scaled.to_array()
    assert p[motor.MO_OMEGA_RATED] == pytest.approx(motor_ref.rated_speed_radps / lam)  # 4.15
    assert p[motor.MO_TORQUE_MAX_NM] == pytest.approx(8250.0 * lam)  # 4.14
    assert p[motor.MO_R_OHM] == pytest.approx(0.225 * lam)  # 4.11
    assert p[motor.MO_CURRENT_MAX_A] == pytest.approx(275.0)  # kept
    assert p[motor.MO_POWER_MAX_W] == pytest.approx(75e3)  # kept
    # the envelope corner moves: full torque up to w_hat0 / lambda
    corner = motor_ref.rated_speed_radps / lam
    assert motor.torque_limit_nm(0.99 * corner, p) == pytest.approx(8250.0 * lam)
    assert motor.torque_limit_nm(1.5 * corner, p) * 1.5 * corner == pytest.approx(75e3)


def test_electrical_minus_mechanical_power_is_copper_loss(motor_ref):
    p = motor_ref.to_array()
    rng = np.random.default_rng(1)
    for t_cmd, w in zip(rng.uniform(-12e3, 12e3, 50), rng.uniform(-30.0, 30.0, 50), strict=True):
        torque, i_q, v_d, v_q, p_e, p_m, p_cu = motor.operating_point(t_cmd, w, 0.0, p)
        assert p_e - p_m == pytest.approx(p_cu, rel=1e-12, abs=1e-9)
        assert p_cu == pytest.approx(1.5 * p[motor.MO_R_OHM] * i_q**2)  # = 3 R I_rms^2, 4.16
        assert abs(torque) <= motor.torque_limit_nm(w, p) * (1 + 1e-12)
        assert abs(torque) <= abs(t_cmd) + 1e-9  # only ever reduced
        assert v_d == pytest.approx(-p[motor.MO_POLE_PAIRS] * w * p[motor.MO_L_H] * i_q)


def test_rated_voltage_eq_4_8(motor_ref):
    w = motor_ref.rated_speed_radps
    v_d = -20 * w * 4e-3 * 275.0
    v_q = 0.225 * 275.0 + 1.0 * 20 * w
    assert motor.rated_voltage_v(motor_ref) == pytest.approx(math.hypot(v_d, v_q))


def test_numpy_envelope_agrees_with_njit_kernel(motor_ref):
    p = motor_ref.to_array()
    w = np.linspace(-40.0, 40.0, 401)
    jit = np.array([motor.torque_limit_nm(x, p) for x in w])
    assert np.allclose(motor.torque_speed_envelope(w, motor_ref), jit, rtol=1e-13)


# ----------------------------------------------------------------------------------- converter


def test_converter_supply_efficiency_section_4_8_3():
    c = converter.load_converter("ETS-1.0").to_array()
    _, loss, _ = converter.converter_power(100e3, c)
    # section 4.8.3: P_e = 200 kW over two 100 kW converters gives 0.81
    assert 1.0 - loss / 100e3 == pytest.approx(0.81, abs=0.005)


@pytest.mark.parametrize("p_e", [-80e3, -1.0, 0.0, 1.0, 30e3, 120e3])
def test_converter_energy_identity(p_e):
    c = converter.load_converter("ETS-1.0").to_array()
    supply, loss, diss = converter.converter_power(p_e, c)
    assert supply == pytest.approx(p_e + loss + diss)
    assert supply >= c[converter.CV_P0_W] - 1e-12  # the supply never takes power back
    assert diss == pytest.approx(max(-p_e, 0.0))


# ------------------------------------------------------------------------------------- thermal


@pytest.fixture(scope="module")
def therm():
    return thermal.load_thermal("ETS-1.0")


def test_thermal_network_values_from_tables_4_2_4_3(therm):
    # hand calculation of the reference machine (l_A = 0.25 m)
    assert therm.outer_surface_m2 == pytest.approx(2 * math.pi * 0.23 * 0.25)
    r_se = 0.167 * therm.outer_surface_m2**-1.039
    assert therm.natural_convection_conductance_wpk == pytest.approx(1.0 / (2.0 * r_se))
    assert therm.taylor > 100.0  # thesis: turbulent airgap flow
    assert therm.coil_heat_capacity_jpk == pytest.approx(22.594 * 383.0)
    assert therm.stator_heat_capacity_jpk == pytest.approx(67.78 * 420.0)


def _integrate(th_p, p_cu, t_end, theta0=(30.0, 30.0), **kw):
    from scipy.integrate import solve_ivp

    def f(t, y):
        p = p_cu(t) if callable(p_cu) else p_cu
        return thermal.thermal_rhs(y[0], y[1], p, 0.0, th_p)

    return solve_ivp(f, (0.0, t_end), list(theta0), method="LSODA", rtol=1e-10, atol=1e-10, **kw)


def test_thermal_steady_state_is_losses_times_total_resistance(therm):
    p_cu = 800.0
    th_p = therm.to_array()
    tc, ts = thermal.steady_state_c(p_cu, therm)
    g_ext = (
        therm.natural_convection_conductance_wpk
        + thermal.radiation_conductance_wpk(ts, th_p)
        + therm.airgap_effective_conductance_wpk
    )
    r_total = 1.0 / therm.coil_stator_conductance_wpk + 1.0 / g_ext
    assert tc - therm.ambient_temp_c == pytest.approx(p_cu * r_total, rel=1e-9)
    # independent path: integrate the right-hand side for many time constants
    sol = _integrate(th_p, p_cu, 2e5)
    assert sol.y[0, -1] == pytest.approx(tc, abs=1e-4)
    assert sol.y[1, -1] == pytest.approx(ts, abs=1e-4)


def test_heat_into_network_equals_resistive_losses(therm):
    """Stored heat + heat rejected = integral of the copper losses, for a varying load."""
    th_p = therm.to_array()

    def p_cu(t):
        return 20e3 * (1.0 + math.sin(t / 30.0)) * (t < 400.0)

    t_eval = np.linspace(0.0, 600.0, 6001)
    sol = _integrate(th_p, p_cu, 600.0, t_eval=t_eval)
    tc, ts = sol.y
    q_out = np.array(
        [sum(thermal.heat_flows(a, b, th_p)[1:4]) for a, b in zip(tc, ts, strict=True)]
    )
    p_in = np.array([p_cu(t) for t in t_eval])
    stored = therm.coil_heat_capacity_jpk * (tc[-1] - tc[0]) + therm.stator_heat_capacity_jpk * (
        ts[-1] - ts[0]
    )
    from scipy.integrate import trapezoid

    e_in = trapezoid(p_in, t_eval)
    e_out = trapezoid(q_out, t_eval)
    # trapezoid error of the discontinuous load at t = 400 s: well below 0.1 %
    assert stored + e_out == pytest.approx(e_in, rel=1e-3)


def test_coil_temperature_rises_monotonically_under_constant_load(therm):
    th_p = therm.to_array()
    sol = _integrate(th_p, 5e3, 3000.0, t_eval=np.linspace(0, 3000, 301))
    tc, ts = sol.y
    assert np.all(np.diff(tc) > 0.0)
    assert np.all(np.diff(ts) > 0.0)
    assert np.all(tc >= ts)  # heat flows from the coil to the stator


def test_air_outlet_is_twice_the_mean_airgap_rise(therm):
    th_p = therm.to_array()
    q_cs, q_conv, q_rad, q_sa, t_out = thermal.heat_flows(120.0, 100.0, th_p)
    t_mean = therm.ambient_temp_c + 0.5 * q_sa / therm.airgap_flow_capacity_rate_wpk  # eq. 4.28
    assert q_sa == pytest.approx(therm.airgap_conductance_wpk * (100.0 - t_mean))  # eq. 4.27
    assert t_out - therm.ambient_temp_c == pytest.approx(2.0 * (t_mean - therm.ambient_temp_c))
    assert q_rad > 0.0 and q_conv > 0.0 and q_cs > 0.0


def test_larger_ets_runs_cooler_for_the_same_torque():
    """Method 2 of section 7.3: same torque, lambda_A = 1.3 heats less than 1.0."""
    temps = []
    for lam in (1.0, 1.3):
        m = motor.load_motor("ETS-1.0", lam).to_array()
        th = thermal.load_thermal("ETS-1.0", lam).to_array()
        p_cu = motor.operating_point(8000.0, 5.0, 0.0, m)[6]
        sol = _integrate(th, p_cu, 120.0)
        temps.append(sol.y[0, -1])
    assert temps[1] < temps[0]


def test_laminar_airgap_is_rejected():
    g = thermal.load_section("ets", "ETS-1.0", "thermal", thermal.ThermalSection)
    from dataclasses import replace

    with pytest.raises(InputError, match="turbulent"):
        thermal.thermal_from_geometry(replace(g, airgap_flow_speed_mps=0.5), 1.0, 0.25)


# ---------------------------------------------------------------------------------------- tyre


@pytest.fixture(scope="module")
def tyre_p():
    return tyre.load_tyre("A320").to_array()


def test_lateral_force_is_odd_linear_at_zero_and_saturates(tyre_p):
    c, f_max = tyre_p[tyre.TY_C_MAIN], 1.3e5
    alphas = np.linspace(-0.5, 0.5, 201)
    f = np.array([tyre.lateral_force(a, c, f_max) for a in alphas])
    assert np.allclose(f, -f[::-1])  # odd
    assert np.all(np.diff(f) > 0.0)  # monotone
    assert np.all(np.abs(f) < f_max)  # bounded by the friction limit
    # saturated: within 0.1 % of the limit at 1 rad (tanh(4.7) = 0.9998)
    assert tyre.lateral_force(1.0, c, f_max) == pytest.approx(f_max, rel=1e-3)
    da = 1e-6
    assert tyre.lateral_force(da, c, f_max) / da == pytest.approx(c, rel=1e-6)  # eq. 6.20
    assert tyre.lateral_force(0.1, c, 0.0) == 0.0  # no load, no force


def test_slip_angles_match_eq_5_5_when_rolling_forward(tyre_p):
    vx, vy, r, delta = 8.0, 0.2, 0.05, 0.12
    a, b_r, b_f = 3.795, 2.51, 10.19
    af, al, ar = tyre.slip_angles(vx, vy, r, delta, a, b_r, b_f, 0.0)
    assert af == pytest.approx(delta - math.atan((vy + b_f * r) / vx), abs=1e-12)
    assert al == pytest.approx(-math.atan((vy - b_r * r) / (vx - a * r)), abs=1e-12)
    assert ar == pytest.approx(-math.atan((vy - b_r * r) / (vx + a * r)), abs=1e-12)


def test_lateral_force_opposes_lateral_slip_forwards_and_backwards(tyre_p):
    for vx in (5.0, -1.5):  # taxi and pushback
        _, al, _ = tyre.slip_angles(vx, 0.3, 0.0, 0.0, 3.795, 2.51, 10.19, 0.3)
        assert tyre.lateral_force(al, tyre_p[tyre.TY_C_MAIN], 1e5) * 0.3 < 0.0


def test_static_loads_carry_the_weight():
    f_nose, f_main = tyre.static_normal_loads(67250.0, 2.51, 10.19)
    assert f_nose + 2.0 * f_main == pytest.approx(67250.0 * tyre.G0_MPS2)
    assert f_nose * 10.19 == pytest.approx(2.0 * f_main * 2.51)  # moment balance about the CG


# ------------------------------------------------------------------------------------- rolling


@pytest.fixture(scope="module")
def roll():
    return rolling.load_rolling("A320")


def test_breakaway_exceeds_rolling_resistance(roll):
    p = roll.to_array()
    m = 67250.0
    for t_stand in (0.0, 60.0, 1800.0):
        f_break = rolling.breakaway_force_n(m, t_stand, roll)
        f_roll = rolling.resistance_force(5.0, 0.0, m, 0.0, p) - rolling.aero_drag_force(5.0, p)
        assert f_break > f_roll > 0.0


def test_breakaway_grows_with_standing_time_and_drops_with_speed(roll):
    p = roll.to_array()
    t = np.linspace(0.0, 3600.0, 361)
    mu_b = np.array([rolling.breakaway_coefficient(x, p) for x in t])
    assert np.all(np.diff(mu_b) >= 0.0) and mu_b[-1] > mu_b[0]
    assert mu_b[-1] == pytest.approx(p[rolling.RO_MU_B_MAX], rel=1e-6)
    w = np.linspace(0.0, 20.0, 201)
    mu_r = np.array([rolling.rolling_coefficient(x, mu_b[-1], p) for x in w])
    assert np.all(np.diff(mu_r) <= 0.0)
    assert mu_r[-1] == pytest.approx(p[rolling.RO_MU_R_MIN], rel=1e-6)


def test_a319_breakaway_about_6_kn():
    """Section 2.2.2: about 6 kN to set an A319 in motion (after a long stop, flat ground).

    Tolerance 15 %: the thesis gives 'about 6 kN' without the aircraft mass.
    """
    r = rolling.load_rolling("A319")
    m = rolling.borrow_float("aircraft", "A319", "mass", "taxi_mass_kg")
    assert rolling.breakaway_force_n(m, 3600.0, r) == pytest.approx(6000.0, rel=0.15)


def test_rolling_force_is_continuous_and_odd(roll):
    p = roll.to_array()
    v_r = p[rolling.RO_OMEGA_R] * p[rolling.RO_WHEEL_RADIUS]
    f_n = 6e5
    inside = rolling.rolling_force(v_r * (1 - 1e-9), 0.0, f_n, p)
    outside = rolling.rolling_force(v_r * (1 + 1e-9), 0.0, f_n, p)
    assert inside == pytest.approx(outside, rel=1e-6)
    assert rolling.rolling_force(-2.0, 10.0, f_n, p) == pytest.approx(
        -rolling.rolling_force(2.0, 10.0, f_n, p)
    )
    assert rolling.rolling_force(0.0, 100.0, f_n, p) == 0.0


def test_resistance_adds_drag_and_slope(roll):
    p = roll.to_array()
    m, v = 67250.0, 10.0
    base = rolling.resistance_force(v, 0.0, m, 0.0, p)
    assert base - rolling.resistance_force(0.5 * v, 0.0, m, 0.0, p) > 0.0
    up = rolling.resistance_force(v, 0.0, m, 0.015, p)
    # 1.5 % slope: about 9.9 kN more for this mass (section 2.2.2 quotes 11.8 kN for 80 t)
    assert up - base == pytest.approx(m * tyre.G0_MPS2 * 0.015, rel=2e-3)
    assert rolling.aero_drag_force(v, p) == pytest.approx(1.297 * v * v)


def test_standing_time_counter(roll):
    p = roll.to_array()
    assert rolling.standing_time_update(10.0, 0.05, 0.5, p) == pytest.approx(10.5)
    assert rolling.standing_time_update(10.0, 0.2, 0.5, p) == 0.0


# -------------------------------------------------------------------------------------- engine


@pytest.fixture(scope="module")
def eng():
    return engine.load_engine("A320")


def test_idle_fuel_flow_equals_icao_ff_idl(eng):
    from openap import prop

    ref = prop.engine("CFM56-5B4")  # the A320's [identity] engine_type
    e = eng.to_array()
    ff = engine.fuel_flow_kgps(engine.ENGINE_RUNNING, 100.0, eng.idle_thrust_n, e)
    assert ff == pytest.approx(ref["ff_idl"], rel=1e-12)
    co2, co, hc, nox = engine.emission_rates_kgps(ff, eng.idle_thrust_n, e)
    assert co == pytest.approx(ff * ref["ei_co_idl"] * 1e-3)
    assert hc == pytest.approx(ff * ref["ei_hc_idl"] * 1e-3)
    assert nox == pytest.approx(ff * ref["ei_nox_idl"] * 1e-3)
    assert co2 == pytest.approx(3.16 * ff)
    # the ICAO approach point is reproduced at 30 % thrust
    ff_app = engine.fuel_flow_kgps(engine.ENGINE_RUNNING, 0.0, 0.3 * ref["max_thrust"], e)
    assert ff_app == pytest.approx(ref["ff_app"])


def test_idle_thrust_exceeds_rolling_resistance(eng):
    """Section 2.1.2: idle thrust sustains the taxi speed and can even be excessive."""
    r = rolling.load_rolling("A320")
    f_res = rolling.resistance_force(8.0, 0.0, 67250.0, 0.0, r.to_array())
    assert eng.count * eng.idle_thrust_n > f_res
    # ... "without slopes": on the ICAO maximum taxiway slope of 1.5 % (section 2.2.2) idle
    # thrust no longer holds the speed, the engines must be spooled up
    f_slope = rolling.resistance_force(8.0, 0.0, 67250.0, 0.015, r.to_array())
    assert eng.count * eng.idle_thrust_n < f_slope
    # and it sets the aircraft in motion after a long stop (breakaway, section 2.2.2)
    assert eng.count * eng.idle_thrust_n > rolling.breakaway_force_n(67250.0, 3600.0, r)


def test_thrust_follows_first_order_lag(eng):
    e = eng.to_array()
    tau = e[engine.EN_TAU_S]
    target = 30e3
    thrust, dt = eng.idle_thrust_n, 1e-3
    for _ in range(int(round(tau / dt))):
        tgt = engine.thrust_target_n(engine.ENGINE_RUNNING, 0.0, target, e)
        thrust += dt * engine.thrust_rate_nps(thrust, tgt, e)
    frac = (thrust - eng.idle_thrust_n) / (target - eng.idle_thrust_n)
    assert frac == pytest.approx(1.0 - math.exp(-1.0), abs=1e-3)  # Euler error at dt = tau/2000
    # commands are clipped to [idle, max]
    assert engine.thrust_target_n(engine.ENGINE_RUNNING, 0.0, 0.0, e) == eng.idle_thrust_n
    assert engine.thrust_target_n(engine.ENGINE_OFF, 0.0, 5e4, e) == 0.0


def test_engine_start_sequence_and_fuel(eng):
    e = eng.to_array()
    mode, t_mode, fuel, dt = engine.ENGINE_OFF, 0.0, 0.0, 0.01
    modes = []
    for k in range(int(60.0 / dt)):
        mode, t_mode = engine.mode_update(mode, t_mode, dt, k == 0, False, e)
        fuel += dt * engine.fuel_flow_kgps(mode, t_mode, eng.idle_thrust_n, e)
        modes.append(mode)
    assert modes[0] == engine.ENGINE_STARTING and modes[-1] == engine.ENGINE_RUNNING
    t_start = modes.count(engine.ENGINE_STARTING) * dt
    assert t_start == pytest.approx(eng.ground.start_duration_s, abs=2 * dt)
    ff = eng.icao.ff_idl_kgps
    ramp = 0.5 * ff * (eng.ground.start_duration_s - eng.ground.start_fuel_on_s)
    idle = ff * (60.0 - eng.ground.start_duration_s)
    assert fuel == pytest.approx(ramp + idle, rel=2e-3)  # Euler sum, dt = 10 ms
    mode, t_mode = engine.mode_update(mode, t_mode, dt, False, True, e)
    assert mode == engine.ENGINE_OFF
    assert engine.fuel_flow_kgps(mode, t_mode, eng.idle_thrust_n, e) == 0.0


def test_unknown_engine_type_is_a_clear_error():
    with pytest.raises(UnknownNameError, match="XYZ-1"):
        engine.icao_engine("XYZ-1")


# -------------------------------------------------------------------------------------- brakes


@pytest.fixture(scope="module")
def brk():
    return brakes.load_brakes("A320").to_array()


def test_brake_strategies_section_6_3_3(brk):
    t_max = 16500.0
    # 1. ETS: only the braking part beyond the motors
    assert brakes.brake_torque_ets(-20000.0, 5.0, 5.0, t_max) == pytest.approx(3500.0)
    assert brakes.brake_torque_ets(-10000.0, 5.0, 5.0, t_max) == 0.0
    assert brakes.brake_torque_ets(20000.0, 5.0, 5.0, t_max) == 0.0
    # backwards: a positive signal brakes
    assert brakes.brake_torque_ets(20000.0, -1.0, -1.0, t_max) == pytest.approx(3500.0)
    # 2. engines: the whole braking moment
    assert brakes.brake_torque_engines(-8000.0, 5.0, 5.0) == pytest.approx(8000.0)
    assert brakes.brake_torque_engines(8000.0, 5.0, 5.0) == 0.0
    # 3. hold at a stop, whatever drives
    hold = brk[brakes.BR_HOLD_TORQUE_NM]
    assert brakes.brake_command(0.0, 0.0, 0.0, True, t_max, brk) == pytest.approx(hold)
    assert brakes.brake_command(0.0, 0.0, 0.0, False, t_max, brk) == pytest.approx(hold)
    assert brakes.brake_command(0.0, 3.0, 0.0, True, t_max, brk) == 0.0
    assert brakes.brake_command(-1e9, 3.0, 3.0, True, t_max, brk) == brk[brakes.BR_MAX_TORQUE_NM]


def test_antiskid_function_eq_3_16(brk):
    # thesis 3.4.2: q > 0.99 for k_x > 0.914 and q < 0.01 for k_x < 0.786, q = 1/2 at 0.85
    assert brakes.antiskid_factor(0.915, brk) > 0.99
    assert brakes.antiskid_factor(0.785, brk) < 0.01
    assert brakes.antiskid_factor(0.85, brk) == pytest.approx(0.5)
    assert brakes.skid_coefficient(0.0, 10.0) == 1.0
    assert brakes.skid_coefficient(10.0, 10.0) == 0.0


def test_hard_braking_is_limited_by_antiskid_near_friction_limit(tyre_p, brk):
    f_n = tyre.static_normal_loads(67250.0, 2.51, 10.19)[1]
    radius = 0.5198
    f_lim = tyre_p[tyre.TY_MU] * f_n
    force, slip, q = brakes.braked_wheel_force(3.0 * f_lim * radius, 10.0, f_n, radius, tyre_p, brk)
    assert -force == pytest.approx(f_lim, rel=0.01)  # saturated tyre
    assert 1.0 - slip == pytest.approx(0.85, abs=0.01)  # anti-skid holds k_x near 0.85
    assert q < 0.5  # torque reduced well below the command
    # torque balance of the wheel at the equilibrium, q T = R F; the force on the aircraft
    # carries the direction smoothing v / sqrt(v^2 + v_eps^2) = 1 - 1.25e-5 at 10 m/s
    v_eps = brk[brakes.BR_V_EPS_MPS]
    smooth = 10.0 / math.sqrt(100.0 + v_eps**2)
    assert q * 3.0 * f_lim * smooth == pytest.approx(-force, rel=1e-9)


def test_light_braking_passes_torque_and_opposes_motion(tyre_p, brk):
    f_n = 2.6e5
    for v in (8.0, -8.0, 0.5):
        force, slip, q = brakes.braked_wheel_force(5000.0, v, f_n, 0.5198, tyre_p, brk)
        assert force * v < 0.0
        assert abs(force) == pytest.approx(5000.0 / 0.5198, rel=0.01)
        assert slip < 0.01
    assert brakes.braked_wheel_force(0.0, 5.0, f_n, 0.5198, tyre_p, brk)[0] == 0.0


# ----------------------------------------------------------------------------------------- ETS


@pytest.mark.parametrize("lam", [0.8, 0.85, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5])
def test_ets_family_loads_with_table_4_6_mass(lam):
    e = ets.load_ets("ETS-1.0" if lam == 1.0 else f"ETS-{lam:g}")
    assert e.lambda_a == pytest.approx(lam)
    assert e.mass_kg == pytest.approx(300.0 + 300.0 * lam)
    assert e.thermal.lambda_a == pytest.approx(lam)


def test_ets_scale_override_and_errors():
    assert ets.load_ets("ETS-1.0", 1.3).mass_kg == pytest.approx(690.0)
    with pytest.raises(UnknownNameError, match="ETS-9"):
        ets.load_ets("ETS-9")
    with pytest.raises(InputError, match="lambda_A"):
        ets.load_ets("ETS-1.0", -1.0)


def test_ets_drive_energy_identity():
    e = ets.load_ets("ETS-1.0")
    m, c = e.motor_array(), e.converter_array()
    rng = np.random.default_rng(7)
    for tl, tr, wl, wr in rng.uniform([-1e4, -1e4, -20, -20], [1e4, 1e4, 20, 20], (40, 4)):
        out = ets.ets_drive(tl, tr, wl, wr, m, c)
        p_mech = out[ets.ED_TORQUE_L] * wl + out[ets.ED_TORQUE_R] * wr
        rhs = p_mech + out[ets.ED_PCU_L] + out[ets.ED_PCU_R] + out[ets.ED_P_LOSS]
        rhs += out[ets.ED_P_DISSIPATED]
        assert out[ets.ED_P_SUPPLY] == pytest.approx(rhs, rel=1e-12, abs=1e-6)


# ------------------------------------------------------------------------ numba vs interpreter


def _kernel_cases(tyre_p, roll_p, mot_p, conv_p, th_p, apu_p, eng_p, brk_p):
    rng = np.random.default_rng(3)
    for _ in range(20):
        a, b, c, d = rng.uniform(-1.0, 1.0, 4)
        yield tyre.lateral_force, (a, 4e5, 1e5)
        yield tyre.slip_angles, (5 * a, b, 0.1 * c, 0.3 * d, 3.795, 2.51, 10.19, 0.3)
        yield tyre.longitudinal_force, (abs(a), 2e5, tyre_p)
        yield tyre.lateral_force_limit, (2e5, 1.5e5 * b, 0.5)
        yield rolling.resistance_force, (10 * a, 600 * abs(b), 6e4, 0.01 * c, roll_p)
        yield motor.operating_point, (1e4 * a, 30 * b, 100 * c, mot_p)
        yield converter.converter_power, (1e5 * a, conv_p)
        yield thermal.thermal_rhs, (30 + 100 * abs(a), 30 + 80 * abs(b), 2e4 * abs(c), 0.0, th_p)
        yield apu.fuel_flow_kgps, (3e5 * abs(a), apu_p)
        yield engine.fuel_flow_kgps, (2, 0.0, 1.2e5 * abs(a), eng_p)
        yield engine.emission_rates_kgps, (0.2 * abs(a), 1.2e5 * abs(b), eng_p)
        yield brakes.braked_wheel_force, (1e5 * abs(a), 10 * b, 2.6e5, 0.5198, tyre_p, brk_p)
        yield brakes.brake_command, (2e4 * a, 5 * b, 5 * c, d > 0, 16500.0, brk_p)


def test_numba_and_interpreted_kernels_agree(tyre_p, roll, motor_ref, therm, apu_p, eng, brk):
    """Each kernel's compiled version equals its pure-Python source (``py_func``)."""
    cases = _kernel_cases(
        tyre_p,
        roll.to_array(),
        motor_ref.to_array(),
        converter.load_converter().to_array(),
        therm.to_array(),
        apu_p,
        eng.to_array(),
        brk,
    )
    for fn, args in cases:
        got = np.atleast_1d(np.asarray(fn(*args), dtype=float))
        ref = np.atleast_1d(np.asarray(fn.py_func(*args), dtype=float))
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12, err_msg=fn.__name__)


def test_docstring_examples_hold():
    """The hand-checkable numbers in the model docstrings (numpydoc Examples) are right."""
    import doctest

    for mod in (tyre, rolling, motor, converter, thermal, apu, engine, brakes, ets):
        result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
        assert result.failed == 0, mod.__name__


def test_friction_circle_reduces_lateral_capacity_under_braking():
    f_n, mu = 2.6e5, 0.5
    assert tyre.lateral_force_limit(f_n, 0.0, mu) == pytest.approx(mu * f_n)
    assert tyre.lateral_force_limit(f_n, 0.6 * mu * f_n, mu) == pytest.approx(0.8 * mu * f_n)
    assert tyre.lateral_force_limit(f_n, -2.0 * mu * f_n, mu) == 0.0


@pytest.mark.parametrize(
    "loader",
    [tyre.load_tyre, rolling.load_rolling, engine.load_engine, brakes.load_brakes],
)
def test_unknown_aircraft_is_a_clear_error(loader):
    with pytest.raises(UnknownNameError, match="unknown aircraft 'A999'; known: .*A320"):
        loader("A999")


def test_missing_model_section_is_a_clear_error(tmp_path, monkeypatch):
    """An aircraft file without the dynamic-model sections names the missing section."""
    import shutil

    from etaxi_cosim import params

    (tmp_path / "aircraft").mkdir()
    text = (params.FLEETS_DIR / "aircraft" / "A320.toml").read_text(encoding="utf-8")
    cut = text.index("\n[rolling]")
    rest = text[cut + 1 :]
    nxt = rest.find("\n[")
    (tmp_path / "aircraft" / "X1.toml").write_text(text[:cut] + rest[nxt:], encoding="utf-8")
    shutil.copy(params.FLEETS_DIR / "aircraft" / "A320.toml", tmp_path / "aircraft" / "A320.toml")
    monkeypatch.setattr(params, "FLEETS_DIR", tmp_path)
    with pytest.raises(InputError, match=r"section \[rolling\] missing"):
        rolling.load_rolling("X1")


def _patched_fleet(tmp_path, monkeypatch, kind, name, old, new):
    """A copy of ``fleets/`` where one line of ``<kind>/<name>.toml`` is replaced."""
    import shutil

    from etaxi_cosim import params

    shutil.copytree(params.FLEETS_DIR, tmp_path / "fleets")
    path = tmp_path / "fleets" / kind / f"{name}.toml"
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    monkeypatch.setattr(params, "FLEETS_DIR", tmp_path / "fleets")


@pytest.mark.parametrize(
    ("kind", "name", "old", "new", "loader", "field"),
    [
        (
            "aircraft",
            "A320",
            "breakaway_max = 0.009",
            "breakaway_max = nan",
            rolling.load_rolling,
            "breakaway_max",
        ),
        (
            "aircraft",
            "A320",
            "rolling_min = 0.006",
            "rolling_min = -0.006",
            rolling.load_rolling,
            "rolling_min",
        ),
        (
            "aircraft",
            "A320",
            "thrust_time_constant_s = 2.0",
            "thrust_time_constant_s = 0.0",
            engine.load_engine,
            "thrust_time_constant_s",
        ),
        (
            "ets",
            "ETS-1.0",
            "phase_resistance_ohm = 0.225",
            "phase_resistance_ohm = -0.225",
            ets.load_ets,
            "phase_resistance_ohm",
        ),
        (
            "ets",
            "ETS-1.0",
            "copper_mass_kg = 22.594",
            "copper_mass_kg = inf",
            ets.load_ets,
            "copper_mass_kg",
        ),
        (
            "apu",
            "APU-131-9A",
            "ei_nox_gpkg = 6.8",
            "ei_nox_gpkg = -6.8",
            apu.load_apu,
            "ei_nox_gpkg",
        ),
    ],
)
def test_unphysical_parameters_are_rejected(
    tmp_path, monkeypatch, kind, name, old, new, loader, field
):
    _patched_fleet(tmp_path, monkeypatch, kind, name, old, new)
    with pytest.raises(InputError, match=f"field '{field}'"):
        loader(name)


def test_current_transient_stores_magnetic_energy(motor_ref):
    """With di_q/dt != 0, eq. (4.1)/(4.4) add d/dt(3/4 L i_q^2) to the copper losses."""
    p = motor_ref.to_array()
    i_q, w, didt = 150.0, 4.0, 800.0
    _, v_q = motor.dq_voltages(i_q, w, didt, p)
    p_e = 1.5 * i_q * v_q
    p_m = p[motor.MO_KT] * i_q * w
    magnetic = 1.5 * p[motor.MO_L_H] * i_q * didt
    assert p_e - p_m == pytest.approx(motor.copper_loss_w(i_q, p) + magnetic, rel=1e-12)


def test_thermal_network_scales_with_axial_length():
    """Surfaces, conductances and masses scale with lambda_A; the airgap flow section does not."""
    a, b = thermal.load_thermal("ETS-1.0", 1.0), thermal.load_thermal("ETS-1.0", 1.5)
    for name in (
        "coil_heat_capacity_jpk",
        "stator_heat_capacity_jpk",
        "coil_stator_conductance_wpk",
        "airgap_conductance_wpk",
        "outer_surface_m2",
    ):
        assert getattr(b, name) == pytest.approx(1.5 * getattr(a, name)), name
    assert b.airgap_flow_capacity_rate_wpk == pytest.approx(a.airgap_flow_capacity_rate_wpk)
    # natural convection: R_se ~ S^-1.039, so G_se grows slightly faster than the surface
    assert b.natural_convection_conductance_wpk == pytest.approx(
        1.5**1.039 * a.natural_convection_conductance_wpk
    )


@pytest.mark.parametrize("aircraft", ["A319", "A320", "A321", "B738"])
def test_every_type_idles_at_its_icao_fuel_flow(aircraft):
    from openap import prop

    eng_t = engine.load_engine(aircraft)
    from etaxi_cosim.onboard._fleetdata import borrow

    ref = prop.engine(borrow("aircraft", aircraft, "identity", ("engine_type",))["engine_type"])
    e = eng_t.to_array()
    ff = engine.fuel_flow_kgps(engine.ENGINE_RUNNING, 0.0, engine.idle_thrust_n(e), e)
    assert ff == pytest.approx(ref["ff_idl"], rel=1e-12)
    assert eng_t.icao.max_thrust_n == pytest.approx(ref["max_thrust"])


def test_thermal_linearisation_matches_the_nonlinear_steady_state(therm):
    """The linearised network's DC gain equals the slope of the nonlinear steady state."""
    import control as ct

    sys = thermal.thermal_io_system(therm)
    p0, dp = 800.0, 1.0
    tc, ts = thermal.steady_state_c(p0, therm)
    lin = ct.linearize(sys, [tc, ts], [p0, 0.0])
    assert np.all(np.linalg.eigvals(lin.A).real < 0.0)  # stable network
    gain = np.asarray(ct.dcgain(lin))[0, 0]  # p_copper -> theta_coil
    slope = thermal.steady_state_c(p0 + dp, therm)[0] - thermal.steady_state_c(p0 - dp, therm)[0]
    # central difference of a smooth function, dp = 1 W: error ~ dp^2, far below 1e-6 relative
    assert gain == pytest.approx(slope / (2 * dp), rel=1e-6)
    # radiation grows with temperature: the incremental resistance is below the secant one
    assert gain < (tc - therm.ambient_temp_c) / p0
    # at steady state the heat rejected equals the copper loss
    y = sys.output(0.0, [tc, ts], [p0, 0.0])
    assert y[2] == pytest.approx(p0, rel=1e-9)
