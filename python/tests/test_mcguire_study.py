"""scripts/mcguire_study.py: per-planner success and path ratios over the reached runs of
one family, McGuire et al.'s figures beside the planners they share, clear errors."""
import os
import subprocess
import sys

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "mcguire_study.py")
HEADER = "family,planner,outcome,path_length_m,optimal_m,astar8_m\n"


def write(path, rows):
    path.write_text(HEADER + "".join(",".join(r) + "\n" for r in rows))
    return str(path)


def study(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def table(stdout):
    return {line.split(" | ")[0].strip("| "): line for line in stdout.splitlines()
            if line.startswith("| ") and "planner" not in line}


def test_ratios_over_reached_runs_of_the_family(tmp_path):
    runs = write(tmp_path / "runs.csv", [
        ("indoor", "bug2", "reached", "20", "10", "8"),
        ("indoor", "bug2", "reached", "40", "10", "10"),
        ("indoor", "bug2", "timeout", "90", "10", "10"),   # not reached: no ratio
        ("indoor", "mcsb", "reached", "12", "10", ""),     # no A*: that ratio left out
        ("rects", "mcsb", "stuck", "1", "10", "10"),       # another family: left out
    ])
    run = study(runs)
    assert run.returncode == 0, run.stderr
    rows = table(run.stdout)
    # bug2: ratios 2 and 4 over the optimum, 2.5 and 4 over A*; McGuire's Bug2 beside it.
    assert rows["bug2"] == ("| bug2 | 3 | 66.7 % | 3.00, 3.00 | 3.25, 3.25 | 0.78, ~3.15 "
                            "| 0 / 0 / 1 / 0 |")
    assert rows["mcsb"] == "| mcsb | 1 | 100.0 % | 1.20, 1.20 | -, - | - | 0 / 0 / 0 / 0 |"
    assert set(rows) == {"bug2", "mcsb"}


def test_missing_column_or_family_is_an_error(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("family,planner,outcome\nindoor,mcsb,reached\n")
    run = study(str(bad))
    assert run.returncode != 0 and "astar8_m" in run.stderr
    runs = write(tmp_path / "runs.csv", [("rects", "mcsb", "reached", "1", "1", "1")])
    run = study(runs)
    assert run.returncode != 0 and "no rows of family 'indoor'" in run.stderr


def test_astar_from_another_file_and_several_files(tmp_path):
    old = tmp_path / "old.csv"
    old.write_text("family,scenario,planner,outcome,path_length_m,optimal_m\n"
                   "indoor,f1,bug1,reached,30,10\n"
                   "indoor,f2,bug1,reached,30,10\n")
    new = tmp_path / "new.csv"
    new.write_text(HEADER.replace("family,", "family,scenario,") +
                   "indoor,f1,com,reached,20,10,10\n"
                   "indoor,f2,com,stuck,5,10,5\n")
    run = study(str(old), str(new), "--astar-from", str(new))
    assert run.returncode == 0, run.stderr
    rows = table(run.stdout)
    # bug1's A* ratios come from new.csv's scenarios: 30 / 10 and 30 / 5.
    assert rows["bug1"] == "| bug1 | 2 | 100.0 % | 3.00, 3.00 | 4.50, 4.50 | - | 0 / 0 / 0 / 0 |"
    assert rows["com"] == ("| com | 2 | 50.0 % | 2.00, 2.00 | 2.00, 2.00 | 0.59, ~2.7 "
                           "| 0 / 1 / 0 / 0 |")
