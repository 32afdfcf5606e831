"""``run``: ``harness run`` from Python, with an optional Python policy in the peg-ring loop."""
import json
import os
import signal
import traceback

from . import _core


class RunsFailed(RuntimeError):
    """Some runs of a batch failed (exit code 3) or all did (4); their results are written all the same.
    Raised by ``run(..., check=True)``; ``exit_code`` and the report are attributes."""

    def __init__(self, report):
        super().__init__(report["message"])
        self.exit_code = report["exit_code"]
        self.report = report


def _assignment(key, value):
    # The CLI's --set reads a value as JSON when it parses, else as a string: strings go as they are.
    return f"{key}={value if isinstance(value, str) else json.dumps(value)}"


def _seed_range(seeds):
    if seeds is None:
        return ""
    if isinstance(seeds, str):
        return seeds
    first, last = seeds
    return f"{first}..{last}"


def run(experiment, out=None, seeds=None, jobs=2, overrides=None, policy=None, name=None, resume=False,
        quiet=True, record="none", check=False):
    """Runs an experiment batch exactly as ``harness run`` does and returns its report (a dict).

    ``seeds``: ``(first, last)`` inclusive or ``"A..B"`` (``--seeds``); ``jobs``: runs at once, each in its own
    child process (``--jobs``); ``overrides``: ``{"policy.type": "spiral", ...}`` (``--set key=value``; values
    that are not strings are written as JSON); ``resume``, ``record``: ``--resume``, ``--record``.

    ``policy``: a Python object that replaces the experiment's peg-ring policy (``policy.type`` "external").
    The batch then has one group, named ``name`` (default: the policy's ``name`` attribute or its class name),
    and any sweep of the file is dropped. Each run's child process works on its own copy of the object as it
    was when ``run`` was called, so runs never share learning. The protocol is in :mod:`skill_harness.policy`.

    Bad input raises InputError before anything is written. The report holds ``exit_code`` (0 when every run
    is done, 3 when some failed, 4 when all did, as the CLI's exit code), ``message`` (the CLI's line for 3
    and 4), ``out_dir``, run counts, ``wall_time_s``, ``screen`` (what the CLI prints) and ``summary``. A
    failed run's error, with the Python traceback of a policy that raised, is in
    ``summary["failed_runs"]``. ``check=True`` raises RunsFailed instead of returning a non-zero exit code.
    """
    sets = [_assignment(k, v) for k, v in (overrides or {}).items()]
    if policy is not None:
        group = name or getattr(policy, "name", None) or type(policy).__name__
        sweep = {"groups": [{"name": str(group), "policy.type": "external"}]}
        sets += [_assignment("policy.type", "external"), _assignment("sweep", sweep)]
    args = (str(experiment), "" if out is None else str(out), _seed_range(seeds), int(jobs), sets, bool(resume),
            bool(quiet), str(record), policy)
    report = _supervised(args)
    if check and report["exit_code"] != 0:
        raise RunsFailed(report)
    return report


def _supervised(args):
    # The runner forks its runs only from a process with one thread (harness/batch/process_pool.hpp): NumPy's
    # BLAS and PyTorch start threads of their own in this one. So the batch runs in a child forked here (it has
    # one thread: the caller's, holding the GIL) and its runs are forked from that child, on the same thread.
    # The report comes back through a pipe; an InputError is raised again here with its message unchanged.
    read_fd, write_fd = os.pipe()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:
        code = 0
        try:
            _core.die_with_parent(parent)
            os.close(read_fd)
            signal.signal(signal.SIGINT, signal.SIG_DFL)  # Ctrl-C stops the batch (its runs die with it)
            try:
                payload = {"report": _core.run_batch(*args)}
            except _core.InputError as e:
                payload = {"input_error": str(e)}
            except BaseException:  # an internal error: the parent raises it with this text
                payload = {"error": traceback.format_exc()}
            data = json.dumps(payload).encode()
            view = memoryview(data)
            while view:
                view = view[os.write(write_fd, view):]
        except BaseException:
            code = 1
        finally:
            os._exit(code)  # no atexit handlers or finalizers of the parent's interpreter
    os.close(write_fd)
    chunks = []
    try:
        with os.fdopen(read_fd, "rb") as pipe:
            while True:
                chunk = pipe.read(1 << 16)
                if not chunk:
                    break
                chunks.append(chunk)
        _, status = os.waitpid(pid, 0)
    except BaseException:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        raise
    if not chunks:
        raise RuntimeError(f"the batch process ended without a report (wait status {status})")
    payload = json.loads(b"".join(chunks))
    if "input_error" in payload:
        raise _core.InputError(payload["input_error"])
    if "error" in payload:
        raise RuntimeError("the batch failed:\n" + payload["error"])
    return payload["report"]
