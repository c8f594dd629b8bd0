"""Shared reading machinery: bad-line bookkeeping, numeric tables, time-series
checks (order, duplicates, gaps, units) and resampling onto one clock."""

from pathlib import Path

import numpy as np

from ..errors import InputError
from ..trace import GnssFixes, SensorSeries, TraceIssue

G = 9.80665
# Expected magnitude range of each sensor in PedNav units, and what to do otherwise.
_UNITS = {
    "acc": ("m/s²", 3.0, 30.0),
    "gyro": ("rad/s", 0.0, 8.0),
    "mag": ("µT", 5.0, 400.0),
    "pressure": ("hPa", 300.0, 1100.0),
}


class BadLines:
    """Collects malformed lines: raises at the first one unless ``skip`` is set,
    then counts every skipped line per file so the summary can report them."""

    def __init__(self, skip=False):
        self.skip = skip
        self.counts = {}
        self.examples = {}

    def bad(self, source, line, message):
        if not self.skip:
            raise InputError(f"{message} (set skip_bad_lines to skip such lines)", source=source, line=line)
        key = str(source)
        self.counts[key] = self.counts.get(key, 0) + 1
        self.examples.setdefault(key, f"line {line}: {message}")

    def issues(self):
        return [TraceIssue("bad_line", Path(src).name, f"{n} malformed line(s) skipped in {src}; first: "
                           f"{self.examples[src]}", n) for src, n in self.counts.items()]


def to_float(text):
    """float() that also accepts a decimal comma; '' and 'nan'/'null' give NaN."""
    text = text.strip()
    if text == "" or text.lower() in ("nan", "null", "none", "na"):
        return np.nan
    return float(text.replace(",", ".")) if "," in text and "." not in text else float(text)


def read_table(path, ncols, errors, delimiter=None, skip_header=0, comment="#", allow_empty=False,
               min_cols=None):
    """Numeric table (n, ncols) from a text file.

    Fast path: ``np.loadtxt``; when it fails, every line is parsed to find
    (and report or skip) the malformed ones by line number.  Rows with fewer
    than ``min_cols`` (default ``ncols``) fields are bad; extra fields are ignored."""
    path = Path(path)
    min_cols = ncols if min_cols is None else min_cols
    if not allow_empty and min_cols == ncols:
        try:
            data = np.loadtxt(path, delimiter=delimiter, skiprows=skip_header, comments=comment, ndmin=2,
                              usecols=range(ncols), dtype=float)
            if data.shape[1] == ncols and np.isfinite(data).all():
                return data
        except (ValueError, IndexError):
            pass
    rows = []
    with open(path, encoding="utf-8", errors="replace") as fh:
        for lineno, line in enumerate(fh, start=1):
            if lineno <= skip_header or not line.strip() or (comment and line.lstrip().startswith(comment)):
                continue
            parts = line.strip().split(delimiter)
            if len(parts) < min_cols:
                errors.bad(path, lineno, f"expected {min_cols} fields, found {len(parts)}")
                continue
            try:
                vals = [to_float(p) for p in parts[:ncols]]
            except ValueError:
                errors.bad(path, lineno, f"non-numeric value in {line.strip()[:60]!r}")
                continue
            vals += [np.nan] * (ncols - len(vals))
            if not allow_empty and not np.isfinite(vals[:min_cols]).all():
                errors.bad(path, lineno, f"missing or non-finite value in {line.strip()[:60]!r}")
                continue
            rows.append(vals)
    return np.asarray(rows, dtype=float).reshape(-1, ncols)


def _order_and_duplicates(t, name, issues):
    """Stable time order and one sample per timestamp; both problems reported."""
    back = int(np.count_nonzero(np.diff(t) < 0))
    order = np.argsort(t, kind="stable")
    if back:
        issues.append(TraceIssue("out_of_order", name, f"{back} {name} timestamp(s) went back in time; "
                                 "samples were re-sorted by time", back))
    t_sorted = t[order]
    dup = np.concatenate([[False], np.diff(t_sorted) == 0])
    ndup = int(dup.sum())
    if ndup:
        issues.append(TraceIssue("duplicate", name, f"{ndup} duplicate {name} timestamp(s); the later "
                                 "sample(s) with the same time were dropped", ndup))
    return order[~dup]


def report_gaps(t, name, issues, factor=5.0, minimum=0.25):
    """Report intervals longer than ``factor`` × the median interval (and ``minimum`` seconds)."""
    if len(t) < 3:
        return
    dt = np.diff(t)
    limit = max(factor * float(np.median(dt)), minimum)
    big = dt > limit
    if big.any():
        k = int(big.sum())
        i = int(np.argmax(dt))
        issues.append(TraceIssue("gap", name, f"{k} gap(s) in {name} longer than {limit:.2f} s; longest "
                                 f"{dt[i]:.2f} s at t={t[i]:.2f} s", k))


def _fix_units(values, name, issues):
    unit, lo, hi = _UNITS[name]
    mag = np.linalg.norm(values, axis=1) if values.ndim == 2 else np.abs(values)
    typical = float(np.median(mag)) if len(mag) else 0.0
    if name == "gyro":
        if np.percentile(mag, 95) > 15.0:
            issues.append(TraceIssue("unit", name, "gyroscope looks like deg/s (95th percentile "
                                     f"{np.percentile(mag, 95):.0f}); converted to rad/s"))
            return np.radians(values)
        return values
    scale, what = 1.0, None
    if name == "acc" and 0.7 < typical < 1.4:
        scale, what = G, "g"
    elif name == "mag" and typical > 2000.0:
        scale, what = 1e-3, "nT"
    elif name == "mag" and 0.05 < typical < 2.0:
        scale, what = 100.0, "gauss"
    elif name == "pressure" and typical > 30000.0:
        scale, what = 0.01, "Pa"
    elif name == "pressure" and 30.0 < typical < 110.0:
        scale, what = 10.0, "kPa"
    if what:
        issues.append(TraceIssue("unit", name, f"{name} median magnitude {typical:.3g} looks like {what}; "
                                 f"converted to {unit}"))
        return values * scale
    if len(mag) and not (lo <= typical <= hi):
        issues.append(TraceIssue("unit", name, f"{name} median magnitude {typical:.3g} is outside the "
                                 f"expected {lo}–{hi} {unit}; values kept as read"))
    return values


def make_series(name, t, values, issues):
    """A checked :class:`SensorSeries` (sorted, de-duplicated, units fixed), or None when empty."""
    t = np.asarray(t, dtype=float)
    values = np.asarray(values, dtype=float)
    if len(t) == 0:
        return None
    keep = _order_and_duplicates(t, name, issues)
    t, values = t[keep], values[keep]
    report_gaps(t, name, issues)
    values = _fix_units(values, name, issues)
    return SensorSeries(t=t, values=values, unit=_UNITS[name][0])


def make_gnss(t, lat, lon, altitude=None, accuracy=None, hdop=None, snr=None, satellites=None, issues=None):
    """Checked :class:`GnssFixes`; invalid positions are dropped and reported."""
    t = np.asarray(t, dtype=float)
    n = len(t)

    def col(a):
        return np.full(n, np.nan) if a is None else np.asarray(a, dtype=float)

    cols = [col(c) for c in (lat, lon, altitude, accuracy, hdop, snr, satellites)]
    if n == 0:
        return None
    valid = (np.abs(cols[0]) <= 90) & (np.abs(cols[1]) <= 180) & ~((cols[0] == 0) & (cols[1] == 0))
    if (~valid).any():
        issues.append(TraceIssue("invalid_fix", "gnss", f"{int((~valid).sum())} GNSS fix(es) with an "
                                 "impossible position were dropped", int((~valid).sum())))
    t, cols = t[valid], [c[valid] for c in cols]
    keep = _order_and_duplicates(t, "gnss", issues)
    t, cols = t[keep], [c[keep] for c in cols]
    report_gaps(t, "gnss", issues, factor=5.0, minimum=5.0)
    return GnssFixes(t, *cols)


def report_missing(trace, expected=("acc", "gyro", "mag", "pressure")):
    """Add a ``missing_sensor`` issue for every expected sensor that the trace lacks."""
    have = set(trace.sensors())
    for name in expected:
        if name not in have:
            trace.issues.append(TraceIssue("missing_sensor", name, f"the trace has no {name} samples"))


def resample(series, t_grid):
    """Linear interpolation of a series onto ``t_grid`` (edges held)."""
    v = series.values
    if v.ndim == 1:
        return np.interp(t_grid, series.t, v)
    return np.column_stack([np.interp(t_grid, series.t, v[:, k]) for k in range(v.shape[1])])


def common_clock(trace, rate=None):
    """A uniform time grid over the accelerometer span (its median rate unless ``rate``)."""
    if trace.acc is None or len(trace.acc) < 2:
        raise InputError(f"trace '{trace.name}' has no accelerometer samples to detect steps from")
    fs = float(rate or trace.acc.rate)
    if not np.isfinite(fs) or fs <= 0:
        raise InputError(f"trace '{trace.name}': cannot tell the accelerometer rate")
    t0, t1 = trace.acc.t[0], trace.acc.t[-1]
    n = int(np.floor((t1 - t0) * fs)) + 1
    return t0 + np.arange(n) / fs, fs
