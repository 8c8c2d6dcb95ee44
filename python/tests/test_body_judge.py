"""The independent body judge (tests/judge/body_judge.py): it must find known overlaps, turn
snaps, hitch errors and sweeps through the body in synthetic traces, pass clean ones, reject
bad input with file:line:field, and judge real runs of the CLI (which must be clean)."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from judge_helpers import (CLI, DT, HITCH, JUDGE, SOURCE_DIR, TURN_RATE, corner_commands,
                           drive_straight, follow_the_leader_frames, straight_chain,
                           trailer_frames, write_run)

import body_judge  # noqa: E402  (tests/judge, put on sys.path by judge_helpers)
from rect_geometry import penetration_depth, rectangle_corners  # noqa: E402
from run_reader import JudgeInputError  # noqa: E402

A, B = 0.025, 0.03   # default half-length and half-width


def judge(folder, scenario):
    return body_judge.judge_folder(folder, scenario)


def kinds_found(result):
    return {kind for kind, v in result["violations"].items() if v["frames"]}


# --- geometry ---------------------------------------------------------------------------------

def _segments_cross(p, q, r, s):
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (orient(p, q, r) * orient(p, q, s) < 0) and (orient(r, s, p) * orient(r, s, q) < 0)


def _inside(point, corners):
    signs = [(corners[(k + 1) % 4][0] - corners[k][0]) * (point[1] - corners[k][1]) -
             (corners[(k + 1) % 4][1] - corners[k][1]) * (point[0] - corners[k][0])
             for k in range(4)]
    return all(s > 0 for s in signs)


def _overlap_brute(ra, rb):
    """Polygon overlap by corner containment and edge crossings (no separating axes)."""
    ca, cb = rectangle_corners(*ra, A, B), rectangle_corners(*rb, A, B)
    if any(_inside(p, cb) for p in ca) or any(_inside(p, ca) for p in cb):
        return True
    return any(_segments_cross(ca[i], ca[(i + 1) % 4], cb[j], cb[(j + 1) % 4])
               for i in range(4) for j in range(4))


def test_separating_axes_agree_with_a_brute_force_overlap_test():
    rng = np.random.default_rng(7)
    agree = 0
    for _ in range(3000):
        ra = (0.0, 0.0, rng.uniform(-math.pi, math.pi))
        rb = (rng.uniform(-0.09, 0.09), rng.uniform(-0.09, 0.09), rng.uniform(-math.pi, math.pi))
        depth = float(penetration_depth(*ra, *rb, A, B))
        if abs(depth) < 1e-6:
            continue   # touching within rounding: either answer is right
        assert (depth > 0) == _overlap_brute(ra, rb), (ra, rb, depth)
        agree += 1
    assert agree > 2900


def test_penetration_depth_of_aligned_and_crossed_rectangles():
    # Same heading, 0.03 m apart along the length: they overlap by 2a - 0.03 = 0.02 m.
    assert penetration_depth(0, 0, 0, 0.03, 0, 0, A, B) == pytest.approx(0.02)
    # Side by side 0.05 m apart: 2b - 0.05 = 0.01 m.
    assert penetration_depth(0, 0, 0, 0, 0.05, 0, A, B) == pytest.approx(0.01)
    # End to end exactly touching, and 1 mm apart.
    assert penetration_depth(0, 0, 0, 2 * A, 0, 0, A, B) == pytest.approx(0.0, abs=1e-15)
    assert penetration_depth(0, 0, 0, 2 * A + 0.001, 0, 0, A, B) == pytest.approx(-0.001)
    # Crossed at 90 degrees, centres 0.05 apart along A's length: a + b - 0.05 = 0.005.
    assert penetration_depth(0, 0, 0, 0.05, 0, math.pi / 2, A, B) == pytest.approx(0.005)


def test_a_head_turning_in_place_never_touches_its_neighbour():
    # The hitch of 0.065 m leaves 1 mm: sqrt(a^2 + b^2) + a = 0.0640 m at the worst angle.
    angles = np.linspace(-math.pi, math.pi, 3601)
    depth = penetration_depth(0, 0, angles, -HITCH, 0, 0, A, B)
    assert depth.max() == pytest.approx(math.hypot(A, B) + A - HITCH, abs=1e-6)
    assert depth.max() < 0


# --- synthetic runs -----------------------------------------------------------------------

def test_a_straight_drive_is_clean_and_the_cli_exits_0(tmp_path):
    folder, scenario = write_run(tmp_path / "run", drive_straight(200))
    result = judge(folder, scenario)
    assert result["clean"], result
    assert result["states"] == 201   # the initial pose and 200 frames
    cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario, "--json"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert json.loads(cli.stdout)["clean"]


def test_a_turn_at_the_full_rate_is_clean_and_one_beyond_it_is_found(tmp_path):
    frames = []
    heading = 0.0
    for k in range(30):   # 1.5 rad in all: the head's joint stays within 90 degrees
        heading += TURN_RATE * DT if k != 25 else TURN_RATE * DT + 1e-6
        chain = straight_chain(0.0, 0.0, 0.0)
        chain[0, 2] = heading
        frames.append(chain)
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    assert kinds_found(result) == {"turn_rate"}
    turn = result["violations"]["turn_rate"]
    assert turn["frames"] == 1
    assert turn["first"]["step"] == 25
    assert turn["first"]["change_rad"] == pytest.approx(0.05 + 1e-6, abs=1e-12)
    assert turn["worst"] == pytest.approx(1e-6, abs=1e-12)
    cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                         capture_output=True, text=True)
    assert cli.returncode == 1
    assert "turn_rate" in cli.stdout


def test_a_reverse_that_snaps_the_head_round_is_a_turn_rate_violation(tmp_path):
    frames = list(drive_straight(10))
    snapped = frames[-1].copy()
    snapped[0, 2] = 2.6   # 149 degrees in one step, as Chain::Reverse did
    frames.append(snapped)
    folder, scenario = write_run(tmp_path / "run", frames)
    turn = judge(folder, scenario)["violations"]["turn_rate"]
    assert turn["frames"] == 1 and turn["first"]["step"] == 10
    assert turn["first"]["change_rad"] == pytest.approx(2.6)


def test_turn_limits_scale_with_the_steps_a_thinned_trace_skips(tmp_path):
    frames = []
    for k in range(10):
        chain = straight_chain(0.0, 0.0, 0.0)
        chain[0, 2] = 0.1 * (k + 1)   # 0.1 rad per row = 2 steps of 0.05 (1 rad: no joint limit)
        frames.append(chain)
    folder, scenario = write_run(tmp_path / "thin", frames, steps=[2 * k + 1 for k in range(10)])
    assert judge(folder, scenario)["clean"]
    folder, scenario = write_run(tmp_path / "dense", frames)
    assert judge(folder, scenario)["violations"]["turn_rate"]["frames"] == 10


def test_the_sensor_pan_rate_is_checked_when_the_trace_has_it(tmp_path):
    frames = drive_straight(20)
    pan = np.cumsum(np.full(20, 0.05))
    folder, scenario = write_run(tmp_path / "ok", frames, pan=pan)
    result = judge(folder, scenario)
    assert result["clean"] and result["pan_checked"]
    pan[12:] += 0.3
    folder, scenario = write_run(tmp_path / "bad", frames, pan=pan)
    v = judge(folder, scenario)["violations"]["pan_rate"]
    assert v["frames"] == 1 and v["first"]["step"] == 12


def test_a_head_on_rake_4_is_a_self_overlap_with_its_depth(tmp_path):
    frames = list(drive_straight(5))
    curled = frames[-1].copy()
    # The head lies on rake 4, 0.03 m ahead of its centre along its length: depth 0.02 m.
    curled[0] = curled[4] + np.array([0.03, 0.0, 0.0])
    frames.append(curled)
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    v = result["violations"]["self_overlap"]
    assert v["frames"] == 1
    assert v["first"]["step"] == 5 and v["first"]["rakes"] == [0, 4]
    assert v["first"]["depth_m"] == pytest.approx(0.02)
    assert "hitch" in kinds_found(result)


def test_neighbours_closer_than_their_bodies_are_an_adjacent_overlap_and_a_hitch_error(tmp_path):
    frames = list(drive_straight(3))
    squeezed = frames[-1].copy()
    squeezed[2, 0] = squeezed[1, 0] - 0.04   # rake 2 0.04 m behind rake 1: 0.01 m deep
    squeezed[3:, 0] -= 0.04 - HITCH          # and the rest keep their hitch behind it
    frames.append(squeezed)
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    # Rakes 2-5 moved 0.025 m while the rakes ahead stood still: a follower jump too.
    assert kinds_found(result) == {"adjacent_overlap", "hitch", "follower_jump"}
    adjacent = result["violations"]["adjacent_overlap"]
    assert adjacent["first"]["rakes"] == [1, 2]
    assert adjacent["first"]["depth_m"] == pytest.approx(0.01)
    hitch = result["violations"]["hitch"]
    assert hitch["frames"] == 1
    assert hitch["first"]["rakes"] == [1, 2]
    assert hitch["first"]["distance_m"] == pytest.approx(0.04)
    assert hitch["worst"] == pytest.approx(HITCH - 0.04)


def test_a_hitch_off_by_a_micrometre_is_found_and_one_within_tolerance_is_not(tmp_path):
    frames = list(drive_straight(3))
    for offset, found in ((1e-6, True), (1e-10, False)):
        bent = frames[-1].copy()
        bent[5, 0] -= offset
        folder, scenario = write_run(tmp_path / ("run%g" % offset), frames + [bent])
        result = judge(folder, scenario)
        assert kinds_found(result) == ({"hitch"} if found else set()), result


def test_a_head_jumping_through_a_rake_between_frames_is_a_sweep_overlap(tmp_path):
    # The chain lies along -x behind the start. The head leaves sideways (+y), comes down
    # beside rake 3 (x = -0.195) and jumps across it: every frame is free of overlaps, the
    # step from frame 2 to frame 3 passes through rake 3.
    chain = straight_chain(0.0, 0.0, 0.0)
    frames = [chain.copy() for _ in range(4)]
    frames[1][0, :2] = [0.0, 0.2]
    frames[2][0, :2] = [-0.195, 0.08]
    frames[3][0, :2] = [-0.195, -0.08]
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    assert result["violations"]["self_overlap"]["frames"] == 0
    sweep = result["violations"]["sweep_overlap"]
    assert sweep["frames"] == 1
    # First at a quarter of the step (head 0.04 m above rake 3: 2b - 0.04 deep), deepest
    # halfway (head on rake 3: the whole length 2a).
    assert sweep["first"]["step"] == 3 and sweep["first"]["rakes"] == [0, 3]
    assert sweep["first"]["fraction"] == pytest.approx(0.25)
    assert sweep["first"]["depth_m"] == pytest.approx(2 * B - 0.04)
    assert sweep["worst"] == pytest.approx(2 * A)


def _turn_in_place(final_heading, rakes=6):
    """Frames of the head turning in place at the full rate to `final_heading` (the last
    step the remainder): only the head's joint changes."""
    frames, heading = [], 0.0
    while heading < final_heading:
        heading = min(final_heading, heading + TURN_RATE * DT)
        chain = straight_chain(0.0, 0.0, 0.0, rakes)
        chain[0, 2] = heading
        frames.append(chain)
    return frames


def test_the_head_turning_to_the_joint_limit_is_clean_and_beyond_it_is_found(tmp_path):
    # To 90 degrees, and within the 1e-6 rad tolerance beyond (AllowedTurn's 1e-8 rad).
    for name, final in (("exact", math.pi / 2), ("within", math.pi / 2 + 5e-7)):
        folder, scenario = write_run(tmp_path / name, _turn_in_place(final))
        assert judge(folder, scenario)["clean"], name
    # 1.6 rad: over the limit from the 32nd turn step (step 31, 1.6 > pi/2) on.
    folder, scenario = write_run(tmp_path / "beyond", _turn_in_place(1.6) + _turn_in_place(1.6)[-1:])
    result = judge(folder, scenario)
    assert kinds_found(result) == {"joint_limit"}
    joint = result["violations"]["joint_limit"]
    assert joint["frames"] == 2
    assert joint["first"]["step"] == 31 and joint["first"]["joint"] == 1
    assert joint["first"]["rakes"] == [0, 1]
    assert joint["first"]["angle_rad"] == pytest.approx(1.6)
    assert joint["worst"] == pytest.approx(1.6 - math.pi / 2)
    cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                         capture_output=True, text=True)
    assert cli.returncode == 1 and "joint_limit" in cli.stdout


def test_a_follower_joint_beyond_the_limit_names_its_rakes(tmp_path):
    frames = list(drive_straight(5))
    bent = frames[-1].copy()
    bent[3, 2] = math.radians(95)   # rake 3 turned across: joints 3 (-95) and 4 (+95 degrees)
    frames.append(bent)
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    assert kinds_found(result) == {"joint_limit"}
    joint = result["violations"]["joint_limit"]
    assert joint["frames"] == 1
    assert joint["first"]["step"] == 5 and joint["first"]["rakes"] == [2, 3]
    assert joint["first"]["angle_rad"] == pytest.approx(-math.radians(95))


def test_the_joint_limit_is_the_scenarios_and_90_degrees_when_absent(tmp_path):
    frames = _turn_in_place(math.radians(50))
    folder, scenario = write_run(tmp_path / "default", frames)
    assert judge(folder, scenario)["clean"]
    folder, scenario = write_run(tmp_path / "45", frames, scenario_extra="  max_joint_angle_deg: 45\n")
    joint = judge(folder, scenario)["violations"]["joint_limit"]
    assert joint["first"]["limit_rad"] == pytest.approx(math.radians(45))
    # Turn steps of 0.05 rad: 0.80 rad is the first heading beyond 45 degrees (0.785).
    assert joint["first"]["step"] == 15 and joint["frames"] == len(frames) - 15


TRAILER = "  kinematics: trailer\n"


def test_a_true_tractrix_chain_sampled_every_step_does_not_slip(tmp_path):
    # Three 60-degree corners: the tail swings wide of the head's path, and every follower
    # keeps to its own heading; the chord against the mean heading is off by <= 2e-5 m.
    frames = trailer_frames(corner_commands())
    folder, scenario = write_run(tmp_path / "run", frames, scenario_extra=TRAILER)
    result = judge(folder, scenario)
    assert result["clean"], kinds_found(result)
    assert result["kinematics"] == "trailer"
    assert result["slip_steps_checked"] == len(frames)   # the initial pose to frame 0 too


def test_a_sideways_slide_of_a_millimetre_is_slip_for_a_trailer_only(tmp_path):
    commands = corner_commands()
    frames = trailer_frames(commands, kick=(70, 5, 0.001))   # the last rake, driving on
    folder, scenario = write_run(tmp_path / "trailer", frames, scenario_extra=TRAILER)
    result = judge(folder, scenario)
    assert kinds_found(result) == {"slip"}
    slip = result["violations"]["slip"]
    assert slip["frames"] == 1
    assert slip["first"]["step"] == 70 and slip["first"]["rake"] == 5
    # The 1 mm swing plus the step along a heading turned by 1 mm / hitch: 1.07 mm.
    assert slip["first"]["lateral_m"] == pytest.approx(0.001, rel=0.1)
    assert slip["first"]["tolerance_m"] == body_judge.TOL_SLIP_M
    # A slide within the tolerance passes.
    frames = trailer_frames(commands, kick=(70, 5, 2e-5))
    folder, scenario = write_run(tmp_path / "small", frames, scenario_extra=TRAILER)
    assert judge(folder, scenario)["clean"]
    # The paper's follow-the-leader followers slide at corners by design: not judged.
    frames = trailer_frames(commands, kick=(70, 5, 0.001))
    folder, scenario = write_run(tmp_path / "ftl", frames)
    result = judge(folder, scenario)
    assert result["clean"] and result["slip_steps_checked"] == 0
    assert result["kinematics"] == "follow_the_leader"


def test_the_slip_tolerance_grows_with_the_step_length(tmp_path):
    # 0.05 m steps (1 m/s): the true tractrix's chords leave the mean heading by ~2e-3 m,
    # which the scenario's speed allows for; the same samples at the default 0.2 m/s do not.
    frames = trailer_frames(corner_commands(step=0.05))
    folder, scenario = write_run(tmp_path / "fast", frames,
                                 scenario_extra=TRAILER + "  speed: 1.0\n")
    assert judge(folder, scenario)["clean"]
    folder, scenario = write_run(tmp_path / "slow", frames, scenario_extra=TRAILER)
    assert kinds_found(judge(folder, scenario)) == {"slip"}


def test_slip_is_not_judged_across_the_rows_a_thinned_trace_skips(tmp_path):
    frames = trailer_frames(corner_commands(), kick=(70, 5, 0.001))
    keep = [k for k in range(len(frames)) if k % 2 == 1]   # --trace-stride 2: steps 1, 3, ...
    folder, scenario = write_run(tmp_path / "thin", frames[keep], steps=keep,
                                 scenario_extra=TRAILER)
    result = judge(folder, scenario)
    assert result["clean"] and result["slip_steps_checked"] == 0


def _turns(degrees):
    """Turn-in-place commands at the full rate for `degrees` (the last step the remainder)."""
    whole = int(math.radians(degrees) / (TURN_RATE * DT) + 1e-9)
    rest = math.radians(degrees) - whole * TURN_RATE * DT
    return [("turn", TURN_RATE * DT)] * whole + ([("turn", rest)] if rest > 1e-12 else [])


def _moves(frames):
    """(F - 1, N): every rake's centre displacement between consecutive frames."""
    step = np.diff(frames[:, :, :2], axis=0)
    return np.hypot(step[:, :, 0], step[:, :, 1])


def test_a_follower_rounding_a_right_angle_corner_is_no_jump(tmp_path):
    # The paper's chain through a 90-degree corner: each follower in turn arrives at the
    # corner with its bar perpendicular to its leg and moves sqrt(D (2 L - D)) = 0.0346 m in
    # that step while its predecessor moves D = 0.01 m (the bound, reached exactly).
    frames = follow_the_leader_frames([("forward", 0.01)] * 30 + _turns(90) +
                                      [("forward", 0.01)] * 60)
    moves = _moves(frames)
    assert moves[:, 1:].max() == pytest.approx(math.sqrt(0.01 * (2 * HITCH - 0.01)), rel=1e-9)
    assert moves[:, 1:].max() / moves[:, :1].max() > 3.4   # no ratio rule could pass it
    folder, scenario = write_run(tmp_path / "corner", frames)
    assert judge(folder, scenario)["clean"]


def test_a_follower_jumping_across_a_hairpin_of_the_path_is_found(tmp_path):
    # Two 80-degree turns 2 cm apart: a hairpin narrower than the hitch. A follower placed at
    # the first crossing of its predecessor's circle with the path (the defect of the
    # follow_the_leader model) jumps across it: 0.098 m while the head moves 0.01 m.
    commands = ([("forward", 0.01)] * 30 + _turns(80) + [("forward", 0.01)] * 2 + _turns(80) +
                [("forward", 0.01)] * 60)
    frames = follow_the_leader_frames(commands)
    moves = _moves(frames)
    step = int(np.argmax(moves[:, 1])) + 1   # the frame rake 1 jumps to
    folder, scenario = write_run(tmp_path / "hairpin", frames)
    result = judge(folder, scenario)
    jump = result["violations"]["follower_jump"]
    assert jump["first"]["step"] == step and jump["first"]["rake"] == 1
    assert jump["first"]["moved_m"] == pytest.approx(moves[step - 1, 1])
    assert jump["first"]["moved_m"] > 0.09
    assert jump["first"]["predecessor_moved_m"] == pytest.approx(0.01)
    assert jump["first"]["head_moved_m"] == pytest.approx(0.01)
    assert jump["first"]["limit_m"] == pytest.approx(
        body_judge.JUMP_MARGIN * math.sqrt(0.01 * (2 * HITCH - 0.01)) + body_judge.TOL_JUMP_M)
    # Every follower jumps across it in its turn, one step each, while its predecessor
    # moves 0.01 m; rakes 2 and 4 furthest, 0.106 m.
    assert jump["frames"] == 5 and jump["worst"] == pytest.approx(0.10590, abs=1e-5)
    cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                         capture_output=True, text=True)
    assert cli.returncode == 1 and "follower_jump" in cli.stdout


def _signed_turns(radians):
    """Turn-in-place commands at the full rate for `radians` (either sign)."""
    sign = 1.0 if radians > 0 else -1.0
    return [(kind, sign * amount) for kind, amount in _turns(math.degrees(abs(radians)))]


def _three_corners(first, second, third, legs):
    """30 cm, a turn of `first` rad, legs[0] cm, `second`, legs[1] cm, `third`, 40 cm: three
    corners within a hitch make one sharper corner, which a follower rounds by a slide or
    jumps, depending on the turns."""
    return ([("forward", 0.01)] * 30 + _signed_turns(first) + [("forward", 0.01)] * legs[0] +
            _signed_turns(second) + [("forward", 0.01)] * legs[1] + _signed_turns(third) +
            [("forward", 0.01)] * 40)


def _judged(tmp_path, name, commands):
    frames = follow_the_leader_frames(commands)
    states = np.concatenate([straight_chain(0.0, 0.0, 0.0)[None], frames])
    moves = _moves(states)
    ratio = (moves[:, 1:] / body_judge.jump_limit(moves[:, :-1], HITCH)).max()
    folder, scenario = write_run(tmp_path / name, frames, commands=[k for k, _ in commands])
    return ratio, judge(folder, scenario)


def test_a_follower_sliding_fast_round_three_corners_is_no_jump(tmp_path):
    # Turns of 0.3, 0.3 and 1.55 rad 2 cm apart (ost003d-829 x bug2 in full.yaml had such a
    # place): a follower moves 1.26 times the one-corner bound in a step, yet continuously
    # (its move shrinks with the interval when the judge bisects the step on its own model).
    ratio, result = _judged(tmp_path, "slide", _three_corners(0.3, 0.3, 1.55, (2, 2)))
    assert ratio > 1.2
    # (The corner, 2.15 rad in all, is sharper than a 90-degree joint allows: the judge finds
    # that and the rakes it makes overlap, but no jump.)
    assert kinds_found(result) == {"joint_limit", "self_overlap"}


def test_a_follower_leaping_round_three_corners_is_a_jump(tmp_path):
    # Turns of -0.3, 0.5 and 1.55 rad: past the bound by 1.34, and a leap (its move keeps its
    # size however finely the step is bisected).
    ratio, result = _judged(tmp_path, "leap", _three_corners(-0.3, 0.5, 1.55, (2, 1)))
    assert ratio > 1.3
    assert result["violations"]["follower_jump"]["frames"] > 0


def test_a_follower_moving_while_its_predecessor_stands_is_a_jump_for_both_models(tmp_path):
    # The head turns in place; rake 4 is swung round rake 3 by 1 cm (the bars stay exact).
    for extra in ("", TRAILER):
        frames = _turn_in_place(0.5)
        swung = frames[-1].copy()
        bar = math.pi + 0.01 / HITCH          # from rake 3, turned by 1 cm of arc
        swung[4, :2] = swung[3, :2] + HITCH * np.array([math.cos(bar), math.sin(bar)])
        swung[5, :2] = swung[4, :2] - HITCH * np.array([1.0, 0.0])
        swung[4, 2] = math.atan2(swung[3, 1] - swung[4, 1], swung[3, 0] - swung[4, 0])
        folder, scenario = write_run(tmp_path / ("swing" + str(bool(extra))), frames + [swung],
                                     scenario_extra=extra)
        jump = judge(folder, scenario)["violations"]["follower_jump"]
        assert jump["first"]["step"] == len(frames) and jump["first"]["rake"] == 4, extra
        assert jump["first"]["predecessor_moved_m"] == 0.0
        assert jump["first"]["limit_m"] == pytest.approx(body_judge.TOL_JUMP_M)
        # Within the absolute allowance (0.1 mm) it is no jump.
        frames2 = _turn_in_place(0.5)
        nudged = frames2[-1].copy()
        bar = math.pi + 5e-5 / HITCH
        nudged[4, :2] = nudged[3, :2] + HITCH * np.array([math.cos(bar), math.sin(bar)])
        nudged[5, :2] = nudged[4, :2] - HITCH * np.array([1.0, 0.0])
        nudged[4, 2] = math.atan2(nudged[3, 1] - nudged[4, 1], nudged[3, 0] - nudged[4, 0])
        folder, scenario = write_run(tmp_path / ("nudge" + str(bool(extra))),
                                     frames2 + [nudged], scenario_extra=extra)
        assert judge(folder, scenario)["violations"]["follower_jump"]["frames"] == 0, extra


def test_jumps_and_backward_rolls_are_not_judged_across_the_rows_a_thinned_trace_skips(
        tmp_path):
    commands = ([("forward", 0.01)] * 30 + _turns(80) + [("forward", 0.01)] * 2 + _turns(80) +
                [("forward", 0.01)] * 60)
    frames = follow_the_leader_frames(commands)
    keep = [k for k in range(len(frames)) if k % 2 == 1]   # --trace-stride 2: steps 1, 3, ...
    folder, scenario = write_run(tmp_path / "thin", frames[keep], steps=keep)
    result = judge(folder, scenario)
    assert result["jump_steps_checked"] == 0
    assert result["violations"]["follower_jump"]["frames"] == 0
    backed = _backed(drive_straight(20))
    keep = [k for k in range(len(backed)) if k % 2 == 0]   # steps 0, 2, ..., 20
    folder, scenario = write_run(tmp_path / "thin-trailer", backed[keep], steps=keep,
                                 scenario_extra=TRAILER)
    result = judge(folder, scenario)
    assert result["backward_steps_checked"] == 1   # the initial pose to step 0 only
    assert result["clean"]


def test_the_jump_limit_is_the_right_angle_corner_bound_with_its_margin():
    limit = body_judge.jump_limit(np.array([0.0, 0.01, HITCH, 0.1]), HITCH)
    assert limit[0] == body_judge.TOL_JUMP_M
    assert limit[1] == pytest.approx(1.1 * math.sqrt(0.01 * (2 * HITCH - 0.01)) + 1e-4)
    assert limit[2] == pytest.approx(1.1 * HITCH + 1e-4)
    assert limit[3] == pytest.approx(0.1 + 2 * HITCH + 1e-4)   # longer than the hitch: coarse


def _backed(frames, metres=0.01):
    """`frames` plus one frame with the whole (straight, along +x) chain backed `metres`."""
    back = frames[-1].copy()
    back[:, 0] -= metres
    return np.concatenate([frames, back[None]])


def test_a_trailer_backing_without_a_reverse_command_is_trailer_backward(tmp_path):
    # Drive 20 steps, then the whole train rolls back 1 cm: fine when the step's command is
    # reverse, a violation for any other command (nothing pushes a trailer back).
    frames = _backed(drive_straight(20))
    for command in ("forward", "turn", "stop", "pan"):
        commands = ["forward"] * 20 + [command]
        folder, scenario = write_run(tmp_path / command, frames, commands=commands,
                                     scenario_extra=TRAILER)
        result = judge(folder, scenario)
        assert kinds_found(result) == {"trailer_backward"}, command
        back = result["violations"]["trailer_backward"]
        assert back["frames"] == 1 and back["first"]["step"] == 20
        assert back["first"]["rake"] == 1 and back["first"]["command"] == command
        assert back["first"]["along_m"] == pytest.approx(-0.01)
        assert back["worst"] == pytest.approx(0.01)
        assert back["first"]["tolerance_m"] == body_judge.TOL_BACKWARD_M
    folder, scenario = write_run(tmp_path / "reverse", frames,
                                 commands=["forward"] * 20 + ["reverse"], scenario_extra=TRAILER)
    assert judge(folder, scenario)["clean"]
    # Under follow_the_leader it is not judged.
    folder, scenario = write_run(tmp_path / "ftl", frames)
    assert judge(folder, scenario)["clean"]
    # A roll back within the tolerance (0.1 mm) passes.
    frames = _backed(drive_straight(20), metres=5e-5)
    folder, scenario = write_run(tmp_path / "small", frames, scenario_extra=TRAILER)
    assert judge(folder, scenario)["clean"]


def test_a_true_tractrix_chain_never_rolls_backward(tmp_path):
    # Through three 60-degree corners the followers swing, slow down and speed up, but each
    # rolls forward (or stands, while the head turns in place) in every step.
    commands = corner_commands()
    frames = trailer_frames(commands)
    folder, scenario = write_run(tmp_path / "run", frames, commands=[c for c, _ in commands],
                                 scenario_extra=TRAILER)
    result = judge(folder, scenario)
    assert result["clean"], kinds_found(result)


def test_the_simulators_self_collision_count_is_compared_when_result_json_has_it(tmp_path):
    clean = drive_straight(5)
    curled = list(clean) + [clean[-1].copy()]
    curled[-1][0] = curled[-1][4] + np.array([0.03, 0.0, 0.0])   # the head on rake 4
    cases = [("clean-none", clean, 0, True), ("clean-some", clean, 1, False),
             ("curled-none", curled, 0, False), ("curled-some", curled, 2, True)]
    for name, frames, count, agree in cases:
        folder, scenario = write_run(tmp_path / name, frames,
                                     result_extra={"collisions_self": count})
        result = judge(folder, scenario)
        assert result["simulator_self_collisions"] == count
        assert result["agrees_with_simulator"] is agree, name
        cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                             capture_output=True, text=True)
        assert cli.returncode == (0 if agree and frames is clean else 1), (name, cli.stdout)
    # Without the field (before issue 10) there is nothing to compare.
    folder, scenario = write_run(tmp_path / "old", clean)
    assert judge(folder, scenario)["agrees_with_simulator"] is None


def test_the_initial_pose_is_judged_too(tmp_path):
    # The trace starts with the head turned 1 rad away from the start heading.
    chain = straight_chain(0.01, 0.0, 0.0)
    chain[0, 2] = 1.0
    folder, scenario = write_run(tmp_path / "run", [chain])
    turn = judge(folder, scenario)["violations"]["turn_rate"]
    assert turn["frames"] == 1 and turn["first"]["step"] == 0


def test_many_frames_and_rakes_are_judged_fast(tmp_path):
    # 20,000 frames x 20 rakes: the size of the longest runs (speed measured in docs).
    frames = drive_straight(20000, rakes=20, step=0.001)
    folder, scenario = write_run(tmp_path / "run", frames)
    result = judge(folder, scenario)
    assert result["clean"] and result["states"] == 20001


# --- suites: --traces and --merge ---------------------------------------------------------

def _traces_report(tmp_path, name, runs):
    """A `--traces --json` report of runs {stem: (frames, scenario_extra)}; returns its path."""
    traces, dump = tmp_path / name / "traces", tmp_path / name / "dump"
    dump.mkdir(parents=True)
    for stem, (frames, extra) in runs.items():
        _, scenario = write_run(traces / stem, frames, scenario_extra=extra)
        os.replace(scenario, dump / (stem + ".yaml"))
    cli = subprocess.run([sys.executable, JUDGE, "--traces", str(traces), "--dump", str(dump),
                          "--json"], capture_output=True, text=True)
    assert cli.returncode in (0, 1), cli.stderr
    path = tmp_path / (name + ".json")
    path.write_text(cli.stdout)
    return path


def test_merge_joins_reports_and_counts_the_new_kinds_per_planner(tmp_path):
    slid = trailer_frames(corner_commands(), kick=(70, 5, 0.001))
    bent = _turn_in_place(1.6)
    first = _traces_report(tmp_path, "a", {"000__s__mcsb__s1": (drive_straight(5), ""),
                                           "001__s__mcsb__s1": (bent, "")})
    hairpin = follow_the_leader_frames([("forward", 0.01)] * 30 + _turns(80) +
                                       [("forward", 0.01)] * 2 + _turns(80) +
                                       [("forward", 0.01)] * 60)
    second = _traces_report(tmp_path, "b", {"002__s__bug2__s1": (slid, TRAILER),
                                            "003__s__csb__s1": (hairpin, ""),
                                            "004__s__csb__s1": (_backed(drive_straight(20)),
                                                                TRAILER)})
    joined = tmp_path / "joined.json"
    cli = subprocess.run([sys.executable, JUDGE, "--merge", str(first), str(second), "--out",
                          str(joined)], capture_output=True, text=True)
    assert cli.returncode == 1, cli.stderr
    report = json.loads(joined.read_text())
    assert report["totals"]["mcsb"]["joint_limit"] == 1 and report["totals"]["mcsb"]["runs"] == 2
    assert report["totals"]["bug2"]["slip"] == 1
    csb = report["totals"]["csb"]
    assert (csb["runs"], csb["follower_jump"], csb["trailer_backward"]) == (2, 1, 1)
    assert "follower_jump" in cli.stdout and "trailer_backward" in cli.stdout
    assert report["kinds_not_judged"] == {}
    assert "joint_limit" in cli.stdout and "slip" in cli.stdout and "not judged" not in cli.stdout


def test_merge_takes_reports_older_than_the_new_kinds_and_says_so(tmp_path):
    path = _traces_report(tmp_path, "a", {"000__s__mcsb__s1": (drive_straight(5), "")})
    old = json.loads(path.read_text())
    for run in old["runs"]:   # as the judge wrote them before joint_limit, slip and issue 10
        for key in ("agrees_with_simulator", "simulator_self_collisions", "kinematics",
                    "slip_steps_checked", "jump_steps_checked", "backward_steps_checked"):
            del run[key]
        for kind in ("joint_limit", "slip", "follower_jump", "trailer_backward"):
            del run["violations"][kind]
    path.write_text(json.dumps(old))
    joined = tmp_path / "joined.json"
    cli = subprocess.run([sys.executable, JUDGE, "--merge", str(path), "--out", str(joined)],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stdout + cli.stderr
    assert "not judged: joint_limit in 1 runs" in cli.stdout
    assert "not judged: slip in 1 runs" in cli.stdout
    assert "not judged: follower_jump in 1 runs" in cli.stdout
    assert json.loads(joined.read_text())["kinds_not_judged"] == {
        "joint_limit": 1, "slip": 1, "follower_jump": 1, "trailer_backward": 1}
    # Something that is not a judge report at all fails clearly (exit 2), naming the file.
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"runs": [{"run": "x"}], "seconds": 1}))
    cli = subprocess.run([sys.executable, JUDGE, "--merge", str(bad)], capture_output=True,
                         text=True)
    assert cli.returncode == 2
    assert "bad.json: runs[0]: not a judged run (missing rakes, states" in cli.stderr


# --- bad input ----------------------------------------------------------------------------

def test_bad_input_names_the_file_line_and_field(tmp_path):
    folder, scenario = write_run(tmp_path / "run", drive_straight(5))
    trace = os.path.join(folder, "trace.csv")
    with open(trace) as f:
        lines = f.read().splitlines()
    lines[3] = lines[3].replace(",0.01,0,", ",0.01,0,", 1)
    cells = lines[3].split(",")
    cells[9] = "abc"   # y0 of the third data row
    lines[3] = ",".join(cells)
    with open(trace, "w") as f:
        f.write("\n".join(lines) + "\n")
    with pytest.raises(JudgeInputError, match=r"trace\.csv:4: y0: expected a finite number"):
        judge(folder, scenario)
    cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                         capture_output=True, text=True)
    assert cli.returncode == 2
    assert "trace.csv:4: y0" in cli.stderr


def test_a_scenario_that_is_not_the_runs_is_refused(tmp_path):
    folder, _ = write_run(tmp_path / "run", drive_straight(5))
    other = tmp_path / "other.yaml"
    other.write_text("robot:\n  rakes: 8\ntask: {start: {x: 0, y: 0}, goal: [1, 0]}\n")
    with pytest.raises(JudgeInputError, match="6 rakes, the scenario .* has 8"):
        judge(folder, str(other))
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot:\n  rakes: 6\n  rake: {front: -1}\n")
    with pytest.raises(JudgeInputError, match=r"bad\.yaml:3: robot\.rake\.front: must be in"):
        judge(folder, str(bad))
    word = tmp_path / "word.yaml"
    word.write_text("robot:\n  hitch_spacing: far\n")
    with pytest.raises(JudgeInputError, match=r"word\.yaml:2: robot\.hitch_spacing: expected a "):
        judge(folder, str(word))
    quoted = tmp_path / "quoted.yaml"
    quoted.write_text("robot:\n  rakes: 6\n  rake: {width: \"0.06\"}\n")
    with pytest.raises(JudgeInputError, match=r"quoted\.yaml:3: robot\.rake\.width: expected a "):
        judge(folder, str(quoted))


def test_an_unknown_kinematics_is_refused_with_its_line(tmp_path):
    folder, _ = write_run(tmp_path / "run", drive_straight(5))
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot:\n  rakes: 6\n  kinematics: caterpillar\n")
    with pytest.raises(JudgeInputError, match=r"bad\.yaml:3: robot\.kinematics: expected one of "
                                              r"follow_the_leader, trailer, got 'caterpillar'"):
        judge(folder, str(bad))


def test_a_joint_limit_outside_0_to_90_degrees_is_refused_as_the_loader_does(tmp_path):
    # The loader accepts max_joint_angle_deg in (0, 90] only (docs/robot.md, "Why at most 90
    # degrees per joint"); a judge that took more would judge a robot no run can have.
    frames = _turn_in_place(math.radians(50))
    folder, scenario = write_run(tmp_path / "90", frames,
                                 scenario_extra="  max_joint_angle_deg: 90\n")
    assert judge(folder, scenario)["clean"]
    for value in ("120", "90.5", "180", "0", "-10"):
        folder, scenario = write_run(tmp_path / value, frames,
                                     scenario_extra="  max_joint_angle_deg: %s\n" % value)
        with pytest.raises(JudgeInputError, match=r"scenario\.yaml:5: robot\.max_joint_angle_"
                                                  r"deg: must be in \(0, 90\], got %s$" % value):
            judge(folder, scenario)
        cli = subprocess.run([sys.executable, JUDGE, str(folder), "--scenario", scenario],
                             capture_output=True, text=True)
        assert cli.returncode == 2 and cli.stdout == ""
        assert "scenario.yaml:5: robot.max_joint_angle_deg: must be in (0, 90]" in cli.stderr


def test_rows_with_the_wrong_field_count_and_empty_traces_are_errors(tmp_path):
    folder, scenario = write_run(tmp_path / "run", drive_straight(5))
    trace = os.path.join(folder, "trace.csv")
    with open(trace) as f:
        lines = f.read().splitlines()
    with open(trace, "w") as f:
        f.write("\n".join(lines[:3] + [lines[3] + ",7"] + lines[4:]) + "\n")
    with pytest.raises(JudgeInputError, match=r"trace\.csv:4: 27 fields, the header has 26"):
        judge(folder, scenario)
    with open(trace, "w") as f:
        f.write(lines[0] + "\n")
    with pytest.raises(JudgeInputError, match=r"trace\.csv:2: no frames"):
        judge(folder, scenario)


def test_missing_files_and_columns_are_errors(tmp_path):
    folder, scenario = write_run(tmp_path / "run", drive_straight(5))
    os.remove(os.path.join(folder, "result.json"))
    with pytest.raises(JudgeInputError, match="result.json: cannot read"):
        judge(folder, scenario)
    folder, scenario = write_run(tmp_path / "run2", drive_straight(5))
    trace = os.path.join(folder, "trace.csv")
    with open(trace) as f:
        text = f.read()
    with open(trace, "w") as f:
        f.write(text.replace(",heading3,", ",heading_3,", 1))
    with pytest.raises(JudgeInputError, match=r"trace\.csv:1: heading3: missing column"):
        judge(folder, scenario)


# --- real runs of the CLI -----------------------------------------------------------------

# A few canonical scenes x planners: after issue 10 (rigid hitch, reversing within the turn
# rate, self-collision avoided, no follower leaping across a hairpin of the head's path)
# every one of them must be clean in every check. (small_maze x csb had follower_jump until
# the leap rule: rake 1 moved 0.041 m at step 1302 while the head moved 0.01 m.)
REAL_RUNS = [("open_field", "mcsb", set()), ("u_trap", "mcsb", set()),
             ("u_trap_inside", "mcsb", set()), ("long_wall", "bug2", set()),
             ("enclosed_goal", "mcsb", set()), ("small_maze", "csb", set()),
             ("static_field", "tangentbug", set())]


@pytest.mark.parametrize("scene,planner,known", REAL_RUNS)
def test_real_runs_of_the_cli_are_physically_possible(tmp_path, scene, planner, known):
    scenario = os.path.join(SOURCE_DIR, "scenarios", scene + ".yaml")
    out = tmp_path / "out"
    run = subprocess.run([CLI, "run", scenario, "--planner", planner, "--quiet", "--out",
                          str(out)], cwd=SOURCE_DIR, capture_output=True, text=True)
    assert run.returncode in (0, 2), run.stderr   # reached, or another outcome
    result = judge(str(out), scenario)
    bad = {kind: v for kind, v in result["violations"].items() if v["frames"]}
    assert set(bad) == known, "%s x %s: %s" % (scene, planner, json.dumps(bad))
