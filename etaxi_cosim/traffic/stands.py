"""Pushback and taxi-in legs of the stands (step 6 of :mod:`.airport`)."""

from __future__ import annotations

import itertools
from collections import defaultdict

from .airport_model import BuildState, Node, Segment, Stand, natural_key
from .source import SourceNetwork


def stand_legs(
    net: SourceNetwork, nodes: dict[str, Node], segments: dict[str, Segment], w: BuildState
) -> dict[str, Stand]:
    """Pushback and taxi-in legs of every stand.

    With a pushback end from the source, the pushback leg is the shortest path from the
    stand to it over stand access segments (others only if needed) and the taxi-in leg the
    twins of that path (or the shortest path back). Without one the stand is left
    forwards: both legs are empty, the departure starts on a segment leaving the stand and
    the arrival ends on a segment entering it that the network feeds.
    """
    import networkx as nx

    g = nx.DiGraph()
    for s in segments.values():
        weight = s.length_m if s.kind == "stand" else s.length_m + 1e4
        if (
            not g.has_edge(s.from_node, s.to_node)
            or g.edges[s.from_node, s.to_node]["weight"] > weight
        ):
            g.add_edge(s.from_node, s.to_node, id=s.id, weight=weight)
    into: dict[str, list[Segment]] = defaultdict(list)
    out_of: dict[str, list[Segment]] = defaultdict(list)
    for s in segments.values():
        into[s.to_node].append(s)
        out_of[s.from_node].append(s)

    def fed(seg: Segment) -> int:
        """How many segments other than its twin lead into ``seg``."""
        return sum(1 for x in into[seg.from_node] if x.id != seg.twin)

    def ids(path: list[str]) -> tuple[str, ...]:
        return tuple(g.edges[p, q]["id"] for p, q in itertools.pairwise(path))

    out: dict[str, Stand] = {}
    for st in net.stands:
        if st.node not in nodes:
            w.notes.append(f"stand {st.name} is not connected to the network")
            continue
        leaving = sorted(out_of[st.node], key=lambda x: (x.kind != "stand", natural_key(x.id)))
        entering = sorted(
            into[st.node], key=lambda x: (-fed(x), x.kind != "stand", natural_key(x.id))
        )
        if not leaving or not entering:
            w.notes.append(f"stand {st.name} cannot be both left and reached")
            continue
        end = st.pushback_end if st.pushback_end in nodes else None
        pb: tuple[str, ...] = ()
        ti: tuple[str, ...] = ()
        if end is not None:
            try:
                pb = ids(nx.shortest_path(g, st.node, end, weight="weight"))
            except nx.NetworkXNoPath:
                w.notes.append(f"stand {st.name}: pushback end {end} not reachable")
                end = None
        if end is not None:
            twins = [segments[x].twin for x in reversed(pb)]
            if all(t is not None and t in segments for t in twins):
                ti = tuple(t for t in twins if t is not None)
            else:
                try:
                    ti = ids(nx.shortest_path(g, end, st.node, weight="weight"))
                except nx.NetworkXNoPath:
                    w.notes.append(f"stand {st.name}: not reachable from pushback end {end}")
                    continue
        x, y = w.xy[st.node]
        out[st.name] = Stand(
            name=st.name,
            node=st.node,
            x_m=x,
            y_m=y,
            heading_deg=st.heading_deg,
            pushback_end=end if end is not None else st.node,
            pushback=pb,
            taxi_in=ti,
            departure=pb[0] if pb else leaving[0].id,
            arrival=ti[-1] if ti else entering[0].id,
        )
    return out
