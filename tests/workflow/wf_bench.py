"""Test helpers: a controller on the simulated probe whose clock the test turns by hand, and
a captured session to start from instead of walking the plan."""

from __future__ import annotations

from pathlib import Path

from app.core.plan import STAGE_VERIFY
from app.core.session import write_session
from app.core.simulate import simulate_session
from app.probe.simprobe import SteppedProbeSource
from app.workflow.controller import WorkflowController
from app.workflow.details import SessionDetails
from app.workflow.sources import StandOperator


class Bench:
    """A controller on a simulated probe whose clock the test turns by hand."""

    def __init__(self, ctl: WorkflowController, src: SteppedProbeSource, clock: list[float]) -> None:
        self.ctl = ctl
        self.src = src
        self.clock = clock
        self.operator = StandOperator(src, seed=11)

    def run(self, seconds: float, dt: float = 0.05) -> None:
        for _ in range(int(round(seconds / dt))):
            self.clock[0] += dt
            self.ctl.drain()

    def settle(self) -> None:
        """Wait until the probe has stopped swaying and a whole still window has passed."""
        rest = max(0.0, self.src.probe.settled_at - self.src.probe.t)
        self.run(rest + self.ctl.detector.config.settle_s + 0.3)

    def set_and_settle(self, pid: str | None = None) -> None:
        """Move the stand to the current (or given) position and wait until the window is still."""
        p = self.ctl.current if pid is None else self.ctl.planned(pid)
        q = self.operator.move_to(p)
        if q is not None and p.stage == STAGE_VERIFY:
            self.ctl.set_quadrant(q)
        self.settle()


def details(**kw) -> SessionDetails:
    d = SessionDetails(
        probe_model="SIM-33",
        probe_serial="0001",
        operator="Test operator",
        site_name="Lab",
        latitude_deg=56.86,
        longitude_deg=35.9,
        dip_deg=None,
    )
    for k, v in kw.items():
        setattr(d, k, v)
    return d


def captured_session(path: Path, seed: int = 1, verification: bool = True) -> Path:
    """A session file with every position captured (the simulated probe and stand): what a
    test that is about solving, results or export starts from."""
    session, _truth = simulate_session(seed, verification=verification)
    write_session(session, path)
    return path
