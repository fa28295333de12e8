// registration.ladder_axis: ladderflow's own global registration for a
// ladder, from the shape of the candidate clusters under the priors a robot
// has: the ladder's rails are within `max_lean_deg` of the sensor's up
// (gravity) and it stands on the floor (`floor_z`, from
// filters.remove_planes). Four kinds of cluster give hypotheses (their
// shapes: ladder_shapes.hpp):
//   - a whole ladder: flat, upright, as wide as the model. z along its long
//     axis, y out of its flat face toward the sensor (which settles the
//     half-turn symmetry: the climbing face is taken to be the one the
//     robot sees), x across;
//   - a pair of rails: two thin upright clusters, parallel, as far apart as
//     the model's rails (how a ladder seen at a slant, its rungs thin
//     against the rails, falls apart into clusters). x from one rail to the
//     other;
//   - one rail (`single_rails`): a ladder seen edge on shows little more
//     than its near rail; x is taken along the line of sight, the other rail
//     hidden behind it, and a lean, when there is one, says which way the
//     face looks. A thin upright post looks the same, so this is for scenes
//     where verification can tell them apart, and off by default. A rail
//     lying in a face that made a hypothesis of its own (split from it, or
//     seen beside it) is that face's, and none;
//   - a short face (`min_face_height_m`): a fixed ladder seen from under a
//     metre shows only the band of it the field of view leaves, too short
//     for the above and often wider than tall. A flat, upright cluster as
//     wide as the model, seen face on and mostly open (`max_face_fill`:
//     a box's face is solid), is taken as its face, the rails the
//     direction in it nearest to up; its score is weighed down by
//     `short_face_weight`, so a whole ladder in view wins. Off by default.
// With `level_rungs`, every hypothesis keeps its face but turns in it until
// its rungs are level: a standing ladder leans back, never sideways, and a
// band cut from it by a tilted sensor's field of view is a slanted
// parallelogram whose long axis is not the rails'.
// The origin is put where the rail axis meets the floor, which settles the
// one-rung-pitch sliding ambiguity key-point matching leaves open; a cluster
// whose foot is hidden behind clutter still stands on the floor, but one
// reaching higher than the model could from the floor is refused.
// Each hypothesis is scored by its shape and by the share of the model's
// visible side that candidate points confirm; the best is refined by
// registration.icp_cloud and judged by verification.model_coverage. The
// runner-up is the best of the others that lie elsewhere or turn another
// way (`runner_up_apart_m`, `runner_up_apart_deg`): what a graph tries next
// when the best is not confirmed (geometry.next_hypothesis).
//
//   - id: hypotheses
//     type: registration.ladder_axis
//     params: {max_lean_deg: 30}
//   edges: [candidates.out -> hypotheses.candidates, model.model -> hypotheses.model,
//           planes.floor_z_m -> hypotheses.floor_z]
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "../common/cluster_tolerance.hpp"
#include "../common/euclidean_clusters.hpp"
#include "../common/parallel.hpp"
#include "../common/plane_ransac.hpp"
#include "../common/point_shape.hpp"
#include "../common/points_within.hpp"
#include "../common/rotation.hpp"
#include "../common/visible_model.hpp"
#include "ladder_hypotheses.hpp"
#include "ladder_shapes.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

using namespace ladder_axis_detail;

class LadderAxis : public Node {
 public:
  static Contract contract() {
    Contract c("registration.ladder_axis",
               "Ladder pose hypotheses from upright clusters (a whole ladder, or its rails) standing on the floor.");
    c.input("candidates", PortType::Cloud, "candidate points (planes, drums and noise removed)");
    c.input("model", PortType::Model, "the ladder model (its width, depth, height and rail spacing are read from its points)");
    c.optional_input("floor_z", PortType::Scalar, "floor height in the sensor frame (NaN: unknown)");
    c.optional_input("planar", PortType::Cloud,
                     "more candidates, clustered on their own: the points of the planes plane removal kept "
                     "(a ladder whose cluster touches clutter is still alone on its plane)");
    c.optional_input("noise_sigma", PortType::Scalar,
                     "measured range noise (filters.remove_planes): a short face may be thicker by 3.3 sigma, and a "
                     "cluster split along its planes takes points 2 sigma further off them, both in quadrature (NaN: none)");
    c.optional_input("attached", PortType::Cloud,
                     "points of clusters too thick or wide for a ladder (filters.remove_large_clusters' removed_points): "
                     "each is split along its planes, where a ladder bolted to a wall lies apart from it");
    c.output("pose", PortType::Pose, "T_sensor_model of the best hypothesis (identity if none)");
    c.output("score", PortType::Scalar, "its score: shape, times the share of the visible model the candidates confirm");
    c.output("found", PortType::Boolean, "whether any cluster fits");
    c.output("hypotheses", PortType::Integer, "hypotheses made");
    c.output("runner_up", PortType::Pose, "T_sensor_model of the best hypothesis apart from the best (identity if none)");
    c.output("runner_up_score", PortType::Scalar, "its score (0 if none)");
    c.output("has_runner_up", PortType::Boolean, "whether there is a runner-up");
    ClusterTolerance::declare(c, 0.06);
    c.integer("min_points", 40, "smallest cluster considered").range(3, 1e9);
    c.real("max_lean_deg", 30, "largest angle between the ladder's long axis and up (gravity prior)").range(0, 90).with_unit("deg");
    c.real("width_tolerance", 0.35, "relative difference allowed between a cluster's (or a rail pair's) width and the model's").range(0, 10);
    c.real("min_height_fraction", 0.3, "a cluster must be at least this share of the model's height...").range(0, 10);
    c.real("min_height_m", 1.0, "... or at least this tall (a tall ladder seen close up shows only part of it)").range(0, 100).with_unit("m");
    c.real("max_overreach_m", 0.6, "standing on the floor, a cluster may reach at most this far above the model's top").range(0, 100).with_unit("m");
    c.real("max_rail_angle_deg", 10, "largest angle between the two rails of a pair").range(0, 90).with_unit("deg");
    c.boolean("single_rails", false, "also make a hypothesis from each lone rail-thin upright cluster (ladders seen edge on)");
    c.boolean("level_rungs", false, "turn each hypothesis in its face plane until its rungs are level (a ladder leans back, not sideways)");
    c.real("min_face_height_m", 0, "a flat, upright cluster too short for the above but at least this tall is still taken as a ladder's "
           "face, its rails the direction in it nearest to up (a fixed ladder seen from under 1 m, where the field of view "
           "cuts it short); 0: off").range(0, 100).with_unit("m");
    c.real("max_face_fill", 1.0,
           "a short face may fill at most this share of its rectangle (4 cm cells): a ladder's is mostly open between "
           "rails and rungs, a box's or a panel's is not").range(0, 1);
    c.real("short_face_weight", 0.3, "a short face's shape score is weighed by this: its ends unseen, it is weaker evidence than a "
           "whole ladder").range(0, 1);
    c.real("runner_up_apart_m", 0.2, "the runner-up's mid-rail point is at least this far from the best's...").range(0, 100).with_unit("m");
    c.real("runner_up_apart_deg", 20, "... or it is turned at least this far from it").range(0, 180).with_unit("deg");
    c.string("search", std::string("grid"),
             "how a posed model point finds a candidate point within reach: grid (stops at the first) or flann (the k-d "
             "tree's nearest); the same scores");
    return c;
  }

  void configure(const Params& p) override {
    tolerance_ = ClusterTolerance::read(p);
    min_points_ = static_cast<int>(p.integer("min_points"));
    max_lean_ = p.real("max_lean_deg") * M_PI / 180.0;
    width_tolerance_ = p.real("width_tolerance");
    min_height_fraction_ = p.real("min_height_fraction");
    min_height_m_ = p.real("min_height_m");
    max_overreach_ = p.real("max_overreach_m");
    runner_up_apart_m_ = p.real("runner_up_apart_m");
    runner_up_apart_ = p.real("runner_up_apart_deg") * M_PI / 180.0;
    max_rail_angle_ = p.real("max_rail_angle_deg") * M_PI / 180.0;
    single_rails_ = p.boolean("single_rails");
    level_rungs_ = p.boolean("level_rungs");
    min_face_height_ = p.real("min_face_height_m");
    short_face_weight_ = p.real("short_face_weight");
    max_face_fill_ = p.real("max_face_fill");
    const std::string search = p.string("search");
    if (search != "grid" && search != "flann") throw std::invalid_argument("search must be grid or flann, not '" + search + "'");
    search_ = search == "flann" ? PointsWithin::Search::flann : PointsWithin::Search::grid;
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("candidates");
    const auto& model = context.input<Model>("model");
    const double floor_z = context.has_input("floor_z") ? context.input<double>("floor_z") : std::nan("");
    const PointCloud* planar = context.has_input("planar") ? &context.input<PointCloud>("planar") : nullptr;
    const LadderSize size = ladder_size(model.cloud);
    const int threads = worker_threads(context);

    // A ladder seen close up shows only part of its height.
    const double min_height = std::min(min_height_fraction_ * size.height, min_height_m_);
    const double max_face_thickness = 2 * size.depth + 0.05;
    // Range noise thickens a face seen face on: both 90th percentiles of
    // it (3.3 sigma) are added to the ladder's own depth, in quadrature.
    const double noise_sigma = context.has_input("noise_sigma") ? context.input<double>("noise_sigma") : std::nan("");
    const double noisy_face_thickness =
        std::isfinite(noise_sigma) ? std::hypot(max_face_thickness, 3.3 * noise_sigma) : max_face_thickness;
    const auto reads_as_ladder = [&](const Upright& u) {
      return u.width() <= 0.5 * size.width || std::abs(u.width() - size.width) <= width_tolerance_ * size.width;
    };
    // An upright cluster tall enough, or else a short view of a ladder's
    // face. Faces are kept apart until the splitting below is done, so they
    // change neither what is split nor its seeds.
    std::vector<Upright> faces;
    const auto keep_upright = [&](const PointCloud& source, std::vector<int> indices, std::vector<Upright>& into) {
      const PointShape shape = point_shape(source.points, indices);  // one covariance for both readings
      bool tall = false;
      if (auto u = upright_cluster(source, indices, max_lean_, &shape); u && u->height() >= min_height) {
        // A band cut from a fixed ladder by a tilted field of view is a
        // slanted parallelogram: read along its long axis it is too wide
        // for the model, read with the rails nearest to up (its face) it
        // is the ladder. Both readings are kept.
        const bool as_ladder = reads_as_ladder(*u);
        into.push_back(std::move(*u));
        if (as_ladder) return;
        tall = true;
      }
      if (min_face_height_ <= 0) return;
      if (auto f = face_cluster(source, indices, shape, max_lean_, noisy_face_thickness);
          f && f->height() >= min_face_height_ && (tall || f->height() < min_height) && f->width() > 0.5 * size.width &&
          reads_as_ladder(*f) && face_fill(*f, 0.04) <= max_face_fill_)
        faces.push_back(std::move(*f));
    };
    std::vector<Upright> uprights;
    std::vector<std::unique_ptr<PointCloud>> split_sources;  // outlive the uprights that point into them
    for (const PointCloud* source : {&cloud, planar}) {
      if (!source) continue;
      for (auto& c : euclidean_clusters(*source, tolerance_.m, min_points_, tolerance_.per_m, Clustering::grid, threads))
        keep_upright(*source, std::move(c), uprights);
    }

    // A ladder bolted to a wall keeps its brackets (and the wall's stray
    // returns) in its cluster, which is then too wide or too thick to be a
    // ladder; its rails and rungs still lie in one plane of their own.
    // Each such cluster is split along its dominant plane, once. A noisy
    // lidar spreads the face's points off that plane: 2 sigma of range
    // noise, in quadrature, keeps them on it; never over 8 cm, clear of
    // a wall 15 cm behind.
    const float split_distance =
        static_cast<float>(std::isfinite(noise_sigma) ? std::min(0.08, std::hypot(0.03, 2 * noise_sigma)) : 0.03);
    std::vector<const Upright*> to_split;
    for (const auto& u : uprights) to_split.push_back(&u);
    std::vector<Upright> attached;
    if (context.has_input("attached")) {
      const PointCloud& source = context.input<PointCloud>("attached");
      for (auto& c : euclidean_clusters(source, tolerance_.m, min_points_, tolerance_.per_m, Clustering::grid, threads))
        if (auto u = upright_cluster(source, std::move(c), M_PI)) attached.push_back(std::move(*u));  // any direction (a short view of a wall and its ladder is wider than tall): its planes are judged
      for (const auto& u : attached) to_split.push_back(&u);
    }
    std::vector<Upright> split;
    const std::size_t first_attached = uprights.size();
    for (std::size_t i = 0; i < to_split.size(); ++i) {
      const Upright& u = *to_split[i];
      const bool too_wide = u.width() > (1 + width_tolerance_) * size.width;
      if (!(too_wide || robust_thickness(u.cloud->points, u.indices, u.shape) > max_face_thickness)) {
        // An attached cluster thin enough for a face as it is: a noisy
        // ladder the large-cluster filter found too thick.
        if (i >= first_attached) keep_upright(*u.cloud, u.indices, split);
        continue;
      }
      if (u.indices.size() < static_cast<std::size_t>(2 * min_points_)) continue;
      std::vector<Eigen::Vector3f> points;
      for (int k : u.indices) points.push_back(u.cloud->points[k]);
      // Up to three planes: a curved wall's flattest strip may come first.
      for (int attempt = 0; attempt < 3 && points.size() >= static_cast<std::size_t>(min_points_); ++attempt) {
        const auto plane = PlaneRansac(points).fit(split_distance, 200, 7 + 31 * i + static_cast<std::uint64_t>(attempt));
        if (!plane) break;
        PointCloud inliers;
        std::vector<Eigen::Vector3f> rest;
        for (const auto& p : points)
          (std::abs(plane->head<3>().dot(p) + (*plane)[3]) < split_distance ? inliers.points : rest).push_back(p);
        points.swap(rest);
        if (std::abs((*plane)[2]) > std::sin(max_lean_)) continue;  // a ladder's face is upright
        split_sources.push_back(std::make_unique<PointCloud>(std::move(inliers)));
        for (auto& c : euclidean_clusters(*split_sources.back(), tolerance_.m, min_points_, tolerance_.per_m, Clustering::grid, threads))
          if (!bulges_in_front(*split_sources.back(), c, *plane, u, split_distance)) keep_upright(*split_sources.back(), std::move(c), split);
      }
    }
    for (auto& v : split) uprights.push_back(std::move(v));
    for (auto& f : faces) uprights.push_back(std::move(f));

    // Every candidate point, for confirming a posed model.
    PointCloud evidence = cloud;
    if (planar) evidence.points.insert(evidence.points.end(), planar->points.begin(), planar->points.end());
    for (const auto& part : split_sources) evidence.points.insert(evidence.points.end(), part->points.begin(), part->points.end());
    const PointsWithin evidence_near(evidence, 0.04, search_);
    // A share, so a sample will do: 600 of the visible points (the model's
    // points are in random order) put it within a few per cent, and every
    // hypothesis costs one query per point.
    const auto confirmed_share = [&](const Eigen::Matrix4d& T) {
      const PosedPoints visible = visible_model_points(model.cloud, T);
      if (visible.points.empty() || evidence.size() == 0) return 0.0;
      const std::size_t stride = std::max<std::size_t>(1, visible.points.size() / 600);
      std::vector<Eigen::Vector3f> sample;
      for (std::size_t i = 0; i < visible.points.size(); i += stride) sample.push_back(visible.points[i]);
      const std::size_t hits = evidence_near.count(
          sample, [](const Eigen::Vector3f& p) { return std::max(0.04, 0.8 * p.norm() * 0.6 * M_PI / 180.0); });
      return static_cast<double>(hits) / static_cast<double>(sample.size());
    };

    std::vector<Hypothesis> made_hypotheses;
    // `axis_point` is on the ladder's middle line; the points seen reach
    // from `low` to `high` along `up` from it.
    const auto consider = [&](const char* kind, Eigen::Vector3d x, Eigen::Vector3d up, const Eigen::Vector3d& axis_point,
                              double low, double high, double shape_score) {
      // The face's normal stays; x becomes the level direction in the face, up the one square to it.
      if (Eigen::Matrix3d axes; level_rungs_ && level_rungs(x, up.cross(x).normalized(), axes)) x = axes.col(0), up = axes.col(2);
      double foot = low;
      if (std::isfinite(floor_z)) {
        foot = (floor_z - axis_point.z()) / up.z();
        if (high - foot > size.height + max_overreach_) return;  // taller than the ladder standing on the floor
      }
      if (up.cross(x).dot(-axis_point) < 0) x = -x;  // the climbing face toward the sensor
      const Eigen::Matrix4d T = frame(x, up, axis_point + foot * up);
      made_hypotheses.push_back({T, shape_score * (0.1 + confirmed_share(T)), kind});
    };
    const auto height_score = [&](double height) { return std::min(1.0, height / size.height); };

    // A whole ladder: as wide as the model, thin across its face.
    std::vector<const Upright*> rails;
    for (const auto& u : uprights) {
      if (u.width() <= 0.5 * size.width) {
        rails.push_back(&u);
        continue;
      }
      if (std::abs(u.width() - size.width) > width_tolerance_ * size.width) continue;
      Eigen::Vector3d y = u.up.cross(u.across);
      if (y.dot(-u.shape.centroid) < 0) y = -y;
      // The face seen is the front; the model's origin is mid-depth.
      const Eigen::Vector3d axis_point =
          u.shape.centroid + 0.5 * (u.left + u.right) * u.across - 0.5 * size.depth * y;
      const double shape_score = std::exp(-std::abs(u.width() - size.width) / (0.1 * size.width)) * height_score(u.height()) *
                                 std::min(1.0, 0.05 / std::max(1e-3, robust_thickness(u.cloud->points, u.indices, u.shape)));
      if (u.short_face)
        consider("short face", u.across, u.up, axis_point, u.bottom, u.top, short_face_weight_ * shape_score);
      else
        consider("whole ladder", u.across, u.up, axis_point, u.bottom, u.top, shape_score);
    }

    // Two rails: parallel, upright, side by side at the model's spacing.
    std::vector<char> paired(rails.size(), 0);
    for (std::size_t i = 0; i < rails.size(); ++i)
      for (std::size_t j = i + 1; j < rails.size(); ++j) {
        const Upright &a = *rails[i], &b = *rails[j];
        if (std::acos(std::clamp(a.up.dot(b.up), -1.0, 1.0)) > max_rail_angle_) continue;
        const Eigen::Vector3d up = (a.up + b.up).normalized();
        const Eigen::Vector3d ca = a.shape.centroid + 0.5 * (a.left + a.right) * a.across;
        const Eigen::Vector3d cb = b.shape.centroid + 0.5 * (b.left + b.right) * b.across;
        Eigen::Vector3d between = cb - ca;
        const double shift = between.dot(up);
        between -= shift * up;
        const double spacing = between.norm();
        if (std::abs(spacing - size.rail_spacing) > width_tolerance_ * size.rail_spacing) continue;
        // Side by side, not one above the other.
        const double overlap = std::min(a.top, shift + b.top) - std::max(a.bottom, shift + b.bottom);
        if (overlap < 0.25 * std::min(a.height(), b.height())) continue;
        paired[i] = paired[j] = 1;
        const Eigen::Vector3d x = between / spacing;
        Eigen::Vector3d y = up.cross(x);
        if (y.dot(-ca) < 0) y = -y;
        const Eigen::Vector3d axis_point = ca + 0.5 * between - 0.25 * size.depth * y;
        const double shape_score = std::exp(-std::abs(spacing - size.rail_spacing) / (0.1 * size.rail_spacing)) *
                                   height_score(std::max(a.height(), b.height()));
        consider("rail pair", x, up, axis_point, std::min(a.bottom, shift + b.bottom), std::max(a.top, shift + b.top), shape_score);
      }

    // A face made a hypothesis (a whole ladder, a short face, a rail pair):
    // a rail in it is that face's, not a ladder seen edge on.
    const std::size_t faces_made = made_hypotheses.size();
    // One rail, edge on: the other is behind it, along the line of sight.
    if (single_rails_)
      for (std::size_t i = 0; i < rails.size(); ++i) {
        if (paired[i]) continue;
        const Upright& r = *rails[i];
        const Eigen::Vector3d centre = r.shape.centroid + 0.5 * (r.left + r.right) * r.across;
        if (lies_in_a_face(made_hypotheses, faces_made, centre, size.width, size.depth)) continue;
        Eigen::Vector3d x = centre - centre.dot(r.up) * r.up;
        if (x.norm() < 1e-6) continue;
        x.normalize();
        const Eigen::Vector3d axis_point = centre + 0.5 * size.rail_spacing * x;
        // A leaning ladder's rails tilt back, away from its face.
        const Eigen::Vector3d tilt(r.up.x(), r.up.y(), 0);
        if (tilt.norm() > std::sin(3 * M_PI / 180)) {
          Eigen::Vector3d y = (-tilt).normalized();
          y = (y - y.dot(r.up) * r.up).normalized();
          x = y.cross(r.up);
        }
        consider("lone rail", x, r.up, axis_point, r.bottom, r.top, 0.3 * height_score(r.height()));
      }

    const auto [best, runner_up] = choose_hypotheses(made_hypotheses, 0.5 * size.height, runner_up_apart_m_, runner_up_apart_);
    char line[200];
    std::snprintf(line, sizeof(line), "%lld hypotheses from %zu upright cluster(s); best: %s, score %.2f; runner-up: %s, score %.2f",
                  static_cast<long long>(made_hypotheses.size()), uprights.size(), best ? best->kind : "none", best ? best->score : 0.0,
                  runner_up ? runner_up->kind : "none", runner_up ? runner_up->score : 0.0);
    context.note(line);
    Pose best_pose, runner_up_pose;
    if (best) best_pose.matrix = best->T;
    if (runner_up) runner_up_pose.matrix = runner_up->T;
    context.output("pose", best_pose);
    context.output("score", best ? best->score : 0.0);
    context.output("runner_up", runner_up_pose);
    context.output("runner_up_score", runner_up ? runner_up->score : 0.0);
    context.output("has_runner_up", runner_up != nullptr);
    context.output("found", !made_hypotheses.empty());
    context.output("hypotheses", static_cast<std::int64_t>(made_hypotheses.size()));
  }

 private:
  ClusterTolerance tolerance_;
  double max_lean_ = 0.5, width_tolerance_ = 0.35, min_height_fraction_ = 0.3, min_height_m_ = 1.0;
  double max_overreach_ = 0.6, max_rail_angle_ = 0.17;
  double runner_up_apart_m_ = 0.2, runner_up_apart_ = 0.35;
  int min_points_ = 40;
  bool single_rails_ = false, level_rungs_ = false;
  double min_face_height_ = 0;
  double short_face_weight_ = 0.3, max_face_fill_ = 1.0;
  PointsWithin::Search search_ = PointsWithin::Search::grid;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(LadderAxis)
}  // namespace ladderflow
