"""`inclical replay --lang ru`: its error lines and its summary are Russian (files, ids aside)."""

from __future__ import annotations

import sys
from pathlib import Path

from simrec import make_recording

from app import cli

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "core"))
from test_cli_language import latin_words  # noqa: E402


def test_replay_errors_and_summary_in_russian(tmp_path, capsys, qapp):
    rec = make_recording(tmp_path / "r.inclrec", seed=4)
    out = tmp_path / "out"
    assert cli.main(["replay", str(rec), "-o", str(out), "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    assert err == "inclical replay: поддерживается только --headless; для работы в окне запустите `inclical gui`\n"
    bad = tmp_path / "bad.inclrec"
    bad.write_text('{"format": "something.else", "version": 1, "protocol": "INC ASCII v1"}\n')
    assert cli.main(["replay", str(bad), "--headless", "-o", str(out), "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    assert (
        err
        == f"inclical replay: {bad}: строка 1: format: ожидалось \"inclical.recording\"; записано 'something.else'\n"
    )
    assert cli.main(["replay", str(rec), "--headless", "-o", str(out), "--lang", "ru"]) == 0
    said = capsys.readouterr().out.strip()
    assert said.startswith(f"воспроизведено {rec}: записано положений: ")
    assert said.endswith("(принята)")
    assert latin_words(said, rec, out / "session.json", out / "calibration.json") == [], said
    assert cli.main(["replay", str(rec), "--headless", "-o", str(out), "--lang", "ru"]) == 2
    err = capsys.readouterr().err
    assert err == (
        f"inclical replay: {out / 'session.json'}: уже существует и сохранён (записан не этим запуском); "
        "replay пишет новый сеанс и калибровку: укажите новую или пустую папку\n"
    )
