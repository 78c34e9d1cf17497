#!/usr/bin/env bash
# Build everything installable from a clean clone (after `bash installer/bootstrap.sh setup`):
#   dist/inclical/                                the one-folder bundle (PyInstaller)
#   dist/inclical-<version>-linux-<arch>.tar.gz   the bundle as a tarball (unpack anywhere, run ./inclical/inclical)
#   dist/inclical_<version>_<arch>.deb            the Debian package: /opt/inclical, `inclical` on PATH,
#                                                 desktop entry and icon; `apt install ./inclical_*.deb`
# then smoke-test the bundle (installer/smoke.sh). Prints the sizes and the build time.
# The Windows installer is built on Windows from installer/inclical.iss (see its header).
set -euo pipefail
cd "$(dirname "$0")/.."
py="${PYTHON:-.venv/bin/python}"
log() { printf '[build] %s\n' "$*" >&2; }

t0=$(date +%s)
"$py" -m pip install -q "pyinstaller>=6"
rm -rf dist/inclical build/icons build/deb
"$py" installer/make_icons.py build/icons
QT_QPA_PLATFORM=offscreen "$py" -m PyInstaller --noconfirm --clean --log-level WARN \
  --distpath dist --workpath build/pyinstaller installer/inclical.spec
# the interpreter's own libraries may carry debug information (pyenv's libpython: 17 of its
# 23 MB): drop it there only. The wheels' libraries are stripped already, and strip would
# break the ones auditwheel patched (numpy's OpenBLAS: "ELF load command … not page-aligned")
find dist/inclical/_internal -maxdepth 1 -name 'libpython3*' -print0 | xargs -0 -r strip --strip-debug
find dist/inclical/_internal/python3* -name '*.so' -print0 2>/dev/null | xargs -0 -r strip --strip-debug
# SQLAlchemy's and MarkupSafe's compiled modules ship their debug information (9 MB); they link
# nothing outside libc, so auditwheel left them unpatched and strip is safe
find dist/inclical/_internal/sqlalchemy dist/inclical/_internal/markupsafe -name '*.so' -print0 |
  xargs -0 -r strip --strip-debug
t_bundle=$(date +%s)

version=$("$py" -c 'import importlib.metadata as m; print(m.version("inclical"))')
arch=$(dpkg --print-architecture 2>/dev/null || uname -m)
tarball="dist/inclical-${version}-linux-${arch}.tar.gz"
deb="dist/inclical_${version}_${arch}.deb"

log "packing $tarball"
tar -C dist -cf - inclical | gzip -6 > "$tarball"

log "packing $deb"
root=build/deb
mkdir -p "$root/DEBIAN" "$root/opt" "$root/usr/bin" "$root/usr/share/applications" \
  "$root/usr/share/icons/hicolor/scalable/apps" "$root/usr/share/doc/inclical"
cp -a dist/inclical "$root/opt/inclical"
# a wrapper, not a symlink: the bundle finds its _internal folder beside the real executable
cat > "$root/usr/bin/inclical" <<'EOF'
#!/bin/sh
exec /opt/inclical/inclical "$@"
EOF
chmod 0755 "$root/usr/bin/inclical"
cp installer/inclical.desktop "$root/usr/share/applications/inclical.desktop"
cp resources/icons/inclical.svg "$root/usr/share/icons/hicolor/scalable/apps/inclical.svg"
for png in build/icons/inclical-*.png; do
  size=$(basename "$png" .png); size=${size#inclical-}
  mkdir -p "$root/usr/share/icons/hicolor/${size}x${size}/apps"
  cp "$png" "$root/usr/share/icons/hicolor/${size}x${size}/apps/inclical.png"
done
cp README.md "$root/usr/share/doc/inclical/README.md"
installed_kb=$(du -sk --exclude=DEBIAN "$root" | cut -f1)
sed -e "s/@VERSION@/${version}/" -e "s/@ARCH@/${arch}/" -e "s/@INSTALLED_KB@/${installed_kb}/" \
  installer/debian/control.in > "$root/DEBIAN/control"
install -m 0755 installer/debian/postinst "$root/DEBIAN/postinst"
install -m 0755 installer/debian/postrm "$root/DEBIAN/postrm"
dpkg-deb --root-owner-group -Zgzip --build "$root" "$deb" >/dev/null
t_end=$(date +%s)

mb() { du -sm "$1" | cut -f1; }
printf '\n%-44s %8s\n' "artefact" "size"
printf '%-44s %6s MB   (target ≤ 280 MB)\n' "dist/inclical/ (bundle)" "$(mb dist/inclical)"
printf '%-44s %6s MB   (target ≤ 110 MB)\n' "$tarball" "$(mb "$tarball")"
printf '%-44s %6s MB\n' "$deb" "$(mb "$deb")"
printf 'build time: bundle %d s, packages %d s, total %d s\n\n' \
  $((t_bundle - t0)) $((t_end - t_bundle)) $((t_end - t0))

bash installer/smoke.sh dist/inclical/inclical
