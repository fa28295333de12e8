#include "ray_caster.hpp"

#include <cmath>
#include <limits>

namespace ladderflow::sim {

namespace {

constexpr double kEpsilon = 1e-9;

// Slab test in the box's own frame.
double intersect_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < kEpsilon) {
      if (std::abs(o[axis]) > half[axis]) return -1;
      continue;
    }
    double t1 = (-half[axis] - o[axis]) / d[axis], t2 = (half[axis] - o[axis]) / d[axis];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return -1;
  }
  if (t_far < kEpsilon) return -1;
  return t_near > kEpsilon ? t_near : -1;  // from inside a solid: no visible surface
}

// A cylinder along z, |z| <= half_length, with its two caps.
double intersect_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  double best = -1;
  auto consider = [&](double t) {
    if (t > kEpsilon && (best < 0 || t < best)) best = t;
  };
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > kEpsilon) {
    const double b = 2 * (o.x() * d.x() + o.y() * d.y());
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - 4 * a * c;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      for (double t : {(-b - s) / (2 * a), (-b + s) / (2 * a)}) {
        if (std::abs(o.z() + t * d.z()) <= h) {
          if (c > 0) consider(t);  // only from outside
        }
      }
    }
  }
  if (std::abs(d.z()) > kEpsilon) {
    for (double cap : {-h, h}) {
      const double t = (cap - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      if (p.x() * p.x() + p.y() * p.y() <= r * r && std::abs(o.z()) > h) consider(t);
    }
  }
  return best;
}

// The side of a cylinder along z, |z| <= half_length, without caps: the
// nearest crossing ahead. From inside that is the exit of the infinite
// cylinder (the wall seen from within a tower); from outside the entry, or
// the far side's inside when the ray comes in over the rim.
double intersect_curved_wall(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a <= kEpsilon) return -1;  // along the axis: parallel to the wall
  const double b = 2 * (o.x() * d.x() + o.y() * d.y());
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return -1;
  const double s = std::sqrt(disc);
  for (double t : {(-b - s) / (2 * a), (-b + s) / (2 * a)})
    if (t > kEpsilon && std::abs(o.z() + t * d.z()) <= h) return t;
  return -1;
}

Eigen::AlignedBox3d primitive_bounds(const Primitive& p) {
  Eigen::AlignedBox3d box;
  if (p.kind == Primitive::Kind::Plane) return box;  // empty: unbounded
  const Eigen::Vector3d half = p.kind == Primitive::Kind::Box ? p.half_size : Eigen::Vector3d(p.radius, p.radius, p.half_length);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
    box.extend(p.pose * corner);
  }
  return box;
}

bool ray_hits_box(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range) {
  double t_near = 0, t_far = max_range;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < kEpsilon) {
      if (o[axis] < box.min()[axis] || o[axis] > box.max()[axis]) return false;
      continue;
    }
    double t1 = (box.min()[axis] - o[axis]) / d[axis], t2 = (box.max()[axis] - o[axis]) / d[axis];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return false;
  }
  return true;
}

}  // namespace

double intersect(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  if (p.kind == Primitive::Kind::Plane) {
    // The floor, z = 0 of the part's frame, seen from above only.
    const Eigen::Vector3d n = p.pose.linear().col(2);
    const double denom = n.dot(direction);
    if (denom > -kEpsilon) return -1;
    const double t = n.dot(p.pose.translation() - origin) / denom;
    return t > kEpsilon ? t : -1;
  }
  const Eigen::Isometry3d inverse = p.pose.inverse();
  const Eigen::Vector3d o = inverse * origin;
  const Eigen::Vector3d d = inverse.linear() * direction;
  if (p.kind == Primitive::Kind::Box) return intersect_box(o, d, p.half_size);
  if (p.kind == Primitive::Kind::CurvedWall) return intersect_curved_wall(o, d, p.radius, p.half_length);
  return intersect_cylinder(o, d, p.radius, p.half_length);
}

RayCaster::RayCaster(std::vector<SceneObject> objects) : objects_(std::move(objects)) {
  for (const auto& object : objects_) {
    Eigen::AlignedBox3d bounds;
    bool unbounded = false;
    for (const auto& part : object.parts) {
      const auto b = primitive_bounds(part);
      if (b.isEmpty()) unbounded = true;
      else bounds.extend(b);
    }
    bounds_.push_back(unbounded ? Eigen::AlignedBox3d() : bounds);
  }
}

double RayCaster::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range, int& object) const {
  double best = -1;
  object = -1;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (!bounds_[i].isEmpty() && !ray_hits_box(bounds_[i], origin, direction, best > 0 ? best : max_range)) continue;
    for (const auto& part : objects_[i].parts) {
      const double t = intersect(part, origin, direction);
      if (t > 0 && t <= max_range && (best < 0 || t < best)) {
        best = t;
        object = static_cast<int>(i);
      }
    }
  }
  return best;
}

}  // namespace ladderflow::sim
