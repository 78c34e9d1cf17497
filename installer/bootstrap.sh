#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12/13 machine with Python ≥ 3.11, then a job:
#   bash installer/bootstrap.sh run    the workstation on the simulated probe (headless demo without a display)
#   bash installer/bootstrap.sh test   the test suite
#   bash installer/bootstrap.sh lint   ruff check, ruff format --check and mypy (configured in pyproject.toml)
#   bash installer/bootstrap.sh bench  the benchmarks (tables on stdout)
#   bash installer/bootstrap.sh setup  only the set-up
# System packages come from apt (as root, or through sudo); Python packages go into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-run}"
shift || true

log() { printf '[bootstrap] %s\n' "$*" >&2; }

apt_install() {
  local sudo=""
  if [ "$(id -u)" != 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else log "not root and no sudo: install $* yourself"; return 0; fi
  fi
  local missing=()
  for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || dpkg -s "${p}t64" >/dev/null 2>&1 || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  $sudo apt-get update -qq
  # Debian 13 renamed some libraries with a t64 suffix: take whichever name this release has
  local names=()
  for p in "${missing[@]}"; do
    if apt-cache show "${p}t64" >/dev/null 2>&1; then names+=("${p}t64"); else names+=("$p"); fi
  done
  log "apt-get install ${names[*]}"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${names[@]}" >/dev/null
}

system_packages() {
  command -v apt-get >/dev/null 2>&1 || { log "no apt-get: skipping system packages"; return 0; }
  apt_install fonts-dejavu-core poppler-utils socat xvfb xauth binutils \
    libgl1 libegl1 libopengl0 libfontconfig1 libdbus-1-3 libglib2.0-0 \
    libxkbcommon0 libxkbcommon-x11-0 libxcb-cursor0 libxcb-icccm4 libxcb-keysyms1 libxcb-image0 \
    libxcb-render-util0 libxcb-shape0 libxcb-randr0 libxcb-xinerama0 libxcb-xkb1 libxcb-xfixes0
  python3 -m venv --help >/dev/null 2>&1 || apt_install python3-venv
}

python_env() {
  if [ ! -x .venv/bin/python ]; then
    log "creating .venv"
    python3 -m venv .venv || { apt_install python3-venv; python3 -m venv .venv; }
  fi
  if ! .venv/bin/python -c "import app, PySide6, pyqtgraph, serial, platformdirs, pytestqt, hypothesis, mypy" >/dev/null 2>&1 \
     || [ pyproject.toml -nt .venv/.installed ]; then
    log "installing the project and its test tools into .venv"
    .venv/bin/python -m pip install -q --upgrade pip
    .venv/bin/python -m pip install -q -e '.[test]'
    touch .venv/.installed
  fi
}

system_packages
python_env
export PATH="$PWD/.venv/bin:$PATH"

case "$job" in
  setup) log "ready: . .venv/bin/activate, then inclical --help" ;;
  run)
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      exec inclical gui --simulator "$@"
    fi
    log "no display: solving the shipped demo session headless"
    mkdir -p out
    inclical solve resources/demo/demo.session.json -o out/demo "$@"
    log "calibration: out/demo/calibration.json   certificate: out/demo/certificate.pdf"
    ;;
  test)
    export QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-offscreen}"
    exec python -m pytest -q "$@"
    ;;
  lint)
    ruff check app tests
    ruff format --check app tests
    mypy
    ;;
  bench)
    python tests/bench/bench_solver.py "$@"
    for b in tests/bench/bench_probe.py tests/bench/bench_gui.py; do [ -f "$b" ] && python "$b"; done
    ;;
  *) log "unknown job '$job' (run | test | lint | bench | setup)"; exit 2 ;;
esac
