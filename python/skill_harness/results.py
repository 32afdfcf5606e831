"""``load_results``: a result directory of ``harness run`` as NumPy arrays."""
import glob
import json
import os

import numpy as np

from . import _core


class Results:
    """A result directory. ``summary``: summary.json as a dict. ``groups``: the group names in summary order.

    ``trials``: one entry per trial (insertion) in batch order (groups as in the summary, seeds ascending,
    insertions ascending), each a NumPy array: ``group`` (index into ``groups``), ``seed``, ``insertion``,
    ``attempts`` (attempts to the success; the budget when it was exhausted), ``success``, ``inserted``
    (ground truth, for evaluation), ``error`` (the trial recorded an error).

    ``attempts``: one entry per attempt of every trial, same order: ``group``, ``seed``, ``insertion``,
    ``attempt`` (1-based), ``point`` (M x 2, m, world xy), ``wrench`` (M x 6, N and N·m, sensor frame),
    ``correction`` (M x 2: the move to the next point; NaN where none followed), ``prediction`` (M x 2: the
    C++ model's correction before the step rules; NaN for policies without one and for Python policies), ``success`` (the cell detected a
    success at this attempt).
    """

    def __init__(self, directory, summary, trials, attempts):
        self.directory = directory
        self.summary = summary
        self.groups = [g["name"] for g in summary["groups"]]
        self.trials = trials
        self.attempts = attempts

    def mean_attempts(self, group):
        """The table's mean attempts per checkpoint of a group (a name or an index), as ``harness table``
        computes them: per seed, the mean over insertions [c, c + window), then the mean over seeds.
        Returns (checkpoints, means)."""
        g = self.groups.index(group) if isinstance(group, str) else int(group)
        table = self.summary["groups"][g]["table"]
        window = table["window"]
        t = self.trials
        mine = t["group"] == g
        means = []
        for c in table["checkpoints"]:
            per_seed = []
            for seed in np.unique(t["seed"][mine]):
                sel = mine & (t["seed"] == seed) & (t["insertion"] >= c) & (t["insertion"] < c + window)
                if sel.any():
                    per_seed.append(t["attempts"][sel].mean())
            means.append(float(np.mean(per_seed)) if per_seed else float("nan"))
        return list(table["checkpoints"]), means


def _read_records(path):
    text = _core.read_text(path)
    lines = text.split("\n")
    records = []
    for i, line in enumerate(lines):
        if not line:
            continue
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            if i == len(lines) - 1 or (i == len(lines) - 2 and lines[-1] == ""):
                break  # a torn last line of a killed batch, as the harness reads it
            raise _core.InputError(f"{path}:{i + 1}: not a JSON record")
    return records


def load_results(directory):
    """Reads DIR/summary.json and every run log (runs/<id>.jsonl or .jsonl.gz). Returns :class:`Results`.
    Raises InputError for a directory without a summary."""
    directory = str(directory)
    summary_path = os.path.join(directory, "summary.json")
    try:
        summary = json.loads(_core.read_text(summary_path))
    except json.JSONDecodeError as e:
        raise _core.InputError(f"{summary_path}:{e.lineno}:{e.colno}: {e.msg}") from None
    groups = [g["name"] for g in summary["groups"]]
    logs = {}
    for path in glob.glob(os.path.join(directory, "runs", "*.jsonl")) + glob.glob(os.path.join(directory, "runs", "*.jsonl.gz")):
        base = path[:-3] if path.endswith(".gz") else path
        if base in logs:
            continue  # the plain log wins over its compressed copy, as the harness reads them
        logs[base] = _read_records(base)
    runs = []
    for records in logs.values():
        if not records or records[0].get("record") != "header" or records[0].get("group") not in groups:
            continue
        head = records[0]
        runs.append((groups.index(head["group"]), int(head["seed"]), [r for r in records[1:] if r.get("record") == "trial"]))
    runs.sort(key=lambda r: (r[0], r[1]))

    t_cols = {k: [] for k in ("group", "seed", "insertion", "attempts", "success", "inserted", "error")}
    a_cols = {k: [] for k in ("group", "seed", "insertion", "attempt", "point", "wrench", "correction", "prediction", "success")}
    nan2 = [float("nan")] * 2
    for g, seed, trials in runs:
        for t in trials:
            t_cols["group"].append(g)
            t_cols["seed"].append(seed)
            t_cols["insertion"].append(t["insertion"])
            t_cols["attempts"].append(t["attempts"])
            t_cols["success"].append(t["success"])
            t_cols["inserted"].append(t["inserted"])
            t_cols["error"].append("error" in t)
            for k, a in enumerate(t["attempt_log"]):
                a_cols["group"].append(g)
                a_cols["seed"].append(seed)
                a_cols["insertion"].append(t["insertion"])
                a_cols["attempt"].append(k + 1)
                a_cols["point"].append(a["point_m"])
                a_cols["wrench"].append(a["wrench"])
                nxt = a.get("next_point_m")
                a_cols["correction"].append([nxt[0] - a["point_m"][0], nxt[1] - a["point_m"][1]] if nxt else nan2)
                a_cols["prediction"].append(a.get("prediction_m", nan2))
                a_cols["success"].append(a["detected_success"])
    int_keys = {"group", "seed", "insertion", "attempts", "attempt"}
    bool_keys = {"success", "inserted", "error"}

    def arrays(cols, width):
        out = {}
        for k, v in cols.items():
            if k in int_keys:
                out[k] = np.asarray(v, dtype=np.int64)
            elif k in bool_keys:
                out[k] = np.asarray(v, dtype=bool)
            else:
                out[k] = np.asarray(v, dtype=np.float64).reshape(-1, width[k])
        return out

    return Results(directory, summary, arrays(t_cols, {}),
                   arrays(a_cols, {"point": 2, "wrench": 6, "correction": 2, "prediction": 2}))
