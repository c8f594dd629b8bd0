"""HTML evaluation report with embedded plots (matplotlib, Agg backend, base64 PNG).

Plots (thesis §VI.2): error histogram per run (Figure 98), box plots of the
error across runs and traces (Figure 104), time series of k (Figure 99) and
β (Figure 100), error over time, and the map of the runs.
"""

import base64
import html
import io
import textwrap
from dataclasses import dataclass, field

import numpy as np

from .evaluate import STAT_KEYS

COLOURS = {"graph": "#d62728", "pdr": "#17becf", "surface": "#9467bd", "reference": "#2ca02c"}


@dataclass
class TraceReport:
    """What the report shows for one trace: its runs, their errors and statistics."""

    name: str
    runs: dict  # run name → (t, x, y, level)
    errors: dict = field(default_factory=dict)  # run name → (t, error) arrays, NaN where not evaluated
    stats: dict = field(default_factory=dict)  # run name → statistics (core.evaluate.error_stats)
    series: dict = field(default_factory=dict)  # "k", "beta" → (t, values)
    reference: tuple = None  # (x, y) of the reference, or None
    notes: list = field(default_factory=list)


def from_replay(name, result):
    """A :class:`TraceReport` from a :class:`~pednav.core.replay.ReplayResult`."""
    errors = {run: (result.t, e) for run, e in result.error.items()}
    ref = None if result.reference is None else (result.reference.x, result.reference.y)
    start = result.start.describe() if result.start is not None else \
        f"{result.start_source} at ({result.start_xy[0]:.1f}, {result.start_xy[1]:.1f})"
    skipped = int(result.steps.meta.get("skipped_before_start", 0))
    notes = [f"{len(result)} steps; start: {start}"
             + (f"; {skipped} step(s) before the start time not integrated" if skipped else "")
             + (f"; start level {result.start_level:g} from {result.level_source}"
                if np.isfinite(result.start_level) else "; start level unknown: floors not checked")]
    series = {}
    if result.has_graph:
        f = result.filtered
        notes.append(f"{int(f['resampled'].sum())} resamplings, {int(f['recovered'].sum())} recoveries, "
                     f"{int(f['observations'].sum())} position resets; {int((f['gnss_fix'] >= 0).sum())} steps with "
                     f"an accepted GNSS fix ({int(result.gnss.accepted.sum())}/{len(result.gnss)} fixes accepted)")
        series = {"k": (result.t, f["k"]), "beta": (result.t, np.degrees(f["beta"])),
                  "heading offset": (result.t, np.degrees(f["heading_offset"]))}
    else:
        notes.append("no graph given: PDR baseline" + (" and surface filter" if result.surface is not None else ""))
    return TraceReport(name, result.runs(), errors, dict(result.stats), series, ref, notes)


def pyplot():
    """matplotlib.pyplot with the Agg backend, imported on first use (not with this module, which every
    Processing start imports: pyplot takes most of a second)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def figure_html(fig):
    """``fig`` as an inline PNG <img> tag (the figure is closed)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    pyplot().close(fig)
    return f'<img alt="plot" src="data:image/png;base64,{base64.b64encode(buf.getvalue()).decode()}"/>'


def _fmt(v):
    if v is None:
        return "–"
    return f"{v:.2f}" if isinstance(v, float) else str(v)


def _stats_table(rows):
    head = "".join(f"<th>{html.escape(k)}</th>" for k in ("trace", "run") + STAT_KEYS)
    body = "".join("<tr>" + f"<td>{html.escape(tr)}</td><td>{html.escape(run)}</td>"
                   + "".join(f"<td>{_fmt(st.get(k))}</td>" for k in STAT_KEYS) + "</tr>" for tr, run, st in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _map(tr, edges):
    fig, ax = pyplot().subplots(figsize=(7, 6))
    for line in edges or ():
        xy = np.asarray(line.coords)
        ax.plot(xy[:, 0], xy[:, 1], color="#bbbbbb", lw=0.6, zorder=1)
    if tr.reference is not None:
        ax.plot(tr.reference[0], tr.reference[1], "o-", color=COLOURS["reference"], ms=3, lw=1.2, label="reference")
    for run, (_t, x, y, _lv) in tr.runs.items():
        ax.plot(x, y, "-", color=COLOURS.get(run), lw=1.2, label=run)
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{tr.name}: trajectories")
    return figure_html(fig)


def _histograms(tr):
    runs = [r for r in tr.errors if np.isfinite(tr.errors[r][1]).any()]
    if not runs:
        return ""
    fig, axes = pyplot().subplots(1, len(runs), figsize=(4 * len(runs), 3), squeeze=False)
    for ax, run in zip(axes[0], runs):
        e = tr.errors[run][1]
        ax.hist(e[np.isfinite(e)], bins=20, color=COLOURS.get(run, "grey"))
        ax.set_title(f"{run} (Figure 98)")
        ax.set_xlabel("planimetric error (m)")
    return figure_html(fig)


def _error_time(tr):
    if not tr.errors:
        return ""
    fig, ax = pyplot().subplots(figsize=(8, 3))
    for run, (t, e) in tr.errors.items():
        ax.plot(np.asarray(t) - t[0], e, color=COLOURS.get(run), lw=1, label=run)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("error (m)")
    ax.legend(fontsize=8)
    ax.set_title("error over time")
    return figure_html(fig)


def _series(tr):
    if not tr.series:
        return ""
    fig, axes = pyplot().subplots(len(tr.series), 1, figsize=(8, 2.2 * len(tr.series)), squeeze=False, sharex=True)
    for ax, (name, (t, v)) in zip(axes[:, 0], tr.series.items()):
        ax.plot(np.asarray(t) - t[0], v, lw=1)
        ax.axhline(float(np.mean(v)), color="red", lw=0.8)  # the mean, as in Figure 99
        ax.set_ylabel(name + (" (°)" if name != "k" else ""))
    axes[0, 0].set_title("k (Figure 99), β (Figure 100) and heading offset over time")
    axes[-1, 0].set_xlabel("time (s)")
    return figure_html(fig)


def _boxplots(traces):
    data, labels = [], []
    for tr in traces:
        for run, (_t, e) in tr.errors.items():
            if np.isfinite(e).any():
                data.append(e[np.isfinite(e)])
                # one trace: its name is in the title; several: wrapped so that the labels do not overlap
                labels.append(run if len(traces) == 1 else f"{textwrap.fill(tr.name, 18)}\n{run}")
    if not data:
        return ""
    fig, ax = pyplot().subplots(figsize=(max(5, 1.8 * len(data)), 4.4))
    ax.boxplot(data, labels=labels, sym="r+")
    ax.set_ylabel("planimetric error (m)")
    ax.set_title(f"error per run (Figure 104): {traces[0].name}" if len(traces) == 1
                 else "error per run and trace (Figure 104)", fontsize=9)
    pyplot().setp(ax.get_xticklabels(), fontsize=7)
    return figure_html(fig)


def html_report(traces, title="PedNav replay evaluation", edges=None):
    """The HTML text of the report for a list of :class:`TraceReport` (``edges``: graph LineStrings)."""
    rows = [(tr.name, run, st) for tr in traces for run, st in tr.stats.items()]
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>"]
    if rows:
        parts += ["<h2>Planimetric error (m)</h2>", _stats_table(rows),
                  "<p>ipin_score: 75th percentile of (error + 15 m × floors wrong); floor_checked: points where "
                  "both the trajectory and the reference have a floor (0: floors not checked); wrong_floor: those of "
                  "them on another floor than the reference's. Landmark references are evaluated at the landmark "
                  "times.</p>", _boxplots(traces)]
    for tr in traces:
        parts.append(f"<h2>{html.escape(tr.name)}</h2>")
        parts += [f"<p>{html.escape(n)}</p>" for n in tr.notes]
        parts += [_map(tr, edges), _histograms(tr), _error_time(tr), _series(tr)]
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(path, traces, title="PedNav replay evaluation", edges=None):
    """Write :func:`html_report` to ``path``; returns the path."""
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(html_report(traces, title, edges))
    return path
