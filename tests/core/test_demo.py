"""The shipped demo session is what the simulator makes, and it calibrates."""

import json
from pathlib import Path

from app.core.session import read_session
from app.core.simulate import simulate_session
from app.core.solver import solve

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"


def test_demo_session_matches_the_simulator():
    s, _ = simulate_session(1, verification=True)
    assert json.loads(DEMO.read_text()) == json.loads(s.dumps())


def test_demo_session_calibrates():
    cal = solve(read_session(DEMO))
    assert cal.accepted
    errors = [v.zenith_error_deg for v in cal.verification]
    assert errors and None not in errors  # every demo verification position has a zenith reference
    assert max(abs(e) for e in errors if e is not None) < 0.05
