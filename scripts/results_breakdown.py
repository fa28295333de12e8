#!/usr/bin/env python3
"""Breaks down one graph's runs from `ladderflow eval --output FILE.json`
by how the ladder is seen, by distance, and its position error by range
noise and distance, with the signed error along the line of sight.
Used for docs/results.md:

    python3 scripts/results_breakdown.py compare.json /tmp/bench [GRAPH_INDEX]

The view angle is between the ladder's face normal (model y) and the line
of sight to its middle, folded to 0..90 deg (0: face or back toward the
sensor, 90: edge on)."""
import json
import math
import os
import sys


def median(values):
    values = sorted(values)
    return values[len(values) // 2] if values else float('nan')


def main():
    result, scenes = sys.argv[1], sys.argv[2]
    which = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    data = json.load(open(result))
    graph = data['graphs'][which] if 'graphs' in data else data
    view, dist, errors = {}, {}, []
    for run in graph['runs']:
        truth = json.load(open(os.path.join(scenes, run['name'] + '.truth.json')))
        if not truth['ladders']:
            continue
        ladder = truth['ladders'][0]
        T = ladder['T_sensor_model']
        face = [T[i][1] for i in range(3)]
        middle = [T[i][3] + 1.5 * T[i][2] for i in range(3)]
        angle = abs(math.degrees(math.atan2(face[1], face[0]) - math.atan2(-middle[1], -middle[0]))) % 360
        angle = 360 - angle if angle > 180 else angle
        angle = 180 - angle if angle > 90 else angle
        v, d = min(5, int(angle // 15)), min(4, int(ladder['distance_m'] - 1))
        for table, key in ((view, v), (dist, d)):
            table.setdefault(key, [0, 0])
            table[key][0] += 1
            table[key][1] += bool(run['success'])
        if run['success']:
            foot = math.hypot(T[0][3], T[1][3])
            e = run['position_error_xyz_m']
            along = (e[0] * T[0][3] + e[1] * T[1][3]) / foot
            errors.append((1000 * run['position_error_m'], 1000 * truth['sensor']['noise_sigma_m'], ladder['distance_m'], 1000 * along))
    print('| view | scenes | found within 5 cm / 5 deg |\n|---|---|---|')
    for k in sorted(view):
        print('| %d-%d deg | %d | %d |' % (15 * k, 15 * k + 15, view[k][0], view[k][1]))
    print('\n| distance | scenes | found |\n|---|---|---|')
    for k in sorted(dist):
        print('| %d-%d m | %d | %d |' % (k + 1, k + 2, dist[k][0], dist[k][1]))
    print('\nmedian position error (mm) of the found ladders:')
    for lo, hi in ((0, 10), (10, 20), (20, 31)):
        print('  range noise %2d-%2d mm: %.1f' % (lo, hi, median([e for e, n, _, _ in errors if lo <= n < hi])))
    for lo, hi in ((0, 2), (2, 4), (4, 7)):
        print('  distance %d-%d m: %.1f' % (lo, hi, median([e for e, _, r, _ in errors if lo <= r < hi])))
    print('  signed error along the line of sight (negative: toward the sensor): median %.1f'
          % median([a for _, _, _, a in errors]))


if __name__ == '__main__':
    main()
