#!/usr/bin/env python3
"""Writes a uniformly random scan as a binary PCD (x y z float32), for
measuring the time and memory of a graph on big inputs (docs/reliability.md,
"Big scans").

    scripts/big_scan.py --points 10000000 --out /tmp/big10m.pcd
    scripts/big_scan.py --points 1e6 --box 20 20 6 --seed 3 --out /tmp/big1m.pcd

The points fill a box centred on the sensor in x and y, from the floor
(z = -1.2 m, a sensor on a robot) up: a scan with no structure, so every
stage sees its worst case of spread-out points rather than a few dense
surfaces. Standard library only (no numpy on the project's machine); the
same seed gives the same file.
"""
import argparse
import random
import struct
import sys

# Points per write: big enough that the loop overhead stays small, small
# enough that the script itself never holds more than a few tens of MB.
CHUNK = 1 << 20


def header(count):
    return (
        "# .PCD v0.7 - Point Cloud Data file format\n"
        "VERSION 0.7\n"
        "FIELDS x y z\n"
        "SIZE 4 4 4\n"
        "TYPE F F F\n"
        "COUNT 1 1 1\n"
        f"WIDTH {count}\n"
        "HEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\n"
        f"POINTS {count}\n"
        "DATA binary\n"
    ).encode("ascii")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=float, required=True, help="how many points (1e7 is fine)")
    parser.add_argument("--out", required=True, help="the .pcd file to write")
    parser.add_argument("--box", type=float, nargs=3, default=[20.0, 20.0, 6.0], metavar=("X", "Y", "Z"),
                        help="size of the box in metres (default 20 20 6)")
    parser.add_argument("--floor", type=float, default=-1.2, help="z of the box's bottom in the sensor frame (m)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    count = int(args.points)
    if count < 1 or count != args.points:
        sys.exit("big_scan.py: --points must be a positive whole number")
    sx, sy, sz = args.box
    rng = random.Random(args.seed)
    uniform = rng.random
    pack = struct.Struct("<%df" % (3 * CHUNK)).pack
    with open(args.out, "wb") as out:
        out.write(header(count))
        left = count
        while left:
            n = min(left, CHUNK)
            coords = [0.0] * (3 * n)
            coords[0::3] = [(uniform() - 0.5) * sx for _ in range(n)]
            coords[1::3] = [(uniform() - 0.5) * sy for _ in range(n)]
            coords[2::3] = [args.floor + uniform() * sz for _ in range(n)]
            out.write(pack(*coords) if n == CHUNK else struct.pack("<%df" % (3 * n), *coords))
            left -= n


if __name__ == "__main__":
    main()
