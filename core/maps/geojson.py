"""GeoJSON files whose features or geometries carry their own ``crs`` member (the Microsoft indoor competition's
``geojson_map.json``: ``"crs": {"type": "link", "href": "http://spatialreference.org/..."}``), read as plain JSON.

GDAL's GeoJSON driver tries to fetch every such link; offline that costs ~0.2 s per feature (30 s for the site1
F1 map through ``ogrinfo``, 49 s through ``qgis_process``) and gives the same features.  A per-feature ``crs`` is
not GeoJSON (RFC 7946 has none; the 2008 draft had one at the top only), so it is ignored: the coordinates are in
the top-level named CRS when there is one, else WGS 84 lon/lat."""

import json
from pathlib import Path

from shapely.geometry import shape

from ..errors import InputError
from ..feature_sets import Feature, FeatureSet

GEOJSON_SUFFIXES = (".json", ".geojson")
MAX_BYTES = 200_000_000  # larger files are left to GDAL (which streams them)


def _load(path):
    """The parsed JSON of ``path`` when it is a GeoJSON FeatureCollection with a ``crs`` member on a feature or
    a geometry, else None."""
    path = Path(path)
    if path.suffix.lower() not in GEOJSON_SUFFIXES or not path.is_file() or path.stat().st_size > MAX_BYTES:
        return None
    try:
        data = json.loads(path.read_bytes().decode("utf-8-sig"))
    except (OSError, UnicodeDecodeError, ValueError):
        return None  # not ours to judge: GDAL reads it (or says why not)
    features = data.get("features") if isinstance(data, dict) and data.get("type") == "FeatureCollection" else None
    if not isinstance(features, list):
        return None
    if not any(isinstance(f, dict) and ("crs" in f or "crs" in (f.get("geometry") or {})) for f in features):
        return None
    return data


def has_feature_crs(path):
    """True when ``path`` is a GeoJSON FeatureCollection whose features or geometries carry a ``crs`` member."""
    return _load(path) is not None


def read_feature_crs_geojson(path):
    """A :class:`FeatureSet` of a GeoJSON file whose features carry a ``crs`` member (None for any other file);
    feature ids are the positions in the file (0, 1, ...) as GDAL numbers them, attributes the properties."""
    data = _load(path)
    if data is None:
        return None
    top = data.get("crs") if isinstance(data.get("crs"), dict) else {}
    crs = (top.get("properties") or {}).get("name") if top.get("type") == "name" else None
    out = FeatureSet(Path(path).stem, crs or "EPSG:4326")
    for i, f in enumerate(data["features"]):
        if not isinstance(f, dict):
            raise InputError(f"feature {i} is a JSON {type(f).__name__}, expected an object", source=path,
                             feature=i)
        try:
            geometry = shape(f["geometry"]) if f.get("geometry") else None
        except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
            raise InputError(f"geometry is not GeoJSON ({exc})", source=path, feature=i) from exc
        properties = f.get("properties") if isinstance(f.get("properties"), dict) else {}
        out.features.append(Feature(i, geometry, dict(properties), out.name))
    return out
