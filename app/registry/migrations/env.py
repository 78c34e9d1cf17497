"""Alembic environment: always run from app.registry.migrate on a connection it opened.

No alembic.ini and no URL here: the program passes the connection (already inside its
transaction) through `config.attributes`, so an installed or frozen package migrates
without anything in the working directory.
"""

from alembic import context

from app.registry.schema import metadata

connection = context.config.attributes.get("connection")
if connection is None:
    raise RuntimeError("app.registry migrations run only through app.registry.migrate (no connection given)")
context.configure(connection=connection, target_metadata=metadata, render_as_batch=True)
with context.begin_transaction():
    context.run_migrations()
