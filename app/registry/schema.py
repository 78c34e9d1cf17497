"""The registry's tables (SQLAlchemy Core) as the newest migration leaves them.

One schema for SQLite and PostgreSQL. Times are UTC text `YYYY-MM-DDTHH:MM:SSZ`, the form
every other file of the program uses, so both databases hold and sort them alike. The
migrations in `migrations/versions` build exactly this (a test compares them).
"""

from __future__ import annotations

from sqlalchemy import (
    CheckConstraint,
    Column,
    ForeignKey,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    UniqueConstraint,
)

metadata = MetaData(
    naming_convention={
        "ix": "ix_%(column_0_label)s",
        "uq": "uq_%(table_name)s_%(column_0_name)s",
        "ck": "ck_%(table_name)s_%(constraint_name)s",
        "fk": "fk_%(table_name)s_%(column_0_name)s_%(referred_table_name)s",
        "pk": "pk_%(table_name)s",
    }
)

CALIBRATION_STATUSES = ("pending", "approved", "rejected")
CERTIFICATE_STATUSES = ("valid", "superseded")
DECISIONS = ("approve", "reject", "reissue")

#: the one row every writing transaction locks first: it serialises writers on both
#: databases and holds the last certificate number issued
COUNTER_CERTIFICATE = "certificate"

probes = Table(
    "probes",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("model", String(64), nullable=False),
    Column("serial", String(64), nullable=False),
    Column("first_seen_utc", String(20), nullable=False),
    UniqueConstraint("model", "serial", name="uq_probes_model_serial"),
)

sessions = Table(
    "sessions",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("sha256", String(64), nullable=False, unique=True),
    Column("probe_id", Integer, ForeignKey("probes.id"), nullable=False),
    Column("operator", String(200), nullable=False),
    Column("started_utc", String(20), nullable=False),
    Column("site", String(200), nullable=False),
    Column("file_name", String(255), nullable=False),
    Column("positions", Integer, nullable=False),
    Column("registered_utc", String(20), nullable=False),
)

calibrations = Table(
    "calibrations",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("sha256", String(64), nullable=False, unique=True),
    Column("probe_id", Integer, ForeignKey("probes.id"), nullable=False, index=True),
    Column("session_id", Integer, ForeignKey("sessions.id"), nullable=False),
    Column("created_utc", String(20), nullable=False),
    Column("registered_utc", String(20), nullable=False),
    Column("status", String(16), nullable=False),
    Column("folder", Text, nullable=False),
    Column("workstation", String(255), nullable=False),
    Column("document", Text, nullable=False),  # the exact calibration.json text
    # revision 0002: what the certificate shows beside the coefficients
    Column("as_found", Text, nullable=True),  # JSON: verification with the earlier coefficients
    Column("drift_flags", Text, nullable=True),  # JSON list of flags beyond the probe model's limits
    CheckConstraint("status IN ('pending', 'approved', 'rejected')", name="status"),
)

certificates = Table(
    "certificates",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("number", Integer, nullable=False, unique=True),
    Column("label", String(32), nullable=False, unique=True),
    Column("calibration_id", Integer, ForeignKey("calibrations.id"), nullable=False, index=True),
    Column("issued_utc", String(20), nullable=False),
    Column("approved_by", String(200), nullable=False),
    Column("status", String(16), nullable=False),
    Column("supersedes_id", Integer, ForeignKey("certificates.id"), nullable=True),
    Column("reason", Text, nullable=True),
    Column("pdf_sha256", String(64), nullable=True),
    CheckConstraint("status IN ('valid', 'superseded')", name="status"),
)

decisions = Table(
    "decisions",
    metadata,
    Column("id", Integer, primary_key=True),
    Column("calibration_id", Integer, ForeignKey("calibrations.id"), nullable=False, index=True),
    Column("decision", String(16), nullable=False),
    Column("by", String(200), nullable=False),
    Column("comment", Text, nullable=True),
    Column("decided_utc", String(20), nullable=False),
    Column("certificate_id", Integer, ForeignKey("certificates.id"), nullable=True),
    Column("workstation", String(255), nullable=False),
    CheckConstraint("decision IN ('approve', 'reject', 'reissue')", name="decision"),
)

counters = Table(
    "counters",
    metadata,
    Column("name", String(32), primary_key=True),
    Column("value", Integer, nullable=False),
)
