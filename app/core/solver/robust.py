"""A start that trusts no single stage-1 position (method.md note 9, issue 7 point 2).

The preliminary robust fit starts from the extreme points (eq. 1), so a grossly slipped
position — above all an extreme one — can pull the start far enough that the fit blames
its neighbours. Here every stage-1 position is left out in turn and the linear triad
(with the stand's terms) is fitted to the rest: with one slip, exactly one of these fits
is clean, and its residuals are far smaller than the others'. That consensus fit then
judges every position, the one it left out included, so the slipped position is named
whichever it is. 24 small fits cost a few tens of milliseconds.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..model import Layout, apply_batch
from ..results import GateFailure
from . import accel, gates, select
from .data import PLANE_AXES, SolveData

#: gross slips only: below this the flexible robust fit that follows finds them (a linear
#: model leaves up to ~2e-3 g of nonlinearity at the extremes of a strongly bent probe)
GROSS_FLOOR_G = 5e-3


@dataclass(frozen=True)
class Slip:
    """A stage-1 position that does not fit its plane, and how far off it looks."""

    pid: str
    plane: int
    out_of_plane_deg: float  # angle of gravity out of the rotation plane
    residual_g: float  # largest residual of the position (g)

    def failure(self) -> GateFailure:
        """The gate failure naming this position (plane 0: its zenith; planes 1, 2: the mark)."""
        return GateFailure.coded(
            "misplaced position",
            "slip_zenith" if self.plane == 0 else "slip_mark",
            (self.pid,),
            id=self.pid,
            plane=self.plane,
            out_deg=self.out_of_plane_deg,
            residual=self.residual_g,
        )


def out_of_plane_deg(g: np.ndarray, plane: int) -> float:
    """Angle between a calibrated gravity vector and its rotation plane."""
    perp = PLANE_AXES[plane][1]
    return float(np.degrees(np.arcsin(min(1.0, abs(g[perp]) / max(np.linalg.norm(g), 1e-12)))))


def consensus_fit(d: SolveData, cancel: Callable[[], bool] | None = None, x0: np.ndarray | None = None) -> np.ndarray:
    """The leave-one-out linear fit (accel.n_params) whose own residuals are smallest.

    x0: d's initial solution (accel.initial_solution) where the caller has it already."""
    cand = select.Candidate(Layout())
    if x0 is None:
        x0 = accel.initial_solution(d, cancel)
    best: tuple[float, np.ndarray] | None = None
    for k in np.flatnonzero(d.is_a):
        keep = np.ones(d.n, bool)
        keep[k] = False
        x, r, _ = select.fit_accel(d.subset(keep), cand, x0, cancel, max_nfev=40)
        rms = float(np.sqrt(np.mean(r**2)))
        if best is None or rms < best[0]:
            best = (rms, x)
    assert best is not None  # prepare() guarantees stage-1 positions
    return best[1]


def gross_slips(
    d: SolveData, tol: dict[str, Any], cancel: Callable[[], bool] | None = None, x0: np.ndarray | None = None
) -> list[Slip]:
    """Stage-1 positions the consensus fit cannot place in their plane, worst first (x0 as
    consensus_fit takes it)."""
    lay = Layout()
    x = consensus_fit(d, cancel, x0)
    r = accel.residuals(x[None], d, lay)[0]
    per = gates.per_position_max(accel.residual_labels(d), r)
    vals = np.array(list(per.values()))
    limit = max(GROSS_FLOOR_G, tol["outlier_sigma"] * gates.robust_sigma(np.concatenate([vals, -vals])))
    vec = apply_batch(accel.split(x, lay)[0], d.ra, lay)[0]
    out = []
    for i, pid in enumerate(d.ids):
        if d.stage[i] == "A" and per.get(pid, 0.0) > limit:
            out.append(Slip(pid, int(d.plane[i]), out_of_plane_deg(vec[i], int(d.plane[i])), per[pid]))
    return sorted(out, key=lambda s: -s.residual_g)
