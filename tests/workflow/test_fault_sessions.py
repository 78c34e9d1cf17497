"""Nothing the program did not write in this run is overwritten (issue 12, points 2 and 3):
files a new session would land on, a replay's folder, two workstations on one session
file, and a capture whose write fails on a full disk.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from simrec import make_recording
from wf_bench import details

from app import cli
from app.core.errors import SessionError
from app.core.filelock import SessionLocked, lock_path
from app.core.session import read_session
from app.workflow.controller import CaptureRefused, WorkflowController

ROOT = Path(__file__).resolve().parents[2]


def _session_text(tmp_path: Path) -> str:
    from app.core.session import write_session
    from app.core.simulate import simulate_session

    p = tmp_path / "made.session.json"
    write_session(simulate_session(2)[0], p)
    return p.read_text()


def _unparsable(tmp_path: Path) -> dict[str, bytes]:
    good = json.loads(_session_text(tmp_path))
    text = json.dumps(good)
    return {
        "newer-version": json.dumps({**good, "version": 99}).encode(),
        "truncated": text[: len(text) // 2].encode(),
        "a-calibration": json.dumps({"format": "inclical.calibration", "version": 1, "accepted": True}).encode(),
        "binary": bytes(range(256)),
    }


def test_a_new_session_never_replaces_a_file_it_cannot_read(qapp, tmp_path):
    c = WorkflowController()
    try:
        for name, data in _unparsable(tmp_path).items():
            p = tmp_path / f"{name}.session.json"
            p.write_bytes(data)
            with pytest.raises(SessionError, match="it is kept as it is") as e:
                c.new_session(details(), p)
            assert str(p) in str(e.value), name
            assert p.read_bytes() == data, name
            assert c.session is None
    finally:
        c.shutdown()


def test_replay_into_a_folder_holding_the_users_session_refuses_and_keeps_it(tmp_path, capsys):
    rec = make_recording(tmp_path / "r.inclrec", seed=3, hold_s=2.0)
    out = tmp_path / "out"
    out.mkdir()
    mine = out / "session.json"
    mine.write_text(_session_text(tmp_path))
    before = mine.read_bytes()
    code = cli.main(["replay", str(rec), "--headless", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert str(mine) in err and "kept" in err
    assert mine.read_bytes() == before and sorted(os.listdir(out)) == ["session.json"]


_HOLDER = textwrap.dedent("""
    import sys
    from app.core.session import Session, SessionWriter, read_session
    w = SessionWriter(read_session(sys.argv[1]), sys.argv[1], lock=True)
    print("open", flush=True)
    sys.stdin.readline()
""")


def test_a_second_workstation_is_refused_naming_the_holder_and_nothing_is_lost(bench, tmp_path):
    c = bench.ctl
    for _ in range(2):
        bench.set_and_settle()
        c.capture()
    path = c.session_path
    c.close_session()  # the first workstation closes it; another opens it now
    holder = subprocess.Popen(
        [sys.executable, "-c", _HOLDER, str(path)], cwd=ROOT, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout.readline().strip() == "open"
        before = path.read_bytes()
        other = WorkflowController()
        try:
            with pytest.raises(SessionLocked, match=rf"is open on another workstation \(.*pid {holder.pid}"):
                other.open_session(path)
            with pytest.raises(SessionError):
                other.new_session(details(), path)
            assert other.session is None
        finally:
            other.shutdown()
        assert path.read_bytes() == before
        assert [p.id for p in read_session(path).positions] == ["A0-0", "A0-1"]
    finally:
        holder.send_signal(signal.SIGKILL)  # a crash: the system lets go of its lock
        holder.wait(timeout=30)
    again = WorkflowController()
    try:
        again.open_session(path)
        assert [p.id for p in again.session.positions] == ["A0-0", "A0-1"]
        assert lock_path(path).exists()
    finally:
        again.shutdown()
    assert not lock_path(path).exists()


def test_two_controllers_in_one_process_cannot_both_hold_a_session(bench):
    other = WorkflowController()
    try:
        with pytest.raises(SessionLocked):
            other.open_session(bench.ctl.session_path)
    finally:
        other.shutdown()


@pytest.mark.parametrize(("lang", "full"), [("en", "disk is full"), ("ru", "диск заполнен")])
def test_a_capture_that_cannot_be_written_is_shown_and_not_counted(qapp, small_disk, lang: str, full: str):
    from wf_bench import Bench

    from app.probe.simprobe import SteppedProbeSource

    clock = [0.0]
    src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: clock[0])
    c = WorkflowController(lang=lang)  # why the file was not written: in the UI's language
    try:
        c.attach_source(src, timer=False)
        c.connection_done()
        b = Bench(c, src, clock)
        c.new_session(details(dip_deg=src.probe.field.dip_deg), small_disk.path / "s.session.json")
        b.run(3.0)
        b.set_and_settle()
        c.capture()
        failures: list[str] = []
        c.captureFailed.connect(failures.append)
        on_disk = c.session_path.read_bytes()
        small_disk.fill(leave=0)
        b.set_and_settle()
        with pytest.raises(CaptureRefused, match=rf"A0-1 was NOT captured: .*s\.session\.json.*{full}"):
            c.capture()
        assert failures and "A0-1" in failures[0]
        assert [p.id for p in c.session.positions] == ["A0-0"] and c.status("A0-1") == "missing"
        assert c.current.id == "A0-1"  # still asking for it
        assert c.session_path.read_bytes() == on_disk
        small_disk.unfill()
        c.capture()  # room again: the same window is captured
        assert [p.id for p in read_session(c.session_path).positions] == ["A0-0", "A0-1"]
    finally:
        c.shutdown()


class _BehindLink:
    """A link whose bounded frame queue has dropped frames (its `overflow` counter)."""

    state = "streaming"

    def __init__(self) -> None:
        self.overflow = 0

    def start(self) -> None:
        pass

    def stop(self) -> None:
        pass

    def poll(self, max_frames=None):
        return []

    def stats(self) -> dict:
        return {"rejected": {}, "overflow": self.overflow}


def test_frames_dropped_from_a_full_link_queue_are_reported_to_the_operator(qapp):
    c = WorkflowController()
    link = _BehindLink()
    said: list[str] = []
    c.logMessage.connect(said.append)
    try:
        c.attach_source(link, timer=False)
        link.overflow = 1234
        c.drain()
        assert any("1234 frame(s) dropped" in m for m in said), said
    finally:
        c.shutdown()
