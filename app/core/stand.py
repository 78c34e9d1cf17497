"""The stand profile: the Type B uncertainty of the stand and the day (GUM, JCGM 100).

A shipped default (resources/stand_profile.json, a typical mechanical stand) is overridden
component by component by the lab's own stand_profile.json in the configuration folder.
A malformed profile is a SessionError naming the file and the field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import SessionError, check_format
from .userconfig import config_dir, read_json_file, resource_json

FORMAT = "inclical.stand-profile"
VERSION = 1
FILE_NAME = "stand_profile.json"
DISTRIBUTIONS = {"rectangular": math.sqrt(3.0), "normal": 1.0}
#: every component the budget uses; a profile must give all of them (the default does)
COMPONENTS = (
    "limb_reading_deg",
    "quadrant_deg",
    "level_horizontal_deg",
    "level_sweep_deg",
    "toolface_mark_deg",
    "azimuth_zero_deg",
    "field_change_deg",
    "temperature_coefficient_per_c",
)


@dataclass(frozen=True)
class Component:
    """One Type B input: its value, as stated (half-width or standard uncertainty), and its law."""

    key: str
    value: float
    distribution: str
    description: str = ""

    @property
    def standard(self) -> float:
        """Standard uncertainty: a / √3 for a rectangular half-width a, the value for normal."""
        return self.value / DISTRIBUTIONS[self.distribution]

    def to_json(self) -> dict[str, Any]:
        return {"value": self.value, "distribution": self.distribution, "description": self.description}


@dataclass(frozen=True)
class StandProfile:
    name: str
    components: dict[str, Component]
    stand_certificate: str = ""
    quadrant_certificate: str = ""
    sources: tuple[str, ...] = field(default=())

    def u(self, key: str) -> float:
        return self.components[key].standard

    def scaled(self, factors: dict[str, float], name: str | None = None) -> StandProfile:
        """The same profile with some values multiplied (a worse stand, for the benchmark)."""
        comps = {
            k: Component(c.key, c.value * factors.get(k, 1.0), c.distribution, c.description)
            for k, c in self.components.items()
        }
        return StandProfile(name or self.name, comps, self.stand_certificate, self.quadrant_certificate, self.sources)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "version": VERSION,
            "name": self.name,
            "stand_certificate": self.stand_certificate,
            "quadrant_certificate": self.quadrant_certificate,
            "sources": list(self.sources),
            "components": {k: c.to_json() for k, c in self.components.items()},
        }


def _text(doc: dict[str, Any], key: str, file: str) -> str | None:
    v = doc.get(key)
    if v is None:
        return None
    if not isinstance(v, str):
        raise SessionError.coded(file, key, "expected_what", what="text", got=repr(v))
    return v


def _merge(base: dict[str, Any], doc: Any, file: str, complete: bool) -> dict[str, Any]:
    if not isinstance(doc, dict):
        raise SessionError.coded(file, "$", "expected_object")
    check_format(doc, FORMAT, VERSION, file, required=False)
    unknown = set(doc) - {
        "format",
        "version",
        "name",
        "description",
        "stand_certificate",
        "quadrant_certificate",
        "components",
    }
    if unknown:
        raise SessionError.coded(file, sorted(unknown)[0], "unknown_field")
    out = dict(base)
    for key in ("name", "stand_certificate", "quadrant_certificate"):
        v = _text(doc, key, file)
        if v is not None:
            out[key] = v
    comps = doc.get("components", {})
    if not isinstance(comps, dict):
        raise SessionError.coded(file, "components", "expected_what", what="an object of components", got=repr(comps))
    merged = dict(out.get("components", {}))
    for key, c in comps.items():
        where = f"components.{key}"
        if key not in COMPONENTS:
            raise SessionError.coded(file, where, "unknown_component", known=", ".join(COMPONENTS))
        if not isinstance(c, dict):
            raise SessionError.coded(
                file, where, "expected_what", what="an object with value and distribution", got=repr(c)
            )
        prev = merged.get(key)
        value = c.get("value", prev.value if prev else None)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise SessionError.coded(
                file, f"{where}.value", "expected_finite_min", lo=0, unit="", or_null="", got=repr(value)
            )
        dist = c.get("distribution", prev.distribution if prev else None)
        if dist not in DISTRIBUTIONS:
            raise SessionError.coded(
                file, f"{where}.distribution", "expected_one_of", choices=", ".join(DISTRIBUTIONS), got=repr(dist)
            )
        desc = c.get("description", prev.description if prev else "")
        if not isinstance(desc, str):
            raise SessionError.coded(file, f"{where}.description", "expected_what", what="text", got=repr(desc))
        merged[key] = Component(key, float(value), dist, desc)
    if complete:
        missing = [k for k in COMPONENTS if k not in merged]
        if missing:
            raise SessionError.coded(file, "components", "missing_names", names=", ".join(missing))
    out["components"] = merged
    return out


def default_profile() -> StandProfile:
    doc, where = resource_json(FILE_NAME)
    m = _merge({"name": "", "stand_certificate": "", "quadrant_certificate": ""}, doc, where, complete=True)
    return StandProfile(m["name"], m["components"], m["stand_certificate"], m["quadrant_certificate"], (where,))


def load_profile(path: str | Path | None = None) -> StandProfile:
    """The default profile, overridden by the lab's copy (or by `path` when given)."""
    base = default_profile()
    lab = Path(path) if path is not None else config_dir() / FILE_NAME
    if path is None and not lab.is_file():
        return base
    doc = read_json_file(lab)
    m = _merge(
        {
            "name": base.name,
            "stand_certificate": base.stand_certificate,
            "quadrant_certificate": base.quadrant_certificate,
            "components": base.components,
        },
        doc,
        str(lab),
        complete=True,
    )
    return StandProfile(
        m["name"], m["components"], m["stand_certificate"], m["quadrant_certificate"], base.sources + (str(lab),)
    )
