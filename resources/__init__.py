"""The program's data files, installed as the package `inclical_resources` (see setup.py).

Read them through app/resources.py (importlib.resources), never by a path built from a
module's location: in an installed program this folder is not beside app/.
"""
