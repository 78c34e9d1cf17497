"""One language rule for the whole command line: --lang, INCLICAL_LANG, workstation.ini, the
locale, English; argparse's own lines and every command's help follow it."""

from __future__ import annotations

import ast
import gettext
import inspect
import re
from pathlib import Path

import pytest
from test_cli import run

from app import cli_lang
from app.cli import _parser, main, parse
from app.cli_text import ARGPARSE_DOMAIN, argparse_speaks
from app.core.families import FAMILIES
from app.core.userconfig import workstation_ini

ROOT = Path(__file__).resolve().parents[2]
LOCALE = ROOT / "resources" / "locale" / "ru" / "LC_MESSAGES"

COMMANDS = ["gui", "simulate", "solve", "apply", "replay", "record", "desk", "review", "registry", "field", "probe-sim"]
#: names a Russian help may show as they are typed: commands, choices, solver and family names
TYPED = (
    set(COMMANDS)
    | {w for f in FAMILIES for w in f.split("-")}
    | {
        "probe",
        "sim",
        "list",
        "show",
        "sync",
        "en",
        "ru",
        "hybrid",
        "gradient",
        "standard",
        "pending",
        "approved",
        "rejected",
        "superseded",
        "inclical",
        "pyserial",
        "SQLite",
        "Ctrl",
    }
)


def latin_words(text: str, *given: object) -> list[str]:
    """Latin words of `text` that are not typed names: options, metavars, paths, variables, ids."""
    for g in sorted(map(str, given), key=len, reverse=True):
        text = re.sub(rf"(?<![\w-]){re.escape(g)}(?![\w-])", " ", text)
    text = re.sub(r"\{[^}]*\}", " ", text)  # {en,ru}: the choices
    text = re.sub(r"\b[0-9a-f]{12}…", " ", text)  # a SHA-256, shortened
    text = re.sub(r"(?<![\w-])--?[A-Za-z][\w-]*", " ", text)  # option names
    text = re.sub(r"\S*[/.]\S*[A-Za-z]\S*|\S*_\S*", " ", text)  # paths, URLs, file and column names
    text = re.sub(r"\$[A-Z_]+|\b[A-Z][A-Z_0-9]+\b", " ", text)  # $VARIABLES, METAVARS, CSV, JSON
    return [w for w in re.findall(r"[A-Za-z]{2,}", text) if w not in TYPED]


# -- the rule ---------------------------------------------------------------------------------


def test_the_rule_flag_then_environment_then_workstation_then_locale_then_english(tmp_path):
    ini = tmp_path / "workstation.ini"
    ini.write_text("[ui]\nlanguage=ru\n", encoding="utf-8")
    none = tmp_path / "none.ini"
    assert cli_lang.choose("en", {"INCLICAL_LANG": "ru", "LANG": "ru_RU.UTF-8"}, ini) == ("en", "--lang")
    assert cli_lang.choose(None, {"INCLICAL_LANG": "en", "LANG": "ru_RU.UTF-8"}, ini) == ("en", "INCLICAL_LANG")
    assert cli_lang.choose(None, {"LANG": "en_US.UTF-8"}, ini) == ("ru", "workstation.ini")
    assert cli_lang.choose(None, {"LANG": "ru_RU.UTF-8"}, none) == ("ru", "locale")
    assert cli_lang.choose(None, {"LC_ALL": "en_GB.UTF-8", "LANG": "ru_RU.UTF-8"}, none) == ("en", "locale")
    assert cli_lang.choose(None, {"LC_MESSAGES": "ru_RU.UTF-8", "LANG": "C"}, none) == ("ru", "locale")
    assert cli_lang.choose(None, {}, none) == ("en", "default")


def test_a_bad_value_anywhere_is_passed_over(tmp_path, caplog):
    ini = tmp_path / "workstation.ini"
    ini.write_text("[ui]\nlanguage=de\n", encoding="utf-8")
    assert cli_lang.choose(None, {"INCLICAL_LANG": "fr", "LANG": "ru_RU.UTF-8"}, ini) == ("ru", "locale")
    assert "INCLICAL_LANG='fr' is not one of en, ru" in caplog.text
    assert "ui/language = 'de' is not one of en, ru" in caplog.text
    ini.write_bytes(b"\xff\xfe not an ini")
    assert cli_lang.configured_language(ini) is None


def test_lang_is_found_before_parsing():
    assert cli_lang.lang_in_argv(["solve", "s.json", "--lang", "ru"]) == "ru"
    assert cli_lang.lang_in_argv(["--lang=ru", "solve"]) == "ru"
    assert cli_lang.lang_in_argv(["solve", "--", "--lang", "ru"]) is None
    assert cli_lang.lang_in_argv(["solve", "--lang", "de"]) is None


@pytest.mark.parametrize("cmd", COMMANDS + ["registry list", "registry show", "registry sync"])
def test_every_command_takes_lang(cmd):
    words = cmd.split()
    with argparse_speaks("en"):
        action = next(
            a
            for a in _subparser(_parser("en"), words)._actions  # noqa: SLF001 (the parser's own table)
            if "--lang" in a.option_strings
        )
    assert list(action.choices) == ["en", "ru"]


def _subparser(p, words):
    for w in words:
        sub = next(a for a in p._actions if a.__class__.__name__ == "_SubParsersAction")  # noqa: SLF001
        p = sub.choices[w]
    return p


# -- the system locale and the workstation's setting, through main() ---------------------------


def test_a_russian_locale_without_lang_gives_russian_and_lang_en_overrides_it(monkeypatch, tmp_path):
    monkeypatch.setenv("LANG", "ru_RU.UTF-8")
    r = run("solve", tmp_path / "none.session.json", "-o", tmp_path / "out")
    assert r.returncode == 2
    assert r.stderr == f"inclical solve: {tmp_path / 'none.session.json'}: нет такого файла\n"
    r = run("solve", "--lang", "en", tmp_path / "none.session.json", "-o", tmp_path / "out")
    assert r.stderr == f"inclical solve: {tmp_path / 'none.session.json'}: no such file\n"
    r = run("solve")
    assert r.returncode == 2
    assert r.stderr == (
        "inclical solve: не хватает обязательных параметров: SESSION, -o/--output (см. inclical solve --help)\n"
    )
    monkeypatch.setenv("INCLICAL_LANG", "en")
    assert run("solve").stderr.startswith("inclical solve: the following arguments are required: SESSION")


def test_the_workstation_language_is_used_without_qt(monkeypatch, tmp_path):
    monkeypatch.setenv("INCLICAL_CONFIG_DIR", str(tmp_path))
    workstation_ini().write_text("[ui]\nlanguage=ru\n", encoding="utf-8")
    r = run("simulate", "--seed", "x", "-o", tmp_path / "s.json")
    assert r.returncode == 2
    assert r.stderr == (
        "inclical simulate: параметр --seed: ожидалось: начальное число (целое число), а задано 'x' "
        "(см. inclical simulate --help)\n"
    )
    assert "PySide6" not in inspect.getsource(cli_lang)


@pytest.mark.parametrize(
    "argv, russian",
    [
        (["solve", "a.json"], "не хватает обязательных параметров: -o/--output"),
        (["simulate", "-o", "s.json", "--family", "nope"], "параметр --family: недопустимое значение: 'nope' (можно:"),
        (["frobnicate"], "параметр COMMAND: недопустимое значение: 'frobnicate'"),
        (["field", "--lat", "1", "--lon", "2", "--extra"], "непонятные параметры: --extra"),
        (["probe-sim", "--pty", "--tcp", "5"], "параметр --tcp: нельзя вместе с --pty"),
        (["probe-sim"], "нужен один из параметров --pty --tcp"),
        (["record", "--port"], "параметр --port: нужно одно значение"),
        (["probe-sim", "--pty", "--rate", "0"], "кадров в секунду больше 0 и не больше 1000, а задано 0"),
        (["field", "--lat", "91", "--lon", "0"], "широта в градусах от -90 до 90, а задано 91"),
    ],
)
def test_usage_errors_are_one_russian_line(argv, russian, capsys):
    assert main([*argv, "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and russian in err, err
    assert latin_words(err, *argv) == [], err


@pytest.mark.parametrize("cmd", [[], *[[c] for c in COMMANDS], ["registry", "list"], ["registry", "show"]])
def test_help_is_russian(cmd, capsys):
    assert main([*cmd, "--help", "--lang", "ru"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("вызов: inclical"), out
    assert "параметры:" in out
    assert latin_words(out) == [], out
    assert main([*cmd, "--help", "--lang", "en"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: inclical") and not re.search("[а-яА-Я]", out), out


def test_help_names_the_language_rule(capsys):
    main(["--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "--lang, else $INCLICAL_LANG, else the workstation's (View > Language), else the system locale" in out


def test_parsing_leaves_gettext_as_it_found_it(monkeypatch):
    monkeypatch.setenv("LANGUAGE", "de")
    before = gettext.textdomain()
    parse(["simulate", "-o", "s.json"], "ru")
    assert gettext.textdomain() == before
    import os

    assert os.environ["LANGUAGE"] == "de"


# -- argparse's catalogue -------------------------------------------------------------------------


def _po_entries(text: str) -> dict[str, list[str]]:
    """msgid -> msgstr(s) of a .po file (the plain subset we write: one line per string)."""
    out: dict[str, list[str]] = {}
    msgid = None
    for line in text.splitlines():
        if line.startswith("msgid "):
            msgid = ast.literal_eval(line[6:])
            out[msgid] = []
        elif line.startswith("msgstr") and msgid is not None:
            out[msgid].append(ast.literal_eval(line.split(" ", 1)[1]))
    return out


def _argparse_messages() -> set[str]:
    """The strings this Python's argparse passes to gettext (its _() and ngettext() calls)."""
    import argparse

    tree = ast.parse(inspect.getsource(argparse))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("_", "ngettext"):
            if node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
                found.add(node.args[0].value)
    return found


#: argparse's messages meant for the programmer who builds a parser, not for a user
FOR_PROGRAMMERS = re.compile(
    r"conflicting|not defined|not callable|dest=|invalid option string|cannot merge|"
    r"'required'|mutually exclusive|multiple subparser|conflict_resolution|with mode"
)


def test_every_message_argparse_shows_a_user_has_russian():
    po = _po_entries((LOCALE / f"{ARGPARSE_DOMAIN}.po").read_text(encoding="utf-8"))
    wanted = {m for m in _argparse_messages() if not FOR_PROGRAMMERS.search(m)}
    assert wanted, "argparse's messages were not found"
    missing = sorted(m for m in wanted if not any(po.get(m, [])))
    assert not missing, missing
    for msgid, strs in po.items():
        for s in strs:
            assert re.findall(r"%\(\w+\)[sr]|%[sr]", s) == re.findall(r"%\(\w+\)[sr]|%[sr]", msgid) or not msgid


def test_the_compiled_catalogue_is_the_po_file():
    """The .mo that gettext reads holds what the .po says (re-run msgfmt after editing it)."""
    po = _po_entries((LOCALE / f"{ARGPARSE_DOMAIN}.po").read_text(encoding="utf-8"))
    with open(LOCALE / f"{ARGPARSE_DOMAIN}.mo", "rb") as f:
        mo = gettext.GNUTranslations(f)
    for msgid, strs in po.items():
        if not msgid:
            continue
        if len(strs) == 1:
            assert mo.gettext(msgid) == strs[0], msgid
        else:
            assert [mo.ngettext(msgid, msgid, n) for n in (1, 3, 5)] == strs, msgid
