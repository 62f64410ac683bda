"""Per-movement result store of a batch run: resume without recomputation, nothing lost.

A run writes into one output folder the user named, and nowhere else::

    DIR/inputs.json                 exact inputs, versions and seed of the run
    DIR/run.log                     human-readable log
    DIR/results/<stage>/<id>.<key>.json   one file per movement, stage and inputs, written
                                    as it finishes
    DIR/failures.jsonl              one line per failed (movement, stage): flight, stage, reason

Every stored result carries the *key* of its inputs (a SHA-256 of their canonical JSON). On
restart with the same arguments a result whose key matches is reused; a result computed from
other inputs (e.g. changed release times after a feedback round) is recomputed. Files are
written atomically (temporary file + rename), so an interrupted run never leaves a half-written
result that a restart would take for a finished one.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import re
import tempfile
from collections.abc import Mapping
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

_SAFE = re.compile(r"[^A-Za-z0-9._-]")


def _jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays and paths so that ``json`` can write them."""
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    if isinstance(obj, float) and not math.isfinite(obj):
        return None if math.isnan(obj) else ("inf" if obj > 0 else "-inf")
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def canonical_json(obj: Any) -> str:
    """Deterministic JSON text (sorted keys, no whitespace) of ``obj``."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), default=_jsonable)


def input_key(obj: Any) -> str:
    """SHA-256 hex digest of the canonical JSON of ``obj``: the identity of a computation."""
    return hashlib.sha256(canonical_json(obj).encode()).hexdigest()


def safe_name(name: str) -> str:
    """A file-name-safe version of a flight id (other characters become ``_``)."""
    cleaned = _SAFE.sub("_", str(name)).strip(".")
    if not cleaned:
        raise ValueError(f"cannot make a file name of {name!r}")
    return cleaned


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (temporary file in the same folder, then rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class RunStore:
    """Results of one batch run in the folder ``root``.

    Parameters
    ----------
    root : path
        The output folder the user named. Created if missing; nothing is written outside it.
    """

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root).resolve()
        self.root.mkdir(parents=True, exist_ok=True)
        self.log = logging.getLogger(f"etaxi.run.{self.root.name}")
        if not any(getattr(h, "_etaxi_root", None) == self.root for h in self.log.handlers):
            handler = logging.FileHandler(self.root / "run.log", encoding="utf-8")
            handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
            handler._etaxi_root = self.root  # type: ignore[attr-defined]
            self.log.addHandler(handler)
            self.log.setLevel(logging.INFO)
            self.log.propagate = False

    # -- paths ---------------------------------------------------------------------------
    def path(self, *parts: str) -> Path:
        """A path inside the run folder; refuses anything that would leave it."""
        p = (self.root.joinpath(*parts)).resolve()
        if self.root not in p.parents and p != self.root:
            raise ValueError(f"refusing to write outside the output folder: {p}")
        return p

    def result_path(self, stage: str, item_id: str, key: str) -> Path:
        """Where the result of ``(stage, item_id)`` computed from inputs ``key`` is kept.

        Content-addressed: results of the same movement from different inputs (e.g. the
        rounds of a feedback loop) are all kept, so a restart reuses every one of them.
        """
        return self.path("results", safe_name(stage), f"{safe_name(item_id)}.{key[:20]}.json")

    # -- inputs --------------------------------------------------------------------------
    def record_inputs(self, inputs: Mapping[str, Any]) -> None:
        """Write ``inputs.json`` (arguments, file hashes, versions, seed) with a timestamp."""
        doc = {"recorded_utc": datetime.now(UTC).isoformat(timespec="seconds"), **inputs}
        atomic_write_text(self.path("inputs.json"), json.dumps(doc, indent=2, default=_jsonable))

    # -- results -------------------------------------------------------------------------
    def get(self, stage: str, item_id: str, key: str) -> dict[str, Any] | None:
        """The stored result of ``(stage, item_id)`` if it was computed from inputs ``key``."""
        p = self.result_path(stage, item_id, key)
        if not p.is_file():
            return None
        try:
            doc = json.loads(p.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            self.log.warning("unreadable stored result %s: recomputing", p.name)
            return None
        if doc.get("key") != key:
            return None
        return doc["result"]

    def put(self, stage: str, item_id: str, key: str, result: Mapping[str, Any]) -> None:
        """Store ``result`` of ``(stage, item_id)`` computed from inputs ``key``."""
        text = json.dumps(
            {"stage": stage, "id": item_id, "key": key, "result": result}, default=_jsonable
        )
        atomic_write_text(self.result_path(stage, item_id, key), text)

    def record_failure(self, stage: str, item_id: str, reason: str) -> None:
        """Append a failure line (flight, stage, reason) and log it."""
        line = canonical_json({"flight": item_id, "stage": stage, "reason": reason})
        with self.path("failures.jsonl").open("a", encoding="utf-8") as fh:
            fh.write(line + "\n")
        self.log.warning("failed %s at %s: %s", item_id, stage, reason)

    def failures(self) -> list[dict[str, str]]:
        """All failures recorded so far, the last one per (flight, stage), in (flight, stage)
        order: the same list whichever worker recorded its failure first."""
        p = self.path("failures.jsonl")
        if not p.is_file():
            return []
        last: dict[tuple[str, str], dict[str, str]] = {}
        for line in p.read_text(encoding="utf-8").splitlines():
            if line.strip():
                d = json.loads(line)
                last[(d["flight"], d["stage"])] = d
        return [last[k] for k in sorted(last)]

    def clear_failures(self, *, keep_stages: tuple[str, ...] = ()) -> None:
        """Forget earlier failures (a restarted run tries failed movements again).

        ``keep_stages``: failures of these stages are kept (e.g. the schedule's, when a feedback
        round recomputes everything after it).
        """
        p = self.path("failures.jsonl")
        if not keep_stages or not p.is_file():
            p.unlink(missing_ok=True)
            return
        lines = [
            line
            for line in p.read_text(encoding="utf-8").splitlines()
            if line.strip() and json.loads(line)["stage"] in keep_stages
        ]
        atomic_write_text(p, "".join(line + "\n" for line in lines))
