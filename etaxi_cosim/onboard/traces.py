"""Synthetic SUMO-like traces for the trace mode of the onboard simulation.

:func:`stop_and_go_trace` builds a position-over-time trace ``(t_s, s_m, v_mps)`` from legs
driven at constant acceleration and deceleration, each ending in a stop of a given length --
the shape of a SUMO movement (pushback to the cusp, disconnect stop, holding points). Used by
the tests and benchmarks of stop-heavy movements.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def stop_and_go_trace(
    legs: Sequence[tuple[float, float, float]],
    *,
    dt_s: float = 0.5,
    accel_mps2: float = 0.4,
    decel_mps2: float = 0.5,
    crawl_mps: float = 0.3,
) -> tuple[tuple[np.ndarray, np.ndarray, np.ndarray], list[tuple[float, float]]]:
    """A trace through ``legs`` of ``(s_end_m, v_max_mps, stop_s)``, from rest at s = 0.

    Each leg accelerates at ``accel_mps2`` up to ``v_max_mps``, brakes at ``decel_mps2`` to stop
    at ``s_end_m`` (never slower than ``crawl_mps`` before it) and stands for ``stop_s``.

    Returns
    -------
    trace : (t_s, s_m, v_mps)
        Samples every ``dt_s``.
    stops : list of (t_stop_s, t_go_s)
        When each leg's stop began and ended.
    """
    t, s, v = [0.0], [0.0], [0.0]
    stops = []
    for s_end, v_max, stop_s in legs:
        while s[-1] < s_end - 1e-9:
            vn = min(
                v_max,
                v[-1] + accel_mps2 * dt_s,
                np.sqrt(max(2.0 * decel_mps2 * (s_end - s[-1]), 0.0)),
            )
            vn = max(vn, crawl_mps)
            sn = min(s[-1] + 0.5 * (v[-1] + vn) * dt_s, s_end)
            t.append(t[-1] + dt_s)
            s.append(sn)
            v.append(vn if sn < s_end else 0.0)
        t_stop = t[-1]
        for _ in range(int(stop_s / dt_s)):
            t.append(t[-1] + dt_s)
            s.append(s[-1])
            v.append(0.0)
        stops.append((t_stop, t[-1]))
    return (np.asarray(t), np.asarray(s), np.asarray(v)), stops
