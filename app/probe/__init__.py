"""Probe layer: protocols, serial transport, recording/replay, stability detection. No Qt."""
