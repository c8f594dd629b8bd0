"""The in-memory trace model every reader produces.

Times are seconds on one clock (the trace's), float64.  Units: acceleration
m/s², angular rate rad/s, magnetic field µT, pressure hPa.  Unknown values
inside arrays are NaN *internally*; writers turn them into NULL.
"""

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..crs import LocalFrame


@dataclass
class SensorSeries:
    """Samples of one sensor: ``t`` (n,), ``values`` (n, 3) or (n,)."""

    t: np.ndarray
    values: np.ndarray
    unit: str

    def __len__(self):
        return len(self.t)

    @property
    def rate(self):
        """Median sampling rate in Hz (0 for fewer than two samples)."""
        if len(self.t) < 2:
            return 0.0
        dt = np.median(np.diff(self.t))
        return float(1.0 / dt) if dt > 0 else 0.0


@dataclass
class GnssFixes:
    """GNSS fixes; quality indicators are NaN where the log does not carry them."""

    t: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    altitude: np.ndarray
    accuracy: np.ndarray  # metres (receiver's estimate), NaN if unknown
    hdop: np.ndarray
    snr: np.ndarray  # mean SNR / C/N0 of the satellites used, dB-Hz
    satellites: np.ndarray  # satellites in use

    def __len__(self):
        return len(self.t)


@dataclass
class Reference:
    """Ground-truth positions with times, in ``crs`` (x east, y north)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    level: np.ndarray  # NaN where unknown
    crs: object  # authority id / WKT; a local frame is described in ``Trace.local_frame``
    kind: str = "track"  # "track" (dense) or "landmarks" (e.g. IPIN POSI waypoints)
    height: Optional[np.ndarray] = None  # metres (e.g. HCU waypoint heights), None when unknown
    levels_relative: bool = False  # True when ``level`` counts storeys from the walk's lowest height, not the map's

    def __len__(self):
        return len(self.t)

    def to_metric(self):
        """(x, y, LocalFrame): the positions in the local metric CRS (UTM zone for geographic ones)."""
        frame = LocalFrame.for_data(self.crs, self.x, self.y, what="reference")
        x, y = frame.to_metric(self.x, self.y)
        return np.asarray(x, dtype=float), np.asarray(y, dtype=float), frame


@dataclass
class TraceIssue:
    """A problem found while reading: kind (gap, duplicate, out_of_order,
    unit, missing_sensor, bad_line...), the sensor, a message, a count."""

    kind: str
    sensor: str
    message: str
    count: int = 1


@dataclass
class Trace:
    """A handheld walk: sensors, GNSS, optional reference, and what reading found."""

    name: str
    source: str
    acc: Optional[SensorSeries] = None
    gyro: Optional[SensorSeries] = None
    mag: Optional[SensorSeries] = None
    pressure: Optional[SensorSeries] = None
    gnss: Optional[GnssFixes] = None
    reference: Optional[Reference] = None
    step_count: Optional[int] = None  # ground-truth step count when the source gives one
    simulated: bool = False
    issues: list = field(default_factory=list)
    meta: dict = field(default_factory=dict)

    SENSORS = ("acc", "gyro", "mag", "pressure")

    def sensors(self):
        """Names of the sensors present."""
        return [s for s in self.SENSORS if getattr(self, s) is not None and len(getattr(self, s))]

    def time_span(self):
        """(start, end) over every sensor and GNSS, in seconds."""
        starts, ends = [], []
        for name in self.SENSORS:
            series = getattr(self, name)
            if series is not None and len(series):
                starts.append(series.t[0])
                ends.append(series.t[-1])
        if self.gnss is not None and len(self.gnss):
            starts.append(self.gnss.t[0])
            ends.append(self.gnss.t[-1])
        if not starts:
            return (0.0, 0.0)
        return (float(min(starts)), float(max(ends)))


@dataclass
class Steps:
    """PDR output, one entry per detected step.

    ``heading`` is the device heading θ_PDR at the step in radians clockwise
    from grid north (declination applied); ``height`` the barometric height
    relative to the start (NaN without a barometer); ``level_change`` the
    signed number of levels changed at that step (0 mostly)."""

    t: np.ndarray
    length: np.ndarray
    frequency: np.ndarray
    heading: np.ndarray
    height: np.ndarray
    level_change: np.ndarray
    sigma_heading: float = np.radians(5.0)  # σθ_PDR(t1), radians (E. 125)
    meta: dict = field(default_factory=dict)  # e.g. PDR parameters used, vertical segments (stairs/elevator)

    def __len__(self):
        return len(self.t)

    def select(self, keep, **meta):
        """The steps where the boolean array ``keep`` is True (a new Steps; ``meta`` added to a copy of its meta)."""
        return Steps(t=self.t[keep], length=self.length[keep], frequency=self.frequency[keep],
                     heading=self.heading[keep], height=self.height[keep], level_change=self.level_change[keep],
                     sigma_heading=self.sigma_heading, meta=dict(self.meta, **meta))


def dead_reckon(steps, start_xy, heading_offset=0.0, scale=1.0):
    """Point-launched PDR positions (Figure 1): (n+1, 2) array starting at ``start_xy``."""
    theta = np.asarray(steps.heading, dtype=float) + heading_offset
    d = scale * np.asarray(steps.length, dtype=float)
    xy = np.empty((len(d) + 1, 2))
    xy[0] = start_xy
    xy[1:, 0] = start_xy[0] + np.cumsum(d * np.sin(theta))
    xy[1:, 1] = start_xy[1] + np.cumsum(d * np.cos(theta))
    return xy
