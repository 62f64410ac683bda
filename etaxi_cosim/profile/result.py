"""The optimiser's result: :class:`Profile` and its JSON form (thesis section 5.6.4).

JSON layout (``Profile.to_json`` / ``Profile.from_json``; units in the key names)
--------------------------------------------------------------------------------
Top level::

    travel_time_s        float  time from start to end, planned stops included [s]
    fuel_kg              float  APU fuel, fuel_idle_kg + fuel_power_kg [kg] (eq. 5.40)
    fuel_idle_kg         float  c_0 * travel_time_s [kg]
    fuel_power_kg        float  c_1 * driving energy [kg] (braking energy is lost)
    drive_energy_j       float  sum of positive wheel work of both motors [J]
    heat_integral        [float, float]  heating integral (5.32) of the left, right motor [s]
                                (time integral of (T / heat_torque_reference_nm)^2)
    heat_limit           float | null    E_h,max used [s]
    passing_times_s      [float]  passing time at each min_time_s row, in route order [s]
    min_times_s          [float]  the required minimum times [s]
    min_time_positions_m [float]  where they apply [m]
    passing_time_errors_s [float] passing_times_s - min_times_s [s] (>= 0 when met)
    min_time_method      "none" | "exact" | "thesis"
    min_time_parameters_s [float] thesis method: final surrogate parameters t* (1 = inactive)
    min_time_history_s   [[float]] passing-time errors after each solve
    solves               int      solver calls
    solver_time_s        float    the solver's own time, summed [s]
    build_time_s, compile_time_s, wall_time_s  float  model build, canonicalisation, total [s]
    iterations           int      solver iterations, summed
    status               "optimal" (only optimal results are ever returned)
    formulation          "sideslip" | "thesis"
    backend              "cvxpy" | ...
    epsilon              float    cost weight (1 = time, 0 = fuel; eq. 5.36)
    cost_terms           {travel_time_s, fuel_idle_kg, fuel_power_kg, fuel_kg, objective}
    vehicle              str      "<aircraft>+<ets>"
    route                str      route source
    stops                [[s_m, duration_s]]
    power_limit          {k_p, b_p, v_lo_mps, v_hi_mps, max_power_excess, max_power_shortfall}
    nose_force_max_n     float
    notes                [str]
    profile              object of equal-length arrays, one value per path node:
        s_m, t_s (arrival time, stops before included), v_mps (SIGNED: negative on pushback
        nodes), torque_left_nm, torque_right_nm (signed as applied: pushback torques negated,
        section 5.6.4), steer_rad (nose-wheel angle, positive left; unchanged by mirroring),
        course_rad (direction of travel), yaw_rad (body yaw), x_m, y_m, curvature_1pm,
        nose_force_n, main_force_n, sideslip_rad, stop (bool), reverse (bool),
        speed_limit_mps

Controls are constant over each segment ``[s_k, s_{k+1})`` (the optimiser's discretisation);
the value at node k is the one applied from node k on, the last node repeats the last segment.
The speed is exact at the nodes and b = v^2 is linear in s between them (constant acceleration).
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path as FsPath

import numpy as np

from ..errors import InputError

#: the per-node arrays of ``profile`` in the JSON, in order
PROFILE_ARRAYS = (
    "s_m",
    "t_s",
    "v_mps",
    "torque_left_nm",
    "torque_right_nm",
    "steer_rad",
    "course_rad",
    "yaw_rad",
    "x_m",
    "y_m",
    "curvature_1pm",
    "nose_force_n",
    "main_force_n",
    "sideslip_rad",
    "stop",
    "reverse",
    "speed_limit_mps",
)


@dataclass(frozen=True, eq=False)
class Profile:
    """An optimal speed/torque/steering profile along a path (see the module docstring).

    Scalars carry their unit in the name; :attr:`arrays` maps each name of
    :data:`PROFILE_ARRAYS` to a read-only ndarray with one value per node.
    """

    travel_time_s: float
    fuel_kg: float
    fuel_idle_kg: float
    fuel_power_kg: float
    drive_energy_j: float
    heat_integral: tuple[float, float]
    heat_limit: float | None
    passing_times_s: tuple[float, ...]
    min_times_s: tuple[float, ...]
    min_time_positions_m: tuple[float, ...]
    passing_time_errors_s: tuple[float, ...]
    min_time_method: str
    min_time_parameters_s: tuple[float, ...]
    min_time_history_s: tuple[tuple[float, ...], ...]
    solves: int
    solver_time_s: float
    build_time_s: float
    compile_time_s: float
    wall_time_s: float
    iterations: int
    status: str
    formulation: str
    backend: str
    epsilon: float
    cost_terms: dict
    vehicle: str
    route: str
    stops: tuple[tuple[float, float], ...]
    power_limit: dict
    nose_force_max_n: float
    notes: tuple[str, ...]
    arrays: dict = field(repr=False)

    def __post_init__(self) -> None:
        arrays = {}
        n = None
        for name in PROFILE_ARRAYS:
            dtype = bool if name in ("stop", "reverse") else float
            a = np.array(self.arrays[name], dtype=dtype)
            n = a.size if n is None else n
            if a.size != n:
                raise InputError(f"profile array {name} has {a.size} values, s_m has {n}")
            a.setflags(write=False)
            arrays[name] = a
        object.__setattr__(self, "arrays", arrays)

    def __getattr__(self, name: str):
        arrays = self.__dict__.get("arrays")
        if arrays is not None and name in arrays:
            return arrays[name]
        raise AttributeError(name)

    # ----------------------------------------------------------------------------- frames
    def to_frame(self):
        """The per-node arrays as a :class:`pandas.DataFrame` with unit-named columns."""
        import pandas as pd

        return pd.DataFrame({k: self.arrays[k] for k in PROFILE_ARRAYS})

    # ----------------------------------------------------------------------------- JSON
    def to_dict(self) -> dict:
        """JSON-ready dict (NaN/inf become null)."""
        d = asdict(self)
        arrays = d.pop("arrays")
        d["heat_integral"] = list(self.heat_integral)
        d["profile"] = {k: _clean(np.asarray(v).tolist()) for k, v in arrays.items()}
        return _clean(d)

    def to_json(self, path: str | FsPath | None = None, *, indent: int | None = None) -> str:
        """Serialise; write to ``path`` if given. Returns the JSON text."""
        text = json.dumps(self.to_dict(), indent=indent)
        if path is not None:
            FsPath(path).write_text(text)
        return text

    @classmethod
    def from_dict(cls, d: dict) -> Profile:
        """Inverse of :meth:`to_dict`."""
        d = dict(d)
        try:
            arrays = d.pop("profile")
            for key in ("passing_times_s", "min_times_s", "min_time_positions_m"):
                d[key] = tuple(d[key])
            d["passing_time_errors_s"] = tuple(d["passing_time_errors_s"])
            d["min_time_parameters_s"] = tuple(d["min_time_parameters_s"])
            d["min_time_history_s"] = tuple(tuple(h) for h in d["min_time_history_s"])
            d["heat_integral"] = tuple(d["heat_integral"])
            d["stops"] = tuple(tuple(s) for s in d["stops"])
            d["notes"] = tuple(d["notes"])
            return cls(**d, arrays={k: np.asarray(arrays[k]) for k in PROFILE_ARRAYS})
        except (KeyError, TypeError) as exc:
            raise InputError(f"not a profile JSON: {exc}") from exc

    @classmethod
    def from_json(cls, source: str | FsPath) -> Profile:
        """Read a profile from a JSON file path or a JSON string."""
        text = str(source)
        if not text.lstrip().startswith("{"):
            try:
                text = FsPath(source).read_text()
            except FileNotFoundError as exc:
                raise InputError("profile file not found", source=str(source)) from exc
        try:
            return cls.from_dict(json.loads(text))
        except json.JSONDecodeError as exc:
            raise InputError(f"invalid JSON: {exc}", source=str(source)[:80]) from exc


def _clean(x):
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, np.generic):
        return _clean(x.item())
    return x


def resampled(profile: Profile, path) -> Profile:
    """``profile`` carried onto the nodes of a finer discretisation ``path`` of the same track.

    A profile solved on a coarse grid (e.g. :meth:`etaxi_cosim.path.Path.thinned`) is exact
    in the optimiser's own terms between its nodes: ``b = v^2`` is linear in s (constant
    acceleration, eq. 5.41) and the controls are constant over each segment. Resampling keeps
    exactly that: speeds from the interpolated ``b`` (signed by the finer path's direction),
    arrival times from the segment time formula (5.41) counted back from the next coarse node,
    torques of the segment each new node lies in, steering and forces interpolated; geometry,
    reverse flags and speed limits are the finer path's own, and stop flags stay on their nodes.
    Scalars (fuel, passing times, solver figures) are those of the solve.

    Raises
    ------
    InputError
        The two discretisations do not span the same length.
    """
    s_c = np.asarray(profile.s_m, dtype=float)
    s_f = np.asarray(path.s_m, dtype=float)
    if abs(s_c[-1] - s_f[-1]) > 1e-6 or abs(s_c[0] - s_f[0]) > 1e-6:
        raise InputError(
            f"cannot resample a profile of {s_c[-1]:.3f} m onto a path of {s_f[-1]:.3f} m",
            source=path.source,
        )
    a = profile.arrays
    speed_c = np.abs(a["v_mps"])
    speed_f = np.sqrt(np.interp(s_f, s_c, speed_c**2))
    nxt = np.clip(np.searchsorted(s_c, s_f, side="left"), 0, s_c.size - 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        back = 2.0 * (s_c[nxt] - s_f) / np.maximum(speed_f + speed_c[nxt], 1e-9)
    t_f = a["t_s"][nxt] - back
    seg = np.clip(np.searchsorted(s_c, s_f, side="right") - 1, 0, s_c.size - 1)
    reverse = np.asarray(path.reverse, dtype=bool)
    arrays = {
        "s_m": s_f,
        "t_s": t_f,
        "v_mps": np.where(reverse, -speed_f, speed_f),
        "torque_left_nm": a["torque_left_nm"][seg],
        "torque_right_nm": a["torque_right_nm"][seg],
        "x_m": path.x_m,
        "y_m": path.y_m,
        "curvature_1pm": path.curvature_1pm,
        "stop": a["stop"][nxt] & (np.abs(s_c[nxt] - s_f) <= 1e-6),
        "reverse": reverse,
        "speed_limit_mps": path.speed_limit_mps,
    }
    for name in (
        "steer_rad",
        "course_rad",
        "yaw_rad",
        "nose_force_n",
        "main_force_n",
        "sideslip_rad",
    ):
        arrays[name] = np.interp(s_f, s_c, a[name])
    note = f"solved on {s_c.size} nodes, resampled onto {s_f.size} (b linear in s, eq. 5.41)"
    return dataclasses.replace(profile, arrays=arrays, notes=(*profile.notes, note))
