# PyInstaller spec: one-folder bundle of the workstation with its resources.
# Build with installer/build.sh; the target machine still needs libgl1, libegl1 and a font.
from pathlib import Path

root = Path(SPECPATH).parent
a = Analysis(
    [str(root / "installer" / "entry.py")],
    pathex=[str(root)],
    datas=[(str(root / "resources"), "resources")],
    hiddenimports=["app.gui.main", "app.workflow.replay", "app.probe.commands", "app.commands",
                   "app.report.certificate", "serial.tools.list_ports"],
    excludes=["tkinter", "PySide6.QtWebEngineCore", "PySide6.Qt3DCore"],
)
pyz = PYZ(a.pure)
exe = EXE(pyz, a.scripts, [], exclude_binaries=True, name="inclical", console=True)
coll = COLLECT(exe, a.binaries, a.datas, name="inclical")
