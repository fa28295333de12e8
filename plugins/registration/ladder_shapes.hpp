// The shapes registration.ladder_axis reads its hypotheses from: the
// model's size, and an upright cluster's axes and reach, found either from
// its long axis or (a short view of a face) from its face and gravity.
// Only ladder_axis.cpp includes this.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "../common/point_shape.hpp"
#include "ladderflow/types.hpp"

namespace ladderflow::ladder_axis_detail {

// What the hypotheses need to know of the model, read from its points.
struct LadderSize {
  double width = 0, depth = 0, height = 0;
  double rail_spacing = 0;  // centre to centre
};

LadderSize ladder_size(const PointCloud& model) {
  LadderSize size;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : model.points) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
  size.width = hi.x() - lo.x();
  size.depth = hi.y() - lo.y();
  size.height = hi.z();
  // The rails are the outer tenth of the width on either side.
  std::vector<double> outer;
  for (const auto& p : model.points)
    if (std::abs(p.x()) > 0.4 * size.width) outer.push_back(std::abs(p.x()));
  if (outer.empty()) return size.rail_spacing = size.width, size;
  std::nth_element(outer.begin(), outer.begin() + static_cast<long>(outer.size() / 2), outer.end());
  size.rail_spacing = 2 * outer[outer.size() / 2];
  return size;
}

// An upright cluster: its long axis, and where its points reach along it
// and across it.
struct Upright {
  const PointCloud* cloud = nullptr;
  std::vector<int> indices;
  PointShape shape;
  Eigen::Vector3d up, across;
  double bottom = 0, top = 0;      // along `up`, from the centroid (robust quantiles)
  double left = 0, right = 0;      // along `across`
  bool short_face = false;         // a short view of a face (face_cluster): weaker evidence than a whole ladder
  double height() const { return top - bottom; }
  double width() const { return right - left; }
};

double quantile(std::vector<double>& v, double f) {
  const auto k = static_cast<std::size_t>(f * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

// Where the cluster's points reach along `u.up` and `u.across`.
Upright measured(Upright u, std::vector<int> indices) {
  std::vector<double> along, across;
  for (int i : indices) {
    const Eigen::Vector3d d = u.cloud->points[i].cast<double>() - u.shape.centroid;
    along.push_back(d.dot(u.up));
    across.push_back(d.dot(u.across));
  }
  u.bottom = quantile(along, 0.005);
  u.top = quantile(along, 0.995);
  u.left = quantile(across, 0.01);
  u.right = quantile(across, 0.99);
  u.indices = std::move(indices);
  return u;
}

// `shape`: the cluster's, when the caller has it already.
std::optional<Upright> upright_cluster(const PointCloud& cloud, std::vector<int> indices, double max_lean,
                                       const PointShape* shape = nullptr) {
  Upright u;
  u.cloud = &cloud;
  u.shape = shape ? *shape : point_shape(cloud.points, indices);
  u.up = u.shape.axes.col(0);
  if (u.up.z() < 0) u.up = -u.up;
  if (std::acos(std::clamp(u.up.z(), -1.0, 1.0)) > max_lean) return std::nullopt;
  u.across = (u.shape.axes.col(1) - u.shape.axes.col(1).dot(u.up) * u.up).normalized();
  return measured(std::move(u), std::move(indices));
}

// A ladder's face seen close up, its foot and top outside the sensor's
// field of view, can be wider than tall: its long axis is then no guide to
// the rails. A ladder leans back but does not roll, so its rails are the
// direction in its face nearest to up. Only flat clusters with an upright
// face have one.
std::optional<Upright> face_cluster(const PointCloud& cloud, const std::vector<int>& indices, const PointShape& shape,
                                    double max_lean, double max_thickness) {
  Upright u;
  u.cloud = &cloud;
  u.shape = shape;
  const Eigen::Vector3d normal = u.shape.axes.col(2);
  if (std::abs(normal.z()) > std::sin(max_lean)) return std::nullopt;
  if (robust_thickness(cloud.points, indices, u.shape) > max_thickness) return std::nullopt;
  // Seen within 60 deg of face on (the sensor is at the origin): a flat
  // thing seen edge on shows no rungs or gaps to tell a ladder by.
  if (std::abs(normal.dot(u.shape.centroid.normalized())) < 0.5) return std::nullopt;
  u.up = (Eigen::Vector3d::UnitZ() - normal.z() * normal).normalized();
  u.across = normal.cross(u.up).normalized();
  u.short_face = true;
  return measured(std::move(u), indices);
}

// The share of a cluster's rectangle (across x along its axes, in `cell_m`
// cells) its points occupy: a ladder's face is mostly open between its
// rails and rungs, the face of a box or a panel is not.
inline double face_fill(const Upright& u, double cell_m) {
  const int nx = std::max(1, static_cast<int>(std::ceil(u.width() / cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil(u.height() / cell_m)));
  std::vector<char> occupied(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  for (int i : u.indices) {
    const Eigen::Vector3d d = u.cloud->points[i].cast<double>() - u.shape.centroid;
    const int cx = static_cast<int>(std::floor((d.dot(u.across) - u.left) / cell_m));
    const int cy = static_cast<int>(std::floor((d.dot(u.up) - u.bottom) / cell_m));
    if (cx >= 0 && cx < nx && cy >= 0 && cy < ny) occupied[static_cast<std::size_t>(cy) * nx + cx] = 1;
  }
  return static_cast<double>(std::count(occupied.begin(), occupied.end(), 1)) / static_cast<double>(occupied.size());
}

Eigen::Matrix4d frame(const Eigen::Vector3d& x, const Eigen::Vector3d& up, const Eigen::Vector3d& origin) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = x;
  T.block<3, 1>(0, 1) = up.cross(x);
  T.block<3, 1>(0, 2) = up;
  T.block<3, 1>(0, 3) = origin;
  return T;
}

// A plane through a drum or a pipe leaves a strip of its front, or two
// upright lines, that pass for a ladder's face or rails; a ladder bolted
// to a wall has its brackets and the wall behind its face, none of its
// cluster in front of it. So a piece split off a cluster is no face when
// more than a quarter as many of the cluster's points bulge out of it
// toward the sensor (at the origin), within its outline and 0.3 m of it.
inline bool bulges_in_front(const PointCloud& piece, const std::vector<int>& indices, const Eigen::Vector4f& plane,
                            const Upright& cluster, float band) {
  Eigen::Vector3f normal = plane.head<3>();
  float offset = plane[3];
  if (offset < 0) normal = -normal, offset = -offset;  // positive toward the sensor
  Eigen::Vector3f across = normal.cross(Eigen::Vector3f::UnitZ());
  if (across.norm() < 1e-3f) return false;
  across.normalize();
  const Eigen::Vector3f along = across.cross(normal);
  Eigen::Vector2f low(std::numeric_limits<float>::max(), std::numeric_limits<float>::max()), high = -low;
  for (int k : indices) {
    const Eigen::Vector2f q(across.dot(piece.points[k]), along.dot(piece.points[k]));
    low = low.cwiseMin(q), high = high.cwiseMax(q);
  }
  std::size_t in_front = 0;
  for (int k : cluster.indices) {
    const Eigen::Vector3f& p = cluster.cloud->points[k];
    const float distance = normal.dot(p) + offset;
    if (distance <= band || distance > 0.3f) continue;
    const Eigen::Vector2f q(across.dot(p), along.dot(p));
    if ((q.array() >= low.array()).all() && (q.array() <= high.array()).all()) ++in_front;
  }
  return in_front * 4 > indices.size();
}

}  // namespace ladderflow::ladder_axis_detail
