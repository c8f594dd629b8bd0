"""Motion recognition (thesis §IV.3–IV.4, §VI.1) and online POI detection (§IV.4.6, §V.3.5).

Classes are those of Table 4; POI types those of Table 5 (both declared in :mod:`pednav.core.vocabulary`)."""

from ..vocabulary import CLASS_TO_POI, CLASSES, MERGED, POI_TYPES

__all__ = ["CLASSES", "CLASS_TO_POI", "CLASSIFIER_NAMES", "MERGED", "POI_TYPES", "SELECTOR_NAMES", "SEQUENCE_TO_POI"]

#: Feature selectors and classifiers of a motion model (§IV.3.2), named here so that listing them imports no
#: scikit-learn (core.motion.selection and core.motion.classifiers implement them).
SELECTOR_NAMES = ("PCA", "FS", "MI")
CLASSIFIER_NAMES = ("RF", "NN", "SVM")

#: Two-class sequences (previous regime, new regime) that name a POI (Figure 56, "+" signs):
#: NW then US = bottom of stairs, US then NW = top, NW then DS = top, DS then NW = bottom.
SEQUENCE_TO_POI = {("NW", "US"): "DS", ("US", "NW"): "US", ("NW", "DS"): "US", ("DS", "NW"): "DS"}
