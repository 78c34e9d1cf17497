"""The lab registry: probes, sessions, calibrations, certificates and review decisions.

No Qt. SQLAlchemy Core over SQLite (the default, a file in the user's data directory) or
PostgreSQL (psycopg 3), migrated by the Alembic scripts in `migrations/`. The one place
that numbers certificates (store.Registry._issue).

    location  which URL: --registry, INCLICAL_REGISTRY, settings, default SQLite file
    engine    engine per URL with each database's locking; driver errors in words
    migrate   Alembic upgrade from the package; newer registries refused untouched
    schema    the tables
    records   typed records crossing the boundary
    store     Registry: register / approve / reject / reissue / read back
    drift     coefficient and verification drift per probe, limits per probe model
    asfound   verification errors of a session with an earlier calibration's coefficients
    folder    a calibration folder on disk: its files, hashes, pending marker
"""

from .errors import NotRegistered, RegistryError, RegistryTooNew, RegistryUnavailable, TamperedError
from .records import CalibrationRecord, CertificateRecord, Registration
from .store import Registry

__all__ = [
    "Registry",
    "Registration",
    "CalibrationRecord",
    "CertificateRecord",
    "RegistryError",
    "RegistryUnavailable",
    "RegistryTooNew",
    "TamperedError",
    "NotRegistered",
]
