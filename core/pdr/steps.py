"""Step detection (§II.2.1, Figure 8), step frequency (spectral, sliding window)
and step length (E. 15)."""

import numpy as np
from scipy import signal
from scipy.ndimage import uniform_filter1d


def lowpass(x, fs, cutoff, order=2):
    """Zero-phase Butterworth low-pass (filtfilt) along the first axis."""
    cutoff = min(cutoff, 0.45 * fs)
    b, a = signal.butter(order, cutoff / (fs / 2.0))
    return signal.filtfilt(b, a, x, axis=0, padlen=min(3 * max(len(a), len(b)), len(x) - 1))


def moving_std(x, n):
    """Centred moving standard deviation over ``n`` samples."""
    m = uniform_filter1d(x, n, mode="nearest")
    m2 = uniform_filter1d(x * x, n, mode="nearest")
    return np.sqrt(np.maximum(m2 - m * m, 0.0))


def detect_steps(acc_norm, fs, params):
    """Sample indices of the steps: peaks of the low-passed acceleration norm.

    Adaptive threshold: a peak must rise ``threshold_k`` × the local standard
    deviation (window ``threshold_window`` s) above the local mean, and at
    least ``min_peak`` m/s²; peaks are ``min_step_period`` s apart at least;
    nothing is detected where the local deviation is below ``static_std``
    (standing still, elevator)."""
    x = lowpass(acc_norm, fs, params.step_cutoff, order=4)
    n = max(3, int(round(params.threshold_window * fs)))
    mean = uniform_filter1d(x, n, mode="nearest")
    sd = moving_std(x, n)
    d = x - mean
    peaks, _ = signal.find_peaks(d, distance=max(1, int(params.min_step_period * fs)),
                                 prominence=params.min_prominence)
    keep = (d[peaks] > np.maximum(params.threshold_k * sd[peaks], params.min_peak)) & (sd[peaks] > params.static_std)
    return peaks[keep]


def step_frequency(acc_norm, fs, t_query, params):
    """Dominant step frequency (Hz) at times ``t_query`` (seconds from the first sample).

    Spectrogram of the acceleration norm over ``freq_window`` s windows
    (Hann, hop ``freq_hop`` s, zero-padded to ``0.05`` Hz bins), peak in
    [``f_min``, ``f_max``] refined by parabolic interpolation, then linearly
    interpolated to the query times.  When the strongest peak is below
    ``stride_max`` Hz (a stride, i.e. two steps, as with a phone in a pocket)
    and its harmonic carries ``harmonic_ratio`` of its power, the harmonic is taken."""
    nper = int(min(len(acc_norm), max(8, round(params.freq_window * fs))))
    hop = max(1, int(round(params.freq_hop * fs)))
    nfft = max(nper, int(2 ** np.ceil(np.log2(fs / 0.05))))
    x = acc_norm - np.mean(acc_norm)
    f, tt, S = signal.spectrogram(x, fs=fs, window="hann", nperseg=nper, noverlap=nper - hop, nfft=nfft,
                                  detrend="constant", scaling="spectrum", mode="psd")
    band = (f >= params.f_min) & (f <= params.f_max)
    fb, Sb = f[band], S[band]
    k = np.argmax(Sb, axis=0)
    # stride (half-frequency) peak: prefer its harmonic when that carries a fair share of the power
    df = fb[1] - fb[0]
    k2 = np.clip(np.round((2 * fb[k] - fb[0]) / df).astype(int), 0, len(fb) - 1)
    cols = np.arange(Sb.shape[1])
    harmonic = (fb[k] < params.stride_max) & (Sb[k2, cols] > params.harmonic_ratio * Sb[k, cols])
    k = np.where(harmonic, k2, k)
    # parabolic refinement of the peak bin
    km = np.clip(k, 1, len(fb) - 2)
    y0, y1, y2 = Sb[km - 1, cols], Sb[km, cols], Sb[km + 1, cols]
    den = y0 - 2 * y1 + y2
    delta = np.where(np.abs(den) > 1e-12, 0.5 * (y0 - y2) / np.where(den == 0, 1, den), 0.0)
    freq = fb[km] + np.clip(delta, -0.5, 0.5) * df
    if len(tt) == 1:
        return np.full(len(t_query), freq[0])
    return np.interp(t_query, tt, freq)


def step_length(frequency, height, a, b, c, limits=(0.1, 1.6)):
    """E. 15: s = h·(a·f + b) + c, clipped to plausible ``limits`` (m)."""
    return np.clip(height * (a * np.asarray(frequency, dtype=float) + b) + c, *limits)
