"""From the compiled loop's raw arrays to an :class:`~.result.OnboardResult`.

Fuel, emissions and the energy terms are the accumulator states of the plant
(:mod:`.plant`), integrated with the motion. The energy balance (issue 3) is::

    E_drawn + W_thrust + W_tug = dKE + E_roll+drag + E_slope + E_tyre + E_brake
                                 + E_copper + E_converter + E_regen_dissipated

where ``E_drawn`` is the electrical energy the ETS takes from the APU-generator (4.31, the
regenerated power burnt in the resistor counted on the right) and ``dKE`` includes the rotors;
``energy_balance_error`` is the residual relative to the left side. The heat balance of the
motors: copper losses = heat stored in coil and stator + heat given to the ambient.
"""

from __future__ import annotations

import numpy as np

from ..errors import SimulationError
from . import apu as _ap
from . import dynamics as _dy
from . import operations as _op
from . import plant as _pl
from . import simulate as _sim
from . import thermal as _th
from .result import OnboardResult

_OP_NAMES = {0: "ets", 1: "ets", 2: "conventional", 3: "conventional"}


def _events(ev: np.ndarray, n: int) -> tuple[dict, ...]:
    out = []
    for t, code, value in ev[:n]:
        out.append(
            {"t_s": float(t), "event": _op.EVENT_NAMES.get(int(code), str(int(code))),
             "value": float(value)}
        )  # fmt: skip
    return tuple(out)


def energy_terms(x0: np.ndarray, xf: np.ndarray, body: np.ndarray) -> dict:
    """Terms of the energy balance [J] between the initial and the final plant state."""
    dke = float(_dy.kinetic_energy(xf[0:6], body) - _dy.kinetic_energy(x0[0:6], body))
    e = {
        "drawn_electric": xf[_pl.X_E_SUPPLY],
        "thrust_work": xf[_pl.X_E_THRUST],
        "tug_work": xf[_pl.X_E_EXT],
        "kinetic_change": dke,
        "rolling_and_drag": xf[_pl.X_E_RESIST],
        "slope": xf[_pl.X_E_GRADE],
        "tyre_slip": xf[_pl.X_E_TYRE],
        "brakes": xf[_pl.X_E_BRAKE],
        "copper": xf[_pl.X_E_CU],
        "converter": xf[_pl.X_E_CONV],
        "regen_dissipated": xf[_pl.X_E_DISS],
        "motor_mechanical": xf[_pl.X_E_MECH],
    }
    return {k: float(v) for k, v in e.items()}


def energy_balance_error(e: dict) -> float:
    """Relative residual of the energy balance (module docstring)."""
    inp = e["drawn_electric"] + e["thrust_work"] + e["tug_work"]
    out = (
        e["kinetic_change"]
        + e["rolling_and_drag"]
        + e["slope"]
        + e["tyre_slip"]
        + e["brakes"]
        + e["copper"]
        + e["converter"]
        + e["regen_dissipated"]
    )
    scale = max(abs(inp), abs(out), 1.0)
    return abs(inp - out) / scale


def heat_balance_error(x0: np.ndarray, xf: np.ndarray, th: np.ndarray) -> float:
    """``|stored + out - copper| / copper`` of both motors' thermal networks (0 without losses)."""
    cc, cs = th[_th.TH_C_COIL], th[_th.TH_C_STATOR]
    stored = cc * (xf[_pl.X_COIL_L] - x0[_pl.X_COIL_L] + xf[_pl.X_COIL_R] - x0[_pl.X_COIL_R])
    stored += cs * (
        xf[_pl.X_STATOR_L] - x0[_pl.X_STATOR_L] + xf[_pl.X_STATOR_R] - x0[_pl.X_STATOR_R]
    )
    cu = xf[_pl.X_E_CU]
    if cu <= 0.0:
        return 0.0
    return float(abs(stored + xf[_pl.X_E_HEAT_OUT] - cu) / cu)


def build_result(pr, log, events, x_final, summary, wall_s, raise_on_failure) -> OnboardResult:
    """Assemble the :class:`OnboardResult` of a prepared movement after :func:`run_one`."""
    m = pr.movement
    status = int(summary[_sim.SM_STATUS])
    n_ev = int(np.count_nonzero(events[:, 1]))
    ev = _events(events, n_ev)
    status_name = {
        _sim.STATUS_OK: "arrived",
        _sim.STATUS_TIMEOUT: "timeout",
        _sim.STATUS_DIVERGED: "diverged",
    }[status]
    if status != _sim.STATUS_OK and raise_on_failure:
        where = f"flight {m.flight}: " if m.flight else ""
        raise SimulationError(
            f"{where}the aircraft did not arrive ({status_name} at t = "
            f"{summary[_sim.SM_T_END]:.0f} s, s = {log[int(summary[_sim.SM_N_LOG]) - 1, 1]:.0f} m of "
            f"{m.path.length_m:.0f} m)"
        )
    n_log = int(summary[_sim.SM_N_LOG])
    series = {name: log[:n_log, j].copy() for j, name in enumerate(_sim.LOG_CHANNELS)}
    ap = pr.P[_pl.OFF_AP : _pl.OFF_AP + _ap.AP_N]
    th = pr.P[_pl.OFF_TH : _pl.OFF_TH + _th.TH_N]
    xf = x_final
    fuel_apu = float(xf[_pl.X_FUEL_APU])
    fuel_eng = float(xf[_pl.X_FUEL_ENG])
    em_apu = {
        "co2": fuel_apu * ap[_ap.AP_EI_CO2],
        "co": fuel_apu * ap[_ap.AP_EI_CO],
        "hc": fuel_apu * ap[_ap.AP_EI_HC],
        "nox": fuel_apu * ap[_ap.AP_EI_NOX],
    }
    em_eng = {
        "co2": float(xf[_pl.X_ENG_CO2]),
        "co": float(xf[_pl.X_ENG_CO]),
        "hc": float(xf[_pl.X_ENG_HC]),
        "nox": float(xf[_pl.X_ENG_NOX]),
    }
    emissions = {k: float(em_apu[k] + em_eng[k]) for k in em_apu}
    e = energy_terms(pr.x0, xf, pr.body_params)
    t_end = float(summary[_sim.SM_T_END])
    starts = [d["t_s"] for d in ev if d["event"] == _op.EVENT_NAMES[_op.EV_ENGINE_START]]
    running = [d["t_s"] for d in ev if d["event"] == _op.EVENT_NAMES[_op.EV_ENGINES_RUNNING]]
    eng_running_s = running[0] if running else None
    if m.phase == "in" or m.mode == "conventional" and m.phase == "in":
        eng_running_s = 0.0 if eng_running_s is None else eng_running_s
    warm = None
    if eng_running_s is not None and m.phase == "out":
        warm = t_end - eng_running_s
    overheated = any(d["event"] == _op.EVENT_NAMES[_op.EV_OVERHEAT] for d in ev)
    return OnboardResult(
        taxi_time_s=t_end,
        fuel_kg=fuel_apu + fuel_eng,
        fuel_by_source_kg={"apu": fuel_apu, "engines": fuel_eng},
        emissions_kg=emissions,
        emissions_by_source_kg={"apu": em_apu, "engines": em_eng},
        coil_temp_max_c=(float(summary[_sim.SM_COIL_MAX_L]), float(summary[_sim.SM_COIL_MAX_R])),
        overheated=bool(overheated),
        engine_start_s=starts[0] if starts else None,
        engines_running_s=eng_running_s,
        warmup_achieved_s=warm,
        max_lateral_error_m=float(summary[_sim.SM_MAX_ELAT]),
        max_longitudinal_error_m=float(summary[_sim.SM_MAX_ELONG]),
        energy_balance_error=energy_balance_error(e),
        energy_j=e,
        heat_balance_error=heat_balance_error(pr.x0, xf, th),
        events=ev,
        mode=m.mode,
        phase=m.phase,
        aircraft=m.aircraft,
        ets=pr.ets_name,
        lambda_a=float(pr.lambda_a),
        mass_kg=float(pr.mass_kg),
        status=status_name,
        dt_s=float(m.dt_s),
        wall_time_s=float(wall_s),
        stuck_time_s=float(summary[_sim.SM_T_STUCK]),
        series=series,
    )
