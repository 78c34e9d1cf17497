"""*.inclrec: write, read strictly, replay through the parser; the record/probe-sim commands."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time

import pytest
from probe_helpers import wait_for

from app.cli import main
from app.core.errors import SessionError
from app.probe.frames import Frame, LinkState
from app.probe.protocol import IncAsciiV1
from app.probe.recording import (
    RecordedEvent,
    RecordingWriter,
    ReplaySource,
    parse_recording,
    read_recording,
    replay_items,
)

HEADER = '{"format": "inclical.recording", "version": 1, "protocol": "INC ASCII v1", "probe": {}, "started_utc": "2026-12-13T00:00:00Z"}'


def s(seq: int) -> str:
    return IncAsciiV1().encode(seq, (1, 2, 3, 4, 5, 6), 20.0).decode().rstrip("\r\n")


def write_sample(path, n: int = 50, rate: float = 50.0) -> None:
    with RecordingWriter(path, probe={"model": "SIM-33", "serial": "0001"}) as w:
        for k in range(n):
            w.write_sentence(k / rate, s(k) + "\r\n")
            if k == 10:
                w.write_event(k / rate, {"event": "capture", "position": "A0-0", "reference": {"azimuth_deg": 45.0}})
        w.write_sentence(n / rate, b"$INC,1,2,3*00")  # a rejected sentence is kept as received


def test_round_trip(tmp_path):
    f = tmp_path / "a.inclrec"
    write_sample(f)
    rec = read_recording(f)
    assert rec.header["format"] == "inclical.recording" and rec.header["version"] == 1
    assert rec.header["protocol"] == "INC ASCII v1" and rec.header["probe"]["serial"] == "0001"
    sentences = list(rec.sentences())
    assert len(sentences) == 51 and sentences[3] == (pytest.approx(0.06), s(3))
    (ev,) = rec.events()
    assert ev.kind == "capture" and ev.data["position"] == "A0-0" and ev.line == 13
    records = list(rec.records())
    assert records[11].data["event"] == "capture" and records[11].line == 13
    assert rec.lines_read == 53
    lines = f.read_text(encoding="utf-8").splitlines()
    assert json.loads(lines[0])["format"] == "inclical.recording"
    assert lines[1] == "0.0000\t" + s(0)


def test_replay_items_go_through_the_parser_in_order(tmp_path):
    f = tmp_path / "a.inclrec"
    write_sample(f)
    proto = IncAsciiV1()
    items = list(replay_items(read_recording(f), proto))
    frames = [x for x in items if isinstance(x, Frame)]
    assert [x.seq for x in frames] == list(range(50))
    assert frames[5].t == pytest.approx(0.1)  # recorded time, not replay time
    assert isinstance(items[11], RecordedEvent)
    assert proto.counters.rejected["checksum"] + proto.counters.rejected["format"] == 1


@pytest.mark.parametrize(
    "text, where, what",
    [
        ("", "line 1", "empty"),
        ("{nope\n", "line 1", "not valid JSON"),
        ('{"format": "x", "version": 1, "protocol": "INC ASCII v1"}\n', "line 1: format", "inclical.recording"),
        ('{"format": "inclical.recording", "version": 2, "protocol": "INC ASCII v1"}\n', "line 1: version", "newer"),
        (
            '{"format": "inclical.recording", "version": "1", "protocol": "INC ASCII v1"}\n',
            "line 1: version",
            "integer",
        ),
        (
            '{"format": "inclical.recording", "version": 1, "protocol": "BIN v9"}\n',
            "line 1: protocol",
            "unknown protocol",
        ),
        (HEADER + "\n0.1 $INC,1\n", "line 2", "<TAB>"),
        (HEADER + "\nabc\t$INC\n", "line 2", "not a decimal"),
        (HEADER + "\n-1\t$INC\n", "line 2", "non-negative"),
        (HEADER + "\nnan\t$INC\n", "line 2", "non-negative"),
        (HEADER + "\n0.5\t" + s(1) + "\n0.2\t" + s(2) + "\n", "line 3", "backwards"),
        (HEADER + "\n0.1\t#{bad json}\n", "line 2", "not valid JSON"),
        (HEADER + '\n0.1\t#{"text": "no event key"}\n', "line 2", '"event"'),
        (HEADER + "\n0.1\t\n", "line 2", "empty sentence"),
    ],
)
def test_malformed_recordings_name_the_line_and_the_problem(text, where, what):
    with pytest.raises(SessionError) as e:
        list(parse_recording(text, "bad.inclrec").records())
    assert e.value.file == "bad.inclrec"
    assert e.value.path == where
    assert what in e.value.problem
    assert "\n" not in str(e.value)
    ru = e.value.text("ru")  # the same refusal in Russian: the place worded, no English word left
    place = "bad.inclrec: " + where.replace("line", "строка") + ": "
    assert ru.startswith(place) and re.search("[а-яА-Я]{4}", ru[len(place) :]), ru
    shown = re.sub(r"'[^']*'|\"[^\"]*\"|\b[A-Z]+\b", " ", ru[len(place) :])  # values quoted, INC, JSON, TAB
    assert not re.findall(r"[A-Za-z]{3,}", shown), ru


def test_a_torn_last_line_is_ignored_but_not_a_torn_middle_one():
    rec = parse_recording(HEADER + "\n0.1\t" + s(1) + "\n0.2", "x")
    assert len(list(rec.records())) == 1
    with pytest.raises(SessionError, match="line 3"):
        list(parse_recording(HEADER + "\n0.1\t" + s(1) + "\n0.2\n0.3\t" + s(2) + "\n", "x").records())


def test_unreadable_and_non_utf8_files(tmp_path):
    with pytest.raises(SessionError, match="cannot read"):
        read_recording(tmp_path / "missing.inclrec")
    f = tmp_path / "b.inclrec"
    f.write_bytes(HEADER.encode() + b"\n0.1\t$INC\xff\n")
    with pytest.raises(SessionError, match="line 2: not UTF-8"):
        list(read_recording(f).records())


def test_replay_source_as_fast_as_possible_keeps_everything(tmp_path):
    f = tmp_path / "a.inclrec"
    write_sample(f, n=3000)
    src = ReplaySource(f, speed=None, queue_max=100)  # a small queue: the replay must wait, not drop
    src.start()
    items = []
    try:
        assert wait_for(
            lambda: src.finished and not src.pending(),
            timeout=30,
            poll=lambda: items.extend(src.poll_items(timeout=0.02)),
        )
    finally:
        src.stop()
    assert [x.seq for x in items if isinstance(x, Frame)] == [k % 65536 for k in range(3000)]
    assert sum(isinstance(x, RecordedEvent) for x in items) == 1
    assert src.state is LinkState.CLOSED


def test_replay_source_at_recorded_speed_paces_frames(tmp_path):
    f = tmp_path / "a.inclrec"
    write_sample(f, n=50, rate=50.0)  # 1 s of recording
    src = ReplaySource(f, speed=4.0)
    frames = []
    t0 = time.monotonic()
    src.start()
    try:
        assert wait_for(lambda: src.finished, timeout=10, poll=lambda: frames.extend(src.poll(timeout=0.02)))
    finally:
        src.stop()
    frames.extend(src.poll())
    assert time.monotonic() - t0 >= 0.2  # 1 s at 4× cannot be instantaneous
    assert len(frames) == 50
    assert len(src.events) == 1 and src.events[0].kind == "capture"


def test_record_refuses_a_missing_port_in_one_line(tmp_path, capsys):
    rc = main(["record", "--port", str(tmp_path / "ttyNONE"), "-o", str(tmp_path / "r.inclrec"), "--seconds", "1"])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert "ttyNONE" in err and len(err.splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "r.inclrec").exists()


def test_record_refuses_bad_arguments(tmp_path, capsys):
    assert main(["record", "--port", "loop://", "-o", str(tmp_path / "no" / "r.inclrec")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["record", "--port", "loop://", "-o", str(tmp_path / "r.inclrec"), "--seconds", "-1"]) == 2


@pytest.mark.slow
def test_probe_sim_pty_and_record_make_the_recording_formats_md_describes(tmp_path):
    """The acceptance path: two real processes, a pty between them."""
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    sim = subprocess.Popen(
        [sys.executable, "-m", "app.cli", "probe-sim", "--pty", "--rate", "20", "--seed", "3"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        path = sim.stdout.readline().strip()
        assert path and os.path.exists(path), sim.stderr.read()
        out = tmp_path / "five.inclrec"
        r = subprocess.run(
            [sys.executable, "-m", "app.cli", "record", "--port", path, "-o", str(out), "--seconds", "5"],
            capture_output=True,
            text=True,
            timeout=60,
            env=env,
        )
        assert r.returncode == 0, r.stderr
        sim.stdin.write("quit\n")
        sim.stdin.flush()
        assert sim.wait(10) == 0
    finally:
        if sim.poll() is None:
            sim.kill()
            sim.wait()
        sim.stdout.close()
        sim.stderr.close()
        sim.stdin.close()
    assert not os.path.exists(path)  # the simulator cleaned up its device link
    rec = read_recording(out)
    assert rec.header["protocol"] == "INC ASCII v1" and rec.header["started_utc"].endswith("Z")
    proto = IncAsciiV1()
    frames = [x for x in replay_items(rec, proto) if isinstance(x, Frame)]
    assert 98 <= len(frames) <= 101  # 5 s at 20 frames/s
    seqs = [f.seq for f in frames]
    assert seqs == list(range(seqs[0], seqs[0] + len(seqs)))
    assert proto.counters.rejected_total == 0
    assert all(0 <= f.t < 5.0 for f in frames)
    assert "100 sentences" in r.stderr or f"{len(frames)} sentences" in r.stderr


def test_probe_sim_tcp_serves_and_takes_commands_on_stdin():
    from app.probe.link import SerialLink

    env = dict(os.environ, PYTHONUNBUFFERED="1")
    sim = subprocess.Popen(
        [sys.executable, "-m", "app.cli", "probe-sim", "--tcp", "0", "--rate", "50"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        url = sim.stdout.readline().strip()
        assert url.startswith("socket://127.0.0.1:")
        link = SerialLink(url)
        link.open()
        link.start()
        frames = []
        try:
            assert wait_for(lambda: len(frames) >= 10, poll=lambda: frames.extend(link.poll(timeout=0.02)))
            sim.stdin.write("fault drop 5\n")
            sim.stdin.flush()
            assert wait_for(lambda: link.stats()["lost"] == 5, poll=lambda: frames.extend(link.poll(timeout=0.02)))
        finally:
            link.stop()
        sim.stdin.write("goto 10 20 30\nnonsense\nquit\n")
        sim.stdin.flush()
        assert sim.wait(10) == 0
        err = sim.stderr.read()
        assert "injected drop" in err and "moving to 10/20/30" in err and "commands on stdin" in err
    finally:
        if sim.poll() is None:
            sim.kill()
            sim.wait()
        for f in (sim.stdout, sim.stderr, sim.stdin):
            f.close()


def test_probe_sim_refuses_a_bad_rate(capsys):
    assert main(["probe-sim", "--pty", "--rate", "0"]) == 2
    assert "--rate" in capsys.readouterr().err


@pytest.mark.slow
def test_record_rides_through_a_pulled_cable_and_notes_it(tmp_path):
    import threading

    from app.probe.simport import SimPort
    from app.probe.simprobe import SimulatedProbe

    port = SimPort(SimulatedProbe(seed=8, rate_hz=50.0), "pty")
    port.start()
    pull = threading.Timer(1.0, port.unplug, args=(0.5,))
    out = tmp_path / "pulled.inclrec"
    try:
        pull.start()
        assert main(["record", "--port", port.path, "-o", str(out), "--seconds", "3"]) == 0
    finally:
        pull.cancel()
        pull.join()
        port.stop()
    rec = read_recording(out)
    states = [e.data["state"] for e in rec.events() if e.kind == "link"]
    assert states[0] == "disconnected" and states[-1] == "streaming"
    t_pull = next(e.t for e in rec.events())
    frames = [x for x in replay_items(rec) if isinstance(x, Frame)]
    assert any(f.t < t_pull for f in frames) and any(f.t > t_pull + 0.5 for f in frames)


def test_record_writes_the_probe_named_on_the_command_line_into_the_header(tmp_path):
    import json
    import subprocess
    import sys
    from pathlib import Path

    out = tmp_path / "r.inclrec"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "app.cli",
            "record",
            "--port",
            "loop://",
            "-o",
            str(out),
            "--seconds",
            "0.3",
            "--model",
            "BI-33",
            "--serial",
            "0421",
        ],
        capture_output=True,
        text=True,
        cwd=Path(__file__).resolve().parents[2],
        timeout=60,
    )
    assert r.returncode == 0, r.stderr
    header = json.loads(out.read_text().splitlines()[0])
    assert header["probe"] == {"model": "BI-33", "serial": "0421"}


def test_the_reader_streams_a_long_recording_line_by_line(tmp_path):
    # a bad line far down the file is met when the reading gets there, not on opening:
    # nothing reads the whole file ahead of the replay
    f = tmp_path / "long.inclrec"
    write_sample(f, n=20000)
    with open(f, "a", encoding="utf-8") as out:
        out.write("999.0\tno tab problem but\tthen\n0.1\t" + s(1) + "\n")
    rec = read_recording(f)
    first = []
    for r in rec.records():
        first.append(r)
        if len(first) == 10:
            break
    assert [r.line for r in first] == list(range(2, 12)) and rec.lines_read == 11
    with pytest.raises(SessionError, match="line 20005.*backwards"):
        for _ in rec.records():
            pass
