"""A step-wise environment in the shape Gymnasium users know, without depending on it:

    env = centibug.Env(scenario)               # the scenario's planner decides by default
    observation, info = env.reset(seed=3)
    while True:
        observation, reward, terminated, truncated, info = env.step()   # or env.step(decision)
        if terminated or truncated:
            break

The observation is a dict of numpy arrays and numbers (what a planner sees); reward is
always 0.0 (centibug judges runs by their metrics, not a reward); terminated means the run
ended by itself (reached, collision, unreachable, stuck), truncated that it hit the time or
step limit; info holds time, step, outcome and reason.
"""
import numpy as np

from . import _core


def observation_dict(observation):
    """The observation as plain numbers and numpy arrays."""
    return {
        "time": observation.time,
        "rakes": observation.rakes,
        "ranges": observation.ranges,
        "own_body": observation.own_body,
        "angle_min": observation.angle_min,
        "angle_increment": observation.angle_increment,
        "range_max": observation.range_max,
        "sensor_pose": np.array(observation.sensor_pose),
        "sensor_pan": observation.sensor_pan,
        "allowed_turn_ccw": observation.allowed_turn_ccw,
        "allowed_turn_cw": observation.allowed_turn_cw,
        "reversible_distance": observation.reversible_distance,
        "reverse_jackknifed": observation.reverse_jackknifed,
    }


class Env:
    def __init__(self, scenario, planner=None, params=None):
        self.scenario = scenario
        self._planner = planner
        self._params = dict(params or {})
        self.simulation = None

    def reset(self, seed=None):
        self.simulation = _core.Simulation(self.scenario, self._planner, self._params, seed)
        self.simulation.reset()
        return self._observation(), self._info()

    def step(self, decision=None):
        """One step with `decision` (a centibug.Decision) or, when None, the planner's."""
        if self.simulation is None:
            raise RuntimeError("call reset() first")
        if self.simulation.done:
            raise RuntimeError("the run has ended; call reset()")
        self.simulation.step(decision)
        done = self.simulation.done
        truncated = done and self.simulation.outcome == "timeout"
        return self._observation(), 0.0, done and not truncated, truncated, self._info()

    def _observation(self):
        if self.simulation.done:
            return None
        return observation_dict(self.simulation.observation)

    def _info(self):
        return {
            "time": self.simulation.time,
            "step": self.simulation.steps,
            "outcome": self.simulation.outcome,
            "reason": self.simulation.reason,
        }
