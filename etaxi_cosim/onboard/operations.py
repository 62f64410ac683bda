"""Ground operations: which power source drives, when the engines start and stop, APU on/off.

Scenarios (``OP_*``), thesis sections 2.1.3, 2.1.4, 7.2 and 7.3:

* **ETS taxi-out** (``OP_ETS_OUT``): APU on throughout; the ETS drives, pushback included (no
  tug). The engines are started so that they have warmed up for ``warmup_s`` (default 3 min)
  before the end of taxi-out: a start is commanded when the estimated time to go falls to
  ``warmup_s`` plus the start durations (engines start one after the other, each drawing
  105 kW of APU bleed for 30 s, section 4.7). Once all engines run, they drive (conventional
  taxi) and the ETS is switched off -- the thesis' "engine warm-up begins 180 s before the end
  of the trajectory" (section 7.3) -- but not before the pushback has ended (engine thrust
  cannot push the aircraft back).
* **ETS taxi-in** (``OP_ETS_IN``): the engines run from touchdown; the first ``cooldown_s``
  (3 min) are taxied on the engines (cool-down), then they are shut down and the ETS drives.
  The APU runs throughout (it powers the ETS).
* **Conventional taxi-out** (``OP_CONV_OUT``): a tug pushes back on reverse legs; the engines
  are started during the pushback; the APU runs until the pushback has ended and the engines
  are running; then engines at idle thrust drive and the brakes hold the speed.
* **Conventional taxi-in** (``OP_CONV_IN``): engines drive throughout, APU off.

Overheating (method 1 of section 7.3): when a motor coil reaches its limit while the ETS
drives, the ETS is switched off (it cools down), the engines are started and the taxi continues
conventionally; the event is logged. Until the engines run nothing drives: the aircraft rolls
on and the brakes follow the controller. If it overheats during the pushback, which engine
thrust cannot do, a tug finishes the pushback (assumed: the stand's pushback tug stands by and
takes over at once, as a ground crew would) and disconnects at its end.

Everything is a ``numba.njit`` kernel over a flat state array (``OS_*``) so that the compiled
simulation loop calls it once per step.
"""

from __future__ import annotations

import numpy as np

from . import apu as _ap
from . import engine as _en
from ._jitcache import kernel

OP_ETS_OUT, OP_ETS_IN, OP_CONV_OUT, OP_CONV_IN = 0, 1, 2, 3
OPERATION_NAMES = {
    ("ets", "out"): OP_ETS_OUT,
    ("ets", "in"): OP_ETS_IN,
    ("conventional", "out"): OP_CONV_OUT,
    ("conventional", "in"): OP_CONV_IN,
}

#: propulsion sources
PROP_NONE, PROP_ETS, PROP_ENGINES, PROP_TUG = 0, 1, 2, 3

# ---- operations state (flat array)
OS_PROP = 0  #: current propulsion source (PROP_*)
OS_APU_ON = 1  #: APU running (1/0)
OS_ENG_MODE = 2  #: .. 2 + 4: engine modes (engine.ENGINE_*)
OS_ENG_TIME = 6  #: .. 6 + 4: time in mode [s]
OS_START_REQ = 10  #: engine start requested (1/0); engines start one after the other
OS_T_START_CMD = 11  #: time of the first engine start command [s] (-1: none)
OS_T_RUNNING = 12  #: time all engines run [s] (-1)
OS_OVERHEATED = 13  #: overheating occurred (1/0)
OS_T_OVERHEAT = 14  #: time of overheating [s] (-1)
OS_PUSHBACK_DONE = 15  #: pushback finished (1/0)
OS_STOP_REQ = 16  #: engine shut-down requested (taxi-in cool-down over)
OS_N_EVENTS = 17  #: number of events logged
OS_T_ETS_OFF = 18  #: time the ETS was switched off [s] (-1)
OS_N = 19

# ---- event codes (events array rows: t_s, code, value)
EV_ENGINE_START = 1  #: value = engine index
EV_ENGINES_RUNNING = 2
EV_OVERHEAT = 3  #: value = coil temperature [deg C]
EV_ETS_OFF = 4
EV_ETS_ON = 5
EV_ENGINE_SHUTDOWN = 6
EV_PUSHBACK_END = 7  #: value = path position [m]
EV_APU_OFF = 8
EV_ARRIVED = 9  #: value = path position [m]
EV_STOP_HOLD = 10  #: value = path position [m] (a stop or minimum-time hold began)
EV_TIMEOUT = 11
EV_REALIGN = 12  #: value = path position [m] (tug pivot at the end of a SUMO pushback leg)
EVENT_NAMES = {
    EV_ENGINE_START: "engine start",
    EV_ENGINES_RUNNING: "engines running",
    EV_OVERHEAT: "ETS coil temperature limit reached",
    EV_ETS_OFF: "ETS off",
    EV_ETS_ON: "ETS on",
    EV_ENGINE_SHUTDOWN: "engines shut down",
    EV_PUSHBACK_END: "pushback ended",
    EV_APU_OFF: "APU off",
    EV_ARRIVED: "arrived",
    EV_STOP_HOLD: "hold",
    EV_TIMEOUT: "time limit reached",
    EV_REALIGN: "turned onto the forward heading at the end of pushback",
}
N_EVENTS_MAX = 64

# ---- settings (flat array)
OPS_MODE = 0  #: OP_*
OPS_WARMUP_S = 1  #: engine warm-up before the end of taxi-out [s]
OPS_COOLDOWN_S = 2  #: engine cool-down after landing [s]
OPS_OVERHEAT_METHOD = 3  #: 1: method 1 of 7.3 (engines take over); 0: only log
OPS_COIL_LIMIT_C = 4  #: coil limit [deg C]
OPS_N = 5


@kernel
def log_event(os, events, t, code, value):
    """Append an event ``(t, code, value)``; silently keeps the first ``N_EVENTS_MAX``."""
    k = int(os[OS_N_EVENTS])
    if k < events.shape[0]:
        events[k, 0] = t
        events[k, 1] = code
        events[k, 2] = value
        os[OS_N_EVENTS] = k + 1


@kernel
def init_state(os, settings, en, has_reverse):
    """Initial operations state for the scenario ``settings[OPS_MODE]``."""
    os[:] = 0.0
    os[OS_T_START_CMD] = -1.0
    os[OS_T_RUNNING] = -1.0
    os[OS_T_OVERHEAT] = -1.0
    os[OS_T_ETS_OFF] = -1.0
    mode = int(settings[OPS_MODE])
    n_eng = int(en[_en.EN_COUNT])
    for k in range(4):
        os[OS_ENG_MODE + k] = _en.ENGINE_OFF
    if mode == OP_ETS_OUT:
        os[OS_PROP] = PROP_ETS
        os[OS_APU_ON] = 1.0
    elif mode == OP_ETS_IN:
        os[OS_PROP] = PROP_ENGINES
        os[OS_APU_ON] = 1.0
        for k in range(n_eng):
            os[OS_ENG_MODE + k] = _en.ENGINE_RUNNING
        os[OS_T_RUNNING] = 0.0
    elif mode == OP_CONV_OUT:
        os[OS_PROP] = PROP_TUG if has_reverse else PROP_NONE
        os[OS_APU_ON] = 1.0
        os[OS_START_REQ] = 1.0
        os[OS_T_START_CMD] = 0.0
        os[OS_PUSHBACK_DONE] = 0.0 if has_reverse else 1.0
    else:
        os[OS_PROP] = PROP_ENGINES
        os[OS_APU_ON] = 0.0
        for k in range(n_eng):
            os[OS_ENG_MODE + k] = _en.ENGINE_RUNNING
        os[OS_T_RUNNING] = 0.0
        os[OS_PUSHBACK_DONE] = 1.0


@kernel
def engines_running(os, en):
    """True when every engine of the aircraft runs."""
    for k in range(int(en[_en.EN_COUNT])):
        if int(os[OS_ENG_MODE + k]) != _en.ENGINE_RUNNING:
            return False
    return True


@kernel
def bleed_starts(os, en, ap):
    """Number of engines currently drawing APU bleed for their start (section 4.7)."""
    n = 0
    for k in range(int(en[_en.EN_COUNT])):
        if (
            int(os[OS_ENG_MODE + k]) == _en.ENGINE_STARTING
            and os[OS_ENG_TIME + k] < ap[_ap.AP_START_S]
        ):
            n += 1
    return n


@kernel
def update(os, events, t, dt, settings, en, ap, time_to_go_s, coil_max_c, on_reverse_leg, s_m):
    """Advance the operations state by one step of ``dt`` at time ``t``.

    Parameters
    ----------
    os : ndarray (OS_N,)
        Operations state, updated in place.
    events : ndarray (N_EVENTS_MAX, 3)
        Event log.
    settings : ndarray (OPS_N,)
        Scenario settings (``OPS_*``).
    en, ap : ndarray
        Engine (``EN_*``) and APU (``AP_*``) parameter arrays.
    time_to_go_s : float
        Estimated time to the end of the route [s] (from the reference generator).
    coil_max_c : float
        Hotter of the two coil temperatures [deg C].
    on_reverse_leg : bool
        True while the aircraft is on (or stopped at the end of) a pushback leg.
    s_m : float
        Path position [m] (for event values).
    """
    mode = int(settings[OPS_MODE])
    n_eng = int(en[_en.EN_COUNT])
    # --- decisions
    if mode == OP_ETS_OUT and os[OS_START_REQ] < 0.5 and os[OS_T_RUNNING] < 0.0:
        need = settings[OPS_WARMUP_S] + n_eng * en[_en.EN_START_S]
        if time_to_go_s <= need:
            os[OS_START_REQ] = 1.0
            os[OS_T_START_CMD] = t
    if (
        int(os[OS_PROP]) == PROP_ETS
        and coil_max_c >= settings[OPS_COIL_LIMIT_C]
        and os[OS_OVERHEATED] < 0.5
    ):
        os[OS_OVERHEATED] = 1.0
        os[OS_T_OVERHEAT] = t
        log_event(os, events, t, EV_OVERHEAT, coil_max_c)
        if settings[OPS_OVERHEAT_METHOD] > 0.5:
            os[OS_PROP] = PROP_TUG if on_reverse_leg else PROP_NONE
            os[OS_T_ETS_OFF] = t
            log_event(os, events, t, EV_ETS_OFF, s_m)
            os[OS_STOP_REQ] = 0.0
            if not engines_running(os, en) and os[OS_START_REQ] < 0.5:
                os[OS_START_REQ] = 1.0
                os[OS_T_RUNNING] = -1.0
                if os[OS_T_START_CMD] < 0.0:
                    os[OS_T_START_CMD] = t
    if (
        mode == OP_ETS_IN
        and os[OS_STOP_REQ] < 0.5
        and os[OS_OVERHEATED] < 0.5
        and os[OS_PROP] == PROP_ENGINES
        and t >= settings[OPS_COOLDOWN_S]
    ):
        os[OS_STOP_REQ] = 1.0
        log_event(os, events, t, EV_ENGINE_SHUTDOWN, s_m)
        os[OS_PROP] = PROP_ETS
        log_event(os, events, t, EV_ETS_ON, s_m)
    if mode == OP_CONV_OUT and os[OS_PUSHBACK_DONE] < 0.5 and not on_reverse_leg:
        os[OS_PUSHBACK_DONE] = 1.0
        log_event(os, events, t, EV_PUSHBACK_END, s_m)
        os[OS_PROP] = PROP_NONE
    if mode == OP_ETS_OUT and int(os[OS_PROP]) == PROP_TUG and not on_reverse_leg:
        # the tug that finished an overheated ETS pushback disconnects
        log_event(os, events, t, EV_PUSHBACK_END, s_m)
        os[OS_PROP] = PROP_NONE
    # --- engines: one start at a time
    started_now = False
    for k in range(n_eng):
        m = int(os[OS_ENG_MODE + k])
        start_cmd = False
        if os[OS_START_REQ] > 0.5 and m == _en.ENGINE_OFF and not started_now:
            busy = False
            for j in range(k):
                if int(os[OS_ENG_MODE + j]) == _en.ENGINE_STARTING:
                    busy = True
            if not busy and (k == 0 or int(os[OS_ENG_MODE + k - 1]) == _en.ENGINE_RUNNING):
                start_cmd = True
                started_now = True
                log_event(os, events, t, EV_ENGINE_START, k)
        stop_cmd = os[OS_STOP_REQ] > 0.5
        m2, tm = _en.mode_update(m, os[OS_ENG_TIME + k], dt, start_cmd, stop_cmd, en)
        os[OS_ENG_MODE + k] = m2
        os[OS_ENG_TIME + k] = tm
    if os[OS_START_REQ] > 0.5 and os[OS_T_RUNNING] < 0.0 and engines_running(os, en):
        os[OS_T_RUNNING] = t
        log_event(os, events, t, EV_ENGINES_RUNNING, s_m)
    # --- propulsion switch to the engines once they run
    running = engines_running(os, en)
    prop = int(os[OS_PROP])
    if running and os[OS_STOP_REQ] < 0.5:
        # engines cannot push back: on a pushback leg the ETS keeps driving (a short taxi-out
        # whose warm-up began before the end of the pushback), the engines take over on the
        # forward leg
        if prop == PROP_ETS and mode == OP_ETS_OUT and not on_reverse_leg:
            os[OS_PROP] = PROP_ENGINES
            os[OS_T_ETS_OFF] = t
            log_event(os, events, t, EV_ETS_OFF, s_m)
        elif prop == PROP_NONE and os[OS_PUSHBACK_DONE] > 0.5:
            os[OS_PROP] = PROP_ENGINES
        elif prop == PROP_NONE and mode != OP_CONV_OUT:
            os[OS_PROP] = PROP_ENGINES
    # --- APU (conventional taxi-out: off after pushback and engine start)
    if mode == OP_CONV_OUT and os[OS_APU_ON] > 0.5 and os[OS_PUSHBACK_DONE] > 0.5 and running:
        os[OS_APU_ON] = 0.0
        log_event(os, events, t, EV_APU_OFF, s_m)


def make_settings(
    mode: int, warmup_s: float, cooldown_s: float, overheat_method: int, coil_limit_c: float
) -> np.ndarray:
    """The ``OPS_*`` settings array."""
    a = np.zeros(OPS_N)
    a[OPS_MODE] = mode
    a[OPS_WARMUP_S] = warmup_s
    a[OPS_COOLDOWN_S] = cooldown_s
    a[OPS_OVERHEAT_METHOD] = overheat_method
    a[OPS_COIL_LIMIT_C] = coil_limit_c
    return a
