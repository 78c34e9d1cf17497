"""The calibration for the tests: a real solve of the shipped demo session.

`solved()` is the typed Calibration the solver gives for it (as the results page, the
controller and the certificate get it); `calibration_doc()` is its calibration.json as
written, for tests that take a field away and expect the reader to name it. Certificate
tests state what they expect from these same values, so nothing here is hand-made.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
from pathlib import Path

from app.core.calibration import Calibration
from app.core.results import GateFailure

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"
#: a gate failure at a real position of the demo plan (the rejected certificate's test)
MISPLACED = GateFailure("misplaced-position", "residual 9.8 times the median of plane 1", ("A1-3",))


@functools.lru_cache(maxsize=1)
def _solved_doc() -> dict:
    from app.export import solve_file

    solved = solve_file(DEMO)  # what `inclical solve` and the workstation do
    assert solved.calibration is not None
    return solved.document()  # calibration.json as the export writes it (session file named)


def calibration_doc() -> dict:
    """The demo session's calibration.json (a fresh copy: tests may change it)."""
    return copy.deepcopy(_solved_doc())


def solved(failures: tuple[GateFailure, ...] | None = None) -> Calibration:
    """The demo session's real calibration (a fresh copy); `failures` replaces its gate failures."""
    cal = Calibration.from_json(calibration_doc(), str(DEMO))
    return cal if failures is None else dataclasses.replace(cal, gate_failures=failures)


def rejected() -> Calibration:
    """The same calibration failing the misplaced-position gate at A1-3."""
    return solved((MISPLACED,))
