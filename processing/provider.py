"""The ``pednav`` Processing provider.

Algorithms are found in :mod:`pednav.processing.algorithms`: every module
there defines one :class:`~pednav.processing.base.PedNavAlgorithm` subclass.
"""

import importlib
import inspect
import pkgutil
from pathlib import Path

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from .. import core  # noqa: F401 - fail early if the package is broken
from . import algorithms
from .base import PedNavAlgorithm

ICON = Path(__file__).resolve().parent.parent / "resources" / "icons" / "pednav.svg"


def algorithm_classes():
    """The algorithm classes, one per module of ``processing/algorithms``, sorted by id."""
    classes = []
    for info in pkgutil.iter_modules(algorithms.__path__):
        module = importlib.import_module(f"{algorithms.__name__}.{info.name}")
        found = [c for _, c in inspect.getmembers(module, inspect.isclass)
                 if issubclass(c, PedNavAlgorithm) and c is not PedNavAlgorithm and c.__module__ == module.__name__]
        classes.extend(found)
    return sorted(classes, key=lambda c: c.ALG_ID)


class PedNavProvider(QgsProcessingProvider):
    """Provider id ``pednav``, display name "PedNav"."""

    def id(self):
        return "pednav"

    def name(self):
        return "PedNav"

    def longName(self):
        return "PedNav – map-aided pedestrian navigation"

    def icon(self):
        return QIcon(str(ICON))

    def svgIconPath(self):
        return str(ICON)

    def loadAlgorithms(self):
        for cls in algorithm_classes():
            self.addAlgorithm(cls())
