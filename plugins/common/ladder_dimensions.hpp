// A ladder model's dimensions read from its own points: where the rails
// are, where the rungs are and their pitch, how far it reaches. A model
// the user brings with another width or pitch is measured as it is.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace ladderflow {

struct LadderDimensions {
  double rail_x = 0;             // |x| of the rails' centres
  double inner = 0;              // |x| of the rails' inner faces
  double bottom_z = 0, top_z = 0;
  double front_y = 0, back_y = 0;  // the climbing face's side (y > 0) and the back
  std::vector<double> rungs;     // centre heights, bottom to top
  double pitch = 0;              // mean rung spacing; 0 with fewer than two rungs
};

inline LadderDimensions ladder_dimensions(const std::vector<Eigen::Vector3f>& points, double bin_m = 0.01) {
  LadderDimensions d;
  if (points.empty()) return d;
  double max_x = 0;
  d.bottom_z = std::numeric_limits<double>::infinity();
  d.top_z = -d.bottom_z;
  for (const auto& p : points) {
    max_x = std::max(max_x, std::abs(static_cast<double>(p.x())));
    d.bottom_z = std::min(d.bottom_z, static_cast<double>(p.z()));
    d.top_z = std::max(d.top_z, static_cast<double>(p.z()));
    d.front_y = std::max(d.front_y, static_cast<double>(p.y()));
    d.back_y = std::min(d.back_y, static_cast<double>(p.y()));
  }
  // Rails: the outermost fifth on each side; their mean |x| is the rail centre.
  double rail_sum = 0, rail_n = 0;
  for (const auto& p : points)
    if (std::abs(p.x()) > 0.8 * max_x) rail_sum += std::abs(p.x()), ++rail_n;
  d.rail_x = rail_n ? rail_sum / rail_n : max_x;
  // A rail reaches as far inside its centre as outside it.
  d.inner = std::max(0.0, 2 * d.rail_x - max_x);
  // Rungs: heights with points in the middle half between the rails.
  std::map<long, int> bins;
  for (const auto& p : points)
    if (std::abs(p.x()) < 0.5 * d.inner) ++bins[static_cast<long>(std::floor(p.z() / bin_m))];
  double sum = 0, weight = 0;
  long last = std::numeric_limits<long>::min();
  for (const auto& [bin, count] : bins) {
    if (bin != last + 1 && weight > 0) {
      d.rungs.push_back(sum / weight);
      sum = weight = 0;
    }
    sum += (static_cast<double>(bin) + 0.5) * bin_m * count;
    weight += count;
    last = bin;
  }
  if (weight > 0) d.rungs.push_back(sum / weight);
  if (d.rungs.size() > 1) d.pitch = (d.rungs.back() - d.rungs.front()) / static_cast<double>(d.rungs.size() - 1);
  return d;
}

}  // namespace ladderflow
