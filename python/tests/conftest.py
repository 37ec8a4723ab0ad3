# SPDX-License-Identifier: MIT
# Shared by the Python tests: where the source tree's data lives.
import os
import pathlib

import pytest


def _source_dir() -> pathlib.Path:
    # CMake's test registration sets CSPACE_SOURCE_DIR; run by hand, the checkout this file is
    # in (python/tests/).
    given = os.environ.get("CSPACE_SOURCE_DIR")
    if given:
        return pathlib.Path(given)
    return pathlib.Path(__file__).resolve().parents[2]


SOURCE_DIR = _source_dir()
DATA = SOURCE_DIR / "data"
TEST_DATA = SOURCE_DIR / "tests" / "data"


@pytest.fixture(scope="session")
def data() -> pathlib.Path:
    assert (DATA / "env1.scene").is_file(), f"no cspace data under {DATA}: set CSPACE_SOURCE_DIR"
    return DATA


@pytest.fixture(scope="session")
def test_data() -> pathlib.Path:
    assert (TEST_DATA / "bad").is_dir(), f"no cspace test data under {TEST_DATA}: set CSPACE_SOURCE_DIR"
    return TEST_DATA
