"""A Gymnasium-style environment of the peg-ring task: one step per insertion attempt.

The simulation, the behavior tree and the sensing are the harness's, run by :func:`skill_harness.run` in a
child process; the environment is the policy of that run (``policy.type`` "external"), so the agent acts
exactly where a peg-ring policy does. Works without the gymnasium package; when it is importable,
``gymnasium.make("skill_harness/PegRing-v0", experiment=...)`` makes one too.

* ``reset(seed=None) -> obs, info``: with a seed, a new run of that seed (the calibration probes, then its
  first insertion); without one, the current run's next insertion (a seed-1 run at first). Insertions whose
  first, blind attempt succeeds need no decision and are skipped. ``obs``: the settled wrench of the failed
  attempt (6 numbers, N and N·m, sensor frame; see :mod:`skill_harness.policy`).
* ``step(correction) -> obs, reward, terminated, truncated, info``: the move (x, y in metres, world frame)
  from the failed point; the harness applies its step rules (clip, search disk) and makes the next attempt.
  ``reward`` is -1 per attempt; ``terminated`` when the cell detects the success, ``truncated`` when the
  attempt budget (``trials.max_attempts``, at least 2) is spent: the last attempt's wrench is then ``obs``. ``info``: ``attempt`` (1-based), ``insertion``, and
  ``calibration`` (the run's K x 6 probe wrenches and K x 2 corrections) on reset.

No ground truth is in ``obs`` or ``info``. ``close()`` ends the run (its logs are in a temporary folder that
is removed, unless ``out`` names one to keep).
"""
import json
import os
import shutil
import signal
import tempfile

import numpy as np


def _send(fd, message):
    data = (json.dumps(message) + "\n").encode()
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


class _LineReader:
    def __init__(self, fd):
        self.fd, self.buffer = fd, b""

    def read(self):
        while b"\n" not in self.buffer:
            chunk = os.read(self.fd, 1 << 16)
            if not chunk:
                raise EOFError("the environment's run ended")
            self.buffer += chunk
        line, self.buffer = self.buffer.split(b"\n", 1)
        return json.loads(line)


class _Agent:
    """The run's policy, in the run's process: asks the environment for every correction."""

    name = "env"

    def __init__(self, to_env, from_env):
        self.to_env, self.reader = to_env, _LineReader(from_env)

    def calibrate(self, wrenches, corrections):
        _send(self.to_env, {"kind": "calibration", "wrenches": wrenches.tolist(), "corrections": corrections.tolist()})

    def predict(self, wrench):
        _send(self.to_env, {"kind": "obs", "wrench": wrench.tolist()})
        return self.reader.read()["correction"]

    def end_insertion(self, success, wrenches):
        _send(self.to_env, {"kind": "end", "success": bool(success), "wrench": wrenches[-1].tolist()})
        self.reader.read()  # the environment's go-ahead: the next insertion starts on reset()


class PegRingEnv:
    """See the module's documentation."""

    metadata = {"render_modes": []}

    def __init__(self, experiment="experiments/peg_ring.json", overrides=None, out=None):
        self.experiment, self.overrides, self.keep_out = str(experiment), dict(overrides or {}), out
        self.pid = None
        self.attempt = 0
        self.insertion = -1
        self.calibration = None
        self.budget = self._budget()
        if self.budget < 2:
            raise ValueError("PegRingEnv needs trials.max_attempts >= 2 (the first attempt is blind)")
        self.observation_space = self.action_space = None
        try:  # spaces only when gymnasium is there; the environment works without them
            import gymnasium.spaces as spaces
            self.observation_space = spaces.Box(-np.inf, np.inf, shape=(6,), dtype=np.float64)
            self.action_space = spaces.Box(-0.05, 0.05, shape=(2,), dtype=np.float64)
        except ImportError:
            pass

    def _budget(self):
        # The run itself checks the experiment; this only reads the budget, where the file or overrides put it.
        if "trials.max_attempts" in self.overrides:
            return int(self.overrides["trials.max_attempts"])
        with open(self.experiment) as f:
            return int(json.load(f).get("trials", {}).get("max_attempts", 30))

    def _start(self, seed):
        self.close()
        from .runner import run
        to_env_r, to_env_w = os.pipe()
        from_env_r, from_env_w = os.pipe()
        self.out = self.keep_out or tempfile.mkdtemp(prefix="skill_harness_env_")
        if self.keep_out is None:
            os.rmdir(self.out)
        overrides = dict(self.overrides)
        overrides.setdefault("trials.insertions", 1000000)  # the run lasts as long as the environment is used
        pid = os.fork()
        if pid == 0:
            try:
                os.close(to_env_r)
                os.close(from_env_w)
                signal.signal(signal.SIGINT, signal.SIG_DFL)
                run(self.experiment, self.out, seeds=(seed, seed), jobs=1, overrides=overrides,
                    policy=_Agent(to_env_w, from_env_r))
            finally:
                os._exit(0)
        os.close(to_env_w)
        os.close(from_env_r)
        self.pid, self.to_run, self.reader = pid, from_env_w, _LineReader(to_env_r)
        self.insertion = -1
        self.waiting = None  # what the run waits for: "correction" after an obs, "go" after an insertion's end
        message = self.reader.read()
        if message["kind"] != "calibration":
            raise RuntimeError(f"the environment's run sent {message['kind']} before its calibration")
        self.calibration = {"wrenches": np.asarray(message["wrenches"]), "corrections": np.asarray(message["corrections"])}

    def reset(self, seed=None, options=None):
        if seed is not None or self.pid is None:
            self._start(1 if seed is None else int(seed))
        while True:
            if self.waiting == "correction":  # the budget's last failure: the harness asks for a move it won't make
                _send(self.to_run, {"correction": [0.0, 0.0]})
                if self.reader.read()["kind"] != "end":
                    raise RuntimeError("the run went on past its attempt budget")
                self.waiting = "go"
            if self.waiting == "go":
                _send(self.to_run, {"go": True})
            self.insertion += 1
            message = self.reader.read()
            if message["kind"] == "obs":
                self.waiting = "correction"
                break
            self.waiting = "go"  # the blind first attempt succeeded: nothing to decide
        self.attempt = 1
        info = {"attempt": self.attempt, "insertion": self.insertion, "calibration": self.calibration}
        return np.asarray(message["wrench"]), info

    def step(self, correction):
        if self.waiting != "correction" or self.attempt >= self.budget:
            raise RuntimeError("step() after the episode ended: call reset()")
        c = np.asarray(correction, dtype=np.float64).reshape(2)
        _send(self.to_run, {"correction": c.tolist()})
        self.attempt += 1
        message = self.reader.read()
        info = {"attempt": self.attempt, "insertion": self.insertion}
        if message["kind"] == "obs":
            return np.asarray(message["wrench"]), -1.0, False, self.attempt >= self.budget, info
        self.waiting = "go"
        success = message["success"]
        return np.asarray(message["wrench"]), -1.0, success, not success, info

    def close(self):
        if self.pid is not None:
            os.kill(self.pid, signal.SIGKILL)  # its batch's run dies with it (PR_SET_PDEATHSIG)
            os.waitpid(self.pid, 0)
            os.close(self.to_run)
            os.close(self.reader.fd)
            self.pid = None
            if self.keep_out is None:
                shutil.rmtree(self.out, ignore_errors=True)

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


def _register():
    try:
        import gymnasium
    except ImportError:
        return
    try:
        gymnasium.register(id="skill_harness/PegRing-v0", entry_point="skill_harness.env:PegRingEnv")
    except Exception:  # already registered
        pass


_register()
