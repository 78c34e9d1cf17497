<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>Absent</name>
    <message>
        <source>not given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reported by the probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no frames yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>undefined (vertical)</source>
        <translation type="unfinished">undefined (vertical)</translation>
    </message>
    <message>
        <source>not read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no quadrant reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no limb reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not in the fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not in this calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>whole calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not issued yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not issued</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no mark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no link</source>
        <translation>no link</translation>
    </message>
</context>
<context>
    <name>CapturePage</name>
    <message>
        <source>Set the stand</source>
        <translation>Set the stand</translation>
    </message>
    <message>
        <source>Zenith / sweep dial:</source>
        <translation>Zenith / sweep dial:</translation>
    </message>
    <message>
        <source>Azimuth limb:</source>
        <translation>Azimuth limb:</translation>
    </message>
    <message>
        <source>Toolface mark:</source>
        <translation>Toolface mark:</translation>
    </message>
    <message>
        <source>Zenith angle to set on the stand&apos;s zenith (sweep) dial, in degrees: 0° is the probe pointing straight down, 90° horizontal</source>
        <translation>Zenith angle to set on the stand&apos;s zenith (sweep) dial, in degrees: 0° is the probe pointing straight down, 90° horizontal</translation>
    </message>
    <message>
        <source>Azimuth to set on the stand&apos;s azimuth limb, in degrees from the limb&apos;s zero; set it precisely — the magnetometer calibration relies on it</source>
        <translation>Azimuth to set on the stand&apos;s azimuth limb, in degrees from the limb&apos;s zero; set it precisely — the magnetometer calibration relies on it</translation>
    </message>
    <message>
        <source>Toolface (rotation of the probe about its own axis) to set on the toolface mark, in degrees</source>
        <translation>Toolface (rotation of the probe about its own axis) to set on the toolface mark, in degrees</translation>
    </message>
    <message>
        <source>Live readout</source>
        <translation>Live readout</translation>
    </message>
    <message>
        <source>Zenith:</source>
        <translation>Zenith:</translation>
    </message>
    <message>
        <source>The probe&apos;s zenith angle now, from its accelerometers, in degrees (0° = vertical, down)</source>
        <translation>The probe&apos;s zenith angle now, from its accelerometers, in degrees (0° = vertical, down)</translation>
    </message>
    <message>
        <source>Azimuth:</source>
        <translation>Azimuth:</translation>
    </message>
    <message>
        <source>The probe&apos;s magnetic azimuth now, in degrees clockwise from magnetic north; undefined when the probe is vertical</source>
        <translation>The probe&apos;s magnetic azimuth now, in degrees clockwise from magnetic north; undefined when the probe is vertical</translation>
    </message>
    <message>
        <source>Toolface:</source>
        <translation>Toolface:</translation>
    </message>
    <message>
        <source>The probe&apos;s rotation about its axis now, in degrees; undefined when the probe is vertical</source>
        <translation>The probe&apos;s rotation about its axis now, in degrees; undefined when the probe is vertical</translation>
    </message>
    <message>
        <source>Temperature:</source>
        <translation>Temperature:</translation>
    </message>
    <message>
        <source>The probe&apos;s internal temperature, in °C</source>
        <translation>The probe&apos;s internal temperature, in °C</translation>
    </message>
    <message>
        <source>dashed grey: asked · blue: live</source>
        <translation>dashed grey: asked · blue: live</translation>
    </message>
    <message>
        <source>Zenith on the quadrant:</source>
        <translation>Zenith on the quadrant:</translation>
    </message>
    <message>
        <source>enter</source>
        <translation>enter</translation>
    </message>
    <message>
        <source>The zenith angle read on the quadrant (the reference level) at this verification position, in degrees</source>
        <translation>The zenith angle read on the quadrant (the reference level) at this verification position, in degrees</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Move the stand (simulator)</source>
        <translation>Move the stand (simulator)</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Capture</translation>
    </message>
    <message>
        <source>Capture anyway…</source>
        <translation>Capture anyway…</translation>
    </message>
    <message>
        <source>Redo the last capture</source>
        <translation>Redo the last capture</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>Skip</translation>
    </message>
    <message>
        <source>Finish: go to solve</source>
        <translation>Finish: go to solve</translation>
    </message>
    <message>
        <source>Capture automatically when still</source>
        <translation>Capture automatically when still</translation>
    </message>
    <message>
        <source>Stage 1 — accelerometers</source>
        <translation>Stage 1 — accelerometers</translation>
    </message>
    <message>
        <source>Stage 2 — magnetometers</source>
        <translation>Stage 2 — magnetometers</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Verification</translation>
    </message>
    <message>
        <source>{0}: position {1} ({2} of {3})</source>
        <translation>{0}: position {1} ({2} of {3})</translation>
    </message>
    <message>
        <source>90° (horizontal, by the quadrant)</source>
        <translation>90° (horizontal, by the quadrant)</translation>
    </message>
    <message>
        <source>{0:.0f}° (precisely)</source>
        <translation>{0:.0f}° (precisely)</translation>
    </message>
    <message>
        <source>rotate to ≈ {0:.0f}°</source>
        <translation>rotate to ≈ {0:.0f}°</translation>
    </message>
    <message>
        <source>Tool horizontal (set it with the quadrant). Rotate the tool about its axis to the toolface below.</source>
        <translation>Tool horizontal (set it with the quadrant). Rotate the tool about its axis to the toolface below.</translation>
    </message>
    <message>
        <source>Toolface mark {0:.0f}°; sweep the zenith dial in the zenith plane to the value below.</source>
        <translation>Toolface mark {0:.0f}°; sweep the zenith dial in the zenith plane to the value below.</translation>
    </message>
    <message>
        <source>Set the zenith, then the azimuth limb precisely, then the toolface mark.</source>
        <translation>Set the zenith, then the azimuth limb precisely, then the toolface mark.</translation>
    </message>
    <message>
        <source>A position not used for calibration: set it, then read the zenith on the quadrant and enter it below.</source>
        <translation>A position not used for calibration: set it, then read the zenith on the quadrant and enter it below.</translation>
    </message>
    <message>
        <source>Readout from the preliminary calibration (stage 1).</source>
        <translation>Readout from the preliminary calibration (stage 1).</translation>
    </message>
    <message>
        <source>Calibrated readout.</source>
        <translation>Calibrated readout.</translation>
    </message>
    <message>
        <source>Rough readout (not yet calibrated): a few degrees off is normal.</source>
        <translation>Rough readout (not yet calibrated): a few degrees off is normal.</translation>
    </message>
    <message>
        <source>Probe link {0} — capture waits; everything captured is saved.</source>
        <translation>Probe link {0} — capture waits; everything captured is saved.</translation>
    </message>
    <message>
        <source>Still. {0}</source>
        <translation>Still. {0}</translation>
    </message>
    <message>
        <source>Still, but not at the asked position — see below</source>
        <translation>Still, but not at the asked position — see below</translation>
    </message>
    <message>
        <source>Still — ready to capture</source>
        <translation>Still — ready to capture</translation>
    </message>
    <message>
        <source>Moving — wait until the probe is still</source>
        <translation>Moving — wait until the probe is still</translation>
    </message>
    <message>
        <source>Capture anyway</source>
        <translation>Capture anyway</translation>
    </message>
    <message>
        <source>The position check failed. Why capture anyway? (stored with the position)</source>
        <translation>The position check failed. Why capture anyway? (stored with the position)</translation>
    </message>
    <message>
        <source>A reason is needed to override the position check.</source>
        <translation>A reason is needed to override the position check.</translation>
    </message>
</context>
<context>
    <name>Check</name>
    <message>
        <source>zenith</source>
        <translation>zenith</translation>
    </message>
    <message>
        <source>toolface</source>
        <translation>toolface</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>azimuth</translation>
    </message>
    <message>
        <source>{0} reads ≈ {1:.0f}°, asked {2:.0f}°</source>
        <translation>{0} reads ≈ {1:.0f}°, asked {2:.0f}°</translation>
    </message>
    <message>
        <source>({0:+.1f}° off)</source>
        <translation>({0:+.1f}° off)</translation>
    </message>
    <message>
        <source>gravity lies {0:.1f}° out of the plane of the other positions (check the zenith in plane 0, the toolface mark in planes 1–2)</source>
        <translation>gravity lies {0:.1f}° out of the plane of the other positions (check the zenith in plane 0, the toolface mark in planes 1–2)</translation>
    </message>
    <message>
        <source>{0}: the probe is not at the asked attitude: {1}.</source>
        <translation>{0}: the probe is not at the asked attitude: {1}.</translation>
    </message>
    <message>
        <source>The probe is not at the asked attitude: {0}.</source>
        <translation>The probe is not at the asked attitude: {0}.</translation>
    </message>
</context>
<context>
    <name>ConnectPage</name>
    <message>
        <source>Your user may not open {0}. On Linux serial ports belong to the dialout group; add yourself to it once with
    sudo usermod -aG dialout $USER
then log out and in again (or restart the PC) and press Connect.</source>
        <translation>Your user may not open {0}. On Linux serial ports belong to the dialout group; add yourself to it once with
    sudo usermod -aG dialout $USER
then log out and in again (or restart the PC) and press Connect.</translation>
    </message>
    <message>
        <source>{0} is held by another program (a terminal, another workstation) or your user may not open it: close the other program and press Connect.</source>
        <translation>{0} is held by another program (a terminal, another workstation) or your user may not open it: close the other program and press Connect.</translation>
    </message>
    <message>
        <source>{0} is in use by another program: close it and press Connect.</source>
        <translation>{0} is in use by another program: close it and press Connect.</translation>
    </message>
    <message>
        <source>No such port: is the probe&apos;s cable plugged in? Press Refresh to list the ports present now.</source>
        <translation>No such port: is the probe&apos;s cable plugged in? Press Refresh to list the ports present now.</translation>
    </message>
    <message>
        <source>Connect the probe</source>
        <translation>Connect the probe</translation>
    </message>
    <message>
        <source>Connect the probe&apos;s cable to the workstation, choose its port and press Connect. Without a probe, use the built-in simulator.</source>
        <translation>Connect the probe&apos;s cable to the workstation, choose its port and press Connect. Without a probe, use the built-in simulator.</translation>
    </message>
    <message>
        <source>Probe link</source>
        <translation>Probe link</translation>
    </message>
    <message>
        <source>Probe simulator (in this program)</source>
        <translation>Probe simulator (in this program)</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>Serial port</translation>
    </message>
    <message>
        <source>e.g. /dev/ttyUSB0, COM3 or socket://127.0.0.1:7000</source>
        <translation>e.g. /dev/ttyUSB0, COM3 or socket://127.0.0.1:7000</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Refresh</translation>
    </message>
    <message>
        <source>List the serial ports present now (after plugging in the cable)</source>
        <translation>List the serial ports present now (after plugging in the cable)</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Port:</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>Baud rate:</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <source>Next: session details</source>
        <translation>Next: session details</translation>
    </message>
    <message>
        <source>Cannot list the serial ports: {0}</source>
        <translation>Cannot list the serial ports: {0}</translation>
    </message>
    <message>
        <source>No serial port found: plug in the probe&apos;s adapter and press Refresh, or type a device path or URL (socket://HOST:PORT).</source>
        <translation>No serial port found: plug in the probe&apos;s adapter and press Refresh, or type a device path or URL (socket://HOST:PORT).</translation>
    </message>
    <message>
        <source>{0} serial port(s) found; open the list to choose.</source>
        <translation>{0} serial port(s) found; open the list to choose.</translation>
    </message>
    <message>
        <source>Enter the serial port (or choose the simulator).</source>
        <translation>Enter the serial port (or choose the simulator).</translation>
    </message>
    <message>
        <source>Cannot open the probe link: {0}</source>
        <translation>Cannot open the probe link: {0}</translation>
    </message>
    <message>
        <source>Link state: {0}</source>
        <translation>Link state: {0}</translation>
    </message>
</context>
<context>
    <name>DeskWindow</name>
    <message>
        <source>inclical — supervisor&apos;s desk</source>
        <translation>inclical — supervisor&apos;s desk</translation>
    </message>
    <message>
        <source>Registry: {0}</source>
        <translation>Registry: {0}</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Review</translation>
    </message>
    <message>
        <source>Registry</source>
        <translation>Registry</translation>
    </message>
</context>
<context>
    <name>DetailsPage</name>
    <message>
        <source>Session details</source>
        <translation>Session details</translation>
    </message>
    <message>
        <source>Probe and operator</source>
        <translation>Probe and operator</translation>
    </message>
    <message>
        <source>Probe model:</source>
        <translation>Probe model:</translation>
    </message>
    <message>
        <source>Serial number:</source>
        <translation>Serial number:</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Operator:</translation>
    </message>
    <message>
        <source>Stand:</source>
        <translation>Stand:</translation>
    </message>
    <message>
        <source>Stage 1 azimuth limb:</source>
        <translation>Stage 1 azimuth limb:</translation>
    </message>
    <message>
        <source>Verification positions after stage 2</source>
        <translation>Verification positions after stage 2</translation>
    </message>
    <message>
        <source>Site and geomagnetic field</source>
        <translation>Site and geomagnetic field</translation>
    </message>
    <message>
        <source>nT</source>
        <translation>nT</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>not set</translation>
    </message>
    <message>
        <source>From the geomagnetic model</source>
        <translation>From the geomagnetic model</translation>
    </message>
    <message>
        <source>Site:</source>
        <translation>Site:</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>Latitude:</translation>
    </message>
    <message>
        <source>Longitude:</source>
        <translation>Longitude:</translation>
    </message>
    <message>
        <source>Date (YYYY-MM-DD):</source>
        <translation>Date (YYYY-MM-DD):</translation>
    </message>
    <message>
        <source>Total field:</source>
        <translation>Total field:</translation>
    </message>
    <message>
        <source>Dip:</source>
        <translation>Dip:</translation>
    </message>
    <message>
        <source>Declination:</source>
        <translation>Declination:</translation>
    </message>
    <message>
        <source>Every capture is written to this file at once; a new file per probe and day (serial, date, counter) unless you choose one</source>
        <translation>Every capture is written to this file at once; a new file per probe and day (serial, date, counter) unless you choose one</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Session file:</source>
        <translation>Session file:</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Open and resume…</source>
        <translation>Open and resume…</translation>
    </message>
    <message>
        <source>Start the calibration</source>
        <translation>Start the calibration</translation>
    </message>
    <message>
        <source>The azimuth limb&apos;s setting for every stage 1 (accelerometer) position, in degrees; the plan&apos;s default is 45°</source>
        <translation>The azimuth limb&apos;s setting for every stage 1 (accelerometer) position, in degrees; the plan&apos;s default is 45°</translation>
    </message>
    <message>
        <source>The calibration stand&apos;s name or inventory number (printed on the certificate)</source>
        <translation>The calibration stand&apos;s name or inventory number (printed on the certificate)</translation>
    </message>
    <message>
        <source>The site&apos;s geographic latitude in degrees, north positive (for the geomagnetic model)</source>
        <translation>The site&apos;s geographic latitude in degrees, north positive (for the geomagnetic model)</translation>
    </message>
    <message>
        <source>The site&apos;s geographic longitude in degrees, east positive (for the geomagnetic model)</source>
        <translation>The site&apos;s geographic longitude in degrees, east positive (for the geomagnetic model)</translation>
    </message>
    <message>
        <source>Magnitude of the Earth&apos;s magnetic field at the stand, in nanotesla (nT); the magnetometers are scaled to it</source>
        <translation>Magnitude of the Earth&apos;s magnetic field at the stand, in nanotesla (nT); the magnetometers are scaled to it</translation>
    </message>
    <message>
        <source>Magnetic dip (inclination): the field&apos;s angle below the horizontal, in degrees; positive in the northern hemisphere</source>
        <translation>Magnetic dip (inclination): the field&apos;s angle below the horizontal, in degrees; positive in the northern hemisphere</translation>
    </message>
    <message>
        <source>Magnetic declination: the angle from true north to magnetic north, in degrees, east positive</source>
        <translation>Magnetic declination: the angle from true north to magnetic north, in degrees, east positive</translation>
    </message>
    <message>
        <source>Cannot look up the field: {0} is not a date YYYY-MM-DD.</source>
        <translation>Cannot look up the field: {0} is not a date YYYY-MM-DD.</translation>
    </message>
    <message>
        <source>Cannot look up the field: {0}</source>
        <translation>Cannot look up the field: {0}</translation>
    </message>
    <message>
        <source>No geomagnetic model is installed; enter the lab&apos;s values.</source>
        <translation>No geomagnetic model is installed; enter the lab&apos;s values.</translation>
    </message>
    <message>
        <source>Values from {0} for {1}; edit them if the lab has better ones.</source>
        <translation>Values from {0} for {1}; edit them if the lab has better ones.</translation>
    </message>
    <message>
        <source>Session file</source>
        <translation>Session file</translation>
    </message>
    <message>
        <source>Sessions (*.session.json *.json)</source>
        <translation>Sessions (*.session.json *.json)</translation>
    </message>
    <message>
        <source>Cannot write the session file: {0}</source>
        <translation>Cannot write the session file: {0}</translation>
    </message>
    <message>
        <source>Cannot resume: {0}</source>
        <translation>Cannot resume: {0}</translation>
    </message>
    <message>
        <source>Open a session</source>
        <translation>Open a session</translation>
    </message>
</context>
<context>
    <name>ExportPage</name>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Writes calibration.json into a new folder of its own (serial, date, counter) under the folder below; when the calibration is accepted, also the session and the draft certificate (certificate.pdf), and registers it for the supervisor&apos;s approval.</source>
        <translation>Writes calibration.json into a new folder of its own (serial, date, counter) under the folder below; when the calibration is accepted, also the session and the draft certificate (certificate.pdf), and registers it for the supervisor&apos;s approval.</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <source>Calibrations folder:</source>
        <translation>Calibrations folder:</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Export folder</source>
        <translation>Export folder</translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation>Exporting…</translation>
    </message>
    <message>
        <source>Done: the calibration and its certificate are in {0}.</source>
        <translation>Done: the calibration and its certificate are in {0}.</translation>
    </message>
    <message>
        <source>calibration.json is in {0}, marked not accepted; no certificate was issued (the quality gates failed).</source>
        <translation>calibration.json is in {0}, marked not accepted; no certificate was issued (the quality gates failed).</translation>
    </message>
    <message>
        <source>Not registered: {0}</source>
        <translation>Not registered: {0}</translation>
    </message>
    <message>
        <source>The registry is out of reach ({0}); the registration is pending: run inclical registry sync {1} when it is back.</source>
        <translation>The registry is out of reach ({0}); the registration is pending: run inclical registry sync {1} when it is back.</translation>
    </message>
    <message>
        <source>Registered as pending review.</source>
        <translation>Registered as pending review.</translation>
    </message>
    <message>
        <source>Export failed: {0}</source>
        <translation>Export failed: {0}</translation>
    </message>
</context>
<context>
    <name>Folders</name>
    <message>
        <source>Folder not writable</source>
        <translation>Folder not writable</translation>
    </message>
    <message>
        <source>The workstation cannot write to the folder
{0}

{1}.

Choose another folder (Browse…), or ask the PC&apos;s administrator for write access to this one. Nothing was written.</source>
        <translation>The workstation cannot write to the folder
{0}

{1}.

Choose another folder (Browse…), or ask the PC&apos;s administrator for write access to this one. Nothing was written.</translation>
    </message>
</context>
<context>
    <name>Link</name>
    <message>
        <source>connecting</source>
        <translation>connecting</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>streaming</translation>
    </message>
    <message>
        <source>stalled (no frames)</source>
        <translation>stalled (no frames)</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>disconnected</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>reconnecting</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>closed</translation>
    </message>
</context>
<context>
    <name>LivePlots</name>
    <message>
        <source>Raw channels (counts)</source>
        <translation>Raw channels (counts)</translation>
    </message>
    <message>
        <source>|g| and |b| (counts)</source>
        <translation>|g| and |b| (counts)</translation>
    </message>
    <message>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
</context>
<context>
    <name>LogDock</name>
    <message>
        <source>CRITICAL</source>
        <translation>CRITICAL</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>ERROR</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>WARNING</translation>
    </message>
    <message>
        <source>INFO</source>
        <translation>INFO</translation>
    </message>
    <message>
        <source>(traceback in the log file)</source>
        <translation>(traceback in the log file)</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>inclical — inclinometer calibration</source>
        <translation>inclical — inclinometer calibration</translation>
    </message>
    <message>
        <source>1. Probe connection</source>
        <translation>1. Probe connection</translation>
    </message>
    <message>
        <source>2. Session details</source>
        <translation>2. Session details</translation>
    </message>
    <message>
        <source>3. Positions</source>
        <translation>3. Positions</translation>
    </message>
    <message>
        <source>4. Solve</source>
        <translation>4. Solve</translation>
    </message>
    <message>
        <source>5. Results</source>
        <translation>5. Results</translation>
    </message>
    <message>
        <source>6. Export</source>
        <translation>6. Export</translation>
    </message>
    <message>
        <source>Probe link log</source>
        <translation>Probe link log</translation>
    </message>
    <message>
        <source>Settings not saved: {0}</source>
        <translation>Settings not saved: {0}</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>&amp;New session</translation>
    </message>
    <message>
        <source>&amp;Open a session or recording…</source>
        <translation>&amp;Open a session or recording…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <source>Probe link &amp;log</source>
        <translation>Probe link &amp;log</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>&amp;Manual</translation>
    </message>
    <message>
        <source>&amp;About inclical</source>
        <translation>&amp;About inclical</translation>
    </message>
    <message>
        <source>About inclical</source>
        <translation>About inclical</translation>
    </message>
    <message>
        <source>inclical {0}
Calibration workstation for inclinometer probes (hybrid method).</source>
        <translation>inclical {0}
Calibration workstation for inclinometer probes (hybrid method).</translation>
    </message>
    <message>
        <source>Settings: {0}
Sessions: {1}
Calibrations: {2}
Log: {3}</source>
        <translation>Settings: {0}
Sessions: {1}
Calibrations: {2}
Log: {3}</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>The workstation speaks {0} from its next start.</source>
        <translation>The workstation speaks {0} from its next start.</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Clear the list</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(none yet)</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>New session</translation>
    </message>
    <message>
        <source>Open a session or recording</source>
        <translation>Open a session or recording</translation>
    </message>
    <message>
        <source>Sessions and recordings (*.session.json *.json *.inclrec);;Sessions (*.session.json *.json);;Recordings (*.inclrec)</source>
        <translation>Sessions and recordings (*.session.json *.json *.inclrec);;Sessions (*.session.json *.json);;Recordings (*.inclrec)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Open</translation>
    </message>
    <message>
        <source>Wait for the solve or export to end (or cancel it) before opening another session.</source>
        <translation>Wait for the solve or export to end (or cancel it) before opening another session.</translation>
    </message>
    <message>
        <source>{0} is not there any more (moved or deleted); it is taken off the recent list.</source>
        <translation>{0} is not there any more (moved or deleted); it is taken off the recent list.</translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>Cannot open the session</translation>
    </message>
    <message>
        <source>Cannot open the recording</source>
        <translation>Cannot open the recording</translation>
    </message>
    <message>
        <source>Cannot replay the recording</source>
        <translation>Cannot replay the recording</translation>
    </message>
    <message>
        <source>Recording replayed</source>
        <translation>Recording replayed</translation>
    </message>
    <message>
        <source>{0}

The captures so far are in {1}; connect the probe to capture the rest.</source>
        <translation>{0}

The captures so far are in {1}; connect the probe to capture the rest.</translation>
    </message>
    <message>
        <source>Replayed {0} into {1}.</source>
        <translation>Replayed {0} into {1}.</translation>
    </message>
    <message>
        <source>{0} — inclical</source>
        <translation>{0} — inclical</translation>
    </message>
    <message>
        <source>Simulator operator</source>
        <translation>Simulator operator</translation>
    </message>
    <message>
        <source>Probe: {0}</source>
        <translation>Probe: {0}</translation>
    </message>
    <message>
        <source>Quit before the export of the session {0}?</source>
        <translation>Quit before the export of the session {0}?</translation>
    </message>
    <message>
        <source>Quit inclical?</source>
        <translation>Quit inclical?</translation>
    </message>
    <message>
        <source>Quit in the middle of the session {0} ({1} of {2} positions captured)?</source>
        <translation>Quit in the middle of the session {0} ({1} of {2} positions captured)?</translation>
    </message>
    <message>
        <source>Every capture is already saved in the session file; File ▸ Open recent resumes it at the first missing position.</source>
        <translation>Every capture is already saved in the session file; File ▸ Open recent resumes it at the first missing position.</translation>
    </message>
    <message>
        <source>The solve running now is cancelled; solve again after resuming.</source>
        <translation>The solve running now is cancelled; solve again after resuming.</translation>
    </message>
    <message>
        <source>The export running now is cancelled; export again after resuming.</source>
        <translation>The export running now is cancelled; export again after resuming.</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Quit</translation>
    </message>
</context>
<context>
    <name>ManualDialog</name>
    <message>
        <source>inclical manual</source>
        <translation>inclical manual</translation>
    </message>
    <message>
        <source>The manual cannot be read: {0}</source>
        <translation>The manual cannot be read: {0}</translation>
    </message>
</context>
<context>
    <name>ProbeView</name>
    <message>
        <source>Zenith (side view)</source>
        <translation>Zenith (side view)</translation>
    </message>
    <message>
        <source>Azimuth (top view)</source>
        <translation>Azimuth (top view)</translation>
    </message>
    <message>
        <source>Toolface (looking downhole)</source>
        <translation>Toolface (looking downhole)</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>high side</source>
        <translation>high side</translation>
    </message>
</context>
<context>
    <name>ProgressGrid</name>
    <message>
        <source>A plane 0</source>
        <translation>A plane 0</translation>
    </message>
    <message>
        <source>A plane 1</source>
        <translation>A plane 1</translation>
    </message>
    <message>
        <source>A plane 2</source>
        <translation>A plane 2</translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation>Magnetometers</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Verification</translation>
    </message>
</context>
<context>
    <name>RegistryBrowser</name>
    <message>
        <source>serial</source>
        <translation>serial</translation>
    </message>
    <message>
        <source>from YYYY-MM-DD</source>
        <translation>from YYYY-MM-DD</translation>
    </message>
    <message>
        <source>to YYYY-MM-DD</source>
        <translation>to YYYY-MM-DD</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>operator</translation>
    </message>
    <message>
        <source>any status</source>
        <translation>any status</translation>
    </message>
    <message>
        <source>pending</source>
        <translation>pending</translation>
    </message>
    <message>
        <source>approved</source>
        <translation>approved</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rejected</translation>
    </message>
    <message>
        <source>superseded</source>
        <translation>superseded</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Search</translation>
    </message>
    <message>
        <source>change since the previous calibration / limit</source>
        <translation>change since the previous calibration / limit</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>calibration</translation>
    </message>
    <message>
        <source>Choose a calibration in the list to plot its probe&apos;s drift</source>
        <translation>Choose a calibration in the list to plot its probe&apos;s drift</translation>
    </message>
    <message>
        <source>accelerometer bias</source>
        <translation>accelerometer bias</translation>
    </message>
    <message>
        <source>accelerometer scale</source>
        <translation>accelerometer scale</translation>
    </message>
    <message>
        <source>accelerometer non-orthogonality</source>
        <translation>accelerometer non-orthogonality</translation>
    </message>
    <message>
        <source>magnetometer bias</source>
        <translation>magnetometer bias</translation>
    </message>
    <message>
        <source>magnetometer scale</source>
        <translation>magnetometer scale</translation>
    </message>
    <message>
        <source>magnetometer non-orthogonality</source>
        <translation>magnetometer non-orthogonality</translation>
    </message>
    <message>
        <source>verification zenith error</source>
        <translation>verification zenith error</translation>
    </message>
    <message>
        <source>verification azimuth error</source>
        <translation>verification azimuth error</translation>
    </message>
    <message>
        <source>No registry is open.</source>
        <translation>No registry is open.</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>unchanged</translation>
    </message>
    <message>
        <source>CHANGED: {0}</source>
        <translation>CHANGED: {0}</translation>
    </message>
    <message>
        <source>missing: {0}</source>
        <translation>missing: {0}</translation>
    </message>
    <message>
        <source>not on this workstation</source>
        <translation>not on this workstation</translation>
    </message>
    <message>
        <source>model</source>
        <translation>model</translation>
    </message>
    <message>
        <source>status</source>
        <translation>status</translation>
    </message>
    <message>
        <source>certificate</source>
        <translation>certificate</translation>
    </message>
    <message>
        <source>calibrated (UTC)</source>
        <translation>calibrated (UTC)</translation>
    </message>
    <message>
        <source>workstation</source>
        <translation>workstation</translation>
    </message>
    <message>
        <source>files</source>
        <translation>files</translation>
    </message>
    <message>
        <source>Drift of probe {0} #{1} over {2} calibrations</source>
        <translation>Drift of probe {0} #{1} over {2} calibrations</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>limit</translation>
    </message>
    <message>
        <source>stand azimuth offset Δα, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>accelerometers</source>
        <translation>accelerometers</translation>
    </message>
    <message>
        <source>magnetometers</source>
        <translation>magnetometers</translation>
    </message>
    <message>
        <source>verification error</source>
        <translation>verification error</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>bias</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>scale</translation>
    </message>
    <message>
        <source>non-orthogonality</source>
        <translation>non-orthogonality</translation>
    </message>
    <message>
        <source>zenith, °</source>
        <translation>zenith, °</translation>
    </message>
    <message>
        <source>azimuth, °</source>
        <translation>azimuth, °</translation>
    </message>
    <message>
        <source>previous calibration without verification</source>
        <translation>previous calibration without verification</translation>
    </message>
    <message>
        <source>no verification error defined</source>
        <translation>no verification error defined</translation>
    </message>
    <message>
        <source>previous calibration: no verification error defined</source>
        <translation>previous calibration: no verification error defined</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>quantity</translation>
    </message>
</context>
<context>
    <name>ResultsPage</name>
    <message>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <source>Stale: positions were captured after this solve. These results do not include them; solve again before the export.</source>
        <translation>Stale: positions were captured after this solve. These results do not include them; solve again before the export.</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Reason</translation>
    </message>
    <message>
        <source>No position was flagged by the quality gates.</source>
        <translation>No position was flagged by the quality gates.</translation>
    </message>
    <message>
        <source>Redo these positions</source>
        <translation>Redo these positions</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Summary</translation>
    </message>
    <message>
        <source>Accelerometer nonlinearity</source>
        <translation>Accelerometer nonlinearity</translation>
    </message>
    <message>
        <source>Magnetometer nonlinearity</source>
        <translation>Magnetometer nonlinearity</translation>
    </message>
    <message>
        <source>{0} axis</source>
        <translation>{0} axis</translation>
    </message>
    <message>
        <source>Residual per position</source>
        <translation>Residual per position</translation>
    </message>
    <message>
        <source>position (plan order)</source>
        <translation>position (plan order)</translation>
    </message>
    <message>
        <source>Residuals</source>
        <translation>Residuals</translation>
    </message>
    <message>
        <source>Verification errors</source>
        <translation>Verification errors</translation>
    </message>
    <message>
        <source>verification position</source>
        <translation>verification position</translation>
    </message>
    <message>
        <source>error, °</source>
        <translation>error, °</translation>
    </message>
    <message>
        <source>Zenith
error, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Azimuth
error, °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification: max |zenith error| {0}, max |azimuth error| {1} ({2} positions)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zenith</source>
        <comment>plot legend</comment>
        <translation type="unfinished">zenith</translation>
    </message>
    <message>
        <source>normalised projection</source>
        <translation>normalised projection</translation>
    </message>
    <message>
        <source>correction, %</source>
        <translation>correction, %</translation>
    </message>
    <message>
        <source>residual, ×10⁻³ of the unit field</source>
        <translation>residual, ×10⁻³ of the unit field</translation>
    </message>
    <message>
        <source>fitted</source>
        <translation>fitted</translation>
    </message>
    <message>
        <source>suspect</source>
        <translation>suspect</translation>
    </message>
    <message>
        <source>azimuth</source>
        <comment>plot legend</comment>
        <translation type="unfinished">azimuth</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Verification</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Next: export</source>
        <translation>Next: export</translation>
    </message>
    <message>
        <source>half-space +</source>
        <translation>half-space +</translation>
    </message>
    <message>
        <source>half-space −</source>
        <translation>half-space −</translation>
    </message>
    <message>
        <source>Calibration accepted</source>
        <translation>Calibration accepted</translation>
    </message>
    <message>
        <source>The calibration failed its quality gates</source>
        <translation>The calibration failed its quality gates</translation>
    </message>
    <message>
        <source>Stand azimuth offset Δα: {0:+.3f}°</source>
        <translation>Stand azimuth offset Δα: {0:+.3f}°</translation>
    </message>
    <message>
        <source>Fitted dip: {0:.3f}°</source>
        <translation>Fitted dip: {0:.3f}°</translation>
    </message>
    <message>
        <source>zenith</source>
        <translation>zenith</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>azimuth</translation>
    </message>
    <message>
        <source>toolface</source>
        <translation>toolface</translation>
    </message>
    <message>
        <source>Expanded uncertainty of the {0} (k = 2, rms over attitudes): {1:.3f}°</source>
        <translation>Expanded uncertainty of the {0} (k = 2, rms over attitudes): {1:.3f}°</translation>
    </message>
    <message>
        <source>Warning: {0}</source>
        <translation>Warning: {0}</translation>
    </message>
</context>
<context>
    <name>ReviewPage</name>
    <message>
        <source>Open calibration folder…</source>
        <translation>Open calibration folder…</translation>
    </message>
    <message>
        <source>No calibration open</source>
        <translation>No calibration open</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>Certificate</translation>
    </message>
    <message>
        <source>Raw positions</source>
        <translation>Raw positions</translation>
    </message>
    <message>
        <source>Decision</source>
        <translation>Decision</translation>
    </message>
    <message>
        <source>your name</source>
        <translation>your name</translation>
    </message>
    <message>
        <source>comment (required to reject), or the reason of a re-issue</source>
        <translation>comment (required to reject), or the reason of a re-issue</translation>
    </message>
    <message>
        <source>Supervisor</source>
        <translation>Supervisor</translation>
    </message>
    <message>
        <source>Comment</source>
        <translation>Comment</translation>
    </message>
    <message>
        <source>Approve and number</source>
        <translation>Approve and number</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Reject</translation>
    </message>
    <message>
        <source>Re-issue with a new number</source>
        <translation>Re-issue with a new number</translation>
    </message>
    <message>
        <source>Calibration folder</source>
        <translation>Calibration folder</translation>
    </message>
    <message>
        <source>No registry: the calibration can be read but not reviewed.</source>
        <translation>No registry: the calibration can be read but not reviewed.</translation>
    </message>
    <message>
        <source>Pending review</source>
        <translation>Pending review</translation>
    </message>
    <message>
        <source>Approved</source>
        <translation>Approved</translation>
    </message>
    <message>
        <source>Rejected</source>
        <translation>Rejected</translation>
    </message>
    <message>
        <source>certificate {0}, approved by {1}</source>
        <translation>certificate {0}, approved by {1}</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>limit</translation>
    </message>
    <message>
        <source>Beyond the probe model&apos;s limits since the previous calibration ({0}):</source>
        <translation>Beyond the probe model&apos;s limits since the previous calibration ({0}):</translation>
    </message>
    <message>
        <source>position</source>
        <translation>position</translation>
    </message>
    <message>
        <source>stage</source>
        <translation>stage</translation>
    </message>
    <message>
        <source>zenith (nominal)</source>
        <translation>zenith (nominal)</translation>
    </message>
    <message>
        <source>limb azimuth</source>
        <translation>limb azimuth</translation>
    </message>
    <message>
        <source>quadrant zenith</source>
        <translation>quadrant zenith</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>frames</translation>
    </message>
    <message>
        <source>residual, ×10⁻³</source>
        <translation>residual, ×10⁻³</translation>
    </message>
    <message>
        <source>suspect</source>
        <translation>suspect</translation>
    </message>
    <message>
        <source>accelerometers</source>
        <translation type="unfinished">accelerometers</translation>
    </message>
    <message>
        <source>magnetometers</source>
        <translation type="unfinished">magnetometers</translation>
    </message>
    <message>
        <source>verification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter your name as the supervisor first.</source>
        <translation>Enter your name as the supervisor first.</translation>
    </message>
    <message>
        <source>Approved: certificate {0}</source>
        <translation>Approved: certificate {0}</translation>
    </message>
    <message>
        <source>Say why in the comment to reject.</source>
        <translation>Say why in the comment to reject.</translation>
    </message>
    <message>
        <source>Rejected.</source>
        <translation>Rejected.</translation>
    </message>
    <message>
        <source>Give the reason of the re-issue in the comment.</source>
        <translation>Give the reason of the re-issue in the comment.</translation>
    </message>
    <message>
        <source>Re-issued: certificate {0} replaces {1}</source>
        <translation>Re-issued: certificate {0} replaces {1}</translation>
    </message>
</context>
<context>
    <name>SolvePage</name>
    <message>
        <source>Solve</source>
        <translation>Solve</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <source>Initial solution</source>
        <translation>Initial solution</translation>
    </message>
    <message>
        <source>Choosing the accelerometer model</source>
        <translation>Choosing the accelerometer model</translation>
    </message>
    <message>
        <source>Choosing the magnetometer model</source>
        <translation>Choosing the magnetometer model</translation>
    </message>
    <message>
        <source>Coupled refinement of both triads</source>
        <translation>Coupled refinement of both triads</translation>
    </message>
    <message>
        <source>Fit report and uncertainty budget</source>
        <translation>Fit report and uncertainty budget</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Done</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Solving…</translation>
    </message>
    <message>
        <source>Cancelled. Nothing was changed; you can solve again.</source>
        <translation>Cancelled. Nothing was changed; you can solve again.</translation>
    </message>
    <message>
        <source>The solve failed: {0}</source>
        <translation>The solve failed: {0}</translation>
    </message>
    <message>
        <source>{0} positions captured ({1} for verification). The solver fits the accelerometers, the magnetometers and the stand&apos;s azimuth offset Δα; it runs in the background and can be cancelled.</source>
        <translation>{0} positions captured ({1} for verification). The solver fits the accelerometers, the magnetometers and the stand&apos;s azimuth offset Δα; it runs in the background and can be cancelled.</translation>
    </message>
</context>
<context>
    <name>Workflow</name>
    <message>
        <source>Enter the probe model.</source>
        <translation>Enter the probe model.</translation>
    </message>
    <message>
        <source>Enter the probe serial number.</source>
        <translation>Enter the probe serial number.</translation>
    </message>
    <message>
        <source>Enter the operator&apos;s name.</source>
        <translation>Enter the operator&apos;s name.</translation>
    </message>
    <message>
        <source>Latitude must be between -90° and 90°.</source>
        <translation>Latitude must be between -90° and 90°.</translation>
    </message>
    <message>
        <source>Longitude must be between -180° and 360°.</source>
        <translation>Longitude must be between -180° and 360°.</translation>
    </message>
    <message>
        <source>Dip must be between -90° and 90°.</source>
        <translation>Dip must be between -90° and 90°.</translation>
    </message>
    <message>
        <source>Total field must be between 1000 and 100000 nT.</source>
        <translation>Total field must be between 1000 and 100000 nT.</translation>
    </message>
    <message>
        <source>The stage 1 azimuth limb setting must be in 0…360°.</source>
        <translation>The stage 1 azimuth limb setting must be in 0…360°.</translation>
    </message>
    <message>
        <source>The date must be YYYY-MM-DD.</source>
        <translation>The date must be YYYY-MM-DD.</translation>
    </message>
    <message>
        <source>Probe link opened.</source>
        <translation>Probe link opened.</translation>
    </message>
    <message>
        <source>Probe link closed.</source>
        <translation>Probe link closed.</translation>
    </message>
    <message>
        <source>Connect a probe or the simulator first.</source>
        <translation>Connect a probe or the simulator first.</translation>
    </message>
    <message>
        <source>Probe link: {0} → {1}</source>
        <translation>Probe link: {0} → {1}</translation>
    </message>
    <message>
        <source>{0} sentence(s) rejected ({1}).</source>
        <translation>{0} sentence(s) rejected ({1}).</translation>
    </message>
    <message>
        <source>{0} frame(s) dropped before #{1}.</source>
        <translation>{0} frame(s) dropped before #{1}.</translation>
    </message>
    <message>
        <source>already holds {0} captured positions; open it to resume or choose another file</source>
        <translation>already holds {0} captured positions; open it to resume or choose another file</translation>
    </message>
    <message>
        <source>New session {0}.</source>
        <translation>New session {0}.</translation>
    </message>
    <message>
        <source>{0} frame(s) dropped: the program fell behind the probe.</source>
        <translation>{0} frame(s) dropped: the program fell behind the probe.</translation>
    </message>
    <message>
        <source>is a folder; choose a file name</source>
        <translation>is a folder; choose a file name</translation>
    </message>
    <message>
        <source>exists and is not a session this program can resume ({0}); it is kept as it is — choose another file name</source>
        <translation>exists and is not a session this program can resume ({0}); it is kept as it is — choose another file name</translation>
    </message>
    <message>
        <source>Resumed {0}: {1} of {2} positions captured.</source>
        <translation>Resumed {0}: {1} of {2} positions captured.</translation>
    </message>
    <message>
        <source>Enter the session details first.</source>
        <translation>Enter the session details first.</translation>
    </message>
    <message>
        <source>Positions still missing: {0}.</source>
        <translation>Positions still missing: {0}.</translation>
    </message>
    <message>
        <source>The quadrant zenith must be between 0° and 180°.</source>
        <translation>The quadrant zenith must be between 0° and 180°.</translation>
    </message>
    <message>
        <source>Simulator: stand moved to {0}.</source>
        <translation>Simulator: stand moved to {0}.</translation>
    </message>
    <message>
        <source>No position to capture.</source>
        <translation>No position to capture.</translation>
    </message>
    <message>
        <source>The probe link is down ({0}); capture waits for it.</source>
        <translation>The probe link is down ({0}); capture waits for it.</translation>
    </message>
    <message>
        <source>Waiting for the probe to be still.</source>
        <translation>Waiting for the probe to be still.</translation>
    </message>
    <message>
        <source>Enter the zenith read on the quadrant.</source>
        <translation>Enter the zenith read on the quadrant.</translation>
    </message>
    <message>
        <source>Capture refused; override with a reason.</source>
        <translation>Capture refused; override with a reason.</translation>
    </message>
    <message>
        <source>{0} was NOT captured: the session file could not be written ({1}).</source>
        <translation>{0} was NOT captured: the session file could not be written ({1}).</translation>
    </message>
    <message>
        <source>Captured {0} ({1} frames).</source>
        <translation>Captured {0} ({1} frames).</translation>
    </message>
    <message>
        <source>The results are stale now: solve again before the export.</source>
        <translation>The results are stale now: solve again before the export.</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Solving…</translation>
    </message>
    <message>
        <source>Solved: calibration accepted.</source>
        <translation>Solved: calibration accepted.</translation>
    </message>
    <message>
        <source>Solved, but the calibration failed its quality gates.</source>
        <translation>Solved, but the calibration failed its quality gates.</translation>
    </message>
    <message>
        <source>residual far above the rest (probably misplaced)</source>
        <translation>residual far above the rest (probably misplaced)</translation>
    </message>
    <message>
        <source>Solve failed: {0}</source>
        <translation>Solve failed: {0}</translation>
    </message>
    <message>
        <source>The session changed after the solve; solve again before the export.</source>
        <translation>The session changed after the solve; solve again before the export.</translation>
    </message>
    <message>
        <source>Solve cancelled.</source>
        <translation>Solve cancelled.</translation>
    </message>
    <message>
        <source>Solve first.</source>
        <translation>Solve first.</translation>
    </message>
    <message>
        <source>{0} lies {1:.1f}° out of plane {2} of the other positions: redo it.</source>
        <translation>{0} lies {1:.1f}° out of plane {2} of the other positions: redo it.</translation>
    </message>
    <message>
        <source>The probe on the link reports serial {0}, the session is for serial {1}: positions are checked on the raw data only, never against another probe&apos;s calibration.</source>
        <translation>The probe on the link reports serial {0}, the session is for serial {1}: positions are checked on the raw data only, never against another probe&apos;s calibration.</translation>
    </message>
    <message>
        <source>The bench calibration could not be solved: {0}</source>
        <translation>The bench calibration could not be solved: {0}</translation>
    </message>
    <message>
        <source>Wait for the solve or export to end (or cancel it) before a new session.</source>
        <translation>Wait for the solve or export to end (or cancel it) before a new session.</translation>
    </message>
    <message>
        <source>New session: enter the probe&apos;s details.</source>
        <translation>New session: enter the probe&apos;s details.</translation>
    </message>
    <message>
        <source>Exported to {0} (exit status {1}).</source>
        <translation>Exported to {0} (exit status {1}).</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelled</translation>
    </message>
    <message>
        <source>Export failed: {0}</source>
        <translation>Export failed: {0}</translation>
    </message>
    <message>
        <source>Preliminary calibration from stage 1: the checks use it from now on.</source>
        <translation>Preliminary calibration from stage 1: the checks use it from now on.</translation>
    </message>
    <message>
        <source>Calibration from all 48 positions: the verification checks use it.</source>
        <translation>Calibration from all 48 positions: the verification checks use it.</translation>
    </message>
    <message>
        <source>Bench check: {0}</source>
        <translation>Bench check: {0}</translation>
    </message>
</context>
</TS>
