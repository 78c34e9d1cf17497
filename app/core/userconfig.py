"""Where the lab's own files live, and how the shipped defaults are found.

The user's configuration folder is $INCLICAL_CONFIG_DIR if set (tests, a shared lab
folder), else the platform's user configuration folder for "inclical" (platformdirs:
~/.config/inclical on Linux, %LOCALAPPDATA%\\inclical on Windows). What the program writes
by default (sessions, calibrations, certificates) goes under the data folder: $INCLICAL_DATA_DIR
if set, else the platform's user data folder (~/.local/share/inclical on Linux). Shipped defaults are
read through app/resources.py (importlib.resources), so they are found in a wheel as well as
in the source tree.
"""

from __future__ import annotations

import os
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from ..resources import resource
from . import jsonfile
from .errors import SessionError


def config_dir() -> Path:
    env = os.environ.get("INCLICAL_CONFIG_DIR")
    if env:
        return Path(env)
    from platformdirs import user_config_dir

    return Path(user_config_dir("inclical", appauthor=False))


#: the workstation's settings file in the configuration folder (app/gui/settings.py writes it)
WORKSTATION_INI = "workstation.ini"


def workstation_ini() -> Path:
    return config_dir() / WORKSTATION_INI


def data_dir() -> Path:
    """Where sessions and calibration folders go unless the operator chose another folder."""
    env = os.environ.get("INCLICAL_DATA_DIR")
    if env:
        return Path(env)
    from platformdirs import user_data_dir

    return Path(user_data_dir("inclical", appauthor=False))


def resource_json(name: str) -> tuple[Any, str]:
    """(document, where) of a shipped JSON resource (resources/, installed as inclical_resources)."""
    f = resource(name)
    return read_json_file(f), str(f)


def read_json_file(path: Traversable, unreadable: str = "cannot_read") -> Any:
    """A JSON document from a lab file; SessionError names the file on anything wrong
    (`unreadable`: the code, with its `reason`, of a file that cannot be read)."""
    try:
        return jsonfile.read_json(path)
    except jsonfile.Unreadable as e:
        if e.not_utf8:
            raise SessionError.coded(str(path), "", "not_utf8_text") from None
        raise SessionError.coded(str(path), "", unreadable, reason=e.reason) from None
    except jsonfile.NotJson as e:
        raise SessionError.coded(str(path), f"line {e.line}", "not_json_here", detail=e.detail) from None
