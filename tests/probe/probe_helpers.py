"""Helpers shared by the probe tests (not fixtures)."""

from __future__ import annotations

import time
from collections.abc import Callable

from app.probe.frames import Frame


def wait_for(
    pred: Callable[[], bool], timeout: float = 10.0, poll: Callable[[], object] | None = None, step: float = 0.01
) -> bool:
    """Wait until pred() holds, calling poll() meanwhile (e.g. to drain a source)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if poll is not None:
            poll()
        if pred():
            return True
        time.sleep(step)
    return pred()


class Drain:
    """Collects what a source delivers, for wait_for(poll=...)."""

    def __init__(self, source) -> None:
        self.source = source
        self.frames: list[Frame] = []

    def __call__(self) -> None:
        self.frames.extend(self.source.poll(timeout=0.02))

    @property
    def seqs(self) -> list[int]:
        return [f.seq for f in self.frames]
