# Graph.track: a sequence of scans, each with the last confirmed pose as
# its prior, against `ladderflow track` on the same files.
import json

import numpy as np
import pytest

import ladderflow
from conftest import LADDER, plain, pose_error, run_cli, simulate, without_timing


@pytest.fixture(scope="module")
def sequence(tmp_path_factory):
    """pattern1 three times, with the noise of three seeds."""
    return [simulate(tmp_path_factory.mktemp(f"seed{seed}"), seed=seed) for seed in (1, 2, 3)]


def test_track_over_three_scans(sequence):
    g = ladderflow.Graph(LADDER)
    scans = [ladderflow.read_cloud(sequence[0].path), str(sequence[1].path), ladderflow.read_cloud(sequence[2].path)]
    results = list(g.track(scans))
    assert len(results) == 3
    assert [r["track"]["prior"] for r in results] == [False, True, True]
    for r, s in zip(results, sequence):
        assert r["found"] is True
        assert set(r["track"]) >= {"prior", "confirmed", "redetected", "prior_for_next", "ms"}
        position, rotation = pose_error(r["T_sensor_model"], s.T_true)
        assert position < 0.05 and rotation < 5.0, (position, rotation)
    assert results[1]["track"]["confirmed"] and results[2]["track"]["confirmed"]
    assert g.has_prior
    g.reset_track()
    assert not g.has_prior
    again = g.track_scan(scene=sequence[0].path)
    assert again["track"]["prior"] is False
    assert again["T_sensor_model"].shape == (4, 4)


def test_track_equals_the_cli(sequence, tmp_path):
    out = tmp_path / "track.jsonl"
    paths = [s.path for s in sequence]
    done = run_cli("track", LADDER, "--scenes", *paths, "--quiet", "--output", out)
    assert done.returncode == 0, done.stderr
    with open(out) as f:
        expected = [json.loads(line) for line in f]
    g = ladderflow.Graph(LADDER)
    got = [plain(r) for r in g.track(paths)]
    for r, e in zip(got, expected):
        e.pop("scene", None)
        assert without_timing(r) == without_timing(e)


def test_track_is_lazy_and_keeps_its_prior_across_calls(sequence):
    g = ladderflow.Graph(LADDER)
    iterator = g.track(s.path for s in sequence)
    assert not g.has_prior  # nothing ran yet
    first = next(iterator)
    assert first["track"]["prior"] is False and g.has_prior
    # A driver's scans arrive one at a time: a new call goes on from the prior.
    assert list(g.track([sequence[1].path]))[0]["track"]["prior"] is True
    assert next(iterator)["track"]["prior"] is True
    with pytest.raises(TypeError):
        next(g.track([np.zeros((4, 3), dtype=object)]))
