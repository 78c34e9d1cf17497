"""Probe-model profiles: what a model of probe must meet at verification, and what the lab
states of its class (package data).

One JSON file per model in resources/probe_models/ (``<model>.json``; ``default.json``
for a model without one), read with importlib.resources (app/resources.py) so it travels
inside a wheel or a frozen bundle. A profile that cannot be read, or a field that is missing or not a
positive number, is a ProfileError naming the file and the field — never a silent default,
since these numbers decide whether a certificate is issued.

The file (format ``inclical.probe_model``, version 1)::

    {"format": "inclical.probe_model", "version": 1, "model": "SIM-33",   # "*" in default.json
     "description": "…",
     "verification": {"zenith_deg": 0.1, "azimuth_deg": 0.5},
     "temperature": {                                                     # optional
       "accelerometer": {"bias_ppm_per_c": 30, "scale_ppm_per_c": 30},
       "magnetometer": {"bias_ppm_per_c": 100, "scale_ppm_per_c": 50}}}

``verification``: the largest zenith and azimuth error a verification position may show
(degrees). ``temperature`` (optional): the typical spread (1σ) of the class's residual
temperature coefficients, per triad — of the bias in millionths of the unit field (µg for
the accelerometers, of the total field for the magnetometers) per °C, and of the scale
(d scale/dT over the scale) in ppm per °C. Where the board warms enough for the solver to
fit temperature terms, it holds them within these figures (a prior, solver/tprior.py);
a profile without the section lets the positions alone decide (an F-test keeps a term only
where it lowers the residuals beyond chance). Both triads and both figures are needed where
the section is present; each is a positive number.
"""

from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources.abc import Traversable
from typing import Any

from ..resources import resource
from .errors import SessionError, check_format
from .userconfig import read_json_file

log = logging.getLogger(__name__)

FORMAT = "inclical.probe_model"
VERSION = 1
_DIR = "probe_models"


class ProfileError(SessionError):
    """A probe-model profile that cannot be used: names the file and the field."""


#: the triads of the temperature section and the figures each states (ppm of the unit field or of the scale, per °C)
TEMPERATURE_TRIADS = ("accelerometer", "magnetometer")
TEMPERATURE_FIGURES = ("bias_ppm_per_c", "scale_ppm_per_c")


@dataclass(frozen=True)
class TemperatureSpread:
    """One triad's typical (1σ) residual temperature coefficients, as the profile states them."""

    bias_ppm_per_c: float  # d bias/dT, millionths of the unit field per °C
    scale_ppm_per_c: float  # (d scale/dT)/scale, ppm per °C

    def to_json(self) -> dict[str, float]:
        return {"bias_ppm_per_c": self.bias_ppm_per_c, "scale_ppm_per_c": self.scale_ppm_per_c}


@dataclass(frozen=True)
class ProbeModelProfile:
    model: str
    verification_zenith_deg: float
    verification_azimuth_deg: float
    source: str  # the file it was read from, for messages and the calibration record
    #: per triad (TEMPERATURE_TRIADS); None where the profile states no temperature section
    temperature: dict[str, TemperatureSpread] | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "model": self.model,
            "source": self.source,
            "verification": {"zenith_deg": self.verification_zenith_deg, "azimuth_deg": self.verification_azimuth_deg},
        }
        if self.temperature is not None:
            out["temperature"] = {k: v.to_json() for k, v in self.temperature.items()}
        return out


def _file_for(root: Traversable, model: str | None) -> Traversable:
    name = re.sub(r"[^A-Za-z0-9._-]", "_", model or "")
    own = root / f"{name}.json"
    if name and own.is_file():
        return own
    return root / "default.json"


def _positive(doc: dict[str, Any], path: str, file: str, unit: str = "degrees") -> float:
    node: object = doc
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            raise ProfileError.coded(file, path, "missing")
        node = node[key]
    if isinstance(node, bool) or not isinstance(node, (int, float)) or not math.isfinite(node) or node <= 0:
        raise ProfileError.coded(file, path, "profile_positive", unit=unit, got=repr(node))
    return float(node)


#: what each temperature figure counts, for the messages
_TEMPERATURE_UNITS = {
    "bias_ppm_per_c": "millionths of the unit field per °C",
    "scale_ppm_per_c": "ppm of the scale per °C",
}


def _temperature(doc: dict[str, Any], file: str) -> dict[str, TemperatureSpread] | None:
    """The optional temperature section; every key it must hold, checked by name."""
    if "temperature" not in doc:
        return None
    sec = doc["temperature"]
    if not isinstance(sec, dict):
        raise ProfileError.coded(file, "temperature", "profile_triads_object", triads=", ".join(TEMPERATURE_TRIADS))
    unknown = sorted(set(sec) - set(TEMPERATURE_TRIADS))
    if unknown:
        raise ProfileError.coded(
            file, f"temperature.{unknown[0]}", "profile_not_a_triad", triads=", ".join(TEMPERATURE_TRIADS)
        )
    out = {}
    for triad in TEMPERATURE_TRIADS:
        node = sec.get(triad)
        if not isinstance(node, dict):
            if node is None:
                raise ProfileError.coded(file, f"temperature.{triad}", "missing")
            raise ProfileError.coded(file, f"temperature.{triad}", "expected_what", what="an object", got=repr(node))
        extra = sorted(set(node) - set(TEMPERATURE_FIGURES))
        if extra:
            raise ProfileError.coded(
                file,
                f"temperature.{triad}.{extra[0]}",
                "profile_unknown_figure",
                figures=", ".join(TEMPERATURE_FIGURES),
            )
        fig = {k: _positive(doc, f"temperature.{triad}.{k}", file, _TEMPERATURE_UNITS[k]) for k in TEMPERATURE_FIGURES}
        out[triad] = TemperatureSpread(**fig)
    return out


def read_profile(file: Traversable, label: str | None = None) -> ProbeModelProfile:
    """Read and check one profile file; label is how messages name it."""
    where = label or str(file)
    try:
        doc = read_json_file(file)
    except SessionError as e:
        raise ProfileError(where, e.path, e.problem, e.code, e.params) from None
    if not isinstance(doc, dict):
        raise ProfileError.coded(where, "$", "expected_object")
    try:
        check_format(doc, FORMAT, VERSION, where)
    except SessionError as e:
        raise ProfileError(e.file, e.path, e.problem, e.code, e.params) from None
    model = doc.get("model")
    if not isinstance(model, str) or not model:
        raise ProfileError.coded(where, "model", "profile_model_name", got=repr(model))
    return ProbeModelProfile(
        model=model,
        verification_zenith_deg=_positive(doc, "verification.zenith_deg", where),
        verification_azimuth_deg=_positive(doc, "verification.azimuth_deg", where),
        source=where,
        temperature=_temperature(doc, where),
    )


def _root() -> Traversable:
    return resource(_DIR)


@lru_cache(maxsize=32)
def load_profile(model: str | None) -> ProbeModelProfile:
    """The shipped profile of a probe model (default.json where it has none)."""
    f = _file_for(_root(), model)
    prof = read_profile(f, f"resources/{_DIR}/{f.name}")
    if prof.model not in (model, "*"):
        raise ProfileError.coded(prof.source, "model", "profile_other_model", named=repr(prof.model), model=repr(model))
    log.debug("probe model %r: profile %s", model, prof.source)
    return prof
