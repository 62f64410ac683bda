"""Onboard simulation (issue 3): conservation, tracking, fuel, agreement with solve_ivp,
operations and bad input. Profiles come from the real optimiser (etaxi_cosim.profile)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from etaxi_cosim.errors import EtaxiError, InputError, UnknownNameError
from etaxi_cosim.onboard import plant as pl
from etaxi_cosim.onboard.engine import load_engine
from etaxi_cosim.onboard.inputs import Movement
from etaxi_cosim.onboard.reference import reference_run
from etaxi_cosim.onboard.simulate import simulate, simulate_batch
from etaxi_cosim.onboard.traces import stop_and_go_trace
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import path_from_route_table
from etaxi_cosim.profile.solve import optimise
from etaxi_cosim.profile.vehicle import load_vehicle

ROUTES = FLEETS_DIR / "routes"


@pytest.fixture(scope="module")
def path51():
    return path_from_route_table(ROUTES / "thesis_table_5_1.csv")


@pytest.fixture(scope="module")
def prof51(path51):
    # case HC of Table 5.3: fuel-optimal with the heat limit
    return optimise(path51, cost="fuel", heat_limit=13.0)


@pytest.fixture(scope="module")
def ets51(path51, prof51):
    # every control step logged, for the integral checks below
    return simulate(Movement(path=path51, profile=prof51, log_dt_s=0.05))


@pytest.fixture(scope="module")
def conv51(path51, prof51):
    return simulate(Movement(path=path51, profile=prof51, mode="conventional", log_dt_s=0.05))


@pytest.mark.parametrize("which", ["ets51", "conv51"])
def test_energy_balance_closes(request, which):
    r = request.getfixturevalue(which)
    # issue 3: drawn = dKE + rolling/drag + copper + converter + dissipated regen (+ tyre slip,
    # brakes and engine thrust, which the same balance must carry) within 1 %
    assert r.energy_balance_error < 0.01
    e = r.energy_j
    for k in ("rolling_and_drag", "tyre_slip", "brakes", "copper", "converter"):
        assert e[k] >= 0.0, k
    if which == "ets51":
        assert e["drawn_electric"] > 1e6 and e["regen_dissipated"] > 0.0
        # the converter identity: drawn = motor work + copper + converter + dissipated
        inner = e["motor_mechanical"] + e["copper"] + e["converter"] + e["regen_dissipated"]
        assert e["drawn_electric"] == pytest.approx(inner, rel=1e-6)
    else:
        assert e["drawn_electric"] == 0.0 and e["thrust_work"] > 1e6


def test_heat_into_network_equals_copper_losses(ets51):
    r = ets51
    # heat stored in coil and stator + heat to the ambient = copper losses (same integration)
    assert r.heat_balance_error < 1e-3
    # and the copper losses themselves: 3/2 R_s i_q^2 (4.16) from the logged currents, trapezoid
    # over the 0.05 s log (the currents are piecewise smooth: 1 %)
    f = r.to_frame()
    from etaxi_cosim.onboard.ets import load_ets

    r_s = load_ets("ETS-1.0").motor_array()[3]
    p_cu = 1.5 * r_s * (f.iq_left_a**2 + f.iq_right_a**2)
    e_cu = np.trapezoid(p_cu, f.t_s)
    assert e_cu == pytest.approx(r.energy_j["copper"], rel=0.01)


@pytest.mark.parametrize("which", ["ets51", "conv51"])
def test_fuel_integrates_fuel_flows(request, which):
    r = request.getfixturevalue(which)
    f = r.to_frame()
    # fuel totals (plant accumulators) against the trapezoid of the logged flows; the flows jump
    # at engine starts and APU on/off, one 0.05 s step of error each: 1 %
    for src, col in (("apu", "fuel_flow_apu_kgps"), ("engines", "fuel_flow_engines_kgps")):
        integral = np.trapezoid(f[col], f.t_s)
        assert integral == pytest.approx(r.fuel_by_source_kg[src], rel=0.01, abs=1e-3)
    assert r.fuel_kg == pytest.approx(sum(r.fuel_by_source_kg.values()))
    # CO2 3.16 kg per kg of fuel for both sources (Table 4.5 / section 7.2)
    assert r.emissions_kg["co2"] == pytest.approx(3.16 * r.fuel_kg, rel=1e-9)


def test_tracking_of_table_5_1_profile(ets51):
    # issue 3: lateral error below 0.5 m, longitudinal below 5 m throughout
    assert ets51.status == "arrived"
    assert ets51.max_lateral_error_m < 0.5
    assert ets51.max_longitudinal_error_m < 5.0


def test_ets_taxi_out_operations(ets51, prof51):
    r = ets51
    # engines warmed up for about 3 min before the end (started from a time-to-go estimate;
    # within 20 s)
    assert r.warmup_achieved_s == pytest.approx(180.0, abs=20.0)
    assert r.fuel_by_source_kg["apu"] > 0.0 and r.fuel_by_source_kg["engines"] > 0.0
    names = [e["event"] for e in r.events]
    assert names.index("engines running") < names.index("arrived")
    # the taxi time is close to the planned one (the feedback makes up the plan's errors)
    assert r.taxi_time_s == pytest.approx(prof51.travel_time_s, rel=0.03)


def test_ets_taxi_in_cools_engines_first(path51, prof51):
    r = simulate(Movement(path=path51, profile=prof51, phase="in", cooldown_s=180.0))
    ev = {e["event"]: e["t_s"] for e in r.events}
    assert ev["engines shut down"] == pytest.approx(180.0, abs=0.1)
    assert ev["ETS on"] == pytest.approx(180.0, abs=0.1)
    f = r.to_frame()
    early = f[f.t_s < 170.0]
    late = f[f.t_s > 200.0]
    assert (early.p_ets_w == 0.0).all() and (early.fuel_flow_engines_kgps > 0).all()
    assert (late.fuel_flow_engines_kgps == 0.0).all() and (late.p_ets_w > 0).any()


def test_overheating_switches_to_engines(path51, prof51):
    # method 1 of section 7.3: a hot start makes the coil reach 150 degC
    r = simulate(Movement(path=path51, profile=prof51, start_temp_c=140.0))
    assert r.overheated
    ev = [e["event"] for e in r.events]
    assert ev.index("ETS coil temperature limit reached") < ev.index("engines running")
    f = r.to_frame()
    t_off = next(e["t_s"] for e in r.events if e["event"] == "ETS off")
    after = f[f.t_s > t_off + 1.0]
    assert (after.p_ets_w == 0.0).all()
    # the ETS cools down after it was switched off
    assert after.coil_left_c.iloc[-1] < after.coil_left_c.iloc[0]
    assert max(r.coil_temp_max_c) < 152.0
    assert r.status == "arrived"


def test_fast_path_agrees_with_solve_ivp(path51, prof51):
    mv = Movement(path=path51, profile=prof51, log_dt_s=0.05, t_max_s=60.0)
    fast = simulate(mv, raise_on_failure=False).to_frame()
    ref = reference_run(mv, t_end_s=60.0)
    n = min(len(fast), len(ref["t_s"]))
    assert n > 1000
    assert np.allclose(fast.t_s[:n], ref["t_s"][:n])
    x = ref["x"][:n]
    # the two differ only by the RK4 discretisation of the plant between control instants
    assert np.max(np.abs(fast.x_m[:n] - x[:, pl.X_BODY])) < 0.01  # [m]
    assert np.max(np.abs(fast.y_m[:n] - x[:, pl.X_BODY + 1])) < 0.01  # [m]
    assert np.max(np.abs(fast.vx_mps[:n] - x[:, pl.X_BODY + 3])) < 1e-3  # [m/s]
    assert np.max(np.abs(fast.coil_left_c[:n] - x[:, pl.X_COIL_L])) < 0.01  # [K]
    assert np.max(np.abs(fast.fuel_apu_kg[:n] - x[:, pl.X_FUEL_APU])) < 1e-4  # [kg]


def _trace(path, total_s=660.0, push_mps=1.0):
    """A SUMO-like trace (t, s, v): pushback at ``push_mps``, 20 s stop, then about 6 m/s."""
    s_cusp = path.stops[0][0]
    t = [0.0]
    s = [0.0]
    v = [0.0]
    dt = 0.5

    def go(v_target, until_s, accel=0.4):
        while s[-1] < until_s - 1e-9:
            vn = min(v_target, v[-1] + accel * dt)
            # stop at until_s: brake at 0.5 m/s^2
            v_brake = np.sqrt(max(2 * 0.5 * (until_s - s[-1]), 0.0))
            vn = max(min(vn, v_brake), 0.3)
            sn = min(s[-1] + 0.5 * (v[-1] + vn) * dt, until_s)
            t.append(t[-1] + dt)
            s.append(sn)
            v.append(vn if sn < until_s else 0.0)

    go(push_mps, s_cusp)
    for _ in range(40):  # 20 s stop
        t.append(t[-1] + dt)
        s.append(s[-1])
        v.append(0.0)
    rest = path.length_m - s_cusp
    v_cruise = rest / (total_s - t[-1] - 25.0)
    go(v_cruise, path.length_m)
    return np.asarray(t), np.asarray(s), np.asarray(v)


def test_conventional_fuel_in_icao_idle_range():
    path = path_from_route_table(ROUTES / "eddf_taxi_out_standard.csv")
    trace = _trace(path)
    assert 3400.0 < path.length_m < 3600.0 and 600.0 <= trace[0][-1] <= 720.0
    r = simulate(Movement(path=path, trace=trace, mode="conventional"))
    eng = load_engine("A320")
    ff_idle = eng.count * eng.icao.ff_idl_kgps  # ICAO databank idle fuel flow, both engines
    # the range the ICAO idle flows imply for a 10-12 min taxi: starts burn less than idle for
    # their first seconds, breakaway and acceleration need a little more than idle
    assert 600.0 * ff_idle * 0.9 <= r.fuel_by_source_kg["engines"] <= 720.0 * ff_idle * 1.1
    # a tug pushes back (conventional aircraft), then the engines drive
    f = r.to_frame()
    assert (f.tug_force_n < 0.0).any() and r.energy_j["tug_work"] != 0.0
    assert any(e["event"] == "pushback ended" for e in r.events)
    # APU only until the pushback has ended and the engines run
    apu_off = next(e["t_s"] for e in r.events if e["event"] == "APU off")
    assert apu_off < 120.0
    assert (f[f.t_s > apu_off + 1.0].fuel_flow_apu_kgps == 0.0).all()
    assert r.max_lateral_error_m < 1.0
    assert r.energy_balance_error < 0.01


def test_deterministic(path51, prof51):
    mv = Movement(path=path51, profile=prof51)
    a, b = simulate(mv), simulate(mv)
    assert a.fuel_kg == b.fuel_kg and a.taxi_time_s == b.taxi_time_s
    assert a.coil_temp_max_c == b.coil_temp_max_c


def test_profile_beyond_motor_limits_is_rejected(path51):
    big = optimise(path51, load_vehicle("A320", "ETS-1.5"), cost="time")
    with pytest.raises(InputError, match="exceeds the motor's rated"):
        simulate(Movement(path=path51, profile=big, ets="ETS-1.0"))


def test_nan_in_profile_is_rejected(path51, prof51):
    arrays = dict(prof51.arrays)
    tq = np.array(arrays["torque_left_nm"])
    tq[17] = np.nan
    arrays["torque_left_nm"] = tq
    bad = dataclasses.replace(prof51, arrays=arrays)
    with pytest.raises(InputError, match="torque_left_nm") as exc:
        simulate(Movement(path=path51, profile=bad, flight="XY123"))
    assert "XY123" in str(exc.value) and "node 17" in str(exc.value)


def test_taxi_in_with_pushback_is_rejected():
    path = path_from_route_table(ROUTES / "eddf_taxi_out_standard.csv")
    trace = _trace(path)
    with pytest.raises(InputError, match="pushback"):
        simulate(Movement(path=path, trace=trace, mode="conventional", phase="in"))


def test_unknown_aircraft_is_rejected(path51, prof51):
    with pytest.raises(UnknownNameError, match="A380"):
        simulate(Movement(path=path51, profile=prof51, aircraft="A380"))


@pytest.mark.slow
def test_batch_survives_a_bad_movement(path51, prof51, ets51):
    good = Movement(path=path51, profile=prof51)
    bad = Movement(path=path51, profile=prof51, aircraft="nope")
    out = simulate_batch([good, bad, good], parallel=False)
    assert isinstance(out[1], EtaxiError)
    for r in (out[0], out[2]):
        assert r.status == "arrived"
        # the batch loop is the same model as the single loop
        assert r.fuel_kg == pytest.approx(ets51.fuel_kg, rel=1e-9)


def test_cli_taxi_writes_json_and_csv(tmp_path, prof51):
    import json

    from etaxi_cosim.cli import main

    src = tmp_path / "p.json"
    prof51.to_json(src)
    out_j, out_c = tmp_path / "o.json", tmp_path / "o.csv"
    assert main(["taxi", str(src), "--json", str(out_j), "--csv", str(out_c)]) == 0
    d = json.loads(out_j.read_text())
    for key in (
        "taxi_time_s",
        "fuel_kg",
        "fuel_by_source_kg",
        "emissions_kg",
        "coil_temp_max_c",
        "overheated",
        "engine_start_s",
        "max_lateral_error_m",
        "max_longitudinal_error_m",
        "energy_balance_error",
    ):
        assert key in d, key
    assert set(d["fuel_by_source_kg"]) == {"apu", "engines"}
    assert set(d["emissions_kg"]) == {"co2", "co", "hc", "nox"}
    assert len(d["coil_temp_max_c"]) == 2
    header = out_c.read_text().splitlines()[0].split(",")
    for col in ("t_s", "s_m", "x_m", "y_m", "vx_mps", "torque_left_nm", "steer_rad", "coil_left_c"):
        assert col in header
    # bad input: one line, exit status 2, no traceback
    assert main(["taxi", str(src), "--aircraft", "A999"]) == 2


@pytest.mark.slow
def test_section_7_3_thermal_findings():
    """Section 7.3 qualitatively: with unexpected holds lambda_A = 1 overheats about halfway,
    lambda_A = 1.3 stays below 150 degC, anticipating the holds (method 3b) keeps the coil far
    lower; method 1 switches the ETS off at the limit."""
    from etaxi_cosim.onboard.reproduce import _cases

    _, cases, _ = _cases()
    r = {k: simulate(cases[k]) for k in ("lambda_1_holds", "method_1", "method_2", "method_3b")}
    hot = next(e["t_s"] for e in r["lambda_1_holds"].events if "limit" in e["event"])
    # "about half of the trajectory": between a third and two thirds of the taxi time
    assert 1 / 3 < hot / r["lambda_1_holds"].taxi_time_s < 2 / 3
    assert max(r["method_2"].coil_temp_max_c) < 150.0
    assert not r["method_2"].overheated
    # "far lower": at least 20 K below the limit
    assert max(r["method_3b"].coil_temp_max_c) < 130.0
    m1 = r["method_1"]
    assert m1.overheated and max(m1.coil_temp_max_c) < 151.0 and m1.status == "arrived"


def test_pushback_leg_without_cusp_is_realigned_by_the_tug():
    """A SUMO stand edge flagged as pushback continues in the same travelled direction: the
    body yaw jumps by pi at its end; the tug turns the standing aircraft onto the forward
    heading (an event), and the taxi continues."""
    from etaxi_cosim.path import Path as TaxiPath

    s = np.arange(0.0, 301.0, 5.0)
    rev = s < 40.0 - 1e-9  # nodes of the pushback leg; the node at 40 m is driven forward
    path = TaxiPath(
        s_m=s,
        x_m=s,
        y_m=np.zeros_like(s),
        heading_rad=np.zeros_like(s),
        curvature_1pm=np.zeros_like(s),
        dcurvature_1pm2=np.zeros_like(s),
        speed_limit_mps=np.full(s.size, 8.0),
        reverse=rev,
        stops=((40.0, 20.0),),
        source="stand edge",
    )
    t = np.arange(0.0, 121.0, 1.0)
    pos = np.interp(t, [0, 40, 60, 120], [0.0, 40.0, 40.0, 300.0])
    vel = np.gradient(pos, t)
    r = simulate(Movement(path=path, trace=(t, pos, vel), mode="conventional"))
    assert r.status == "arrived"
    ev = [e["event"] for e in r.events]
    assert "turned onto the forward heading at the end of pushback" in ev
    f = r.to_frame()
    assert (f[f.s_m < 39.0].vx_mps <= 1e-6).all()  # tail first on the stand edge
    assert f.vx_mps.max() > 3.0  # nose first afterwards
    assert r.max_lateral_error_m < 0.5
    assert r.energy_balance_error < 0.01


def _kinked_pushback_path():
    """A stand pushback whose end meets the taxiway at 30 deg (like a SUMO lane corner at the
    end of a pushback edge), then a 28 m radius left turn and a straight.

    Pushback: tail first from (0, 0) to (0, -60) (body yaw 90 deg). A clean cusp would leave
    nose first along 90 deg; the forward leg leaves along 120 deg instead, so the body yaw
    jumps by 30 deg at the cusp.
    """
    from etaxi_cosim.path import path_from_polyline

    # a vertex's flag is the direction of the segment leaving it; the cusp vertex (0, -60) is
    # the first one driven forward
    xs, ys, vl, rev = [0.0, 0.0, 0.0], [0.0, -30.0, -60.0], [1.5, 1.5, 8.0], [True, True, False]
    h0 = np.radians(120.0)
    x1, y1 = 0.0 + 50.0 * np.cos(h0), -60.0 + 50.0 * np.sin(h0)
    xs.append(x1), ys.append(y1), vl.append(8.0), rev.append(False)
    radius = 28.0  # left turn by 90 deg, centre to the left of the heading
    cx, cy = x1 - radius * np.sin(h0), y1 + radius * np.cos(h0)
    for a in np.linspace(0.0, np.pi / 2, 23)[1:]:
        xs.append(cx + radius * np.sin(h0 + a))
        ys.append(cy - radius * np.cos(h0 + a))
        vl.append(4.5)
        rev.append(False)
    h1 = h0 + np.pi / 2
    xs.append(xs[-1] + 80.0 * np.cos(h1)), ys.append(ys[-1] + 80.0 * np.sin(h1))
    vl.append(8.0), rev.append(False)
    return path_from_polyline(xs, ys, vl, step_m=2.0, reverse=rev, source="kinked pushback")


@pytest.fixture(scope="module")
def kinked_path():
    path = _kinked_pushback_path()
    by = np.degrees(path.body_yaw_rad)
    s_cusp = path.stops[0][0]
    k = path.node_index(s_cusp)
    # the geometry of the regression: a body-yaw kink of about 30 deg at the cusp and a turn of
    # 25-30 m radius
    kink = abs((by[k] - by[k - 1] + 180.0) % 360.0 - 180.0)
    assert abs(kink - 30.0) < 3.0
    assert 1 / 30.0 < np.max(np.abs(path.curvature_1pm)) < 1 / 25.0
    return path


def _lateral_after_cusp(r, s_cusp):
    f = r.to_frame()
    after = f[(f.s_m > s_cusp + 1e-3) & (f.vx_mps > 0.0)]
    turn = after[after.s_m > s_cusp + 45.0]
    return np.abs(after.e_lat_m).max(), np.abs(turn.e_lat_m).max(), after


def test_kinked_pushback_conventional_with_tug(kinked_path):
    """Regression (SUMO day, TS102-D): a tug pushback ending at 30 deg to the taxiway, then a
    tight turn at 3-5 m/s. The tug turns the standing aircraft onto the taxiway heading; the
    engines then follow the path without a lateral limit cycle, and the trace reference does
    not run away while the aircraft is slower than SUMO."""
    path = kinked_path
    s_cusp = path.stops[0][0]
    t_push = s_cusp / 1.0 + 3.0
    total = t_push + 20.0 + (path.length_m - s_cusp) / 4.0 + 25.0
    t_tr, s_tr, v_tr = _trace(path, total_s=total)
    # SUMO measures positions along the lane polyline, which is longer than the smoothed track
    # where the latter cuts corners: here the trace's pushback ends 6 m beyond the path's cusp
    # (TS102-D: 7 m). Positions and speeds stretched by 10 % on the pushback leg, shifted after
    stretch = 1.1
    s_sumo = np.where(s_tr <= s_cusp, stretch * s_tr, s_tr + (stretch - 1.0) * s_cusp)
    v_sumo = np.where(s_tr < s_cusp, stretch * v_tr, v_tr)
    trace = (t_tr, s_sumo, v_sumo)
    r = simulate(Movement(path=path, trace=trace, mode="conventional"), raise_on_failure=False)
    assert r.status == "arrived"
    # the trace's arrival may be missed by some seconds (the aircraft accelerates slower than
    # SUMO), not by minutes
    assert r.taxi_time_s < trace[0][-1] + 30.0
    ev = [e["event"] for e in r.events]
    assert "turned onto the forward heading at the end of pushback" in ev
    e_max, e_turn, after = _lateral_after_cusp(r, s_cusp)
    assert e_max < 2.0  # [m] after the cusp
    assert e_turn < 0.5  # [m] settled in the turn (no bang-bang between the steering limits)
    assert np.abs(np.diff(after.steer_rad)).max() < 0.5  # [rad per 0.5 s log step]
    assert r.energy_balance_error < 0.01


def test_kinked_pushback_ets(kinked_path):
    """The same geometry with the ETS pushing back itself (no tug): the aircraft restarts with
    a 30 deg heading error, slows down and straightens up, then tracks the turn."""
    path = kinked_path
    s_cusp = path.stops[0][0]
    prof = optimise(path)
    r = simulate(Movement(path=path, profile=prof), raise_on_failure=False)
    assert r.status == "arrived"
    e_max, e_turn, after = _lateral_after_cusp(r, s_cusp)
    assert e_max < 2.0  # [m] after the cusp
    assert e_turn < 0.5  # [m] settled in the turn
    # straightening up costs some seconds, not a runaway of the reference
    assert r.taxi_time_s < prof.travel_time_s + sum(d for _, d in path.stops) + 30.0
    assert r.energy_balance_error < 0.01


def test_overheating_during_the_pushback_hands_it_to_a_tug(kinked_path):
    """Method 1 of section 7.3 when the coil reaches its limit while the ETS pushes back:
    engine thrust cannot push back, so a tug finishes the pushback (regression: SUMO day,
    U2121-D, which stood at the end of its pushback until the time limit)."""
    path = kinked_path
    s_cusp = path.stops[0][0]
    r = simulate(Movement(path=path, profile=optimise(path), start_temp_c=149.5))
    assert r.overheated and r.status == "arrived"
    ev = {e["event"]: (e["t_s"], e["value"]) for e in r.events}
    t_hot = ev["ETS coil temperature limit reached"][0]
    t_end, s_end = ev["pushback ended"]
    assert t_hot < t_end and s_end == pytest.approx(s_cusp, abs=2.0)
    f = r.to_frame()
    pushing = f[(f.t_s > t_hot + 1.0) & (f.t_s < t_end - 1.0) & (f.vx_mps < -0.05)]
    assert len(pushing) > 5 and (pushing.tug_force_n < 0.0).any()  # the tug pushes back
    assert (pushing.p_ets_w == 0.0).all()
    forward = f[f.s_m > s_cusp + 5.0]
    assert (forward.tug_force_n == 0.0).all() and (forward.fuel_flow_engines_kgps > 0).all()
    assert r.energy_balance_error < 0.01


def test_trace_reference_within_speed_limit_and_arrival_at_path_end():
    """Trace mode: a trace faster than the path's speed limit and ending beyond the path (the
    SUMO lane polyline is longer than the smoothed track) -- the commanded speed stays within
    the limit, the aircraft catches up no faster than it accelerates, and reaching the end of
    the path is an arrival."""
    from etaxi_cosim.path import path_from_polyline

    path = path_from_polyline([0.0, 600.0], [0.0, 0.0], 8.0, step_m=5.0, source="straight")
    t = np.arange(0.0, 61.0, 1.0)
    pos = np.minimum(12.0 * t, 640.0)  # 12 m/s, 40 m beyond the path's end
    vel = np.gradient(pos, t)
    r = simulate(Movement(path=path, trace=(t, pos, vel), mode="conventional", phase="in"))
    assert r.status == "arrived"
    f = r.to_frame()
    assert f.v_cmd_mps.max() <= 8.0 + 1e-9
    # the drive cuts out 0.5 m/s above the reference; the idle thrust then decays with the
    # engines' 2 s lag: within 1 m/s of the limit (before the fix: 10 m/s chasing the trace)
    assert f.vx_mps.max() < 8.0 + 1.0
    # the reference accelerates no faster than the engines' reference limit (0.5 m/s^2)
    dv = np.diff(f.v_cmd_mps) / np.diff(f.t_s)
    assert dv.max() <= 0.5 + 1e-6
    assert f.s_m.iloc[-1] > path.length_m - 3.0
    # 600 m within the 8 m/s limit take at least 75 s; the trace says 50
    assert 75.0 < r.taxi_time_s < 120.0


# ---- stuck state (static friction of the brakes at standstill)


def _hold_trace(path, hold_s, s_hold, v_mps=6.0):
    """A SUMO-like trace (t, s, v) along ``path``: to ``s_hold``, a stop of ``hold_s``, to the end."""
    trace, stops = stop_and_go_trace([(s_hold, v_mps, hold_s), (path.length_m, v_mps, 0.0)])
    t_stop, t_go = stops[0]
    return trace, t_stop, t_go


@pytest.fixture(scope="module")
def l_path():
    from etaxi_cosim.path import path_from_polyline

    # 700 m east, a 90 degree bend, 500 m north
    return path_from_polyline([0.0, 700.0, 700.0], [0.0, 0.0, 500.0], 8.0, step_m=5.0, source="L")


def _run_with_brake_smoothing(movement, factor):
    """Simulate with the brake-force direction smoothing speed (``v_eps`` of 3.15-3.16 in
    :mod:`.brakes`) scaled by ``factor``: the smoothed law tends to static friction as it
    shrinks (the stiffer viscous hold needs more substeps, which the kernel takes)."""
    from etaxi_cosim.onboard import brakes as br
    from etaxi_cosim.onboard import dynamics as dy
    from etaxi_cosim.onboard import simulate as sim
    from etaxi_cosim.onboard.inputs import prepare
    from etaxi_cosim.onboard.summary import build_result

    pr = prepare(movement)
    pr.P[pl.OFF_DYN + dy.OFF_BRAKE + br.BR_V_EPS_MPS] *= factor
    args, (log, events, x_final, summary) = sim._args_one(pr)
    sim.run_one(*args)
    return build_result(pr, log, events, x_final, summary, 0.0, True)


def test_long_hold_stuck_agrees_with_full_integration(l_path):
    """A 600 s hold mid-route (ETS taxi-out along a trace): the stuck state -- velocities held
    at zero, only the slow states integrated -- gives the fuel, coil temperatures and arrival
    time of the fully integrated model. The reference integrates the body through the hold
    with a 20x stiffer smoothed brake law, the static-friction limit the smoothing stands for
    (with the default smoothing a standing aircraft creeps under any drive force held by the
    brakes, by about 1 cm/s at idle thrust)."""
    trace, t_stop, t_go = _hold_trace(l_path, 600.0, 0.45 * l_path.length_m)
    mv = Movement(path=l_path, trace=trace, mode="ets", phase="out", warmup_s=60.0)
    stuck = simulate(mv)
    full = _run_with_brake_smoothing(dataclasses.replace(mv, stiction=False), 0.05)
    assert stuck.status == full.status == "arrived"
    # the hold is spent in the stuck state (this test must not pass on a kernel without it)
    assert 590.0 <= stuck.stuck_time_s <= 600.0 + 10.0
    assert full.stuck_time_s == 0.0
    # the motors cool through the hold while the APU runs: fuel (APU and engine warm-up),
    # coil temperatures and arrival as with the full integration
    assert stuck.fuel_kg == pytest.approx(full.fuel_kg, rel=1e-3)
    for a, b in zip(stuck.coil_temp_max_c, full.coil_temp_max_c, strict=True):
        assert abs(a - b) < 0.5
    assert abs(stuck.taxi_time_s - full.taxi_time_s) <= mv.dt_s + 1e-9
    # the ledgers stay closed: nothing does work while stuck
    assert stuck.energy_balance_error < max(2.0 * full.energy_balance_error, 1e-6)
    assert stuck.heat_balance_error < 1e-9
    # the aircraft stands exactly still through the hold
    f = stuck.to_frame()
    held = f[(f.t_s > t_stop + 30.0) & (f.t_s < t_go - 1.0)]
    assert len(held) > 1000
    assert (held.vx_mps == 0.0).all() and np.ptp(held.x_m) == 0.0 and np.ptp(held.y_m) == 0.0


def test_idle_thrust_held_by_brakes_and_released(l_path):
    """Conventional taxi with a 600 s hold: idle thrust of both engines (about 11.8 kN) is held
    by the holding brake torque (about 23.7 kN at the wheels), so the aircraft is stuck; once the
    trace moves on and the brakes are released, the idle thrust sets it in motion at once (it
    must not stick), and it arrives with the full integration."""
    trace, t_stop, t_go = _hold_trace(l_path, 600.0, 0.45 * l_path.length_m)
    mv = Movement(path=l_path, trace=trace, mode="conventional", phase="in")
    stuck = simulate(mv)
    full = simulate(dataclasses.replace(mv, stiction=False))
    assert stuck.status == "arrived"
    assert 590.0 <= stuck.stuck_time_s <= 600.0 + 10.0
    assert abs(stuck.taxi_time_s - full.taxi_time_s) <= mv.dt_s + 1e-9
    assert stuck.energy_balance_error < max(2.0 * full.energy_balance_error, 1e-6)
    f = stuck.to_frame()
    held = f[(f.t_s > t_stop + 30.0) & (f.t_s < t_go - 1.0)]
    assert (held.vx_mps == 0.0).all() and (held.thrust_n > 10e3).all()
    assert (held.brake_nm > 0.0).all()
    # moving again within 2 s of the trace's restart
    after = f[(f.t_s > t_go) & (f.t_s < t_go + 2.0)]
    assert after.vx_mps.max() > 0.05


def test_holds_still_is_the_static_friction_of_the_brakes():
    """The stuck condition at standstill: the brakes hold a force up to their torque over the
    wheel radius; released brakes hold nothing (the rolling resistance keeps its regularised
    law, 3.11); a moving aircraft is never stuck."""
    from etaxi_cosim.onboard.brakes import load_brakes
    from etaxi_cosim.onboard.inputs import prepare

    path = path_from_route_table(ROUTES / "thesis_table_5_1.csv")
    t = np.array([0.0, 100.0])
    pr = prepare(
        Movement(path=path, trace=(t, np.array([0.0, 500.0]), np.array([5.0, 5.0])),
                 mode="conventional")
    )  # fmt: skip
    P = pr.P
    rad = P[pl.OFF_DYN + 5]
    hold = load_brakes("A320").hold_torque_nm
    x = np.zeros(pl.N_X)
    u = np.zeros(pl.N_U)
    u[pl.U_BRAKE_L] = u[pl.U_BRAKE_R] = 0.5 * hold
    idle = load_engine("A320").idle_thrust_n
    x[pl.X_THRUST] = x[pl.X_THRUST + 1] = idle
    assert 2.0 * idle < hold / rad  # idle thrust of both engines below the holding force
    assert pl.holds_still(x, u, P)
    # brakes released: idle thrust is not held
    u0 = u.copy()
    u0[pl.U_BRAKE_L] = u0[pl.U_BRAKE_R] = 0.0
    assert not pl.holds_still(x, u0, P)
    # thrust just above / below what the brakes hold
    x2 = x.copy()
    x2[pl.X_THRUST] = x2[pl.X_THRUST + 1] = 0.5 * hold / rad * 1.01
    assert not pl.holds_still(x2, u, P)
    x2[pl.X_THRUST] = x2[pl.X_THRUST + 1] = 0.5 * hold / rad * 0.99
    assert pl.holds_still(x2, u, P)
    # a tug pulling 150 kN is not held; a slowly rolling aircraft is not standing
    u2 = u.copy()
    u2[pl.U_EXT] = -150e3
    assert not pl.holds_still(x, u2, P)
    x3 = x.copy()
    x3[pl.X_BODY + 3] = 0.1
    assert not pl.holds_still(x3, u, P)
    # entering the stuck state: the kinetic energy left goes to the brakes
    x4 = x.copy()
    x4[pl.X_BODY + 3] = 0.01
    x5 = x4.copy()
    pl.stick(x5, u, P)
    assert x5[pl.X_BODY + 3] == 0.0
    assert x5[pl.X_E_BRAKE] == pytest.approx(0.5 * pr.mass_kg * 0.01**2, rel=0.05)


# ---------------------------------------------------------------------------------------
# compiled once per machine: the first dispatch waits for a process compiling
# ---------------------------------------------------------------------------------------
def test_first_dispatch_waits_for_the_process_that_compiles():
    """While another process holds the compile lock, a process's first dispatch waits for it
    (it then loads the cache instead of compiling the loop a second time); a later dispatch
    in a process that has dispatched once does not take the lock."""
    fcntl = pytest.importorskip("fcntl")
    import subprocess
    import sys
    import threading
    import time

    from etaxi_cosim.onboard import _jitcache

    with _jitcache.first_dispatch("test-entry"):
        pass  # dispatched once in this process
    child_code = (
        "import sys, time\n"
        "from etaxi_cosim.onboard._jitcache import first_dispatch\n"
        "print('ready', flush=True)\n"
        "with first_dispatch('test-entry'):\n"
        "    print(time.time(), flush=True)\n"
    )
    with open(_jitcache._HERE / "__pycache__" / "compile.lock", "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # as a process compiling would
        child = subprocess.Popen(
            [sys.executable, "-c", child_code], stdout=subprocess.PIPE, text=True
        )
        try:
            assert child.stdout.readline().strip() == "ready"

            # this process has dispatched once: it does not wait for the lock it holds itself
            def dispatch_again():
                with _jitcache.first_dispatch("test-entry"):
                    pass

            later = threading.Thread(target=dispatch_again)
            later.start()
            later.join(timeout=10)
            assert not later.is_alive()
            time.sleep(1.0)
            released = time.time()
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
        entered = float(child.stdout.readline())
        assert child.wait(timeout=60) == 0
    assert entered >= released
