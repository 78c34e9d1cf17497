"""The wizard's view of the probe layer's still detector, and the position check's warning.

"Capture now" must take a window that is already complete: the probe layer's detector
keeps the latest still run (`StabilityDetector.still_window`), so the wizard only adds
what it needs around it — the recent frames for a readout while the probe is not still,
and whether the probe has moved since the last capture (auto-capture takes each position
once). The check itself is the probe layer's; its warning is worded here, translated.
"""

from __future__ import annotations

import logging
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..probe.frames import Frame
from ..probe.stability import Capture, PositionCheck, StabilityDetector
from .text import translate

log = logging.getLogger(__name__)

# ax … fz, temp_c, t — the session's column order
ROW_WIDTH = 8
# frames shown as "the window" while the probe is not still (a replayed capture takes them)
UNSTEADY_FRAMES = 20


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
        self._det = StabilityDetector(
            window_s=self.config.window_s, capture_s=self.config.capture_s, **self.config.detector_options
        )
        self._captured_t: float | None = None  # the last capture's end, in frame time
        self._recent: deque[Frame] = deque()

    def reset(self) -> None:
        """Forget the window (after a link interruption the window starts again)."""
        self._det.reset()
        self._recent.clear()

    @property
    def still(self) -> bool:
        """A complete still window is ready."""
        return self._det.still_window() is not None

    @property
    def reason(self) -> str:
        return self._det.status.reason

    @property
    def moved_since_capture(self) -> bool:
        return self._captured_t is None or self._det.last_unsteady_t > self._captured_t

    def mark_captured(self) -> None:
        self._captured_t = self._recent[-1].t if self._recent else float("inf")

    @property
    def noise(self) -> np.ndarray | None:
        return self._det.noise

    def feed(self, frames: list[Frame]) -> bool:
        """Add frames in time order; returns whether a complete still window is ready."""
        self._det.feed(frames)
        self._recent.extend(frames)
        while self._recent and self._recent[0].t < self._recent[-1].t - self.config.keep_s:
            self._recent.popleft()
        return self.still

    def window(self) -> np.ndarray:
        """The capture window (still frames, last capture_s), or the latest frames when not still;
        (n, 8) in session column order."""
        cap = self._det.still_window()
        if cap is None:
            recent = tuple(self._recent)[-UNSTEADY_FRAMES:]
            if not recent:
                return np.zeros((0, ROW_WIDTH))
            cap = Capture(recent, self._det.status.noise, 0)
        return cap.samples()


def check_warning(check: PositionCheck, position_id: str = "") -> str:
    """A translated sentence saying what looks wrong ('' when nothing does): the position,
    and for each angle off what it reads, what was asked and by how much it is off."""
    if check.ok:
        return ""
    names = {
        "zenith": translate("Check", "zenith"),
        "toolface": translate("Check", "toolface"),
        "azimuth": translate("Check", "azimuth"),
    }
    parts = []
    for k, idx in (("zenith", 0), ("toolface", 2), ("azimuth", 1)):
        if any(p.startswith(k) for p in check.problems):
            part = translate("Check", "{0} reads ≈ {1:.0f}°, asked {2:.0f}°").format(
                names[k], float(check.measured[idx] or 0.0) % 360.0, check.expected[idx] % 360.0
            )
            err = check.errors.get(k)
            if err is not None:
                part += " " + translate("Check", "({0:+.1f}° off)").format(err)
            parts.append(part)
    off = check.errors.get("out_of_plane")
    if off is not None and any(p.startswith("out of plane") for p in check.problems):
        parts.append(
            translate(
                "Check",
                "gravity lies {0:.1f}° out of the plane of the other positions "
                "(check the zenith in plane 0, the toolface mark in planes 1–2)",
            ).format(abs(off))
        )
    if position_id:
        return translate("Check", "{0}: the probe is not at the asked attitude: {1}.").format(
            position_id, "; ".join(parts)
        )
    return translate("Check", "The probe is not at the asked attitude: {0}.").format("; ".join(parts))
