"""Device attitude and heading θ_PDR per sample (§II.2.3).

A complementary filter written as array operations (the ``ahrs`` package is
not installed, and a per-sample Python loop would be far slower):

* tilt: gravity direction in the body frame = zero-phase low-passed
  accelerometer (roll/pitch, E. 29–30);
* heading rate: the gyro rate about the vertical, ``θ̇ = −ω·up`` (E. 21–24
  integrated as a cumulative sum, after removing the bias seen while static);
* absolute heading: tilt-compensated magnetic heading (E. 31–36: east =
  m × up, north = up × east), trusted only where the field's norm and dip stay
  close to their trace medians (indoor disturbances are rejected);
* fusion: θ = θ_gyro + low-passed(wrap(θ_mag − θ_gyro)) with time constant
  ``heading_tau`` — the gyro carries the short term, the magnetometer the
  long term.  Zero-phase (filtfilt): traces are replayed, not live.

The device's forward axis is the horizontal part of (y − z) in Android axes,
i.e. the top of the phone when held flat and the camera side when held
upright.  Attitude quaternions (x, y, z, w, body → east-north-up) come out too.
"""

import numpy as np
from scipy import ndimage
from scipy.spatial.transform import Rotation

from ..angles import wrap_angle
from .steps import lowpass, moving_std

FORWARD = np.array([0.0, 1.0, -1.0]) / np.sqrt(2.0)


def _unit(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def static_mask(acc, gyro, fs, acc_std=0.25, gyro_max=0.08, window=1.0):
    """Samples where the device is still (low acceleration deviation and rate)."""
    n = max(3, int(window * fs))
    still = moving_std(np.linalg.norm(acc, axis=1), n) < acc_std
    if gyro is not None:
        still &= np.linalg.norm(lowpass(gyro, fs, 2.0), axis=1) < gyro_max
    return still


def gyro_bias(gyro, still, fs, min_static=2.0):
    """Median gyro output over the still runs lasting ``min_static`` s or more (zero when there is none)."""
    labels, n = ndimage.label(still)
    if n == 0:
        return np.zeros(3)
    sizes = np.bincount(labels)[1:]
    long_runs = np.nonzero(sizes >= min_static * fs)[0] + 1
    if not len(long_runs):
        return np.zeros(3)
    return np.median(gyro[np.isin(labels, long_runs)], axis=0)


def heading_filter(acc, gyro, mag, fs, params, quaternions=False):
    """Per-sample results: ``theta`` (rad, clockwise from magnetic north; relative to the
    start when there is no magnetometer), ``up`` (body), ``mag_ok``, ``absolute``, and with
    ``quaternions`` the attitude ``quat`` (x, y, z, w; body → east-north-up)."""
    up = _unit(lowpass(acc, fs, params.gravity_cutoff))
    fwd = FORWARD - (up @ FORWARD)[:, None] * up
    fwd = _unit(fwd)
    right = np.cross(fwd, up) if quaternions else None
    out = {"up": up}
    theta_mag = mag_ok = None
    if mag is not None:
        m = lowpass(mag, fs, params.mag_cutoff)
        east = np.cross(m, up)
        north = np.cross(up, east)
        theta_mag = np.arctan2(np.einsum("ij,ij->i", fwd, east), np.einsum("ij,ij->i", fwd, north))
        norm = np.linalg.norm(m, axis=1)
        dip = np.degrees(np.arcsin(np.clip(-np.einsum("ij,ij->i", m, up) / np.maximum(norm, 1e-9), -1, 1)))
        mag_ok = (np.abs(norm / np.median(norm) - 1.0) < params.mag_norm_tolerance) & \
                 (np.abs(dip - np.median(dip)) < params.mag_dip_tolerance)
    if gyro is not None:
        still = static_mask(acc, gyro, fs)
        rate = -np.einsum("ij,ij->i", gyro - gyro_bias(gyro, still, fs), up)
        theta_gyro = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) / fs)])
        if theta_mag is not None:
            d = wrap_angle(theta_mag - theta_gyro)
            # quasi-static field: the magnetic heading must turn with the gyro (offset steady over ~1 s)
            n = max(3, int(params.mag_steady_window * fs))
            steady = moving_std(np.unwrap(d), n) < np.radians(params.mag_steady_deg)
            mag_ok = mag_ok & steady
            w = mag_ok.astype(float) if mag_ok.mean() > 0.02 else np.full(len(mag_ok), 0.0)
            if not w.any():
                w[:] = 1.0
            cutoff = 1.0 / (2.0 * np.pi * params.heading_tau)
            zs = lowpass(w * np.sin(d), fs, cutoff, order=1)
            zc = lowpass(w * np.cos(d), fs, cutoff, order=1)
            theta = theta_gyro + np.arctan2(zs, zc)
        else:
            theta = theta_gyro + params.initial_heading
    elif theta_mag is not None:
        theta = np.arctan2(lowpass(np.sin(theta_mag), fs, 1.0), lowpass(np.cos(theta_mag), fs, 1.0))
    else:
        theta = np.full(len(acc), params.initial_heading)
    theta = wrap_angle(theta)
    out.update(theta=theta, absolute=theta_mag is not None,
               mag_ok=mag_ok if mag_ok is not None else np.zeros(len(acc), bool))
    if quaternions:
        s, c = np.sin(theta)[:, None], np.cos(theta)[:, None]
        east_f, north_f = s * fwd + c * right, c * fwd - s * right
        out["quat"] = Rotation.from_matrix(np.stack([east_f, north_f, up], axis=1)).as_quat()
    return out


def mean_heading_between(theta, idx):
    """Circular mean of ``theta`` over each step's interval (previous step, this step]."""
    cs = np.concatenate([[0.0], np.cumsum(np.cos(theta))])
    sn = np.concatenate([[0.0], np.cumsum(np.sin(theta))])
    idx = np.asarray(idx, dtype=int)
    start = np.concatenate([[max(0, idx[0] - 30)], idx[:-1]]) if len(idx) else idx
    return np.arctan2(sn[idx + 1] - sn[start], cs[idx + 1] - cs[start])
