"""Local metric frames: the UTM zone of the data, and transforms to and from it."""

import functools
import threading
from dataclasses import dataclass, replace

import numpy as np
import shapely
from pyproj import CRS, Transformer
from pyproj.exceptions import CRSError

from .errors import InputError

WGS84 = CRS.from_epsg(4326)


def parse_crs(crs, what="layer"):
    """A pyproj CRS from an authority id, WKT or pyproj CRS; clear error when missing."""
    if crs is None or (isinstance(crs, str) and not crs.strip()):
        raise InputError(f"{what} has no coordinate reference system; set one (e.g. EPSG:4326) first")
    try:
        return CRS.from_user_input(crs)
    except CRSError as exc:
        raise InputError(f"{what} has an unreadable CRS '{str(crs)[:80]}': {exc}") from exc


def utm_crs_for_lonlat(lon, lat):
    """The WGS 84 / UTM CRS (EPSG 326xx north, 327xx south) of a longitude/latitude."""
    if not (-180.0 <= lon <= 180.0 and -80.0 <= lat <= 84.0):
        raise InputError(f"position lon={lon}, lat={lat} is outside the UTM domain")
    zone = int((lon + 180.0) // 6.0) % 60 + 1
    return CRS.from_epsg((32600 if lat >= 0 else 32700) + zone)


def check_coordinates_fit(crs, bounds, what="layer"):
    """Refuse coordinates that cannot be in ``crs`` (pyproj CRS): metres labelled as degrees (beyond ±180° /
    ±90°), or degrees labelled as metres (lon/lat-sized values spanning less than 1 m, a site 10⁻⁴ m wide).
    ``bounds``: (xmin, ymin, xmax, ymax) of the data; nothing is checked when they are not finite."""
    xmin, ymin, xmax, ymax = (float(b) for b in bounds)
    if not np.isfinite([xmin, ymin, xmax, ymax]).all():
        return
    far = max(abs(xmin), abs(xmax)), max(abs(ymin), abs(ymax))
    if crs.is_geographic and (far[0] > 180.0 or far[1] > 90.0):
        raise InputError(f"coordinates up to ({far[0]:.6g}, {far[1]:.6g}) are beyond ±180° / ±90°, but the CRS "
                         f"{crs.name} is in degrees: metres labelled as longitude/latitude? Set the layer's CRS "
                         "(e.g. its UTM zone)", source=what)
    width, height = xmax - xmin, ymax - ymin
    if _is_metric(crs) and far[0] <= 180.0 and far[1] <= 90.0 and 0.0 < max(width, height) < 1.0:
        raise InputError(f"coordinates ({xmin:.6g}, {ymin:.6g}) span {width:.2g} m × {height:.2g} m in the CRS "
                         f"{crs.name} (metres): longitude/latitude labelled as metres? Set the layer's CRS "
                         "(e.g. EPSG:4326)", source=what)


@functools.lru_cache(maxsize=64)
def _transformer(source, target, thread):
    """One Transformer per CRS pair and thread (building one is slow: built once per feature, it dominated an
    OSM import; transformers are not shared between threads)."""
    return Transformer.from_crs(source, target, always_xy=True)


def _is_metric(crs):
    """Whether ``crs`` (pyproj) is projected in metres: kept as the local frame."""
    return crs.is_projected and crs.axis_info[0].unit_name in ("metre", "meter")


@dataclass(frozen=True)
class LocalFrame:
    """A metric working CRS and the transforms between it and a source CRS."""

    source: CRS
    metric: CRS

    @classmethod
    def for_data(cls, crs, x, y, what="layer"):
        """The frame for coordinates x, y given in ``crs``.

        A projected metric CRS is kept as is; a geographic one maps to the
        UTM zone of the data's centroid."""
        source = parse_crs(crs, what)
        if _is_metric(source):
            return cls(source, source)
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        finite = np.isfinite(x) & np.isfinite(y)
        if not finite.any():
            raise InputError(f"{what} has no coordinates to choose a local metric CRS from")
        to_geo = Transformer.from_crs(source, WGS84, always_xy=True)
        lon, lat = to_geo.transform(float(np.mean(x[finite])), float(np.mean(y[finite])))
        return cls(source, utm_crs_for_lonlat(lon, lat))

    @classmethod
    def for_geometries(cls, crs, geometries, what="layer"):
        """The frame for shapely geometries given in ``crs`` (in a metric CRS, without reading them all)."""
        source = parse_crs(crs, what)
        if _is_metric(source):
            if not any(g is not None and not g.is_empty for g in geometries):
                raise InputError(f"{what} has no geometry to choose a local metric CRS from")
            return cls(source, source)
        geoms = [g for g in geometries if g is not None and not g.is_empty]
        if not geoms:
            raise InputError(f"{what} has no geometry to choose a local metric CRS from")
        bounds = shapely.bounds(np.asarray(geoms, dtype=object))
        return cls.for_data(crs, (bounds[:, 0] + bounds[:, 2]) / 2, (bounds[:, 1] + bounds[:, 3]) / 2, what)

    @property
    def is_identity(self):
        return self.source == self.metric

    def _transformer(self, inverse=False):
        a, b = (self.metric, self.source) if inverse else (self.source, self.metric)
        return _transformer(a, b, threading.get_ident())

    def to_metric(self, x, y):
        """Source → metric coordinates."""
        if self.is_identity:
            return np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return self._transformer().transform(x, y)

    def to_source(self, x, y):
        """Metric → source coordinates."""
        if self.is_identity:
            return np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return self._transformer(inverse=True).transform(x, y)

    def geometry_to_metric(self, geometry):
        if self.is_identity or geometry is None:
            return geometry
        t = self._transformer()
        return shapely.transform(geometry, lambda xy: np.column_stack(t.transform(xy[:, 0], xy[:, 1])))

    def geometry_to_source(self, geometry):
        if self.is_identity or geometry is None:
            return geometry
        t = self._transformer(inverse=True)
        return shapely.transform(geometry, lambda xy: np.column_stack(t.transform(xy[:, 0], xy[:, 1])))


def reproject_features(fs, target, what="layer"):
    """(a copy of the FeatureSet ``fs`` in the CRS ``target``, how many geometries were reprojected);
    ``fs`` itself when both CRS are the same."""
    src, dst = parse_crs(fs.crs, what), parse_crs(target, what)
    if src == dst:
        return fs, 0
    t = Transformer.from_crs(src, dst, always_xy=True)

    def move(g):
        return shapely.transform(g, lambda xy: np.column_stack(t.transform(xy[:, 0], xy[:, 1])))

    feats = [replace(f, geometry=None if f.geometry is None else move(f.geometry)) for f in fs.features]
    return replace(fs, crs=target, features=feats), sum(f.geometry is not None for f in feats)
