"""A simulated probe that ages: the same probe (seed 7) with its biases and scales moved by
`age` times a fixed drift, solved into a calibration folder like `inclical solve` does."""

from __future__ import annotations

import datetime as _dt
import json
import shutil
from pathlib import Path

import numpy as np

from app.core.session import write_session
from app.core.simulate import Bench, simulate_session

SEED = 7
#: per unit of age: accelerometer bias +60 counts (0.4 % of full scale, twice the limit),
#: magnetometer scale +0.8 % (twice the limit)
ACC_BIAS_STEP = np.array([60.0, -40.0, 30.0])
MAG_SCALE_STEP = 0.008


def aged_session(age: float, seed: int = SEED, verification: bool = True):
    bench = Bench.random(seed)
    bench.probe.accel.bias = bench.probe.accel.bias + age * ACC_BIAS_STEP
    bench.probe.mag.scale = bench.probe.mag.scale * (1 + age * MAG_SCALE_STEP)
    session, _ = simulate_session(seed, verification=verification, bench=bench)
    session.extra["simulated"]["age"] = age
    # calibrated once a year or so: age 1.0 is the simulator's own date, age 0 a year before
    start = _dt.datetime.strptime(session.started_utc, "%Y-%m-%dT%H:%M:%SZ") - _dt.timedelta(
        days=round(365 * (1 - age))
    )
    session.started_utc = start.strftime("%Y-%m-%dT%H:%M:%SZ")
    return session


def solve_aged(outdir: Path, age: float, verification: bool = True) -> Path:
    """Solve the aged session into `outdir` (calibration.json, draft certificate, session.json)."""
    from app.commands import solve_to_dir
    from app.registry.folder import CalibrationFolder

    outdir.mkdir(parents=True)
    src = outdir.parent / f"{outdir.name}.session.json"
    write_session(aged_session(age, verification=verification), src)
    doc, code = solve_to_dir(src, outdir)
    assert code == 0, json.dumps(doc.get("gate_failures"))
    CalibrationFolder(outdir).adopt_session(src)
    return outdir


def copy_folder(src: Path, dst: Path) -> Path:
    """A calibration folder copied as a supervisor would receive it."""
    shutil.copytree(src, dst)
    return dst
