"""The airport-day co-simulation (thesis chapter 7): traffic, profiles, onboard, feedback, fleet.

One :class:`DayConfig` names the airport, the schedule, which aircraft carry which ETS and the
options; :func:`run_day` composes the layers, each of which can also be run alone:

1. **traffic** -- the day in SUMO (:func:`etaxi_cosim.traffic.simulation.simulate_day`) gives
   every movement its path, SUMO trace and holding-point release times;
2. **profile** -- every ETS movement gets its optimal profile along its own path
   (:func:`etaxi_cosim.profile.solve.optimise`) with the holding-point release times as minimum
   passing times (thesis 5.5, method 3b of 7.3), pushback legs mirrored; it is solved on every
   second node of the 5 m path (``profile_step_m``), every fourth on straights
   (``profile_straight_step_m``), and carried onto the 5 m path;
3. **onboard** -- every ETS movement is simulated on its profile
   (:func:`etaxi_cosim.onboard.simulate.simulate`), engines warmed up before take-off and cooled
   down after landing, overheating handled by method 1;
4. **feedback** -- the ETS movements' simulated motion s(t) goes back into SUMO and the day is
   re-run, until the release times move by less than ``feedback_tol_s`` or ``feedback_rounds``
   rounds are done; the rounds and the residual are reported. A movement whose minimum times
   all moved by less than ``feedback_tol_s`` keeps its result of the round before;
5. **twins** -- every movement is simulated conventionally on its final SUMO trace (engines at
   idle, tug pushback); an ETS movement's twin uses the same path and schedule slot, so every
   balance is a like-for-like difference;
6. **fleet** -- the flight-phase penalty of the ETS mass (eqs. 7.1-7.2, OpenAP fit), the cost
   items of 7.4 (both payload cases), the inventory, per-aircraft and per-day totals, the report.

Everything is written into the output folder the user names (see :mod:`etaxi_cosim.runstore`):
per-movement results as they finish, keyed by their inputs, so that an interrupted run restarted
with the same arguments recomputes nothing already done. A movement that fails at any stage is
recorded (flight, stage, reason) and the day goes on.

The per-movement tasks of a round start while its SUMO run still goes on, as the traces of
finished movements appear (the traffic runs in its own process, the tasks in the workers); the
twins start with the last round allowed.
"""

from __future__ import annotations

import dataclasses
import json
import math
import multiprocessing
import os
import random
import time
from collections.abc import Iterable, Mapping, Sequence
from concurrent import futures as cf
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import EtaxiError, InputError, SolverError
from .executor import run_tasks
from .provenance import folder_digest, model_digest
from .runstore import RunStore, atomic_write_text, input_key

#: stages in the order they run; ``stage_wall_time_s`` of the summary uses these names
STAGES = ("schedule", "traffic", "profile_onboard", "twins", "fleet", "report")
#: what the ETS aircraft fly in the feedback rounds' traffic (:attr:`DayConfig.feedback_motion`)
FEEDBACK_MOTIONS = ("own", "planned")

#: step of the discretised path handed to the optimiser [m]
PATH_STEP_M = 5.0
#: smallest turn radius of the centre of gravity accepted on a movement path [m] (assumed: the
#: order of a taxiway fillet for narrow-bodies; at lower radii the chapter 6 lateral loop runs
#: into lock-to-lock steering at taxi speeds, measured on the EDDF junctions)
MIN_PATH_RADIUS_M = 25.0
#: smoothing lengths tried in turn for SUMO path polylines [m] (see :func:`movement_path`)
SMOOTHING_LADDER_M = (15.0, 25.0, 40.0, 60.0)
#: sampling of the time series kept per movement for feedback and plots [s]
KEEP_DT_S = 2.0


@dataclass(frozen=True)
class DayConfig:
    """Everything that defines an airport-day run (recorded in ``inputs.json``).

    Attributes
    ----------
    airport : str
        ICAO code of a network in ``sumo_nets/`` (or a path to its folder).
    schedule : Path
        Schedule CSV (:mod:`etaxi_cosim.traffic.schedule`).
    out_dir : Path
        Output folder; nothing is written outside it.
    fleet : str, optional
        Airline fleet of ``fleets/airlines/`` saying which type/tail carries which ETS; used for
        rows whose ``ets`` column is empty.
    ets_share : float, optional
        Instead of the per-row ``ets`` column: this fraction of the movements (chosen with the
        seed) carries ``ets_variant``; the other movements are conventional.
    ets_variant : str
        ETS variant given by ``ets_share``.
    limit : int, optional
        Only the first ``limit`` movements of the schedule (by time), for quick looks.
    seed : int
        Seed of SUMO and of the ETS-share draw.
    workers : int
        Worker processes for the per-movement stages.
    scheduler : str, optional
        Dask scheduler address (``tcp://host:port``) or ``"local"``.
    feedback_rounds : int
        Maximum number of traffic re-runs with the ETS motion imposed (0: no feedback).
    feedback_tol_s : float
        Convergence: largest change of a holding-point release time between rounds [s].
    traffic_rules : mapping, optional
        Taxiway rules of the traffic rounds: fields of
        :class:`~etaxi_cosim.traffic.simulation.SimulationOptions` (``claim_after_s``,
        ``follow``, ``reservation``, ``departure_limit``, ``departure_sequencing``); the rest
        keep the traffic layer's defaults.
    feedback_keep_plan : bool
        The feedback rounds re-time the day around the ETS motion instead of re-deciding it
        from scratch: every departure keeps the off-block time it got in round 0 (SUMO's own
        day) as its earliest in every feedback round (its planned start, as A-CDM issues a
        target start-up approval time from a departure sequence; it may still be held longer;
        it keeps its place in the sequence from its scheduled time, so a round given its own
        starts is the same, but does not request its start before it did in round 0), and an
        ETS aircraft follows its simulated motion at the planned times of day (if held
        longer, it catches up within its speed limits, as an aircraft given a target time at
        the runway would).
        False:
        every round starts each departure at its scheduled time, and an ETS aircraft's motion
        counts from its actual start.
    final_waits : bool
        The final round's ETS profiles also wait where the traffic kept the aircraft waiting
        (queues, reserved stretches, junctions:
        :meth:`~etaxi_cosim.traffic.trace.MovementTrace.traffic_waits`), not only at the
        holding points (thesis 5.5), so that an ETS movement and its twin, which taxis on
        the SUMO trace, take the same time; a profile these minimum times make infeasible
        falls back to the holds alone. The feedback rounds before plan with the holds only,
        or with no minimum times (:attr:`feedback_motion`): with the waits in every round the
        bank's release-time changes did not settle.
    feedback_motion : {"own", "planned"}
        What an ETS aircraft flies in the feedback rounds' traffic. ``"own"`` (default): its
        own driving, the optimal profile along its path without minimum passing times (the
        ETS's speeds and accelerations; SUMO holds it at the holding points and behind the
        traffic as it holds any aircraft), so the rounds iterate on how ETS aircraft move and
        a round's release times are not carried into the next round's motion.
        ``"planned"``: the profile planned to pass each hold at the round before's release
        time, never earlier (thesis 7.3 method 3b), so a release that moved later is carried
        into the next round. On the 57-movement bank the largest release-time change was
        428, 269, 0 s with ``"own"`` (converged in three rounds) and 404, 474, 366, 34, 21,
        3 s over six rounds with ``"planned"``. On the full EDDF day (two feedback rounds) it
        was 16,363 and 13,361 s (p95 3,958 and 3,862 s) with ``"own"`` against 24,225 and
        22,131 s (p95 7,621 and 5,935 s), the mean gate hold 1,831 and 1,579 s against 2,738
        and 2,883 s (round 0: 1,135 s), all 1,400 movements completing in every round either
        way. Either way the final round's profiles plan with the holds (and the waits,
        :attr:`final_waits`).
    cost, heat_limit, min_time_method, backend, formulation :
        Options of the profile optimiser (:func:`etaxi_cosim.profile.solve.optimise`).
    min_time_tol_s : float
        How late a profile may pass a binding minimum time (a hold's release, the end of a
        traffic wait) when its minimum-time sequence stops [s]; never early. The default
        0.5 s is half the SUMO step (1 s), to which those times are known. On 60 waiting
        movements of the full EDDF day's final round, against the optimiser's own 0.1 s:
        half the solver time and no fallback to the cvxpy model, the profiles' fuel
        +0.03 % in sum.
    profile_step_m : float
        Node spacing the profile is solved on [m], a multiple of :data:`PATH_STEP_M` (the
        onboard simulation follows the finer path; the profile is carried onto it with ``b``
        linear in s, :func:`etaxi_cosim.profile.result.resampled`). The default 10 m: on 40 SUMO
        movements of the EDDF day each profile's fuel stayed within 0.75 % of the 5 m solve
        (+0.1 % in sum), the onboard fuel within 0.11 % in sum, at a third of the solver time
        (``tests/test_profile_grid.py`` checks 1 % per movement, 0.5 % in sum).
    profile_straight_step_m : float
        Node spacing on straights [m], a multiple of ``profile_step_m``: curves, their
        transitions and the 100 m around starts, stops and minimum-time nodes keep
        ``profile_step_m`` (:meth:`etaxi_cosim.path.Path.thinned`), as the thesis discretises
        straights at 20 m and corners finer (Table 5.1). The default 20 m: on 43 SUMO movements
        of the EDDF day each profile's fuel stayed within 0.60 % of the 5 m solve (+0.12 % in
        sum; the uniform 10 m grid: 0.59 %, +0.11 %) at two thirds of its solver time.
    warmup_s, cooldown_s : float
        Engine warm-up before take-off and cool-down after landing on ETS aircraft [s]
        (thesis 7.2.4 and Table 7.7: 3 min).
    prices : str, optional
        Economics file (default ``fleets/economics.toml``).
    report : bool
        Write ``index.html``.
    """

    airport: str
    schedule: Path
    out_dir: Path
    fleet: str | None = None
    ets_share: float | None = None
    ets_variant: str = "ETS-1.0"
    limit: int | None = None
    seed: int = 0
    workers: int = 1
    scheduler: str | None = None
    feedback_rounds: int = 2
    feedback_tol_s: float = 2.0
    feedback_keep_plan: bool = True
    traffic_rules: Mapping[str, object] = dataclasses.field(default_factory=dict)
    final_waits: bool = True
    feedback_motion: str = "own"
    cost: str = "fuel"
    heat_limit: float | None = None
    min_time_method: str = "exact"
    min_time_tol_s: float = 0.5
    backend: str = "fast"
    formulation: str = "sideslip"
    profile_step_m: float = 10.0
    profile_straight_step_m: float = 20.0
    warmup_s: float = 180.0
    cooldown_s: float = 180.0
    prices: str | None = None
    report: bool = True

    def __post_init__(self) -> None:
        if self.ets_share is not None and not (0.0 <= self.ets_share <= 1.0):
            raise InputError(f"must be in [0, 1], got {self.ets_share}", field="ets_share")
        if self.feedback_rounds < 0:
            raise InputError("must be >= 0", field="feedback_rounds")
        if not (self.feedback_tol_s > 0):
            raise InputError("must be > 0", field="feedback_tol_s")
        if self.workers < 1:
            raise InputError("must be >= 1", field="workers")
        if self.feedback_motion not in FEEDBACK_MOTIONS:
            raise InputError(
                f"must be one of {', '.join(FEEDBACK_MOTIONS)}, got {self.feedback_motion!r}",
                field="feedback_motion",
            )
        if not (math.isfinite(self.min_time_tol_s) and self.min_time_tol_s > 0):
            raise InputError("must be a positive number of seconds", field="min_time_tol_s")
        from .traffic.simulation import RULE_OPTIONS, SimulationOptions

        unknown = set(self.traffic_rules) - set(RULE_OPTIONS)
        if unknown:
            raise InputError(
                f"unknown rule(s) {sorted(unknown)}; known: {list(RULE_OPTIONS)}",
                field="traffic_rules",
            )
        SimulationOptions(**self.traffic_rules)  # a bad value fails here, not in a round
        every = self.profile_step_m / PATH_STEP_M
        if not (every >= 1 and abs(every - round(every)) < 1e-9):
            raise InputError(
                f"must be a multiple of the path step {PATH_STEP_M:g} m, got "
                f"{self.profile_step_m:g}",
                field="profile_step_m",
            )
        ratio = self.profile_straight_step_m / self.profile_step_m
        if not (ratio >= 1 and abs(ratio - round(ratio)) < 1e-9):
            raise InputError(
                f"must be a multiple of profile_step_m ({self.profile_step_m:g} m), got "
                f"{self.profile_straight_step_m:g}",
                field="profile_straight_step_m",
            )

    def movement_settings(self) -> dict:
        """The options every per-movement task sees (part of each result's input key)."""
        return {
            "cost": self.cost,
            "heat_limit": self.heat_limit,
            "min_time_method": self.min_time_method,
            "min_time_tol_s": self.min_time_tol_s,
            "backend": self.backend,
            "formulation": self.formulation,
            "profile_node_every": round(self.profile_step_m / PATH_STEP_M),
            "profile_straight_every": round(self.profile_straight_step_m / PATH_STEP_M),
            "warmup_s": self.warmup_s,
            "cooldown_s": self.cooldown_s,
        }

    def final_settings(self) -> dict:
        """The per-movement options of the final round's ETS tasks (:attr:`final_waits`)."""
        settings = self.movement_settings()
        return {**settings, "traffic_waits": True} if self.final_waits else settings


# ---------------------------------------------------------------------------------------
# ETS assignment and masses
# ---------------------------------------------------------------------------------------
def assign_ets(movements: Sequence, config: DayConfig) -> list:
    """The schedule's movements with their ETS variant decided.

    Precedence: ``ets_share`` (if given) replaces the per-row column -- a seeded, deterministic
    draw of ``round(share * n)`` movements gets ``ets_variant``; otherwise a row's ``ets`` column,
    and for empty rows the airline ``fleet`` by aircraft type.
    """
    out = list(movements)
    if config.ets_share is not None:
        n = len(out)
        k = int(round(config.ets_share * n))
        order = sorted(range(n), key=lambda i: out[i].key)
        chosen = set(random.Random(config.seed).sample(order, k)) if k else set()
        return [
            dataclasses.replace(m, ets=config.ets_variant if i in chosen else None)
            for i, m in enumerate(out)
        ]
    if config.fleet:
        from .fleet.airline import load_airline

        airline = load_airline(config.fleet)
        out = [
            m if m.ets else dataclasses.replace(m, ets=airline.ets_for(m.aircraft_type) or None)
            for m in out
        ]
    return out


def taxi_mass_kg(movement, *, fit=None) -> float:
    """Aircraft mass on the ground without ETS [kg].

    OEW + payload + fuel on board: for a departure the block fuel of its flight length at that
    payload (eq. 7.2) plus reserve and alternate fuel (section 7.2.2), for an arrival the reserve
    and alternate fuel only (assumption 3 of 7.2.4); capped at MTOW.
    """
    from .fleet.flight_penalty import default_mission_spec, load_aircraft, load_fit

    _, mass = load_aircraft(movement.aircraft_type)
    spec = default_mission_spec(movement.aircraft_type)
    fit = fit or load_fit(movement.aircraft_type)
    extra = movement.payload_kg - spec.baseline_payload_kg
    block = float(fit.block_fuel_kg(movement.flight_length_nm, extra))
    if movement.kind == "departure":
        fuel = (1.0 + spec.reserve_fraction) * block + spec.alternate_fuel_kg
    else:
        fuel = spec.reserve_fraction * block + spec.alternate_fuel_kg
    return float(min(mass.mtow_kg, mass.oew_kg + movement.payload_kg + fuel))


# ---------------------------------------------------------------------------------------
# traffic rounds (one SUMO session per child process: libsumo is a process-wide singleton)
# ---------------------------------------------------------------------------------------
def _traffic_round_worker(
    airport: str,
    movements: list,
    seed: int,
    imposed: dict,
    folder: str,
    not_before: dict,
    rules: dict,
    request_from: dict | None = None,
) -> dict:
    from .traffic.metadata import load_metadata
    from .traffic.simulation import SimulationOptions, simulate_day

    traces_dir = Path(folder) / "traces"
    traces_dir.mkdir(parents=True, exist_ok=True)
    meta = load_metadata(airport)

    def keep(trace) -> None:
        # written whole, then renamed: the day run reads traces while the round still runs
        part = traces_dir / f"{trace.key}.parquet.part"
        trace.to_parquet(part)
        os.replace(part, traces_dir / f"{trace.key}.parquet")

    options = SimulationOptions(seed=seed, fcd_file=Path(folder) / "fcd.xml.gz", **rules)
    result = simulate_day(
        meta,
        movements,
        options,
        imposed=imposed,
        not_before=not_before,
        request_from=request_from,
        on_trace=keep,
    )
    return result.summary()


def _traffic_round_task(
    airport: str,
    movements: list,
    seed: int,
    imposed: dict,
    not_before: dict,
    rules: dict,
    request_from: dict | None = None,
) -> dict:
    """A traffic round on a cluster worker, in a scratch folder: its summary and files' bytes
    (the worker need not share the submitting machine's file system)."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="etaxi-traffic-") as tmp:
        summary = _traffic_round_worker(
            airport, movements, seed, imposed, tmp, not_before, rules, request_from
        )
        files = {
            p.relative_to(tmp).as_posix(): p.read_bytes()
            for p in sorted(Path(tmp).rglob("*"))
            if p.is_file()
        }
    return {"summary": summary, "files": files}


def run_traffic_round(
    airport: str,
    movements: Sequence,
    seed: int,
    imposed: Mapping,
    folder: Path,
    *,
    not_before: Mapping[str, float] | None = None,
    request_from: Mapping[str, float] | None = None,
    rules: Mapping[str, object] | None = None,
    scheduler: str | None = None,
    workers: int = 1,
) -> dict:
    """One day in SUMO in a fresh child process; traces land in ``folder/traces``.

    libsumo is a process-wide singleton, so each round gets its own process. Inside a daemonic
    process (a Dask or pool worker running a whole day of a sweep), which may not have children,
    the round runs in that process instead: it runs one task at a time. With a Dask
    ``scheduler`` the round runs as a task on the cluster (like the per-movement tasks), and its
    files come back to ``folder`` when it is done. ``not_before``: planned off-block times of
    departures and ``request_from`` the times they requested them
    (:func:`etaxi_cosim.traffic.simulation.simulate_day`); ``rules``: taxiway rules
    (:attr:`DayConfig.traffic_rules`).
    """
    args = (airport, list(movements), seed, dict(imposed))
    not_before = dict(not_before or {})
    request_from = dict(request_from or {})
    rules = dict(rules or {})
    if scheduler:
        outcome = next(
            iter(
                run_tasks(
                    _traffic_round_task,
                    [("traffic", (*args, not_before, rules, request_from))],
                    workers=workers,
                    scheduler=scheduler,
                )
            )
        )
        if not outcome.ok:
            raise EtaxiError(f"the traffic round failed on the cluster: {outcome.error}")
        for rel, data in outcome.result["files"].items():
            target = Path(folder) / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            part = target.with_name(target.name + ".part")
            part.write_bytes(data)
            os.replace(part, target)
        return outcome.result["summary"]
    if multiprocessing.current_process().daemon:
        return _traffic_round_worker(*args, str(folder), not_before, rules, request_from)
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        fut = pool.submit(
            _traffic_round_worker, *args, str(folder), not_before, rules, request_from
        )
        return fut.result()


# ---------------------------------------------------------------------------------------
# per-movement tasks (top-level functions: they run in worker processes or on Dask)
# ---------------------------------------------------------------------------------------
#: longest forward segment after a pushback leg that is taken as part of the push when it
#: goes on in the push's own direction [m] (assumed: SUMO's connector from the end of a stand's
#: pushback lane to the taxiway node, seen up to ~16 m on the EDDF network)
PUSH_CONNECTOR_M = 20.0
#: Largest advance of SUMO's route position over a connector, per metre of its chord [-]
CONNECTOR_ADVANCE = 0.1
#: A push end whose forward route goes on within this angle of the push's direction of travel
#: is no cusp an aircraft can make (its body would yaw by more than 180 deg minus this at a
#: standstill) [deg] (assumed: the smoothing through a cusp absorbs a yaw kink of some 100 deg,
#: EDDF stand V268, and not one of 174 deg, stand C2)
PUSH_END_SAME_WAY_DEG = 30.0
#: A corner of a pushback leg that turns the direction of travel by more than this is where
#: the push may end and the tow or drive forward begin [deg] (assumed: a push-and-pull stand)
PUSH_CORNER_DEG = 90.0


def _angle_deg(u: np.ndarray, v: np.ndarray) -> float:
    """Angle between two plane vectors [deg] (0 where either has no length)."""
    nu, nv = float(np.hypot(*u)), float(np.hypot(*v))
    if nu < 1e-9 or nv < 1e-9:
        return 0.0
    return math.degrees(math.acos(max(-1.0, min(1.0, float(u @ v) / (nu * nv)))))


def pushback_flags(trace) -> np.ndarray:
    """The trace's pushback-vertex flags, each pushback leg extended over its connector and
    ended early where its end is no cusp an aircraft can make.

    SUMO's pushback lane may end a few metres before the taxiway node; the trace then "drives
    forward" that connector in the direction the aircraft was pushed -- a reversal of the body
    by 180 deg that no aircraft makes. While the forward segments after a pushback leg are
    such gaps (SUMO's route position does not advance over them), shorter than
    :data:`PUSH_CONNECTOR_M`, and go on within 90 deg of the push's direction of travel on its
    last segment, they are taken as pushed: the cusp moves to the taxiway node. (Junction
    lanes after the gap are driven: EDDF stand V268's turn 76 deg further, 152 deg from the
    push's direction.)

    Some stands' pushback routes turn back at a corner and run on the way the aircraft then
    taxis (EDDF stand C2: pushed 33 m west, then 73 m south-east, then driven south-east):
    the forward route leaves the push end within :data:`PUSH_END_SAME_WAY_DEG` of the push's
    direction of travel. Such a push ends at its last corner that turns the direction of
    travel by more than :data:`PUSH_CORNER_DEG` (assumed: pushed to the corner, then towed
    or driven forward from it, as on a push-and-pull stand); without such a corner the flags
    stay and the profile reports the curve.
    """
    on_leg = np.array(trace.path_reverse, dtype=bool)
    x = np.asarray(trace.path_x_m, dtype=float)
    y = np.asarray(trace.path_y_m, dtype=float)
    seg = np.stack([np.diff(x), np.diff(y)], axis=1)
    length = np.hypot(seg[:, 0], seg[:, 1])
    # a connector is a gap between two lanes' shapes: SUMO's route position does not advance
    # over it (it does over the junction lanes that follow)
    gap = np.diff(np.asarray(trace.path_s_m, dtype=float)) <= CONNECTOR_ADVANCE * length
    for e in np.flatnonzero(on_leg[:-1] & ~on_leg[1:]):
        k = int(e)
        if k == 0:
            continue
        push = seg[k - 1]
        while k < x.size - 1 and on_leg[k] and not on_leg[k + 1]:
            if not gap[k] or length[k] > PUSH_CONNECTOR_M or float(seg[k] @ push) <= 0.0:
                break
            on_leg[k + 1] = True
            k += 1
        if k >= x.size - 1 or on_leg[k + 1]:
            continue
        # the push ends at vertex k; the route goes on forward along seg[k]
        ahead = next((seg[j] for j in range(k, x.size - 1) if length[j] > 1e-6), None)
        last = next((seg[j] for j in range(k - 1, -1, -1) if length[j] > 1e-6), None)
        if ahead is None or last is None or _angle_deg(ahead, last) >= PUSH_END_SAME_WAY_DEG:
            continue
        a = k
        while a > 0 and on_leg[a - 1]:
            a -= 1
        corners = [
            j
            for j in range(a + 1, k)
            if length[j] > 1e-6 and _angle_deg(seg[j - 1], seg[j]) > PUSH_CORNER_DEG
        ]
        if corners:
            on_leg[corners[-1] + 1 : k + 1] = False
    return on_leg


def route_geometry(trace):
    """The polyline a movement drives along its SUMO route: pushback legs over their
    connectors (:func:`pushback_flags`) and a turn-round loop in place of each forward
    turnaround (:func:`etaxi_cosim.traffic.turnaround.turn_round_loops`).

    SUMO turns some routes back within a few metres (on the EDDF network: where a stand link
    joins its taxiway node at a hairpin, 5 % of a day's movements), which no aircraft can
    follow; such a movement turns round on a balloon loop of
    :data:`~etaxi_cosim.traffic.turnaround.LOOP_RADIUS_M` arcs at the tip of the U-turn
    (assumed: the aircraft turns round on the apron there; the schematic network has no
    pavement for it). The loop is the movement's own: SUMO's traffic did not see it.

    Returns
    -------
    etaxi_cosim.traffic.turnaround.TurnRounds
        Its ``reverse`` flags the segment leaving each vertex as driven backwards; its
        ``s_m`` is SUMO's route position plus the loops before.

    Raises
    ------
    InputError
        A turnaround within a pushback leg, naming the movement, the position and the angle.
    """
    from .traffic.turnaround import turn_round_loops

    # the trace flags the vertices of the pushback leg, its end included; path_from_polyline
    # reads a flag as the direction of the segment leaving the vertex: a segment is driven
    # backwards when both its ends lie on the pushback leg
    on_leg = pushback_flags(trace)
    rev = np.zeros_like(on_leg)
    rev[:-1] = on_leg[:-1] & on_leg[1:]
    return turn_round_loops(
        np.asarray(trace.path_x_m, dtype=float),
        np.asarray(trace.path_y_m, dtype=float),
        rev,
        np.asarray(trace.path_s_m, dtype=float),
        source=f"movement {trace.key}",
    )


def movement_path(trace, *, min_times: Sequence[tuple[float, float]] = ()):
    """The optimiser's :class:`~etaxi_cosim.path.Path` along a SUMO movement's path geometry.

    SUMO's lane shapes turn through junctions on tight polygonal corners (radii of a few metres,
    below what the aircraft model's main gear can follow); the polyline is smoothed with the
    first length of :data:`SMOOTHING_LADDER_M` whose path turns no tighter than
    :data:`MIN_PATH_RADIUS_M` (the centreline then cuts a corner by a few metres, as a real
    aircraft does on a junction fillet).

    SUMO's pushback legs often meet the taxiway at a corner (the stand link's end against the
    taxiway lane, up to 90 deg and more): the legs are smoothed as one curve through each cusp
    (``smooth_cusps``), so that a pushback ends aligned with the taxiway it is driven off on
    (thesis 5.6.1) instead of with a yaw kink that the profile's forward equivalent sees as a
    curve of a few metres radius.

    Where the SUMO route turns back on itself (a U-turn within a few metres, see
    :func:`route_geometry`) the path drives a turn-round loop instead; ``min_times`` are given
    along SUMO's route (:meth:`MovementTrace.min_times`) and moved past the loops before them.

    Speed limits follow the traffic layer's rule (straights faster than turns,
    :mod:`etaxi_cosim.traffic.speed_limits`) applied to the smoothed path's curvature, so that
    the profile and SUMO share the same limits; pushback legs keep their reverse flag.
    """
    from .path import smoothest_path
    from .traffic.speed_limits import LATERAL_ACCEL_MPS2, MIN_TURN_SPEED_MPS
    from .traffic.turnaround import LOOP_SMOOTHING_M
    from .traffic.vehicle_types import PUSHBACK_SPEED_MPS, STRAIGHT_SPEED_MPS

    geo = route_geometry(trace)
    # the loops keep their curves: a short smoothing length over each (chord positions)
    chord = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(geo.x_m), np.diff(geo.y_m)))])
    spans = [
        (*np.interp(span, geo.s_m, chord).tolist(), LOOP_SMOOTHING_M) for span in geo.loop_spans()
    ]
    path = smoothest_path(
        geo.x_m,
        geo.y_m,
        STRAIGHT_SPEED_MPS,
        smoothing_ladder_m=SMOOTHING_LADDER_M,
        max_curvature_1pm=1.0 / MIN_PATH_RADIUS_M,
        step_m=PATH_STEP_M,
        reverse=geo.reverse,
        min_times=tuple((float(geo.looped_s(s)), t) for s, t in min_times),
        smooth_cusps=True,
        smoothing_spans=spans,
        source=f"movement {trace.key}",
    )
    # curvature-based limit, taken as the minimum over +-20 m (anticipates the bend)
    kappa = np.abs(path.curvature_1pm)
    half = max(1, int(round(20.0 / PATH_STEP_M)))
    pad = np.pad(kappa, half, mode="edge")
    kmax = np.lib.stride_tricks.sliding_window_view(pad, 2 * half + 1).max(axis=1)
    with np.errstate(divide="ignore"):
        v_turn = np.sqrt(LATERAL_ACCEL_MPS2 / np.maximum(kmax, 1e-9))
    limit = np.clip(v_turn, MIN_TURN_SPEED_MPS, STRAIGHT_SPEED_MPS)
    limit = np.where(path.reverse, np.minimum(limit, PUSHBACK_SPEED_MPS), limit)
    return path.with_speed_limits(limit)


def _sampled(series: Mapping, names: Sequence[str], dt_s: float) -> dict:
    t = np.asarray(series["t_s"], dtype=float)
    if t.size < 2:
        return {n: np.asarray(series[n], dtype=float).tolist() for n in ("t_s", *names)}
    grid = np.arange(t[0], t[-1] + 1e-9, dt_s)
    if grid[-1] < t[-1]:
        grid = np.append(grid, t[-1])
    out = {"t_s": grid.tolist()}
    for n in names:
        out[n] = np.interp(grid, t, np.asarray(series[n], dtype=float)).tolist()
    return out


def _onboard_record(result, trace, *, tug: bool) -> dict:
    from .fleet.inventory import ground_run_from_onboard

    hold = sum(h.delay_s for h in trace.holding_points)
    tug_s = 0.0
    if tug:
        tug_s = float(sum(s.end_s - s.start_s for s in trace.stops if s.kind == "disconnect"))
        rev = np.asarray(trace.path_reverse, dtype=bool)
        if rev.any():
            s_rev = float(np.max(np.asarray(trace.path_s_m)[rev]))
            t_rev = np.interp(s_rev, trace.s_m, trace.t_s) - trace.start_s
            tug_s += float(t_rev)
    run = ground_run_from_onboard(result, holding_delay_s=hold, tug_time_s=tug_s, flight=trace.key)
    series = result.series
    names = [n for n in ("s_m", "vx_mps", "coil_left_c", "coil_right_c") if n in series]
    return {
        "summary": result.to_dict(),
        "ground_run": dataclasses.asdict(run),
        "series": _sampled(series, names, KEEP_DT_S),
    }


def _plain(x):
    """JSON-ready copy of a scalar or (nested) tuple/list: numpy scalars to Python, NaN/inf to None."""
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_plain(v) for v in x]
    return x


def _optimise(path, vehicle, backend: str, options: Mapping) -> tuple[object, str]:
    """The profile of ``path`` and the backend that solved it.

    The fast path's Clarabel may end "AlmostSolved" (reduced accuracy, even with iterative
    refinement; seen on a few SUMO paths), or its minimum-time sequence may not settle within
    its solves (8 GCLP movements; the cvxpy sequence, with more solves allowed, met their
    minimum times in 3 to 13): the cvxpy model of the same problem is solved instead -- same
    optimum, slower."""
    from .profile.solve import optimise

    try:
        return optimise(path, vehicle, backend=backend, **options), backend
    except SolverError as exc:
        status = str(getattr(exc, "status", ""))
        if backend != "fast" or status not in ("inaccurate", "not_converged"):
            raise
    return optimise(path, vehicle, backend="cvxpy", **options), "cvxpy"


def task_min_times(trace, settings: Mapping, traffic_waits: bool) -> tuple[np.ndarray, np.ndarray]:
    """The minimum passing times ``(s_m, t_s)`` an ETS task's profile plans with: none where
    ``settings["own_driving"]`` (a feedback round's ETS aircraft flies its own optimal
    driving, :attr:`DayConfig.feedback_motion`), else the trace's holds and, with
    ``traffic_waits``, its waits (:meth:`~etaxi_cosim.traffic.trace.MovementTrace.min_times`)."""
    if settings.get("own_driving"):
        return np.zeros(0), np.zeros(0)
    return trace.min_times(traffic_waits=traffic_waits)


def optimiser_options(settings: Mapping) -> dict:
    """The keyword options of :func:`~etaxi_cosim.profile.solve.optimise` among a day's
    per-movement ``settings`` (:meth:`DayConfig.movement_settings`)."""
    keys = ("cost", "heat_limit", "formulation", "min_time_method", "min_time_tol_s")
    return {k: settings[k] for k in keys}


def _movement_profile(trace, settings: Mapping, mass_kg: float, traffic_waits: bool):
    """The ETS task's path and profile: ``(path, profile, backend used, grid)``."""
    from .fleet.flight_penalty import load_ets_mass_kg
    from .profile.result import resampled
    from .profile.vehicle import load_vehicle

    s_mt, t_mt = task_min_times(trace, settings, traffic_waits)
    min_times = [(float(s), float(t)) for s, t in zip(s_mt, t_mt, strict=True)]
    path = movement_path(trace, min_times=min_times)
    # the profile is solved on a coarser grid of the same track, then carried onto the path
    every = int(settings.get("profile_node_every", 1))
    straight = int(settings.get("profile_straight_every", every))
    # the optimiser flies the same mass as the onboard model: taxi mass + ETS (Table 4.6)
    ets_mass = load_ets_mass_kg(trace.ets)[1]
    veh = dataclasses.replace(
        load_vehicle(trace.aircraft_type, trace.ets), mass_kg=mass_kg + ets_mass
    )
    options = optimiser_options(settings)
    # where Clarabel solves a grid only inaccurately with either model, a finer grid of the
    # same track is solved instead: first uniform at the curves' spacing, then the path's own
    # (a GCLP arrival's default grid ended "AlmostSolved" with both; its uniform 10 m grid
    # solved, 0.13 % off the 5 m grid's fuel)
    grids = list(dict.fromkeys([(every, straight), (every, every), (1, 1)]))
    try:
        for i, grid in enumerate(grids):
            solve_path = path.thinned(*grid)
            try:
                profile, backend_used = _optimise(solve_path, veh, settings["backend"], options)
                break
            except SolverError as exc:
                if i == len(grids) - 1 or str(getattr(exc, "status", "")) != "inaccurate":
                    raise
        if solve_path is not path:
            profile = resampled(profile, path)
    except EtaxiError as exc:
        raise StageError("profile", str(exc)) from exc
    return path, profile, backend_used, grid


def ets_movement_task(trace, settings: dict, mass_kg: float) -> dict:
    """Profile and onboard simulation of one ETS movement along its SUMO path.

    With ``settings["traffic_waits"]`` the profile also waits where the traffic kept the
    aircraft waiting (:meth:`~etaxi_cosim.traffic.trace.MovementTrace.min_times`); where that
    makes it infeasible (or the solver fails), the holds alone are its minimum times.
    Returns a JSON-ready dict: ``profile`` (scalars of the Profile), ``onboard`` (summary,
    ground run, sampled series) and ``min_times`` used.
    """
    from .onboard.inputs import Movement
    from .onboard.simulate import simulate

    waits = bool(settings.get("traffic_waits"))
    try:
        path, profile, backend_used, grid = _movement_profile(trace, settings, mass_kg, waits)
    except EtaxiError:
        if not waits:
            raise
        # e.g. a wait too long for the minimum speeds on its stretch, or two waits on one
        # node of the path
        waits = False
        path, profile, backend_used, grid = _movement_profile(trace, settings, mass_kg, waits)
    phase = "out" if trace.kind == "departure" else "in"
    try:
        result = simulate(
            Movement(
                path=path,
                profile=profile,
                mode="ets",
                phase=phase,
                aircraft=trace.aircraft_type,
                ets=trace.ets,
                mass_kg=mass_kg,
                warmup_s=settings["warmup_s"],
                cooldown_s=settings["cooldown_s"],
                flight=trace.key,
            )
        )
    except EtaxiError as exc:
        raise StageError("onboard", str(exc)) from exc
    # the scalars of the profile only (Profile.to_dict would convert every per-node array first)
    keep = {
        k: _plain(getattr(profile, k, None))
        for k in (
            "travel_time_s",
            "fuel_kg",
            "fuel_idle_kg",
            "fuel_power_kg",
            "heat_integral",
            "passing_times_s",
            "min_times_s",
            "passing_time_errors_s",
            "solves",
            "solver_time_s",
            "wall_time_s",
            "status",
        )
    }
    keep["backend"] = backend_used
    keep["grid_m"] = [grid[0] * PATH_STEP_M, grid[1] * PATH_STEP_M]
    keep["traffic_waits"] = waits
    keep["own_driving"] = bool(settings.get("own_driving"))
    keep["profile_s_m"] = np.asarray(profile.s_m)[:: max(1, len(profile.s_m) // 400)].tolist()
    keep["profile_v_mps"] = np.abs(np.asarray(profile.v_mps))[
        :: max(1, len(profile.s_m) // 400)
    ].tolist()
    return {
        "profile": keep,
        "onboard": _onboard_record(result, trace, tug=False),
        # where the path turns round on a loop SUMO's route does not have: (place along
        # SUMO's route, loop length) [m], to carry the motion back onto the route
        "turn_round_loops": [list(loop) for loop in route_geometry(trace).loops],
    }


def _through_loops(t_s, s_m, v_mps, geo) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A SUMO trace ``(t, s, v)`` carried onto the looped route ``geo``
    (:func:`route_geometry`): positions in its measure, and each turn-round loop driven where
    SUMO turned back, at SUMO's speed there (at least the traffic layer's slowest turn speed),
    the rest of the trace later by the loop's time."""
    from .traffic.speed_limits import MIN_TURN_SPEED_MPS

    t = np.asarray(t_s, dtype=float)
    s_route = np.asarray(s_m, dtype=float)
    v = np.asarray(v_mps, dtype=float)
    s = geo.looped_s(s_route)
    for (at, length), (start, _) in zip(geo.loops, geo.loop_spans(), strict=True):
        i = int(np.searchsorted(s_route, at, side="right"))  # first sample past the place
        if 0 < i < s_route.size:
            frac = (at - s_route[i - 1]) / (s_route[i] - s_route[i - 1])
            t_at = t[i - 1] + frac * (t[i] - t[i - 1])
            v_loop = max(float(v[i - 1] + frac * (v[i] - v[i - 1])), MIN_TURN_SPEED_MPS)
            dur = length / v_loop
            if t_at > t[i - 1]:
                t = np.concatenate([t[:i], [t_at], t[i:]])
                s = np.concatenate([s[:i], [start], s[i:]])
                v = np.concatenate([v[:i], [v_loop], v[i:]])
                s_route = np.concatenate([s_route[:i], [at], s_route[i:]])
                i += 1
            else:  # a sample right at the place (e.g. it stood there): the loop starts there
                v[i - 1] = v_loop
            t = np.concatenate([t[:i], [t[i - 1] + dur], t[i:] + dur])
            s = np.concatenate([s[:i], [start + length], s[i:]])
            v = np.concatenate([v[:i], [v_loop], v[i:]])
            s_route = np.concatenate([s_route[:i], [at], s_route[i:]])
    return t, s, v


def trace_on_path(trace, path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """SUMO trace times, positions and speeds ``(t_s, s_m, v_mps)`` along the smoothed ``path``.

    SUMO measures along its lane polylines; the smoothed path cuts their corners and is a little
    shorter. Positions are mapped piecewise linearly between matching knots -- start, every
    cusp (end of a pushback leg) and end -- and speeds scaled by the same ratio, so that a
    trace's stop at a cusp is a stop at the path's cusp. Where the path has a turn-round loop
    (:func:`route_geometry`), the trace drives it (:func:`_through_loops`): times after it are
    later than SUMO's.
    """
    geo = route_geometry(trace)
    t, s_tr, v = _through_loops(trace.t_s, trace.s_m, trace.v_mps, geo)
    rev_geo = np.asarray(geo.reverse, dtype=bool)
    ends = np.flatnonzero(rev_geo[:-1] & ~rev_geo[1:]) + 1  # last vertex of each pushback leg
    geo_s = np.asarray(geo.s_m, dtype=float)
    knots_tr = np.concatenate([[0.0], geo_s[ends], [geo_s[-1]]])
    rev = np.asarray(path.reverse, dtype=bool)
    cusp_nodes = np.flatnonzero(rev[:-1] != rev[1:]) + 1
    knots_path = np.concatenate([[0.0], np.asarray(path.s_m)[cusp_nodes], [path.length_m]])
    if knots_tr.size != knots_path.size or np.any(np.diff(knots_tr) <= 0):
        # legs do not match one to one: scale the whole trace
        knots_tr = np.array([0.0, geo_s[-1]])
        knots_path = np.array([0.0, path.length_m])
    s_new = np.interp(s_tr, knots_tr, knots_path)
    k = np.clip(np.searchsorted(knots_tr, s_tr, side="right") - 1, 0, knots_tr.size - 2)
    ratio = np.diff(knots_path)[k] / np.diff(knots_tr)[k]
    return t, s_new, v * ratio


def conventional_task(trace, settings: dict, mass_kg: float) -> dict:
    """Conventional taxi of one movement along its SUMO trace: engines at idle, tug pushback."""
    from .onboard.inputs import Movement
    from .onboard.simulate import simulate

    path = movement_path(trace)
    t, s_path, v_path = trace_on_path(trace, path)
    t = t - float(trace.start_s)
    phase = "out" if trace.kind == "departure" else "in"
    try:
        result = simulate(
            Movement(
                path=path,
                trace=(t, s_path, v_path),
                mode="conventional",
                phase=phase,
                aircraft=trace.aircraft_type,
                mass_kg=mass_kg,
                flight=trace.key,
            )
        )
    except EtaxiError as exc:
        raise StageError("twin", str(exc)) from exc
    return _onboard_record(result, trace, tug=True)


class StageError(EtaxiError):
    """A per-movement stage failed; carries the stage name for the failure record."""

    def __init__(self, stage: str, reason: str) -> None:
        super().__init__(stage, reason)
        self.stage = stage
        self.reason = reason

    def __str__(self) -> str:
        return f"{self.stage}: {self.reason}"


# ---------------------------------------------------------------------------------------
# feedback
# ---------------------------------------------------------------------------------------
def release_times(traces: Mapping, *, relative: bool = False) -> dict[str, float]:
    """``"<movement key>|<holding point>|<k>"`` -> release time [s of day] of every hold.

    The release time is what the profiles respect as minimum passing time: the traffic's
    clearance of the hold where the trace records it, else the actual release. ``relative``:
    measured from the movement's own start instead (what its profile sees: a later gate
    release shifts every absolute time of a movement but none of its relative ones).
    """
    out: dict[str, float] = {}
    for key, tr in traces.items():
        t0 = float(tr.start_s) if relative else 0.0
        for k, h in enumerate(tr.holding_points):
            out[f"{key}|{h.name}|{k}"] = float(getattr(h, "clearance_s", h.release_s)) - t0
    return out


def feedback_changes_s(previous: Mapping[str, float], current: Mapping[str, float]) -> np.ndarray:
    """Absolute changes of the release times two rounds share [s]."""
    common = sorted(set(previous) & set(current))
    return np.array([abs(current[k] - previous[k]) for k in common], dtype=float)


def feedback_moved(
    previous: Mapping[str, float], current: Mapping[str, float], tol_s: float
) -> tuple[int, int]:
    """Holds (of those two rounds share) whose release time moved by ``tol_s`` or more, and
    the movements they belong to: a residual from a few movements whose order flipped is not
    the same as a day whose every release drifts."""
    moved = [
        k for k in sorted(set(previous) & set(current)) if abs(current[k] - previous[k]) >= tol_s
    ]
    return len(moved), len({k.rsplit("|", 2)[0] for k in moved})


def _percentile(a: np.ndarray, q: float) -> float:
    """``q``-th percentile of ``a`` (0 for no values: nothing changed)."""
    return float(np.percentile(a, q)) if a.size else 0.0


def feedback_residual_s(previous: Mapping[str, float], current: Mapping[str, float]) -> float:
    """Largest change of a release time between two rounds [s] (inf if holds appear/vanish)."""
    if set(previous) != set(current):
        return math.inf
    if not current:
        return 0.0
    return float(max(abs(current[k] - previous[k]) for k in current))


def _round_record(rnd: int, traffic: Mapping, ets_results: Mapping) -> dict:
    """What a feedback round gave: its traffic's completions, gate holds and waits for
    reservations (total and largest causes [s]; in the rounds after the first, the waits
    beyond the planned off-block times), and the ETS movements' count and ground fuel [kg]
    (engines and APU), to see the day converge. The same figures whichever order the
    workers finished in."""
    fuel = [
        r["onboard"]["ground_run"]["fuel_engine_kg"] + r["onboard"]["ground_run"]["fuel_apu_kg"]
        for r in ets_results.values()
    ]
    return {
        "round": rnd,
        "traffic_completed": traffic.get("completed"),
        "gate_hold_mean_s": traffic.get("gate_hold_mean_s"),
        "reservation_wait_total_s": traffic.get("reservation_wait_total_s"),
        "reservation_wait_top_s": traffic.get("reservation_wait_top_s"),
        "metering_wait_total_s": traffic.get("metering_wait_total_s"),
        "ets_completed": len(fuel),
        "ets_ground_fuel_kg": math.fsum(fuel),  # exactly rounded: the same in any order
    }


def imposed_motion(record: Mapping, planned_start_s: float | None = None) -> object:
    """The :class:`~etaxi_cosim.traffic.simulation.ImposedMotion` of a simulated ETS movement;
    ``planned_start_s``: the time of day its motion is planned to start at (see there)."""
    from .traffic.simulation import ImposedMotion
    from .traffic.turnaround import route_position

    series = record["onboard"]["series"]
    # the path's turn-round loops are not on SUMO's route: the aircraft waits at the place
    # of a loop while it drives it
    s = route_position(np.asarray(series["s_m"]), record.get("turn_round_loops", ()))
    return ImposedMotion.from_time_trace(
        np.asarray(series["t_s"]), s, planned_start_s=planned_start_s
    )


# ---------------------------------------------------------------------------------------
# the run
# ---------------------------------------------------------------------------------------
@dataclass
class _Clock:
    stages: dict[str, float] = field(default_factory=dict)

    def add(self, stage: str, seconds: float) -> None:
        self.stages[stage] = self.stages.get(stage, 0.0) + seconds


def _trace_digest(trace, settings: Mapping | None = None) -> dict:
    """What of a trace an ETS task with ``settings`` depends on (geometry, the minimum times
    relative to start it plans with, :func:`task_min_times`)."""
    settings = settings or {}
    s_mt, t_mt = task_min_times(trace, settings, bool(settings.get("traffic_waits")))
    return {
        "key": trace.key,
        "type": trace.aircraft_type,
        "ets": trace.ets,
        "geometry": input_key(
            [
                np.round(np.asarray(trace.path_x_m), 3).tolist(),
                np.round(np.asarray(trace.path_y_m), 3).tolist(),
                np.asarray(trace.path_reverse, dtype=bool).tolist(),
            ]
        ),
        "min_times": [
            [round(float(s), 3), round(float(t), 3)] for s, t in zip(s_mt, t_mt, strict=True)
        ],
    }


def _twin_digest(trace) -> dict:
    return {
        **_trace_digest(trace),
        "trace": input_key(
            [
                np.round(np.asarray(trace.t_s) - trace.start_s, 3).tolist(),
                np.round(np.asarray(trace.s_m), 3).tolist(),
            ]
        ),
        "stops": [[s.kind, round(s.end_s - s.start_s, 3)] for s in trace.stops],
    }


def _progress(total: int, desc: str, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="mvt", disable=not enabled, leave=False)


def _movement_task(stage: str, *args) -> dict:
    """The per-movement task of ``stage``: the ETS run, or the conventional run (twin).

    The result carries ``task_wall_s``, the task's own wall time in its worker [s].
    """
    t0 = time.perf_counter()
    result = (ets_movement_task if stage == "ets" else conventional_task)(*args)
    return {**result, "task_wall_s": time.perf_counter() - t0}


def _arriving_traces(traces_dir: Path, traffic: cf.Future | None, read: dict, poll_s: float = 0.5):
    """The traces of a traffic round as its child process writes them (longest first in each
    batch); ends when ``traffic`` is done (all at once for a finished round, ``None``).
    ``read`` (file name -> trace) receives every trace read, for use after the round."""
    from .traffic.trace import read_trace

    while True:
        finished = traffic is None or traffic.done()
        batch = []
        if traces_dir.is_dir():
            for p in sorted(traces_dir.glob("*.parquet")):
                if p.name not in read:
                    read[p.name] = read_trace(p)
                    batch.append(read[p.name])
        batch.sort(key=lambda tr: (-float(getattr(tr, "length_m", 0.0)), tr.key))
        yield from batch
        if finished:
            return
        time.sleep(poll_s)


def _round_traces(traces_dir: Path, arrived: Mapping) -> dict:
    """The traces of a finished round by movement key, as :func:`read_traces` gives them:
    those read while the round ran (``arrived``: file name -> trace) where they are all."""
    from .traffic.trace import read_traces

    names = sorted(p.name for p in traces_dir.glob("*.parquet"))
    if set(names) != set(arrived):
        return read_traces(traces_dir)
    return {name.removesuffix(".parquet"): arrived[name] for name in names}


def _within_tolerance(previous: Mapping | None, current: Mapping, tol_s: float) -> bool:
    """Whether an ETS result computed from trace digest ``previous`` stands for ``current``.

    Same movement, aircraft, ETS, path geometry and holding points, and no minimum passing
    time moved by more than ``tol_s`` -- the feedback loop's own convergence tolerance: a
    result within it is what the converged loop would keep.
    """
    if previous is None or any(
        previous[k] != current[k] for k in ("key", "type", "ets", "geometry")
    ):
        return False
    a, b = previous["min_times"], current["min_times"]
    return len(a) == len(b) and all(
        sa == sb and abs(ta - tb) <= tol_s for (sa, ta), (sb, tb) in zip(a, b, strict=True)
    )


def _run_movements(
    store: RunStore,
    jobs: Iterable[tuple[str, str, tuple, str, dict | None]],
    totals: Mapping[str, int],
    config: DayConfig,
    progress: bool,
    counters: dict,
) -> tuple[dict[str, dict[str, dict]], dict[str, float]]:
    """Run the per-movement jobs not stored yet; store every result as it arrives.

    ``jobs`` yields ``(stage, item_id, args, key, ready)`` and may block while a traffic round
    still writes traces (:func:`_arriving_traces`): tasks start as their traces appear.
    ``ready`` is a result that stands for this job (an ETS result within the feedback
    tolerance): it is stored under ``key`` without computing. Returns the results by stage and
    the time (``time.perf_counter``) the last task of each stage finished.
    """
    results: dict[str, dict[str, dict]] = {stage: {} for stage in totals}
    keys: dict[tuple[str, str], str] = {}
    finished: dict[str, float] = {}
    bars = {stage: _progress(n, stage, progress) for stage, n in totals.items()}

    def todo():  # runs in the executor's feeder thread; the consumer reads keys only after
        for stage, item_id, args, key, ready in jobs:
            if ready is None:
                ready = store.get(stage, item_id, key)
                if ready is not None:
                    counters["reused"].add(item_id)
            else:
                store.put(stage, item_id, key, ready)
                counters["within_tolerance"].add(item_id)
            if ready is not None:
                results[stage][item_id] = ready
                bars[stage].update(1)
                continue
            keys[(stage, item_id)] = key
            yield f"{stage}:{item_id}", (stage, *args)

    for outcome in run_tasks(
        _movement_task, todo(), workers=config.workers, scheduler=config.scheduler
    ):
        stage, item_id = outcome.task_id.split(":", 1)
        bars[stage].update(1)
        finished[stage] = time.perf_counter()
        counters["computed"].add(item_id)  # attempted in this run (ok or failed)
        store.log.info("%s %s: %s", stage, item_id, "done" if outcome.ok else "failed")
        if outcome.ok:
            store.put(stage, item_id, keys[(stage, item_id)], outcome.result)
            results[stage][item_id] = outcome.result
            counters["task_s"][stage] = counters["task_s"].get(stage, 0.0) + float(
                outcome.result.get("task_wall_s", 0.0)
            )
        else:
            err = outcome.error
            where = getattr(err, "stage", None) or stage
            reason = err.reason if err.stage else str(err)
            store.record_failure(where, item_id, reason)
    for bar in bars.values():
        bar.close()
    return results, finished


def _network_digest(airport: str) -> str:
    """Digest of the airport's network folder (a rebuilt network re-runs the traffic)."""
    from .params import SUMO_NETS_DIR

    folder = Path(airport) if Path(airport).is_dir() else SUMO_NETS_DIR / airport
    return folder_digest(folder) if folder.is_dir() else airport


def _ets_key(digest: Mapping, settings: Mapping, mass_kg: float) -> str:
    return input_key({"trace": digest, "settings": settings, "mass": mass_kg})


def _twin_key(trace, mass_kg: float) -> str:
    return input_key({"twin": _twin_digest(trace), "mass": mass_kg, "model": model_digest()})


def _round_jobs(
    arriving: Iterable,
    settings: Mapping,
    masses: Mapping[str, float],
    previous_results: Mapping[str, dict],
    previous_digest: Mapping[str, dict],
    digest_out: dict[str, dict],
    tol_s: float,
    *,
    twins: bool,
):
    """The per-movement jobs of one feedback round, as its traces arrive.

    ETS movements get an ETS job; a movement whose previous result was computed from minimum
    times within ``tol_s`` of its new ones keeps that result (``ready``: the feedback's
    convergence tolerance, applied per movement). With ``twins`` every movement also gets its
    conventional run. ``digest_out`` receives the trace digest each ETS result stands for.
    """
    for tr in arriving:
        k = tr.key
        if k not in masses:
            continue
        if tr.ets:
            digest = _trace_digest(tr, settings)
            ready = None
            if k in previous_results and _within_tolerance(previous_digest.get(k), digest, tol_s):
                ready = previous_results[k]
            # the new digest even where the result is kept: a resumed run, which finds the
            # result stored under the new key, then decides the next round alike (a kept result
            # may so stand for minimum times up to rounds x tol_s from its own)
            digest_out[k] = digest
            yield "ets", k, (tr, settings, masses[k]), _ets_key(digest, settings, masses[k]), ready
        if twins:
            yield "conventional", k, (tr, settings, masses[k]), _twin_key(tr, masses[k]), None


def run_day(config: DayConfig, *, progress: bool = True) -> dict:
    """Run the airport day of ``config``; returns the ``summary.json`` document."""
    from .traffic.schedule import read_schedule

    t_start = time.perf_counter()
    clock = _Clock()
    store = RunStore(config.out_dir)
    store.clear_failures()
    from .provenance import describe_inputs

    store.record_inputs(
        describe_inputs(
            {k: getattr(config, k) for k in config.__dataclass_fields__},
            {"schedule": config.schedule},
        )
    )
    store.log.info("day run started: %s", config)

    # -- schedule --------------------------------------------------------------------------
    t0 = time.perf_counter()
    schedule = read_schedule(config.schedule)
    for err in schedule.errors:
        store.record_failure("schedule", err.flight or f"line {err.row}", str(err))
    movements = assign_ets(schedule.sorted(), config)
    if config.limit is not None:
        movements = movements[: config.limit]
    by_key = {m.key: m for m in movements}
    masses: dict[str, float] = {}
    for m in movements:
        try:
            masses[m.key] = taxi_mass_kg(m)
        except EtaxiError as exc:
            store.record_failure("schedule", m.key, str(exc))
    movements = [m for m in movements if m.key in masses]
    clock.add("schedule", time.perf_counter() - t0)
    # the code and parameter files are part of every key: a run resumed after either changed
    # recomputes instead of mixing two models' results
    settings = {**config.movement_settings(), "model": model_digest()}
    # the final round's ETS tasks (the balances): with the traffic's waits (final_waits)
    final = {**config.final_settings(), "model": model_digest()}
    # the feedback rounds' ETS tasks: the aircraft's own driving, or planned with the holds
    feedback = {**settings, "own_driving": True} if config.feedback_motion == "own" else settings
    ets_settings: Mapping = feedback  # what the ETS results at hand were computed with
    counters = {"reused": set(), "computed": set(), "within_tolerance": set(), "task_s": {}}

    # -- traffic + profiles + onboard, with feedback ---------------------------------------
    # Each round's per-movement tasks start while its SUMO run still goes on, as the traces of
    # finished movements appear: the ETS movements' profiles and simulations in every round,
    # and in the last round allowed also every movement's conventional run (the twins).
    imposed: dict = {}
    not_before: dict[str, float] = {}
    request_from: dict[str, float] = {}
    previous_release: dict[str, float] | None = None
    previous_release_rel: dict[str, float] = {}
    feedback_stats: dict[str, float] = {}
    history: list[dict] = []  # per round: what the traffic and the ETS movements gave
    residual = math.inf
    ets_results: dict[str, dict] = {}
    twin_results: dict[str, dict] | None = None
    ets_digest: dict[str, dict] = {}  # the trace digest each ETS result stands for
    traces: dict = {}
    rounds_run = 0
    traffic_summary: dict = {}
    network_digest = _network_digest(config.airport)
    with cf.ThreadPoolExecutor(1) as traffic_thread:
        for rnd in range(config.feedback_rounds + 1):
            t0 = time.perf_counter()
            # each round's traffic, profiles and onboard runs replace the previous round's: so
            # do their failures (a movement stuck in round 0 may complete in round 1, and back)
            store.clear_failures(keep_stages=("schedule",))
            folder = store.path("traffic", f"round_{rnd}")
            round_key = input_key(
                {
                    "airport": config.airport,
                    "network": network_digest,
                    "model": model_digest(),
                    "seed": config.seed,
                    "movements": [dataclasses.asdict(m) for m in movements],
                    "imposed": {
                        k: [
                            np.round(v.s_m, 2).tolist(),
                            np.round(v.v_mps, 3).tolist(),
                            v.planned_start_s,
                        ]
                        for k, v in sorted(imposed.items())
                    },
                    "not_before": sorted(not_before.items()),
                    "request_from": sorted(request_from.items()),
                    "rules": sorted(config.traffic_rules.items()),
                }
            )
            done_file = folder / "summary.json"
            cached = None
            if done_file.is_file():
                try:
                    cached = json.loads(done_file.read_text())
                except json.JSONDecodeError:
                    cached = None
            traffic: cf.Future | None = None
            traffic_done = [t0]
            if cached is not None and cached.get("key") == round_key:
                traffic_summary = cached["summary"]
                store.log.info("traffic round %d reused", rnd)
            else:
                if folder.exists():
                    for p in (folder / "traces").glob("*.parquet"):
                        p.unlink()
                if progress:
                    print(
                        f"traffic round {rnd}: {len(movements)} movements in SUMO ...", flush=True
                    )
                traffic = traffic_thread.submit(
                    run_traffic_round,
                    config.airport,
                    movements,
                    config.seed,
                    imposed,
                    folder,
                    not_before=not_before,
                    request_from=request_from,
                    rules=config.traffic_rules,
                    scheduler=config.scheduler,
                    workers=config.workers,
                )
                traffic.add_done_callback(
                    lambda _f, done=traffic_done: done.append(time.perf_counter())
                )
            last_round = rnd == config.feedback_rounds
            round_settings = final if last_round else feedback
            counters["within_tolerance"] = set()
            # (a result of the holds alone stands for one with the traffic's waits where the
            # movement has none: the digests compare the minimum times themselves)
            previous_results, previous_digest = ets_results, dict(ets_digest)
            arrived: dict = {}
            jobs = _round_jobs(
                _arriving_traces(folder / "traces", traffic, arrived),
                round_settings,
                masses,
                previous_results,
                previous_digest,
                ets_digest,
                config.feedback_tol_s,
                twins=last_round,
            )
            n_ets = sum(1 for m in movements if m.ets)
            totals = (
                {"ets": n_ets, "conventional": len(movements)} if last_round else {"ets": n_ets}
            )
            results, finished = _run_movements(store, jobs, totals, config, progress, counters)
            if traffic is not None:
                traffic_summary = traffic.result()
                atomic_write_text(
                    done_file,
                    json.dumps(
                        {
                            "key": round_key,
                            "summary": traffic_summary,
                            "not_before": not_before,
                            "request_from": request_from,
                        },
                        indent=1,
                    ),
                )
            traces = _round_traces(folder / "traces", arrived)
            for f in traffic_summary.get("failed", []):
                store.record_failure("traffic", f.get("key") or f["flight"], f["reason"])
            t_traffic = traffic_done[-1]
            clock.add("traffic", t_traffic - t0)
            t_ets = max(finished.get("ets", t_traffic), t_traffic)
            clock.add("profile_onboard", t_ets - t_traffic)
            ets_results = results["ets"]
            ets_settings = round_settings
            if last_round:
                twin_results = results["conventional"]
                clock.add("twins", max(finished.get("conventional", t_ets), t_ets) - t_ets)
            rounds_run = rnd + 1

            release = release_times(traces)
            release_rel = release_times(traces, relative=True)
            history.append(_round_record(rnd, traffic_summary, ets_results))
            if previous_release is not None:
                residual = feedback_residual_s(previous_release, release)
                changes = feedback_changes_s(previous_release, release)
                changes_rel = feedback_changes_s(previous_release_rel, release_rel)
                moved_holds, moved_movements = feedback_moved(
                    previous_release, release, config.feedback_tol_s
                )
                feedback_stats = {
                    # over the holds both rounds have (the residual is infinite when a
                    # movement completes in one round and not in the other)
                    "feedback_residual_common_s": _percentile(changes, 100),
                    "feedback_holds_changed": len(set(previous_release) ^ set(release)),
                    "feedback_residual_p95_s": _percentile(changes, 95),
                    "feedback_residual_relative_s": _percentile(changes_rel, 100),
                    "feedback_residual_relative_p95_s": _percentile(changes_rel, 95),
                    # holds (and their movements) that moved by the tolerance or more, of the
                    # holds both rounds have
                    "feedback_holds_moved": moved_holds,
                    "feedback_holds_compared": int(changes.size),
                    "feedback_movements_moved": moved_movements,
                }
                history[-1].update(
                    residual_s=residual if math.isfinite(residual) else None,
                    **{k[len("feedback_") :]: v for k, v in feedback_stats.items()},
                )
                store.log.info(
                    "feedback round %d: residual %.2f s (p95 %.2f s; relative to each "
                    "movement's start: max %.2f s, p95 %.2f s); %d of %d holds (of %d "
                    "movements) moved by %.2f s or more",
                    rnd,
                    residual,
                    feedback_stats["feedback_residual_p95_s"],
                    feedback_stats["feedback_residual_relative_s"],
                    feedback_stats["feedback_residual_relative_p95_s"],
                    moved_holds,
                    feedback_stats["feedback_holds_compared"],
                    moved_movements,
                    config.feedback_tol_s,
                )
                if residual < config.feedback_tol_s:
                    break  # converged: this round's traces and ETS results stand
            previous_release, previous_release_rel = release, release_rel
            if last_round:
                break
            if config.feedback_keep_plan and rnd == 0:
                # the plan is round 0's, SUMO's own day, in every feedback round: a plan taken
                # from the round before only ever moved starts later, each round's delays
                # carried into the next (the full day's second feedback round: mean gate hold
                # 5,143 s against 3,586 s with round 0's, residual 18,923 s against 15,455 s)
                not_before = {
                    k: float(tr.start_s) for k, tr in traces.items() if tr.kind == "departure"
                }
                request_from = {
                    k: float(tr.requested_s)
                    for k, tr in traces.items()
                    if tr.kind == "departure" and tr.requested_s is not None
                }
            imposed = {}
            for k, rec in ets_results.items():
                # planned: this round's start of the movement (the traffic it met)
                keep = config.feedback_keep_plan and k in traces
                try:
                    imposed[k] = imposed_motion(rec, traces[k].start_s if keep else None)
                except EtaxiError as exc:
                    store.log.warning("no feedback motion for %s: %s", k, exc)

    # -- the final ETS runs, where the round that converged planned with the holds only ----
    if ets_settings != final:
        t0 = time.perf_counter()
        jobs = (
            (
                "ets",
                k,
                (tr, final, masses[k]),
                _ets_key(_trace_digest(tr, final), final, masses[k]),
                None,
            )
            for k, tr in sorted(traces.items())
            if tr.ets and k in masses
        )
        n_ets = sum(1 for tr in traces.values() if tr.ets)
        results, _ = _run_movements(store, jobs, {"ets": n_ets}, config, progress, counters)
        ets_results, ets_settings = results["ets"], final
        clock.add("profile_onboard", time.perf_counter() - t0)

    # -- conventional runs and twins on the final traces (unless run with the last round) --
    if twin_results is None:
        t0 = time.perf_counter()
        jobs = (
            ("conventional", k, (tr, settings, masses[k]), _twin_key(tr, masses[k]), None)
            for k, tr in sorted(
                traces.items(), key=lambda kv: (-float(getattr(kv[1], "length_m", 0.0)), kv[0])
            )
        )
        results, _ = _run_movements(
            store, jobs, {"conventional": len(traces)}, config, progress, counters
        )
        twin_results = results["conventional"]
        clock.add("twins", time.perf_counter() - t0)

    # -- fleet: inventory, penalty, costs --------------------------------------------------
    t0 = time.perf_counter()
    inventory = build_inventory(traces, by_key, ets_results, twin_results, store, config)
    clock.add("fleet", time.perf_counter() - t0)

    # -- report ----------------------------------------------------------------------------
    t0 = time.perf_counter()
    summary = _summary(
        config,
        movements,
        schedule,
        traffic_summary,
        inventory,
        store,
        counters,
        rounds_run,
        residual,
        clock,
        {**feedback_stats, "feedback_history": history},
    )
    if config.report:
        try:
            write_day_report(store, inventory, traces, ets_results, twin_results, summary)
        except Exception as exc:  # the numbers are written; a report failure is reported
            store.record_failure("report", "day", f"{type(exc).__name__}: {exc}")
    clock.add("report", time.perf_counter() - t0)
    summary["profile_solver_time_s"] = float(
        sum(r["profile"].get("solver_time_s") or 0.0 for r in ets_results.values())
    )
    summary["profile_solves"] = int(
        sum(r["profile"].get("solves") or 0 for r in ets_results.values())
    )
    summary["onboard_sim_wall_time_s"] = float(
        sum(r["onboard"]["summary"].get("wall_time_s") or 0.0 for r in ets_results.values())
        + sum(r["summary"].get("wall_time_s") or 0.0 for r in twin_results.values())
    )
    summary["failed"] = store.failures()
    summary["stage_wall_time_s"] = {k: clock.stages.get(k, 0.0) for k in STAGES}
    # the stages overlap (tasks run while SUMO does): their tasks' own time, summed over the
    # workers, over every round of this run [s]
    summary["task_time_s"] = {
        "profile_onboard": counters["task_s"].get("ets", 0.0),
        "twins": counters["task_s"].get("conventional", 0.0),
    }
    summary["wall_time_s"] = time.perf_counter() - t_start
    atomic_write_text(store.path("summary.json"), json.dumps(summary, indent=2, default=str))
    store.log.info("day run finished in %.1f s", summary["wall_time_s"])
    return summary


def build_inventory(traces, by_key, ets_results, twin_results, store, config):
    """The day's :class:`~etaxi_cosim.fleet.inventory.MovementResult` list (with costs)."""
    from .fleet.economics import load_prices
    from .fleet.flight_penalty import load_ets_mass_kg, load_fit
    from .fleet.inventory import GroundRun, MovementResult, with_costs

    fits: dict = {}

    def fit_for(actype: str):
        if actype not in fits:
            fits[actype] = load_fit(actype)
        return fits[actype]

    results = []
    for key in sorted(traces):
        tr = traces[key]
        m = by_key[key]
        twin = twin_results.get(key)
        if twin is None:
            continue  # failure already recorded
        ets_rec = ets_results.get(key) if tr.ets else None
        if tr.ets and ets_rec is None:
            continue  # failed ETS movement: recorded; no like-for-like balance
        ets_run = GroundRun(**ets_rec["onboard"]["ground_run"]) if ets_rec else None
        ets_mass = load_ets_mass_kg(tr.ets)[1] if tr.ets else 0.0
        results.append(
            MovementResult(
                flight=key,
                aircraft_type=tr.aircraft_type,
                kind=tr.kind,
                conventional=GroundRun(**twin["ground_run"]),
                ets=ets_run,
                ets_variant=tr.ets or "",
                flight_length_nm=m.flight_length_nm,
                flight_time_s=float(fit_for(tr.aircraft_type).flight_time_s(m.flight_length_nm)),
                ets_mass_kg=ets_mass,
            )
        )
    prices = load_prices(config.prices) if config.prices else load_prices()
    try:
        return with_costs(results, prices, fit_for)
    except EtaxiError as exc:
        store.record_failure("fleet", "day", str(exc))
        return results


def _summary(
    config,
    movements,
    schedule,
    traffic,
    inventory,
    store,
    counters,
    rounds,
    residual,
    clock,
    feedback_stats,
):
    from .fleet.inventory import day_summary, to_frame, write_inventory

    df = to_frame(inventory)
    files = write_inventory(inventory, store.path("inventory"))
    fleet = day_summary(df)
    return {
        "airport": config.airport,
        "schedule": str(config.schedule),
        "movements": len(movements),
        "schedule_rows_skipped": len(schedule.errors),
        "ets_movements": sum(1 for m in movements if m.ets),
        "completed": len(inventory),
        "reused_movements": len(counters["reused"] - counters["computed"]),
        "computed_movements": len(counters["computed"]),
        # ETS results of the last round kept from the round before (minimum times within
        # the feedback tolerance)
        "feedback_kept_movements": len(counters["within_tolerance"]),
        "traffic": {
            k: traffic.get(k)
            for k in (
                "completed",
                "teleports",
                "collisions",
                "standstills",
                "gridlock_at_s",
                "taxi_time_median_s",
                "taxi_time_p95_s",
                "hold_delay_mean_s",
                "gate_hold_mean_s",
                "reservation_wait_total_s",
                "reservation_wait_top_s",
                "metered_departures",
                "metering_wait_total_s",
            )
        },
        "ground_fuel_kg": fleet["ground_fuel_kg"],
        "all_movements_ground_fuel_kg": fleet["all_movements_ground_fuel_kg"],
        "flight_penalty_fuel_kg": fleet["flight_penalty_fuel_kg"],
        "block_fuel_balance_kg": fleet["block_fuel_balance_kg"],
        "emissions_kg": fleet["emissions_kg"],
        "cost_balance_usd": fleet["cost_balance_usd"],
        "cost_balance_payload_reduction_usd": fleet["cost_balance_payload_reduction_usd"],
        "feedback_rounds": rounds,
        "feedback_keep_plan": config.feedback_keep_plan,
        "traffic_rules": dict(config.traffic_rules),  # beyond the traffic layer's defaults
        "feedback_residual_s": None if not math.isfinite(residual) else residual,
        "feedback_converged": bool(math.isfinite(residual) and residual < config.feedback_tol_s),
        # the spread of the changes: absolute (p95), and relative to each movement's start
        **feedback_stats,
        "overheat_events": fleet["overheat_events"],
        "max_coil_temp_c": fleet["max_coil_temp_c"],
        "inventory_files": {k: str(Path(v).relative_to(store.root)) for k, v in files.items()},
    }


def write_day_report(store, inventory, traces, ets_results, twin_results, summary) -> Path:
    """``index.html`` of the day (see :mod:`etaxi_cosim.day_report`)."""
    from .day_report import write_day_report as _write

    return _write(store.root, inventory, traces, ets_results, twin_results, summary)
