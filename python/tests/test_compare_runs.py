"""scripts/compare_runs.py: per-planner counts on the runs every file has, and a clear error
for a file without the columns it needs."""
import os
import subprocess
import sys

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "compare_runs.py")
HEADER = "scenario,planner,seed,outcome,reason,collisions_self\n"


def write(path, rows):
    path.write_text(HEADER + "".join(",".join(r) + "\n" for r in rows))
    return str(path)


def compare(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def test_counts_only_the_runs_both_files_have(tmp_path):
    before = write(tmp_path / "a.csv", [
        ("s1", "mcsb", "1", "reached", "", "0"),
        ("s2", "mcsb", "1", "collision", "hit", "0"),
        ("s3", "mcsb", "1", "reached", "", "0"),
        ("s1", "bug2", "1", "reached", "", "0"),
    ])
    after = write(tmp_path / "b.csv", [
        ("s1", "mcsb", "1", "reached", "", "0"),
        ("s2", "mcsb", "1", "reached", "", "0"),
        ("s3", "mcsb", "1", "stuck", "x (body guard)", "0"),
        ("s1", "bug2", "1", "collision", "rake 0 hit rake 4", "1"),
        ("s9", "bug2", "1", "reached", "", "0"),   # only in the second file: left out
    ])
    run = compare(f"old={before}", f"new={after}")
    assert run.returncode == 0, run.stderr
    rows = {line.split(" | ")[0].strip("| "): line for line in run.stdout.splitlines()
            if line.startswith("| ") and "planner" not in line}
    assert rows["mcsb"] == "| mcsb | 3 | 2 (66.7%) | 2 (66.7%) | 1 / 1 | 1 -> 0 | 0 | 1 | 0 |"
    assert rows["bug2"] == "| bug2 | 1 | 1 (100.0%) | 0 (0.0%) | 1 / 0 | 0 -> 1 | 1 | 0 | 0 |"
    assert "4 runs in every file; left out: old 0, new 1" in run.stdout


def test_a_file_without_the_columns_is_named(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("scenario,planner\ns1,mcsb\n")
    run = compare(f"a={bad}", f"b={bad}")
    assert run.returncode == 1
    assert "bad.csv" in run.stderr and "seed" in run.stderr
