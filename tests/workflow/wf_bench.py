"""Test helpers: a controller on a simulated probe whose clock the test turns by hand."""

from __future__ import annotations

from app.core.plan import STAGE_VERIFY
from app.workflow.controller import SessionDetails, WorkflowController
from app.workflow.sources import BenchSource, StandOperator


class Bench:
    """A controller on a simulated probe whose clock the test turns by hand."""

    def __init__(self, ctl: WorkflowController, src: BenchSource, clock: list[float]) -> None:
        self.ctl = ctl
        self.src = src
        self.clock = clock
        self.operator = StandOperator(src, seed=11)

    def run(self, seconds: float, dt: float = 0.05) -> None:
        for _ in range(int(round(seconds / dt))):
            self.clock[0] += dt
            self.ctl.drain()

    def set_and_settle(self, pid: str | None = None) -> None:
        """Move the stand to the current (or given) position and wait until the window is still."""
        p = self.ctl.current if pid is None else self.ctl.planned(pid)
        q = self.operator.move_to(p)
        if q is not None and p.stage == STAGE_VERIFY:
            self.ctl.set_quadrant(q)
        self.run(self.src.move_s + self.ctl.detector.config.settle_s + 0.3)


def details(**kw) -> SessionDetails:
    d = SessionDetails(probe_model="SIM-33", probe_serial="0001", operator="Test operator", site_name="Lab",
                       latitude_deg=56.86, longitude_deg=35.9, dip_deg=None)
    for k, v in kw.items():
        setattr(d, k, v)
    return d


