"""`inclical record` on a bare pty (os.openpty) carrying garbage bytes and bad checksums,
then a pulled cable (the pty's other end closed mid-stream): the operator is told at once,
the summary says nothing came after it, and every valid sentence is in the recording."""

from __future__ import annotations

import functools
import operator
import os
import random
import threading
import tty
from pathlib import Path

import pytest
from probe_helpers import wait_for

from app.cli import main
from app.probe.frames import Frame
from app.probe.protocol import IncAsciiV1
from app.probe.recording import read_recording, replay_items

N_FRAMES = 40


def _sentence(seq: int, bad_checksum: bool = False) -> bytes:
    body = b"INC,%d,100,-16000,200,4600,-18700,4800,22.00" % seq
    cs = functools.reduce(operator.xor, body, 0) ^ (0x5A if bad_checksum else 0)
    return b"$" + body + b"*%02X\r\n" % cs


def _stream() -> tuple[bytes, int]:
    """N_FRAMES valid sentences with noise lines (random bytes, no `$`) and bad checksums among them."""
    rnd = random.Random(7)
    out, bad = [], 0
    for i in range(N_FRAMES):
        out.append(_sentence(i))
        if i % 5 == 0:
            out.append(bytes(rnd.choice(b"abcXYZ019,*#\x00\xff\xfe") for _ in range(25)) + b"\r\n")
        if i % 7 == 0:
            out.append(_sentence(1000 + i, bad_checksum=True))
            bad += 1
    return b"".join(out), bad


def _lines(path: Path) -> int:
    try:
        return path.read_bytes().count(b"\n")
    except FileNotFoundError:
        return 0


@pytest.mark.slow
@pytest.mark.parametrize(
    ("lang", "lost", "rejected", "not_back"),
    [
        ("en", "the link is lost at t=", "rejected: checksum {bad}, format", "did not come back: nothing was recorded"),
        ("ru", "связь потеряна на t=", "отброшено: контрольная сумма {bad}, формат", "не вернулась: после этого"),
    ],
)
def test_garbage_then_a_pulled_cable_is_said_at_once_and_keeps_every_frame(
    tmp_path, capsys, lang, lost, rejected, not_back
):
    master, slave = os.openpty()
    tty.setraw(slave)
    port = os.ttyname(slave)
    out = tmp_path / "pulled.inclrec"
    data, bad = _stream()
    pulled = threading.Event()

    def probe_then_pull() -> None:
        try:
            # the recorder is open once its header is on disk; then the stream, then the cable goes
            if wait_for(lambda: _lines(out) >= 1, timeout=30):
                os.write(master, data)
                wait_for(lambda: _lines(out) >= 1 + N_FRAMES + bad, timeout=30)
        finally:
            os.close(master)
            pulled.set()

    t = threading.Thread(target=probe_then_pull)
    t.start()
    try:
        code = main(["--lang", lang, "record", "--port", port, "-o", str(out), "--seconds", "6"])
    finally:
        t.join(timeout=60)
        os.close(slave)
    assert pulled.is_set() and code == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2, err
    assert err[0].startswith(f"inclical record: {lost}") and port in err[0], err
    assert rejected.format(bad=bad) in err[1] and not_back in err[1], err
    rec = read_recording(out)
    proto = IncAsciiV1()
    frames = [x for x in replay_items(rec, proto) if isinstance(x, Frame)]
    assert [f.seq for f in frames] == list(range(N_FRAMES))
    assert proto.counters.rejected["checksum"] == bad
    assert [e.data["state"] for e in rec.events() if e.kind == "link"] == ["disconnected"]
