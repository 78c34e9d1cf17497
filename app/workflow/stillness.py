"""Still detection and the position check for the wizard, over the probe layer's.

app.probe.stability judges stillness per channel against that channel's own noise. The
wizard needs one thing more: "capture now" must take a window that is already complete.
So this adapter follows the detector frame by frame and keeps the frames since the probe
last became still; once they span `capture_s` the window is ready, and capture takes
the last `capture_s` of them — every one of them a frame whose whole preceding window was
still, exactly the probe layer's capture rule. The position check is the probe layer's;
the warning is worded here so that it can be translated.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np
from PySide6.QtCore import QCoreApplication

from ..core.plan import PlannedPosition
from ..probe.frames import Frame
from ..probe.stability import PositionCheck, StabilityDetector, position_check

# ax … fz, temp_c, t — the session's column order
ROW_WIDTH = 8


@dataclass
class StillConfig:
    # sliding window over which the probe layer judges stillness
    window_s: float = 1.0
    # still seconds a capture holds
    capture_s: float = 2.0
    # longest stretch of recent frames kept for the live readout
    keep_s: float = 10.0
    detector_options: dict = field(default_factory=dict)

    @property
    def settle_s(self) -> float:
        """From the end of a move until a capture window is ready."""
        return self.window_s + self.capture_s


class StillnessDetector:
    """Feeds the probe layer's detector; knows whether a complete still window is ready."""

    def __init__(self, config: StillConfig | None = None) -> None:
        self.config = config or StillConfig()
        self.reset(full=True)

    def reset(self, full: bool = False) -> None:
        """Forget the window (after a link interruption the window starts again)."""
        if full or not hasattr(self, "_det"):
            self._det = StabilityDetector(window_s=self.config.window_s, capture_s=self.config.capture_s,
                                          **self.config.detector_options)
            self.moved_since_capture = True
        else:
            self._det.reset()
        self._still_frames: list[Frame] = []
        self._recent: deque[Frame] = deque()
        self.still = False
        self.reason = ""

    def mark_captured(self) -> None:
        self.moved_since_capture = False

    @property
    def noise(self) -> np.ndarray | None:
        return self._det.noise

    def feed(self, frames: list[Frame]) -> bool:
        """Add frames in time order; returns whether a complete still window is ready."""
        for f in frames:
            st = self._det.feed(f)
            self._recent.append(f)
            if st.ready and st.still:
                self._still_frames.append(f)
            else:
                self._still_frames = []
                if st.ready:
                    self.moved_since_capture = True
            self.reason = st.reason
        while self._recent and self._recent[0].t < self._recent[-1].t - self.config.keep_s:
            self._recent.popleft()
        sf = self._still_frames
        cutoff = sf[-1].t - self.config.capture_s if sf else 0.0
        while len(sf) > 2 and sf[1].t <= cutoff:   # keep just one window's worth
            sf.pop(0)
        n = len(sf)
        self.still = n >= 2 and (sf[-1].t - sf[0].t) * n / (n - 1) >= self.config.capture_s - 1e-9
        return self.still

    @staticmethod
    def _rows(frames: list[Frame] | deque[Frame]) -> np.ndarray:
        if not frames:
            return np.zeros((0, ROW_WIDTH))
        return np.array([[*f.raw, np.nan if f.temp_c is None else f.temp_c, f.t] for f in frames], float)

    def window(self) -> np.ndarray:
        """The capture window (still frames, last capture_s), or the latest frames when not still;
        (n, 8) in session column order."""
        if self._still_frames:
            return self._rows(self._still_frames)
        return self._rows(list(self._recent)[-20:])

    def latest(self, n: int = 5) -> np.ndarray:
        return self._rows(list(self._recent)[-n:])


@dataclass
class CheckResult:
    """The probe layer's verdict plus what the wizard stores and shows."""

    ok: bool
    measured: tuple[float, float | None, float | None]
    expected: tuple[float, float, float]
    errors: dict
    problems: tuple[str, ...]

    def to_json(self) -> dict:
        def r(v: float | None) -> float | None:
            return None if v is None else round(float(v), 2)
        return {"ok": self.ok,
                "measured": {"zenith_deg": r(self.measured[0]), "azimuth_deg": r(self.measured[1]),
                             "toolface_deg": r(self.measured[2])},
                "errors_deg": {k: r(v) for k, v in self.errors.items()}}

    def warning(self) -> str:
        """A translated sentence saying what looks wrong ('' when nothing does)."""
        if self.ok:
            return ""
        translate = QCoreApplication.translate
        names = {"zenith": translate("Check", "zenith"), "toolface": translate("Check", "toolface"),
                 "azimuth": translate("Check", "azimuth")}
        parts = []
        for k, idx in (("zenith", 0), ("toolface", 2), ("azimuth", 1)):
            if any(p.startswith(k) for p in self.problems):
                parts.append(translate("Check", "{0} reads ≈ {1:.0f}°, asked {2:.0f}°").format(
                    names[k], float(self.measured[idx] or 0.0) % 360.0, self.expected[idx] % 360.0))
        return translate("Check", "The probe is not at the asked attitude: {0}.").format("; ".join(parts))


def check_position(mean_raw: np.ndarray, p: PlannedPosition) -> CheckResult:
    """Is the probe (roughly, uncalibrated) where the plan asked? The probe layer decides."""
    pc: PositionCheck = position_check(np.asarray(mean_raw, float).reshape(6), p)
    return CheckResult(ok=pc.ok, measured=pc.measured, expected=pc.expected, errors=dict(pc.errors),
                       problems=tuple(pc.problems))
