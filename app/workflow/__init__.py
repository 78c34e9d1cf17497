"""The wizard's state machine: probe → session → solver → export. QtCore only, no widgets.

The GUI (app/gui) and the headless replay (replay.py) drive the same controller, so a
test without a screen walks exactly the path an operator walks.
"""
