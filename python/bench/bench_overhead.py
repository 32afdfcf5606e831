#!/usr/bin/env python3
"""The cost of a Python policy in the loop (`make bench` runs it; figures only, no assertion).

1. predict: seconds per call through the harness's CorrectionModel seam into a Python policy that wraps the
   C++ BLS, and into one that returns a constant, against the C++ BLS policy's own call (each timed in C++,
   over --calls calls, best of --repeats).
2. batch: the one-policy Table II batch (experiments/peg_ring.json with policy.type bls, seeds 1..10,
   100 + 5 insertions, --jobs 2) with the C++ policy, then with the Python policy wrapping the same C++ BLS
   (whose tables must be identical), best wall time of --batches each.

    PYTHONPATH=build/release/python python3 python/bench/bench_overhead.py [--quick]
"""
import argparse
import pathlib
import shutil
import tempfile

import numpy as np

import skill_harness as sh
from skill_harness import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENT = str(ROOT / "experiments" / "peg_ring.json")


WrappedBls = sh.CppBls


class Constant:
    def calibrate(self, wrenches, corrections):
        self.c = np.zeros(2)

    def predict(self, wrench):
        return self.c


def probes(k=8, radius_m=0.002):
    # Rim contacts of the calibration's geometry: 6 N down the peg, the lever pointing at the probe's offset.
    a = 2 * np.pi * np.arange(k) / k
    offsets = radius_m * np.stack([np.cos(a), np.sin(a)], axis=1)
    w = np.zeros((k, 6))
    w[:, 2] = 6.0
    w[:, 3], w[:, 4] = -6.0 * 0.016 * np.sin(a), 6.0 * 0.016 * np.cos(a)
    return w, -offsets


def bench_predict(calls, repeats):
    context = _core.policy_context(EXPERIMENT, 1)
    w, y = probes()
    wrench = w[1] + np.array([0.1, -0.2, 0.3, 0.01, 0.02, 0.0])
    best = lambda f: min(f() for _ in range(repeats))
    cpp = best(lambda: _core.time_predict_cpp(context, w, y, wrench, calls))
    wrapped = best(lambda: _core.time_predict_python(WrappedBls(), context, w, y, wrench, calls))
    constant = best(lambda: _core.time_predict_python(Constant(), context, w, y, wrench, calls))
    print(f"predict, C++ BLS policy:                 {cpp * 1e6:8.2f} us/call")
    print(f"predict, Python policy wrapping the BLS: {wrapped * 1e6:8.2f} us/call  ({(wrapped - cpp) * 1e6:+.2f} us over C++)")
    print(f"predict, Python policy returning zeros:  {constant * 1e6:8.2f} us/call  (the seam alone)")


def bench_batch(seeds, batches, jobs):
    scratch = pathlib.Path(tempfile.mkdtemp(prefix="bench_overhead_"))
    try:
        walls = {"cpp": [], "python": []}
        summaries = {}
        for i in range(batches):
            for kind in ("cpp", "python"):
                out = scratch / f"{kind}{i}"
                if kind == "cpp":
                    r = sh.run(EXPERIMENT, out, seeds=seeds, jobs=jobs, overrides={"policy.type": "bls"}, check=True)
                else:
                    r = sh.run(EXPERIMENT, out, seeds=seeds, jobs=jobs, policy=WrappedBls(), check=True)
                walls[kind].append(r["wall_time_s"])
                summaries[kind] = r["summary"]["groups"][0]["table"]
        same = summaries["cpp"] == summaries["python"]
        c, p = min(walls["cpp"]), min(walls["python"])
        print(f"batch (seeds {seeds}, jobs {jobs}), C++ bls:            " + ", ".join(f"{x:.2f}" for x in walls["cpp"]) + " s")
        print(f"batch (seeds {seeds}, jobs {jobs}), Python-wrapped bls: " + ", ".join(f"{x:.2f}" for x in walls["python"]) + " s")
        print(f"best wall: {c:.2f} s vs {p:.2f} s ({100 * (p - c) / c:+.1f} %); tables identical: {same}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="2 seeds and one batch each (a smoke run)")
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--batches", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    bench_predict(a.calls, a.repeats)
    bench_batch("1..2" if a.quick else "1..10", 1 if a.quick else a.batches, a.jobs)


if __name__ == "__main__":
    main()
