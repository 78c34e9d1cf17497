"""What the solver tells a user, as codes with parameters, and their text in each language.

The solver records a code and its parameters (calibration.json `warning_codes`, and `code` /
`params` on a gate failure) and writes the English text beside them for readers of the
file; each view — the command line, the GUI, the certificate — formats the code in its own
language from this one table, so a Russian view shows no English. Core imports no Qt, so
this table is the core's catalogue; the GUI's own strings are in resources/translations.

Numbers follow the one rule of the whole UI and the certificate (README, "Numbers"): a
decimal point and no digit grouping, whatever the language. The templates use Python's
format specifications, which do exactly that as long as no grouping option (`,` `_` `n`)
is used; tests/core/test_messages.py checks every template for it.
"""

from __future__ import annotations

import errno
import string
from collections.abc import Mapping, Sequence
from typing import Any

LANGS = ("en", "ru")

#: code -> {language: template}; a template's fields are the code's parameters
TEMPLATES: dict[str, dict[str, str]] = {
    # -- warnings
    "temperature_range": {
        "en": "board temperature changed by {range_c:.1f} °C during the session (limit {limit_c:.1f} °C): "
        "coefficients may carry a drift",
        "ru": "температура платы за сеанс изменилась на {range_c:.1f} °C (предел {limit_c:.1f} °C): "
        "коэффициенты могут содержать дрейф",
    },
    "single_sample_noise": {
        "en": "every position has a single sample: the sensor noise cannot be estimated "
        "(noise is null in calibration.json)",
        "ru": "в каждом положении один отсчёт: шум датчиков оценить нельзя (в calibration.json шум записан как null)",
    },
    "not_estimable": {
        "en": "not estimable from this session (null in calibration.json): {fields}",
        "ru": "по этому сеансу не оцениваются (в calibration.json записаны как null): {fields}",
    },
    "site_dip": {
        "en": "site dip {dip:.1f}° differs by {diff:.1f}° from the geomagnetic model's {model_dip:.1f}° "
        "({model}, latitude {lat:.2f}°, longitude {lon:.2f}° on {date}); check the value entered",
        "ru": "наклонение места {dip:.1f}° отличается на {diff:.1f}° от {model_dip:.1f}° по модели "
        "геомагнитного поля ({model}, широта {lat:.2f}°, долгота {lon:.2f}°, {date}); проверьте введённое значение",
    },
    "site_field": {
        "en": "site total field {total:.0f} nT differs by {percent:.0f}% from the geomagnetic model's "
        "{model_total:.0f} nT ({model}, latitude {lat:.2f}°, longitude {lon:.2f}° on {date}); "
        "check the value entered",
        "ru": "модуль поля места {total:.0f} нТл отличается на {percent:.0f}% от {model_total:.0f} нТл по модели "
        "геомагнитного поля ({model}, широта {lat:.2f}°, долгота {lon:.2f}°, {date}); проверьте введённое значение",
    },
    # -- gate failures of the fit
    "slip_zenith": {
        "en": "{id} does not fit plane {plane}: gravity lies {out_deg:.1f}° out of the plane (residual {residual:.2e} g) "
        "— probably set at the wrong zenith (the tool was not horizontal); redo it",
        "ru": "{id} не ложится в плоскость {plane}: вектор силы тяжести выходит из плоскости на {out_deg:.1f}° "
        "(невязка {residual:.2e} g) — вероятно, выставлен неверный зенитный угол (прибор не был "
        "горизонтален); повторите положение",
    },
    "slip_mark": {
        "en": "{id} does not fit plane {plane}: gravity lies {out_deg:.1f}° out of the plane (residual {residual:.2e} g) "
        "— probably set at the wrong toolface mark; redo it",
        "ru": "{id} не ложится в плоскость {plane}: вектор силы тяжести выходит из плоскости на {out_deg:.1f}° "
        "(невязка {residual:.2e} g) — вероятно, выставлена неверная метка отклонителя; повторите положение",
    },
    "gravity_magnitude": {
        "en": "{id}: |g| is off by {off:.2e} g — the probe probably moved during the capture; redo it",
        "ru": "{id}: |g| отличается на {off:.2e} g — вероятно, прибор двигался во время съёма; повторите положение",
    },
    "limb_misfit": {
        "en": "{id}: azimuth misfit {misfit:.2f}° against the limb — probably the azimuth limb was not "
        "at the asked setting; redo it",
        "ru": "{id}: расхождение с лимбом по азимуту {misfit:.2f}° — вероятно, азимутальный лимб не был "
        "установлен на заданный отсчёт; повторите положение",
    },
    "field_misfit": {
        "en": "{id}: field magnitude or dip off by {off:.2e} — a magnetic object near the stand "
        "or a wrong position; redo it",
        "ru": "{id}: модуль поля или наклонение отличаются на {off:.2e} — магнитный предмет рядом со стендом "
        "или неверное положение; повторите положение",
    },
    "too_many_slips": {
        "en": "too many positions do not fit their planes: {ids}",
        "ru": "слишком много положений не ложатся в свои плоскости: {ids}",
    },
    "too_many_limb": {
        "en": "too many positions disagree with the limb: {ids}",
        "ru": "слишком много положений расходятся с лимбом: {ids}",
    },
    "no_span": {
        "en": "the stage-1 positions do not span the accelerometer axes (did the probe move between positions?)",
        "ru": "положения этапа 1 не охватывают оси акселерометров (поворачивался ли прибор между положениями?)",
    },
    "no_start": {
        "en": "the data give no finite starting point (do the positions span the sensor axes?)",
        "ru": "по данным не находится конечное начальное приближение (охватывают ли положения оси датчиков?)",
    },
    "azimuth_coverage": {
        "en": "only {n} positions lie in the azimuth band {lo:g}°–{hi:g}°; at least {need} are needed",
        "ru": "в азимутальной зоне {lo:g}°–{hi:g}° только {n} положений; нужно не меньше {need}",
    },
    "plane_residual": {
        "en": "stage-1 plane {plane} residual RMS {rms:.2e} g exceeds {limit:.1e} g",
        "ru": "СКО невязки плоскости {plane} этапа 1 {rms:.2e} g превышает {limit:.1e} g",
    },
    "magnetometer_residual": {
        "en": "azimuth residual RMS {rms_deg:.3f}° is beyond the limit",
        "ru": "СКО азимутальной невязки {rms_deg:.3f}° превышает предел",
    },
    "verification_zenith": {
        "en": "verification {id}: zenith error {zenith_error:+.3f}° beyond ±{zenith_limit:g}° "
        "(probe model {model}, {source}) — redo {id}",
        "ru": "проверка {id}: погрешность зенитного угла {zenith_error:+.3f}° вне ±{zenith_limit:g}° "
        "(модель прибора {model}, {source}) — повторите {id}",
    },
    "verification_azimuth": {
        "en": "verification {id}: azimuth error {azimuth_error:+.3f}° beyond ±{azimuth_limit:g}° "
        "(probe model {model}, {source}) — redo {id}",
        "ru": "проверка {id}: погрешность азимута {azimuth_error:+.3f}° вне ±{azimuth_limit:g}° "
        "(модель прибора {model}, {source}) — повторите {id}",
    },
    "verification_both": {
        "en": "verification {id}: zenith error {zenith_error:+.3f}° beyond ±{zenith_limit:g}° and azimuth error "
        "{azimuth_error:+.3f}° beyond ±{azimuth_limit:g}° (probe model {model}, {source}) — redo {id}",
        "ru": "проверка {id}: погрешность зенитного угла {zenith_error:+.3f}° вне ±{zenith_limit:g}° и погрешность "
        "азимута {azimuth_error:+.3f}° вне ±{azimuth_limit:g}° (модель прибора {model}, {source}) — "
        "повторите {id}",
    },
    # -- reading a file (SessionError with a code)
    "no_such_file": {"en": "no such file", "ru": "нет такого файла"},
    "is_folder": {"en": "is a folder, expected a file", "ru": "это папка, а нужен файл"},
    "empty_file": {"en": "the file is empty", "ru": "файл пуст"},
    "not_utf8": {"en": "not UTF-8 text (byte {byte})", "ru": "не текст UTF-8 (байт {byte})"},
    "too_large": {
        "en": "the file is {size_mb:.1f} MB, larger than the {limit_mb:.0f} MB this format allows",
        "ru": "файл занимает {size_mb:.1f} МБ, больше допустимых для этого формата {limit_mb:.0f} МБ",
    },
    "too_large_stream": {
        "en": "larger than the {limit_mb:.0f} MB this format allows",
        "ru": "больше допустимых для этого формата {limit_mb:.0f} МБ",
    },
    "too_deep": {"en": "nested deeper than {levels} levels", "ru": "вложенность глубже {levels} уровней"},
    "json_constant": {
        "en": "{constant} is not allowed in JSON (expected a finite number)",
        "ru": "{constant} в JSON недопустимо (нужно конечное число)",
    },
    # json's own reason (detail) is English: the Russian text gives where it is
    "not_json": {
        "en": "not valid JSON at line {line} column {column}: {detail}",
        "ru": "не JSON: ошибка в строке {line}, столбце {column}",
    },
    "json_truncated": {
        "en": "not valid JSON at line {line} column {column}: {detail} (truncated file?)",
        "ru": "не JSON: ошибка в строке {line}, столбце {column} (файл обрезан?)",
    },
    # -- a field of one of our files (core/results.py Reader)
    "missing": {"en": "missing", "ru": "отсутствует"},
    "expected_object": {"en": "expected a JSON object", "ru": "ожидался объект JSON"},
    "expected_list": {"en": "expected a list", "ru": "ожидался список"},
    "expected_number": {"en": "expected a number, got {got}", "ru": "ожидалось число, а записано {got}"},
    "expected_integer": {"en": "expected an integer, got {got}", "ru": "ожидалось целое число, а записано {got}"},
    "expected_string": {"en": "expected a string, got {got}", "ru": "ожидалась строка, а записано {got}"},
    "expected_flag": {"en": "expected true or false, got {got}", "ru": "ожидалось true или false, а записано {got}"},
    "expected_strings": {"en": "expected a list of strings", "ru": "ожидался список строк"},
    "expected_numbers": {"en": "expected a list of {n} numbers", "ru": "ожидался список из {n} чисел"},
    "expected_number_list": {"en": "expected a list of numbers", "ru": "ожидался список чисел"},
    "cert_needs": {
        "en": "{problem} — the certificate cannot be issued without it",
        "ru": "{problem} — без этого сертификат выпустить нельзя",
    },
    # -- what makes a session unusable for the solver (SessionError with a code)
    "saturated": {
        "en": "channel {channel} of {id} is saturated ({value:.0f} counts, limit ±{limit}): the probe or its range "
        "is not usable there",
        "ru": "канал {channel} положения {id} в насыщении ({value:.0f} отсч., предел ±{limit}): прибор или его "
        "диапазон там непригоден",
    },
    "plane_incomplete": {
        "en": "stage-1 plane {plane} has {have} of 8 positions (missing {missing}); at least 6 are needed",
        "ru": "в плоскости {plane} этапа 1 {have} положений из 8 (нет {missing}); нужно не меньше 6",
    },
    "stage2_incomplete": {
        "en": "stage 2 has {have} of 24 magnetometer positions; at least 12 are needed",
        "ru": "на этапе 2 {have} положений магнитометров из 24; нужно не меньше 12",
    },
    "site_dip_sign": {
        "en": "entered {dip:+.1f}°, but the geomagnetic model ({model}) gives {model_dip:+.1f}° at latitude "
        "{lat:.2f}°, longitude {lon:.2f}° on {date}: the sign is wrong (it would turn every azimuth by about "
        "180°); correct it or leave it empty",
        "ru": "введено {dip:+.1f}°, а модель геомагнитного поля ({model}) даёт {model_dip:+.1f}° для широты "
        "{lat:.2f}°, долготы {lon:.2f}° на {date}: знак неверен (все азимуты повернулись бы примерно на "
        "180°); исправьте значение или оставьте поле пустым",
    },
    # -- sensor faults found before the fit (app.core.diagnose); {sensor} is a SENSORS key
    "sensor_dead": {
        "en": "{sensor} channel {channel} is dead: it reads {value:.0f} counts at every position (moves {spread:.0f} "
        "counts while {widest_channel} moves {widest:.0f}); check the sensor and its wiring",
        "ru": "канал {channel} ({sensor}) не работает: в каждом положении {value:.0f} отсч. (меняется на {spread:.0f} "
        "отсч., тогда как {widest_channel} — на {widest:.0f}); проверьте датчик и его подключение",
    },
    "sensor_stuck": {
        "en": "{sensor} channel {channel} is stuck at {count} positions ({ids}): its samples do not change within "
        "the window while the other channels show noise",
        "ru": "канал {channel} ({sensor}) залипает в {count} положениях ({ids}): его отсчёты в окне не меняются, "
        "тогда как у других каналов виден шум",
    },
    "sensor_clipped": {
        "en": "{sensor} channel {channel} is clipped at {extreme:+.0f} counts at {count} positions ({ids}): its "
        "readings pile up at one value, the sensor's range ends there; these positions cannot be calibrated",
        "ru": "канал {channel} ({sensor}) ограничен на {extreme:+.0f} отсч. в {count} положениях ({ids}): отсчёты "
        "скапливаются на одном значении, там кончается диапазон датчика; эти положения для калибровки непригодны",
    },
    "accel_magnitude": {
        "en": "accelerometer: the magnitude of gravity varies by up to {percent:.1f}% between positions (beyond "
        "±{limit_percent:.0f}% at {count} positions: {ids}), where it should be constant: a faulty "
        "accelerometer (gain or nonlinearity changing)",
        "ru": "акселерометры: модуль силы тяжести меняется между положениями до {percent:.1f}% (сверх "
        "±{limit_percent:.0f}% в {count} положениях: {ids}), хотя должен быть постоянным: неисправен "
        "акселерометр (меняется усиление или нелинейность)",
    },
    "mag_magnitude": {
        "en": "magnetometer: the magnitude of the field varies by up to {percent:.1f}% between positions (beyond "
        "±{limit_percent:.0f}% at {count} positions: {ids}), where it should be constant: a field that is "
        "not uniform at the stand (iron nearby) or a faulty magnetometer",
        "ru": "магнитометры: модуль поля меняется между положениями до {percent:.1f}% (сверх "
        "±{limit_percent:.0f}% в {count} положениях: {ids}), хотя должен быть постоянным: поле у стенда "
        "неоднородно (рядом железо) или неисправен магнитометр",
    },
    "sensor_swapped": {
        "en": "{sensor} channels {channels} appear swapped (read the axes {pairs}): check the channel order of the probe's "
        "wiring or its profile",
        "ru": "каналы {channels} ({sensor}), по-видимому, перепутаны (показывают оси {pairs}): проверьте порядок каналов "
        "в подключении прибора или в его профиле",
    },
    "sensor_flipped": {
        "en": "{sensor} channel {channels} reads with the opposite sign to the tool frame: the calibration absorbs "
        "it as a negative scale; check the probe's wiring",
        "ru": "канал {channels} ({sensor}) показывает с обратным знаком относительно осей прибора: калибровка "
        "учтёт это отрицательным масштабом; проверьте подключение прибора",
    },
    # -- the command line's own lines
    "solve_accepted": {
        "en": "{out}: calibration accepted — accelerometers {acc}, magnetometers {mag}, Δα = {dalpha:+.3f}°",
        "ru": "{out}: калибровка принята — акселерометры: {acc}; магнитометры: {mag}; Δα = {dalpha:+.3f}°",
    },
    "solve_verification": {
        "en": "; verification max |error| zenith {ez:.3f}°, azimuth {ea:.3f}°",
        "ru": "; проверка: макс. |погрешность| зенитного угла {ez:.3f}°, азимута {ea:.3f}°",
    },
    "solve_model": {
        "en": "{form} degree {degree}",
        "ru": "{form}, степень {degree}",
    },
    "solve_not_accepted": {
        "en": "calibration not accepted; see {file}",
        "ru": "калибровка не принята; см. {file}",
    },
    "warning": {"en": "warning: {text}", "ru": "предупреждение: {text}"},
    "registered": {
        "en": "{folder}: registered as pending in {where} (calibration {sha}…){extra}",
        "ru": "{folder}: зарегистрирована как ожидающая утверждения в {where} (калибровка {sha}…){extra}",
    },
    "already_registered": {
        "en": "{folder}: already registered in {where} (calibration {sha}…){extra}",
        "ru": "{folder}: уже зарегистрирована в {where} (калибровка {sha}…){extra}",
    },
    "as_found_against": {"en": "; as found against {earlier}", "ru": "; до калибровки — по {earlier}"},
    "drift_flags": {"en": "; {n} drift flag(s)", "ru": "; отметок дрейфа: {n}"},
    "registration_pending": {
        "en": "{folder}: the calibration and its draft certificate are written; the registration is pending "
        "(registration-pending.json). When the registry is back run `inclical registry sync {folder}` "
        "(review of the folder also registers it first).",
        "ru": "{folder}: калибровка и проект сертификата записаны; регистрация отложена "
        "(registration-pending.json). Когда реестр станет доступен, выполните `inclical registry sync {folder}` "
        "(проверка папки тоже сначала её регистрирует).",
    },
    "review_unchanged": {
        "en": "{label} (already approved by {by} on {on}; nothing changed)",
        "ru": "{label} (уже утверждён: {by}, {on}; ничего не изменено)",
    },
    "review_rerendered": {
        "en": "{label} (already approved; {file} rendered again as final)",
        "ru": "{label} (уже утверждён; {file} заново выпущен как окончательный)",
    },
    "review_rejected": {
        "en": "{folder}: calibration {sha}… rejected by {by}",
        "ru": "{folder}: калибровка {sha}… отклонена ({by})",
    },
    "review_reissued": {
        "en": "{label} (replaces {old}: {reason})",
        "ru": "{label} (заменяет {old}: {reason})",
    },
    "replay_short": {
        "en": "the recording ends at t={t:.1f} s (line {line}) with {have} of {total} calibration positions captured; "
        "next missing: {next}",
        "ru": "запись кончается на t={t:.1f} с (строка {line}): записано {have} из {total} калибровочных положений; "
        "следующее недостающее: {next}",
    },
    "replay_done": {
        "en": "replayed {file}: {n} positions captured, session {session}, calibration {calibration} ({verdict})",
        "ru": "воспроизведено {file}: записано положений: {n}, сеанс {session}, калибровка {calibration} ({verdict})",
    },
    "cli_usage_error": {"en": "{prog}: {message} (see {prog} --help)", "ru": "{prog}: {message} (см. {prog} --help)"},
    "cli_expected_integer": {
        "en": "expected {what} (an integer), got {got}",
        "ru": "ожидалось: {what} (целое число), а задано {got}",
    },
    "cli_integer_range": {
        "en": "expected {what} within {lo}…{hi}, got {got}",
        "ru": "ожидалось: {what} от {lo} до {hi}, а задано {got}",
    },
    "cli_expected_number": {
        "en": "expected {what} (a number), got {got}",
        "ru": "ожидалось: {what} (число), а задано {got}",
    },
    "cli_number_range": {
        "en": "expected {what} above {lo:g} and at most {hi:g}, got {got}",
        "ru": "ожидалось: {what} больше {lo:g} и не больше {hi:g}, а задано {got}",
    },
    "cli_number_range_closed": {
        "en": "expected {what} within {lo:g}…{hi:g}, got {got}",
        "ru": "ожидалось: {what} от {lo:g} до {hi:g}, а задано {got}",
    },
    "terminated": {
        "en": "terminated; files being written were left as they were before",
        "ru": "прервано сигналом; записывавшиеся файлы оставлены такими, какими были",
    },
    "accepted": {"en": "accepted", "ru": "принята"},
    "gates_failed": {"en": "gates failed", "ru": "критерии качества не выполнены"},
    # an old file's warning, kept as its text (it has no code): shown as written
    "text": {"en": "{text}", "ru": "{text}"},
}

#: quality gates by the name calibration.json records, in Russian (English: the name itself)
GATES: dict[str, dict[str, str]] = {
    "misplaced position": {"ru": "неверно установленное положение"},
    "misplaced positions": {"ru": "неверно установленные положения"},
    "plane residual": {"ru": "невязка плоскости"},
    "magnetometer residual": {"ru": "невязка магнитометров"},
    "verification": {"ru": "проверка"},
    "initial solution": {"ru": "начальное решение"},
    "azimuth coverage": {"ru": "охват по азимуту"},
    "fit": {"ru": "подгонка"},
    "accelerometer dead": {"ru": "акселерометр не работает"},
    "magnetometer dead": {"ru": "магнитометр не работает"},
    "accelerometer stuck": {"ru": "акселерометр залипает"},
    "magnetometer stuck": {"ru": "магнитометр залипает"},
    "accelerometer clipped": {"ru": "акселерометр ограничен"},
    "magnetometer clipped": {"ru": "магнитометр ограничен"},
    "accelerometer magnitude": {"ru": "модуль силы тяжести"},
    "magnetometer magnitude": {"ru": "модуль поля"},
    "accelerometer swapped": {"ru": "каналы акселерометров перепутаны"},
    "magnetometer swapped": {"ru": "каналы магнитометров перепутаны"},
    "accelerometer flipped": {"ru": "знак канала акселерометра"},
    "magnetometer flipped": {"ru": "знак канала магнитометра"},
}

#: words a template takes as parameters, in Russian (English: the word itself)
WORDS: dict[str, dict[str, str]] = {
    "accelerometer": {"ru": "акселерометр"},
    "magnetometer": {"ru": "магнитометр"},
}
#: what a command-line value should be ("expected {what}"), in Russian
WORDS.update(
    {
        "a seed": {"ru": "начальное число"},
        "a baud rate": {"ru": "скорость порта"},
        "a TCP port": {"ru": "номер порта"},
        "a duration in seconds": {"ru": "длительность в секундах"},
        "frames per second": {"ru": "кадров в секунду"},
        "a latitude in degrees": {"ru": "широта в градусах"},
        "a longitude in degrees": {"ru": "долгота в градусах"},
        "an altitude in km": {"ru": "высота в км"},
    }
)
#: the parameters whose value is one of WORDS
WORD_PARAMS = frozenset({"sensor"})

FORMS = {
    "ru": {
        "none": "линейная",
        "own-sign": "по знаку собственной проекции",
        "printed": "как в статье",
        "blend": "сглаженная",
        "paper": "форма статьи",
    }
}

AND = {"en": " and ", "ru": " и "}
MORE = {"en": " and {n} more", "ru": " и ещё {n}"}
#: a list parameter shows this many items, then "and N more"
LIST_ITEMS = 8


def lang_of(lang: str) -> str:
    return lang if lang in LANGS else "en"


def form_name(form: str, lang: str) -> str:
    return FORMS.get(lang, {}).get(form, form)


def gate_name(gate: str, lang: str = "en") -> str:
    """A quality gate's name in `lang` (an unknown one, from a newer file, as it is)."""
    return GATES.get(gate, {}).get(lang_of(lang), gate)


def word(w: str, lang: str = "en") -> str:
    return WORDS.get(w, {}).get(lang_of(lang), w)


def listing(items: Sequence[Any], lang: str = "en", n: int = LIST_ITEMS) -> str:
    """Position ids or channel names for a message: the first `n`, then "and N more"."""
    if len(items) == 2:
        return AND[lang_of(lang)].join(str(x) for x in items)
    shown = ", ".join(str(x) for x in items[:n])
    return shown + (MORE[lang_of(lang)].format(n=len(items) - n) if len(items) > n else "")


def _value(key: str, v: Any, lang: str) -> Any:
    if isinstance(v, (list, tuple)):
        return listing([word(str(x), lang) for x in v], lang)
    if key in WORD_PARAMS and isinstance(v, str):
        return word(v, lang)
    return v


def text(code: str, params: Mapping[str, Any], lang: str = "en") -> str:
    """The message of `code` in `lang`; an unknown code (a newer file) shows code and params."""
    t = TEMPLATES.get(code, {}).get(lang_of(lang))
    if t is None:
        return f"{code} {dict(params)}"
    try:
        return t.format(**{k: _value(k, v, lang) for k, v in params.items()})
    except (KeyError, ValueError, IndexError, TypeError):
        return f"{code} {dict(params)}"


def fields(code: str) -> set[str]:
    """The parameter names a code's templates use (the same in every language)."""
    out: set[str] = set()
    for t in TEMPLATES[code].values():
        out |= {f for _, f, _, _ in string.Formatter().parse(t) if f}
    return out


def error_text(e: BaseException, lang: str = "en") -> str:
    """An error's line in `lang` where it carries a code (SessionError, SolveError), else as it is."""
    text = getattr(e, "text", None)
    if getattr(e, "code", "") and callable(text):
        return str(text(lang))
    return str(e)


def failure_line(
    gate: str, code: str, params: Mapping[str, Any], message: str, positions: Sequence[str], lang: str = "en"
) -> str:
    """ "gate: message [positions]" in `lang` (the recorded English message where there is no code)."""
    msg = text(code, params, lang) if code else message
    where = f" [{', '.join(positions)}]" if positions else ""
    return f"{gate_name(gate, lang)}: {msg}{where}"


def failure_dict_line(f: Mapping[str, Any], lang: str = "en") -> str:
    """failure_line for a gate failure as calibration.json holds it."""
    code = f.get("code") if isinstance(f.get("code"), str) else ""
    params = f.get("params") if isinstance(f.get("params"), dict) else {}
    return failure_line(
        str(f.get("gate", "")),
        code or "",
        params or {},
        str(f.get("message", "")),
        [str(p) for p in (f.get("positions") or [])],
        lang,
    )


#: what the system says of a file it cannot read or write, in Russian (by errno)
OS_ERRORS_RU = {
    errno.ENOENT: "нет такого файла или папки",
    errno.EACCES: "нет прав доступа",
    errno.EPERM: "операция не разрешена",
    errno.ENOSPC: "нет места на диске",
    errno.EROFS: "файловая система только для чтения",
    errno.EISDIR: "это папка",
    errno.ENOTDIR: "не папка",
    errno.EEXIST: "уже существует",
    errno.EBUSY: "устройство или файл заняты",
    errno.EIO: "ошибка ввода-вывода",
    errno.ENAMETOOLONG: "слишком длинное имя",
    errno.EDQUOT: "превышена квота диска",
}


def os_error(e: OSError, lang: str = "en") -> str:
    """The reason of an OSError in `lang` (the system's own words in English, as it says them)."""
    if lang_of(lang) == "ru" and e.errno in OS_ERRORS_RU:
        return OS_ERRORS_RU[e.errno]
    return str(e.strerror or e)
