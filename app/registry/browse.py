"""What the registry browser shows, without Qt: a filtered list, and per probe its history
with the drift table (drift.history) and the integrity of each folder on this workstation."""

from __future__ import annotations

from dataclasses import dataclass

from . import drift
from .records import CalibrationRecord
from .review import integrity
from .store import Registry


@dataclass(frozen=True)
class ProbeHistory:
    serial: str
    model: str
    records: list[CalibrationRecord]  # not rejected, oldest first
    rows: list[dict]  # drift.history, one per record
    limits: dict[str, float]
    verification: list[int]  # verification positions per record (0: nothing was verified)

    def ratios(self, group: str) -> list[float | None]:
        """The plot's y for one limit group: largest |change| since the previous calibration
        as a fraction of the limit (1.0 = at the limit); None where there is nothing to
        compare (a calibration without verification positions): a gap, not "no change"."""
        return [r["ratio"].get(group) for r in self.rows]

    def missing(self, group: str) -> list[str | None]:
        """Why each calibration has no ratio for `group` (drift.history's `missing`), None where it has one."""
        return [r.get("missing", {}).get(group) for r in self.rows]


def search(
    registry: Registry, serial: str = "", status: str = "", since: str = "", until: str = "", operator: str = ""
) -> list[dict]:
    """Rows of `registry list` filtered as the browser asks (dates as YYYY-MM-DD, inclusive)."""
    keep = {
        c.sha256
        for c in registry.calibrations(
            serial=serial or None,
            operator=operator or None,
            since_utc=since or None,
            until_utc=f"{until}T23:59:59Z" if until else None,
        )
    }
    rows = [
        r for r in registry.list_rows(serial=serial or None, status=status or None) if r["calibration_sha256"] in keep
    ]
    for r in rows:
        r["files"] = None  # filled lazily by the view (it touches the disk)
    return rows


def history(registry: Registry, serial: str, model: str | None = None) -> ProbeHistory | None:
    recs = [c for c in registry.calibrations(serial=serial) if c.status != "rejected"]
    if model:
        recs = [c for c in recs if c.model == model]
    if not recs:
        return None
    model = recs[-1].model
    recs = [c for c in recs if c.model == model]
    cals = [c.calibration() for c in recs]
    return ProbeHistory(
        serial,
        model,
        recs,
        drift.history(cals, model),
        drift.limits_for(model),
        [len(c.verification) for c in cals],
    )


def files_state(registry: Registry, sha256: str) -> tuple[str, str | None]:
    rec = registry.calibration(sha256)
    return ("absent", None) if rec is None else integrity(rec)
