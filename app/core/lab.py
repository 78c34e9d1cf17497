"""The laboratory's settings the certificate prints (ISO/IEC 17025 §7.8.2.1 b, p).

A shipped default (resources/lab_settings.json) is overridden field by field by the lab's
lab_settings.json in the configuration folder (userconfig.config_dir). A malformed file is a
SessionError naming the file and the field. No recalibration date is printed unless the lab
sets recalibration_interval_months (§7.8.4.3: only where the customer or the lab asks).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import SessionError, check_format
from .userconfig import config_dir, read_json_file, resource_json

FORMAT = "inclical.lab-settings"
VERSION = 1
FILE_NAME = "lab_settings.json"
TEXTS = ("name", "address", "location", "accreditation", "authorised_by", "authorised_title")


@dataclass(frozen=True)
class LabSettings:
    name: str = ""
    address: str = ""
    location: str = ""  # where the work was done, when not at the address
    accreditation: str = ""
    authorised_by: str = ""
    authorised_title: str = ""
    recalibration_interval_months: int | None = None
    source: str = ""

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "address": self.address,
            "location": self.location,
            "accreditation": self.accreditation,
            "authorised_by": self.authorised_by,
            "authorised_title": self.authorised_title,
            "recalibration_interval_months": self.recalibration_interval_months,
            "source": self.source,
        }


def _merge(base: dict[str, Any], doc: Any, file: str) -> dict[str, Any]:
    if not isinstance(doc, dict):
        raise SessionError.coded(file, "$", "expected_object")
    check_format(doc, FORMAT, VERSION, file, required=False)
    out = dict(base)
    for key, v in doc.items():
        if key in ("format", "version"):
            continue
        if key in TEXTS:
            if not isinstance(v, str):
                raise SessionError.coded(file, key, "expected_what", what="text", got=repr(v))
            out[key] = v
        elif key == "recalibration_interval_months":
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= 120):
                raise SessionError.coded(file, key, "expected_months", got=repr(v))
            out[key] = v
        else:
            raise SessionError.coded(
                file, key, "unknown_name", known=", ".join([*TEXTS, "recalibration_interval_months"])
            )
    return out


def load_lab_settings(path: str | Path | None = None) -> LabSettings:
    """The default settings, overridden by the lab's copy (or by `path` when given)."""
    doc, where = resource_json(FILE_NAME)
    base = _merge({}, doc, where)
    lab = Path(path) if path is not None else config_dir() / FILE_NAME
    sources = [where]
    if path is not None or lab.is_file():
        base = _merge(base, read_json_file(lab), str(lab))
        sources.append(str(lab))
    return LabSettings(**base, source=" + ".join(sources))


def recalibration_due(calibrated: str, months: int | None) -> str | None:
    """YYYY-MM-DD `months` after the calibration date, or None (then no due date is printed)."""
    if months is None or len(calibrated) < 10:
        return None
    y, m, d = int(calibrated[:4]), int(calibrated[5:7]), int(calibrated[8:10])
    m0 = m - 1 + months
    y, m = y + m0 // 12, m0 % 12 + 1
    dim = [31, 29 if (y % 4 == 0 and (y % 100 != 0 or y % 400 == 0)) else 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31]
    return f"{y:04d}-{m:02d}-{min(d, dim[m - 1]):02d}"


__all__ = ["LabSettings", "load_lab_settings", "recalibration_due"]
