#include "scan_output.hpp"

#include <nlohmann/json.hpp>

#include "ladderflow/single_node.hpp"
#include "result_json.hpp"

namespace ladderflow::cli {

ScanFiles write_scan_files(PluginRegistry& registry, const sim::Scene& scene, const sim::Scan& scan,
                           const std::string& out_dir, const std::string& scene_file) {
  ScanFiles files{out_dir + "/" + scene.name + ".pcd", out_dir + "/" + scene.name + ".truth.json"};
  Params params;
  params.set("path", files.scan);
  params.set("format", std::string("binary_compressed"));
  run_single_node(registry, "io.write_cloud", params, {{"in", Value::of(scan.cloud)}});

  nlohmann::json truth;
  truth["scene"] = scene_file;
  truth["name"] = scene.name;
  truth["scan"] = scene.name + ".pcd";
  truth["points"] = scan.cloud.size();
  truth["sensor"] = {{"height_m", scene.sensor.height_m},
                     {"pitch_deg", scene.sensor.pitch_deg},
                     {"noise_sigma_m", scene.sensor.noise_sigma_m},
                     {"range_max_m", scene.sensor.range_max_m}};
  nlohmann::json ladders = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.ladders.size(); ++i) {
    const auto& l = scene.ladders[i];
    std::size_t on_ladder = 0;
    for (int object : scan.object) on_ladder += object == scan.ladder_object[i];
    const Eigen::Vector3d origin = scan.T_sensor_model[i].topRightCorner<3, 1>();
    ladders.push_back({{"T_sensor_model", matrix_to_json(scan.T_sensor_model[i])},
                       {"distance_m", std::hypot(origin.x(), origin.y())},
                       {"yaw_deg", l.yaw_deg},
                       {"lean_deg", l.lean_deg},
                       {"points_on_ladder", on_ladder},
                       {"model",
                        {{"inner_width_m", l.spec.inner_width_m},
                         {"height_m", l.spec.height_m},
                         {"rail_depth_m", l.spec.rail_depth_m},
                         {"rail_width_m", l.spec.rail_width_m},
                         {"rung_pitch_m", l.spec.rung_pitch_m},
                         {"first_rung_m", l.spec.first_rung_m},
                         {"rung_diameter_m", l.spec.rung_diameter_m},
                         {"square_rungs", l.spec.square_rungs}}}});
  }
  truth["ladders"] = ladders;
  write_json_atomically(files.truth, truth);
  return files;
}

}  // namespace ladderflow::cli
