"""Signal channels (Table 6) and window descriptors (Table 8), vectorised over windows.

The 8 channels are computed once over a whole trace on a uniform time grid,
then every window is a strided view of them; the 10 descriptors are computed
along the window axis for all windows of one length at once."""

from dataclasses import asdict, dataclass, field, replace

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from scipy import fft as sp_fft
from scipy import signal

from ..errors import InputError
from ..vocabulary import TABLE7_WINDOWS

#: Table 6, in the thesis's order, with the prefix it gives each channel.
CHANNELS = ("Acc", "Mag", "Grad_Mag", "Gyro", "Pres", "Grad_Pres", "AccUpEnv", "Grad_AccUpEnv")
#: Channels projected on the vertical (gravity low-passed from the accelerometer's axes), independent of how
#: the phone is held: vertical dynamic acceleration, horizontal acceleration norm, turn rate about the vertical.
#: Not in the default set (the thesis's Table 6); ask for them by name.
ATTITUDE_CHANNELS = ("AccVert", "AccHor", "GyroVert")
#: Physical quantities the classes are defined by, independent of the phone's axes, gains and placement: each
#: has its own descriptors (``PHYSICAL_DESCRIPTORS``) instead of Table 8's.  ``Vert``: barometric vertical speed
#: (m/s, up > 0) over a few seconds; ``Step``: step cadence and periodicity of the acc norm; ``Turn``: turn
#: rate about the vertical.  Not in FeatureDefinition's default (Table 6); pednav:trainmotionmodel's default when
#: every trace has a barometer (core.motion.training.default_recipe).
PHYSICAL_CHANNELS = ("Vert", "Step", "Turn")
PHYSICAL_DESCRIPTORS = {"Vert": ("Speed", "Dist"), "Step": ("Freq", "Period", "Conc"), "Turn": ("Rate", "Angle")}
ALL_CHANNELS = CHANNELS + ATTITUDE_CHANNELS + PHYSICAL_CHANNELS
#: The trace sensors each channel is computed from.
CHANNEL_SENSORS = {"Acc": ("acc",), "Mag": ("mag",), "Grad_Mag": ("mag",), "Gyro": ("gyro",),
                   "Pres": ("pressure",), "Grad_Pres": ("pressure",), "AccUpEnv": ("acc",), "Grad_AccUpEnv": ("acc",),
                   "AccVert": ("acc",), "AccHor": ("acc",), "GyroVert": ("gyro", "acc"),
                   "Vert": ("pressure",), "Step": ("acc",), "Turn": ("gyro", "acc")}
#: The trace sensor each channel is computed from (the first of its sensors).
CHANNEL_SENSOR = {c: v[0] for c, v in CHANNEL_SENSORS.items()}
#: Table 8 suffixes.
DESCRIPTORS = ("RMS", "Var", "Max", "MaxABS", "Moy", "NRJ", "Height", "Fr", "A", "Time")

#: Default: §IV.4.6 segments elevators with the 1.5 s window too; with the Time descriptor a class
#: trained only on 1 s windows would be recognised by its length and never found by that window.
DEFAULT_WINDOWS = dict(TABLE7_WINDOWS, EU=1.5, ED=1.5)


@dataclass(frozen=True)
class FeatureDefinition:
    """Everything that fixes the meaning of a feature column; stored in model files."""

    channels: tuple = CHANNELS
    descriptors: tuple = DESCRIPTORS
    cutoff_hz: float = 5.0  # zero-phase Butterworth low-pass (§IV.4.4.1)
    filter_order: int = 2
    pressure_centre_hz: float = 0.5  # mean envelope of the filtered pressure
    gravity_hz: float = 0.3  # zero-phase low-pass of the accelerometer's axes giving gravity (attitude channels)
    nfft_min: int = 256  # zero-padding of the Fourier descriptors
    vert_context_s: float = 4.0  # Vert_Speed: least-squares slope of the pressure over this span, centred
    vert_long_s: float = 8.0  # Vert_Dist: height change over this span, centred (least-squares slope × span)
    step_context_s: float = 3.0  # Step_*: the acc norm over at least this span, centred on the window
    step_highpass_hz: float = 0.5  # Step_*: zero-phase high-pass of the acc norm (slow sway is not a step)
    step_min_hz: float = 0.6  # Step_*: the cadence band searched (steps and strides)
    step_max_hz: float = 3.5
    version: int = 1

    def columns(self):
        """Feature names ``<channel>_<descriptor>``, channel-major (80 for Table 6's channels; a physical
        channel has its own descriptors, e.g. ``Vert_Speed``)."""
        return [f"{c}_{d}" for c in self.channels for d in PHYSICAL_DESCRIPTORS.get(c, self.descriptors)]

    def sensors(self):
        """Trace sensors the channels need."""
        return sorted({s for c in self.channels for s in CHANNEL_SENSORS[c]})

    def to_dict(self):
        d = asdict(self)
        d["channels"] = list(self.channels)
        d["descriptors"] = list(self.descriptors)
        return d

    @classmethod
    def from_dict(cls, d):
        d = dict(d)
        for key in ("gravity_hz", "vert_context_s", "vert_long_s", "step_context_s", "step_highpass_hz",
                    "step_min_hz", "step_max_hz"):  # files written before the attitude / physical channels
            d.setdefault(key, getattr(cls, key))
        d["channels"] = tuple(d["channels"])
        d["descriptors"] = tuple(d["descriptors"])
        return cls(**d)

    def for_channels(self, channels):
        """The same definition restricted to ``channels`` (kept in Table 6 order, then the attitude and the
        physical channels)."""
        unknown = set(channels) - set(ALL_CHANNELS)
        if unknown:
            raise InputError(f"unknown channel(s) {sorted(unknown)}; expected some of {list(ALL_CHANNELS)}")
        return replace(self, channels=tuple(c for c in ALL_CHANNELS if c in channels))


def available_channels(trace, channels=CHANNELS):
    """Those of ``channels`` (default: Table 6) whose sensors the trace carries."""
    return channels_for_sensors(trace.sensors(), channels)


def channels_for_sensors(sensors, channels=CHANNELS):
    """Those of ``channels`` (default: Table 6) computable from a set of sensor names."""
    return tuple(c for c in channels if set(CHANNEL_SENSORS[c]) <= set(sensors))


@dataclass
class ChannelSignals:
    """The channels of one trace on a uniform grid ``t0 + i/rate``; ``valid`` is False
    at grid samples that fall in a sensor gap (windows touching them are not used)."""

    trace_name: str
    t0: float
    rate: float
    data: np.ndarray  # (len(rows), n)
    valid: np.ndarray  # (n,) bool
    definition: FeatureDefinition = field(default_factory=FeatureDefinition)
    rows: tuple = ()  # channel held by each row of ``data`` (the envelope channels are made per window)

    @property
    def n(self):
        return self.data.shape[1]

    @property
    def t_end(self):
        return self.t0 + (self.n - 1) / self.rate


def _norm(series):
    v = np.asarray(series.values, dtype=float)
    return np.sqrt(np.sum(v * v, axis=1)) if v.ndim == 2 else v


def _on_grid(series, t_grid, values):
    """Values interpolated on the grid, and a mask of grid samples inside gaps of the series."""
    t = np.asarray(series.t, dtype=float)
    finite = np.isfinite(values) & np.isfinite(t)
    t, values = t[finite], values[finite]
    if len(t) < 2:
        return np.zeros_like(t_grid), np.zeros(len(t_grid), bool)
    dt = np.diff(t)
    max_gap = max(0.5, 5.0 * float(np.median(dt)))
    nxt = np.clip(np.searchsorted(t, t_grid), 1, len(t) - 1)
    ok = (t[nxt] - t[nxt - 1] <= max_gap) & (t_grid >= t[0]) & (t_grid <= t[-1])
    return np.interp(t_grid, t, values), ok


def compute_channels(trace, definition=None, rate=None):
    """The channels of ``definition`` for ``trace`` (InputError when a needed sensor is missing)."""
    definition = definition or FeatureDefinition()
    missing = [s for s in definition.sensors() if s not in trace.sensors()]
    if missing:
        raise InputError(f"trace '{trace.name}' ({trace.source}) has no {', '.join(missing)} data, which channels "
                         f"{[c for c in definition.channels if set(CHANNEL_SENSORS[c]) & set(missing)]} need")
    series = {s: getattr(trace, s) for s in definition.sensors()}
    base = series.get("acc") or series.get("gyro") or next(iter(series.values()))
    rate = float(rate or base.rate)
    if rate < 2.5 * definition.cutoff_hz:
        raise InputError(f"trace '{trace.name}': sampling rate {rate:.1f} Hz is too low for the "
                         f"{definition.cutoff_hz} Hz low-pass (need > {2.5 * definition.cutoff_hz} Hz)")
    t0 = max(float(s.t[0]) for s in series.values())
    t1 = min(float(s.t[-1]) for s in series.values())
    n = int(np.floor((t1 - t0) * rate)) + 1
    if n < 2:
        raise InputError(f"trace '{trace.name}': its sensors do not overlap in time")
    t_grid = t0 + np.arange(n) / rate
    norms, valid = {}, np.ones(n, bool)
    for name, s in series.items():
        values = _norm(s)
        norms[name], ok = _on_grid(s, t_grid, values)
        valid &= ok
    sos = signal.butter(definition.filter_order, definition.cutoff_hz, fs=rate, output="sos")
    out = {}
    if "acc" in norms:
        out["Acc"] = norms["acc"]
    if "gyro" in norms:
        out["Gyro"] = norms["gyro"]
    if "mag" in norms:
        mag = _filtfilt(sos, norms["mag"])
        out.update(Mag=mag, Grad_Mag=np.gradient(mag) * rate)
    if "pressure" in norms:
        # The mean of the upper and lower envelopes is the local centre of the filtered signal;
        # a second, slower zero-phase low-pass gives it without fitting spline envelopes.
        centre_sos = signal.butter(definition.filter_order, definition.pressure_centre_hz, fs=rate, output="sos")
        pres = _filtfilt(centre_sos, _filtfilt(sos, norms["pressure"]))
        out.update(Pres=pres, Grad_Pres=np.gradient(pres) * rate)
    wanted = set(definition.channels)
    if any(c in wanted for c in ATTITUDE_CHANNELS + ("Turn",)):
        out.update(_attitude_channels(series, t_grid, definition, rate))
    if "Step" in wanted:
        high = signal.butter(definition.filter_order, definition.step_highpass_hz, btype="highpass", fs=rate,
                             output="sos")
        out["Step"] = _filtfilt(high, norms["acc"])  # the acc norm without its level and slow sway
    if "Vert" in wanted:
        out["Vert"] = out["Pres"]
    if "Turn" in wanted:
        out["Turn"] = out["GyroVert"]
    rows = tuple(c for c in ALL_CHANNELS if c in out and (c in wanted or c == "Acc" and any(
        e in wanted for e in _ENVELOPE)))
    return ChannelSignals(trace.name, t0, rate, np.vstack([out[c] for c in rows]), valid, definition, rows)


def _axes_on_grid(series, t_grid):
    values = np.asarray(series.values, dtype=float)
    return np.column_stack([_on_grid(series, t_grid, values[:, k])[0] for k in range(3)])


def _attitude_channels(series, t_grid, definition, rate):
    """AccVert, AccHor, GyroVert: the accelerometer's axes low-passed at ``gravity_hz`` give the vertical
    (unit gravity ĝ, up); AccVert = a·ĝ − |g|, AccHor = |a − (a·ĝ)ĝ|, GyroVert = ω·ĝ (turn rate about the
    vertical).  A phone held in any fixed orientation gives the same values."""
    acc = _axes_on_grid(series["acc"], t_grid)
    gravity_sos = signal.butter(definition.filter_order, definition.gravity_hz, fs=rate, output="sos")
    gravity = _filtfilt(gravity_sos, acc.T).T
    g_norm = np.maximum(np.linalg.norm(gravity, axis=1), 1e-9)
    up = gravity / g_norm[:, None]
    vertical = np.sum(acc * up, axis=1)
    out = {"AccVert": vertical - g_norm,
           "AccHor": np.linalg.norm(acc - vertical[:, None] * up, axis=1)}
    if "gyro" in series:
        out["GyroVert"] = np.sum(_axes_on_grid(series["gyro"], t_grid) * up, axis=1)
    return out


def _filtfilt(sos, x):
    padlen = min(3 * (2 * len(sos) + 1), x.shape[-1] - 1)
    return signal.sosfiltfilt(sos, x, padlen=padlen)


_ENVELOPE = ("AccUpEnv", "Grad_AccUpEnv")


def _window_channels(w, rows, channels, rate):
    """The channels of ``channels`` for windows ``w`` (len(rows), n_windows, L).

    The upper envelope of the acc norm (E. 75) is taken per window, as the thesis does
    per segment: over a whole trace the removed mean would depend on what else the
    trace holds (a walk-heavy trace lifts the envelope of its static windows)."""
    out = []
    if any(c in channels for c in _ENVELOPE):
        acc = w[rows.index("Acc")]
        mean = acc.mean(axis=-1, keepdims=True)
        env = mean + np.abs(signal.hilbert(acc - mean, axis=-1))
    for c in channels:
        if c == "AccUpEnv":
            out.append(env)
        elif c == "Grad_AccUpEnv":
            out.append(np.gradient(env, axis=-1) * rate)
        else:
            out.append(w[rows.index(c)])
    return np.stack(out)


def _descriptors(w, rate, nfft_min):
    """Table 8 on windows ``w`` (n_channels, n_windows, L) → (n_windows, n_channels * 10)."""
    length = w.shape[-1]
    mean = w.mean(axis=-1)
    sq = np.mean(w * w, axis=-1)
    wmax, wmin = w.max(axis=-1), w.min(axis=-1)
    nfft = max(nfft_min, 1 << int(np.ceil(np.log2(length))))
    spec = np.abs(sp_fft.rfft(w - mean[..., None], n=nfft, axis=-1))
    spec[..., 0] = 0.0
    k = np.argmax(spec, axis=-1)
    amp = 2.0 * np.take_along_axis(spec, k[..., None], axis=-1)[..., 0] / length
    duration = np.full_like(mean, length / rate)
    cols = [np.sqrt(sq), w.var(axis=-1), wmax, np.maximum(np.abs(wmax), np.abs(wmin)), mean,
            sq * duration, wmax - wmin, k * rate / nfft, amp, duration]
    return np.stack(cols, axis=-1).transpose(1, 0, 2).reshape(w.shape[1], -1)


def window_features(ch, t_start, t_end, chunk_values=4_000_000):
    """Descriptors of the windows [t_start, t_end) of ``ch``.

    Returns ``(X, ok)``: X (n_windows, n_features) with NaN rows where ``ok`` is
    False (window outside the trace, shorter than 4 samples or in a sensor gap)."""
    t_start = np.asarray(t_start, dtype=float)
    t_end = np.asarray(t_end, dtype=float)
    definition = ch.definition
    table8 = [c for c in definition.channels if c not in PHYSICAL_CHANNELS]
    n_table8 = len(table8) * len(definition.descriptors)
    X = np.full((len(t_start), len(definition.columns())), np.nan)
    i0 = np.round((t_start - ch.t0) * ch.rate).astype(np.int64)
    length = np.round((t_end - t_start) * ch.rate).astype(np.int64)
    ok = (i0 >= 0) & (length >= 4) & (i0 + length <= ch.n)
    if not ok.any():
        return X, ok
    invalid_cum = np.concatenate([[0], np.cumsum(~ch.valid)])
    idx = np.flatnonzero(ok)
    ok[idx] = invalid_cum[i0[idx] + length[idx]] == invalid_cum[i0[idx]]
    if table8:
        for L in np.unique(length[ok]):
            sel = np.flatnonzero(ok & (length == L))
            view = sliding_window_view(ch.data, int(L), axis=-1)
            step = max(1, chunk_values // (len(table8) * int(L)))
            for k in range(0, len(sel), step):
                part = sel[k:k + step]
                w = _window_channels(view[:, i0[part], :], ch.rows, table8, ch.rate)
                X[np.ix_(part, np.arange(n_table8))] = _descriptors(w, ch.rate, definition.nfft_min)
    col = n_table8
    sel = np.flatnonzero(ok)
    for c in (c for c in definition.channels if c in PHYSICAL_CHANNELS):
        k = len(PHYSICAL_DESCRIPTORS[c])
        X[np.ix_(sel, np.arange(col, col + k))] = _PHYSICAL[c](ch, i0[sel], length[sel], chunk_values)
        col += k
    return X, ok


def _context(i0, length, span, n):
    """Start and length (samples) of a span of at least ``span`` samples centred on each window, shifted
    to lie inside the ``n`` samples of the trace (shortened only when the trace is shorter)."""
    size = np.minimum(np.maximum(length, int(round(span))), n)
    start = np.clip(i0 + length // 2 - size // 2, 0, n - size)
    return start, size


def _ls_slopes(x, start, size, rate):
    """Least-squares slope (per s) of ``x`` over the spans [start, start + size), from cumulative sums."""
    x = x - np.mean(x)
    i = np.arange(len(x), dtype=float)
    cums = [np.concatenate([[0.0], np.cumsum(v)]) for v in (x, i * x, i, i * i)]
    sx, six, si, sii = (c[start + size] - c[start] for c in cums)
    denom = size * sii - si * si
    return np.where(denom > 0, (size * six - si * sx) / np.where(denom > 0, denom, 1.0), 0.0) * rate


#: dh = −R_d T / (g p) dp: metres per hPa at pressure p (hPa), standard atmosphere at 15 °C
_HYPSOMETRIC_M = 287.05 * 288.15 / 9.80665


def _vertical(ch, i0, length, chunk_values):
    """Vert_Speed: barometric vertical speed (m/s, up > 0), the least-squares slope of the pressure over
    ``vert_context_s`` centred on the window; Vert_Dist: the height change (m) over ``vert_long_s``
    (least-squares slope × span).  A least-squares fit over seconds, not a 2-sample gradient: it does not
    follow the barometer's quantisation steps or a 1 Hz update clock."""
    pres = ch.data[ch.rows.index("Vert")]
    cum = np.concatenate([[0.0], np.cumsum(pres)])

    def speed_over(span_s):
        start, size = _context(i0, length, span_s * ch.rate, ch.n)
        mean_hpa = (cum[start + size] - cum[start]) / size
        return -_ls_slopes(pres, start, size, ch.rate) * _HYPSOMETRIC_M / mean_hpa, size / ch.rate

    speed, _ = speed_over(ch.definition.vert_context_s)
    long_speed, long_span = speed_over(ch.definition.vert_long_s)
    return np.column_stack([speed, long_speed * long_span])


#: Step_Conc: the half-width of the band around the dominant frequency whose power is counted
_CONCENTRATION_HZ = 0.25


def _steps(ch, i0, length, chunk_values):
    """Step_Freq: the dominant frequency (Hz) of the high-passed acc norm in the cadence band; Step_Period:
    the highest local maximum of its autocorrelation at lags of one step or stride (the band's periods),
    1 for a periodic walker whatever its amplitude, ≈ 0 for noise or fidgeting; Step_Conc: the share of the
    band's power within ±0.25 Hz of the dominant frequency.  All three are unchanged by the sensor's gain
    and by how the phone is held (the norm)."""
    d = ch.definition
    acc = ch.data[ch.rows.index("Step")]
    start, size = _context(i0, length, d.step_context_s * ch.rate, ch.n)
    out = np.zeros((len(i0), 3))
    for L in np.unique(size):
        sel = np.flatnonzero(size == L)
        nfft = max(d.nfft_min, 1 << int(np.ceil(np.log2(2 * L))))
        freqs = np.arange(nfft // 2 + 1) * ch.rate / nfft
        band = (freqs >= d.step_min_hz) & (freqs <= d.step_max_hz)
        lags = np.arange(L) / ch.rate
        lag_band = (lags >= 1.0 / d.step_max_hz) & (lags <= 1.0 / d.step_min_hz)
        view = sliding_window_view(acc, int(L))
        for k in range(0, len(sel), max(1, chunk_values // nfft)):
            part = sel[k:k + max(1, chunk_values // nfft)]
            w = view[start[part]]
            w = w - w.mean(axis=1, keepdims=True)
            power = np.abs(sp_fft.rfft(w, n=nfft, axis=1)) ** 2
            acf = sp_fft.irfft(power, n=nfft, axis=1)[:, :L]
            acf = acf / np.maximum(acf[:, :1], 1e-300) * L / (L - np.arange(L))  # unbiased, r(0) = 1
            peak = np.zeros(acf.shape, bool)
            peak[:, 1:-1] = (acf[:, 1:-1] >= acf[:, :-2]) & (acf[:, 1:-1] >= acf[:, 2:])
            out[part, 1] = np.max(np.where(peak & lag_band, acf, 0.0), axis=1)
            in_band = np.where(band, power, 0.0)
            f0 = freqs[np.argmax(in_band, axis=1)]
            near = np.abs(freqs[None, :] - f0[:, None]) <= _CONCENTRATION_HZ
            total = in_band.sum(axis=1)
            out[part, 0] = f0
            out[part, 2] = np.where(total > 0, np.sum(in_band * near, axis=1) / np.where(total > 0, total, 1), 0)
    return out


def _turns(ch, i0, length, chunk_values):
    """Turn_Rate: the mean turn rate about the vertical over the window (deg/s, unsigned); Turn_Angle: the
    heading change over the window (deg, unsigned)."""
    rate_v = ch.data[ch.rows.index("Turn")]
    cum = np.concatenate([[0.0], np.cumsum(rate_v)])
    angle = np.degrees(np.abs(cum[i0 + length] - cum[i0]) / ch.rate)
    return np.column_stack([angle * ch.rate / length, angle])


_PHYSICAL = {"Vert": _vertical, "Step": _steps, "Turn": _turns}


def sliding_windows(t0, t1, length, hop):
    """Starts and ends of windows of ``length`` s every ``hop`` s inside [t0, t1]."""
    if t1 - t0 < length:
        return np.empty(0), np.empty(0)
    starts = t0 + np.arange(int(np.floor((t1 - t0 - length) / hop + 1e-9)) + 1) * hop
    return starts, starts + length


def segment_windows(segments, windows=None, hop=None):
    """Training windows cut from labelled segments (Table 7 policy).

    A class with a fixed length gives consecutive windows of that length every
    ``hop`` s (default: the length, no overlap); a variable class one window per
    segment.  Returns a dict of arrays t_start, t_end, label, segment (row index)."""
    windows = windows or DEFAULT_WINDOWS
    starts, ends, labels, rows = [], [], [], []
    for row, seg in enumerate(segments):
        length = windows.get(seg.label)
        if length is None:
            s, e = np.array([seg.t_start]), np.array([seg.t_end])
        else:
            s, e = sliding_windows(seg.t_start, seg.t_end, length, hop or length)
        starts.append(s)
        ends.append(e)
        labels.extend([seg.label] * len(s))
        rows.extend([row] * len(s))
    return {"t_start": np.concatenate(starts) if starts else np.empty(0),
            "t_end": np.concatenate(ends) if ends else np.empty(0), "label": np.array(labels, dtype=object),
            "segment": np.array(rows, dtype=np.int64)}
