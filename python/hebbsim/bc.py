"""Behaviour cloning (BC) on a hebbsim dataset, with robomimic's BC as the reference
(robomimic/config/bc_config.py and base_config.py): a deterministic MLP policy of two
hidden ReLU layers, Adam at a learning rate of 1e-4 without decay or weight decay, the L2
loss on the action, batches of 100 drawn from all samples at once, "epochs" of 100
gradient steps. Where this differs from robomimic's defaults (docs/baselines.md):

- hidden layers of 512 units, not 1024: a gradient step of (1024, 1024) costs 25 ms on one
  core of the 2-core machine (Debian's torch over OpenBLAS), of (512, 512) 2.7 ms;

- inputs: the paper's network's own (`encoders` and `pixels` at delays 0, 1.5 and 3 s:
  hebbsim.delayed, the same first-sample rule), each channel scaled from its declared
  range [min, max] to [-1, 1] (robomimic leaves low-dim observations as they are; hebbsim's
  pixel counts reach the thousands);
- actions: scaled from the joints' limits (Table II) to [-1, 1], as robomimic's datasets
  hold them, and the network's output squashed by tanh into that range;
- epochs: `epochs` (50 by default, not 2000), since one pass over 40 demonstrations is
  about 100 gradient steps and the loss has settled long before (docs/baselines.md);
- one CPU thread (torch.set_num_threads(1)): the same seed trains the same weights.

Needs PyTorch (Debian's python3-torch); the rest of hebbsim does not.
"""

import time

import h5py
import numpy as np
import torch

from . import delay_key, delayed

INPUTS = ("encoders", "pixels")
DELAYS = (0.0, 1.5, 3.0)


def _ranges(channels):
    low = np.array([c["min"] for c in channels], dtype=float)
    high = np.array([c["max"] for c in channels], dtype=float)
    return low, np.where(high > low, high, low + 1)


def samples(paths, filter_key="learned", inputs=INPUTS, delays=DELAYS):
    """The samples a network learned from (per-sample `learned`, in the demos of the filter
    key) of one or more datasets, as BC reads them: inputs X (samples x features: each input
    at each delay), executed actions Y (deg/s), and what was read."""
    import json

    xs, ys, used = [], [], []
    for path in [paths] if isinstance(paths, str) else paths:
        with h5py.File(path, "r") as f:
            rate = None
            demos = [e.decode("utf-8") for e in f[f"mask/{filter_key}"][:]]
            for name in demos:
                demo = f["data"][name]
                if rate is None:
                    t = demo["time"][()]
                    rate = 1 / (t[1] - t[0]) if len(t) > 1 else 20.0
                keep = demo["learned"][()].astype(bool)
                columns = []
                for s in inputs:
                    series = demo["obs"][s][()]
                    for d in delays:
                        columns.append(delayed(series, d, round(rate)) if d else series)
                xs.append(np.concatenate(columns, axis=1)[keep])
                ys.append(demo["actions"][()][keep])
                used.append((path, name, int(keep.sum())))
            first = f["data"][demos[0]]
            ranges = [_ranges(json.loads(first["obs"][s].attrs["channels"])) for s in inputs]
            action_channels = json.loads(first["obs/teacher.command"].attrs["channels"])
    low = np.concatenate([r[0] for r in ranges for _ in delays])
    high = np.concatenate([r[1] for r in ranges for _ in delays])
    return {"X": np.concatenate(xs), "Y": np.concatenate(ys), "demos": used,
            "input_range": (low, high), "action_range": _ranges(action_channels),
            "inputs": list(inputs), "delays": list(delays)}


def _scale(x, low, high):
    return 2 * (x - low) / (high - low) - 1


class Policy:
    """A trained MLP: act(obs) from an Env observation (its delayed keys included)."""

    def __init__(self, model, data):
        self.model = model
        self.inputs, self.delays = data["inputs"], data["delays"]
        self.input_range, self.action_range = data["input_range"], data["action_range"]

    def features(self, obs):
        return np.concatenate([obs[delay_key(s, d) if d else s]
                               for s in self.inputs for d in self.delays])

    def act(self, obs):
        x = torch.as_tensor(_scale(self.features(obs), *self.input_range), dtype=torch.float32)
        with torch.no_grad():
            a = self.model(x[None])[0].numpy().astype(float)
        low, high = self.action_range
        return low + (a + 1) * (high - low) / 2


def train(data, seed=0, epochs=50, steps_per_epoch=100, batch_size=100, lr=1e-4,
          hidden=(512, 512)):
    """A Policy and what training took: seconds, gradient steps, passes over the data,
    the loss per epoch."""
    torch.set_num_threads(1)
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    x = torch.as_tensor(_scale(data["X"], *data["input_range"]), dtype=torch.float32)
    y = torch.as_tensor(_scale(data["Y"], *data["action_range"]), dtype=torch.float32)
    layers, width = [], x.shape[1]
    for h in hidden:
        layers += [torch.nn.Linear(width, h), torch.nn.ReLU()]
        width = h
    layers += [torch.nn.Linear(width, y.shape[1]), torch.nn.Tanh()]
    model = torch.nn.Sequential(*layers)
    optimiser = torch.optim.Adam(model.parameters(), lr=lr)
    start, losses = time.process_time(), []
    for _ in range(epochs):
        total = 0.0
        for _ in range(steps_per_epoch):
            batch = torch.as_tensor(rng.integers(0, len(x), batch_size))
            loss = torch.nn.functional.mse_loss(model(x[batch]), y[batch])
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            total += loss.item()
        losses.append(total / steps_per_epoch)
    model.eval()
    steps = epochs * steps_per_epoch
    return Policy(model, data), {"cpu_s": time.process_time() - start, "gradient_steps": steps,
                                 "passes": steps * batch_size / len(x), "samples": len(x),
                                 "losses": losses}


def rollout(env, policy, attempts):
    """Each attempt index of env's phase: the teacher up to the takeover, then the policy.
    One dict per attempt: success, reason, duration_s (and the attempt's info)."""
    outcomes = []
    for i in attempts:
        obs, info = env.reset(options={"attempt": i})
        done = info.get("reason") is not None
        while not done:
            obs, _, terminated, truncated, info = env.step(policy.act(obs))
            done = terminated or truncated
        outcomes.append(info)
    return outcomes
