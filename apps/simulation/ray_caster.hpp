// Exact ray casting against the scene's solids (boxes, finite cylinders,
// curved walls, the floor plane), nearest hit first.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "scene.hpp"

namespace ladderflow::sim {

// Distance along a unit direction to the first hit of one primitive, or a
// negative number when the ray misses it.
double intersect(const Primitive& primitive, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

class RayCaster {
 public:
  explicit RayCaster(std::vector<SceneObject> objects);

  // Nearest hit within max_range; `object` gets the index of the object
  // hit, -1 on a miss. Returns the distance, or a negative number.
  double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range, int& object) const;

  const std::vector<SceneObject>& objects() const { return objects_; }

 private:
  std::vector<SceneObject> objects_;
  std::vector<Eigen::AlignedBox3d> bounds_;  // per object; empty box = unbounded
};

}  // namespace ladderflow::sim
