"""Which language the command line speaks: one rule for every command (README, "Language").

1. `--lang ru|en` on the command line;
2. else the environment variable INCLICAL_LANG (a script or a service sets it for itself,
   as INCLICAL_REGISTRY overrides the settings' registry);
3. else the language chosen in the workstation (*View ▸ Language*, `ui/language` in
   workstation.ini), read here without Qt so the headless commands stay light;
4. else the system locale: LC_ALL, LC_MESSAGES or LANG (the first one set) starting with `ru`;
5. else English.

Only what a person reads follows it; CSV headers, JSON keys and `--json` stay English.
"""

from __future__ import annotations

import configparser
import logging
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from .core.userconfig import workstation_ini

log = logging.getLogger(__name__)

LANGS = ("en", "ru")
ENV = "INCLICAL_LANG"
#: the POSIX order: LC_ALL overrides LC_MESSAGES, which overrides LANG
LOCALE_VARS = ("LC_ALL", "LC_MESSAGES", "LANG")


def configured_language(path: Path | None = None) -> str | None:
    """`ui/language` of workstation.ini, or None (no file, no such key, an unreadable file)."""
    path = workstation_ini() if path is None else path
    ini = configparser.ConfigParser(interpolation=None, strict=False)
    try:
        with open(path, encoding="utf-8") as f:
            ini.read_file(f)
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError, configparser.Error) as e:
        log.warning("%s: cannot read the workstation's language (%s); not used", path, e)
        return None
    value = ini.get("ui", "language", fallback="").strip().strip('"')
    if not value:
        return None
    if value not in LANGS:
        log.warning("%s: ui/language = %r is not one of %s; not used", path, value, ", ".join(LANGS))
        return None
    return value


def locale_language(environ: Mapping[str, str]) -> str | None:
    """`ru` or `en` from the first locale variable set, None where none is."""
    for var in LOCALE_VARS:
        value = environ.get(var, "")
        if value:
            return "ru" if value.lower().startswith("ru") else "en"
    return None


def choose(explicit: str | None, environ: Mapping[str, str] | None = None, ini: Path | None = None) -> tuple[str, str]:
    """(language, where it came from) by the rule above."""
    env = os.environ if environ is None else environ
    if explicit in LANGS:
        return str(explicit), "--lang"
    value = env.get(ENV, "").strip().lower()
    if value in LANGS:
        return value, ENV
    if value:
        log.warning("%s=%r is not one of %s; not used", ENV, value, ", ".join(LANGS))
    configured = configured_language(ini)
    if configured is not None:
        return configured, "workstation.ini"
    system = locale_language(env)
    if system is not None:
        return system, "locale"
    return "en", "default"


def lang_in_argv(argv: Sequence[str]) -> str | None:
    """The value of `--lang` in argv before it is parsed (help and usage errors need it first)."""
    found = None
    for k, a in enumerate(argv):
        if a == "--":
            break
        if a == "--lang" and k + 1 < len(argv):
            found = argv[k + 1]
        elif a.startswith("--lang="):
            found = a.split("=", 1)[1]
    return found if found in LANGS else None
