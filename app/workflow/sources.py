"""Frame sources the wizard can run on, behind the probe layer's FrameSource protocol.

`open_simulator` prefers the probe layer's in-process SimulatedProbeSource; `BenchSource`
is this package's own small stand-in (no threads: it makes the frames that are due at
each poll), used when the probe layer's is absent and by tests that need simulated time
to run faster than the clock. `StandOperator` is the "move the stand" control: it sends
a simulated probe to the planned attitude with the operator's usual imprecision.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import angles as ang
from ..core.plan import STAGE_VERIFY, PlannedPosition
from ..core.simulate import Bench
from ..probe.frames import Frame, LinkState


class BenchSource:
    """A simulated probe on the bench, polled like a link; `time_scale` > 1 runs faster."""

    def __init__(self, seed: int = 1, rate_hz: float = 50.0, time_scale: float = 1.0,
                 move_s: float = 1.5, clock: Callable[[], float] = time.monotonic) -> None:
        self.bench = Bench.random(seed)
        self.rate_hz = rate_hz
        self.time_scale = time_scale
        self.move_s = move_s
        self._clock = clock
        self._state = LinkState.CLOSED
        self._t = 0.0          # simulated time of the next frame
        self._wall0 = 0.0
        self._seq = 0
        self._from = ang.tool_to_ned(90.0, 0.0, 0.0)
        self._to = self._from
        self._move_t0 = -1e9
        self._cable = True
        self.attitude_deg = (90.0, 0.0, 0.0)

    # FrameSource -------------------------------------------------------------
    def start(self) -> None:
        self._wall0 = self._clock() - self._t / self.time_scale
        self._state = LinkState.STREAMING if self._cable else LinkState.DISCONNECTED

    def stop(self) -> None:
        self._state = LinkState.CLOSED

    @property
    def state(self) -> LinkState:
        return self._state

    def poll(self, max_frames: int | None = None) -> list[Frame]:
        if self._state == LinkState.CLOSED:
            return []
        now = (self._clock() - self._wall0) * self.time_scale
        n = int((now - self._t) * self.rate_hz)
        if n <= 0:
            return []
        if max_frames is not None:
            n = min(n, max_frames)
        ts = self._t + np.arange(n) / self.rate_hz
        self._t = ts[-1] + 1.0 / self.rate_hz
        if not self._cable:
            return []  # frames the probe sends while unplugged are lost on the wire
        return self._frames(ts)

    # simulation controls -----------------------------------------------------
    def command_attitude(self, zenith: float, azimuth: float, toolface: float) -> None:
        """Move the probe (over move_s seconds) to a true attitude, magnetic azimuth."""
        self._from = self._attitude_at(self._t)
        self._to = ang.tool_to_ned(zenith, azimuth, toolface)
        self._move_t0 = self._t
        self.attitude_deg = (zenith, azimuth, toolface)

    def pull_cable(self) -> None:
        self._cable = False
        if self._state != LinkState.CLOSED:
            self._state = LinkState.DISCONNECTED

    def plug_cable(self) -> None:
        self._cable = True
        if self._state != LinkState.CLOSED:
            self._state = LinkState.STREAMING

    def _attitude_at(self, t: float) -> np.ndarray:
        u = (t - self._move_t0) / self.move_s
        if u >= 1.0:
            return self._to
        u = max(0.0, u)
        m = (1 - u) * self._from + u * self._to    # blend, then re-orthonormalise
        q, r = np.linalg.qr(m)
        return q * np.sign(np.diag(r))

    def _frames(self, ts: np.ndarray) -> list[Frame]:
        b = self.bench
        cs = np.array([self._attitude_at(t) for t in ts])
        g = np.einsum("nji,j->ni", cs, np.array([0.0, 0.0, 1.0]))
        bf = np.einsum("nji,nj->ni", cs, b.field.b_ned(ts))
        temp = b.temperature(ts) + b.rng.normal(0, 0.02, len(ts))
        raw = b.probe.frames(g, bf, temp, b.rng).astype(int)
        out = []
        for k in range(len(ts)):
            out.append(Frame(seq=self._seq, raw=tuple(int(v) for v in raw[k]),  # type: ignore[arg-type]
                             temp_c=round(float(temp[k]), 2), t=float(ts[k])))
            self._seq = (self._seq + 1) % 65536
        return out


class StandOperator:
    """The "move the stand" control: set a planned position as a real operator would."""

    def __init__(self, source: Any, bench: Bench | None = None, seed: int = 7) -> None:
        self.source = source
        self.bench = bench if bench is not None else getattr(source, "bench", None) or Bench.random(seed)
        self.rng = np.random.default_rng(seed)

    def move_to(self, p: PlannedPosition) -> float | None:
        """Command the probe to the position; returns the quadrant reading for verification ones."""
        c, _limb = self.bench.stand.attitude(p, self.rng)
        down = np.array([0.0, 0.0, 1.0])
        g = c.T @ down
        zen = float(ang.inclination(g))
        tf = float(ang.toolface(g))
        az = float(np.degrees(np.arctan2(c[1, 2], c[0, 2])) % 360.0)
        self.source.command_attitude(zen, az, tf)
        if p.stage == STAGE_VERIFY:
            return round(zen + float(self.rng.normal(0, self.bench.stand.quadrant_noise_deg)), 2)
        return None


def open_simulator(seed: int = 1, rate_hz: float = 50.0) -> Any:
    """The in-process simulated probe: the probe layer's if present, else BenchSource."""
    try:
        from ..probe.simprobe import SimulatedProbeSource  # type: ignore[import-not-found]
    except ImportError:
        return BenchSource(seed=seed, rate_hz=rate_hz)
    return SimulatedProbeSource(seed=seed, rate_hz=rate_hz)


def open_serial(port: str, baud: int) -> Any:
    """A probe on a serial port (the probe layer's SerialLink), opened now so a wrong port is
    reported at once rather than retried silently."""
    from ..probe.link import SerialLink

    link = SerialLink(port, baud)
    link.open()
    return link
