"""One background job (solve, export) on its own QThread, with progress and a cancel flag.

The job function gets `progress(fraction, message)` and `cancel() -> bool`; its result,
error or cancellation comes back by signal, queued to the owner's thread, so no widget is
ever touched from the worker. Every started worker is registered until it has finished
and been joined, which is what the tests' no-thread-left fixture checks.
"""

from __future__ import annotations

import logging
import time
import weakref
from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QThread, Signal

from ..core.errors import SolveCancelled

log = logging.getLogger(__name__)

# how long stopping a worker may hold its caller (the GUI thread at window close)
STOP_WAIT_S = 2.0

JobFn = Callable[[Callable[[float, str], None], Callable[[], bool]], Any]

_LIVE: weakref.WeakSet[Worker] = weakref.WeakSet()


def live_workers() -> list[Worker]:
    """Workers started and not yet finished (should be empty between tests)."""
    return [w for w in list(_LIVE) if w.isRunning()]


class Worker(QThread):
    progress = Signal(float, str)
    succeeded = Signal(object)
    failed = Signal(object)
    cancelled = Signal()

    # at most this often a progress signal is emitted (the solver may report far more)
    PROGRESS_INTERVAL_S = 0.05

    def __init__(self, fn: JobFn, parent: Any = None) -> None:
        super().__init__(parent)
        self._fn = fn
        self._cancel = False
        self._last_progress = 0.0

    def start(self, *args: Any) -> None:  # noqa: D401 - QThread.start
        _LIVE.add(self)
        super().start(*args)

    def cancel(self) -> None:
        self._cancel = True

    def is_cancelled(self) -> bool:
        return self._cancel

    def _progress(self, fraction: float, message: str) -> None:
        now = time.monotonic()
        if fraction >= 1.0 or now - self._last_progress >= self.PROGRESS_INTERVAL_S:
            self._last_progress = now
            self.progress.emit(float(fraction), str(message))

    def run(self) -> None:
        try:
            result = self._fn(self._progress, self.is_cancelled)
        except SolveCancelled:
            self.cancelled.emit()
        except Exception as e:  # noqa: BLE001 - the owner decides what to show; the traceback goes to the log
            if self._cancel:
                self.cancelled.emit()
            else:
                log.error("background job %s failed", getattr(self._fn, "__name__", self._fn), exc_info=e)
                self.failed.emit(e)
        else:
            if self._cancel:
                self.cancelled.emit()
            else:
                self.succeeded.emit(result)

    def stop(self, timeout_s: float = STOP_WAIT_S) -> bool:
        """Cancel and wait at most `timeout_s`; True when the thread has ended. A job that does
        not look at its cancel flag in time keeps running to its end (and is logged)."""
        self.cancel()
        done = self.wait(max(0, int(timeout_s * 1000)))
        if not done:
            log.warning("a background job did not stop within %.1f s; it finishes on its own", timeout_s)
        return bool(done)
