"""What a run was computed from: package versions, input file hashes, arguments, seed.

Written into every run folder (``inputs.json``) so that a result can be traced and repeated.
"""

from __future__ import annotations

import hashlib
import platform
import sys
from collections.abc import Iterable, Mapping
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

#: distributions whose versions change the numbers
KEY_PACKAGES = (
    "etaxi-cosim",
    "numpy",
    "scipy",
    "pandas",
    "cvxpy",
    "clarabel",
    "eclipse-sumo",
    "libsumo",
    "openap",
    "control",
    "numba",
    "networkx",
)


def package_versions(names: Iterable[str] = KEY_PACKAGES) -> dict[str, str | None]:
    """Installed version of each distribution (``None`` if not installed)."""
    out: dict[str, str | None] = {}
    for name in names:
        try:
            out[name] = version(name)
        except PackageNotFoundError:
            out[name] = None
    return out


def file_sha256(path: str | Path) -> str:
    """SHA-256 hex digest of a file's bytes."""
    h = hashlib.sha256()
    with Path(path).open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def describe_inputs(
    arguments: Mapping[str, Any], files: Mapping[str, str | Path | None]
) -> dict[str, Any]:
    """The ``inputs.json`` document of a run.

    Parameters
    ----------
    arguments : mapping
        The run's options, as given (paths as strings).
    files : mapping
        Role -> path of every input file (schedule, fleet, network); hashed.
    """
    hashed = {
        role: {"path": str(p), "sha256": file_sha256(p)}
        for role, p in files.items()
        if p is not None and Path(p).is_file()
    }
    return {
        "arguments": {k: (str(v) if isinstance(v, Path) else v) for k, v in arguments.items()},
        "files": hashed,
        "versions": package_versions(),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
    }
