#!/usr/bin/env python3
"""The indoor study of McGuire et al. 2019 from a `centibug bench` runs.csv, as Markdown.

    /usr/bin/python3 scripts/mcguire_study.py runs.csv [more.csv ...] [--family indoor]
        [--astar-from runs.csv]

K. N. McGuire, G. C. H. E. de Croon, K. Tuyls, "A comparative study of bug algorithms for
robot navigation", Robotics and Autonomous Systems 121, 2019, ran bug algorithms on 200
generated indoor floors and report success and the path length over an 8-connected grid A*.
Per planner (rows of the family only): runs, success, then over the reached runs the median
and mean of path / optimal_m (the disc's optimum) and of path / astar8_m (their yardstick),
their published figures where they give one, and how the other runs ended (read from their figures, as quoted in
centibug's issue 12). Several runs.csv files are read as one table (a planner in two of
them: both sets of rows count). --astar-from takes astar8_m per scenario from another
runs.csv (a file written before the column existed has it empty). Exit code 1 on a
malformed file or when the family has no rows.
"""
import argparse
import csv
import statistics
import sys
from collections import defaultdict

REQUIRED = ("family", "planner", "outcome", "path_length_m", "optimal_m", "astar8_m")

# Their figures for the planners they share with centibug: success rate, path / A* (about).
PUBLISHED = {
    "com": (0.59, 2.7),
    "bug2": (0.78, 3.15),
    "alg1": (0.71, 3.5),
    "alg2": (0.85, 2.65),
}


def ratios(rows, column):
    out = []
    for r in rows:
        if r["outcome"] != "reached" or not r[column]:
            continue
        reference = float(r[column])
        if reference > 0.0:
            out.append(float(r["path_length_m"]) / reference)
    return out


def stat(values):
    if not values:
        return "-", "-"
    return f"{statistics.median(values):.2f}", f"{statistics.fmean(values):.2f}"


def read(path, required):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in required if c not in (reader.fieldnames or [])]
            if missing:
                sys.exit(f"mcguire_study.py: {path}: no column {', '.join(missing)}")
            return list(reader)
    except OSError as e:
        sys.exit(f"mcguire_study.py: {path}: {e.strerror}")


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs_csv", nargs="+")
    parser.add_argument("--family", default="indoor")
    parser.add_argument("--astar-from", dest="astar_from")
    args = parser.parse_args(argv)
    astar = {}
    if args.astar_from:
        for r in read(args.astar_from, ("scenario", "astar8_m")):
            if r["astar8_m"]:
                astar[r["scenario"]] = r["astar8_m"]
    need = REQUIRED if not args.astar_from else REQUIRED[:-1] + ("scenario",)
    rows = []
    for path in args.runs_csv:
        for r in read(path, need):
            if r["family"] != args.family:
                continue
            if args.astar_from:
                r["astar8_m"] = astar.get(r["scenario"], "")
            rows.append(r)
    if not rows:
        sys.exit(f"mcguire_study.py: {', '.join(args.runs_csv)}: no rows of family "
                 f"'{args.family}'")
    by_planner = defaultdict(list)
    for r in rows:
        by_planner[r["planner"]].append(r)
    print("| planner | runs | success | path / optimum (median, mean) "
          "| path / A* 8-conn. (median, mean) | McGuire et al.: success, path / A* "
          "| unreachable / stuck / timeout / collision |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for planner in sorted(by_planner, key=lambda p: (-sum(
            r["outcome"] == "reached" for r in by_planner[p]), p)):
        group = by_planner[planner]
        reached = sum(r["outcome"] == "reached" for r in group)
        optimum = stat(ratios(group, "optimal_m"))
        astar = stat(ratios(group, "astar8_m"))
        published = PUBLISHED.get(planner)
        theirs = f"{published[0]:.2f}, ~{published[1]}" if published else "-"
        ends = " / ".join(str(sum(r["outcome"] == o for r in group))
                          for o in ("unreachable", "stuck", "timeout", "collision"))
        print(f"| {planner} | {len(group)} | {100.0 * reached / len(group):.1f} % "
              f"| {optimum[0]}, {optimum[1]} | {astar[0]}, {astar[1]} | {theirs} | {ends} |")


if __name__ == "__main__":
    main(sys.argv[1:])
