"""What the workstation remembers between runs, in one INI file of the user's configuration
folder: `workstation.ini` in ~/.config/inclical on Linux (%LOCALAPPDATA%\\inclical on Windows),
or in $INCLICAL_CONFIG_DIR (the tests point it at a temporary folder).

It holds the last port and baud rate, the operator, stand and site, the folders for sessions
and calibrations, the language, the window's geometry, the recent sessions and the capture
keys (`keys/<action>`, see keys.py). Nothing here is needed: a missing or unreadable file
means the defaults; a file that cannot be written is logged and said once in the status bar.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from PySide6.QtCore import QByteArray, QSettings

from ..core.userconfig import WORKSTATION_INI, data_dir, workstation_ini

log = logging.getLogger(__name__)

SETTINGS_FILE = WORKSTATION_INI
RECENT_MAX = 8


def settings_path() -> Path:
    return workstation_ini()


def default_sessions_dir() -> Path:
    return data_dir() / "sessions"


def default_calibrations_dir() -> Path:
    return data_dir() / "calibrations"


class WorkstationSettings:
    """Typed access to workstation.ini (QSettings, INI format, UTF-8)."""

    def __init__(self, path: str | Path | None = None) -> None:
        self.path = Path(path) if path is not None else settings_path()
        self._q = QSettings(str(self.path), QSettings.Format.IniFormat)

    # ------------------------------------------------------------------ values
    def text(self, key: str, default: str = "") -> str:
        value = self._q.value(key)
        return default if value is None else str(value)

    def number(self, key: str, default: float | None = None) -> float | None:
        value = self._q.value(key)
        if value is None or value == "":
            return default
        try:
            return float(value)
        except (TypeError, ValueError):
            log.warning("%s: %s = %r is not a number; ignored", self.path, key, value)
            return default

    def raw(self, key: str) -> Any:
        return self._q.value(key)

    def set(self, key: str, value: Any) -> None:
        self._q.setValue(key, value)

    def geometry(self) -> QByteArray | None:
        value = self._q.value("window/geometry")
        return value if isinstance(value, QByteArray) and not value.isEmpty() else None

    def language(self) -> str | None:
        lang = self.text("ui/language")
        return lang or None

    # ---------------------------------------------------------------- recent
    def recent_sessions(self) -> list[str]:
        value = self._q.value("recent/sessions")
        if value is None:
            return []
        items = value if isinstance(value, list) else [value]
        return [str(v) for v in items if str(v)][:RECENT_MAX]

    def add_recent(self, path: str | Path) -> None:
        p = str(Path(path).resolve())
        self._q.setValue("recent/sessions", ([p] + [r for r in self.recent_sessions() if r != p])[:RECENT_MAX])

    def remove_recent(self, path: str) -> None:
        self._q.setValue("recent/sessions", [r for r in self.recent_sessions() if r != path])

    def clear_recent(self) -> None:
        self._q.remove("recent/sessions")

    # ---------------------------------------------------------------- saving
    def save(self) -> str | None:
        """Write the file now; returns what went wrong (logged), or None."""
        self._q.sync()
        status = self._q.status()
        if status == QSettings.Status.NoError:
            return None
        problem = {
            QSettings.Status.AccessError: "cannot be written (access denied or no such folder)",
            QSettings.Status.FormatError: "is not an INI file",
        }.get(status, str(status))
        log.error("settings %s %s; the workstation's settings are not remembered", self.path, problem)
        return f"{self.path} {problem}"
