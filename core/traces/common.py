"""Shared reading machinery: bad-line bookkeeping, numeric tables, time-series
checks (order, duplicates, gaps, units) and resampling onto one clock."""

from pathlib import Path

import numpy as np

from ..errors import InputError
from .model import GnssFixes, Reference, SensorSeries, TraceIssue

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
    text = text.strip().strip('"')
    if text == "" or text.lower() in ("nan", "null", "none", "na"):
        return np.nan
    return float(text.replace(",", ".")) if "," in text and "." not in text else float(text)


# Signatures of binary files people pick by mistake (the message names them).
_BINARY_MAGIC = {b"\x89PNG": "a PNG image", b"\xff\xd8\xff": "a JPEG image", b"PK\x03\x04": "a ZIP archive",
                 b"\x1f\x8b": "a gzip archive", b"%PDF": "a PDF document", b"SQLite format 3": "an SQLite database"}


_CONTROL = bytes([*range(0, 9), 11, *range(14, 27), *range(28, 32)])  # not tab, LF, FF, CR, ESC


def read_text(path, limit=None):
    """The text of a file (its first ``limit`` bytes when given): UTF-8, Latin-1 when it is not, BOM
    dropped; a binary file is refused from its first 64 KiB."""
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            data = fh.read(65536 if limit is None else min(limit, 65536))
            what = next((name for magic, name in _BINARY_MAGIC.items() if data.startswith(magic)), None)
            control = len(data) - len(data.translate(None, _CONTROL))
            if what or control > max(8, len(data) // 100):
                at = 0 if what else next(i for i, b in enumerate(data) if b in _CONTROL)
                raise InputError(f"not a text file: {what or 'binary content'} (byte {at}); expected a text "
                                 "trace or table", source=path)
            if limit is None or limit > len(data):
                data += fh.read() if limit is None else fh.read(limit - len(data))
    except IsADirectoryError as exc:
        raise InputError("expected a file, found a folder", source=path) from exc
    except OSError as exc:
        raise InputError(f"cannot read the file: {exc.strerror or exc}", source=path) from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        # a sample cut inside a character is still UTF-8; otherwise the file is Latin-1
        text = data[:exc.start].decode("utf-8") if limit and exc.start >= len(data) - 3 else data.decode("latin-1")
    return text.lstrip("\ufeff")


def text_lines(path):
    """The lines of a text file (see :func:`read_text`), line endings LF, CRLF or CR removed."""
    text = read_text(path)
    return text.replace("\r\n", "\n").replace("\r", "\n").split("\n")


# Tried in this order; " " means any run of blanks.
DELIMITERS = ("\t", ";", ",", " ")
_DELIMITER_NAMES = {"\t": "tab", ";": "semicolon", ",": "comma", " ": "space"}


def split_fields(line, delimiter):
    return line.split() if delimiter == " " else [f.strip() for f in line.split(delimiter)]


def _numeric(fields):
    try:
        for f in fields:
            to_float(f)
    except ValueError:
        return False
    return True


def sniff_delimiter(lines):
    """The field separator of numeric lines, or None: the first of tab, semicolon, comma, blanks that splits
    every sampled line into the same number (≥ 2) of numeric fields.  Not ``csv.Sniffer``: it votes on
    character frequencies and, on all-numeric files, picks '.', 'e' or a digit, or gives up."""
    for delimiter in DELIMITERS:
        counts = set()
        for line in lines:
            fields = split_fields(line, delimiter)
            if len(fields) < 2 or not _numeric(fields):
                break
            counts.add(len(fields))
        else:
            if len(counts) == 1:
                return delimiter
    return None


class Table:
    """A numeric table read from text: ``names`` (lower case, None without a header line), ``values``
    (n, ncols) float, ``lines`` (n,) the 1-based line number of every row, ``delimiter``, ``source``."""

    def __init__(self, source, names, values, lines, delimiter):
        self.source, self.names, self.values, self.lines, self.delimiter = source, names, values, lines, delimiter

    def __len__(self):
        return len(self.values)

    def column(self, *names):
        """The first column named one of ``names`` (None when the table has no header or no such column)."""
        for name in names:
            if self.names and name in self.names:
                return self.values[:, self.names.index(name)]
        return None


def read_table(path, ncols, errors, delimiter="auto", header="auto", comment="#", allow_empty=False,
               min_cols=None, lines=None):
    """A numeric :class:`Table` of ``ncols`` columns (None: as many as the header or first row has).

    ``delimiter``: "auto" (sniffed, see :func:`sniff_delimiter`), or one of :data:`DELIMITERS`.
    ``header``: "auto" (the first line is a header when its fields are not all numbers), True or False.
    Blank lines and ``comment`` lines are skipped; rows with fewer than ``min_cols`` (default ``ncols``)
    fields, non-numeric or (unless ``allow_empty``) empty or non-finite values are bad lines; extra fields
    are ignored.  ``lines``: the file's lines when already read."""
    path = Path(path)
    lines = text_lines(path) if lines is None else lines
    rows = [(i + 1, ln.strip()) for i, ln in enumerate(lines)
            if ln.strip() and not (comment and ln.lstrip().startswith(comment))]
    if delimiter == "auto":
        sample = [text for _, text in rows[1:21]] or [text for _, text in rows[:1]]
        delimiter = sniff_delimiter(sample)
        if delimiter is None:  # a malformed line among the sampled ones: the separator most lines agree on
            votes = [d for d in (sniff_delimiter([text]) for text in sample) if d is not None]
            header_line = rows[0][1] if rows else ""
            delimiter = max(DELIMITERS, key=votes.count) if votes else \
                next((d for d in DELIMITERS if d in header_line), " ")
    names = None
    if rows and (header is True or header == "auto" and not _numeric(split_fields(rows[0][1], delimiter))):
        names = [n.strip().strip('"').lower() for n in split_fields(rows[0][1], delimiter)]
        rows = rows[1:]
    if ncols is None:
        ncols = len(names) if names else len(split_fields(rows[0][1], delimiter)) if rows else min_cols or 1
    min_cols = ncols if min_cols is None else min_cols
    texts = [text for _, text in rows]
    line_numbers = np.asarray([lineno for lineno, _ in rows], dtype=int)
    if not allow_empty and min_cols == ncols and texts:
        try:  # fast path: every line well-formed
            values = np.loadtxt(texts, delimiter=None if delimiter == " " else delimiter, usecols=range(ncols),
                                ndmin=2, dtype=float, comments=None)
            if np.isfinite(values).all():
                return Table(path, names, values, line_numbers, delimiter)
        except (ValueError, IndexError):
            pass
    values = np.empty((len(rows), ncols))
    keep = np.ones(len(rows), dtype=bool)
    for k, (lineno, text) in enumerate(rows):
        parts = split_fields(text, delimiter)
        if len(parts) < min_cols:
            name = _DELIMITER_NAMES.get(delimiter, repr(delimiter))
            errors.bad(path, lineno, f"expected {min_cols} {name}-separated fields, found {len(parts)}")
            keep[k] = False
            continue
        try:
            vals = [to_float(p) for p in parts[:ncols]]
        except ValueError:
            errors.bad(path, lineno, f"non-numeric value in {text[:60]!r}")
            keep[k] = False
            continue
        vals += [np.nan] * (ncols - len(vals))
        if not allow_empty and not np.isfinite(vals[:min_cols]).all():
            errors.bad(path, lineno, f"missing or non-finite value in {text[:60]!r}")
            keep[k] = False
            continue
        values[k] = vals
    return Table(path, names, values[keep], line_numbers[keep], delimiter)


# Epoch timestamps by magnitude: (lowest, highest, seconds per unit, unit); 1e8 s is 1973, 1e10 s is 2286.
EPOCH_UNITS = ((1e8, 1e10, 1.0, "s"), (1e11, 1e13, 1e-3, "ms"), (1e14, 1e16, 1e-6, "µs"), (1e17, 1e19, 1e-9, "ns"))
# Relative clocks (sensor tables): the unit whose median sample interval lies in (1 ms, 1 s], i.e. 1 Hz – 1 kHz.
INTERVAL_UNITS = ((1e-3, 1.0, 1.0, "s"), (1.0, 1e3, 1e-3, "ms"), (1e3, 1e6, 1e-6, "µs"), (1e6, 1e9, 1e-9, "ns"))


def time_unit(t, sensor=True):
    """(seconds per unit, unit, epoch?) of a timestamp column, from its range (see :data:`EPOCH_UNITS`).

    A median in an epoch band is that epoch unit (for a ``sensor`` column only when the median interval it
    gives lies within 0.1 ms – 1000 s); otherwise a sensor column's unit comes from its median interval
    (:data:`INTERVAL_UNITS`) and any other column is in seconds."""
    t = np.asarray(t, dtype=float)
    t = t[np.isfinite(t)]
    if not len(t):
        return 1.0, "s", False
    dt = np.diff(np.unique(t))
    interval = float(np.median(dt)) if len(dt) else np.nan
    mid = float(np.median(np.abs(t)))
    for lo, hi, scale, unit in EPOCH_UNITS:
        if lo <= mid < hi and (not sensor or not np.isfinite(interval) or 1e-4 <= interval * scale <= 1e3):
            return scale, unit, True
    if sensor and np.isfinite(interval):
        for lo, hi, scale, unit in INTERVAL_UNITS:
            if lo < interval <= hi:
                return scale, unit, False
    return 1.0, "s", False


# Limits on what a sensor log can hold; past them the file is refused (see docs/formats.md).  Every real trace
# of ../shared/data has 0 backward and 0 duplicate sensor timestamps and gaps of 0.2 s at most.
MAX_BACKWARD = 0.01  # share of intervals going back in time: above it the rows look shuffled
MAX_DUPLICATES = 0.25  # share of samples repeating a timestamp: above it the clock is not a sample clock
MAX_GAP_S = 3600.0  # one interval longer than this is a wrong timestamp
MAX_SPAN_S = 86400.0  # a walk is recorded within a day
MAX_VALUE = 1e7  # |value| above this is no sensor reading in any unit (pressure in Pa is 1e5)


def _where(lines, i):
    """(line, text) naming sample ``i``: its line number when known, else its index."""
    if lines is None:
        return None, f"sample {i + 1}"
    return int(lines[i]), f"line {int(lines[i])}"


def _order_and_duplicates(t, name, issues, source=None, lines=None):
    """Stable time order and one sample per timestamp; a few of either are reported, many refused."""
    back = np.flatnonzero(np.diff(t) < 0)
    if len(back) > max(1, MAX_BACKWARD * (len(t) - 1)):
        line, _ = _where(lines, back[0] + 1)
        raise InputError(f"{len(back)} of {len(t)} {name} timestamps go back in time: the rows look shuffled, "
                         "or this column is not a time; sort the file by time", source=source, line=line,
                         field="time")
    order = np.argsort(t, kind="stable")
    if len(back):
        _, where = _where(lines, back[0] + 1)
        issues.append(TraceIssue("out_of_order", name, f"{len(back)} {name} timestamp(s) went back in time "
                                 f"(first at {where}); samples were re-sorted by time", len(back)))
    t_sorted = t[order]
    dup = np.concatenate([[False], np.diff(t_sorted) == 0])
    ndup = int(dup.sum())
    if len(t) > 1 and ndup == len(t) - 1:
        raise InputError(f"all {len(t)} {name} timestamps are equal ({t[0]:g}): this column is not a time",
                         source=source, line=_where(lines, 0)[0], field="time")
    if ndup > MAX_DUPLICATES * len(t):
        line, _ = _where(lines, int(order[np.argmax(dup)]))
        raise InputError(f"{ndup} of {len(t)} {name} timestamps repeat another one (first at this line): the "
                         "clock is too coarse or every row is written twice", source=source, line=line,
                         field="time")
    if ndup:
        issues.append(TraceIssue("duplicate", name, f"{ndup} duplicate {name} timestamp(s); the later "
                                 "sample(s) with the same time were dropped", ndup))
    return order[~dup]


def _check_span(t, order, name, source, lines):
    """Refuse one absurd interval or span (it would make a resampled clock of billions of samples)."""
    if len(order) < 2:
        return
    ts = t[order]
    dt = np.diff(ts)
    i = int(np.argmax(dt))
    if dt[i] > MAX_GAP_S:
        line, where = _where(lines, int(order[i + 1]))
        before = _where(lines, int(order[i]))[1]
        raise InputError(f"{name} time {ts[i + 1]:.6g} s is {dt[i]:.3g} s after the previous sample ({before}): a "
                         f"wrong timestamp? (gaps over {MAX_GAP_S:g} s are refused)", source=source, line=line,
                         field="time")
    span = ts[-1] - ts[0]
    if span > MAX_SPAN_S:
        hint = " (times in milliseconds where seconds are expected?)" if span / 1000.0 <= MAX_SPAN_S else ""
        raise InputError(f"{name} samples span {span:.3g} s, over the {MAX_SPAN_S:g} s a trace may last{hint}",
                         source=source, line=_where(lines, int(order[-1]))[0], field="time")


def _check_values(name, t, values, errors, source, lines):
    """Rows with a non-finite time or value, or a value beyond :data:`MAX_VALUE`: bad lines (kept mask)."""
    v = values.reshape(len(t), -1)
    bad = ~np.isfinite(t) | ~np.isfinite(v).all(axis=1) | (np.abs(np.nan_to_num(v)) > MAX_VALUE).any(axis=1)
    for i in np.flatnonzero(bad):
        line, _ = _where(lines, i)
        shown = ", ".join(f"{x:g}" for x in v[i])
        message = f"{name} sample ({shown}) at time {t[i]:g} is not finite or beyond ±{MAX_VALUE:g}"
        if errors is None:
            raise InputError(message, source=source, line=line)
        errors.bad(source, line if line is not None else i + 1, message)
    return ~bad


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


def make_series(name, t, values, issues, source=None, lines=None, errors=None):
    """A checked :class:`SensorSeries` (sorted, de-duplicated, units fixed), or None when empty.

    ``source`` / ``lines`` (the line number of every sample) name where a refused sample is; ``errors``
    (:class:`BadLines`) decides whether a bad sample stops the read or is skipped."""
    t = np.asarray(t, dtype=float)
    values = np.asarray(values, dtype=float)
    lines = None if lines is None else np.asarray(lines)
    keep = _check_values(name, t, values, errors, source, lines)
    if not keep.all():
        t, values, lines = t[keep], values[keep], None if lines is None else lines[keep]
    if len(t) == 0:
        return None
    keep = _order_and_duplicates(t, name, issues, source, lines)
    _check_span(t, keep, name, source, lines)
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


MAX_COORDINATE = 1e8  # |x|, |y| of a reference position above this is no coordinate in any CRS


def make_reference(t, x, y, level, crs, kind, height=None, source=None, lines=None, errors=None):
    """A checked :class:`Reference`: rows with a non-finite time or position, or a coordinate beyond
    :data:`MAX_COORDINATE`, are bad lines (raised, or skipped with ``errors.skip``); times going back are
    refused; None when no row is left."""
    t, x, y, level = (np.asarray(a, dtype=float) for a in (t, x, y, level))
    bad = ~(np.isfinite(t) & np.isfinite(x) & np.isfinite(y)) | (np.abs(np.nan_to_num(x)) > MAX_COORDINATE) \
        | (np.abs(np.nan_to_num(y)) > MAX_COORDINATE)
    for i in np.flatnonzero(bad):
        line, _ = _where(lines, i)
        message = f"reference position ({x[i]:g}, {y[i]:g}) at time {t[i]:g} is not finite or beyond " \
                  f"±{MAX_COORDINATE:g}"
        if errors is None:
            raise InputError(message, source=source, line=line)
        errors.bad(source, line if line is not None else i + 1, message)
    keep = ~bad
    if not keep.any():
        return None
    back = np.flatnonzero(np.diff(t[keep]) < 0)
    if len(back):
        line, where = _where(None if lines is None else np.asarray(lines)[keep], back[0] + 1)
        raise InputError(f"reference time {t[keep][back[0] + 1]:g} goes back in time ({where}); sort the file by "
                         "time", source=source, line=line, field="time")
    height = None if height is None or not np.isfinite(np.asarray(height, dtype=float)[keep]).any() \
        else np.asarray(height, dtype=float)[keep]
    return Reference(t=t[keep], x=x[keep], y=y[keep], level=level[keep], crs=crs, kind=kind, height=height)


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


def check_clocks(trace, sources):
    """Refuse a sensor whose samples do not overlap the others' (another time unit or clock).

    ``sources``: {sensor: (file, field)} naming where each sensor was read.  A sensor is refused when its
    span overlaps the union of the other sensors' spans by less than half of the shorter of the two, or is
    over 100 times longer or shorter than that union."""
    spans = {name: (s.t[0], s.t[-1]) for name in trace.SENSORS if (s := getattr(trace, name)) is not None
             and len(s) > 1}
    if len(spans) < 2:
        return
    lengths = {name: hi - lo for name, (lo, hi) in spans.items()}
    typical = np.median(np.log10(list(lengths.values())))
    for name in sorted(spans, key=lambda n: -abs(np.log10(lengths[n]) - typical)):  # the odd one out first
        others = [spans[o] for o in spans if o != name]
        lo, hi = min(o[0] for o in others), max(o[1] for o in others)
        overlap = min(hi, spans[name][1]) - max(lo, spans[name][0])
        ratio = lengths[name] / max(hi - lo, 1e-9)
        if overlap < 0.5 * min(lengths[name], hi - lo) or not 0.01 < ratio < 100:
            source, field = sources.get(name, (trace.source, None))
            hint = next((f"; its span is {ratio:.3g} × theirs: {unit} where the others are in seconds?"
                         for factor, unit in ((1e3, "milliseconds"), (1e6, "microseconds"), (1e9, "nanoseconds"))
                         if 0.5 * factor < ratio < 2 * factor), "")
            raise InputError(f"{name} times {spans[name][0]:.6g}–{spans[name][1]:.6g} s do not overlap the other "
                             f"sensors' {lo:.6g}–{hi:.6g} s{hint}", source=source, field=field)


#: A sensor that starts later or ends earlier than the others by more than this share of their span (and
#: CUT_SHORT_MIN_S) is reported: a file truncated by an interrupted copy, or a sensor that stopped.  Every real
#: trace of ../shared/data and the sample walks stays within 0.1 % (docs/formats.md).
CUT_SHORT_SHARE = 0.1
CUT_SHORT_MIN_S = 5.0


def cut_short_issues(trace):
    """``cut_short`` issues for each sensor covering clearly less of the trace than the others do."""
    spans = {name: (s.t[0], s.t[-1]) for name in trace.SENSORS if (s := getattr(trace, name)) is not None
             and len(s) > 1}
    issues = []
    for name, (lo, hi) in spans.items():
        others = [span for other, span in spans.items() if other != name]
        if not others:
            break
        first, last = min(o[0] for o in others), max(o[1] for o in others)
        margin = max(CUT_SHORT_MIN_S, CUT_SHORT_SHARE * (last - first))
        for gap, what in ((last - hi, f"end at {hi:.6g} s, {last - hi:.3g} s before"),
                          (lo - first, f"start at {lo:.6g} s, {lo - first:.3g} s after")):
            if gap > margin:
                issues.append(TraceIssue("cut_short", name, f"{name} samples {what} the other sensors' "
                                         f"({first:.6g}–{last:.6g} s): a truncated file, or a sensor that stopped?"))
    return issues


def common_clock(trace, rate=None):
    """A uniform time grid over the accelerometer span (its median rate unless ``rate``)."""
    if trace.acc is None or len(trace.acc) < 2:
        raise InputError("the trace has no accelerometer samples to detect steps from", source=trace.source,
                         field="acc")
    fs = float(rate or trace.acc.rate)
    if not np.isfinite(fs) or fs < 1.0:
        raise InputError(f"accelerometer rate {fs:.3g} Hz: too slow to detect steps (times in milliseconds "
                         "where seconds are expected?)", source=trace.source, field="acc")
    t0, t1 = trace.acc.t[0], trace.acc.t[-1]
    n = int(np.floor((t1 - t0) * fs)) + 1
    return t0 + np.arange(n) / fs, fs
