"""Translated text for the Qt-free parts of the workflow.

`translate(context, text)` is Qt's `QCoreApplication.translate` once QtCore is loaded (the
GUI and the headless replay load it), and the English source text otherwise, so that the
capture session runs and is tested without Qt while every sentence it says is still found
by `pyside6-lupdate` and shown in the operator's language.
"""

from __future__ import annotations

import logging
import sys
from typing import Any

log = logging.getLogger(__name__)


def translate(context: str, text: str) -> str:
    qtcore = sys.modules.get("PySide6.QtCore")
    if qtcore is None:
        return text
    return str(qtcore.QCoreApplication.translate(context, text))


def install_catalogue(app: Any, lang: str) -> Any:
    """Load our catalogue for `lang` (resources/translations) into the Qt application `app`
    and return the QTranslator (keep it alive). The GUI adds Qt's own catalogue on top
    (app/gui/i18n.py); the headless replay needs only ours."""
    from PySide6.QtCore import QTranslator

    from ..resources import TRANSLATIONS, resource_path

    ours = QTranslator(app)
    with resource_path(*TRANSLATIONS, f"inclical_{lang}.qm") as qm:
        if not ours.load(str(qm)):
            raise FileNotFoundError(f"missing or unreadable translation {qm}")
    app.installTranslator(ours)
    return ours
