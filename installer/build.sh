#!/usr/bin/env bash
# Build dist/inclical/ (one folder, ≈300 MB) with PyInstaller, then smoke-test it headless.
set -euo pipefail
cd "$(dirname "$0")/.."
py="${PYTHON:-.venv/bin/python}"
"$py" -m pip install -q "pyinstaller>=6"
"$py" -m PyInstaller --noconfirm --clean --distpath dist --workpath build/pyinstaller installer/inclical.spec
out=$(mktemp -d)
QT_QPA_PLATFORM=offscreen dist/inclical/inclical solve dist/inclical/_internal/resources/demo/demo.session.json -o "$out"
test -s "$out/certificate.pdf" && echo "bundle OK: dist/inclical/inclical"
