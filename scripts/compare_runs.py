#!/usr/bin/env python3
"""Per-planner comparison of two or more `centibug bench` runs.csv files, as a Markdown table.

    /usr/bin/python3 scripts/compare_runs.py BEFORE=old/runs.csv AFTER=new/runs.csv [...]

Only the runs that every file has (same scenario, planner and seed) are compared, so a suite
that grew or a partial run still gives a fair table; how many runs of each file were left out
is printed under it. For each label: runs reached (and %) and runs that ended in a collision;
between the first and the last label: runs lost and gained; for the last label: runs with a
self-collision, runs stopped by the body guard, and errors. Exit code 1 on a malformed file.
"""
import csv
import sys
from collections import defaultdict

REQUIRED = ("scenario", "planner", "seed", "outcome", "reason")


def load(label, path):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
            if missing:
                sys.exit(f"compare_runs.py: {path}: no column {', '.join(missing)} ({label})")
            return {(r["scenario"], r["planner"], r["seed"]): r for r in reader}
    except OSError as e:
        sys.exit(f"compare_runs.py: {path}: {e.strerror}")


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv):
        sys.exit("usage: compare_runs.py LABEL=runs.csv LABEL=runs.csv [...]")
    labels, files = zip(*(a.split("=", 1) for a in argv))
    runs = [load(label, path) for label, path in zip(labels, files)]
    common = set(runs[0])
    for r in runs[1:]:
        common &= set(r)
    planners = sorted({k[1] for k in common})
    first, last = runs[0], runs[-1]
    count = defaultdict(lambda: defaultdict(int))
    for key in common:
        c = count[key[1]]
        c["runs"] += 1
        for i, r in enumerate(runs):
            c[f"reached{i}"] += r[key]["outcome"] == "reached"
            c[f"collision{i}"] += r[key]["outcome"] == "collision"
        was, now = first[key]["outcome"] == "reached", last[key]["outcome"] == "reached"
        c["lost"] += was and not now
        c["gained"] += now and not was
        c["self"] += int(last[key].get("collisions_self") or 0) > 0
        c["guard"] += "body guard" in last[key]["reason"]
        c["errors"] += last[key]["outcome"] == "error"
    head = ["planner", "runs"] + [f"reached {l}" for l in labels]
    head += [f"lost / gained ({labels[0]} -> {labels[-1]})"]
    head += ["collisions " + " -> ".join(labels), "self-collisions", "stopped by the body guard",
             "errors"]
    print("| " + " | ".join(head) + " |")
    print("|---|" + "---:|" * (len(head) - 1))
    for p in planners:
        c = count[p]
        n = c["runs"]
        cells = [p, str(n)]
        cells += [f"{c[f'reached{i}']} ({100.0 * c[f'reached{i}'] / n:.1f}%)" for i in range(len(runs))]
        cells += [f"{c['lost']} / {c['gained']}"]
        cells += [" -> ".join(str(c[f"collision{i}"]) for i in range(len(runs)))]
        cells += [str(c["self"]), str(c["guard"]), str(c["errors"])]
        print("| " + " | ".join(cells) + " |")
    print()
    print(f"{len(common)} runs in every file; left out: " +
          ", ".join(f"{label} {len(r) - len(common)}" for label, r in zip(labels, runs)))


if __name__ == "__main__":
    main(sys.argv[1:])
