#!/usr/bin/env python3
"""scripts/readme-tables --merge against `harness table`: for every committed peg-ring folder, the merged table of
that one folder prints the harness's attempts table row for row (the same cells from the same summary.json), and
the merged success and detection rows are the harness's second table's. Joining folders keeps every group.
    merged_table_test.py HARNESS SOURCE_DIR"""
import importlib.machinery
import importlib.util
import subprocess
import sys
from pathlib import Path

harness, root = sys.argv[1], Path(sys.argv[2])
loader = importlib.machinery.SourceFileLoader("readme_tables", str(root / "scripts/readme-tables"))
spec = importlib.util.spec_from_loader("readme_tables", loader)
rt = importlib.util.module_from_spec(spec)
loader.exec_module(rt)

folders = sorted(str(p.parent.relative_to(root)) for p in root.glob("results/peg_ring*/*/summary.json"))
assert len(folders) >= 20, folders
failures = []
for folder in folders:
    printed = rt.tables(subprocess.run([harness, "table", str(root / folder), "--paper"], capture_output=True,
                                       text=True, check=True).stdout)
    merged = rt.merged_table(folder, ["--paper"], folder)
    attempts = printed[0]
    if merged[: len(attempts)] != attempts:
        failures.append(f"{folder}: attempts table differs")
    # The second table: | group | seeds | success rate | detection | errors |, one row per group.
    rows = [r.strip("|").split(" | ") for r in printed[1][2:]]
    success = merged[len(attempts)].strip("|").split(" | ")[1:-1]
    detection = merged[len(attempts) + 2].strip("|").split(" | ")[1:-1]
    if [r[2].strip() for r in rows] != [c.strip() for c in success]:
        failures.append(f"{folder}: success rates differ")
    if [r[3].strip() for r in rows] != [c.strip() for c in detection]:
        failures.append(f"{folder}: detection counts differ")
joined = rt.merged_table("+".join(folders[:3]), [], "joined")
groups = sum(len(rt.tables(subprocess.run([harness, "table", str(root / f)], capture_output=True, text=True,
                                          check=True).stdout)[1]) - 2 for f in folders[:3])
if len(joined[0].strip("|").split(" | ")) != 1 + groups:
    failures.append(f"joined table of {folders[:3]} has not one column per group ({groups})")
print("\n".join(failures) or f"{len(folders)} folders: merged tables are the harness's")
sys.exit(1 if failures else 0)
