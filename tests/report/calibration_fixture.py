"""Calibrations for the tests: a real solve of the demo session, and a hand-built one.

`solved()` is what the solver gives for the shipped demo session, for tests that need a
whole, real Calibration (the results page, the controller). `calibration()` is a
calibration.json of a BI-33 probe with numbers of the size the method yields (paper:
accelerometer nonlinearity ±0.4 %, magnetometer ±0.2 % of range), built in code so the
curves follow from the coefficients and certificate tests can state the exact text.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
from pathlib import Path

import numpy as np

from app.core.calibration import Calibration
from app.core.results import GateFailure

DEMO = Path(__file__).resolve().parents[2] / "resources" / "demo" / "demo.session.json"


@functools.lru_cache(maxsize=1)
def _solved_doc() -> dict:
    from app.export import solve_file

    solved = solve_file(DEMO)  # what `inclical solve` and the workstation do
    assert solved.calibration is not None
    return solved.calibration.to_json()


def solved(failures: tuple[GateFailure, ...] | None = None) -> Calibration:
    """The demo session's real calibration (a fresh copy); `failures` replaces its gate failures."""
    cal = Calibration.from_json(copy.deepcopy(_solved_doc()), str(DEMO))
    return cal if failures is None else dataclasses.replace(cal, gate_failures=failures)

OWN_SIGN_3 = ["|v|", "v^2·H(+v)", "v^2·H(-v)", "v^3·H(+v)", "v^3·H(-v)"]


def _own_sign_curves(coef: list[list[float]]) -> dict:
    """N(v) along each axis for v ≥ 0 and v ≤ 0, from the own-sign degree-3 terms."""
    out = {}
    for ax, c in zip("xyz", coef, strict=True):
        halves = {}
        for half, v in (("positive", np.linspace(0, 1, 51)), ("negative", np.linspace(-1, 0, 51))):
            pos = v >= 0
            n = (c[0] * np.abs(v) + c[1] * v**2 * pos + c[2] * v**2 * ~pos
                 + c[3] * v**3 * pos + c[4] * v**3 * ~pos)
            halves[half] = [v.tolist(), n.tolist()]
        out[ax] = halves
    return out


ACC_NL = [[1.2e-3, -2.5e-3, 1.9e-3, 4.1e-3, 2.2e-3],
          [-0.8e-3, 3.1e-3, -1.4e-3, -2.6e-3, 0.9e-3],
          [0.5e-3, -1.7e-3, 2.8e-3, 1.1e-3, -3.3e-3]]
MAG_NL = [[0.6e-3, 1.8e-3, -2.9e-3, -1.2e-3, 2.4e-3],
          [-1.1e-3, -0.7e-3, 1.6e-3, 2.1e-3, -0.4e-3],
          [0.9e-3, 2.2e-3, 0.3e-3, -1.9e-3, -1.5e-3]]


def _positions() -> list[dict]:
    rng = np.random.default_rng(421)
    rows = []
    for plane in range(3):
        for step in range(8):
            psi = 45.0 * step
            zen = 90.0 if plane == 0 else (psi if psi <= 180 else 360 - psi)
            vertical = zen < 6.5 or zen > 173.5
            rows.append({"id": f"A{plane}-{step}", "stage": "accelerometer",
                         "residual": float(abs(rng.normal(1.6e-4, 0.5e-4))),
                         "azimuth_residual_deg": None if vertical else float(rng.normal(0, 0.08)),
                         "zenith_deg": zen, "azimuth_deg": None if vertical else 45.0,
                         "toolface_deg": None if vertical else (psi if plane == 0 else 90.0 * (plane)),
                         "suspect": False})
    rows[11].update(residual=2.1e-3, azimuth_residual_deg=0.61, suspect=True)  # A1-3
    k = 0
    for zen in (8.0, 60.0, 120.0):
        for az in (45.0, 135.0, 225.0, 315.0):
            for tf in (0.0, 90.0):
                rows.append({"id": f"M-{k}", "stage": "magnetometer",
                             "residual": float(abs(rng.normal(3.5e-4, 1.0e-4))),
                             "azimuth_residual_deg": float(rng.normal(0, 0.12)),
                             "zenith_deg": zen, "azimuth_deg": az, "toolface_deg": tf, "suspect": False})
                k += 1
    return rows


VERIFICATION = [
    ("V-0", 30.02, 90.0, 30.06, 90.41, 45.1, +0.04, +0.41),
    ("V-1", 45.10, 180.0, 45.03, 179.52, 180.3, -0.07, -0.48),
    ("V-2", 89.95, 270.0, 90.01, 270.37, 270.2, +0.06, +0.37),
    ("V-3", 135.20, 0.0, 135.11, 359.71, 315.4, -0.09, -0.29),
    ("V-4", 2.10, 60.0, 2.15, 118.70, None, +0.05, None),
]


def calibration() -> dict:
    """An accepted calibration of BI-33 No. 0421 with one suspect position (A1-3)."""
    return {
        "format": "inclical.calibration", "version": 1, "accepted": True,
        "gate_failures": [],
        "warnings": ["Position A1-3: residual 9.8 times the median of its plane; probably misplaced.",
                     "Board temperature drifted 1.9 °C over the session (limit 3.0 °C)."],
        "probe": {"model": "BI-33", "serial": "0421"},
        "session": {"file": "BI-33_0421_2026-12-12.session.json", "operator": "Ivanov A. P.",
                    "site": {"name": "Stand 2, Tver", "latitude_deg": 56.86, "longitude_deg": 35.90,
                             "total_field_nt": 52400.0, "dip_deg": 72.0},
                    "started_utc": "2026-12-12T08:00:00Z", "positions": 53},
        "created_utc": "2026-12-13T03:00:00Z",
        "method": {"name": "hybrid", "solver": "least squares (trust region), two-step + joint",
                   "accelerometer": {"form": "own-sign", "degree": 3, "ridge": 0.01, "terms": OWN_SIGN_3},
                   "magnetometer": {"form": "own-sign", "degree": 3, "ridge": 0.01, "terms": OWN_SIGN_3},
                   "coupled_refinement": True, "selection": {"by": "verification"}},
        "accelerometer": {"bias": [-123.456, 87.21, 40.5], "scale": [16384.12, 16290.77, 16421.05],
                          "nonorthogonality": [1.2345e-3, -0.8765e-3, 2.0311e-3, 0.4521e-3, -1.5502e-3, 0.7013e-3],
                          "nonlinearity": {"form": "own-sign", "degree": 3, "terms": OWN_SIGN_3, "coefficients": ACC_NL}},
        "magnetometer": {"bias": [312.8, -45.02, 150.33], "scale": [11980.4, 12105.93, 11876.61],
                         "nonorthogonality": [-2.2101e-3, 1.0456e-3, 3.3012e-3, -0.6234e-3, 0.9987e-3, -1.7765e-3],
                         "nonlinearity": {"form": "own-sign", "degree": 3, "terms": OWN_SIGN_3, "coefficients": MAG_NL}},
        "azimuth_offset_deg": 1.234, "dip_deg": 71.962,
        "fit": {"accelerometer": {"rms": 2.13e-4, "by_plane": {"0": 1.71e-4, "1": 2.88e-4, "2": 1.64e-4}, "units": "g"},
                "magnetometer": {"rms_azimuth_deg": 0.118, "rms_total_field": 4.2e-4, "rms_dip_deg": 0.031},
                "positions": _positions()},
        "uncertainty": {"coverage_factor": 2.0,
                        "zenith_deg": {"U_rms": 0.021, "U_max": 0.047}, "azimuth_deg": {"U_rms": 0.173, "U_max": 0.392},
                        "toolface_deg": {"U_rms": 0.064, "U_max": 0.212}, "azimuth_offset_deg": 0.038, "dip_deg": 0.012,
                        "by_zenith": [{"zenith_deg": 10.0, "U_zenith_deg": 0.047, "U_azimuth_deg": 0.392,
                                       "U_toolface_deg": 0.212},
                                      {"zenith_deg": 90.0, "U_zenith_deg": 0.021, "U_azimuth_deg": 0.173,
                                       "U_toolface_deg": 0.064}],
                        "components": [{"key": "limb_reading_deg", "type": "B", "value": 0.01, "distribution": "normal",
                                        "standard_uncertainty": 0.01, "unit": "°", "entered": "limb_residuals",
                                        "contribution_deg": {"zenith": 0.002, "azimuth": 0.009, "toolface": 0.005}}],
                        "stand_profile": {"name": "Stand 2", "stand_certificate": "C-1", "quadrant_certificate": "Q-2",
                                          "sources": ["a", "b"]}},
        "verification": [
            {"id": i, "reference": {"zenith_deg": rz, "azimuth_deg": ra},
             "computed": {"zenith_deg": cz, "azimuth_deg": ca, "toolface_deg": ct},
             "error": {"zenith_deg": ez, "azimuth_deg": ea}}
            for i, rz, ra, cz, ca, ct, ez, ea in VERIFICATION],
        "temperature": {"min_c": 22.4, "max_c": 24.3, "range_c": 1.9},
        "noise": {"accelerometer_counts": [2.1, 2.4, 1.9], "magnetometer_counts": [3.8, 4.1, 3.5]},
        "curves": {"accelerometer": _own_sign_curves(ACC_NL), "magnetometer": _own_sign_curves(MAG_NL)},
        "session_sha256": "9f2c4e1a7b3d5f60812a4c6e8b0d2f4a6c8e0b2d4f6a8c0e2b4d6f8a0c2e4b6d",
        "software": {"name": "inclical", "version": "0.1.0"},
    }


def rejected() -> dict:
    """The same calibration failing the misplaced-position gate at A1-3."""
    cal = calibration()
    cal["accepted"] = False
    cal["gate_failures"] = [{"gate": "misplaced-position",
                             "message": "residual 9.8 times the median of plane 1",
                             "positions": ["A1-3"]}]
    return cal
