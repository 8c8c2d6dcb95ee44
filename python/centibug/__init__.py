"""centibug: sensor-based local path planning for multi-link (centipede) wheeled robots.

The C++ library (MCSB and the bug family, the simulator, the benchmark) for Python:

    import centibug
    scenario = centibug.load_scenario("scenarios/u_trap.yaml")
    result = centibug.run(scenario)                   # a whole run, as `centibug run`
    print(result.outcome, result.metrics["head_path_length_m"], result.trace["rakes"].shape)
    env = centibug.Env(scenario)                      # step by step, Gymnasium-shaped
    observation, info = env.reset()

Planners written in Python subclass centibug.Planner; register_planner() makes them known
by name to scenarios, run() and bench(). See docs/tutorial-own-planner.md.
"""
import csv
import io
import json
import os

from . import _core
from ._core import (  # noqa: F401  (the public surface)
    CommandType,
    Decision,
    InputError,
    Observation,
    PlannerStatus,
    Problem,
    Scenario,
    Simulation,
    default_scenario,
    planners,
)
from .env import Env  # noqa: F401

__all__ = [
    "CommandType", "Decision", "Env", "InputError", "Observation", "Planner", "PlannerStatus",
    "Problem", "RunResult", "Scenario", "Simulation", "bench", "compare", "default_scenario",
    "load_scenario", "parse_scenario", "planners", "register_planner", "run", "validate",
]


def _data_dir(data_dir):
    # As the CLI: an explicit folder, else CENTIBUG_DATA, else ../shared/data.
    if data_dir is not None:
        return os.fspath(data_dir)
    return os.environ.get("CENTIBUG_DATA")


def load_scenario(path, data_dir=None):
    """Reads and validates a scenario file. Raises InputError (file, line, field, message)."""
    return _core.load_scenario(os.fspath(path), _data_dir(data_dir))


def parse_scenario(text, source_name="<text>", base_dir=".", data_dir=None):
    """The same from YAML text; relative paths resolve against base_dir."""
    return _core.parse_scenario(text, source_name, os.fspath(base_dir), _data_dir(data_dir))


def validate(scenario, data_dir=None):
    """As `centibug validate`: loads (a path) and builds everything a run needs, or raises
    InputError. Returns the Scenario."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, data_dir)
    _core.validate(scenario)
    return scenario


# --- decisions ------------------------------------------------------------------------------

def _decision(command):
    return staticmethod(lambda amount: Decision(command, float(amount)))


Decision.forward = _decision(CommandType.forward)
Decision.forward.__doc__ = "Drive forward `amount` metres (v*dt of it per step)."
Decision.reverse = _decision(CommandType.reverse)
Decision.turn = _decision(CommandType.turn)
Decision.pan = _decision(CommandType.pan)
Decision.stop = staticmethod(lambda: Decision(CommandType.stop, 0.0))
Decision.stuck = staticmethod(
    lambda reason: Decision(CommandType.stop, 0.0, PlannerStatus.stuck, str(reason)))
Decision.unreachable = staticmethod(
    lambda reason: Decision(CommandType.stop, 0.0, PlannerStatus.unreachable, str(reason)))


class Planner:
    """Base class of planners written in Python. The simulator calls reset(problem) once per
    run and step(observation) once per step (every dt seconds); step returns a Decision,
    e.g. Decision.forward(0.5) or Decision.turn(-0.3). A planner sees only what a built-in one
    sees: the scan, its own poses and the goal (in problem)."""

    def reset(self, problem):
        self.problem = problem

    def step(self, observation):
        raise NotImplementedError("a centibug.Planner must implement step(observation)")


def register_planner(name, planner_class, params=None, summary="", citation="", replace=False):
    """Makes `planner_class` known as `name` to scenarios (planner.type), run() and bench().

    params: parameter specs, a list of dicts {name, default, min, max, unit, help}; each run
    calls planner_class(**resolved_params) with every declared parameter."""
    specs = list(params or [])
    _core.register_planner(name, lambda resolved: planner_class(**resolved), specs, summary,
                           citation, replace)


# --- runs -----------------------------------------------------------------------------------

class RunResult:
    """One finished run: outcome, reason, metrics (result.json's fields as a dict), trace
    (numpy arrays, one row per frame) and trace_hash (as the CLI's result.json)."""

    def __init__(self, simulation):
        self._simulation = simulation
        self.outcome = simulation.outcome
        self.reason = simulation.reason
        self.metrics = json.loads(simulation.metrics_json())
        self.trace = simulation.trace_arrays()
        self.trace_hash = simulation.trace_hash()

    def write(self, out_dir):
        """result.json, trace.csv, snapshots.svg and player.html, as `centibug run --out`."""
        os.makedirs(out_dir, exist_ok=True)
        self._simulation.write_outputs(os.fspath(out_dir))

    def __repr__(self):
        return "<centibug.RunResult %s: %s>" % (self.outcome, self.reason)


def run(scenario, planner=None, params=None, seed=None):
    """Runs `scenario` to its outcome. planner: None (the scenario's own), a registered or
    built-in name (with params), or a Planner object. seed replaces sim.seed."""
    if isinstance(scenario, (str, os.PathLike)):
        scenario = load_scenario(scenario)
    simulation = Simulation(scenario, planner, dict(params or {}), seed)
    simulation.reset()
    simulation.run_to_end()
    return RunResult(simulation)


def compare(scenario, planners, out):
    """As `centibug compare`: runs every planner on the scenario and writes the paths overlaid
    (with the optimal reference dashed) to the SVG file `out`. planners: names, Planner
    objects, or (label, name or object) pairs. Returns {label: metrics dict}."""
    entries = []
    for item in planners:
        if isinstance(item, tuple):
            entries.append(item)
        elif isinstance(item, str):
            entries.append((item, item))
        else:
            entries.append((type(item).__name__, item))
    svg, metrics = _core.compare_svg(scenario, entries)
    folder = os.path.dirname(os.fspath(out))
    if folder:
        os.makedirs(folder, exist_ok=True)
    with open(out, "w") as f:
        f.write(svg)
    return {label: json.loads(text) for label, text in metrics}


def bench(suite, jobs=1, data_dir=None, out=None, plots=True):
    """Runs a suite file as `centibug bench` does and returns its rows (dicts keyed by the
    runs.csv columns). With out: writes runs.csv, summary.md, skipped.csv and (plots) the
    SVG plots there, with the same plotting module the CLI uses."""
    table = _core.bench_rows(os.fspath(suite), int(jobs), _data_dir(data_dir))
    rows = list(csv.DictReader(io.StringIO(table["csv"])))
    if out is not None:
        os.makedirs(out, exist_ok=True)
        for name, key in (("runs.csv", "csv"), ("summary.md", "summary_md"),
                          ("skipped.csv", "skipped_csv")):
            with open(os.path.join(out, name), "w", newline="") as f:
                f.write(table[key])
        if plots:
            from . import plots as plotting
            plotting.plot_runs(rows, out)
    return rows
