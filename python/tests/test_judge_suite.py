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


def test_judge_suite_resumes_from_its_state_folder(tmp_path):
    # A run stopped part-way (here: shard 9's files removed) picks up where it stopped: the
    # shards it has are kept, the missing one is benchmarked and judged, and the merged
    # runs.csv is the same as that of the whole run.
    state, out = tmp_path / "state", tmp_path / "out"
    command = ["bash", SCRIPT, os.path.join(SOURCE_DIR, "suites", "quick.yaml"), "--shards",
               "9", "--jobs", "2", "--cli", CLI, "--out", str(out), "--no-plots", "--state",
               str(state)]
    first = subprocess.run(command, capture_output=True, text=True, cwd=SOURCE_DIR)
    assert first.returncode == 0, first.stderr
    assert sorted(os.listdir(state)) == sorted(["csv-%d" % k for k in range(1, 10)] +
                                               ["judge-%d.json" % k for k in range(1, 10)])

    def simulated(path):   # every column but the wall-clock ones
        with open(path) as f:
            return [{k: v for k, v in row.items() if k not in ("planner_us_per_step", "wall_s")}
                    for row in csv.DictReader(f)]

    whole = simulated(out / "runs.csv")
    os.remove(state / "judge-9.json")
    again = subprocess.run(command, capture_output=True, text=True, cwd=SOURCE_DIR)
    assert again.returncode == 0, again.stderr
    for k in range(1, 9):
        assert "shard %d/9: judged before, kept" % k in again.stderr
    assert "shard 9/9: bench" in again.stderr and "shard 1/9: bench" not in again.stderr
    assert simulated(out / "runs.csv") == whole
