# Graph.run: numpy scans and files, against the truth and against
# `ladderflow run` on the same file.
import os
import pathlib

import numpy as np
import pytest

import ladderflow
from conftest import LADDER, SOURCE, cli_result, plain, pose_error, without_timing


def test_module_attributes():
    assert isinstance(ladderflow.__version__, str) and ladderflow.__version__.count(".") == 2
    assert issubclass(ladderflow.Error, Exception)
    for kind in (ladderflow.UsageError, ladderflow.GraphError, ladderflow.RunError):
        assert issubclass(kind, ladderflow.Error)
    assert issubclass(ladderflow.GraphError, ladderflow.UsageError)


def test_numpy_scan_finds_the_simulated_ladder(graph, scan):
    points = ladderflow.read_cloud(scan.path)
    r = graph.run(scene=points)
    assert r["found"] is True
    T = r["T_sensor_model"]
    assert isinstance(T, np.ndarray) and T.shape == (4, 4) and T.dtype == np.float64
    position, rotation = pose_error(T, scan.T_true)
    assert position < 0.05 and rotation < 5.0, (position, rotation)
    for p in r["passes"]:
        assert isinstance(p["T_sensor_model"], np.ndarray) and p["T_sensor_model"].shape == (4, 4)
    assert r["params"]["scene"] == "<in-memory scan>"


def test_numpy_scan_equals_the_cli_on_the_same_file(graph, scan, tmp_path):
    expected = cli_result(tmp_path, "--param", f"scene={scan.path}")
    got = graph.run(scene=ladderflow.read_cloud(scan.path))
    assert without_timing(got, scene=False) == without_timing(expected, scene=False)
    assert np.array_equal(got["T_sensor_model"], np.array(expected["T_sensor_model"]))


def test_path_scan_equals_the_cli_including_the_scene(graph, scan, tmp_path):
    expected = cli_result(tmp_path, "--param", f"scene={scan.path}")
    assert without_timing(graph.run(scene=str(scan.path))) == without_timing(expected)
    # os.PathLike as well, and several runs on one loaded graph give the same.
    assert without_timing(graph.run(scene=pathlib.Path(scan.path))) == without_timing(expected)


def test_parameters_as_python_values(scan, tmp_path):
    g = ladderflow.Graph(LADDER, seed=1, min_coverage=0.5, threads=1)
    params = dict(seed=2, min_coverage=0.4, gravity=[0, 0.0, -1])
    got = g.run(scene=scan.path, **params)
    expected = cli_result(tmp_path, "--param", f"scene={scan.path}", "--param", "seed=2", "--param",
                          "min_coverage=0.4", "--param", "gravity=[0, 0.0, -1]")
    assert without_timing(got) == without_timing(expected)
    assert got["params"]["gravity"] == "[0, 0.0, -1]"
    assert got["params"]["seed"] == "2"
    # The constructor's values hold again in the next run.
    assert g.run(scene=scan.path)["params"]["seed"] == "1"


def test_float32_float64_and_layouts_give_the_same_result(graph, scan):
    points = ladderflow.read_cloud(scan.path)
    reference = without_timing(graph.run(scene=points))
    variants = {
        "float64": points.astype(np.float64),
        "fortran": np.asfortranarray(points),
        "strided": np.repeat(points, 2, axis=0)[::2],
        "columns of a wider array": np.hstack([points, np.zeros((len(points), 1), np.float32)])[:, :3],
        "big endian": points.astype(">f4"),
        "list": points[:2000].tolist(),
    }
    for name, variant in variants.items():
        if name == "list":
            assert without_timing(graph.run(scene=variant)) == without_timing(graph.run(scene=points[:2000])), name
        else:
            assert without_timing(graph.run(scene=variant)) == reference, name


def test_nan_rows_are_dropped(graph, scan):
    points = ladderflow.read_cloud(scan.path)
    reference = without_timing(graph.run(scene=points))
    with_nan = np.insert(points, [0, 10, len(points)], np.nan, axis=0)
    with_nan[5, 1] = np.inf
    expected_points = np.delete(with_nan, 5, axis=0)
    expected_points = expected_points[~np.isnan(expected_points).any(axis=1)]
    assert np.array_equal(expected_points, np.delete(points, 4, axis=0))
    assert without_timing(graph.run(scene=with_nan)) == without_timing(graph.run(scene=expected_points))
    # Only NaN rows added: exactly the clean scan's result.
    assert without_timing(graph.run(scene=np.insert(points, [0, 7], np.nan, axis=0))) == reference


def test_no_ladder_in_an_empty_room(graph):
    # A floor alone: found is False, and the pose is absent or a plain array.
    rng = np.random.default_rng(4)
    floor = np.column_stack([rng.uniform(-4, 4, 20000), rng.uniform(-4, 4, 20000), np.full(20000, -1.2)])
    r = graph.run(scene=floor)
    assert r["found"] is False
    assert r["T_sensor_model"] is None or r["T_sensor_model"].shape == (4, 4)


def test_graph_properties(scan):
    g = ladderflow.Graph(LADDER, model=SOURCE / "data" / "models" / "ladder.stl", threads=2)
    assert g.file == LADDER
    assert g.name == "ladder"
    assert g.threads == 2
    g.threads = 1
    assert g.threads == 1
    params = g.graph_params
    assert params["model"] == str(SOURCE / "data" / "models" / "ladder.stl")
    assert params["gravity"] == "auto" and params["seed"] == "1"
    assert set(params) >= {"scene", "model", "seed", "gravity"}
    # graph_params are the loaded values: a run's override does not stick.
    g.run(scene=scan.path, seed=5)
    assert g.graph_params["seed"] == "1"


def test_run_without_a_scene_runs_the_graphs_own(graph, tmp_path):
    expected = cli_result(tmp_path)
    assert without_timing(graph.run()) == without_timing(expected)


def test_the_gil_is_released_while_a_graph_runs(scan):
    # Two graphs in two threads take about as long as one each would on a
    # free core; here it is enough that another thread runs meanwhile.
    import threading
    import time
    g = ladderflow.Graph(LADDER, threads=1)
    points = ladderflow.read_cloud(scan.path)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    start = time.perf_counter()
    g.run(scene=points)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    assert len(during) >= 10, (len(during), end - start)


def test_repr_names_the_graph(graph):
    assert repr(graph) == f"<ladderflow.Graph 'ladder' from {LADDER}>"
