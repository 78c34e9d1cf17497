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

import re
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
    "temperature_range_accelerometer": {
        "en": "board temperature changed by {range_c:.1f} °C during the session (limit {limit_c:.1f} °C) and "
        "the accelerometers kept no temperature term: their coefficients may carry a drift",
        "ru": "температура платы за сеанс изменилась на {range_c:.1f} °C (предел {limit_c:.1f} °C), а в модели "
        "акселерометров температурных членов нет: их коэффициенты могут содержать дрейф",
    },
    "temperature_range_magnetometer": {
        "en": "board temperature changed by {range_c:.1f} °C during the session (limit {limit_c:.1f} °C) and "
        "the magnetometers kept no temperature term: their coefficients may carry a drift",
        "ru": "температура платы за сеанс изменилась на {range_c:.1f} °C (предел {limit_c:.1f} °C), а в модели "
        "магнитометров температурных членов нет: их коэффициенты могут содержать дрейф",
    },
    "positions_missing": {
        "en": "the session holds {have} of {total} calibration positions (missing {missing}): solved without them",
        "ru": "в сеансе {have} из {total} калибровочных положений (нет {missing}): решено без них",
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
    "json_line_bad": {
        "en": "not valid JSON at column {column}: {detail}",
        "ru": "не JSON: ошибка в столбце {column}",
    },
    "json_line_truncated": {
        "en": "not valid JSON at column {column}: {detail} (the line is cut short)",
        "ru": "не JSON: ошибка в столбце {column} (строка обрезана)",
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
    # -- schema checks of every format (app/core/validate.py), {what} worded through PHRASES
    "expected_what": {"en": "expected {what}, got {got}", "ru": "ожидалось: {what}; записано {got}"},
    "expected_what_items": {
        "en": "expected {what}, got {n} item(s)",
        "ru": "ожидалось: {what}; записано элементов: {n}",
    },
    "expected_what_max_items": {
        "en": "expected {what} of at most {max} items, got {n}",
        "ru": "ожидалось: {what}, не больше {max} элементов; записано {n}",
    },
    "expected_what_chars": {
        "en": "expected {what} of at most {max} characters, got {n}",
        "ru": "ожидалось: {what}, не больше {max} символов; записано {n}",
    },
    "expected_integer_within": {
        "en": "expected an integer within {lo}…{hi}, got {got}",
        "ru": "ожидалось целое число от {lo} до {hi}; записано {got}",
    },
    "expected_finite": {
        "en": "expected a finite number{or_null}, got {got}",
        "ru": "ожидалось конечное число{or_null}; записано {got}",
    },
    "expected_finite_within": {
        "en": "expected a finite number within {lo:g}…{hi:g}{unit}{or_null}, got {got}",
        "ru": "ожидалось конечное число от {lo:g} до {hi:g}{unit}{or_null}; записано {got}",
    },
    "expected_finite_min": {
        "en": "expected a finite number ≥ {lo:g}{unit}{or_null}, got {got}",
        "ru": "ожидалось конечное число ≥ {lo:g}{unit}{or_null}; записано {got}",
    },
    "expected_finite_max": {
        "en": "expected a finite number ≤ {hi:g}{unit}{or_null}, got {got}",
        "ru": "ожидалось конечное число ≤ {hi:g}{unit}{or_null}; записано {got}",
    },
    "expected_one_of": {
        "en": "expected one of {choices}, got {got}",
        "ru": "ожидалось одно из: {choices}; записано {got}",
    },
    "expected_square_matrix": {
        "en": "expected a finite {n}×{n} matrix of numbers (one row and one column per parameter)",
        "ru": "ожидалась конечная матрица чисел {n}×{n} (по строке и столбцу на каждый параметр)",
    },
    "expected_terms": {
        "en": "expected the terms {terms} for {layout}, got {got}",
        "ru": "ожидались члены {terms}; записано {got}",
    },
    "empty_text": {"en": "empty: a value is needed here", "ru": "пусто: здесь нужно значение"},
    "expected_utc_time": {
        "en": "expected an ISO 8601 UTC time (2026-12-12T08:00:00Z), got {got}",
        "ru": "ожидалось время UTC по ISO 8601 (2026-12-12T08:00:00Z); записано {got}",
    },
    "empty_by_zenith": {
        "en": "empty: U is stated per set zenith angle",
        "ru": "пусто: U указывается для каждого заданного зенитного угла",
    },
    "empty_components": {
        "en": "empty: the budget lists its components",
        "ru": "пусто: в бюджете перечисляются его составляющие",
    },
    "expected_format": {"en": 'expected "{format}", got {got}', "ru": 'ожидалось "{format}"; записано {got}'},
    "expected_positive_integer": {
        "en": "expected a positive integer, got {got}",
        "ru": "ожидалось целое положительное число; записано {got}",
    },
    "version_too_new": {
        "en": "version {version} is newer than this program reads ({reads})",
        "ru": "версия {version} новее той, что читает эта программа ({reads})",
    },
    "expected_row": {
        "en": "expected a list of {n} numbers ({columns})",
        "ru": "ожидался список из {n} чисел ({columns})",
    },
    "expected_sample": {
        "en": "expected a finite number{or_null} within {lo:.10g}…{hi:.10g} for {column}, got {got}",
        "ru": "ожидалось конечное число{or_null} от {lo:.10g} до {hi:.10g} для {column}; записано {got}",
    },
    "scale_too_small": {
        "en": "a scale factor of {scale:g} cannot be applied (expected |scale| ≥ {least:g})",
        "ru": "масштабный коэффициент {scale:g} применить нельзя (ожидалось |масштаб| ≥ {least:g})",
    },
    "nonlinearity_missing": {
        "en": 'missing; a linear triad says {{"form": "none", "degree": 0, "coefficients": [[], [], []]}}',
        "ru": 'отсутствует; у линейной триады записано {{"form": "none", "degree": 0, "coefficients": [[], [], []]}}',
    },
    "accepted_with_failures": {
        "en": "true, but gate_failures lists {n} failure(s)",
        "ru": "true, но в gate_failures записано нарушений: {n}",
    },
    "json_line_too_long": {
        "en": "{n} characters of JSON, more than the {max} allowed",
        "ru": "{n} символов JSON — больше допустимых {max}",
    },
    "event_not_object": {
        "en": 'an event must be a JSON object with a string "event"',
        "ru": 'событие должно быть объектом JSON со строкой "event"',
    },
    "missing_columns": {"en": "missing sensor column(s) {columns}", "ru": "нет столбцов датчиков: {columns}"},
    "duplicate_columns": {"en": "duplicate column names", "ru": "имена столбцов повторяются"},
    "no_samples": {"en": "position {id} has no samples", "ru": "в положении {id} нет отсчётов"},
    "duplicate_id": {
        "en": "duplicate position id {id} (also positions[{other}])",
        "ru": "обозначение положения {id} повторяется (также positions[{other}])",
    },
    "bad_id_for_stage": {
        "en": "{id} is not a valid id for stage {stage}",
        "ru": "{id} — недопустимое обозначение для этапа {stage}",
    },
    "expected_value_for": {
        "en": "expected {want} for {id}, got {got}",
        "ru": "для {id} ожидалось {want}; записано {got}",
    },
    "missing_limb": {"en": "missing (the limb reading)", "ru": "отсутствует (отсчёт лимба)"},
    "not_json_here": {"en": "not valid JSON ({detail})", "ru": "ошибка JSON"},
    "unknown_field": {"en": "unknown field (a typing error?)", "ru": "неизвестное поле (опечатка?)"},
    "unknown_name": {"en": "unknown field; known: {known}", "ru": "неизвестное поле; известны: {known}"},
    "unknown_component": {
        "en": "unknown component; known: {known}",
        "ru": "неизвестная составляющая; известны: {known}",
    },
    "missing_names": {"en": "missing component(s): {names}", "ru": "не хватает составляющих: {names}"},
    "expected_months": {
        "en": "expected null or a whole number of months 1…120, got {got}",
        "ru": "ожидалось null или целое число месяцев от 1 до 120; записано {got}",
    },
    "cannot_read": {"en": "cannot read: {reason}", "ru": "не читается: {reason}"},
    "not_utf8_text": {"en": "not UTF-8 text", "ru": "текст не в кодировке UTF-8"},
    # -- recordings (*.inclrec)
    "rec_header_object": {"en": "the header must be a JSON object", "ru": "заголовок должен быть объектом JSON"},
    "rec_protocol_name": {"en": "expected a protocol name, got {got}", "ru": "ожидалось имя протокола; записано {got}"},
    "rec_unknown_protocol": {
        "en": "unknown protocol {protocol} (known: {known})",
        "ru": "неизвестный протокол {protocol} (известны: {known})",
    },
    "rec_empty": {"en": "empty file: expected a JSON header", "ru": "файл пуст: ожидался заголовок JSON"},
    "rec_line_shape": {
        "en": "expected '<t><TAB><sentence>' or '<t><TAB>#<json>'",
        "ru": "ожидалось «время<TAB>сообщение» или «время<TAB>#<JSON>»",
    },
    "rec_time_not_number": {"en": "time {time} is not a decimal number", "ru": "время {time} — не десятичное число"},
    "rec_time_negative": {
        "en": "time {time} is not a non-negative decimal number",
        "ru": "время {time} — не неотрицательное десятичное число",
    },
    "rec_time_backwards": {
        "en": "time goes backwards ({time} after {last:g})",
        "ru": "время идёт назад ({time} после {last:g})",
    },
    "rec_empty_sentence": {"en": "empty sentence", "ru": "пустое сообщение"},
    "rec_line_too_long": {
        "en": "longer than {max} bytes (a sentence is under 100): not a recording line",
        "ru": "длиннее {max} байт (сообщение короче 100): не строка записи",
    },
    "rec_unknown_position": {
        "en": "capture event names an unknown position {id}",
        "ru": "событие съёма называет неизвестное положение {id}",
    },
    "cannot_remove_certificate": {
        "en": "cannot remove the previous certificate: {reason}",
        "ru": "прежний сертификат не удаляется: {reason}",
    },
    # -- the frames `apply` reads (CSV)
    "csv_unreadable": {"en": "not a CSV file of frames ({detail})", "ru": "не файл CSV с кадрами"},
    "csv_empty": {"en": "empty file; expected the header {header}", "ru": "файл пуст; ожидался заголовок {header}"},
    "csv_header": {
        "en": "expected the header {header}, got {got}",
        "ru": "ожидался заголовок {header}; записано {got}",
    },
    "csv_blank_row": {
        "en": "an empty row between frames; the output has one row per input row: remove the row or fill it",
        "ru": "пустая строка между кадрами; в выводе по строке на каждую входную: удалите её или заполните",
    },
    "csv_fields": {"en": "expected {want} fields, got {n}", "ru": "ожидалось полей: {want}; записано {n}"},
    "csv_raw": {
        "en": "expected a finite raw count within ±{limit}, got {got}",
        "ru": "ожидался конечный отсчёт датчика в пределах ±{limit}; записано {got}",
    },
    "csv_temp": {"en": "expected a number or empty, got {got}", "ru": "ожидалось число или пусто; записано {got}"},
    "csv_temp_range": {
        "en": "expected a board temperature within ±{limit:g} °C, got {got}",
        "ru": "ожидалась температура платы в пределах ±{limit:g} °C; записано {got}",
    },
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
        "en": "stage-1 plane {plane} has {have} of 8 positions (missing {missing}); at least 6 are needed; the "
        "session holds {have_all} of {total} calibration positions (missing {missing_all}): an unfinished session "
        "is resumed in the workstation (Open and resume…)",
        "ru": "в плоскости {plane} этапа 1 {have} положений из 8 (нет {missing}); нужно не меньше 6; в сеансе "
        "{have_all} из {total} калибровочных положений (нет {missing_all}): незаконченный сеанс продолжают "
        "в рабочей станции (Открыть и продолжить…)",
    },
    "stage2_incomplete": {
        "en": "stage 2 has {have} of 24 magnetometer positions; at least 12 are needed; the session holds "
        "{have_all} of {total} calibration positions (missing {missing_all}): an unfinished session is resumed in "
        "the workstation (Open and resume…)",
        "ru": "на этапе 2 {have} положений магнитометров из 24; нужно не меньше 12; в сеансе {have_all} из {total} "
        "калибровочных положений (нет {missing_all}): незаконченный сеанс продолжают в рабочей станции "
        "(Открыть и продолжить…)",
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
    "replay_link_lost": {
        "en": "; the probe's link was lost at t={t:.1f} s (line {line}) and did not come back",
        "ru": "; связь с прибором потеряна на t={t:.1f} с (строка {line}) и не вернулась",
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
    # -- files the program writes (app/core/fileio.py) and reads
    "output_is_folder": {"en": "is a folder, not a file name", "ru": "это папка, а не имя файла"},
    "output_no_folder": {"en": "the folder {folder} does not exist", "ru": "папки {folder} нет"},
    "cannot_create_folder": {"en": "cannot create the folder: {reason}", "ru": "папка не создаётся: {reason}"},
    "cannot_write": {"en": "cannot write: {reason}", "ru": "не записывается: {reason}"},
    "not_finite_json": {
        "en": "{where}: not a finite number; refusing to write a file that is not JSON",
        "ru": "{where}: не конечное число; файл, который не был бы JSON, не записывается",
    },
    "pdf_unreadable": {"en": "cannot read back the PDF: {reason}", "ru": "записанный PDF не читается: {reason}"},
    "pdf_short": {
        "en": "the PDF was not written completely ({size} bytes)",
        "ru": "PDF записан не полностью ({size} байт)",
    },
    "pdf_short_full": {
        "en": "the PDF was not written completely ({size} bytes): the disk is full",
        "ru": "PDF записан не полностью ({size} байт): диск заполнен",
    },
    "pdf_short_maybe_full": {
        "en": "the PDF was not written completely ({size} bytes); is the disk full?",
        "ru": "PDF записан не полностью ({size} байт); не заполнен ли диск?",
    },
    "certificate_cannot_paint": {
        "en": "{file}: cannot open the certificate for writing",
        "ru": "{file}: сертификат не открывается для записи",
    },
    "cannot_replace": {"en": "cannot replace the file: {reason}", "ru": "файл не заменяется: {reason}"},
    "output_kept": {
        "en": "already exists and is kept (not written by this run); {hint}",
        "ru": "уже существует и сохранён (записан не этим запуском); {hint}",
    },
    "hint_simulate_replace": {
        "en": "simulate never replaces a file unasked: choose another name, or give --replace",
        "ru": "имитация не заменяет файл без спроса: выберите другое имя или укажите --replace",
    },
    "hint_replay_new_folder": {
        "en": "replay writes a new session and calibration: give it a new or empty folder",
        "ru": "replay пишет новый сеанс и калибровку: укажите новую или пустую папку",
    },
    "not_a_calibration_folder": {
        "en": "no such file (is this a calibration folder written by inclical solve?)",
        "ru": "нет такого файла (это папка калибровки, записанная inclical solve?)",
    },
    "folders_full": {
        "en": "999 calibrations of #{serial} on {day} already; choose another folder",
        "ru": "у прибора № {serial} за {day} уже 999 калибровок; выберите другую папку",
    },
    "output_not_writable": {"en": "the output folder is not writable", "ru": "в папку результатов нельзя писать"},
    "output_cannot_create": {
        "en": "cannot create the output folder: {reason}",
        "ru": "папка результатов не создаётся: {reason}",
    },
    # -- apply
    "apply_rejected": {
        "en": "this calibration was rejected by its quality gates: {first}{more}; --allow-rejected applies it anyway",
        "ru": "калибровка отклонена по критериям качества: {first}{more}; --allow-rejected применяет её всё же",
    },
    "apply_rejected_unfitted": {
        "en": "this calibration was stopped by its quality gates before any coefficients were fitted: "
        "{first}{more}; there is nothing to apply",
        "ru": "расчёт калибровки остановлен критериями качества до того, как найдены коэффициенты: "
        "{first}{more}; применять нечего",
    },
    "more_reasons": {"en": " (+{n} more)", "ru": " (и ещё {n})"},
    "no_reason": {"en": "no reason recorded", "ru": "причина не записана"},
    "apply_no_budget": {
        "en": "this calibration carries no uncertainty budget (solved by an older version or by the "
        "paper's gradient procedure); solve it again to use --uncertainty",
        "ru": "в калибровке нет бюджета неопределённости (рассчитана старой версией или градиентным "
        "методом статьи); рассчитайте её заново, чтобы использовать --uncertainty",
    },
    "apply_no_temperature": {
        "en": "note: {file}: {n} of {total} frames have no temp_c; they are taken at the calibration's "
        "reference temperature {ref:.2f} °C (no temperature correction)",
        "ru": "примечание: {file}: у {n} из {total} кадров нет temp_c; они взяты при опорной температуре "
        "калибровки {ref:.2f} °C (без температурной поправки)",
    },
    "apply_rejected_applied": {
        "en": "{file}: applied although it was rejected by its quality gates (--allow-rejected)",
        "ru": "{file}: применена, хотя отклонена по критериям качества (--allow-rejected)",
    },
    # -- simulate, field
    "simulate_done": {
        "en": "{file}: {n} positions, probe {model} #{serial} (seed {seed}, family {family})",
        "ru": "{file}: положений: {n}, прибор {model} № {serial} (начальное число {seed}, семейство {family})",
    },
    "field_bad_date": {"en": "expected YYYY-MM-DD, got {got}", "ru": "ожидалась дата ГГГГ-ММ-ДД; задано {got}"},
    "field_bad_site": {
        "en": "expected latitude within ±90° and longitude within -180…360°, got {lat}, {lon}",
        "ru": "ожидались широта в пределах ±90° и долгота от -180 до 360°; задано {lat}, {lon}",
    },
    "field_no_model": {
        "en": "no geomagnetic model is available (pygeomag missing or failed; see the log)",
        "ru": "модель геомагнитного поля недоступна (пакета pygeomag нет или он дал сбой; см. журнал)",
    },
    # -- record, probe-sim
    "record_bad_seconds": {
        "en": "--seconds must be a positive number, not {got}",
        "ru": "--seconds должно быть положительным числом, а не {got}",
    },
    "record_no_folder": {"en": "directory {folder} does not exist", "ru": "папки {folder} нет"},
    "record_exists": {
        "en": "already exists and is kept; a recording never replaces a file — choose another name",
        "ru": "уже существует и сохранён; запись никогда не заменяет файл — выберите другое имя",
    },
    "record_cannot_write": {"en": "cannot write the recording: {reason}", "ru": "запись в файл не удаётся: {reason}"},
    "record_stops": {
        "en": "{problem}; the recording stops here ({n} sentences kept)",
        "ru": "{problem}; запись остановлена ({n} сообщений сохранено)",
    },
    "record_done": {
        "en": "{n} sentences ({frames} frames; rejected: {rejected}; lost {lost}; disconnects {disconnects}) "
        "to {file} in {seconds:.2f} s{extra}",
        "ru": "сообщений: {n} (кадров: {frames}; отброшено: {rejected}; потеряно: {lost}; обрывов связи: "
        "{disconnects}) в {file} за {seconds:.2f} с{extra}",
    },
    "record_none_rejected": {"en": "none", "ru": "нет"},
    "record_unrecorded": {
        "en": "; not recorded: {n} sentences (limits {rejected} rejected and {lines} in all per second; "
        "{behind} behind the writer)",
        "ru": "; не записано сообщений: {n} (пределы в секунду: {rejected} отброшенных и {lines} всего; "
        "отстало от записи: {behind})",
    },
    "record_overflow": {
        "en": "; {n} frames dropped from the link's full queue",
        "ru": "; кадров выброшено из переполненной очереди связи: {n}",
    },
    "record_link_lost": {
        "en": "the link is lost at t={t:.1f} s ({detail}); the recording goes on when it comes back — Ctrl-C ends it",
        "ru": "связь потеряна на t={t:.1f} с ({detail}); запись продолжится, когда связь вернётся, — Ctrl-C "
        "завершает её",
    },
    "record_link_stalled": {
        "en": "no frame for {seconds:g} s at t={t:.1f} s; the recording goes on when frames come again — Ctrl-C ends it",
        "ru": "нет кадров {seconds:g} с на t={t:.1f} с; запись продолжится, когда кадры пойдут снова, — Ctrl-C "
        "завершает её",
    },
    "record_link_back": {"en": "the link is back at t={t:.1f} s", "ru": "связь восстановлена на t={t:.1f} с"},
    "record_link_not_back": {
        "en": "; the link was lost at t={t:.1f} s and did not come back: nothing was recorded after it",
        "ru": "; связь потеряна на t={t:.1f} с и не вернулась: после этого ничего не записано",
    },
    "record_interrupted": {"en": " (interrupted)", "ru": " (прервано)"},
    "port_cannot_open": {"en": "cannot open port {port}: {reason}", "ru": "порт {port} не открывается: {reason}"},
    "sim_bad_rate": {
        "en": "--rate must be within (0, 1000] frames/s, not {got}",
        "ru": "--rate должно быть больше 0 и не больше 1000 кадров/с, а не {got}",
    },
    "sim_bad_tcp": {
        "en": "--tcp must be a TCP port number (0…65535), not {got}",
        "ru": "--tcp должно быть номером порта (0…65535), а не {got}",
    },
    "sim_cannot_serve": {
        "en": "cannot serve the probe simulator: {reason}",
        "ru": "имитатор прибора не запускается: {reason}",
    },
    "sim_serving": {
        "en": "probe {model} #{serial}, seed {seed}, {rate:g} frames/s on {url}{where}; {help}",
        "ru": "прибор {model} № {serial}, начальное число {seed}, {rate:g} кадров/с на {url}{where}; {help}",
    },
    "sim_help": {
        "en": "commands on stdin: goto ZENITH AZIMUTH TOOLFACE | fault KIND [SECONDS|COUNT] (KIND: {kinds}) | quit",
        "ru": "команды на стандартном вводе: goto ЗЕНИТ АЗИМУТ ОТКЛОНИТЕЛЬ | fault ВИД [СЕКУНДЫ|ЧИСЛО] "
        "(ВИД: {kinds}) | quit",
    },
    "sim_moving": {
        "en": "moving to {zenith:g}/{azimuth:g}/{toolface:g}, settled in {seconds:.1f} s",
        "ru": "поворот в {zenith:g}/{azimuth:g}/{toolface:g}, успокоится через {seconds:.1f} с",
    },
    "sim_unknown_fault": {"en": "unknown fault {kind}; {help}", "ru": "неизвестная неисправность {kind}; {help}"},
    "sim_injected": {"en": "injected {kind}", "ru": "внесена неисправность {kind}"},
    "sim_bad_command": {"en": "bad command {line}: {reason}", "ru": "неверная команда {line}: нужны числа"},
    # -- replay, gui, desk
    "replay_headless_only": {
        "en": "only --headless is supported; open the GUI with `inclical gui` instead",
        "ru": "поддерживается только --headless; для работы в окне запустите `inclical gui`",
    },
    "no_display": {
        "en": "no display (DISPLAY and WAYLAND_DISPLAY are unset): start it on a desktop or under Xvfb, "
        "or use the headless commands ({commands})",
        "ru": "нет дисплея (DISPLAY и WAYLAND_DISPLAY не заданы): запустите на рабочем столе или под Xvfb "
        "либо используйте команды без окон ({commands})",
    },
    # -- review and the registry
    "review_one_action": {
        "en": "review: give exactly one of --approve, --reject, --reissue",
        "ru": "review: укажите ровно одно из --approve, --reject, --reissue",
    },
    "review_needs_comment": {
        "en": "review --reject: --comment TEXT is required (say why)",
        "ru": "review --reject: нужен --comment ТЕКСТ (почему отклонена)",
    },
    "review_needs_reason": {
        "en": "review --reissue: --reason TEXT is required (ISO/IEC 17025 §7.8.8)",
        "ru": "review --reissue: нужен --reason ТЕКСТ (ГОСТ ISO/IEC 17025 §7.8.8)",
    },
    "option_empty": {
        "en": "{option}: required and must not be empty",
        "ru": "{option}: обязателен и не может быть пустым",
    },
    "not_registered": {
        "en": "{file}: not in the registry {where}; register it with `inclical registry sync {folder}`",
        "ru": "{file}: нет в реестре {where}; зарегистрируйте: `inclical registry sync {folder}`",
    },
    "no_such_sha": {
        "en": "registry {where}: no calibration with SHA-256 {sha}…",
        "ru": "реестр {where}: нет калибровки с SHA-256 {sha}…",
    },
    "tampered": {
        "en": "{file}: changed since it was registered (SHA-256 {now}…, registered {registered}…); nothing was approved",
        "ru": "{file}: изменён после регистрации (SHA-256 {now}…, зарегистрирован {registered}…); ничего не утверждено",
    },
    # the registry out of reach: our sentence ({why}, one of the registry_* reasons below)
    # and, where the driver said something, its own words in brackets (foreign data)
    "registry_unavailable": {"en": "registry {where}: {why}", "ru": "реестр {where}: {why}"},
    "registry_unavailable_said": {
        "en": "registry {where}: {why} (the database said: {said})",
        "ru": "реестр {where}: {why} (сообщение базы данных: {said})",
    },
    "registry_locked": {
        "en": "locked by another program for more than {seconds:g} s; try again when it is done",
        "ru": "занят другой программой дольше {seconds:g} с; повторите, когда она закончит",
    },
    "registry_read_only": {
        "en": "cannot be written: the database file or its folder is read-only for this user",
        "ru": "запись невозможна: файл базы данных или его папка доступны этому пользователю только для чтения",
    },
    "registry_corrupt": {
        "en": "the file is not a usable SQLite database (corrupt, or another kind of file); it was left as it is",
        "ru": "файл не является исправной базой данных SQLite (повреждён или это файл другого рода); он не тронут",
    },
    "registry_cannot_open": {
        "en": "cannot open the database file: does its folder exist, and may this user write there?",
        "ru": "файл базы данных не открывается: существует ли его папка и может ли этот пользователь писать в неё?",
    },
    "registry_auth": {
        "en": "the database server did not accept the user name or password",
        "ru": "сервер базы данных не принял имя пользователя или пароль",
    },
    "registry_no_database": {
        "en": "the database server has no database of that name",
        "ru": "на сервере базы данных нет базы с таким именем",
    },
    "registry_refused": {
        "en": "the server refused the connection: is the database server running, and are the host and port right?",
        "ru": "сервер отказал в соединении: запущен ли сервер базы данных, верны ли адрес и порт?",
    },
    "registry_unknown_host": {
        "en": "the server's host name is not known: check the address",
        "ru": "имя сервера не найдено: проверьте адрес",
    },
    "registry_timeout": {
        "en": "no answer from the database server within {seconds:g} s",
        "ru": "сервер базы данных не ответил за {seconds:g} с",
    },
    "registry_cannot_connect": {
        "en": "cannot connect to the database server",
        "ru": "не удаётся подключиться к серверу базы данных",
    },
    "registry_driver_error": {
        "en": "the database reported an error",
        "ru": "база данных сообщила об ошибке",
    },
    "registry_no_revision": {
        "en": "registry {where}: has registry tables but no schema revision; it was not touched",
        "ru": "реестр {where}: таблицы реестра есть, а версии схемы нет; реестр не тронут",
    },
    "registry_integrity": {
        "en": "registry {where}: the database refused the change: it contradicts what the registry holds "
        "(the database said: {said})",
        "ru": "реестр {where}: база данных отклонила изменение: оно противоречит содержимому реестра "
        "(сообщение базы данных: {said})",
    },
    # the registry setting in the user's settings (app/registry/location.py)
    "settings_unreadable": {
        "en": "{file}: cannot read the settings: {reason}",
        "ru": "{file}: настройки не читаются: {reason}",
    },
    "settings_not_object": {
        "en": "{file}: {where}: expected a JSON object",
        "ru": "{file}: {where}: ожидался объект JSON",
    },
    "settings_registry_url": {
        "en": "{file}: {where}: expected a database URL (sqlite:///PATH or postgresql://USER@HOST:PORT/DB), got {got}",
        "ru": "{file}: {where}: ожидался адрес базы данных (sqlite:///PATH или postgresql://USER@HOST:PORT/DB), "
        "а записано {got}",
    },
    # resources/drift_limits.json
    "drift_limits_unreadable": {
        "en": "{file}: cannot read the drift limits: {reason}",
        "ru": "{file}: пределы дрейфа не читаются: {reason}",
    },
    "drift_limits_table": {
        "en": "{file}: {where}: expected an object of limits (name: largest change not flagged)",
        "ru": "{file}: {where}: ожидался объект пределов (имя: наибольшее изменение без отметки)",
    },
    "drift_limits_models": {
        "en": "{file}: {where}: expected an object with one table of limits per probe model",
        "ru": "{file}: {where}: ожидался объект с таблицей пределов для каждой модели прибора",
    },
    "drift_limit_unknown": {
        "en": "{file}: {where}: unknown limit (a typing error?); known: {known}",
        "ru": "{file}: {where}: неизвестный предел (опечатка?); известны: {known}",
    },
    "drift_limit_value": {
        "en": "{file}: {where}: expected a positive number, got {got}",
        "ru": "{file}: {where}: ожидалось положительное число, а записано {got}",
    },
    "file_not_json": {
        "en": "{file}: line {line}: not valid JSON ({detail})",
        "ru": "{file}: строка {line}: ошибка JSON",
    },
    "replay_capture_refused": {
        "en": "capture of {id} cannot be replayed: {refusal}",
        "ru": "положение {id} при воспроизведении не записывается: {refusal}",
    },
    # what an output folder of `solve` already holds and is kept (app/export.py)
    "output_other_session": {
        "en": "holds another session; it is kept — choose another output folder, or give --replace",
        "ru": "содержит другой сеанс; он сохранён — выберите другую папку результатов или укажите --replace",
    },
    "output_not_ours": {
        "en": "exists and is not a calibration written by inclical; it is kept — choose another output folder",
        "ru": "уже существует и не является калибровкой, записанной inclical; файл сохранён — выберите другую "
        "папку результатов",
    },
    "output_other_calibration": {
        "en": "holds the calibration of another session (another run); it is kept — choose another output "
        "folder, or give --replace",
        "ru": "содержит калибровку другого сеанса (другого запуска); она сохранена — выберите другую папку "
        "результатов или укажите --replace",
    },
    "field_outside_span": {
        "en": "{date} is outside the years {model} is made for ({lo:.0f}–{hi:.0f}): the values are extrapolated "
        "and may be far off; use the lab's own values",
        "ru": "{date} вне лет, для которых составлена модель {model} ({lo:.0f}–{hi:.0f}): значения "
        "экстраполированы и могут быть далеки от истинных; используйте значения лаборатории",
    },
    # -- the quality gates' limits (resources/tolerances.json, app/core/solver/gates.py)
    "tolerance_unknown": {"en": "unknown tolerance (known: {known})", "ru": "неизвестный допуск (известны: {known})"},
    "tolerance_negative": {
        "en": "expected a non-negative number, got {got}",
        "ru": "ожидалось неотрицательное число, записано {got}",
    },
    "tolerance_whole": {"en": "expected a whole number, got {got}", "ru": "ожидалось целое число, записано {got}"},
    # -- a probe-model profile (resources/probe_models, app/core/probe_model.py)
    "profile_positive": {
        "en": "expected a positive number of {unit}, got {got}",
        "ru": "ожидалось положительное число {unit}, записано {got}",
    },
    "profile_triads_object": {
        "en": "expected an object with {triads}",
        "ru": "ожидался объект с разделами {triads}",
    },
    "profile_not_a_triad": {
        "en": "not a triad of the probe (the triads are {triads})",
        "ru": "это не триада прибора (триады: {triads})",
    },
    "profile_unknown_figure": {
        "en": "unknown figure (expected {figures})",
        "ru": "неизвестная величина (ожидались {figures})",
    },
    "profile_model_name": {
        "en": "expected the model name, got {got}",
        "ru": "ожидалось название модели прибора, записано {got}",
    },
    "profile_other_model": {
        "en": "names {named}, not the probe model {model}",
        "ru": "называет модель {named}, а не модель прибора {model}",
    },
    "output_certificate_issued": {
        "en": "is certificate {label}, approved in the registry; it is kept — solve into another output folder "
        "(a new number for this calibration: inclical review {folder} --reissue)",
        "ru": "это сертификат {label}, утверждённый в реестре; он сохранён — укажите другую папку результатов "
        "(новый номер для этой калибровки: inclical review {folder} --reissue)",
    },
    "output_lone_certificate": {
        "en": "a certificate without its calibration.json; it is kept — choose another output folder, or give --replace",
        "ru": "сертификат без своего calibration.json; он сохранён — выберите другую папку результатов или "
        "укажите --replace",
    },
    "pending_unreadable": {
        "en": "cannot read the pending registration: {reason}",
        "ru": "файл отложенной регистрации не читается: {reason}",
    },
    "registry_folder": {
        "en": "cannot create the folder {folder}: {reason}",
        "ru": "не удаётся создать папку {folder}: {reason}",
    },
    "registry_too_new": {
        "en": "registry {where}: its schema revision {revision} is newer than this program knows; "
        "use the newer inclical (the registry was left untouched)",
        "ru": "реестр {where}: версия его схемы {revision} новее, чем знает эта программа; "
        "используйте более новый inclical (реестр не тронут)",
    },
    "cannot_approve_rejected": {
        "en": "calibration {sha}… of #{serial} was rejected; it cannot be approved (solve the session again)",
        "ru": "калибровка {sha}… прибора № {serial} отклонена; утвердить её нельзя (рассчитайте сеанс заново)",
    },
    "cannot_reject": {
        "en": "calibration {sha}… of #{serial} is {status}; only a pending calibration can be rejected",
        "ru": "калибровка {sha}… прибора № {serial} — {status}; отклонить можно только ожидающую утверждения",
    },
    "cannot_reissue": {
        "en": "calibration {sha}… of #{serial} is {status}; only an approved calibration can be re-issued",
        "ru": "калибровка {sha}… прибора № {serial} — {status}; переиздать можно только утверждённую",
    },
    "registry_bad_url": {
        "en": "registry URL {url}: not a database URL (expected sqlite:///PATH or postgresql://USER@HOST:PORT/DB)",
        "ru": "адрес реестра {url}: не адрес базы данных (ожидалось sqlite:///PATH или postgresql://USER@HOST:PORT/DB)",
    },
    "registry_bad_backend": {
        "en": "registry URL {url}: unsupported database {backend} (sqlite or postgresql)",
        "ru": "адрес реестра {url}: база {backend} не поддерживается (sqlite или postgresql)",
    },
    "no_probe": {
        "en": "registry {where}: no calibration of a probe with serial {serial}",
        "ru": "реестр {where}: нет калибровок прибора с заводским номером {serial}",
    },
    "synced": {
        "en": "{folder}: {what} in {where} (calibration {sha}…, {status})",
        "ru": "{folder}: {what} в {where} (калибровка {sha}…, {status})",
    },
    "registered_pending": {"en": "registered as pending", "ru": "зарегистрирована как ожидающая утверждения"},
    "registered_already": {"en": "already registered", "ru": "уже зарегистрирована"},
    "show_probe": {
        "en": "probe #{serial} ({models}): {n} calibration(s)",
        "ru": "прибор № {serial} ({models}): калибровок: {n}",
    },
    "show_row": {
        "en": "ver. max |err| zenith {zenith}, azimuth {azimuth}  drift flags: {flags}  files: {files}",
        "ru": "проверка: макс. |погр.| зенит {zenith}, азимут {azimuth}  дрейф: {flags}  файлы: {files}",
    },
    "none": {"en": "none", "ru": "нет"},
    "list_columns": {
        "en": "serial|model|status|certificate|created (UTC)|operator|sha256",
        "ru": "номер|модель|состояние|сертификат|создана (UTC)|оператор|SHA-256",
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
#: what a value of a file should be (validate.py's `what`), in Russian; a phrase not here shows in English
PHRASES: dict[str, str] = {
    "a JSON object": "объект JSON",
    "an object": "объект",
    "a JSON object of named limits": "объект JSON с именованными допусками",
    "a list": "список",
    "a string": "строка",
    "text": "текст",
    "a SHA-256 in hex": "SHA-256 шестнадцатеричными цифрами",
    "a UTC time string": "время UTC строкой",
    "an ISO 8601 UTC time string": "время UTC по ISO 8601 строкой",
    "a column name": "имя столбца",
    "a list of column names": "список имён столбцов",
    "a list of frames": "список кадров",
    "a list of positions": "список положений",
    "a list of term names": "список имён членов",
    "a list of gate failures": "список нарушенных критериев",
    "a message code": "код сообщения",
    "a position id string": "обозначение положения строкой",
    "a position id": "обозначение положения",
    "an event name": "имя события",
    "an object of named parameters": "объект с именованными параметрами",
    "an object with model and serial": "объект с model и serial",
    "an object with the triad's coefficients": "объект с коэффициентами триады",
    "an object with zenith/azimuth/toolface": "объект с zenith/azimuth/toolface",
    "an object {gate, message, positions}": "объект {gate, message, positions}",
    "an object {form, degree, coefficients}": "объект {form, degree, coefficients}",
    "an object {model, reference_c, bias_per_c, scale_per_c}": "объект {model, reference_c, bias_per_c, scale_per_c}",
    "an object {code, params}": "объект {code, params}",
    "the customer's name": "имя заказчика",
    "the operator's name": "имя оператора",
    "an object of components": "объект с составляющими",
    "an object with value and distribution": "объект с value и distribution",
}
#: phrases with a number in them: (English pattern, Russian with {0})
PHRASE_PATTERNS: list[tuple[str, str]] = [
    (r"a list of (\d+) finite numbers", "список из {0} конечных чисел"),
    (r"a list of (\d+) numbers", "список из {0} чисел"),
    (r"a row of (\d+) numbers", "строка из {0} чисел"),
]
#: units a range is given in, in Russian
UNITS = {
    "degrees": "градусов",
    "millionths of the unit field per °C": "миллионных долей единичного поля на °C",
    "ppm of the scale per °C": "миллионных долей масштаба на °C",
    "° (the limb reading)": "° (отсчёт лимба)",
    "° (the quadrant reading)": "° (отсчёт квадранта)",
    " nT": " нТл",
    " s": " с",
    " °C": " °C",
    "°": "°",
    " g": " g",
    " Hz": " Гц",
    " %": " %",
}
#: what the system says of a file or a port (strerror) and our hints, in Russian
REASONS = {
    "No such file or directory": "нет такого файла или папки",
    "not UTF-8 text": "текст не в кодировке UTF-8",
    "Permission denied": "нет прав доступа",
    "permission denied": "нет прав доступа",
    "Operation not permitted": "операция не разрешена",
    "No space left on device": "нет места на диске",
    "the disk is full": "диск заполнен",
    "Disk quota exceeded": "превышена квота диска",
    "the disk quota is exceeded": "превышена квота диска",
    "Read-only file system": "файловая система только для чтения",
    "the file system is read-only": "файловая система только для чтения",
    "Is a directory": "это папка",
    "Not a directory": "не папка",
    "File exists": "уже существует",
    "Device or resource busy": "устройство или файл заняты",
    "Input/output error": "ошибка ввода-вывода",
    "File name too long": "слишком длинное имя",
    "No such device": "нет такого устройства",
    "Connection refused": "в соединении отказано",
    "Address already in use": "адрес уже занят",
    "a file of that name is already there": "файл с таким именем уже есть",
    "a part of the path is a file, not a folder": "часть пути — файл, а не папка",
    "not a serial port": "это не последовательный порт",
    "No route to host": "узел недоступен",
    "Connection timed out": "время соединения истекло",
}
#: the states of a calibration in the registry and of its files, in Russian (human output only)
WORDS.update(
    {
        "pending": {"ru": "ожидает утверждения"},
        "approved": {"ru": "утверждена"},
        "rejected": {"ru": "отклонена"},
        "superseded": {"ru": "заменена"},
        "ok": {"ru": "в порядке"},
        "changed": {"ru": "изменены"},
        "missing": {"ru": "файла нет"},
        "absent": {"ru": "папки нет"},
        " or null": {"ru": " или null"},
    }
)
#: why the protocol dropped a sentence (app/probe/protocol.py REJECT_REASONS), in Russian
WORDS.update(
    {
        "checksum": {"ru": "контрольная сумма"},
        "format": {"ru": "формат"},
        "range": {"ru": "вне диапазона"},
        "overlong": {"ru": "слишком длинные"},
    }
)
#: the parameters whose value is one of WORDS
WORD_PARAMS = frozenset({"sensor", "status", "files", "or_null"})

FORMS = {
    "ru": {
        "none": "линейная",
        "own-sign": "по знаку собственной проекции",
        "printed": "как в статье",
        "blend": "сглаженная",
        "paper": "форма статьи",
    }
}

#: the parts of a drift quantity ("accelerometer.bias.x", app/registry/drift.py) in words
QUANTITY_WORDS = {
    "accelerometer": {"en": "accelerometers", "ru": "акселерометры"},
    "magnetometer": {"en": "magnetometers", "ru": "магнитометры"},
    "verification": {"en": "largest verification error", "ru": "наибольшая погрешность проверки"},
    "as_found": {"en": "largest verification error as found", "ru": "наибольшая погрешность проверки до калибровки"},
    "bias": {"en": "bias", "ru": "смещение"},
    "scale": {"en": "scale", "ru": "масштаб"},
    "nonorthogonality": {"en": "non-orthogonality", "ru": "неортогональность"},
    "zenith_deg": {"en": "zenith angle, °", "ru": "зенитный угол, °"},
    "azimuth_deg": {"en": "azimuth, °", "ru": "азимут, °"},
    "azimuth_offset_deg": {"en": "azimuth zero offset of the stand Δα, °", "ru": "сдвиг нуля азимута установки Δα, °"},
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


def quantity_name(name: str, lang: str = "en") -> str:
    """A drift quantity in words: `accelerometer.bias.x` → "accelerometers, bias x",
    `verification.zenith_deg` → "largest verification error, zenith angle, °"; the axis or
    coefficient index (x, g0) follows its quantity as it is. A name of a newer program whose
    first part has no words here is shown as it is."""
    parts = name.split(".")
    first = QUANTITY_WORDS.get(parts[0])
    if first is None:
        return name
    rest = [QUANTITY_WORDS.get(p, {}).get(lang_of(lang), p) for p in parts[1:]]
    return first[lang_of(lang)] + (", " + " ".join(rest) if rest else "")


def phrase(what: str, lang: str = "en") -> str:
    """What a value should be ("a list of 3 numbers") in `lang`; an unknown phrase as it is."""
    if lang_of(lang) == "en":
        return what
    if what in PHRASES:
        return PHRASES[what]
    for pattern, ru in PHRASE_PATTERNS:
        m = re.fullmatch(pattern, what)
        if m:
            return ru.format(*m.groups())
    return what


def reason(text: str, lang: str = "en") -> str:
    """What the system said (strerror) or our hint, in `lang` where it is known."""
    return REASONS.get(text, text) if lang_of(lang) == "ru" else text


def location(path: str, lang: str = "en") -> str:
    """A place in a file as SessionError names it: JSON paths as they are, "line 3 column ax" worded."""
    if lang_of(lang) != "ru" or not path:
        return path
    path = re.sub(r"\bline (\d+)", r"строка \1", path)
    return re.sub(r" column (\S+)", r", столбец \1", path)


def _value(key: str, v: Any, lang: str) -> Any:
    if callable(getattr(v, "problem_text", None)):  # an OutputError inside another's message
        return v.problem_text(lang)
    if isinstance(v, (list, tuple)):
        return listing([word(str(x), lang) for x in v], lang)
    if not isinstance(v, str):
        return v
    if key in WORD_PARAMS:
        return word(v, lang)
    if key == "what":
        return phrase(v, lang)
    if key == "reason":
        return reason(v, lang)
    if key == "hint" and v in TEMPLATES:
        return text(v, {}, lang)
    if key == "unit" and lang_of(lang) == "ru":
        return UNITS.get(v, v)
    return v


def text(code: str, params: Mapping[str, Any], lang: str = "en") -> str:
    """The message of `code` in `lang`; an unknown code (a newer file) shows code and params."""
    t = TEMPLATES.get(code, {}).get(lang_of(lang))
    if t is None:
        return f"{code} {dict(params)}"
    values = {k: _value(k, v, lang) for k, v in params.items()}
    why = params.get("why")
    if isinstance(why, str) and why in TEMPLATES and why != code:  # our sentence, worded from its own code
        values["why"] = text(why, {k: v for k, v in params.items() if k != "why"}, lang)
    try:
        return t.format(**values)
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


def os_error(e: OSError, lang: str = "en") -> str:
    """The reason of an OSError in `lang` (the system's own words where none is known)."""
    from .fileio import english_strerror  # fileio words its errors through this table

    return reason(english_strerror(e.errno) if e.errno else str(e.strerror or e), lang)
