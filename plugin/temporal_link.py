"""The replay dock's step and QGIS's Temporal Controller kept on the same time: moving one moves the other.

The replay layers' ``datetime`` fields and the dock's steps share one clock (``replay_results.step_datetimes``),
so a step is found from the controller's current range and a frame from a step's time."""

import contextlib

import numpy as np
from qgis.core import QgsDateTimeRange, QgsInterval, QgsTemporalNavigationObject
from qgis.PyQt.QtCore import QDateTime, Qt


class TemporalLink:
    """Links ``canvas``'s temporal navigation (when it has one: QGIS Desktop) to ``show_step(i)``."""

    def __init__(self, canvas, show_step):
        self.canvas = canvas
        self.show_step = show_step
        self.navigation = None
        self.step_ms = np.zeros(0, dtype=np.int64)
        self._syncing = False

    def set_steps(self, datetimes):
        """Take the steps' QDateTimes; the controller's extent becomes the walk's, one frame ≈ one step, its range
        cumulative (from the walk's start to the current frame)."""
        self.disconnect()
        controller = self.canvas.temporalController() if self.canvas is not None else None
        if not isinstance(controller, QgsTemporalNavigationObject) or not datetimes:
            return
        self.step_ms = np.array([d.toMSecsSinceEpoch() for d in datetimes], dtype=np.int64)
        self.navigation = controller
        gaps = np.diff(self.step_ms)
        frame_s = max(float(np.median(gaps)) / 1000.0, 0.1) if gaps.size else 1.0
        start, end = self._datetime(self.step_ms[0]), self._datetime(self.step_ms[-1] + int(frame_s * 1000))
        self._syncing = True
        try:
            controller.setNavigationMode(QgsTemporalNavigationObject.Animated)
            controller.setFrameDuration(QgsInterval(frame_s))
            controller.setTemporalRangeCumulative(True)  # the temporal layers show the walk so far, as the dock
            controller.setTemporalExtents(QgsDateTimeRange(start, end))
        finally:
            self._syncing = False
        controller.updateTemporalRange.connect(self._on_range)

    def disconnect(self):
        if self.navigation is not None:
            with contextlib.suppress(TypeError):  # already disconnected
                self.navigation.updateTemporalRange.disconnect(self._on_range)
        self.navigation = None

    def step_shown(self, i):
        """The dock shows step ``i``: move the controller to the frame holding its time."""
        if self.navigation is None or self._syncing or not 0 <= i < self.step_ms.size:
            return
        frame = self.navigation.findBestFrameNumberForFrameStart(self._datetime(self.step_ms[i]))
        if frame != self.navigation.currentFrameNumber():
            self._syncing = True
            try:
                self.navigation.setCurrentFrameNumber(frame)
            finally:
                self._syncing = False

    def _on_range(self, time_range):
        """The controller moved: show the last step at or before the end of its range."""
        if self._syncing or self.step_ms.size == 0 or not time_range.end().isValid():
            return
        end = time_range.end().toMSecsSinceEpoch()
        i = int(np.clip(np.searchsorted(self.step_ms, end, side="right") - 1, 0, self.step_ms.size - 1))
        self._syncing = True
        try:
            self.show_step(i)
        finally:
            self._syncing = False

    @staticmethod
    def _datetime(ms):
        return QDateTime.fromMSecsSinceEpoch(int(ms), Qt.UTC)
