"""formats.md on replay: a recording without capture events runs in auto mode — plan order,
"with the plan's nominal azimuth as the limb reading" — and a recording that ends after a
pulled cable (the link event `inclical record` writes) says so beside what is missing."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from simrec import make_recording

from app import cli
from app.core.plan import full_plan, reference_azimuth
from app.core.session import COLUMNS, read_session


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> Path:
    return make_recording(tmp_path_factory.mktemp("rec") / "full.inclrec", seed=6)


def test_auto_mode_takes_the_plans_azimuth_as_the_limb_reading(recording, tmp_path, capsys, qapp):
    out = tmp_path / "out"
    assert cli.main(["replay", str(recording), "--headless", "-o", str(out)]) == 0, capsys.readouterr().err
    s = read_session(out / "session.json")
    plan = {p.id: p for p in full_plan(verification=False)}
    assert [p.id for p in s.positions] == list(plan)
    for p in s.positions:
        assert p.reference["azimuth_deg"] == pytest.approx(reference_azimuth(plan[p.id]), abs=1e-9), p.id
        assert p.nominal["azimuth_deg"] == pytest.approx(plan[p.id].azimuth_deg, abs=1e-9), p.id
        assert p.reference["zenith_deg"] is None  # the quadrant reading is for verification positions only
    assert s.columns == COLUMNS
    t = [row[COLUMNS.index("t_s")] for p in s.positions for row in p.samples]
    assert t == sorted(t)  # every raw frame of each window, in columns order, in time


@pytest.mark.parametrize(
    ("lang", "said"),
    [
        ("en", "; the probe's link was lost at t={t:.1f} s (line {line}) and did not come back"),
        ("ru", "; связь с прибором потеряна на t={t:.1f} с (строка {line}) и не вернулась"),
    ],
)
def test_a_recording_ending_after_a_pulled_cable_says_so(recording, tmp_path, capsys, qapp, lang, said):
    lines = recording.read_text(encoding="utf-8").splitlines(keepends=True)
    cut = lines[:1500]
    t = float(cut[-1].split("\t")[0]) + 0.01
    link = {"event": "link", "state": "disconnected", "detail": "/dev/ttyUSB0: device disconnected"}
    short = tmp_path / "pulled.inclrec"
    short.write_text("".join(cut) + f"{t:.4f}\t#{json.dumps(link)}\n", encoding="utf-8")
    assert cli.main(["--lang", lang, "replay", str(short), "--headless", "-o", str(tmp_path / "out")]) == 3
    [line] = capsys.readouterr().err.strip().splitlines()
    assert line.endswith(said.format(t=t, line=len(cut) + 1)), line
    assert read_session(tmp_path / "out" / "session.json").positions  # what was captured is kept
