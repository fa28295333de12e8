// The simulated scan: casts every beam of the scene's sensor (the spinning
// line scanner, or the multi-beam spinning lidar of spinning_lidar.hpp),
// adds range noise and mixed pixels at depth edges, and returns the scan
// in the sensor frame with the ground truth of each ladder.
#pragma once

#include <vector>

#include "ladderflow/types.hpp"
#include "scene.hpp"

namespace ladderflow::sim {

struct Scan {
  PointCloud cloud;         // sensor frame (REP-103)
  std::vector<int> object;  // per point: index into scene_solids(), -1 for a mixed pixel
  std::vector<std::string> object_kind;      // per solid
  std::vector<Eigen::Matrix4d> T_sensor_model;  // per ladder, in scene order
  std::vector<int> ladder_object;            // per ladder: its index among the solids
};

Scan simulate_scan(const Scene& scene);

}  // namespace ladderflow::sim
