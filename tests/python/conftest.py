"""pytest set-up for the Python API's tests: `clever` is imported from the build tree
(BUILD/python, given by ctest as CLEVER_PYTHON_DIR), else from wherever it is installed."""
import os
import sys

import pytest

_dir = os.environ.get("CLEVER_PYTHON_DIR")
if _dir:
    sys.path.insert(0, _dir)

SOURCE_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def scenario_file():
    def path(name):
        return os.path.join(SOURCE_DIR, "scenarios", name + ".yaml")

    return path
