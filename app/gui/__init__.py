"""The workstation's views (PySide6 widgets, pyqtgraph plots), thin over app.workflow."""
