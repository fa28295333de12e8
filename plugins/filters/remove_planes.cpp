// filters.remove_planes: the paper's large-plane removal (section 2.2.2):
// floors and walls go, a ladder stays. Repeated RANSAC plane fits (PCL
// SACSegmentation); a plane is "large" when its inliers cover at least
// `min_area_m2` of its surface (counted on a `cell_m` grid in the plane),
// or at least `min_dense_area_m2` while filling `min_fill` of the
// rectangle they span (the floor patch inside the small step-2 box).
// Counting covered area instead of points is what keeps a ladder: its
// front face is a plane too, with as many points as a small wall, but its
// rails and rungs cover only a fifth or so of the rectangle they span.
//
//   - id: planes
//     type: filters.remove_planes
//     params: {distance_m: 0.02, min_area_m2: 1.5, seed: "${seed}"}
#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>

#include "../common/cloud_ops.hpp"
#include "../common/parallel.hpp"
#include "../common/pcl_conversions.hpp"
#include "../common/plane_ransac.hpp"
#include "../common/seeded_order.hpp"
#include "../common/under_floor.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemovePlanes : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_planes", "Removes large planes (floors, walls) found by repeated RANSAC fits.");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::Cloud, "the points not on a large plane");
    c.output("planes", PortType::Integer, "how many planes were removed");
    c.output("kept_planes", PortType::Cloud,
             "the inliers of the planes found but too small to remove: flat objects, a ladder's face among them");
    c.output("noise_sigma_m", PortType::Scalar, "range noise measured on the largest plane (noise_adaptive), else NaN");
    c.output("floor_z_m", PortType::Scalar,
             "height (cloud frame z) of the lowest removed plane within 15 deg of horizontal: the floor; NaN if none");
    c.real("distance_m", 0.02, "RANSAC inlier distance to the plane").range(0.001, 1.0).with_unit("m");
    c.real("min_area_m2", 1.5, "a plane whose inliers cover at least this much is removed").range(0.0, 1e6).with_unit("m^2");
    c.real("min_dense_area_m2", 0.3, "... or this much, if it fills min_fill of its bounding rectangle").range(0.0, 1e6).with_unit("m^2");
    c.real("min_fill", 0.5, "covered share of the bounding rectangle that makes a plane dense").range(0.0, 1.0);
    c.real("cell_m", 0.02, "grid cell for measuring the covered area").range(0.001, 1.0).with_unit("m");
    c.integer("min_inliers", 200, "stop when the best remaining plane has fewer inliers").range(3, 1e9);
    c.integer("max_planes", 12, "at most this many RANSAC fits").range(1, 1000);
    c.integer("max_kept_planes", 4, "stop after this many planes too small to remove (each costs a full RANSAC run)").range(0, 1000);
    c.integer("max_iterations", 500, "RANSAC iterations per fit").range(1, 1e7);
    c.integer("max_fit_points", 0,
              "RANSAC looks at most this many of the remaining points (seeded sample; 0: all); inliers are then "
              "taken from all of them. Cuts the cost of large clouds without missing planes that large")
        .range(0, 1e9);
    c.boolean("noise_adaptive", false,
              "measure the range noise on the largest plane first and widen distance_m to 3 sigma when it is noisier");
    c.boolean("along_beams", false,
              "with noise_adaptive: the noise is along the beams (the sensor at the cloud's origin), so a point of a plane seen "
              "face on may lie 3 sigma off it and one seen at a grazing angle far less; each point's distance is the larger "
              "of distance_m and that");
    c.string("ransac", std::string("pcl"),
             "pcl (PCL's SACSegmentation) or own (a seeded RANSAC whose inlier count vectorises; same rule, several "
             "times faster on generic x86-64 builds of PCL)");
    c.integer("seed", 1, "random seed (orders the points PCL samples from; seeds the own RANSAC's draws)").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    distance_ = p.real("distance_m");
    min_area_ = p.real("min_area_m2");
    cell_ = p.real("cell_m");
    min_dense_area_ = p.real("min_dense_area_m2");
    min_fill_ = p.real("min_fill");
    min_inliers_ = p.integer("min_inliers");
    max_planes_ = p.integer("max_planes");
    max_kept_ = p.integer("max_kept_planes");
    max_iterations_ = p.integer("max_iterations");
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    adaptive_ = p.boolean("noise_adaptive");
    along_beams_ = p.boolean("along_beams");
    const std::string ransac = p.string("ransac");
    if (ransac != "pcl" && ransac != "own") throw std::invalid_argument("ransac must be pcl or own, not '" + ransac + "'");
    own_ransac_ = ransac == "own";
    max_fit_points_ = static_cast<std::size_t>(p.integer("max_fit_points"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    std::vector<char> removed(cloud.size(), 0), set_aside(cloud.size(), 0);
    std::int64_t planes = 0;
    double floor_z = std::numeric_limits<double>::quiet_NaN();
    std::int64_t kept_planes = 0;
    double sigma = std::numeric_limits<double>::quiet_NaN();
    double beam_sigma = 0;  // along_beams: the range noise along the beams
    double distance = distance_;
    // Points of `indices` within `d` of a plane.
    const auto within = [&](const Eigen::Vector4d& plane, const std::vector<int>& indices, std::size_t count, double d) {
      std::vector<int> inliers;
      for (std::size_t k = 0; k < count; ++k)
        if (std::abs(plane.head<3>().dot(cloud.points[indices[k]].cast<double>()) + plane[3]) <= d) inliers.push_back(indices[k]);
      std::sort(inliers.begin(), inliers.end());
      return inliers;
    };
    if (adaptive_ && cloud.size() >= 3) {
      // A wide first fit; the median distance of its inliers to the plane
      // is 0.674 sigma for Gaussian noise.
      const auto order = seeded_permutation(cloud.size(), seed_);
      const std::size_t n = max_fit_points_ ? std::min(max_fit_points_, order.size()) : order.size();
      const auto plane = fit_plane(cloud, order, n, 0.08, seed_);
      const std::vector<int> inliers = plane ? within(*plane, order, n, 0.08) : std::vector<int>();
      if (inliers.size() >= 100) {
        std::vector<double> d, along;
        for (int i : inliers) {
          const Eigen::Vector3d p = cloud.points[i].cast<double>();
          const double off = std::abs(plane->head<3>().dot(p) + (*plane)[3]);
          d.push_back(off);
          // Along the beam, the noise is off / cos(incidence); grazing points say little of it.
          const double cosine = std::abs(plane->head<3>().dot(p)) / std::max(1e-9, p.norm());
          if (cosine > 0.3) along.push_back(off / cosine);
        }
        std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
        sigma = d[d.size() / 2] / 0.674;
        distance = std::max(distance_, 3.0 * sigma);
        char line[160];
        if (along_beams_ && along.size() >= 100) {
          std::nth_element(along.begin(), along.begin() + static_cast<long>(along.size() / 2), along.end());
          beam_sigma = along[along.size() / 2] / 0.674;
          std::snprintf(line, sizeof(line), "range noise %.1f mm (%.1f mm along the beams): plane distance %.1f mm, up to %.1f mm face on",
                        1000 * sigma, 1000 * beam_sigma, 1000 * distance, 1000 * std::max(distance, 3 * beam_sigma));
        } else {
          std::snprintf(line, sizeof(line), "range noise %.1f mm: plane distance %.1f mm", 1000 * sigma, 1000 * distance);
        }
        context.note(line);
      }
    }
    // One seeded order for every fit: what is left of it is still a
    // random order of what is left.
    const std::vector<int> order = seeded_permutation(cloud.size(), seed_ + 1);
    std::size_t left = cloud.size();  // neither removed nor set aside
    std::vector<int> alive(cloud.size());  // those points, in index order
    std::iota(alive.begin(), alive.end(), 0);
    const int threads = worker_threads(context);
    for (std::int64_t fit = 0; fit < max_planes_; ++fit) {
      // Candidates: not removed, not on a small plane already seen.
      if (static_cast<std::int64_t>(left) < min_inliers_) break;
      // The remaining points in seeded random order: a prefix is a seeded
      // random sample. The plane comes from the sample, its inliers from
      // all remaining points.
      const std::size_t fit_count = max_fit_points_ ? std::min(max_fit_points_, left) : left;
      std::vector<int> sample;
      sample.reserve(fit_count);
      for (std::size_t k = 0; k < order.size() && sample.size() < fit_count; ++k)
        if (!removed[order[k]] && !set_aside[order[k]]) sample.push_back(order[k]);
      const auto plane = fit_plane(cloud, sample, fit_count, distance, seed_ + 2 + static_cast<std::uint64_t>(fit));
      if (!plane) break;
      const std::vector<int> inliers = remaining_within(cloud, *plane, alive, distance, 3 * beam_sigma, threads);
      if (static_cast<std::int64_t>(inliers.size()) < min_inliers_) break;
      left -= inliers.size();
      const Eigen::Vector3d normal = plane->head<3>();
      const Coverage coverage = covered_area(cloud, inliers, normal);
      const bool large = coverage.area >= min_area_ ||
                         (coverage.area >= min_dense_area_ && coverage.area >= min_fill_ * coverage.rectangle);
      for (int i : inliers) (large ? removed : set_aside)[i] = 1;
      alive.erase(std::remove_if(alive.begin(), alive.end(), [&](int i) { return removed[i] || set_aside[i]; }), alive.end());
      char line[160];
      std::snprintf(line, sizeof(line), "plane %lld: %zu inliers, %.2f m^2 covered of %.2f m^2: %s",
                    static_cast<long long>(fit + 1), inliers.size(), coverage.area, coverage.rectangle,
                    large ? "removed" : "kept");
      context.note(line);
      if (kept_planes > max_kept_) break;
      planes += large;
      kept_planes += !large;
      if (large && std::abs(normal.z()) > std::cos(15.0 * M_PI / 180.0)) {
        double z = 0;
        for (int i : inliers) z += cloud.points[i].z();
        z /= static_cast<double>(inliers.size());
        if (std::isnan(floor_z) || z < floor_z) floor_z = z;
      }
    }
    // A floor has nothing under it: the lowest large level plane with
    // returns under it (a box top, drums in a tower whose floor is out of
    // view) is not the floor a ladder stands on.
    if (!std::isnan(floor_z)) {
      const std::size_t under = returns_under(cloud.points, Eigen::Vector3d::UnitZ(), -floor_z);
      if (!could_be_floor(under, cloud.size())) {
        context.note(std::to_string(under) + " points lie under the lowest level plane: it is not the floor (floor height unknown)");
        floor_z = std::numeric_limits<double>::quiet_NaN();
      }
    }
    std::vector<int> kept;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (!removed[i]) kept.push_back(static_cast<int>(i));
    context.output("out", select(cloud, kept));
    std::vector<int> on_kept_planes;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (set_aside[i] && !removed[i]) on_kept_planes.push_back(static_cast<int>(i));
    context.output("kept_planes", select(cloud, on_kept_planes));
    context.output("planes", planes);
    context.output("floor_z_m", floor_z);
    context.output("noise_sigma_m", sigma);
  }

 private:
  // A plane (unit normal, offset) from RANSAC on the first `count` points
  // of `order`, by PCL's SACSegmentation or by PlaneRansac (see
  // plane_ransac.hpp for why both).
  std::optional<Eigen::Vector4d> fit_plane(const PointCloud& cloud, const std::vector<int>& order, std::size_t count,
                                           double distance, std::uint64_t seed) const {
    if (own_ransac_) {
      std::vector<Eigen::Vector3f> sample;
      sample.reserve(count);
      for (std::size_t k = 0; k < count; ++k) sample.push_back(cloud.points[static_cast<std::size_t>(order[k])]);
      const auto plane = PlaneRansac(sample).fit(static_cast<float>(distance), static_cast<int>(max_iterations_), seed);
      if (!plane) return std::nullopt;
      return plane->cast<double>();
    }
    // PCL seeds its own generator with a fixed value: the seeded order of
    // the points is what makes its outcome follow `seed`.
    auto sample = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    sample->reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      const auto& p = cloud.points[static_cast<std::size_t>(order[k])];
      sample->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(distance);
    sac.setMaxIterations(static_cast<int>(max_iterations_));
    sac.setInputCloud(sample);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients c;
    sac.segment(inliers, c);
    if (c.values.size() < 4 || inliers.indices.size() < 3) return std::nullopt;
    const Eigen::Vector4d plane(c.values[0], c.values[1], c.values[2], c.values[3]);
    return plane / plane.head<3>().norm();
  }

  struct Coverage {
    double area = 0;       // of the occupied cells
    double rectangle = 0;  // of the inliers' bounding rectangle, in their principal axes
  };

  // The points of `alive` (the remaining ones, in index order) within
  // `distance` of the plane, in index order, tested on the run's workers
  // (each part in order, parts in order). Face on, within
  // `face_on_distance` times the cosine of incidence: off * |p| <=
  // face_on * |n.p|, which |n.p| <= |p| rules out (without the square
  // root) once off exceeds face_on by more than rounding can move either,
  // for a finite p other than the origin (there both sides are 0, or
  // infinite, and the test passes).
  static std::vector<int> remaining_within(const PointCloud& cloud, const Eigen::Vector4d& plane, const std::vector<int>& alive,
                                           double distance, double face_on_distance, int threads) {
    const std::size_t n = alive.size();
    // A worker is worth starting for a large part only (tens of microseconds each).
    const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), std::max<std::size_t>(1, n / 50000));
    const bool face_on = face_on_distance > distance;
    const double beyond_face_on = face_on_distance * (1 + 1e-6);
    std::vector<std::vector<int>> found(parts);
    parallel_tasks(parts, threads, [&](std::size_t part) {
      for (std::size_t k = n * part / parts; k < n * (part + 1) / parts; ++k) {
        const int i = alive[k];
        const Eigen::Vector3d p = cloud.points[static_cast<std::size_t>(i)].cast<double>();
        const double off = std::abs(plane.head<3>().dot(p) + plane[3]);
        const bool ruled_out = off > beyond_face_on && p.squaredNorm() > 0 && p.allFinite();
        if (off <= distance || (face_on && !ruled_out && off * p.norm() <= face_on_distance * std::abs(plane.head<3>().dot(p))))
          found[part].push_back(i);
      }
    });
    std::vector<int> inliers = std::move(found[0]);
    for (std::size_t part = 1; part < parts; ++part) inliers.insert(inliers.end(), found[part].begin(), found[part].end());
    return inliers;
  }

  Coverage covered_area(const PointCloud& cloud, const std::vector<int>& indices, const Eigen::Vector3d& normal) const {
    const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
    std::vector<Eigen::Vector2d> flat;
    flat.reserve(indices.size());
    std::vector<std::pair<long, long>> cells;
    cells.reserve(indices.size());
    long lo_u = std::numeric_limits<long>::max(), hi_u = std::numeric_limits<long>::min(), lo_v = lo_u, hi_v = hi_u;
    for (int i : indices) {
      const Eigen::Vector3d p = cloud.points[i].cast<double>();
      flat.emplace_back(p.dot(u), p.dot(v));
      cells.emplace_back(static_cast<long>(std::floor(flat.back().x() / cell_)), static_cast<long>(std::floor(flat.back().y() / cell_)));
      lo_u = std::min(lo_u, cells.back().first), hi_u = std::max(hi_u, cells.back().first);
      lo_v = std::min(lo_v, cells.back().second), hi_v = std::max(hi_v, cells.back().second);
    }
    return {static_cast<double>(distinct_cells(cells, lo_u, hi_u, lo_v, hi_v)) * cell_ * cell_, smallest_rectangle(flat)};
  }

  // Occupied cells: a table over their bounding range when it is small
  // enough (a sort costs far more), else sorted and made unique (a
  // std::set costs a node per point).
  static std::size_t distinct_cells(std::vector<std::pair<long, long>>& cells, long lo_u, long hi_u, long lo_v, long hi_v) {
    if (cells.empty()) return 0;
    const double span = (static_cast<double>(hi_u) - lo_u + 1) * (static_cast<double>(hi_v) - lo_v + 1);
    if (span <= 3.3e7) {
      const std::size_t width = static_cast<std::size_t>(hi_v - lo_v + 1);
      std::vector<char> seen(static_cast<std::size_t>(span), 0);
      std::size_t count = 0;
      for (const auto& c : cells) {
        char& s = seen[static_cast<std::size_t>(c.first - lo_u) * width + static_cast<std::size_t>(c.second - lo_v)];
        count += !s;
        s = 1;
      }
      return count;
    }
    std::sort(cells.begin(), cells.end());
    return static_cast<std::size_t>(std::unique(cells.begin(), cells.end()) - cells.begin());
  }

  // The smallest bounding rectangle over orientations 2 deg apart: a
  // square floor patch must not look half empty because it is seen
  // askew (principal axes of a square are arbitrary). The extremes along
  // any direction lie on the points' convex hull, so the points well
  // inside the octagon of their extremes along eight directions are left
  // out first: the same extremes, from the same arithmetic, at a fraction
  // of the cost on a floor of a hundred thousand points.
  double smallest_rectangle(const std::vector<Eigen::Vector2d>& flat) const {
    std::vector<Eigen::Vector2d> octagon;
    if (!flat.empty()) {
      // The eight extremes in one pass; each point's projections are
      // computed once (the first point that reaches the largest wins).
      Eigen::Vector2d directions[8];
      double best_value[8];
      std::size_t best[8];
      for (int k = 0; k < 8; ++k) {
        directions[k] = Eigen::Vector2d(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
        best_value[k] = directions[k].dot(flat[0]);
        best[k] = 0;
      }
      for (std::size_t i = 1; i < flat.size(); ++i)
        for (int k = 0; k < 8; ++k) {
          const double value = directions[k].dot(flat[i]);
          if (value > best_value[k]) best_value[k] = value, best[k] = i;
        }
      for (int k = 0; k < 8; ++k)
        if (octagon.empty() || flat[best[k]] != octagon.back()) octagon.push_back(flat[best[k]]);
      while (octagon.size() > 1 && octagon.front() == octagon.back()) octagon.pop_back();
    }
    std::vector<Eigen::Vector2d> outline;
    if (octagon.size() >= 3) {
      // Inside by a micrometre: far more than rounding can move a projection.
      const std::size_t corners = octagon.size();
      std::vector<Eigen::Vector2d> edges(corners);
      std::vector<double> margins(corners);
      for (std::size_t e = 0; e < corners; ++e) {
        edges[e] = octagon[(e + 1) % corners] - octagon[e];
        margins[e] = 1e-6 * edges[e].norm();
      }
      const auto inside = [&](const Eigen::Vector2d& q) {
        for (std::size_t e = 0; e < corners; ++e) {
          const Eigen::Vector2d w = q - octagon[e];
          if (edges[e].x() * w.y() - edges[e].y() * w.x() <= margins[e]) return false;
        }
        return true;
      };
      for (const auto& q : flat)
        if (!inside(q)) outline.push_back(q);
    }
    const std::vector<Eigen::Vector2d>& points = octagon.size() >= 3 ? outline : flat;
    double rectangle = 1e300;
    for (int step = 0; step < 45; ++step) {
      const double a = step * M_PI / 90.0, c = std::cos(a), s = std::sin(a);
      double lo_u = 1e300, hi_u = -1e300, lo_v = 1e300, hi_v = -1e300;
      for (const auto& q : points) {
        const double pu = c * q.x() + s * q.y(), pv = -s * q.x() + c * q.y();
        lo_u = std::min(lo_u, pu), hi_u = std::max(hi_u, pu), lo_v = std::min(lo_v, pv), hi_v = std::max(hi_v, pv);
      }
      rectangle = std::min(rectangle, (hi_u - lo_u + cell_) * (hi_v - lo_v + cell_));
    }
    return rectangle;
  }

  double distance_ = 0.02, min_area_ = 1.5, min_dense_area_ = 0.3, min_fill_ = 0.5, cell_ = 0.02;
  std::int64_t min_inliers_ = 200, max_planes_ = 12, max_kept_ = 4, max_iterations_ = 500;
  std::uint64_t seed_ = 1;
  bool adaptive_ = false, along_beams_ = false, own_ransac_ = false;
  std::size_t max_fit_points_ = 0;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemovePlanes)
}  // namespace ladderflow
