// Nearest-neighbour correspondences for PCL's ICP, found in one batch:
// PCL's CorrespondenceEstimation asks its k-d tree one source point at a
// time, which costs an OpenMP region per query (see nearest_distances.hpp);
// on the refinement's thousand points times fifteen iterations that was
// most of its time. Same nearest neighbours, same distance threshold, same
// correspondences.
#pragma once

#include <pcl/registration/correspondence_estimation.h>
#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>

#include <memory>

namespace ladderflow {

template <class Point>
class BatchCorrespondences : public pcl::registration::CorrespondenceEstimation<Point, Point, float> {
 public:
  using Base = pcl::registration::CorrespondenceEstimation<Point, Point, float>;
  using BasePtr = typename pcl::registration::CorrespondenceEstimationBase<Point, Point, float>::Ptr;
  using Index = pcl::search::FlannSearch<Point>;

  explicit BatchCorrespondences(std::shared_ptr<Index> target_index) : index_(std::move(target_index)) {}

  void determineCorrespondences(pcl::Correspondences& correspondences, double max_distance) override {
    correspondences.clear();
    if (!this->input_ || !index_) return;
    const pcl::Indices all = this->indices_ ? *this->indices_ : pcl::Indices();
    std::vector<pcl::Indices> nearest;
    std::vector<std::vector<float>> squared;
    index_->nearestKSearch(*this->input_, all, 1, nearest, squared);
    const double max_squared = max_distance * max_distance;
    correspondences.reserve(nearest.size());
    for (std::size_t k = 0; k < nearest.size(); ++k) {
      if (nearest[k].empty() || squared[k][0] > max_squared) continue;
      const int source = all.empty() ? static_cast<int>(k) : all[k];
      correspondences.emplace_back(source, nearest[k][0], squared[k][0]);
    }
  }

  BasePtr clone() const override { return pcl::make_shared<BatchCorrespondences>(*this); }

 private:
  std::shared_ptr<Index> index_;
};

}  // namespace ladderflow
