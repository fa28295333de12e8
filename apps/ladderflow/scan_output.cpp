#include "scan_output.hpp"

#include <nlohmann/json.hpp>

#include "ladderflow/single_node.hpp"
#include "result_json.hpp"
#include "sequence.hpp"

namespace ladderflow::cli {

namespace {

bool is_default_model(const sim::LadderSpec& s) {
  const sim::LadderSpec d;
  return s.inner_width_m == d.inner_width_m && s.height_m == d.height_m && s.rail_depth_m == d.rail_depth_m &&
         s.rail_width_m == d.rail_width_m && s.rung_pitch_m == d.rung_pitch_m && s.first_rung_m == d.first_rung_m &&
         s.rung_diameter_m == d.rung_diameter_m && s.square_rungs == d.square_rungs;
}

nlohmann::json sensor_json(const sim::Scene& scene) {
  const sim::SensorSpec& s = scene.sensor;
  nlohmann::json json{{"type", sim::sensor_type_name(s.type)},
                      {"height_m", s.height_m},
                      {"roll_deg", s.roll_deg},
                      {"pitch_deg", s.pitch_deg},
                      {"yaw_deg", s.yaw_deg},
                      {"noise_sigma_m", s.noise_sigma_m},
                      {"range_min_m", s.range_min_m},
                      {"range_max_m", s.range_max_m},
                      {"mixed_pixel_probability", s.mixed_pixel_probability},
                      {"mixed_pixel_jump_m", s.mixed_pixel_jump_m}};
  if (s.type == sim::SensorType::SpinningLidar) {
    json["rings"] = s.rings;
    json["vertical_fov_deg"] = s.vertical_fov_deg;
    json["columns"] = s.columns;
  } else {
    json["fov_deg"] = s.fov_deg;
    json["beam_step_deg"] = s.beam_step_deg;
    json["spin_range_deg"] = s.spin_range_deg;
    json["spin_step_deg"] = s.spin_step_deg;
  }
  return json;
}

nlohmann::json model_json(const sim::LadderSpec& s) {
  return {{"inner_width_m", s.inner_width_m}, {"height_m", s.height_m},       {"rail_depth_m", s.rail_depth_m},
          {"rail_width_m", s.rail_width_m},   {"rung_pitch_m", s.rung_pitch_m}, {"first_rung_m", s.first_rung_m},
          {"rung_diameter_m", s.rung_diameter_m}, {"square_rungs", s.square_rungs}};
}

}  // namespace

ScanFiles write_scan_files(PluginRegistry& registry, const sim::Scene& scene, const sim::Scan& scan,
                           const std::string& out_dir, const std::string& scene_file, const SequenceFrameInfo* frame) {
  ScanFiles files{out_dir + "/" + scene.name + ".pcd", out_dir + "/" + scene.name + ".truth.json", {}};
  Params params;
  params.set("path", files.scan);
  params.set("format", std::string("binary_compressed"));
  run_single_node(registry, "io.write_cloud", params, {{"in", Value::of(scan.cloud)}});

  nlohmann::json truth;
  truth["scene"] = scene_file;
  truth["name"] = scene.name;
  truth["scan"] = scene.name + ".pcd";
  truth["points"] = scan.cloud.size();
  truth["sensor"] = sensor_json(scene);
  const Eigen::Vector3d gravity = scene.gravity_sensor() + Eigen::Vector3d::Zero();  // -0 becomes 0
  truth["gravity_sensor"] = {gravity.x(), gravity.y(), gravity.z()};
  truth["tilt_deg"] = scene.tilt_deg();
  truth["T_floor_sensor"] = matrix_to_json(scene.floor_sensor().matrix());
  if (frame)
    truth["sequence"] = {{"name", frame->name},
                         {"frame", frame->frame},
                         {"frames", frame->frames},
                         {"time_s", frame->frame / frame->rate_hz},
                         {"rate_hz", frame->rate_hz}};
  nlohmann::json ladders = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.ladders.size(); ++i) {
    const auto& l = scene.ladders[i];
    // How much of the ladder the scan shows: its points, and the span of
    // model z they cover (a tall fixed ladder is seen only in part).
    const Eigen::Matrix4d model_sensor = scan.T_sensor_model[i].inverse();
    std::size_t on_ladder = 0;
    double z_low = INFINITY, z_high = -INFINITY;
    for (std::size_t p = 0; p < scan.object.size(); ++p) {
      if (scan.object[p] != scan.ladder_object[i]) continue;
      ++on_ladder;
      const double z = (model_sensor * scan.cloud.points[p].cast<double>().homogeneous()).z();
      z_low = std::min(z_low, z);
      z_high = std::max(z_high, z);
    }
    // Along the floor from below the sensor to the foot, whatever the
    // sensor's attitude (a sequence's sensor walks away from the origin).
    nlohmann::json ladder{{"T_sensor_model", matrix_to_json(scan.T_sensor_model[i])},
                          {"distance_m", std::hypot(l.x_m - scene.sensor.x_m, l.y_m - scene.sensor.y_m)},
                          {"yaw_deg", l.yaw_deg},
                          {"lean_deg", l.lean_deg},
                          {"mounting", sim::mounting_name(l.mounting)},
                          {"wall", sim::wall_kind_name(l.wall)},
                          {"standoff_m", l.mounting == sim::Mounting::Fixed ? nlohmann::json(l.standoff_m) : nlohmann::json()},
                          {"points_on_ladder", on_ladder},
                          {"model_z_seen_m", on_ladder ? nlohmann::json{z_low, z_high} : nlohmann::json()},
                          {"model", model_json(l.spec)}};
    if (l.wall == sim::WallKind::Round) {
      ladder["wall_center_m"] = {l.wall_center_x_m, l.wall_center_y_m};
      ladder["wall_radius_m"] = l.wall_radius_m;
    }
    if (!is_default_model(l.spec)) {
      // Every frame of a sequence sees the same ladder: one model for all.
      const std::string stem = frame ? frame->name : scene.name;
      const std::string model_file = stem + (i ? ".ladder" + std::to_string(i) : "") + ".model.stl";
      if (!frame || frame->frame == 0) {
        sim::write_binary_stl(out_dir + "/" + model_file, sim::triangulate(sim::ladder_primitives(l.spec)));
        files.models.push_back(out_dir + "/" + model_file);
      }
      ladder["model_file"] = model_file;
    }
    ladders.push_back(ladder);
  }
  truth["ladders"] = ladders;
  write_json_atomically(files.truth, truth);
  return files;
}

std::vector<ScanFiles> write_sequence_files(PluginRegistry& registry, const sim::Scene& scene,
                                            const std::string& out_dir, const std::string& scene_file,
                                            const std::function<void(const ScanFiles&, const sim::Scan&)>& written) {
  const sim::SequenceSpec& q = scene.sequence.value();
  std::vector<ScanFiles> files;
  for (int k = 0; k < q.frames; ++k) {
    const sim::Scene frame_scene = sim::sequence_frame(scene, k);
    const sim::Scan scan = sim::simulate_scan(frame_scene);
    const SequenceFrameInfo info{scene.name, k, q.frames, q.rate_hz};
    files.push_back(write_scan_files(registry, frame_scene, scan, out_dir, scene_file, &info));
    if (written) written(files.back(), scan);
  }
  return files;
}

}  // namespace ladderflow::cli
