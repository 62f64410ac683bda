"""Result of one onboard simulation: :class:`OnboardResult` (JSON summary + CSV time series).

JSON keys (``OnboardResult.to_dict``; units in the names)::

    taxi_time_s              time from the start to the arrival at the end of the route [s]
    fuel_kg                  total fuel, APU + engines [kg]
    fuel_by_source_kg        {apu, engines} [kg]
    emissions_kg             {co2, co, hc, nox} [kg] (APU: Table 4.5 indices; engines: ICAO)
    emissions_by_source_kg   {apu: {...}, engines: {...}} [kg]
    coil_temp_max_c          [left, right] maximum coil temperature [deg C]
    overheated               bool: a coil reached its limit (section 7.3)
    engine_start_s           time of the first engine start command [s] (null: none)
    engines_running_s        time all engines ran [s] (null: never)
    warmup_achieved_s        engines running before the arrival [s] (null: not running)
    max_lateral_error_m, max_longitudinal_error_m   tracking errors over the whole run [m]
    energy_balance_error     relative residual of the energy balance [-]
    energy_j                 the terms of the balance [J]
    heat_balance_error       (heat stored + heat out - copper losses) / copper losses [-]
    events                   [{t_s, event, value}]
    mode, phase, aircraft, ets, lambda_a, mass_kg, status, dt_s, wall_time_s
    stuck_time_s             time the aircraft stood in the stuck state (static friction) [s]

The time series (``to_frame()``, CSV) has one row per logged step with the columns of
:data:`etaxi_cosim.onboard.simulate.LOG_CHANNELS`.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path as FsPath

import numpy as np


@dataclass(frozen=True, eq=False)
class OnboardResult:
    """Outcome of simulating one movement (see the module docstring for every field).

    Attributes
    ----------
    taxi_time_s : float
        Start to arrival [s].
    fuel_kg : float
        Total fuel [kg].
    fuel_by_source_kg : dict
        ``{"apu": kg, "engines": kg}``.
    emissions_kg : dict
        ``{"co2", "co", "hc", "nox"}`` totals [kg].
    emissions_by_source_kg : dict
        Per source (``apu``, ``engines``) [kg].
    coil_temp_max_c : tuple of float
        Maximum coil temperature of the left and right motor [deg C].
    overheated : bool
        A coil reached the limit (section 7.3).
    engine_start_s : float or None
        First engine start command [s].
    engines_running_s : float or None
        All engines running [s].
    warmup_achieved_s : float or None
        Engine running time before the arrival [s].
    max_lateral_error_m, max_longitudinal_error_m : float
        Maximum path-following errors [m].
    energy_balance_error : float
        ``|drawn + thrust + tug - (dKE + losses)| / (drawn + thrust + tug)`` [-].
    energy_j : dict
        Terms of the energy balance [J].
    heat_balance_error : float
        Relative residual of the motors' heat balance [-].
    events : tuple of dict
        ``{"t_s", "event", "value"}`` in time order.
    stuck_time_s : float
        Time in the stuck state [s]: standing, held by the brakes
        (:func:`etaxi_cosim.onboard.plant.holds_still`).
    series : dict of ndarray
        Time series, one array per column.
    """

    taxi_time_s: float
    fuel_kg: float
    fuel_by_source_kg: dict
    emissions_kg: dict
    emissions_by_source_kg: dict
    coil_temp_max_c: tuple[float, float]
    overheated: bool
    engine_start_s: float | None
    engines_running_s: float | None
    warmup_achieved_s: float | None
    max_lateral_error_m: float
    max_longitudinal_error_m: float
    energy_balance_error: float
    energy_j: dict
    heat_balance_error: float
    events: tuple[dict, ...]
    mode: str
    phase: str
    aircraft: str
    ets: str
    lambda_a: float
    mass_kg: float
    status: str
    dt_s: float
    wall_time_s: float
    stuck_time_s: float = 0.0
    series: dict = field(repr=False, default_factory=dict)

    def to_frame(self):
        """The time series as a :class:`pandas.DataFrame` (columns carry their units)."""
        import pandas as pd

        return pd.DataFrame(self.series)

    def to_dict(self) -> dict:
        """JSON-ready summary (without the time series; NaN/inf become null)."""
        d = asdict(self)
        d.pop("series")
        d["coil_temp_max_c"] = list(self.coil_temp_max_c)
        d["events"] = [dict(e) for e in self.events]
        return _clean(d)

    def to_json(self, path: str | FsPath | None = None, *, indent: int | None = 2) -> str:
        """Serialise the summary; write to ``path`` if given. Returns the JSON text."""
        text = json.dumps(self.to_dict(), indent=indent)
        if path is not None:
            FsPath(path).write_text(text)
        return text

    def to_csv(self, path: str | FsPath) -> None:
        """Write the time series as CSV (one row per logged step)."""
        self.to_frame().to_csv(path, index=False, float_format="%.6g")


def _clean(x):
    if isinstance(x, bool):
        return x
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    return x
