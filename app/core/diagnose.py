"""Each sensor triad checked on its own before the fit, so a fault is named by its sensor.

A fit absorbs what it can: a dead magnetometer channel makes the plane fits of the
accelerometer fail, a clipped accelerometer looks like a misplaced position, swapped
magnetometer channels are "calibrated" with cross-axis terms of 130. These checks look at
the raw counts of each triad alone (and, for the magnetometer, at its angle to gravity)
and say which sensor, which channel and which positions:

- dead:      a channel that does not change between positions while the others do;
- stuck:     a channel whose samples do not change within a window while the others' do;
- clipped:   readings piling up at one extreme value (the sensor's range ends there);
- magnitude: |field| of the triad (after an axis-aligned ellipsoid normalisation) varying
             between positions beyond what nonlinearity and misalignment give;
- swapped / flipped: the channels' directions do not match the plan's attitudes
             (accelerometer) or a constant angle to gravity (magnetometer).

Everything is deterministic (no random numbers; findings in a fixed order), so the same
session gives the same message on every run. Saturation at the ADC limit is the solver's
data check (solver.data.prepare), which names the channel and position already.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from . import angles as ang
from . import messages
from .plan import STAGE_ACCEL, STAGE_MAG
from .results import GateFailure, Notice
from .session import SENSOR_COLUMNS, Session

SENSORS = (("accelerometer", (0, 1, 2)), ("magnetometer", (3, 4, 5)))
#: a channel moving less than this share of its triad's widest channel is dead
DEAD_SHARE = 0.01
#: below this spread (counts) of every channel the probe simply did not move: not a sensor fault
MIN_SPREAD = 100.0
#: windows of at least this many samples are tested for a stuck channel
STUCK_MIN_SAMPLES = 10
#: a clipped channel holds its extreme value in at least this share of a window's samples...
CLIP_SHARE = 0.5
#: ...at this many positions or more, in windows of at least this many samples (a single
#: frame cannot tell a clipped value from two positions at the same attitude)
CLIP_MIN_POSITIONS = 2
CLIP_MIN_SAMPLES = 5
#: |u| deviation from the median beyond this is not nonlinearity or misalignment (a few 1e-3)
MAGNITUDE_TOLERANCE = 0.03
#: more positions than this beyond the tolerance is a sensor (or site) fault, not a misplacement
MAGNITUDE_MAX_POSITIONS = 4
#: a signed permutation must explain the directions this much better than the identity
PERMUTATION_MARGIN = 3.0
#: the accelerometer's directions must match the plan's attitudes to this (cosine) at least
DIRECTION_MIN_COS = 0.9


@dataclass(frozen=True)
class Finding:
    sensor: str  # "accelerometer" | "magnetometer"
    kind: str  # dead | stuck | clipped | magnitude | swapped | flipped
    code: str  # core/messages.py: the message in each language
    params: dict[str, Any] = field(default_factory=dict, hash=False)
    channels: tuple[str, ...] = ()
    positions: tuple[str, ...] = ()
    fatal: bool = True  # a gate failure; False: a warning

    @property
    def gate(self) -> str:
        return f"{self.sensor} {self.kind}"

    @property
    def message(self) -> str:
        """In English, as calibration.json records it."""
        return messages.text(self.code, self.params, "en")

    def notice(self) -> Notice:
        return Notice.of(self.code, **self.params)

    def to_json(self) -> dict[str, Any]:
        return GateFailure.coded(self.gate, self.code, self.positions, **self.params).to_json()


@dataclass
class _Triad:
    name: str
    cols: tuple[int, ...]
    ids: list[str]
    stages: list[str]
    means: np.ndarray  # (N, 3)
    samples: list[np.ndarray]  # per position (n, 3)
    findings: list[Finding] = field(default_factory=list)

    @property
    def channels(self) -> list[str]:
        return [SENSOR_COLUMNS[c] for c in self.cols]


def _triads(session: Session) -> list[_Triad]:
    idx = [session.columns.index(c) for c in SENSOR_COLUMNS]
    out = []
    for name, cols in SENSORS:
        samples = [p.samples[:, [idx[c] for c in cols]] for p in session.positions]
        means = np.array([s.mean(0) for s in samples]).reshape(-1, 3)
        out.append(
            _Triad(name, cols, [p.id for p in session.positions], [p.stage for p in session.positions], means, samples)
        )
    return out


def _dead(t: _Triad) -> set[int]:
    spread = t.means.max(0) - t.means.min(0) if len(t.means) else np.zeros(3)
    widest = float(spread.max()) if spread.size else 0.0
    if widest < MIN_SPREAD:
        return set()  # nothing moved: the solver's "did the probe move" check says so
    dead = {k for k in range(3) if spread[k] < DEAD_SHARE * widest}
    for k in sorted(dead):
        v = float(np.median(t.means[:, k]))
        t.findings.append(
            Finding(
                t.name,
                "dead",
                "sensor_dead",
                {
                    "sensor": t.name,
                    "channel": t.channels[k],
                    "value": v,
                    "spread": float(spread[k]),
                    "widest_channel": t.channels[int(np.argmax(spread))],
                    "widest": widest,
                },
                (t.channels[k],),
            )
        )
    return dead


def _stuck(t: _Triad, skip: set[int]) -> set[int]:
    hits: dict[int, list[str]] = {}
    for pid, s in zip(t.ids, t.samples, strict=True):
        if len(s) < STUCK_MIN_SAMPLES:
            continue
        sd = s.std(0)
        for k in range(3):
            others = [j for j in range(3) if j != k]
            if k not in skip and sd[k] == 0.0 and np.all(sd[others] > 0.5):
                hits.setdefault(k, []).append(pid)
    stuck = set()
    for k in sorted(hits):
        ids = hits[k]
        if len(ids) < 2:
            continue
        stuck.add(k)
        t.findings.append(
            Finding(
                t.name,
                "stuck",
                "sensor_stuck",
                {"sensor": t.name, "channel": t.channels[k], "count": len(ids), "ids": list(ids)},
                (t.channels[k],),
                tuple(ids),
            )
        )
    return stuck


def _flat_at(s: np.ndarray, k: int, extreme: float, typical_sd: float) -> bool:
    """A window where channel k sits at its extreme value, flattened, while the others show noise."""
    if len(s) < CLIP_MIN_SAMPLES or np.mean(s[:, k] == extreme) < CLIP_SHARE:
        return False
    sd = s.std(0)
    others = [j for j in range(3) if j != k]
    return bool(np.all(sd[others] > 0.5) and sd[k] < 0.5 * typical_sd)


def _clipped(t: _Triad, skip: set[int]) -> set[int]:
    clipped = set()
    sds = [s.std(0) for s in t.samples if len(s) >= CLIP_MIN_SAMPLES]
    typical = np.median(np.array(sds), 0) if sds else np.zeros(3)
    for k in range(3):
        if k in skip or not t.samples:
            continue
        for extreme in (max(float(s[:, k].max()) for s in t.samples), min(float(s[:, k].min()) for s in t.samples)):
            ids = [pid for pid, s in zip(t.ids, t.samples, strict=True) if _flat_at(s, k, extreme, typical[k])]
            if len(ids) >= CLIP_MIN_POSITIONS:
                clipped.add(k)
                t.findings.append(
                    Finding(
                        t.name,
                        "clipped",
                        "sensor_clipped",
                        {
                            "sensor": t.name,
                            "channel": t.channels[k],
                            "extreme": float(extreme),
                            "count": len(ids),
                            "ids": list(ids),
                        },
                        (t.channels[k],),
                        tuple(ids),
                    )
                )
    return clipped


def _normalise(x: np.ndarray) -> np.ndarray | None:
    """Axis-aligned ellipsoid fit a·x² + b·x = 1 per axis; unit-sphere coordinates, or None."""
    if len(x) < 9:
        return None
    c0 = x.mean(0)
    s0 = np.maximum(x.std(0), 1e-9)
    z = (x - c0) / s0
    a = np.column_stack([z**2, z])
    try:
        p, *_ = np.linalg.lstsq(a, np.ones(len(z)), rcond=None)
    except np.linalg.LinAlgError:
        return None
    q, lin = p[:3], p[3:]
    if np.any(q <= 0):
        return None
    centre = -lin / (2 * q)
    r2 = (1 + np.sum(lin**2 / (4 * q))) / q
    if np.any(r2 <= 0) or not np.all(np.isfinite(r2)):
        return None
    unit: NDArray[np.float64] = (z - centre) / np.sqrt(r2)
    return unit


def _magnitude(t: _Triad, cal: np.ndarray) -> np.ndarray | None:
    u = _normalise(t.means[cal])
    if u is None:
        return None
    m = np.linalg.norm(u, axis=1)
    dev = m / np.median(m) - 1.0
    ids = [pid for pid, d in zip(np.array(t.ids)[cal], dev, strict=True) if abs(d) > MAGNITUDE_TOLERANCE]
    if len(ids) > MAGNITUDE_MAX_POSITIONS:
        t.findings.append(
            Finding(
                t.name,
                "magnitude",
                "accel_magnitude" if t.name == "accelerometer" else "mag_magnitude",
                {
                    "percent": 100 * float(np.abs(dev).max()),
                    "limit_percent": 100 * MAGNITUDE_TOLERANCE,
                    "count": len(ids),
                    "ids": list(ids),
                },
                (),
                tuple(ids),
            )
        )
    return u


_SIGNED_PERMS = [
    (perm, signs) for perm in itertools.permutations(range(3)) for signs in itertools.product((1.0, -1.0), repeat=3)
]


def _describe_perm(t: _Triad, perm: tuple[int, ...], signs: tuple[float, ...], relative: bool) -> list[Finding]:
    """Findings for a signed permutation (relative: a global sign flip is no fault)."""
    out = []
    ch = t.channels
    if relative and sum(s < 0 for s in signs) >= 2:
        signs = tuple(-s for s in signs)
    if list(perm) != [0, 1, 2]:
        moved = [k for k in range(3) if perm[k] != k]
        pairs = [f"{ch[k]} → {'xyz'[perm[k]]}" for k in moved]
        out.append(
            Finding(
                t.name,
                "swapped",
                "sensor_swapped",
                {"sensor": t.name, "channels": [ch[k] for k in moved], "pairs": pairs},
                tuple(ch[k] for k in moved),
            )
        )
    flipped = [k for k in range(3) if signs[k] < 0]
    if flipped:
        out.append(
            Finding(
                t.name,
                "flipped",
                "sensor_flipped",
                {"sensor": t.name, "channels": [ch[k] for k in flipped]},
                tuple(ch[k] for k in flipped),
                fatal=False,
            )
        )
    return out


def _accel_directions(t: _Triad, u: np.ndarray, expected: np.ndarray) -> tuple[tuple[int, ...], tuple[float, ...]]:
    """The signed permutation that best maps the normalised channels onto the plan's gravity."""
    best = None
    for perm, signs in _SIGNED_PERMS:
        w = u[:, list(perm)] * np.array(signs)
        cos = np.sum(w * expected, 1) / np.maximum(np.linalg.norm(w, axis=1), 1e-12)
        score = float(np.median(cos))
        if best is None or score > best[0]:
            best = (score, perm, signs)
    assert best is not None
    score, perm, signs = best
    if score < DIRECTION_MIN_COS:
        return (0, 1, 2), (1.0, 1.0, 1.0)  # the plan does not describe these positions well enough to tell
    return perm, signs


def _mag_directions(ua: np.ndarray, ub: np.ndarray) -> tuple[tuple[int, ...], tuple[float, ...]]:
    """The signed permutation of magnetometer channels that keeps the angle to gravity constant."""
    ga = ua / np.maximum(np.linalg.norm(ua, axis=1, keepdims=True), 1e-12)
    scores = []
    for perm, signs in _SIGNED_PERMS:
        w = ub[:, list(perm)] * np.array(signs)
        d = np.sum(ga * w, 1) / np.maximum(np.linalg.norm(w, axis=1), 1e-12)
        scores.append(float(np.std(d)))
    ident = scores[0]
    k = int(np.argmin(scores))
    if scores[k] * PERMUTATION_MARGIN < ident:
        return _SIGNED_PERMS[k]
    return (0, 1, 2), (1.0, 1.0, 1.0)


def diagnose(session: Session, dip_deg: float | None = None) -> list[Finding]:
    """Every triad's findings, accelerometer first, in a fixed order of checks and channels."""
    accel, mag = _triads(session)
    cal = np.array([s in (STAGE_ACCEL, STAGE_MAG) for s in accel.stages], bool)
    us = {}
    for t in (accel, mag):
        bad = _dead(t)
        bad |= _clipped(t, bad)  # before stuck: a clipped window is flat too
        bad |= _stuck(t, bad)
        us[t.name] = None if bad else _magnitude(t, cal)
    ua, ub = us["accelerometer"], us["magnetometer"]
    if ua is not None:
        ps = [p for p, c in zip(session.positions, cal, strict=True) if c]
        nominal = np.array([[p.nominal["zenith_deg"], p.nominal["azimuth_deg"], p.nominal["toolface_deg"]] for p in ps])
        g, _ = ang.vectors_from_angles(
            nominal[:, 0], nominal[:, 1], nominal[:, 2], 72.0 if dip_deg is None else dip_deg
        )
        perm, signs = _accel_directions(accel, ua, g)
        accel.findings += _describe_perm(accel, perm, signs, relative=False)
        if ub is not None and perm == (0, 1, 2):
            ga = ua * np.array(signs)
            accel_ok = not any(f.fatal for f in accel.findings)
            if accel_ok:
                mperm, msigns = _mag_directions(ga, ub)
                mag.findings += _describe_perm(mag, mperm, msigns, relative=True)
    return accel.findings + mag.findings
