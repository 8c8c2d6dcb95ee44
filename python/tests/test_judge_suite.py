"""scripts/judge-suite.sh on suites/quick.yaml in two shards: every run benchmarked and
judged, the shards' traces deleted, runs.csv merged, totals printed; and (issue 10) every run
physically possible, so the script exits 0."""
import csv
import json
import os
import subprocess

from judge_helpers import CLI, SOURCE_DIR

SCRIPT = os.path.join(SOURCE_DIR, "scripts", "judge-suite.sh")
KINDS = ("self_overlap", "adjacent_overlap", "turn_rate", "pan_rate", "hitch", "sweep_overlap",
         "joint_limit", "slip", "follower_jump", "trailer_backward", "sim_disagrees")


def test_judge_suite_benchmarks_and_judges_quick_in_shards(tmp_path):
    temp = tmp_path / "tmp"
    temp.mkdir()
    out = tmp_path / "out"
    run = subprocess.run(["bash", SCRIPT, os.path.join(SOURCE_DIR, "suites", "quick.yaml"),
                          "--shards", "2", "--jobs", "2", "--cli", CLI, "--out", str(out),
                          "--no-plots"],
                         capture_output=True, text=True, cwd=SOURCE_DIR,
                         env=dict(os.environ, TMPDIR=str(temp)))
    assert run.returncode == 0, run.stderr
    assert os.listdir(temp) == []   # the shards' traces and scenario files are gone
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    with open(out / "body_judge.json") as f:
        report = json.load(f)
    judged = [r for r in rows if r["outcome"] != "error"]
    assert len(report["runs"]) == len(judged) > 100
    assert sum(t["runs"] for t in report["totals"].values()) == len(judged)
    assert set(report["totals"]) == {r["planner"] for r in judged}
    assert "planner" in run.stdout and "judged %d runs" % len(judged) in run.stdout
    # The body is a physical one in every run: nothing found.
    found = {p: {k: t[k] for k in KINDS if t[k]} for p, t in report["totals"].items()}
    assert not any(found.values()), json.dumps(found)
