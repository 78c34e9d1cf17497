"""The live readout: a ring buffer for the plots and the attitude the capture page shows.

Before a calibration exists the attitude is the probe layer's rough one (each raw triad
normalised): a few degrees off — enough to tell the operator where the probe points,
never used for results.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.angles import in_azimuth_band
from ..probe.stability import nominal_angles

log = logging.getLogger(__name__)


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
            self._data[:] = rows[-self.capacity :]
            self._next, self._count = 0, self.capacity
            return
        end = self._next + len(rows)
        if end <= self.capacity:
            self._data[self._next : end] = rows
        else:
            k = self.capacity - self._next
            self._data[self._next :] = rows[:k]
            self._data[: end - self.capacity] = rows[k:]
        self._next = end % self.capacity
        self._count = min(self.capacity, self._count + len(rows))

    def view(self) -> np.ndarray:
        """The rows, oldest first (a copy)."""
        if self._count < self.capacity:
            return self._data[: self._count].copy()
        return np.concatenate([self._data[self._next :], self._data[: self._next]])

    def clear(self) -> None:
        self._next = self._count = 0


@dataclass
class LiveReadout:
    """What the capture page shows of the stream: attitude (rough until calibrated), temperature."""

    zenith_deg: float = float("nan")
    azimuth_deg: float = float("nan")
    toolface_deg: float = float("nan")
    calibrated: bool = False
    basis: str = ""  # "preliminary" (stage 1 solved), "full", "calibration" (the solve), "" rough
    temp_c: float | None = None
    frames: int = 0
    failed_once: bool = False

    @property
    def vertical(self) -> bool:
        """Azimuth and toolface mean nothing here (outside the band the solver uses them in)."""
        return not bool(in_azimuth_band(self.zenith_deg))

    def show(
        self, mean_raw: np.ndarray, calibration: Any = None, basis: str = "calibration", temp_c: float | None = None
    ) -> None:
        """Angles from the mean of the latest raw frames: calibrated when a calibration can,
        otherwise the probe layer's rough (normalised, uncalibrated) attitude. `basis` names
        the calibration (the preliminary one from stage 1, or a full one); temp_c, the frames'
        board temperature, is what its temperature terms (if any) correct for (None: at the
        calibration's reference temperature)."""
        if calibration is not None:
            try:
                inc, az, tf = calibration.angles(np.asarray(mean_raw, float).reshape(1, 6), temp_c)
                self.zenith_deg, self.azimuth_deg, self.toolface_deg = float(inc[0]), float(az[0]), float(tf[0])
                self.calibrated = True
                self.basis = basis
                return
            except Exception:  # a readout must never stop the stream; the log says why, once
                if not self.failed_once:
                    log.exception("the calibration could not turn the live frames into angles")
                self.failed_once = True
        z, a, t = nominal_angles(mean_raw)
        nan = float("nan")
        self.zenith_deg, self.azimuth_deg, self.toolface_deg = z, nan if a is None else a, nan if t is None else t
        self.calibrated = False
        self.basis = ""
