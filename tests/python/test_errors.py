# Errors: the same messages as the CLI's, as the module's exception classes,
# and clear ones for arrays and values Python gives.
import re

import numpy as np
import pytest

import ladderflow
from conftest import BAD_GRAPHS, BUILD, LADDER, run_cli


@pytest.mark.parametrize("name", ["unknown_parameter", "several_errors", "yaml_syntax", "port_type_mismatch"])
def test_a_bad_graph_raises_graph_error_with_the_clis_text(name):
    path = str(BAD_GRAPHS / f"{name}.yaml")
    with pytest.raises(ladderflow.GraphError) as caught:
        ladderflow.Graph(path)
    message = str(caught.value)
    assert re.match(re.escape(path) + r":\d+:\d+: ", message), message
    cli = run_cli("validate", path)
    assert cli.returncode == 2
    assert cli.stderr == f"ladderflow validate: {message}\n"
    assert caught.value.exit_status == 2
    first = caught.value.diagnostics[0]
    assert first[0] == path and first[1] > 0 and first[2] > 0
    assert len(caught.value.diagnostics) == len(message.splitlines())


def test_the_expected_location_of_a_bad_graph():
    path = str(BAD_GRAPHS / "unknown_parameter.yaml")
    with pytest.raises(ladderflow.GraphError, match=re.escape(
            path + ":6:20: node 'down': unknown parameter 'leaf' for filters.voxel_grid (did you mean 'leaf_m'?)")):
        ladderflow.Graph(path)


def test_a_missing_graph_file_raises_usage_error(tmp_path):
    missing = tmp_path / "nowhere.yaml"
    with pytest.raises(ladderflow.UsageError, match=re.escape(str(missing))) as caught:
        ladderflow.Graph(missing)
    assert not isinstance(caught.value, ladderflow.GraphError)
    assert caught.value.exit_status == 2


def test_an_unknown_graph_parameter_raises_graph_error(graph):
    with pytest.raises(ladderflow.GraphError, match="no_such_knob"):
        ladderflow.Graph(LADDER, no_such_knob=3)
    with pytest.raises(ladderflow.GraphError, match="no_such_knob"):
        graph.run(no_such_knob=3)


def test_a_missing_scan_raises_run_error_naming_the_file(graph, tmp_path):
    missing = tmp_path / "missing.pcd"
    with pytest.raises(ladderflow.RunError, match=re.escape(f"{missing}: no such file")) as caught:
        graph.run(scene=missing)
    assert caught.value.exit_status == 1
    cli = run_cli("run", LADDER, "--quiet", "--param", f"scene={missing}")
    assert cli.returncode == 1 and cli.stderr == f"ladderflow run: {caught.value}\n"
    # The graph still runs afterwards.
    assert "found" in graph.run()


def test_read_cloud_errors_name_the_file(tmp_path):
    missing = tmp_path / "missing.ply"
    with pytest.raises(ladderflow.RunError, match=re.escape(f"{missing}: no such file")):
        ladderflow.read_cloud(missing)
    bad = tmp_path / "bad.ply"
    bad.write_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n")
    with pytest.raises(ladderflow.RunError, match=re.escape(str(bad)) + ".*'z'"):
        ladderflow.read_cloud(bad)
    other = tmp_path / "scan.xyz"
    other.write_text("1 2 3\n")
    with pytest.raises(ladderflow.Error, match=re.escape(str(other))):
        ladderflow.read_cloud(other)


@pytest.mark.parametrize("array", [
    np.zeros((10, 2)),
    np.zeros(30),
    np.zeros((10, 3, 1)),
    np.zeros((3, 10)),
    np.float32(1.0),
])
def test_a_wrong_shape_raises_value_error(graph, array):
    with pytest.raises(ValueError, match=re.escape("expected an (N, 3) array")):
        graph.run(scene=array)


@pytest.mark.parametrize("array", [
    np.array([["a", "b", "c"]]),
    np.array([[object(), 1, 2]], dtype=object),
    np.zeros((4, 3), dtype=object),
    np.zeros((4, 3), dtype=bool),
    np.zeros((4, 3), dtype=np.complex64),
])
def test_a_non_numeric_array_raises_type_error(graph, array):
    with pytest.raises(TypeError, match=re.escape("expected an (N, 3) array of float32 or float64")):
        graph.run(scene=array)


def test_an_empty_scan_is_run(graph):
    r = graph.run(scene=np.zeros((0, 3), np.float32))
    assert r["found"] is False


@pytest.mark.parametrize("value", [None, {"a": 1}, [[0, 0, -1]], ["x", "y"], [True, False], object()])
def test_a_parameter_of_another_type_raises_type_error(graph, value):
    with pytest.raises(TypeError, match="parameter 'gravity'"):
        graph.run(gravity=value)


def test_a_bad_parameter_value_raises_graph_error(graph):
    with pytest.raises(ladderflow.GraphError, match="min_coverage|out of range|range"):
        graph.run(min_coverage=7.5)
    with pytest.raises(ValueError, match="threads"):
        ladderflow.Graph(LADDER, threads=-1)


def test_a_plugin_built_for_another_abi_is_refused():
    # plugin_path reaches the registry: the test suite's plugin of ABI 999.
    folder = BUILD / "tests" / "abi_plugins"
    message = re.escape(str(folder / "libladderflow_abi_mismatch.so")) + ": plugin library was built for ladderflow ABI"
    with pytest.raises(ladderflow.UsageError, match=message):
        ladderflow.plugins(plugin_path=[folder])
    with pytest.raises(ladderflow.UsageError, match=message):
        ladderflow.plugins(plugin_path=str(folder))


def test_a_nodes_failure_raises_run_error_and_the_graph_runs_again(tmp_path):
    path = tmp_path / "failing.yaml"
    path.write_text("passes: 2\nparams:\n  message: {default: fine}\n"
                    "nodes:\n  - {id: broken, type: testing.fail, params: {message: \"${message}\", in_pass: 2}}\n")
    g = ladderflow.Graph(path)
    with pytest.raises(ladderflow.RunError) as caught:
        g.run(message="sensor unplugged")
    assert str(caught.value) == f"{path}: node 'broken' (testing.fail) failed in pass 2: sensor unplugged"
    assert caught.value.exit_status == 1
    with pytest.raises(ladderflow.RunError, match="failed in pass 2: fine"):
        g.run()


def test_an_array_for_a_graph_without_a_scene_reader_raises_usage_error(tmp_path):
    path = tmp_path / "synthetic.yaml"
    path.write_text("nodes:\n  - {id: source, type: testing.synthetic_cloud}\n  - {id: sink, type: testing.cloud_sink}\n"
                    "edges: [source.out -> sink.in]\n")
    g = ladderflow.Graph(str(path))
    assert g.run()["found"] is False
    with pytest.raises(ladderflow.UsageError, match=re.escape(str(path)) + ".*io.read_cloud.*scene"):
        g.run(scene=np.zeros((5, 3)))
