"""Import shapely so that it uses its own GEOS inside QGIS processes (Linux).

``qgis``, ``qgis_process`` and the QGIS libraries link the system
``libgeos_c`` (3.11 on Debian 12), so its symbols sit in the process's global
scope.  A shapely 2 wheel bundles another GEOS (3.13 for shapely 2.1); its
extension module would then bind to the system library's symbols and
misbehave (every coordinate gains a NaN z, buffers are wrong, some calls
crash).  Importing shapely with ``RTLD_DEEPBIND`` makes the extension resolve
GEOS in its own bundled library first.  Elsewhere (pytest, plain Python,
Windows/macOS, a shapely built against the system GEOS) nothing changes.
"""

import os
import sys


def _system_geos_loaded():
    try:
        with open("/proc/self/maps", encoding="utf-8", errors="replace") as fh:
            return any("/libgeos_c.so" in line for line in fh)
    except OSError:
        return False


def load_shapely():
    """Import shapely (once) with deep binding when a system GEOS is already in the process."""
    deepbind = getattr(os, "RTLD_DEEPBIND", None)
    if "shapely" in sys.modules or deepbind is None or not _system_geos_loaded():
        return
    flags = sys.getdlopenflags()
    sys.setdlopenflags(flags | deepbind)
    try:
        import shapely  # noqa: F401
        import shapely.geometry  # noqa: F401
    except ImportError:
        pass  # reported by plugin.dependencies
    finally:
        sys.setdlopenflags(flags)
