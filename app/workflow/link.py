"""The probe link as the wizard sees it: one FrameSource polled on the Qt thread, its state,
and its counters (frames lost by sequence gaps, sentences the parser rejected) in the log.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QCoreApplication, QObject, QTimer, Signal

from ..probe.frames import Frame, LinkState
from ..probe.protocol import ProtocolCounters, SequenceTracker

log = logging.getLogger(__name__)

# the parser's rejection counters are looked at (and logged) at most this often
REJECTION_LOG_INTERVAL_S = 1.0


def link_state_text(state: str) -> str:
    """A link state in the operator's words (and language)."""
    names = {
        "connecting": QCoreApplication.translate("Link", "connecting"),
        "streaming": QCoreApplication.translate("Link", "streaming"),
        "stalled": QCoreApplication.translate("Link", "stalled (no frames)"),
        "disconnected": QCoreApplication.translate("Link", "disconnected"),
        "reconnecting": QCoreApplication.translate("Link", "reconnecting"),
        "closed": QCoreApplication.translate("Link", "closed"),
    }
    return names.get(state, state)


class LinkMonitor(QObject):
    """Owns the source: starts it, polls it on a timer, says when its state changes."""

    stateChanged = Signal(str)
    logMessage = Signal(str)

    def __init__(
        self, on_frames: Callable[[list[Frame]], None], drain_ms: int = 20, parent: QObject | None = None
    ) -> None:
        super().__init__(parent)
        self._on_frames = on_frames
        self.source: Any = None
        self.stand_operator: Any = None
        self.state = LinkState.CLOSED
        self.counters = ProtocolCounters()  # what this consumer saw: sequence gaps
        self._seq = SequenceTracker()
        self._rejected: dict[str, int] = {}
        self._overflow = 0
        self._last_stats_t = 0.0
        self._timer = QTimer(self)
        self._timer.setInterval(drain_ms)
        self._timer.timeout.connect(self.drain)

    @property
    def ok(self) -> bool:
        return self.state == LinkState.STREAMING

    @property
    def probe_serial(self) -> str | None:
        """The serial the probe on the link reports, where its source can tell (the
        simulator); None for a protocol that carries none (INC ASCII v1 on a port)."""
        serial = getattr(self.source, "probe_serial", None)
        return None if serial is None else str(serial)

    @property
    def dropped_frames(self) -> int:
        return self.counters.lost

    def attach(self, source: Any, *, stand_operator: Any = None, timer: bool = True) -> None:
        """Use a FrameSource (started here); the timer polls it on this thread."""
        self.detach()
        self.source = source
        self.stand_operator = stand_operator
        source.start()
        self.logMessage.emit(QCoreApplication.translate("Workflow", "Probe link opened."))
        self.update_state()
        if timer:
            self._timer.start()

    def detach(self) -> None:
        self._timer.stop()
        if self.source is not None:
            self.source.stop()
            self.logMessage.emit(QCoreApplication.translate("Workflow", "Probe link closed."))
        self.source = None
        self.stand_operator = None
        self._seq.reset()
        self.update_state()

    def update_state(self) -> None:
        st = LinkState(self.source.state if self.source is not None else LinkState.CLOSED)
        if st != self.state:
            old, self.state = self.state, st
            log.info("probe link %s -> %s", old.value, st.value)
            self.logMessage.emit(
                QCoreApplication.translate("Workflow", "Probe link: {0} → {1}").format(
                    link_state_text(old.value), link_state_text(st.value)
                )
            )
            self.stateChanged.emit(st.value)

    def drain(self) -> int:
        """Poll the source once (the timer's slot); returns the number of frames taken."""
        if self.source is None:
            return 0
        frames = self.source.poll()
        self.update_state()
        if frames:
            self._on_frames(frames)
        self._log_rejections()
        return len(frames)

    def count_gaps(self, frames: list[Frame]) -> None:
        """Frames lost between these and the ones before (sequence gaps), into the log."""
        for f in frames:
            lost = self._seq.update(f.seq, self.counters)
            if lost:
                self.logMessage.emit(
                    QCoreApplication.translate("Workflow", "{0} frame(s) dropped before #{1}.").format(lost, f.seq)
                )

    def _log_rejections(self) -> None:
        """Once a second at most: sentences the link's parser rejected since the last look."""
        now = time.monotonic()
        stats = getattr(self.source, "stats", None)
        if stats is None or now - self._last_stats_t < REJECTION_LOG_INTERVAL_S:
            return
        self._last_stats_t = now
        try:
            st = stats()
            rej = dict(st.get("rejected", {}))
            overflow = int(st.get("overflow", 0))
        except Exception:  # a link without counters still streams; say so once in the log file
            log.exception("the link's counters could not be read")
            return
        new = {k: v - self._rejected.get(k, 0) for k, v in rej.items() if v > self._rejected.get(k, 0)}
        self._rejected = rej
        if overflow > self._overflow:  # the link's bounded queue dropped its oldest frames
            self.logMessage.emit(
                QCoreApplication.translate(
                    "Workflow", "{0} frame(s) dropped: the program fell behind the probe."
                ).format(overflow - self._overflow)
            )
            self._overflow = overflow
        if new:
            detail = ", ".join(f"{k} {v}" for k, v in sorted(new.items()))
            self.logMessage.emit(
                QCoreApplication.translate("Workflow", "{0} sentence(s) rejected ({1}).").format(
                    sum(new.values()), detail
                )
            )
