"""A map of the airport with the day's traffic density and holding delays (PNG)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


def lane_shapes(net_path: str | Path) -> list[np.ndarray]:
    """Centre lines (n, 2) [m] of the non-internal lanes of a SUMO ``.net.xml``."""
    shapes = []
    for _, elem in ET.iterparse(str(net_path), events=("end",)):
        if elem.tag == "lane" and not elem.get("id", "").startswith(":"):
            pts = [tuple(map(float, p.split(","))) for p in elem.get("shape", "").split()]
            if len(pts) >= 2:
                shapes.append(np.array(pts))
        elif elem.tag == "edge":
            elem.clear()
    return shapes


def draw_traffic_map(meta, result, path: str | Path, bin_m: float = 40.0) -> Path:
    """Draw the network, time aircraft spent per ``bin_m`` cell, and mean holding delays.

    Density is aircraft-seconds per cell from the SUMO traces (position along each movement's
    path at each sample); holding points are circles sized and coloured by mean delay [s].
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    fig, ax = plt.subplots(figsize=(14, 9))
    for sh in lane_shapes(meta.net_path):
        ax.plot(sh[:, 0], sh[:, 1], color="0.75", lw=0.6, zorder=1)
    xs, ys, ws = [], [], []
    for tr in result.traces:
        if len(tr.t_s) < 2:
            continue
        x, y = tr.position_at(tr.s_m)
        dt = np.diff(tr.t_s, append=tr.t_s[-1])
        xs.append(x)
        ys.append(y)
        ws.append(dt)
    if xs:
        x, y, w = np.concatenate(xs), np.concatenate(ys), np.concatenate(ws)
        x0, x1, y0, y1 = x.min(), x.max(), y.min(), y.max()
        nx_ = max(int((x1 - x0) / bin_m), 1)
        ny_ = max(int((y1 - y0) / bin_m), 1)
        h, xe, ye = np.histogram2d(x, y, bins=(nx_, ny_), weights=w)
        h = np.ma.masked_less_equal(h, 0.0)
        im = ax.pcolormesh(xe, ye, h.T, cmap="inferno_r", norm=LogNorm(), zorder=2, alpha=0.85)
        fig.colorbar(im, ax=ax, shrink=0.6, label="aircraft time per 40 m cell [s]")
    delays: dict[str, list[float]] = {}
    for tr in result.traces:
        for hp in tr.holding_points:
            delays.setdefault(hp.name, []).append(hp.delay_s)
    if delays:
        ids = [i for i in delays if i in meta.holding_points]
        hx = [meta.holding_points[i].x_m for i in ids]
        hy = [meta.holding_points[i].y_m for i in ids]
        mean = np.array([np.mean(delays[i]) for i in ids])
        sc = ax.scatter(hx, hy, s=40 + 4 * mean, c=mean, cmap="viridis", edgecolors="k", zorder=4)
        fig.colorbar(sc, ax=ax, shrink=0.6, label="mean holding delay [s]")
        for i, xx, yy, mm in zip(ids, hx, hy, mean, strict=True):
            ax.annotate(f"{i} {mm:.0f} s (n={len(delays[i])})", (xx, yy), fontsize=7, zorder=5)
    for rw in meta.runways.values():
        for t in rw.thresholds:
            ax.annotate(t.designator, (t.x_m, t.y_m), fontsize=10, weight="bold", zorder=5)
    s = result.summary()
    ax.set_title(
        f"{meta.icao}: {s['completed']} of {s['movements']} movements, "
        f"taxi time median {s['taxi_time_median_s'] or 0:.0f} s, "
        f"mean holding delay {s['hold_delay_mean_s']:.0f} s"
    )
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
