"""Small planar geometry helpers on polylines in local metres."""

from __future__ import annotations

import math

Point = tuple[float, float]


def polyline_length(shape: tuple[Point, ...] | list[Point]) -> float:
    """Sum of the straight pieces of a polyline [m]."""
    return sum(math.dist(a, b) for a, b in zip(shape[:-1], shape[1:], strict=True))


def heading_deg(a: Point, b: Point) -> float:
    """Compass heading of the direction a -> b (0 = north, 90 = east) [deg]."""
    return math.degrees(math.atan2(b[0] - a[0], b[1] - a[1])) % 360.0


def turn_deg(h_in: float, h_out: float) -> float:
    """Absolute heading change between two compass headings, in [0, 180] deg."""
    d = (h_out - h_in + 180.0) % 360.0 - 180.0
    return abs(d)


def project_on_line(p: Point, a: Point, b: Point) -> tuple[float, float, float]:
    """(t along a->b [m], signed offset left of a->b [m], line length [m])."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.hypot(dx, dy)
    ux, uy = dx / length, dy / length
    px, py = p[0] - a[0], p[1] - a[1]
    return px * ux + py * uy, ux * py - uy * px, length


def point_at(a: Point, b: Point, t: float) -> Point:
    """The point at distance t from a towards b."""
    length = math.dist(a, b)
    f = t / length if length > 0 else 0.0
    return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))


def segment_intersection(p1: Point, p2: Point, q1: Point, q2: Point) -> tuple[float, float] | None:
    """Parameters (u on p1-p2, v on q1-q2, both in [0, 1]) of a proper intersection, or None."""
    rx, ry = p2[0] - p1[0], p2[1] - p1[1]
    sx, sy = q2[0] - q1[0], q2[1] - q1[1]
    den = rx * sy - ry * sx
    if abs(den) < 1e-12:
        return None
    qpx, qpy = q1[0] - p1[0], q1[1] - p1[1]
    u = (qpx * sy - qpy * sx) / den
    v = (qpx * ry - qpy * rx) / den
    if 0.0 < u < 1.0 and 0.0 < v < 1.0:
        return u, v
    return None


def split_polyline(shape: list[Point], s_split: float) -> tuple[list[Point], list[Point]]:
    """Cut a polyline at arc length s_split into (head, tail), sharing the cut point."""
    acc = 0.0
    for i in range(len(shape) - 1):
        a, b = shape[i], shape[i + 1]
        seg = math.dist(a, b)
        if acc + seg >= s_split:
            cut = point_at(a, b, s_split - acc)
            return [*shape[: i + 1], cut], [cut, *shape[i + 1 :]]
        acc += seg
    return list(shape), [shape[-1], shape[-1]]
