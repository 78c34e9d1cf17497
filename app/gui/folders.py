"""Folders the workstation writes to: checked before the first file goes in, and an unwritable
one told to the operator in a dialog that names the folder and the system's reason (a bench
PC's terminal is one nobody reads)."""

from __future__ import annotations

import logging
import os
import tempfile

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QMessageBox, QWidget

log = logging.getLogger(__name__)


def folder_problem(folder: str | os.PathLike) -> str | None:
    """None if `folder` exists (or can be made) and takes a file; else the system's reason."""
    try:
        os.makedirs(folder, exist_ok=True)
        with tempfile.TemporaryFile(dir=os.fspath(folder), prefix=".inclical-write-test-"):
            pass
    except OSError as e:
        log.warning("folder %s is not writable: %s", folder, e)
        return e.strerror or str(e)
    return None


def unwritable_box(parent: QWidget | None, folder: str | os.PathLike, problem: str) -> QMessageBox:
    box = QMessageBox(
        QMessageBox.Icon.Warning,
        QCoreApplication.translate("Folders", "Folder not writable"),
        QCoreApplication.translate(
            "Folders",
            "The workstation cannot write to the folder\n{0}\n\n{1}.\n\nChoose another "
            "folder (Browse…), or ask the PC's administrator for write access to this one. Nothing was "
            "written.",
        ).format(os.fspath(folder), problem),
        QMessageBox.StandardButton.Ok,
        parent,
    )
    box.setObjectName("unwritable")
    return box


def tell_unwritable(parent: QWidget | None, folder: str | os.PathLike, problem: str) -> None:
    """Say in a dialog that `folder` cannot be written, and why."""
    unwritable_box(parent, folder, problem).exec()
