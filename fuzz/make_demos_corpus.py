#!/usr/bin/python3
# Seeds for fuzz_demos: a small dataset hebbsim recorded (SOURCE) and variants of it, each
# one of the hostile classes the reader refuses or must survive (h5py, python3-h5py).
#   fuzz/make_demos_corpus.py SOURCE.h5 fuzz/corpus/demos
# SOURCE: hebbsim run tests/tables/experiments/good.yaml --set phases.train.attempts=2
#   --record-learning --record SOURCE.h5 --out DIR (with --plugin-path BUILD/test_plugins)
import os
import shutil
import sys

import h5py
import numpy as np

source, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)


def variant(name, change):
    path = os.path.join(out, name)
    shutil.copy(source, path)
    with h5py.File(path, "r+") as f:
        change(f)


shutil.copy(source, os.path.join(out, "recorded"))
variant("total_negative", lambda f: f["data"].attrs.__setitem__("total", -1))
variant("total_nan", lambda f: f["data"].attrs.__setitem__("total", np.nan))
variant("total_huge_double", lambda f: f["data"].attrs.__setitem__("total", -1.8e308))
variant("total_as_array", lambda f: f["data"].attrs.__setitem__("total", np.arange(1000)))
variant("phase_as_array", lambda f: f["data/demo_0"].attrs.__setitem__("phase", np.array([b"a"] * 64)))
variant("number_as_text", lambda f: f["data/demo_0"].attrs.__setitem__("number", "zero"))


def nan_time(f):
    t = f["data/demo_0/time"]
    v = t[...]
    v[1] = np.nan
    t[...] = v


variant("time_nan", nan_time)


def declared_huge(f):
    del f["data/demo_0/obs/arm.command"]
    f["data/demo_0/obs"].create_dataset("arm.command", shape=(2**31, 8), dtype="f8")  # not written


variant("declares_2gib", declared_huge)


def external_link(f):
    del f["data/demo_0/time"]
    f["data/demo_0/time"] = h5py.ExternalLink("/tmp/fifo_or_anything.h5", "/t")


variant("external_link", external_link)


def soft_link(f):
    f["data/demo_0/obs/loop"] = h5py.SoftLink("/data/demo_0/obs")


variant("soft_link", soft_link)


def virtual(f):
    del f["data/demo_0/time"]
    layout = h5py.VirtualLayout(shape=(4,), dtype="f8")
    layout[:] = h5py.VirtualSource("/tmp/other.h5", "t", shape=(4,))
    f["data/demo_0"].create_virtual_dataset("time", layout)


variant("virtual_dataset", virtual)


def external_storage(f):
    n = f["data/demo_0/time"].shape[0]
    del f["data/demo_0/time"]
    f["data/demo_0"].create_dataset("time", shape=(n,), dtype="f8", external=[("/tmp/raw.bin", 0, 8 * n)])


variant("external_storage", external_storage)


def compressed(f):
    obs = f["data/demo_0/obs"]
    for name in list(obs):
        v = obs[name][...]
        del obs[name]
        obs.create_dataset(name, data=v, compression="gzip", shuffle=True)


variant("gzip_obs", compressed)


def wrong_shape(f):
    obs = f["data/demo_0/obs"]
    name = list(obs)[0]
    v = obs[name][...]
    del obs[name]
    obs.create_dataset(name, data=v[:-1])


variant("obs_short", wrong_shape)

# Written by another tool from scratch: robomimic's keys, no hebbsim fingerprint.
with h5py.File(os.path.join(out, "h5py_written"), "w") as f:
    d = f.create_group("data")
    d.attrs["format"] = "hebbsim.demos/2"
    d.attrs["total"] = 3  # samples
    d.attrs["num_demos"] = 1
    g = d.create_group("demo_0")
    for k, v in {"number": 0, "phase": "train", "success": True, "reason": "made by hand",
                 "robot_from_s": -1.0, "stopped_at_s": -1.0, "num_samples": 3}.items():
        g.attrs[k] = v
    g["time"] = np.array([0.05, 0.1, 0.15])
    g.create_group("obs")["encoders"] = np.zeros((3, 8))
    f.create_group("mask")["train"] = np.array([b"demo_0"])
