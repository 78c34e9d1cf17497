"""Warnings and gate failures as codes with parameters, formatted by each view in its language."""

from __future__ import annotations

import re
import string

import pytest

from app.core import messages
from app.core.calibration import Calibration
from app.core.errors import SolveError
from app.core.plan import STAGE_VERIFY
from app.core.results import GateFailure, Notice
from app.core.simulate import OperatorSlip, simulate_session
from app.core.solver import solve

#: sample parameters of every code; numbers above 1000 and below 0.01 on purpose (the one rule)
PARAMS = {
    "temperature_range": {"range_c": 6.25, "limit_c": 5.0},
    "temperature_range_accelerometer": {"range_c": 6.25, "limit_c": 5.0},
    "temperature_range_magnetometer": {"range_c": 6.25, "limit_c": 5.0},
    "single_sample_noise": {},
    "not_estimable": {"fields": ["noise.accelerometer_counts", "uncertainty.delta_alpha_deg"]},
    "site_dip": {
        "dip": 68.5,
        "diff": 4.25,
        "model_dip": 72.75,
        "model": "WMM",
        "lat": 56.8612,
        "lon": 35.9,
        "date": "2026-12-12",
    },
    "site_field": {
        "total": 52400.4,
        "percent": 7.6,
        "model_total": 48750.6,
        "model": "WMM",
        "lat": 56.86,
        "lon": 35.9,
        "date": "2026-12-12",
    },
    "slip_zenith": {"id": "A0-3", "plane": 0, "out_deg": 24.8, "residual": 0.0123},
    "slip_mark": {"id": "A1-3", "plane": 1, "out_deg": 44.5, "residual": 0.0312},
    "gravity_magnitude": {"id": "A1-2", "off": 0.00123},
    "limb_misfit": {"id": "M1-4", "misfit": 4.98},
    "field_misfit": {"id": "M2-1", "off": 0.0456},
    "too_many_slips": {"ids": ["A0-1", "A0-3", "A1-2"]},
    "too_many_limb": {"ids": [f"M1-{k}" for k in range(10)]},
    "no_span": {},
    "no_start": {},
    "azimuth_coverage": {"n": 5, "lo": 10.0, "hi": 170.0, "need": 8},
    "plane_residual": {"plane": 1, "rms": 6.1e-4, "limit": 5e-4},
    "magnetometer_residual": {"rms_deg": 0.7125},
    "verification_zenith": {
        "id": "V-3",
        "zenith_error": 0.1234,
        "zenith_limit": 0.1,
        "azimuth_error": None,
        "azimuth_limit": 0.5,
        "model": "SIM-33",
        "source": "probe_models/SIM-33.json",
    },
    "verification_azimuth": {
        "id": "V-4",
        "zenith_error": 0.01,
        "zenith_limit": 0.1,
        "azimuth_error": -0.61,
        "azimuth_limit": 0.5,
        "model": "SIM-33",
        "source": "probe_models/SIM-33.json",
    },
    "verification_both": {
        "id": "V-5",
        "zenith_error": -0.2,
        "zenith_limit": 0.1,
        "azimuth_error": 1.5,
        "azimuth_limit": 0.5,
        "model": "SIM-33",
        "source": "probe_models/SIM-33.json",
    },
    "sensor_dead": {
        "sensor": "magnetometer",
        "channel": "my",
        "value": 1203.4,
        "spread": 3.0,
        "widest_channel": "mx",
        "widest": 24000.0,
    },
    "sensor_stuck": {"sensor": "accelerometer", "channel": "ax", "count": 3, "ids": ["A0-1", "A0-2", "A0-3"]},
    "sensor_clipped": {
        "sensor": "accelerometer",
        "channel": "az",
        "extreme": 32767.0,
        "count": 2,
        "ids": ["A1-1", "A1-5"],
    },
    "accel_magnitude": {"percent": 6.5, "limit_percent": 3.0, "count": 5, "ids": ["A0-1", "A0-2"]},
    "mag_magnitude": {"percent": 12.25, "limit_percent": 3.0, "count": 9, "ids": [f"M1-{k}" for k in range(9)]},
    "sensor_swapped": {"sensor": "magnetometer", "channels": ["mx", "my"], "pairs": ["mx → y", "my → x"]},
    "sensor_flipped": {"sensor": "magnetometer", "channels": ["mz"]},
    "no_such_file": {},
    "is_folder": {},
    "empty_file": {},
    "not_utf8": {"byte": 17},
    "too_large": {"size_mb": 80.25, "limit_mb": 64.0},
    "too_large_stream": {"limit_mb": 64.0},
    "too_deep": {"levels": 32},
    "json_constant": {"constant": "NaN"},
    "not_json": {"line": 2, "column": 1, "detail": "Expecting ',' delimiter"},
    "json_truncated": {"line": 2, "column": 1, "detail": "Expecting ',' delimiter"},
    "missing": {},
    "expected_object": {},
    "expected_list": {},
    "expected_number": {"got": "'12.5'"},
    "expected_integer": {"got": "1.5"},
    "expected_string": {"got": "None"},
    "expected_flag": {"got": "'yes'"},
    "expected_strings": {},
    "expected_numbers": {"n": 3},
    "expected_number_list": {},
    "cert_needs": {"problem": "…"},
    "saturated": {"channel": "ay", "id": "A0-4", "value": 32767.0, "limit": 32767},
    "plane_incomplete": {
        "plane": 2,
        "have": 5,
        "missing": ["A2-1", "A2-4", "A2-6"],
        "have_all": 29,
        "total": 48,
        "missing_all": ["A2-1", "A2-4", "A2-6"] + [f"M-{k}" for k in range(8, 24)],
    },
    "stage2_incomplete": {"have": 10, "have_all": 34, "total": 48, "missing_all": [f"M-{k}" for k in range(10, 24)]},
    "site_dip_sign": {"dip": -70.0, "model_dip": 72.3, "model": "WMM", "lat": 56.86, "lon": 35.9, "date": "2026-12-12"},
    "solve_accepted": {"out": "out", "acc": "x", "mag": "y", "dalpha": 1.5},
    "solve_verification": {"ez": 0.01, "ea": 0.02},
    "solve_model": {"form": "own-sign", "degree": 3},
    "solve_not_accepted": {"file": "out/calibration.json"},
    "warning": {"text": "…"},
    "registered": {"folder": "out", "where": "sqlite:///r.sqlite", "sha": "c9cb019d3b13", "extra": ""},
    "already_registered": {"folder": "out", "where": "sqlite:///r.sqlite", "sha": "c9cb019d3b13", "extra": ""},
    "as_found_against": {"earlier": "IC-000001"},
    "drift_flags": {"n": 2},
    "registration_pending": {"folder": "out"},
    "review_unchanged": {"label": "IC-000001", "by": "Petrov", "on": "2026-12-12T09:00:00Z"},
    "review_rerendered": {"label": "IC-000001", "file": "out/certificate.pdf"},
    "review_rejected": {"folder": "out", "sha": "c9cb019d3b13", "by": "Petrov"},
    "review_reissued": {"label": "IC-000002", "old": "IC-000001", "reason": "typo in the serial"},
    "replay_short": {"t": 312.25, "line": 6120, "have": 40, "total": 48, "next": "M-17"},
    "replay_done": {
        "file": "r.rec",
        "n": 60,
        "session": "out/session.json",
        "calibration": "out/calibration.json",
        "verdict": "…",
    },
    "cli_usage_error": {"prog": "inclical solve", "message": "…"},
    "cli_expected_integer": {"what": "…", "got": "'x'"},
    "cli_integer_range": {"what": "…", "lo": 50, "hi": 20000000, "got": 7},
    "cli_expected_number": {"what": "…", "got": "'x'"},
    "cli_number_range": {"what": "…", "lo": 0.0, "hi": 1000.0, "got": "-1"},
    "cli_number_range_closed": {"what": "…", "lo": -90.0, "hi": 90.0, "got": "91"},
    "terminated": {},
    "expected_what": {"what": "a list of positions", "got": "12"},
    "expected_what_items": {"what": "a list of 3 finite numbers", "n": 2},
    "expected_what_max_items": {"what": "a list of frames", "max": 100000, "n": 100001},
    "expected_what_chars": {"what": "the operator's name", "max": 256, "n": 1000000},
    "expected_integer_within": {"lo": 0, "hi": 12, "got": "13"},
    "expected_finite": {"or_null": "", "got": '"abc"'},
    "expected_finite_within": {"lo": 20000.0, "hi": 70000.0, "unit": " nT", "or_null": " or null", "got": "5"},
    "expected_finite_min": {"lo": 0.0, "unit": "°", "or_null": "", "got": "-1"},
    "expected_finite_max": {"hi": 90.0, "unit": "°", "or_null": " or null", "got": "91"},
    "expected_one_of": {"choices": "none, own-sign", "got": '"cubic"'},
    "expected_format": {"format": "inclical-session", "got": "'other'"},
    "expected_square_matrix": {"n": 27},
    "expected_terms": {"terms": "x, x^2, x^3", "layout": "own-sign, degree 3", "got": "['x', 'x^2']"},
    "empty_text": {},
    "expected_utc_time": {"got": "'12.12.2026 08:00'"},
    "empty_by_zenith": {},
    "empty_components": {},
    "expected_positive_integer": {"got": "0"},
    "version_too_new": {"version": 9, "reads": 1},
    "expected_row": {"n": 7, "columns": "ax, ay, az, fx, fy, fz, temp_c"},
    "expected_sample": {"or_null": " or null", "lo": -100.0, "hi": 200.0, "column": "temp_c", "got": "900"},
    "scale_too_small": {"scale": 1e-9, "least": 1e-6},
    "nonlinearity_missing": {},
    "accepted_with_failures": {"n": 2},
    "json_line_too_long": {"n": 70000, "max": 65536},
    "event_not_object": {},
    "missing_columns": {"columns": "fx, fy"},
    "duplicate_columns": {},
    "no_samples": {"id": "A0-1"},
    "duplicate_id": {"id": "'A0-1'", "other": 0},
    "bad_id_for_stage": {"id": "'A9-1'", "stage": "accelerometer"},
    "expected_value_for": {"want": "0", "id": "A0-1", "got": "2"},
    "missing_limb": {},
    "rec_header_object": {},
    "rec_protocol_name": {"got": "5"},
    "rec_unknown_protocol": {"protocol": "'NMEA'", "known": "INC ASCII v1, INC BIN v1"},
    "rec_empty": {},
    "rec_line_shape": {},
    "rec_time_not_number": {"time": "'abc'"},
    "rec_time_negative": {"time": "'-1'"},
    "rec_time_backwards": {"time": "1.5", "last": 2.0},
    "rec_empty_sentence": {},
    "rec_line_too_long": {"max": 65536},
    "rec_unknown_position": {"id": "'Z-9'"},
    "cannot_remove_certificate": {"reason": "permission denied"},
    "not_json_here": {"detail": "Expecting ',' delimiter"},
    "unknown_field": {},
    "unknown_name": {"known": "name, address"},
    "unknown_component": {"known": "limb_reading_deg, quadrant_deg"},
    "missing_names": {"names": "limb, quadrant"},
    "expected_months": {"got": "0"},
    "cannot_read": {"reason": "Permission denied"},
    "not_utf8_text": {},
    "csv_unreadable": {"detail": "line contains NUL"},
    "csv_empty": {"header": "ax,ay,az,fx,fy,fz,temp_c"},
    "csv_header": {"header": "ax,ay,az,fx,fy,fz,temp_c", "got": "a,b"},
    "csv_fields": {"want": 7, "n": 3},
    "csv_raw": {"limit": 2147483648, "got": "'1e99'"},
    "csv_temp": {"got": "'warm'"},
    "csv_temp_range": {"limit": 500.0, "got": "900.0"},
    "apply_no_temperature": {"file": "frames.csv", "n": 3, "total": 12, "ref": 24.8},
    "output_is_folder": {},
    "output_no_folder": {"folder": "/no/such"},
    "cannot_create_folder": {"reason": "Read-only file system"},
    "cannot_write": {"reason": "the disk is full"},
    "cannot_replace": {"reason": "permission denied"},
    "output_kept": {"hint": "hint_replay_new_folder"},
    "hint_replay_new_folder": {},
    "hint_simulate_replace": {},
    "not_a_calibration_folder": {},
    "folders_full": {"serial": "0001", "day": "20261214"},
    "output_not_writable": {},
    "output_cannot_create": {"reason": "No space left on device"},
    "apply_rejected": {"first": "…", "more": ""},
    "apply_rejected_unfitted": {"first": "…", "more": ""},
    "more_reasons": {"n": 2},
    "no_reason": {},
    "apply_no_budget": {},
    "apply_rejected_applied": {"file": "cal.json"},
    "simulate_done": {"file": "s.json", "n": 48, "model": "SIM-33", "serial": "0001", "seed": 1, "family": "standard"},
    "field_bad_date": {"got": "'2026-13-01'"},
    "field_bad_site": {"lat": 91.0, "lon": 0.0},
    "field_no_model": {},
    "record_bad_seconds": {"got": "-1"},
    "record_no_folder": {"folder": "/no/such"},
    "record_exists": {},
    "record_stops": {"problem": "…", "n": 120},
    "record_done": {
        "n": 120,
        "frames": 118,
        "rejected": "checksum 2",
        "lost": 0,
        "disconnects": 0,
        "file": "r.inclrec",
        "seconds": 6.25,
        "extra": "",
    },
    "record_none_rejected": {},
    "record_unrecorded": {"n": 5000, "rejected": 100, "lines": 1000, "behind": 0},
    "record_overflow": {"n": 3},
    "record_interrupted": {},
    "port_cannot_open": {"port": "'/dev/ttyUSB9'", "reason": "No such file or directory"},
    "sim_bad_rate": {"got": "0"},
    "sim_bad_tcp": {"got": 70000},
    "sim_cannot_serve": {"reason": "Permission denied"},
    "sim_serving": {
        "model": "SIM-33",
        "serial": "0001",
        "seed": 1,
        "rate": 20.0,
        "url": "socket://127.0.0.1:7000",
        "where": "",
        "help": "…",
    },
    "sim_help": {"kinds": "bad_checksum, drop"},
    "sim_moving": {"zenith": 90.0, "azimuth": 0.0, "toolface": 45.0, "seconds": 1.5},
    "sim_unknown_fault": {"kind": "'smoke'", "help": "…"},
    "sim_injected": {"kind": "drop"},
    "sim_bad_command": {"line": "'goto x y z'", "reason": "could not convert string to float: 'x'"},
    "replay_headless_only": {},
    "no_display": {"commands": "inclical review, inclical registry"},
    "review_one_action": {},
    "review_needs_comment": {},
    "review_needs_reason": {},
    "option_empty": {"option": "--by"},
    "not_registered": {"file": "out/calibration.json", "where": "sqlite:///r.sqlite", "folder": "out"},
    "no_such_sha": {"where": "sqlite:///r.sqlite", "sha": "c9cb019d3b13"},
    "tampered": {"file": "out/session.json", "now": "c9cb019d3b13", "registered": "0a1b2c3d4e5f"},
    "registry_unavailable": {
        "where": "sqlite:///r.sqlite",
        "why": "registry_folder",
        "folder": "/srv/r",
        "reason": "Permission denied",
    },
    "registry_unavailable_said": {
        "where": "postgresql+psycopg://lab@db:5432/registry",
        "why": "registry_refused",
        "said": 'connection failed: connection to server at "10.0.0.5", port 5432 failed: Connection refused',
    },
    "registry_locked": {"seconds": 15.0},
    "registry_read_only": {},
    "registry_corrupt": {},
    "registry_cannot_open": {},
    "registry_auth": {},
    "registry_no_database": {},
    "registry_refused": {},
    "registry_unknown_host": {},
    "registry_timeout": {"seconds": 5},
    "registry_cannot_connect": {},
    "registry_driver_error": {},
    "registry_folder": {"folder": "/srv/registry", "reason": "Permission denied"},
    "pending_unreadable": {"reason": "Permission denied"},
    "output_other_session": {},
    "record_cannot_write": {"reason": "the disk is full"},
    "not_finite_json": {"where": "accelerometer.bias[1]"},
    "pdf_unreadable": {"reason": "permission denied"},
    "pdf_short": {"size": 1024},
    "pdf_short_full": {"size": 0},
    "pdf_short_maybe_full": {"size": 4096},
    "certificate_cannot_paint": {"file": "out/certificate.pdf"},
    "output_not_ours": {},
    "output_other_calibration": {},
    "output_lone_certificate": {},
    "output_certificate_issued": {"label": "IC-000001", "folder": "out"},
    "csv_blank_row": {},
    "replay_link_lost": {"t": 1.62, "line": 35},
    "json_line_bad": {"column": 9, "detail": "Expecting value"},
    "json_line_truncated": {"column": 40, "detail": "Unterminated string starting at"},
    "positions_missing": {"have": 40, "total": 48, "missing": ["M-5", "M-9", "M-18", "M-19"]},
    "record_link_lost": {"t": 2.13, "detail": "/dev/pts/0: device reports readiness to read but returned no data"},
    "record_link_stalled": {"t": 2.13, "seconds": 1.0},
    "record_link_back": {"t": 3.5},
    "record_link_not_back": {"t": 2.13},
    "profile_positive": {"unit": "degrees", "got": "-0.1"},
    "field_outside_span": {"date": "2040-01-01", "model": "WMM-2025", "lo": 2025.0, "hi": 2030.0},
    "tolerance_unknown": {"known": "outlier_sigma, max_outliers"},
    "tolerance_negative": {"got": "'10'"},
    "tolerance_whole": {"got": "2.5"},
    "profile_triads_object": {"triads": "accelerometer, magnetometer"},
    "profile_not_a_triad": {"triads": "accelerometer, magnetometer"},
    "profile_unknown_figure": {"figures": "bias_ppm_per_c, scale_ppm_per_c"},
    "profile_model_name": {"got": "''"},
    "profile_other_model": {"named": "'BI-33'", "model": "'SIM-33'"},
    "replay_capture_refused": {"id": "V-3", "refusal": "The quadrant zenith must be between 0° and 180°."},
    "registry_no_revision": {"where": "sqlite:///r.sqlite"},
    "registry_integrity": {
        "where": "sqlite:///r.sqlite",
        "said": "UNIQUE constraint failed: certificates.label",
    },
    "settings_unreadable": {"file": "/home/lab/.config/inclical/settings.json", "reason": "Permission denied"},
    "settings_not_object": {"file": "/home/lab/.config/inclical/settings.json", "where": "$"},
    "settings_registry_url": {"file": "/home/lab/.config/inclical/settings.json", "where": "registry_url", "got": "42"},
    "drift_limits_unreadable": {"file": "resources/drift_limits.json", "reason": "No such file or directory"},
    "drift_limits_table": {"file": "resources/drift_limits.json", "where": "models.BI-33"},
    "drift_limits_models": {"file": "resources/drift_limits.json", "where": "models"},
    "drift_limit_unknown": {
        "file": "resources/drift_limits.json",
        "where": "default.acelerometer.bias",
        "known": "accelerometer.bias, accelerometer.scale",
    },
    "drift_limit_value": {"file": "resources/drift_limits.json", "where": "default.magnetometer.bias", "got": "-0.004"},
    "file_not_json": {"file": "resources/drift_limits.json", "line": 12, "detail": "Expecting ',' delimiter"},
    "registry_too_new": {"where": "sqlite:///r.sqlite", "revision": "'0099'"},
    "cannot_approve_rejected": {"sha": "c9cb019d3b13", "serial": "0001"},
    "cannot_reject": {"sha": "c9cb019d3b13", "serial": "0001", "status": "approved"},
    "cannot_reissue": {"sha": "c9cb019d3b13", "serial": "0001", "status": "pending"},
    "registry_bad_url": {"url": "'ftp://x'"},
    "registry_bad_backend": {"url": "mysql://h/db", "backend": "'mysql'"},
    "no_probe": {"where": "sqlite:///r.sqlite", "serial": "'9999'"},
    "synced": {"folder": "out", "what": "…", "where": "sqlite:///r.sqlite", "sha": "c9cb019d3b13", "status": "pending"},
    "registered_pending": {},
    "registered_already": {},
    "show_probe": {"serial": "0001", "models": "SIM-33", "n": 2},
    "show_row": {"zenith": "0.012°", "azimuth": "0.200°", "flags": "…", "files": "ok"},
    "none": {},
    "list_columns": {},
    "accepted": {},
    "gates_failed": {},
    "text": {"text": "an old file's warning"},
}
#: Latin text a Russian message may hold besides its parameters: units, symbols, names
LATIN_OK = {
    "g",
    "Ctrl",  # the key (Ctrl-C) is labelled so on Russian keyboards too
    "UTF",
    "JSON",
    "NaN",
    "true",
    "false",
    "calibration",
    "json",
    "null",
    "inclical",
    "registry",
    "sync",
    "registration",
    "pending",
    "WMM",
    # the command line: typed command words, environment variables, tools and formats by their names
    "gui",
    "solve",
    "replay",
    "review",
    "goto",
    "fault",
    "quit",
    "DISPLAY",
    "WAYLAND",
    "Xvfb",
    "pygeomag",
    "CSV",
    "UTC",
    "SHA",
    "ISO",
    "IEC",
    "sqlite",
    "SQLite",
    "PDF",
    "postgresql",
    "PATH",
    "USER",
    "HOST",
    "PORT",
    "DB",
    "model",
    "serial",
    "zenith",
    "azimuth",
    "toolface",
    "gate",
    "message",
    "positions",
    "form",
    "degree",
    "coefficients",
    "code",
    "params",
    "TAB",
    "value",
    "distribution",
    "none",
    "event",
}


def _latin_words(text: str, given: str) -> set[str]:
    text = re.sub(r"(?<![\w-])--?[A-Za-z][\w-]*", " ", text)  # option names (--help, -o) are typed as they are
    text = re.sub(r"\b[A-Za-z]+(?:_[A-Za-z0-9]+)+\b", " ", text)  # JSON keys and columns (gate_failures, temp_c)
    return {w for w in re.findall(r"[A-Za-z]{2,}", text) if w not in given and w not in LATIN_OK}


#: codes whose Russian text leaves out a parameter that is English itself (json's own reason)
ENGLISH_PARAMS = {
    "not_json": {"detail"},
    "json_truncated": {"detail"},
    "csv_unreadable": {"detail"},
    "not_json_here": {"detail"},
    "json_line_bad": {"detail"},
    "json_line_truncated": {"detail"},
    "file_not_json": {"detail"},
    "expected_terms": {"layout"},  # the layout's own description (names of forms), English
    "sim_bad_command": {"reason"},  # Python's own words on a number that is not one
}


def test_every_code_has_both_languages_with_the_same_parameters():
    assert set(PARAMS) == set(messages.TEMPLATES), "each code needs a sample here"
    for code, templates in messages.TEMPLATES.items():
        assert set(templates) == set(messages.LANGS), code
        en, ru = ({f for _, f, _, _ in string.Formatter().parse(templates[lang]) if f} for lang in ("en", "ru"))
        assert en - ENGLISH_PARAMS.get(code, set()) == ru, code
        assert en <= set(PARAMS[code]), (code, en - set(PARAMS[code]))


def test_every_code_formats_in_russian_without_english_words():
    for code, params in PARAMS.items():
        en, ru = messages.text(code, params, "en"), messages.text(code, params, "ru")
        assert not en.startswith(code + " {") and not ru.startswith(code + " {"), (code, en, ru)  # formatted
        if code not in ("text", "single_sample_noise_old"):
            assert en != ru or not re.search("[A-Za-z]{3}", en), code
        given = " ".join(str(v) for v in params.values())
        assert not _latin_words(ru, given), (code, ru)
        assert not re.search("[а-яА-Я]", en), (code, en)


def test_numbers_follow_the_one_rule_in_both_languages():
    """A decimal point and no digit grouping, in Russian too (README, "Numbers")."""
    for code, templates in messages.TEMPLATES.items():
        for t in templates.values():
            for _, _field, spec, _ in string.Formatter().parse(t):
                assert not (spec and re.search(r"[,_n]", spec)), (code, spec)  # no grouping, no locale
    for lang in messages.LANGS:
        field = messages.text("site_field", PARAMS["site_field"], lang)
        assert "52400" in field and "48751" in field and "52 400" not in field, field
        dip = messages.text("site_dip", PARAMS["site_dip"], lang)
        assert "68.5°" in dip and "56.86°" in dip and "68,5" not in dip, dip
        assert "6.2 °C" in messages.text("temperature_range", PARAMS["temperature_range"], lang)
        assert "1.23e-03 g" in messages.text("gravity_magnitude", PARAMS["gravity_magnitude"], lang)
    assert "нТл" in messages.text("site_field", PARAMS["site_field"], "ru")
    assert " nT" in messages.text("site_field", PARAMS["site_field"], "en")


def test_lists_are_cut_short_in_each_language():
    ids = PARAMS["too_many_limb"]["ids"]
    assert messages.text("too_many_limb", {"ids": ids}, "en").endswith("M1-7 and 2 more")
    assert messages.text("too_many_limb", {"ids": ids}, "ru").endswith("M1-7 и ещё 2")
    assert "mx и my" in messages.text("sensor_swapped", PARAMS["sensor_swapped"], "ru")


def test_an_unknown_code_shows_itself_rather_than_failing():
    assert messages.text("from_a_newer_version", {"x": 1}, "ru").startswith("from_a_newer_version")
    assert messages.gate_name("a newer gate", "ru") == "a newer gate"


def test_every_gate_the_solver_names_has_a_russian_name():
    for gate, names in messages.GATES.items():
        assert names["ru"] != gate and not re.search("[A-Za-z]", names["ru"]), gate


def test_a_coded_failure_and_error_word_themselves_from_their_code():
    f = GateFailure.coded("misplaced position", "limb_misfit", ("M1-4",), id="M1-4", misfit=4.98)
    assert f.message == (
        "M1-4: azimuth misfit 4.98° against the limb — probably the azimuth limb was not at the asked setting; redo it"
    )
    assert f.line("ru").startswith("неверно установленное положение: M1-4: расхождение с лимбом по азимуту 4.98°")
    assert f.line("ru").endswith("[M1-4]")
    e = SolveError.coded("azimuth coverage", "azimuth_coverage", n=5, lo=10.0, hi=170.0, need=8)
    assert str(e) == "azimuth coverage: only 5 positions lie in the azimuth band 10°–170°; at least 8 are needed"
    assert e.text("ru") == "охват по азимуту: в азимутальной зоне 10°–170° только 5 положений; нужно не меньше 8"


@pytest.fixture(scope="module")
def warm():
    """A session whose board warmed by 8 °C: the temperature warning fires."""
    session, _ = simulate_session(12, verification=True)
    for k, p in enumerate(session.positions):
        p.samples[:, 6] += 8.0 * k / len(session.positions)
    return solve(session)


def test_the_solver_records_its_warnings_as_codes_and_they_survive_the_file(warm):
    codes = [n.code for n in warm.notices]
    assert "temperature_range" in codes
    doc = warm.to_json()
    assert doc["warnings"] == list(warm.warning_texts("en"))  # the English text for readers of the file
    assert [n["code"] for n in doc["warning_codes"]] == codes
    back = Calibration.from_json(doc)
    assert back.notices == warm.notices
    n = next(n for n in warm.notices if n.code == "temperature_range")
    assert dict(n.params)["range_c"] == pytest.approx(warm.temperature.range_c)
    ru = back.warning_texts("ru")[codes.index("temperature_range")]
    assert ru.startswith("температура платы за сеанс изменилась на ")


def test_an_old_file_without_codes_keeps_its_warnings_as_written(warm):
    doc = warm.to_json()
    del doc["warning_codes"]
    back = Calibration.from_json(doc)
    assert back.notices == tuple(Notice.legacy(w) for w in doc["warnings"])
    assert back.warning_texts("ru") == tuple(doc["warnings"])


def test_a_misplaced_position_is_reported_as_a_code_worded_in_russian():
    session, _ = simulate_session(402, slips={"A0-3": OperatorSlip("zenith", 25.0)})
    cal = solve(session)
    slips = [f for f in cal.gate_failures if f.gate == "misplaced position"]
    assert slips and slips[0].code == "slip_zenith" and slips[0].positions == ("A0-3",)
    assert slips[0].message == messages.text("slip_zenith", dict(slips[0].params), "en")
    ru = slips[0].line("ru")
    assert ru.startswith("неверно установленное положение: A0-3 не ложится в плоскость 0") and ru.endswith("[A0-3]")
    back = Calibration.from_json(cal.to_json())
    assert back.gate_failures == cal.gate_failures
    for f in back.gate_failures:  # every gate failure of the solve has a code
        assert f.code, f
        assert not _latin_words(f.line("ru"), " ".join(f.positions)), f.line("ru")


def test_verification_beyond_tolerance_is_a_code_with_its_numbers():
    session, _ = simulate_session(12, verification=True)
    for p in session.positions:
        if p.stage == STAGE_VERIFY and p.reference.get("zenith_deg") is not None:
            p.reference["zenith_deg"] += 1.0  # the quadrant read 1° off
            break
    cal = solve(session)
    ver = [f for f in cal.gate_failures if f.gate == "verification"]
    assert ver and ver[0].code in ("verification_zenith", "verification_both")
    p = dict(ver[0].params)
    assert abs(p["zenith_error"]) > p["zenith_limit"] and p["model"] == cal.method.probe_model.model
    assert "погрешность зенитного угла" in ver[0].text("ru") and "zenith error" in ver[0].message


def test_every_phrase_a_schema_check_names_has_russian():
    """What a value should be ("expected {what}, got …") reads in Russian for every check in app/."""
    import ast
    from pathlib import Path

    phrases = set()
    for path in (Path(__file__).resolve().parents[2] / "app").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Call):
                continue
            name = getattr(node.func, "attr", None) or getattr(node.func, "id", None)
            what = [k.value for k in node.keywords if k.arg == "what"]
            if name in ("obj", "array") and len(node.args) >= 4:
                what.append(node.args[3])
            if name == "string" and len(node.args) >= 5:
                what.append(node.args[4])
            phrases |= {w.value for w in what if isinstance(w, ast.Constant) and isinstance(w.value, str)}
    assert len(phrases) > 20, phrases
    missing = sorted(p for p in phrases if messages.phrase(p, "ru") == p)
    assert not missing, missing
    assert messages.phrase("a list of 3 finite numbers", "ru") == "список из 3 конечных чисел"
    for p in phrases:
        assert not _latin_words(messages.phrase(p, "ru"), ""), p
