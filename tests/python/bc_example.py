# examples/behaviour_cloning/bc_rollout.py on a dataset of a short run: it trains (one epoch)
# and rolls out one test attempt. Exit 77 (skipped) without PyTorch.
import os
import subprocess
import sys
import tempfile

try:
    import torch  # noqa: F401
except ImportError:
    print("skipped: no PyTorch (python3-torch)")
    sys.exit(77)

import hebbsim

source = os.environ["HEBBSIM_SOURCE_DIR"]
with tempfile.TemporaryDirectory() as tmp:
    demos = os.path.join(tmp, "demos.h5")
    hebbsim.run(os.path.join(source, "configs", "condition1.yaml"), seed=3,
                set=["phases.train.attempts=3", "phases.train.time_limit_s=12",
                     "phases.test.attempts=2", "phases.test.time_limit_s=6"],
                out=os.path.join(tmp, "run"), record=demos)
    out = subprocess.run([sys.executable, os.path.join(source, "examples", "behaviour_cloning",
                                                       "bc_rollout.py"),
                          demos, "--epochs", "1", "--attempts", "1"],
                         capture_output=True, text=True)
    print(out.stdout, out.stderr)
    assert out.returncode == 0, out.returncode
    lines = out.stdout.splitlines()
    assert lines[0].startswith("3 demonstrations, 565 samples of 186 inputs"), lines[0]
    assert "100 gradient steps" in lines[1], lines[1]
    assert lines[-1].startswith("BC: ") and lines[-1].endswith(
        "/1 in phase test of condition1 (seed 3)"), lines[-1]
