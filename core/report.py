"""HTML evaluation report with embedded plots (matplotlib, Agg backend, base64 PNG).

At the top: what the report was made from (inputs, parameters, the PedNav and QGIS versions — passed in by the
caller, core knows no QGIS — and the date). Then the statistics and, per trace, the map of the runs level by
level on the walkable scenes and the graph, the POI detections table, and the plots (thesis §VI.2): error
histogram per run (Figure 98), box plots of the error across runs and traces (Figure 104), time series of k
(Figure 99) and β (Figure 100), error over time. Colours are the dock's and the styles' (core.palette).
"""

import base64
import html
import io
import textwrap
from dataclasses import dataclass, field
from datetime import datetime, timezone

import numpy as np
import shapely

from .palette import palette, run_colour
from .trajectory_evaluation import STAT_KEYS

DETECTION_COLUMNS = (("t", "time (s)"), ("cls", "class"), ("poi_type", "POI type"), ("rho", "ρ"),
                     ("poi_id", "POI found"), ("distance", "distance (m)"), ("accepted", "accepted"),
                     ("jump", "jump (m)"), ("reason", "reason"))


@dataclass
class ReportContext:
    """What a report was made from, shown at its top."""

    inputs: dict = field(default_factory=dict)  # name → file or layer
    parameters: dict = field(default_factory=dict)  # name → value
    versions: dict = field(default_factory=dict)  # e.g. {"PedNav": "0.1.0", "QGIS": "3.22.16-Białowieża"}
    created: datetime = None  # None: now (UTC)


@dataclass
class TraceReport:
    """What the report shows for one trace: its runs, their errors and statistics."""

    name: str
    runs: dict  # run name → (t, x, y, level)
    errors: dict = field(default_factory=dict)  # run name → (t, error) arrays, NaN where not evaluated
    stats: dict = field(default_factory=dict)  # run name → statistics (core.trajectory_evaluation.error_stats)
    series: dict = field(default_factory=dict)  # "k", "beta" → (t, values)
    reference: tuple = None  # (x, y) or (x, y, level) of the reference, or None
    notes: list = field(default_factory=list)
    detections: list = field(default_factory=list)  # POI detection rows (core.motion.detection), accepted or not


def level_map(crs, graph=None, walkable=None):
    """{level: {"scenes": walkable area or None, "edges": [LineString]}} in ``crs`` for the report's map:
    ``graph`` a NavGraph in ``crs`` (an edge shows on its two levels), ``walkable`` what run_replay takes."""
    from .filter.surface_filter import walkable_by_level

    levels = {}
    if walkable is not None:
        for level, area in walkable_by_level(walkable, crs).items():
            levels.setdefault(float(level), {"scenes": None, "edges": []})["scenes"] = area.area
    if graph is not None:
        for line, a, b in zip(graph.edge_geometry, graph.edge_level_from, graph.edge_level_to):
            for level in {float(a), float(b)}:
                levels.setdefault(level, {"scenes": None, "edges": []})["edges"].append(line)
    return levels


def from_replay(name, result, detections=()):
    """A :class:`TraceReport` from a :class:`~pednav.core.replay.ReplayResult` (and its POI detections)."""
    errors = {run: (result.t, e) for run, e in result.error.items()}
    ref = None if result.reference is None else (result.reference.x, result.reference.y, result.reference.level)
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
    return TraceReport(name, result.runs(), errors, dict(result.stats), series, ref, notes, list(detections))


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
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "–"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    return f"{v:.2f}" if isinstance(v, (float, np.floating)) else str(v)


def _stats_table(rows):
    head = "".join(f"<th>{html.escape(k)}</th>" for k in ("trace", "run") + STAT_KEYS)
    body = "".join("<tr>" + f"<td>{html.escape(tr)}</td><td>{html.escape(run)}</td>"
                   + "".join(f"<td>{_fmt(st.get(k))}</td>" for k in STAT_KEYS) + "</tr>" for tr, run, st in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _levels_shown(tr, layers):
    """The levels the runs visit (all of the map's when they carry none); [None]: one panel, no level."""
    visited = {float(v) for _t, _x, _y, lv in tr.runs.values() for v in np.asarray(lv, float) if np.isfinite(v)}
    return sorted(visited or set(layers)) or [None]


def _on_level(values, levels, level):
    """``values`` with NaN where the level is another one (unknown levels show on every level)."""
    values = np.asarray(values, float).copy()
    if level is not None and levels is not None:
        levels = np.asarray(levels, float)
        values[np.isfinite(levels) & (levels != level)] = np.nan
    return values


def _draw_scenes(ax, area):
    colours = palette()
    for polygon in shapely.get_parts(area):
        if polygon.geom_type != "Polygon":
            continue
        ax.fill(*polygon.exterior.xy, color=colours["scene_kinds"]["corridor"], zorder=0)
        for ring in polygon.interiors:
            ax.fill(*ring.xy, color="#ffffff", zorder=0)
        for ring in (polygon.exterior, *polygon.interiors):
            ax.plot(*ring.xy, color=colours["scene_outline"], lw=0.5, zorder=1)


def _draw_detections(ax, tr, level):
    graph_level = tr.runs["graph"][3] if "graph" in tr.runs else None
    colours = palette()["detections"]
    for accepted, marker in ((True, "^"), (False, "x")):
        xy = [(r["poi_x"], r["poi_y"]) if r["found"] else (r["search_x"], r["search_y"]) for r in tr.detections
              if r["accepted"] == accepted and r["search_x"] is not None
              and (level is None or graph_level is None or not np.isfinite(graph_level[r["step"]])
                   or graph_level[r["step"]] == level)]
        if xy:
            x, y = np.asarray(xy, float).T
            ax.plot(x, y, marker, color=colours["accepted" if accepted else "rejected"], ms=6, mfc="none"
                    if not accepted else colours["accepted"], ls="none", zorder=5,
                    label="POI detection, " + ("accepted" if accepted else "rejected"))


def _map_figure(tr, layers):
    """The runs level by level over the walkable scenes and the graph edges of that level (a figure)."""
    layers = layers or {}
    levels = _levels_shown(tr, layers)
    fig, axes = pyplot().subplots(1, len(levels), figsize=(min(6.5 * len(levels), 16), 6), squeeze=False)
    for ax, level in zip(axes[0], levels):
        shown = layers.get(level, {}) if level is not None else {}
        if shown.get("scenes") is not None:
            _draw_scenes(ax, shown["scenes"])
        edges = shown.get("edges", ()) if level is not None else [e for lv in layers.values() for e in lv["edges"]]
        for line in edges:
            xy = np.asarray(line.coords)
            ax.plot(xy[:, 0], xy[:, 1], color="#9e9e9e", lw=0.6, zorder=2)
        if tr.reference is not None:
            ref_level = tr.reference[2] if len(tr.reference) > 2 else None
            ax.plot(tr.reference[0], _on_level(tr.reference[1], ref_level, level), ":", color=run_colour("reference"),
                    lw=1.2, label="reference", zorder=3)
        for run, (_t, x, y, lv) in tr.runs.items():
            ax.plot(x, _on_level(y, lv, level), "--" if run == "pdr" else "-", color=run_colour(run), lw=1.2,
                    label=run, zorder=4)
        _draw_detections(ax, tr, level)
        ax.set_aspect("equal", adjustable="datalim")
        ax.ticklabel_format(useOffset=False, style="plain")
        ax.tick_params(labelsize=7)
        ax.set_xlabel("easting (m)", fontsize=8)
        ax.set_ylabel("northing (m)", fontsize=8)
        ax.set_title(f"{tr.name}: level {level:g}" if level is not None else f"{tr.name}: trajectories", fontsize=9)
    axes[0, 0].legend(loc="best", fontsize=7)
    return fig


def _context_html(context):
    """The inputs, parameters, versions and date of ``context``."""
    created = (context.created or datetime.now(timezone.utc)).astimezone(timezone.utc)
    made = ", ".join(f"{html.escape(k)} {html.escape(str(v))}" for k, v in context.versions.items())
    parts = [f"<p class='made'>Made on {created.strftime('%Y-%m-%d %H:%M:%S')} UTC"
             + (f" with {made}" if made else "") + ".</p>"]
    for title, values in (("Inputs", context.inputs), ("Parameters", context.parameters)):
        if values:
            rows = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(_fmt(v))}</td></tr>"
                           for k, v in values.items())
            parts.append(f"<h2>{title}</h2><table class='{title.lower()}'>{rows}</table>")
    return "\n".join(parts)


def _detections_table(rows):
    """One line per POI detection candidate (accepted or rejected, with the reason)."""
    if not rows:
        return ""
    head = "".join(f"<th>{html.escape(label)}</th>" for _key, label in DETECTION_COLUMNS)
    body = "".join(f"<tr class='{'accepted' if r['accepted'] else 'rejected'}'>"
                   + "".join(f"<td>{html.escape(_fmt(r[key]))}</td>" for key, _label in DETECTION_COLUMNS)
                   + "</tr>" for r in rows)
    accepted = sum(bool(r["accepted"]) for r in rows)
    return (f"<h3>POI detections: {accepted} accepted of {len(rows)}</h3>"
            f"<table class='detections'><tr>{head}</tr>{body}</table>")


def _histograms(tr):
    runs = [r for r in tr.errors if np.isfinite(tr.errors[r][1]).any()]
    if not runs:
        return ""
    fig, axes = pyplot().subplots(1, len(runs), figsize=(4 * len(runs), 3), squeeze=False)
    for ax, run in zip(axes[0], runs):
        e = tr.errors[run][1]
        ax.hist(e[np.isfinite(e)], bins=20, color=run_colour(run))
        ax.set_title(f"{run} (Figure 98)")
        ax.set_xlabel("planimetric error (m)")
    return figure_html(fig)


def _error_time(tr):
    if not tr.errors:
        return ""
    fig, ax = pyplot().subplots(figsize=(8, 3))
    for run, (t, e) in tr.errors.items():
        ax.plot(np.asarray(t) - t[0], e, color=run_colour(run), lw=1, label=run)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("error (m)")
    ax.legend(fontsize=8)
    ax.set_title("error over time")
    return figure_html(fig)


def _series(tr):
    if not tr.series:
        return ""
    fig, axes = pyplot().subplots(len(tr.series), 1, figsize=(8, 2.2 * len(tr.series)), squeeze=False, sharex=True)
    colours = palette()["series"]
    for ax, (name, (t, v)) in zip(axes[:, 0], tr.series.items()):
        ax.plot(np.asarray(t) - t[0], v, lw=1, color=colours.get(name, colours["neff"]))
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


def html_report(traces, title="PedNav replay evaluation", layers=None, context=None):
    """The HTML text of the report for a list of :class:`TraceReport` (``layers``: :func:`level_map`,
    ``context``: :class:`ReportContext`)."""
    rows = [(tr.name, run, st) for tr in traces for run, st in tr.stats.items()]
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
             f"tr.rejected td{{color:{palette()['detections']['rejected']}}}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>", _context_html(context or ReportContext())]
    if rows:
        parts += ["<h2>Planimetric error (m)</h2>", _stats_table(rows),
                  "<p>ipin_score: 75th percentile of (error + 15 m × floors wrong); floor_checked: points where "
                  "both the trajectory and the reference have a floor (0: floors not checked); wrong_floor: those of "
                  "them on another floor than the reference's. Landmark references are evaluated at the landmark "
                  "times.</p>", _boxplots(traces)]
    for tr in traces:
        parts.append(f"<h2>{html.escape(tr.name)}</h2>")
        parts += [f"<p>{html.escape(n)}</p>" for n in tr.notes]
        parts += [figure_html(_map_figure(tr, layers)), _detections_table(tr.detections), _histograms(tr),
                  _error_time(tr), _series(tr)]
    parts.append("</body></html>")
    return "\n".join(parts)


def write_report(path, traces, title="PedNav replay evaluation", layers=None, context=None):
    """Write :func:`html_report` to ``path``; returns the path."""
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(html_report(traces, title, layers, context))
    return path
