"""Classifiers (§IV.3.2) in scikit-learn pipelines: drop constant/duplicate columns →
standardise → select → classify."""

from sklearn.ensemble import RandomForestClassifier
from sklearn.neural_network import MLPClassifier
from sklearn.pipeline import Pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC

from ..errors import InputError
from . import CLASSIFIER_NAMES as CLASSIFIERS
from .selection import SELECTORS, DropConstantDuplicates, make_selector


def make_classifier(name, seed=0, n_trees=500):
    """RF: 500 trees, 2/3 of the features per split; NN: one hidden layer of 20; SVM: library defaults."""
    if name == "RF":
        return RandomForestClassifier(n_estimators=n_trees, max_features=2 / 3, random_state=seed, n_jobs=1)
    if name == "NN":
        return MLPClassifier(hidden_layer_sizes=(20,), max_iter=2000, random_state=seed)
    if name == "SVM":
        return SVC()
    raise InputError(f"unknown classifier '{name}'; expected one of {', '.join(CLASSIFIERS)}")


def make_pipeline(selector, classifier, seed=0, n_trees=500):
    """The full pipeline for a selector (PCA / FS / MI) and a classifier (RF / NN / SVM)."""
    if selector not in SELECTORS:
        raise InputError(f"unknown selector '{selector}'; expected one of {', '.join(SELECTORS)}")
    return Pipeline([("clean", DropConstantDuplicates()), ("scale", StandardScaler()),
                     ("select", make_selector(selector, seed)),
                     ("classify", make_classifier(classifier, seed, n_trees))])
