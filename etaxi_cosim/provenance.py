"""What a run was computed from: package versions, input file hashes, arguments, seed.

Written into every run folder (``inputs.json``) so that a result can be traced and repeated.
"""

from __future__ import annotations

import functools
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
        "model_digest": model_digest(),
        "python": sys.version.split()[0],
        "platform": platform.platform(),
    }


#: what of the repository a result is computed from: the package's code and the parameter files
_MODEL_GLOBS = (
    ("etaxi_cosim", ("*.py",)),
    ("fleets", ("*.toml", "*.yaml", "*.yml", "*.csv")),
)


@functools.cache
def model_digest() -> str:
    """SHA-256 (first 16 hex digits) of the code and parameter files results depend on.

    Part of every stored result's input key, with the key packages' versions: a run resumed
    after the code, a parameter file or a solver changed recomputes instead of mixing results
    of two models.
    """
    from .params import REPO_ROOT

    h = hashlib.sha256(repr(sorted(package_versions().items())).encode())
    for folder, patterns in _MODEL_GLOBS:
        files = {p for pat in patterns for p in (REPO_ROOT / folder).rglob(pat)}
        _hash_files(h, files, REPO_ROOT)
    return h.hexdigest()[:16]


def folder_digest(folder: str | Path) -> str:
    """SHA-256 (first 16 hex digits) of a folder's files (names and bytes), e.g. a network."""
    h = hashlib.sha256()
    _hash_files(h, Path(folder).rglob("*"), Path(folder))
    return h.hexdigest()[:16]


def _hash_files(h, paths: Iterable[Path], root: Path) -> None:
    """Feed each file's path below ``root`` and its SHA-256 into ``h``, in sorted order."""
    for p in sorted(q for q in paths if q.is_file()):
        h.update(p.relative_to(root).as_posix().encode())
        h.update(file_sha256(p).encode())
