"""The Python bindings against the CLI and the C++ library: the same runs, the same hashes,
errors with their place, planners written in Python judged like the built-in ones."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import centibug

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIOS = os.path.join(SOURCE_DIR, "scenarios")
CLI = os.path.join(os.environ.get("CENTIBUG_BUILD_DIR", os.path.join(SOURCE_DIR, "build")),
                   "centibug")


def scenario(name):
    return centibug.load_scenario(os.path.join(SCENARIOS, name + ".yaml"))


class StraightToGoal(centibug.Planner):
    """Turns to face the goal, then drives at it: sees nothing, avoids nothing."""

    def step(self, observation):
        x, y, heading = observation.rakes[0]
        gx, gy = self.problem.goal
        error = math.atan2(gy - y, gx - x) - heading
        error = (error + math.pi) % (2 * math.pi) - math.pi
        if abs(error) > 1e-3:
            return centibug.Decision.turn(error)
        return centibug.Decision.forward(math.hypot(gx - x, gy - y))


def cli_trace_hash(path, tmp_path, *args):
    out = tmp_path / "cli"
    subprocess.run([CLI, "run", path, "--quiet", "--out", str(out), *args], check=False,
                   cwd=SOURCE_DIR)
    with open(out / "result.json") as f:
        return json.load(f)["trace_hash"]


def test_run_gives_the_cli_trace_hash(tmp_path):
    path = os.path.join(SCENARIOS, "u_trap.yaml")
    result = centibug.run(centibug.load_scenario(path))
    assert result.outcome == "reached"
    assert result.trace_hash == cli_trace_hash(path, tmp_path)
    assert result.metrics["trace_hash"] == result.trace_hash
    assert result.metrics["outcome"] == "reached"


def test_trace_arrays_are_the_run():
    s = scenario("u_trap")
    result = centibug.run(s)
    trace = result.trace
    frames = result.metrics["steps"]
    assert trace["rakes"].shape == (frames, s.rakes, 3)
    assert trace["time"].shape == (frames,)
    np.testing.assert_allclose(trace["time"], s.dt * np.arange(1, frames + 1))
    # The head's path length from the poses is the metric's (the trace really is the run).
    head = np.vstack([trace["initial_rakes"][0, :2], trace["rakes"][:, 0, :2]])
    assert np.sum(np.hypot(*np.diff(head, axis=0).T)) == pytest.approx(
        result.metrics["head_path_length_m"], rel=1e-6)
    # LaserScan layout: 181 beams over 180 degrees, ranges within range_max or inf.
    ranges = trace["ranges"]
    assert ranges.shape[1] == 181
    finite = ranges[np.isfinite(ranges)]
    assert finite.size > 0 and finite.max() <= 3.0
    goal = np.array(s.goal)
    assert np.hypot(*(trace["rakes"][-1, 0, :2] - goal)) <= 0.05


def test_seed_changes_a_noisy_run_and_repeats_exactly():
    text = open(os.path.join(SCENARIOS, "long_wall.yaml")).read()
    noisy = centibug.parse_scenario(text + "sensor:\n  noise_stddev: 0.01\n", "noisy.yaml",
                                    SCENARIOS)
    a = centibug.run(noisy, seed=1).trace_hash
    assert centibug.run(noisy, seed=1).trace_hash == a
    assert centibug.run(noisy, seed=2).trace_hash != a


def test_errors_carry_file_line_and_field(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("task: {start: {x: 0, y: 0}, goal: [1, 0]}\nrobot:\n  speed: fast\n")
    with pytest.raises(centibug.InputError) as caught:
        centibug.load_scenario(bad)
    error = caught.value
    assert (error.file, error.line, error.field) == (str(bad), 3, "robot.speed")
    assert "expected a number" in error.message
    assert str(bad) + ":3: robot.speed:" in str(error)
    with pytest.raises(centibug.InputError) as caught:
        centibug.parse_scenario("task: {start: {x: 0, y: 0}, goal: [1, 0]}\n---\n", "two.yaml")
    assert caught.value.line == 2


def test_planners_list_every_builtin_with_its_specs():
    listed = {p["name"]: p for p in centibug.planners()}
    for name in ("mcsb", "bug1", "bug2", "distbug", "tangentbug", "pointbug", "cpb", "csb"):
        assert name in listed and listed[name]["builtin"]
    margin = {p["name"]: p for p in listed["mcsb"]["params"]}["margin"]
    assert margin["min"] <= margin["default"] <= margin["max"]
    assert listed["mcsb"]["citation"].startswith("S. K. Das")
    assert not listed["mcsb"]["calibration"]
    assert listed["straight"]["calibration"] and listed["still"]["calibration"]


def test_a_python_planner_that_drives_straight_collides_and_reaches():
    wall = centibug.run(scenario("long_wall"), planner=StraightToGoal())
    assert wall.outcome == "collision"
    assert wall.metrics["collisions_static"] >= 1
    field = centibug.run(scenario("open_field"), planner=StraightToGoal())
    assert field.outcome == "reached"
    assert field.metrics["collisions"] == 0


def test_a_registered_python_planner_runs_by_name_and_in_bench(tmp_path):
    centibug.register_planner("straight_py", StraightToGoal, summary="drives at the goal",
                              replace=True)
    assert "straight_py" in {p["name"] for p in centibug.planners()}
    by_name = centibug.run(scenario("open_field"), planner="straight_py")
    by_object = centibug.run(scenario("open_field"), planner=StraightToGoal())
    assert by_name.trace_hash == by_object.trace_hash
    suite = tmp_path / "suite.yaml"
    suite.write_text("name: py\nplanners: [straight_py, mcsb]\nscenarios:\n"
                     "  - " + os.path.join(SCENARIOS, "open_field.yaml") + "\n"
                     "  - " + os.path.join(SCENARIOS, "long_wall.yaml") + "\n")
    rows = centibug.bench(suite, jobs=2, out=tmp_path / "out")
    outcomes = {(r["planner"], r["scenario"]): r["outcome"] for r in rows}
    assert outcomes[("straight_py", "open_field")] == "reached"
    assert outcomes[("straight_py", "long_wall")] == "collision"
    assert outcomes[("mcsb", "long_wall")] == "reached"
    for name in ("runs.csv", "summary.md", "path_ratio.svg", "success_rate.svg"):
        assert (tmp_path / "out" / name).stat().st_size > 0
    with pytest.raises(ValueError):
        centibug.register_planner("mcsb", StraightToGoal)


def test_registered_parameters_are_resolved_and_checked():
    class Creep(centibug.Planner):
        def __init__(self, step_m):
            self.step_m = step_m

        def step(self, observation):
            return centibug.Decision.forward(self.step_m)

    centibug.register_planner("creep_py", Creep, replace=True,
                              params=[{"name": "step_m", "default": 0.01, "min": 0.001,
                                       "max": 1.0, "unit": "m", "help": "per decision"}])
    result = centibug.run(scenario("open_field"), planner="creep_py", params={"step_m": 0.5})
    assert result.metrics["head_path_length_m"] > 0
    with pytest.raises(ValueError):
        centibug.run(scenario("open_field"), planner="creep_py", params={"step_m": 5.0})


def test_env_steps_like_gymnasium_and_matches_run():
    s = scenario("u_trap")
    env = centibug.Env(s)
    observation, info = env.reset()
    assert observation["ranges"].shape == (181,)
    assert observation["rakes"].shape == (s.rakes, 3)
    assert info["step"] == 0
    steps = 0
    while True:
        observation, reward, terminated, truncated, info = env.step()
        steps += 1
        assert reward == 0.0
        if terminated or truncated:
            break
    assert info["outcome"] == "reached" and terminated and not truncated
    assert observation is None
    assert env.simulation.trace_hash() == centibug.run(s).trace_hash
    assert steps == info["step"]


def test_env_takes_decisions_from_outside():
    env = centibug.Env(scenario("open_field"))
    observation, _ = env.reset()
    start = observation["rakes"][0, :2].copy()
    for _ in range(10):
        observation, _, terminated, truncated, _ = env.step(centibug.Decision.forward(1.0))
    assert not terminated and not truncated
    moved = np.hypot(*(observation["rakes"][0, :2] - start))
    assert moved == pytest.approx(10 * 0.2 * 0.05)
    _, _, terminated, _, info = env.step(centibug.Decision.stuck("enough"))
    assert terminated and info["outcome"] == "stuck" and info["reason"] == "enough"


def test_a_panned_sensor_sees_its_own_tail_as_own_body():
    # Panned 90 degrees left of the straight chain, the last beams stop on rake 1: reported as
    # nan and flagged (sensor.self_filter, on by default).
    env = centibug.Env(scenario("open_field"))
    observation, _ = env.reset()
    assert not observation["own_body"].any()
    pan = centibug.Decision(centibug.CommandType.pan, np.pi / 2)
    for _ in range(40):
        observation, _, terminated, truncated, _ = env.step(pan)
        assert not terminated and not truncated
    assert observation["sensor_pan"] == pytest.approx(np.pi / 2)
    mask = observation["own_body"]
    assert mask.shape == (181,) and mask[-1] and not mask[0]
    assert np.isnan(observation["ranges"][mask]).all()
    assert not np.isnan(observation["ranges"][~mask]).any()


def test_validate_and_write_outputs(tmp_path):
    assert centibug.validate(os.path.join(SCENARIOS, "figure12.yaml")).name == "figure12"
    result = centibug.run(centibug.default_scenario())
    result.write(tmp_path / "out")
    for name in ("result.json", "trace.csv", "snapshots.svg", "player.html"):
        assert (tmp_path / "out" / name).stat().st_size > 0
    with open(tmp_path / "out" / "result.json") as f:
        assert json.load(f)["trace_hash"] == result.trace_hash


def test_compare_draws_builtin_and_python_planners(tmp_path):
    out = tmp_path / "cmp" / "compare.svg"
    metrics = centibug.compare(scenario("long_wall"),
                               ["mcsb", ("straight (Python)", StraightToGoal())], out)
    assert metrics["mcsb"]["outcome"] == "reached"
    assert metrics["straight (Python)"]["outcome"] == "collision"
    svg = out.read_text()
    assert svg.startswith("<?xml") or svg.startswith("<svg")
    assert "straight (Python)" in svg and "mcsb" in svg


def test_a_python_planner_that_raises_ends_its_run_with_outcome_error():
    class Breaks(centibug.Planner):
        def __init__(self):
            self.steps = 0

        def step(self, observation):
            self.steps += 1
            if self.steps > 3:
                raise RuntimeError("deliberate failure at step 4")
            return centibug.Decision.forward(0.01)

    result = centibug.run(scenario("open_field"), planner=Breaks())
    assert result.outcome == "error"
    assert "deliberate failure at step 4" in result.reason
    assert centibug.PlannerStatus.error != centibug.PlannerStatus.stuck


def test_a_trailer_train_cuts_the_corner_a_follow_the_leader_chain_keeps():
    """The same turn and drive through the bindings under both kinematics: the trailer's tail
    leaves the head's path (by several cm after a 90 degree turn), the leader's does not."""
    text = ("task: {start: {x: 0, y: 0, heading_deg: 90}, goal: [3, 3]}\n"
            "robot:\n  kinematics: %s\n")
    worst = {}
    for kinematics in ("follow_the_leader", "trailer"):
        env = centibug.Env(centibug.parse_scenario(text % kinematics, kinematics + ".yaml", "."))
        observation, _ = env.reset()
        while observation["rakes"][0, 2] > 1e-9:
            observation, *_ = env.step(centibug.Decision.turn(-np.pi / 2))
        cut = 0.0
        for _ in range(60):
            observation, _, terminated, truncated, _ = env.step(centibug.Decision.forward(1.0))
            assert not terminated and not truncated
            assert not observation["reverse_jackknifed"]
            for x, y, _ in observation["rakes"][1:]:
                # Distance to the head's path: up the y axis to the origin, then along +x.
                to_in = abs(x) if y <= 0 else math.hypot(x, y)
                to_out = abs(y) if x >= 0 else math.hypot(x, y)
                cut = max(cut, min(to_in, to_out))
        worst[kinematics] = cut
    assert worst["follow_the_leader"] < 1e-6
    assert 0.05 < worst["trailer"] < 0.1
