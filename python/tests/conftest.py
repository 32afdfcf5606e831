"""Shared settings of the module's tests: short batches (few seeds, few insertions) of the committed experiment."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENT = str(ROOT / "experiments" / "peg_ring.json")
HARNESS = os.environ.get("SKILL_HARNESS_BIN", str(ROOT / "build" / "release" / "harness" / "harness"))
# 4 insertions per run: 2 learning trials and the table's window of 2 (checkpoints 0 and 2).
QUICK = {"trials.insertions": 2, "table.checkpoints": [0, 2], "table.window": 2}


@pytest.fixture
def out(tmp_path):
    return tmp_path / "out"
