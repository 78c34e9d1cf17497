"""Frame sources the wizard can run on, behind the probe layer's FrameSource protocol.

The simulator is the probe layer's (`app.probe.simprobe`): `open_simulator` runs it in its
own thread at real speed for the GUI; tests that turn the clock by hand use its threadless
`SteppedProbeSource`. `StandOperator` is the "move the stand" control: it sends a
simulated probe to the planned attitude with the operator's usual imprecision.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import angles as ang
from ..core.plan import STAGE_VERIFY, PlannedPosition
from ..core.simulate import Bench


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
    """The in-process simulated probe, streaming in its own thread."""
    from ..probe.simprobe import SimulatedProbeSource

    return SimulatedProbeSource(seed=seed, rate_hz=rate_hz)


def open_serial(port: str, baud: int) -> Any:
    """A probe on a serial port (the probe layer's SerialLink), opened now so a wrong port is
    reported at once rather than retried silently."""
    from ..probe.link import SerialLink

    link = SerialLink(port, baud)
    link.open()
    return link
