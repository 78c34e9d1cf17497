"""Translated text for the Qt-free parts of the workflow.

`translate(context, text)` is Qt's `QCoreApplication.translate` once QtCore is loaded (the
GUI and the headless replay load it), and the English source text otherwise, so that the
capture session runs and is tested without Qt while every sentence it says is still found
by `pyside6-lupdate` and shown in the operator's language.
"""

from __future__ import annotations

import logging
import sys

log = logging.getLogger(__name__)


def translate(context: str, text: str) -> str:
    qtcore = sys.modules.get("PySide6.QtCore")
    if qtcore is None:
        return text
    return str(qtcore.QCoreApplication.translate(context, text))
