"""The machinery every threaded FrameSource shares: a frame queue, a state, one owned thread.

The producer thread never waits for the consumer (a live probe cannot be paused): the queue
is bounded and, when the consumer falls behind by `queue_max` frames, the oldest frames are
dropped and counted in `overflow`. Replay, which can be paused, asks for back-pressure
instead (`block_when_full`). Consumers drain with `poll()` — non-blocking by default, or
waiting up to `timeout` seconds for the first frame, for consumers without an event loop.
"""

from __future__ import annotations

import logging
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import Any

from .frames import Frame, LinkState

log = logging.getLogger(__name__)


class QueuedSource:
    """Base of SerialLink, SimulatedProbeSource and ReplaySource (subclasses implement `_run`)."""

    thread_name = "probe-source"

    def __init__(
        self, *, queue_max: int = 100_000, notify: Callable[[], None] | None = None, block_when_full: bool = False
    ) -> None:
        self._queue: deque[Any] = deque()
        self._cond = threading.Condition()
        self._queue_max = queue_max
        self._block_when_full = block_when_full
        self._state = LinkState.CLOSED
        self._state_listeners: list[Callable[[LinkState, str], None]] = []
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self.notify = notify
        self.overflow = 0
        self.last_error = ""
        self.state_changes: deque[tuple[float, LinkState]] = deque(maxlen=1000)  # (monotonic t, state)

    # -- owner side ----------------------------------------------------------------------

    def start(self) -> None:
        """Start the producer thread (idempotent while running)."""
        if self._thread is not None and self._thread.is_alive():
            return
        self._stop.clear()
        self._set_state(LinkState.CONNECTING)
        self._thread = threading.Thread(target=self._thread_main, name=self.thread_name, daemon=False)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        """Stop and join the producer thread; frames already queued can still be polled."""
        self._stop.set()
        with self._cond:
            self._cond.notify_all()
        self._wake()
        t = self._thread
        if t is not None and t is not threading.current_thread():
            t.join(timeout)
            if t.is_alive():
                raise RuntimeError(f"{self.thread_name} thread did not stop within {timeout} s")
        self._thread = None
        self._set_state(LinkState.CLOSED)

    def __enter__(self) -> QueuedSource:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    @property
    def state(self) -> LinkState:
        return self._state

    def add_state_listener(self, fn: Callable[[LinkState, str], None]) -> None:
        """fn(state, detail) is called from the producer thread on every state change."""
        self._state_listeners.append(fn)

    # -- consumer side -------------------------------------------------------------------

    def poll(self, max_frames: int | None = None, timeout: float = 0.0) -> list[Frame]:
        """Queued frames, oldest first. Waits up to `timeout` s for the first one (0: never)."""
        return [x for x in self._take(max_frames, timeout) if isinstance(x, Frame)]

    def _take(self, max_items: int | None, timeout: float) -> list[Any]:
        with self._cond:
            if not self._queue and timeout > 0:
                self._cond.wait_for(lambda: self._queue or self._stop.is_set(), timeout)
            q = self._queue
            n = len(q) if max_items is None else min(max_items, len(q))
            out = [q.popleft() for _ in range(n)]
            if out and self._block_when_full:
                self._cond.notify_all()
            return out

    def pending(self) -> int:
        return len(self._queue)

    def _link_stats(self, counters: dict[str, Any], **more: Any) -> dict[str, Any]:
        """stats() of a live link (the port, the simulator): the protocol's `counters` with the
        link's state, overflow, last error and the frames still queued, then the link's own `more`."""
        return {
            **counters,
            "state": self.state.value,
            "overflow": self.overflow,
            "last_error": self.last_error,
            "queued": self.pending(),
            **more,
        }

    # -- producer side -------------------------------------------------------------------

    def _put(self, items: list[Any]) -> None:
        if not items:
            return
        with self._cond:
            q = self._queue
            if self._block_when_full:
                self._cond.wait_for(lambda: len(q) < self._queue_max or self._stop.is_set())
            q.extend(items)
            excess = len(q) - self._queue_max
            if excess > 0 and not self._block_when_full:
                for _ in range(excess):
                    q.popleft()
                self.overflow += excess
            self._cond.notify_all()
        if self.notify is not None:
            self.notify()

    def _set_state(self, state: LinkState, detail: str = "") -> None:
        if state is self._state:
            return
        self._state = state
        log.info("%s: %s%s", type(self).__name__, state.value, f" ({detail})" if detail else "")
        self.state_changes.append((time.monotonic(), state))
        for fn in list(self._state_listeners):
            fn(state, detail)

    def _thread_main(self) -> None:
        try:
            self._run()
        except Exception as e:  # noqa: BLE001 - a bug must not leave the owner waiting on a dead thread
            log.exception("%s: the source thread failed", type(self).__name__)
            self.last_error = f"{type(e).__name__}: {e}"
            self._set_state(LinkState.DISCONNECTED, self.last_error)
            raise

    def _run(self) -> None:
        raise NotImplementedError

    def _wake(self) -> None:
        """Interrupt a blocking wait of the producer (subclasses with blocking I/O override)."""
