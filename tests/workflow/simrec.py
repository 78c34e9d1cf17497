"""Test helper: a recording (*.inclrec) of a simulated operator walking the plan.

The probe is the probe layer's SimulatedProbe (the model `inclical probe-sim` serves),
ticked deterministically without a clock; its bytes are written with the probe layer's
RecordingWriter, so the file is what `inclical record` makes of `inclical probe-sim`.
The operator sets each planned position with the usual imprecision (StandOperator) and
holds it still for `hold_s` after the probe settles; with `events=True` a capture event
is written in the middle of each hold, as the workstation's recorder would.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from app.core import angles as ang
from app.core.plan import PlannedPosition, calibration_plan
from app.core.simulate import Bench, OperatorSlip
from app.probe.recording import RecordingWriter
from app.probe.simprobe import SimulatedProbe
from app.workflow.sources import StandOperator


def make_recording(
    path: Path,
    seed: int = 5,
    *,
    positions: list[PlannedPosition] | None = None,
    rate_hz: float = 20.0,
    hold_s: float = 3.0,
    events: bool = False,
    noise_every: int = 7,
    family: str | None = None,
    drop_every: int = 0,
    slips: dict[str, OperatorSlip] | None = None,
) -> Path:
    """`family` puts a probe, field and stand of that simulator family on the bench (None:
    the probe layer's own draw of `seed`, as before); `drop_every` drops a few frames on the
    wire at every k-th position; `slips` sets those positions wrong (simulate.OperatorSlip)."""
    bench = Bench.random(seed, family) if family is not None else None
    if bench is not None:
        probe = SimulatedProbe(seed, rate_hz, truth=bench.probe, field=bench.field)
        op = StandOperator(probe, bench=bench, seed=seed + 100)
    else:
        probe = SimulatedProbe(seed, rate_hz)
        op = StandOperator(probe, seed=seed + 100)
    plan = positions if positions is not None else calibration_plan()
    with RecordingWriter(
        path,
        probe={"model": probe.truth.model, "serial": probe.truth.serial},
        started_utc="2026-12-12T08:00:00Z",
        extra={"site": {"name": "Simulated stand", "dip_deg": round(probe.field.dip_deg, 2)}},
    ) as w:

        def run_until(t_end: float) -> None:
            while probe.t < t_end:
                e = probe.tick()
                if e.data:
                    w.write_sentence(e.t, e.data)

        run_until(1.0)
        for k, p in enumerate(plan):
            q = op.move_to(p) if not (slips and p.id in slips) else _move_slipped(op, probe, p, slips[p.id])
            settled = probe.settled_at
            if drop_every and k % drop_every == 1:
                probe.inject("drop", count=3)
            run_until(settled + hold_s / 2 + 0.5)
            if events:
                ref = {"azimuth_deg": p.azimuth_deg}
                if q is not None:
                    ref["zenith_deg"] = q
                w.write_event(probe.t, {"event": "capture", "position": p.id, "reference": ref})
            run_until(settled + hold_s)
            if noise_every and k % noise_every == 3:
                w.write_sentence(probe.t, "$INC,garbage*00")
    return path


def _move_slipped(op: StandOperator, probe: SimulatedProbe, p: PlannedPosition, slip: OperatorSlip) -> None:
    """Set the stand as the operator would, then with the slip on top (no quadrant reading)."""
    c, _limb = op.bench.stand.attitude(p, op.rng)
    c = slip.apply(c, p.plane if p.plane is not None else -1)
    g = c.T @ np.array([0.0, 0.0, 1.0])
    probe.command_attitude(
        float(ang.inclination(g)), float(np.degrees(np.arctan2(c[1, 2], c[0, 2])) % 360.0), float(ang.toolface(g))
    )
