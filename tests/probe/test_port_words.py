"""A port that cannot be opened is one line saying why in the chosen language, not pyserial's
wording ("Could not configure port: (25, 'Inappropriate ioctl for device')" in a Russian line)."""

from __future__ import annotations

import socket

import pytest

from app.cli import main


def _closed_tcp_port() -> int:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.mark.parametrize(
    ("port", "en", "ru"),
    [
        ("{file}", "not a serial port", "это не последовательный порт"),
        ("socket://127.0.0.1:{closed}", "Connection refused", "в соединении отказано"),
        ("{tmp}/ttyNOPE", "No such file or directory", "нет такого файла или папки"),
    ],
)
def test_record_says_why_a_port_cannot_be_opened(tmp_path, capsys, port, en, ru):
    plain = tmp_path / "notes.txt"
    plain.write_text("not a port\n")
    url = port.format(file=plain, closed=_closed_tcp_port(), tmp=tmp_path)
    out = tmp_path / "r.inclrec"
    lines = {
        "en": f"inclical record: cannot open port {url!r}: {en}",
        "ru": f"inclical record: порт {url!r} не открывается: {ru}",
    }
    for lang, line in lines.items():
        assert main(["--lang", lang, "record", "--port", url, "-o", str(out)]) == 2
        assert capsys.readouterr().err.strip().splitlines() == [line]
    assert not out.exists()


def test_probe_sim_on_a_port_in_use_says_so_in_russian(capsys):
    held = socket.socket()
    held.bind(("127.0.0.1", 0))
    held.listen()
    try:
        assert main(["--lang", "ru", "probe-sim", "--tcp", str(held.getsockname()[1])]) == 2
    finally:
        held.close()
    assert capsys.readouterr().err == "inclical probe-sim: имитатор прибора не запускается: адрес уже занят\n"


def test_record_opens_the_port_at_115200_baud_8n1_unless_told(tmp_path, monkeypatch, capsys):
    """formats.md: "115200 baud 8N1"; --baud changes the rate only."""
    import serial

    opened: list[dict] = []

    def refuse(url, **kw):
        opened.append({"url": url, **kw})
        raise serial.SerialException(2, "No such file or directory")

    monkeypatch.setattr(serial, "serial_for_url", refuse)
    out = tmp_path / "r.inclrec"
    assert main(["record", "--port", "/dev/ttyUSB7", "-o", str(out)]) == 2
    assert main(["record", "--port", "/dev/ttyUSB7", "-o", str(out), "--baud", "9600"]) == 2
    capsys.readouterr()
    eight_n_one = {"bytesize": serial.EIGHTBITS, "parity": serial.PARITY_NONE, "stopbits": serial.STOPBITS_ONE}
    assert [{k: o[k] for k in ("url", "baudrate", *eight_n_one)} for o in opened] == [
        {"url": "/dev/ttyUSB7", "baudrate": 115200, **eight_n_one},
        {"url": "/dev/ttyUSB7", "baudrate": 9600, **eight_n_one},
    ]


def test_the_reason_is_english_in_an_english_line_whatever_the_c_locale(tmp_path, capsys, monkeypatch):
    """Qt sets the C locale from the system's; os.strerror then spoke Russian in the English line
    ("cannot open port …: Нет такого файла или каталога", seen when the GUI tests ran first)."""
    import locale
    import os

    before = locale.setlocale(locale.LC_MESSAGES)
    try:
        monkeypatch.setenv("LANGUAGE", "ru")  # glibc's messages in Russian once LC_MESSAGES is not "C"
        locale.setlocale(locale.LC_MESSAGES, "C.UTF-8")
        if os.strerror(2) == "No such file or directory":
            pytest.skip("the C library has no Russian messages here")
        url = str(tmp_path / "ttyNOPE")
        for lang, line in (
            ("en", f"inclical record: cannot open port {url!r}: No such file or directory"),
            ("ru", f"inclical record: порт {url!r} не открывается: нет такого файла или папки"),
        ):
            assert main(["--lang", lang, "record", "--port", url, "-o", str(tmp_path / "r.inclrec")]) == 2
            assert capsys.readouterr().err.strip().splitlines() == [line]
    finally:
        locale.setlocale(locale.LC_MESSAGES, before)
