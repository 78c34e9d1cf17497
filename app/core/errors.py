"""Typed errors of the core; the CLI maps them to exit codes (formats.md)."""

from __future__ import annotations


class InclicalError(Exception):
    """Base of every error the command line turns into a one-line message."""

    exit_code = 2


class SessionError(InclicalError):
    """A session/recording/calibration file that cannot be used: names the file and JSON path."""

    def __init__(self, file: str, path: str, problem: str) -> None:
        self.file = str(file)
        self.path = path
        self.problem = problem
        where = f"{self.file}: {path}: " if path else f"{self.file}: "
        super().__init__(where + problem)


class SolveError(InclicalError):
    """The data were read but cannot give an accepted calibration (a failed quality gate)."""

    exit_code = 3

    def __init__(self, gate: str, message: str, positions: list[str] | None = None) -> None:
        self.gate = gate
        self.positions = list(positions or [])
        self.message = message
        super().__init__(f"{gate}: {message}")


class SolveCancelled(Exception):
    """Raised inside the solver when its cancel flag is set."""
