"""Plain reference integration of the onboard plant with ``scipy.integrate.solve_ivp``.

The controller and the operations logic are discrete (a sampled controller, zero-order hold):
at every control instant ``t_k = k dt`` the same :func:`~.simulate.step_logic` as the fast path
computes the held inputs from the state; between the instants the plant
(:func:`~.plant.plant_rhs`) is integrated by ``solve_ivp`` (DOP853, tight tolerances) instead of
the fixed-step RK4 of :func:`~.simulate.run_one`. The two therefore differ only by the RK4
discretisation error; agreement tests the fast integrator (and its substep selection). The
reference integrates the full body through every standstill (no stuck state): compare it with
a movement of ``stiction=False``, or one that never stands.

This is slow (one ``solve_ivp`` call per control step); use it on short movements.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from ..errors import SimulationError
from . import dynamics as _dy
from . import engine as _en
from . import operations as _op
from . import plant as _pl
from . import simulate as _sim
from .inputs import Movement, prepare


def reference_run(
    movement: Movement, *, t_end_s: float | None = None, rtol: float = 1e-10, atol: float = 1e-9
) -> dict[str, np.ndarray]:
    """Simulate ``movement`` with ``solve_ivp`` between the control instants.

    Parameters
    ----------
    movement : Movement
    t_end_s : float, optional
        Stop at this time [s] (default: arrival or the movement's time limit).
    rtol, atol : float
        Tolerances of ``solve_ivp``.

    Returns
    -------
    dict
        ``t_s`` (control instants), ``x`` (plant state at each instant, shape (n, N_X)),
        ``s_m``, ``e_lat_m``, ``e_long_m`` (controller measurements), ``done`` (arrived).
    """
    pr = prepare(movement)
    dt = float(pr.OPT[_sim.OPT_DT])
    t_max = float(pr.OPT[_sim.OPT_T_MAX]) if t_end_s is None else float(t_end_s)
    x = pr.x0.copy()
    cs = np.zeros(_sim.CS_N)
    os = np.zeros(_op.OS_N)
    events = np.zeros((_op.N_EVENTS_MAX, 3))
    u = np.zeros(_pl.N_U)
    y = np.zeros(_pl.N_Y)
    aux = np.zeros(_dy.N_AUX)
    udyn = np.zeros(_dy.N_INPUTS)
    dxbuf = np.zeros(_pl.N_X)
    kvec = np.zeros(5)
    ps, px, py = pr.path_arrays[0], pr.path_arrays[1], pr.path_arrays[2]
    _sim.init_controller(cs, x, ps, px, py)
    en = pr.P[_pl.OFF_EN : _pl.OFF_EN + _en.EN_N]
    has_rev = bool(np.any(pr.path_arrays[5] > 0.5))
    _op.init_state(os, pr.OPS, en, has_rev)
    _pl.plant_rhs(x, u, pr.P, dxbuf, aux, y, udyn)

    y_stage = np.zeros(_pl.N_Y)
    aux_stage = np.zeros(_dy.N_AUX)

    def f(_t, xx, uu):
        d = np.empty(_pl.N_X)
        _pl.plant_rhs(np.ascontiguousarray(xx), uu, pr.P, d, aux_stage, y_stage, udyn)
        return d

    ts, xs, ss, elat, elong = [], [], [], [], []
    done = False
    n_steps = int(np.ceil(t_max / dt))
    for step in range(n_steps + 1):
        t = step * dt
        _sim.step_logic(
            t, x, cs, os, events, u, y, pr.P, pr.CP, pr.OPS, *pr.path_arrays, *pr.prof_arrays,
            *pr.trace_arrays, *pr.stop_arrays, *pr.mt_arrays, pr.cusps, pr.cusp_flag, pr.grid,
            pr.gains, kvec,
        )  # fmt: skip
        ts.append(t)
        xs.append(x.copy())
        ss.append(cs[_sim.CS_S])
        elat.append(cs[_sim.CS_E_LAT])
        elong.append(cs[_sim.CS_E_LONG])
        if cs[_sim.CS_DONE] > 0.5:
            done = True
            break
        if step == n_steps:
            break
        uu = u.copy()
        # outputs at the step start (as the first RK4 stage of the fast path): the torque
        # limits the next control step reads
        _pl.plant_rhs(x, uu, pr.P, dxbuf, aux, y, udyn)
        sol = solve_ivp(f, (t, t + dt), x, method="DOP853", rtol=rtol, atol=atol, args=(uu,))
        if not sol.success:
            raise SimulationError(f"reference integration failed at t = {t:.2f} s: {sol.message}")
        x = np.ascontiguousarray(sol.y[:, -1])
        _sim.post_step(x, cs, pr.P, dt)
    return {
        "t_s": np.asarray(ts),
        "x": np.asarray(xs),
        "s_m": np.asarray(ss),
        "e_lat_m": np.asarray(elat),
        "e_long_m": np.asarray(elong),
        "done": np.asarray(done),
    }
