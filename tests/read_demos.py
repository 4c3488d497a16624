# Reads a hebbsim demonstrations dataset with h5py, as a robomimic user would, and checks
# its layout: python3 read_demos.py demos.h5 EXPECTED_DEMOS
import json
import sys

import h5py

path, expected = sys.argv[1], int(sys.argv[2])
with h5py.File(path, "r") as f:
    data = f["data"]
    assert data.attrs["format"] == "hebbsim.demos/2", data.attrs["format"]
    assert data.attrs["num_demos"] == expected, (data.attrs["num_demos"], expected)
    samples = sum(data[f"demo_{k}"].attrs["num_samples"] for k in range(expected))
    assert data.attrs["total"] == samples, (data.attrs["total"], samples)
    env = json.loads(data.attrs["env_args"])
    assert env["env_name"] and env["type"] == 2 and "config" in env["env_kwargs"]
    for k in range(expected):
        demo = data[f"demo_{k}"]
        t = demo.attrs["num_samples"]
        assert demo["time"].shape == (t,)
        assert demo["actions"].shape == (t, 6), demo["actions"].shape
        assert demo["dones"][-1] == 1
        assert demo["rewards"][-1] == demo.attrs["success"]
        for signal in ("encoders", "pixels", "teacher.command", "control.actor", "task.hypotheses"):
            obs = demo["obs"][signal]
            channels = json.loads(obs.attrs["channels"])
            assert obs.shape == (t, len(channels)), (signal, obs.shape, len(channels))
        assert demo["obs"]["encoders"].shape[1] == 8 and demo["obs"]["pixels"].shape[1] == 54
    print(f"{path}: {expected} demos, {data['demo_0'].attrs['num_samples']} samples in the first")
