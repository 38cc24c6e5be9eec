# Shared by the pytest files of the Python module: where the command line
# and the repository are (CTest sets FCSTUDY_CLI and FC_REPO), the seed of the
# randomized tests (printed; FC_TEST_SEED overrides it), and the command
# line's verdicts as the module spells them (1, 0, -1 for '?').
import os
import pathlib
import random
import subprocess

import pytest

REPO = pathlib.Path(os.environ.get("FC_REPO", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("FCSTUDY_CLI", str(REPO / "build" / "fcstudy"))
REGRESSION = sorted((REPO / "corpus" / "regression").glob("*.grasps"))


def cli_verdicts(command, path, kernel, precision, extra=()):
    out = subprocess.run([CLI, command, "--kernel", kernel, "--precision", precision, *extra, str(path)],
                         check=True, capture_output=True, text=True).stdout
    return [{"1": 1, "0": 0, "?": -1}[c] for c in out.split()]


@pytest.fixture
def rng():
    seed = int(os.environ.get("FC_TEST_SEED", random.SystemRandom().randrange(1 << 32)))
    print(f"seed {seed} (FC_TEST_SEED={seed} reruns this)")
    return random.Random(seed)
