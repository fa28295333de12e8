// filters.remove_round_walls: the wall of a round room around the sensor
// (inside a tower or a tank), which plane removal cannot take: every plane
// through a curved wall is a chord, and the one through its two sides
// also cuts the ladder standing in front of it. In a level frame (z
// against gravity, geometry.gravity_frame) a round wall is a circle in x,
// y where the scan reaches high: the columns of a `cell_m` grid whose
// points span `min_height_m` or more are fitted with a circle by PCL's
// RANSAC (SampleConsensusModelCircle2D), in a seeded order. The circle is
// a wall when it holds `min_share` of those columns, spans `min_arc_deg`
// around its centre and has the sensor inside it; its points within
// `distance_m` of the cylinder go, or within 3 sigma of the wall's own
// spread about it, up to `max_distance_m`. The straight walls of a box room fall
// on no circle that holds half of their columns.
//
//   - id: round_wall
//     type: filters.remove_round_walls
//     params: {distance_m: 0.05, max_distance_m: 0.1, seed: "${seed}"}
//   edges: [downsample.out -> round_wall.in, round_wall.out -> planes.in]
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_circle.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <unordered_map>

#include "../common/cloud_ops.hpp"
#include "../common/pcl_quiet.hpp"
#include "../common/seeded_order.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveRoundWalls : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_round_walls",
               "Removes the wall of a round room around the sensor (a vertical cylinder, level frame), by PCL's RANSAC circle fit.");
    c.input("in", PortType::Cloud, "the cloud, in a level frame (z against gravity, the sensor at the origin)");
    c.output("out", PortType::Cloud, "the points not on the round wall (all of them when there is none)");
    c.output("radius_m", PortType::Scalar, "the round wall's radius, NaN when there is none");
    c.real("distance_m", 0.05, "points this close to the cylinder are the wall's...").range(0.001, 1).with_unit("m");
    c.real("max_distance_m", 0.1, "... or up to this close, 3 sigma of the wall's own spread about it (its range noise); keep it "
           "under a fixed ladder's standoff").range(0.001, 1).with_unit("m");
    c.real("cell_m", 0.05, "the x, y grid's cell, and the circle fit's inlier distance").range(0.005, 1).with_unit("m");
    c.real("min_height_m", 1.0, "a column is wall-like when its points span this much height").range(0, 100).with_unit("m");
    c.real("min_radius_m", 0.8, "smallest round room").range(0.01, 1000).with_unit("m");
    c.real("max_radius_m", 8.0, "largest round room").range(0.01, 1000).with_unit("m");
    c.real("min_share", 0.5, "share of the wall-like columns the circle must hold").range(0, 1);
    c.real("min_arc_deg", 120, "the circle's columns must span this much of it, in 10 deg sectors").range(0, 360).with_unit("deg");
    c.integer("max_iterations", 500, "RANSAC iterations").range(1, 1e7);
    c.integer("seed", 1, "random seed (orders the columns PCL samples from)").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    distance_ = p.real("distance_m");
    max_distance_ = std::max(distance_, p.real("max_distance_m"));
    cell_ = p.real("cell_m");
    min_height_ = p.real("min_height_m");
    min_radius_ = p.real("min_radius_m");
    max_radius_ = p.real("max_radius_m");
    if (min_radius_ > max_radius_) throw std::invalid_argument("min_radius_m is above max_radius_m");
    min_share_ = p.real("min_share");
    min_arc_ = p.real("min_arc_deg");
    max_iterations_ = static_cast<int>(p.integer("max_iterations"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    const auto circle = find_round_wall(cloud, context);
    if (!circle) {
      context.output("out", cloud);
      context.output("radius_m", std::numeric_limits<double>::quiet_NaN());
      return;
    }
    const double cx = (*circle)[0], cy = (*circle)[1], r = (*circle)[2];
    const auto off_wall = [&](const Eigen::Vector3f& p) { return std::abs(std::hypot(p.x() - cx, p.y() - cy) - r); };
    // The wall's own spread: the median distance of the points near it is
    // 0.674 sigma of the range noise; the band is 3 sigma, within limits.
    std::vector<double> near;
    for (const auto& p : cloud.points)
      if (const double d = off_wall(p); d <= max_distance_) near.push_back(d);
    double distance = distance_;
    if (!near.empty()) {
      std::nth_element(near.begin(), near.begin() + static_cast<long>(near.size() / 2), near.end());
      distance = std::clamp(3 * near[near.size() / 2] / 0.674, distance_, max_distance_);
    }
    std::vector<int> kept;
    kept.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (!(off_wall(cloud.points[i]) <= distance)) kept.push_back(static_cast<int>(i));
    char line[200];
    std::snprintf(line, sizeof(line), "round wall: radius %.2f m, centre (%.2f, %.2f) m: %zu points within %.0f mm removed", r, cx,
                  cy, cloud.size() - kept.size(), 1000 * distance);
    context.note(line);
    context.output("out", select(cloud, kept));
    context.output("radius_m", r);
  }

 private:
  // The circle (centre x, y, radius) of a round wall, if the scan shows one.
  std::optional<Eigen::Vector3d> find_round_wall(const PointCloud& cloud, ProcessContext& context) const {
    struct Column {
      double x = 0, y = 0;
      float low = std::numeric_limits<float>::max(), high = std::numeric_limits<float>::lowest();
      std::size_t count = 0;
      void add(const Eigen::Vector3f& p) {
        x += p.x(), y += p.y(), ++count;
        low = std::min(low, p.z()), high = std::max(high, p.z());
      }
    };
    struct Cell {
      std::int64_t gx, gy;
    };
    std::vector<Cell> cells(cloud.size(), Cell{0, 0});
    std::vector<char> usable(cloud.size(), 0);
    std::int64_t lo_x = std::numeric_limits<std::int64_t>::max(), lo_y = lo_x, hi_x = std::numeric_limits<std::int64_t>::min(), hi_y = hi_x;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const auto& p = cloud.points[i];
      if (!p.allFinite()) continue;
      const double gx = std::floor(p.x() / cell_), gy = std::floor(p.y() / cell_);
      if (std::abs(gx) > 1e6 || std::abs(gy) > 1e6) continue;
      cells[i] = {static_cast<std::int64_t>(gx), static_cast<std::int64_t>(gy)};
      usable[i] = 1;
      lo_x = std::min(lo_x, cells[i].gx), hi_x = std::max(hi_x, cells[i].gx);
      lo_y = std::min(lo_y, cells[i].gy), hi_y = std::max(hi_y, cells[i].gy);
    }
    // The tall columns in (x, y) cell order, so the seeded order below
    // depends on neither the table nor the hash map. A dense table when the
    // cloud spans few enough cells (the search volume's 16 x 16 m is 100k)
    // for its points (a wide, sparse scan would zero a table far larger
    // than itself), a hash map otherwise; each sums a column's points in
    // cloud order.
    std::vector<std::pair<std::int64_t, Eigen::Vector2d>> tall;
    const auto keep = [&](std::int64_t key, const Column& c) {
      if (c.count && c.high - c.low >= min_height_) tall.emplace_back(key, Eigen::Vector2d(c.x / c.count, c.y / c.count));
    };
    const auto key_of = [](std::int64_t gx, std::int64_t gy) { return gx * 4000003 + gy; };
    const double span_cells = static_cast<double>(hi_x - lo_x + 1) * static_cast<double>(hi_y - lo_y + 1);
    if (lo_x <= hi_x && span_cells <= 4e6 && span_cells <= 8.0 * static_cast<double>(cloud.size()) + 1e5) {
      const std::size_t ny = static_cast<std::size_t>(hi_y - lo_y + 1);
      std::vector<Column> table(static_cast<std::size_t>(hi_x - lo_x + 1) * ny);
      for (std::size_t i = 0; i < cloud.size(); ++i)
        if (usable[i]) table[static_cast<std::size_t>(cells[i].gx - lo_x) * ny + static_cast<std::size_t>(cells[i].gy - lo_y)].add(cloud.points[i]);
      for (std::size_t k = 0; k < table.size(); ++k)
        keep(key_of(lo_x + static_cast<std::int64_t>(k / ny), lo_y + static_cast<std::int64_t>(k % ny)), table[k]);
    } else {
      std::unordered_map<std::int64_t, Column> columns;
      for (std::size_t i = 0; i < cloud.size(); ++i)
        if (usable[i]) columns[key_of(cells[i].gx, cells[i].gy)].add(cloud.points[i]);
      for (const auto& [key, c] : columns) keep(key, c);
      std::sort(tall.begin(), tall.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    if (tall.size() < 30) return std::nullopt;
    pcl::PointCloud<pcl::PointXYZ>::Ptr flat(new pcl::PointCloud<pcl::PointXYZ>);
    for (int k : seeded_permutation(tall.size(), seed_))
      flat->push_back(pcl::PointXYZ(static_cast<float>(tall[k].second.x()), static_cast<float>(tall[k].second.y()), 0.0f));
    pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>::Ptr model(new pcl::SampleConsensusModelCircle2D<pcl::PointXYZ>(flat));
    model->setRadiusLimits(min_radius_, max_radius_);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, cell_);
    ransac.setMaxIterations(max_iterations_);
    {
      // Columns along a straight wall make collinear draws, which PCL reports on stderr one by one.
      const QuietPcl quiet;
      if (!ransac.computeModel()) return std::nullopt;
    }
    pcl::Indices inliers;
    ransac.getInliers(inliers);
    Eigen::VectorXf coefficients;
    ransac.getModelCoefficients(coefficients);
    if (coefficients.size() != 3) return std::nullopt;
    Eigen::VectorXf refined;
    model->optimizeModelCoefficients(inliers, coefficients, refined);
    if (refined.size() == 3 && refined.allFinite() && refined[2] >= min_radius_ && refined[2] <= max_radius_) {
      coefficients = refined;
      model->selectWithinDistance(coefficients, cell_, inliers);
    }
    const Eigen::Vector3d circle = coefficients.cast<double>();
    const double share = static_cast<double>(inliers.size()) / static_cast<double>(tall.size());
    std::vector<char> sectors(36, 0);
    for (auto i : inliers) {
      const double angle = std::atan2((*flat)[i].y - circle[1], (*flat)[i].x - circle[0]);
      sectors[std::min<std::size_t>(35, static_cast<std::size_t>((angle + M_PI) / (2 * M_PI) * 36))] = 1;
    }
    const double arc = 10.0 * static_cast<double>(std::count(sectors.begin(), sectors.end(), 1));
    const bool inside = std::hypot(circle[0], circle[1]) < circle[2];
    char line[200];
    std::snprintf(line, sizeof(line), "best circle: radius %.2f m, %zu of %zu wall-like columns (%.0f%%), %.0f deg of arc, sensor %s",
                  circle[2], inliers.size(), tall.size(), 100 * share, arc, inside ? "inside" : "outside");
    if (share >= min_share_ && arc >= min_arc_ && inside) return circle;
    context.note(std::string(line) + ": no round wall");
    return std::nullopt;
  }

  double distance_ = 0.05, max_distance_ = 0.1, cell_ = 0.05, min_height_ = 1.0, min_radius_ = 0.8, max_radius_ = 8.0;
  double min_share_ = 0.5, min_arc_ = 120;
  int max_iterations_ = 500;
  std::uint64_t seed_ = 1;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveRoundWalls)
}  // namespace ladderflow
