"""The first registry: probes, sessions, calibrations, certificates, decisions, counters.

Revision ID: 0001
Revises:
"""

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "probes",
        sa.Column("id", sa.Integer, primary_key=True),
        sa.Column("model", sa.String(64), nullable=False),
        sa.Column("serial", sa.String(64), nullable=False),
        sa.Column("first_seen_utc", sa.String(20), nullable=False),
        sa.UniqueConstraint("model", "serial", name="uq_probes_model_serial"),
    )
    op.create_table(
        "sessions",
        sa.Column("id", sa.Integer, primary_key=True),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column(
            "probe_id", sa.Integer, sa.ForeignKey("probes.id", name="fk_sessions_probe_id_probes"), nullable=False
        ),
        sa.Column("operator", sa.String(200), nullable=False),
        sa.Column("started_utc", sa.String(20), nullable=False),
        sa.Column("site", sa.String(200), nullable=False),
        sa.Column("file_name", sa.String(255), nullable=False),
        sa.Column("positions", sa.Integer, nullable=False),
        sa.Column("registered_utc", sa.String(20), nullable=False),
        sa.UniqueConstraint("sha256", name="uq_sessions_sha256"),
    )
    op.create_table(
        "calibrations",
        sa.Column("id", sa.Integer, primary_key=True),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column(
            "probe_id", sa.Integer, sa.ForeignKey("probes.id", name="fk_calibrations_probe_id_probes"), nullable=False
        ),
        sa.Column(
            "session_id",
            sa.Integer,
            sa.ForeignKey("sessions.id", name="fk_calibrations_session_id_sessions"),
            nullable=False,
        ),
        sa.Column("created_utc", sa.String(20), nullable=False),
        sa.Column("registered_utc", sa.String(20), nullable=False),
        sa.Column("status", sa.String(16), nullable=False),
        sa.Column("folder", sa.Text, nullable=False),
        sa.Column("workstation", sa.String(255), nullable=False),
        sa.Column("document", sa.Text, nullable=False),
        sa.UniqueConstraint("sha256", name="uq_calibrations_sha256"),
        sa.CheckConstraint("status IN ('pending', 'approved', 'rejected')", name="ck_calibrations_status"),
    )
    op.create_index("ix_calibrations_probe_id", "calibrations", ["probe_id"])
    op.create_table(
        "certificates",
        sa.Column("id", sa.Integer, primary_key=True),
        sa.Column("number", sa.Integer, nullable=False),
        sa.Column("label", sa.String(32), nullable=False),
        sa.Column(
            "calibration_id",
            sa.Integer,
            sa.ForeignKey("calibrations.id", name="fk_certificates_calibration_id_calibrations"),
            nullable=False,
        ),
        sa.Column("issued_utc", sa.String(20), nullable=False),
        sa.Column("approved_by", sa.String(200), nullable=False),
        sa.Column("status", sa.String(16), nullable=False),
        sa.Column(
            "supersedes_id",
            sa.Integer,
            sa.ForeignKey("certificates.id", name="fk_certificates_supersedes_id_certificates"),
            nullable=True,
        ),
        sa.Column("reason", sa.Text, nullable=True),
        sa.Column("pdf_sha256", sa.String(64), nullable=True),
        sa.UniqueConstraint("number", name="uq_certificates_number"),
        sa.UniqueConstraint("label", name="uq_certificates_label"),
        sa.CheckConstraint("status IN ('valid', 'superseded')", name="ck_certificates_status"),
    )
    op.create_index("ix_certificates_calibration_id", "certificates", ["calibration_id"])
    op.create_table(
        "decisions",
        sa.Column("id", sa.Integer, primary_key=True),
        sa.Column(
            "calibration_id",
            sa.Integer,
            sa.ForeignKey("calibrations.id", name="fk_decisions_calibration_id_calibrations"),
            nullable=False,
        ),
        sa.Column("decision", sa.String(16), nullable=False),
        sa.Column("by", sa.String(200), nullable=False),
        sa.Column("comment", sa.Text, nullable=True),
        sa.Column("decided_utc", sa.String(20), nullable=False),
        sa.Column(
            "certificate_id",
            sa.Integer,
            sa.ForeignKey("certificates.id", name="fk_decisions_certificate_id_certificates"),
            nullable=True,
        ),
        sa.Column("workstation", sa.String(255), nullable=False),
        sa.CheckConstraint("decision IN ('approve', 'reject', 'reissue')", name="ck_decisions_decision"),
    )
    op.create_index("ix_decisions_calibration_id", "decisions", ["calibration_id"])
    counters = op.create_table(
        "counters",
        sa.Column("name", sa.String(32), primary_key=True),
        sa.Column("value", sa.Integer, nullable=False),
    )
    op.bulk_insert(counters, [{"name": "certificate", "value": 0}])


def downgrade() -> None:
    for t in ("decisions", "certificates", "calibrations", "sessions", "probes", "counters"):
        op.drop_table(t)
