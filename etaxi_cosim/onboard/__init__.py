"""onboard layer."""

from ._jitcache import invalidate_if_sources_changed as _invalidate

# numba caches each kernel by its own file only; drop the package's cache when any source of
# the package changed (the compiled loop inlines kernels and constants of the other modules)
_invalidate()
