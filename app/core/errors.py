"""Typed errors of the core; the CLI maps them to exit codes (formats.md)."""

from __future__ import annotations

from typing import Any


class InclicalError(Exception):
    """Base of every error the command line turns into a one-line message."""

    exit_code = 2


class SessionError(InclicalError):
    """A session/recording/calibration file that cannot be used: names the file and JSON path."""

    def __init__(
        self, file: str, path: str, problem: str, code: str = "", params: dict[str, Any] | None = None
    ) -> None:
        self.file = str(file)
        self.path = path
        self.problem = problem
        self.code = code  # core/messages.py: the problem in any language
        self.params = dict(params or {})
        super().__init__(self._where() + problem)

    def _where(self) -> str:
        return f"{self.file}: {self.path}: " if self.path else f"{self.file}: "

    @classmethod
    def coded(cls, file: str, path: str, code: str, **params: Any) -> SessionError:
        """An error whose English problem is made from its code (core/messages.py)."""
        from . import messages

        return cls(file, path, messages.text(code, params, "en"), code, params)

    def text(self, lang: str = "en") -> str:
        """The line in `lang` where the problem has a code (file and JSON path as they are)."""
        from . import messages

        return self._where() + (messages.text(self.code, self.params, lang) if self.code else self.problem)


class SolveError(InclicalError):
    """The data were read but cannot give an accepted calibration (a failed quality gate)."""

    exit_code = 3

    def __init__(
        self,
        gate: str,
        message: str,
        positions: list[str] | None = None,
        code: str = "",
        params: dict[str, Any] | None = None,
    ) -> None:
        self.gate = gate
        self.positions = list(positions or [])
        self.message = message
        self.code = code  # core/messages.py: the message in any language
        self.params = dict(params or {})
        super().__init__(f"{gate}: {message}")

    @classmethod
    def coded(cls, gate: str, code: str, positions: list[str] | None = None, **params: Any) -> SolveError:
        """A failure whose English message is made from its code (core/messages.py)."""
        from . import messages

        return cls(gate, messages.text(code, params, "en"), positions, code, params)

    def failures(self) -> list[dict[str, Any]]:
        """The gate failures as calibration.json records them."""
        d: dict[str, Any] = {"gate": self.gate, "message": self.message, "positions": list(self.positions)}
        if self.code:
            d.update(code=self.code, params=dict(self.params))
        return [d]

    def text(self, lang: str = "en") -> str:
        """One line per failure, in `lang`."""
        from . import messages

        return "; ".join(messages.failure_dict_line(f, lang) for f in self.failures())


class SensorFault(SolveError):
    """Faults found in the raw data of a triad before the fit (app.core.diagnose): each a gate failure."""

    def __init__(self, failures: list[dict[str, Any]]) -> None:
        self.faults = [dict(f) for f in failures]
        first = self.faults[0]
        super().__init__(
            first["gate"], first["message"], first.get("positions"), first.get("code", ""), first.get("params")
        )

    def failures(self) -> list[dict[str, Any]]:
        return [dict(f) for f in self.faults]


class SolveCancelled(Exception):
    """Raised inside the solver when its cancel flag is set."""


def check_format(
    doc: dict[str, Any], fmt: str, version: int, file: str, prefix: str = "", *, required: bool = True
) -> int:
    """The `format` / `version` rule of formats.md for any of our documents; returns the version.

    A wrong format, a non-integer version or one newer than this reader is a SessionError
    naming the file and the field (prefix, e.g. "line 1: ", places it in a line-based file).
    With required=False (hand-edited lab files) a missing format or version means this
    program's own; a present one is checked as always.
    """
    if doc.get("format", None if required else fmt) != fmt:
        raise SessionError(file, f"{prefix}format", f'expected "{fmt}", got {doc.get("format")!r}')
    ver = doc.get("version", None if required else version)
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 1:
        raise SessionError(file, f"{prefix}version", f"expected a positive integer, got {ver!r}")
    if ver > version:
        raise SessionError(file, f"{prefix}version", f"version {ver} is newer than this program reads ({version})")
    return ver


class CalibrationRejected(InclicalError):
    """A valid calibration whose quality gates failed ("accepted": false): not to be applied."""

    exit_code = 3

    def __init__(self, file: str, reasons: list[str]) -> None:
        self.file = str(file)
        self.reasons = list(reasons)
        first = " ".join(reasons[0].split()) if reasons else "no reason recorded"
        more = f" (+{len(reasons) - 1} more)" if len(reasons) > 1 else ""
        super().__init__(
            f"{self.file}: this calibration was rejected by its quality gates: {first}{more}; "
            "--allow-rejected applies it anyway"
        )
