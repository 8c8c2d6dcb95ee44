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

from judge_helpers import (CLI, DT, HITCH, JUDGE, SOURCE_DIR, TURN_RATE, drive_straight,
                           straight_chain, write_run)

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
    for k in range(40):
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
        chain[0, 2] = 0.2 * (k + 1)   # 0.2 rad per row = 4 steps of 0.05
        frames.append(chain)
    folder, scenario = write_run(tmp_path / "thin", frames, steps=[4 * k + 3 for k in range(10)])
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
    assert kinds_found(result) == {"adjacent_overlap", "hitch"}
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
# rate, self-collision avoided) every one of them must be clean in every check.
REAL_RUNS = [("open_field", "mcsb"), ("u_trap", "mcsb"), ("u_trap_inside", "mcsb"),
             ("long_wall", "bug2"), ("enclosed_goal", "mcsb"), ("small_maze", "csb"),
             ("static_field", "tangentbug")]


@pytest.mark.parametrize("scene,planner", REAL_RUNS)
def test_real_runs_of_the_cli_are_physically_possible(tmp_path, scene, planner):
    scenario = os.path.join(SOURCE_DIR, "scenarios", scene + ".yaml")
    out = tmp_path / "out"
    run = subprocess.run([CLI, "run", scenario, "--planner", planner, "--quiet", "--out",
                          str(out)], cwd=SOURCE_DIR, capture_output=True, text=True)
    assert run.returncode in (0, 2), run.stderr   # reached, or another outcome
    result = judge(str(out), scenario)
    bad = {kind: v for kind, v in result["violations"].items() if v["frames"]}
    assert not bad, "%s x %s: %s" % (scene, planner, json.dumps(bad))
