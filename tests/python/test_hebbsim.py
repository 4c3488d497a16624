# The Python module: a dataset read as robomimic reads it, byte-identical recordings, a
# rollout from a dataset's states, the Env's API, and bad experiments as the CLI reports
# them. Run by ctest: python3 -m unittest (PYTHONPATH=build/python, see tests/CMakeLists.txt).
import csv
import json
import os
import subprocess
import tempfile
import time
import unittest

import h5py
import numpy as np

import hebbsim

SOURCE = os.environ["HEBBSIM_SOURCE_DIR"]
BINARY = os.environ["HEBBSIM_BINARY_DIR"]
TABLES = os.path.join(SOURCE, "tests", "tables")
CONDITION1 = os.path.join(SOURCE, "configs", "condition1.yaml")
# Condition 1, short: three demonstrations of 6 s at most, two test attempts.
SHORT = ["phases.train.attempts=3", "phases.train.time_limit_s=6", "phases.test.attempts=2",
         "phases.test.time_limit_s=6"]
# The signals the world shapes (the others are the network's, or say who acts).
SENSED = ["encoders", "pixels", "teacher.command", "task.goal", "task.hypotheses"]

_tmp = tempfile.TemporaryDirectory(prefix="hebbsim_python_test_")


def record(name, seed=3, sets=SHORT):
    out = os.path.join(_tmp.name, name)
    hebbsim.run(CONDITION1, seed=seed, set=sets, out=out, record=out + ".h5")
    return out + ".h5"


DEMOS = None


def setUpModule():
    global DEMOS
    # Learning lasts 6 s, the whole first demonstration: one success to learn from.
    DEMOS = record("demos", sets=SHORT[:1] + ["phases.train.time_limit_s=12"] + SHORT[2:])


class RobomimicConventions(unittest.TestCase):
    """The file read with h5py as robomimic's SequenceDataset, FileUtils and EnvUtils read it
    (robomimic/utils/dataset.py, file_utils.py, env_utils.py): their keys and defaults."""

    def test_sequence_dataset_loads_it(self):
        obs_keys = ("encoders", "pixels")
        dataset_keys = ("actions", "rewards", "dones")  # SequenceDataset's defaults
        # hdf5_use_swmr=True by default, libver="latest"
        with h5py.File(DEMOS, "r", swmr=True, libver="latest") as f:
            for filter_key in (None, "train", "valid", "learned"):
                if filter_key is None:
                    demos = list(f["data"].keys())
                else:
                    demos = [e.decode("utf-8") for e in np.array(f[f"mask/{filter_key}"][:])]
                demos = [demos[i] for i in np.argsort([int(e[5:]) for e in demos])]
                for ep in demos:
                    n = f[f"data/{ep}"].attrs["num_samples"]
                    self.assertGreaterEqual(n, 1)
                    for k in obs_keys:  # load_next_obs=True by default
                        obs = f[f"data/{ep}/obs/{k}"][()]
                        nxt = f[f"data/{ep}/next_obs/{k}"][()]
                        self.assertEqual(obs.shape[0], n)
                        np.testing.assert_array_equal(nxt[:-1], obs[1:])
                        np.testing.assert_array_equal(nxt[-1], obs[-1])
                    for k in dataset_keys:
                        self.assertIn(k, f[f"data/{ep}"], k)  # else robomimic loads zeros
                        self.assertEqual(f[f"data/{ep}/{k}"][()].astype("float32").shape[0], n)
            everything = list(f["data"].keys())
            self.assertEqual(f["data"].attrs["total"],
                             sum(f[f"data/{ep}"].attrs["num_samples"] for ep in everything))
            # get_shape_metadata_from_dataset: the first demo's actions and obs shapes.
            first = f["data/" + everything[0]]
            self.assertEqual(first["actions"].shape[1], 6)
            self.assertEqual(first["obs/encoders"].shape[1:], (8,))

    def test_masks_split_the_demonstrations(self):
        with h5py.File(DEMOS, "r") as f:
            mask = {k: [e.decode() for e in f["mask"][k][:]] for k in f["mask"]}
            learning = [d for d in f["data"] if f["data"][d].attrs["learn"]]
            self.assertEqual(sorted(mask["train"] + mask["valid"]), sorted(learning))
            learned = [d for d in learning if f["data"][d].attrs["success"]]
            self.assertEqual(mask["learned"], learned)
            self.assertTrue(learned, "the short run should hold a success to learn from")
            for d in f["data"]:
                demo = f["data"][d]
                teacher = demo["obs/control.actor"][:, 0] < 0.5
                expect = teacher & bool(demo.attrs["learn"]) & bool(demo.attrs["success"])
                np.testing.assert_array_equal(demo["learned"][()].astype(bool), expect)
                # The arm executes the teacher's command throughout a demonstration, the
                # network's from the takeover in a test attempt (not the teacher's).
                acts, teachers = demo["actions"][()], demo["actions_teacher"][()]
                robot = demo["time"][()] >= demo.attrs["robot_from_s"] - 1e-9
                if demo.attrs["learn"]:
                    np.testing.assert_array_equal(acts, teachers)
                else:
                    np.testing.assert_array_equal(acts[~robot], teachers[~robot])
                    self.assertFalse(np.array_equal(acts[robot], teachers[robot]))
                self.assertEqual(demo["actions"].attrs["unit"], "deg/s")

    def test_env_from_env_args(self):
        # FileUtils.get_env_metadata_from_dataset, then EnvUtils.create_env_from_metadata:
        # env_name, type (2: EnvType.GYM_TYPE) and the constructor's env_kwargs.
        with h5py.File(DEMOS, "r") as f:
            env_meta = json.loads(f["data"].attrs["env_args"])
        self.assertEqual(set(env_meta), {"env_name", "type", "env_kwargs"})
        self.assertEqual(env_meta["env_name"], "condition1")
        self.assertEqual(env_meta["type"], 2)
        env = hebbsim.Env(**env_meta["env_kwargs"])
        self.assertEqual(env.name, "condition1")
        self.assertEqual(env.seed, 3)
        obs, info = env.reset()
        self.assertEqual(info["phase"], "test")
        self.assertEqual(info["time_s"], 4.0)


class ByteIdentical(unittest.TestCase):
    def test_the_same_run_records_the_same_bytes(self):
        again = record("again")
        time.sleep(1.1)  # HDF5 would stamp objects to the second: these recordings differ in it
        first = record("first")
        with open(first, "rb") as a, open(again, "rb") as b:
            self.assertTrue(a.read() == b.read(), "two recordings of one run differ")
        names = []  # every file of the run, the plugins' figures/ too
        for folder, _, files in os.walk(first[:-3]):
            names += [os.path.relpath(os.path.join(folder, f), first[:-3]) for f in files]
        self.assertTrue(any(n.startswith("figures" + os.sep) for n in names), names)
        for name in names:
            if name == "timing.json":
                continue
            with open(os.path.join(first[:-3], name), "rb") as a, \
                    open(os.path.join(again[:-3], name), "rb") as b:
                self.assertTrue(a.read() == b.read(), name)


class RolloutFromStates(unittest.TestCase):
    """robomimic's playback: reset_to(states[0]), then every recorded action; the run goes
    through the recorded states, bit for bit, and ends as the recorded attempt did (test
    attempts too, where the network acted from 4 s: its executed commands replayed)."""

    def test_actions_replayed_from_the_first_state_give_the_states(self):
        with h5py.File(DEMOS, "r") as f:
            env = hebbsim.Env(**json.loads(f["data"].attrs["env_args"])["env_kwargs"])
            for name in f["data"]:
                demo = f["data"][name]
                states, actions = demo["states"][()], demo["actions"][()]
                obs = env.reset_to({"states": states[0]})
                for k in SENSED:
                    np.testing.assert_array_equal(obs[k], demo["obs"][k][0], err_msg=k)
                for t in range(len(actions)):
                    obs, reward, terminated, truncated, info = env.step(actions[t])
                    if t + 1 < len(actions):
                        np.testing.assert_array_equal(env.get_state()["states"], states[t + 1],
                                                      err_msg=f"{name} sample {t + 1}")
                        for k in SENSED:
                            np.testing.assert_array_equal(obs[k], demo["obs"][k][t + 1])
                    if terminated or truncated:
                        break
                # It ends with the recorded samples: at the last one, or just after it.
                self.assertTrue(terminated or truncated, name)
                self.assertGreaterEqual(t, len(actions) - 2, name)
                self.assertEqual(info["success"], bool(demo.attrs["success"]), name)
                self.assertEqual(info["reason"], demo.attrs["reason"], name)
                self.assertEqual(reward, float(demo.attrs["success"]))

    def test_a_state_the_teacher_reached_is_reached_again(self):
        with h5py.File(DEMOS, "r") as f:
            env = hebbsim.Env(**json.loads(f["data"].attrs["env_args"])["env_kwargs"])
            train = f["data/demo_1"]
            mid = train["states"][len(train["states"]) // 2]
            env.reset_to(mid)
            np.testing.assert_array_equal(env.get_state()["states"], mid)
            test = f["data/demo_3"]  # the network acted from 4 s: beyond that, unreachable
            with self.assertRaisesRegex(ValueError, "does not come back to this state"):
                env.reset_to(test["states"][-1])


class EnvApi(unittest.TestCase):
    def setUp(self):
        self.env = hebbsim.Env(CONDITION1, seed=1000, set=SHORT, delays=[1.5, 3],
                               inputs=["encoders", "pixels"])

    def test_an_attempt_starts_where_the_network_takes_over(self):
        env = self.env
        obs, info = env.reset(options={"attempt": 1})
        self.assertEqual((info["phase"], info["attempt"], info["number"]), ("test", 1, 4))
        self.assertEqual(info["time_s"], 4.0)
        self.assertEqual(set(obs), set(env.observation_space.keys()))
        for k, v in obs.items():
            self.assertEqual(v.shape, env.observation_space[k].shape, k)
        self.assertEqual(env.action_space.shape, (6,))
        np.testing.assert_array_equal(env.action_space.high[:3], [15, 15, 15])
        # The same seed and attempt: the same start, whatever ran before.
        again, _ = hebbsim.Env(CONDITION1, seed=1000, set=SHORT).reset(options={"attempt": 1})
        for k in SENSED:
            np.testing.assert_array_equal(obs[k], again[k], err_msg=k)
        other, _ = env.reset(seed=1001, options={"attempt": 1})
        self.assertFalse(np.array_equal(obs["pixels"], other["pixels"]))

    def test_delayed_inputs_are_the_networks(self):
        env = self.env
        obs, _ = env.reset()
        history = [obs]
        for _ in range(70):
            obs, _, terminated, truncated, _ = env.step(np.zeros(6))
            history.append(obs)
            if terminated or truncated:
                break
        # Steps before the takeover are in the delayed copies too: 4 s = 80 samples.
        self.assertFalse(np.array_equal(history[0]["encoders@3s"], history[0]["encoders"]))
        series = np.array([h["encoders"] for h in history])
        late = hebbsim.delayed(series, 1.5, 20)
        np.testing.assert_array_equal(history[-1]["encoders@1.5s"], late[-1])
        np.testing.assert_array_equal(history[-1]["encoders@1.5s"], history[-31]["encoders"])

    def test_render_and_the_end_of_an_attempt(self):
        env = self.env
        env.reset()
        image = env.render()
        self.assertEqual(image.dtype, np.uint8)
        self.assertEqual(image.ndim, 3)
        self.assertEqual(image.shape[2], 3)
        self.assertGreater(image.std(), 0)
        for _ in range(1000):
            _, reward, terminated, truncated, info = env.step(np.zeros(6))
            if terminated or truncated:
                break
        self.assertTrue(truncated)  # a still arm: the time limit, 6 s
        self.assertEqual((reward, info["success"], info["reason"]), (0.0, False, "time limit"))
        with self.assertRaisesRegex(RuntimeError, "reset"):
            env.step(np.zeros(6))
        with self.assertRaisesRegex(ValueError, "6 joint velocities"):
            env.reset()
            env.step(np.zeros(5))
        with self.assertRaisesRegex(IndexError, "phase 'test' has 2 attempts"):
            env.reset(options={"attempt": 2})


class BadExperiments(unittest.TestCase):
    """Every bad experiment of tests/tables/bad_experiments.csv: the exception's message is
    the CLI's (`hebbsim validate`), FILE:LINE:COL: error: ... The wiring of the networks,
    which an Env replaces, is checked only by the CLI."""

    def test_messages_are_the_clis(self):
        plugins = os.path.join(BINARY, "test_plugins")
        with open(os.path.join(TABLES, "bad_experiments.csv")) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        self.assertGreater(len(rows), 20)
        checked = 0
        for row in rows:
            path = os.path.join(TABLES, "experiments", row["file"])
            cli = subprocess.run([os.path.join(BINARY, "bin", "hebbsim"), "validate", path,
                                  "--plugin-path", plugins], capture_output=True, text=True)
            self.assertEqual(cli.returncode, 2, row["file"])
            where = f"{row['error_file']}:{row['line']}:{row['column']}: error: "
            try:
                hebbsim.Env(path, plugin_path=[plugins])
            except (hebbsim.ConfigError, hebbsim.PluginError) as e:
                self.assertIsInstance(e, ValueError)
                self.assertEqual(str(e), cli.stderr.strip().split("\n", 1)[0]
                                 if isinstance(e, hebbsim.PluginError) else cli.stderr.strip(),
                                 row["file"])
                self.assertIn(where, str(e), row["file"])
                self.assertIn(row["fragment"].replace(";", ","), str(e), row["file"])
                checked += 1
                continue
            self.assertIn("network", cli.stderr, row["file"] + ": an Env must refuse it")
        self.assertGreater(checked, 20)

    def test_a_bad_override(self):
        with self.assertRaises(hebbsim.ConfigError) as e:
            hebbsim.run(CONDITION1, set={"phases.test.takeover_s": 0.01},
                        out=os.path.join(_tmp.name, "bad"))
        self.assertEqual(str(e.exception), "<command line: --set phases.test.takeover_s=0.01>: "
                         "error: takeover_s 0.01 s is not a whole number of periods of 20 Hz "
                         "(0.05 s): it would be rounded")
        self.assertFalse(os.path.exists(os.path.join(_tmp.name, "bad")))


class Run(unittest.TestCase):
    def test_run_gives_the_summary_and_the_attempts(self):
        out = os.path.join(_tmp.name, "run")
        result = hebbsim.run(CONDITION1, seed=3, set=SHORT, out=out)
        self.assertEqual([p["name"] for p in result.summary["phases"]], ["train", "test"])
        self.assertEqual(len(result.attempts["phase"]), 5)
        self.assertEqual(list(result.attempts["phase"]), ["train"] * 3 + ["test"] * 2)
        with open(os.path.join(out, "summary.json")) as f:
            self.assertEqual(json.load(f), result.summary)


if __name__ == "__main__":
    unittest.main()
