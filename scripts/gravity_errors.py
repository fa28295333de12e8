#!/usr/bin/env python3
"""How far the level frame's up (geometry.gravity_frame, as graphs/ladder.yaml
configures it) lies from each scan's true gravity, over seeded scene sets,
through the Python module. Used for docs/results.md ("A fixed ladder stands
upright by its wall"):

    PYTHONPATH=build/python python3 scripts/gravity_errors.py /tmp/tune3 /tmp/tune4

Prints the error's median and percentiles, then by where gravity came from
and the sensor, then the largest errors.
"""
import glob
import json
import math
import os
import sys
import tempfile

import numpy as np

import ladderflow

GRAPH = """graph: level_only
params:
  scene: {default: "", doc: the scan}
nodes:
  - {id: scan, type: io.read_cloud, params: {path: "${scene}"}}
  - {id: level, type: geometry.gravity_frame, params: {clutter_tie_break: true}}
edges:
  - scan.out -> level.in
outputs:
  gravity: level.json
"""


def main(dirs):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "level.yaml")
        with open(path, "w") as f:
            f.write(GRAPH)
        graph = ladderflow.Graph(path)
        rows = []
        for d in dirs:
            for truth_path in sorted(glob.glob(os.path.join(d, "*.truth.json"))):
                truth = json.load(open(truth_path))
                result = graph.run(scene=truth_path.replace(".truth.json", ".pcd"))
                value = result["outputs"]["gravity"]
                estimate = value if isinstance(value, dict) else json.loads(value)
                e = np.array(estimate["direction_sensor"])
                t = np.array(truth["gravity_sensor"])
                cosine = float(e @ t / np.linalg.norm(e) / np.linalg.norm(t))
                error = math.degrees(math.acos(max(-1.0, min(1.0, cosine))))
                sensor = truth["sensor"]["type"] + (" %d rings" % truth["sensor"]["rings"] if "rings" in truth["sensor"] else "")
                rows.append((error, estimate["source"], sensor, os.path.join(os.path.basename(d), truth["name"]), estimate.get("confidence")))
    errors = np.array([r[0] for r in rows])
    print("%d scans: median %.2f deg, 90th percentile %.2f, 99th %.2f, largest %.2f" %
          (len(rows), np.median(errors), np.percentile(errors, 90), np.percentile(errors, 99), errors.max()))
    groups = {}
    for r in rows:
        groups.setdefault((r[1], r[2]), []).append(r[0])
    for (source, sensor), values in sorted(groups.items()):
        print("  %-6s %-22s %4d scans: median %.2f deg, largest %.2f" % (source, sensor, len(values), np.median(values), max(values)))
    print("largest:")
    for r in sorted(rows, reverse=True)[:8]:
        print("  %-22s %6.2f deg from the %s, confidence %s" % (r[3], r[0], r[1], r[4]))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: gravity_errors.py SCENE_DIR...")
    main(sys.argv[1:])
