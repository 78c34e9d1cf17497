"""The wizard's state machine: probe → session → solver → export. QtCore only, no widgets.

The GUI (app/gui) and the headless replay (replay.py) drive the same controller, so a
test without a screen walks exactly the path an operator walks.

- controller.py — the step machine (WorkflowController) over the parts below; the signals the GUI hears
- link.py — LinkMonitor: the FrameSource polled on the Qt thread, link state, lost/rejected counters
- stillness.py — the probe layer's still window as the wizard needs it; the check's translated warning
- capture.py — CaptureSession (Qt-free): plan, session file, capture, redo, the revision behind "stale"
- details.py — SessionDetails (Qt-free): what the details page asks and checks
- jobs.py / worker.py — JobRunner: one background job (solve, export) at a time on a Worker QThread
- live.py — the live readout and the plots' ring buffer
- replay.py — `inclical replay --headless`: a streamed recording drives the controller
- sources.py — the simulator for the GUI, the serial port, StandOperator ("move the stand")
- geomag.py — the site's field from the World Magnetic Model, when installed
- text.py — translation for the Qt-free modules

Solving and exporting themselves are app.export's, shared with `inclical solve`.
"""
