"""Motion model files: a fitted pipeline plus what it means, saved with skops.

Loading never runs anything the file holds: the archive's limits, the PedNav format and version, the feature
definition and every node of its schema (loader, type, and the function or method it resolves to) are checked
against PedNav's allow-list (core.motion.model_file) before skops constructs anything.  A model whose feature
definition or classes differ from the code's is refused too."""

import json
import zipfile
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path

import numpy as np

from ..errors import InputError
from . import CLASSES
from .descriptors import DEFAULT_WINDOWS, FeatureDefinition

# skops and the allow-list (core.motion.model_file, which imports scikit-learn) are imported by the functions
# that use them: importing skops.io alone takes seconds, and every Processing start imports this module.

FORMAT = "pednav-motion-model"
FORMAT_VERSION = 1


@dataclass
class MotionModel:
    """A fitted pipeline with its feature definition, classes, channels and the mean
    window duration per class (t_moy of E. 76)."""

    pipeline: object
    definition: FeatureDefinition
    classes: list
    mean_durations: dict
    windows: dict = field(default_factory=lambda: dict(DEFAULT_WINDOWS))
    meta: dict = field(default_factory=dict)  # selector, classifier, training summary, simulated share

    @property
    def channels(self):
        return self.definition.channels

    def predict(self, X):
        return np.asarray(self.pipeline.predict(X), dtype=object)

    def predict_with_probability(self, X):
        """Labels and the classifier's probability of each (1 where it gives none, e.g. the SVM)."""
        if not hasattr(self.pipeline, "predict_proba"):
            return self.predict(X), np.ones(len(X))
        try:
            proba = self.pipeline.predict_proba(X)
        except AttributeError:  # SVC without probability estimates
            return self.predict(X), np.ones(len(X))
        classes = np.asarray(self.pipeline.classes_, dtype=object)
        return classes[np.argmax(proba, axis=1)], proba.max(axis=1)


def save_model(model, path):
    """Write ``model`` to ``path`` (skops format; the metadata as JSON inside)."""
    import skops.io as sio

    header = {"format": FORMAT, "version": FORMAT_VERSION, "definition": model.definition.to_dict(),
              "classes": list(model.classes), "mean_durations": model.mean_durations,
              "windows": model.windows, "meta": model.meta}
    sio.dump({"header": json.dumps(header), "pipeline": model.pipeline}, Path(path))


def load_model(path, definition=None):
    """Read a model file, refusing anything outside the allow-list and a feature definition or classes
    that differ from the code's (``definition``: the code's, default FeatureDefinition())."""
    from .model_file import MAX_ARCHIVE_BYTES, audit_schema, read_archive

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: model file not found")
    if path.stat().st_size > MAX_ARCHIVE_BYTES:
        raise InputError(f"refused to load: {path.stat().st_size} bytes, above the limit of {MAX_ARCHIVE_BYTES} "
                         "for a model file", source=path)
    entries, schema = read_archive(path.read_bytes(), path)
    header = _header(schema, path)
    stored, classes = _checked_definition(header, definition, path)
    trusted = audit_schema(schema, path)
    if schema["content"]["pipeline"].get("__class__") != "Pipeline":
        raise InputError(f"{path}: not a PedNav motion model (its 'pipeline' is not a scikit-learn Pipeline)")
    pipeline = _construct(entries, trusted, path)["pipeline"]
    try:
        fitted = sorted(str(c) for c in pipeline.classes_)
    except (AttributeError, TypeError, IndexError, KeyError, ValueError):
        fitted = None  # not fitted, or not a pipeline of estimators
    if fitted != sorted(classes):
        raise InputError(f"{path}: the model's classes {classes} differ from this code's {list(CLASSES)}")
    try:
        return MotionModel(pipeline, stored, classes, {k: float(v) for k, v in header["mean_durations"].items()},
                           {k: (None if v is None else float(v)) for k, v in header["windows"].items()},
                           header.get("meta", {}))
    except (TypeError, ValueError) as exc:
        raise InputError(f"{path}: the model header's mean_durations/windows are not numbers ({exc})") from exc


def _header(schema, path):
    """The PedNav header, read from schema.json as JSON text (nothing constructed), format and version checked."""
    root = schema.get("content") if isinstance(schema, dict) and schema.get("__loader__") == "DictNode" else None
    try:
        if set(root) != {"header", "pipeline"} or root["header"].get("__loader__") != "JsonNode":
            raise KeyError("header")
        header = json.loads(json.loads(root["header"]["content"]))
        if not isinstance(header, dict):
            raise TypeError("the header is not a JSON object")
    except (TypeError, KeyError, ValueError, AttributeError) as exc:
        raise InputError(f"{path}: not a PedNav motion model (no header/pipeline)") from exc
    if header.get("format") != FORMAT or header.get("version") != FORMAT_VERSION:
        raise InputError(f"{path}: format {header.get('format')} v{header.get('version')}, expected {FORMAT} "
                         f"v{FORMAT_VERSION}")
    return header


def _checked_definition(header, definition, path):
    """The stored feature definition and classes, refused unless they match the code's."""
    try:
        stored = FeatureDefinition.from_dict(header["definition"])
        code = (definition or FeatureDefinition()).for_channels(stored.channels)
        classes = [str(c) for c in header["classes"]]
        missing = [k for k in ("mean_durations", "windows") if not isinstance(header.get(k), dict)]
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{path}: the model header is malformed ({type(exc).__name__}: {exc})") from exc
    if missing:
        raise InputError(f"{path}: the model header has no {' / '.join(missing)}")
    if stored != code:
        diff = [k for k, v in stored.to_dict().items() if code.to_dict()[k] != v]
        raise InputError(f"{path}: the model's feature definition differs from this code's in {', '.join(diff)}; "
                         "retrain it with pednav:trainmotionmodel")
    if any(c not in CLASSES for c in classes):
        raise InputError(f"{path}: the model's classes {classes} differ from this code's {list(CLASSES)}")
    return stored, classes


def _construct(entries, trusted, path):
    """skops builds the audited objects from an archive re-packed from the entries read (stored, nothing else)."""
    import skops.io as sio

    buffer = BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        for name, data in entries.items():
            archive.writestr(name, data)
    try:
        return sio.loads(buffer.getvalue(), trusted=sorted(trusted))
    except Exception as exc:  # noqa: BLE001 - any failure of an audited file is a damaged file
        raise InputError(f"{path}: the model file could not be read ({type(exc).__name__}: {exc})") from exc
