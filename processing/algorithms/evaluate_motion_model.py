"""pednav:evaluatemotionmodel – score a saved motion model on labelled traces."""

from pathlib import Path

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from ...core.errors import InputError
from ...core.feature_sets import Feature
from ...core.motion.datasets import load_many
from ...core.motion.model import load_model
from ...core.motion.samples import build_samples
from ..base import PedNavAlgorithm, write_features

TABLE_FIELDS = [("merged", bool), ("class", str), ("n_true", int), ("sensitivity", float), ("precision", float)]


class EvaluateMotionModel(PedNavAlgorithm):
    MODEL = "MODEL"
    INPUT = "INPUT"
    LABELS = "LABELS"
    OUTPUT_TABLE = "OUTPUT_TABLE"
    OUTPUT_REPORT = "OUTPUT_REPORT"

    ALG_ID = "evaluatemotionmodel"
    DISPLAY_NAME = "Evaluate motion model"
    GROUP = "Motion recognition"
    GROUP_ID = "motion"
    TAGS = ("classification", "validation", "confusion matrix", "accuracy")
    DOES = ("Scores a motion model from Train motion model on labelled traces, for instance traces it never saw in "
            "training: sensitivity and precision per class.")
    GIVE = (
        "Model file: the .skops model (refused when its feature definition or classes differ from this code's, or "
        "when it holds types outside the allow-list).",
        "Labelled data: paths separated by ';' (set folders or trace files, as for Train motion model); traces "
        "lacking a channel of the model are left out and reported.",
        "Labels CSV (optional).",
    )
    GET = (
        "Scores per class: one row per class (and per merged class: Do = Do_Entry+Do_Exit, E = EU+ED) with the "
        "number of true windows, sensitivity and precision (NULL where undefined). The log gives the overall "
        "accuracy (OA) and the geometric macro-means.",
        "Report (optional): HTML with the tables and the confusion matrix.",
    )
    METHOD = "Thesis §VI.1.2: the scores as the thesis reports them."

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(self.MODEL, self.tr("Model file"), extension="skops"))
        self.addParameter(QgsProcessingParameterString(self.INPUT, self.tr("Labelled data (paths, ';')")))
        self.addParameter(QgsProcessingParameterFile(self.LABELS, self.tr("Labels CSV"), extension="csv",
                                                     optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_TABLE, self.tr("Scores per class"),
                                                            QgsProcessing.TypeVector))
        self.addParameter(QgsProcessingParameterFileDestination(self.OUTPUT_REPORT, self.tr("Report"),
                                                                self.tr("HTML files (*.html)"), optional=True))

    def process(self, parameters, context, feedback):
        from ...core.motion.validation import evaluate_model, html_report  # scikit-learn: imported when used

        model = load_model(self.parameterAsFile(parameters, self.MODEL, context))
        labelled, notes = load_many(self.parameterAsString(parameters, self.INPUT, context),
                                    self.parameterAsFile(parameters, self.LABELS, context) or None)
        if not labelled:
            raise InputError("no labelled trace in INPUT", field="INPUT")
        samples = build_samples(labelled, model.channels, model.windows)
        unknown = sorted(set(samples.y) - set(model.classes))
        if unknown:
            feedback.pushWarning(f"classes {unknown} are not in the model ({model.classes}): they count as errors")
        ev = evaluate_model(model.pipeline, samples, model.meta.get("selector", ""), model.meta.get("classifier", ""))
        for n in notes + samples.notes:
            feedback.pushInfo(n)
        rows = []
        for merged in (False, True):
            s = ev.validation["merged" if merged else "classes"]
            cm = s.confusion
            for c in s.sensitivity:
                rows.append(Feature(len(rows), None, {"merged": merged, "class": c,
                                                      "n_true": int(cm[:, s.classes.index(c)].sum()),
                                                      "sensitivity": s.sensitivity[c], "precision": s.precision[c]}))
            feedback.pushInfo(f"{'merged' if merged else 'classes'}: OA {100 * s.oa:.2f} % on {s.n} windows, "
                              f"MAvG sensitivity {s.mavg_sensitivity}, precision {s.mavg_precision}")
        if samples.simulated.any():
            feedback.pushWarning(f"{int(samples.simulated.sum())} of {len(samples)} windows are SIMULATED")
        outputs = {self.OUTPUT_TABLE: write_features(self, parameters, self.OUTPUT_TABLE, context, rows,
                                                     TABLE_FIELDS, QgsWkbTypes.NoGeometry, None)}
        report = self.parameterAsFileOutput(parameters, self.OUTPUT_REPORT, context)
        if report:
            Path(report).write_text(html_report([ev], samples, None, notes + samples.notes,
                                                title="PedNav motion model: evaluation on labelled traces",
                                                train_title="Evaluated traces"), encoding="utf-8")
            outputs[self.OUTPUT_REPORT] = report
        return outputs
