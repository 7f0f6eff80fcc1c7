"""Shared set-up of the Python module's tests (run by ctest: tests/python/CMakeLists.txt
sets PYTHONPATH to build/python, REFINERY_SOURCE_DIR and REFINERY_CLI)."""

import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("REFINERY_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"
sys.path.insert(0, str(EXAMPLES / "python"))

import refinery  # noqa: E402
import ring_sampler  # noqa: E402  (examples/python)

ring_sampler.register()


@pytest.fixture
def examples():
    return EXAMPLES


@pytest.fixture
def cli():
    path = os.environ.get("REFINERY_CLI")
    if not path:
        pytest.skip("REFINERY_CLI is not set (ctest sets it to build/bin/refinery)")
    return path
