"""Help ▸ Manual (F1): the operator's manual shipped with the program (resources/manual, read
through importlib.resources like every resource), in the workstation's language."""

from __future__ import annotations

import logging

from PySide6.QtWidgets import QDialog, QDialogButtonBox, QTextBrowser, QVBoxLayout, QWidget

from ..resources import resource

log = logging.getLogger(__name__)


def manual_text(lang: str) -> str:
    """The manual in `lang` (Markdown), English where there is none in that language."""
    for name in (f"manual_{lang}.md", "manual_en.md"):
        node = resource("manual", name)
        if node.is_file():
            return node.read_text(encoding="utf-8")
        log.warning("the manual %s is not installed", name)
    raise FileNotFoundError("resources/manual/manual_en.md is missing from this installation")


class ManualDialog(QDialog):
    def __init__(self, lang: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("manual")
        self.setWindowTitle(self.tr("inclical manual"))
        self.text = QTextBrowser()
        self.text.setOpenExternalLinks(True)
        try:
            self.text.setMarkdown(manual_text(lang))
        except (OSError, UnicodeDecodeError) as e:
            log.exception("cannot read the manual")
            self.text.setPlainText(self.tr("The manual cannot be read: {0}").format(str(e)))
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.close)
        lay = QVBoxLayout(self)
        lay.addWidget(self.text)
        lay.addWidget(buttons)
        self.resize(720, 560)
