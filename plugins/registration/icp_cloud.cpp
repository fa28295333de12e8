// registration.icp_cloud: fine refinement on full-resolution points (issue:
// "step 2, inside the small box"): point-to-plane ICP (PCL
// IterativeClosestPointWithNormals) of the side of the model the sensor can
// see onto the scene, with a shrinking correspondence distance so that
// clutter near the ladder stops pulling once the fit is close (a
// hard-threshold robust kernel). With `floor_z`, the result slides along
// its rails until the foot is on the floor again.
//
//   - id: refine
//     type: registration.icp_cloud
//     params: {distances_m: [0.08, 0.04, 0.02]}
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cstdio>

#include "../common/depth_buffer.hpp"
#include "../common/ladder_dimensions.hpp"
#include "../common/pcl_conversions.hpp"
#include "../common/pcl_quiet.hpp"
#include "../common/point_shape.hpp"
#include "../common/rotation.hpp"
#include "batch_correspondences.hpp"
#include "../common/visible_model.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class IcpCloud : public Node {
 public:
  static Contract contract() {
    Contract c("registration.icp_cloud", "Point-to-plane ICP of the visible model side onto scene points (PCL), robust schedule.");
    c.input("model", PortType::CloudNormals, "model points with outward normals, model frame");
    c.input("scene", PortType::CloudNormals, "scene points with normals, sensor frame");
    c.input("initial", PortType::Pose, "starting T_sensor_model");
    c.optional_input("floor_z", PortType::Scalar, "floor height in the sensor frame (NaN: unknown)");
    c.output("pose", PortType::Pose, "refined T_sensor_model");
    c.output("rms_m", PortType::Scalar, "RMS distance of the final correspondences");
    c.output("converged", PortType::Boolean, "whether the last stage converged");
    c.reals("distances_m", {0.08, 0.04, 0.02}, "correspondence distance of each stage, largest first").range(1e-4, 10).with_unit("m");
    c.integer("iterations", 15, "ICP iterations per stage").range(1, 10000);
    c.integer("max_source_points", 0,
              "fit at most this many of the visible model points, every k-th (0: all): the cost of ICP is its "
              "nearest-neighbour queries, and a thousand points pin six degrees of freedom as well as five thousand")
        .range(0, 1e9);
    c.boolean("symmetric", false,
              "PCL's symmetric point-to-plane objective (model and scene normals both), instead of the scene's normals "
              "alone: noisy scans give noisy scene normals");
    c.real("min_facing_cosine", 0.05,
           "fit a model point when its normal faces the sensor at least this much (cosine): a surface seen at a "
           "grazing angle, like a rail's side, is barely sampled by a scan, and fitting it pulls the model forward "
           "(docs/results.md: 0.3 trades two found ladders in 93 for 0.7 mm of median error)")
        .range(-1, 1);
    c.boolean("keep_better", true,
              "keep the starting pose when more of the visible model lies within the last distance of the scene there "
              "than at the refined pose");
    c.boolean("snap_to_floor", true, "slide the result along its z axis so its origin is on the floor");
    c.real("upright_short_views_deg", 0,
           "when the model points the scene matches span less than short_view_m along the rails (a fixed ladder seen "
           "close up, both ends out of view), the fit pins its lean poorly, and the origin far below swings with it: a "
           "lean under this many degrees is then taken as none, the rails turned onto the cloud frame's z (up, in a "
           "level frame) about the matched points; 0: off")
        .range(0, 90)
        .with_unit("deg");
    c.real("short_view_m", 1.2, "see upright_short_views_deg").range(0, 100).with_unit("m");
    c.boolean("level_rungs", false,
              "turn the result about its face's normal until its rungs are level in the cloud frame (a level frame: a "
              "standing ladder leans back, never sideways; a noisy partial view lets ICP roll it)");
    c.boolean("wall_yaw", false,
              "when a flat upright wall shows 8 to 40 cm behind the result's face, turn it about the vertical until its face "
              "is parallel to the wall (a fixed ladder's brackets hold it so; a noisy short view leaves its yaw loose)");
    c.real("upright_by_a_wall_deg", 0,
           "with wall_yaw: when the wall is found behind the face, a lean under this many degrees is taken as none, "
           "whatever the view's span (a ladder on brackets stands upright: seen close up over a metre or two, ICP "
           "leaves its lean loose by a degree or so, and the origin on the floor far below swings with it, where "
           "the level frame's up is good to a hundredth of a degree on most scans); 0: off")
        .range(0, 90)
        .with_unit("deg");
    c.boolean("rung_phase_search", false,
              "with no floor known, first slide the start along its rails (2 cm steps, within half a rung pitch) to where "
              "the most model points find the scene: ICP's correspondences are shorter than the gap between rungs");
    c.string("rung_phase_from", std::string("model"),
             "model or rungs: the share rung_phase_search maximises, of the whole visible model or of its points between "
             "the rails (the rails fit at every phase, and how a sparse lidar's rings cross them can outweigh the rungs)");
    return c;
  }

  void configure(const Params& p) override {
    distances_ = p.reals("distances_m");
    if (distances_.empty()) throw std::invalid_argument("distances_m needs at least one distance");
    iterations_ = static_cast<int>(p.integer("iterations"));
    snap_ = p.boolean("snap_to_floor");
    max_source_points_ = static_cast<std::size_t>(p.integer("max_source_points"));
    keep_better_ = p.boolean("keep_better");
    min_facing_cosine_ = static_cast<float>(p.real("min_facing_cosine"));
    symmetric_ = p.boolean("symmetric");
    upright_within_ = p.real("upright_short_views_deg") * M_PI / 180.0;
    short_view_ = p.real("short_view_m");
    rung_phase_ = p.boolean("rung_phase_search");
    const std::string phase_by = p.string("rung_phase_from");
    if (phase_by != "model" && phase_by != "rungs") throw std::invalid_argument("rung_phase_from must be model or rungs, not '" + phase_by + "'");
    phase_by_rungs_ = phase_by == "rungs";
    level_rungs_ = p.boolean("level_rungs");
    wall_yaw_ = p.boolean("wall_yaw");
    upright_by_wall_ = p.real("upright_by_a_wall_deg") * M_PI / 180.0;
  }

  void process(ProcessContext& context) override {
    const auto& model = context.input<PointCloud>("model");
    const auto& scene = context.input<PointCloud>("scene");
    const Eigen::Matrix4d initial = context.input<Pose>("initial").matrix;
    Eigen::Matrix4d pose = initial;
    double rms = std::numeric_limits<double>::infinity();
    bool converged = false;
    const auto target = pcl_bridge::to_pcl_normals(scene);
    // One k-d tree for every stage and for judging the result, queried a
    // cloud at a time (nearest_distances.hpp). PCL's ICP wants a search
    // object of its own kind; marked as built, it is never used.
    auto unused_tree = pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>();
    const auto target_index = std::make_shared<const NearestDistances<pcl::PointNormal>>(target);
    // The visible side for a pose, in the sensor frame, every k-th point: a
    // sampled mesh lists its points in random order, so a stride is a
    // uniform subset.
    const auto source_of = [&](const PointCloud& fitted, const Eigen::Matrix4d& T) {
      const PosedPoints visible = visible_model_points(fitted, T, min_facing_cosine_);
      auto source = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
      const std::size_t stride =
          max_source_points_ > 0 ? std::max<std::size_t>(1, (visible.points.size() + max_source_points_ - 1) / max_source_points_) : 1;
      for (std::size_t i = 0; i < visible.points.size(); i += stride) {
        pcl::PointNormal s;
        s.getVector3fMap() = visible.points[i];
        s.getNormalVector3fMap() = visible.normals[i];
        source->push_back(s);
      }
      return source;
    };
    const auto source_at = [&](const Eigen::Matrix4d& T) { return source_of(model, T); };
    // Share of the visible side with a scene point within `distance`,
    // counting only what the model does not hide itself: seen edge on, the
    // far rail and the rungs behind the near rail are in no scan, and
    // counting them would make every yaw look alike.
    const auto inlier_share_of = [&](const PointCloud& fitted, const Eigen::Matrix4d& T, double distance) {
      const auto source = source_of(fitted, T);
      if (source->empty()) return 0.0;
      std::vector<Eigen::Vector3f> points;
      for (const auto& p : source->points) points.push_back(p.getVector3fMap());
      const DepthBuffer depth(points, 0.03 / std::max(0.1, T.topRightCorner<3, 1>().norm()));
      pcl::PointCloud<pcl::PointNormal> seen;
      for (const auto& p : source->points)
        if (!depth.hidden(p.getVector3fMap(), 0.05f)) seen.push_back(p);
      if (seen.empty()) return 0.0;
      std::size_t inliers = 0;
      for (float d : target_index->squared(seen)) inliers += d <= distance * distance;
      return static_cast<double>(inliers) / static_cast<double>(seen.size());
    };
    const auto inlier_share = [&](const Eigen::Matrix4d& T, double distance) { return inlier_share_of(model, T, distance); };
    const double floor_z = context.has_input("floor_z") ? context.input<double>("floor_z") : std::nan("");
    Eigen::Matrix4d start = initial;
    if (rung_phase_ && !std::isfinite(floor_z) && target->size() >= 10) {
      // The rails fit at every phase: judged on the rungs alone, the share
      // is not swayed by how the scan's lines happen to cross the rails.
      const LadderDimensions dims = ladder_dimensions(model.points);
      const PointCloud rungs = phase_by_rungs_ ? between_the_rails(model, dims) : PointCloud();
      const auto phase_share = [&](const Eigen::Matrix4d& T, double distance) {
        return inlier_share_of(phase_by_rungs_ && rungs.size() >= 10 ? rungs : model, T, distance);
      };
      start = in_rung_phase(initial, dims.pitch, phase_share, context);
    }
    pose = start;
    if (target->size() >= 10) {
      for (double distance : distances_) {
        // ICP finds the correction D with pose <- D * pose.
        const auto source = source_at(pose);
        if (source->size() < 10) break;
        pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
        icp.setInputSource(source);
        icp.setInputTarget(target);
        icp.setSearchMethodTarget(unused_tree, true);
        icp.setCorrespondenceEstimation(pcl::make_shared<BatchCorrespondences<pcl::PointNormal>>(target_index));
        icp.setUseSymmetricObjective(symmetric_);
        icp.setMaxCorrespondenceDistance(distance);
        icp.setMaximumIterations(iterations_);
        icp.setTransformationEpsilon(1e-10);
        pcl::PointCloud<pcl::PointNormal> aligned;
        {
          const QuietPcl quiet;
          icp.align(aligned);
        }
        converged = icp.hasConverged();
        if (!converged) {
          context.note("the ICP step at " + std::to_string(static_cast<int>(std::lround(distance * 1000))) +
                       " mm found too few point pairs: stopped there");
          break;
        }
        pose = icp.getFinalTransformation().cast<double>() * pose;
        rms = std::sqrt(icp.getFitnessScore(distance));
      }
      // Where the points do not pin every direction (a ladder seen edge on
      // shows a rail's side, which says little of its yaw), ICP can slide
      // to a pose the scan supports less than the one it started from.
      if (keep_better_ && inlier_share(start, distances_.back()) > inlier_share(pose, distances_.back())) {
        context.note("refinement fitted fewer points than its start: start kept");
        pose = start;
      }
    }
    if (upright_within_ > 0 && target->size() >= 10) upright_short_view(pose, source_at(pose), *target_index, context);
    if (level_rungs_ && target->size() >= 10) level_the_rungs(pose, source_at(pose), *target_index, context);
    if (wall_yaw_ && target->size() >= 10) face_the_wall(pose, scene, source_at(pose), *target_index, context);
    if (snap_ && context.has_input("floor_z")) {
      const Eigen::Vector3d up = pose.block<3, 1>(0, 2);
      if (std::isfinite(floor_z) && std::abs(up.z()) > 0.5)
        pose.block<3, 1>(0, 3) += ((floor_z - pose(2, 3)) / up.z()) * up;
    }
    // PCL's float arithmetic leaves the product of corrections a little off
    // a rotation; a pose handed to a planner must be a rigid transform.
    const Eigen::Quaterniond rotation(Eigen::Matrix3d(pose.topLeftCorner<3, 3>()));
    pose.topLeftCorner<3, 3>() = rotation.normalized().toRotationMatrix();
    context.output("pose", Pose{pose});
    context.output("rms_m", rms);
    context.output("converged", converged);
  }

 private:
  // The pose turned by `turn` about `centre`: what the scan pins there stays.
  static void turn_about(Eigen::Matrix4d& pose, const Eigen::Matrix3d& turn, const Eigen::Vector3d& centre) {
    pose.topLeftCorner<3, 3>() = turn * pose.topLeftCorner<3, 3>();
    pose.block<3, 1>(0, 3) = centre + turn * (pose.block<3, 1>(0, 3) - centre);
  }
  // Its rails turned onto the frame's z (up, in a level frame) about `centre`.
  static void stand_upright(Eigen::Matrix4d& pose, const Eigen::Vector3d& centre) {
    turn_about(pose, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(pose.block<3, 1>(0, 2)), Eigen::Vector3d::UnitZ()).toRotationMatrix(),
               centre);
  }

  // The model's points between its rails' inner faces (its rungs), with their normals.
  static PointCloud between_the_rails(const PointCloud& model, const LadderDimensions& dims) {
    PointCloud rungs;
    for (std::size_t i = 0; i < model.size(); ++i)
      if (std::abs(model.points[i].x()) < dims.inner - 0.005) {
        rungs.points.push_back(model.points[i]);
        rungs.normals.push_back(model.normals[i]);
      }
    return rungs;
  }

  // See rung_phase_search. A hypothesis with no floor under it has its
  // foot wherever its cluster ended, so its rungs may lie anywhere
  // between the scan's; the rails fit at every phase, the rungs at one.
  template <class Share>
  Eigen::Matrix4d in_rung_phase(const Eigen::Matrix4d& pose, double pitch, const Share& inlier_share, ProcessContext& context) const {
    if (!(pitch > 0.04)) return pose;
    // The finest distance: a rung 4 cm off still counts within the coarser ones.
    const double distance = distances_.back();
    const double step = 0.02;
    const int steps = static_cast<int>(std::floor(0.5 * pitch / step));
    Eigen::Matrix4d best = pose;
    double best_share = inlier_share(pose, distance), best_shift = 0;
    for (int j = 1; j <= 2 * steps; ++j) {  // nearest first: a tie keeps the smaller slide
      const int k = j % 2 ? (j + 1) / 2 : -j / 2;
      Eigen::Matrix4d T = pose;
      T.topRightCorner<3, 1>() += (k * step) * pose.block<3, 1>(0, 2);
      const double share = inlier_share(T, distance);
      if (share > best_share + 1e-9) best_share = share, best = T, best_shift = k * step;
    }
    if (best_shift != 0) {
      char line[120];
      std::snprintf(line, sizeof(line), "no floor known: start slid %.0f cm along its rails into the rungs' phase", 100 * best_shift);
      context.note(line);
    }
    return best;
  }

  // See level_rungs: turned about its face's normal, through the matched
  // points' centre (what the scan pins stays where it is).
  void level_the_rungs(Eigen::Matrix4d& pose, const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                       const NearestDistances<pcl::PointNormal>& target_index, ProcessContext& context) const {
    const Eigen::Vector3d x = pose.block<3, 1>(0, 0);
    Eigen::Matrix3d turned;
    if (!level_rungs(x, pose.block<3, 1>(0, 1), turned)) return;
    const double tilt = std::asin(std::clamp(x.z(), -1.0, 1.0));
    if (std::abs(tilt) < 1e-6) return;
    Eigen::Vector3d centre;
    if (matched_centre(source, target_index, centre) < 10) return;
    const Eigen::Matrix3d turn = turned * pose.topLeftCorner<3, 3>().transpose();
    pose.topLeftCorner<3, 3>() = turned;
    pose.block<3, 1>(0, 3) = centre + turn * (pose.block<3, 1>(0, 3) - centre);
    if (std::abs(tilt) > 0.5 * M_PI / 180) {
      char line[120];
      std::snprintf(line, sizeof(line), "rungs %.1f deg off level: turned level in the face", tilt * 180 / M_PI);
      context.note(line);
    }
  }

  // The centre of the model points with a scene point within the last
  // correspondence distance, and how many there are.
  std::size_t matched_centre(const pcl::PointCloud<pcl::PointNormal>::Ptr& source, const NearestDistances<pcl::PointNormal>& target_index,
                             Eigen::Vector3d& centre) const {
    const std::vector<float> squared = target_index.squared(*source);
    const double reach = distances_.back();
    centre.setZero();
    std::size_t matched = 0;
    for (std::size_t i = 0; i < source->size(); ++i)
      if (squared[i] <= reach * reach) centre += Eigen::Vector3d((*source)[i].x, (*source)[i].y, (*source)[i].z), ++matched;
    if (matched) centre /= static_cast<double>(matched);
    return matched;
  }

  // See wall_yaw: the scene points 8 to 40 cm behind the face, across the
  // rails' span and 20 cm more each side, are the wall when they are many,
  // flat and upright; the pose turns about the vertical through the points
  // it matched until its face is parallel to them.
  void face_the_wall(Eigen::Matrix4d& pose, const PointCloud& scene, const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                     const NearestDistances<pcl::PointNormal>& target_index, ProcessContext& context) const {
    const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
    const Eigen::Vector3d origin = pose.topRightCorner<3, 1>();
    double half_width = 0;
    for (const auto& p : source->points) half_width = std::max(half_width, std::abs((R.transpose() * (p.getVector3fMap().cast<double>() - origin)).x()));
    std::vector<int> wall;
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const Eigen::Vector3d q = R.transpose() * (scene.points[i].cast<double>() - origin);
      if (q.y() < -0.40 || q.y() > -0.08 || std::abs(q.x()) > half_width + 0.2) continue;
      wall.push_back(static_cast<int>(i));
    }
    if (wall.size() < 50) return;
    const PointShape shape = point_shape(scene.points, wall);
    const Eigen::Vector3d normal = shape.axes.col(2);
    if (std::sqrt(shape.eigenvalues[2]) > 0.05) return;  // not flat (a noisy wall spreads 3 cm): no wall
    if (std::abs(normal.z()) > std::sin(10 * M_PI / 180)) return;                        // not upright
    const Eigen::Vector2d face(R(0, 1), R(1, 1)), facing(normal.x(), normal.y());
    if (face.norm() < 0.5) return;
    const double turn = std::atan2(face.x() * facing.y() - face.y() * facing.x(), face.dot(facing));
    const double angle = std::abs(turn) > M_PI / 2 ? (turn > 0 ? turn - M_PI : turn + M_PI) : turn;  // the wall's normal either way
    if (std::abs(angle) > 12 * M_PI / 180) return;
    Eigen::Vector3d centre;
    if (matched_centre(source, target_index, centre) < 10) return;
    if (std::abs(angle) >= 1e-6) {
      turn_about(pose, Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(), centre);
      char line[120];
      std::snprintf(line, sizeof(line), "a wall %zu points strong behind it: turned %.1f deg to face out of it", wall.size(), angle * 180 / M_PI);
      context.note(line);
    }
    if (upright_by_wall_ > 0) upright_by_the_wall(pose, centre, context);
  }

  // See upright_by_a_wall_deg: the rails turned onto the frame's z about
  // the matched points' centre.
  void upright_by_the_wall(Eigen::Matrix4d& pose, const Eigen::Vector3d& centre, ProcessContext& context) const {
    const Eigen::Vector3d rails = pose.block<3, 1>(0, 2);
    const double lean = std::acos(std::clamp(rails.z(), -1.0, 1.0));
    if (lean >= upright_by_wall_ || lean < 1e-9) return;
    stand_upright(pose, centre);
    char line[120];
    std::snprintf(line, sizeof(line), "a lean of %.1f deg by the wall taken as none", lean * 180 / M_PI);
    context.note(line);
  }

  // See upright_short_views_deg.
  void upright_short_view(Eigen::Matrix4d& pose, const pcl::PointCloud<pcl::PointNormal>::Ptr& source,
                          const NearestDistances<pcl::PointNormal>& target_index, ProcessContext& context) const {
    const std::vector<float> squared = target_index.squared(*source);
    const double reach = distances_.back();
    const Eigen::Vector3d rails = pose.block<3, 1>(0, 2);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double low = std::numeric_limits<double>::infinity(), high = -low;
    std::size_t matched = 0;
    for (std::size_t i = 0; i < source->size(); ++i) {
      if (squared[i] > reach * reach) continue;
      const Eigen::Vector3d p((*source)[i].x, (*source)[i].y, (*source)[i].z);
      centre += p, ++matched;
      low = std::min(low, p.dot(rails)), high = std::max(high, p.dot(rails));
    }
    const double lean = std::acos(std::clamp(rails.z(), -1.0, 1.0));
    if (matched < 10 || high - low >= short_view_ || lean >= upright_within_ || lean == 0) return;
    centre /= static_cast<double>(matched);
    stand_upright(pose, centre);
    char line[160];
    std::snprintf(line, sizeof(line), "matched points span %.2f m along the rails: a lean of %.1f deg taken as none", high - low,
                  lean * 180 / M_PI);
    context.note(line);
  }

  std::vector<double> distances_;
  int iterations_ = 15;
  bool snap_ = true;
  std::size_t max_source_points_ = 0;
  bool keep_better_ = true, symmetric_ = false;
  float min_facing_cosine_ = 0.05f;
  double upright_within_ = 0, short_view_ = 1.2;
  bool rung_phase_ = false, phase_by_rungs_ = false, level_rungs_ = false, wall_yaw_ = false;
  double upright_by_wall_ = 0;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(IcpCloud)
}  // namespace ladderflow
