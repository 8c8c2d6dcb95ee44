"""Purpose-built self-collision scenes: a Python planner curls the chain into itself on an
empty plane (turn the head by all the joint limit allows, drive one step, repeat), and a
second one drives a wide circle that never meets the body. The independent body judge
(tests/judge/body_judge.py, from trace.csv alone) and the simulator's own self-collision
report (result.json `collisions_self`, trace collision events of kind `self`) must agree:
the same runs collide, at the same time within one step, between the same kind of pair."""
import os

import pytest

import centibug
from judge_helpers import DT

import body_judge  # noqa: E402  (tests/judge, put on sys.path by judge_helpers)

SCENE = """name: self_curl
robot: {rakes: 10}
task: {start: {x: 0, y: 0, heading_deg: 0}, goal: [5, 5]}
sim: {max_time: 30, stop_on_collision: false}
"""


class Curl(centibug.Planner):
    """Turns the head as far as the joint limit allows, then one step forward, forever."""

    def __init__(self, sign=1):
        self.sign = sign

    def step(self, observation):
        allowed = observation.allowed_turn_ccw if self.sign > 0 else observation.allowed_turn_cw
        if allowed > 1e-9:
            return centibug.Decision.turn(self.sign * allowed)
        return centibug.Decision.forward(0.01)


class WideCircle(centibug.Planner):
    """0.05 rad of turn per 0.1 m driven: a 2 m circle, far wider than the 0.6 m chain."""

    def reset(self, problem):
        super().reset(problem)
        self.count = 0

    def step(self, observation):
        self.count += 1
        if self.count % 11 == 0:
            return centibug.Decision.turn(0.05)
        return centibug.Decision.forward(0.01)


def run_and_judge(tmp_path, planner):
    scenario_path = tmp_path / "scene.yaml"
    scenario_path.write_text(SCENE)
    result = centibug.run(centibug.load_scenario(str(scenario_path)), planner=planner)
    out = tmp_path / "out"
    result.write(str(out))
    return result, body_judge.judge_folder(str(out), str(scenario_path))


def first_body_violation(judged):
    """(time, rakes) of the judge's first non-adjacent overlap, at a frame or in a sweep."""
    found = [judged["violations"][kind]["first"] for kind in ("self_overlap", "sweep_overlap")
             if judged["violations"][kind]["frames"]]
    first = min(found, key=lambda v: v["time_s"])
    return first["time_s"], first["rakes"]


@pytest.mark.parametrize("sign", [1, -1])
def test_a_chain_curled_into_itself_is_a_self_collision_for_judge_and_simulator(tmp_path, sign):
    result, judged = run_and_judge(tmp_path, Curl(sign))
    assert judged["violations"]["self_overlap"]["frames"] > 0, judged
    judge_time, judge_rakes = first_body_violation(judged)
    # The simulator's own report (issue 10: result.json collisions_self, events of kind self).
    assert result.metrics["collisions_self"] > 0, result.metrics
    events = [e for e in result.trace["collision_events"] if e["kind"] == "self"]
    assert len(events) == result.metrics["collisions_self"]
    first = min(events, key=lambda e: e["time"])
    # The simulator tests the whole sweep, the judge samples it: the simulator may see the
    # contact up to one step earlier, never later.
    assert judge_time - DT - 1e-9 <= first["time"] <= judge_time + 1e-9, (first, judge_time)
    assert abs(first["rake"] - first["other_rake"]) >= 2   # the hitch keeps neighbours apart
    assert judge_rakes[1] - judge_rakes[0] >= 2
    # The same chain, judged from the trace alone, is otherwise a physical one.
    for kind in ("adjacent_overlap", "turn_rate", "hitch"):
        assert judged["violations"][kind]["frames"] == 0, (kind, judged["violations"][kind])


def test_a_wide_circle_never_meets_the_body_for_judge_and_simulator(tmp_path):
    result, judged = run_and_judge(tmp_path, WideCircle())
    assert result.outcome == "timeout"
    assert result.metrics["collisions_self"] == 0
    assert not [e for e in result.trace["collision_events"] if e["kind"] == "self"]
    assert judged["clean"], judged["violations"]
