"""The unit that flows from the probe layer to its consumers, and the interfaces around it.

Kept apart from any transport or protocol so the workflow controller, the GUI and the
headless replay depend on this small module only.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol


@dataclass(frozen=True, slots=True)
class Frame:
    """One decoded probe frame: raw ADC counts in probe channel order, plus metadata."""

    seq: int
    raw: tuple[int, int, int, int, int, int]  # ax, ay, az, fx, fy, fz
    temp_c: float | None
    t: float  # seconds: receipt time (time.monotonic) live, recorded time in replay


class LinkState(str, enum.Enum):
    CONNECTING = "connecting"
    STREAMING = "streaming"
    STALLED = "stalled"  # connected, but no frame for the stall timeout
    DISCONNECTED = "disconnected"
    RECONNECTING = "reconnecting"
    CLOSED = "closed"  # stopped by its owner


class FrameSource(Protocol):
    """Anything that yields frames: a serial link, the in-process simulator, a replay."""

    def start(self) -> None: ...
    def stop(self) -> None: ...  # joins every thread it started
    def poll(self, max_frames: int | None = None) -> list[Frame]: ...  # non-blocking drain
    @property
    def state(self) -> LinkState: ...
