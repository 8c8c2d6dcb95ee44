#!/usr/bin/python3
"""Plots for `centibug bench`: reads runs.csv, writes SVGs next to it.

Usage: /usr/bin/python3 scripts/plot_bench.py RUNS_CSV OUT_DIR [--quiet]

The plotting itself is python/centibug/plots.py, the module centibug.bench() uses in Python
(installed next to this script as plots.py).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
for folder in (os.path.join(HERE, "..", "python", "centibug"), HERE):
    if os.path.exists(os.path.join(folder, "plots.py")):
        sys.path.insert(0, folder)
        break
import plots  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 1
    runs_csv, out_dir = argv[1], argv[2]
    written = plots.plot_runs(plots.read_runs(runs_csv), out_dir)
    if "--quiet" not in argv[3:]:
        for path in written:
            print("wrote " + path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
