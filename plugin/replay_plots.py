"""Plots of a replay in the dock (matplotlib, which QGIS ships): error over time, k̂ and β̂, Neff.

A vertical cursor marks the current step; a click on any plot emits
``step_clicked`` with the step nearest to the clicked time.
"""

import numpy as np
from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg
from matplotlib.figure import Figure
from qgis.PyQt.QtCore import pyqtSignal
from qgis.PyQt.QtWidgets import QSizePolicy

from ..core.palette import palette, run_colour

RUN_STYLE = {"graph": ("filtered", run_colour("graph"), "-"), "surface": ("surface filter", run_colour("surface"), "-"),
             "pdr": ("PDR only", run_colour("pdr"), "--")}
SERIES = palette()["series"]


class ReplayPlots(FigureCanvasQTAgg):
    """Three stacked plots sharing the time axis."""

    step_clicked = pyqtSignal(int)

    def __init__(self, parent=None):
        self.figure = Figure(figsize=(4.2, 4.6), dpi=90, tight_layout=True)
        super().__init__(self.figure)
        self.setParent(parent)
        self.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Expanding)
        self.setMinimumHeight(300)
        self.ax_error, self.ax_k, self.ax_neff = self.figure.subplots(3, 1, sharex=True)
        self.ax_beta = self.ax_k.twinx()
        self.cursors = []
        self.t = np.empty(0)
        self.mpl_connect("button_press_event", self._clicked)
        self._empty()

    def _empty(self):
        for ax in (self.ax_error, self.ax_k, self.ax_beta, self.ax_neff):
            ax.clear()
        self.ax_error.text(0.5, 0.5, "run a replay to see its plots", ha="center", va="center",
                           transform=self.ax_error.transAxes, color=SERIES["muted"])
        self.cursors = []
        self.draw_idle()

    def set_result(self, result):
        """Plot ``result`` (a ReplayResult); None clears the plots."""
        for ax in (self.ax_error, self.ax_k, self.ax_beta, self.ax_neff):
            ax.clear()
        if result is None or not len(result.t):
            self.t = np.empty(0)
            self._empty()
            return
        t = np.asarray(result.t, dtype=float) - float(result.t[0])
        self.t = t
        f = result.filtered
        ax = self.ax_error
        if result.error:
            for run, err in result.error.items():
                label, colour, style = RUN_STYLE.get(run, (run, "#607d8b", "-"))
                stats = result.stats.get(run, {})
                mean = stats.get("mean")
                text = f"{label} (mean {mean:.1f} m)" if mean is not None else label
                ax.plot(t, np.asarray(err, dtype=float), style, color=colour, lw=1.2, label=text)
            ax.legend(loc="upper left", fontsize=7, frameon=False)
        else:
            ax.text(0.5, 0.5, "no reference: no error", ha="center", va="center", transform=ax.transAxes,
                    color=SERIES["muted"])
        ax.set_ylabel("error (m)", fontsize=8)
        ax.set_ylim(bottom=0)
        self.ax_k.plot(t, f["k"], color=SERIES["k"], lw=1.2)
        self.ax_k.set_ylabel("k̂ (step scale)", fontsize=8, color=SERIES["k"])
        self.ax_beta.plot(t, np.degrees(f["beta"]), color=SERIES["beta"], lw=0.9, alpha=0.8)
        self.ax_beta.set_ylabel("β̂ (°)", fontsize=8, color=SERIES["beta"])
        neff = np.asarray(f["neff"], dtype=float)
        np_total = float(getattr(result.config, "particles", 0) or 0)
        frac = neff / np_total if np_total > 0 else neff
        self.ax_neff.plot(t, frac, color=SERIES["neff"], lw=1.0)
        resampled = np.asarray(f["resampled"], dtype=bool)
        if resampled.any():
            self.ax_neff.plot(t[resampled], frac[resampled], "|", color=SERIES["resampled"], ms=5, label="resampled")
        recovered = np.asarray(f["recovered"], dtype=bool)
        if recovered.any():
            self.ax_neff.plot(t[recovered], frac[recovered], "v", color=SERIES["recovered"], ms=5, label="recovered")
        if resampled.any() or recovered.any():
            self.ax_neff.legend(loc="upper right", fontsize=7, frameon=False)
        self.ax_neff.set_ylabel("Neff / Np" if np_total > 0 else "Neff", fontsize=8)
        self.ax_neff.set_xlabel("time since the first step (s)", fontsize=8)
        for a in (self.ax_error, self.ax_k, self.ax_beta, self.ax_neff):
            a.tick_params(labelsize=7)
            if a is not self.ax_beta:
                a.grid(True, lw=0.3, alpha=0.6)
        self.cursors = [a.axvline(t[0], color=SERIES["cursor"], lw=1.0)
                        for a in (self.ax_error, self.ax_k, self.ax_neff)]
        self.draw_idle()

    def set_step(self, i):
        """Move the cursor to step ``i``."""
        if not len(self.t):
            return
        x = self.t[int(min(max(i, 0), len(self.t) - 1))]
        for line in self.cursors:
            line.set_xdata([x, x])
        self.draw_idle()

    def step_at(self, x):
        """The step nearest to time ``x`` (s since the first step)."""
        return int(np.argmin(np.abs(self.t - x))) if len(self.t) else 0

    def _clicked(self, event):
        if event.xdata is None or not len(self.t):
            return
        self.step_clicked.emit(self.step_at(event.xdata))
