"""Typed errors of the core; the CLI maps them to exit codes (formats.md)."""

from __future__ import annotations

from typing import Any, Self


class InclicalError(Exception):
    """Base of every error the command line turns into a one-line message.

    One made by `said(code, **params)` carries a code of core/messages.py, so each view words
    it in its own language (`text(lang)`); str() is always the English line (the log's).
    """

    exit_code = 2
    code: str = ""
    params: dict[str, Any]

    @classmethod
    def said(cls, code: str, **params: Any) -> Self:
        """An error of a class built from one message, worded from `code` (English in str())."""
        from . import messages

        e = cls(messages.text(code, params, "en"))
        e.code, e.params = code, dict(params)
        return e

    def text(self, lang: str = "en") -> str:
        """The line in `lang` where the error has a code, else as it is."""
        from . import messages

        return messages.text(self.code, getattr(self, "params", {}), lang) if self.code else str(self)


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

    def _where(self, lang: str = "en") -> str:
        from . import messages

        path = messages.location(self.path, lang)
        return f"{self.file}: {path}: " if path else f"{self.file}: "

    @classmethod
    def coded(cls, file: str, path: str, code: str, **params: Any) -> SessionError:
        """An error whose English problem is made from its code (core/messages.py)."""
        from . import messages

        return cls(file, path, messages.text(code, params, "en"), code, params)

    def text(self, lang: str = "en") -> str:
        """The line in `lang` where the problem has a code (file and JSON path as they are)."""
        from . import messages

        return self._where(lang) + (messages.text(self.code, self.params, lang) if self.code else self.problem)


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
        raise SessionError.coded(file, f"{prefix}format", "expected_format", format=fmt, got=repr(doc.get("format")))
    ver = doc.get("version", None if required else version)
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 1:
        raise SessionError.coded(file, f"{prefix}version", "expected_positive_integer", got=repr(ver))
    if ver > version:
        raise SessionError.coded(file, f"{prefix}version", "version_too_new", version=ver, reads=version)
    return ver


class CalibrationRejected(InclicalError):
    """A valid calibration whose quality gates failed ("accepted": false): not to be applied."""

    exit_code = 3

    def __init__(self, file: str, failures: list[dict[str, Any]], fitted: bool = True) -> None:
        self.file = str(file)
        self.failures = [dict(f) for f in failures]
        # a gate that stopped the solve before the fit leaves no coefficients: nothing to apply
        self.code = "apply_rejected" if fitted else "apply_rejected_unfitted"
        self.params = {}
        super().__init__(self.text("en"))

    @property
    def reasons(self) -> list[str]:
        from . import messages

        return [messages.failure_dict_line(f, "en") for f in self.failures]

    def text(self, lang: str = "en") -> str:
        from . import messages

        lines = [" ".join(messages.failure_dict_line(f, lang).split()) for f in self.failures]
        first = lines[0] if lines else messages.text("no_reason", {}, lang)
        more = messages.text("more_reasons", {"n": len(lines) - 1}, lang) if len(lines) > 1 else ""
        return f"{self.file}: " + messages.text(self.code, {"first": first, "more": more}, lang)
