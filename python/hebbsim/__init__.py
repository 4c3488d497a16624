"""hebbsim from Python: run experiments, step them as a Gymnasium-style environment.

    import hebbsim
    result = hebbsim.run("configs/condition1.yaml", seed=3, out="out/c1")
    env = hebbsim.Env("configs/condition1.yaml", phase="test")
    obs, info = env.reset(seed=1000)            # the teacher acts until the phase's takeover
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Both drive hebbsim's own scheduler and plugins (the code of `hebbsim run`); in an Env the
experiment's networks give way to the policy that calls step(). Bad input raises
ConfigError (a ValueError) with the CLI's message, FILE:LINE:COL: error: ...
"""

import csv
import json
import os
import tempfile

import numpy as np

from . import _hebbsim
from .spaces import Box, Dict

ConfigError = _hebbsim.ConfigError
PluginError = _hebbsim.PluginError

__all__ = ["run", "Env", "Result", "ConfigError", "PluginError", "delayed", "delay_key", "register"]


def _sets(set):
    """{path: value} or ["path=value", ...] as --set arguments (values as YAML)."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={json.dumps(v) if not isinstance(v, str) else v}" for k, v in set.items()]
    return list(set)


def _column(values):
    """A CSV column as a NumPy array: numbers where every value is one (empty: NaN)."""
    try:
        return np.array([float(v) if v != "" else np.nan for v in values])
    except ValueError:
        return np.array(values)


class Result:
    """A finished run: its directory, summary.json and attempts.csv (a pandas DataFrame
    where pandas is installed, else a dict of NumPy arrays, one per column)."""

    def __init__(self, out):
        self.out = out
        with open(os.path.join(out, "summary.json")) as f:
            self.summary = json.load(f)
        path = os.path.join(out, "attempts.csv")
        try:
            import pandas

            self.attempts = pandas.read_csv(path)
        except ImportError:
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
            self.attempts = {k: _column([r[k] for r in rows]) for k in (rows[0] if rows else {})}

    def success_rate(self, phase):
        return next(p["success_rate"] for p in self.summary["phases"] if p["name"] == phase)

    def __repr__(self):
        phases = ", ".join(f"{p['name']} {p['successes']}/{p['attempts']}"
                           for p in self.summary["phases"])
        return f"Result({self.out!r}: {phases})"


def run(experiment, seed=None, set=None, out=None, record=None, record_learning=False,
        plugin_path=(), progress=False):
    """`hebbsim run EXPERIMENT --seed SEED --set ... --out OUT [--record FILE.h5]`: a Result.
    `set`: {"plugins.network.params.eta": 0.004} or ["path=value", ...]."""
    sets = _sets(set)
    if out is None:
        out = os.path.join("out", _hebbsim.experiment_name(os.fspath(experiment), sets))
    _hebbsim.run(os.fspath(experiment), seed, sets, list(plugin_path), os.fspath(out), progress,
                 os.fspath(record) if record else "", record_learning)
    return Result(os.fspath(out))


def delay_key(signal, delay_s):
    """The observation key of `signal` `delay_s` seconds ago: 'encoders@1.5s'."""
    return f"{signal}@{delay_s:g}s"


def delayed(series, delay_s, rate_hz):
    """`series` (samples x channels, one attempt) as it was `delay_s` seconds earlier, the
    way the networks see their inputs: until the delay has elapsed in the attempt, its first
    sample stands in for the missing past."""
    steps = int(round(delay_s * rate_hz))
    if abs(steps - delay_s * rate_hz) > 1e-9:
        raise ValueError(f"a delay of {delay_s} s is not a whole number of steps at {rate_hz} Hz")
    series = np.asarray(series)
    index = np.maximum(np.arange(len(series)) - steps, 0)
    return series[index]


class Env:
    """One phase of an experiment as a Gymnasium environment (its API, without requiring
    Gymnasium). An episode is one attempt of the phase: reset() begins it and lets the
    experiment's teacher act until the takeover time (the phase's `takeover_s`, or
    `takeover_s=`; 0 when the phase has none), exactly as in a test attempt of a run, then
    step() gives the arm's joint velocities (deg/s, the teacher's channels and Table II
    limits) at every control tick until the task decides (terminated, info["success"]) or
    the phase's time limit passes (truncated).

    Observations: every signal on the bus by name, as a network reads it (encoders,
    pixels, task.hypotheses, teacher.command, ...), plus each of `inputs` (default: every
    signal) at each of `delays` (seconds; `delay_key`), plus `camera` images when given.
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, experiment=None, *, config=None, seed=None, set=None, phase=None,
                 takeover_s=None, delays=(), inputs=None, camera=None, render_mode=None,
                 plugin_path=()):
        if (experiment is None) == (config is None):
            raise ValueError("give either experiment (a file) or config (its YAML text)")
        self._dir = tempfile.TemporaryDirectory(prefix="hebbsim_env_")
        if config is not None:  # the text of a resolved experiment (a dataset's env_kwargs)
            experiment = os.path.join(self._dir.name, "experiment.yaml")
            with open(experiment, "w") as f:
                f.write(config)
        self._args = (os.fspath(experiment), _sets(set), list(plugin_path))
        self._seed = seed
        self._sim = self._simulation(seed)
        self.config = self._sim.config
        self.phases = self._sim.phases()
        names = [p["name"] for p in self.phases]
        if phase is None:  # the first phase that tests, else the last
            phase = next((p["name"] for p in self.phases if not p["learn"] and p["attempts"]),
                         names[-1])
        if phase not in names:
            raise ValueError(f"no phase '{phase}' in experiment '{self._sim.name}' "
                             f"(phases: {', '.join(names)})")
        self.phase = phase
        self.takeover_s = takeover_s
        self.rate_hz = self._sim.control_hz
        self.delays = [float(d) for d in delays if d]
        for d in self.delays:
            delayed(np.zeros((1, 1)), d, self.rate_hz)  # a whole number of steps, or raise
        self.camera = camera
        self.render_mode = render_mode
        channels = self._sim.channels()
        self.inputs = list(channels) if inputs is None else list(inputs)
        for s in self.inputs:
            if s not in channels:
                raise ValueError(f"no signal '{s}' (signals: {', '.join(channels)})")
        self.channels = channels
        self.action_space = Box(
            low=[c["min"] for c in channels["teacher.command"]],
            high=[c["max"] for c in channels["teacher.command"]])
        spaces = {}
        for name, chans in channels.items():
            space = Box(low=[c["min"] for c in chans], high=[c["max"] for c in chans])
            spaces[name] = space
            if name in self.inputs:
                for d in self.delays:
                    spaces[delay_key(name, d)] = space
        if camera is not None:
            shape = self._sim.render(camera).shape
            spaces[camera] = Box(low=0, high=255, shape=shape, dtype=np.uint8)
        self.observation_space = Dict(spaces)
        self._next = 0  # the next attempt of the phase reset() begins
        self._number = -1  # the run's attempt under way (or last)
        self._history = []
        self._ended = True

    def _simulation(self, seed):
        experiment, sets, plugin_path = self._args
        return _hebbsim.Simulation(experiment, seed, sets, plugin_path, self._dir.name)

    @property
    def unwrapped(self):
        return self

    @property
    def name(self):
        return self._sim.name

    @property
    def seed(self):
        return self._sim.seed

    def _phase(self, name):
        return next(i for i, p in enumerate(self.phases) if p["name"] == name)

    def reset(self, *, seed=None, options=None):
        """Begins an attempt of the phase: the next one, or options["attempt"] (its index in
        the phase). `seed`: the experiment's master seed from now on (the same seed and
        attempt give the same start: cube, target, the teacher's demonstration)."""
        options = options or {}
        index = options.get("attempt", self._next)
        phase = options.get("phase", self.phase)
        takeover = options.get("takeover_s", self.takeover_s)
        return self._begin(self._phase(phase), index, takeover, seed)

    def _begin(self, phase, index, takeover, seed=None):
        spec = self.phases[phase]
        if not 0 <= index < spec["attempts"]:
            raise IndexError(f"phase '{spec['name']}' has {spec['attempts']} attempts, not "
                             f"{index + 1} (set phases.{spec['name']}.attempts)")
        if takeover is None:
            takeover = spec["takeover_s"] if spec["takeover_s"] is not None else 0.0
        number = sum(p["attempts"] for p in self.phases[:phase]) + index
        if (seed is not None and seed != self._sim.seed) or number <= self._number:
            # A new seed, or an attempt this simulation has passed: start it again.
            self._sim = self._simulation(self._seed if seed is None else seed)
            self._seed = self._sim.seed
        self._sim.begin_attempt(phase, index, takeover)
        self._number = number
        self._next = index + 1
        self._history = []
        self._ended = False
        self._takeover = takeover
        self._last = None
        # The teacher acts (whatever the command) until the policy may.
        while True:
            if not self._advance(None):
                break
            if self._sim.attempt()["time_s"] + 1e-9 >= takeover:
                break
        return self._obs(), self._info()

    def _advance(self, action):
        alive = self._sim.advance([] if action is None else [float(a) for a in action])
        if alive:
            self._history.append(self._sim.signals())
            if self._sim.ending():  # the attempt's last inputs: end it
                alive = self._sim.advance([])
        if not alive:
            self._ended = True
            self._end = self._sim.attempt_end()
        return alive

    def _obs(self):
        if not self._history:
            return {}
        now = dict(self._history[-1])
        i = len(self._history) - 1
        for d in self.delays:
            back = self._history[max(i - int(round(d * self.rate_hz)), 0)]
            for s in self.inputs:
                now[delay_key(s, d)] = back[s]
        if self.camera is not None:
            now[self.camera] = self._sim.render(self.camera)
        self._last = now
        return now

    def _info(self):
        a = self._sim.attempt()
        info = {"phase": a["phase"], "attempt": a["index"], "number": a["number"],
                "time_s": a["time_s"], "takeover_s": self._takeover}
        if self._ended:
            info.update(self._end)
        return info

    def step(self, action):
        """One control period (1 / control_hz) with `action` as the robot's command."""
        if self._ended:
            raise RuntimeError("the attempt has ended: call reset()")
        action = np.asarray(action, dtype=float).reshape(-1)
        if action.shape != self.action_space.shape:
            raise ValueError(f"an action has {self.action_space.shape[0]} joint velocities "
                             f"(deg/s), not {action.shape[0]}")
        before = len(self._history)
        alive = self._advance(action)
        obs = self._obs() if len(self._history) > before else self._last
        info = self._info()
        if alive:
            return obs, 0.0, False, False, info
        success = bool(self._end["success"])
        truncated = self._end["reason"] == "time limit"
        return obs, float(success), not truncated, truncated, info

    def get_state(self):
        """The run's state now (a dataset's `states` row): attempt, time, the world."""
        return {"states": self._sim.state()}

    def state_names(self):
        return self._sim.state_names()

    def reset_to(self, state):
        """robomimic's reset_to: back to a dataset's state (`states` row, or {"states": row}).
        The run begins that attempt and the teacher acts up to the state's time, where the
        policy takes over; the world must then be in that state exactly (a state reached
        while the robot acted in the recorded run cannot be reached so: ValueError)."""
        row = np.asarray(state["states"] if isinstance(state, dict) else state, dtype=float)
        number, time_s = int(row[0]), float(row[1])
        for phase, p in enumerate(self.phases):
            if number < p["attempts"]:
                break
            number -= p["attempts"]
        else:
            raise ValueError(f"attempt {int(row[0])} is beyond the experiment's phases")
        obs, info = self._begin(phase, number, time_s)
        now = self._sim.state()
        if now.shape != row.shape or not np.array_equal(now, row):
            differ = [n for n, a, b in zip(self.state_names(), now, row) if a != b]
            raise ValueError(f"the run does not come back to this state: at {time_s} s of "
                             f"attempt {int(row[0])}, {', '.join(differ[:4]) or 'its size'} "
                             "differ (was it reached while the robot acted?)")
        return obs

    def render(self):
        """The camera's image (H x W x 3 uint8): `camera`, or the scene's first."""
        return self._sim.render(self.camera or self._sim.cameras()[0])

    def close(self):
        self._sim = None
        self._dir.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def register(env_id="hebbsim/Env-v0"):
    """Registers Env with Gymnasium (or gym) under `env_id` when one is importable; returns
    the id, or None. `gymnasium.make(env_id, experiment=..., phase=...)` then builds it."""
    for name in ("gymnasium", "gym"):
        try:
            gym = __import__(name)
        except ImportError:
            continue
        if env_id not in gym.envs.registry:
            gym.register(id=env_id, entry_point="hebbsim:Env")
        return env_id
    return None


register()
