"""Plots of benchmark runs (the rows of runs.csv): one module for `centibug bench`
(through scripts/plot_bench.py) and for centibug.bench() in Python.

  path_ratio.svg    box plot of path ratio (successful runs with an optimum) per planner,
                    one panel per family
  success_rate.svg  success rate (outcome "reached") per planner, bars grouped by family

Uses only the standard library and matplotlib (Agg backend, no display needed); it does
not need the compiled centibug module.
"""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def ordered(values):
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def save(fig, path):
    # Written to a temporary name and renamed, like every other output of the bench.
    tmp = path + ".tmp"
    fig.savefig(tmp, format="svg", bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def read_runs(runs_csv):
    """The rows of a runs.csv file as dicts of strings."""
    with open(runs_csv, newline="") as f:
        return list(csv.DictReader(f))


def plot_runs(rows, out_dir):
    """Writes path_ratio.svg and success_rate.svg for `rows` (dicts with at least planner,
    family, outcome and path_ratio, as in runs.csv) into out_dir; returns their paths."""
    rows = [{k: ("" if v is None else str(v)) for k, v in r.items()} for r in rows]
    os.makedirs(out_dir, exist_ok=True)
    planners = ordered(r["planner"] for r in rows)
    families = ordered(r["family"] for r in rows)
    written = []

    # Path ratio box plots, one panel per family.
    fig, axes = plt.subplots(1, max(1, len(families)), figsize=(max(4, 3.2 * len(families)), 4),
                             squeeze=False, sharey=True)
    for ax, family in zip(axes[0], families):
        data = []
        for p in planners:
            data.append([float(r["path_ratio"]) for r in rows
                         if r["planner"] == p and r["family"] == family and r["path_ratio"]])
        positions = [i + 1 for i, d in enumerate(data) if d]
        if positions:
            ax.boxplot([d for d in data if d], positions=positions, widths=0.6)
        else:
            ax.text(0.5, 0.5, "no optimum\nor no success", ha="center", va="center",
                    transform=ax.transAxes, color="grey")
        ax.set_xticks(range(1, len(planners) + 1))
        ax.set_xticklabels(planners, rotation=60, ha="right", fontsize=8)
        ax.set_xlim(0.5, len(planners) + 0.5)
        ax.set_title(family)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("path length / optimal")
    fig.suptitle("Path ratio of successful runs")
    path = os.path.join(out_dir, "path_ratio.svg")
    save(fig, path)
    written.append(path)

    # Success rate bars per planner, grouped by family.
    fig, ax = plt.subplots(figsize=(max(5, 0.9 * len(planners) * max(1, len(families)) / 2), 4))
    width = 0.8 / max(1, len(families))
    for j, family in enumerate(families):
        rates = []
        for p in planners:
            sel = [r for r in rows if r["planner"] == p and r["family"] == family]
            rates.append(100.0 * sum(r["outcome"] == "reached" for r in sel) / len(sel)
                         if sel else 0.0)
        ax.bar([i + (j - (len(families) - 1) / 2) * width for i in range(len(planners))],
               rates, width=width, label=family)
    ax.set_xticks(range(len(planners)))
    ax.set_xticklabels(planners, rotation=45, ha="right")
    ax.set_ylabel("success rate [%]")
    ax.set_ylim(0, 100)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, ncol=min(3, max(1, len(families))))
    ax.set_title("Success rate (outcome reached)")
    path = os.path.join(out_dir, "success_rate.svg")
    save(fig, path)
    written.append(path)

    return written
