"""Validation of a built airport network (SUMO net + metadata).

Checks, each reported with what it found:

- **consistency**: every metadata edge exists in the ``.net.xml`` with the stated lane
  length, allows vehicle class ``aircraft``; stand, holding point and runway edges exist;
  holding positions lie on their lanes;
- **departures**: every stand reaches every departure runway in use, through a holding
  point of that runway, and enters the runway edge of that direction;
- **arrivals**: from the exits of every arrival runway in use, every stand is reachable;
- **holding points**: every taxiway edge that enters a runway ends at a holding point
  (entries and crossings), and the kinds found (EHAM has crossings);
- **dangling nodes** (warning): dead-end junctions that are neither stands nor runway ends,
  telling pushback stubs (the source's ``PushBack`` nodes, stand access ends) from others;
- **gaps** (warning): dead ends within ``GAP_M`` of another part of the network that they
  do not connect to (the kind of gap a schematic groundnet has before a runway entry).

Errors fail the network (``etaxi net check`` exits 1); warnings are findings about the
source data that do not stop traffic.

Repairs applied on import (from the metadata) are listed with their reasons.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import networkx as nx

from .metadata import AirportMeta
from .routes import RouteNetwork

#: Dead ends closer than this to an unconnected part of the network are gaps [m].
GAP_M = 40.0


@dataclass
class Check:
    """One check; ``severity`` ``error`` fails the network, ``warning`` only reports."""

    name: str
    ok: bool
    detail: str
    findings: list[str] = field(default_factory=list)
    severity: str = "error"

    @property
    def status(self) -> str:
        if self.ok:
            return "ok"
        return "FAIL" if self.severity == "error" else "warn"


@dataclass
class ValidationReport:
    icao: str
    checks: list[Check]
    repairs: list[str]

    @property
    def ok(self) -> bool:
        """No error-level check failed (warnings are data findings, not failures)."""
        return all(c.ok or c.severity != "error" for c in self.checks)

    def check(self, name: str) -> Check:
        return next(c for c in self.checks if c.name == name)

    def format(self, max_findings: int = 12) -> str:
        lines = [f"{self.icao}: {'OK' if self.ok else 'PROBLEMS'}"]
        for c in self.checks:
            lines.append(f"  [{c.status}] {c.name}: {c.detail}")
            for f in c.findings[:max_findings]:
                lines.append(f"        - {f}")
            if len(c.findings) > max_findings:
                lines.append(f"        ... and {len(c.findings) - max_findings} more")
        lines.append(f"  repairs applied on import ({len(self.repairs)}):")
        for r in self.repairs:
            lines.append(f"        - {r}")
        return "\n".join(lines)


def _consistency(meta: AirportMeta, rn: RouteNetwork) -> Check:
    net = rn.net
    bad = []
    for eid, em in meta.edges.items():
        ne = net.edges.get(eid)
        if ne is None:
            bad.append(f"edge {eid} of the metadata is not in the net")
            continue
        if abs(ne.length_m - em.length_m) > 0.01:
            bad.append(f"edge {eid}: length {em.length_m} m in metadata, {ne.length_m} m in net")
        if "aircraft" not in ne.allow.split():
            bad.append(f"edge {eid} does not allow vClass aircraft")
    for eid in net.edges:
        if eid not in meta.edges:
            bad.append(f"net edge {eid} missing from the metadata")
    for st in meta.stands.values():
        for e in (*st.pushback_edges, *st.taxi_in_edges, st.departure_edge, st.arrival_edge):
            if e not in net.edges:
                bad.append(f"stand {st.name}: edge {e} not in the net")
    for h in meta.holding_points.values():
        ne = net.edges.get(h.edge)
        if ne is None:
            bad.append(f"holding point {h.id}: edge {h.edge} not in the net")
        elif not 0.0 <= h.pos_m <= ne.length_m + 0.01:
            bad.append(f"holding point {h.id}: pos {h.pos_m} m off lane of {ne.length_m} m")
    for rw in meta.runways.values():
        for d, edges in rw.edges.items():
            for e in edges:
                if e not in net.edges:
                    bad.append(f"runway {d}: edge {e} not in the net")
    return Check(
        "consistency",
        not bad,
        f"{len(meta.edges)} edges, {len(meta.stands)} stands, {len(meta.holding_points)} "
        "holding points checked against the .net.xml",
        bad,
    )


def _departures(meta: AirportMeta, rn: RouteNetwork) -> Check:
    g = rn.graph
    bad = []
    n_ok = 0
    for d in meta.runways_in_use.departure:
        rw = meta.runway(d)
        holds = [h for h in meta.holding_points.values() if h.runway == rw.name]
        # holding points from which the runway edge of direction d is entered
        entry_edges = {h.edge for h in holds if d in h.runway_edges}
        rw_edges = set(rw.edges[d])
        usable = set()
        for h in holds:
            if h.edge not in g or d not in h.runway_edges:
                continue
            reach = nx.descendants(g, h.edge)
            if h.runway_edges[d] in reach or rw_edges & reach:
                usable.add(h.edge)
        if not usable:
            bad.append(f"runway {d}: no holding point leads onto it")
            continue
        rev = g.reverse(copy=False)
        can_reach = set()
        for e in usable:
            can_reach |= nx.descendants(rev, e) | {e}
        for st in meta.stands.values():
            if st.departure_edge in can_reach:
                n_ok += 1
            else:
                bad.append(f"stand {st.name} cannot reach runway {d}")
        del entry_edges
    total = len(meta.stands) * len(meta.runways_in_use.departure)
    return Check(
        "departures",
        not bad,
        f"{n_ok}/{total} stand-runway pairs reach a holding point and the runway "
        f"(departure runways {', '.join(meta.runways_in_use.departure)})",
        bad,
    )


def _arrivals(meta: AirportMeta, rn: RouteNetwork) -> Check:
    g = rn.graph
    bad = []
    n_ok = 0
    for d in meta.runways_in_use.arrival:
        rw = meta.runway(d)
        exits = [e for e in rw.exits[d] if e.edge in g]
        reach: set[str] = set()
        for ex in exits:
            reach |= nx.descendants(g, ex.edge) | {ex.edge}
        if not exits:
            bad.append(f"runway {d}: no exits")
            continue
        for st in meta.stands.values():
            if st.arrival_edge in reach:
                n_ok += 1
            else:
                bad.append(f"stand {st.name} cannot be reached from the exits of runway {d}")
    total = len(meta.stands) * len(meta.runways_in_use.arrival)
    return Check(
        "arrivals",
        not bad,
        f"{n_ok}/{total} runway-stand pairs connected from the runway exits "
        f"(arrival runways {', '.join(meta.runways_in_use.arrival)})",
        bad,
    )


def _holds(meta: AirportMeta, rn: RouteNetwork) -> Check:
    net = rn.net
    runway_nodes = {}
    for rw in meta.runways.values():
        for edges in rw.edges.values():
            for e in edges:
                runway_nodes[net.edges[e].from_node] = rw.name
                runway_nodes[net.edges[e].to_node] = rw.name
    hold_edges = {h.edge for h in meta.holding_points.values()}
    preds: dict[str, list[str]] = {}
    for a, b in rn.graph.edges:
        preds.setdefault(b, []).append(a)
    bad = []
    for eid, em in meta.edges.items():
        if em.kind == "runway":
            continue
        ne = net.edges[eid]
        if ne.to_node not in runway_nodes:
            continue
        # every way into this runway entry passes a holding point within a few segments
        unheld = _unheld_paths(eid, preds, hold_edges, meta, runway_nodes[ne.to_node])
        if unheld:
            bad.append(
                f"edge {eid} ({em.taxiway or 'unnamed'}) enters runway "
                f"{runway_nodes[ne.to_node]} from {unheld[0]} without a holding point"
            )
    kinds: dict[str, int] = {}
    for h in meta.holding_points.values():
        kinds[h.kind] = kinds.get(h.kind, 0) + 1
    per = {}
    for h in meta.holding_points.values():
        per.setdefault(h.runway, []).append(h.kind)
    detail = ", ".join(f"{k}: {v}" for k, v in sorted(kinds.items())) or "none"
    runways = "; ".join(
        f"{r} {sum(k == 'entry' for k in ks)} entry/{sum(k == 'crossing' for k in ks)} crossing"
        for r, ks in sorted(per.items())
    )
    return Check(
        "holding points",
        not bad,
        f"{detail} at {meta.hold_distance_m:g} m from the centreline ({runways})",
        bad,
    )


def _unheld_paths(
    edge: str,
    preds: dict[str, list[str]],
    hold_edges: set[str],
    meta: AirportMeta,
    runway: str,
) -> list[str]:
    """Upstream edges from which ``edge`` (into ``runway``) is reached unheld.

    Searches backwards (at most 6 edges deep) and stops at hold edges. A way that comes
    off the same runway (a link on the runway strip) needs no hold; one that comes off
    another runway, or starts at a stand or dead end, does.
    """
    if edge in hold_edges:
        return []
    frontier = [(edge, 0)]
    seen = {edge}
    found = []
    while frontier:
        e, depth = frontier.pop()
        all_preds = preds.get(e, [])
        ps = [p for p in all_preds if meta.edges[p].kind != "runway"]
        if any(
            meta.edges[p].kind == "runway" and meta.edges[p].runway != runway for p in all_preds
        ):
            found.append(e)
        if not ps:
            if not all_preds:
                found.append(e)
            continue
        for p in ps:
            if p in hold_edges or p in seen:
                continue
            if depth >= 6:
                found.append(p)
                continue
            seen.add(p)
            frontier.append((p, depth + 1))
    return found


def _dangling(meta: AirportMeta, rn: RouteNetwork) -> tuple[Check, Check]:
    net = rn.net
    deg: dict[str, set[str]] = {}
    for e in net.edges.values():
        deg.setdefault(e.from_node, set()).add(e.to_node)
        deg.setdefault(e.to_node, set()).add(e.from_node)
    stand_nodes = set()
    for st in meta.stands.values():
        stand_nodes.add(net.edges[st.departure_edge].from_node)
        stand_nodes.add(net.edges[st.arrival_edge].to_node)
    ends = set()
    for rw in meta.runways.values():
        for edges in rw.edges.values():
            ends.add(net.edges[edges[0]].from_node)
            ends.add(net.edges[edges[-1]].to_node)
    stubs = {d.node: d.kind for d in meta.dead_ends}
    dangling = sorted(n for n, nb in deg.items() if len(nb) == 1 and n not in stand_nodes | ends)
    pushback_stubs = [n for n in dangling if stubs.get(n) == "pushback_stub"]
    dcheck = Check(
        "dangling nodes",
        not dangling,
        f"{len(dangling)} dead ends that are neither stands nor runway ends "
        f"({len(pushback_stubs)} of them pushback stubs)",
        [
            f"node {n} at ({net.junctions[n][1]:.0f}, {net.junctions[n][2]:.0f})"
            + (" (pushback stub)" if stubs.get(n) == "pushback_stub" else "")
            for n in dangling
        ],
        severity="warning",
    )
    # gaps: a dead end (not a stand) close to a node it is not linked with
    ug = nx.Graph()
    for e in net.edges.values():
        ug.add_edge(e.from_node, e.to_node, weight=e.length_m)
    gaps = []
    cand = [n for n, nb in deg.items() if len(nb) == 1 and n not in stand_nodes]
    pos = {n: (j[1], j[2]) for n, j in net.junctions.items() if n in deg}
    for n in cand:
        p = pos[n]
        for m, q in pos.items():
            if m == n or m in deg[n]:
                continue
            d = math.dist(p, q)
            if d < GAP_M:
                try:
                    via = nx.shortest_path_length(ug, n, m, weight="weight")
                except nx.NetworkXNoPath:
                    via = math.inf
                if via > 3.0 * d + 50.0:
                    gaps.append(
                        f"dead end {n} is {d:.1f} m from node {m} ({via:.0f} m via network)"
                    )
    gcheck = Check(
        "gaps",
        not gaps,
        f"{len(gaps)} unconnected dead ends within {GAP_M:g} m",
        gaps,
        severity="warning",
    )
    return dcheck, gcheck


def validate_network(meta: AirportMeta, rn: RouteNetwork | None = None) -> ValidationReport:
    """Run all checks on a built network."""
    rn = rn or RouteNetwork(meta)
    dangling, gaps = _dangling(meta, rn)
    checks = [
        _consistency(meta, rn),
        _departures(meta, rn),
        _arrivals(meta, rn),
        _holds(meta, rn),
        dangling,
        gaps,
    ]
    repairs = [f"{r.kind}: {r.detail} -- {r.reason} ({r.origin})" for r in meta.repairs]
    for note in meta.notes:
        repairs.append(f"note: {note}")
    return ValidationReport(meta.icao, checks, repairs)
