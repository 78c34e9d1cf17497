"""Solving the same session twice gives the same calibration.json, byte for byte."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from app.core.session import data_time, read_session
from app.core.solver import solve

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"

_SOLVE = """
import json, sys
from app.export import solve_file
sys.stdout.write(json.dumps(solve_file(sys.argv[1]).document(), ensure_ascii=False, indent=1))
"""


def _solve_in_a_fresh_process(seed: int) -> bytes:
    """calibration.json as `inclical solve` writes it, from a new interpreter with this hash seed.

    Different seeds lay the heap out differently: that is what made scipy's MINPACK-based
    "lm" give other last bits (and, for one misplaced-position session, another verdict).
    """
    env = {**os.environ, "PYTHONHASHSEED": str(seed)}
    done = subprocess.run([sys.executable, "-c", _SOLVE, str(DEMO)], env=env, capture_output=True, timeout=300)
    assert done.returncode == 0, done.stderr.decode(errors="replace")
    return done.stdout


def test_two_processes_write_byte_identical_calibrations() -> None:
    first, second = _solve_in_a_fresh_process(1), _solve_in_a_fresh_process(2)  # these two differed under "lm"
    assert first and first == second
    doc = json.loads(first)
    assert doc["accepted"] is True and doc["created_utc"] == data_time(read_session(DEMO))


def test_two_solves_in_one_process_are_identical() -> None:
    session = read_session(DEMO)
    a, b = solve(session).to_json(), solve(session).to_json()
    assert json.dumps(a, ensure_ascii=False, indent=1) == json.dumps(b, ensure_ascii=False, indent=1)


def test_a_calibration_is_dated_by_its_data_unless_told_otherwise() -> None:
    session = read_session(DEMO)
    assert solve(session).created_utc == data_time(session) == session.started_utc  # no capture times here
    session.positions[5].extra["captured_utc"] = "2031-01-02T03:04:05Z"
    session.positions[9].extra["captured_utc"] = "2031-01-02T03:00:00Z"
    assert solve(session).created_utc == "2031-01-02T03:04:05Z"  # the newest capture
    assert solve(session, created_utc="2026-12-13T03:00:00Z").created_utc == "2026-12-13T03:00:00Z"
