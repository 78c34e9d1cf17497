"""The command line's help texts in each language, and argparse's own messages in Russian.

argparse looks its words up through gettext (`usage:`, `options`, "the following arguments
are required" …) in the process's current text domain. `argparse_speaks(lang)` points that
domain at our catalogue, resources/locale/ru/LC_MESSAGES/inclical-argparse.po (compiled to
.mo beside it), for as long as the arguments are parsed, and puts it back afterwards: a
program embedding `main()` keeps its own gettext set-up.
"""

from __future__ import annotations

import contextlib
import gettext
import os
from collections.abc import Iterator

from .resources import resource_path

ARGPARSE_DOMAIN = "inclical-argparse"

#: option and command help: key -> (English, Russian)
HELP: dict[str, tuple[str, str]] = {
    "description": (
        "Inclinometer calibration workstation (hybrid method).",
        "Рабочее место калибровки инклинометров (гибридный метод).",
    ),
    "epilog": (
        (
            "Language of what is printed: --lang, else $INCLICAL_LANG, else the workstation's "
            "(View > Language), else the system locale (LC_ALL, LC_MESSAGES, LANG starting with ru), "
            "else English. CSV headers, JSON keys and --json output are always English."
        ),
        (
            "Язык выводимого: --lang, иначе $INCLICAL_LANG, иначе язык рабочего места (Вид > Язык), "
            "иначе системная локаль (LC_ALL, LC_MESSAGES, LANG, начинающаяся с ru), иначе английский. "
            "Заголовки CSV, ключи JSON и вывод --json всегда на английском."
        ),
    ),
    "commands": ("commands", "команды"),
    "version": ("show the program's version and exit", "показать версию программы и выйти"),
    "lang": (
        "language of what is printed (default: $INCLICAL_LANG, the workstation's, the system locale, English)",
        "язык выводимого (по умолчанию: $INCLICAL_LANG, язык рабочего места, системная локаль, английский)",
    ),
    "registry": (
        (
            "registry database URL (sqlite:///PATH or postgresql://USER@HOST:PORT/DB); "
            "default: $INCLICAL_REGISTRY, the settings, or an SQLite file in the user's data folder"
        ),
        (
            "адрес базы реестра (sqlite:///PATH или postgresql://USER@HOST:PORT/DB); по умолчанию: "
            "$INCLICAL_REGISTRY, настройки или файл SQLite в папке данных пользователя"
        ),
    ),
    "gui": ("the workstation", "рабочее место"),
    "gui.simulator": ("use the built-in probe simulator", "встроенный имитатор прибора"),
    "gui.port": ("serial port or pyserial URL", "последовательный порт или адрес pyserial"),
    "baud": ("baud rate (default 115200)", "скорость порта, бод (по умолчанию 115200)"),
    "gui.session": ("resume or start this session file", "продолжить или начать этот файл сеанса"),
    "gui.screenshot": (
        "save a picture of the first window to PNG, then quit (smoke tests, manuals)",
        "сохранить снимок первого окна в PNG и выйти (проверки, руководства)",
    ),
    "simulate": (
        "write a session from the simulator (probe and stand)",
        "записать сеанс с имитатора прибора и стенда",
    ),
    "output.session": ("session file to write", "файл сеанса для записи"),
    "seed": ("seed of the simulation (default 1)", "начальное число имитации (по умолчанию 1)"),
    "simulate.verification": ("add verification positions", "добавить проверочные положения"),
    "simulate.replace": (
        "replace the file OUTPUT if it exists (it is kept otherwise)",
        "заменить файл OUTPUT, если он уже есть (иначе он сохраняется)",
    ),
    "simulate.family": (
        "family of the simulator's probe and stand (see app/core/simulate.py; default standard)",
        "семейство прибора и стенда имитатора (см. app/core/simulate.py; по умолчанию standard)",
    ),
    "solve": (
        "calibrate a session: calibration.json and certificate.pdf",
        "рассчитать калибровку по сеансу: calibration.json и certificate.pdf",
    ),
    "solve.session": ("session file", "файл сеанса"),
    "output.folder": ("output folder", "папка результатов"),
    "solve.solver": (
        "hybrid (ours, default) or gradient (the paper's gradient descent)",
        "hybrid (наш, по умолчанию) или gradient (градиентный спуск из статьи)",
    ),
    "solve.replace": (
        "replace the calibration of another session that OUTPUT already holds",
        "заменить калибровку другого сеанса, уже лежащую в OUTPUT",
    ),
    "apply": ("angles for raw frames (CSV on stdout)", "углы по сырым кадрам (CSV в стандартный вывод)"),
    "apply.calibration": ("calibration file (calibration.json)", "файл калибровки (calibration.json)"),
    "apply.frames": (
        "CSV of raw frames: ax,ay,az,fx,fy,fz,temp_c",
        "CSV сырых кадров: ax,ay,az,fx,fy,fz,temp_c",
    ),
    "apply.uncertainty": (
        "add u_zenith_deg,u_azimuth_deg,u_toolface_deg: expanded uncertainty (k = 2) of each angle",
        "добавить u_zenith_deg,u_azimuth_deg,u_toolface_deg: расширенная неопределённость (k = 2) каждого угла",
    ),
    "apply.allow_rejected": (
        "apply a calibration that failed its quality gates (refused otherwise, exit 3)",
        "применить калибровку, не прошедшую критерии качества (иначе отказ, код 3)",
    ),
    "replay": ("drive the wizard from a recording", "провести калибровку по записи потока"),
    "replay.recording": ("recording file (.inclrec)", "файл записи (.inclrec)"),
    "replay.headless": ("without windows (the only mode)", "без окон (единственный режим)"),
    "record": ("capture a live stream to a recording", "записать поток прибора в файл"),
    "record.port": ("serial port or pyserial URL", "последовательный порт или адрес pyserial"),
    "record.output": ("recording file to write (.inclrec)", "файл записи (.inclrec)"),
    "record.seconds": (
        "stop after this many seconds (default: Ctrl-C)",
        "остановить через столько секунд (иначе Ctrl-C)",
    ),
    "record.model": ("probe model, written to the recording's header", "модель прибора, в заголовок записи"),
    "record.serial": (
        "probe serial number, written to the recording's header",
        "заводской номер прибора, в заголовок записи",
    ),
    "desk": (
        "the supervisor's desk: review page and registry browser (GUI)",
        "место руководителя: проверка калибровок и реестр (окно)",
    ),
    "desk.outdir": ("a calibration folder to open for review", "папка калибровки для проверки"),
    "review": (
        "the supervisor's decision on a solved calibration folder",
        "решение руководителя по папке рассчитанной калибровки",
    ),
    "review.outdir": ("calibration folder", "папка калибровки"),
    "review.approve": (
        "number the certificate and render it final",
        "присвоить сертификату номер и выпустить окончательным",
    ),
    "review.reject": ("record a rejection (needs --comment)", "записать отказ (нужен --comment)"),
    "review.reissue": (
        "a new number for an approved one (needs --reason)",
        "новый номер взамен утверждённого (нужен --reason)",
    ),
    "review.by": ("who decides", "кто принимает решение"),
    "review.comment": ("a comment on the decision", "комментарий к решению"),
    "review.reason": ("why a certificate is re-issued", "почему сертификат переиздаётся"),
    "review.lang": (
        "language of the re-rendered certificate and of what is printed",
        "язык переиздаваемого сертификата и выводимого",
    ),
    "registry_cmd": ("the lab registry: list, show, sync", "реестр лаборатории: list, show, sync"),
    "registry.list": ("calibrations and certificates", "калибровки и сертификаты"),
    "registry.serial": ("only this probe serial number", "только этот заводской номер"),
    "registry.status": ("only this status", "только это состояние"),
    "registry.json": ("machine-readable JSON (keys in English)", "JSON для программ (ключи на английском)"),
    "registry.show": (
        "one probe's calibrations, coefficients and drift",
        "калибровки одного прибора, коэффициенты и дрейф",
    ),
    "registry.show_serial": ("probe serial number", "заводской номер прибора"),
    "registry.sync": (
        "register solved folders whose registration is pending",
        "зарегистрировать рассчитанные папки с отложенной регистрацией",
    ),
    "registry.outdirs": ("calibration folders", "папки калибровок"),
    "field": (
        "the geomagnetic model's total field, dip and declination for a site and date",
        "модуль поля, наклонение и склонение по модели геомагнитного поля для места и даты",
    ),
    "field.lat": ("latitude, degrees north", "широта, градусы (север — плюс)"),
    "field.lon": ("longitude, degrees east", "долгота, градусы (восток — плюс)"),
    "field.date": ("default: today", "по умолчанию сегодня"),
    "field.altitude": ("altitude, km (default 0)", "высота, км (по умолчанию 0)"),
    "probe_sim": ("the probe simulator as a serial device", "имитатор прибора как последовательное устройство"),
    "probe_sim.pty": ("serve on a pseudo-terminal (prints its path)", "на псевдотерминале (печатает его путь)"),
    "probe_sim.tcp": ("serve on this loopback TCP port (0: any)", "на этом локальном порту TCP (0 — любой)"),
    "probe_sim.rate": ("frames per second", "кадров в секунду"),
}


def help_text(key: str, lang: str) -> str:
    en, ru = HELP[key]
    return ru if lang == "ru" else en


@contextlib.contextmanager
def argparse_speaks(lang: str) -> Iterator[None]:
    """argparse's own messages in `lang` inside the `with` (gettext: domain, folder, LANGUAGE)."""
    old_domain = gettext.textdomain()
    old_language = os.environ.get("LANGUAGE")
    with resource_path("locale") as localedir:
        old_dir = gettext.bindtextdomain(ARGPARSE_DOMAIN)
        gettext.bindtextdomain(ARGPARSE_DOMAIN, str(localedir))
        gettext.textdomain(ARGPARSE_DOMAIN)
        os.environ["LANGUAGE"] = lang  # gettext's own way to name the language of messages
        try:
            yield
        finally:
            gettext.textdomain(old_domain)
            gettext.bindtextdomain(ARGPARSE_DOMAIN, old_dir)
            if old_language is None:
                os.environ.pop("LANGUAGE", None)
            else:
                os.environ["LANGUAGE"] = old_language
