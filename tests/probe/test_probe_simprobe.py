"""The simulated probe: attitude, motion, faults, and its in-process FrameSource."""

from __future__ import annotations

import numpy as np
import pytest
from probe_helpers import Drain, wait_for

from app.core import angles as ang
from app.probe.frames import Frame, LinkState
from app.probe.simprobe import Fault, SimulatedProbe, SimulatedProbeSource
from app.probe.stability import nominal_angles


def mean_angles(frames: list[Frame]) -> tuple:
    return nominal_angles(np.mean([f.raw for f in frames], axis=0))


def test_same_seed_same_stream_different_seed_different_probe():
    a, b, c = SimulatedProbe(4), SimulatedProbe(4), SimulatedProbe(5)
    assert [e.data for e in a.advance(1.0)] == [e.data for e in b.advance(1.0)]
    assert a.truth.accel.bias.tolist() != c.truth.accel.bias.tolist()


def test_holds_its_attitude_with_sensor_noise():
    p = SimulatedProbe(1, 20.0, attitude=(60.0, 30.0, 45.0))
    frames = p.read(3.0)
    assert len(frames) == 60
    x = np.array([f.raw for f in frames], float)
    sd = x.std(axis=0)
    assert np.all(sd > 1.0) and np.all(sd < 8.0)  # noise of a few counts, no motion
    inc, az, tf = mean_angles(frames)
    assert inc == pytest.approx(60.0, abs=3.0)  # uncalibrated: a few degrees
    assert float(ang.wrap180(tf - 45.0)) == pytest.approx(0.0, abs=4.0)
    assert float(ang.wrap180(az - 30.0)) == pytest.approx(0.0, abs=8.0)


def test_moves_smoothly_to_a_commanded_attitude_and_settles():
    p = SimulatedProbe(2, 50.0, attitude=(90.0, 45.0, 0.0))
    p.read(1.0)
    settled = p.command_attitude(30.0, 200.0, 270.0)
    assert settled > p.t + p.settle_s
    assert p.is_moving()
    during = p.read(settled - p.t + 0.02)
    g = np.array([f.raw[:3] for f in during], float)
    step = np.degrees(
        np.arccos(
            np.clip(np.sum(g[1:] * g[:-1], 1) / np.linalg.norm(g[1:], axis=1) / np.linalg.norm(g[:-1], axis=1), -1, 1)
        )
    )
    assert step.max() < 3.0  # per 20 ms: no jumps, a hand's speed
    assert not p.is_moving()
    after = p.read(2.0)
    inc, az, tf = mean_angles(after)
    assert inc == pytest.approx(30.0, abs=3.0)
    assert float(ang.wrap180(tf - 270.0)) == pytest.approx(0.0, abs=6.0)
    assert np.array([f.raw for f in after], float).std(axis=0).max() < 8.0


def test_drop_and_bad_checksum_faults_show_in_the_counters():
    p = SimulatedProbe(3, 20.0)
    p.read(0.5)
    p.inject("drop", count=4)
    p.inject(Fault("bad_checksum", count=3))
    frames = p.read(1.0)
    c = p.protocol.counters
    assert c.lost == 4 + 3  # rejected frames also leave gaps in the sequence
    assert c.rejected["checksum"] == 3
    assert len(frames) == 20 - 7


def test_noise_burst_rejects_sentences_but_keeps_the_intact_ones():
    p = SimulatedProbe(3, 50.0)
    p.inject("noise", duration_s=2.0)
    em = p.advance(2.0)
    frames = []
    for e in em:
        frames += p.protocol.feed(e.data, e.t)
    assert [f.seq for f in frames] == [e.seq for e in em if e.valid]
    assert p.protocol.counters.rejected_total > 0
    assert sum(not e.valid for e in em) > 0


def test_stall_sends_nothing_and_keeps_the_sequence():
    p = SimulatedProbe(3, 20.0)
    p.read(0.5)
    p.inject("stall", duration_s=1.0)
    assert p.read(1.0) == []
    after = p.read(0.5)
    assert after and p.protocol.counters.lost == 0


def test_vibration_makes_the_signal_unsteady():
    p = SimulatedProbe(3, 50.0)
    quiet = np.array([f.raw for f in p.read(1.0)], float).std(axis=0)
    p.inject("vibration", duration_s=1.0, amplitude_deg=0.3)
    shaken = np.array([f.raw for f in p.read(1.0)], float).std(axis=0)
    assert shaken[:3].max() > 5 * quiet[:3].max()
    assert p.is_moving(p.t - 0.5)


def test_unknown_fault_is_refused():
    with pytest.raises(ValueError, match="unknown fault"):
        SimulatedProbe(1).inject("meteor")


def test_in_process_source_streams_and_follows_faults():
    src = SimulatedProbeSource(seed=1, rate_hz=50.0, stall_timeout=0.2)
    src.start()
    try:
        d = Drain(src)
        assert wait_for(lambda: len(d.frames) >= 10, poll=d)
        assert src.state is LinkState.STREAMING
        src.inject("stall", duration_s=0.6)
        assert wait_for(lambda: src.state is LinkState.STALLED, poll=d)
        assert wait_for(lambda: src.state is LinkState.STREAMING, poll=d)
        src.inject("disconnect", duration_s=0.3)
        assert wait_for(lambda: src.disconnects == 1, poll=d)
        assert wait_for(lambda: src.state is LinkState.STREAMING, poll=d)
        states = [s for _, s in src.state_changes]
        assert LinkState.DISCONNECTED in states and LinkState.RECONNECTING in states
        settled = src.command_attitude(10.0, 90.0, 0.0)
        assert settled > src.probe.t
        assert src.stats()["frames"] == len(d.frames) + src.pending()
    finally:
        src.stop()
    assert src.state is LinkState.CLOSED
