"""Probe-model profiles: what a model of probe must meet at verification (package data).

One JSON file per model in resources/probe_models/ (``<model>.json``; ``default.json``
for a model without one), read with importlib.resources (app/resources.py) so it travels
inside a wheel or a frozen bundle. A profile that cannot be read, or a field that is missing or not a
positive number, is a ProfileError naming the file and the field — never a silent default,
since these numbers decide whether a certificate is issued.
"""

from __future__ import annotations

import json
import logging
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources.abc import Traversable
from typing import Any

from ..resources import resource
from .errors import SessionError, check_format

log = logging.getLogger(__name__)

FORMAT = "inclical.probe_model"
VERSION = 1
_DIR = "probe_models"


class ProfileError(SessionError):
    """A probe-model profile that cannot be used: names the file and the field."""


@dataclass(frozen=True)
class ProbeModelProfile:
    model: str
    verification_zenith_deg: float
    verification_azimuth_deg: float
    source: str  # the file it was read from, for messages and the calibration record

    def to_json(self) -> dict[str, Any]:
        return {
            "model": self.model,
            "source": self.source,
            "verification": {"zenith_deg": self.verification_zenith_deg, "azimuth_deg": self.verification_azimuth_deg},
        }


def _file_for(root: Traversable, model: str | None) -> Traversable:
    name = re.sub(r"[^A-Za-z0-9._-]", "_", model or "")
    own = root / f"{name}.json"
    if name and own.is_file():
        return own
    return root / "default.json"


def _positive(doc: dict[str, Any], path: str, file: str) -> float:
    node: object = doc
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            raise ProfileError(file, path, "missing")
        node = node[key]
    if isinstance(node, bool) or not isinstance(node, (int, float)) or not math.isfinite(node) or node <= 0:
        raise ProfileError(file, path, f"expected a positive number of degrees, got {node!r}")
    return float(node)


def read_profile(file: Traversable, label: str | None = None) -> ProbeModelProfile:
    """Read and check one profile file; label is how messages name it."""
    where = label or str(file)
    try:
        doc = json.loads(file.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ProfileError(where, "", "no such probe-model profile") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ProfileError(where, "", f"cannot read: {e}") from None
    except json.JSONDecodeError as e:
        raise ProfileError(where, f"line {e.lineno}", f"not JSON ({e.msg})") from None
    if not isinstance(doc, dict):
        raise ProfileError(where, "$", "expected a JSON object")
    try:
        check_format(doc, FORMAT, VERSION, where)
    except SessionError as e:
        raise ProfileError(e.file, e.path, e.problem) from None
    model = doc.get("model")
    if not isinstance(model, str) or not model:
        raise ProfileError(where, "model", f"expected the model name, got {model!r}")
    return ProbeModelProfile(
        model=model,
        verification_zenith_deg=_positive(doc, "verification.zenith_deg", where),
        verification_azimuth_deg=_positive(doc, "verification.azimuth_deg", where),
        source=where,
    )


def _root() -> Traversable:
    return resource(_DIR)


@lru_cache(maxsize=32)
def load_profile(model: str | None) -> ProbeModelProfile:
    """The shipped profile of a probe model (default.json where it has none)."""
    f = _file_for(_root(), model)
    prof = read_profile(f, f"resources/{_DIR}/{f.name}")
    if prof.model not in (model, "*"):
        raise ProfileError(prof.source, "model", f"names {prof.model!r}, not the probe model {model!r}")
    log.debug("probe model %r: profile %s", model, prof.source)
    return prof
