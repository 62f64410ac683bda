"""Scenario sweeps: many airport days (ETS share x variant x seed x airport x schedule) at once.

A sweep file (TOML) names a base day and a grid::

    [sweep]
    source = "what this sweep studies"
    [base]                      # any DayConfig option (see etaxi_cosim.day.DayConfig)
    airport = "EDDF"
    schedule = "fleets/schedules/EDDF-small.csv"
    feedback_rounds = 1
    [grid]                      # lists; every combination is one day
    ets_share = [0.25, 0.5]
    ets_variant = ["ETS-1.0", "ETS-1.3"]
    seed = [0, 1]
    "traffic_rules.claim_after_s" = [60.0, 180.0]   # one taxiway rule (DayConfig.traffic_rules)

A taxiway rule of the traffic layer (``RULE_OPTIONS``: ``claim_after_s``, ``follow``,
``reservation``, ``departure_limit``, ``departure_sequencing``) is set as
``traffic_rules.<rule>`` in ``[base]`` or ``[grid]``, or all at once as a
``[base.traffic_rules]`` table; a grid value overrides the base's.

Every combination runs as one task -- serially, on a local process pool, or on a Dask cluster
(``--scheduler``) -- with its own output folder ``OUT/<scenario>/`` (resumable like any day run)
and one row in ``OUT/sweep.csv``. Inside a task the day's per-movement stages run serially: the
sweep parallelises over days.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
from pathlib import Path
from typing import Any

from .errors import InputError
from .params import REPO_ROOT, read_toml

#: DayConfig fields a sweep may not set (they belong to the sweep itself)
_RESERVED = {"out_dir", "workers", "scheduler"}
#: prefix of the keys that set one taxiway rule (``traffic_rules.claim_after_s``)
_RULE_PREFIX = "traffic_rules."
#: summary figures copied into sweep.csv
COLUMNS = (
    "movements",
    "ets_movements",
    "completed",
    "ground_fuel_kg.ets",
    "ground_fuel_kg.conventional_twin",
    "flight_penalty_fuel_kg",
    "block_fuel_balance_kg",
    "cost_balance_usd",
    "cost_balance_payload_reduction_usd",
    "overheat_events",
    "feedback_rounds",
    "feedback_residual_s",
    "wall_time_s",
)


def scenario_name(values: dict[str, Any]) -> str:
    """Folder name of one grid point, e.g. ``ets_share=0.5,seed=1``."""
    if not values:
        return "base"
    return ",".join(f"{k}={v}" for k, v in sorted(values.items())).replace("/", "_")


def load_sweep(path: str | Path) -> list[tuple[str, dict[str, Any]]]:
    """The scenarios of a sweep file: ``(name, DayConfig keyword arguments)`` in grid order."""
    from .day import DayConfig

    doc = read_toml(path)
    where = str(path)
    unknown = sorted(set(doc) - {"sweep", "base", "grid"})
    if unknown:
        raise InputError(f"unknown table(s) {', '.join(unknown)}", source=where)
    from .traffic.simulation import RULE_OPTIONS

    fields = {f.name for f in dataclasses.fields(DayConfig)} - _RESERVED
    base = dict(doc.get("base", {}))
    grid = dict(doc.get("grid", {}))
    for table, keys in (("base", base), ("grid", grid)):
        rules = {k for k in keys if k.startswith(_RULE_PREFIX)}
        bad = sorted(set(keys) - fields - rules)
        if bad:
            raise InputError(
                f"unknown DayConfig option(s) {', '.join(bad)}", source=where, field=table
            )
        bad = sorted(k for k in rules if k[len(_RULE_PREFIX) :] not in RULE_OPTIONS)
        if bad:
            raise InputError(
                f"unknown taxiway rule(s) {', '.join(bad)} (known: "
                f"{', '.join(_RULE_PREFIX + r for r in RULE_OPTIONS)})",
                source=where,
                field=table,
            )
    if not isinstance(base.get("traffic_rules", {}), dict):
        raise InputError("traffic_rules must be a table", source=where, field="traffic_rules")
    for k, v in grid.items():
        if not isinstance(v, list) or not v:
            raise InputError("grid values must be non-empty lists", source=where, field=k)
    if "schedule" not in base and "schedule" not in grid:
        raise InputError("the sweep needs a schedule (in [base] or [grid])", source=where)
    names = sorted(grid)
    out = []
    for combo in itertools.product(*(grid[n] for n in names)):
        values = dict(zip(names, combo, strict=True))
        kwargs = {**base, **values}
        rules = dict(kwargs.pop("traffic_rules", {}))
        for k in [k for k in kwargs if k.startswith(_RULE_PREFIX)]:
            rules[k[len(_RULE_PREFIX) :]] = kwargs.pop(k)
        if rules:
            kwargs["traffic_rules"] = rules
        sched = Path(kwargs["schedule"])
        kwargs["schedule"] = sched if sched.is_absolute() else REPO_ROOT / sched
        out.append((scenario_name(values), kwargs))
    return out


def _run_scenario(kwargs: dict, out_dir: str) -> dict:
    from .day import DayConfig, run_day

    return run_day(DayConfig(**kwargs, out_dir=Path(out_dir), workers=1), progress=False)


def _flat(summary: dict, key: str):
    v: Any = summary
    for part in key.split("."):
        v = v.get(part) if isinstance(v, dict) else None
    return v


def run_sweep(
    path: str | Path, out_dir: str | Path, *, workers: int = 1, scheduler: str | None = None
) -> list[dict]:
    """Run every scenario of the sweep file; returns one row per scenario (also ``sweep.csv``)."""
    import pandas as pd

    from .executor import run_tasks
    from .runstore import RunStore, atomic_write_text

    scenarios = load_sweep(path)
    store = RunStore(out_dir)
    tasks = [(name, (kwargs, str(store.path(name)))) for name, kwargs in scenarios]
    rows = []
    for outcome in run_tasks(_run_scenario, tasks, workers=workers, scheduler=scheduler):
        row = {"scenario": outcome.task_id}
        if outcome.ok:
            row.update({c: _flat(outcome.result, c) for c in COLUMNS})
        else:
            store.record_failure("day", outcome.task_id, str(outcome.error))
            row["error"] = str(outcome.error)
        rows.append(row)
    rows.sort(key=lambda r: r["scenario"])
    frame = pd.DataFrame(rows)
    atomic_write_text(store.path("sweep.csv"), frame.to_csv(index=False))
    atomic_write_text(store.path("sweep.json"), json.dumps(rows, indent=1, default=str))
    return rows


def configure(parser) -> None:
    parser.add_argument("sweep", type=Path, help="sweep file (TOML: [sweep], [base], [grid])")
    parser.add_argument("--out", type=Path, required=True, help="output folder of the sweep")
    parser.add_argument(
        "--workers", type=int, default=None, help="days run at once (default: number of cores)"
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run the days on an existing Dask cluster (tcp://host:port) or 'local'",
    )


def run(args) -> int:
    from .executor import default_workers

    rows = run_sweep(
        args.sweep, args.out, workers=args.workers or default_workers(), scheduler=args.scheduler
    )
    failed = [r for r in rows if "error" in r]
    print(f"{len(rows)} scenarios, {len(failed)} failed; wrote {args.out}/sweep.csv")
    return 1 if failed and len(failed) == len(rows) else 0
