// Where verification.model_coverage looks for what a ladder is not: samples
// of the model's holes (between the rails and rungs, where a wall would
// fill them) and of the rails' continuation past their ends (where the
// real rail seen there says the model ends short), on a grid of one step.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "../common/ladder_dimensions.hpp"
#include "../common/nearest_distances.hpp"
#include "../common/pcl_conversions.hpp"
#include "ladderflow/value.hpp"

namespace ladderflow {

class ModelSamples {
 public:
  // A new step forgets the grid worked out for the last model.
  void set_step(double step_m) {
    if (step_m != step_) step_ = step_m, model_ = Value();
  }
  double step() const { return step_; }

  // Grid points on the model's plane y = 0, inside its x-z extent, farther
  // than two grid steps (and than `widest`, the widest confirmation
  // distance, plus a centimetre) from every model point.
  std::vector<Eigen::Vector3f> holes(const Value& model_value, double widest) {
    // The grid and its distances to the model depend on the model alone:
    // worked out once for the model a session reads once.
    if (model_value != model_) {
      const PointCloud& model = model_value.get<PointCloud>();
      grid_.clear();
      grid_squared_.clear();
      model_ = model_value;
      if (model.size() == 0) return {};
      Eigen::Vector3f lo = model.points[0], hi = model.points[0];
      for (const auto& p : model.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const NearestDistances<pcl::PointXYZ> nearest(pcl_bridge::to_pcl(model));
      const float step = static_cast<float>(step_);
      for (float x = lo.x() + step; x < hi.x() - step; x += step)
        for (float z = lo.z() + step; z < hi.z() - step; z += step) grid_.emplace_back(x, 0.f, z);
      grid_squared_ = nearest.squared_at(grid_);
    }
    const float clearance = std::max(2 * static_cast<float>(step_), static_cast<float>(widest + 0.01));
    std::vector<Eigen::Vector3f> samples;
    for (std::size_t k = 0; k < grid_.size(); ++k)
      if (grid_squared_[k] > clearance * clearance) samples.push_back(grid_[k]);
    return samples;
  }

  // On both rails, on the face at `y`, from 8 cm (clear of the floor's
  // returns) to one rung pitch past each end; one below the feet, then one
  // above the tops.
  std::vector<Eigen::Vector3f> ends(const LadderDimensions& d, double y) const {
    std::vector<Eigen::Vector3f> samples;
    if (d.pitch <= 0) return samples;
    const float step = static_cast<float>(step_);
    for (float side : {-1.f, 1.f})
      for (float dz = 0.08f; dz <= d.pitch; dz += step) {
        samples.emplace_back(side * static_cast<float>(d.rail_x), static_cast<float>(y), static_cast<float>(d.bottom_z) - dz);
        samples.emplace_back(side * static_cast<float>(d.rail_x), static_cast<float>(y), static_cast<float>(d.top_z) + dz);
      }
    return samples;
  }

 private:
  double step_ = 0.03;
  Value model_;  // the model whose hole grid is kept, while it is the same payload
  std::vector<Eigen::Vector3f> grid_;
  std::vector<float> grid_squared_;
};

}  // namespace ladderflow
