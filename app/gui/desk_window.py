"""The supervisor's desk: the review page and the registry browser in one window, on the
registry chosen like the command line's (--registry, INCLICAL_REGISTRY, settings, default)."""

from __future__ import annotations

import logging

from PySide6.QtWidgets import QLabel, QMainWindow, QTabWidget, QWidget

from ..core import messages
from ..core.errors import InclicalError
from ..registry import Registry
from .registry_browser import RegistryBrowser
from .review_page import ReviewPage

log = logging.getLogger(__name__)


class DeskWindow(QMainWindow):
    def __init__(self, registry_url: str | None = None, lang: str = "en", parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("inclical — supervisor's desk"))
        self.registry: Registry | None = None
        where = QLabel()
        try:
            self.registry = Registry(registry_url)
            where.setText(self.tr("Registry: {0}").format(self.registry.where))
        except InclicalError as e:
            log.warning("desk: %s", e)
            where.setText(messages.error_text(e, lang))
            where.setStyleSheet("color:#b00000;")
        self.review = ReviewPage(self.registry, lang)
        self.browser = RegistryBrowser(self.registry, lang)
        self.tabs = QTabWidget()
        self.tabs.addTab(self.review, self.tr("Review"))
        self.tabs.addTab(self.browser, self.tr("Registry"))
        self.setCentralWidget(self.tabs)
        self.statusBar().addPermanentWidget(where)
        self.browser.openFolder.connect(self.open_folder)
        self.review.decided.connect(lambda _sha: self.browser.search())
        if self.registry is not None:
            self.browser.search()
        self.resize(1280, 720)

    def open_folder(self, path: str) -> None:
        self.tabs.setCurrentWidget(self.review)
        self.review.open_folder(path)

    def closeEvent(self, event) -> None:  # noqa: N802 (Qt's name)
        if self.registry is not None:
            self.registry.close()
        super().closeEvent(event)
