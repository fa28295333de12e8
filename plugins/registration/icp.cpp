// registration.icp: the paper's rough estimation (section 2.2.4, Eq. 8):
// PCL's IterativeClosestPoint aligning the model's key-points (source) to
// the scene's (target). The result maps model-frame points into the sensor
// frame: T_sensor_model.
//
// Without an `initial` pose (the paper gives none), ICP starts from the
// model's key-point centroid moved onto the scene's, the model upright as
// it is in its own frame (z up, like the sensor's), turned by
// `initial_yaw_deg`. In the second pass of the ladder graphs a feedback
// edge supplies the rough pose instead.
//
// `keypoint_form` says which reading of the paper's key-point is aligned:
// `sum`, the points K = G + c S as 3-vectors (PCL's ICP moves all of K,
// the offset c S included); `concat`, the 6-vectors (G, c S) from the
// key-points' centroids and features: pairs by nearest neighbour in six
// dimensions, the transform estimated on G alone (feature_icp.hpp), so
// the features, invariant to the ladder's motion, only tell which
// key-points match. Feed it key-points made with the same form.
//
//   - id: icp
//     type: registration.icp
//     params: {max_correspondence_m: 1.0, max_iterations: 100, keypoint_form: sum}
#include <pcl/registration/icp.h>

#include "../common/pcl_conversions.hpp"
#include "../common/pcl_quiet.hpp"
#include "feature_icp.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class Icp : public Node {
 public:
  static Contract contract() {
    Contract c("registration.icp", "ICP of model key-points onto scene key-points (Eq. 8): PCL ICP on K = G + c S, or on (G, c S).");
    c.input("source", PortType::Keypoints, "the model's key-points (model frame)");
    c.input("target", PortType::Keypoints, "the scene's key-points (sensor frame)");
    c.optional_input("initial", PortType::Pose, "the starting T_sensor_model (default: centroids aligned)");
    c.output("pose", PortType::Pose, "T_sensor_model");
    c.output("fitness", PortType::Scalar,
             "mean squared distance of each model key-point to its nearest scene key-point at the pose (PCL "
             "getFitnessScore; six dimensions with concat), m^2");
    c.output("converged", PortType::Boolean, "whether ICP converged");
    c.real("max_correspondence_m", 1.0, "pairs farther apart are not matched").range(1e-6, 1e6).with_unit("m");
    c.integer("max_iterations", 100, "ICP iterations").range(1, 1e6);
    c.real("transformation_epsilon", 1e-8, "stop when the transform changes less than this").range(0, 1);
    c.real("initial_yaw_deg", 0.0, "yaw of the model when no initial pose is given").range(-360, 360).with_unit("deg");
    c.string("keypoint_form", std::string("sum"),
             "sum: align the points K = G + c S (PCL ICP); concat: pair the 6-vectors (G, c S) of centroids and "
             "features by nearest neighbour, estimate the transform on G alone");
    return c;
  }

  void configure(const Params& p) override {
    max_distance_ = p.real("max_correspondence_m");
    iterations_ = static_cast<int>(p.integer("max_iterations"));
    epsilon_ = p.real("transformation_epsilon");
    yaw_ = p.real("initial_yaw_deg") * M_PI / 180.0;
    const std::string& form = p.string("keypoint_form");
    if (form != "sum" && form != "concat") throw std::invalid_argument("keypoint_form must be sum or concat, not '" + form + "'");
    concat_ = form == "concat";
  }

  void process(ProcessContext& context) override {
    const auto& source = context.input<KeypointSet>("source");
    const auto& target = context.input<KeypointSet>("target");
    if (concat_) check_concat(source, "source"), check_concat(target, "target");
    Eigen::Matrix4f initial = Eigen::Matrix4f::Identity();
    if (context.has_input("initial")) {
      initial = context.input<Pose>("initial").matrix.cast<float>();
    } else if (source.size() && target.size()) {
      initial.topLeftCorner<3, 3>() = Eigen::AngleAxisf(static_cast<float>(yaw_), Eigen::Vector3f::UnitZ()).toRotationMatrix();
      // With concat the centroids are what moves; with sum, K.
      const auto& from = concat_ ? source.centroids : source.points;
      const auto& to = concat_ ? target.centroids : target.points;
      initial.topRightCorner<3, 1>() = centroid(to) - initial.topLeftCorner<3, 3>() * centroid(from);
    }
    if (source.size() < 3 || target.size() < 3) {
      context.note("too few key-points for ICP (" + std::to_string(source.size()) + " model, " +
                   std::to_string(target.size()) + " scene)");
      context.output("pose", Pose{initial.cast<double>()});
      context.output("fitness", std::numeric_limits<double>::infinity());
      context.output("converged", false);
      return;
    }
    if (concat_) {
      const FeatureIcpResult r = feature_icp(source.centroids, source.features, target.centroids, target.features,
                                             initial.cast<double>(), max_distance_, iterations_, epsilon_);
      context.note(r.converged ? std::to_string(r.iterations) + " iterations, " + std::to_string(r.pairs) + " of " +
                                     std::to_string(source.size()) + " key-points paired"
                               : "fewer than 3 key-point pairs within " + std::to_string(max_distance_) +
                                     " m (six dimensions)");
      context.output("pose", Pose{r.pose});
      context.output("fitness", r.fitness);
      context.output("converged", r.converged);
      return;
    }
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
    icp.setInputSource(pcl_bridge::to_pcl(source.points));
    icp.setInputTarget(pcl_bridge::to_pcl(target.points));
    icp.setMaxCorrespondenceDistance(max_distance_);
    icp.setMaximumIterations(iterations_);
    icp.setTransformationEpsilon(epsilon_);
    pcl::PointCloud<pcl::PointXYZ> aligned;
    {
      const QuietPcl quiet;
      icp.align(aligned, initial);
    }
    if (!icp.hasConverged()) context.note("ICP did not converge (too few key-point pairs within the correspondence distance)");
    context.output("pose", Pose{icp.getFinalTransformation().cast<double>()});
    context.output("fitness", icp.getFitnessScore());
    context.output("converged", icp.hasConverged());
  }

 private:
  static void check_concat(const KeypointSet& keys, const std::string& port) {
    if (keys.centroids.size() != keys.size() || keys.features.size() != keys.size())
      throw std::runtime_error("keypoint_form concat needs a centroid and features per key-point on '" + port + "' (" +
                               std::to_string(keys.size()) + " key-points, " + std::to_string(keys.centroids.size()) +
                               " centroids, " + std::to_string(keys.features.size()) + " features)");
  }

  static Eigen::Vector3f centroid(const std::vector<Eigen::Vector3f>& points) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const auto& p : points) sum += p;
    return sum / static_cast<float>(points.size());
  }

  double max_distance_ = 1.0, epsilon_ = 1e-8, yaw_ = 0;
  int iterations_ = 100;
  bool concat_ = false;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(Icp)
}  // namespace ladderflow
