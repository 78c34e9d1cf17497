"""Where each coefficient sits in a least-squares parameter vector: named slices, not indices.

A triad's block follows model.py (eq. 2 and 5): bias (3), scale (3), non-orthogonality
g0…g5 (6), then the nonlinearity coefficients (3 × terms), then the temperature
coefficients (3 × 0, 1 or 2). The magnetometer fit appends
the stand's azimuth offset Δα (eq. 6) and, in our solver, the dip δ; the coupled
refinement (method.md note 7) puts the accelerometer block first and the magnetometer
vector after it. `pack` and the slices are the only places that know the order.

Our accelerometer fit appends the stand's nuisance terms after the triad (accel.py:
three planes' levelling offsets and the error of the marks' 90°), and the magnetometer
fit, where the positions carry times, the field's drift rates before Δα and δ (mag.py).
Neither is part of the calibration; both are reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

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
        return slice(self.start + N_LINEAR, self.start + N_LINEAR + 3 * self.layout.n_terms)

    @property
    def temperature(self) -> slice:
        """The temperature coefficients (model.py): d bias/dT per axis, then d scale/dT / scale."""
        return slice(self.nonlinearity.stop, self.end)


#: the stand's terms: levelling offsets of planes 0, 1, 2 (g), then β, half the marks' 90° error (rad)
N_STAND = 4
#: the field's drift: Δα (°/h), δ (°/h), total field (units/h)
N_DRIFT = 3


@dataclass(frozen=True)
class AccelSlices:
    """The accelerometer fit's vector: the triad block, then the stand's terms (accel.py)."""

    triad: TriadSlices
    fits_stand: bool = True

    @classmethod
    def of(cls, layout: Layout, start: int = 0, fits_stand: bool = True) -> AccelSlices:
        return cls(TriadSlices(layout, start), fits_stand)

    @property
    def stand(self) -> slice:
        return slice(self.triad.end, self.end)

    @property
    def end(self) -> int:
        return self.triad.end + (N_STAND if self.fits_stand else 0)

    @property
    def all(self) -> slice:
        return slice(self.triad.start, self.end)

    @property
    def size(self) -> int:
        return self.end - self.triad.start


@dataclass(frozen=True)
class MagSlices:
    """The magnetometer fit's vector: the triad block, the drift (if fitted), Δα, δ (if fitted)."""

    triad: TriadSlices
    fits_dip: bool = True
    fits_drift: bool = False

    @classmethod
    def of(cls, layout: Layout, start: int = 0, fits_dip: bool = True, fits_drift: bool = False) -> MagSlices:
        return cls(TriadSlices(layout, start), fits_dip, fits_drift)

    @property
    def drift(self) -> slice:
        return slice(self.triad.end, self.triad.end + (N_DRIFT if self.fits_drift else 0))

    @property
    def dalpha(self) -> int:
        stop: int = self.drift.stop
        return stop

    @property
    def dip(self) -> int:
        if not self.fits_dip:
            raise AttributeError("this magnetometer vector carries no dip")
        return self.dalpha + 1

    @property
    def angles(self) -> slice:
        """Δα and δ together (both in degrees)."""
        return slice(self.dalpha, self.end)

    @property
    def size(self) -> int:
        return self.end - self.triad.start

    @property
    def end(self) -> int:
        return self.dalpha + (2 if self.fits_dip else 1)

    @staticmethod
    def angles_in(x: np.ndarray) -> slice:
        """Δα and δ of a magnetometer vector of any layout: they close every one."""
        return slice(len(x) - 2, len(x))

    def pack(
        self, triad: np.ndarray, dalpha: float, dip: float | None = None, drift: np.ndarray | None = None
    ) -> np.ndarray:
        tail = [dalpha] if not self.fits_dip else [dalpha, dip if dip is not None else np.nan]
        rates = np.zeros(N_DRIFT) if drift is None else np.asarray(drift, float)
        return np.concatenate([np.asarray(triad, float), rates if self.fits_drift else [], tail])


@dataclass(frozen=True)
class JointSlices:
    """The coupled refinement's vector: accelerometer block, then the magnetometer vector."""

    accel: AccelSlices
    mag: MagSlices

    @classmethod
    def of(cls, accel: Layout, mag: Layout, fits_stand: bool = False, fits_drift: bool = False) -> JointSlices:
        a = AccelSlices.of(accel, 0, fits_stand)
        return cls(a, MagSlices.of(mag, a.end, fits_drift=fits_drift))

    @property
    def size(self) -> int:
        return self.mag.end

    @property
    def mag_vector(self) -> slice:
        """The magnetometer vector (triad, drift, Δα, δ) within the joint one."""
        return slice(self.mag.triad.start, self.mag.end)

    @property
    def triads(self) -> np.ndarray:
        """Indices of both triads' coefficients, without the stand, drift, Δα, δ (covariance block)."""
        idx: NDArray[np.intp] = np.r_[self.accel.triad.all, self.mag.triad.all]
        return idx

    def pack(self, xa: np.ndarray, xm: np.ndarray) -> np.ndarray:
        """The joint vector from the accelerometer vector and the magnetometer vector."""
        return np.concatenate([xa, xm])
