// verification.model_coverage: is there a ladder at this pose? The part of
// the posed model the sensor could see is compared with the scene:
// `coverage` is the share of those model points with a scene point within
// `inlier_m` (wider with range). "Could see" means facing the sensor, in
// range and, given the whole scan as `view`, with a beam that passed near
// it and no nearer return in front of it: a ladder behind a drum, cut off
// by the field of view or seen between a lidar's rings is judged on what
// can be seen of it, and refused when that is too little to tell. The
// model's holes must be empty (a wall is not a ladder).
//
// Along the rails a ladder repeats itself every rung pitch, so the pose
// one pitch up and one down are judged too. Only the rails' ends tell them
// apart: model points beyond the ladder's real ends find nothing, and the
// rail seen past the model's ends fills samples placed there. When a
// shifted pose fits clearly better, the pose is wrong: with
// `max_origin_steps` it is moved a pitch that way and judged again, as it
// is when the rail is seen going on past the model's foot or top (the
// output `pose` is where it ends up), else `found` is false; when the scan
// cannot tell them apart (both ends out of view), the ladder is found, and
// `origin` says the origin along the rails is ambiguous by the pitch, and
// where it was taken from.
//
//   - id: verify
//     type: verification.model_coverage
//     params: {inlier_m: 0.03, min_coverage: 0.5, max_origin_steps: 12}
//   edges: [level.out -> verify.view, planes.floor_z_m -> verify.floor_z, verify.pose -> to_sensor.b]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "../common/depth_buffer.hpp"
#include "../common/ladder_dimensions.hpp"
#include "../common/parallel.hpp"
#include "../common/points_within.hpp"
#include "../common/sensor_view.hpp"
#include "../common/visible_model.hpp"
#include "along_rails.hpp"
#include "model_samples.hpp"
#include "view_cones.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class ModelCoverage : public Node {
 public:
  static Contract contract() {
    Contract c("verification.model_coverage", "Found or not: the share of the visible posed model the scan confirms.");
    c.input("model", PortType::CloudNormals, "model points with outward normals, model frame");
    c.input("scene", PortType::Cloud, "scene points near the pose, sensor frame");
    c.input("pose", PortType::Pose, "the T_sensor_model to check");
    c.optional_input("hypothesis", PortType::Boolean, "false skips the check (no pose was found)");
    c.optional_input("view", PortType::Cloud,
                     "the whole scan, sensor frame: model points no beam passed near, or behind a return nearer than the "
                     "model, are not expected");
    c.optional_input("sensor_from_level", PortType::Pose,
                     "T_sensor_level when pose and scene are in a level frame (geometry.gravity_frame); identity if absent");
    c.optional_input("floor_z", PortType::Scalar, "floor height (NaN: unknown): says whether an ambiguous origin stands on it");
    c.optional_input("lowest_z", PortType::Scalar,
                     "the scan's lowest returns, in the pose's frame (geometry.gravity_frame's lowest_z_m; NaN: unknown): "
                     "with max_origin_steps, an ambiguous origin with no floor known has its foot put the highest whole "
                     "pitch under them, as the floor, out of view, is no higher");
    c.output("found", PortType::Boolean, "coverage and point count pass their thresholds");
    c.output("score", PortType::Scalar, "coverage, 0 to 1");
    c.output("reason", PortType::String, "why the ladder was or was not accepted");
    c.output("origin", PortType::String, "JSON: whether the scan decides the origin along the rails, and by what step it is ambiguous");
    c.output("pose", PortType::Pose,
             "the pose judged: the input pose, or that moved by whole rung pitches along its rails (max_origin_steps)");
    c.real("inlier_m", 0.03, "a model point is confirmed by a scene point this close").range(1e-4, 1).with_unit("m");
    c.real("angular_step_deg", 0.6,
           "the sensor's coarsest angular step: far away its samples are sparser than inlier_m, so a model point "
           "is confirmed within 0.8 x range x this angle when that is larger")
        .range(0, 10).with_unit("deg");
    c.boolean("exact_sight_window", true,
              "a model point is expected where a beam passed within the inlier distance of it, judged from the cells "
              "whose centres lie that close (true), or from every cell of the window of whole cells around its own, "
              "which reaches up to two cells farther (false): between a sparse lidar's rings that counted points no "
              "beam came near");
    c.real("min_coverage", 0.5, "share of visible model points that must be confirmed").range(0, 1);
    c.real("min_coverage_without_holes", 0.62,
           "the share needed when the holes cannot be judged (near edge on): without them a post or a plank "
           "confirms as much of the model as a ladder").range(0, 1);
    c.real("max_hidden_share", 0.5, "more of the model hidden behind nearer returns than this is too little to tell").range(0, 1);
    c.integer("min_visible", 150, "fewer visible model points is too little to judge").range(1, 1e9);
    c.real("min_coverage_partial", 0,
           "the share needed when under partial_view_share of the model's side facing the sensor is in view (the rest "
           "outside the field of view, between its lines or hidden), if above the others").range(0, 1);
    c.real("partial_view_share", 0.5, "see min_coverage_partial").range(0, 1);
    c.real("coverage_sigmas", 0,
           "the confirmed share less this many of its standard errors (on the points in view) must reach the need: "
           "a short view's few hundred points measure it only to several per cent; 0: the share itself")
        .range(0, 10);
    c.real("hole_grid_m", 0.03, "spacing of the samples of the model's holes").range(0.001, 1).with_unit("m");
    c.real("max_hole_occupancy", 0.25, "share of hole samples the scene may fill (a wall fills them all)").range(0, 1);
    c.integer("min_hole_samples", 60,
              "fewer hole samples left in view (the rest hidden by the model itself, near edge on) are too few to "
              "judge: the hole test is then skipped, and the result says so")
        .range(0, 1e9);
    c.real("max_range_m", 30, "model points beyond the sensor's range are not expected").range(0.1, 1e4).with_unit("m");
    c.real("occlusion_margin_m", 0.25, "a return this much nearer than the model (and the model point) hides the point: less would let a surface seen at a grazing angle, whose returns spread in range, hide a model lying along it").range(0, 10).with_unit("m");
    c.boolean("shift_check", true, "judge the pose a rung pitch up and down too (the rails' ends decide between them)");
    c.real("shift_margin", 0.05, "a shifted pose fitting better by more than this refuses the pose; within it, the "
           "origin along the rails is ambiguous").range(0, 1);
    c.integer("min_end_samples", 5, "fewer samples beyond the rails' ends in view do not judge them").range(1, 1e9);
    c.integer("max_origin_steps", 0,
              "where the pose a rung pitch down (or up) the rails fits better by shift_margin, or the rail is seen going "
              "on past the model's foot (or top), move it a pitch that way and judge again, up to this many pitches in "
              "one direction; 0: refuse a pose that fits worse than its neighbour").range(0, 1000);
    c.real("lowest_margin_m", 0.1,
           "the foot may stand this far above the lowest returns: their range noise (3 sigma of a 3 cm lidar) and "
           "a degree of gravity error a few metres away put them under the floor by as much")
        .range(0, 1).with_unit("m");
    c.string("search", std::string("grid"),
             "grid or flann: how a scene point near a model point is looked for, in a grid that stops at the first "
             "one found or as FLANN's nearest neighbour (the same counts)");
    return c;
  }

  void configure(const Params& p) override {
    inlier_ = p.real("inlier_m");
    exact_window_ = p.boolean("exact_sight_window");
    angular_step_ = p.real("angular_step_deg") * M_PI / 180.0;
    min_coverage_ = p.real("min_coverage");
    coverage_sigmas_ = p.real("coverage_sigmas");
    min_coverage_partial_ = p.real("min_coverage_partial");
    partial_view_share_ = p.real("partial_view_share");
    min_coverage_without_holes_ = p.real("min_coverage_without_holes");
    max_hidden_share_ = p.real("max_hidden_share");
    min_visible_ = static_cast<std::size_t>(p.integer("min_visible"));
    max_range_ = p.real("max_range_m");
    hole_grid_ = p.real("hole_grid_m");
    samples_.set_step(hole_grid_);
    max_hole_occupancy_ = p.real("max_hole_occupancy");
    min_hole_samples_ = static_cast<std::size_t>(p.integer("min_hole_samples"));
    margin_ = p.real("occlusion_margin_m");
    shift_check_ = p.boolean("shift_check");
    shift_margin_ = p.real("shift_margin");
    min_end_samples_ = static_cast<std::size_t>(p.integer("min_end_samples"));
    max_origin_steps_ = static_cast<int>(p.integer("max_origin_steps"));
    lowest_margin_ = p.real("lowest_margin_m");
    const std::string search = p.string("search");
    if (search != "grid" && search != "flann") throw std::invalid_argument("search must be grid or flann, not '" + search + "'");
    search_ = search == "flann" ? PointsWithin::Search::flann : PointsWithin::Search::grid;
  }

  void process(ProcessContext& context) override {
    const auto& model = context.input<PointCloud>("model");
    const auto& scene = context.input<PointCloud>("scene");
    Eigen::Matrix4d pose = context.input<Pose>("pose").matrix;
    auto finish = [&](const Assessment& a) {
      context.note(a.reason);
      context.output("found", a.found);
      context.output("score", a.score);
      context.output("reason", a.reason);
      context.output("origin", a.origin);
      Pose judged;
      judged.matrix = pose;
      context.output("pose", judged);
    };
    if (context.has_input("hypothesis") && !context.input<bool>("hypothesis"))
      return finish({false, 0.0, "no ladder-shaped cluster in the scan"});
    if (scene.size() == 0) return finish({false, 0.0, "no scene points near the pose"});
    const LadderDimensions dims = ladder_dimensions(model.points);
    // Where the rails' ends in view say the pose is a pitch off along the
    // rails (the pose a pitch that way fits better, or the rail is seen
    // going on past the model's foot or top), it is moved there and judged
    // again, one pitch at a time in the one direction, up to
    // max_origin_steps.
    int moved = 0;
    for (;;) {
      Assessment a = assess(context, model, scene, dims, pose);
      if (a.move != 0 && moved != 0 && (a.move > 0) != (moved > 0)) {
        // Back where it came from: the ends disagree (a ladder longer than the model, or a post beside its rail).
        a.found = false;
        a.score = std::min(a.score, 0.0);
        a.reason += "; moved a pitch " + std::string(moved < 0 ? "down" : "up") + ", the rails' ends in view put it back: they "
                    "do not tell where the ladder's ends are";
        a.origin = "{\"along_rails\": \"contradicted\", \"step_m\": " + fixed(dims.pitch) + "}";
      } else if (a.move != 0 && std::abs(moved) < max_origin_steps_) {
        pose = shifted(pose, a.move * dims.pitch);
        moved += a.move;
        continue;
      }
      const auto pitches = [&](int steps) {
        return std::to_string(std::abs(steps)) + " rung pitch" + (std::abs(steps) > 1 ? "es" : "") + " (" +
               fixed(std::abs(steps) * dims.pitch, 2) + " m) " + (steps < 0 ? "down" : "up") + " the rails";
      };
      std::string how = moved ? "moved " + pitches(moved) + ", where the rails' ends in view put it" : "";
      // An origin nothing in view decides, and no floor known: a ladder
      // stands on the floor, and the floor is no higher than the scan's
      // lowest returns. The foot goes the highest whole pitch under them,
      // and the origin stays ambiguous.
      const double lowest = context.has_input("lowest_z") ? context.input<double>("lowest_z") : std::nan("");
      const double per_pitch = dims.pitch * pose(2, 2);
      if (a.found && a.ambiguous && !a.on_floor && std::isfinite(lowest) && per_pitch > 0.5 * dims.pitch &&
          pose(2, 3) > lowest + lowest_margin_) {
        const int down = static_cast<int>(std::ceil((pose(2, 3) - lowest - lowest_margin_) / per_pitch));
        const Eigen::Matrix4d under = shifted(pose, -down * dims.pitch);
        if (std::abs(moved - down) <= max_origin_steps_)
          if (Assessment b = assess(context, model, scene, dims, under, true); b.found && b.ambiguous) {
            a = std::move(b);
            pose = under;
            moved -= down;
            how += std::string(how.empty() ? "moved " : "; then ") + pitches(-down) + ", its foot " + fixed(lowest - pose(2, 3), 2) +
                   " m under the scan's lowest returns";
          }
      }
      if (moved != 0) {
        a.reason = how + ": " + a.reason;
        a.origin.insert(a.origin.size() - 1, ", \"moved_steps\": " + std::to_string(moved));
      }
      return finish(a);
    }
  }

 private:
  // The verdict on one pose; `move` (-1 or 1) when the pose a pitch down
  // or up the rails fits clearly better, or the rail is seen going on past
  // the model's foot or top.
  struct Assessment {
    bool found = false;
    double score = 0;
    std::string reason;
    std::string origin = "{\"along_rails\": \"not judged\"}";
    int move = 0;
    bool ambiguous = false;  // found, and nothing in view decides the origin along the rails
    bool on_floor = false;   // the pose stands on the known floor
  };

  // `under_lowest`: the pose's foot was put under the scan's lowest returns (what the origin is then taken from).
  Assessment assess(ProcessContext& context, const PointCloud& model, const PointCloud& scene, const LadderDimensions& dims,
                    const Eigen::Matrix4d& pose, bool under_lowest = false) {
    Assessment result;
    auto finish = [&](bool found, double score, std::string reason) {
      result.found = found;
      result.score = score;
      result.reason = std::move(reason);
      return result;
    };
    std::unique_ptr<SensorView> view;
    Eigen::Matrix3f to_sensor_frame = Eigen::Matrix3f::Identity();
    if (context.has_input("sensor_from_level"))
      to_sensor_frame = context.input<Pose>("sensor_from_level").matrix.topLeftCorner<3, 3>().cast<float>();
    if (context.has_input("view"))
      view = std::make_unique<SensorView>(context.input<PointCloud>("view").points,
                                          view_cones(dims, model, pose, to_sensor_frame, inlier_, angular_step_), 0.25 * M_PI / 180,
                                          4 * M_PI / 180, worker_threads(context));
    // The widest confirmation distance at this pose: hole samples keep clear of the model by more.
    double widest = inlier_;
    for (const auto& p : model.points)
      widest = std::max(widest, inlier_at((pose * p.cast<double>().homogeneous()).head<3>().cast<float>()));
    const std::vector<Eigen::Vector3f> holes = samples_.holes(context.input_value("model"), widest);
    const PointsWithin nearest(scene, widest, search_);
    // The rails' face toward the sensor: samples inside a rail would be hidden by its own front.
    const Eigen::Vector3d to_sensor = -(pose.topLeftCorner<3, 3>().transpose() * pose.topRightCorner<3, 1>());
    const std::vector<Eigen::Vector3f> ends = samples_.ends(dims, to_sensor.y() >= 0 ? dims.front_y : dims.back_y);

    const Sight sight{view.get(), to_sensor_frame};
    const Judgement j = judge(model, pose, nearest, sight, holes, ends);
    if (j.expected < min_visible_)
      return finish(false, 0.0, "only " + std::to_string(j.expected) + " model points would be visible at this pose" + sight_text(j));
    const bool judge_holes = j.holes >= min_hole_samples_;
    if (j.hidden > max_hidden_share_ * static_cast<double>(j.facing))
      return finish(false, 0.0, "too little of the model in sight to tell" + sight_text(j));
    const double coverage = j.coverage();
    const double occupancy = j.occupancy(min_hole_samples_);
    double needed = judge_holes ? min_coverage_ : std::max(min_coverage_, min_coverage_without_holes_);
    // Seen only in part (cut by the field of view, or behind clutter), a
    // ladder is judged on what is in view, and that must be confirmed more
    // fully: a band of something else matches half of a ladder's band.
    if (static_cast<double>(j.expected) < partial_view_share_ * static_cast<double>(j.facing))
      needed = std::max(needed, min_coverage_partial_);
    // The share is measured on the points in view: a few hundred (a short
    // view) pin it to several per cent, and the share `coverage_sigmas`
    // standard errors under it must still reach the need.
    const double sure = coverage - coverage_sigmas_ * std::sqrt(coverage * (1 - coverage) / static_cast<double>(j.expected));
    char coverage_text[260], holes_text[200], sure_text[80] = "";
    if (coverage_sigmas_ > 0)
      std::snprintf(sure_text, sizeof(sure_text), ", %.0f%% at %.3g standard errors under it", 100 * sure, coverage_sigmas_);
    std::snprintf(coverage_text, sizeof(coverage_text),
                  "%.0f%% of %zu visible model points confirmed within %.0f mm or more with range (need %.0f%%%s)%s; ",
                  100 * coverage, j.expected, 1000 * inlier_, 100 * needed, sure_text, sight_text(j).c_str());
    if (judge_holes)
      std::snprintf(holes_text, sizeof(holes_text), "%.0f%% of %zu hole samples filled (allow %.0f%%; %zu hidden by the model)",
                    100 * occupancy, j.holes, 100 * max_hole_occupancy_, j.holes_self_hidden);
    else
      std::snprintf(holes_text, sizeof(holes_text), "holes not judged: %zu in view, %zu hidden by the model (seen near edge on)",
                    j.holes, j.holes_self_hidden);
    bool found = sure >= needed && occupancy <= max_hole_occupancy_;
    std::string reason = std::string(coverage_text) + holes_text;
    const double score = found ? coverage : std::min(coverage, 1.0 - occupancy);

    if (found && shift_check_ && dims.pitch > 0) {
      const double fit = coverage - occupancy - j.end_fill(min_end_samples_);
      // The six other poses are judged at once, on the run's workers.
      std::vector<Eigen::Matrix4d> others{shifted(pose, -dims.pitch), shifted(pose, dims.pitch)};
      for (double dx : kSideOffsets) {
        Eigen::Matrix4d side = pose;
        side.topRightCorner<3, 1>() += dx * pose.block<3, 1>(0, 0);
        others.push_back(side);
      }
      std::vector<double> other_fit(others.size());
      std::vector<Judgement> other(others.size());
      parallel_tasks(others.size(), worker_threads(context), [&](std::size_t k) {
        other[k] = judge(model, others[k], nearest, sight, holes, ends);
        const Judgement& s = other[k];
        other_fit[k] = s.expected >= min_visible_ ? s.coverage() - s.occupancy(min_hole_samples_) - s.end_fill(min_end_samples_) : -1;
      });
      const double floor_z = context.has_input("floor_z") ? context.input<double>("floor_z") : std::nan("");
      const bool on_floor = std::isfinite(floor_z) && std::abs(pose(2, 3) - floor_z) < 0.05;
      const ShiftVerdict verdict = judge_shifts({fit, &j, &other[0], &other[1], other_fit[0], other_fit[1],
                                                 {other_fit[2], other_fit[3], other_fit[4], other_fit[5]}, on_floor, under_lowest,
                                                 dims.pitch, shift_margin_, min_end_samples_});
      if (verdict.refused) found = false;
      result.ambiguous = verdict.ambiguous;
      result.on_floor = on_floor;
      reason += verdict.reason;
      result.origin = verdict.origin;
      // The rail seen going on past the model's foot (or its top) and not
      // past the other end: the ladder goes on that way.
      const auto goes_on = [&](std::size_t n, std::size_t n_filled) { return n >= min_end_samples_ && 2 * n_filled >= n; };
      const bool below = !on_floor && goes_on(j.ends_below, j.ends_below_filled), above = goes_on(j.ends_above, j.ends_above_filled);
      result.move = verdict.move ? verdict.move : below != above ? (below ? -1 : 1) : 0;
    }
    return finish(found, found ? score : std::min(score, coverage), reason);
  }
  double inlier_at(const Eigen::Vector3f& p) const { return std::max(inlier_, 0.8 * p.norm() * angular_step_); }

  static std::string sight_text(const Judgement& j) {
    if (!j.hidden && !j.unsampled) return "";
    return " (of " + std::to_string(j.facing) + " facing the sensor, " + std::to_string(j.hidden) + " behind nearer returns, " +
           std::to_string(j.unsampled) + " where no beam passed)";
  }

  // The scan's view, and the rotation from the pose's frame to the sensor's.
  struct Sight {
    const SensorView* view;
    Eigen::Matrix3f to_sensor_frame;
  };

  Judgement judge(const PointCloud& model, const Eigen::Matrix4d& pose, const PointsWithin& nearest,
                  const Sight& sight, const std::vector<Eigen::Vector3f>& holes,
                  const std::vector<Eigen::Vector3f>& ends) const {
    Judgement j;
    const PosedPoints visible = visible_model_points(model, pose);
    // The model's own front: a return only hides what lies behind the
    // model's nearest surface too (a post where the near rail would be
    // does not excuse the rest of the ladder).
    const DepthBuffer model_front(visible.points, hole_grid_ / std::max(0.1, pose.topRightCorner<3, 1>().norm()));
    std::vector<Eigen::Vector3f> expected;
    const auto in_sight = [&](const Eigen::Vector3f& p, std::size_t* hidden, std::size_t* unsampled) {
      if (p.norm() >= max_range_) return false;
      if (!sight.view) return true;
      switch (sight.view->sight(sight.to_sensor_frame * p, inlier_at(p), margin_, model_front.nearest(p), exact_window_)) {
        case SensorView::Sight::Hidden: return ++*hidden, false;
        case SensorView::Sight::Unsampled: return ++*unsampled, false;
        default: return true;
      }
    };
    for (const auto& p : visible.points) {
      ++j.facing;
      if (in_sight(p, &j.hidden, &j.unsampled)) expected.push_back(p);
    }
    j.expected = expected.size();
    j.confirmed = filled(nearest, expected);
    // The holes: scene points there mean a surface where the model is open.
    // Holes the model itself hides (behind the near rail, seen near edge
    // on) are not judged: the scan cannot show them open.
    const DepthBuffer model_depth(expected, hole_grid_ / std::max(0.1, pose.topRightCorner<3, 1>().norm()));
    const auto posed = [&](const Eigen::Vector3f& m) { return (pose * m.cast<double>().homogeneous()).head<3>().cast<float>(); };
    std::vector<Eigen::Vector3f> open;
    for (const auto& h : holes) {
      const Eigen::Vector3f p = posed(h);
      if (model_depth.hidden(p, 0.01f)) {
        ++j.holes_self_hidden;
        continue;
      }
      std::size_t ignored = 0;
      if (in_sight(p, &j.holes_unseen, &ignored)) open.push_back(p);
    }
    j.holes = open.size();
    j.holes_filled = filled(nearest, open);
    // Past the rails' ends: the real rail seen there says the model ends short.
    // (ModelSamples::ends lists them below the feet and above the tops in turn.)
    std::vector<Eigen::Vector3f> below, above;
    for (std::size_t k = 0; k < ends.size(); ++k) {
      const Eigen::Vector3f p = posed(ends[k]);
      std::size_t ignored = 0;
      if (in_sight(p, &ignored, &ignored)) (k % 2 ? above : below).push_back(p);
    }
    j.ends_below = below.size();
    j.ends_above = above.size();
    j.ends = j.ends_below + j.ends_above;
    j.ends_below_filled = filled(nearest, below);
    j.ends_above_filled = filled(nearest, above);
    j.ends_filled = j.ends_below_filled + j.ends_above_filled;
    return j;
  }

  // How many of `points` have a scene point within the inlier distance at their range.
  std::size_t filled(const PointsWithin& nearest, const std::vector<Eigen::Vector3f>& points) const {
    return nearest.count(points, [&](const Eigen::Vector3f& p) { return inlier_at(p); });
  }

  double min_coverage_without_holes_ = 0.62, max_hidden_share_ = 0.5, coverage_sigmas_ = 0;
  double min_coverage_partial_ = 0, partial_view_share_ = 0.5;
  bool exact_window_ = true;
  double inlier_ = 0.03, angular_step_ = 0.6 * M_PI / 180, min_coverage_ = 0.5, max_range_ = 30, hole_grid_ = 0.03,
         max_hole_occupancy_ = 0.25, margin_ = 0.25, shift_margin_ = 0.05;
  std::size_t min_visible_ = 150, min_hole_samples_ = 60, min_end_samples_ = 5;
  int max_origin_steps_ = 0;
  double lowest_margin_ = 0.1;
  bool shift_check_ = true;
  PointsWithin::Search search_ = PointsWithin::Search::grid;
  ModelSamples samples_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ModelCoverage)
}  // namespace ladderflow
