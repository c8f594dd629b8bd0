"""Routes the ``pednav`` Python logger to the QGIS message log."""

import logging

from qgis.core import Qgis, QgsMessageLog

_LEVELS = ((logging.ERROR, Qgis.Critical), (logging.WARNING, Qgis.Warning), (logging.NOTSET, Qgis.Info))


class QgisLogHandler(logging.Handler):
    """Writes log records to the "PedNav" tab of the message log."""

    def emit(self, record):
        level = next(q for threshold, q in _LEVELS if record.levelno >= threshold)
        QgsMessageLog.logMessage(self.format(record), "PedNav", level)


def install(logger):
    """Replace ``logger``'s stderr handler by a QGIS message-log one; return it."""
    handler = QgisLogHandler()
    handler.setFormatter(logging.Formatter("%(name)s: %(message)s"))
    for old in list(logger.handlers):
        if isinstance(old, logging.StreamHandler):
            logger.removeHandler(old)
    logger.addHandler(handler)
    return handler
