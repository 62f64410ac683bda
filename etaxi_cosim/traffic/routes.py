"""Taxi routes over a SUMO airport network: shortest paths and named routes.

The routing graph is the SUMO network itself (read by :mod:`.sumonet`): one graph node per
SUMO edge, one arc per SUMO connection, weighted by the length of the internal (junction)
lanes plus the next edge's lane (plus ``RUNWAY_PENALTY_M`` for runway edges, so that taxi
routes do not use runways as taxiways where a taxiway exists). Route lengths therefore include the junction curves that
netconvert builds -- plain edge lengths alone would understate them.

Endpoints (``FROM``/``TO``):

- a **stand** name (``A16``): a departure starts at the stand on its pushback edge, an
  arrival ends at the stand on its taxi-in edge;
- a **runway designator** (``18``): as destination, the holding point before that runway
  (thesis section 7.2.1 ends taxi-out there); as origin, a runway exit of the landing
  direction at least ``MIN_EXIT_DISTANCE_M`` down the runway (the one giving the shortest
  route);
- a **holding point** id (``hp6``): ends at, or starts from, the holding position;
- a SUMO **edge** id.

A **named route** lists designators in order, e.g. ``"A16 N7 N 18"``: stand, taxiways,
runway (or ``"25L L N8 A16"`` for a taxi-in). The path must use the taxiways in that order,
each for one or more edges -- or, where a taxiway only meets the path at a junction (a
pushback ending on the junction of N11 and N), for zero length; the shortest such path is
returned.
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import networkx as nx

from ..errors import InputError, UnknownNameError
from .metadata import AirportMeta
from .sumonet import SumoNet, read_sumo_net

Point = tuple[float, float]

#: Routing cost added per runway edge entered [m]: taxi routes keep off runways unless
#: there is no other way (crossings over a runway node cost nothing extra). Lengths are
#: reported without it.
RUNWAY_PENALTY_M = 2000.0
#: A landing aircraft vacates no earlier than this far from the landing threshold [m]
#: (assumed: A320 landing distance to taxi speed ~1,000-1,500 m); where a runway has no exit
#: that far, all its exits are used.
MIN_EXIT_DISTANCE_M = 1000.0


@dataclass(frozen=True)
class Endpoint:
    """A resolved route end: candidate edges and the position on them [m]."""

    token: str
    kind: str  # stand | runway | hold | edge
    edges: tuple[str, ...]
    # position on the edge: 0 = lane start, None = lane end
    at_end: bool


@dataclass(frozen=True)
class Route:
    """A taxi route on the SUMO network.

    ``edges`` are SUMO edge ids in driving order; ``start_pos_m``/``end_pos_m`` the
    positions on the first and last lane; ``length_m`` the driven length including the
    junction curves; ``polyline`` the driven centreline (lanes and internal lanes);
    ``taxiways`` the designators in order (repeats collapsed); ``holds`` the holding
    points whose position the route passes or ends at.
    """

    origin: str
    destination: str
    edges: tuple[str, ...]
    start_pos_m: float
    end_pos_m: float
    length_m: float
    polyline: tuple[Point, ...]
    taxiways: tuple[str, ...]
    holds: tuple[str, ...]

    @property
    def designators(self) -> str:
        return " ".join(self.taxiways)


class RouteNetwork:
    """Routing over one airport: metadata + SUMO net."""

    def __init__(self, meta: AirportMeta, net: SumoNet | None = None) -> None:
        self.meta = meta
        self.net = net if net is not None else read_sumo_net(meta.net_path)
        self.succ = self.net.successors()
        g = nx.DiGraph()
        for e in self.net.edges.values():
            g.add_node(e.id)
        runway_edges = {k for k, v in meta.edges.items() if v.kind == "runway"}
        for c in self.net.connections:
            length = c.via_length_m + self.net.edges[c.to_edge].length_m
            cost = length + (RUNWAY_PENALTY_M if c.to_edge in runway_edges else 0.0)
            if (
                not g.has_edge(c.from_edge, c.to_edge)
                or g.edges[c.from_edge, c.to_edge]["length"] > length
            ):
                g.add_edge(c.from_edge, c.to_edge, weight=cost, length=length, via=c.via)
        self.graph = g
        self.hold_by_edge = {h.edge: h.id for h in meta.holding_points.values()}
        self.taxiway_names = {e.taxiway for e in meta.edges.values() if e.taxiway}
        self.node_taxiways: dict[str, set[str]] = {}
        for e in self.net.edges.values():
            em = meta.edges.get(e.id)
            if em is None or not em.taxiway:
                continue
            for node in (e.from_node, e.to_node):
                self.node_taxiways.setdefault(node, set()).add(em.taxiway)

    # ---------------------------------------------------------------- endpoints
    def endpoint(self, token: str, as_origin: bool) -> Endpoint:
        m = self.meta
        if token in m.stands:
            st = m.stands[token]
            if as_origin:
                return Endpoint(token, "stand", (st.departure_edge,), at_end=False)
            return Endpoint(token, "stand", (st.arrival_edge,), at_end=True)
        if token in m.holding_points:
            h = m.holding_points[token]
            return Endpoint(token, "hold", (h.edge,), at_end=True)
        for rw in m.runways.values():
            if token in rw.designators:
                if as_origin:
                    exits = rw.exits[token]
                    usable = [e for e in exits if e.distance_m >= MIN_EXIT_DISTANCE_M] or list(
                        exits
                    )
                    edges = tuple(e.edge for e in usable)
                    return Endpoint(token, "runway", edges, at_end=False)
                holds = [h for h in m.holding_points.values() if h.runway == rw.name]
                return Endpoint(token, "runway", tuple(h.edge for h in holds), at_end=True)
        if token in self.net.edges:
            return Endpoint(token, "edge", (token,), at_end=not as_origin)
        raise UnknownNameError(
            f"unknown stand, runway, holding point or edge {token!r} at {m.icao}", field="route"
        )

    # ---------------------------------------------------------------- building routes
    def _route_from_edges(self, origin: Endpoint, dest: Endpoint, edges: list[str]) -> Route:
        net = self.net
        first = net.edges[edges[0]]
        last = net.edges[edges[-1]]
        start = first.length_m if origin.at_end else 0.0
        end = last.length_m if dest.at_end or len(edges) > 1 or not origin.at_end else 0.0
        if len(edges) == 1:
            length = max(end - start, 0.0)
        else:
            length = (first.length_m - start) + end
            for a, b in itertools.pairwise(edges):
                data = self.graph.edges[a, b]
                length += data["length"] - net.edges[b].length_m
            for e in edges[1:-1]:
                length += net.edges[e].length_m
        poly: list[Point] = []

        def extend(pts):
            for p in pts:
                if not poly or poly[-1] != p:
                    poly.append(p)

        for i, e in enumerate(edges):
            shape = net.edges[e].shape
            if i == 0 and origin.at_end:
                shape = shape[-1:]
            extend(shape)
            if i + 1 < len(edges):
                for v in self.graph.edges[e, edges[i + 1]]["via"]:
                    extend(net.internal[v][1])
        # designators in order; the stand legs are named by their stands
        lead = (
            set(self.meta.stands[origin.token].pushback_edges) if origin.kind == "stand" else set()
        )
        tail = set(self.meta.stands[dest.token].taxi_in_edges) if dest.kind == "stand" else set()
        taxiways: list[str] = []
        for k, e in enumerate(edges):
            em = self.meta.edges.get(e)
            name = em.taxiway if em else ""
            if origin.kind == "stand" and (k == 0 or e in lead):
                name = origin.token
            elif dest.kind == "stand" and (k == len(edges) - 1 or e in tail):
                name = dest.token
            if name and (not taxiways or taxiways[-1] != name):
                taxiways.append(name)
        holds = tuple(
            self.hold_by_edge[e]
            for k, e in enumerate(edges)
            if e in self.hold_by_edge and (k > 0 or not origin.at_end)
        )
        return Route(
            origin.token,
            dest.token,
            tuple(edges),
            start,
            end,
            length,
            tuple(poly),
            tuple(taxiways),
            holds,
        )

    def shortest(self, origin: str, destination: str) -> Route:
        """Shortest route between two endpoints (see module docstring)."""
        o = self.endpoint(origin, as_origin=True)
        d = self.endpoint(destination, as_origin=False)
        best: tuple[float, list[str]] | None = None
        targets = set(d.edges)
        # one Dijkstra from all candidate origins (runway exits) at once
        costs, paths = nx.multi_source_dijkstra(self.graph, set(o.edges), weight="weight")
        for t in sorted(targets):
            if t in costs and (best is None or costs[t] < best[0]):
                best = (costs[t], paths[t])
        if best is None:
            raise InputError(
                f"no route from {origin} to {destination} at {self.meta.icao}", field="route"
            )
        return self._route_from_edges(o, d, best[1])

    def named(self, text: str) -> Route:
        """The shortest route using the designators of ``text`` in order."""
        tokens = text.split()
        if len(tokens) < 2:
            raise InputError(
                f"named route {text!r} needs at least an origin and a destination",
                field="route",
            )
        unknown = []
        try:
            o = self.endpoint(tokens[0], as_origin=True)
        except UnknownNameError:
            unknown.append(tokens[0])
            o = None
        try:
            d = self.endpoint(tokens[-1], as_origin=False)
        except UnknownNameError:
            unknown.append(tokens[-1])
            d = None
        mids = tokens[1:-1]
        unknown[1:1] = [t for t in mids if t not in self.taxiway_names]
        if unknown:
            raise UnknownNameError(
                f"named route {text!r}: unknown {', '.join(repr(t) for t in unknown)} "
                f"(not a stand, taxiway or runway of {self.meta.icao})",
                field="route",
            )
        assert o is not None and d is not None
        if d.kind == "runway" and mids:
            # the holding point on the last named taxiway
            wanted = [
                h.edge
                for h in self.meta.holding_points.values()
                if h.edge in d.edges and h.taxiway == mids[-1]
            ]
            d = Endpoint(d.token, d.kind, tuple(wanted) or d.edges, True)
        if not mids:
            return self.shortest(tokens[0], tokens[-1])
        path = self._layered(o, d, mids)
        if path is None:
            raise InputError(
                f"named route {text!r}: no path along {' -> '.join(mids) or 'no taxiway'} "
                f"at {self.meta.icao}",
                field="route",
            )
        return self._route_from_edges(o, d, path)

    def _layered(self, o: Endpoint, d: Endpoint, mids: list[str]) -> list[str] | None:
        """Dijkstra over (edge, layer) states.

        Layer -1 is the origin's own leg (the stand's pushback edges, or the runway exit /
        hold / edge it starts on), layer k < n drives on taxiway ``mids[k]``, layer n is the
        destination stand's taxi-in leg.
        """
        meta_edges = self.meta.edges
        n = len(mids)
        lead_o: set[str] = set(o.edges)
        if o.kind == "stand":
            lead_o |= set(self.meta.stands[o.token].pushback_edges)
        lead_d: set[str] = set()
        if d.kind == "stand":
            lead_d = set(self.meta.stands[d.token].taxi_in_edges) | set(d.edges)
        targets = set(d.edges)
        final = n if d.kind == "stand" else n - 1

        node_taxiways = self.node_taxiways

        def moves(nxt: str, k: int) -> list[int]:
            em = meta_edges.get(nxt)
            tw = em.taxiway if em else None
            at = node_taxiways.get(self.net.edges[nxt].from_node, set())
            out = []
            if k == -1 and nxt in lead_o:
                out.append(-1)
            if 0 <= k < n and tw == mids[k]:
                out.append(k)
            # enter the next taxiway; taxiways that merely meet at this junction may be
            # passed with zero length (a pushback ending on the junction of two taxiways)
            j = k + 1
            while j < n:
                if tw == mids[j]:
                    out.append(j)
                    break
                if mids[j] not in at:
                    break
                j += 1
            if nxt in lead_d and (k >= n - 1 or all(m in at for m in mids[k + 1 :])):
                out.append(n)
            return out

        counter = itertools.count()
        heap: list = []
        dist: dict[tuple[str, int], float] = {}
        prev: dict[tuple[str, int], tuple[str, int] | None] = {}
        for e in o.edges:
            dist[(e, -1)] = 0.0
            prev[(e, -1)] = None
            heapq.heappush(heap, (0.0, next(counter), (e, -1)))
        while heap:
            du, _, (e, k) = heapq.heappop(heap)
            if du > dist.get((e, k), float("inf")):
                continue
            if e in targets and k == final:
                path = []
                s: tuple[str, int] | None = (e, k)
                while s is not None:
                    path.append(s[0])
                    s = prev[s]
                return path[::-1]
            for nxt, data in self.graph[e].items():
                for k2 in moves(nxt, k):
                    w = du + data["weight"]
                    if w < dist.get((nxt, k2), float("inf")):
                        dist[(nxt, k2)] = w
                        prev[(nxt, k2)] = (e, k)
                        heapq.heappush(heap, (w, next(counter), (nxt, k2)))
        return None


@lru_cache(maxsize=8)
def _cached(path: str) -> RouteNetwork:
    from .metadata import load_metadata

    return RouteNetwork(load_metadata(path))


def route_network(airport: str | Path) -> RouteNetwork:
    """A (cached) :class:`RouteNetwork` of a shipped airport code or network folder."""
    from .metadata import metadata_path

    return _cached(str(metadata_path(airport).resolve()))


#: The thesis's EDDF taxi routes (section 7.2.1): (name, designators, approx. length [m]).
THESIS_ROUTES: tuple[tuple[str, str, float], ...] = (
    ("standard taxi-out", "A16 N7 N 18", 3470.0),
    ("short taxi-out", "V166 N11 N 18", 2095.0),
    ("standard taxi-in", "25L M23 M30 L17 L N8 A16", 3345.0),
    ("short taxi-in", "25L M23 M30 L17 L N11 V166", 1780.0),
)


@dataclass(frozen=True)
class ThesisRouteResult:
    name: str
    designators: str
    thesis_length_m: float
    route: Route | None
    missing: tuple[str, ...]
    reason: str
    substitute: Route | None = None  # shortest route between the same ends, if not represented


def thesis_routes(rn: RouteNetwork) -> tuple[ThesisRouteResult, ...]:
    """Try the thesis's routes on the network; say which it cannot represent and why."""
    out = []
    for name, text, length in THESIS_ROUTES:
        tokens = text.split()
        missing = tuple(t for t in tokens[1:-1] if t not in rn.taxiway_names)
        if missing:
            try:
                sub = rn.shortest(tokens[0], tokens[-1])
            except InputError:
                sub = None
            out.append(
                ThesisRouteResult(
                    name,
                    text,
                    length,
                    None,
                    missing,
                    f"taxiways {', '.join(missing)} are not in the {rn.meta.icao} network",
                    sub,
                )
            )
            continue
        try:
            out.append(ThesisRouteResult(name, text, length, rn.named(text), (), ""))
        except InputError as exc:
            out.append(ThesisRouteResult(name, text, length, None, (), str(exc)))
    return tuple(out)
