"""The serial link: one reader thread per probe, states, stall detection, automatic reconnect.

Ports are opened only through `serial.serial_for_url`, so a device path, `COM3`, a pty,
`socket://host:port` and `loop://` all behave the same. The reader thread only reads,
parses and queues; the consumer drains with `poll()` and never waits on the port. When the
device goes away (a read error), the link closes it, says DISCONNECTED, and keeps trying to
reopen it with a growing back-off (RECONNECTING) until it returns or the owner stops it.
"""

from __future__ import annotations

import errno
import logging
import re
import time
from collections.abc import Callable
from dataclasses import dataclass

import serial
import serial.tools.list_ports

from ..core.errors import InclicalError
from ..core.fileio import english_strerror
from .frames import LinkState
from .protocol import IncAsciiV1, Protocol
from .source import QueuedSource

log = logging.getLogger(__name__)


#: Bytes parsed per read: a flood on a fast socket or pty is taken in slices, so a stop (or a
#: deadline) waits for one slice, never for megabytes (115200 baud brings 11.5 kB a second).
READ_CHUNK_MAX = 4096


class PortError(InclicalError):
    """A port that cannot be opened (does not exist, busy, bad URL): one line, names the port."""


@dataclass(frozen=True)
class PortInfo:
    """A serial port the system knows, for the GUI's port list."""

    device: str
    description: str
    hwid: str


def list_ports() -> list[PortInfo]:
    """Serial ports present now (pyserial's list_ports), sorted by device name."""
    return sorted(
        (PortInfo(p.device, p.description or "", p.hwid or "") for p in serial.tools.list_ports.comports()),
        key=lambda p: p.device,
    )


def open_port(url: str, baudrate: int = 115200, timeout: float = 0.05) -> serial.SerialBase:
    """Open any pyserial URL (8N1) or raise PortError with the reason in one line."""
    try:
        return serial.serial_for_url(
            url,
            baudrate=baudrate,
            timeout=timeout,
            bytesize=serial.EIGHTBITS,
            parity=serial.PARITY_NONE,
            stopbits=serial.STOPBITS_ONE,
        )
    except (serial.SerialException, OSError, ValueError) as e:
        code = e.args[0] if e.args else None
        if not isinstance(code, int):  # pyserial words the OS error: "… (25, '…')", "[Errno 111] …"
            m = re.search(r"\[Errno (\d+)\]|\((\d+), '", str(e))
            code = int(m.group(1) or m.group(2)) if m else None
        if code == errno.ENOTTY:  # a file or device that takes no serial settings
            reason = "not a serial port"
        elif isinstance(code, int) and code in errno.errorcode:
            reason = english_strerror(code)
        else:
            reason = str(e).strip() or type(e).__name__
        log.info("cannot open port %r: %s", url, e)
        raise PortError.said("port_cannot_open", port=repr(url), reason=reason) from None


class SerialLink(QueuedSource):
    """A probe on a port, as a FrameSource.

    States: CONNECTING (port being opened / open, no frame yet), STREAMING, STALLED (open but
    no frame for `stall_timeout` s), DISCONNECTED (the port failed), RECONNECTING (waiting to
    reopen), CLOSED (stopped). `stats()` gives the protocol counters plus link counters.

    `sentence_sink(t, sentence, frame|None)` sees every sentence in the reader thread (for
    recording); `notify()` is called there after frames are queued (e.g. to emit a Qt
    signal). Frame.t is `time.monotonic()` when the bytes were read.
    """

    thread_name = "probe-link"

    def __init__(
        self,
        port: str,
        baudrate: int = 115200,
        *,
        protocol: Protocol | None = None,
        stall_timeout: float = 1.0,
        reconnect: bool = True,
        backoff: tuple[float, float] = (0.05, 0.5),
        read_timeout: float = 0.02,
        queue_max: int = 100_000,
        notify: Callable[[], None] | None = None,
    ) -> None:
        super().__init__(queue_max=queue_max, notify=notify)
        self.port = port
        self.baudrate = baudrate
        self.protocol = protocol or IncAsciiV1()
        self.stall_timeout = stall_timeout
        self.reconnect = reconnect
        self.backoff = backoff
        self.read_timeout = read_timeout
        self.disconnects = 0
        self.reconnects = 0
        self.open_attempts = 0
        self._ser: serial.SerialBase | None = None
        self._preopened: serial.SerialBase | None = None

    def open(self) -> None:
        """Open the port now, in the caller's thread, raising PortError if it cannot be.

        Optional: `start()` alone opens in the reader thread and retries while the port is
        absent. Use `open()` first when a missing port is the user's mistake (the CLI).
        """
        self._preopened = open_port(self.port, self.baudrate, self.read_timeout)

    def stats(self) -> dict:
        """Counters: frames, rejected{reason}, lost, rate_hz, bytes, plus state, overflow, …"""
        counters = self.protocol.counters.snapshot(time.monotonic())
        return self._link_stats(counters, disconnects=self.disconnects, reconnects=self.reconnects)

    # -- reader thread -------------------------------------------------------------------

    def _run(self) -> None:
        delay = self.backoff[0]
        connected_once = False
        while not self._stop.is_set():
            ser = self._preopened
            self._preopened = None
            if ser is None:
                self.open_attempts += 1
                try:
                    ser = open_port(self.port, self.baudrate, self.read_timeout)
                except PortError as e:
                    self.last_error = str(e)
                    if not self.reconnect:
                        self._set_state(LinkState.DISCONNECTED, self.last_error)
                        return
                    self._set_state(LinkState.RECONNECTING, self.last_error)
                    if self._stop.wait(delay):
                        break
                    delay = min(delay * 2, self.backoff[1])
                    continue
            if connected_once:
                self.reconnects += 1
            connected_once = True
            delay = self.backoff[0]
            self._ser = ser
            self._set_state(LinkState.CONNECTING, self.port)
            try:
                self._stream(ser)
            except (serial.SerialException, OSError) as e:
                self.last_error = f"{self.port}: {e}"
                log.warning("probe link lost: %s", self.last_error)
                self.disconnects += 1
                self._set_state(LinkState.DISCONNECTED, self.last_error)
            finally:
                self._ser = None
                self.protocol.reset()
                try:
                    ser.close()
                except Exception:  # noqa: BLE001 - closing a vanished device may fail; it is gone either way
                    log.debug("%s: closing the lost port failed", self.port, exc_info=True)
            if not self.reconnect:
                return
            if not self._stop.is_set():
                self._set_state(LinkState.RECONNECTING, self.last_error)
                if self._stop.wait(delay):
                    break

    def _stream(self, ser: serial.SerialBase) -> None:
        proto = self.protocol
        last_frame = time.monotonic()
        streaming = False
        stop = self._stop
        while not stop.is_set():
            data = ser.read(1)
            if data:
                n = ser.in_waiting  # type: ignore[attr-defined]  # every port serial_for_url opens has it
                if n:
                    data += ser.read(min(n, READ_CHUNK_MAX))
                now = time.monotonic()
                frames = proto.feed(data, now)
                if frames:
                    self._put(frames)
                    last_frame = now
                    if not streaming:
                        streaming = True
                        self._set_state(LinkState.STREAMING)
                    continue
            else:
                now = time.monotonic()
            if now - last_frame > self.stall_timeout and self._state is not LinkState.STALLED:
                streaming = False
                self._set_state(LinkState.STALLED, f"no frame for {self.stall_timeout:g} s")

    def stop(self, timeout: float = 5.0) -> None:
        super().stop(timeout)
        if self._preopened is not None:  # opened but never started
            self._preopened.close()
            self._preopened = None

    def _wake(self) -> None:
        ser = self._ser
        if ser is not None and hasattr(ser, "cancel_read"):
            try:
                ser.cancel_read()
            except Exception:  # noqa: BLE001 - not every URL handler supports it; the read timeout is short
                log.debug("%s: cancel_read unsupported", self.port, exc_info=True)
