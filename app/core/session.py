"""Session files (formats.md): read with validation, write incrementally and atomically.

Every rejection is a SessionError naming the file, the JSON path and what was expected.
A write replaces the file through app.core.fileio (a temporary sibling, fsync, rename), so
a process killed at any moment leaves either the previous or the new complete file.
"""

from __future__ import annotations

import copy
import json
import logging
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .errors import SessionError, check_format
from .fileio import atomic_write_text, dumps_strict
from .filelock import SessionLock
from .plan import STAGE_ACCEL, STAGE_MAG, STAGE_VERIFY

log = logging.getLogger(__name__)

FORMAT = "inclical.session"
VERSION = 1
COLUMNS = ["ax", "ay", "az", "fx", "fy", "fz", "temp_c", "t_s"]
SENSOR_COLUMNS = COLUMNS[:6]
#: 16-bit ADC: a channel at or beyond this magnitude is saturated.
ADC_LIMIT = 32767

_ID_PATTERNS = {
    STAGE_ACCEL: re.compile(r"^A([0-2])-([0-7])$"),
    STAGE_MAG: re.compile(r"^M-([0-9]|1[0-9]|2[0-3])$"),
    STAGE_VERIFY: re.compile(r"^V-([0-9]+)$"),
}


@dataclass
class Position:
    """One captured position: what was asked, what the stand read, every raw frame."""

    id: str
    stage: str
    nominal: dict
    reference: dict
    samples: np.ndarray  # (n, len(columns))
    plane: int | None = None
    step: int | None = None
    extra: dict = field(default_factory=dict)  # fields we do not interpret, kept on rewrite

    def mean(self, columns: list[str]) -> np.ndarray:
        """Mean raw frame over the window, sensor channels only (6,)."""
        idx = [columns.index(c) for c in SENSOR_COLUMNS]
        return self.samples[:, idx].mean(axis=0)

    def to_json(self, columns: list[str] | None = None) -> dict:
        """The position as formats.md has it; a missing temperature (NaN in `samples`) is null."""
        d: dict[str, Any] = {"id": self.id, "stage": self.stage}
        if self.plane is not None:
            d["plane"] = self.plane
        if self.step is not None:
            d["step"] = self.step
        d["nominal"] = dict(self.nominal)
        d["reference"] = dict(self.reference)
        d.update(self.extra)
        rows = self.samples.tolist()
        ti = columns.index("temp_c") if columns and "temp_c" in columns else -1
        if ti >= 0:
            d["samples"] = [[None if k == ti and not math.isfinite(v) else _num(v) for k, v in enumerate(row)]
                            for row in rows]
        else:
            d["samples"] = [[_num(v) for v in row] for row in rows]
        return d


def _num(v: float) -> float | int:
    return int(v) if float(v).is_integer() and abs(v) < 2**53 else round(float(v), 6)


@dataclass
class Session:
    """Everything captured for one calibration."""

    probe: dict
    operator: str = ""
    site: dict = field(default_factory=dict)
    started_utc: str = ""
    columns: list[str] = field(default_factory=lambda: list(COLUMNS))
    positions: list[Position] = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    def position(self, pid: str) -> Position | None:
        for p in self.positions:
            if p.id == pid:
                return p
        return None

    def by_stage(self, stage: str) -> list[Position]:
        return [p for p in self.positions if p.stage == stage]

    def put(self, pos: Position) -> None:
        """Add a position, or replace the one with the same id (a redo)."""
        for i, p in enumerate(self.positions):
            if p.id == pos.id:
                self.positions[i] = pos
                return
        self.positions.append(pos)

    def remove(self, pid: str) -> None:
        self.positions = [p for p in self.positions if p.id != pid]

    def means(self, positions: list[Position] | None = None) -> np.ndarray:
        """(n, 6) mean raw frames of the given (default all) positions."""
        ps = self.positions if positions is None else positions
        return np.array([p.mean(self.columns) for p in ps]).reshape(-1, 6)

    def to_json(self) -> dict:
        d: dict[str, Any] = {"format": FORMAT, "version": VERSION, "probe": self.probe,
                             "operator": self.operator, "site": self.site,
                             "started_utc": self.started_utc, "columns": self.columns}
        d.update(self.extra)
        d["positions"] = [p.to_json(self.columns) for p in self.positions]
        return d

    def dumps(self, file: str = "<session>") -> str:
        """Strict JSON text of the session (OutputError naming `file` at a NaN/Infinity)."""
        return dumps_strict(self.to_json(), file, separators=(",", ":"))


def data_time(session: Session) -> str:
    """The UTC time of the session's newest capture (its start when no capture says).

    What a calibration is dated by: the data it is made of, not the clock of the solve, so
    that solving the same session again gives the same calibration.json.
    """
    times = [str(p.extra["captured_utc"]) for p in session.positions if p.extra.get("captured_utc")]
    return max(times) if times else session.started_utc


def write_session(session: Session, path: str | os.PathLike) -> None:
    """Write the whole session file atomically (OutputError naming the file on failure)."""
    atomic_write_text(path, session.dumps(str(path)))


class SessionWriter:
    """Keeps a session file current: every put/remove rewrites it atomically.

    A change is made in memory only once it is on disk: when the write fails (disk full,
    permission, …) the session is left as it was and the OutputError goes to the caller,
    so what the operator sees as captured is always what the file holds.
    With `lock=True` the file is locked (SessionLock) for as long as this writer is open,
    so a second workstation cannot open it and overwrite our captures.
    """

    def __init__(self, session: Session, path: str | os.PathLike, *, lock: bool = False) -> None:
        self.session = session
        self.path = Path(path)
        self.lock: SessionLock | None = SessionLock(self.path) if lock else None
        try:
            write_session(session, self.path)
        except BaseException:
            self.close()
            raise

    def _change(self, fn: Callable[[], None]) -> None:
        positions, extra = list(self.session.positions), copy.deepcopy(self.session.extra)
        fn()
        try:
            write_session(self.session, self.path)
        except BaseException:
            self.session.positions, self.session.extra = positions, extra
            raise

    def put(self, pos: Position, superseded: dict | None = None) -> None:
        """Add or replace a position; `superseded` (the replaced capture) is kept in `superseded`."""
        def change() -> None:
            if superseded is not None:
                self.session.extra.setdefault("superseded", []).append(superseded)
            self.session.put(pos)
        self._change(change)

    def remove(self, pid: str) -> None:
        self._change(lambda: self.session.remove(pid))

    def save(self) -> None:
        write_session(self.session, self.path)

    def close(self) -> None:
        """Release the lock (the file stays as last written)."""
        if self.lock is not None:
            self.lock.release()
            self.lock = None


# ---------------------------------------------------------------- reading / validation

def _expect(cond: bool, file: str, path: str, problem: str) -> None:
    if not cond:
        raise SessionError(file, path, problem)


def _finite_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _opt_number(d: dict, key: str, file: str, path: str) -> None:
    if key in d and d[key] is not None:
        _expect(_finite_number(d[key]), file, f"{path}.{key}", f"expected a finite number or null, got {d[key]!r}")


def load_json(path: str | os.PathLike) -> Any:
    """Parse a JSON file; any failure is a SessionError naming the file."""
    return parse_json_bytes(read_bytes(path), str(path))


def read_bytes(path: str | os.PathLike) -> bytes:
    """A file's bytes; any failure is a SessionError naming the file."""
    p = str(path)
    try:
        return Path(path).read_bytes()
    except FileNotFoundError:
        raise SessionError(p, "", "no such file") from None
    except OSError as e:
        raise SessionError(p, "", f"cannot read: {e.strerror}") from None


def parse_json_bytes(raw: bytes, file: str) -> Any:
    """Decode a JSON document read from `file`; any failure is a SessionError naming it."""
    p = file
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SessionError(p, "", f"not UTF-8 text (byte {e.start})") from None
    if not text.strip():
        raise SessionError(p, "", "the file is empty")
    try:
        return json.loads(text, parse_constant=lambda c: _reject_constant(p, c))
    except json.JSONDecodeError as e:
        raise SessionError(p, "", f"not valid JSON at line {e.lineno} column {e.colno}: {e.msg}"
                           + (" (truncated file?)" if e.pos >= len(text.rstrip()) - 1 else "")) from None


def _reject_constant(file: str, c: str) -> None:
    raise SessionError(file, "", f"{c} is not allowed in JSON (expected a finite number)")


def parse_session(data: Any, file: str = "<session>") -> Session:
    """Validate a decoded session document and build a Session."""
    _expect(isinstance(data, dict), file, "$", "expected a JSON object")
    check_format(data, FORMAT, VERSION, file)
    probe = data.get("probe")
    _expect(isinstance(probe, dict), file, "probe", "expected an object with model and serial")
    site = data.get("site", {}) or {}
    _expect(isinstance(site, dict), file, "site", "expected an object")
    for key in ("latitude_deg", "longitude_deg", "total_field_nt", "dip_deg"):
        _opt_number(site, key, file, "site")
    columns = data.get("columns", COLUMNS)
    _expect(isinstance(columns, list) and all(isinstance(c, str) for c in columns), file, "columns",
            "expected a list of column names")
    missing = [c for c in SENSOR_COLUMNS if c not in columns]
    _expect(not missing, file, "columns", f"missing sensor column(s) {', '.join(missing)}")
    _expect(len(set(columns)) == len(columns), file, "columns", "duplicate column names")
    positions = data.get("positions")
    _expect(isinstance(positions, list), file, "positions", "expected a list of positions")
    seen: dict[str, int] = {}
    out: list[Position] = []
    for i, pd in enumerate(positions):
        out.append(_parse_position(pd, i, columns, file, seen))
    known = {"format", "version", "probe", "operator", "site", "started_utc", "columns", "positions"}
    extra = {k: v for k, v in data.items() if k not in known}
    operator = data.get("operator", "")
    _expect(isinstance(operator, str), file, "operator", "expected a string")
    started = data.get("started_utc", "")
    _expect(isinstance(started, str), file, "started_utc", "expected an ISO 8601 UTC time string")
    return Session(probe=probe, operator=operator, site=site, started_utc=started,
                   columns=list(columns), positions=out, extra=extra)


def _parse_position(pd: Any, i: int, columns: list[str], file: str, seen: dict[str, int]) -> Position:
    base = f"positions[{i}]"
    _expect(isinstance(pd, dict), file, base, "expected an object")
    pid = pd.get("id")
    _expect(isinstance(pid, str), file, f"{base}.id", f"expected a position id string, got {pid!r}")
    _expect(pid not in seen, file, f"{base}.id", f"duplicate position id {pid!r} (also positions[{seen.get(pid)}])")
    seen[pid] = i
    stage = pd.get("stage")
    _expect(stage in _ID_PATTERNS, file, f"{base}.stage",
            f"expected one of accelerometer, magnetometer, verification, got {stage!r}")
    m = _ID_PATTERNS[stage].match(pid)
    _expect(m is not None, file, f"{base}.id", f"{pid!r} is not a valid id for stage {stage}")
    plane = pd.get("plane")
    step = pd.get("step")
    if stage == STAGE_ACCEL:
        _expect(plane == int(m.group(1)), file, f"{base}.plane", f"expected {m.group(1)} for {pid}, got {plane!r}")
        _expect(step == int(m.group(2)), file, f"{base}.step", f"expected {m.group(2)} for {pid}, got {step!r}")
    nominal = pd.get("nominal")
    _expect(isinstance(nominal, dict), file, f"{base}.nominal", "expected an object with zenith/azimuth/toolface")
    for key in ("zenith_deg", "azimuth_deg", "toolface_deg"):
        _expect(key in nominal and _finite_number(nominal[key]), file, f"{base}.nominal.{key}",
                f"expected a finite number, got {nominal.get(key)!r}")
    ref = pd.get("reference")
    _expect(isinstance(ref, dict), file, f"{base}.reference", "expected an object")
    _expect("azimuth_deg" in ref, file, f"{base}.reference.azimuth_deg", "missing (the limb reading)")
    _opt_number(ref, "azimuth_deg", file, f"{base}.reference")
    _opt_number(ref, "zenith_deg", file, f"{base}.reference")
    if stage != STAGE_ACCEL:
        _expect(ref.get("azimuth_deg") is not None, file, f"{base}.reference.azimuth_deg",
                "expected the limb reading (a number)")
    samples = pd.get("samples")
    _expect(isinstance(samples, list), file, f"{base}.samples", "expected a list of frames")
    _expect(len(samples) > 0, file, f"{base}.samples", f"position {pid} has no samples")
    n = len(columns)
    for j, row in enumerate(samples):
        _expect(isinstance(row, list) and len(row) == n, file, f"{base}.samples[{j}]",
                f"expected a list of {n} numbers ({', '.join(columns)})")
        for k, v in enumerate(row):
            if columns[k] == "temp_c" and v is None:
                continue
            _expect(_finite_number(v), file, f"{base}.samples[{j}][{k}]",
                    f"expected a finite number for {columns[k]}, got {v!r}")
    arr = np.array([[np.nan if v is None else v for v in row] for row in samples], dtype=float)
    known = {"id", "stage", "plane", "step", "nominal", "reference", "samples"}
    extra = {k: v for k, v in pd.items() if k not in known}
    return Position(id=pid, stage=stage, nominal=dict(nominal), reference=dict(ref), samples=arr,
                    plane=plane if stage == STAGE_ACCEL else None,
                    step=step if stage == STAGE_ACCEL else (int(pid.split("-")[1])), extra=extra)


def read_session(path: str | os.PathLike) -> Session:
    """Read and validate a session file (SessionError on anything malformed)."""
    return parse_session(load_json(path), str(path))


def read_session_and_sha256(path: str | os.PathLike) -> tuple[Session, str]:
    """A session and the SHA-256 of the very bytes it was parsed from (the file is read once)."""
    import hashlib

    raw = read_bytes(path)
    return parse_session(parse_json_bytes(raw, str(path)), str(path)), hashlib.sha256(raw).hexdigest()
