"""Where each coefficient sits in a least-squares parameter vector: named slices, not indices.

A triad's block follows model.py (eq. 2 and 5): bias (3), scale (3), non-orthogonality
g0…g5 (6), then the nonlinearity coefficients (3 × terms). The magnetometer fit appends
the stand's azimuth offset Δα (eq. 6) and, in our solver, the dip δ; the coupled
refinement (method.md note 7) puts the accelerometer block first and the magnetometer
vector after it. `pack` and the slices are the only places that know the order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model import N_LINEAR, Layout


@dataclass(frozen=True)
class TriadSlices:
    """One triad's coefficient block, starting at `start` in the vector."""

    layout: Layout
    start: int = 0

    @property
    def size(self) -> int:
        return self.layout.n_params

    @property
    def end(self) -> int:
        return self.start + self.size

    @property
    def all(self) -> slice:
        return slice(self.start, self.end)

    @property
    def bias(self) -> slice:
        return slice(self.start, self.start + 3)

    @property
    def scale(self) -> slice:
        return slice(self.start + 3, self.start + 6)

    @property
    def nonorthogonality(self) -> slice:
        return slice(self.start + 6, self.start + N_LINEAR)

    @property
    def linear(self) -> slice:
        return slice(self.start, self.start + N_LINEAR)

    @property
    def nonlinearity(self) -> slice:
        return slice(self.start + N_LINEAR, self.end)


@dataclass(frozen=True)
class MagSlices:
    """The magnetometer fit's vector: the triad block, then Δα, then δ (if fitted), degrees."""

    triad: TriadSlices
    fits_dip: bool = True

    @classmethod
    def of(cls, layout: Layout, start: int = 0, fits_dip: bool = True) -> MagSlices:
        return cls(TriadSlices(layout, start), fits_dip)

    @property
    def dalpha(self) -> int:
        return self.triad.end

    @property
    def dip(self) -> int:
        if not self.fits_dip:
            raise AttributeError("this magnetometer vector carries no dip")
        return self.triad.end + 1

    @property
    def angles(self) -> slice:
        """Δα and δ together (both in degrees)."""
        return slice(self.triad.end, self.end)

    @property
    def size(self) -> int:
        return self.end - self.triad.start

    @property
    def end(self) -> int:
        return self.triad.end + (2 if self.fits_dip else 1)

    @staticmethod
    def angles_in(x: np.ndarray) -> slice:
        """Δα and δ of a magnetometer vector of any layout: they close every one."""
        return slice(len(x) - 2, len(x))

    def pack(self, triad: np.ndarray, dalpha: float, dip: float | None = None) -> np.ndarray:
        tail = [dalpha] if not self.fits_dip else [dalpha, dip if dip is not None else np.nan]
        return np.concatenate([np.asarray(triad, float), tail])


@dataclass(frozen=True)
class JointSlices:
    """The coupled refinement's vector: accelerometer block, then the magnetometer vector."""

    accel: TriadSlices
    mag: MagSlices

    @classmethod
    def of(cls, accel: Layout, mag: Layout) -> JointSlices:
        return cls(TriadSlices(accel), MagSlices.of(mag, accel.n_params))

    @property
    def size(self) -> int:
        return self.mag.end

    @property
    def mag_vector(self) -> slice:
        """The magnetometer vector (triad, Δα, δ) within the joint one."""
        return slice(self.mag.triad.start, self.mag.end)

    @property
    def triads(self) -> np.ndarray:
        """Indices of both triads' coefficients, without Δα and δ (for the covariance block)."""
        return np.r_[self.accel.all, self.mag.triad.all]

    def pack(self, xa: np.ndarray, xm: np.ndarray) -> np.ndarray:
        """The joint vector from the accelerometer block and the magnetometer vector."""
        return np.concatenate([xa, xm])
