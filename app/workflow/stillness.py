"""Still detection and the position check, as the wizard uses them.

The probe is still when, over the last `window_s` seconds of frames, every channel's
spread is small against the size of its triad. The captured window is exactly those
frames. The position check compares the rough (uncalibrated) gravity and field directions
with what the planned attitude should give: gravity tightly (the operator lands a few
degrees off), the field loosely (Δα and the uncalibrated magnetometers are unknown).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import angles as ang
from ..core.plan import PlannedPosition
from ..probe.frames import Frame
from .live import angle_between, expected_vectors, rough_vectors

#: raw, temp_c, t — the session's column order
ROW_WIDTH = 8


@dataclass
class StillConfig:
    window_s: float = 2.0
    #: channel standard deviation over the window, relative to the triad's magnitude
    rel_std: float = 6e-4
    min_frames: int = 8
    capacity: int = 1024


class StillnessDetector:
    """Keeps the recent frames and says whether the last window is still."""

    def __init__(self, config: StillConfig | None = None) -> None:
        self.config = config or StillConfig()
        self._rows = np.zeros((self.config.capacity, ROW_WIDTH))
        self._n = 0
        self.still = False
        #: True once the probe has been seen moving since the last mark_captured()
        self.moved_since_capture = True

    def reset(self) -> None:
        """Forget the frames (after a link interruption the window starts again)."""
        self._n = 0
        self.still = False

    def mark_captured(self) -> None:
        self.moved_since_capture = False

    def feed(self, frames: list[Frame]) -> bool:
        """Add frames and re-evaluate; returns the new still flag."""
        if not frames:
            return self.still
        new = np.array([[*f.raw, np.nan if f.temp_c is None else f.temp_c, f.t] for f in frames], float)
        cap = self.config.capacity
        if len(new) >= cap:
            self._rows[:] = new[-cap:]
            self._n = cap
        else:
            if self._n + len(new) > cap:
                keep = cap - len(new)
                self._rows[:keep] = self._rows[self._n - keep:self._n]
                self._n = keep
            self._rows[self._n:self._n + len(new)] = new
            self._n += len(new)
        self.still = self._evaluate()
        if not self.still and self._n >= self.config.min_frames and self._moving():
            self.moved_since_capture = True
        return self.still

    def _window_rows(self) -> np.ndarray:
        rows = self._rows[:self._n]
        if not len(rows):
            return rows
        t_end = rows[-1, 7]
        first = int(np.searchsorted(rows[:, 7], t_end - self.config.window_s, side="left"))
        return rows[first:]

    def _spread_ok(self, rows: np.ndarray) -> bool:
        raw = rows[:, :6]
        mean = raw.mean(axis=0)
        sd = raw.std(axis=0)
        size = np.array([np.linalg.norm(mean[:3])] * 3 + [np.linalg.norm(mean[3:])] * 3)
        return bool(np.all(sd <= self.config.rel_std * np.maximum(size, 1.0)))

    def _evaluate(self) -> bool:
        rows = self._window_rows()
        if len(rows) < self.config.min_frames or rows[-1, 7] - rows[0, 7] < 0.9 * self.config.window_s:
            return False
        return self._spread_ok(rows)

    def _moving(self) -> bool:
        """The latest short stretch (a quarter window) is itself unsteady: real motion."""
        rows = self._rows[:self._n]
        t_end = rows[-1, 7]
        first = int(np.searchsorted(rows[:, 7], t_end - self.config.window_s / 4, side="left"))
        part = rows[first:]
        return len(part) >= 3 and not self._spread_ok(part)

    def window(self) -> np.ndarray:
        """The frames of the last window, (n, 8) in session column order."""
        return self._window_rows().copy()

    def latest(self, n: int = 5) -> np.ndarray:
        return self._rows[max(0, self._n - n):self._n].copy()


@dataclass
class CheckResult:
    ok: bool
    g_angle_deg: float
    b_angle_deg: float | None
    zenith_deg: float
    g_limit_deg: float
    b_limit_deg: float

    def to_json(self) -> dict:
        return {"gravity_angle_deg": round(self.g_angle_deg, 2),
                "field_angle_deg": None if self.b_angle_deg is None else round(self.b_angle_deg, 2),
                "ok": self.ok}


@dataclass
class CheckConfig:
    #: gravity direction: operator imprecision (a few degrees) plus uncalibrated accelerometers
    g_limit_deg: float = 12.0
    #: field direction: also the unknown Δα and uncalibrated magnetometers; catches a wrong limb
    b_limit_deg: float = 30.0
    check_field: bool = True


def check_position(mean_raw: np.ndarray, p: PlannedPosition, dip_deg: float | None,
                   config: CheckConfig | None = None) -> CheckResult:
    """Is the probe at (roughly) the planned attitude? Angles of g and b from the expected."""
    cfg = config or CheckConfig()
    g, b = rough_vectors(np.asarray(mean_raw, float).reshape(6))
    eg, eb = expected_vectors(p.zenith_deg, p.azimuth_deg, p.toolface_deg, 72.0 if dip_deg is None else dip_deg)
    ga = angle_between(g, eg)
    ba = angle_between(b, eb) if cfg.check_field and dip_deg is not None else None
    ok = ga <= cfg.g_limit_deg and (ba is None or ba <= cfg.b_limit_deg)
    return CheckResult(ok=ok, g_angle_deg=ga, b_angle_deg=ba, zenith_deg=float(ang.inclination(g)),
                       g_limit_deg=cfg.g_limit_deg, b_limit_deg=cfg.b_limit_deg)
