"""Workflow tests run without a display; the root conftest fails a test that leaves a thread."""

from __future__ import annotations

import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from wf_bench import Bench, details  # noqa: E402

from app.probe.simprobe import SteppedProbeSource  # noqa: E402
from app.workflow.controller import WorkflowController  # noqa: E402


@pytest.fixture
def bench(qapp, tmp_path: Path):
    clock = [0.0]
    src = SteppedProbeSource(seed=3, rate_hz=20.0, clock=lambda: clock[0])
    ctl = WorkflowController()
    ctl.attach_source(src, timer=False)
    ctl.connection_done()
    b = Bench(ctl, src, clock)
    # the session is for the probe on the link (the operator enters its serial)
    ctl.new_session(
        details(dip_deg=src.probe.field.dip_deg, probe_serial=src.probe_serial), tmp_path / "s.session.json"
    )
    b.run(3.0)  # the probe rests on the stand while the operator reads the first prompt
    yield b
    ctl.shutdown()
