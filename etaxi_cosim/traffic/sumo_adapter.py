"""The one module that talks to SUMO (through ``libsumo``).

Everything SUMO returns leaves here as SI numbers, numpy arrays or plain tuples; every SUMO
failure leaves as :class:`~etaxi_cosim.errors.SimulationError` (no ``-1`` sentinels, no
``sys.exit``). ``libsumo`` is a single global instance per process: a :class:`Sumo` session is
a context manager, and only one may be open at a time in a process (a day run that wants
parallel simulations uses processes).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import InputError, SimulationError
from .vehicle_types import AircraftVehicle

_LOCK = threading.Lock()
_OPEN = False


def _libsumo():
    try:
        import libsumo
    except ImportError as exc:  # pragma: no cover - dependency of the package
        raise SimulationError(f"libsumo is not installed: {exc}") from exc
    return libsumo


class _sumo_errors:  # noqa: N801 - used like a function: ``with _sumo_errors(what):``
    """Turn libsumo's exceptions into :class:`SimulationError` naming ``what``.

    A class rather than a generator context manager: the traffic loop enters it about twenty
    times per aircraft and second, where contextlib's machinery cost some 5 % of a round."""

    __slots__ = ("what",)

    def __init__(self, what: str) -> None:
        self.what = what

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind, exc, tb) -> bool:
        if kind is None:
            return False
        ls = _libsumo()
        if isinstance(exc, ls.TraCIException):
            raise SimulationError(f"SUMO: {self.what}: {exc}") from None
        if isinstance(exc, ls.FatalTraCIError):
            raise SimulationError(f"SUMO fatal error: {self.what}: {exc}") from None
        return False


@dataclass(frozen=True)
class SumoOptions:
    """Options of a SUMO session.

    Attributes
    ----------
    step_length_s : float
        Simulation step [s].
    seed : int
        SUMO's random seed (the model is deterministic for a seed).
    fcd_file : Path, optional
        Write SUMO's floating-car-data output here (``.xml.gz`` compresses) for replay.
    fcd_period_s : float
        Sampling period of the fcd output [s].
    collision_check_junctions : bool
        Also detect collisions on junction (internal) lanes.
    junction_blocker_s : float
        A vehicle standing in a junction this long no longer blocks others' entry (SUMO's
        ``--ignore-junction-blocker``): resolves junction gridlocks; -1 never.
    extra : tuple of str
        Further SUMO command-line options.
    """

    step_length_s: float = 1.0
    seed: int = 0
    fcd_file: Path | None = None
    fcd_period_s: float = 5.0
    collision_check_junctions: bool = True
    junction_blocker_s: float = 60.0
    extra: tuple[str, ...] = ()


class VehicleState(NamedTuple):
    """State of one vehicle after a step (SI units; angle as math heading [rad], x east).

    A named tuple: one is built per vehicle and step, and a tuple builds fastest."""

    edge: str
    lane_pos_m: float
    speed_mps: float
    distance_m: float
    x_m: float
    y_m: float
    heading_rad: float
    stopped: bool
    route_index: int


@dataclass(frozen=True)
class Collision:
    """A collision SUMO detected (``kind``: SUMO's collision type)."""

    time_s: float
    collider: str
    victim: str
    kind: str
    lane: str
    pos_m: float


@dataclass
class StepEvents:
    """What happened in the last step(s)."""

    departed: list[str] = field(default_factory=list)
    arrived: list[str] = field(default_factory=list)
    teleports: list[str] = field(default_factory=list)
    collisions: list[Collision] = field(default_factory=list)


def _sumo_binary() -> str:
    try:
        import sumo  # the eclipse-sumo wheel

        return str(Path(sumo.SUMO_HOME) / "bin" / "sumo")
    except ImportError:  # pragma: no cover
        return "sumo"


class Sumo:
    """A libsumo session over one network.

    Parameters
    ----------
    net_file : Path
        SUMO ``.net.xml``.
    options : SumoOptions

    Examples
    --------
    >>> with Sumo(net) as sumo:  # doctest: +SKIP
    ...     sumo.add_route("r", ["e1", "e2"])
    """

    def __init__(self, net_file: str | Path, options: SumoOptions | None = None) -> None:
        self.net_file = Path(net_file)
        self.options = options or SumoOptions()
        self._ls = None
        self._vars: tuple[int, ...] = ()
        self.teleports = 0
        self.collisions: list[Collision] = []
        #: SUMO's own stepping: calls of ``simulationStep`` and their wall time [s]
        self.steps = 0
        self.step_time_s = 0.0

    # -- session -------------------------------------------------------------------------
    def command(self) -> list[str]:
        """The SUMO command line of this session."""
        o = self.options
        cmd = [
            _sumo_binary(),
            "-n",
            str(self.net_file),
            "--step-length",
            f"{o.step_length_s:g}",
            "--seed",
            str(int(o.seed)),
            "--time-to-teleport",
            "-1",  # never teleport a waiting aircraft: a standstill is reported instead
            "--time-to-teleport.highways",
            "-1",
            "--collision.action",
            "warn",
            "--collision.check-junctions",
            "true" if o.collision_check_junctions else "false",
            "--ignore-junction-blocker",
            f"{o.junction_blocker_s:g}",
            "--collision.mingap-factor",
            "0",  # a collision is physical overlap, not a min-gap violation
            "--ignore-route-errors",
            "false",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
            "--default.speeddev",
            "0",
            "--default.action-step-length",
            f"{o.step_length_s:g}",
            "--begin",
            "0",
        ]
        if o.fcd_file is not None:
            cmd += ["--fcd-output", str(o.fcd_file), "--device.fcd.period", f"{o.fcd_period_s:g}"]
        for name, path in (("network file", self.net_file), ("fcd output file", o.fcd_file)):
            if path is not None and "," in str(path):
                # SUMO reads a file option as a comma-separated list
                raise InputError(
                    f"SUMO cannot use a path with a comma as its {name}: {path} "
                    "(choose an output folder without a comma)",
                    field=name,
                )
        return cmd + list(o.extra)

    def start(self) -> Sumo:
        global _OPEN
        if not self.net_file.is_file():
            raise SimulationError(f"SUMO network not found: {self.net_file}")
        with _LOCK:
            if _OPEN:
                raise SimulationError("a SUMO session is already open in this process (libsumo)")
            ls = _libsumo()
            with _sumo_errors(f"start on {self.net_file.name}"):
                ls.start(self.command())
            _OPEN = True
        self._ls = ls
        c = ls.constants
        self._vars = (
            c.VAR_ROAD_ID,
            c.VAR_LANEPOSITION,
            c.VAR_SPEED,
            c.VAR_DISTANCE,
            c.VAR_POSITION,
            c.VAR_ANGLE,
            c.VAR_STOPSTATE,
            c.VAR_ROUTE_INDEX,
        )
        return self

    def close(self) -> None:
        global _OPEN
        if self._ls is None:
            return
        with _LOCK:
            try:
                self._ls.close()
            except Exception:  # noqa: BLE001 - closing a broken session must not mask the error
                pass
            _OPEN = False
            self._ls = None

    def __enter__(self) -> Sumo:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def ls(self):
        if self._ls is None:
            raise SimulationError("SUMO session is not started")
        return self._ls

    # -- time ----------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self.ls.simulation.getTime())

    def step(self, until_s: float | None = None) -> StepEvents:
        """Advance one step, or to ``until_s``; return departures, arrivals, teleports, collisions.

        When advancing several steps at once, events of the intermediate steps are not reported
        except SUMO's own counters (teleports); use it only when no vehicle is in the network.
        """
        ls = self.ls
        with _sumo_errors("simulation step"):
            t0 = time.perf_counter()
            ls.simulationStep(0.0 if until_s is None else float(until_s))
            self.step_time_s += time.perf_counter() - t0
            self.steps += 1
            ev = StepEvents(
                departed=list(ls.simulation.getDepartedIDList()),
                arrived=list(ls.simulation.getArrivedIDList()),
                teleports=list(ls.simulation.getStartingTeleportIDList()),
            )
            cols = ls.simulation.getCollisions()
        t = self.time_s
        for c in cols:
            ev.collisions.append(Collision(t, c.collider, c.victim, c.type, c.lane, float(c.pos)))
        self.teleports += len(ev.teleports)
        self.collisions.extend(ev.collisions)
        return ev

    # -- network -------------------------------------------------------------------------
    def edge_ids(self, internal: bool = False) -> list[str]:
        """Normal edges (with ``internal``: the junctions' internal edges, ``:node_i``, too)."""
        with _sumo_errors("edge list"):
            return [e for e in self.ls.edge.getIDList() if internal or not e.startswith(":")]

    def lane_ids(self) -> list[str]:
        with _sumo_errors("lane list"):
            return list(self.ls.lane.getIDList())

    def lane_shape(self, lane: str) -> np.ndarray:
        """Lane centre line, shape (n, 2) [m]."""
        with _sumo_errors(f"shape of lane {lane}"):
            return np.asarray(self.ls.lane.getShape(lane), dtype=float).reshape(-1, 2)

    def lane_length_m(self, lane: str) -> float:
        with _sumo_errors(f"length of lane {lane}"):
            return float(self.ls.lane.getLength(lane))

    def lane_links(self, lane: str) -> list[tuple[str, str]]:
        """Connections leaving ``lane``: (next lane, internal via lane or "")."""
        with _sumo_errors(f"links of lane {lane}"):
            return [(lk[0], lk[4]) for lk in self.ls.lane.getLinks(lane)]

    def set_lane_max_speed(self, lane: str, speed_mps: float) -> None:
        with _sumo_errors(f"speed of lane {lane}"):
            self.ls.lane.setMaxSpeed(lane, float(speed_mps))

    def edge_nodes(self, edge: str) -> tuple[str, str]:
        """(from junction, to junction) of an edge."""
        with _sumo_errors(f"junctions of edge {edge}"):
            return self.ls.edge.getFromJunction(edge), self.ls.edge.getToJunction(edge)

    # -- vehicles ------------------------------------------------------------------------
    def add_vehicle_type(self, vt: AircraftVehicle) -> None:
        """Create the SUMO vehicle type of class ``aircraft`` for ``vt``."""
        ls = self.ls
        t = vt.type_id
        with _sumo_errors(f"vehicle type {t}"):
            ls.vehicletype.copy("DEFAULT_VEHTYPE", t)
            ls.vehicletype.setVehicleClass(t, "aircraft")
            ls.vehicletype.setShapeClass(t, "aircraft")
            ls.vehicletype.setLength(t, vt.length_m)
            ls.vehicletype.setWidth(t, vt.width_m)
            ls.vehicletype.setAccel(t, vt.accel_mps2)
            ls.vehicletype.setDecel(t, vt.decel_mps2)
            ls.vehicletype.setEmergencyDecel(t, vt.emergency_decel_mps2)
            ls.vehicletype.setApparentDecel(t, vt.decel_mps2)
            ls.vehicletype.setMaxSpeed(t, vt.max_speed_mps)
            ls.vehicletype.setMinGap(t, vt.min_gap_m)
            ls.vehicletype.setImperfection(t, 0.0)
            ls.vehicletype.setTau(t, 1.0)
            ls.vehicletype.setSpeedFactor(t, 1.0)
            ls.vehicletype.setSpeedDeviation(t, 0.0)

    def add_route(self, route_id: str, edges: Sequence[str]) -> None:
        with _sumo_errors(f"route {route_id}"):
            self.ls.route.add(route_id, list(edges))

    def add_vehicle(
        self,
        veh_id: str,
        route_id: str,
        type_id: str,
        *,
        depart_pos_m: float = 0.0,
        depart_speed_mps: float | str = 0.0,
        arrival_pos_m: float | None = None,
    ) -> None:
        """Insert a vehicle now at ``depart_pos_m`` of its route's first edge (front position)."""
        kw = {}
        if arrival_pos_m is not None:
            kw["arrivalPos"] = f"{arrival_pos_m:.2f}"
        with _sumo_errors(f"add vehicle {veh_id}"):
            self.ls.vehicle.add(
                veh_id,
                route_id,
                typeID=type_id,
                depart="now",
                departLane="first",
                departPos=f"{depart_pos_m:.2f}",
                departSpeed=depart_speed_mps
                if isinstance(depart_speed_mps, str)
                else f"{depart_speed_mps:.2f}",
                **kw,
            )
            self.ls.vehicle.subscribe(veh_id, self._vars)

    def set_hold(
        self, veh_id: str, edge: str, pos_m: float, duration_s: float | None = None
    ) -> None:
        """Stop ``veh_id`` at ``pos_m`` of ``edge``: until :meth:`release`, or for ``duration_s``."""
        d = 1e7 if duration_s is None else float(duration_s)
        with _sumo_errors(f"stop of {veh_id} on {edge} at {pos_m:.1f} m"):
            self.ls.vehicle.setStop(veh_id, edge, pos=float(pos_m), laneIndex=0, duration=d)

    def release(self, veh_id: str) -> None:
        """Let a vehicle that is stopped at a hold go on."""
        with _sumo_errors(f"resume {veh_id}"):
            self.ls.vehicle.resume(veh_id)

    def cancel_stop_on(self, veh_id: str, edge: str) -> bool:
        """Drop the vehicle's next stop on ``edge`` (it has not reached it): it drives on
        through. False: it has no stop there (none was set, e.g. a hold on a pushback leg,
        where no stop is set; the next stop elsewhere is left alone)."""
        with _sumo_errors(f"cancel the stop of {veh_id} on {edge}"):
            for k, stop in enumerate(self.ls.vehicle.getStops(veh_id, 16)):
                if stop.lane.rsplit("_", 1)[0] == edge:
                    self.ls.vehicle.replaceStop(veh_id, k, "")
                    return True
        return False

    def set_speed(self, veh_id: str, speed_mps: float) -> None:
        """Impose a speed (keeps SUMO's safe-gap checks); a negative value hands back control."""
        with _sumo_errors(f"speed of {veh_id}"):
            self.ls.vehicle.setSpeed(veh_id, float(speed_mps))

    def leader(self, veh_id: str, dist_m: float = 200.0) -> tuple[str, float] | None:
        """The vehicle ahead within ``dist_m`` and the gap to it [m], or None."""
        with _sumo_errors(f"leader of {veh_id}"):
            r = self.ls.vehicle.getLeader(veh_id, float(dist_m))
        if not r or not r[0]:
            return None
        return r[0], float(r[1])

    def speed_mps(self, veh_id: str) -> float:
        with _sumo_errors(f"speed of {veh_id}"):
            return float(self.ls.vehicle.getSpeed(veh_id))

    def find_route(self, from_edge: str, to_edge: str, type_id: str = "") -> tuple[str, ...]:
        """SUMO's shortest route (current edge travel times) between two edges.

        Raises :class:`SimulationError` if there is none.
        """
        with _sumo_errors(f"route {from_edge} -> {to_edge}"):
            stage = self.ls.simulation.findRoute(from_edge, to_edge, vType=type_id)
        edges = tuple(stage.edges)
        if not edges:
            raise SimulationError(f"no route from edge {from_edge} to edge {to_edge}")
        return edges

    def set_travel_time(self, edge: str, time_s: float) -> None:
        """Travel time the router uses for ``edge`` (all day) [s]."""
        with _sumo_errors(f"travel time of {edge}"):
            self.ls.edge.adaptTraveltime(edge, float(time_s))

    def route_lanes(self, edges: Sequence[str]) -> list[str]:
        """The lanes a vehicle drives along ``edges``: lane 0 of each and the junction lanes.

        Raises :class:`SimulationError` if two consecutive edges are not connected.
        """
        out = []
        for i, e in enumerate(edges):
            lane = f"{e}_0"
            out.append(lane)
            if i + 1 == len(edges):
                break
            nxt = f"{edges[i + 1]}_0"
            via = next((v for to, v in self._links(lane) if to == nxt), None)
            if via is None:
                raise SimulationError(f"edge {e} is not connected to {edges[i + 1]}")
            guard = 0
            while via and guard < 20:  # internal lanes may chain (internal junctions)
                out.append(via)
                via = next((v for to, v in self._links(via) if to == nxt), "")
                guard += 1
        return out

    def _links(self, lane: str) -> list[tuple[str, str]]:
        cache = self.__dict__.setdefault("_link_cache", {})
        if lane not in cache:
            cache[lane] = self.lane_links(lane)
        return cache[lane]

    def remove(self, veh_id: str) -> None:
        with _sumo_errors(f"remove {veh_id}"):
            self.ls.vehicle.unsubscribe(veh_id)  # else libsumo fails the next step
            self.ls.vehicle.remove(veh_id)

    def vehicle_ids(self) -> list[str]:
        with _sumo_errors("vehicle list"):
            return list(self.ls.vehicle.getIDList())

    def vehicles_on(self, edge: str) -> list[tuple[str, float]]:
        """(vehicle, front position on its lane [m]) of the vehicles on ``edge`` now."""
        with _sumo_errors(f"vehicles on {edge}"):
            ids = self.ls.edge.getLastStepVehicleIDs(edge)
            return [(v, float(self.ls.vehicle.getLanePosition(v))) for v in ids]

    def pending_ids(self) -> list[str]:
        """Vehicles added but not yet inserted (their place was not free)."""
        with _sumo_errors("pending vehicles"):
            return list(self.ls.simulation.getPendingVehicles())

    def states(self) -> dict[str, VehicleState]:
        """States of all vehicles in the network after the last step (from subscriptions)."""
        with _sumo_errors("vehicle states"):
            raw = self.ls.vehicle.getAllSubscriptionResults()
        c = self.ls.constants
        road, pos, lane_pos, speed = c.VAR_ROAD_ID, c.VAR_POSITION, c.VAR_LANEPOSITION, c.VAR_SPEED
        dist, angle, stop, index = c.VAR_DISTANCE, c.VAR_ANGLE, c.VAR_STOPSTATE, c.VAR_ROUTE_INDEX
        out = {}
        for vid, r in raw.items():
            edge = r.get(road)
            if not edge:
                continue  # added but not yet inserted: no valid state
            x, y = r[pos]
            out[vid] = VehicleState(
                edge,
                float(r[lane_pos]),
                float(r[speed]),
                float(r[dist]),
                float(x),
                float(y),
                # SUMO's angle is in degrees clockwise from north; the heading in radians
                # counter-clockwise from east
                math.radians(90.0 - float(r[angle])),
                bool(int(r[stop]) & 1),
                int(r[index]),
            )
        return out
