"""Keys for the capture page: the operator's hands are on the stand, so every action that
matters there has a key that works wherever the focus is (a foot switch that types one works
the same way). The defaults can be changed per workstation in the settings file
(workstation.ini, see settings.py: section [keys], e.g. `capture=F12, Space`).
"""

from __future__ import annotations

import logging

from PySide6.QtCore import Qt
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import QAbstractButton, QWidget

from .settings import WorkstationSettings

log = logging.getLogger(__name__)

DEFAULT_KEYS: dict[str, tuple[str, ...]] = {
    "capture": ("Space", "Return", "Enter"),
    "override": ("Shift+Space",),
    "redo": ("Backspace",),
    "skip": ("Ctrl+Right",),
    "move": ("M",),
    "finish": ("Ctrl+Return",),
}


def keys_for(action: str) -> list[QKeySequence]:
    """The key sequences of an action: the settings' if set (and valid), else the defaults."""
    configured = WorkstationSettings().raw(f"keys/{action}")
    names = DEFAULT_KEYS[action]
    if configured:
        text = ", ".join(configured) if isinstance(configured, list) else str(configured)
        parsed = [QKeySequence(k.strip()) for k in text.split(",") if k.strip()]
        if parsed and all(not k.isEmpty() for k in parsed):
            return parsed
        log.error("settings keys/%s = %r is not a list of keys; using %s", action, configured, ", ".join(names))
    return [QKeySequence(n) for n in names]


def bind_keys(page: QWidget, button: QAbstractButton, action: str) -> list[QShortcut]:
    """Press `button` on the action's keys while `page` is shown, and show the first key on it."""
    seqs = keys_for(action)
    shortcuts = []
    for seq in seqs:
        sc = QShortcut(seq, page)
        sc.setContext(Qt.ShortcutContext.WindowShortcut)
        sc.setAutoRepeat(False)  # a held foot switch captures once
        sc.activated.connect(lambda b=button: b.click() if b.isVisible() and b.isEnabled() else None)
        shortcuts.append(sc)
    # a PC keyboard's main Enter key is Qt's Return (Qt's Enter is the keypad's)
    label = seqs[0].toString(QKeySequence.SequenceFormat.NativeText).replace("Return", "Enter")
    button.setText(f"{button.text()}  [{label}]")
    button.setToolTip(", ".join(s.toString(QKeySequence.SequenceFormat.NativeText) for s in seqs))
    return shortcuts
