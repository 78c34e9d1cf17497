"""Packages and their data files; the project's metadata and dependencies are in pyproject.toml.

pyproject.toml cannot both find the app's packages and map a folder onto another package
name, so this does both: app and its subpackages as found, and the top-level resources/
folder (demo session, tolerances, translations, profiles) with every file in it installed
as the package `inclical_resources`, read with importlib.resources (app/resources.py).
"""

from setuptools import find_namespace_packages, find_packages, setup

RESOURCES = "inclical_resources"
resource_packages = [RESOURCES] + [f"{RESOURCES}.{p}" for p in find_namespace_packages(
    "resources", exclude=["__pycache__", "*.__pycache__"])]

setup(
    packages=[*find_packages(include=["app", "app.*"]), *resource_packages],
    package_dir={RESOURCES: "resources"},
    package_data={
        **{p: ["*"] for p in resource_packages},
        # the registry's Alembic scripts are read from the installed package
        "app.registry": ["migrations/*.py", "migrations/*.mako", "migrations/versions/*.py"],
    },
    exclude_package_data={p: ["*.pyc"] for p in resource_packages},
)
