"""Probe layer: protocols, serial transport, recording/replay, stability detection. No Qt.

Where to start (all FrameSources: start(), stop() joins, poll(max_frames=None, timeout=0.0),
state, stats()):

- `link.SerialLink(port, baudrate)` — a probe on any pyserial URL, reconnecting by itself;
  `link.list_ports()` for the port list; `link.PortError` for a port that cannot be opened.
- `simprobe.SimulatedProbeSource(seed=…, rate_hz=…)` — the simulated probe in-process, with
  `command_attitude(zenith, azimuth, toolface)` and `inject(fault)`; `simprobe.SimulatedProbe`
  is the deterministic model behind it (`read(seconds)` for threadless tests), and
  `simprobe.SteppedProbeSource(clock=…)` the same model polled on the caller's clock, no thread.
- `simport.SimPort(probe, "pty" | "tcp")` — the same model as a real device.
- `recording.read_recording(path)` (header now, records streamed line by line on each
  `records()`), `recording.ReplaySource(path, speed=1.0 | None)`,
  `recording.replay_items(recording)`, `recording.RecordingWriter(path)`.
- `stability.StabilityDetector()` — feed(frames) → StabilityStatus; `still_window()` the latest
  still `Capture`; start_capture() → a `Capture` on the status once still long enough;
  `stability.position_check(capture, asked)`; `stability.nominal_angles(raw)` the rough attitude.
- `protocol.IncAsciiV1` behind `protocol.Protocol`; `protocol.make_protocol(name)`.
"""
