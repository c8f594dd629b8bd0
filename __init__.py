"""PedNav: map-aided pedestrian navigation for QGIS.

The package imports no QGIS module at load time, so ``pednav.core`` can be
used in any Python worker; QGIS loads the plugin through :func:`classFactory`.
"""


def classFactory(iface):  # noqa: N802 - name required by QGIS
    """Entry point called by QGIS with its interface object (None headless)."""
    from .plugin.shapely_loader import load_shapely

    load_shapely()  # before anything imports shapely: see plugin/shapely_loader.py
    from .plugin.plugin import PedNavPlugin

    return PedNavPlugin(iface)
