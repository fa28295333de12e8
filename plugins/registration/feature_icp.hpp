// ICP over key-points that carry invariant features: the concatenated
// reading of the paper's key-point, the 6-vector (G, c S) (section 2.2.3 A).
// A model key-point is paired with the scene key-point nearest to it in all
// six dimensions, its position moved by the current transform and its
// features not (they are dot products of normals, the same whichever way
// the ladder is turned); the rigid transform is then estimated in closed
// form (Umeyama) on the positions of the pairs alone, and the two steps
// alternate as in ICP. Summing the two halves instead (K = G + c S) would
// make the features move with the transform, which they must not.
//
// The 6-D nearest neighbours come from FLANN's single k-d tree (exact, no
// random trees), all queries of an iteration in one call: FLANN opens an
// OpenMP region per call (see common/nearest_distances.hpp), and one
// worker is asked for, so the result does not depend on the thread count.
#pragma once

#include <flann/flann.hpp>

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <vector>

namespace ladderflow {

// Key-points as rows (x, y, z, f1, f2, f3) in a k-d tree.
class FeatureTree {
 public:
  FeatureTree(const std::vector<Eigen::Vector3f>& positions, const std::vector<Eigen::Vector3f>& features)
      : data_(positions.size() * 6) {
    for (std::size_t i = 0; i < positions.size(); ++i)
      for (int k = 0; k < 3; ++k) data_[i * 6 + k] = positions[i][k], data_[i * 6 + 3 + k] = features[i][k];
    if (positions.empty()) return;
    index_ = std::make_unique<Index>(flann::Matrix<float>(data_.data(), positions.size(), 6), flann::KDTreeSingleIndexParams(10));
    index_->buildIndex();
  }

  // For every query row: the nearest key-point's index and squared 6-D
  // distance (-1 and infinity when the tree is empty).
  void nearest(std::vector<float>& queries, std::vector<int>& index, std::vector<float>& squared) const {
    const std::size_t n = queries.size() / 6;
    index.assign(n, -1);
    squared.assign(n, std::numeric_limits<float>::infinity());
    if (!index_ || n == 0) return;
    flann::Matrix<float> q(queries.data(), n, 6);
    flann::Matrix<int> found(index.data(), n, 1);
    flann::Matrix<float> distances(squared.data(), n, 1);
    flann::SearchParams params(-1, 0.0f, false);  // exact; params.cores = 1
    index_->knnSearch(q, found, distances, 1, params);
  }

 private:
  using Index = flann::Index<flann::L2_Simple<float>>;
  std::vector<float> data_;  // FLANN's index points into it
  std::unique_ptr<Index> index_;
};

struct FeatureIcpResult {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  double fitness = std::numeric_limits<double>::infinity();  // mean squared 6-D distance to the nearest scene key-point
  bool converged = false;
  int iterations = 0;
  std::size_t pairs = 0;  // pairs of the last estimate
};

// Aligns source key-points (model frame) to target ones (sensor frame),
// starting at `initial`. Converged, as PCL's ICP reports it, when the
// increment falls below `epsilon` (squared translation, and 1 - epsilon in
// the cosine of its rotation), when the pairs repeat (a fixed point), or
// when the iterations are used up; not converged when fewer than three
// pairs lie within `max_distance`.
inline FeatureIcpResult feature_icp(const std::vector<Eigen::Vector3f>& source_positions,
                                    const std::vector<Eigen::Vector3f>& source_features,
                                    const std::vector<Eigen::Vector3f>& target_positions,
                                    const std::vector<Eigen::Vector3f>& target_features, const Eigen::Matrix4d& initial,
                                    double max_distance, int max_iterations, double epsilon) {
  const FeatureTree tree(target_positions, target_features);
  const std::size_t n = source_positions.size();
  std::vector<float> queries(n * 6);
  std::vector<int> nearest, previous;
  std::vector<float> squared;
  auto search = [&](const Eigen::Matrix4d& pose) {
    const Eigen::Matrix3f rotation = pose.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f translation = pose.topRightCorner<3, 1>().cast<float>();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f moved = rotation * source_positions[i] + translation;
      for (int k = 0; k < 3; ++k) queries[i * 6 + k] = moved[k], queries[i * 6 + 3 + k] = source_features[i][k];
    }
    tree.nearest(queries, nearest, squared);
  };
  FeatureIcpResult result;
  result.pose = initial;
  const double max_squared = max_distance * max_distance;
  for (result.iterations = 0; result.iterations < max_iterations; ++result.iterations) {
    search(result.pose);
    for (std::size_t i = 0; i < n; ++i)
      if (squared[i] > max_squared) nearest[i] = -1;
    if (nearest == previous) {
      result.converged = true;  // the same pairs give the same transform again
      break;
    }
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < n; ++i)
      if (nearest[i] >= 0) kept.push_back(i);
    if (kept.size() < 3) {
      result.converged = false;
      return result;
    }
    Eigen::Matrix3Xd from(3, kept.size()), to(3, kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      from.col(k) = source_positions[kept[k]].cast<double>();
      to.col(k) = target_positions[nearest[kept[k]]].cast<double>();
    }
    const Eigen::Matrix4d estimate = Eigen::umeyama(from, to, false);
    const Eigen::Matrix4d increment = estimate * result.pose.inverse();
    result.pose = estimate;
    result.pairs = kept.size();
    previous.swap(nearest);
    const double cosine = 0.5 * (increment.topLeftCorner<3, 3>().trace() - 1.0);
    if (increment.topRightCorner<3, 1>().squaredNorm() <= epsilon && cosine >= 1.0 - epsilon) {
      result.converged = true;
      ++result.iterations;
      break;
    }
  }
  if (result.iterations >= max_iterations) result.converged = true;
  search(result.pose);
  double sum = 0;
  for (float d : squared) sum += d;
  result.fitness = n ? sum / static_cast<double>(n) : std::numeric_limits<double>::infinity();
  return result;
}

}  // namespace ladderflow
