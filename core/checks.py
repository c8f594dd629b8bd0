"""Layer checks run before building graphs: CRS, counts, invalid and empty
geometries, and which indoor/outdoor OSM tags a layer carries."""

import html
from collections import Counter
from dataclasses import dataclass, field

import shapely

from .crs import parse_crs
from .errors import InputError
from .feature_sets import parse_hstore

NAVIGATION_TAGS = ("indoor", "level", "repeat_on", "door", "entrance", "highway", "stairs", "elevator",
                   "building", "footway", "sidewalk", "width", "incline", "kerb", "surface", "conveying",
                   "room", "area")
VALUE_TAGS = ("indoor", "highway", "door", "entrance", "stairs", "building")
MAX_VALUES = 12


@dataclass
class GeometryProblem:
    fid: int
    problem: str  # "invalid", "empty" or "null"
    reason: str


@dataclass
class LayerReport:
    name: str
    crs: str
    feature_count: int
    geometry_types: Counter = field(default_factory=Counter)
    problems: list = field(default_factory=list)
    tag_counts: Counter = field(default_factory=Counter)  # tag -> features carrying it
    tag_values: dict = field(default_factory=dict)  # tag -> Counter of values

    @property
    def invalid(self):
        return [p for p in self.problems if p.problem == "invalid"]

    @property
    def empty(self):
        return [p for p in self.problems if p.problem in ("empty", "null")]


def _crs_label(crs):
    if crs is None:
        return "none"
    try:
        pj = parse_crs(crs)
    except InputError:
        return "unreadable"
    code = pj.to_authority()
    return f"{code[0]}:{code[1]} {pj.name}" if code else pj.name


def feature_tags(attributes):
    """OSM-style tags of a feature: its attributes plus those packed in ``other_tags``."""
    tags = {k: v for k, v in attributes.items() if v not in (None, "") and k != "other_tags"}
    other = attributes.get("other_tags")
    if other:
        tags.update(parse_hstore(other))
    return tags


def check_layer(features):
    """Check one ``FeatureSet``; returns a :class:`LayerReport`."""
    report = LayerReport(features.name, _crs_label(features.crs), len(features))
    for feat in features:
        geom = feat.geometry
        if geom is None:
            report.problems.append(GeometryProblem(feat.fid, "null", "no geometry"))
        elif geom.is_empty:
            report.geometry_types[geom.geom_type] += 1
            report.problems.append(GeometryProblem(feat.fid, "empty", "empty geometry"))
        else:
            report.geometry_types[geom.geom_type] += 1
            if not geom.is_valid:
                report.problems.append(GeometryProblem(feat.fid, "invalid", shapely.is_valid_reason(geom)))
        tags = feature_tags(feat.attributes)
        for tag in NAVIGATION_TAGS:
            if tag in tags:
                report.tag_counts[tag] += 1
                if tag in VALUE_TAGS:
                    report.tag_values.setdefault(tag, Counter())[str(tags[tag])] += 1
    return report


def _values_text(counter):
    common = counter.most_common(MAX_VALUES)
    text = ", ".join(f"{v} ({n})" for v, n in common)
    return text + (f", … {len(counter) - MAX_VALUES} more" if len(counter) > MAX_VALUES else "")


def tag_summary(report):
    """One line: ``indoor=room (368), corridor (43); level; door=...``."""
    parts = []
    for tag in NAVIGATION_TAGS:
        if tag not in report.tag_counts:
            continue
        values = report.tag_values.get(tag)
        count = report.tag_counts[tag]
        parts.append(f"{tag}: {_values_text(values)}" if values else f"{tag} ({count})")
    return "; ".join(parts) if parts else "none"


def render_html(reports, title="PedNav – map layer check"):
    """A self-contained HTML report of several layer reports."""
    esc = html.escape
    rows = []
    for r in reports:
        geoms = ", ".join(f"{t} ({n})" for t, n in r.geometry_types.most_common()) or "–"
        rows.append(f"<tr><td>{esc(r.name)}</td><td>{esc(r.crs)}</td><td>{r.feature_count}</td>"
                    f"<td>{esc(geoms)}</td><td>{len(r.invalid)}</td><td>{len(r.empty)}</td>"
                    f"<td>{esc(tag_summary(r))}</td></tr>")
    details = []
    for r in reports:
        if not r.problems:
            continue
        items = "".join(f"<tr><td>{p.fid}</td><td>{p.problem}</td><td>{esc(p.reason)}</td></tr>"
                        for p in r.problems)
        details.append(f"<h2>{esc(r.name)}: {len(r.problems)} geometry problem(s)</h2>"
                       f"<table><tr><th>feature id</th><th>problem</th><th>GEOS reason</th></tr>{items}</table>")
    css = ("body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;margin-bottom:1em}"
           "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}th{background:#eef}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title>"
            f"<style>{css}</style></head><body><h1>{esc(title)}</h1>"
            "<table><tr><th>layer</th><th>CRS</th><th>features</th><th>geometry types</th>"
            "<th>invalid</th><th>empty/null</th><th>navigation tags</th></tr>"
            + "".join(rows) + "</table>" + ("".join(details) or "<p>No geometry problem found.</p>")
            + "</body></html>")
