"""Fuzz: real session and calibration files mutated (types, values, deletions, sizes, NaN,
truncation, nesting) through `solve` and `apply`.

Whatever the mutation: exit 0, 2 or 3 only; no exception escapes (no traceback); an exit 2
names the file on one line; what solve writes is strict JSON that our own calibration
reader accepts; nothing outside the output folder is touched. The budget is fixed
(derandomized, max_examples below) so CI time is bounded: about 40 solves and 300 applies.
"""

from __future__ import annotations

import contextlib
import copy
import hashlib
import io
import json
import os
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.cli import main
from app.core.calibration_schema import validate_calibration
from app.core.simulate import simulate_session

SESSION_EXAMPLES = 40
CALIBRATION_EXAMPLES = 300

_DEEP: list = []
for _ in range(60):
    _DEEP = [_DEEP]

VALUES = st.sampled_from(
    [
        None,
        True,
        False,
        0,
        -1,
        1,
        0.5,
        -0.0,
        91.0,
        -91.0,
        360.0,
        1e300,
        -1e300,
        2**70,
        -(2**70),
        "",
        "x",
        "90",
        "NaN",
        "x" * 100_000,
        [],
        {},
        [1, 2, 3],
        [[1, 2], [3]],
        {"a": {"b": [None]}},
        _DEEP,
    ]
)


def _paths(doc, max_rows: int = 2) -> list[tuple]:
    """Every place a mutation can go (a session's samples: the first rows of each window only)."""
    out: list[tuple] = []

    def walk(v, p):
        out.append(p)
        if isinstance(v, dict):
            for k, x in v.items():
                walk(x, (*p, k))
        elif isinstance(v, list):
            n = len(v) if not (p and p[-1] == "samples") else min(len(v), max_rows)
            for i in range(n):
                walk(v[i], (*p, i))

    walk(doc, ())
    return out


def _get(doc, path):
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def mutated(draw, doc, paths):
    """Text of doc after one to three mutations, or after a text-level damage."""
    kind = draw(st.sampled_from(["tree", "tree", "tree", "truncate", "constant", "nest"]))
    if kind == "tree":
        d = copy.deepcopy(doc)
        for _ in range(draw(st.integers(1, 3))):
            live = [p for p in paths if p and _exists(d, p)]
            path = live[draw(st.integers(0, len(live) - 1))]
            parent, key = _get(d, path[:-1]), path[-1]
            op = draw(st.sampled_from(["set", "set", "delete", "grow", "empty"]))
            if op == "set":
                parent[key] = copy.deepcopy(draw(VALUES))
            elif op == "delete":
                del parent[key]
            elif op == "grow" and isinstance(parent[key], list):
                parent[key] = parent[key] * draw(st.sampled_from([2, 3]))
            elif op == "empty" and isinstance(parent[key], (list, dict, str)):
                parent[key] = type(parent[key])()
        return json.dumps(d)
    text = json.dumps(doc)
    if kind == "truncate":
        return text[: draw(st.integers(0, len(text) - 1))]
    if kind == "constant":  # a number replaced by a non-JSON constant, somewhere
        import re

        spots = [m.start() for m in re.finditer(r"(?<=[:\[,] )-?\d", text)] or [0]
        at = spots[draw(st.integers(0, len(spots) - 1))]
        end = at + len(re.match(r"-?[\d.eE+-]+", text[at:]).group(0))
        return text[:at] + draw(st.sampled_from(["NaN", "Infinity", "-Infinity"])) + text[end:]
    depth = draw(st.sampled_from([40, 5000, 100_000]))
    return text[:-1] + ', "deep": ' + "[" * depth + "]" * depth + "}"


def _exists(d, path) -> bool:
    try:
        parent = _get(d, path[:-1])
        return (
            (path[-1] in parent)
            if isinstance(parent, dict)
            else (isinstance(parent, list) and isinstance(path[-1], int) and path[-1] < len(parent))
        )
    except (KeyError, IndexError, TypeError):
        return False


def _snapshot(root: Path, skip: Path) -> dict:
    out = {}
    for dirpath, dirnames, files in os.walk(root):
        if Path(dirpath) == skip or skip in Path(dirpath).parents:
            dirnames[:] = []
            continue
        for f in files:
            p = Path(dirpath) / f
            st_ = p.stat()
            out[str(p)] = (st_.st_size, st_.st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
    return out


def _run(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(argv)
    return code, err.getvalue()


@pytest.fixture(scope="module")
def corpus(tmp_path_factory, qapp):
    d = tmp_path_factory.mktemp("fuzz")
    session, _ = simulate_session(7, verification=True)
    s = d / "s.session.json"
    s.write_text(session.dumps(), encoding="utf-8")
    assert main(["solve", str(s), "-o", str(d / "out")]) == 0
    return json.loads(s.read_text()), json.loads((d / "out" / "calibration.json").read_text()), d


FUZZ = settings(
    derandomize=True,
    deadline=None,
    database=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.function_scoped_fixture],
)


def _check(code: int, err: str, file: Path) -> None:
    assert code in (0, 2, 3), (code, err)
    assert "Traceback" not in err, err
    if code == 2:
        assert err.strip().splitlines()[-1].startswith("inclical ") and str(file) in err, err


def test_fuzzed_sessions_solve_to_0_2_or_3_and_touch_only_the_output_folder(corpus, tmp_path_factory):
    session, _, _ = corpus
    paths = _paths(session)
    root = tmp_path_factory.mktemp("fuzz-sessions")
    (root / "keep.txt").write_text("the user's own file", encoding="utf-8")
    runs = []

    @settings(FUZZ, max_examples=SESSION_EXAMPLES)
    @given(text=mutated(session, paths))
    def one(text):
        src = root / "in.session.json"
        src.write_text(text, encoding="utf-8")
        out = root / "out"
        before = _snapshot(root, out)
        code, err = _run(["solve", str(src), "-o", str(out), "--replace"])  # out is ours, each case anew
        _check(code, err, src)
        assert _snapshot(root, out) == before
        if code in (0, 3):
            written = (out / "calibration.json").read_text(encoding="utf-8")
            doc = json.loads(written, parse_constant=lambda c: pytest.fail(f"{c} in calibration.json"))
            validate_calibration(doc, "calibration.json", require_coefficients=code == 0)
            assert (out / "certificate.pdf").exists() == (code == 0)
        runs.append(code)

    one()
    print(f"fuzz: {len(runs)} sessions solved, exit codes {dict(Counter(runs))}")
    assert len(runs) == SESSION_EXAMPLES
    assert {0, 2} <= set(runs)  # the mutations reach both sides of the schema


def test_fuzzed_calibrations_apply_to_0_2_or_3_only(corpus, tmp_path_factory):
    _, cal, _ = corpus
    paths = _paths(cal)
    root = tmp_path_factory.mktemp("fuzz-calibrations")
    frames = root / "f.csv"
    frames.write_text("ax,ay,az,fx,fy,fz,temp_c\n300,-16000,200,5000,-17000,6000,22\n1,2,3,4,5,6,\n", encoding="utf-8")
    runs = []

    @settings(FUZZ, max_examples=CALIBRATION_EXAMPLES)
    @given(text=mutated(cal, paths), allow=st.booleans())
    def one(text, allow):
        src = root / "calibration.json"
        src.write_text(text, encoding="utf-8")
        before = _snapshot(root, root / "none")
        code, err = _run(["apply", str(src), str(frames)] + (["--allow-rejected"] if allow else []))
        _check(code, err, src)
        assert _snapshot(root, root / "none") == before
        runs.append(code)

    one()
    print(f"fuzz: {len(runs)} calibrations applied, exit codes {dict(Counter(runs))}")
    assert len(runs) == CALIBRATION_EXAMPLES
    assert {0, 2} <= set(runs)
