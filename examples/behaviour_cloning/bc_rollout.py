#!/usr/bin/env python3
"""Behaviour cloning on a recorded dataset, rolled out through hebbsim.Env.

    build/bin/hebbsim run configs/condition1.yaml --seed 1 --record out/c1/demos.h5 --out out/c1
    PYTHONPATH=build/python python3 examples/behaviour_cloning/bc_rollout.py out/c1/demos.h5

Trains BC (hebbsim.bc) on the samples the run's network learned from (the dataset's filter
key `learned`), with the network's inputs (encoders and pixels at 0, 1.5 and 3 s), then
rebuilds the run's environment from the dataset's env_args, as robomimic does, and lets the
policy take over each test attempt where the network did.
"""
import argparse
import json

import h5py

import hebbsim
from hebbsim import bc

parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
parser.add_argument("demos", help="a dataset of `hebbsim run --record`")
parser.add_argument("--phase", help="the phase whose attempts are rolled out (default: the first test)")
parser.add_argument("--attempts", type=int, help="only the first N attempts of the phase")
parser.add_argument("--epochs", type=int, default=50, help="of 100 gradient steps each")
parser.add_argument("--seed", type=int, default=0, help="BC's initial weights and batches")
args = parser.parse_args()

data = bc.samples(args.demos)
print(f"{len(data['demos'])} demonstrations, {len(data['X'])} samples of {data['X'].shape[1]} inputs")
policy, training = bc.train(data, seed=args.seed, epochs=args.epochs)
print(f"trained: {training['gradient_steps']} gradient steps ({training['passes']:.0f} passes), "
      f"{training['cpu_s']:.1f} s of CPU, loss {training['losses'][0]:.4f} -> {training['losses'][-1]:.4f}")

with h5py.File(args.demos, "r") as f:
    env_meta = json.loads(f["data"].attrs["env_args"])
env = hebbsim.Env(**env_meta["env_kwargs"], phase=args.phase, delays=bc.DELAYS[1:], inputs=bc.INPUTS)
attempts = next(p["attempts"] for p in env.phases if p["name"] == env.phase)
outcomes = bc.rollout(env, policy, range(min(attempts, args.attempts or attempts)))
for o in outcomes:
    print(f"[{o['phase']} {o['attempt']}] {'success' if o['success'] else 'failure'} "
          f"({o['reason']}, {o['duration_s']:.1f} s)")
wins = sum(o["success"] for o in outcomes)
print(f"BC: {wins}/{len(outcomes)} in phase {env.phase} of {env_meta['env_name']} (seed {env.seed})")
