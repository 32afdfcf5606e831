"""load_results agrees with `harness table`; table and compare are the CLI's text."""
import re
import subprocess

import numpy as np

import skill_harness as sh
from conftest import EXPERIMENT, HARNESS, QUICK


def cli(*args):
    return subprocess.run([HARNESS, *map(str, args)], capture_output=True, text=True)


def test_load_results_agrees_with_harness_table(out):
    sweep = {"policy.type": ["spiral", "torque_direction"]}
    report = sh.run(EXPERIMENT, out, seeds=(1, 2), overrides={**QUICK, "sweep": sweep})
    assert report["exit_code"] == 0
    r = sh.load_results(out)
    assert r.groups == ["policy.type=spiral", "policy.type=torque_direction"]
    printed = cli("table", out)
    assert printed.returncode == 0
    assert sh.table(out) == printed.stdout
    rows = [line for line in printed.stdout.splitlines() if re.match(r"\| \d+ \|", line)]
    assert len(rows) == 2
    for g, name in enumerate(r.groups):
        checkpoints, means = r.mean_attempts(name)
        assert checkpoints == [0, 2]
        # Exactly the summary's numbers, and the table's to its two decimals.
        assert means == r.summary["groups"][g]["table"]["mean_attempts"]
        for row, c, m in zip(rows, checkpoints, means):
            cells = [cell.strip() for cell in row.strip("|").split("|")]
            assert int(cells[0]) == c
            assert cells[1 + g].startswith(f"{m:.2f} ")
    # Per-attempt arrays are consistent with the per-trial ones.
    assert len(r.attempts["point"]) == r.trials["attempts"][r.trials["success"]].sum() + \
        r.trials["attempts"][~r.trials["success"]].sum()
    assert r.attempts["wrench"].shape == (len(r.attempts["point"]), 6)
    last = np.flatnonzero(r.attempts["success"])
    assert np.isnan(r.attempts["correction"][last]).all()  # a success is not followed by a move
    assert sh.compare(out, out) == cli("compare", out, out).stdout
