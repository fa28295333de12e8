# ladderflow.plugins() and ladderflow.read_cloud().
import numpy as np
import pytest

import ladderflow
from conftest import run_cli


def test_plugins_lists_every_type_with_its_contract():
    types = ladderflow.plugins()
    names = [t["type"] for t in types]
    assert names == sorted(names)
    assert {"io.read_cloud", "filters.voxel_grid", "registration.icp_cloud"} <= set(names)
    cli = run_cli("plugins")
    assert cli.stdout.rstrip().splitlines()[-1].startswith(f"{len(types)} node types")
    read = types[names.index("io.read_cloud")]
    assert read["doc"] and read["library"].endswith(".so")
    assert read["inputs"] == []
    assert [o["name"] for o in read["outputs"]] == ["out", "dropped"]
    assert read["outputs"][0]["type"] == "cloud" and read["outputs"][1]["type"] == "integer"
    (path,) = read["params"]
    assert path["name"] == "path" and path["type"] == "string"
    assert path["required"] is True and path["default"] is None
    voxel = types[names.index("filters.voxel_grid")]
    leaf = next(p for p in voxel["params"] if p["name"] == "leaf_m")
    assert leaf["required"] is False and isinstance(leaf["default"], float)
    assert leaf["unit"] == "m" or leaf["unit"]
    assert leaf["range"] is None or (isinstance(leaf["range"], tuple) and len(leaf["range"]) == 2)
    assert any(p["range"] is not None for t in types for p in t["params"])


def write_binary_ply(path, points):
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
              "property float x\nproperty float y\nproperty float z\nend_header\n" % len(points))
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(points, dtype="<f4").tobytes())


def write_ascii_pcd(path, points):
    with open(path, "w") as f:
        f.write("VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(points)}\nDATA ascii\n")
        for p in points:
            f.write(" ".join("%.9g" % float(v) for v in p) + "\n")


def test_read_cloud_round_trip(tmp_path, scan):
    points = ladderflow.read_cloud(scan.path)
    assert points.dtype == np.float32 and points.ndim == 2 and points.shape[1] == 3
    assert points.flags["C_CONTIGUOUS"] and points.flags["WRITEABLE"]
    assert len(points) == scan.truth["points"]
    ply = tmp_path / "copy.ply"
    write_binary_ply(ply, points)
    assert np.array_equal(ladderflow.read_cloud(ply), points)
    rng = np.random.default_rng(7)
    small = rng.normal(size=(500, 3)).astype(np.float32)
    pcd = tmp_path / "small.pcd"
    write_ascii_pcd(pcd, small)
    assert np.array_equal(ladderflow.read_cloud(str(pcd)), small)


def test_read_cloud_drops_nan_points(tmp_path):
    points = np.arange(30, dtype=np.float32).reshape(10, 3)
    with_nan = points.copy()
    with_nan[3, 2] = np.nan
    path = tmp_path / "nan.ply"
    write_binary_ply(path, with_nan)
    assert np.array_equal(ladderflow.read_cloud(path), np.delete(points, 3, axis=0))


def test_read_cloud_of_an_empty_file(tmp_path):
    path = tmp_path / "empty.ply"
    write_binary_ply(path, np.zeros((0, 3), np.float32))
    assert ladderflow.read_cloud(path).shape == (0, 3)
