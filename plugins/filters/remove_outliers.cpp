// filters.remove_outliers: the paper's noise removal (section 2.2.2), by
// PCL's StatisticalOutlierRemoval (points whose mean distance to their k
// neighbours is far above the cloud's) or by counting neighbours within a
// radius: `radius` asks FLANN for every point's neighbours in one batch
// (see common/nearest_distances.hpp for why), `radius_pcl` is PCL's
// RadiusOutlierRemoval, one query per point, with the same result.
//
//   - id: denoise
//     type: filters.remove_outliers
//     params: {method: statistical, k: 20, stddev: 1.0}
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>

#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>

#include "../common/cloud_ops.hpp"
#include "../common/pcl_conversions.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveOutliers : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_outliers", "Removes isolated points (PCL statistical or radius outlier removal).");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::Cloud, "the inliers");
    c.string("method", std::string("statistical"), "statistical, radius or radius_pcl (the same test by PCL, slower)");
    c.integer("k", 20, "statistical: neighbours per point").range(1, 10000);
    c.real("stddev", 1.0, "statistical: keep points within mean + stddev * sigma").range(0, 100);
    c.real("radius_m", 0.05, "radius: neighbourhood radius").range(0.0001, 100).with_unit("m");
    c.integer("min_neighbours", 5, "radius: fewer neighbours makes an outlier").range(0, 100000);
    return c;
  }

  void configure(const Params& p) override {
    method_ = p.string("method");
    if (method_ != "statistical" && method_ != "radius" && method_ != "radius_pcl")
      throw std::invalid_argument("method must be statistical, radius or radius_pcl, not '" + method_ + "'");
    k_ = static_cast<int>(p.integer("k"));
    stddev_ = p.real("stddev");
    radius_ = p.real("radius_m");
    min_neighbours_ = static_cast<int>(p.integer("min_neighbours"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    if (cloud.size() == 0) {
      context.output("out", PointCloud{});
      return;
    }
    const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
    pcl::Indices kept;
    if (method_ == "statistical") {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
      filter.setInputCloud(pcl_cloud);
      filter.setMeanK(std::min<int>(k_, static_cast<int>(cloud.size()) - 1 > 0 ? static_cast<int>(cloud.size()) - 1 : 1));
      filter.setStddevMulThresh(stddev_);
      filter.filter(kept);
    } else if (method_ == "radius") {
      // As PCL: a point stays when it has min_neighbours others within the
      // radius (the search counts the point itself, hence the + 1).
      pcl::search::FlannSearch<pcl::PointXYZ> index(false);
      index.setInputCloud(pcl_cloud);
      std::vector<pcl::Indices> neighbours;
      std::vector<std::vector<float>> squared;
      index.radiusSearch(*pcl_cloud, pcl::Indices(), radius_, neighbours, squared, static_cast<unsigned>(min_neighbours_ + 1));
      for (std::size_t i = 0; i < cloud.size(); ++i)
        if (static_cast<int>(neighbours[i].size()) > min_neighbours_) kept.push_back(static_cast<int>(i));
    } else {
      pcl::RadiusOutlierRemoval<pcl::PointXYZ> filter;
      filter.setInputCloud(pcl_cloud);
      filter.setRadiusSearch(radius_);
      filter.setMinNeighborsInRadius(min_neighbours_);
      filter.filter(kept);
    }
    context.output("out", select(cloud, std::vector<int>(kept.begin(), kept.end())));
  }

 private:
  std::string method_;
  int k_ = 20, min_neighbours_ = 5;
  double stddev_ = 1.0, radius_ = 0.05;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveOutliers)
}  // namespace ladderflow
