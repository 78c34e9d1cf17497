"""A rough fit of one stage-1 plane from raw accelerometer readings (issue 7 point 1).

In each stage-1 plane gravity turns in one plane of the tool frame (method.md, eq. 3–4).
Raw offsets, scale errors and misalignment are an affine map of it, which keeps points in
a plane in a plane: the raw readings of one plane's positions lie on an ellipse in a plane
of raw-count space, whatever the calibration turns out to be. A position set with the
wrong zenith in plane 0, or the wrong toolface mark in planes 1–2, puts its reading out of
that plane — by about the slip's angle. So once a few positions of a plane are in, the
bench can say which one is out of it, and by how much, before any calibration exists.

The plane is found by consensus (every triple of readings proposes one; the plane most
readings agree with wins, refitted to those), so a single slipped position — an extreme
point included — never tilts the plane it is judged against. Numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np
from numpy.typing import NDArray

#: readings that agree with a proposed plane lie within this angle of it (degrees): a clean
#: plane of any simulator family scatters by 0.02° at most, a slip of a few degrees is out
AGREE_DEG = 1.0
#: a plane is judged only with this many readings agreeing with it (a rough fit)
MIN_AGREEING = 4


@dataclass(frozen=True)
class PlaneFit:
    """The consensus plane of some raw accelerometer readings (raw counts)."""

    centre: NDArray[np.float64]  # (3,) a point of the plane: the agreeing readings' mean
    normal: NDArray[np.float64]  # (3,) unit normal
    radius: float  # the readings' mean distance from the centre, in the plane (~1 g)
    agreeing: tuple[int, ...]  # indices of the readings that agree with it

    def off_plane_deg(self, raw_accel: NDArray[np.float64]) -> NDArray[np.float64]:
        """Signed angle (degrees) by which each reading (n, 3) or (3,) lies out of the plane."""
        d = (np.atleast_2d(np.asarray(raw_accel, float)) - self.centre) @ self.normal
        return np.asarray(np.degrees(np.arcsin(np.clip(d / self.radius, -1.0, 1.0))), dtype=np.float64)


def _plane_through(points: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
    """Least-squares plane (centre, unit normal) through 3 or more points; None if degenerate."""
    centre = points.mean(axis=0)
    _, s, vt = np.linalg.svd(points - centre)
    if s[1] <= 1e-9 * max(s[0], 1e-300):
        return None
    return centre, vt[2]


def _radius(points: NDArray[np.float64], centre: NDArray[np.float64], normal: NDArray[np.float64]) -> float:
    rel = points - centre
    in_plane = rel - np.outer(rel @ normal, normal)
    return float(np.linalg.norm(in_plane, axis=1).mean())


def fit_plane(
    raw_accel: NDArray[np.float64], agree_deg: float = AGREE_DEG, min_agreeing: int = MIN_AGREEING
) -> PlaneFit | None:
    """The consensus plane of raw accelerometer readings (n, 3) of one stage-1 plane, or
    None while fewer than `min_agreeing` readings agree on one (too few in, or no consensus)."""
    pts = np.asarray(raw_accel, float).reshape(-1, 3)
    n = len(pts)
    if n < min_agreeing:
        return None
    best: tuple[int, float, tuple[int, ...]] | None = None
    for triple in combinations(range(n), 3):
        plane = _plane_through(pts[list(triple)])
        if plane is None:
            continue
        centre, normal = plane
        r = _radius(pts[list(triple)], centre, normal)
        if r <= 0:
            continue
        ang = np.degrees(np.arcsin(np.clip(np.abs((pts - centre) @ normal) / r, 0.0, 1.0)))
        agree = tuple(int(i) for i in np.flatnonzero(ang <= agree_deg))
        score = (len(agree), -float(np.sum(ang[list(agree)] ** 2)))
        if best is None or score > best[:2]:
            best = (score[0], score[1], agree)
    if best is None or best[0] < min_agreeing:
        return None
    agree = best[2]
    plane = _plane_through(pts[list(agree)])
    if plane is None:
        return None
    centre, normal = plane
    return PlaneFit(centre, normal, _radius(pts[list(agree)], centre, normal), agree)


__all__ = ["AGREE_DEG", "MIN_AGREEING", "PlaneFit", "fit_plane"]
