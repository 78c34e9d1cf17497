"""What the details page asks before the first position, and what a session keeps of it.

Qt-free: the problems it names are translated through app.workflow.text.
"""

from __future__ import annotations

import datetime as _dt
import logging
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..core.filelock import lock_path
from ..core.plan import DEFAULT_STAGE1_AZIMUTH_DEG
from ..core.session import Session
from .text import translate

log = logging.getLogger(__name__)


@dataclass
class SessionDetails:
    """What the details page asks before the first position."""

    probe_model: str = ""
    probe_serial: str = ""
    operator: str = ""
    stand: str = ""
    site_name: str = ""
    latitude_deg: float | None = None
    longitude_deg: float | None = None
    date: str = field(default_factory=lambda: _dt.date.today().isoformat())
    total_field_nt: float | None = None
    dip_deg: float | None = None
    declination_deg: float | None = None
    stage1_limb_deg: float = DEFAULT_STAGE1_AZIMUTH_DEG
    verification: bool = True

    def problems(self) -> list[str]:
        """Missing or impossible entries, one translated line each (empty when fine)."""
        out = []
        if not self.probe_model.strip():
            out.append(translate("Workflow", "Enter the probe model."))
        if not self.probe_serial.strip():
            out.append(translate("Workflow", "Enter the probe serial number."))
        if not self.operator.strip():
            out.append(translate("Workflow", "Enter the operator's name."))
        if self.latitude_deg is not None and not -90 <= self.latitude_deg <= 90:
            out.append(translate("Workflow", "Latitude must be between -90° and 90°."))
        if self.longitude_deg is not None and not -180 <= self.longitude_deg <= 360:
            out.append(translate("Workflow", "Longitude must be between -180° and 360°."))
        if self.dip_deg is not None and not -90 <= self.dip_deg <= 90:
            out.append(translate("Workflow", "Dip must be between -90° and 90°."))
        if self.total_field_nt is not None and not 1000 <= self.total_field_nt <= 100000:
            out.append(translate("Workflow", "Total field must be between 1000 and 100000 nT."))
        if not 0 <= self.stage1_limb_deg < 360:
            out.append(translate("Workflow", "The stage 1 azimuth limb setting must be in 0…360°."))
        try:
            _dt.date.fromisoformat(self.date)
        except ValueError:
            out.append(translate("Workflow", "The date must be YYYY-MM-DD."))
        return out

    def site(self) -> dict:
        d: dict[str, Any] = {"name": self.site_name, "stand": self.stand}
        for key in ("latitude_deg", "longitude_deg", "total_field_nt", "dip_deg", "declination_deg"):
            v = getattr(self, key)
            if v is not None:
                d[key] = float(v)
        d["date"] = self.date
        return d

    @classmethod
    def from_session(cls, s: Session) -> SessionDetails:
        site = s.site or {}
        plan = s.extra.get("plan", {}) if isinstance(s.extra.get("plan"), dict) else {}
        return cls(
            probe_model=str(s.probe.get("model", "")),
            probe_serial=str(s.probe.get("serial", "")),
            operator=s.operator,
            stand=str(site.get("stand", "")),
            site_name=str(site.get("name", "")),
            latitude_deg=site.get("latitude_deg"),
            longitude_deg=site.get("longitude_deg"),
            date=str(site.get("date", s.started_utc[:10] or _dt.date.today().isoformat())),
            total_field_nt=site.get("total_field_nt"),
            dip_deg=site.get("dip_deg"),
            declination_deg=site.get("declination_deg"),
            stage1_limb_deg=float(plan.get("stage1_limb_deg", DEFAULT_STAGE1_AZIMUTH_DEG)),
            verification=bool(plan.get("verification", True)),
        )


SESSION_SUFFIX = ".session.json"


def new_session_path(folder: str | os.PathLike, serial: str, date: str) -> Path:
    """FOLDER/<serial>-<YYYYMMDD>-<NN>.session.json, NN the first counter with neither a file nor
    a lock of that name: the second probe of a day never lands in the first one's session."""
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "_", serial.strip() or "probe").strip("._") or "probe"
    day = re.sub(r"[^0-9]", "", date)[:8] or "undated"
    base = Path(folder)
    for n in range(1, 1000):
        p = base / f"{safe}-{day}-{n:02d}{SESSION_SUFFIX}"
        if not p.exists() and not lock_path(p).exists():
            return p
    return base / f"{safe}-{day}-{_dt.datetime.now().strftime('%H%M%S')}{SESSION_SUFFIX}"
