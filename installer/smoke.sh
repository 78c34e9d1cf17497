#!/usr/bin/env bash
# Smoke test of the built program, as a lab would first run it:
#   bash installer/smoke.sh dist/inclical/inclical   the bundle: solve the demo, approve it, apply the
#                                                    calibration to frames, the geomagnetic model's
#                                                    values, the GUI's first window under Xvfb
#   bash installer/smoke.sh --deb dist/inclical_*.deb  install the package with apt, run
#                                                    `inclical --version` from PATH, remove it (root; CI)
# Every result of the frozen program is compared with the same command from the source tree's
# venv. Nothing is written outside a temporary folder (registry, settings, logs included).
set -euo pipefail
cd "$(dirname "$0")/.."
py="${PYTHON:-.venv/bin/python}"
log() { printf '[smoke] %s\n' "$*" >&2; }
fail() { printf '[smoke] FAILED: %s\n' "$*" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export INCLICAL_REGISTRY="sqlite:///$tmp/registry.sqlite" INCLICAL_LOG_DIR="$tmp/log" \
  XDG_CONFIG_HOME="$tmp/config" XDG_DATA_HOME="$tmp/data" XDG_CACHE_HOME="$tmp/cache"

if [ "${1:-}" = "--deb" ]; then
  deb=$(realpath "$2")
  [ "$(id -u)" = 0 ] || fail "installing $deb needs root"
  log "apt-get install $deb"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$deb" >/dev/null
  want="inclical $("$py" -c 'import importlib.metadata as m; print(m.version("inclical"))')"
  got=$(env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME="$tmp" inclical --version)
  [ "$got" = "$want" ] || fail "inclical --version from PATH says '$got', expected '$want'"
  [ -f /usr/share/applications/inclical.desktop ] || fail "no desktop entry installed"
  [ -f /usr/share/icons/hicolor/48x48/apps/inclical.png ] || fail "no 48 px icon installed"
  log "package OK: $(command -v inclical) → $got"
  DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq inclical >/dev/null
  exit 0
fi

bin=$(realpath "${1:?usage: smoke.sh BUNDLE_EXECUTABLE | --deb DEB}")
src() { QT_QPA_PLATFORM=offscreen "$py" -m app.cli "$@"; }
frozen() { QT_QPA_PLATFORM=offscreen "$bin" "$@"; }

demo=$(find "$(dirname "$bin")/_internal" -name demo.session.json | head -1)
[ -n "$demo" ] || fail "the bundle carries no demo session"
log "solve the bundled demo session"
frozen solve "$demo" -o "$tmp/demo" >/dev/null
[ -s "$tmp/demo/certificate.pdf" ] || fail "no certificate from the frozen solve"
number=$(frozen review "$tmp/demo" --approve --by "smoke test" | tail -1)
[ -n "$number" ] || fail "review --approve printed no certificate number"
if command -v pdftotext >/dev/null; then
  pdftotext "$tmp/demo/certificate.pdf" "$tmp/certificate.txt"
  grep -qF "$number" "$tmp/certificate.txt" || fail "the approved certificate lacks its number $number"
fi

log "apply the calibration to the demo's frames, frozen and from source"
"$py" - "$demo" "$tmp/frames.csv" <<'EOF'
import json, sys
doc = json.load(open(sys.argv[1], encoding="utf-8"))
with open(sys.argv[2], "w", encoding="utf-8") as f:
    f.write("ax,ay,az,fx,fy,fz,temp_c\n")
    for p in doc["positions"]:
        s = p["samples"][0]
        f.write(",".join(str(v) for v in s[:7]) + "\n")
EOF
frozen apply "$tmp/demo/calibration.json" "$tmp/frames.csv" > "$tmp/angles.frozen.csv"
src apply "$tmp/demo/calibration.json" "$tmp/frames.csv" > "$tmp/angles.src.csv"
cmp -s "$tmp/angles.frozen.csv" "$tmp/angles.src.csv" || fail "frozen apply differs from the source tree's"
[ "$(wc -l < "$tmp/angles.frozen.csv")" -gt 40 ] || fail "apply gave too few rows"

log "the geomagnetic model's values for a site and date"
frozen field --lat 56.86 --lon 35.90 --date 2026-12-12 > "$tmp/field.frozen"
src field --lat 56.86 --lon 35.90 --date 2026-12-12 > "$tmp/field.src"
cmp -s "$tmp/field.frozen" "$tmp/field.src" || fail "frozen field values differ: $(cat "$tmp/field.frozen") vs $(cat "$tmp/field.src")"
grep -q "^total_field_nt=[0-9]" "$tmp/field.frozen" || fail "no total field from the bundled model: $(cat "$tmp/field.frozen")"
log "  $(tr '\n' ' ' < "$tmp/field.frozen")"

if command -v xvfb-run >/dev/null; then
  for lang in en ru en; do  # the second English start is the warm one
    log "GUI ($lang) under Xvfb at 1280x720"
    out=$(env -u QT_QPA_PLATFORM xvfb-run -a -s "-screen 0 1280x720x24" \
      "$bin" gui --simulator --lang "$lang" --screenshot "$tmp/gui-$lang.png" 2>&1 >/dev/null) \
      || fail "the frozen GUI did not start: $out"
    first=$(printf '%s\n' "$out" | sed -n 's/.*first window after \([0-9.]*\) s.*/\1/p' | tail -1)
    cancel=$(printf '%s\n' "$out" | sed -n "s/.*Qt's Cancel button reads //p" | tail -1)
    want=Cancel; [ "$lang" = ru ] && want="Отмена"   # Qt's own catalogue (qtbase_ru) is in the bundle
    [ "$cancel" = "$want" ] || fail "Qt's standard buttons in $lang read '$cancel', not '$want': Qt's translations missing?"
    "$py" - "$tmp/gui-$lang.png" <<'EOF' || fail "the GUI screenshot is blank or missing"
import os, sys
os.environ["QT_QPA_PLATFORM"] = "offscreen"
from PySide6.QtGui import QGuiApplication, QImage
app = QGuiApplication([])
img = QImage(sys.argv[1])
assert not img.isNull() and img.width() >= 640 and img.height() >= 400, (img.width(), img.height())
colours = {img.pixel(x, y) for x in range(0, img.width(), 7) for y in range(0, img.height(), 7)}
assert len(colours) > 20, f"only {len(colours)} colours: blank"
EOF
    log "  first window after ${first:-?} s; screenshot not blank; Qt's Cancel reads $cancel"
  done
  log "frozen GUI start to first window (warm): ${first:-?} s (target ≤ 2 s)"
else
  log "no xvfb-run: GUI start not checked"
fi
log "bundle OK: $bin"
