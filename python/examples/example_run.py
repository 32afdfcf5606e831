"""What every example does with its policy: run it on the paper's regime, then put its Table II beside the
committed built-in policies' with ``compare``."""
import argparse
import pathlib

import skill_harness as sh

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main(policy, description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--out", required=True, help="result directory to create")
    p.add_argument("--experiment", default=str(ROOT / "experiments" / "peg_ring_paper.json"))
    p.add_argument("--reference", default=str(ROOT / "results" / "peg_ring" / "paper_regime"))
    p.add_argument("--seeds", default="1..10")
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    # The labels of bls_polar: the hole's centre the cell locates after each success.
    report = sh.run(a.experiment, a.out, seeds=a.seeds, jobs=a.jobs, policy=policy,
                    overrides={"policy.relabel": "located_centre"}, check=True)
    print(report["screen"])
    print(sh.compare(a.reference, a.out, against="bls_polar"))
