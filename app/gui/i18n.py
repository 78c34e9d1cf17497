"""Languages: our translations (resources/translations) plus Qt's own for standard buttons.

The language is --lang when given, else the system locale (Russian for ru_*, English
otherwise). English is the source language; its catalogue is an identity one, shipped so
both languages load the same way.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QTranslator

from ..workflow.text import install_catalogue

LANGUAGES = ("en", "ru")
log = logging.getLogger(__name__)


def pick_language(requested: str | None, system: QLocale | None = None) -> str:
    if requested:
        if requested not in LANGUAGES:
            raise ValueError(f"unknown language {requested!r}; expected one of {', '.join(LANGUAGES)}")
        return requested
    name = (system or QLocale.system()).name()
    return "ru" if name.startswith("ru") else "en"


def install_translators(app: QCoreApplication, lang: str) -> list[QTranslator]:
    """Load and install the catalogues for `lang`; returns them (keep them alive)."""
    out: list[QTranslator] = []
    qt = QTranslator(app)
    qt_dir = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
    if qt.load(f"qtbase_{lang}", qt_dir):
        app.installTranslator(qt)
        out.append(qt)
    elif lang != "en":  # English is Qt's source language: nothing to load
        # the bundle keeps qtbase_ru (installer/inclical.spec); without it Qt's dialogs speak English
        log.warning(
            "Qt's own translations qtbase_%s are not in %s: standard buttons and dialogs stay in English", lang, qt_dir
        )
    out.append(install_catalogue(app, lang))  # installed last: asked first
    # one rule for numbers in the whole UI and the certificate, in both languages: a decimal
    # point and no digit grouping, so what is read off a screen types into a file unchanged
    # (README, "Numbers"); words, dates and Qt's own dialogs still follow `lang`
    numbers = QLocale.c()
    numbers.setNumberOptions(QLocale.NumberOption.OmitGroupSeparator | QLocale.NumberOption.RejectGroupSeparator)
    QLocale.setDefault(numbers)
    return out


@contextmanager
def ui_language(app: QCoreApplication, lang: str) -> Iterator[list[QTranslator]]:
    """The application in `lang` while a window runs, then as it was before.

    The catalogues are children of the application and the number locale is process-wide, so
    without this an in-process caller of `inclical gui` or `desk` (the tests, a program embedding
    the window) would keep the last window's language for every later window and text.
    """
    locale = QLocale()
    translators = install_translators(app, lang)
    try:
        yield translators
    finally:
        for t in translators:
            app.removeTranslator(t)
            t.deleteLater()
        QLocale.setDefault(locale)
