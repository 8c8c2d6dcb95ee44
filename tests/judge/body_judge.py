#!/usr/bin/python3
"""The independent body judge: checks from a run's trace alone that centibug's robot did
only what a physical chain of rigid rakes can do. It shares no code with the simulator (its
own rectangle geometry, rect_geometry.py, and its own readers, run_reader.py).

Checks, on the initial pose and every frame (docs/body-judge.md):
  self_overlap      two non-adjacent rakes overlap (penetration depth > TOL_M)
  adjacent_overlap  two neighbouring rakes overlap
  turn_rate         the head turned more than turn_rate * dt in one step (+ TOL_RAD)
  pan_rate          the sensor panned more than turn_rate * dt in one step (if traced)
  hitch             a neighbour's centre is not at chord distance hitch_spacing (+- TOL_M)
  sweep_overlap     between two frames, rakes interpolated at SWEEP_SUBSTEPS - 1 inner
                    instants overlap a non-adjacent rake
  joint_limit       a joint |wrap(heading(i-1) - heading(i))| exceeds max_joint_angle
                    (+ TOL_JOINT_RAD)
  slip              (robot.kinematics: trailer only) a follower's centre moved sideways to its
                    heading between two frames one step apart (> slip_tolerance: TOL_SLIP_M,
                    more for steps longer than ~0.01 m)
  follower_jump     between two frames one step apart, a follower's centre moved further
                    than its predecessor's move D could pull it continuously: more than
                    JUMP_MARGIN * sqrt(D (2 L - D)) + TOL_JUMP_M (L the hitch; the chord of
                    a follower rounding a right-angle corner), both kinematics; under
                    follow_the_leader a step past that bound is then bisected on the judge's
                    own model of the placement (chord_model.py) and counts only if the move
                    is a leap, not a fast slide round several corners within a hitch
  trailer_backward  (trailer only) between two frames one step apart whose step's command is
                    not `reverse`, a follower's centre moved against the mean of its two
                    headings (by more than TOL_BACKWARD_M)

Usage:
  body_judge.py RUN_DIR --scenario SCENARIO.yaml [--json]
  body_judge.py --traces DIR --dump DUMP_DIR [--json] [--totals]
                (every DIR/<stem>/ with DUMP_DIR/<stem>.yaml, as `centibug bench --traces
                DIR --dump DUMP_DIR` writes them)
  body_judge.py --merge REPORT.json... [--out JOINED.json]
                (joins --traces --json reports, e.g. of several shards; prints the totals)
When result.json has `collisions_self` (the simulator's own self-collision count), the judge
also says whether it agrees: both see body contact (self, adjacent or sweep overlaps) or
neither does.
Exit code: 0 when every run judged is clean and agrees with the simulator, 1 when a check
failed or they disagree, 2 for unreadable input.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import chord_model  # noqa: E402
from rect_geometry import penetration_depth_cs, wrap_angle  # noqa: E402
from run_reader import JudgeInputError, read_run  # noqa: E402

TOL_M = 1e-9
TOL_RAD = 1e-9
# The joint limit is enforced by Chain::AllowedTurn, which bisects the largest turn only to
# 1e-8 rad, and near a right-angle corner (the singular placement of docs/robot.md, "Why at
# most 90 degrees per joint") rounding of 1e-16 m moves a follower's joint by ~1e-8 rad. A
# hundred times that still finds any real excess (a turn step is 0.05 rad).
TOL_JOINT_RAD = 1e-6
# Trailer followers move along their heading, so between two frames one step apart a
# follower's chord d lies along the mean of its two headings up to the change of its path's
# curvature: it leaves the trapezoidal mean heading sideways by ~kappa' d^3 / 12 (a circle
# arc's chord is exactly along it; the d * dtheta^2 / 8 of an arc's sagitta is an upper
# bound, not the size). A trailer pulled straight by D at a joint phi has d = D cos(phi) and
# kappa' = tan(phi) / (L^2 cos^2(phi)), so kappa' d^3 / 12 = sin(phi) D^3 / (12 L^2): at most
# 2.0e-5 m for D = v * dt = 0.01 m and the hitch L = 0.065 m (1.96e-5 m measured on an exact
# tractrix chain through 90-degree corners). The simulator's ~1 mm sub-steps add about
# h * dtheta / 2 <= 7.7e-5 m with a first-order (projection) step (5.2e-5 m on that chain).
# The slides this check is for are millimetres or more (judged as trailers, the canonical
# follow-the-leader runs slide by up to 1.3 cm in one step in the median run). So the
# tolerance is TOL_SLIP_M, or SLIP_MARGIN times the chord term when that is larger (steps
# longer than ~0.01 m at the default hitch; 0.0123 m at 1 m/s: coarse, but sound).
TOL_SLIP_M = 1e-4
SLIP_MARGIN = 5.0
# A follower's centre is held at the hitch L from its predecessor's and moves continuously
# (along the head's path under follow_the_leader, along its own heading as a trailer), so
# it moves little more than its predecessor, except where it rounds a corner: with the
# predecessor a distance s past a corner of angle theta <= 90 degrees on the outgoing leg,
# the follower is x(s) = sqrt(L^2 - s^2 sin^2 theta) - s cos theta before the corner, and
# while the predecessor moves the last D to s = L the follower moves x(L - D), largest at
# theta = 90 degrees: sqrt(D (2 L - D)) (x grows with theta), 0.0346 m for D = 0.01 m and
# L = 0.065 m, the square root of the singular placement of docs/robot.md ("Why at most 90
# degrees per joint"). A corner of more than 90 degrees (a hairpin of the head's path)
# cannot be rounded continuously: the bar becomes perpendicular to the path before the
# follower reaches the corner and a follower placed on the path jumps across it (by
# 2 L |cos theta| more). Measured on the canonical scenes x 4 planners x both kinematics
# (614,000 follower-steps): under trailer no follower moved more than its predecessor; under
# follow_the_leader the ordinary right-angle corners reach 0.94-1.008 of the bound, corners a
# degree or two past 90 degrees 1.02-1.07, and the hairpin jumps 1.13-1.51 (movingai_random x
# cpb, step 1169: rake 2 moves 0.0392 m from rake 1's 0.0100 m, and rakes 3-5 4-5.7 cm). So
# the limit is JUMP_MARGIN times the right-angle bound: a jump of ~4 mm at D = 0.01 m. The
# bound does not use max_joint_angle: the path's corners are not the joints (two turns in
# less than a hitch make one sharper corner), and 90 degrees is the largest continuous one.
JUMP_MARGIN = 1.1
# Plus an absolute allowance: the jumps are centimetres, and a follower misplaced by less
# (a micrometre off its hitch, say) is the hitch check's to find, at 1e-9 m.
TOL_JUMP_M = 1e-4
# A trailer rolls backward only when pushed. The simulator's followers i >= 2 are towed by
# their leader's chord over each ~1 mm sub-step, off its heading by up to h * dtheta / 2
# (the slip term above), so with a joint near 90 degrees a follower may roll back by that,
# well below TOL_SLIP_M; the backward rolls this check is for are a reverse step's (up to
# v * dt, 0.01 m). Measured on the same trailer runs: no follower moved backward at all in a
# step that was not a reverse (0.0 m at worst).
TOL_BACKWARD_M = TOL_SLIP_M
SWEEP_SUBSTEPS = 4          # inner instants at 1/4, 2/4, 3/4 of each step
CHUNK_ELEMENTS = 1 << 20    # frames x pairs judged per numpy call (bounds memory)
KINDS = ("self_overlap", "adjacent_overlap", "turn_rate", "pan_rate", "hitch", "sweep_overlap",
         "joint_limit", "slip", "follower_jump", "trailer_backward")
# The model whose followers may not slip (run_reader.KINEMATICS); the paper's
# follow_the_leader followers slide sideways at every corner of the head's path by design.
NON_HOLONOMIC = "trailer"


class KindReport:
    """Violations of one kind: how many frames (steps for sweeps), the worst, the first."""

    def __init__(self):
        self.frames = 0
        self.worst = 0.0
        self.first = None

    def add(self, frames, worst, first):
        if frames == 0:
            return
        self.frames += frames
        self.worst = max(self.worst, worst)
        if self.first is None:
            self.first = first

    def as_dict(self):
        return {"frames": self.frames, "worst": self.worst, "first": self.first}


def _step_and_time(run, k):
    """(step, time) of state k, where state 0 is the initial pose and k >= 1 is frame k - 1."""
    if k == 0:
        return -1, 0.0
    return int(run.steps[k - 1]), float(run.times[k - 1])


def _pair_depths(x, y, theta, pairs, half_length, half_width):
    """Penetration depth (S, P) of every pair in every state; x, y, theta are (S, N)."""
    c, s = np.cos(theta), np.sin(theta)
    i, j = pairs[:, 0], pairs[:, 1]
    return penetration_depth_cs(x[:, j] - x[:, i], y[:, j] - y[:, i], c[:, i], s[:, i],
                                c[:, j], s[:, j], half_length, half_width)


def _first_bad(bad, amount):
    """The rows (states or steps) with a violation in `bad` (R, C): how many, the first, and
    that row's worst column by `amount` (R, C); None when no row has one."""
    rows = np.nonzero(bad.any(axis=1))[0]
    if rows.size == 0:
        return None
    r = int(rows[0])
    return int(rows.size), r, int(np.argmax(np.where(bad[r], amount[r], -np.inf)))


def _overlaps(report, states, pairs, half_length, half_width, describe):
    """Judges `pairs` (P, 2) of rakes in every state (S, N, 3) chunk by chunk into `report`."""
    if len(pairs) == 0 or len(states) == 0:
        return
    chunk = max(1, CHUNK_ELEMENTS // len(pairs))
    for begin in range(0, len(states), chunk):
        s = states[begin:begin + chunk]
        depth = _pair_depths(s[:, :, 0], s[:, :, 1], s[:, :, 2], pairs, half_length, half_width)
        bad = depth > TOL_M
        found = _first_bad(bad, depth)
        if found is None:
            continue
        count, r, p = found
        first = describe(begin + r)
        first.update({"rakes": [int(pairs[p, 0]), int(pairs[p, 1])],
                      "depth_m": float(depth[r, p])})
        report.add(count, float(depth[bad].max()), first)


def judge_run(run):
    """Every check on one run; returns {kind: KindReport}, the number of states judged and
    {kind: steps judged} for the checks of one-step rows only (slip, follower_jump,
    trailer_backward)."""
    body = run.body
    a, b = body.half_length, body.half_width
    n = body.rakes
    states = np.concatenate([run.initial[None], run.poses], axis=0)  # (F + 1, N, 3)
    reports = {kind: KindReport() for kind in KINDS}

    def at_state(k):
        step, t = _step_and_time(run, k)
        return {"step": step, "time_s": t}

    far = np.array([(i, j) for i in range(n) for j in range(i + 2, n)], dtype=np.int64)
    far = far.reshape(-1, 2)
    near = np.array([(i, i + 1) for i in range(n - 1)], dtype=np.int64).reshape(-1, 2)
    _overlaps(reports["self_overlap"], states, far, a, b, at_state)
    _overlaps(reports["adjacent_overlap"], states, near, a, b, at_state)

    # Steps between consecutive states (1 per row; more in a trace thinned by --trace-stride).
    previous_steps = np.concatenate([[-1], run.steps])
    step_gap = np.diff(previous_steps).astype(float)
    limit = body.turn_rate * body.dt * step_gap
    turn = np.abs(wrap_angle(np.diff(states[:, 0, 2])))
    _limit_check(reports["turn_rate"], run, turn, limit)
    if run.pan is not None:
        pan = np.abs(np.diff(np.concatenate([[0.0], run.pan])))
        _limit_check(reports["pan_rate"], run, pan, limit)

    _hitch_check(reports["hitch"], states, body.hitch_spacing, at_state)
    _sweep(reports["sweep_overlap"], run, states, far, a, b)
    _joint_check(reports["joint_limit"], states, body.max_joint_angle, at_state)
    one_step = np.nonzero(step_gap == 1)[0]   # state k -> k + 1 for these k
    checked = {"slip": 0, "follower_jump": _jump_check(reports["follower_jump"], run, states,
                                                      one_step),
               "trailer_backward": 0}
    if body.kinematics == NON_HOLONOMIC:
        checked["slip"] = _slip_check(reports["slip"], run, states, one_step)
        checked["trailer_backward"] = _backward_check(reports["trailer_backward"], run, states,
                                                      one_step)
    return reports, len(states), checked


def _joint_check(report, states, limit, describe):
    """The joint limit: joint i (i = 1..N-1, i = 1 the head's) is heading(i-1) - heading(i),
    the short way round, and its size may not exceed `limit` in any state."""
    if states.shape[1] < 2:
        return
    joint = wrap_angle(states[:, :-1, 2] - states[:, 1:, 2])   # (S, N-1): column j is joint j+1
    excess = np.abs(joint) - limit
    bad = excess > TOL_JOINT_RAD
    found = _first_bad(bad, excess)
    if found is not None:
        count, r, j = found
        first = describe(r)
        first.update({"joint": j + 1, "rakes": [j, j + 1], "angle_rad": float(joint[r, j]),
                      "limit_rad": float(limit)})
        report.add(count, float(excess[bad].max()), first)


def slip_tolerance(body):
    """The lateral motion [m] a trailer follower may show in one step (TOL_SLIP_M above):
    D is the most a predecessor's centre moves in a step, driving (v * dt) or, for the head's
    centre off its axle, turning in place (AC * omega * dt)."""
    most = max(body.speed, body.axle_to_centre * body.turn_rate) * body.dt
    return max(TOL_SLIP_M, SLIP_MARGIN * most ** 3 / (12.0 * body.hitch_spacing ** 2))


def _slip_check(report, run, states, one_step):
    """The wheel constraint of a trailer: between two states one step apart, every
    follower's centre displacement lies along the mean of its two headings; the lateral
    component may not exceed slip_tolerance. Rows further apart (a thinned trace) are
    skipped: over several steps the chord of a curved path leaves the mean heading by the
    cube of the distance, more than a useful tolerance. Returns the number of steps judged."""
    if states.shape[1] < 2:
        return 0
    tolerance = slip_tolerance(run.body)
    s0, s1 = states[one_step, 1:], states[one_step + 1, 1:]   # followers only
    mean = s0[:, :, 2] + 0.5 * wrap_angle(s1[:, :, 2] - s0[:, :, 2])
    dx, dy = s1[:, :, 0] - s0[:, :, 0], s1[:, :, 1] - s0[:, :, 1]
    lateral = np.abs(np.cos(mean) * dy - np.sin(mean) * dx)   # (K, N-1)
    bad = lateral > tolerance
    found = _first_bad(bad, lateral)
    if found is not None:
        count, r, f = found
        step, t = _step_and_time(run, int(one_step[r]) + 1)
        report.add(count, float(lateral[bad].max()),
                   {"step": step, "time_s": t, "rake": f + 1, "lateral_m": float(lateral[r, f]),
                    "moved_m": float(np.hypot(dx[r, f], dy[r, f])), "tolerance_m": tolerance})
    return int(one_step.size)


def jump_limit(predecessor_moved, hitch):
    """The most [m] a follower's centre may move in one step when its predecessor's centre
    moved `predecessor_moved` (D, the chord) at the hitch `hitch` (L): JUMP_MARGIN times
    sqrt(D (2 L - D)), the chord of a follower rounding a right-angle corner (JUMP_MARGIN
    above; >= D for D <= L), plus TOL_JUMP_M. A step as long as the hitch is bounded only by the
    triangle inequality, D + 2 L: the corner argument needs the predecessor on one leg."""
    d = np.asarray(predecessor_moved, dtype=float)
    corner = np.sqrt(np.clip(d * (2.0 * hitch - d), 0.0, None))
    return np.where(d <= hitch, JUMP_MARGIN * corner, d + 2.0 * hitch) + TOL_JUMP_M


def _jump_check(report, run, states, one_step):
    """Continuity of the followers: between two states one step apart, no follower's centre
    may move more than jump_limit of its predecessor's move (both kinematics). Rows further
    apart (a thinned trace) are skipped: the limit is concave in the predecessor's move, so
    the sum over the skipped steps is not bounded by the limit of their sum. Returns the
    number of steps judged."""
    if states.shape[1] < 2 or one_step.size == 0:
        return 0
    s0, s1 = states[one_step], states[one_step + 1]
    moved = np.hypot(s1[:, :, 0] - s0[:, :, 0], s1[:, :, 1] - s0[:, :, 1])   # (K, N)
    limit = jump_limit(moved[:, :-1], run.body.hitch_spacing)   # follower i's, from i - 1
    follower = moved[:, 1:]
    bad = follower > limit
    # The bound is a filter: under follow_the_leader, a step past it is bisected on the
    # judge's own model of the placement (chord_model), and a fast slide is no jump.
    rows = np.nonzero(bad.any(axis=1))[0]
    if rows.size and run.body.kinematics != NON_HOLONOMIC and run.commands is not None:
        try:
            verdict = chord_model.verify_steps(states, run.commands, run.body.hitch_spacing,
                                               one_step[rows])
        except (ValueError, ZeroDivisionError, IndexError):
            verdict = {}   # a trace the model cannot rebuild: every flag stands
        for r in rows:
            if verdict.get(int(one_step[r])) is False:
                bad[r, :] = False
    found = _first_bad(bad, follower - limit)
    if found is not None:
        count, r, f = found
        step, t = _step_and_time(run, int(one_step[r]) + 1)
        report.add(count, float(follower[bad].max()),
                   {"step": step, "time_s": t, "rake": f + 1, "moved_m": float(follower[r, f]),
                    "predecessor_moved_m": float(moved[r, f]),
                    "head_moved_m": float(moved[r, 0]), "limit_m": float(limit[r, f])})
    return int(one_step.size)


def backward_tolerance(body):
    """How far [m] a trailer follower may move against its heading in a step in which the
    head did not reverse (TOL_BACKWARD_M above): a head whose centre is off its axle swings
    that centre by up to AC * omega * dt as it turns in place."""
    return max(TOL_BACKWARD_M, body.axle_to_centre * body.turn_rate * body.dt)


def _backward_check(report, run, states, one_step):
    """A trailer rolls backward only when pushed: between two states one step apart whose
    step's command is not `reverse`, every follower's centre displacement along the mean of
    its two headings must be >= -backward_tolerance. (Driving forward with every joint
    within 90 degrees, each predecessor's centre moves with a component >= 0 along the bar
    to its follower, so the follower rolls forward or stands; turning in place, panning or
    stopping moves no follower.) Returns the number of steps judged."""
    if states.shape[1] < 2 or one_step.size == 0:
        return 0
    judged = one_step[run.commands[one_step] != "reverse"]   # the step of state k + 1
    tolerance = backward_tolerance(run.body)
    s0, s1 = states[judged, 1:], states[judged + 1, 1:]   # followers only
    mean = s0[:, :, 2] + 0.5 * wrap_angle(s1[:, :, 2] - s0[:, :, 2])
    along = (np.cos(mean) * (s1[:, :, 0] - s0[:, :, 0]) +
             np.sin(mean) * (s1[:, :, 1] - s0[:, :, 1]))   # (K, N-1), < 0: backward
    bad = along < -tolerance
    found = _first_bad(bad, -along)
    if found is not None:
        count, r, f = found
        k = int(judged[r])
        step, t = _step_and_time(run, k + 1)
        report.add(count, float(-along[bad].min()),
                   {"step": step, "time_s": t, "rake": f + 1, "along_m": float(along[r, f]),
                    "command": str(run.commands[k]), "tolerance_m": tolerance})
    return int(judged.size)


def _hitch_check(report, states, hitch, describe):
    """The rigid hitch: every neighbour's centre at chord distance `hitch` from the next."""
    if states.shape[1] < 2:
        return
    chord = np.hypot(np.diff(states[:, :, 0], axis=1), np.diff(states[:, :, 1], axis=1))
    error = np.abs(chord - hitch)
    bad = error > TOL_M
    found = _first_bad(bad, error)
    if found is not None:
        count, r, p = found
        first = describe(r)
        first.update({"rakes": [p, p + 1], "distance_m": float(chord[r, p]), "hitch_m": hitch})
        report.add(count, float(error[bad].max()), first)


def _limit_check(report, run, change, limit):
    """Per-step changes (of the head heading or the pan) against their limits."""
    excess = change - limit
    bad = np.nonzero(excess > TOL_RAD)[0]
    if bad.size:
        k = int(bad[0])
        step, t = _step_and_time(run, k + 1)
        report.add(int(bad.size), float(excess[bad].max()),
                   {"step": step, "time_s": t, "change_rad": float(change[k]),
                    "limit_rad": float(limit[k])})


def _sweep(report, run, states, far, a, b):
    """Non-adjacent overlaps at the inner instants of every step (linear in position, the
    short way round in heading). A step counts once however many instants overlap; its
    first violation is the earliest instant's deepest pair."""
    if len(far) == 0 or len(states) < 2:
        return
    steps = len(states) - 1
    worst = np.full(steps, -np.inf)       # deepest overlap of each step over its instants
    first_fraction = np.zeros(steps)      # the earliest overlapping instant of each step
    first_pair = np.zeros(steps, dtype=np.int64)
    first_depth = np.zeros(steps)
    chunk = max(1, CHUNK_ELEMENTS // len(far))
    for begin in range(0, steps, chunk):
        end = min(begin + chunk, steps)
        s0, s1 = states[begin:end], states[begin + 1:end + 1]
        turn = wrap_angle(s1[:, :, 2] - s0[:, :, 2])
        rows = slice(begin, begin + len(s0))
        for q in range(1, SWEEP_SUBSTEPS):
            f = q / SWEEP_SUBSTEPS
            depth = _pair_depths(s0[:, :, 0] + f * (s1[:, :, 0] - s0[:, :, 0]),
                                 s0[:, :, 1] + f * (s1[:, :, 1] - s0[:, :, 1]),
                                 s0[:, :, 2] + f * turn, far, a, b)
            pair = np.argmax(depth, axis=1)
            best = depth[np.arange(len(depth)), pair]
            new = (best > TOL_M) & (worst[rows] <= TOL_M)
            first_fraction[rows] = np.where(new, f, first_fraction[rows])
            first_pair[rows] = np.where(new, pair, first_pair[rows])
            first_depth[rows] = np.where(new, best, first_depth[rows])
            worst[rows] = np.maximum(worst[rows], best)
    bad = np.nonzero(worst > TOL_M)[0]
    if bad.size:
        k = int(bad[0])
        step, t = _step_and_time(run, k + 1)
        p = int(first_pair[k])
        report.add(int(bad.size), float(worst[bad].max()),
                   {"step": step, "time_s": t, "fraction": float(first_fraction[k]),
                    "rakes": [int(far[p, 0]), int(far[p, 1])], "depth_m": float(first_depth[k])})


BODY_CONTACT_KINDS = ("self_overlap", "adjacent_overlap", "sweep_overlap")


def agrees_with_simulator(run, reports):
    """None when result.json has no `collisions_self` (before issue 10); else whether the
    simulator's self-collision count and the judge's body contacts say the same: both none,
    or both some. (The sampled sweep can miss a graze the simulator's continuous test sees.)"""
    count = run.result.get("collisions_self")
    if count is None:
        return None
    return (count > 0) == any(reports[kind].frames for kind in BODY_CONTACT_KINDS)


def summary(run, reports, states, checked, seconds):
    """The JSON summary of one run."""
    return {
        "simulator_self_collisions": run.result.get("collisions_self"),
        "agrees_with_simulator": agrees_with_simulator(run, reports),
        "run": run.folder,
        "scenario": run.result.get("scenario"),
        "planner": run.result.get("planner"),
        "outcome": run.result.get("outcome"),
        "rakes": run.body.rakes,
        "states": states,
        "clean": all(reports[kind].frames == 0 for kind in KINDS),
        "violations": {kind: reports[kind].as_dict() for kind in KINDS},
        "pan_checked": run.pan is not None,
        "kinematics": run.body.kinematics,
        "slip_steps_checked": checked["slip"],
        "jump_steps_checked": checked["follower_jump"],
        "backward_steps_checked": checked["trailer_backward"],
        "judge_seconds": seconds,
    }


def judge_folder(folder, scenario_path):
    begin = time.perf_counter()
    run = read_run(folder, scenario_path)
    reports, states, checked = judge_run(run)
    return summary(run, reports, states, checked, time.perf_counter() - begin)


def format_text(result):
    lines = ["%s: %s (%d states, %d rakes)" % (result["run"], "clean" if passed(result) else
                                                "VIOLATIONS", result["states"], result["rakes"])]
    if result.get("agrees_with_simulator") is False:   # absent before the comparison existed
        lines.append("  the simulator reports %d self collisions" %
                     result["simulator_self_collisions"])
    for kind in KINDS:
        v = result["violations"].get(kind)   # absent in reports older than the kind
        if v and v["frames"]:
            lines.append("  %-16s %6d  worst %.3g  first %s" %
                         (kind, v["frames"], v["worst"], json.dumps(v["first"])))
    return "\n".join(lines)


def planner_of_stem(stem, fallback):
    """The planner entry of a bench run folder `<run>__<scenario>[__<variant>]__<planner>__s<seed>`."""
    parts = stem.split("__")
    return parts[-2] if len(parts) >= 4 and parts[-1].startswith("s") else fallback


def judge_traces(traces_dir, dump_dir):
    """Every run folder of `centibug bench --traces`: [(stem, summary)], in name order."""
    out = []
    for stem in sorted(os.listdir(traces_dir)):
        folder = os.path.join(traces_dir, stem)
        if not os.path.isdir(folder):
            continue
        scenario = os.path.join(dump_dir, stem + ".yaml")
        if not os.path.isfile(scenario):
            raise JudgeInputError(scenario, 0, "", "no scenario for run folder %s (give the "
                                  "--dump folder of the same bench run)" % folder)
        out.append((stem, judge_folder(folder, scenario)))
    return out


def passed(result):
    """Clean, and not contradicting the simulator's self-collision report."""
    return result["clean"] and result.get("agrees_with_simulator") is not False


def totals(results):
    """{planner: {"runs": runs, kind: runs with a violation of that kind, ...,
    "sim_disagrees": runs where the simulator's collisions_self says otherwise}}."""
    table = {}
    for stem, result in results:
        row = table.setdefault(planner_of_stem(stem, result.get("planner")),
                               dict({"runs": 0, "sim_disagrees": 0},
                                    **{kind: 0 for kind in KINDS}))
        row["runs"] += 1
        for kind in KINDS:
            v = result["violations"].get(kind)   # absent in reports older than the kind
            row[kind] += 1 if v and v["frames"] else 0
        row["sim_disagrees"] += 1 if result.get("agrees_with_simulator") is False else 0
    return table


def format_totals(table):
    columns = KINDS + ("sim_disagrees",)
    width = max([len("planner")] + [len(p) for p in table])
    lines = [("%-*s %6s " % (width, "planner", "runs")) + " ".join("%16s" % k for k in columns)]
    for planner in sorted(table):
        row = table[planner]
        lines.append(("%-*s %6d " % (width, planner, row["runs"])) +
                     " ".join("%16d" % row[k] for k in columns))
    return "\n".join(lines)


def _read_report(path):
    """One --traces --json report; its runs must have what totals() and format_text() read."""
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise JudgeInputError(path, 0, "", "not a judge report: %s" % e) from None
    if not (isinstance(report, dict) and isinstance(report.get("runs"), list) and
            isinstance(report.get("seconds"), (int, float))):
        raise JudgeInputError(path, 0, "", "not a judge report: no 'runs' list and 'seconds'")
    for k, run in enumerate(report["runs"]):
        missing = [key for key in ("run", "rakes", "states", "clean", "violations")
                   if key not in run]
        if missing or not isinstance(run["violations"], dict):
            raise JudgeInputError(path, 0, "runs[%d]" % k, "not a judged run (missing %s)" %
                                  ", ".join(missing or ["violations as a mapping"]))
    return report


def merge_reports(paths):
    """The --json outputs of several `--traces` judgements (e.g. one per shard) as one:
    {"runs": [...], "totals": {planner: {...}}, "seconds": total,
    "kinds_not_judged": {kind: runs whose report predates that kind}}. A report from an
    older judge lacks the newer kinds: they count as not violated there, and
    kinds_not_judged says in how many runs."""
    runs, seconds = [], 0.0
    for path in paths:
        report = _read_report(path)
        runs.extend(report["runs"])
        seconds += report["seconds"]
    pairs = [(os.path.basename(r["run"]), r) for r in runs]
    not_judged = {kind: sum(kind not in r["violations"] for r in runs) for kind in KINDS}
    return {"runs": runs, "totals": totals(pairs), "seconds": seconds,
            "kinds_not_judged": {k: n for k, n in not_judged.items() if n}}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_dir", nargs="?", help="a `centibug run --out` folder")
    parser.add_argument("--scenario", help="the run's scenario YAML (robot dimensions, sim.dt)")
    parser.add_argument("--traces", help="a `centibug bench --traces` folder")
    parser.add_argument("--dump", help="the `centibug bench --dump` folder of the same run")
    parser.add_argument("--json", action="store_true", help="print JSON instead of text")
    parser.add_argument("--totals", action="store_true",
                        help="with --traces: also print runs with violations per planner x kind")
    parser.add_argument("--merge", nargs="+", metavar="REPORT.json",
                        help="join the --traces --json reports given (one per shard): print the "
                             "violating runs and the totals; with --out also write the joined "
                             "report")
    parser.add_argument("--out", help="with --merge: write the joined JSON report here")
    args = parser.parse_args(argv)
    try:
        if args.merge:
            joined = merge_reports(args.merge)
            if args.out:
                with open(args.out, "w", encoding="utf-8") as f:
                    json.dump(joined, f, indent=1)
            for result in joined["runs"]:
                if not passed(result):
                    print(format_text(result))
            print(format_totals(joined["totals"]))
            for kind, count in joined["kinds_not_judged"].items():
                print("not judged: %s in %d runs (their reports are older than the kind)" %
                      (kind, count))
            runs = joined["runs"]
            print("judged %d runs, %d states in %.1f s (%.0f states/s); %d clean" %
                  (len(runs), sum(r["states"] for r in runs), joined["seconds"],
                   sum(r["states"] for r in runs) / max(joined["seconds"], 1e-9),
                   sum(r["clean"] for r in runs)))
            return 0 if all(passed(r) for r in runs) else 1
        if args.traces:
            if args.run_dir or args.scenario or not args.dump:
                parser.error("--traces needs --dump, and takes no RUN_DIR or --scenario")
            begin = time.perf_counter()
            results = judge_traces(args.traces, args.dump)
            seconds = time.perf_counter() - begin
            table = totals(results)
            if args.json:
                print(json.dumps({"runs": [r for _, r in results], "totals": table,
                                  "seconds": seconds}, indent=1))
            else:
                for _, result in results:
                    if not passed(result):
                        print(format_text(result))
                if args.totals:
                    print(format_totals(table))
                states = sum(r["states"] for _, r in results)
                print("judged %d runs, %d states in %.2f s; %d clean" %
                      (len(results), states, seconds, sum(r["clean"] for _, r in results)))
            return 0 if all(passed(r) for _, r in results) else 1
        if not args.run_dir or not args.scenario:
            parser.error("give RUN_DIR and --scenario (or --traces DIR --dump DIR)")
        result = judge_folder(args.run_dir, args.scenario)
    except JudgeInputError as e:
        print("error: %s" % e, file=sys.stderr)
        return 2
    print(json.dumps(result, indent=1) if args.json else format_text(result))
    return 0 if passed(result) else 1


if __name__ == "__main__":
    sys.exit(main())
