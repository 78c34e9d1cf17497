"""Nothing the command line writes replaces a file unasked (simulate's -o)."""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

from app.cli import main


def _run(*args: object) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


def test_simulate_keeps_an_existing_file_and_says_how_to_replace_it(tmp_path: Path) -> None:
    s = tmp_path / "s.session.json"
    s.write_text('{"the operator\'s": "captures"}')
    code, out, err = _run("simulate", "-o", s)
    assert code == 2 and out == ""
    assert err.strip().splitlines() == [
        (
            f"inclical simulate: {s}: already exists and is kept (not written by this run); "
            "simulate never replaces a file unasked: choose another name, or give --replace"
        )
    ]
    assert s.read_text() == '{"the operator\'s": "captures"}'
    code, _, err = _run("--lang", "ru", "simulate", "-o", s)
    assert code == 2 and "уже существует и сохранён" in err and "укажите --replace" in err


def test_simulate_replaces_the_file_when_asked(tmp_path: Path) -> None:
    s = tmp_path / "s.session.json"
    s.write_text("{}")
    code, out, err = _run("simulate", "-o", s, "--replace", "--seed", 3)
    assert code == 0, err
    assert json.loads(s.read_text())["format"] == "inclical.session"


def test_an_output_folder_that_is_a_file_is_named_so_and_the_file_is_kept(tmp_path: Path) -> None:
    """It said "cannot create the output folder: File exists" (Python's words, English in Russian)."""
    s = tmp_path / "s.session.json"
    assert _run("simulate", "-o", s)[0] == 0
    f = tmp_path / "out"
    f.write_text("the operator's notes\n")
    for args, line in (
        (
            ["solve", s, "-o", f],
            f"inclical solve: {f}: cannot create the output folder: a file of that name is already there",
        ),
        (
            ["solve", s, "-o", f / "sub"],
            f"inclical solve: {f / 'sub'}: cannot create the output folder: a part of the path is a file, not a folder",
        ),
        (
            ["--lang", "ru", "solve", s, "-o", f],
            f"inclical solve: {f}: папка результатов не создаётся: файл с таким именем уже есть",
        ),
    ):
        code, out, err = _run(*args)
        assert code == 2 and err.strip().splitlines() == [line]
    assert f.read_text() == "the operator's notes\n"
