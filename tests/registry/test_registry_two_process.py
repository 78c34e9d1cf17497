"""Two workstations at once, as two OS processes on the same registry (SQLite file or
PostgreSQL server): no lost or duplicated record, no duplicated or skipped number."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from calibration_fixture import calibration_doc
from sqlalchemy import func, select
from two_process_worker import TEMPLATE_ENV, registration

from app.registry import Registry
from app.registry.schema import calibrations, certificates, decisions

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
N = 15


def _env(tmp_path: Path | None = None) -> dict:
    """The workers' environment; with `tmp_path`, the calibration they register is written there."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(HERE), env.get("PYTHONPATH", "")])
    if tmp_path is not None:
        template = tmp_path / "template.calibration.json"
        template.write_text(json.dumps(calibration_doc()), encoding="utf-8")
        env[TEMPLATE_ENV] = str(template)
    return env


def _wait(paths: list[Path], procs: list[subprocess.Popen], seconds: float) -> None:
    deadline = time.monotonic() + seconds
    while not all(p.exists() for p in paths):
        assert time.monotonic() < deadline, "workers did not open the registry in time"
        assert all(p.poll() is None for p in procs), [p.communicate() for p in procs]
        time.sleep(0.01)


def test_two_processes_registering_and_approving_at_once_lose_and_duplicate_nothing(
    registry_url: str, tmp_path: Path
) -> None:
    with Registry(registry_url) as r:  # calibrations both supervisors will race to approve
        for i in range(N):
            r.register(registration("shared", i))
    go = tmp_path / "go"
    ready = [tmp_path / "ready-a", tmp_path / "ready-b"]
    procs = [
        subprocess.Popen(
            [sys.executable, str(HERE / "two_process_worker.py"), registry_url, tag, str(N), str(rd), str(go)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=_env(tmp_path),
        )
        for tag, rd in zip(("a", "b"), ready, strict=True)
    ]
    try:
        _wait(ready, procs, 60)
        go.write_text("go")
        outs = [p.communicate(timeout=300) for p in procs]
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
    for p, (_out, err) in zip(procs, outs, strict=True):
        assert p.returncode == 0, err
    runs = [json.loads(out) for out, _ in outs]
    seen = [run["numbers"] for run in runs]
    a, b = runs
    assert b["started"] < a["ended"] and a["started"] < b["ended"]  # they really worked at the same time
    with Registry(registry_url) as r, r.engine.connect() as conn:
        n_cal = conn.execute(select(func.count()).select_from(calibrations)).scalar_one()
        numbers = sorted(conn.execute(select(certificates.c.number)).scalars())
        per_cal = conn.execute(
            select(certificates.c.calibration_id, func.count()).group_by(certificates.c.calibration_id)
        ).all()
        n_dec = conn.execute(select(func.count()).select_from(decisions)).scalar_one()
        statuses = set(conn.execute(select(calibrations.c.status)).scalars())
    report = (
        f"{r.engine.dialect.name}: {n_cal} calibrations, {len(numbers)} certificates, numbers "
        f"{numbers[0]}..{numbers[-1]}, {n_dec} decisions"
    )
    owner = {int(x[3:]): k for k, s in enumerate(seen) for x in s[0::2]}
    switches = sum(1 for m in range(2, 3 * N + 1) if m in owner and m - 1 in owner and owner[m] != owner[m - 1])
    print(report + f"; own approvals alternated between the processes {switches} times")
    assert n_cal == 3 * N  # 2 × N own + N shared: nothing lost or doubled
    assert numbers == list(range(1, 3 * N + 1))  # unique, no gap
    assert all(count == 1 for _, count in per_cal) and len(per_cal) == 3 * N
    assert n_dec == 3 * N and statuses == {"approved"}  # the loser of a race recorded nothing
    shared_a, shared_b = seen[0][1::2], seen[1][1::2]
    assert shared_a == shared_b  # both were told the same number
    for own in (seen[0][0::2], seen[1][0::2]):
        assert own == sorted(own, key=lambda s: int(s[3:]))  # each one's own numbers increase


def test_two_workstations_solving_and_approving_with_the_cli_at_once(registry_url: str, tmp_path: Path) -> None:
    from aged import aged_session

    from app.core.session import write_session

    jobs = []
    for k, age in enumerate((0.0, 0.3)):
        src = tmp_path / f"s{k}.json"
        session = aged_session(age)
        session.probe["serial"] = f"07{k}"
        write_session(session, src)
        jobs.append((src, tmp_path / f"out{k}"))
    code = (
        "import sys; from app.cli import main; s, o, u = sys.argv[1:4]; "
        "rc = main(['solve', s, '-o', o, '--registry', u]); "
        "rc = rc or main(['review', o, '--approve', '--by', 'supervisor', '--registry', u]); sys.exit(rc)"
    )
    env = _env()
    env["QT_QPA_PLATFORM"] = "offscreen"
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code, str(s), str(o), registry_url],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        for s, o in jobs
    ]
    outs = [p.communicate(timeout=300) for p in procs]
    for p, (_out, err) in zip(procs, outs, strict=True):
        assert p.returncode == 0, err
    printed = sorted(out.strip().splitlines()[-1] for out, _ in outs)
    assert printed == ["IC-000001", "IC-000002"]
    with Registry(registry_url) as r:
        rows = r.list_rows()
    assert sorted((x["serial"], x["status"]) for x in rows) == [("070", "approved"), ("071", "approved")]
    assert sorted(x["certificate"] for x in rows) == printed
