"""One runner for the wizard's background jobs (solve, export, bench calibration): one at a
time, each in a Worker thread, with its progress, result, failure or cancellation back by
signal. A job runs until its last signal has been delivered, not merely until its thread
has ended: a result still queued is never taken for the next job's.
"""

from __future__ import annotations

import logging

from PySide6.QtCore import QObject, Signal

from .worker import STOP_WAIT_S, JobFn, Worker

log = logging.getLogger(__name__)


class JobRunner(QObject):
    """Runs one named job at a time; signals carry the job's name."""

    progress = Signal(str, float, str)
    succeeded = Signal(str, object)
    failed = Signal(str, object)
    cancelled = Signal(str)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._worker: Worker | None = None
        self._delivered = True  # the current worker's last signal has been handled
        self.kind = ""

    def running(self, kind: str | None = None) -> bool:
        w = self._worker
        return w is not None and (w.isRunning() or not self._delivered) and (kind is None or kind == self.kind)

    def start(self, kind: str, fn: JobFn) -> bool:
        """Start `fn` in a worker; False (and nothing started) while another job runs."""
        if self.running():
            return False
        self._join()
        w = Worker(fn)
        # bound methods of this QObject: queued to its thread, never run on the worker's
        w.progress.connect(self._on_progress)
        w.succeeded.connect(self._on_succeeded)
        w.failed.connect(self._on_failed)
        w.cancelled.connect(self._on_cancelled)
        self._worker, self.kind, self._delivered = w, kind, False
        log.info("%s started", kind)
        w.start()
        return True

    def cancel(self) -> None:
        if self._worker is not None:
            self._worker.cancel()

    def _on_progress(self, fraction: float, message: str) -> None:
        self.progress.emit(self.kind, fraction, message)

    def _on_succeeded(self, result: object) -> None:
        self._join()
        self._delivered = True
        self.succeeded.emit(self.kind, result)

    def _on_failed(self, error: object) -> None:
        self._join()
        self._delivered = True
        self.failed.emit(self.kind, error)

    def _on_cancelled(self) -> None:
        self._join()
        self._delivered = True
        log.info("%s cancelled", self.kind)
        self.cancelled.emit(self.kind)

    def _join(self) -> None:
        """The worker has sent its last signal: wait (briefly) for its thread to end."""
        w = self._worker
        if w is not None and w.isRunning():
            w.wait(int(STOP_WAIT_S * 1000))

    def shutdown(self, timeout_s: float = STOP_WAIT_S) -> bool:
        """Cancel the running job and wait at most `timeout_s` for it; True when none is left."""
        w = self._worker
        return True if w is None else w.stop(timeout_s)
