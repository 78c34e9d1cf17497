"""The approval state a certificate is printed in: a draft (no number) or final.

Filled by the review flow from the registry; the report only prints it. `as_found` rows
and `drift_flags` come from app.registry (asfound.as_found, drift.flags).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Issue:
    number: str | None = None  # None: a draft, "DRAFT — not approved" on every page
    approved_by: str | None = None
    approved_utc: str | None = None
    comment: str | None = None
    supersedes: str | None = None  # the certificate number this one replaces (ISO/IEC 17025 §7.8.8)
    reason: str | None = None  # why it was re-issued
    as_found: list = field(default_factory=list)  # rows: id, reference, as_found, as_left
    as_found_from: str | None = None  # the earlier calibration: certificate number and date
    drift_flags: list = field(default_factory=list)  # {"quantity", "change", "limit"}
    drift_since: str | None = None  # the calibration the drift is measured from

    @property
    def draft(self) -> bool:
        return self.number is None


DRAFT = Issue()
