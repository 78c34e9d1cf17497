"""Session files (formats.md): read with validation, write incrementally and atomically.

Every rejection is a SessionError naming the file, the JSON path and what was expected.
A write replaces the file through app.core.fileio (a temporary sibling, fsync, rename), so
a process killed at any moment leaves either the previous or the new complete file.
"""

from __future__ import annotations

import copy
import logging
import math
import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import validate as V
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
    nominal: dict[str, Any]
    reference: dict[str, Any]
    samples: np.ndarray  # (n, len(columns))
    plane: int | None = None
    step: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)  # fields we do not interpret, kept on rewrite

    def mean(self, columns: list[str]) -> np.ndarray:
        """Mean raw frame over the window, sensor channels only (6,)."""
        idx = [columns.index(c) for c in SENSOR_COLUMNS]
        frame: NDArray[np.float64] = self.samples[:, idx].mean(axis=0)
        return frame

    def mean_temperature(self, columns: list[str]) -> float:
        """Mean board temperature over the window, °C; NaN where the session has none."""
        if "temp_c" not in columns:
            return float("nan")
        t = self.samples[:, columns.index("temp_c")]
        t = t[np.isfinite(t)]
        return float(t.mean()) if t.size else float("nan")

    def to_json(self, columns: list[str] | None = None) -> dict[str, Any]:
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
            d["samples"] = [
                [None if k == ti and not math.isfinite(v) else _num(v) for k, v in enumerate(row)] for row in rows
            ]
        else:
            d["samples"] = [[_num(v) for v in row] for row in rows]
        return d


def _num(v: float) -> float | int | None:
    """A sample value for JSON: an integer where it is one, None where it is not finite
    (a frame without a temperature); the writer never emits NaN or Infinity."""
    if not math.isfinite(v):
        return None
    return int(v) if float(v).is_integer() and abs(v) < 2**53 else round(float(v), 6)


@dataclass
class Session:
    """Everything captured for one calibration."""

    probe: dict[str, Any]
    operator: str = ""
    site: dict[str, Any] = field(default_factory=dict)
    started_utc: str = ""
    columns: list[str] = field(default_factory=lambda: list(COLUMNS))
    positions: list[Position] = field(default_factory=list)
    extra: dict[str, Any] = field(default_factory=dict)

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

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "format": FORMAT,
            "version": VERSION,
            "probe": self.probe,
            "operator": self.operator,
            "site": self.site,
            "started_utc": self.started_utc,
            "columns": self.columns,
        }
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


def write_session(session: Session, path: str | os.PathLike[str]) -> None:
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

    def __init__(self, session: Session, path: str | os.PathLike[str], *, lock: bool = False) -> None:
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

    def put(self, pos: Position, superseded: dict[str, Any] | None = None) -> None:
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
# The session schema (formats.md): types, ranges and sizes of every field we interpret.
# Fields we do not interpret are kept on rewrite; the document size and depth bound them.

#: more positions than any plan holds (48 calibration + verification + redos)
MAX_POSITIONS = 1000
#: frames in one captured window (minutes at 50 Hz)
MAX_SAMPLES = 100_000
MAX_COLUMNS = 32
#: raw counts beyond a 32-bit ADC are not a reading (saturation of our 16-bit ADC is
#: named per channel by the solver's checks)
RAW_LIMIT = 2**31
#: board temperatures (°C) a frame may carry: what the wire protocol accepts is what a session
#: holds, so every capture the workstation writes reads back (app/probe/protocol.py uses it)
TEMP_RANGE_C = (-100.0, 250.0)
#: Earth's field at the surface lies within ~22 000…67 000 nT; outside this a unit is wrong
TOTAL_FIELD_RANGE_NT = (20_000.0, 70_000.0)
ZENITH_RANGE = (0.0, 180.0)
#: azimuths and toolfaces: a reading in either convention, 0…360 or −180…180, plus the
#: "over the top" limb + 180°
ANGLE_RANGE = (-360.0, 720.0)


def _expect(cond: bool, file: str, path: str, code: str, **params: Any) -> None:
    """SessionError worded from `code` (core/messages.py) unless `cond` holds."""
    if not cond:
        raise SessionError.coded(file, path, code, **params)


def _finite_number(v: Any) -> bool:
    return V.is_number(v)


def load_json(path: str | os.PathLike[str], max_bytes: int = V.MAX_SESSION_BYTES) -> Any:
    """Parse a JSON file (bounded size and depth, no NaN); any failure is a SessionError naming the file."""
    return V.load_json(path, max_bytes)


def read_bytes(path: str | os.PathLike[str], max_bytes: int = V.MAX_SESSION_BYTES) -> bytes:
    """A file's bytes (refused beyond max_bytes, before reading); any failure is a SessionError naming it."""
    return V.read_bounded(path, max_bytes)


def parse_json_bytes(raw: bytes, file: str) -> Any:
    """Decode a JSON document read from `file` (strict, bounded depth); SessionError naming it."""
    return V.parse_json_bytes(raw, file)


def _parse_probe(data: dict[str, Any], file: str) -> dict[str, Any]:
    probe = V.obj(data.get("probe"), file, "probe", "an object with model and serial")
    for key in ("model", "serial"):
        if key in probe:
            V.string(probe[key], file, f"probe.{key}", V.MAX_NAME_CHARS)
    return probe


def _parse_site(data: dict[str, Any], file: str) -> dict[str, Any]:
    site = data.get("site")
    return {} if site is None else validate_site(site, file)


def validate_site(site: Any, file: str, prefix: str = "") -> dict[str, Any]:
    """The site object of a session or a recording header (prefix places it, e.g. "line 1: ")."""
    checked = V.obj(site, file, f"{prefix}site")
    for key in ("name", "stand"):
        if key in site:
            V.string(site[key], file, f"{prefix}site.{key}", V.MAX_NAME_CHARS, nullable=True)
    V.number(site.get("latitude_deg"), file, f"{prefix}site.latitude_deg", -90, 90, "°", nullable=True)
    V.number(site.get("longitude_deg"), file, f"{prefix}site.longitude_deg", -180, 360, "°", nullable=True)
    V.number(
        site.get("total_field_nt"), file, f"{prefix}site.total_field_nt", *TOTAL_FIELD_RANGE_NT, " nT", nullable=True
    )
    V.number(site.get("dip_deg"), file, f"{prefix}site.dip_deg", -90, 90, "°", nullable=True)
    return checked


def parse_session(data: Any, file: str = "<session>") -> Session:
    """Validate a decoded session document and build a Session (the one session schema)."""
    V.obj(data, file, "$")
    check_format(data, FORMAT, VERSION, file)
    probe = _parse_probe(data, file)
    site = _parse_site(data, file)
    columns = data.get("columns", COLUMNS)
    V.array(columns, file, "columns", "a list of column names", max_len=MAX_COLUMNS)
    for k, c in enumerate(columns):
        V.string(c, file, f"columns[{k}]", 32, "a column name")
    missing = [c for c in SENSOR_COLUMNS if c not in columns]
    _expect(not missing, file, "columns", "missing_columns", columns=", ".join(missing))
    _expect(len(set(columns)) == len(columns), file, "columns", "duplicate_columns")
    operator = V.string(data.get("operator", ""), file, "operator", V.MAX_NAME_CHARS, "the operator's name")
    if "customer" in data:  # printed on the certificate, like the operator
        V.string(data["customer"], file, "customer", V.MAX_NAME_CHARS, "the customer's name", nullable=True)
    started = V.string(data.get("started_utc", ""), file, "started_utc", 64, "an ISO 8601 UTC time string")
    positions = V.array(data.get("positions"), file, "positions", "a list of positions", max_len=MAX_POSITIONS)
    seen: dict[str, int] = {}
    out: list[Position] = []
    for i, pd in enumerate(positions):
        out.append(_parse_position(pd, i, columns, file, seen))
    known = {"format", "version", "probe", "operator", "site", "started_utc", "columns", "positions"}
    extra = {k: v for k, v in data.items() if k not in known}
    return Session(
        probe=probe,
        operator=operator or "",
        site=site,
        started_utc=started or "",
        columns=list(columns),
        positions=out,
        extra=extra,
    )


def _column_limits(columns: list[str]) -> list[tuple[float, float, bool]]:
    """(lo, hi, nullable) for each column of a sample row."""
    out: list[tuple[float, float, bool]] = []
    for c in columns:
        if c in SENSOR_COLUMNS:
            out.append((-RAW_LIMIT, RAW_LIMIT, False))
        elif c == "temp_c":
            out.append((*TEMP_RANGE_C, True))
        elif c == "t_s":
            out.append((0.0, 1e9, False))
        else:
            out.append((-1e300, 1e300, False))
    return out


def _parse_samples(samples: Any, pid: str, base: str, columns: list[str], file: str) -> np.ndarray:
    V.array(samples, file, f"{base}.samples", "a list of frames", max_len=MAX_SAMPLES)
    _expect(len(samples) > 0, file, f"{base}.samples", "no_samples", id=pid)
    n = len(columns)
    limits = _column_limits(columns)
    for j, row in enumerate(samples):
        if not (isinstance(row, list) and len(row) == n):
            raise SessionError.coded(file, f"{base}.samples[{j}]", "expected_row", n=n, columns=", ".join(columns))
        for k, v in enumerate(row):
            lo, hi, nullable = limits[k]
            if v is None and nullable:
                continue
            if not (V.is_number(v) and lo <= v <= hi):
                raise SessionError.coded(
                    file,
                    f"{base}.samples[{j}][{k}]",
                    "expected_sample",
                    or_null=" or null" if nullable else "",
                    lo=lo,
                    hi=hi,
                    column=columns[k],
                    got=V.show(v),
                )
    return np.array([[np.nan if v is None else v for v in row] for row in samples], dtype=float)


def _parse_position(pd: Any, i: int, columns: list[str], file: str, seen: dict[str, int]) -> Position:
    base = f"positions[{i}]"
    V.obj(pd, file, base)
    pid = V.string(pd.get("id"), file, f"{base}.id", 16, "a position id string")
    assert pid is not None
    _expect(pid not in seen, file, f"{base}.id", "duplicate_id", id=repr(pid), other=seen.get(pid))
    seen[pid] = i
    stage = pd.get("stage")
    _expect(
        isinstance(stage, str) and stage in _ID_PATTERNS,
        file,
        f"{base}.stage",
        "expected_one_of",
        choices="accelerometer, magnetometer, verification",
        got=V.show(stage),
    )
    m = _ID_PATTERNS[stage].match(pid)
    _expect(m is not None, file, f"{base}.id", "bad_id_for_stage", id=repr(pid), stage=stage)
    assert m is not None
    plane = pd.get("plane")
    step = pd.get("step")
    if stage == STAGE_ACCEL:
        _expect(
            V.is_number(plane) and isinstance(plane, int) and plane == int(m.group(1)),
            file,
            f"{base}.plane",
            "expected_value_for",
            want=m.group(1),
            id=pid,
            got=V.show(plane),
        )
        _expect(
            V.is_number(step) and isinstance(step, int) and step == int(m.group(2)),
            file,
            f"{base}.step",
            "expected_value_for",
            want=m.group(2),
            id=pid,
            got=V.show(step),
        )
    nominal = V.obj(pd.get("nominal"), file, f"{base}.nominal", "an object with zenith/azimuth/toolface")
    V.number(nominal.get("zenith_deg"), file, f"{base}.nominal.zenith_deg", *ZENITH_RANGE, "°")
    V.number(nominal.get("azimuth_deg"), file, f"{base}.nominal.azimuth_deg", *ANGLE_RANGE, "°")
    V.number(nominal.get("toolface_deg"), file, f"{base}.nominal.toolface_deg", *ANGLE_RANGE, "°")
    ref = V.obj(pd.get("reference"), file, f"{base}.reference")
    _expect("azimuth_deg" in ref, file, f"{base}.reference.azimuth_deg", "missing_limb")
    V.number(
        ref.get("azimuth_deg"),
        file,
        f"{base}.reference.azimuth_deg",
        *ANGLE_RANGE,
        "° (the limb reading)",
        nullable=stage == STAGE_ACCEL,
    )
    V.number(
        ref.get("zenith_deg"),
        file,
        f"{base}.reference.zenith_deg",
        *ZENITH_RANGE,
        "° (the quadrant reading)",
        nullable=True,
    )
    arr = _parse_samples(pd.get("samples"), pid, base, columns, file)
    known = {"id", "stage", "plane", "step", "nominal", "reference", "samples"}
    extra = {k: v for k, v in pd.items() if k not in known}
    return Position(
        id=pid,
        stage=stage,
        nominal=dict(nominal),
        reference=dict(ref),
        samples=arr,
        plane=plane if stage == STAGE_ACCEL else None,
        step=step if stage == STAGE_ACCEL else (int(pid.split("-")[1])),
        extra=extra,
    )


def read_session(path: str | os.PathLike[str]) -> Session:
    """Read and validate a session file (SessionError on anything malformed)."""
    return parse_session(load_json(path), str(path))


def read_session_and_sha256(path: str | os.PathLike[str]) -> tuple[Session, str]:
    """A session and the SHA-256 of the very bytes it was parsed from (the file is read once)."""
    import hashlib

    raw = read_bytes(path)
    return parse_session(parse_json_bytes(raw, str(path)), str(path)), hashlib.sha256(raw).hexdigest()
