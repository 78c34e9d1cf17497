# PyInstaller spec: one-folder bundle of the workstation with its resources.
# Build with installer/build.sh; the target machine still needs libgl1, libegl1 and a font.
from pathlib import Path

from PyInstaller.utils.hooks import copy_metadata

root = Path(SPECPATH).parent
a = Analysis(
    [str(root / "installer" / "entry.py")],
    pathex=[str(root)],
    # resources/ is the package inclical_resources (setup.py); the metadata gives app.__version__;
    # the registry's Alembic scripts are loaded from files by path, so they ship as data
    datas=[(str(root / "resources"), "inclical_resources"), *copy_metadata("inclical"),
           (str(root / "app" / "registry" / "migrations"), "app/registry/migrations"),
           (str(root / "app" / "registry" / "drift_limits.json"), "app/registry")],
    hiddenimports=["app.gui.main", "app.workflow.replay", "app.probe.commands", "app.commands",
                   "app.report.certificate", "serial.tools.list_ports", "app.desk", "app.registry.schema",
                   "sqlalchemy.dialects.sqlite", "sqlalchemy.dialects.postgresql.psycopg", "psycopg",
                   "alembic.runtime.migration", "alembic.ddl.sqlite", "alembic.ddl.postgresql"],
    excludes=["tkinter", "PySide6.QtWebEngineCore", "PySide6.Qt3DCore"],
)
pyz = PYZ(a.pure)
exe = EXE(pyz, a.scripts, [], exclude_binaries=True, name="inclical", console=True)
coll = COLLECT(exe, a.binaries, a.datas, name="inclical")
