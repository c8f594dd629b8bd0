"""PDR against a reference: positions at reference times, errors, level checks."""

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..traces.model import dead_reckon


def steps_after(steps, t0):
    """The steps strictly after ``t0`` (a new :class:`Steps`)."""
    return steps.select(steps.t > t0)


def positions_at(steps, start_xy, times, heading_offset=0.0, scale=1.0):
    """Point-launched PDR positions at ``times`` (after the steps taken by then), (n, 2)."""
    xy = dead_reckon(steps, start_xy, heading_offset=heading_offset, scale=scale)
    return xy[np.searchsorted(steps.t, np.asarray(times, dtype=float), side="right")]


@dataclass
class ReferenceErrors:
    """Planimetric errors at the reference times, and the level bookkeeping."""

    t: np.ndarray
    error: np.ndarray  # metres
    pdr_xy: np.ndarray
    ref_xy: np.ndarray
    ref_level: np.ndarray
    pdr_level: np.ndarray  # start level + cumulated level changes

    @property
    def mean(self):
        return float(np.mean(self.error))

    def percentile(self, q):
        return float(np.percentile(self.error, q))


def reference_errors(trace, steps, heading_offset=0.0, scale=1.0, reference=None):
    """Launch the PDR at the first reference position/time and compare at every reference time."""
    ref = reference or trace.reference
    if ref is None or not len(ref):
        raise InputError(f"trace '{trace.name}' has no reference to compare with")
    x, y, _ = ref.to_metric()
    after = steps_after(steps, ref.t[0])
    pdr = positions_at(after, (x[0], y[0]), ref.t, heading_offset, scale)
    k = np.searchsorted(after.t, ref.t, side="right")
    cum = np.concatenate([[0], np.cumsum(after.level_change)])
    start_level = ref.level[0] if np.isfinite(ref.level[0]) else 0.0
    return ReferenceErrors(t=ref.t, error=np.hypot(pdr[:, 0] - x, pdr[:, 1] - y), pdr_xy=pdr,
                           ref_xy=np.column_stack([x, y]), ref_level=ref.level, pdr_level=start_level + cum[k])
