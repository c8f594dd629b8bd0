"""Plumbing shared by every PedNav algorithm: metadata, error translation,
progress/cancellation, data safety (inputs never overwritten, file outputs
staged and renamed into place only when the whole run succeeded, see
docs/data_safety.md) and conversion between QGIS features and the plain
records of :mod:`pednav.core.feature_sets`.  No algorithm logic lives here."""

import html
import math
import os
import re
import shutil
import sqlite3
import tempfile
import traceback
from datetime import datetime
from pathlib import Path

import numpy as np
import shapely
from pyproj import CRS
from qgis.core import (
    Qgis,
    QgsApplication,
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputLayerDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProviderRegistry,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QCoreApplication, QDateTime, Qt, QVariant
from qgis.PyQt.QtGui import QIcon

from ..core.crs import check_coordinates_fit
from ..core.errors import CancelledError, InputError, PedNavError
from ..core.feature_sets import Feature, FeatureSet
from ..core.log import get_logger
from ..plugin.metadata import plugin_metadata
from .postprocess import style_when_loaded
from .widgets import show_default_decimals

ICON = Path(__file__).resolve().parent.parent / "resources" / "icons" / "pednav.svg"
#: Group id → its page in docs/ (``helpUrl``).
HOMEPAGE = plugin_metadata().get("homepage", "").rstrip("/")
#: The parts of an algorithm's help (class attributes), in the order shown, with their headings.  DOES: one or
#: two sentences, what the user gets it for; GIVE: the inputs that matter, in the dialog's order; GET: the
#: outputs; NOTES (optional): defaults that matter, pitfalls; METHOD: how it works and the thesis references, last.
#: A part is a paragraph (str) or a list of items (tuple).
HELP_PARTS = (("DOES", "What it does"), ("GIVE", "What to give it"), ("GET", "What you get"),
              ("NOTES", "Good to know"), ("METHOD", "Method and thesis references"))
VARIANT_TYPES = {int: QVariant.LongLong, float: QVariant.Double, str: QVariant.String, bool: QVariant.Bool,
            "datetime": QVariant.DateTime}


class PedNavAlgorithm(QgsProcessingAlgorithm):
    """Base class: subclasses set the class attributes and implement ``process``.

    ``process(parameters, context, feedback)`` returns the outputs dict (do not
    override ``run``: QGIS calls it with other arguments); a
    :class:`PedNavError` raised inside becomes a ``QgsProcessingException``
    with its readable message, and a cancellation leaves no output behind
    (sinks are only created once every feature is computed; file and folder
    outputs are staged, see :class:`StagedOutputs`).  An algorithm with a
    folder destination may define a boolean parameter ``REPLACE`` (see
    :data:`REPLACE`): without it a non-empty folder is refused."""

    ALG_ID = ""
    DISPLAY_NAME = ""
    GROUP = ""
    GROUP_ID = ""
    DOES = ""
    GIVE = ()
    GET = ()
    NOTES = ()
    METHOD = ""
    TAGS = ()

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if "run" in cls.__dict__:
            raise TypeError(f"{cls.__name__}: implement process(parameters, context, feedback), not run() "
                            "(QgsProcessingAlgorithm.run is QGIS's own entry point)")

    def tr(self, text):
        """``text`` translated in the context pylupdate5 gives ``self.tr("...")``: the class that makes the call
        (the algorithm's, else a PedNav base class's)."""
        for cls in type(self).__mro__:
            if cls is QgsProcessingAlgorithm:
                break
            translated = QCoreApplication.translate(cls.__name__, text)
            if translated != text:
                return translated
        return text

    def createInstance(self):
        return type(self)()

    def name(self):
        return self.ALG_ID

    def displayName(self):
        return self.tr(self.DISPLAY_NAME)

    def group(self):
        return self.tr(self.GROUP)

    def groupId(self):
        return self.GROUP_ID

    def tags(self):
        return [self.tr(t) for t in self.TAGS]

    def help_parts(self):
        """[(heading, [paragraph] or items, is a list)] of the help parts the algorithm declares, translated."""
        parts = []
        for attribute, heading in HELP_PARTS:
            part = getattr(self, attribute)
            if part:
                items = [part] if isinstance(part, str) else list(part)
                parts.append((self.tr(heading), [self.tr(item) for item in items], not isinstance(part, str)))
        return parts

    def shortHelpString(self):
        """The help parts as HTML for the help panel, as plain text for ``qgis_process help``."""
        if QgsApplication.platform() == "qgis_process":  # its help prints the short description (DOES) just above
            return "\n" + render_help(self.help_parts()[1:], as_html=False)
        return render_help(self.help_parts())

    def shortDescription(self):
        """The toolbox tooltip: what the algorithm does."""
        return self.tr(self.DOES)

    def helpUrl(self):
        """The algorithm's section of docs/algorithms.md (on the home page in metadata.txt)."""
        return f"{HOMEPAGE}/blob/main/docs/algorithms.md#{self.ALG_ID}"

    def icon(self):
        return QIcon(str(ICON))

    def addParameter(self, definition, createOutput=True):
        """QGIS's ``addParameter``; a Double number widget gets the decimals its default needs."""
        if isinstance(definition, QgsProcessingParameterNumber) and \
                definition.dataType() == QgsProcessingParameterNumber.Double:
            show_default_decimals(definition)
        return super().addParameter(definition, createOutput)

    def processAlgorithm(self, parameters, context, feedback):
        self.run_feedback = feedback
        outputs = StagedOutputs(self, parameters, context, feedback)  # refuses clashes, unwritable folders
        try:
            return outputs.commit(self.process(outputs.parameters, context, feedback))
        except BaseException as exc:
            traceback.clear_frames(exc.__traceback__)  # closes the sinks the failed run still held
            outputs.discard()
            if isinstance(exc, CancelledError):
                raise QgsProcessingException(self.tr("Cancelled by the user; no output was written.")) from exc
            if isinstance(exc, PedNavError):
                get_logger("processing").info("%s failed: %s", self.ALG_ID, exc)
                raise QgsProcessingException(str(exc)) from exc
            if isinstance(exc, OSError):
                raise QgsProcessingException(f"could not write the outputs ({exc}); nothing was kept") from exc
            raise

    def process(self, parameters, context, feedback):  # pragma: no cover - abstract
        raise NotImplementedError

    def report_context(self, parameters, context):
        """What an HTML report shows it was made from: every input given (files and layers), every other
        parameter's value, defaults included (enums by their label), each as "label (NAME)" so that the run can be
        repeated with qgis_process, the PedNav and QGIS versions, the date (core knows no QGIS)."""
        from ..core.report import ReportContext

        inputs, values = {}, {}
        for definition in self.parameterDefinitions():
            if definition.isDestination():
                continue
            value = parameters.get(definition.name(), definition.defaultValue())
            if value is None or value == "":
                continue
            if isinstance(definition, QgsProcessingParameterEnum):
                text = definition.options()[self.parameterAsEnum(parameters, definition.name(), context)]
            else:
                text = definition.valueAsPythonString(value, context).strip("'\"")
            layer_like = definition.type() in ("source", "vector", "raster", "layer", "multilayer", "file")
            (inputs if layer_like else values)[f"{definition.description()} ({definition.name()})"] = text
        return ReportContext(inputs, values, {"PedNav": plugin_metadata()["version"], "QGIS": Qgis.QGIS_VERSION})


def render_help(parts, as_html=True):
    """``parts`` (:meth:`PedNavAlgorithm.help_parts`) as HTML on one line (the help panel makes a paragraph of every
    line), or as plain text with the headings underlined and the items as dashes."""
    if not as_html:
        return "\n\n".join(f"{heading}\n{'-' * len(heading)}\n"
                             + "\n".join(f"- {item}" if is_list else item for item in items)
                             for heading, items, is_list in parts)
    blocks = []
    for heading, items, is_list in parts:
        items = [html.escape(item, quote=False) for item in items]
        body = "<ul>" + "".join(f"<li>{item}</li>" for item in items) + "</ul>" if is_list else f"<p>{items[0]}</p>"
        blocks.append(f"<h3>{html.escape(heading, quote=False)}</h3>{body}")
    return "".join(blocks)


def progress_callback(feedback, start=0.0, end=100.0):
    """A core ``progress(fraction, message)`` callable bound to ``feedback``:
    it moves the progress bar over [start, end] %, pushes messages, and raises
    ``CancelledError`` when the user cancelled."""

    def report(fraction, message=None):
        if feedback is None:
            return
        if feedback.isCanceled():
            raise CancelledError("cancelled")
        feedback.setProgress(start + (end - start) * min(max(float(fraction), 0.0), 1.0))
        if message:
            feedback.pushInfo(message)

    return report


def check_cancelled(feedback):
    """Raise ``CancelledError`` when the user cancelled."""
    if feedback is not None and feedback.isCanceled():
        raise CancelledError("cancelled")


def crs_to_wkt(qgs_crs):
    """A QGIS CRS as WKT (None when invalid: the layer has no CRS)."""
    if qgs_crs is None or not qgs_crs.isValid():
        return None
    return qgs_crs.toWkt(QgsCoordinateReferenceSystem.WKT_PREFERRED)


def qgis_crs(crs):
    """A QgsCoordinateReferenceSystem from WKT / authority id / pyproj CRS."""
    if crs is None:
        return QgsCoordinateReferenceSystem()
    pj = CRS.from_user_input(crs)
    code = pj.to_epsg()
    if code:
        return QgsCoordinateReferenceSystem(f"EPSG:{code}")
    return QgsCoordinateReferenceSystem.fromWkt(pj.to_wkt())


def _attribute_value(value):
    if isinstance(value, QVariant):
        return None if value.isNull() else value.value()
    if value is not None and type(value).__name__ == "QDateTime":
        return value.toPyDateTime()
    if value is not None and type(value).__name__ == "QVariant":  # NULL
        return None
    return value


def feature_set(source, name=None, feedback=None):
    """Read a QGIS feature source or vector layer into a core ``FeatureSet``
    (shapely geometries; NULL attributes become None).  Coordinates that cannot be in the layer's CRS (metres
    labelled as degrees, or the reverse) are refused (:func:`pednav.core.crs.check_coordinates_fit`)."""
    fields = [f.name() for f in source.fields()]
    crs = source.sourceCrs() if hasattr(source, "sourceCrs") else source.crs()
    out = FeatureSet(name or (source.sourceName() if hasattr(source, "sourceName") else source.name()),
                     crs_to_wkt(crs))
    for i, feat in enumerate(source.getFeatures()):
        if i % 1000 == 0:
            check_cancelled(feedback)
        geom = feat.geometry()
        shp = None if geom is None or geom.isNull() else shapely.from_wkb(bytes(geom.asWkb()))
        attrs = {n: _attribute_value(feat[n]) for n in fields}
        out.features.append(Feature(feat.id(), shp, attrs, out.name))
    geometries = [f.geometry for f in out.features if f.geometry is not None and not f.geometry.is_empty]
    if out.crs and geometries:
        check_coordinates_fit(CRS.from_user_input(out.crs), shapely.total_bounds(geometries), out.name)
    return out


#: The geometry types of a layer of points, lines or polygons (single or multi).
GEOMETRY_KINDS = {"point": ("Point", "MultiPoint"), "line": ("LineString", "MultiLineString"),
                  "polygon": ("Polygon", "MultiPolygon")}


def check_geometry_kind(fs, parameter, kind):
    """Refuse a layer whose geometries are not all of ``kind`` ("point", "line", "polygon"), naming ``parameter``
    and the first wrong feature.  (QGIS checks a layer parameter's geometry type only for a layer already loaded,
    not for a path given to qgis_process or processing.run.)"""
    wrong = [f for f in fs.features if f.geometry is not None and not f.geometry.is_empty
             and f.geometry.geom_type not in GEOMETRY_KINDS[kind]]
    if wrong:
        raise InputError(f"{len(wrong)} of {len(fs.features)} feature(s) are not {kind}s (feature {wrong[0].fid} "
                         f"is a {wrong[0].geometry.geom_type}); expected a {kind} layer", source=parameter)
    return fs


def repaired_polygons(fs, parameter, feedback):
    """``fs`` (which must hold polygons) with every invalid polygon (e.g. self-intersecting) repaired by
    ``make_valid``, and those with no area left dropped; all of them named in one warning (``parameter``, feature
    id, why)."""
    from ..core.maps.scenes import repair_polygon

    check_geometry_kind(fs, parameter, "polygon")
    issues, kept = [], []
    for f in fs.features:
        geometry = f.geometry
        if geometry is not None and geometry.geom_type in ("Polygon", "MultiPolygon") and not geometry.is_valid:
            f.geometry = repair_polygon(geometry, f"feature {f.fid}", issues)
            if f.geometry is None:
                continue
        kept.append(f)
    fs.features = kept
    if issues:
        feedback.pushWarning(f"{parameter}: {len(issues)} invalid polygon(s), fix the layer: "
                             + "; ".join(f"{i.ref}: {i.message}" for i in issues[:5])
                             + (f"; and {len(issues) - 5} more" if len(issues) > 5 else ""))
    return fs


def qgs_fields(spec):
    """QgsFields from ``[(name, type), ...]`` with type in int, float, str, bool, 'datetime'."""
    fields = QgsFields()
    for fname, ftype in spec:
        fields.append(QgsField(fname, VARIANT_TYPES[ftype]))
    return fields


def _non_finite(value):
    return isinstance(value, (float, np.floating)) and not math.isfinite(float(value))


def _to_qvariant(value, ftype):
    if value is None or _non_finite(value):
        return None
    if ftype == "datetime":
        if isinstance(value, datetime):  # core's datetimes are UTC
            return QDateTime.fromMSecsSinceEpoch(int(round(value.timestamp() * 1000.0)), Qt.UTC)
        return QDateTime(value) if not isinstance(value, QDateTime) else value
    if isinstance(value, np.generic):
        return value.item()
    return value


def write_features(alg, parameters, output_name, context, features, field_spec, wkb_type, crs):
    """Write all ``features`` (core ``Feature`` list) to the sink ``output_name``.

    Called once everything is computed, so that a failure or cancellation
    earlier leaves no half-written layer.  None and NaN (no value) become
    NULL; so do ±inf and every geometry with a non-finite x or y, those
    counted in a warning naming the layer, the fields and the first features:
    never a non-finite value in a written layer.
    Returns the destination id."""
    fields = qgs_fields(field_spec)
    sink, dest_id = alg.parameterAsSink(parameters, output_name, context, fields, wkb_type, qgis_crs(crs))
    if sink is None:
        raise QgsProcessingException(alg.invalidSinkError(parameters, output_name))
    batch, nulled = [], {}
    for rec in features:
        qf = QgsFeature(fields)
        geometry = rec.geometry
        if geometry is not None and not np.isfinite(shapely.get_coordinates(geometry)).all():
            nulled.setdefault("geometry", []).append(rec.fid)
            geometry = None
        if geometry is not None:
            g = QgsGeometry()
            # explicit dimension: inside qgis_process shapely may run on the older system GEOS, which rejects 4
            g.fromWkb(shapely.to_wkb(geometry, output_dimension=3 if shapely.has_z(geometry) else 2))
            qf.setGeometry(g)
        values = [rec.attributes.get(n) for n, _ in field_spec]
        for (n, _), v in zip(field_spec, values):
            if _non_finite(v) and not math.isnan(float(v)):  # NaN is PedNav's "no value"; ±inf a defect
                nulled.setdefault(n, []).append(rec.fid)
        qf.setAttributes([_to_qvariant(v, t) for v, (_, t) in zip(values, field_spec)])
        batch.append(qf)
    if not sink.addFeatures(batch, QgsFeatureSink.FastInsert):
        raise QgsProcessingException(f"could not write the features of {output_name}: {sink.lastError()}")
    _report_nulled(alg, output_name, nulled)
    style_when_loaded(context, dest_id)
    return dest_id


WKB_TYPES = {"point": QgsWkbTypes.Point, "line": QgsWkbTypes.LineString, "polygon": QgsWkbTypes.Polygon,
              None: QgsWkbTypes.NoGeometry}


def write_table(alg, parameters, output_name, context, table, crs):
    """Write a core table (``core.replay_tables.Table``: name, fields, geometry type, features) to the sink
    ``output_name`` (see :func:`write_features`)."""
    return write_features(alg, parameters, output_name, context, table.features, table.fields,
                          WKB_TYPES[table.geometry], crs)


def _report_nulled(alg, output_name, nulled):
    feedback = getattr(alg, "run_feedback", None)
    if not nulled or feedback is None:
        return
    parts = [f"{name}: {len(fids)} (features {', '.join(map(str, fids[:5]))}{'…' if len(fids) > 5 else ''})"
             for name, fids in nulled.items()]
    feedback.pushWarning(f"{output_name}: non-finite values written as NULL: " + "; ".join(parts))


# ---------------------------------------------------------------- data safety (docs/data_safety.md)
REPLACE = "REPLACE"  # boolean parameter: a folder destination that is not empty is replaced whole
_INPUT_TYPES = ("file", "source", "vector", "layer", "raster", "mesh", "multilayer", "string")
_NO_FILE = ("", "TEMPORARY_OUTPUT", "memory:")
_STAGE_PREFIX = ".~pednav-"


def _plain(value):
    """A QVariant NULL or empty string as None, else the value."""
    if value is None or (isinstance(value, QVariant) and value.isNull()) or type(value).__name__ == "QVariant":
        return None
    return value or None


def parse_destination(text):
    """(path, layer) of a sink destination: ``path`` (layer None) or ``ogr:dbname='path' table="x"``;
    (None, None) for a temporary or memory output."""
    text = str(text or "").strip()
    if text in _NO_FILE or text.startswith(("memory:", "postgres:", "spatialite:", "postgis:")):
        return None, None
    if not text.startswith("ogr:"):
        return text, None
    db = re.search(r"dbname='((?:[^']|'')*)'|dbname=(\S+)", text)
    table = re.search(r'table="((?:[^"]|"")*)"|table=(\S+)', text)
    path = (db.group(1).replace("''", "'") if db.group(1) is not None else db.group(2)) if db else None
    layer = (table.group(1).replace('""', '"') if table.group(1) is not None else table.group(2)) if table else None
    return path, layer


def container_layers(path):
    """The table names of a GeoPackage (empty for other files or when unreadable)."""
    if not str(path).lower().endswith(".gpkg") or not Path(path).is_file():
        return []
    try:
        with sqlite3.connect(f"file:{path}?mode=ro", uri=True) as db:
            return [r[0] for r in db.execute("SELECT table_name FROM gpkg_contents ORDER BY table_name")]
    except sqlite3.Error:
        return []


def _first_layer(path):
    """The layer QGIS's OGR provider opens for a path without a layer name (index 0), or None."""
    from osgeo import ogr

    try:
        ds = ogr.Open(str(path))
    except RuntimeError:  # GDAL exceptions enabled and not a vector file
        return None
    return ds.GetLayer(0).GetName() if ds is not None and ds.GetLayerCount() else None


def _drop_layer(path, layer):
    from osgeo import ogr

    ds = ogr.Open(str(path), update=1)
    if ds is None:
        return
    for i in range(ds.GetLayerCount()):
        if ds.GetLayer(i).GetName() == layer:
            ds.DeleteLayer(i)
            return


def _real(path):
    return os.path.realpath(os.path.expanduser(str(path)))


def _same_file_family(path):
    """``path`` and the files GDAL/SQLite may create beside it (journals, shapefile parts)."""
    p = Path(path)
    extra = [Path(f"{p}{s}") for s in ("-wal", "-shm", "-journal")]
    if p.suffix.lower() == ".shp":
        extra += [p.with_suffix(s) for s in (".shx", ".dbf", ".prj", ".cpg", ".qix", ".qmd")]
    return [p] + extra


def _probe_folder(folder, what):
    """Refuse (QgsProcessingException) when a new file cannot be created in ``folder``."""
    folder = Path(folder)
    try:
        fd, probe = tempfile.mkstemp(prefix=_STAGE_PREFIX, dir=folder)
    except FileNotFoundError:
        raise QgsProcessingException(f"{what}: folder {folder} does not exist; create it or choose another "
                                     "destination (nothing was computed)") from None
    except NotADirectoryError:
        raise QgsProcessingException(f"{what}: {folder} is not a folder (nothing was computed)") from None
    except OSError as exc:
        raise QgsProcessingException(f"{what}: cannot write in {folder} ({exc.strerror}); choose another "
                                     "destination (nothing was computed)") from None
    os.close(fd)
    os.remove(probe)


class StagedOutputs:
    """The destinations of one run, checked before any work and made whole or not at all.

    On creation: every destination is compared with every input (same file; same GeoPackage table; a
    plain path replaces the whole file; a folder destination holding an input) and with the other
    destinations, and refused on a clash naming both parameters; every destination folder must accept
    a new file; a plain path to a GeoPackage holding layers is warned about; a non-empty folder
    destination is refused unless the algorithm's ``REPLACE`` parameter is set.  File and folder
    destinations are given to the algorithm as hidden temporary names in the destination folder
    (``.~pednav-…``, in ``parameters``); :meth:`commit` renames them into place (a replaced folder is
    replaced whole), :meth:`discard` removes them and the sinks the run created."""

    def __init__(self, alg, parameters, context, feedback):
        self.alg, self.context, self.feedback = alg, context, feedback
        self.parameters = dict(parameters)
        self.staged = []  # (parameter, final Path, temporary Path, is_folder)
        self.sinks = []  # (parameter, path, layer, file existed, layers before)
        self.input_crs = {}  # parameter -> [CRS of each of its layers]
        inputs = self._inputs(parameters)
        self._log_mixed_crs()
        outputs = self._destinations(parameters)
        self._check_clashes(inputs, outputs)
        for name, kind, path, layer in outputs:
            self._prepare(name, kind, Path(path), layer)

    # ---- what the run reads and writes
    def _inputs(self, parameters):
        """[(parameter, real path, layer or None)] of every file or layer the run reads."""
        found = []
        for d in self.alg.parameterDefinitions():
            name = d.name()
            if d.isDestination() or d.type() not in _INPUT_TYPES or parameters.get(name) in (None, ""):
                continue
            try:
                for path, layer in self._input_paths(d, parameters):
                    if path:
                        found.append((name, _real(path), layer))
            except Exception:  # noqa: BLE001 - an unreadable input is the algorithm's to report
                continue
        return found

    def _input_paths(self, d, parameters):
        alg, ctx, name = self.alg, self.context, d.name()
        if d.type() == "file":
            return [(alg.parameterAsFile(parameters, name, ctx), None)]
        if d.type() == "string":  # e.g. ';'-separated training paths
            text = alg.parameterAsString(parameters, name, ctx) or ""
            return [(p.strip(), None) for p in text.split(";") if p.strip() and os.path.exists(p.strip())]
        out = []
        if d.type() == "multilayer":  # entries the algorithm reads as plain files are not opened as layers here
            entries = parameters[name] if isinstance(parameters[name], (list, tuple)) else [parameters[name]]
            as_file = [bool(getattr(alg, "read_as_file", lambda _n, _e: False)(name, e)) for e in entries]
            out = [(e, None) for e, plain in zip(entries, as_file) if plain]
            rest = [e for e, plain in zip(entries, as_file) if not plain]
            layers = alg.parameterAsLayerList(dict(parameters, **{name: rest}), name, ctx) if rest else []
        else:
            layers = [alg.parameterAsVectorLayer(parameters, name, ctx) if d.type() in ("source", "vector")
                      else alg.parameterAsLayer(parameters, name, ctx)]
        for lyr in layers:
            if lyr is None:
                continue
            if lyr.crs().isValid():
                self.input_crs.setdefault(name, []).append(lyr.crs().authid() or lyr.crs().description())
            uri = QgsProviderRegistry.instance().decodeUri(lyr.providerType(), lyr.source())
            out.append((_plain(uri.get("path")), _plain(uri.get("layerName"))))
        return out

    def _log_mixed_crs(self):
        """One log line when the input layers are in different CRS (each reader reprojects to one CRS)."""
        if len({c for crs in self.input_crs.values() for c in crs}) > 1:
            listed = ", ".join(f"{name} {'/'.join(dict.fromkeys(crs))}" for name, crs in self.input_crs.items())
            self.feedback.pushInfo(f"input layers in different CRS ({listed}): they are reprojected to one "
                                   "working CRS")

    def _destinations(self, parameters):
        """[(parameter, kind, real path, layer)] of the file, folder and sink destinations given."""
        out = []
        for d in self.alg.destinationParameterDefinitions():
            name, value = d.name(), parameters.get(d.name())
            if value in (None, ""):
                continue
            if d.type() in ("fileDestination", "folderDestination"):
                path = self.alg.parameterAsFileOutput(parameters, name, self.context)
                if path:
                    out.append((name, "folder" if d.type() == "folderDestination" else "file", _real(path), None))
                continue
            if isinstance(value, QgsProcessingOutputLayerDefinition):
                value = value.sink.valueAsString(self.context.expressionContext())[0]
            value = str(value)
            if "|layername=" in value and not value.startswith("ogr:"):
                path, layer = value.split("|layername=", 1)
                raise QgsProcessingException(
                    f"{name}: QGIS does not read '|layername=' in an output (it would create a file named "
                    f"'{Path(value).name}.gpkg'); to add a layer to a GeoPackage write "
                    f"ogr:dbname='{path}' table=\"{layer}\" (geom)")
            path, layer = parse_destination(value)
            if path:
                out.append((name, "sink", _real(path), layer))
        return out

    def _check_clashes(self, inputs, outputs):
        def refuse(out, other, path, why):
            raise QgsProcessingException(f"{out} and {other} are the same {why}: {path}; choose another "
                                         f"destination for {out} (nothing was computed or written)")

        for name, kind, path, layer in outputs:
            for in_name, in_path, in_layer in inputs:
                if kind == "folder" and (in_path == path or in_path.startswith(path + os.sep)):
                    refuse(name, in_name, in_path, "folder or hold the input (replacing the folder would delete "
                                                   "it)")
                if in_path != path:
                    continue
                if layer is None:
                    refuse(name, in_name, path, "file (an output replaces the whole file)")
                in_layer = in_layer or _first_layer(in_path)
                if in_layer is None or in_layer.lower() == layer.lower():
                    refuse(name, in_name, f"{path}, table {layer}", "layer")
        for i, (name, _, path, layer) in enumerate(outputs):
            for other, _, other_path, other_layer in outputs[i + 1:]:
                if path == other_path and (layer is None or other_layer is None or layer.lower() ==
                                           other_layer.lower()):
                    raise QgsProcessingException(
                        f"{name} and {other} both write {path}{f' table {layer}' if layer else ''}: the "
                        "second would replace the first; give each its own file or layer (e.g. "
                        f"ogr:dbname='{path}' table={name.lower()} (geom))")

    # ---- before the run
    def _prepare(self, name, kind, path, layer):
        _probe_folder(path.parent, name)
        if kind == "sink":
            before = container_layers(path)
            if layer is None and before:
                self.feedback.pushWarning(
                    f"{name}: {path} is a GeoPackage holding {len(before)} layer(s) ({', '.join(before)}); a plain "
                    "path replaces the whole file and they will be lost. To add a layer instead, give "
                    f"\"ogr:dbname='{path}' table=<name> (geom)\".")
            self.sinks.append((name, path, layer, path.exists(), before))
            return
        if kind == "folder":
            if path.exists() and not path.is_dir():
                raise QgsProcessingException(f"{name}: {path} is a file, not a folder")
            held = sorted(p.name for p in path.iterdir()) if path.is_dir() else []
            if held and not self._replace():
                raise QgsProcessingException(
                    f"{name}: folder {path} is not empty ({len(held)} entries, e.g. {', '.join(held[:5])}); "
                    f"choose an empty or new folder, or set {REPLACE}=true to replace it whole")
            temp = Path(tempfile.mkdtemp(prefix=f"{_STAGE_PREFIX}{path.name}-", dir=path.parent))
            temp.rmdir()  # the algorithm creates it: an output it does not write is not committed
        else:
            fd, temp = tempfile.mkstemp(prefix=f"{_STAGE_PREFIX}{path.stem}-", suffix=path.suffix, dir=path.parent)
            os.close(fd)
            os.remove(temp)
            temp = Path(temp)
        self.staged.append((name, path, temp, kind == "folder"))
        self.parameters[name] = str(temp)

    def _replace(self):
        return self.alg.parameterDefinition(REPLACE) is not None and \
            self.alg.parameterAsBool(self.parameters, REPLACE, self.context)

    # ---- after the run
    def commit(self, results):
        """Rename the staged outputs into place; ``results`` with their final paths."""
        for _, final, temp, is_folder in self.staged:
            if not temp.exists():
                continue
            if is_folder and final.exists():
                old = Path(tempfile.mkdtemp(prefix=f"{_STAGE_PREFIX}old-", dir=final.parent))
                os.replace(final, old / final.name)
                os.replace(temp, final)
                shutil.rmtree(old, ignore_errors=True)
            else:
                os.replace(temp, final)
        renames = [(str(temp), str(final)) for _, final, temp, _ in self.staged]

        def final_value(value):
            if isinstance(value, str):
                for temp, final in renames:
                    value = value.replace(temp, final)
            return value

        return {k: final_value(v) for k, v in (results or {}).items()}

    def discard(self):
        """Remove what the failed or cancelled run wrote: staged outputs, and sinks it created."""
        for _, _, temp, is_folder in self.staged:
            if is_folder:
                shutil.rmtree(temp, ignore_errors=True)
            elif temp.exists():
                temp.unlink()
        for _, path, layer, existed, before in self.sinks:
            try:
                if not existed:
                    for p in _same_file_family(path):
                        if p.exists():
                            p.unlink()
                elif layer is not None and layer not in before and layer in container_layers(path):
                    _drop_layer(path, layer)
            except (OSError, RuntimeError) as exc:  # never hide the run's own error behind a clean-up failure
                get_logger("processing").warning("could not remove %s after a failed run: %s", path, exc)
