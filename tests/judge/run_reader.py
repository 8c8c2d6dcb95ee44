"""Reading one run for the body judge: trace.csv and result.json of `centibug run --out DIR`
(docs/outputs.md) and the robot's dimensions from the scenario YAML (docs/scenario-format.md).

This is deliberately its own reader, sharing nothing with centibug's loader: it reads only
the keys it needs (with the defaults of docs/robot.md when a key is absent) and rejects what it
cannot trust with `JudgeInputError("file:line: field: message")`.
"""
import csv
import json
import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
import yaml

# docs/robot.md, "Defaults and the Tamiya 70230".
DEFAULT_RAKES = 6
DEFAULT_FRONT = 0.025
DEFAULT_REAR = 0.025
DEFAULT_WIDTH = 0.06
DEFAULT_HITCH = 0.065
DEFAULT_TURN_RATE_DEG = math.degrees(1.0)
DEFAULT_SPEED = 0.2
DEFAULT_JOINT_DEG = 90.0   # as ChainDef::max_joint_angle = pi / 2 when the key is absent
MAX_JOINT_DEG = 90.0       # the largest limit the loader accepts
DEFAULT_DT = 0.05
# robot.kinematics: the first is the loader's default (the paper's model, absent key).
KINEMATICS = ("follow_the_leader", "trailer")
# Column names a trace may give the sensor pan under (trace.csv has none today).
PAN_COLUMNS = ("sensor_pan", "pan", "pan_rad")
# The trace's `command` column: what the planner commanded in the row's step (docs/outputs.md,
# CommandName in src/output/render_common.cc). Only `reverse` backs the head.
COMMANDS = ("stop", "turn", "forward", "reverse", "pan")


class JudgeInputError(Exception):
    """Input the judge cannot read: the message names the file, the line and the field."""

    def __init__(self, path, line, field, message):
        where = "%s:%d" % (path, line) if line else str(path)
        super().__init__("%s: %s: %s" % (where, field, message) if field else
                         "%s: %s" % (where, message))


@dataclass
class Body:
    """What the judge needs of the robot (SI units, radians)."""
    rakes: int
    front: float
    rear: float
    width: float
    hitch_spacing: float
    speed: float             # m/s, the head's (v; a step moves it at most v * dt)
    turn_rate: float         # rad/s, for head turns and sensor pans
    max_joint_angle: float   # rad
    dt: float                # s, one step
    kinematics: str = KINEMATICS[0]   # one of KINEMATICS

    @property
    def axle_to_centre(self):
        """AC = |F - R| / 2: the head's centre circles the axle by this radius as it turns."""
        return 0.5 * abs(self.front - self.rear)

    @property
    def half_length(self):
        return 0.5 * (self.front + self.rear)

    @property
    def half_width(self):
        return 0.5 * self.width


@dataclass
class Run:
    """One run: frames k = 0..F-1 after each step, plus the initial pose before step 0."""
    folder: str
    body: Body
    steps: np.ndarray          # (F,) int
    times: np.ndarray          # (F,) s
    poses: np.ndarray          # (F, N, 3): x, y, heading per rake
    initial: np.ndarray        # (N, 3)
    pan: Optional[np.ndarray]  # (F,) rad, when the trace has a pan column
    result: dict               # result.json
    commands: Optional[np.ndarray] = None   # (F,) str, one of COMMANDS (the row's own step)


# --- scenario YAML ------------------------------------------------------------------------

def _line(node):
    return node.start_mark.line + 1


def _mapping(node, path, field):
    if not isinstance(node, yaml.MappingNode):
        raise JudgeInputError(path, _line(node), field, "expected a mapping")
    out = {}
    for key, value in node.value:
        out[key.value] = value
    return out


def _number(node, path, field, low, high, low_open=True):
    if not isinstance(node, yaml.ScalarNode) or node.tag.endswith(":bool") or node.style:
        # node.style is '"' or "'" for a quoted scalar: a string, not a number.
        raise JudgeInputError(path, _line(node), field, "expected a number")
    try:
        value = float(node.value)
    except ValueError:
        raise JudgeInputError(path, _line(node), field,
                              "expected a number, got '%s'" % node.value[:40]) from None
    if not math.isfinite(value) or value < low or (low_open and value == low) or value > high:
        raise JudgeInputError(path, _line(node), field, "must be in %s%g, %g], got %s" %
                              ("(" if low_open else "[", low, high, node.value))
    return value


def _get(mapping, key):
    return mapping.get(key)


def _choice(node, path, field, choices):
    """A plain (unquoted or quoted) string scalar that is one of `choices`."""
    if not isinstance(node, yaml.ScalarNode) or node.value not in choices:
        shown = node.value[:40] if isinstance(node, yaml.ScalarNode) else "a " + node.id
        raise JudgeInputError(path, _line(node), field, "expected one of %s, got '%s'" %
                              (", ".join(choices), shown))
    return node.value


def read_body(scenario_path):
    """The robot (robot.*) and sim.dt of a scenario file, defaults where keys are absent."""
    try:
        with open(scenario_path, encoding="utf-8") as f:
            root = yaml.compose(f)
    except OSError as e:
        raise JudgeInputError(scenario_path, 0, "", "cannot read: %s" % e.strerror) from None
    except yaml.YAMLError as e:
        line = e.problem_mark.line + 1 if getattr(e, "problem_mark", None) else 0
        raise JudgeInputError(scenario_path, line, "", "not YAML: %s" % e.problem) from None
    if root is None:
        raise JudgeInputError(scenario_path, 1, "", "empty file")
    top = _mapping(root, scenario_path, "<top level>")
    robot = _mapping(top["robot"], scenario_path, "robot") if "robot" in top else {}
    rake = _mapping(robot["rake"], scenario_path, "robot.rake") if "rake" in robot else {}
    sim = _mapping(top["sim"], scenario_path, "sim") if "sim" in top else {}

    def number(mapping, key, field, default, low, high):
        node = _get(mapping, key)
        return default if node is None else _number(node, scenario_path, field, low, high)

    rakes = DEFAULT_RAKES
    if "rakes" in robot:
        node = robot["rakes"]
        value = _number(node, scenario_path, "robot.rakes", 1, 200, low_open=False)
        if value != int(value) or "." in node.value:
            raise JudgeInputError(scenario_path, _line(node), "robot.rakes",
                                  "expected an integer, got '%s'" % node.value)
        rakes = int(value)
    return Body(
        rakes=rakes,
        front=number(rake, "front", "robot.rake.front", DEFAULT_FRONT, 0, 10),
        rear=number(rake, "rear", "robot.rake.rear", DEFAULT_REAR, 0, 10),
        width=number(rake, "width", "robot.rake.width", DEFAULT_WIDTH, 0, 10),
        hitch_spacing=number(robot, "hitch_spacing", "robot.hitch_spacing", DEFAULT_HITCH, 0, 10),
        speed=number(robot, "speed", "robot.speed", DEFAULT_SPEED, 0, 1000),
        turn_rate=math.radians(number(robot, "turn_rate_deg", "robot.turn_rate_deg",
                                      DEFAULT_TURN_RATE_DEG, 0, 36000)),
        # (0, 90] as the loader accepts it (docs/robot.md, "Why at most 90 degrees per
        # joint"): beyond 90 degrees a chain pulled from the front would push its followers.
        max_joint_angle=math.radians(number(robot, "max_joint_angle_deg",
                                            "robot.max_joint_angle_deg", DEFAULT_JOINT_DEG, 0,
                                            MAX_JOINT_DEG)),
        dt=number(sim, "dt", "sim.dt", DEFAULT_DT, 0, 0.25),
        kinematics=(_choice(robot["kinematics"], scenario_path, "robot.kinematics", KINEMATICS)
                    if "kinematics" in robot else KINEMATICS[0]),
    )


# --- result.json and trace.csv ------------------------------------------------------------

def read_result(path):
    try:
        with open(path, encoding="utf-8") as f:
            result = json.load(f)
    except OSError as e:
        raise JudgeInputError(path, 0, "", "cannot read: %s" % e.strerror) from None
    except json.JSONDecodeError as e:
        raise JudgeInputError(path, e.lineno, "", "not JSON: %s" % e.msg) from None
    for keys in (("task", "start"), ("task", "dt_s"), ("robot", "rakes"), ("robot", "turn_rate")):
        node = result
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                raise JudgeInputError(path, 0, ".".join(keys), "missing")
            node = node[key]
    start = result["task"]["start"]
    if not (isinstance(start, list) and len(start) == 3 and
            all(isinstance(v, (int, float)) and math.isfinite(v) for v in start)):
        raise JudgeInputError(path, 0, "task.start", "expected [x, y, heading]")
    return result


def read_trace(path):
    """(header, steps, times, poses (F, N, 3), pan or None, commands (F,) str) of a
    trace.csv."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise JudgeInputError(path, 0, "", "cannot read: %s" % e.strerror) from None
    except UnicodeDecodeError:
        raise JudgeInputError(path, 0, "", "not UTF-8 text") from None
    header = next(csv.reader(lines[:1]), [])
    if not header:
        raise JudgeInputError(path, 1, "", "empty file (no header)")
    rows = lines[1:]
    if not rows:
        raise JudgeInputError(path, 2, "", "no frames (a run has at least one step)")
    # trace.csv has no quoted fields (numbers and command names): a row is its commas.
    commas = len(header) - 1
    for k, row in enumerate(rows):
        if row.count(",") != commas:
            raise JudgeInputError(path, k + 2, "", "%d fields, the header has %d" %
                                  (row.count(",") + 1, len(header)))
    index = {name: i for i, name in enumerate(header)}
    for name in ("step", "time_s", "command", "x0", "y0", "heading0"):
        if name not in index:
            raise JudgeInputError(path, 1, name, "missing column")
    rakes = 0
    while "x%d" % rakes in index:
        for name in ("y%d" % rakes, "heading%d" % rakes):
            if name not in index:
                raise JudgeInputError(path, 1, name, "missing column")
        rakes += 1
    wanted = ["step", "time_s"] + ["%s%d" % (c, i) for i in range(rakes)
                                   for c in ("x", "y", "heading")]
    pan_name = next((name for name in PAN_COLUMNS if name in index), None)
    if pan_name:
        wanted.append(pan_name)
    table = _numeric_table(path, rows, [index[name] for name in wanted], wanted)
    steps = table[:, 0]
    if np.any(steps != np.round(steps)):
        raise JudgeInputError(path, 0, "step", "expected integers")
    steps = steps.astype(np.int64)
    bad = np.nonzero(np.diff(steps) <= 0)[0]
    if bad.size:
        raise JudgeInputError(path, int(bad[0]) + 3, "step", "steps must increase")
    poses = table[:, 2:2 + 3 * rakes].reshape(len(table), rakes, 3)
    pan = table[:, -1] if pan_name else None
    return header, steps, table[:, 1], poses, pan, _commands(path, rows, index["command"])


def _commands(path, rows, column):
    """The command of every data row; anything not in COMMANDS is an error at its line."""
    commands = np.array([row.split(",", column + 1)[column] for row in rows])
    bad = np.nonzero(~np.isin(commands, COMMANDS))[0]
    if bad.size:
        k = int(bad[0])
        raise JudgeInputError(path, k + 2, "command", "expected one of %s, got '%s'" %
                              (", ".join(COMMANDS), commands[k][:40]))
    return commands


def _numeric_table(path, rows, columns, names):
    """The given columns of every data row as floats (F, len(columns)). Fast path: numpy's C
    reader; any problem is then located (line, column) row by row."""
    try:
        table = np.loadtxt(rows, delimiter=",", usecols=columns, ndmin=2, dtype=float)
        if np.all(np.isfinite(table)):
            return table
    except ValueError:
        pass
    for k, row in enumerate(rows):
        cells = row.split(",")
        for column, name in zip(columns, names):
            try:
                ok = math.isfinite(float(cells[column]))
            except ValueError:
                ok = False
            if not ok:
                raise JudgeInputError(path, k + 2, name,
                                      "expected a finite number, got '%s'" % cells[column][:40])
    raise JudgeInputError(path, 0, "", "unreadable table")


def initial_pose(start, body):
    """The chain at the start: straight behind the head at hitch spacing (docs/robot.md)."""
    x, y, heading = start
    i = np.arange(body.rakes)
    return np.stack([x - i * body.hitch_spacing * math.cos(heading),
                     y - i * body.hitch_spacing * math.sin(heading),
                     np.full(body.rakes, float(heading))], axis=1)


def read_run(folder, scenario_path):
    """A run folder (trace.csv, result.json) with its scenario; checks that they agree."""
    import os
    body = read_body(scenario_path)
    result_path = os.path.join(folder, "result.json")
    trace_path = os.path.join(folder, "trace.csv")
    result = read_result(result_path)
    _, steps, times, poses, pan, commands = read_trace(trace_path)
    if poses.shape[1] != body.rakes:
        raise JudgeInputError(trace_path, 1, "x0..", "%d rakes, the scenario %s has %d" %
                              (poses.shape[1], scenario_path, body.rakes))
    if result["robot"]["rakes"] != body.rakes:
        raise JudgeInputError(result_path, 0, "robot.rakes", "%s, the scenario %s has %d" %
                              (result["robot"]["rakes"], scenario_path, body.rakes))
    # The scenario given must be the run's: dt and the turn rate as result.json has them.
    if abs(result["task"]["dt_s"] - body.dt) > 1e-12:
        raise JudgeInputError(result_path, 0, "task.dt_s", "%r, the scenario %s has sim.dt %r" %
                              (result["task"]["dt_s"], scenario_path, body.dt))
    if abs(result["robot"]["turn_rate"] - body.turn_rate) > 1e-9 * max(1.0, body.turn_rate):
        raise JudgeInputError(result_path, 0, "robot.turn_rate",
                              "%r rad/s, the scenario %s has %r" %
                              (result["robot"]["turn_rate"], scenario_path, body.turn_rate))
    return Run(folder=folder, body=body, steps=steps, times=times, poses=poses,
               initial=initial_pose(result["task"]["start"], body), pan=pan, result=result,
               commands=commands)
