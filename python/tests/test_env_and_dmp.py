"""The Gymnasium-style environment, and fit / rollout."""
import numpy as np

import skill_harness as sh
from conftest import EXPERIMENT, ROOT


def test_env_steps_one_attempt_at_a_time():
    env = sh.PegRingEnv(EXPERIMENT, overrides={"trials.max_attempts": 3})
    try:
        obs, info = env.reset(seed=1)
        assert obs.shape == (6,) and obs[2] > 1.0  # a failed attempt presses on the ring: f_z > 0
        assert info["attempt"] == 1 and info["calibration"]["wrenches"].shape == (8, 6)
        assert "ring" not in str(sorted(info))  # no ground truth
        # A zero move retries the same point: the episode runs to the budget and is truncated, not terminated.
        ends = []
        for _ in range(3):
            obs, reward, terminated, truncated, info = env.step([0.0, 0.0])
            assert reward == -1.0
            ends.append((terminated, truncated))
            if terminated or truncated:
                break
        assert ends == [(False, False), (False, True)] and info["attempt"] == 3
        assert obs.shape == (6,) and obs[2] > 1.0  # the last failed attempt's wrench
        obs2, info2 = env.reset()  # the run's next insertion
        assert info2["insertion"] >= 1 and obs2.shape == (6,)
        # A move far off the ring is clipped to the search disk by the harness, as its own policies are.
        obs3, _, terminated, truncated, info3 = env.step([1.0, 1.0])
        assert not terminated and info3["attempt"] == 2
    finally:
        env.close()


def test_fit_and_rollout_reproduce_the_demo():
    demo = ROOT / "experiments" / "demos" / "insert_1.csv"
    skill = sh.fit([demo], method="lwr", basis=20)
    traj = sh.rollout(skill)
    assert traj["position"].shape[1] == 3 and traj["t"].shape[0] == traj["position"].shape[0]
    data = np.genfromtxt(demo, delimiter=",", names=True)
    end = np.array([data[c][-1] for c in data.dtype.names[1:4]])
    # The rollout ends at the demonstration's goal (the DMP's attractor), within a millimetre.
    assert np.linalg.norm(traj["position"][-1] - end) < 1e-3
    goal = end + np.array([0.05, 0.0, 0.0])
    moved = sh.rollout(skill, goal=goal)
    assert np.linalg.norm(moved["position"][-1] - goal) < 1e-3
    try:
        sh.fit([demo], method="nope")
    except sh.InputError as e:
        assert "nope" in str(e)
    else:
        raise AssertionError("a bad method did not raise")
