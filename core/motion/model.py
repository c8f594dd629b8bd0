"""Motion model files: a fitted pipeline plus what it means, saved with skops.

Loading never unpickles arbitrary objects: every type in the file must be on an
allow-list (scikit-learn estimators used here, numpy, and PedNav's own
selectors); anything else is refused before loading.  A model whose feature
definition or classes differ from the code's is refused too."""

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import skops.io as sio

from ..errors import InputError
from . import CLASSES
from .features import DEFAULT_WINDOWS, FeatureDefinition
from .selection import DropConstantDuplicates, FisherSelector, MutualInfoSelector, PCASelector

FORMAT = "pednav-motion-model"
FORMAT_VERSION = 1


def _type_name(cls):
    return f"{cls.__module__}.{cls.__qualname__}"


#: Types a model file may contain beyond skops's own defaults.
ALLOWED_TYPES = frozenset(
    [_type_name(c) for c in (DropConstantDuplicates, FisherSelector, MutualInfoSelector, PCASelector)] + [
        "sklearn.pipeline.Pipeline", "sklearn.preprocessing._data.StandardScaler",
        "sklearn.ensemble._forest.RandomForestClassifier", "sklearn.tree._classes.DecisionTreeClassifier",
        "sklearn.tree._tree.Tree", "sklearn.neural_network._multilayer_perceptron.MLPClassifier",
        "sklearn.svm._classes.SVC", "sklearn.neural_network._stochastic_optimizers.AdamOptimizer",
        "sklearn.neural_network._stochastic_optimizers.SGDOptimizer", "sklearn.preprocessing._label.LabelBinarizer",
        "numpy.dtype", "numpy.ndarray", "numpy.float64", "numpy.int64", "numpy.bool_", "builtins.slice",
        "numpy.random._generator.Generator", "numpy.random._mt19937.MT19937", "numpy.random.mtrand.RandomState",
        "numpy.random._pcg64.PCG64", "builtins.object", "numpy.str_", "numpy.int32"])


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
    header = {"format": FORMAT, "version": FORMAT_VERSION, "definition": model.definition.to_dict(),
              "classes": list(model.classes), "mean_durations": model.mean_durations,
              "windows": model.windows, "meta": model.meta}
    sio.dump({"header": json.dumps(header), "pipeline": model.pipeline}, Path(path))


def load_model(path, definition=None):
    """Read a model file, refusing unknown types and a feature definition or classes
    that differ from the code's (``definition``: the code's, default FeatureDefinition())."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: model file not found")
    try:
        untrusted = sio.get_untrusted_types(file=path)
    except Exception as exc:  # noqa: BLE001 - any parse failure means "not a model file"
        raise InputError(f"{path}: not a skops model file ({exc})") from exc
    refused = sorted(set(untrusted) - ALLOWED_TYPES)
    if refused:
        raise InputError(f"{path}: refused to load: the file holds types outside the allow-list: "
                         f"{', '.join(refused[:8])}")
    obj = sio.load(path, trusted=sorted(untrusted))
    try:
        header = json.loads(obj["header"])
        pipeline = obj["pipeline"]
    except (TypeError, KeyError, ValueError) as exc:
        raise InputError(f"{path}: not a PedNav motion model (no header/pipeline)") from exc
    if header.get("format") != FORMAT or header.get("version") != FORMAT_VERSION:
        raise InputError(f"{path}: format {header.get('format')} v{header.get('version')}, expected {FORMAT} "
                         f"v{FORMAT_VERSION}")
    stored = FeatureDefinition.from_dict(header["definition"])
    code = (definition or FeatureDefinition()).for_channels(stored.channels)
    if stored != code:
        diff = [k for k, v in stored.to_dict().items() if code.to_dict()[k] != v]
        raise InputError(f"{path}: the model's feature definition differs from this code's in {', '.join(diff)}; "
                         "retrain it with pednav:trainmotionmodel")
    classes = list(header["classes"])
    unknown = [c for c in classes if c not in CLASSES]
    if unknown or sorted(getattr(pipeline, "classes_", [])) != sorted(classes):
        raise InputError(f"{path}: the model's classes {classes} differ from this code's {list(CLASSES)}")
    return MotionModel(pipeline, stored, classes, {k: float(v) for k, v in header["mean_durations"].items()},
                       {k: (None if v is None else float(v)) for k, v in header["windows"].items()},
                       header.get("meta", {}))
