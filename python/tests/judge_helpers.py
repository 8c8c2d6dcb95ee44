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
              result_extra=None, commands=None):
    """A run folder with trace.csv (one row per pose array of `frames`, (F, N, 3); the
    command of every row `forward` unless `commands` gives them), result.json (plus
    `result_extra`'s keys) and scenario.yaml; returns (folder, scenario path)."""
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
        command = "forward" if commands is None else commands[k]
        cells = [str(steps[k]), repr((steps[k] + 1) * DT), command, "0.01", "0.01", "0", "1",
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


def _pulled(follower, before, after, hitch):
    """Where a trailer at `follower` ends when its hitch point moves straight from `before` to
    `after`: the exact tractrix, tan(phi / 2) shrinking by exp(-s / hitch) for the angle phi
    between the pull and the bar."""
    ux, uy = after[0] - before[0], after[1] - before[1]
    pulled = math.hypot(ux, uy)
    if pulled == 0.0:
        return follower
    along = math.atan2(uy, ux)
    bar = math.atan2(before[1] - follower[1], before[0] - follower[0])
    phi = (bar - along + math.pi) % (2.0 * math.pi) - math.pi
    phi = 2.0 * math.atan(math.tan(0.5 * phi) * math.exp(-pulled / hitch))
    return (after[0] - hitch * math.cos(along + phi), after[1] - hitch * math.sin(along + phi))


def trailer_frames(commands, rakes=6, hitch=HITCH, substeps=100, kick=None):
    """Frames of a chain of passive trailers (every follower's centre moves only along its own
    heading, the bar to its predecessor's centre), starting straight along +x behind the
    origin. `commands` is a list of ("forward", metres) and ("turn", radians), one per step;
    a forward step is cut into `substeps` straight pulls, each follower placed exactly on
    its tractrix for its predecessor's chord (so the samples are a true tractrix to ~1e-12 m).
    `kick` = (step, rake, metres): after that step, that rake is slid sideways by swinging it
    round its predecessor, which the wheels forbid (give the last rake: its own hitch stays
    exact, a follower behind it would be left at the wrong distance)."""
    centres = [(-i * hitch, 0.0) for i in range(rakes)]
    heading = 0.0
    frames = []
    for k, (kind, amount) in enumerate(commands):
        if kind == "turn":
            heading += amount
        else:
            for _ in range(substeps):
                before = list(centres)
                centres[0] = (centres[0][0] + amount / substeps * math.cos(heading),
                              centres[0][1] + amount / substeps * math.sin(heading))
                for i in range(1, rakes):
                    centres[i] = _pulled(centres[i], before[i - 1], centres[i - 1], hitch)
        if kick is not None and kick[0] == k:
            i, slide = kick[1], kick[2]
            px, py = centres[i - 1]
            bar = math.atan2(centres[i][1] - py, centres[i][0] - px) + slide / hitch
            centres[i] = (px + hitch * math.cos(bar), py + hitch * math.sin(bar))
        frame = np.zeros((rakes, 3))
        frame[:, :2] = centres
        frame[0, 2] = heading
        for i in range(1, rakes):
            frame[i, 2] = math.atan2(centres[i - 1][1] - centres[i][1],
                                     centres[i - 1][0] - centres[i][0])
        frames.append(frame)
    return np.stack(frames)


def corner_commands(corners=3, turn=math.radians(60), step=0.01, straight=0.3):
    """Drive `straight`, turn in place by `turn` at the full rate, ... `corners` times, drive."""
    commands = []
    for _ in range(corners):
        commands += [("forward", step)] * int(round(straight / step))
        whole = int(turn / (TURN_RATE * DT))
        commands += [("turn", TURN_RATE * DT)] * whole
        if turn - whole * TURN_RATE * DT > 0:
            commands.append(("turn", turn - whole * TURN_RATE * DT))
    return commands + [("forward", step)] * int(round(straight / step))


def _chord_back(path, segment, point, hitch):
    """Where a follower goes under follow_the_leader: the first point of the polyline `path`
    (a list of (x, y), tail first) at straight distance `hitch` from `point`, walking back
    from `point` (which lies on segment `segment`, path[segment] -> path[segment + 1]).
    Returns (segment, (x, y)). Like the simulator's first-crossing placement, so it jumps
    across a hairpin of the path narrower than the hitch (the defect follower_jump finds)."""
    start = point
    for j in range(segment, -1, -1):
        ax, ay = start
        bx, by = path[j]
        ux, uy = bx - ax, by - ay
        fx, fy = ax - point[0], ay - point[1]
        a = ux * ux + uy * uy
        b = 2.0 * (fx * ux + fy * uy)
        c = fx * fx + fy * fy - hitch * hitch
        disc = b * b - 4.0 * a * c
        if a > 0.0 and disc >= 0.0:
            # The walk starts inside the circle round `point`: it leaves at the larger root.
            u = (-b + math.sqrt(disc)) / (2.0 * a)
            if 0.0 <= u <= 1.0:
                return j, (ax + u * ux, ay + u * uy)
        start = path[j]
    raise ValueError("the path is shorter than the chain")


def follow_the_leader_frames(commands, rakes=6, hitch=HITCH):
    """Frames of the paper's chain: the head drives along its heading (("forward", metres))
    or turns in place (("turn", radians)), one command per step, from the origin along +x;
    every follower sits on the head's path at the chord `hitch` behind its predecessor
    (first crossing walking back) and faces it."""
    path = [(-(rakes + 1) * hitch, 0.0), (0.0, 0.0)]   # the straight stretch, then the head
    heading = 0.0
    frames = []
    for kind, amount in commands:
        if kind == "turn":
            heading += amount
        else:
            x, y = path[-1]
            path.append((x + amount * math.cos(heading), y + amount * math.sin(heading)))
        frame = np.zeros((rakes, 3))
        frame[0] = (path[-1][0], path[-1][1], heading)
        segment, point = len(path) - 2, path[-1]
        for i in range(1, rakes):
            segment, point = _chord_back(path, segment, point, hitch)
            frame[i, :2] = point
            frame[i, 2] = math.atan2(frame[i - 1, 1] - point[1], frame[i - 1, 0] - point[0])
        frames.append(frame)
    return np.stack(frames)
