#!/usr/bin/python3
"""Cost of Python in centibug (BENCHMARKS.md, "Python"):

1. A planner written in Python against the same logic in C++ (the tutorial's straight
   planner, examples/own-planner): planner microseconds per step, as the simulator measures
   them around Planner::Step (for Python: the GIL, the observation's conversion, the call).
2. The bindings around C++ planners: suites/quick.yaml through centibug.bench() against the
   CLI's `centibug bench`, same jobs, wall seconds, alternating runs.

Usage: /usr/bin/python3 scripts/bench_python.py [--repeat N] [--out CSV]
Needs the Release build (scripts/setup.sh) and ../shared/data for quick.yaml.
"""
import argparse
import csv
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BUILD_DIR = os.environ.get("CENTIBUG_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
sys.path.insert(0, os.path.join(BUILD_DIR, "python"))
os.environ.setdefault("CENTIBUG_DATA", os.path.join(SOURCE_DIR, "..", "shared", "data"))
import centibug  # noqa: E402


class StraightToGoal(centibug.Planner):
    """The Python twin of examples/own-planner/straight_planner.h."""

    def __init__(self, aim_tolerance=1e-3):
        self.aim_tolerance = aim_tolerance

    def step(self, observation):
        x, y, heading = observation.rakes[0]
        gx, gy = self.problem.goal
        error = math.remainder(math.atan2(gy - y, gx - x) - heading, 2 * math.pi)
        if abs(error) > self.aim_tolerance:
            return centibug.Decision.turn(error)
        return centibug.Decision.forward(math.hypot(gx - x, gy - y))


def planner_cost(repeat):
    centibug._core.register_example_planners()
    rows = []
    for scene in ("open_field", "long_wall"):
        scenario = centibug.load_scenario(os.path.join(SOURCE_DIR, "scenarios", scene + ".yaml"))
        for label, planner in (("c++ straight", "straight"), ("python straight", None)):
            costs, steps = [], 0
            for _ in range(repeat):
                result = centibug.run(scenario, planner=planner or StraightToGoal())
                costs.append(result.metrics["planner_us_per_step"])
                steps = result.metrics["steps"]
            rows.append({"measure": "planner_us_per_step", "case": scene, "variant": label,
                         "median": statistics.median(costs), "min": min(costs),
                         "max": max(costs), "n": repeat, "steps": steps})
    return rows


def bench_cost(repeat, jobs):
    suite = os.path.join(SOURCE_DIR, "suites", "quick.yaml")
    cli, python = [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as out:
            start = time.perf_counter()
            subprocess.run([os.path.join(BUILD_DIR, "centibug"), "bench", suite, "--jobs",
                            str(jobs), "--out", out, "--quiet", "--no-plots"], check=True,
                           cwd=SOURCE_DIR)
            cli.append(time.perf_counter() - start)
        start = time.perf_counter()
        centibug.bench(suite, jobs=jobs)
        python.append(time.perf_counter() - start)
    return [{"measure": "quick_yaml_wall_s", "case": "jobs %d" % jobs, "variant": variant,
             "median": statistics.median(times), "min": min(times), "max": max(times),
             "n": repeat, "steps": ""} for variant, times in (("cli", cli), ("python", python))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", help="write the rows as CSV here")
    args = parser.parse_args()
    rows = planner_cost(args.repeat) + bench_cost(max(1, args.repeat // 2 + 1), args.jobs)
    writer = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    if args.out:
        with open(args.out, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
