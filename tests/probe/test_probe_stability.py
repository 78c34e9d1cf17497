"""Still detection on simulated motion → settle → still sequences, and the position check."""

from __future__ import annotations

import numpy as np
import pytest

from app.core.plan import stage1_position
from app.probe.frames import Frame
from app.probe.simprobe import SimulatedProbe
from app.probe.stability import Capture, StabilityDetector, nominal_angles, position_check


def run_until_capture(p: SimulatedProbe, d: StabilityDetector, until: float, step: float | None = None):
    """Feed the detector frame by frame until a capture completes or sim time `until`."""
    step = step or 1.0 / p.rate_hz
    statuses = []
    while p.t < until:
        st = d.feed(p.read(step))
        statuses.append(st)
        if st.capture is not None:
            return st.capture, statuses
    return None, statuses


@pytest.mark.parametrize("rate", [10.0, 20.0, 50.0])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_captures_only_when_still_and_never_within_the_settling_time(seed, rate):
    p = SimulatedProbe(seed, rate)
    d = StabilityDetector(window_s=1.0, capture_s=2.0)
    d.feed(p.read(4.0))
    rng = np.random.default_rng(seed)
    for _ in range(4):
        target = (rng.uniform(5, 175), rng.uniform(0, 360), rng.uniform(0, 360))
        settled = p.command_attitude(*target)
        d.start_capture(require_motion=True)
        cap, statuses = run_until_capture(p, d, settled + 8.0)
        assert cap is not None, statuses[-1].reason
        assert cap.t_start >= settled  # nothing of the move or the sway in it
        assert all(not p.is_moving(f.t) for f in cap.frames)
        span = (cap.t_end - cap.t_start) * len(cap.frames) / (len(cap.frames) - 1)
        assert span == pytest.approx(2.0, abs=1.0 / rate)
        assert any(not s.still for s in statuses)  # it did see the motion
        assert position_check(cap, target).ok


def test_the_noise_is_estimated_not_configured():
    p = SimulatedProbe(7, 20.0)
    d = StabilityDetector()
    assert d.noise is None
    d.feed(p.read(2.5))
    assert d.noise is not None
    for _ in range(3):  # motion in between does not spoil it
        p.command_attitude(*np.random.default_rng(1).uniform((5, 0, 0), (175, 360, 360)))
        d.feed(p.read(10.0))
    truth = np.array([p.truth.accel.noise_counts] * 3 + [p.truth.mag.noise_counts] * 3)
    assert np.all(np.abs(d.noise / truth - 1) < 0.25), d.noise


def test_a_noisier_probe_gets_a_larger_estimate_and_is_still_judged_still():
    p = SimulatedProbe(7, 20.0)
    p.truth.accel.noise_counts *= 4
    p.truth.mag.noise_counts *= 4
    d = StabilityDetector()
    st = d.feed(p.read(5.0))
    assert d.noise[:3].mean() == pytest.approx(12.0, rel=0.3)
    assert st.still


def test_vibration_during_a_capture_restarts_it():
    p = SimulatedProbe(4, 20.0)
    d = StabilityDetector(capture_s=2.0)
    d.feed(p.read(4.0))
    d.start_capture()
    d.feed(p.read(1.0))
    assert d.status.progress > 0.3 and d.status.capture is None
    p.inject("vibration", duration_s=0.5, amplitude_deg=0.1)
    st = d.feed(p.read(0.5))
    assert st.restarts >= 1
    assert d.last_restart_reason.startswith(("unsteady", "moving"))
    assert not st.still
    cap, _ = run_until_capture(p, d, p.t + 8.0)
    assert cap is not None and cap.restarts >= 1
    assert cap.t_start >= p.settled_at  # after the vibration ended


def test_motion_during_a_capture_restarts_it_and_motion_is_named():
    p = SimulatedProbe(4, 20.0)
    d = StabilityDetector()
    d.feed(p.read(4.0))
    d.start_capture()
    d.feed(p.read(1.0))
    p.command_attitude(80.0, 45.0, 30.0)
    st = d.feed(p.read(1.0))
    assert not st.still and st.restarts == 1 and st.progress == 0.0
    assert st.reason.startswith(("moving", "unsteady"))


def test_require_motion_does_not_capture_the_old_position_again():
    p = SimulatedProbe(5, 20.0)
    d = StabilityDetector()
    d.feed(p.read(4.0))
    d.start_capture(require_motion=True)
    cap, _ = run_until_capture(p, d, p.t + 6.0)
    assert cap is None  # still, but never moved
    settled = p.command_attitude(45.0, 90.0, 180.0)
    cap, _ = run_until_capture(p, d, settled + 8.0)
    assert cap is not None and cap.t_start >= settled


def test_a_gap_in_the_stream_restarts_the_capture():
    p = SimulatedProbe(5, 20.0)
    d = StabilityDetector()
    d.feed(p.read(4.0))
    d.start_capture()
    d.feed(p.read(1.0))
    p.inject("stall", duration_s=1.0)
    d.feed(p.read(1.0))
    st = d.feed(p.read(0.1))
    assert st.restarts == 1 and "gap" in d.last_restart_reason


def test_fixed_noise_and_readiness():
    d = StabilityDetector(noise=[3, 3, 3, 4, 4, 4])
    st = d.feed([Frame(k, (100, 200, 16000, 5000, 0, 19000), 20.0, k / 20) for k in range(30)])
    assert st.ready and st.still and st.noise == (3, 3, 3, 4, 4, 4)
    ramp = [Frame(k, (100 + 20 * k, 200, 16000, 5000, 0, 19000), 20.0, 2 + k / 20) for k in range(30)]
    st = d.feed(ramp)
    assert not st.still and st.reason.startswith("moving: ax")


def test_capture_samples_are_in_session_column_order():
    frames = tuple(Frame(k, (k, 2, 3, 4, 5, 6), 20.5, 10 + k / 10) for k in range(3))
    c = Capture(frames, (1.0,) * 6, 0)
    s = c.samples(t0=10.0)
    assert s.shape == (3, 8)
    assert s[2].tolist() == pytest.approx([2, 2, 3, 4, 5, 6, 20.5, 0.2])
    assert c.mean_raw.tolist() == pytest.approx([1, 2, 3, 4, 5, 6])


# -- position check ------------------------------------------------------------------------


def captured_mean(attitude, seed=6) -> np.ndarray:
    p = SimulatedProbe(seed, 20.0, attitude=attitude)
    return np.mean([f.raw for f in p.read(2.0)], axis=0)


def test_position_check_says_what_the_operator_did_instead():
    asked = stage1_position(1, 2)  # zenith 90, toolface mark 90°
    wrong = captured_mean((asked.zenith_deg, asked.azimuth_deg, 180.0))
    r = position_check(wrong, asked)
    assert not r.ok
    assert r.message == "toolface looks like 180°, expected 90°"
    assert position_check(captured_mean((asked.zenith_deg, asked.azimuth_deg, 92.0)), asked).ok


def test_position_check_reports_each_wrong_angle():
    r = position_check(captured_mean((120.0, 225.0, 90.0)), (60.0, 45.0, 90.0))
    assert "zenith looks like 120°, expected 60°" in r.problems
    assert "azimuth looks like 225°, expected 45°" in r.problems
    assert not any(p.startswith("toolface") for p in r.problems)
    assert r.errors["zenith"] == pytest.approx(60.0, abs=4.0)


def test_position_check_near_vertical_checks_only_the_zenith():
    r = position_check(
        captured_mean((2.0, 300.0, 200.0)), {"zenith_deg": 0.0, "azimuth_deg": 45.0, "toolface_deg": 90.0}
    )
    assert r.ok and r.errors["toolface"] is None and r.errors["azimuth"] is None
    r = position_check(captured_mean((30.0, 45.0, 90.0)), (0.0, 45.0, 90.0))
    assert r.problems == ("zenith looks like 30°, expected 0°",)


def test_position_check_takes_angles_or_a_custom_transform():
    assert position_check((60.0, 44.0, 91.0), (60, 45, 90)).ok
    calls = []

    def to_angles(raw):
        calls.append(raw)
        return nominal_angles(raw)

    assert position_check(captured_mean((60.0, 45.0, 90.0)), (60, 45, 90), to_angles=to_angles).ok
    assert len(calls) == 1


@pytest.mark.parametrize("nu", [1, 2, 5, 18, 98])
@pytest.mark.parametrize("p", [0.5, 0.99, 1 - 1e-4, 1 - 1e-7])
def test_chi2_quantile_is_scipy_stats_own(nu, p):
    from scipy.stats import chi2

    from app.probe.stability import chi2_quantile

    assert chi2_quantile(p, nu) == pytest.approx(chi2.ppf(p, nu), rel=1e-10)
