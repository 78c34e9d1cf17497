"""A RuntimeWarning raised in our own code fails the test that shows it (pyproject.toml's
filterwarnings); one raised inside a library stays a warning in the log."""

from __future__ import annotations

import warnings

import pytest


def _warn_from(module: str) -> None:
    warnings.warn_explicit("invalid value encountered in divide", RuntimeWarning, f"{module}.py", 1, module=module)


@pytest.mark.parametrize("module", ["app", "app.core.model", "app.gui.plots"])
def test_a_runtime_warning_from_our_code_is_an_error(module) -> None:
    with pytest.raises(RuntimeWarning, match="invalid value encountered in divide"):
        _warn_from(module)


@pytest.mark.parametrize("module", ["numpy.linalg", "scipy.optimize", "apply"])
def test_a_runtime_warning_from_a_library_stays_a_warning(module) -> None:
    with warnings.catch_warnings(record=True) as seen:  # the filters in force, not reset as pytest.warns does
        _warn_from(module)
    assert [(w.category, str(w.message)) for w in seen] == [(RuntimeWarning, "invalid value encountered in divide")]
