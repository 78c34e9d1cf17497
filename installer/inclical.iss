; Inno Setup 6 script: the Windows installer of the inclical workstation.
;
; It cannot be built on the Linux build machine; on a Windows PC with Python 3.11+ and
; Inno Setup 6 (iscc.exe on PATH), from a clean clone:
;
;   py -3.11 -m venv .venv
;   .venv\Scripts\python -m pip install -e .[test] "pyinstaller>=6"
;   .venv\Scripts\python installer\make_icons.py build\icons
;   .venv\Scripts\python -m PyInstaller --noconfirm --clean --distpath dist --workpath build\pyinstaller installer\inclical.spec
;   iscc /DAppVersion=0.1.0 installer\inclical.iss
;
; The spec builds two programs into dist\inclical\: inclical-gui.exe (the workstation, no
; console window: the Start-menu and desktop entries) and inclical.exe (the command line:
; solve, apply, review, registry ...). The installer puts the folder under Program Files,
; adds the folder to the user's PATH on request so `inclical` works in a terminal, and
; leaves settings, sessions, certificates and the registry (in the user's AppData) on
; uninstall. The result is dist\inclical-<version>-setup.exe.

#ifndef AppVersion
  #define AppVersion "0.1.0"
#endif

[Setup]
AppId={{6F0B7C1E-3A52-4C1D-9E8B-1C2D7A4E5F60}
AppName=inclical
AppVersion={#AppVersion}
AppVerName=inclical {#AppVersion}
AppPublisher=inclical developers
DefaultDirName={autopf}\inclical
DefaultGroupName=inclical
DisableProgramGroupPage=yes
; one folder from PyInstaller, relative to this script
SourceDir=..
OutputDir=dist
OutputBaseFilename=inclical-{#AppVersion}-setup
SetupIconFile=build\icons\inclical.ico
UninstallDisplayIcon={app}\inclical-gui.exe
Compression=lzma2/max
SolidCompression=yes
ArchitecturesAllowed=x64compatible
ArchitecturesInstallIn64BitMode=x64compatible
PrivilegesRequiredOverridesAllowed=dialog
ChangesEnvironment=yes
WizardStyle=modern

[Languages]
Name: "en"; MessagesFile: "compiler:Default.isl"
Name: "ru"; MessagesFile: "compiler:Languages\Russian.isl"

[CustomMessages]
en.AddToPath=Add the inclical command to PATH (for the command line)
ru.AddToPath=Добавить команду inclical в PATH (для командной строки)
en.Workstation=inclical workstation
ru.Workstation=Рабочее место inclical
en.Simulator=inclical with the probe simulator
ru.Simulator=inclical с имитатором прибора

[Tasks]
Name: "desktopicon"; Description: "{cm:CreateDesktopIcon}"; GroupDescription: "{cm:AdditionalIcons}"
Name: "addtopath"; Description: "{cm:AddToPath}"; Flags: unchecked

[Files]
Source: "dist\inclical\*"; DestDir: "{app}"; Flags: ignoreversion recursesubdirs createallsubdirs

[Icons]
Name: "{group}\{cm:Workstation}"; Filename: "{app}\inclical-gui.exe"
Name: "{group}\{cm:Simulator}"; Filename: "{app}\inclical-gui.exe"; Parameters: "--simulator"
Name: "{group}\{cm:UninstallProgram,inclical}"; Filename: "{uninstallexe}"
Name: "{autodesktop}\{cm:Workstation}"; Filename: "{app}\inclical-gui.exe"; Tasks: desktopicon

[Registry]
; the user's PATH (HKCU) when installed for one user, the machine's otherwise
Root: HKA; Subkey: "{code:EnvKey}"; ValueType: expandsz; ValueName: "Path"; \
  ValueData: "{olddata};{app}"; Tasks: addtopath; Check: NeedsAddPath(ExpandConstant('{app}'))

[Run]
Filename: "{app}\inclical-gui.exe"; Parameters: "--simulator"; Description: "{cm:LaunchProgram,inclical}"; \
  Flags: nowait postinstall skipifsilent

[Code]
function EnvKey(Param: String): String;
begin
  if IsAdminInstallMode then
    Result := 'SYSTEM\CurrentControlSet\Control\Session Manager\Environment'
  else
    Result := 'Environment';
end;

function NeedsAddPath(Dir: String): Boolean;
var
  Paths: String;
begin
  if not RegQueryStringValue(HKA, EnvKey(''), 'Path', Paths) then
    Paths := '';
  Result := Pos(';' + Uppercase(Dir) + ';', ';' + Uppercase(Paths) + ';') = 0;
end;
