"""Plain feature records shared by ``core`` and ``processing``.

``processing`` turns QGIS layers into :class:`FeatureSet` objects (shapely
geometries, attribute dicts) and back; ``core`` never sees a QGIS object.
:func:`read_ogr` gives the same records straight from GDAL/OGR for tests and
benchmarks that run without QGIS.
"""

from dataclasses import dataclass, field
from pathlib import Path

import shapely

from .errors import InputError

OSMCONF = Path(__file__).resolve().parent.parent / "resources" / "osmconf.ini"


@dataclass
class Feature:
    """One feature: id in its source, shapely geometry (or None), attributes."""

    fid: int
    geometry: object
    attributes: dict = field(default_factory=dict)
    layer: str = ""


@dataclass
class FeatureSet:
    """Features of one layer with their CRS (WKT or authority id; None when unknown)."""

    name: str
    crs: object
    features: list = field(default_factory=list)

    def __len__(self):
        return len(self.features)

    def __iter__(self):
        return iter(self.features)


def _gdal():
    try:
        from osgeo import gdal, ogr, osr  # noqa: F401
    except ImportError as exc:  # pragma: no cover - GDAL comes with QGIS
        raise InputError("GDAL's Python bindings (python3-gdal) are needed to read vector files") from exc
    gdal.UseExceptions()
    return gdal, ogr


def ogr_layer_names(path, open_options=None):
    """Names of the layers in a vector file."""
    gdal, _ = _gdal()
    ds = _open(gdal, path, open_options)
    return [ds.GetLayerByIndex(i).GetName() for i in range(ds.GetLayerCount())]


def _open(gdal, path, open_options):
    path = str(path)
    if not Path(path).exists():
        raise InputError("file not found", source=path)
    options = list(open_options or [])
    if path.lower().endswith((".osm", ".pbf")) and not any(o.startswith("CONFIG_FILE=") for o in options):
        options.append(f"CONFIG_FILE={OSMCONF}")
    try:
        ds = gdal.OpenEx(path, gdal.OF_VECTOR, open_options=options)
    except RuntimeError as exc:
        raise InputError(f"GDAL cannot open it as a vector file: {exc}", source=path) from exc
    if ds is None:
        raise InputError("GDAL cannot open it as a vector file", source=path)
    return ds


def read_ogr(path, layer=None, open_options=None):
    """Read one layer of a vector file with OGR into a :class:`FeatureSet`.

    OSM files are opened with PedNav's ``resources/osmconf.ini`` unless the
    caller passes its own ``CONFIG_FILE``."""
    gdal, _ = _gdal()
    ds = _open(gdal, path, open_options)
    lyr = ds.GetLayerByIndex(0) if layer is None else ds.GetLayerByName(layer)
    if lyr is None:
        names = [ds.GetLayerByIndex(i).GetName() for i in range(ds.GetLayerCount())]
        raise InputError(f"no layer '{layer}'; layers found: {', '.join(names)}", source=path)
    srs = lyr.GetSpatialRef()
    crs = srs.ExportToWkt() if srs is not None else None
    defn = lyr.GetLayerDefn()
    names = [defn.GetFieldDefn(i).GetName() for i in range(defn.GetFieldCount())]
    out = FeatureSet(name=lyr.GetName(), crs=crs)
    for feat in lyr:
        geom = feat.GetGeometryRef()
        shp = shapely.from_wkb(bytes(geom.ExportToIsoWkb())) if geom is not None else None
        attrs = {n: feat.GetField(n) for n in names}
        out.features.append(Feature(fid=feat.GetFID(), geometry=shp, attributes=attrs, layer=lyr.GetName()))
    return out


def parse_hstore(text):
    """Parse an OGR ``other_tags`` hstore string (``"k"=>"v","k2"=>"v2"``) to a dict."""
    tags = {}
    if not text:
        return tags
    i, n = 0, len(text)

    def quoted(pos):
        if text[pos] != '"':
            raise InputError(f"malformed hstore near character {pos}: {text[pos:pos + 30]!r}")
        out, pos = [], pos + 1
        while pos < n and text[pos] != '"':
            if text[pos] == "\\" and pos + 1 < n:
                pos += 1
            out.append(text[pos])
            pos += 1
        return "".join(out), pos + 1

    while i < n:
        while i < n and text[i] in " ,":
            i += 1
        if i >= n:
            break
        key, i = quoted(i)
        while i < n and text[i] in " =>":
            i += 1
        value, i = quoted(i)
        tags[key] = value
    return tags
