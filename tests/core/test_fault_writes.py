"""Every write atomic and checked (issue 12, point 2): a full disk, a signal or a kill at any
moment of a write leaves the previous file whole, or the new one whole — never a cut-short
certificate beside "calibration accepted", never a new calibration beside the old certificate.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from app.core.fileio import PAUSE_ENV, OutputError, atomic_write_text, check_pdf, remove_stale_temps, write_json

ROOT = Path(__file__).resolve().parents[2]


def _env(**extra: str) -> dict:
    return {**os.environ, "QT_QPA_PLATFORM": "offscreen", **extra}


def run(*args, **env):
    return subprocess.run(
        [sys.executable, "-m", "app.cli", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=_env(**env),
        timeout=300,
    )


def _temps(folder: Path) -> list[str]:
    return sorted(f for f in os.listdir(folder) if f.endswith(".tmp"))


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    """Two sessions of different probes, and the pair `solve` made of the first."""
    d = tmp_path_factory.mktemp("faults")
    s1, s2 = d / "one.session.json", d / "two.session.json"
    for s, seed in ((s1, 5), (s2, 6)):
        r = run("simulate", "-o", s, "--seed", seed, "--verification")
        assert r.returncode == 0, r.stderr
    first = d / "first"
    r = run("solve", s1, "-o", first)
    assert r.returncode == 0, r.stderr
    return s1, s2, first


def _previous_pair(first: Path, out: Path) -> tuple[bytes, bytes]:
    out.mkdir(parents=True, exist_ok=True)
    cal, cert = (first / "calibration.json").read_bytes(), (first / "certificate.pdf").read_bytes()
    (out / "calibration.json").write_bytes(cal)
    (out / "certificate.pdf").write_bytes(cert)
    return cal, cert


# ------------------------------------------------------------------ strict JSON at the writer


def test_a_nan_is_refused_at_the_writer_naming_its_json_path_and_the_old_file_stays(tmp_path):
    p = tmp_path / "calibration.json"
    p.write_text('{"old": true}')
    with pytest.raises(OutputError, match=r"calibration\.json: \$\.fit\.rms\[1\]: not a finite number"):
        write_json(p, {"fit": {"rms": [0.1, math.nan]}})
    assert p.read_text() == '{"old": true}' and not _temps(tmp_path)


# ------------------------------------------------------------------ failed writes (no disk needed)


def test_an_unwritable_folder_is_one_line_naming_the_file_and_the_old_file_stays(tmp_path):
    if os.geteuid() == 0:
        ro = tmp_path / "ro"
        ro.mkdir()
        target = ro / "s.json"
        target.write_text("old")
        r = subprocess.run(["mount", "--bind", "-o", "ro", str(ro), str(ro)], capture_output=True)
        if r.returncode:
            pytest.skip("cannot make a read-only bind mount here")
        try:
            with pytest.raises(OutputError, match=r"s\.json: cannot write: the file system is read-only"):
                atomic_write_text(target, "new")
        finally:
            subprocess.run(["umount", str(ro)], capture_output=True)
    else:
        ro = tmp_path / "ro"
        ro.mkdir()
        target = ro / "s.json"
        target.write_text("old")
        ro.chmod(0o500)
        try:
            with pytest.raises(OutputError, match=r"s\.json: cannot write: permission denied"):
                atomic_write_text(target, "new")
        finally:
            ro.chmod(0o700)
    assert target.read_text() == "old"


def test_a_cut_short_pdf_never_takes_the_certificates_name(tmp_path):
    whole = b"%PDF-1.4\n1 0 obj\n<<>>\nendobj\nstartxref\n9\n%%EOF\n"
    p = tmp_path / "c.pdf"
    p.write_bytes(whole)
    check_pdf(p)
    for cut in (b"", whole[:20], whole[:-8]):
        p.write_bytes(cut)
        with pytest.raises(OutputError, match="not written completely"):
            check_pdf(p)


def test_temporary_files_of_a_killed_writer_are_removed_by_the_next_write(tmp_path):
    target = tmp_path / "calibration.json"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    from app.core import fileio

    stale = tmp_path / f".calibration.json.{fileio._HOST}-{dead.pid}-abcdef.tmp"
    stale.write_text("half")
    mine = tmp_path / f".calibration.json.{fileio._HOST}-{os.getpid()}-abcdef.tmp"  # alive: kept
    mine.write_text("in progress")
    assert remove_stale_temps(target) == [stale]
    atomic_write_text(target, "{}")
    assert _temps(tmp_path) == [mine.name]


# ------------------------------------------------------------------ outputs of another run are kept


def test_solve_keeps_another_sessions_calibration_unless_told_to_replace_it(sessions, tmp_path):
    s1, s2, first = sessions
    out = tmp_path / "out"
    cal, cert = _previous_pair(first, out)
    r = run("solve", s2, "-o", out)
    assert r.returncode == 2 and "calibration of another session" in r.stderr and "--replace" in r.stderr
    assert (out / "calibration.json").read_bytes() == cal and (out / "certificate.pdf").read_bytes() == cert
    r = run("solve", s1, "-o", out)  # the same session again: its own result is made again
    assert r.returncode == 0, r.stderr
    r = run("solve", s2, "-o", out, "--replace")
    assert r.returncode == 0, r.stderr
    assert json.loads((out / "calibration.json").read_text())["session_sha256"] != json.loads(cal)["session_sha256"]


def test_solve_keeps_a_users_session_json_in_the_output_folder(sessions, tmp_path):
    s1, s2, _ = sessions
    out = tmp_path / "out"
    out.mkdir()
    (out / "session.json").write_bytes(s2.read_bytes())  # the user keeps another session there
    r = run("solve", s1, "-o", out)
    assert r.returncode == 2 and "session.json: holds another session; it is kept" in r.stderr
    r = run("solve", s1, "-o", out, "--lang", "ru")
    assert r.returncode == 2 and "session.json: содержит другой сеанс; он сохранён" in r.stderr, r.stderr
    assert (out / "session.json").read_bytes() == s2.read_bytes()
    assert sorted(os.listdir(out)) == ["session.json"]


def test_solve_never_replaces_a_calibration_json_that_is_not_ours(sessions, tmp_path):
    s1, _, _ = sessions
    out = tmp_path / "out"
    out.mkdir()
    (out / "calibration.json").write_text("the lab's own notes")
    for extra in ([], ["--replace"]):
        r = run("solve", s1, "-o", out, *extra)
        assert r.returncode == 2 and "not a calibration written by inclical" in r.stderr
    assert (out / "calibration.json").read_text() == "the lab's own notes"
    assert sorted(os.listdir(out)) == ["calibration.json"]


# ------------------------------------------------------------------ full disk (tmpfs, as root)


def test_solve_on_a_full_disk_exits_2_naming_the_certificate_and_keeps_the_previous_pair(sessions, small_disk):
    s1, s2, first = sessions
    out = small_disk.path / "out"
    cal, cert = _previous_pair(first, out)
    # room for a new calibration.json the size of the previous one (≈ 160–190 kB, by the
    # model's degree) twice over, not for its certificate (> 500 kB)
    small_disk.fill(leave=2 * len(cal))
    r = run("solve", s2, "-o", out, "--replace")
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert "accepted" not in r.stdout
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "certificate.pdf" in lines[0] and "disk is full" in lines[0], lines
    assert (out / "calibration.json").read_bytes() == cal
    assert (out / "certificate.pdf").read_bytes() == cert
    assert not _temps(out)


def test_solve_on_a_full_disk_with_nothing_before_leaves_no_certificate(sessions, small_disk):
    _, s2, _ = sessions
    out = small_disk.path / "fresh"
    out.mkdir()
    small_disk.fill(leave=160_000)
    r = run("solve", s2, "-o", out)
    assert r.returncode == 2 and "disk is full" in r.stderr
    assert sorted(os.listdir(out)) == []  # no cut-short certificate, no calibration without it
    small_disk.unfill()
    r = run("solve", s2, "-o", out)
    assert r.returncode == 0, r.stderr
    check_pdf(out / "certificate.pdf")


def test_simulate_on_a_full_disk_keeps_the_previous_session(small_disk):
    s = small_disk.path / "s.session.json"
    s.write_text('{"kept": 1}')
    small_disk.fill(leave=8_000)
    r = run("simulate", "-o", s, "--replace")  # asked to replace it: the full disk still keeps it
    assert r.returncode == 2 and str(s) in r.stderr and "disk is full" in r.stderr
    assert "Traceback" not in r.stderr
    assert s.read_text() == '{"kept": 1}' and not _temps(small_disk.path)


# ------------------------------------------------------------------ SIGTERM / kill at each write


def _paused(args: list, at: str, timeout: float = 120.0) -> subprocess.Popen:
    """Start `inclical ARGS` paused inside the write named by `at` (NAME:STAGE)."""
    p = subprocess.Popen(
        [sys.executable, "-m", "app.cli", *map(str, args)],
        cwd=ROOT,
        env=_env(**{PAUSE_ENV: at}),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + timeout
    assert p.stderr is not None
    line = p.stderr.readline()
    while "paused writing" not in line:
        if not line and p.poll() is not None or time.monotonic() > deadline:
            p.kill()
            raise AssertionError(f"never paused at {at}: exit {p.poll()}, {line!r}")
        line = p.stderr.readline()
    return p


STAGES = [
    "calibration.json:partial",
    "certificate.pdf:rendered",  # before the renames
    "calibration.json:synced",
    "certificate.pdf:synced",  # among them (signals held back)
    "calibration.json:committed",
    "certificate.pdf:committed",
]


@pytest.mark.parametrize("at", STAGES)
def test_sigterm_at_any_stage_of_solve_leaves_the_old_pair_or_the_new_pair(sessions, tmp_path, at):
    s1, s2, first = sessions
    out = tmp_path / "out"
    old_cal, old_cert = _previous_pair(first, out)
    p = _paused(["solve", s2, "-o", out, "--replace"], at)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 143 and "terminated" in err and "Traceback" not in err, err
    cal = (out / "calibration.json").read_bytes()
    cert = (out / "certificate.pdf").read_bytes()
    assert not _temps(out)
    if at in STAGES[:2]:  # interrupted before the renames: the old pair, whole
        assert (cal, cert) == (old_cal, old_cert)
    else:  # the renames finish first: the new pair, whole
        assert json.loads(cal)["session_sha256"] != json.loads(old_cal)["session_sha256"]
        assert cert != old_cert
        check_pdf(out / "certificate.pdf")


def test_kill_9_inside_a_write_keeps_the_old_file_and_the_next_run_cleans_up(sessions, tmp_path):
    s1, s2, first = sessions
    out = tmp_path / "out"
    old_cal, old_cert = _previous_pair(first, out)
    p = _paused(["solve", s2, "-o", out, "--replace"], "certificate.pdf:rendered")
    p.kill()
    p.wait(timeout=30)
    assert (out / "calibration.json").read_bytes() == old_cal
    assert (out / "certificate.pdf").read_bytes() == old_cert
    assert len(_temps(out)) == 2  # the staged calibration and certificate, left by the dead process
    r = run("solve", s2, "-o", out, "--replace")
    assert r.returncode == 0, r.stderr
    assert not _temps(out)
    check_pdf(out / "certificate.pdf")


@pytest.mark.parametrize("at", ["partial", "synced"])
def test_sigterm_while_a_session_is_written_keeps_the_previous_session(tmp_path, at):
    s = tmp_path / "s.session.json"
    r = run("simulate", "-o", s, "--seed", 3)
    assert r.returncode == 0
    before = s.read_bytes()
    p = _paused(["simulate", "-o", s, "--seed", 4, "--replace"], f"{s.name}:{at}")
    p.send_signal(signal.SIGTERM)
    p.communicate(timeout=60)
    assert p.returncode == 143
    assert s.read_bytes() == before and not _temps(tmp_path)
