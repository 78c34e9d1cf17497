"""`inclical record` under hostile conditions (issue 12, points 2, 3, 5): an existing output
file, a flood of `$` on the line, a disk that fills while recording."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from app.probe.commands import RECORD_MAX_LINES_PER_S, RateBudget
from app.probe.protocol import IncAsciiV1
from app.probe.recording import read_recording

ROOT = Path(__file__).resolve().parents[2]


def record(*args: object, timeout: float = 120) -> tuple[subprocess.CompletedProcess, float]:
    t0 = time.monotonic()
    r = subprocess.run(
        [sys.executable, "-m", "app.cli", "record", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=timeout,
    )
    return r, time.monotonic() - t0


class Flood:
    """A TCP 'probe' that sends `chunk` as fast as the reader takes it, until stopped."""

    def __init__(self, chunk: bytes) -> None:
        self.chunk = chunk
        self.srv = socket.create_server(("127.0.0.1", 0))
        self.url = f"socket://127.0.0.1:{self.srv.getsockname()[1]}"
        self.sent = 0
        self._stop = threading.Event()
        self._t = threading.Thread(target=self._serve, name="flood", daemon=True)
        self._t.start()

    def _serve(self) -> None:
        self.srv.settimeout(0.2)
        while not self._stop.is_set():
            try:
                conn, _ = self.srv.accept()
            except OSError:
                continue
            with conn:
                conn.settimeout(0.2)
                while not self._stop.is_set():
                    try:
                        conn.sendall(self.chunk)
                        self.sent += len(self.chunk)
                    except TimeoutError:
                        continue
                    except OSError:
                        break

    def stop(self) -> None:
        self._stop.set()
        self._t.join(5)
        self.srv.close()


@pytest.fixture
def dollar_flood():
    f = Flood(b"$" * 65536)
    yield f
    f.stop()


def test_record_onto_an_existing_file_refuses_and_keeps_it(tmp_path):
    out = tmp_path / "mine.inclrec"
    out.write_text("the user's file\n")
    r, _ = record("--port", "loop://", "-o", out, "--seconds", "0.2")
    assert r.returncode == 2 and str(out) in r.stderr and "kept" in r.stderr and "Traceback" not in r.stderr
    assert out.read_text() == "the user's file\n"


def test_a_dollar_flood_is_counted_not_recorded_and_seconds_hold(tmp_path, dollar_flood):
    seconds = 4.0
    out = tmp_path / "flood.inclrec"
    r, _ = record("--port", dollar_flood.url, "-o", out, "--seconds", seconds)
    err = r.stderr
    assert r.returncode == 0, err
    took = float(re.search(r" in ([0-9.]+) s", err).group(1))  # start of the recording to its file closed
    assert seconds <= took < seconds + 1.0, err
    assert dollar_flood.sent > 1_000_000  # the line really was flooded
    rec = read_recording(out)
    assert max(r.t for r in rec.records()) <= seconds
    size = out.stat().st_size
    # what it may hold: the lines allowed per second, ~25 bytes each, and a note per second
    assert size < (seconds + 1) * RECORD_MAX_LINES_PER_S * 25, size
    dropped = [e for e in rec.events() if e.kind == "dropped"]
    assert dropped and sum(e.data["sentences"] for e in dropped) > 10_000
    assert "not recorded:" in err


def test_a_disk_that_fills_while_recording_stops_with_a_message_and_a_readable_file(small_disk):
    body = IncAsciiV1().encode(1, (1, 2, 3, 4, 5, 6), 20.0) * 2000
    flood = Flood(body)
    try:
        small_disk.fill(leave=20_000)
        out = small_disk.path / "r.inclrec"
        r, _ = record("--port", flood.url, "-o", out, "--seconds", "20")
    finally:
        flood.stop()
    assert r.returncode == 2, r.stderr
    line = r.stderr.strip().splitlines()[-1]
    assert str(out) in line and "disk is full" in line and "the recording stops here" in line
    assert "Traceback" not in r.stderr
    rec = read_recording(out)  # what was written is a valid recording (torn last line allowed)
    assert len(list(rec.sentences())) > 0


def test_rate_budget_counts_what_it_turns_away():
    b = RateBudget(3)
    took = [b.take(10.0 + i * 0.1) for i in range(5)] + [b.take(11.0)]
    assert took == [True, True, True, False, False, True] and b.over == 2


def test_an_endless_line_in_a_recording_is_refused_by_line_without_loading_it(tmp_path):
    import tracemalloc

    from app.core.errors import SessionError
    from app.probe.recording import MAX_LINE_BYTES

    p = tmp_path / "long.inclrec"
    header = b'{"format": "inclical.recording", "version": 1, "protocol": "INC ASCII v1"}\n'
    p.write_bytes(header + b"0.1\t$INC,1,1,2,3,4,5,6,20.0*00\n0.2\t" + b"$" * 8_000_000)
    tracemalloc.start()
    try:
        with pytest.raises(SessionError, match=rf"line 3: longer than {MAX_LINE_BYTES} bytes"):
            for _ in read_recording(p).records():
                pass
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 1_000_000, peak  # one bounded line at a time, not the 8 MB one


def test_sigterm_while_recording_leaves_a_whole_recording(tmp_path):
    import signal

    flood = Flood(IncAsciiV1().encode(7, (1, 2, 3, 4, 5, 6), 20.0) * 500)
    out = tmp_path / "r.inclrec"
    try:
        p = subprocess.Popen(
            [sys.executable, "-m", "app.cli", "record", "--port", flood.url, "-o", str(out)],
            cwd=ROOT,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.monotonic() + 60
        while (not out.exists() or out.stat().st_size < 20_000) and time.monotonic() < deadline:
            time.sleep(0.05)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=30)
    finally:
        flood.stop()
    assert p.returncode == 0 and "(interrupted)" in err, err
    data = out.read_bytes()
    assert data.endswith(b"\n")  # whole lines only: the last batch was flushed, not torn
    assert len(list(read_recording(out).sentences())) > 100
