# Shared by the Python module's tests: where the source and the build are
# (ctest sets LADDERFLOW_SOURCE_DIR and LADDERFLOW_BUILD_DIR), a scan from
# the simulator with its truth, and how results are compared.
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("LADDERFLOW_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD = pathlib.Path(os.environ.get("LADDERFLOW_BUILD_DIR", SOURCE / "build"))
CLI = BUILD / "bin" / "ladderflow"
LADDER = str(SOURCE / "graphs" / "ladder.yaml")
BAD_GRAPHS = SOURCE / "tests" / "bad_graphs"


class SimulatedScan:
    def __init__(self, folder, name):
        self.folder = folder
        self.path = folder / f"{name}.pcd"
        with open(folder / f"{name}.truth.json") as f:
            self.truth = json.load(f)
        self.T_true = np.array(self.truth["ladders"][0]["T_sensor_model"], dtype=np.float64)


def simulate(folder, scene="pattern1", seed=None):
    args = [str(CLI), "simulate", str(SOURCE / "scenes" / f"{scene}.yaml"), "--out", str(folder)]
    if seed is not None:
        args += ["--seed", str(seed)]
    subprocess.run(args, check=True, capture_output=True)
    return SimulatedScan(folder, scene)


@pytest.fixture(scope="session")
def scan(tmp_path_factory):
    """pattern1 as the simulator gives it, in a folder of its own."""
    return simulate(tmp_path_factory.mktemp("pattern1"))


@pytest.fixture(scope="session")
def graph():
    """graphs/ladder.yaml, loaded once for the tests that only run it."""
    import ladderflow
    return ladderflow.Graph(LADDER)


def run_cli(*args):
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)


def cli_result(tmp_path, *args):
    out = tmp_path / "cli_result.json"
    done = run_cli("run", LADDER, "--quiet", "--output", out, *args)
    assert done.returncode == 0, done.stderr
    with open(out) as f:
        return json.load(f)


def pose_error(T, T_true):
    """Position (m) and rotation (deg) errors, modulo the ladder's half turn about its own z."""
    T = np.asarray(T)
    position = float(np.linalg.norm(T[:3, 3] - T_true[:3, 3]))
    rotation = math.inf
    for S in (np.eye(3), np.diag([-1.0, -1.0, 1.0])):
        R = (T_true[:3, :3] @ S).T @ T[:3, :3]
        cosine = max(-1.0, min(1.0, (np.trace(R) - 1.0) / 2.0))
        rotation = min(rotation, math.degrees(math.acos(cosine)))
    return position, rotation


def plain(value):
    """A result with its arrays as lists, to compare with == (exact floats)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def without_timing(result, scene=True):
    """Every field but the times (and, with scene=False, the scene's name)."""
    result = plain(result)
    result.pop("timing_ms", None)
    for p in result.get("passes", []):
        p.pop("ms", None)
        p.pop("node_ms", None)
    if "track" in result:
        result["track"].pop("ms", None)
    if not scene:
        result["params"].pop("scene", None)
    return result
