#!/usr/bin/env bash
# Build dist/inclical/ (one folder, ≈300 MB) with PyInstaller, then smoke-test it headless.
set -euo pipefail
cd "$(dirname "$0")/.."
py="${PYTHON:-.venv/bin/python}"
"$py" -m pip install -q "pyinstaller>=6"
"$py" -m PyInstaller --noconfirm --clean --distpath dist --workpath build/pyinstaller installer/inclical.spec
out=$(mktemp -d)
export INCLICAL_REGISTRY="sqlite:///$out/registry.sqlite"  # the smoke test's own registry, never the user's
QT_QPA_PLATFORM=offscreen dist/inclical/inclical solve dist/inclical/_internal/inclical_resources/demo/demo.session.json -o "$out/demo"
# the bundled Alembic scripts create the registry; review numbers and re-renders the certificate
QT_QPA_PLATFORM=offscreen dist/inclical/inclical review "$out/demo" --approve --by "build smoke test" | grep -q '^IC-000001$'
test -s "$out/demo/certificate.pdf" && echo "bundle OK: dist/inclical/inclical"
