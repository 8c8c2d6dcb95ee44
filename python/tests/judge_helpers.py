"""Shared by the body judge's tests: where the judge and the CLI are, and synthetic runs
(trace.csv, result.json and a scenario file written from pose arrays)."""
import json
import math
import os
import sys

import numpy as np

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
JUDGE_DIR = os.path.join(SOURCE_DIR, "tests", "judge")
JUDGE = os.path.join(JUDGE_DIR, "body_judge.py")
BUILD_DIR = os.environ.get("CENTIBUG_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
CLI = os.path.join(BUILD_DIR, "centibug")
if JUDGE_DIR not in sys.path:
    sys.path.insert(0, JUDGE_DIR)

HITCH = 0.065
DT = 0.05
TURN_RATE = 1.0   # rad/s: omega * dt = 0.05 rad


def straight_chain(x, y, heading, rakes=6, hitch=HITCH):
    """(N, 3): a straight chain behind a head at (x, y, heading)."""
    i = np.arange(rakes)
    return np.stack([x - i * hitch * math.cos(heading), y - i * hitch * math.sin(heading),
                     np.full(rakes, heading)], axis=1)


def write_run(folder, frames, start=(0.0, 0.0, 0.0), steps=None, pan=None, scenario_extra="",
              result_extra=None):
    """A run folder with trace.csv (one row per pose array of `frames`, (F, N, 3)),
    result.json (plus `result_extra`'s keys) and scenario.yaml; returns (folder, scenario
    path)."""
    frames = np.asarray(frames, dtype=float)
    count, rakes = frames.shape[0], frames.shape[1]
    steps = list(range(count)) if steps is None else list(steps)
    os.makedirs(folder, exist_ok=True)
    header = ["step", "time_s", "command", "amount", "moved_m", "turned_rad", "min_clearance_m",
              "collisions"] + ["%s%d" % (c, i) for i in range(rakes) for c in ("x", "y", "heading")]
    if pan is not None:
        header.append("sensor_pan")
    lines = [",".join(header)]
    for k in range(count):
        cells = [str(steps[k]), repr((steps[k] + 1) * DT), "forward", "0.01", "0.01", "0", "1",
                 "0"] + [repr(float(v)) for v in frames[k].reshape(-1)]
        if pan is not None:
            cells.append(repr(float(pan[k])))
        lines.append(",".join(cells))
    with open(os.path.join(folder, "trace.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    result = {"outcome": "timeout", "planner": "synthetic", "scenario": "synthetic",
              "robot": {"rakes": rakes, "turn_rate": TURN_RATE},
              "task": {"start": list(start), "dt_s": DT}}
    result.update(result_extra or {})
    with open(os.path.join(folder, "result.json"), "w") as f:
        json.dump(result, f)
    scenario = os.path.join(folder, "scenario.yaml")
    with open(scenario, "w") as f:
        f.write("robot:\n  rakes: %d\n  hitch_spacing: %r\n  turn_rate_deg: %r\n%s"
                "task: {start: {x: 0, y: 0}, goal: [5, 0]}\nsim: {dt: %r}\n" %
                (rakes, HITCH, math.degrees(TURN_RATE), scenario_extra, DT))
    return folder, scenario


def drive_straight(count, rakes=6, step=0.01):
    """Frames of a straight chain driving along +x from the origin."""
    return np.stack([straight_chain((k + 1) * step, 0.0, 0.0, rakes) for k in range(count)])
