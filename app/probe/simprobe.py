"""The simulated probe as a live instrument: attitude, motion, settling, sensor noise, faults.

`SimulatedProbe` is the deterministic model (no threads, no clock): each `tick()` is one
frame period and returns the bytes the probe would put on the wire, INC ASCII v1 sentences
built from the truth model of `app.core.simulate` (so every raw count has a known cause).
It holds an attitude with sensor noise, moves to a commanded one along a minimum-jerk path
with hand tremor, then sways and settles for `settle_s`, and injects faults on request.

`SimulatedProbeSource` runs the model in real time in its own thread and parses its bytes
with the real protocol, so the GUI's `--simulator` sees exactly what a cable would deliver,
counters and link states included. `simport.SimPort` serves the same model on a pty or TCP.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from ..core import angles as ang
from ..core.simulate import FieldTruth, ProbeTruth
from .frames import Frame, LinkState
from .protocol import IncAsciiV1, Protocol
from .source import QueuedSource

FAULT_KINDS = ("noise", "bad_checksum", "drop", "stall", "disconnect", "vibration")


@dataclass(frozen=True)
class Fault:
    """A fault to inject. `duration_s` for noise/stall/disconnect/vibration, `count` for
    bad_checksum/drop (frames), `amplitude_deg` for vibration (angular jitter)."""

    kind: str
    duration_s: float = 1.0
    count: int = 5
    amplitude_deg: float = 0.2

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault {self.kind!r} (known: {', '.join(FAULT_KINDS)})")


@dataclass(frozen=True)
class Emission:
    """What one tick put on the wire.

    `seq` is the frame measured in this tick (None during a stall); `valid` says whether
    `data` carries that frame's sentence intact; `disconnect_s` > 0 asks the device to
    vanish for that long (its frames are lost meanwhile).
    """

    t: float
    data: bytes
    seq: int | None
    valid: bool
    disconnect_s: float = 0.0


def _min_jerk(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x))


@dataclass
class _Move:
    t0: float
    c0: np.ndarray
    rotvec: np.ndarray  # c1 = R(rotvec) @ c0, in NED
    duration: float
    c1: np.ndarray
    settle_axis: np.ndarray
    tremor_phase: np.ndarray


class SimulatedProbe:
    """A seeded simulated probe on a stand. Thread-safe: command it while another thread ticks.

    Times are simulation seconds (tick k is at k / rate_hz). Defaults give a human-like move
    (peak 45°/s, at least 1 s), then a 0.8° pendulum sway that decays (viscous damping plus
    friction) and stops exactly `settle_s` later: from `settled_at` on the probe is still.
    """

    def __init__(
        self,
        seed: int = 1,
        rate_hz: float = 20.0,
        *,
        attitude: tuple[float, float, float] = (90.0, 45.0, 0.0),
        truth: ProbeTruth | None = None,
        field: FieldTruth | None = None,
        max_rate_dps: float = 45.0,
        min_move_s: float = 1.0,
        settle_s: float = 2.5,
        settle_amp_deg: float = 0.8,
        settle_hz: float = 1.6,
        tremor_deg: float = 0.3,
        temp0_c: float = 22.0,
        protocol: Protocol | None = None,
    ) -> None:
        if rate_hz <= 0:
            raise ValueError("rate_hz must be positive")
        rng = np.random.default_rng(seed)
        self.seed = seed
        self.truth = truth or ProbeTruth.random(rng, serial=f"{seed % 10000:04d}")
        self.field = field or FieldTruth.random(rng)
        self._rng = np.random.default_rng([seed, 7])  # noise and faults
        self.rate_hz = float(rate_hz)
        self.max_rate_dps = max_rate_dps
        self.min_move_s = min_move_s
        self.settle_s = settle_s
        self.settle_amp_deg = settle_amp_deg
        self.settle_hz = settle_hz
        self.tremor_deg = tremor_deg
        self.temp0_c = temp0_c
        self._encoder = IncAsciiV1()
        self.protocol = protocol or IncAsciiV1()  # for read(): the same parser a port uses
        self._lock = threading.RLock()
        self._k = 0
        self.seq = 0
        self._rest = ang.tool_to_ned(*attitude)
        z0, a0, t0 = attitude
        self._commanded = (float(z0), float(a0), float(t0))
        self._move: _Move | None = None
        self._settled_at = 0.0
        self._noise_until = -1.0
        self._stall_until = -1.0
        self._vib_until = -1.0
        self._vib_amp = 0.0
        self._bad_cs = 0
        self._drop = 0
        self._disconnect_s = 0.0

    # -- commands ------------------------------------------------------------------------

    @property
    def t(self) -> float:
        """Simulation time of the next tick."""
        return self._k / self.rate_hz

    @property
    def commanded(self) -> tuple[float, float, float]:
        """The last commanded (zenith, azimuth, toolface), degrees."""
        return self._commanded

    @property
    def settled_at(self) -> float:
        """Simulation time from which the probe is motionless (end of move + settling)."""
        return self._settled_at

    def is_moving(self, t: float | None = None) -> bool:
        """True while moving or settling at time t (default: now)."""
        return (self.t if t is None else t) < self._settled_at

    def command_attitude(self, zenith_deg: float, azimuth_deg: float, toolface_deg: float) -> float:
        """Start moving to an attitude now; returns the simulation time it will be settled."""
        with self._lock:
            t0 = self.t
            c0 = self._base(t0)
            c1 = ang.tool_to_ned(zenith_deg, azimuth_deg, toolface_deg)
            rv = Rotation.from_matrix(c1 @ c0.T).as_rotvec()
            theta = float(np.degrees(np.linalg.norm(rv)))
            duration = max(self.min_move_s, 1.875 * theta / self.max_rate_dps)
            # a tool on a stand sways like a pendulum: about a horizontal axis
            az = self._rng.uniform(0, 2 * np.pi)
            axis = np.array([np.cos(az), np.sin(az), 0.0])
            self._move = _Move(t0, c0, rv, duration, c1, axis, self._rng.uniform(0, 2 * np.pi, 6))
            self._rest = c1
            self._commanded = (float(zenith_deg), float(azimuth_deg), float(toolface_deg))
            self._settled_at = t0 + duration + self.settle_s
            return self._settled_at

    def inject(self, fault: Fault | str, **params: Any) -> None:
        """Inject a fault from the next tick on: a Fault, or a kind name with Fault's fields."""
        f = Fault(fault, **params) if isinstance(fault, str) else (replace(fault, **params) if params else fault)
        with self._lock:
            t = self.t
            if f.kind == "noise":
                self._noise_until = t + f.duration_s
            elif f.kind == "stall":
                self._stall_until = t + f.duration_s
            elif f.kind == "vibration":
                self._vib_until = t + f.duration_s
                self._vib_amp = f.amplitude_deg
                self._settled_at = max(self._settled_at, self._vib_until)
            elif f.kind == "bad_checksum":
                self._bad_cs += int(f.count)
            elif f.kind == "drop":
                self._drop += int(f.count)
            elif f.kind == "disconnect":
                self._disconnect_s = f.duration_s

    # -- the physics ---------------------------------------------------------------------

    def _base(self, t: float) -> np.ndarray:
        """Attitude along the commanded path, without sway or tremor."""
        m = self._move
        if m is None or t >= m.t0 + m.duration:
            return self._rest
        s = _min_jerk((t - m.t0) / m.duration)
        return Rotation.from_rotvec(s * m.rotvec).as_matrix() @ m.c0

    def attitude_at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """True tool→NED rotation at time t and the extra specific force (tool frame, g units)."""
        c = self._base(t)
        extra = np.zeros(3)
        m = self._move
        jitter = np.zeros(3)
        if m is not None:
            dt = t - m.t0
            if 0 <= dt < m.duration:  # hand tremor and the push of the hand
                ph = m.tremor_phase
                w = np.sin(2 * np.pi * np.array([4.1, 5.3, 6.7]) * dt + ph[:3])
                jitter += np.radians(self.tremor_deg) * w * np.sin(np.pi * dt / m.duration)
                extra += 0.01 * np.sin(2 * np.pi * np.array([3.1, 4.7, 2.3]) * dt + ph[3:])
            elif m.duration <= dt < m.duration + self.settle_s:  # sway on arrival, decaying
                u = dt - m.duration
                # viscous decay plus friction that stops it exactly at settle_s
                k = np.exp(-3.0 * u / self.settle_s) - np.exp(-3.0)
                env = np.radians(self.settle_amp_deg) * k / (1 - np.exp(-3.0))
                amp = env * np.sin(2 * np.pi * self.settle_hz * u)
                jitter += amp * m.settle_axis
        if t < self._vib_until:
            w = self._rng.normal(size=3)
            jitter += np.radians(self._vib_amp) * w
            extra += 0.005 * self._rng.normal(size=3)
        if jitter.any():
            c = Rotation.from_rotvec(jitter).as_matrix() @ c
        return c, extra

    def temperature(self, t: float) -> float:
        return self.temp0_c + 1.5 * (1 - np.exp(-t / 1800.0)) + float(self._rng.normal(0, 0.02))

    def measure(self, t: float) -> tuple[tuple[int, ...], float]:
        """Raw counts (6) and board temperature at time t."""
        c, extra = self.attitude_at(t)
        g = c.T @ np.array([0.0, 0.0, 1.0]) + extra
        b = c.T @ self.field.b_ned(t)
        temp = self.temperature(t)
        raw = self.truth.frames(g[None], b[None], np.array([temp]), self._rng)[0]
        return tuple(int(v) for v in raw), round(temp, 2)

    # -- the wire ------------------------------------------------------------------------

    def tick(self) -> Emission:
        """Advance one frame period and return what the probe sends in it."""
        with self._lock:
            t = self.t
            self._k += 1
            if self._disconnect_s > 0:
                d, self._disconnect_s = self._disconnect_s, 0.0
                seq = self.seq
                self.seq = (seq + 1) % 65536
                return Emission(t, b"", seq, False, disconnect_s=d)
            if t < self._stall_until:
                return Emission(t, b"", None, False)
            raw, temp = self.measure(t)
            seq = self.seq
            self.seq = (seq + 1) % 65536
            if self._drop > 0:
                self._drop -= 1
                return Emission(t, b"", seq, False)
            s = self._encoder.encode(seq, raw, temp)
            valid = True
            if self._bad_cs > 0:
                self._bad_cs -= 1
                s = s[:-4] + b"%02X\r\n" % (int(s[-4:-2], 16) ^ 0x5A)
                valid = False
            if t < self._noise_until:
                s, valid = self._noisy(s, valid)
            return Emission(t, s, seq, valid)

    def _noisy(self, s: bytes, valid: bool) -> tuple[bytes, bool]:
        """Line noise: garbage between sentences (sometimes over-long), corrupted bytes."""
        rng = self._rng
        garbage = bytes(rng.integers(0, 256, int(rng.integers(0, 16))).astype(np.uint8))
        if rng.random() < 0.03:
            garbage += bytes(rng.integers(32, 127, 400).astype(np.uint8))  # an over-long run
        if rng.random() < 0.3:
            i = int(rng.integers(1, len(s) - 5))
            b = bytearray(s)
            b[i] = (b[i] + int(rng.integers(1, 256))) % 256
            s = bytes(b)
            valid = False
        return garbage + s, valid

    def advance(self, seconds: float) -> list[Emission]:
        """Tick for `seconds` of simulation time."""
        n = int(round(seconds * self.rate_hz))
        return [self.tick() for _ in range(n)]

    def read(self, seconds: float) -> list[Frame]:
        """Frames of the next `seconds`, parsed by `self.protocol`, stamped with simulation time.

        The synchronous form for tests and headless use: deterministic, no threads.
        """
        out: list[Frame] = []
        for e in self.advance(seconds):
            if e.data:
                out.extend(self.protocol.feed(e.data, e.t))
        return out


class Ticker:
    """Runs a SimulatedProbe's ticks on the wall clock in a thread; `emit` handles each one."""

    def __init__(
        self, probe: SimulatedProbe, emit: Callable[[Emission], None], stop: threading.Event, speed: float = 1.0
    ) -> None:
        self.probe = probe
        self.emit = emit
        self.stop = stop
        self.period = 1.0 / (probe.rate_hz * speed)

    def run(self) -> None:
        start = time.monotonic()
        k = 0
        while not self.stop.is_set():
            due = start + k * self.period
            now = time.monotonic()
            if due > now:
                if self.stop.wait(due - now):
                    break
            elif now - due > 0.5:  # the machine stalled us: resume the rate, not a burst
                start, k = now, 0
            self.emit(self.probe.tick())
            k += 1


class SimulatedProbeSource(QueuedSource):
    """The simulated probe as an in-process FrameSource (for `inclical gui --simulator`).

    Bytes go through the real protocol, so counters see injected faults; states follow the
    faults too (a stall → STALLED after `stall_timeout`, a disconnect → DISCONNECTED,
    RECONNECTING, then CONNECTING/STREAMING). Frame.t is `time.monotonic()` at delivery.
    """

    thread_name = "probe-sim"

    def __init__(
        self,
        probe: SimulatedProbe | None = None,
        *,
        seed: int = 1,
        rate_hz: float = 20.0,
        speed: float = 1.0,
        stall_timeout: float = 1.0,
        protocol: Protocol | None = None,
        queue_max: int = 100_000,
        notify: Callable[[], None] | None = None,
    ) -> None:
        super().__init__(queue_max=queue_max, notify=notify)
        self.probe = probe or SimulatedProbe(seed, rate_hz)
        self.protocol = protocol or IncAsciiV1()
        self.speed = speed
        self.stall_timeout = stall_timeout
        self.disconnects = 0
        self._down_until = 0.0
        self._last_frame = 0.0

    @property
    def probe_serial(self) -> str:
        """The serial of the probe on the link: the simulator knows its own (INC ASCII v1 on a
        port carries none), so the wizard can tell another probe from the session's."""
        return self.probe.truth.serial

    def command_attitude(self, zenith_deg: float, azimuth_deg: float, toolface_deg: float) -> float:
        """Move the probe (see SimulatedProbe.command_attitude); returns the settle sim time."""
        return self.probe.command_attitude(zenith_deg, azimuth_deg, toolface_deg)

    def inject(self, fault: Fault | str, **params: float) -> None:
        """Inject a fault (see SimulatedProbe.inject)."""
        self.probe.inject(fault, **params)

    def stats(self) -> dict:
        """The counters SerialLink gives, but the count of ports reopened (the simulator has no port)."""
        return self._link_stats(self.protocol.counters.snapshot(time.monotonic()), disconnects=self.disconnects)

    def _run(self) -> None:
        self._last_frame = time.monotonic()
        Ticker(self.probe, self._emit, self._stop, self.speed).run()

    def _emit(self, e: Emission) -> None:
        now = time.monotonic()
        if e.disconnect_s > 0:
            self.disconnects += 1
            self.last_error = "simulated disconnect"
            self._set_state(LinkState.DISCONNECTED, self.last_error)
            self._down_until = now + e.disconnect_s / self.speed
            self.protocol.reset()
            self._set_state(LinkState.RECONNECTING, self.last_error)
            return
        if now < self._down_until:
            return
        if self._state is LinkState.RECONNECTING:
            self._set_state(LinkState.CONNECTING)
            self._last_frame = now
        frames = self.protocol.feed(e.data, now) if e.data else []
        if frames:
            self._put(frames)
            self._last_frame = now
            self._set_state(LinkState.STREAMING)
        elif now - self._last_frame > self.stall_timeout and self._state in (LinkState.STREAMING, LinkState.CONNECTING):
            self._set_state(LinkState.STALLED, f"no frame for {self.stall_timeout:g} s")


class SteppedProbeSource:
    """The simulated probe as a FrameSource without a thread, on the caller's clock.

    Each `poll()` ticks the model up to `clock()` and parses its bytes with the real
    protocol; frames carry simulation time. For tests that turn the clock by hand (and run
    simulated minutes in a second). `pull_cable`/`plug_cable` take the link down and up:
    what the probe sends meanwhile is lost, as on a real cable.
    """

    def __init__(
        self,
        probe: SimulatedProbe | None = None,
        *,
        seed: int = 1,
        rate_hz: float = 20.0,
        clock: Callable[[], float] = time.monotonic,
        protocol: Protocol | None = None,
    ) -> None:
        self.probe = probe or SimulatedProbe(seed, rate_hz)
        self.protocol = protocol or IncAsciiV1()
        self._clock = clock
        self._t0 = 0.0
        self._cable = True
        self._state = LinkState.CLOSED

    def start(self) -> None:
        self._t0 = self._clock() - self.probe.t
        self._state = LinkState.STREAMING if self._cable else LinkState.DISCONNECTED

    def stop(self) -> None:
        self._state = LinkState.CLOSED

    @property
    def state(self) -> LinkState:
        return self._state

    def poll(self, max_frames: int | None = None) -> list[Frame]:
        if self._state is LinkState.CLOSED:
            return []
        due = self._clock() - self._t0
        out: list[Frame] = []
        while self.probe.t < due and (max_frames is None or len(out) < max_frames):
            e = self.probe.tick()
            if self._cable and e.data:
                out.extend(self.protocol.feed(e.data, e.t))
        return out

    def stats(self) -> dict:
        s = self.protocol.counters.snapshot()
        s.update(state=self._state.value)
        return s

    @property
    def probe_serial(self) -> str:
        """The serial of the simulated probe (see SimulatedProbeSource.probe_serial)."""
        return self.probe.truth.serial

    def command_attitude(self, zenith_deg: float, azimuth_deg: float, toolface_deg: float) -> float:
        """Move the probe (see SimulatedProbe.command_attitude); returns the settle sim time."""
        return self.probe.command_attitude(zenith_deg, azimuth_deg, toolface_deg)

    def pull_cable(self) -> None:
        self._cable = False
        if self._state is not LinkState.CLOSED:
            self._state = LinkState.DISCONNECTED

    def plug_cable(self) -> None:
        self._cable = True
        self.protocol.reset()
        if self._state is not LinkState.CLOSED:
            self._state = LinkState.STREAMING
