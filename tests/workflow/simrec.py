"""Test helper: a recording (*.inclrec) of a simulated operator walking the plan.

The stand is moved to each planned position and held still for `hold_s` seconds; with
`events=True` a capture event is written in the middle of each still hold, as the
workstation's recorder would when the operator presses Capture.
"""

from __future__ import annotations

import json
from pathlib import Path

from app.core.plan import PlannedPosition, calibration_plan
from app.workflow.sources import BenchSource, StandOperator


def _sentence(seq: int, raw: tuple[int, ...], temp: float | None) -> str:
    body = "INC,%d,%d,%d,%d,%d,%d,%d,%.2f" % (seq, *raw, 0.0 if temp is None else temp)
    cs = 0
    for ch in body.encode("ascii"):
        cs ^= ch
    return f"${body}*{cs:02X}"


def make_recording(path: Path, seed: int = 5, *, positions: list[PlannedPosition] | None = None,
                   rate_hz: float = 20.0, hold_s: float = 3.5, move_s: float = 1.5,
                   events: bool = False, noise_lines: bool = True) -> Path:
    clock = [0.0]
    src = BenchSource(seed=seed, rate_hz=rate_hz, move_s=move_s, clock=lambda: clock[0])
    op = StandOperator(src, seed=seed + 100)
    plan = positions if positions is not None else calibration_plan()
    header = {"format": "inclical.recording", "version": 1, "protocol": "INC ASCII v1",
              "probe": {"model": src.bench.probe.model, "serial": src.bench.probe.serial},
              "started_utc": "2026-12-12T08:00:00Z",
              "site": {"name": "Sim", "dip_deg": round(src.bench.field.dip_deg, 2)}}
    lines = [json.dumps(header)]
    src.start()
    dt = 1.0 / rate_hz

    def run(seconds: float) -> None:
        end = clock[0] + seconds
        while clock[0] < end - 1e-9:
            clock[0] += dt
            for f in src.poll():
                lines.append(f"{f.t:.3f}\t{_sentence(f.seq, f.raw, f.temp_c)}")
    run(1.0)
    for k, p in enumerate(plan):
        q = op.move_to(p)
        run(move_s + hold_s / 2 + 0.6)
        if events:
            ref = {"azimuth_deg": p.azimuth_deg}
            if q is not None:
                ref["zenith_deg"] = q
            lines.append(f"{clock[0]:.3f}\t#" + json.dumps({"event": "capture", "position": p.id, "reference": ref}))
        run(hold_s / 2 - 0.6)
        if noise_lines and k % 7 == 3:
            lines.append(f"{clock[0]:.3f}\t$INC,garbage*00")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path
