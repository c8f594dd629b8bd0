"""pednav:trainmotionmodel – train a motion-recognition model and write its evaluation report."""

from pathlib import Path

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ...core.errors import InputError
from ...core.motion import CLASSIFIER_NAMES, SELECTOR_NAMES
from ...core.motion.datasets import GROUPINGS, load_many
from ...core.sizes import check_tree_count
from ..base import PedNavAlgorithm, progress_callback

GROUPING_NAMES = ["auto", *GROUPINGS]
CLASSIFIER_OPTIONS = [*CLASSIFIER_NAMES, "auto"]  # auto last: scripts that pass an index keep their classifier


class TrainMotionModel(PedNavAlgorithm):
    TRAINING = "TRAINING"
    VALIDATION = "VALIDATION"
    LABELS = "LABELS"
    HOLDOUT = "HOLDOUT"
    SELECTOR = "SELECTOR"
    CLASSIFIER = "CLASSIFIER"
    CHANNELS = "CHANNELS"
    TREES = "TREES"
    SEED = "SEED"
    EVALUATE_ALL = "EVALUATE_ALL"
    GROUPING = "GROUPING"
    PRESSURE_OFFSET_HPA = "PRESSURE_OFFSET_HPA"
    ONLINE_LENGTHS = "ONLINE_LENGTHS"
    MIRROR = "MIRROR"
    OUTPUT_MODEL = "OUTPUT_MODEL"
    OUTPUT_REPORT = "OUTPUT_REPORT"

    ALG_ID = "trainmotionmodel"
    DISPLAY_NAME = "Train motion model"
    GROUP = "Motion recognition"
    GROUP_ID = "motion"
    TAGS = ("classification", "random forest", "svm", "neural network", "feature selection", "poi")
    DOES = ("Trains the model that recognises motions (corners, stairs, lifts, doors, walking, standing) for POI "
            "detection and the POI resets of a replay, and scores it.")
    GIVE = (
        "Training data: paths separated by ';': the iPhone CoreMotion or Galaxy HAR set folders, or trace "
        "files/folders (labels from the Labels CSV, else the simulator's, else derived from their reference as "
        "Label motion segments does).",
        "Validation data (optional): the same, unseen in training; else the held-out fraction of the training "
        "groups.",
        "Labels CSV (optional): trace_id,t_start,t_end,class.",
        "Feature selection / Classifier: default FS and auto (SVM with a barometer in every trace, else RF).",
        "Channels (optional): names such as Vert, Step, Turn, Acc, Mag, Pres (docs/motion.md; a trace lacking one is "
        "left out); empty: the physical ones (+ Mag, Grad_Mag) with a barometer in every trace, else the thesis's; "
        "table6: the thesis's (never zero-filled).",
        "Evaluate every combination: also score every other selector × classifier.",
        "Cross-validation grouping: what every fold holds out whole (phone, user, day or recording); auto "
        "(default): the coarsest with ≥ 3 groups in which every class occurs in ≥ 2.",
    )
    GET = (
        "Model file: a skops file (pipeline, feature definition, classes, channels), loaded with a type allow-list, "
        "never as a plain pickle.",
        "Evaluation report: HTML with, per selector × classifier, sensitivity and precision per class (and "
        "Do_Entry+Do_Exit, EU+ED merged) in cross-validation and validation, the grouping, overall accuracy (OA) "
        "per fold, geometric macro-means, confusion matrices. Simulated traces are marked.",
    )
    NOTES = ("Advanced: Pressure offset per trace (± 40 hPa), Train at every online window length and Mirror up "
             "and down (on) train for online use on unseen data (see Method); 0 / off and CHANNELS=table6: the "
             "thesis's offline tables.",)
    METHOD = (
        "Thesis §IV.3–IV.4, §VI.1. Per window: the physical channels' descriptors (default, below) or, with "
        "CHANNELS=table6, 8 signal channels (Table 6) × 10 descriptors (Table 8); constant and duplicate columns "
        "dropped, standardised, selected by PCA, Fisher score or mutual information, classified "
        "by Random Forest (TREES trees, 2/3 of the features per split), a neural network (one hidden layer of 20) "
        "or an SVM. Geometric macro-means: E. 62–63. Cross-validation: leave-one-group-out up to 10 groups, else 10 "
        "grouped folds; groups as the data says them (iPhone set: day; Galaxy set: user; other traces: their "
        "recording day and the phone their header names), a trace that does not say the chosen key being grouped "
        "by its next finer one, so that a recording is never split. Online window lengths: every class is also cut "
        "at the other online segmentation lengths (1.5 s and the mean corner and door durations), as POI detection "
        "and the POI resets segment the signal; without it a model tends to recognise a window's length rather "
        "than the motion. Pressure offset: each training trace's pressure is shifted by a seeded offset in ± this "
        "many hPa (default 40; 0: off), so that the absolute pressure (site altitude, weather) cannot tell one "
        "data set from another. Physical channels (default): Vert_Speed, the barometric vertical speed (m/s, a "
        "least-squares slope over 4 s centred on the window) and Vert_Dist, the height change over 8 s; Step_Freq, "
        "Step_Period, Step_Conc, the cadence (dominant frequency in 0.6–3.5 Hz), autocorrelation periodicity and "
        "spectral concentration of the high-passed acc norm over ≥ 3 s; Turn_Rate, Turn_Angle about the vertical: "
        "unchanged by the phone's axes and gains; the centred spans look up to 3.25 s past a 1.5 s window. "
        "Mirror up and down (on): every training trace with a barometer is also trained on mirrored "
        "(pressure flipped about its mean, US↔DS, EU↔ED), so a class seen one way only is learnt both ways; the "
        "copies are never tested. Classifier auto: the SVM on the physical channels (with Mag, Grad_Mag where every "
        "trace has a magnetometer) when every training trace has a barometer, else the RF on Table 6's channels: "
        "the pairs that win leave-one-phone-out and leave-one-dataset-out validation with and without a barometer "
        "(docs/motion.md, Physical channels); FS-RF on Table 6 was the default before."
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterString(self.TRAINING, self.tr("Training data (paths, ';')")))
        self.addParameter(QgsProcessingParameterString(self.VALIDATION, self.tr("Validation data (paths, ';')"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterFile(self.LABELS, self.tr("Labels CSV"), extension="csv",
                                                     optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.HOLDOUT, self.tr("Held-out fraction (no validation)"),
                                                       QgsProcessingParameterNumber.Double, 0.3, minValue=0.05,
                                                       maxValue=0.8))
        self.addParameter(QgsProcessingParameterEnum(self.SELECTOR, self.tr("Feature selection"), SELECTOR_NAMES,
                                                     defaultValue=SELECTOR_NAMES.index("FS")))
        self.addParameter(QgsProcessingParameterEnum(self.CLASSIFIER, self.tr("Classifier"), CLASSIFIER_OPTIONS,
                                                     defaultValue=CLASSIFIER_OPTIONS.index("auto")))
        self.addParameter(QgsProcessingParameterString(self.CHANNELS, self.tr("Channels"), optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.TREES, self.tr("Random-forest trees"),
                                                       QgsProcessingParameterNumber.Integer, 500, minValue=1))
        self.addParameter(QgsProcessingParameterNumber(self.SEED, self.tr("Seed"),
                                                       QgsProcessingParameterNumber.Integer, 0, minValue=0))
        self.addParameter(QgsProcessingParameterBoolean(self.EVALUATE_ALL, self.tr("Evaluate every combination"),
                                                        True))
        self.addParameter(QgsProcessingParameterEnum(self.GROUPING, self.tr("Cross-validation grouping"),
                                                     GROUPING_NAMES, defaultValue=0))
        offset = QgsProcessingParameterNumber(self.PRESSURE_OFFSET_HPA, self.tr("Pressure offset per trace (± hPa)"),
                                              QgsProcessingParameterNumber.Double, 40.0, minValue=0.0)
        online = QgsProcessingParameterBoolean(self.ONLINE_LENGTHS, self.tr("Train at every online window length"),
                                               True)
        mirror = QgsProcessingParameterBoolean(self.MIRROR, self.tr("Mirror up and down"), True)
        for p in (offset, online, mirror):
            p.setFlags(p.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
            self.addParameter(p)
        self.addParameter(QgsProcessingParameterFileDestination(self.OUTPUT_MODEL, self.tr("Model file"),
                                                                self.tr("skops models (*.skops)")))
        self.addParameter(QgsProcessingParameterFileDestination(self.OUTPUT_REPORT, self.tr("Evaluation report"),
                                                                self.tr("HTML files (*.html)")))

    def process(self, parameters, context, feedback):
        from ...core.motion.model import save_model  # scikit-learn and skops: imported when a model is trained
        from ...core.motion.training import default_recipe, split_unseen, train_model

        check_tree_count(self.parameterAsDouble(parameters, self.TREES, context))  # before any data is read
        labels = self.parameterAsFile(parameters, self.LABELS, context) or None
        train, notes = load_many(self.parameterAsString(parameters, self.TRAINING, context), labels)
        if not train:
            raise InputError("no labelled trace in TRAINING", field="TRAINING")
        val_text = self.parameterAsString(parameters, self.VALIDATION, context)
        seed = self.parameterAsInt(parameters, self.SEED, context)
        if val_text.strip():
            validation, more = load_many(val_text, labels)
            notes += more
        else:
            train, validation = split_unseen(train, self.parameterAsDouble(parameters, self.HOLDOUT, context), seed,
                                             GROUPING_NAMES[self.parameterAsEnum(parameters, self.GROUPING, context)])
            notes.append(f"validation: held out groups {sorted({lt.group for lt in validation})}")
        for n in notes:
            feedback.pushInfo(n)
        selector = SELECTOR_NAMES[self.parameterAsEnum(parameters, self.SELECTOR, context)]
        classifier = CLASSIFIER_OPTIONS[self.parameterAsEnum(parameters, self.CLASSIFIER, context)]
        channels = [c.strip() for c in self.parameterAsString(parameters, self.CHANNELS, context).split(",")
                    if c.strip()] or None
        channels, default_channels, auto_classifier, recipe = default_recipe(train, channels)
        if classifier == "auto":
            classifier = auto_classifier
            recipe += f"; classifier auto: {classifier}"
        feedback.pushInfo(recipe)
        every = self.parameterAsBool(parameters, self.EVALUATE_ALL, context)
        model, evaluations, S, V, report = train_model(
            train, validation, selector, classifier, channels, selectors=None if every else [selector],
            classifiers=None if every else [classifier], seed=seed,
            n_trees=self.parameterAsInt(parameters, self.TREES, context), progress=progress_callback(feedback, 0, 95),
            pressure_offset_hpa=self.parameterAsDouble(parameters, self.PRESSURE_OFFSET_HPA, context),
            online_lengths=self.parameterAsBool(parameters, self.ONLINE_LENGTHS, context),
            mirror=self.parameterAsBool(parameters, self.MIRROR, context), default_channels=default_channels,
            grouping=GROUPING_NAMES[self.parameterAsEnum(parameters, self.GROUPING, context)])
        feedback.pushInfo(f"cross-validation grouped by {model.meta['cv_grouping']} ({model.meta['cv_groups']} "
                          "groups)")
        for ev in evaluations:
            if ev.folds:
                lo, hi = ev.fold_spread()
                feedback.pushInfo(f"{ev.selector}-{ev.classifier}: CV OA {100 * ev.cv['classes'].oa:.2f} % over "
                                  f"{len(ev.folds)} folds (fold OA {100 * lo:.1f}–{100 * hi:.1f} %)")
            if ev.validation:
                s, m = ev.validation["classes"], ev.validation["merged"]
                feedback.pushInfo(f"{ev.selector}-{ev.classifier}: validation OA {100 * s.oa:.2f} %, merged "
                                  f"{100 * m.oa:.2f} % ({s.n} windows)")
        if S.simulated.any():
            feedback.pushWarning(f"{int(S.simulated.sum())} of {len(S)} training windows are SIMULATED")
        model_path = self.parameterAsFileOutput(parameters, self.OUTPUT_MODEL, context)
        save_model(model, model_path)
        report_path = self.parameterAsFileOutput(parameters, self.OUTPUT_REPORT, context)
        Path(report_path).write_text(report, encoding="utf-8")
        feedback.setProgress(100)
        return {self.OUTPUT_MODEL: model_path, self.OUTPUT_REPORT: report_path}
