"""A Python policy in the peg-ring loop gives the C++ policy's attempts when it computes the same model."""
import numpy as np

import skill_harness as sh
from conftest import EXPERIMENT, QUICK


class NumpyFrozenBls:
    """bls_frozen with its prediction re-implemented in NumPy: the C++ BLS is fitted on the calibration probes
    (the same random weights and ridge solve), then every prediction is the forward pass of lib/bls written
    out here, on the raw input map ("per_newton": the wrench divided by max(1 N, |F|)), z-scored."""

    name = "numpy_frozen"

    def begin_run(self, context):
        assert context.inputs == "raw" and context.input_scaling == "per_newton"
        self.cpp = sh.BlsModel(context)

    def calibrate(self, wrenches, corrections):
        self.cpp.fit(wrenches, corrections)
        m = self.cpp.to_dict()
        self.mean = np.array(m["normalizer"]["mean"])
        self.scale = np.array(m["normalizer"]["scale"])
        self.windows = [(np.array(w["weights_t"]), np.array(w["low"]), np.array(w["range"])) for w in m["feature_windows"]]
        self.groups = [(np.array(g["weights_t"]), g["scale"]) for g in m["enhancement_groups"]]
        self.weights = np.array(m["weights"])

    def predict(self, wrench):
        x = wrench / max(1.0, np.linalg.norm(wrench[:3]))
        xb = np.append((x - self.mean) / self.scale, 0.1)
        z = np.concatenate([(w @ xb - low) / rng for w, low, rng in self.windows])
        zb = np.append(z, 0.1)
        h = np.concatenate([np.tanh(s * (w @ zb)) for w, s in self.groups])
        return np.concatenate([z, h]) @ self.weights


# The C++ BLS itself behind the Python protocol, learning by Greville's update as `bls` does.
WrappedBls = sh.CppBls


def attempts_of(out):
    r = sh.load_results(out)
    return r, r.trials["attempts"], r.attempts["point"]


def test_numpy_frozen_bls_gives_the_attempts_of_bls_frozen(tmp_path):
    cpp = sh.run(EXPERIMENT, tmp_path / "cpp", seeds=(1, 2), overrides={**QUICK, "policy.type": "bls_frozen"})
    py = sh.run(EXPERIMENT, tmp_path / "py", seeds=(1, 2), overrides=QUICK, policy=NumpyFrozenBls())
    assert cpp["exit_code"] == 0 and py["exit_code"] == 0, py["summary"].get("failed_runs")
    rc, attempts_c, points_c = attempts_of(tmp_path / "cpp")
    rp, attempts_p, points_p = attempts_of(tmp_path / "py")
    assert len(attempts_c) == 8 and attempts_c.sum() > 8  # 2 seeds x 4 insertions, some of them searched
    np.testing.assert_array_equal(attempts_p, attempts_c)
    # NumPy and Eigen sum in different orders, so a prediction differs in its last bits (1e-19 m). The contact
    # amplifies that: a peg sliding on the rim settles to a wrench that moves by up to 1e-4 N for a commanded point
    # one ulp away, and so do the later predictions (7 of these 52 coordinates differ, by at most 7e-6 m). The
    # points agree to 10 micrometres, 1 % of the 1 mm clearance; the attempts and successes exactly.
    np.testing.assert_allclose(points_p, points_c, rtol=0, atol=1e-5)
    np.testing.assert_allclose(rp.attempts["correction"], rc.attempts["correction"], rtol=0, atol=1e-5, equal_nan=True)
    assert np.isnan(rp.attempts["prediction"]).all()  # a Python policy's moves are logged, not its raw answers
    np.testing.assert_array_equal(rp.attempts["success"], rc.attempts["success"])
    assert rp.groups == ["numpy_frozen"]


def test_wrapped_cpp_bls_learns_exactly_as_the_cpp_policy(tmp_path):
    cpp = sh.run(EXPERIMENT, tmp_path / "cpp", seeds=(1, 2), overrides={**QUICK, "policy.type": "bls"})
    py = sh.run(EXPERIMENT, tmp_path / "py", seeds=(1, 2), overrides=QUICK, policy=WrappedBls())
    assert cpp["exit_code"] == 0 and py["exit_code"] == 0
    rc, rp = sh.load_results(tmp_path / "cpp"), sh.load_results(tmp_path / "py")
    # The same model through the Python seam: bit-identical points, wrenches and learning curve.
    np.testing.assert_array_equal(rp.attempts["point"], rc.attempts["point"])
    np.testing.assert_array_equal(rp.attempts["wrench"], rc.attempts["wrench"])
    np.testing.assert_array_equal(rp.trials["attempts"], rc.trials["attempts"])
    assert rp.summary["groups"][0]["table"] == rc.summary["groups"][0]["table"]
