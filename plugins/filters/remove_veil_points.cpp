// filters.remove_veil_points: removes the veil of mixed pixels a scanner
// strings along its beams behind every depth edge (a beam that grazes a
// rail returns a range between the rail and the wall behind). Close to a
// ladder the veil can be a third of its cluster's points, and makes a
// ladder in front of a wall look as thick as the gap.
// A veil is a sheet that contains the beams: around a veil point the
// neighbours spread over a plane whose normal is square to the line of
// sight (or, where only one beam's column is left, along a line that is
// the line of sight). A surface seen that edge-on gives too little to use
// either. A rail is a line across the beams, and is kept: the plane of a
// line has no normal to judge (PCL's ShadowPoints judges every normal, so
// it removes thin rails seen from afar; it also multiplies the cosine by
// the range).
//
// The veil also holds a sparse, far ladder together: ladder.yaml therefore
// keeps it, and only measures the clusters' thickness without it
// (`surface` -> filters.remove_large_clusters).
//
// The neighbours come from a grid (common/radius_grid.hpp: the same lists
// as PCL's FlannSearch, several times faster for one radius); `search:
// flann` keeps the k-d tree. Points are judged on the run's workers.
//
//   - id: veil
//     type: filters.remove_veil_points
//     params: {radius_m: 0.08, max_cosine: 0.2}
//   edges: [planes.out -> veil.in, veil.surface -> nonplanar.surface]
#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "../common/parallel.hpp"
#include "../common/pcl_conversions.hpp"
#include "../common/radius_grid.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveVeilPoints : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_veil_points", "Removes mixed pixels strung along the beams behind depth edges (veil points).");
    c.input("in", PortType::Cloud, "the points, sensor at the origin");
    c.output("out", PortType::Cloud, "the points, less the veil");
    c.output("surface", PortType::Indices, "the indices in `in` of the points kept");
    c.output("removed", PortType::Integer, "points removed");
    c.real("radius_m", 0.08, "neighbourhood radius").range(1e-3, 10).with_unit("m");
    c.real("max_cosine", 0.2, "a planar neighbourhood is a veil when |cos(normal, line of sight)| is below this").range(0, 1);
    c.integer("min_neighbours", 6, "fewer neighbours: kept (too few to judge)").range(3, 1e6);
    c.string("search", std::string("grid"), "neighbour search: grid (cells one radius wide) or flann (PCL's FlannSearch); the same neighbours");
    return c;
  }

  void configure(const Params& p) override {
    radius_ = p.real("radius_m");
    max_cosine_ = p.real("max_cosine");
    min_neighbours_ = static_cast<std::size_t>(p.integer("min_neighbours"));
    const std::string search = p.string("search");
    if (search != "grid" && search != "flann") throw std::invalid_argument("search must be grid or flann, not '" + search + "'");
    grid_ = search == "grid";
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    PointCloud out;
    std::int64_t removed = 0;
    Indices surface;
    if (cloud.size() >= 3) {
      std::vector<char> veil(cloud.size(), 0);
      if (grid_) {
        visit_neighbourhoods(cloud.points, radius_, worker_threads(context),
                             [&](std::size_t i, const std::vector<int>& near) { veil[i] = is_veil(cloud, i, near); });
      } else {
        const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
        pcl::search::FlannSearch<pcl::PointXYZ> index;  // one batch: see common/nearest_distances.hpp
        index.setInputCloud(pcl_cloud);
        std::vector<pcl::Indices> neighbours;
        std::vector<std::vector<float>> squared;
        index.radiusSearch(*pcl_cloud, pcl::Indices(), radius_, neighbours, squared);
        for (std::size_t i = 0; i < cloud.size(); ++i) veil[i] = is_veil(cloud, i, neighbours[i]);
      }
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (veil[i]) {
          ++removed;
        } else {
          out.points.push_back(cloud.points[i]);
          surface.values.push_back(static_cast<int>(i));
        }
      }
    } else {
      out = cloud;
      for (std::size_t i = 0; i < cloud.size(); ++i) surface.values.push_back(static_cast<int>(i));
    }
    char line[96];
    std::snprintf(line, sizeof(line), "%lld veil points removed of %zu", static_cast<long long>(removed), cloud.size());
    context.note(line);
    context.output("out", std::move(out));
    context.output("surface", std::move(surface));
    context.output("removed", removed);
  }

 private:
  template <class Neighbours>
  bool is_veil(const PointCloud& cloud, std::size_t i, const Neighbours& near) const {
    if (near.size() < min_neighbours_) return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k : near) mean += cloud.points[k].cast<double>();
    mean /= static_cast<double>(near.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int k : near) {
      const Eigen::Vector3d d = cloud.points[k].cast<double>() - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d l = solver.eigenvalues();  // ascending
    if (!(l[2] > 0)) return false;
    const Eigen::Vector3d ray = cloud.points[i].cast<double>().normalized();
    if (l[1] < 0.2 * l[2]) return std::abs(solver.eigenvectors().col(2).dot(ray)) > 0.95;  // a line: a veil only along the beam
    if (l[0] > 0.3 * l[1]) return false;                                                 // not flat: no normal to judge
    return std::abs(solver.eigenvectors().col(0).dot(ray)) < max_cosine_;
  }

  double radius_ = 0.08, max_cosine_ = 0.2;
  std::size_t min_neighbours_ = 6;
  bool grid_ = true;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveVeilPoints)
}  // namespace ladderflow
