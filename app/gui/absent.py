"""What a GUI cell says where it has no value: why it is empty, in words, never a bare dash.

The certificate does the same with its own catalogue (app/report/strings.py: "not given",
"not reported by the probe", "n/a" for an angle undefined at an attitude); these are the
GUI's words for the same cases, through the Qt translation files like every visible text.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication

# each call spells its context and text out: lupdate reads only literal translate() calls


def not_given() -> str:
    """A value the session or the plan does not state."""
    return QCoreApplication.translate("Absent", "not given")


def not_reported() -> str:
    """A quantity the probe sends no channel for (its temperature)."""
    return QCoreApplication.translate("Absent", "not reported by the probe")


def no_frames() -> str:
    """The live readout before the first frames arrive, or a position captured without any."""
    return QCoreApplication.translate("Absent", "no frames yet")


def undefined_vertical() -> str:
    """Azimuth and toolface of a (near-)vertical attitude: no horizontal direction to refer to."""
    return QCoreApplication.translate("Absent", "undefined (vertical)")


def not_read() -> str:
    """A stand reading not taken at this position (the quadrant is read at verification positions)."""
    return QCoreApplication.translate("Absent", "not read")


def no_quadrant() -> str:
    """A zenith error without its reference: the quadrant was not read there."""
    return QCoreApplication.translate("Absent", "no quadrant reading")


def no_limb() -> str:
    """An azimuth error without its reference: the limb was not read there."""
    return QCoreApplication.translate("Absent", "no limb reading")


def not_fitted() -> str:
    """A residual of a position the fit did not use (verification positions, or left out)."""
    return QCoreApplication.translate("Absent", "not in the fit")


def not_recorded() -> str:
    """A channel the session file has no column for."""
    return QCoreApplication.translate("Absent", "not recorded")


def no_verification() -> str:
    """A verification figure of a calibration recorded without verification positions."""
    return QCoreApplication.translate("Absent", "no verification")


def not_in_calibration() -> str:
    """A coefficient an older or newer calibration has and this one does not."""
    return QCoreApplication.translate("Absent", "not in this calibration")


def whole_calibration() -> str:
    """Where a failed quality gate names no position: it is about the calibration as a whole."""
    return QCoreApplication.translate("Absent", "whole calibration")


def certificate_pending() -> str:
    """A calibration not yet approved has no certificate number yet."""
    return QCoreApplication.translate("Absent", "not issued yet")


def certificate_none() -> str:
    """A rejected calibration gets no certificate."""
    return QCoreApplication.translate("Absent", "not issued")


def no_mark() -> str:
    """A position set without a toolface mark."""
    return QCoreApplication.translate("Absent", "no mark")


def no_link() -> str:
    """The live readout while the probe link is down: the last values are not the probe's now."""
    return QCoreApplication.translate("Absent", "no link")
