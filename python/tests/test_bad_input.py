"""Bad input raises InputError carrying the CLI's one line, and writes nothing."""
import json
import subprocess

import pytest

import skill_harness as sh
from conftest import EXPERIMENT, HARNESS, ROOT


def cli_error(*args):
    p = subprocess.run([HARNESS, *map(str, args)], capture_output=True, text=True)
    assert p.returncode == 2
    line = p.stderr.strip()
    assert "\n" not in line and line.startswith("harness: ")
    return line[len("harness: "):]


@pytest.fixture
def bad_experiment(tmp_path):
    doc = json.loads((ROOT / "experiments" / "peg_ring.json").read_text())
    doc["policy"]["calibration_radius_m"] = 0.5  # beyond its physical range
    for key in ("world", "tree"):
        doc[key] = str(ROOT / "experiments" / doc[key])
    doc["skills"] = {k: str(ROOT / "experiments" / v) for k, v in doc["skills"].items()}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(doc, indent=2))
    return path


def test_a_bad_experiment_raises_the_cli_message(bad_experiment, tmp_path):
    expected = cli_error("run", bad_experiment, "--out", tmp_path / "cli")
    assert "calibration_radius_m" in expected and str(bad_experiment) in expected
    with pytest.raises(sh.InputError) as e:
        sh.run(bad_experiment, tmp_path / "py")
    assert str(e.value) == expected
    assert not (tmp_path / "py").exists() and not (tmp_path / "cli").exists()
    with pytest.raises(sh.InputError) as v:
        sh.validate(bad_experiment)
    assert str(v.value) == cli_error("validate", bad_experiment)


def test_bad_flags_raise_the_cli_message(tmp_path):
    with pytest.raises(sh.InputError) as e:
        sh.run(EXPERIMENT, tmp_path / "o", overrides={"policy.typo": 1})
    assert str(e.value) == cli_error("run", EXPERIMENT, "--out", tmp_path / "o", "--set", "policy.typo=1")
    with pytest.raises(sh.InputError) as s:
        sh.run(EXPERIMENT, tmp_path / "o", seeds="3..1")
    assert str(s.value) == cli_error("run", EXPERIMENT, "--out", tmp_path / "o", "--seeds", "3..1")
    with pytest.raises(sh.InputError) as t:
        sh.table(tmp_path / "nothing")
    assert str(t.value) == cli_error("table", tmp_path / "nothing")
    assert not (tmp_path / "o").exists()


def test_the_cli_refuses_an_external_policy(tmp_path):
    message = cli_error("run", EXPERIMENT, "--out", tmp_path / "o", "--set", "policy.type=external")
    assert "policy.type" in message and "skill_harness.run(policy=...)" in message
    assert not (tmp_path / "o").exists()
