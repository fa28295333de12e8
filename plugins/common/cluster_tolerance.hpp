// The two parameters every clustering node declares: the link distance,
// and how much it widens with range (see euclidean_clusters.hpp).
#pragma once

#include "ladderflow/contract.hpp"

namespace ladderflow {

struct ClusterTolerance {
  double m = 0.05;
  double per_m = 0;

  static void declare(Contract& c, double default_m) {
    c.real("tolerance_m", default_m, "Euclidean cluster distance").range(0.001, 10).with_unit("m");
    c.real("tolerance_per_m", 0, "... widened to this much per metre of range, where scan lines thin out (0: fixed)")
        .range(0, 1).with_unit("m/m");
  }

  static ClusterTolerance read(const Params& p) { return {p.real("tolerance_m"), p.real("tolerance_per_m")}; }
};

}  // namespace ladderflow
