"""Motion recognition (thesis §IV.3–IV.4, §VI.1) and online POI detection (§IV.4.6, §V.3.5).

Classes are those of Table 4; POI types those of Table 5."""

CLASSES = ("Co", "US", "DS", "NW", "Static", "EU", "ED", "Do_Entry", "Do_Exit")

#: Classes merged for the second line of each thesis table (they name the same POI type).
MERGED = {"Do_Entry": "Do", "Do_Exit": "Do", "EU": "E", "ED": "E"}

#: Feature selectors and classifiers of a motion model (§IV.3.2), named here so that listing them imports no
#: scikit-learn (core.motion.selection and core.motion.classifiers implement them).
SELECTOR_NAMES = ("PCA", "FS", "MI")
CLASSIFIER_NAMES = ("RF", "NN", "SVM")

#: POI types of Table 5.
POI_TYPES = ("Co", "US", "DS", "E", "Do")

#: A class that names a POI directly (Figure 56, thin arrows).  Static gives no update.
CLASS_TO_POI = {"Co": "Co", "EU": "E", "ED": "E", "Do_Entry": "Do", "Do_Exit": "Do"}

#: Two-class sequences (previous regime, new regime) that name a POI (Figure 56, "+" signs):
#: NW then US = bottom of stairs, US then NW = top, NW then DS = top, DS then NW = bottom.
SEQUENCE_TO_POI = {("NW", "US"): "DS", ("US", "NW"): "US", ("NW", "DS"): "US", ("DS", "NW"): "DS"}
