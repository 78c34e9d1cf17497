"""The simulated probe as a real device: a pty pair or a loopback TCP server.

The pty is reached through a stable symlink (like socat's `link=`), so when a simulated
disconnect closes the pty and opens a new one the path a client opened stays valid — the
same as a USB adapter unplugged and plugged back. Writes never block: with nobody reading,
the pty buffer fills and further frames are dropped (counted), as on a real cable.
"""

from __future__ import annotations

import errno
import logging
import os
import select
import shutil
import socket
import tempfile
import threading
import time
import tty
from collections.abc import Callable

from .simprobe import Emission, SimulatedProbe, Ticker

log = logging.getLogger(__name__)

#: SimPorts started and not yet stopped (tests check that their owners stop them).
LIVE: set[SimPort] = set()


class SimPort:
    """Serve a SimulatedProbe on `kind` "pty" (see `path`) or "tcp" (see `url`).

    `on_write(emission, t_monotonic)` is called after each emission's bytes were written,
    with the time just before the write (the latency benchmark's clock: an upper bound). `start()` returns once the device exists.
    """

    def __init__(
        self,
        probe: SimulatedProbe,
        kind: str = "pty",
        *,
        tcp_port: int = 0,
        link_path: str | None = None,
        speed: float = 1.0,
        on_write: Callable[[Emission, float], None] | None = None,
    ) -> None:
        if kind not in ("pty", "tcp"):
            raise ValueError(f"kind must be 'pty' or 'tcp', not {kind!r}")
        self.probe = probe
        self.kind = kind
        self.speed = speed
        self.on_write = on_write
        self.tcp_port = tcp_port
        self._tmpdir: str | None = None
        if kind == "pty" and link_path is None:
            self._tmpdir = tempfile.mkdtemp(prefix="inclical-sim-")
            link_path = os.path.join(self._tmpdir, "probe")
        self.link_path = link_path
        self.device = ""  # the current /dev/pts/N
        self.frames_written = 0
        self.frames_dropped = 0  # not delivered: device down, buffer full
        self.disconnects = 0
        self._master: int | None = None
        self._slave: int | None = None
        self._server: socket.socket | None = None
        self._clients: list[socket.socket] = []
        self._down_until = 0.0
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._lock = threading.Lock()

    @property
    def path(self) -> str:
        """The pty path to open (a symlink that survives simulated disconnects)."""
        return self.link_path or self.device

    @property
    def url(self) -> str:
        """What serial_for_url opens: the pty path, or socket://127.0.0.1:PORT."""
        return self.path if self.kind == "pty" else f"socket://127.0.0.1:{self.tcp_port}"

    def start(self) -> None:
        self._stop.clear()
        self._open_device()
        LIVE.add(self)
        self._thread = threading.Thread(target=self._run, name="probe-simport", daemon=False)
        self._thread.start()

    def stop(self) -> None:
        """Stop serving, close the device, remove the link; joins the thread."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(5.0)
            self._thread = None
        self._close_device()
        if self._tmpdir:
            shutil.rmtree(self._tmpdir, ignore_errors=True)
            self._tmpdir = None
        LIVE.discard(self)

    def __enter__(self) -> SimPort:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def unplug(self, seconds: float) -> None:
        """Close the device now and bring it back after `seconds` (the frames between are lost)."""
        with self._lock:
            self._close_device()
            self.disconnects += 1
            self._down_until = time.monotonic() + seconds

    # -- device --------------------------------------------------------------------------

    def _open_device(self) -> None:
        if self.kind == "pty":
            master, slave = os.openpty()
            tty.setraw(slave)
            os.set_blocking(master, False)
            self._master, self._slave = master, slave
            self.device = os.ttyname(slave)
            if self.link_path:
                tmp = f"{self.link_path}.new"
                if os.path.lexists(tmp):
                    os.unlink(tmp)
                os.symlink(self.device, tmp)
                os.replace(tmp, self.link_path)
        else:
            srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            srv.bind(("127.0.0.1", self.tcp_port))
            srv.listen(4)
            srv.setblocking(False)
            self.tcp_port = srv.getsockname()[1]
            self._server = srv

    def _close_device(self) -> None:
        if self.kind == "pty":
            if self.link_path and os.path.lexists(self.link_path):
                os.unlink(self.link_path)
            for fd in (self._master, self._slave):
                if fd is not None:
                    os.close(fd)
            self._master = self._slave = None
        else:
            for c in self._clients:
                c.close()
            self._clients.clear()
            if self._server is not None:
                self._server.close()
                self._server = None

    def _device_up(self) -> bool:
        return self._master is not None or self._server is not None

    # -- serving -------------------------------------------------------------------------

    def _run(self) -> None:
        Ticker(self.probe, self._emit, self._stop, self.speed).run()

    def _emit(self, e: Emission) -> None:
        with self._lock:
            if e.disconnect_s > 0:
                self._close_device()
                self.disconnects += 1
                self._down_until = time.monotonic() + e.disconnect_s / self.speed
            if not self._device_up():
                if time.monotonic() < self._down_until:
                    self.frames_dropped += e.seq is not None
                    return
                self._open_device()
            if not e.data:
                return
            t_write = time.monotonic()
            ok = self._write_pty(e.data) if self.kind == "pty" else self._write_tcp(e.data)
            if ok:
                self.frames_written += 1
            else:
                self.frames_dropped += 1
        if ok and self.on_write is not None:
            self.on_write(e, t_write)

    def _write_pty(self, data: bytes) -> bool:
        assert self._master is not None
        try:
            n = os.write(self._master, data)
        except BlockingIOError:
            return False
        except OSError as e:
            if e.errno in (errno.EIO, errno.EAGAIN):
                return False
            raise
        return n == len(data)

    def _write_tcp(self, data: bytes) -> bool:
        assert self._server is not None
        while select.select([self._server], [], [], 0)[0]:
            try:
                c, _ = self._server.accept()
            except BlockingIOError:
                break
            c.setblocking(False)
            c.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self._clients.append(c)
        ok = False
        for c in list(self._clients):
            try:
                ok = c.send(data) == len(data) or ok
            except BlockingIOError:
                pass
            except OSError as e:
                log.info("simulated probe: client dropped (%s)", e.strerror or e)
                c.close()
                self._clients.remove(c)
        return ok
