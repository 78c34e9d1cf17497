"""The headless commands `simulate`, `solve` and `apply`: a few calls into the core each.

`solve` goes through app.export, as the workstation and the headless replay do, so all
three write the same calibration.json and certificate for the same session.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
import os
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .core import messages
from .core.calibration import Calibration
from .core.calibration_schema import validate_calibration
from .core.errors import CalibrationRejected, InclicalError, SessionError
from .core.fileio import refuse_existing
from .core.session import RAW_LIMIT, load_json, write_session
from .core.simulate import simulate_session
from .core.validate import MAX_CALIBRATION_BYTES, read_bounded
from .export import core_solve, export, solve_file

log = logging.getLogger(__name__)
#: a board temperature `apply` accepts in temp_c (°C); beyond it the column is not temperatures
TEMP_LIMIT_C = 500.0

#: frames given to `apply` (a few million rows)
MAX_FRAMES_BYTES = 256 * 1024 * 1024
APPLY_COLUMNS = ["ax", "ay", "az", "fx", "fy", "fz", "temp_c"]


def cmd_simulate(args) -> int:
    family = getattr(args, "family", "standard")
    if not getattr(args, "replace", False) and not os.path.isdir(args.output):  # a folder: the writer says so
        refuse_existing([Path(args.output)], "hint_simulate_replace")  # nothing is replaced unasked
    session, _ = simulate_session(args.seed, verification=args.verification, family=family)
    write_session(session, args.output)
    print(
        messages.text(
            "simulate_done",
            {
                "file": args.output,
                "n": len(session.positions),
                "model": session.probe["model"],
                "serial": session.probe["serial"],
                "seed": args.seed,
                "family": family,
            },
            getattr(args, "lang", "en"),
        )
    )
    return 0


def solve_to_dir(
    session_path: str | os.PathLike,
    outdir: str | os.PathLike,
    lang: str = "en",
    progress: Callable[[float, str], None] | None = None,
    cancel: Callable[[], bool] | None = None,
    solver: str = "hybrid",
    replace: bool = False,
) -> tuple[dict, int]:
    """Solve a session file into OUT/calibration.json (+ certificate.pdf when accepted).

    Returns (calibration document, exit code 0 or 3). Unreadable input raises SessionError
    before anything is written; so does an OUT holding what this session's solve may not
    replace (see `check_replaceable`).
    """
    solved = solve_file(session_path, core_solve(solver, os.fspath(session_path)), progress, cancel)
    code = export(solved, outdir, lang, replace=replace)
    return solved.document(), code


def progress_line(fraction: float, stage: str) -> str:
    """One line of INCLICAL_PROGRESS: for automation, so fixed and English in every language
    (README, "One language"): `progress fraction=0.450 stage="magnetometer model selection"`,
    the stage quoted as a JSON string (the solver's own words, as in its log)."""
    return f"progress fraction={max(0.0, min(1.0, fraction)):.3f} stage={json.dumps(stage, ensure_ascii=False)}"


def cmd_solve(args) -> int:
    def progress(f: float, msg: str) -> None:
        if os.environ.get("INCLICAL_PROGRESS"):
            print(progress_line(f, msg), file=sys.stderr)

    from .desk import keep_issued_certificate

    keep_issued_certificate(args.output, getattr(args, "registry", None))
    doc, code = solve_to_dir(
        args.session,
        args.output,
        args.lang,
        progress,
        solver=getattr(args, "solver", "hybrid"),
        replace=bool(getattr(args, "replace", False)),
    )
    if code:
        for f in doc.get("gate_failures", []):
            print(f"inclical solve: {args.session}: {messages.failure_dict_line(f, args.lang)}", file=sys.stderr)
        print(
            "inclical solve: "
            + messages.text("solve_not_accepted", {"file": Path(args.output) / "calibration.json"}, args.lang),
            file=sys.stderr,
        )
        return code
    print(summary_line(doc, str(args.output), args.lang))
    for w in warning_texts(doc, args.lang):
        print(messages.text("warning", {"text": w}, args.lang), file=sys.stderr)
    from .desk import register_after_solve

    done = register_after_solve(args.output, args.session, getattr(args, "registry", None), args.lang)
    print(done.text(args.lang), file=sys.stderr if done.pending else sys.stdout)
    return 0


def warning_texts(doc: dict, lang: str) -> list[str]:
    """The warnings of a calibration document in `lang` (an old file's: as it wrote them)."""
    if "warning_codes" in doc:
        return [messages.text(n["code"], n.get("params") or {}, lang) for n in doc["warning_codes"]]
    return [str(w) for w in doc.get("warnings", [])]


def summary_line(doc: dict, out: str, lang: str = "en") -> str:
    """The one line `solve` prints for an accepted calibration, in `lang`."""
    ver = doc.get("verification", [])
    ez = [abs(v["error"]["zenith_deg"]) for v in ver if v["error"]["zenith_deg"] is not None]
    ea = [abs(v["error"]["azimuth_deg"]) for v in ver if v["error"]["azimuth_deg"] is not None]
    m = doc["method"]

    def model(t: dict) -> str:
        return messages.text("solve_model", {"form": messages.form_name(t["form"], lang), "degree": t["degree"]}, lang)

    line = messages.text(
        "solve_accepted",
        {
            "out": out,
            "acc": model(m["accelerometer"]),
            "mag": model(m["magnetometer"]),
            "dalpha": doc["azimuth_offset_deg"],
        },
        lang,
    )
    if ez and ea:
        line += messages.text("solve_verification", {"ez": max(ez), "ea": max(ea)}, lang)
    return line


def read_calibration(path: str | os.PathLike, allow_rejected: bool = True) -> Calibration:
    """A validated calibration file (SessionError, exit 2, naming the field otherwise).

    With allow_rejected False a calibration that failed its quality gates raises
    CalibrationRejected (exit 3) saying why.
    """
    doc = load_json(path, MAX_CALIBRATION_BYTES)
    validate_calibration(doc, str(path), require_coefficients=False)
    fitted = all(doc.get(k) is not None for k in ("accelerometer", "magnetometer"))
    if not doc["accepted"] and (not allow_rejected or not fitted):
        raise CalibrationRejected(str(path), list(doc.get("gate_failures") or []), fitted)
    return Calibration.from_json(doc, str(path))


def read_frames_csv(path: str | os.PathLike) -> np.ndarray:
    """Raw frames (N, 6) from an `apply` CSV; SessionError names the line and column."""
    return read_frames_and_temperatures(path)[0]


def read_frames_and_temperatures(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """(raw frames (N, 6), board temperature °C (N,), NaN where temp_c is empty or absent)."""
    p = str(path)
    try:
        text = read_bounded(path, MAX_FRAMES_BYTES).decode("utf-8-sig")
    except UnicodeDecodeError:
        raise SessionError.coded(p, "", "not_utf8_text") from None
    try:
        rows = list(csv.reader(io.StringIO(text)))
    except csv.Error as e:  # a field beyond the csv module's limit, a NUL byte
        raise SessionError.coded(p, "", "csv_unreadable", detail=str(e)) from None
    if not rows:
        raise SessionError.coded(p, "line 1", "csv_empty", header=",".join(APPLY_COLUMNS))
    header = [h.strip() for h in rows[0]]
    if header[:6] != APPLY_COLUMNS[:6] or header[6:] not in ([], ["temp_c"]):
        raise SessionError.coded(p, "line 1", "csv_header", header=",".join(APPLY_COLUMNS), got=",".join(header))
    out = []
    temps: list[float] = []
    blank = [not row or all(not c.strip() for c in row) for row in rows]
    last = max((n for n, b in enumerate(blank) if not b), default=0)  # blank lines after it end the file
    for n, row in enumerate(rows[1 : last + 1], start=2):
        if blank[n - 1]:  # skipped, every later output row would stand beside the wrong frame
            raise SessionError.coded(p, f"line {n}", "csv_blank_row")
        if len(row) != len(header):
            raise SessionError.coded(p, f"line {n}", "csv_fields", want=len(header), n=len(row))
        vals = []
        for col, cell in zip(header[:6], row[:6], strict=True):
            try:
                v = float(cell)
            except ValueError:
                raise SessionError.coded(
                    p, f"line {n} column {col}", "expected_number", got=repr(cell.strip())
                ) from None
            if not (math.isfinite(v) and abs(v) <= RAW_LIMIT):
                raise SessionError.coded(
                    p, f"line {n} column {col}", "csv_raw", limit=RAW_LIMIT, got=repr(cell.strip()[:40])
                )
            vals.append(v)
        temp = math.nan
        if len(row) > 6 and row[6].strip():
            try:
                temp = float(row[6])
            except ValueError:
                raise SessionError.coded(p, f"line {n} column temp_c", "csv_temp", got=repr(row[6])) from None
            if not (math.isfinite(temp) and abs(temp) <= TEMP_LIMIT_C):
                raise SessionError.coded(
                    p, f"line {n} column temp_c", "csv_temp_range", limit=TEMP_LIMIT_C, got=repr(temp)
                )
        out.append(vals)
        temps.append(temp)
    return np.array(out, float).reshape(-1, 6), np.array(temps, float)


def _fmt(x: float) -> str:
    return "" if not np.isfinite(x) else f"{x:.4f}"


def cmd_apply(args) -> int:
    cal = read_calibration(args.calibration, allow_rejected=getattr(args, "allow_rejected", False))
    with_u = bool(getattr(args, "uncertainty", False))
    if with_u and cal.uncertainty is None:
        raise SessionError.coded(str(args.calibration), "uncertainty", "apply_no_budget")
    raw, temp = read_frames_and_temperatures(args.frames)
    missing = int(np.sum(~np.isfinite(temp)))
    if cal.temperature_terms and missing:
        # said once: those frames are taken at the calibration's reference temperature
        params = {"file": args.frames, "n": missing, "total": len(temp), "ref": cal.reference_temperature_c}
        log.info(messages.text("apply_no_temperature", params, "en"))
        print(messages.text("apply_no_temperature", params, getattr(args, "lang", "en")), file=sys.stderr)
    out = sys.stdout
    out.write(
        "zenith_deg,azimuth_deg,toolface_deg" + (",u_zenith_deg,u_azimuth_deg,u_toolface_deg" if with_u else "") + "\n"
    )
    if len(raw):
        inc, az, tf = cal.angles(raw, temp)
        u = cal.angle_uncertainty(raw, temp) if with_u else None
        for k, (i, a, t) in enumerate(zip(inc, az, tf, strict=True)):
            cells = [i, a, t] + (
                []
                if u is None
                else [
                    u[k, 0] if np.isfinite(i) else np.nan,
                    u[k, 1] if np.isfinite(a) else np.nan,
                    u[k, 2] if np.isfinite(t) else np.nan,
                ]
            )
            out.write(",".join(_fmt(c) for c in cells) + "\n")
    if not cal.accepted:
        lang = getattr(args, "lang", "en")
        said = messages.text("apply_rejected_applied", {"file": args.calibration}, lang)
        print(messages.text("warning", {"text": said}, lang), file=sys.stderr)
    return 0


__all__ = [
    "cmd_simulate",
    "cmd_solve",
    "cmd_apply",
    "solve_to_dir",
    "read_calibration",
    "read_frames_csv",
    "InclicalError",
]


def cmd_field(args) -> int:
    """The geomagnetic model's total field, dip and declination for a site and date."""
    import datetime as _dt

    from .workflow.geomag import site_field

    try:
        day = _dt.date.fromisoformat(args.date) if args.date else _dt.date.today()
    except ValueError:
        raise SessionError.coded("--date", "", "field_bad_date", got=repr(args.date)) from None
    if not (-90.0 <= args.lat <= 90.0 and -180.0 <= args.lon <= 360.0):
        raise SessionError.coded("--lat/--lon", "", "field_bad_site", lat=args.lat, lon=args.lon)
    f = site_field(args.lat, args.lon, day, altitude_km=args.altitude_km)
    if f is None:
        raise SessionError.coded("field", "", "field_no_model")
    if not f.covers(day) and f.span is not None:  # extrapolated: said, the values still printed
        said = {"date": day.isoformat(), "model": f.release, "lo": f.span[0], "hi": f.span[1]}
        log.warning(messages.text("field_outside_span", said, "en"))
        lang = getattr(args, "lang", "en")
        print(
            messages.text("warning", {"text": messages.text("field_outside_span", said, lang)}, lang), file=sys.stderr
        )
    print(
        f"total_field_nt={f.total_field_nt:.1f}\ndip_deg={f.dip_deg:.3f}\ndeclination_deg={f.declination_deg:.3f}\n"
        f"model={f.model}\ndate={day.isoformat()}"
    )
    return 0
