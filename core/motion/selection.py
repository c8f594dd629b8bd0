"""Feature selection (§IV.3.3, §VI.1.1) as scikit-learn selectors, so that a fitted
pipeline carries its own selection into the model file."""

import numpy as np
from sklearn.base import BaseEstimator
from sklearn.feature_selection import SelectorMixin, mutual_info_classif
from sklearn.utils.validation import check_is_fitted

from . import SELECTOR_NAMES


class DropConstantDuplicates(SelectorMixin, BaseEstimator):
    """Drop constant columns and exact duplicates of an earlier column (§VI.1.1), e.g.
    Max = MaxABS of a positive signal, or the window duration repeated per channel."""

    def __init__(self, rtol=1e-9):
        self.rtol = rtol

    def fit(self, X, y=None):
        X = np.asarray(X, dtype=float)
        scale = np.maximum(np.abs(X).max(axis=0), 1e-300)
        keep = np.ptp(X, axis=0) > self.rtol * scale
        for j in np.flatnonzero(keep):  # p ≤ 80 columns: a short loop over columns, not samples
            earlier = np.flatnonzero(keep[:j])
            if len(earlier) and np.any(np.all(np.abs(X[:, earlier] - X[:, [j]]) <= self.rtol * scale[j], axis=0)):
                keep[j] = False
        self.support_ = keep
        self.n_features_in_ = X.shape[1]
        return self

    def _get_support_mask(self):
        check_is_fitted(self, "support_")
        return self.support_


class PCASelector(SelectorMixin, BaseEstimator):
    """PCA selection: keep the components explaining ``variance`` of the (standardised)
    data, keep the features whose squared correlation with one of them reaches
    ``loading_threshold`` (Figures 82–84), then prune features correlated above
    ``max_correlation`` with a better-represented one (Pearson, Figure 85)."""

    def __init__(self, variance=0.8, loading_threshold=0.5, max_correlation=0.9):
        self.variance = variance
        self.loading_threshold = loading_threshold
        self.max_correlation = max_correlation

    def fit(self, X, y=None):
        X = np.asarray(X, dtype=float)
        Z = (X - X.mean(axis=0)) / np.where(X.std(axis=0) > 0, X.std(axis=0), 1.0)
        eigval, eigvec = np.linalg.eigh(np.cov(Z, rowvar=False))
        order = np.argsort(eigval)[::-1]
        eigval, eigvec = np.clip(eigval[order], 0, None), eigvec[:, order]
        n_pc = int(np.searchsorted(np.cumsum(eigval) / eigval.sum(), self.variance) + 1)
        cos2 = (eigvec[:, :n_pc] ** 2) * eigval[:n_pc]  # squared feature–component correlations
        quality = cos2.max(axis=1)
        candidates = np.flatnonzero(quality >= self.loading_threshold)
        corr = np.abs(np.corrcoef(Z, rowvar=False))
        kept = []
        for j in candidates[np.argsort(quality[candidates])[::-1]]:
            if all(corr[j, k] <= self.max_correlation for k in kept):
                kept.append(j)
        self.n_components_ = n_pc
        self.quality_ = quality
        self.support_ = np.zeros(X.shape[1], bool)
        self.support_[kept] = True
        self.n_features_in_ = X.shape[1]
        return self

    def _get_support_mask(self):
        check_is_fitted(self, "support_")
        return self.support_


def fisher_scores(X, y):
    """Fisher score per feature: between-class over within-class inertia with ω_k = n_k/n (E. 67–71)."""
    X = np.asarray(X, dtype=float)
    y = np.asarray(y)
    classes, inv = np.unique(y, return_inverse=True)
    w = np.bincount(inv) / len(y)
    means = np.vstack([X[inv == k].mean(axis=0) for k in range(len(classes))])
    within = np.vstack([X[inv == k].var(axis=0) for k in range(len(classes))])
    i_b = w @ (means - X.mean(axis=0)) ** 2
    i_w = w @ within
    return np.where(i_w > 0, i_b / np.where(i_w > 0, i_w, 1.0), np.where(i_b > 0, np.inf, 0.0))


class FisherSelector(SelectorMixin, BaseEstimator):
    """Keep the features whose Fisher score is above the median (§VI.1.1.2)."""

    def fit(self, X, y):
        self.scores_ = fisher_scores(X, y)
        self.support_ = self.scores_ > np.median(self.scores_)
        if not self.support_.any():
            self.support_ = self.scores_ >= np.median(self.scores_)
        self.n_features_in_ = np.asarray(X).shape[1]
        return self

    def _get_support_mask(self):
        check_is_fitted(self, "support_")
        return self.support_


class MutualInfoSelector(SelectorMixin, BaseEstimator):
    """Keep the ``m`` features of highest mutual information with the class (E. 72–73)."""

    def __init__(self, m=20, random_state=0):
        self.m = m
        self.random_state = random_state

    def fit(self, X, y):
        X = np.asarray(X, dtype=float)
        self.scores_ = mutual_info_classif(X, y, random_state=self.random_state)
        keep = np.argsort(self.scores_)[::-1][:min(self.m, X.shape[1])]
        self.support_ = np.zeros(X.shape[1], bool)
        self.support_[keep] = True
        self.n_features_in_ = X.shape[1]
        return self

    def _get_support_mask(self):
        check_is_fitted(self, "support_")
        return self.support_


SELECTORS = dict(zip(SELECTOR_NAMES, (PCASelector, FisherSelector, MutualInfoSelector)))


def make_selector(name, seed=0):
    if name == "MI":
        return MutualInfoSelector(random_state=seed)
    return SELECTORS[name]()
