"""`hebbsim bench python`'s Python side: EXPERIMENT ATTEMPTS [--set K=V ...] -> JSON
{steps, cpu_s}: hebbsim.Env over attempts 1 to ATTEMPTS - 1 of the first test phase, the
teacher's command given back as the action (the C++ side runs the same loop)."""
import argparse
import json
import time

import hebbsim

parser = argparse.ArgumentParser()
parser.add_argument("experiment")
parser.add_argument("attempts", type=int)
parser.add_argument("--set", action="append", default=[])
args = parser.parse_args()
env = hebbsim.Env(args.experiment, set=args.set)
steps, cpu0 = 0, 0.0
for i in range(args.attempts):  # attempt 0 warms up, untimed (as on the C++ side)
    if i == 1:
        steps, cpu0 = 0, time.thread_time()
    obs, info = env.reset(options={"attempt": i})
    steps += len(env._history)
    done = False
    while not done:
        before = len(env._history)
        obs, _, terminated, truncated, _ = env.step(obs["teacher.command"])
        steps += len(env._history) - before
        done = terminated or truncated
print(json.dumps({"steps": steps, "cpu_s": time.thread_time() - cpu0}))
