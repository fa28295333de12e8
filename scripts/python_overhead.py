#!/usr/bin/env python3
"""What running a loaded graph from Python costs over `ladderflow eval`.

Both load the graph once (ladderflow::Session) and run it once per scan.
Python's time is wall time around g.run() (the parameters checked, the run,
the result converted to a dict), eval's the `time_ms` of each run (the
graph alone). With numpy input the scan is read beforehand (untimed), so it
is set against eval's `time_without_io_ms`. Rounds alternate eval, paths and
arrays, so a slower moment of a shared machine falls on all three.

  PYTHONPATH=build/python python3 scripts/python_overhead.py \
      --cli build/bin/ladderflow --scenes /tmp/py_speed --rounds 3

The scenes are made when the folder has none
(`ladderflow random-scenes --out DIR --count 20 --seed 3`).
"""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys
import time

import ladderflow

HERE = os.path.dirname(os.path.abspath(__file__))


def scans(folder):
    """Each scan's path and eval's parameters for it, in eval's order."""
    for truth_path in sorted(glob.glob(os.path.join(folder, "*.truth.json"))):
        with open(truth_path) as f:
            truth = json.load(f)
        params = {"seed": 1}  # eval's base seed, repeat 0
        ladders = truth.get("ladders") or [{}]
        if ladders[0].get("model_file"):  # as eval: a ladder that is not the default model is matched against itself
            params["model"] = os.path.join(folder, ladders[0]["model_file"])
        yield os.path.join(folder, truth["scan"]), params


def eval_times(cli, graph, folder, out):
    subprocess.run([cli, "eval", graph, "--scenes", folder, "--threads", "1", "--quiet", "--output", out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        runs = json.load(f)["runs"]
    return [r["time_ms"] for r in runs], [r["time_without_io_ms"] for r in runs], [r["found"] for r in runs]


def python_times(graph, items):
    """Wall times, what each run spent outside the graph (wall minus the graph's
    own timing_ms.total, so free of the machine's ups and downs), found flags."""
    times, outside, found = [], [], []
    for scene, params in items:
        start = time.perf_counter()
        r = graph.run(scene=scene, **params)
        ms = (time.perf_counter() - start) * 1000.0
        times.append(ms)
        outside.append(ms - r["timing_ms"]["total"])
        found.append(r["found"])
    return times, outside, found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default=os.path.join(HERE, "..", "build", "bin", "ladderflow"))
    parser.add_argument("--graph", default=os.path.join(HERE, "..", "graphs", "ladder.yaml"))
    parser.add_argument("--scenes", default="/tmp/py_speed")
    parser.add_argument("--eval-output", default="/tmp/py_eval.json")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()

    if not glob.glob(os.path.join(args.scenes, "*.truth.json")):
        subprocess.run([args.cli, "random-scenes", "--out", args.scenes, "--count", "20", "--seed", "3"],
                       check=True, stdout=subprocess.DEVNULL)
    by_path = list(scans(args.scenes))
    by_array = [(ladderflow.read_cloud(scene), params) for scene, params in by_path]

    graph = ladderflow.Graph(args.graph, threads=1)
    pooled = {"eval": [], "eval without io": [], "python, path": [], "python, numpy": []}
    outside = {"path": [], "numpy": []}
    for round_ in range(1, args.rounds + 1):
        e, e_no_io, e_found = eval_times(args.cli, args.graph, args.scenes, args.eval_output)
        p, p_out, p_found = python_times(graph, by_path)
        a, a_out, a_found = python_times(graph, by_array)
        if not (e_found == p_found == a_found):
            sys.exit(f"round {round_}: eval and Python found different ladders: {e_found} {p_found} {a_found}")
        for name, values in zip(pooled, (e, e_no_io, p, a)):
            pooled[name] += values
        outside["path"] += p_out
        outside["numpy"] += a_out
        print(f"round {round_}: median ms  eval {statistics.median(e):.1f} (without io {statistics.median(e_no_io):.1f})"
              f"  python path {statistics.median(p):.1f}  numpy {statistics.median(a):.1f}"
              f"  ratios {statistics.median(p) / statistics.median(e):.3f}"
              f" / {statistics.median(a) / statistics.median(e_no_io):.3f}")

    median = {name: statistics.median(values) for name, values in pooled.items()}
    n = len(by_path)
    print(f"\n{n} scans x {args.rounds} rounds, threads 1, ladderflow {ladderflow.__version__}")
    for name, value in median.items():
        print(f"  median {name:16s} {value:8.1f} ms")
    print(f"  python (path) / eval:                  {median['python, path'] / median['eval']:.3f}")
    print(f"  python (numpy) / eval without io:      {median['python, numpy'] / median['eval without io']:.3f}")
    print(f"  python (numpy) / eval (with reading):  {median['python, numpy'] / median['eval']:.3f}")
    for name, values in outside.items():
        print(f"  outside the graph per run, {name:5s}:    median {statistics.median(values):.2f} ms, "
              f"max {max(values):.2f} ms ({statistics.median(values) / median['eval'] * 100:.1f}% of eval's median)")


if __name__ == "__main__":
    main()
