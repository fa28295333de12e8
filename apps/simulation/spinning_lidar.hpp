// An Ouster/Velodyne-like multi-beam lidar: `rings` beams fanned evenly
// over `vertical_fov_deg` about the sensor's horizon (its x-y plane), the
// fan turned one full revolution about the sensor's z in `columns` steps,
// which is one 10 Hz scan. It sees all around: what is behind it too.
#pragma once

#include <vector>

#include "beam_returns.hpp"
#include "laser_scanner.hpp"
#include "ray_caster.hpp"

namespace ladderflow::sim {

// The elevation of each ring above the sensor's x-y plane (radians),
// lowest first.
std::vector<double> ring_elevations(const SensorSpec& sensor);

// Every beam's unit direction in the sensor frame, column by column
// (azimuth 0, the sensor's x, first, turning toward y), rings lowest first
// within a column: rings x columns directions.
std::vector<Eigen::Vector3d> spinning_lidar_directions(const SensorSpec& sensor);

// Casts every beam from the pose `floor_sensor` and appends the returns to
// `scan`, in firing order (column by column). A depth edge is looked for
// between neighbouring columns of a ring, where beams are close.
void scan_spinning_lidar(const SensorSpec& sensor, const RayCaster& caster, const Eigen::Isometry3d& floor_sensor,
                         BeamReturns& returns, Scan& scan);

}  // namespace ladderflow::sim
