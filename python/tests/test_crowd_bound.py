"""scripts/crowd_bound.py: the clairvoyant and the knows-what-it-saw planners on the straight
line, on a hand-made crossing whose answer is known, and its error for a missing binary."""
import importlib.util
import math
import os

import numpy as np

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "crowd_bound.py")
spec = importlib.util.spec_from_file_location("crowd_bound", SCRIPT)
bound = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bound)

DT = 0.05
SPEED = 0.2


def crossing(cross_x, cross_t, ped_speed=1.0, duration=30.0, from_side=-1.0):
    """Run data as a player writes it: start (0, 0) facing the goal (2, 0), a pedestrian
    crossing the line at x = cross_x at time cross_t, walking along +y (from y < 0)."""
    rakes = [[-0.065 * k, 0.0, 0.0] for k in range(6)]
    frames = []
    for i in range(int(duration / DT) + 1):
        t = i * DT
        y = from_side * ped_speed * (cross_t - t)
        frames.append({"r": rakes, "mo": [{"id": 1, "circle": [cross_x, y, 0.25]}]})
    data = {"frames": frames, "frame_stride": 1, "dt": DT, "start": [0.0, 0.0, 0.0],
            "goal": [2.0, 0.0], "goal_tolerance": 0.05,
            "robot": {"length": 0.05, "width": 0.06, "rakes": 6}}
    line = bound.Line(data, SPEED)
    return line, bound.pedestrian_steps(data)


def straight_arrival():
    return (2.0 - 0.05) / SPEED


def test_driving_straight_on_meets_the_crossing():
    # The head reaches x = 1 at t = 5 s, when the pedestrian is on the line there.
    line, steps = crossing(cross_x=1.0, cross_t=5.0)
    at_five = int(round(5.0 / DT))
    assert bound.cells_blocked(line, steps[at_five], np.array([1.0])).all()
    assert not bound.cells_blocked(line, steps[0], np.array([0.0])).any()


def test_clairvoyant_reaches_by_giving_way_and_later_than_straight():
    line, steps = crossing(cross_x=1.0, cross_t=5.0)
    t = bound.clairvoyant(line, steps)
    assert t is not None
    assert t > straight_arrival() + DT  # it had to slow down or wait
    assert t < straight_arrival() + 5.0


def test_clairvoyant_cannot_win_when_the_pedestrian_stands_on_the_line():
    line, steps = crossing(cross_x=1.0, cross_t=5.0, ped_speed=0.0)
    assert bound.clairvoyant(line, steps) is None


def test_knowing_what_it_saw_it_gives_way_to_a_pedestrian_seen_early():
    line, steps = crossing(cross_x=1.0, cross_t=5.0)
    outcome, t = bound.seen_only(line, steps, math.radians(180), 3.0, 6.0)
    assert outcome == "reached"
    assert t > straight_arrival()


def test_the_field_of_view_and_range_decide_what_is_seen():
    line, _ = crossing(cross_x=1.0, cross_t=5.0)
    behind = (-1.0, 0.1, 0.25)
    ahead = (1.5, 0.5, 0.25)
    far = (4.0, 0.0, 0.25)
    assert not bound.visible(line, 0.0, behind, math.radians(180), 3.0)
    assert bound.visible(line, 0.0, behind, math.radians(360), 3.0)
    assert bound.visible(line, 0.0, ahead, math.radians(180), 3.0)
    assert not bound.visible(line, 0.0, far, math.radians(360), 3.0)


def test_a_missing_binary_is_a_clear_error(tmp_path, capsys):
    code = bound.main(["x.yaml", "--centibug", str(tmp_path / "nothing")])
    assert code == 1
    assert "no centibug binary" in capsys.readouterr().err
