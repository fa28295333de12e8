#!/usr/bin/env python3
"""Breaks down one graph's runs from `ladderflow eval --output FILE.json`
by how the ladder is seen, by distance, by how many of the scan's points
lie on it, and its position error by range
noise and distance, with the signed error along the line of sight; then
by the sensor's tilt, the sensor type and the ladder's mounting. Used for
docs/results.md:

    python3 scripts/results_breakdown.py compare.json /tmp/bench [GRAPH_INDEX]

The view angle is between the ladder's face normal (model y) and the line
of sight to its middle, both horizontal (in the floor frame when the truth
gives T_floor_sensor), folded to 0..90 deg (0: face or back toward the
sensor, 90: edge on).

The tilt is the angle between gravity and the sensor's -z (the truth's
tilt_deg). Its bins are named by the tilts `random-scenes --variety real`
draws (0, 10, 20, 30, 45 deg, each within 2.5 deg) and cover everything:
[0, 5), [5, 15), [15, 25), [25, 37.5) and 37.5 deg and over."""
import json
import math
import os
import sys


TILT_BINS = ((0, 5, '0'), (5, 15, '10'), (15, 25, '20'), (25, 37.5, '30'), (37.5, 181, '45+'))


def median(values):
    values = sorted(values)
    return values[len(values) // 2] if values else float('nan')


def tilt_bin(tilt):
    for lo, hi, name in TILT_BINS:
        if lo <= tilt < hi:
            return name
    return TILT_BINS[-1][2]


def floor_pose(truth, T):
    """The ladder pose in the floor frame, or in the sensor frame when the
    truth predates T_floor_sensor (a level sensor: the same horizontal)."""
    F = truth.get('T_floor_sensor')
    if not F:
        return T
    return [[sum(F[i][k] * T[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def breakdown(title, table, order=None):
    """table: key -> [scans, with a ladder, found, without, rejected]"""
    print('\n| %s | scans | with a ladder | found within 5 cm / 5 deg | without | rejected |\n|---|---|---|---|---|---|' % title)
    for key in (order or sorted(table)):
        if key in table:
            n, ladder, found, empty, rejected = table[key]
            print('| %s | %d | %d | %d (%.0f%%) | %d | %d |' % (
                key, n, ladder, found, 100.0 * found / ladder if ladder else float('nan'), empty, rejected))


def main():
    result, scenes = sys.argv[1], sys.argv[2]
    which = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    data = json.load(open(result))
    graph = data['graphs'][which] if 'graphs' in data else data
    view, dist, errors, seen = {}, {}, [], {}
    by_tilt, by_sensor, by_mounting = {}, {}, {}
    for run in graph['runs']:
        truth = json.load(open(os.path.join(scenes, run['name'] + '.truth.json')))
        sensor = run.get('sensor_type', truth['sensor'].get('type', 'line_scanner'))
        if 'rings' in truth['sensor']:
            sensor += ' %d rings' % truth['sensor']['rings']
        ladder = truth['ladders'][0] if truth['ladders'] else None
        mounting = 'none' if ladder is None else ladder.get('mounting', 'free')
        if ladder is not None and ladder.get('wall', 'none') != 'none':
            mounting += ', %s wall' % ladder['wall']
        tilt = run.get('tilt_deg', truth.get('tilt_deg', abs(truth['sensor'].get('pitch_deg', 0))))
        for table, key in ((by_tilt, tilt_bin(tilt)), (by_sensor, sensor), (by_mounting, mounting)):
            row = table.setdefault(key, [0, 0, 0, 0, 0])
            row[0] += 1
            if ladder is not None:
                row[1] += 1
                row[2] += bool(run['success'])
            else:
                row[3] += 1
                row[4] += bool(run['success'])
        if ladder is None:
            continue
        T = ladder['T_sensor_model']
        level = floor_pose(truth, T)
        F = truth.get('T_floor_sensor')
        eye = [F[i][3] for i in range(3)] if F else [0, 0, 0]
        face = [level[i][1] for i in range(3)]
        middle = [level[i][3] + 1.5 * level[i][2] - eye[i] for i in range(3)]
        angle = abs(math.degrees(math.atan2(face[1], face[0]) - math.atan2(-middle[1], -middle[0]))) % 360
        angle = 360 - angle if angle > 180 else angle
        angle = 180 - angle if angle > 90 else angle
        v, d = min(5, int(angle // 15)), min(4, int(ladder['distance_m'] - 1)) if ladder['distance_m'] >= 1 else -1
        # The scan's points on the ladder (the truth's points_on_ladder): too few, and nothing can find it.
        points = ladder.get('points_on_ladder')
        s = 'unknown' if points is None else ('under 300' if points < 300 else '300 or more')
        for table, key in ((view, v), (dist, d), (seen, s)):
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
    print('\n| points on the ladder | scenes | found |\n|---|---|---|')
    for k in sorted(seen):
        print('| %s | %d | %d |' % (k, seen[k][0], seen[k][1]))
    print('\nmedian position error (mm) of the found ladders:')
    for lo, hi in ((0, 10), (10, 20), (20, 31)):
        print('  range noise %2d-%2d mm: %.1f' % (lo, hi, median([e for e, n, _, _ in errors if lo <= n < hi])))
    for lo, hi in ((0, 2), (2, 4), (4, 7)):
        print('  distance %d-%d m: %.1f' % (lo, hi, median([e for e, _, r, _ in errors if lo <= r < hi])))
    print('  signed error along the line of sight (negative: toward the sensor): median %.1f'
          % median([a for _, _, _, a in errors]))
    breakdown('tilt (deg)', by_tilt, [name for _, _, name in TILT_BINS])
    breakdown('sensor', by_sensor)
    breakdown('mounting', by_mounting)


if __name__ == '__main__':
    main()
