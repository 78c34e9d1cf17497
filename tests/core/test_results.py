"""The typed sections of calibration.json: one codec each way, loud about what is missing."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.model import Layout
from app.core.session import read_session
from app.core.solver import solve
from app.core.solver.params import N_DRIFT, N_STAND, JointSlices, MagSlices, TriadSlices

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"


@pytest.fixture(scope="module")
def doc() -> dict:
    return solve(read_session(DEMO)).to_json()


def test_reading_back_writes_the_same_document(doc: dict) -> None:
    assert Calibration.from_json(copy.deepcopy(doc)).to_json() == doc


@pytest.mark.parametrize(
    "path",
    [
        ("fit", "accelerometer", "rms"),
        ("fit", "positions", 3, "suspect"),
        ("method", "magnetometer", "terms"),
        ("verification", 2, "error"),
        ("uncertainty", "bias_variance", "magnetometer"),
        ("uncertainty", "covariance"),
        ("noise", "magnetometer_counts"),
        ("gate_failures",),
    ],
)
def test_a_missing_required_field_is_named(doc: dict, path: tuple) -> None:
    bad = copy.deepcopy(doc)
    parent = bad
    for key in path[:-1]:
        parent = parent[key]
    del parent[path[-1]]
    with pytest.raises(SessionError) as err:
        Calibration.from_json(bad, "cal.json")
    where = "".join(f"[{k}]" if isinstance(k, int) else f".{k}" for k in path).lstrip(".")
    assert err.value.file == "cal.json" and err.value.path == where and "missing" in str(err.value)


def test_a_malformed_field_says_what_was_expected(doc: dict) -> None:
    bad = copy.deepcopy(doc)
    bad["fit"]["positions"][0]["used"] = "yes"
    with pytest.raises(SessionError, match=r"fit\.positions\[0\]\.used: expected true or false"):
        Calibration.from_json(bad)


def test_undefined_values_are_optional_not_missing(doc: dict) -> None:
    """A vertical position's azimuth is null in the file and None in the type."""
    cal = Calibration.from_json(copy.deepcopy(doc))
    vertical = [p for p in cal.fit.positions if p.azimuth_deg is None]
    assert vertical and all(p.azimuth_residual_deg is None for p in vertical)
    assert all(p.zenith_deg is not None for p in cal.fit.positions)


def test_an_empty_uncertainty_reads_as_none(doc: dict) -> None:
    bare = copy.deepcopy(doc)
    bare["uncertainty"] = {}
    assert Calibration.from_json(bare).uncertainty is None


def test_parameter_slices_tile_the_vectors() -> None:
    lay_a, lay_m = Layout("own-sign", 3), Layout("printed", 3)
    for drift in (False, True):
        js = JointSlices.of(lay_a, lay_m, fits_stand=True, fits_drift=drift)
        a = js.accel.triad
        cover = [
            a.bias,
            a.scale,
            a.nonorthogonality,
            a.nonlinearity,
            js.accel.stand,
            js.mag.triad.bias,
            js.mag.triad.scale,
            js.mag.triad.nonorthogonality,
            js.mag.triad.nonlinearity,
            js.mag.drift,
        ]
        idx = [i for s in cover for i in range(s.start, s.stop)] + [js.mag.dalpha, js.mag.dip]
        assert idx == list(range(js.size))
        assert js.size == lay_a.n_params + N_STAND + lay_m.n_params + (N_DRIFT if drift else 0) + 2
    paper = MagSlices.of(Layout("paper", 3), fits_dip=False)
    assert paper.size == Layout("paper", 3).n_params + 1 and paper.dalpha == paper.size - 1
    with pytest.raises(AttributeError):
        paper.dip  # noqa: B018 - the paper's vector has no dip
    assert TriadSlices(Layout()).linear == slice(0, 12)
