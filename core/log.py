"""The ``pednav`` logger.  Headless it writes to stderr; the plugin adds a
handler that routes records to the QGIS message log."""

import logging
import sys

LOGGER_NAME = "pednav"


class StderrHandler(logging.StreamHandler):
    """Writes to whatever ``sys.stderr`` is at the time of the record (it may be redirected)."""

    def emit(self, record):
        self.stream = sys.stderr
        super().emit(record)


def get_logger(name=None):
    """The package logger, or a child of it (``pednav.<name>``)."""
    logger = logging.getLogger(LOGGER_NAME)
    if not logger.handlers:
        handler = StderrHandler()
        handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
        logger.propagate = False
    return logger.getChild(name) if name else logger
