"""Still detection, capture windows and the position check.

"Still" is judged per channel against that channel's own sensor noise σ, which is
estimated from the stream rather than configured per probe: from the variance of first
differences (blind to a constant offset or a steady drift) over one-window blocks that
look like white noise — as much scatter about a fitted line as the differences predict,
which motion and sway never show — taking the median over the last `noise_blocks`.
Over the sliding
window (`window_s`) every channel must show

* spread — the scatter about a fitted line — within the χ² bound a pure-noise window of
  that many frames exceeds with probability `false_alarm` (times `spread_margin` for the
  error of σ itself, and at least `spread_limit`): catches vibration, sway and settling, and
* drift — the change along that line over the window — within `drift_limit` standard
  errors of such a change for pure noise, σ·√(12/N) (catches slow motion).

The detector keeps the latest run of frames whose windows were all still, one capture's
worth (`capture_s`); any unsteady window, or a gap in the stream, ends the run. Because a
frame only joins once the whole window before it was still, a run never starts inside the
settling of a move. `still_window()` is that run once it spans `capture_s` (what a "capture
now" takes); an armed capture (`start_capture`) is the part of the run since it was armed.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..core import angles as ang
from .frames import Frame

CHANNELS = ("ax", "ay", "az", "fx", "fy", "fz")


def chi2_quantile(p: float, nu: float) -> float:
    """The χ² quantile (scipy.stats.chi2.ppf) from the inverse regularised gamma function.

    scipy.special loads with scipy.optimize anyway; scipy.stats would add about a second to
    the workstation's start-up (issue 10, point 8), so it is not imported for one quantile.
    """
    from scipy.special import gammaincinv

    return 2.0 * float(gammaincinv(0.5 * nu, p))


@dataclass(frozen=True)
class Capture:
    """A completed capture: the still frames of the window, and what the detector knew."""

    frames: tuple[Frame, ...]
    noise: tuple[float, ...]  # estimated σ per channel (counts) at the time
    restarts: int  # how many times this capture was restarted

    @property
    def t_start(self) -> float:
        return self.frames[0].t

    @property
    def t_end(self) -> float:
        return self.frames[-1].t

    @property
    def raw(self) -> np.ndarray:
        """(n, 6) raw counts."""
        return np.array([f.raw for f in self.frames], dtype=float)

    @property
    def mean_raw(self) -> np.ndarray:
        return self.raw.mean(axis=0)

    @property
    def mean_temp(self) -> float | None:
        temps = [f.temp_c for f in self.frames if f.temp_c is not None]
        return float(np.mean(temps)) if temps else None

    def samples(self, t0: float = 0.0) -> np.ndarray:
        """(n, 8) rows in the session's column order: ax…fz, temp_c (NaN if absent), t − t0."""
        temp = [np.nan if f.temp_c is None else f.temp_c for f in self.frames]
        t = [f.t - t0 for f in self.frames]
        return np.column_stack([self.raw, temp, t])


@dataclass(frozen=True)
class StabilityStatus:
    """The detector's verdict after the latest frame.

    `spread` and `drift` are in units of each channel's σ (`noise`, counts); `reason` says
    in words why the probe is not still (empty when it is). `capture` is set on the one
    status at which a capture completed.
    """

    t: float
    ready: bool  # enough frames and a noise estimate to judge at all
    still: bool
    spread: tuple[float, ...]
    drift: tuple[float, ...]
    drift_limit: float  # the drift threshold for the current window, in σ
    noise: tuple[float, ...]
    reason: str
    capturing: bool  # armed and waiting/collecting
    progress: float  # collected share of capture_s, 0…1
    restarts: int
    capture: Capture | None = None


_EMPTY = (0.0,) * 6


class StabilityDetector:
    """Feed it frames (`feed`); arm a capture with `start_capture`; read `status`.

    Parameters: `window_s` sliding window; `capture_s` still seconds a capture needs;
    `spread_limit`, `drift_limit` as described in the module doc; `noise` a fixed σ per
    channel (counts) instead of the estimate; `max_gap_s` a hole in the stream that
    restarts a capture (default: half a window). Qt-free, single-threaded: call from one
    thread (the consumer of a FrameSource).
    """

    def __init__(
        self,
        window_s: float = 1.0,
        capture_s: float = 2.0,
        *,
        spread_limit: float = 1.4,
        spread_margin: float = 1.1,
        false_alarm: float = 1e-4,
        drift_limit: float = 4.5,
        noise: Sequence[float] | None = None,
        min_noise: float = 0.5,
        max_noise_rel: float = 2e-3,
        noise_blocks: int = 30,
        quiet_ratio: float = 1.6,
        block_frames: int = 20,
        min_frames: int = 8,
        max_gap_s: float | None = None,
    ) -> None:
        if window_s <= 0 or capture_s <= 0:
            raise ValueError("window_s and capture_s must be positive")
        self.window_s = window_s
        self.capture_s = capture_s
        self.spread_limit = spread_limit
        self.spread_margin = spread_margin
        self.false_alarm = false_alarm
        self._lim_cache: dict[int, float] = {}
        self.drift_limit = drift_limit
        self.fixed_noise = None if noise is None else np.asarray(noise, float)
        self.min_noise = min_noise
        self.max_noise_rel = max_noise_rel
        self.min_frames = min_frames
        self.max_gap_s = window_s / 2 if max_gap_s is None else max_gap_s
        self._win: deque[Frame] = deque()
        self._block: list[Frame] = []
        self.quiet_ratio = quiet_ratio
        self.block_frames = block_frames
        self._history: deque[tuple[np.ndarray, int]] = deque(maxlen=noise_blocks)
        self._noise: np.ndarray | None = None
        self._armed = False
        self._need_motion = False
        self._run: list[Frame] = []  # the latest still frames, one capture's worth
        self._cap_from: float | None = None  # where the armed capture's part of the run starts
        self.last_unsteady_t = float("-inf")  # the latest frame judged not still
        self.restarts = 0
        self.last_restart_reason = ""
        self.status = StabilityStatus(0.0, False, False, _EMPTY, _EMPTY, 0.0, _EMPTY, "no frames yet", False, 0.0, 0)

    # -- control -------------------------------------------------------------------------

    def start_capture(self, require_motion: bool = False) -> None:
        """Arm one capture. With `require_motion`, frames count only after the probe has been
        seen unsteady since arming (so the previous position is not captured again)."""
        self._armed = True
        self._need_motion = require_motion
        self._cap_from = None
        self.restarts = 0
        self.last_restart_reason = ""

    def cancel_capture(self) -> None:
        self._armed = False
        self._cap_from = None

    @property
    def capturing(self) -> bool:
        return self._armed

    def reset(self) -> None:
        """Forget the window (e.g. after a reconnect); the noise estimate is kept."""
        self._win.clear()
        self._block = []
        self._run = []
        self._cap_from = None

    def still_window(self) -> Capture | None:
        """The latest `capture_s` of still frames, or None while there is no such run."""
        run = self._run
        if not _spans(run, self.capture_s):
            return None
        return Capture(tuple(run), self.status.noise, 0)

    @property
    def noise(self) -> np.ndarray | None:
        """Current σ per channel (counts), or None before there is an estimate.

        The median of the difference variances of the recent quiet blocks (robust to the
        odd disturbed one), corrected for the median's bias at that many degrees of freedom.
        """
        if self.fixed_noise is not None:
            return self.fixed_noise
        if len(self._history) < 2:
            return None
        if self._noise is None:
            self._noise = self._estimate()
        return self._noise

    def _estimate(self) -> np.ndarray:
        v = np.array([h[0] for h in self._history])
        n = float(np.mean([h[1] for h in self._history]))
        nu = max((n - 1) / 1.5, 1.0)  # differences of white noise are correlated (ρ = −½)
        med = np.median(v, axis=0) / (1 - 2 / (9 * nu)) ** 3
        return np.maximum(np.sqrt(med), self.min_noise)

    # -- feeding -------------------------------------------------------------------------

    def feed(self, frames: Frame | Iterable[Frame]) -> StabilityStatus:
        """Take frames in time order; returns the status after the last one.

        If a capture completes within these frames, the returned status carries it (later
        frames of the same call are still used for the window but not for a new capture).
        """
        if isinstance(frames, Frame):
            frames = (frames,)
        done: Capture | None = None
        for f in frames:
            st = self._one(f)
            if st.capture is not None:
                done = st.capture
        if done is not None and self.status.capture is None:
            self.status = replace(self.status, capture=done)
        return self.status

    def _one(self, f: Frame) -> StabilityStatus:
        win = self._win
        if win and f.t - win[-1].t > self.max_gap_s:  # a hole: what came before says nothing now
            gap = f.t - win[-1].t
            win.clear()
            self._block = []
            if self._cap_from is not None:
                self._restart(f"gap of {gap:.2f} s in the stream")
        win.append(f)
        while win and win[0].t < f.t - self.window_s:
            win.popleft()
        self._block.append(f)
        st = self._judge(f.t)
        if self._block[-1].t - self._block[0].t >= self.window_s and len(self._block) >= self.block_frames:
            self._end_block(st)
            self._block = []
        self._extend_run(f, st)
        self.status = st = self._capture_step(f, st)
        return st

    def _extend_run(self, f: Frame, st: StabilityStatus) -> None:
        run = self._run
        if not st.still:
            run.clear()
            if st.ready:
                self.last_unsteady_t = f.t
            return
        run.append(f)
        cutoff = f.t - self.capture_s
        k = 0
        while len(run) - k > 2 and run[k + 1].t <= cutoff:  # keep just one capture's worth
            k += 1
        if k:
            del run[:k]

    def _judge(self, t: float) -> StabilityStatus:
        win = self._win
        n = len(win)
        noise = self.noise
        if n < self.min_frames or win[-1].t - win[0].t < 0.8 * self.window_s:
            return self._status(t, False, False, _EMPTY, _EMPTY, 0.0, noise, "collecting frames")
        if noise is None:
            return self._status(t, False, False, _EMPTY, _EMPTY, 0.0, noise, "estimating sensor noise")
        x = np.array([fr.raw for fr in win], dtype=float)
        tt = np.array([fr.t for fr in win])
        tc = tt - tt.mean()
        s = float(tc @ tc)
        xc = x - x.mean(axis=0)
        slope = (tc @ xc) / s
        resid = xc - np.outer(tc, slope)
        spread = np.sqrt((resid * resid).sum(axis=0) / max(n - 2, 1)) / noise
        drift = np.abs(slope) * (tt[-1] - tt[0]) / noise
        dlim = self.drift_limit * np.sqrt(12.0 / n)
        slim = self._spread_lim(n)
        bad_s = spread > slim
        bad_d = drift > dlim
        still = not (bad_s.any() or bad_d.any())
        reason = ""
        if not still:
            ks = int(np.argmax(spread))
            kd = int(np.argmax(drift / dlim))
            if drift[kd] / dlim >= spread[ks] / slim:
                reason = f"moving: {CHANNELS[kd]} drifts {drift[kd]:.0f}σ per window"
            else:
                reason = f"unsteady: {CHANNELS[ks]} spread {spread[ks]:.1f}σ"
        return self._status(t, True, still, tuple(spread.tolist()), tuple(drift.tolist()), float(dlim), noise, reason)

    def _status(
        self,
        t: float,
        ready: bool,
        still: bool,
        spread: tuple,
        drift: tuple,
        dlim: float,
        noise: np.ndarray | None,
        reason: str,
    ) -> StabilityStatus:
        nz = _EMPTY if noise is None else tuple(float(v) for v in noise)
        return StabilityStatus(
            t, ready, still, spread, drift, dlim, nz, reason, self._armed, self._progress(), self.restarts
        )

    def _end_block(self, st: StabilityStatus) -> None:
        """Add the block that just ended to the noise history, if it looks like pure noise."""
        if self.fixed_noise is not None or len(self._block) < 5:
            return
        x = np.array([fr.raw for fr in self._block], dtype=float)
        t = np.array([fr.t for fr in self._block])
        n = len(x)
        v = np.diff(x, axis=0).var(axis=0, ddof=1) / 2.0
        tc = t - t.mean()
        xc = x - x.mean(axis=0)
        resid = xc - np.outer(tc, (tc @ xc) / (tc @ tc))
        r = (resid * resid).sum(axis=0) / (n - 2)
        # white noise has as much variance about a line as its differences say (ratio ≈ 1);
        # motion, sway and settling put far more in the former
        quiet = np.all(r <= self.quiet_ratio**2 * np.maximum(v, 0.25 * self.min_noise**2))
        mag = np.repeat([np.linalg.norm(x[:, :3].mean(0)), np.linalg.norm(x[:, 3:].mean(0))], 3)
        sane = np.all(np.sqrt(v) <= self.max_noise_rel * np.maximum(mag, 1.0))
        if quiet and sane:
            self._history.append((v, n))
            self._noise = None  # recomputed on the next use

    def _spread_lim(self, n: int) -> float:
        """Spread threshold (σ) for n frames: a χ² quantile, so short windows are not jumpy."""
        lim = self._lim_cache.get(n)
        if lim is None:
            nu = max(n - 2, 1)
            q = float(np.sqrt(chi2_quantile(1.0 - self.false_alarm, nu) / nu))
            lim = self._lim_cache[n] = max(self.spread_limit, self.spread_margin * q)
        return lim

    def _capture_step(self, f: Frame, st: StabilityStatus) -> StabilityStatus:
        if not self._armed:
            return st
        if self._need_motion:
            if st.ready and not st.still:
                self._need_motion = False
            return st
        if not st.still:
            if self._cap_from is not None:
                self._restart(st.reason or "not still")
            return replace(st, progress=self._progress(), restarts=self.restarts, capture=None)
        if self._cap_from is None:
            self._cap_from = f.t
        cap = self._armed_frames()
        if _spans(cap, self.capture_s):
            result = Capture(tuple(cap), st.noise, self.restarts)
            self._armed = False
            self._cap_from = None
            return replace(st, capturing=False, progress=1.0, restarts=self.restarts, capture=result)
        return replace(st, progress=self._progress(), restarts=self.restarts, capture=None)

    def _armed_frames(self) -> list[Frame]:
        t0 = self._cap_from
        return [] if t0 is None else [x for x in self._run if x.t >= t0]

    def _restart(self, why: str) -> None:
        self._cap_from = None
        self.restarts += 1
        self.last_restart_reason = why

    def _progress(self) -> float:
        cap = self._armed_frames()
        n = len(cap)
        if n < 2:
            return 0.0
        return min(1.0, (cap[-1].t - cap[0].t) * n / (n - 1) / self.capture_s)


def _spans(frames: Sequence[Frame], seconds: float) -> bool:
    """Do these frames cover `seconds`, counting each frame's own period?"""
    n = len(frames)
    return n >= 2 and (frames[-1].t - frames[0].t) * n / (n - 1) >= seconds - 1e-9


# -- position check ----------------------------------------------------------------------

Angles = tuple[float, "float | None", "float | None"]


def nominal_angles(raw: Sequence[float] | np.ndarray) -> Angles:
    """(zenith, azimuth, toolface) from raw counts with no calibration: each triad normalised.

    Good to a few degrees (bias and scale errors are a few % of full scale): enough to tell a
    wrong position from a right one. Azimuth and toolface are None near vertical.
    """
    r = np.asarray(raw, float)
    g, b = r[:3], r[3:6]
    inc, az, tf = ang.angles(g / np.linalg.norm(g), b / np.linalg.norm(b))
    return (float(inc), None if np.isnan(az) else float(az), None if np.isnan(tf) else float(tf))


@dataclass(frozen=True)
class PositionCheck:
    """The outcome of comparing a captured attitude with the asked one.

    `errors` are measured − expected (degrees, folded to ±180 for azimuth/toolface; None
    where not checked); `message` says in angles what the operator probably did instead.
    """

    ok: bool
    measured: Angles
    expected: tuple[float, float, float]
    errors: dict[str, float | None]
    problems: tuple[str, ...]
    message: str

    def to_json(self) -> dict:
        """What a session stores of the check (formats.md addition: position `check`)."""

        def r(v: float | None) -> float | None:
            return None if v is None or not math.isfinite(v) else round(float(v), 2)  # strict JSON

        return {
            "ok": self.ok,
            "measured": {
                "zenith_deg": r(self.measured[0]),
                "azimuth_deg": r(self.measured[1]),
                "toolface_deg": r(self.measured[2]),
            },
            "errors_deg": {k: r(v) for k, v in self.errors.items()},
        }


def _asked(asked: Any) -> tuple[float, float, float]:
    if isinstance(asked, Mapping):
        return float(asked["zenith_deg"]), float(asked["azimuth_deg"]), float(asked["toolface_deg"])
    if hasattr(asked, "zenith_deg"):
        return float(asked.zenith_deg), float(asked.azimuth_deg), float(asked.toolface_deg)
    z, a, t = asked
    return float(z), float(a), float(t)


def _looks_like(deg: float) -> str:
    """An operator-sized reading: the nearest 45° step if close to one, else the nearest 5°
    (raw, uncalibrated angles are good to a few degrees; more digits would be noise)."""
    step = 45.0 * round(deg / 45.0)
    v = step if abs(deg - step) <= 7.5 else 5.0 * round(deg / 5.0)
    return f"{v % 360:g}°" if v >= 360 else f"{v:g}°"


def position_check(
    measured: Capture | Sequence[float] | np.ndarray,
    asked: Any,
    *,
    to_angles: Callable[[Sequence[float] | np.ndarray], Angles] = nominal_angles,
    zenith_tol_deg: float = 10.0,
    toolface_tol_deg: float = 15.0,
    azimuth_tol_deg: float = 25.0,
    vertical_deg: float = 5.0,
) -> PositionCheck:
    """Compare a capture (or 6 raw counts, or 3 angles) with the asked attitude.

    `asked`: (zenith, azimuth, toolface), a mapping with `zenith_deg`… keys, or a
    PlannedPosition. `to_angles` turns raw counts into angles (default: uncalibrated).
    Azimuth and toolface are not checked within `vertical_deg` of vertical, where they are
    undefined; their tolerances widen as the tool nears vertical, where raw angles get rough.
    """
    if isinstance(measured, Capture):
        vals: Sequence[float] | np.ndarray = measured.mean_raw
    else:
        vals = measured
    m: tuple[float, float | None, float | None]
    if len(vals) == 3:
        m = (float(vals[0]), None if vals[1] is None else float(vals[1]), None if vals[2] is None else float(vals[2]))
    else:
        m = to_angles(vals)
    z, a, t = _asked(asked)
    problems: list[str] = []
    errors: dict[str, float | None] = {"zenith": m[0] - z, "azimuth": None, "toolface": None}
    if abs(m[0] - z) > zenith_tol_deg:
        problems.append(f"zenith looks like {_looks_like(m[0])}, expected {z:g}°")
    inclined = vertical_deg < z < 180 - vertical_deg and vertical_deg < m[0] < 180 - vertical_deg
    if inclined:
        s = min(np.sin(np.radians(z)), np.sin(np.radians(m[0])))
        for name, val, exp, tol, base in (
            ("toolface", m[2], t, toolface_tol_deg, 3.0),
            ("azimuth", m[1], a, azimuth_tol_deg, 5.0),
        ):
            if val is None:
                continue
            err = float(ang.wrap180(val - exp))
            errors[name] = err
            if abs(err) > min(90.0, max(tol, base / max(s, 1e-3))):
                problems.append(f"{name} looks like {_looks_like(val % 360.0)}, expected {exp % 360.0:g}°")
    if problems:
        message = "; ".join(problems)
    else:
        parts = [f"zenith {m[0]:.1f}°"]
        if inclined and m[1] is not None and m[2] is not None:
            parts += [f"azimuth {m[1]:.0f}°", f"toolface {m[2]:.0f}°"]
        message = "position OK (" + ", ".join(parts) + ")"
    return PositionCheck(not problems, m, (z, a, t), errors, tuple(problems), message)
