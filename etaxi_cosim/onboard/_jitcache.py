"""Keep numba's on-disk cache of the onboard kernels consistent with their sources.

numba (``cache=True``) checks only the source file of the cached function itself; the compiled
simulation loop inlines kernels and index constants of the component modules (``motor.MO_N``,
``tyre.lateral_force``, ...), so an edit there would leave a stale, silently wrong loop in the
cache. :func:`invalidate_if_sources_changed` fingerprints every ``*.py`` of this package and
removes the package's cache files when the fingerprint changes. It runs once at import of the
package (``etaxi_cosim/onboard/__init__.py``), before any kernel is dispatched.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
from collections.abc import Iterator
from pathlib import Path

import numba

_HERE = Path(__file__).resolve().parent


def _fingerprint() -> str:
    h = hashlib.sha256()
    for f in sorted(_HERE.glob("*.py")):
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()


def invalidate_if_sources_changed() -> bool:
    """Delete this package's numba cache files if any source changed; True if it did."""
    cache = _HERE / "__pycache__"
    stamp = cache / "onboard_sources.sha256"
    fp = _fingerprint()
    try:
        if stamp.read_text() == fp:
            return False
    except OSError:
        pass
    try:
        cache.mkdir(exist_ok=True)
        for f in list(cache.glob("*.nbi")) + list(cache.glob("*.nbc")):
            f.unlink(missing_ok=True)
        stamp.write_text(fp)
    except OSError:  # read-only install: numba then uses its own cache directory
        return False
    return True


#: the compiled entry points this process has dispatched once (their code is loaded)
_DISPATCHED: set[str] = set()


@contextlib.contextmanager
def first_dispatch(name: str) -> Iterator[None]:
    """Run the first call of the compiled entry point ``name`` in this process alone on the
    machine.

    A day's worker processes all start with a cold cache after an install or an edit; without
    this each would compile the same loop at once (about 25 CPU-s each), on the cores the traffic
    round needs. Under an exclusive lock on a file beside the cache, the first process compiles
    and writes the cache; the others wait, then load it. Later calls, and installs where the
    lock file cannot be opened (read-only; not POSIX), do not lock.
    """
    if name in _DISPATCHED:
        yield
        return
    try:
        import fcntl

        lock = open(_HERE / "__pycache__" / "compile.lock", "a")  # noqa: SIM115
    except (ImportError, OSError):
        yield
        _DISPATCHED.add(name)
        return
    with lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
            _DISPATCHED.add(name)
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


#: The compile options of every onboard kernel: numba's on-disk cache, and numpy's error model
#: for arithmetic (a float division by zero gives inf or nan instead of raising): the Python
#: model puts a zero test in front of every division of the hot loop. The results of finite
#: arithmetic are the same bit for bit; a non-finite state ends a run as diverged.
#: ``@kernel`` or ``@kernel(inline="always")``, ``kernel(parallel=True)(fn)``.
kernel = functools.partial(numba.njit, cache=True, error_model="numpy")
