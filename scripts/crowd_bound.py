#!/usr/bin/env python3
"""How much of a crowd scene any planner could win on the straight line, from what it sees.

    /usr/bin/python3 scripts/crowd_bound.py SCENARIO.yaml [...] [--centibug build/centibug]
        [--fov 180 360] [--range 3] [--horizon 6] [--speed 0.2] [--jobs 2] [--out bound.csv]

Issue 11 asks MCSB to beat the blind `straight` robot by 30 points among crowds. This script
says what such a target asks of sensing. Per scene it runs `still` (the robot that never
moves) with `centibug run`, reads every pedestrian's place at every step from that run's
player.html (what the simulator replayed; linear between the player's frames), and, on the
scenes where `still` is not hit (the avoidable ones), plays two planners that keep the
chain on the straight start-goal line and choose each step (the simulation's dt) to drive
on, stand or back at the robot's speed:

- clairvoyant: knows every pedestrian's whole future; reaches the goal if any such speed
  plan does (a reachable-set search over arc and time: a path-velocity decomposition, K.
  Kant, S. W. Zucker, IJRR 5(3), 1986). Its own geometry, shared with nothing in the
  simulator: the chain a segment head to tail thickened by a rake's circumscribed radius,
  each pedestrian the disc the player draws.
- seen: knows the whole future of each pedestrian it has seen so far (centre within
  `--range` of the head plus the pedestrian's radius, and within the field of view about
  the line's direction; occlusion ignored) and nothing of the others; re-plans every step
  over `--horizon` seconds (the first move whose plan stays clear longest, then gets
  farthest) and is judged against everyone. Perfect prediction is more than any tracker
  has, so this estimates what sensing allows along the line; it is not a strict bound (a
  plan that waits can meet a pedestrian it has not seen, whom a blind robot passes by luck).

Writes one row per scene (CSV) and prints the counts. Exit code 1 on a missing binary or a
run that writes no player.html.
"""
import argparse
import csv
import json
import math
import multiprocessing
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

FORWARD, STAND, REVERSE = 1, 0, -1


def read_player(path):
    """The run data embedded in a player.html."""
    with open(path, encoding="utf-8") as f:
        match = re.search(r'<script[^>]*id="run-data"[^>]*>(.*?)</script>', f.read(), re.S)
    if not match:
        raise ValueError(f"{path}: no run-data in the player")
    return json.loads(match.group(1))


def pedestrian_steps(data):
    """Per simulation step, {id: (x, y, radius)}: the player's frames, linear in between."""
    frames, stride = data["frames"], data["frame_stride"]
    steps = []
    for a_frame, b_frame in zip(frames, frames[1:]):
        a = {o["id"]: o["circle"] for o in a_frame["mo"]}
        b = {o["id"]: o["circle"] for o in b_frame["mo"]}
        for q in range(stride):
            w = q / stride
            now = {}
            for k, c in a.items():
                if k in b:
                    now[k] = (c[0] + (b[k][0] - c[0]) * w, c[1] + (b[k][1] - c[1]) * w, c[2])
                elif w < 0.5:
                    now[k] = tuple(c)
            for k, c in b.items():
                if k not in a and w >= 0.5:
                    now[k] = tuple(c)
            steps.append(now)
    return steps


class Line:
    """The straight start-goal line, the chain on it and its cells of one step's travel."""

    def __init__(self, data, speed):
        robot = data["robot"]
        rakes = data["frames"][0]["r"]
        self.start = (data["start"][0], data["start"][1])
        gx, gy = data["goal"]
        length = math.hypot(gx - self.start[0], gy - self.start[1])
        self.u = ((gx - self.start[0]) / length, (gy - self.start[1]) / length)
        self.chain = sum(math.hypot(p[0] - q[0], p[1] - q[1]) for p, q in zip(rakes, rakes[1:]))
        self.rake = math.hypot(robot["length"] / 2, robot["width"] / 2)
        self.dt = data["dt"]
        self.ds = speed * self.dt  # [m] one step's travel
        # Cells of one step's travel from the start to where the goal counts as reached.
        self.cells = int(math.floor((length - data["goal_tolerance"]) / self.ds)) + 1

    def blocked(self, ped):
        """Head arcs (lo, hi) at which the chain overlaps pedestrian `ped`, or None."""
        rx, ry = ped[0] - self.start[0], ped[1] - self.start[1]
        along = rx * self.u[0] + ry * self.u[1]
        side = abs(-rx * self.u[1] + ry * self.u[0])
        reach = self.rake + ped[2]
        if side >= reach:
            return None
        w = math.sqrt(reach * reach - side * side)
        return (along - w, along + w + self.chain)


def cells_blocked(line, peds, cell_arcs, known=None):
    """Bool array: the chain at each head arc of `cell_arcs` overlaps a pedestrian."""
    out = np.zeros(len(cell_arcs), bool)
    for k, ped in peds.items():
        if known is not None and k not in known:
            continue
        span = line.blocked(ped)
        if span is not None:
            out |= (cell_arcs > span[0]) & (cell_arcs < span[1])
    return out


def clairvoyant(line, steps):
    """[s] when the goal is first reachable knowing every future, or None."""
    n = line.cells
    arcs = np.arange(n) * line.ds
    reach = np.zeros(n, bool)
    reach[0] = True
    for j, peds in enumerate(steps):
        grown = reach.copy()
        grown[1:] |= reach[:-1]
        grown[:-1] |= reach[1:]
        reach = grown & ~cells_blocked(line, peds, arcs)
        if reach[-1]:
            return j * line.dt
        if not reach.any():
            return None
    return None


def visible(line, head_arc, ped, fov, sensor_range):
    hx = line.start[0] + line.u[0] * head_arc
    hy = line.start[1] + line.u[1] * head_arc
    dx, dy = ped[0] - hx, ped[1] - hy
    dist = math.hypot(dx, dy)
    if dist - ped[2] >= sensor_range:
        return False
    if dist <= ped[2]:
        return True
    bearing = math.acos(max(-1.0, min(1.0, (dx * line.u[0] + dy * line.u[1]) / dist)))
    return bearing <= fov / 2 + math.asin(ped[2] / dist)


def plan_first_move(line, steps, now, cell, known, horizon_steps, n):
    """The first move of the best plan over the horizon with the known futures: the one
    that stays clear longest, then ends farthest on (ties: forward, stand, reverse)."""
    lo, hi = max(0, cell - horizon_steps), min(n - 1, cell + horizon_steps)
    index = np.arange(hi - lo + 1)
    arcs = (index + lo) * line.ds
    clear = np.zeros(len(index), int)  # steps the best plan from each cell stays clear
    end = index.copy()                 # the cell that plan ends in
    for j in range(min(horizon_steps, len(steps) - 1 - now), 0, -1):
        best_clear, best_end = clear.copy(), end.copy()
        for shift in (1, -1):
            c, e = np.roll(clear, shift), np.roll(end, shift)
            c[0 if shift == 1 else -1] = -1  # no neighbour past the window's edge
            better = (c > best_clear) | ((c == best_clear) & (e > best_end))
            best_clear, best_end = np.where(better, c, best_clear), np.where(better, e, best_end)
        block = cells_blocked(line, steps[now + j], arcs, known)
        go_on = best_clear > 0
        clear = np.where(block, 0, np.where(go_on, best_clear + 1, 1))
        end = np.where(block | ~go_on, index, best_end)
    here = cell - lo
    options = [(clear[here + a], end[here + a], a) for a in (FORWARD, STAND, REVERSE)
               if 0 <= here + a < len(index)]
    return max(options)[2]


def seen_only(line, steps, fov, sensor_range, horizon):
    """('reached' | 'collision' | 'timeout', time [s]) for the planner that knows what it saw."""
    n = line.cells
    horizon_steps = max(1, int(round(horizon / line.dt)))
    known, cell = set(), 0
    for now in range(len(steps) - 1):
        arc = cell * line.ds
        for k, ped in steps[now].items():
            if k not in known and visible(line, arc, ped, fov, sensor_range):
                known.add(k)
        if cells_blocked(line, steps[now], np.array([arc])).any():
            return "collision", now * line.dt
        if cell >= n - 1:
            return "reached", now * line.dt
        cell += plan_first_move(line, steps, now, cell, known, horizon_steps, n)
    return "timeout", len(steps) * line.dt


def judge(job):
    scenario, centibug, fovs, sensor_range, horizon, speed = job
    name = os.path.splitext(os.path.basename(scenario))[0]
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([centibug, "run", scenario, "--planner", "still", "--out", out, "-q"],
                       check=False, capture_output=True)
        player = os.path.join(out, "player.html")
        if not os.path.exists(player):
            return {"scenario": name, "error": f"{scenario}: `still` wrote no player.html"}
        data = read_player(player)
    row = {"scenario": name, "still": data["metrics"]["outcome"]}
    if row["still"] == "collision":
        return row  # unavoidable at rest: nobody wins it by waiting where it starts
    line = Line(data, speed)
    steps = pedestrian_steps(data)
    t = clairvoyant(line, steps)
    row["clairvoyant"] = "reached" if t is not None else "no"
    row["clairvoyant_s"] = f"{t:.2f}" if t is not None else ""
    for fov in fovs:
        outcome, when = seen_only(line, steps, math.radians(fov), sensor_range, horizon)
        row[f"seen_{fov:g}"] = outcome
        row[f"seen_{fov:g}_s"] = f"{when:.2f}"
    return row


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="+")
    parser.add_argument("--centibug", default=os.path.join("build", "centibug"))
    parser.add_argument("--fov", type=float, nargs="+", default=[180.0, 360.0],
                        help="fields of view [deg] for the planner that knows what it saw")
    parser.add_argument("--range", type=float, default=3.0, dest="sensor_range",
                        help="sensor range [m] (the default robot's)")
    parser.add_argument("--horizon", type=float, default=6.0, help="re-planning horizon [s]")
    parser.add_argument("--speed", type=float, default=0.2,
                        help="the chain's speed [m/s] (the default robot's)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default=None, help="CSV of one row per scene")
    args = parser.parse_args(argv)
    if not os.access(args.centibug, os.X_OK):
        print(f"error: {args.centibug}: no centibug binary (build first, or --centibug)",
              file=sys.stderr)
        return 1
    jobs = [(s, args.centibug, args.fov, args.sensor_range, args.horizon, args.speed)
            for s in args.scenarios]
    with multiprocessing.Pool(max(1, args.jobs)) as pool:
        rows = pool.map(judge, jobs)
    errors = [r["error"] for r in rows if "error" in r]
    if errors:
        print("error: " + "; ".join(errors), file=sys.stderr)
        return 1
    columns = ["scenario", "still", "clairvoyant", "clairvoyant_s"]
    for fov in args.fov:
        columns += [f"seen_{fov:g}", f"seen_{fov:g}_s"]
    if args.out:
        with open(args.out, "w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=columns, restval="")
            writer.writeheader()
            writer.writerows(rows)
    avoidable = [r for r in rows if r["still"] != "collision"]
    print(f"{len(rows)} scenes, {len(avoidable)} where `still` is not hit (avoidable)")
    count = sum(r["clairvoyant"] == "reached" for r in avoidable)
    print(f"clairvoyant on the line: {count} of {len(avoidable)}")
    for fov in args.fov:
        count = sum(r[f"seen_{fov:g}"] == "reached" for r in avoidable)
        print(f"knows what it saw ({fov:g} deg, {args.sensor_range:g} m, horizon "
              f"{args.horizon:g} s): {count} of {len(avoidable)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
