import json
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from app.core.errors import SessionError
from app.core.fileio import OutputError
from app.core.session import Position, Session, SessionWriter, read_session, write_session
from app.core.simulate import simulate_session
from app.core.solver.data import prepare


@pytest.fixture(scope="module")
def doc():
    s, _ = simulate_session(11)
    return s.to_json()


def _write(tmp_path, data, name="s.session.json"):
    p = tmp_path / name
    p.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
    return p


def test_round_trip_keeps_every_sample(tmp_path):
    s, _ = simulate_session(12, verification=True)
    p = tmp_path / "a.session.json"
    write_session(s, p)
    back = read_session(p)
    assert [x.id for x in back.positions] == [x.id for x in s.positions]
    np.testing.assert_allclose(back.positions[30].samples, s.positions[30].samples, atol=1e-6)
    assert back.site["dip_deg"] == s.site["dip_deg"]
    assert back.extra["simulated"]["seed"] == 12


def _mutate(doc, fn):
    d = json.loads(json.dumps(doc))
    fn(d)
    return d


BAD = [
    ("truncated", lambda d: None, "truncated", ""),
    ("format", lambda d: d.update(format="inclical.recording"), "format", "inclical.session"),
    ("version", lambda d: d.update(version=2), "version", "newer"),
    ("version-type", lambda d: d.update(version="1"), "version", "integer"),
    ("no-positions", lambda d: d.pop("positions"), "positions", "list"),
    ("no-samples", lambda d: d["positions"][3].update(samples=[]), "positions[3].samples", "no samples"),
    (
        "non-numeric",
        lambda d: d["positions"][17]["samples"][3].__setitem__(2, "12a"),
        "positions[17].samples[3][2]",
        "finite number",
    ),
    ("short-row", lambda d: d["positions"][5]["samples"][0].pop(), "positions[5].samples[0]", "8 numbers"),
    ("dup-id", lambda d: d["positions"][9].update(id="A1-0"), "positions[9].id", "duplicate"),
    ("bad-id", lambda d: d["positions"][0].update(id="A7-0"), "positions[0].id", "not a valid id"),
    ("missing-nominal", lambda d: d["positions"][2].pop("nominal"), "positions[2].nominal", "object"),
    ("bad-stage", lambda d: d["positions"][2].update(stage="gyro"), "positions[2].stage", "one of"),
    (
        "missing-limb",
        lambda d: d["positions"][30]["reference"].pop("azimuth_deg"),
        "positions[30].reference.azimuth_deg",
        "missing",
    ),
    ("columns", lambda d: d.update(columns=["ax", "ay", "az", "fx", "fy", "temp_c", "t_s", "q"]), "columns", "fz"),
]


@pytest.mark.parametrize("name,fn,path,words", BAD, ids=[b[0] for b in BAD])
def test_malformed_sessions_are_rejected_with_file_and_path(tmp_path, doc, name, fn, path, words):
    if name == "truncated":
        text = json.dumps(doc)
        p = _write(tmp_path, text[: len(text) // 2])
    else:
        p = _write(tmp_path, _mutate(doc, fn))
    with pytest.raises(SessionError) as e:
        read_session(p)
    msg = str(e.value)
    assert str(p) in msg and path in msg and words in msg


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_nan_and_infinite_samples_are_rejected(tmp_path, doc, token):
    text = json.dumps(doc)
    first = doc["positions"][0]["samples"][0][0]
    text = text.replace(f"[[{json.dumps(first)},", f"[[{token},", 1)
    p = _write(tmp_path, text)
    with pytest.raises(SessionError) as e:
        read_session(p)
    assert "finite" in str(e.value) and str(p) in str(e.value)


def test_not_json_and_empty_and_missing(tmp_path):
    for content, words in (("hello", "not valid JSON"), ("", "empty")):
        p = _write(tmp_path, content)
        with pytest.raises(SessionError, match=words):
            read_session(p)
    with pytest.raises(SessionError, match="no such file"):
        read_session(tmp_path / "nope.json")
    p = tmp_path / "bin.json"
    p.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(SessionError, match="UTF-8"):
        read_session(p)


def test_missing_plane_and_saturation_are_named(tmp_path, doc):
    d = _mutate(doc, lambda d: d.update(positions=[p for p in d["positions"] if not p["id"].startswith("A2-")]))
    s = read_session(_write(tmp_path, d))
    with pytest.raises(SessionError, match=r"plane 2 has 0 of 8 positions \(missing A2-0"):
        prepare(s, "x.json")

    def saturate(d):
        d["positions"][4]["samples"][2][1] = 32767

    s = read_session(_write(tmp_path, _mutate(doc, saturate), "sat.json"))
    with pytest.raises(SessionError, match=r"positions\[4\]\.samples\[2\].*ay of A0-4 is saturated"):
        prepare(s, "sat.json")


def test_writer_rewrites_after_every_put_and_failed_write_keeps_old_file(tmp_path, monkeypatch, doc):
    s, _ = simulate_session(13)
    path = tmp_path / "live.session.json"
    w = SessionWriter(Session(probe=s.probe, site=s.site, started_utc=s.started_utc), path)
    for p in s.positions[:5]:
        w.put(p)
        assert [x.id for x in read_session(path).positions][-1] == p.id
    w.put(
        Position(
            id="A0-1",
            stage="accelerometer",
            plane=0,
            step=1,
            nominal=s.positions[1].nominal,
            reference=s.positions[1].reference,
            samples=s.positions[1].samples[:3],
        )
    )  # a redo
    assert len(read_session(path).position("A0-1").samples) == 3
    assert len(read_session(path).positions) == 5

    def boom(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OutputError, match=r"live\.session\.json: .*the disk is full"):
        w.put(s.positions[5])
    monkeypatch.undo()
    assert len(read_session(path).positions) == 5  # the old file is whole
    assert [p.id for p in w.session.positions] == [p.id for p in s.positions[:5]]  # and memory agrees
    assert not [f for f in os.listdir(tmp_path) if f.endswith(".tmp")]


def test_a_killed_writer_leaves_a_valid_file_with_every_captured_position(tmp_path):
    path = tmp_path / "killed.session.json"
    script = textwrap.dedent(f"""
        import sys
        from app.core.simulate import simulate_session
        from app.core.session import Session, SessionWriter
        s, _ = simulate_session(14)
        w = SessionWriter(Session(probe=s.probe), {str(path)!r})
        for i in range(100000):
            w.put(s.positions[i % 48].__class__(**{{**s.positions[i % 48].__dict__, "id": "V-%d" % i,
                                                   "stage": "verification", "plane": None}}))
            print(i, flush=True)
    """)
    proc = subprocess.Popen(
        [sys.executable, "-c", script],
        stdout=subprocess.PIPE,
        text=True,
        cwd=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
    )
    done = -1
    for line in proc.stdout:
        done = int(line)
        if done >= 25:
            break
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    s = read_session(path)
    assert len(s.positions) >= done + 1  # every position reported as saved is there
