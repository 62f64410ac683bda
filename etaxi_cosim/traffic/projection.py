"""Projection of WGS84 coordinates to local metres: transverse Mercator about an origin.

Ellipsoidal transverse Mercator (Krüger series to third order in the third flattening ``n``,
sub-millimetre within kilometres of the central meridian) with the central meridian and the
latitude of origin at the airport's origin and scale factor 1, so that ``x`` points east and
``y`` north in metres, the origin at (0, 0). It equals PROJ's
``+proj=tmerc +lat_0=LAT0 +lon_0=LON0 +k=1 +x_0=0 +y_0=0 +ellps=WGS84``, which is written
into the SUMO network's ``<location projParameter>`` so that SUMO tools map back to lon/lat.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_A = 6378137.0  # WGS84 semi-major axis [m]
_F = 1.0 / 298.257223563  # WGS84 flattening
_N = _F / (2.0 - _F)
_AR = _A / (1.0 + _N) * (1.0 + _N**2 / 4.0 + _N**4 / 64.0)  # rectifying radius
_ALPHA = (
    _N / 2.0 - 2.0 * _N**2 / 3.0 + 5.0 * _N**3 / 16.0,
    13.0 * _N**2 / 48.0 - 3.0 * _N**3 / 5.0,
    61.0 * _N**3 / 240.0,
)
_E2N = 2.0 * math.sqrt(_N) / (1.0 + _N)  # first eccentricity e


def _tm(lat_rad: np.ndarray, dlon_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    sin_lat = np.sin(lat_rad)
    t = np.sinh(np.arctanh(sin_lat) - _E2N * np.arctanh(_E2N * sin_lat))
    xi = np.arctan2(t, np.cos(dlon_rad))
    eta = np.arctanh(np.sin(dlon_rad) / np.sqrt(1.0 + t * t))
    east = eta.copy()
    north = xi.copy()
    for j, a in enumerate(_ALPHA, start=1):
        east += a * np.cos(2 * j * xi) * np.sinh(2 * j * eta)
        north += a * np.sin(2 * j * xi) * np.cosh(2 * j * eta)
    return _AR * east, _AR * north


@dataclass(frozen=True)
class LocalProjection:
    """Transverse Mercator with its origin at (``lat0_deg``, ``lon0_deg``)."""

    lat0_deg: float
    lon0_deg: float

    @property
    def proj_string(self) -> str:
        """The equivalent PROJ definition (for SUMO's ``<location>``)."""
        return (
            f"+proj=tmerc +lat_0={self.lat0_deg:.7f} +lon_0={self.lon0_deg:.7f} +k=1 "
            "+x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs"
        )

    def to_xy(self, lat_deg, lon_deg) -> tuple[np.ndarray, np.ndarray]:
        """(lat, lon) in degrees -> (x east, y north) in metres; arrays or scalars."""
        lat = np.radians(np.asarray(lat_deg, dtype=float))
        dlon = np.radians(np.asarray(lon_deg, dtype=float) - self.lon0_deg)
        x, y = _tm(lat, dlon)
        _, y0 = _tm(np.radians(np.asarray(self.lat0_deg, dtype=float)), np.zeros(()))
        return x, y - y0

    def point(self, lat_deg: float, lon_deg: float) -> tuple[float, float]:
        """One point -> (x_m, y_m) as floats."""
        x, y = self.to_xy(lat_deg, lon_deg)
        return float(x), float(y)

    def to_latlon(self, x_m, y_m, iterations: int = 4) -> tuple[np.ndarray, np.ndarray]:
        """Inverse by Newton iteration on the local Jacobian (metres -> degrees)."""
        x_m = np.asarray(x_m, dtype=float)
        y_m = np.asarray(y_m, dtype=float)
        m_per_deg_lat = 111_132.954
        lat = self.lat0_deg + y_m / m_per_deg_lat
        lon = self.lon0_deg + x_m / (m_per_deg_lat * np.cos(np.radians(lat)))
        for _ in range(iterations):
            x, y = self.to_xy(lat, lon)
            lat = lat + (y_m - y) / m_per_deg_lat
            lon = lon + (x_m - x) / (m_per_deg_lat * np.cos(np.radians(lat)))
        return lat, lon
