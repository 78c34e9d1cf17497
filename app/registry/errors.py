"""Typed errors of the registry; the CLI prints them as one line and exits 2."""

from __future__ import annotations

from app.core.errors import InclicalError


class RegistryError(InclicalError):
    """Something about the registry itself or a request to it that cannot be done."""


class RegistryUnavailable(RegistryError):
    """The registry cannot be reached or written now (down, locked, read-only, corrupt).

    `why` is our own words for the problem, a code of core/messages.py (its parameters in
    `params`); `driver_said` is what the database driver said, kept as it is (foreign data, shown
    in brackets after our sentence). Solve keeps its outputs and leaves the registration
    pending (see app.registry.pending).
    """

    def __init__(self, where: str, why: str, said: str = "", **params: object) -> None:
        from app.core import messages

        self.where = where
        self.why = why
        self.driver_said = said
        self.code = "registry_unavailable_said" if said else "registry_unavailable"
        self.params = {**params, "where": where, "why": why, "said": said}
        super().__init__(messages.text(self.code, self.params, "en"))


class RegistryTooNew(RegistryError):
    """The registry was migrated by a newer program: refused, and left as it is."""

    def __init__(self, where: str, revision: str) -> None:
        self.where = where
        self.revision = revision
        self.code, self.params = "registry_too_new", {"where": where, "revision": repr(revision)}
        super().__init__(
            f"registry {where}: its schema revision {revision!r} is newer than this program knows; "
            f"use the newer inclical (the registry was left untouched)"
        )


class TamperedError(RegistryError):
    """A file of a solved calibration no longer has the SHA-256 registered at solve time."""

    def __init__(self, file: str, registered: str, now: str) -> None:
        self.file = file
        self.registered = registered
        self.now = now
        self.code, self.params = "tampered", {"file": file, "now": now[:12], "registered": registered[:12]}
        super().__init__(
            f"{file}: changed since it was registered (SHA-256 {now[:12]}…, registered {registered[:12]}…); "
            f"nothing was approved"
        )


class NotRegistered(RegistryError):
    """A calibration folder the registry does not know."""
