"""The model-choice term of the uncertainty budget: what picking one of the candidates that
the cross-validation cannot tell apart does to the calibrated vectors.

Model selection (select.py) keeps the candidate with the lowest held-out residual RMS. A
candidate whose score is within the score's own standard error of the best one is not
worse on the data's evidence (the one-standard-error rule of Breiman et al. 1984, Hastie,
Tibshirani & Friedman, The Elements of Statistical Learning, §7.10, used here to say which
candidates are tied, not to pick one). Where the tied candidates map the same readings to
different vectors, which of them is right is not known: on the nonlinear family a degree 3
picked over a tied degree 4 left errors twice the tied one's, none of it in the fit's
scatter. The budget carries that difference as a bias of each axis: for each tied
candidate the RMS over the sphere of its vectors' difference from the chosen one's at the
same readings, the largest of them, taken as a standard uncertainty and spread evenly over
the three axes.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from ..model import Layout, apply_batch
from .select import Candidate


def tied(scores: Sequence[float], n_residuals: int) -> list[int]:
    """Indices of the candidates whose score is within one standard error of the best: the
    standard error of an RMS over n residuals is RMS/√(2n) (a normal residual's variance
    estimated from n values has a relative standard error of √(2/n), its root half that)."""
    s = np.asarray(scores, float)
    best = float(np.min(s))
    return [int(k) for k in np.flatnonzero(s <= best * (1.0 + 1.0 / np.sqrt(2.0 * max(n_residuals, 1))))]


def sphere(n: int = 200) -> NDArray[np.float64]:
    """n unit vectors spread evenly over the sphere (a Fibonacci lattice)."""
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = np.pi * (1.0 + np.sqrt(5.0)) * k
    r = np.sqrt(1.0 - z**2)
    out: NDArray[np.float64] = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    return out


def spread_variance(
    chosen: tuple[Layout, np.ndarray], others: Sequence[tuple[Layout, np.ndarray]], raw: np.ndarray
) -> float:
    """Per-axis variance (unit field²) of the vectors the tied candidates `others` (layout,
    triad parameters) give at the readings raw (N, 3), against the chosen candidate's: the
    largest mean squared difference over raw, over 3 (spread evenly over the axes)."""
    lay, p = chosen
    v = apply_batch(p, raw, lay)[0]
    worst = 0.0
    for lay_k, p_k in others:
        diff = apply_batch(p_k, raw, lay_k)[0] - v
        worst = max(worst, float(np.mean(np.sum(diff**2, axis=1))))
    return worst / 3.0


def triad_term(
    cands: Sequence[Candidate],
    scores: Sequence[float],
    params: Sequence[np.ndarray],
    chosen: int,
    n_residuals: int,
    raw: np.ndarray,
) -> tuple[float, list[int]]:
    """(per-axis variance, the tied candidates' indices) for one triad: params[k] are the
    triad parameters of candidate k fitted to the same data, raw the readings to compare
    them at (the chosen calibration's readings of vectors over the sphere)."""
    ties = [k for k in tied(scores, n_residuals) if k != chosen]
    others = [(cands[k].layout, params[k]) for k in ties]
    return spread_variance((cands[chosen].layout, params[chosen]), others, raw), ties
