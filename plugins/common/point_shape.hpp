// The shape of a set of points from the eigenvalues of its covariance:
// how flat it is and how far it reaches. Used to tell walls, drums, box
// faces and a ladder apart.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ladderflow {

struct PointShape {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  // descending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();     // columns, matching
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();       // max - min along each axis

  // Smallest eigenvalue over their sum: 0 for a plane, 1/3 for a ball.
  double flatness() const {
    const double sum = eigenvalues.sum();
    return sum > 0 ? eigenvalues[2] / sum : 0.0;
  }
};

template <class Points, class Indices>
PointShape point_shape(const Points& points, const Indices& indices) {
  PointShape shape;
  if (indices.empty()) return shape;
  for (int i : indices) shape.centroid += points[i].template cast<double>();
  shape.centroid /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points[i].template cast<double>() - shape.centroid;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(indices.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  for (int k = 0; k < 3; ++k) {
    shape.eigenvalues[k] = std::max(0.0, solver.eigenvalues()[2 - k]);
    shape.axes.col(k) = solver.eigenvectors().col(2 - k);
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int i : indices) {
    const Eigen::Vector3d local = shape.axes.transpose() * (points[i].template cast<double>() - shape.centroid);
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  shape.extent = hi - lo;
  return shape;
}

// Twice the `quantile` of the points' distances to the best-fit plane: a
// thickness that a few stray points (mixed pixels behind a rail) do not
// inflate, as they do the covariance.
template <class Points, class Indices>
double robust_thickness(const Points& points, const Indices& indices, const PointShape& shape, double quantile = 0.9) {
  if (indices.empty()) return 0.0;
  std::vector<double> distance;
  distance.reserve(indices.size());
  const Eigen::Vector3d normal = shape.axes.col(2);
  for (int i : indices) distance.push_back(std::abs(normal.dot(points[i].template cast<double>() - shape.centroid)));
  const std::size_t k = std::min(distance.size() - 1, static_cast<std::size_t>(quantile * distance.size()));
  std::nth_element(distance.begin(), distance.begin() + static_cast<long>(k), distance.end());
  return 2.0 * distance[k];
}

}  // namespace ladderflow
