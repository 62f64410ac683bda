"""Keep numba's on-disk cache of the onboard kernels consistent with their sources.

numba (``cache=True``) checks only the source file of the cached function itself; the compiled
simulation loop inlines kernels and index constants of the component modules (``motor.MO_N``,
``tyre.lateral_force``, ...), so an edit there would leave a stale, silently wrong loop in the
cache. :func:`invalidate_if_sources_changed` fingerprints every ``*.py`` of this package and
removes the package's cache files when the fingerprint changes. It runs once at import of the
package (``etaxi_cosim/onboard/__init__.py``), before any kernel is dispatched.
"""

from __future__ import annotations

import functools
import hashlib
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


#: The compile options of every onboard kernel: numba's on-disk cache, and numpy's error model
#: for arithmetic (a float division by zero gives inf or nan instead of raising): the Python
#: model puts a zero test in front of every division of the hot loop. The results of finite
#: arithmetic are the same bit for bit; a non-finite state ends a run as diverged.
#: ``@kernel`` or ``@kernel(inline="always")``, ``kernel(parallel=True)(fn)``.
kernel = functools.partial(numba.njit, cache=True, error_model="numpy")
