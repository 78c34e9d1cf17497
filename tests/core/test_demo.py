"""The shipped demo session is what the simulator makes, and it calibrates."""

import json

from app.core.session import read_session
from app.core.simulate import simulate_session
from app.core.solver import solve
from app.resources import demo_session, resource_path


def test_demo_session_matches_the_simulator():
    s, _ = simulate_session(1, verification=True)
    assert json.loads(demo_session().read_text(encoding="utf-8")) == json.loads(s.dumps())


def test_demo_session_calibrates():
    with resource_path("demo", "demo.session.json") as path:
        cal = solve(read_session(path))
    assert cal.accepted
    errors = [v.zenith_error_deg for v in cal.verification]
    assert errors and None not in errors  # every demo verification position has a zenith reference
    assert max(abs(e) for e in errors if e is not None) < 0.05
