"""Live readout helpers: a ring buffer for the plots and a rough attitude before calibration.

Before a calibration exists the raw triads are only normalised (counts are taken as
proportional to the projections). That is a few degrees off — enough to tell the operator
where the probe points and to check a position, never used for results.
"""

from __future__ import annotations

import numpy as np

from ..core import angles as ang


class RingBuffer:
    """Fixed-capacity row buffer; the live plots read a chronological copy on their timer."""

    def __init__(self, capacity: int, width: int) -> None:
        if capacity < 1:
            raise ValueError("capacity must be at least 1")
        self._data = np.zeros((capacity, width))
        self._next = 0
        self._count = 0

    @property
    def capacity(self) -> int:
        return self._data.shape[0]

    def __len__(self) -> int:
        return self._count

    def extend(self, rows: np.ndarray) -> None:
        rows = np.asarray(rows, float).reshape(-1, self._data.shape[1])
        if len(rows) >= self.capacity:
            self._data[:] = rows[-self.capacity:]
            self._next, self._count = 0, self.capacity
            return
        end = self._next + len(rows)
        if end <= self.capacity:
            self._data[self._next:end] = rows
        else:
            k = self.capacity - self._next
            self._data[self._next:] = rows[:k]
            self._data[:end - self.capacity] = rows[k:]
        self._next = end % self.capacity
        self._count = min(self.capacity, self._count + len(rows))

    def view(self) -> np.ndarray:
        """The rows, oldest first (a copy)."""
        if self._count < self.capacity:
            return self._data[:self._count].copy()
        return np.concatenate([self._data[self._next:], self._data[:self._next]])

    def clear(self) -> None:
        self._next = self._count = 0


def rough_vectors(raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit gravity and field directions (…, 3) from raw counts (…, 6), uncalibrated."""
    raw = np.asarray(raw, float)
    a, f = raw[..., :3], raw[..., 3:6]
    na = np.linalg.norm(a, axis=-1, keepdims=True)
    nf = np.linalg.norm(f, axis=-1, keepdims=True)
    return a / np.where(na > 0, na, 1.0), f / np.where(nf > 0, nf, 1.0)


def rough_attitude(raw: np.ndarray) -> tuple[float, float, float]:
    """(zenith, magnetic azimuth, toolface) in degrees from one raw frame, uncalibrated."""
    g, b = rough_vectors(np.asarray(raw, float).reshape(6))
    return float(ang.inclination(g)), float(ang.azimuth(g, b)), float(ang.toolface(g))
