"""A capture killed with kill -9 leaves a readable session, and `solve` says what is missing.

The session is written whole after every capture (app.core.session.SessionWriter), so a
killed headless replay leaves the positions captured so far. Too few to solve: exit 2 with
the plane that is short, every missing position of the plan and how to resume. Enough to
solve: the calibration says which positions it was solved without (it said nothing)."""

from __future__ import annotations

import contextlib
import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from simrec import make_recording

from app.cli import main
from app.core.messages import listing
from app.core.plan import calibration_plan
from app.core.session import read_session, write_session
from app.core.simulate import simulate_session

ROOT = Path(__file__).resolve().parents[2]
PLAN = [p.id for p in calibration_plan()]


def _run(*args: object) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


def _positions(path: Path) -> int:
    try:
        return len(json.loads(path.read_bytes())["positions"])
    except (OSError, ValueError, KeyError):
        return 0


@pytest.mark.slow
def test_a_replay_killed_mid_capture_leaves_a_session_that_solve_says_is_unfinished(tmp_path, qapp):
    rec = make_recording(tmp_path / "r.inclrec", seed=3, events=True)
    out = tmp_path / "out"
    session = out / "session.json"
    p = subprocess.Popen(
        [sys.executable, "-m", "app.cli", "replay", str(rec), "--headless", "-o", str(out)],
        cwd=ROOT,
        env={**os.environ, "QT_QPA_PLATFORM": "offscreen"},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        while _positions(session) < 4 and p.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        os.kill(p.pid, signal.SIGKILL)  # mid-capture: the first plane is being captured
    finally:
        p.wait(timeout=30)
    assert p.returncode == -signal.SIGKILL
    held = [q.id for q in read_session(session).positions]  # whole: every capture before the kill
    assert 4 <= len(held) < 16 and held == PLAN[: len(held)]
    code, _, err = _run("solve", session, "-o", tmp_path / "solved")
    assert code == 2
    [line] = err.strip().splitlines()
    plane = next(k for k in range(3) if sum(q.startswith(f"A{k}-") for q in held) < 6)
    assert line.startswith(f"inclical solve: {session}: positions: stage-1 plane {plane} has "), line
    missing = [q for q in PLAN if q not in held]
    assert (
        f"the session holds {len(held)} of 48 calibration positions (missing {listing(missing)}): "
        "an unfinished session is resumed in the workstation (Open and resume…)"
    ) in line, line
    assert not (tmp_path / "solved" / "calibration.json").exists()


def test_a_session_short_of_the_plan_is_solved_and_names_what_it_lacks(tmp_path, qapp):
    session, _ = simulate_session(5)
    gone = ["M-5", "M-9", "M-18", "M-19", "M-20", "M-21", "M-22", "M-23"]
    for pid in gone:
        session.remove(pid)
    s = tmp_path / "short.session.json"
    write_session(session, s)
    for lang, said in (
        (
            "en",
            f"warning: the session holds 40 of 48 calibration positions (missing {listing(gone)}): solved without them",
        ),
        ("ru", f"в сеансе 40 из 48 калибровочных положений (нет {listing(gone, 'ru')}): решено без них"),
    ):
        code, _, err = _run("--lang", lang, "solve", s, "-o", tmp_path / lang)
        assert code == 0, err
        assert said in err, err
        doc = json.loads((tmp_path / lang / "calibration.json").read_text())
        [note] = [n for n in doc["warning_codes"] if n["code"] == "positions_missing"]
        assert note["params"] == {"have": 40, "total": 48, "missing": gone}
