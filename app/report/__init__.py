"""The calibration certificate: an A4 PDF laid out with QTextDocument, figures drawn offscreen.

Only QtGui/QtCore are used here so the CLI and headless replay can write certificates with no
display; the GUI's export calls the same `app.report.certificate.write_certificate`.
"""
