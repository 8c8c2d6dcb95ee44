#!/usr/bin/env python3
"""Writes the scenes of the crowd benchmark (suites/crowds.yaml) into scenarios/crowds/.

Two kinds, all with the default robot crossing a 10 m arena (docs/benchmarks.md, "Crowds"):

* recorded: real pedestrians of the ETH BIWI recordings "eth" and "hotel" (S. Pellegrini,
  A. Ess, K. Schindler, L. van Gool, "You'll never walk alone", ICCV 2009), replayed
  open-loop as discs of radius 0.25 m over a walled arena laid on a window of the recording
  (`world.crowds`, as scenarios/crowd_eth.yaml). Windows differ in recording, region, time
  offset and the robot's crossing direction; they are chosen from every candidate window by
  the crowd they hold (below), spread over three density tiers.
* synthetic: seeded crowds of non-reactive discs crossing an open arena at 0.5-1.5 m/s,
  on straight lines or on paths of the social force model among the pedestrians themselves
  (D. Helbing, P. Molnar, "Social force model for pedestrian dynamics", Phys. Rev. E 51(5),
  1995); the robot is not in their model, so they do not make way for it.

The files are plain scenario YAML; this script only makes them again. It reads the
recordings from the data folder (--data, else $CENTIBUG_DATA, else ../shared/data) and
writes the same bytes for the same data and --seed. A test (python/tests/test_crowd_scenes.py)
checks that the committed files are what it writes.

Usage: /usr/bin/python3 scripts/make_crowd_scenes.py [--data DIR] [--out DIR] [--seed N]
"""

import argparse
import math
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent

# The recordings' sampling, as src/motion/eth_tracks.cc reads them: frame / 25 s, one sample
# every 10 frames; a longer step is a gap that starts a new track.
FRAME_SECONDS = 0.04
SAMPLE_FRAMES = 10

RADIUS = 0.25          # [m] a pedestrian's disc
MAX_TIME = 150.0       # [s] a run's limit: 9 m at 0.2 m/s is 45 s of driving
MEASURE_TIME = 70.0    # [s] the crowd a window holds is measured over this much of the run
STEP = 0.4             # [s] sampling of the measure (the recordings' own)
START_CLEAR = 1.5      # [m] nobody this close to the start head at t = 0
WALL = 0.1             # [m] arena wall thickness
EDGE = 0.5             # [m] start and goal this far inside the arena
# [m] `entry_margin`: a track that begins during the run deeper than this inside the arena
# is left out (the recording's tracker found the person mid-scene, or a missed sample split
# the track): replayed, that pedestrian would appear out of nothing, perhaps on the robot.
ENTRY_MARGIN = 1.0

# Arena per recording [m]: hotel's recorded area is only about 7.6 m wide.
RECORDINGS = {
    "eth": {"file": "pedestrians/biwi_eth.txt", "size": (10.0, 10.0), "count": 30},
    "hotel": {"file": "pedestrians/biwi_hotel.txt", "size": (7.0, 10.0), "count": 30},
}
ROUTES = ("up", "right", "down", "left")
TIERS = ((0.5, 1.5), (1.5, 3.0), (3.0, 1e9))  # mean pedestrians in the arena, [lo, hi)


def load_tracks(path):
    """Tracks as the loader builds them: [(id, array of (t, x, y))], sorted by first
    sample time, then id (t from the file's first frame)."""
    rows = np.loadtxt(path, ndmin=2)
    first = int(rows[:, 0].min())
    by_id = {}
    for frame, pid, x, y in rows:
        by_id.setdefault(int(pid), []).append((int(frame), float(x), float(y)))
    tracks = []
    for pid in sorted(by_id):
        previous = None
        for frame, x, y in sorted(by_id[pid]):
            if previous is None or frame - previous > SAMPLE_FRAMES:
                tracks.append((pid, []))
            tracks[-1][1].append(((frame - first) * FRAME_SECONDS, x, y))
            previous = frame
    tracks = [(pid, np.array(s)) for pid, s in tracks]
    tracks.sort(key=lambda track: (track[1][0, 0], track[0]))
    return tracks


def route(size, name):
    """(start, heading [deg], goal) of a crossing of the arena [0, w] x [0, h]."""
    w, h = size
    return {
        "up": ((w / 2, EDGE), 90, (w / 2, h - EDGE)),
        "down": ((w / 2, h - EDGE), -90, (w / 2, EDGE)),
        "right": ((EDGE, h / 2), 0, (w - EDGE, h / 2)),
        "left": ((w - EDGE, h / 2), 180, (EDGE, h / 2)),
    }[name]


def window_crowd(tracks, region, offset):
    """The pedestrians of a window as MakeCrowd selects them (src/motion/crowd.cc): tracks of
    two samples or more with a sample inside the region at t >= offset, less those that
    begin after the offset deeper than ENTRY_MARGIN inside it, in first-appearance order;
    returned shifted into arena coordinates and arena time."""
    x0, y0, x1, y1 = region
    m = ENTRY_MARGIN
    kept = []
    for pid, samples in tracks:
        if len(samples) < 2:
            continue
        t_first, x_first, y_first = samples[0]
        if t_first > offset and x0 + m <= x_first <= x1 - m and y0 + m <= y_first <= y1 - m:
            continue
        later = samples[samples[:, 0] >= offset]
        inside = ((later[:, 1] >= x0) & (later[:, 1] <= x1) & (later[:, 2] >= y0) &
                  (later[:, 2] <= y1))
        if inside.any():
            shifted = samples.copy()
            shifted[:, 0] -= offset
            shifted[:, 1] -= x0
            shifted[:, 2] -= y0
            kept.append((pid, shifted))
    return kept


def measure(kept, size):
    """(mean pedestrians inside the arena over MEASURE_TIME, positions of those present at
    t = 0, how many must be kept so that everyone who enters before MAX_TIME is in)."""
    w, h = size
    times = np.arange(0.0, MEASURE_TIME + 1e-9, STEP)
    inside_count = np.zeros(len(times))
    at_zero = []
    needed = 0
    for k, (_, samples) in enumerate(kept):
        t, x, y = samples[:, 0], samples[:, 1], samples[:, 2]
        present = (times >= t[0]) & (times <= t[-1])
        px = np.interp(times, t, x)
        py = np.interp(times, t, y)
        inside_count += present & (px >= 0) & (px <= w) & (py >= 0) & (py <= h)
        if t[0] <= 0.0 <= t[-1]:
            at_zero.append((float(np.interp(0.0, t, x)), float(np.interp(0.0, t, y))))
        entered = (t >= 0) & (t <= MAX_TIME) & (x >= 0) & (x <= w) & (y >= 0) & (y <= h)
        if entered.any():
            needed = k + 1
    return float(inside_count.mean()), at_zero, needed


def nearest(points, start):
    return min((math.hypot(x - start[0], y - start[1]) for x, y in points), default=math.inf)


def walls(size):
    w, h = size
    t = WALL
    return [((w / 2, -t / 2), (w + 2 * t, t)), ((w / 2, h + t / 2), (w + 2 * t, t)),
            ((-t / 2, h / 2), (t, h + 2 * t)), ((w + t / 2, h / 2), (t, h + 2 * t))]


def num(value):
    """Shortest text of a value rounded to 1e-3 (never "-0")."""
    text = f"{round(value, 3):.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def task_yaml(start, heading, goal):
    return (f"task:\n  start: {{x: {num(start[0])}, y: {num(start[1])}, heading_deg: {heading}}}\n"
            f"  goal: [{num(goal[0])}, {num(goal[1])}]\n"
            f"planner:\n  type: mcsb\nsim:\n  max_time: {num(MAX_TIME)}\n  seed: 1\n")


def recorded_candidates(name, tracks):
    spec = RECORDINGS[name]
    w, h = spec["size"]
    xs = np.concatenate([s[:, 1] for _, s in tracks])
    ys = np.concatenate([s[:, 2] for _, s in tracks])
    t_end = max(s[-1, 0] for _, s in tracks)
    candidates = []
    for x0 in np.arange(math.floor(xs.min()), xs.max() - w + 1e-9, 1.0):
        for y0 in np.arange(math.floor(ys.min()), ys.max() - h + 1e-9, 1.0):
            region = (float(x0), float(y0), float(x0 + w), float(y0 + h))
            for offset in np.arange(0.0, t_end - MEASURE_TIME, 20.0):
                kept = window_crowd(tracks, region, float(offset))
                mean, at_zero, needed = measure(kept, (w, h))
                if needed == 0:
                    continue
                for r in ROUTES:
                    start, _, _ = route((w, h), r)
                    if nearest(at_zero, start) < START_CLEAR:
                        continue
                    candidates.append({"region": region, "offset": float(offset), "route": r,
                                       "mean": mean, "needed": needed})
    return candidates


def overlaps(a, b):
    """Whether two regions of one recording share more than half their width and height."""
    return (abs(a[0] - b[0]) < (a[2] - a[0]) / 2 and abs(a[1] - b[1]) < (a[3] - a[1]) / 2)


def choose(candidates, count):
    """`count` windows spread over the density tiers, evenly; within a tier, means spread
    evenly over the tier's range, routes taken in turn, and no two of one route on
    overlapping regions less than MEASURE_TIME apart in time."""
    per_tier = [count // len(TIERS) + (1 if k < count % len(TIERS) else 0)
                for k in range(len(TIERS))]
    chosen = []
    for (lo, hi), want in zip(TIERS, per_tier):
        tier = [c for c in candidates if lo <= c["mean"] < hi]
        tier.sort(key=lambda c: (c["mean"], c["offset"], c["region"], c["route"]))
        if not tier:
            continue
        low, high = tier[0]["mean"], tier[-1]["mean"]
        picked = []
        for j in range(want):
            target = low + (j + 0.5) / want * (high - low)

            def free(c):
                return c not in picked and not any(
                    p["route"] == c["route"] and overlaps(p["region"], c["region"]) and
                    abs(p["offset"] - c["offset"]) < MEASURE_TIME for p in picked)

            for wanted in (ROUTES[j % len(ROUTES)], None):
                fits = [c for c in tier if (wanted is None or c["route"] == wanted) and free(c)]
                if fits:
                    picked.append(min(fits, key=lambda c: abs(c["mean"] - target)))
                    break
        chosen.extend(picked)
    return chosen


def recorded_yaml(name, index, c):
    spec = RECORDINGS[name]
    w, h = spec["size"]
    start, heading, goal = route((w, h), c["route"])
    x0, y0, x1, y1 = c["region"]
    lines = [
        f"# Made by scripts/make_crowd_scenes.py: ETH BIWI \"{name}\" (Pellegrini et al. 2009)",
        f"# replayed over a walled {num(w)} x {num(h)} m arena; recording window",
        f"# [{num(x0)}, {num(y0)}, {num(x1)}, {num(y1)}] from t = {num(c['offset'])} s; the robot "
        f"crosses {c['route']}. Measured: {c['mean']:.2f} pedestrians in the arena on average",
        f"# over the first {num(MEASURE_TIME)} s.",
        f"name: {name}_{index:02d}",
        f"description: \"{name} pedestrians, window from {num(c['offset'])} s, crossing "
        f"{c['route']}, {c['mean']:.1f} in the arena on average\"",
        "world:",
        "  obstacles:",
    ]
    for center, size in walls((w, h)):
        lines.append(f"    - {{type: rectangle, center: [{num(center[0])}, {num(center[1])}], "
                     f"size: [{num(size[0])}, {num(size[1])}]}}")
    lines += [
        "  crowds:",
        "    - type: eth",
        f"      file: data:{spec['file']}",
        f"      radius: {num(RADIUS)}",
        f"      time_offset: {num(c['offset'])}",
        f"      translate: [{num(-x0)}, {num(-y0)}]",
        f"      region: [{num(x0)}, {num(y0)}, {num(x1)}, {num(y1)}]",
        f"      max_pedestrians: {c['needed']}",
        f"      entry_margin: {num(ENTRY_MARGIN)}",
    ]
    return "\n".join(lines) + "\n" + task_yaml(start, heading, goal)


# Social force (Helbing & Molnar 1995) among the pedestrians, not the robot.
RELAX = 0.5     # [s] tau: time to regain the wanted velocity
PUSH_A = 2.0    # [m/s^2] strength of the repulsion between two pedestrians
PUSH_B = 0.3    # [m] its range
SIM_DT = 0.1    # [s]


def synthetic_tracks(rng, count, flow, social):
    """Pedestrians entering a 10 x 10 m arena from outside, each a list of (t, x, y)."""
    size = 10.0
    people = []
    for _ in range(count):
        side = {"cross": rng.choice(["left", "right"]), "counter": "top",
                "mixed": rng.choice(["left", "right", "top", "bottom"])}[flow]
        along = rng.uniform(1.0, size - 1.0)
        across = rng.uniform(1.0, size - 1.0)
        ends = {"left": ((-0.5, along), (size + 0.5, across)),
                "right": ((size + 0.5, along), (-0.5, across)),
                "top": ((along, size + 0.5), (across, -0.5)),
                "bottom": ((along, -0.5), (across, size + 0.5))}[side]
        speed = rng.uniform(0.5, 1.5)
        enter = rng.uniform(0.0, MAX_TIME - 30.0)
        people.append({"from": np.array(ends[0]), "to": np.array(ends[1]), "speed": speed,
                       "enter": enter})
    if not social:
        tracks = []
        for p in people:
            length = float(np.linalg.norm(p["to"] - p["from"]))
            tracks.append([(p["enter"], *p["from"]),
                           (p["enter"] + length / p["speed"], *p["to"])])
        return tracks
    # Integrate all together; record every STEP seconds while each is on its way.
    tracks = [[] for _ in people]
    pos = [p["from"].astype(float) for p in people]
    vel = [np.zeros(2) for _ in people]
    active = [False] * len(people)
    done = [False] * len(people)
    steps_per_sample = round(STEP / SIM_DT)
    for k in range(int(MAX_TIME / SIM_DT) + 1):
        t = k * SIM_DT
        for i, p in enumerate(people):
            if not active[i] and not done[i] and t >= p["enter"]:
                active[i] = True
                direction = (p["to"] - pos[i]) / np.linalg.norm(p["to"] - pos[i])
                vel[i] = direction * p["speed"]
        forces = []
        for i, p in enumerate(people):
            if not active[i]:
                forces.append(None)
                continue
            to_goal = p["to"] - pos[i]
            wanted = to_goal / np.linalg.norm(to_goal) * p["speed"]
            force = (wanted - vel[i]) / RELAX
            for j in range(len(people)):
                if j == i or not active[j]:
                    continue
                d = pos[i] - pos[j]
                dist = float(np.linalg.norm(d))
                if 1e-9 < dist < 3.0:
                    force = force + PUSH_A * math.exp((2 * RADIUS - dist) / PUSH_B) * d / dist
            forces.append(force)
        for i, p in enumerate(people):
            if not active[i]:
                continue
            if k % steps_per_sample == 0 or not tracks[i]:
                if not tracks[i] or t > tracks[i][-1][0]:
                    tracks[i].append((t, float(pos[i][0]), float(pos[i][1])))
            vel[i] = vel[i] + forces[i] * SIM_DT
            top = 1.3 * p["speed"]
            speed = float(np.linalg.norm(vel[i]))
            if speed > top:
                vel[i] = vel[i] * (top / speed)
            pos[i] = pos[i] + vel[i] * SIM_DT
            if np.dot(p["to"] - pos[i], p["to"] - p["from"]) <= 0:  # past its exit
                tracks[i].append((t + SIM_DT, float(pos[i][0]), float(pos[i][1])))
                active[i] = False
                done[i] = True
    return [track for track in tracks if len(track) >= 2]


def synthetic_yaml(index, seed, count, flow, social):
    rng = np.random.default_rng([seed, index])
    start, heading, goal = route((10.0, 10.0), "up")
    for _attempt in range(100):
        tracks = synthetic_tracks(rng, count, flow, social)
        clear = all(math.hypot(x - start[0], y - start[1]) >= START_CLEAR
                    for track in tracks for (t, x, y) in track[:1] if t <= 0.0)
        if clear:
            break
    else:
        raise RuntimeError(f"synthetic {index}: no crowd leaves the start clear")
    kind = "social-force" if social else "straight-line"
    lines = [
        "# Made by scripts/make_crowd_scenes.py: a seeded synthetic crowd, non-reactive discs",
        f"# on {kind} paths at 0.5-1.5 m/s crossing an open 10 x 10 m arena ({flow} flow,",
        f"# {count} pedestrians entering over {num(MAX_TIME - 30)} s; seed {seed}, case {index}).",
        f"name: synthetic_{index:02d}",
        f"description: \"{count} pedestrians, {flow} flow, {kind} paths\"",
        "world:",
        "  moving:",
    ]
    for track in tracks:
        samples = ", ".join(f"[{num(t)}, {num(x)}, {num(y)}]" for (t, x, y) in
                            dedupe_times(track))
        lines.append(f"    - shape: {{type: circle, radius: {num(RADIUS)}}}")
        lines.append(f"      motion: {{type: track, samples: [{samples}]}}")
    return "\n".join(lines) + "\n" + task_yaml(start, heading, goal)


def dedupe_times(track):
    """Times rounded to 1e-3 s stay strictly increasing (the loader demands it)."""
    out = []
    for t, x, y in track:
        if out and round(t, 3) <= round(out[-1][0], 3):
            continue
        out.append((t, x, y))
    return out


SYNTHETIC = [  # (pedestrians, flow, social) per case, in turn
    (count, flow, social)
    for social in (False, True)
    for flow in ("cross", "counter", "mixed")
    for count in (10, 25, 50)
]


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=os.environ.get("CENTIBUG_DATA",
                                                         str(ROOT.parent / "shared" / "data")))
    parser.add_argument("--out", default=str(ROOT / "scenarios" / "crowds"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--synthetic", type=int, default=2, help="cases of each kind")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, spec in RECORDINGS.items():
        path = pathlib.Path(args.data) / spec["file"]
        if not path.is_file():
            sys.exit(f"make_crowd_scenes.py: {path}: no such file (set --data or CENTIBUG_DATA)")
        chosen = choose(recorded_candidates(name, load_tracks(path)), spec["count"])
        if len(chosen) < spec["count"]:
            sys.exit(f"make_crowd_scenes.py: {name}: only {len(chosen)} windows qualify")
        for k, c in enumerate(chosen):
            written.append((f"{name}_{k:02d}.yaml", recorded_yaml(name, k, c)))
    index = 0
    for count, flow, social in SYNTHETIC:
        for _ in range(args.synthetic):
            written.append((f"synthetic_{index:02d}.yaml",
                            synthetic_yaml(index, args.seed, count, flow, social)))
            index += 1
    for file_name, text in written:
        (out / file_name).write_text(text)
    print(f"make_crowd_scenes.py: {len(written)} scenes in {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
