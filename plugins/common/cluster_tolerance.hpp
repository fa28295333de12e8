// The two parameters every clustering node declares: the link distance,
// and how much it widens with range (see euclidean_clusters.hpp).
#pragma once

#include "ladderflow/contract.hpp"
#include "ladderflow/types.hpp"

namespace ladderflow {

struct ClusterTolerance {
  double m = 0.05;
  double per_m = 0;
  double vertical_reach = 1;

  static void declare(Contract& c, double default_m) {
    c.real("tolerance_m", default_m, "Euclidean cluster distance").range(0.001, 10).with_unit("m");
    c.real("tolerance_per_m", 0, "... widened to this much per metre of range, where scan lines thin out (0: fixed)")
        .range(0, 1).with_unit("m/m");
    c.real("vertical_reach", 1,
           "links reach this many times farther along z (up, in a level frame): a spinning lidar's rings lie apart "
           "far more than its columns (1: the same every way)").range(1, 20);
  }

  static ClusterTolerance read(const Params& p) {
    return {p.real("tolerance_m"), p.real("tolerance_per_m"), p.real("vertical_reach")};
  }

  // The cloud whose Euclidean links are this tolerance's: z shrunk by the
  // vertical reach (a copy), or the cloud itself.
  const PointCloud& linked(const PointCloud& cloud, PointCloud& squeezed) const {
    if (vertical_reach <= 1) return cloud;
    squeezed.points = cloud.points;
    for (auto& p : squeezed.points) p.z() /= static_cast<float>(vertical_reach);
    return squeezed;
  }
};

}  // namespace ladderflow
