"""Angle helpers.  Angles are radians; azimuths are clockwise from grid north."""

import numpy as np


def wrap_angle(angle):
    """Wrap angles to the interval (-pi, pi]."""
    wrapped = np.mod(np.asarray(angle, dtype=float) + np.pi, 2.0 * np.pi) - np.pi
    wrapped = np.where(wrapped == -np.pi, np.pi, wrapped)
    return wrapped if np.ndim(wrapped) else float(wrapped)


def azimuth(dx, dy):
    """Azimuth of the vector (dx east, dy north), clockwise from grid north, in [0, 2*pi)."""
    az = np.mod(np.arctan2(np.asarray(dx, dtype=float), np.asarray(dy, dtype=float)), 2.0 * np.pi)
    return az if np.ndim(az) else float(az)


def azimuth_deg(dx, dy):
    """Azimuth in degrees from grid north, in [0, 360)."""
    deg = np.mod(np.degrees(azimuth(dx, dy)), 360.0)
    return deg if np.ndim(deg) else float(deg)


def circular_mean(angles, weights=None):
    """Weighted circular mean of angles, wrapped to (-pi, pi].

    Raises ``ValueError`` when the mean direction is undefined (no angle, or
    weights summing to zero, or opposite angles cancelling out)."""
    angles = np.asarray(angles, dtype=float)
    if angles.size == 0:
        raise ValueError("circular mean of no angle")
    w = np.ones_like(angles) if weights is None else np.asarray(weights, dtype=float)
    s = np.sum(w * np.sin(angles))
    c = np.sum(w * np.cos(angles))
    if np.hypot(s, c) < 1e-12 * max(np.sum(np.abs(w)), 1e-300):
        raise ValueError("circular mean undefined: the angles cancel out")
    return float(wrap_angle(np.arctan2(s, c)))


def heading_vector(theta):
    """Unit (east, north) vector(s) of azimuth(s) theta."""
    theta = np.asarray(theta, dtype=float)
    return np.stack([np.sin(theta), np.cos(theta)], axis=-1)
