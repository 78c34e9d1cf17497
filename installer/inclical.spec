# PyInstaller spec: the one-folder bundle of the workstation (dist/inclical/).
# Build it with installer/build.sh, which also packs the .tar.gz and the .deb and smoke-tests
# them. The target machine still needs libGL, libEGL, the xcb libraries and a font (the .deb
# declares them).
import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_data_files, copy_metadata

root = Path(SPECPATH).parent
windows = sys.platform == "win32"

# What the bundle does not use: test and build tools, Qt modules we never import, and the Qt
# plugins of platforms a bench PC does not run (Wayland compositors' client shells, EGLFS
# kiosks, evdev input, network information, TLS back-ends, the GTK theme and its libraries).
EXCLUDED_MODULES = [
    "tkinter", "pytest", "_pytest", "pytestqt", "hypothesis", "mypy", "ruff", "PyInstaller", "pip",
    "PySide6.QtWebEngineCore", "PySide6.Qt3DCore", "PySide6.QtQml", "PySide6.QtQuick", "PySide6.QtNetwork",
    "PySide6.QtDBus",
]
EXCLUDED_PLUGIN_DIRS = (
    "wayland-decoration-client", "wayland-graphics-integration-client", "wayland-shell-integration",
    "egldeviceintegrations", "generic", "networkinformation", "tls", "platformthemes",
)
# (the GTK theme's text stack — cairo, pango, harfbuzz and theirs — is needed by nothing else:
# Qt draws text with its own HarfBuzz; the EGLFS/GBM libraries serve the dropped kiosk plugins)
EXCLUDED_LIBS = ("libQt6WaylandClient", "libQt6WlShellIntegration", "libQt6EglFs", "libQt6Network",
                 "libgtk-3", "libgdk-3", "libatk", "libgdk_pixbuf", "libepoxy", "libcairo", "libpango",
                 "libharfbuzz", "libthai", "libdatrie", "libfribidi", "libgraphite2", "libpixman", "libgbm",
                 "libjpeg")
# Qt's own catalogues: only the languages the program speaks (qtbase_ru for its dialogs)
KEPT_QT_TRANSLATIONS = ("qt_ru.qm", "qt_en.qm", "qtbase_ru.qm", "qtbase_en.qm")


def wanted(dest: str) -> bool:
    d = dest.replace("\\", "/")
    if "/Qt/plugins/" in d and any(f"/Qt/plugins/{p}/" in d for p in EXCLUDED_PLUGIN_DIRS):
        return False
    if "/Qt/plugins/platforms/" in d and not any(k in d for k in ("qxcb", "qoffscreen", "qminimal", "qwindows")):
        return False
    if "/Qt/plugins/imageformats/" in d and not any(k in d for k in ("qsvg", "qico")):
        return False  # PNG is built into Qt; SVG for the icon, ICO for Windows
    if "/Qt/translations/" in d and not d.endswith(KEPT_QT_TRANSLATIONS):
        return False
    name = d.rsplit("/", 1)[-1]
    return not name.startswith(EXCLUDED_LIBS)


a = Analysis(
    [str(root / "installer" / "entry.py")],
    pathex=[str(root)],
    # resources/ is the package inclical_resources (setup.py); the metadata gives app.__version__;
    # the registry's Alembic scripts are loaded from files by path, so they ship as data;
    # pygeomag reads its World Magnetic Model coefficients (*.COF) from its package folder
    datas=[(str(root / "resources"), "inclical_resources"), *copy_metadata("inclical"),
           (str(root / "app" / "registry" / "migrations"), "app/registry/migrations"),
           *collect_data_files("pygeomag", includes=["**/*.COF"])],
    hiddenimports=["app.gui.main", "app.workflow.replay", "app.probe.commands", "app.commands",
                   "app.report.certificate", "serial.tools.list_ports", "app.desk", "app.registry.schema",
                   "sqlalchemy.dialects.sqlite", "sqlalchemy.dialects.postgresql.psycopg", "psycopg",
                   "alembic.runtime.migration", "alembic.ddl.sqlite", "alembic.ddl.postgresql",
                   "pygeomag"],
    excludes=EXCLUDED_MODULES,
)
a.binaries = [b for b in a.binaries if wanted(b[0])]
a.datas = [d for d in a.datas if wanted(d[0])]

pyz = PYZ(a.pure)
# no strip here: stripping every library breaks the wheels' auditwheel-patched ones (numpy's
# OpenBLAS); build.sh strips only the debug information of the libraries that carry it
exe = EXE(pyz, a.scripts, [], exclude_binaries=True, name="inclical", console=True,
          icon=str(root / "build" / "icons" / "inclical.ico") if windows else None)
exes = [exe]
if windows:
    # the Start-menu entry starts the workstation without a console window; `inclical` (the
    # console program) stays for the command line
    gui = Analysis([str(root / "installer" / "entry_gui.py")], pathex=[str(root)], excludes=EXCLUDED_MODULES)
    exes.append(EXE(PYZ(gui.pure), gui.scripts, [], exclude_binaries=True, name="inclical-gui", console=False,
                    icon=str(root / "build" / "icons" / "inclical.ico")))
coll = COLLECT(*exes, a.binaries, a.datas, name="inclical")
