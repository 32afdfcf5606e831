"""A policy that never corrects, and a policy that raises: the harness's budget and failure paths."""
import json

import numpy as np

import skill_harness as sh
from conftest import EXPERIMENT, QUICK

BUDGET = 4


class Zero:
    def calibrate(self, wrenches, corrections):
        assert wrenches.shape == (8, 6) and corrections.shape == (8, 2)
        # The labels point from each probe back to the taught centre: 2 mm long (policy.calibration_radius_m).
        np.testing.assert_allclose(np.linalg.norm(corrections, axis=1), 0.002, rtol=1e-12)

    def predict(self, wrench):
        return np.zeros(2)


def test_zero_policy_exhausts_the_budget_at_its_start_point(out):
    report = sh.run(EXPERIMENT, out, seeds=(1, 2), overrides={**QUICK, "trials.max_attempts": BUDGET}, policy=Zero())
    assert report["exit_code"] == 0
    r = sh.load_results(out)
    t, a = r.trials, r.attempts
    assert (~t["success"]).sum() >= 2  # the start offsets (1-5 mm) mostly miss the 1 mm clearance
    for k in range(len(t["attempts"])):
        mine = (a["seed"] == t["seed"][k]) & (a["insertion"] == t["insertion"][k])
        if t["success"][k]:
            # Only a blind first attempt can succeed: a zero correction never moves the peg.
            assert t["attempts"][k] == 1 and mine.sum() == 1
            continue
        # The budget counts as the attempts; every attempt was made, at the start point, and none succeeded.
        assert t["attempts"][k] == BUDGET and mine.sum() == BUDGET
        np.testing.assert_array_equal(a["point"][mine], np.repeat(a["point"][mine][:1], BUDGET, axis=0))
        np.testing.assert_array_equal(a["correction"][mine][:-1], 0.0)
        assert not a["success"][mine].any()
        assert not t["inserted"][k]  # ground truth agrees: the peg is not in the hole


class RaisesOnSeed2:
    name = "raises"

    def begin_run(self, context):
        self.run_seed = context.run_seed

    def calibrate(self, wrenches, corrections):
        pass

    def predict(self, wrench):
        if self.run_seed == 2:
            return self.broken(wrench)
        return np.zeros(2)

    def broken(self, wrench):
        return {}["missing key"]


def test_an_exception_in_predict_fails_its_run_only(out):
    report = sh.run(EXPERIMENT, out, seeds=(1, 3), overrides={**QUICK, "trials.max_attempts": BUDGET},
                    policy=RaisesOnSeed2())
    assert report["exit_code"] == 3 and report["runs_failed"] == 1
    assert report["message"].startswith("1 of 3 runs failed")
    failed = report["summary"]["failed_runs"]
    assert [f["run_id"] for f in failed] == ["raises-seed2"]
    error = failed[0]["error"]
    assert "python policy: predict raised" in error and "Traceback" in error
    assert "KeyError: 'missing key'" in error and "in broken" in error
    r = sh.load_results(out)
    assert sorted(set(r.trials["seed"].tolist())) == [1, 3]  # the others ran every trial
    assert (r.trials["seed"] == 1).sum() == 4 and (r.trials["seed"] == 3).sum() == 4
    assert json.loads((out / "summary.json").read_text())["errors"]["runs"] == 1
    try:
        sh.run(EXPERIMENT, out.parent / "again", seeds=(2, 2), overrides=QUICK, policy=RaisesOnSeed2(), check=True)
    except sh.RunsFailed as e:
        assert e.exit_code == 4 and "every run failed" in str(e)
    else:
        raise AssertionError("check=True did not raise")


class BadShape:
    def calibrate(self, wrenches, corrections):
        pass

    def predict(self, wrench):
        return [1.0, 2.0, 3.0]


def test_a_prediction_of_the_wrong_size_fails_the_run(out):
    report = sh.run(EXPERIMENT, out, seeds=(1, 1), overrides=QUICK, policy=BadShape())
    assert report["exit_code"] == 4
    assert "expected a correction of 2" in report["summary"]["failed_runs"][0]["error"]
