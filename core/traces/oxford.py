"""Accelerometer-only step-counter CSVs (Oxford step counter validation set):
``timestamp_ns, accx, accy, accz, steps_algo, steps_gt, steps_hw``, no header.

The cumulative ground-truth count becomes ``Trace.step_count`` (its final
value) and ``meta["step_times"]`` (the times it increments); the app's own
count is kept in ``meta["app_step_count"]``.  An all-zero first row (the app
writes one) is dropped and reported."""

from pathlib import Path

import numpy as np

from ..errors import InputError
from .common import BadLines, make_series, read_table, report_missing
from .model import Trace, TraceIssue
from .registry import TraceFormat


def sniff(head):
    """Seven comma-separated numbers a line, the first an integer nanosecond clock."""
    lines = [ln for ln in head.splitlines()[:5] if ln.strip()]
    if not lines:
        return False
    try:
        first = [float(v) for v in lines[0].split(",")]
    except ValueError:
        return False
    return len(first) == 7 and first[0] > 1e9 and lines[0].split(",")[0].strip().isdigit()


def read_oxford(path, skip_bad_lines=False):
    """Read an Oxford step-counter CSV into a :class:`Trace` with ``step_count``."""
    path = Path(path)
    errors = BadLines(skip_bad_lines)
    table = read_table(path, 7, errors, delimiter=",", header=False)
    tab, lines = table.values, table.lines
    if not len(tab):
        raise InputError("no sample found", source=path)
    issues = []
    zero = np.all(tab[:, 1:4] == 0, axis=1)
    if zero.any():
        issues.append(TraceIssue("invalid_sample", "acc", f"{int(zero.sum())} all-zero accelerometer row(s) dropped",
                                 int(zero.sum())))
        tab, lines = tab[~zero], lines[~zero]
    t = (tab[:, 0] - tab[0, 0]) * 1e-9
    trace = Trace(name=path.stem, source=str(path))
    trace.acc = make_series("acc", t, tab[:, 1:4], issues, path, lines, errors)
    gt = tab[:, 5]
    trace.step_count = int(gt[-1] - gt[0]) if gt[-1] >= gt[0] else None
    inc = np.nonzero(np.diff(gt) > 0)[0] + 1
    trace.meta.update({"format": "oxford", "step_times": np.repeat(t[inc], np.diff(gt)[inc - 1].astype(int)),
                       "app_step_count": int(tab[-1, 4] - tab[0, 4])})
    stamp = path.stem.rsplit("_", 1)[-1]
    if stamp.isdigit() and len(stamp) == 13:
        trace.meta["t0_unix"] = int(stamp) / 1000.0
    trace.issues = issues + errors.issues()
    report_missing(trace, expected=("acc",))
    return trace


FORMAT = TraceFormat("oxford", read_oxford, "an Oxford step-counter CSV", sniff=sniff)
