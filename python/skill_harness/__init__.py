"""skill_harness: the experiment harness from Python.

The functions here are the harness's own (a pybind11 module over the same C++ libraries as the `harness`
CLI); nothing is re-implemented. Bad input raises :class:`InputError` (a ``ValueError``) whose text is
exactly the line ``harness`` prints after ``"harness: "`` before it exits with code 2.

* :func:`validate` -- ``harness validate FILE``.
* :func:`run` -- ``harness run``: the same batch runner, result files and exit codes (0, 3, 4), optionally
  with a Python policy in the peg-ring loop (``policy=``; see :mod:`skill_harness.policy` for its protocol).
* :func:`table`, :func:`compare` -- ``harness table`` and ``harness compare``, as text.
* :func:`load_results` -- a result directory as a dict summary and NumPy arrays per attempt and per trial.
* :func:`fit`, :func:`rollout` -- ``harness fit`` and ``harness rollout``, returning a :class:`Skill` and arrays.
* :class:`PegRingEnv` -- a Gymnasium-style environment, one step per attempt.
"""
from ._core import InputError, Skill, PolicyContext, BlsModel
from ._core import validate as _validate, table as _table, compare as _compare
from ._core import fit as _fit, rollout as _rollout
from .runner import run, RunsFailed
from .results import load_results, Results
from .env import PegRingEnv
from .policy import CppBls

__all__ = ["InputError", "RunsFailed", "Skill", "PolicyContext", "BlsModel", "validate", "run", "table",
           "compare", "load_results", "Results", "fit", "rollout", "PegRingEnv", "CppBls"]


def validate(*paths):
    """Checks world, experiment, tree, skill, demo, model, batch and result files as ``harness validate``
    does. Raises InputError on the first bad one; returns None when every file is good."""
    for p in paths:
        _validate(str(p))


def table(*dirs, paper=False):
    """The attempt tables of result directories, as ``harness table DIR... [--paper]`` prints them."""
    return _table([str(d) for d in dirs], paper)


def compare(*dirs, against=None):
    """``harness compare DIR DIR... [--against GROUP]``: groups side by side, differences with 95 % intervals."""
    return _compare([str(d) for d in dirs], against or "")


def fit(demos, variant="modified", method="ceres", basis=30, regularization=1e-6, huber=0.0):
    """Fits a DMP skill as ``harness fit`` does. ``demos``: CSV paths (t, x, y, z) or ``(t, position)`` pairs
    of arrays (t: n seconds, strictly increasing; position: n x D metres). Returns a :class:`Skill`
    (``save(path)`` writes the skill file the experiments read)."""
    if isinstance(demos, (str, bytes)) or (isinstance(demos, tuple) and len(demos) == 2 and not isinstance(demos[0], str)):
        demos = [demos]
    items = [str(d) if not isinstance(d, tuple) else d for d in demos]
    return _fit(items, variant, method, int(basis), float(regularization), float(huber))


def rollout(skill, start=None, goal=None, scale=None, tau=0.0, dt=1e-3):
    """Integrates a skill (a :class:`Skill` or a skill file's path) as ``harness rollout`` does: new start and
    goal (m), shape scale (b, c), duration tau (s; 0 = the demonstration's), step dt (s). Returns a dict of
    arrays: ``t`` (n,), ``position`` and ``velocity`` (n x D), and the ``columns`` names."""
    if not isinstance(skill, Skill):
        skill = Skill.load(str(skill))
    return _rollout(skill, start, goal, scale, float(tau), float(dt))
