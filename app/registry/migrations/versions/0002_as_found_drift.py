"""Calibrations keep the as-found verification and the drift flags shown on the certificate.

Revision ID: 0002
Revises: 0001
"""

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.add_column("calibrations", sa.Column("as_found", sa.Text, nullable=True))
    op.add_column("calibrations", sa.Column("drift_flags", sa.Text, nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("calibrations") as batch:
        batch.drop_column("drift_flags")
        batch.drop_column("as_found")
