"""The program as a user installs it: a wheel built from this tree, installed (not editable,
with its dependencies) into a fresh venv, runs its commands and finds its resources there.

Slow (a build and a ≈ 40 s install; pip's cache makes it quicker), run by CI like the rest.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ("app", "resources", "pyproject.toml", "setup.py", "README.md")

pytestmark = pytest.mark.slow


def _copy_sources(dst: Path) -> None:
    """This tree's buildable part, without caches or an egg-info of the editable install."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "build", "dist")
    for name in SOURCES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=ignore)
        else:
            shutil.copy2(src, dst / name)


def _run(cmd: list[str], cwd: Path, env: dict[str, str], timeout: float = 600) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))} exited {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r


@pytest.fixture(scope="module")
def installed(tmp_path_factory, developer_env):
    tmp = tmp_path_factory.mktemp("wheel")
    src, dist, venv = tmp / "src", tmp / "dist", tmp / "venv"
    _copy_sources(src)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["QT_QPA_PLATFORM"] = "offscreen"
    env["INCLICAL_REGISTRY"] = f"sqlite:///{tmp / 'registry.sqlite'}"  # solve registers; a registry of its own
    # pip with the developer's configuration (index, find-links, cache): the XDG folders the
    # tests redirect hold it
    pip_env = {**env, **{k: v for k, v in developer_env.items() if k.startswith("XDG_")}}
    for k in ("XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME"):
        if k not in developer_env:
            pip_env.pop(k, None)
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(dist), str(src)], tmp, pip_env)
    (wheel,) = dist.glob("inclical-*.whl")
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)], tmp, env)
    py = venv / "bin" / "python"
    _run([sys.executable, "-m", "pip", "--python", str(py), "install", "-q", str(wheel)], tmp, pip_env)
    work = tmp / "work"  # not the source tree: nothing may be imported from a checkout
    work.mkdir()
    yield {"py": py, "inclical": venv / "bin" / "inclical", "work": work, "env": env, "venv": venv}
    shutil.rmtree(venv, ignore_errors=True)  # ≈ 0.5 GB


def test_the_package_and_its_resources_come_from_the_venv(installed):
    code = (
        "import app, app.resources as r, inclical_resources as ir;"
        "print(app.__file__); print(ir.__file__); print(r.demo_session())"
    )
    r = _run([str(installed["py"]), "-c", code], installed["work"], installed["env"])
    app_file, res_file, demo = r.stdout.splitlines()
    venv = str(installed["venv"])
    assert app_file.startswith(venv) and res_file.startswith(venv) and demo.startswith(venv), r.stdout
    assert not app_file.startswith(str(ROOT))


def test_version_is_the_one_in_pyproject(installed):
    version = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["version"]
    r = _run([str(installed["inclical"]), "--version"], installed["work"], installed["env"])
    assert r.stdout.strip() == f"inclical {version}"


def test_solve_the_shipped_demo(installed):
    py, work, env = installed["py"], installed["work"], installed["env"]
    demo = _run([str(py), "-c", "import app.resources as r; print(r.demo_session())"], work, env).stdout.strip()
    out = work / "demo-out"
    r = _run([str(installed["inclical"]), "solve", demo, "-o", str(out)], work, env)
    assert "calibration accepted" in r.stdout
    cal = json.loads((out / "calibration.json").read_text(encoding="utf-8"))
    shipped = json.loads((ROOT / "resources" / "tolerances.json").read_text(encoding="utf-8"))
    assert cal["accepted"] is True and cal["tolerances"] == shipped
    assert cal["software"]["version"] != "0+unknown"
    assert (out / "certificate.pdf").read_bytes()[:5] == b"%PDF-"


def test_simulate_then_apply(installed):
    inclical, work, env = str(installed["inclical"]), installed["work"], installed["env"]
    s = work / "sim.session.json"
    _run([inclical, "simulate", "-o", str(s), "--seed", "3", "--verification"], work, env)
    doc = json.loads(s.read_text(encoding="utf-8"))
    assert doc["format"] == "inclical.session" and len(doc["positions"]) > 48
    out = work / "sim-out"
    _run([inclical, "solve", str(s), "-o", str(out)], work, env)
    frames = work / "frames.csv"
    p = doc["positions"][0]["samples"][0]
    frames.write_text("ax,ay,az,fx,fy,fz\n" + ",".join(str(v) for v in p[:6]) + "\n", encoding="utf-8")
    r = _run([inclical, "apply", str(out / "calibration.json"), str(frames)], work, env)
    head, row = r.stdout.splitlines()
    assert head == "zenith_deg,azimuth_deg,toolface_deg" and len(row.split(",")) == 3


def test_the_gui_translations_load_from_the_wheel(installed):
    code = (
        "from PySide6.QtCore import QCoreApplication\n"
        "from app.gui.i18n import install_translators\n"
        "app = QCoreApplication([])\n"
        "install_translators(app, 'ru')\n"
        "print(QCoreApplication.translate('Workflow', 'Solving…'))\n"
    )
    r = _run([str(installed["py"]), "-c", code], installed["work"], installed["env"])
    assert r.stdout.strip() == "Расчёт…"  # the Russian catalogue answered
