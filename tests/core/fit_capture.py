"""What a fit hands to lsq.fit, caught without running the fit: the residual function over
a batch of parameter vectors, the start and the analytic Jacobian (None where the fit uses
finite differences). Shared by the Jacobian and the Levenberg–Marquardt tests."""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from app.core.solver import lsq


def captured_fit(monkeypatch: pytest.MonkeyPatch, call: Callable[[], Any]) -> tuple[Callable, np.ndarray, Any]:
    """(fun, x0, analytic) of the one lsq.fit that `call` makes; lsq.fit is put back after it."""
    seen: dict[str, Any] = {}
    signature = inspect.signature(lsq.fit)

    def fake(*args: Any, **kw: Any) -> tuple:
        given = signature.bind(*args, **kw)
        given.apply_defaults()
        fun, x0 = given.arguments["fun"], np.asarray(given.arguments["x0"], float)
        seen.update(fun=fun, x0=x0, analytic=given.arguments["analytic"])
        return x0, fun(x0[None])[0], np.zeros((1, len(x0)))

    with monkeypatch.context() as m:
        m.setattr(lsq, "fit", fake)
        call()
    assert seen, "the call made no lsq.fit"
    return seen["fun"], seen["x0"], seen["analytic"]
