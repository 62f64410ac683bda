"""Taxi speed limits per lane from its geometry: straights faster than turns.

Thesis section 2.1.3: 15-25 kt on straight taxiways, about 10 kt in corners. A lane's limit is
the speed at which the lateral acceleration on its tightest bend stays below
:data:`LATERAL_ACCEL_MPS2`, bounded by the straight-line limit and by a crawl speed for the
tightest corners:

    v = clip(sqrt(a_lat * R_min), v_min, v_straight)

with ``R_min`` the smallest radius over any :data:`RADIUS_WINDOW_M` stretch of the lane
(heading change over arc length).
"""

from __future__ import annotations

import numpy as np

from .vehicle_types import STRAIGHT_SPEED_MPS

#: Lateral acceleration accepted in taxiway turns [m/s^2] (assumed: 10 kt on a 30 m radius
#: fillet gives 0.88 m/s^2, the thesis's corner speed).
LATERAL_ACCEL_MPS2 = 0.9
#: Crawl speed on the tightest corners [m/s] (assumed: ~5 kt).
MIN_TURN_SPEED_MPS = 2.5
#: Arc length over which heading change is measured [m].
RADIUS_WINDOW_M = 20.0


def min_radius_m(shape: np.ndarray, window_m: float = RADIUS_WINDOW_M) -> float:
    """Smallest turn radius [m] of a polyline (inf for a straight one).

    The radius over a stretch is its arc length divided by its heading change; stretches are
    about ``window_m`` long (whole polyline if shorter).

    >>> t = np.linspace(0, np.pi / 2, 50)
    >>> round(min_radius_m(np.c_[30 * np.cos(t), 30 * np.sin(t)]), 0)
    30.0
    """
    p = np.asarray(shape, dtype=float).reshape(-1, 2)
    d = np.diff(p, axis=0)
    seg = np.hypot(d[:, 0], d[:, 1])
    keep = seg > 1e-6
    d, seg = d[keep], seg[keep]
    if len(seg) < 2:
        return float("inf")
    heading = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
    s_mid = np.cumsum(seg) - 0.5 * seg
    total = float(s_mid[-1] - s_mid[0])
    if total <= 0.0:
        return float("inf")
    w = min(window_m, total)
    best = float("inf")
    j = 0
    for i in range(len(s_mid)):
        while j + 1 < len(s_mid) and s_mid[j] - s_mid[i] < w:
            j += 1
        dpsi = abs(heading[j] - heading[i])
        arc = s_mid[j] - s_mid[i]
        if dpsi > 1e-3 and arc > 0:
            best = min(best, arc / dpsi)
    return best


def lane_speed_limit_mps(
    shape: np.ndarray,
    *,
    straight_mps: float = STRAIGHT_SPEED_MPS,
    lateral_accel_mps2: float = LATERAL_ACCEL_MPS2,
    min_mps: float = MIN_TURN_SPEED_MPS,
) -> float:
    """Speed limit [m/s] of a lane from its centre line (see module notes)."""
    r = min_radius_m(shape)
    if not np.isfinite(r):
        return straight_mps
    return float(np.clip(np.sqrt(lateral_accel_mps2 * r), min_mps, straight_mps))
