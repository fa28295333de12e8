// Nearest-neighbour correspondences for PCL's ICP, found in one batch:
// PCL's CorrespondenceEstimation asks its k-d tree one source point at a
// time, which costs an OpenMP region per query (see nearest_distances.hpp);
// on the refinement's thousand points times fifteen iterations that was
// most of its time. Same nearest neighbours, same distance threshold, same
// correspondences.
#pragma once

#include <pcl/registration/correspondence_estimation.h>

#include <memory>

#include "../common/nearest_distances.hpp"

namespace ladderflow {

template <class Point>
class BatchCorrespondences : public pcl::registration::CorrespondenceEstimation<Point, Point, float> {
 public:
  using Base = pcl::registration::CorrespondenceEstimation<Point, Point, float>;
  using BasePtr = typename pcl::registration::CorrespondenceEstimationBase<Point, Point, float>::Ptr;

  explicit BatchCorrespondences(std::shared_ptr<const NearestDistances<Point>> target) : target_(std::move(target)) {}

  void determineCorrespondences(pcl::Correspondences& correspondences, double max_distance) override {
    correspondences.clear();
    if (!this->input_ || !target_) return;
    const pcl::Indices which = this->indices_ ? *this->indices_ : pcl::Indices();
    std::vector<int> nearest;
    std::vector<float> squared;
    target_->nearest(*this->input_, which, nearest, squared);
    const double max_squared = max_distance * max_distance;
    correspondences.reserve(nearest.size());
    for (std::size_t k = 0; k < nearest.size(); ++k) {
      if (nearest[k] < 0 || squared[k] > max_squared) continue;
      const int source = which.empty() ? static_cast<int>(k) : which[k];
      correspondences.emplace_back(source, nearest[k], squared[k]);
    }
  }

  BasePtr clone() const override { return pcl::make_shared<BatchCorrespondences>(*this); }

 private:
  std::shared_ptr<const NearestDistances<Point>> target_;
};

}  // namespace ladderflow
