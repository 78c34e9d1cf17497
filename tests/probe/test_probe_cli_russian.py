"""`record` and `probe-sim` in Russian: their error lines, summaries and replies hold no English
word (ports, files, units and the typed commands aside); the port URL on stdout stays as it is."""

from __future__ import annotations

import io
import re
import sys
from pathlib import Path

from app.cli import main
from app.probe.simprobe import FAULT_KINDS

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "core"))
from test_cli_language import latin_words  # noqa: E402

#: the simulator's own command words and fault kinds, typed as they are
TYPED = ("goto", "fault", "quit", "smoke", *FAULT_KINDS)


def _russian(line: str, *given: object) -> None:
    assert re.search("[а-яА-Я]", line), line
    assert latin_words(line, *given, *TYPED) == [], line


def test_record_in_russian(tmp_path, capsys):
    missing = tmp_path / "ttyNONE"
    assert main(["record", "--port", str(missing), "-o", str(tmp_path / "r.inclrec"), "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    prefix = f"inclical record: порт '{missing}' не открывается: "
    assert err.startswith(prefix) and err.count("\n") == 1, err
    # the system's reason: ours in Russian, or the C library's own once Qt has set the locale
    assert err[len(prefix) :].strip().lower() in ("нет такого файла или папки", "нет такого файла или каталога"), err
    out = tmp_path / "r.inclrec"
    assert main(["record", "--port", "loop://", "-o", str(out), "--seconds", "0.3", "--lang", "ru"]) == 0
    err = capsys.readouterr().err
    assert err.startswith("inclical record: сообщений: 0 (кадров: 0; отброшено: нет; потеряно: 0; обрывов связи: 0)")
    _russian(err, out, "loop://")
    assert main(["record", "--port", "loop://", "-o", str(out), "--seconds", "0.3", "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    assert err == (
        f"inclical record: {out}: уже существует и сохранён; запись никогда не заменяет файл — выберите другое имя\n"
    )


def test_probe_sim_speaks_russian_on_stderr_and_prints_its_url_as_it_is(monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdin", io.StringIO("goto 10 20 30\nfault smoke\nfault drop 2\ngoto x y z\nhelp\nquit\n"))
    assert main(["probe-sim", "--tcp", "0", "--lang", "ru"]) == 0
    captured = capsys.readouterr()
    url = captured.out.strip()
    assert url.startswith("socket://127.0.0.1:")
    lines = captured.err.strip().splitlines()
    assert lines[0].startswith("inclical probe-sim: прибор ")
    assert "команды на стандартном вводе: goto ЗЕНИТ АЗИМУТ ОТКЛОНИТЕЛЬ" in lines[0]
    assert lines[1].startswith("поворот в 10/20/30, успокоится через ")
    assert lines[2].startswith("неизвестная неисправность 'smoke'; команды на стандартном вводе")
    assert lines[3] == "внесена неисправность drop"
    assert lines[4] == "неверная команда 'goto x y z': нужны числа"
    assert lines[5].startswith("команды на стандартном вводе:")
    model_serial = re.search(r"прибор (\S+) № (\S+),", lines[0]).groups()
    for line in lines:
        _russian(line, url, *model_serial, "'goto x y z'")
