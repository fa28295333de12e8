#include "laser_scanner.hpp"

#include <cmath>

#include "beam_returns.hpp"
#include "ray_caster.hpp"
#include "spinning_lidar.hpp"

namespace ladderflow::sim {

namespace {

// The MultiSense SL-like scanner: each line's plane contains the forward
// axis and turns about it; a depth edge is looked for between neighbouring
// beams of a line.
void scan_line_scanner(const SensorSpec& s, const RayCaster& caster, const Eigen::Isometry3d& floor_sensor,
                       BeamReturns& returns, Scan& scan) {
  const Eigen::Vector3d origin = floor_sensor.translation();
  const Eigen::Matrix3d sensor_to_floor = floor_sensor.linear();
  const int beams = static_cast<int>(std::floor(s.fov_deg / s.beam_step_deg + 1e-9)) + 1;
  const int lines = static_cast<int>(std::floor(s.spin_range_deg / s.spin_step_deg + 1e-9));
  std::vector<double> range(beams);
  std::vector<int> hit(beams);
  std::vector<Eigen::Vector3d> direction(beams);
  for (int line = 0; line < lines; ++line) {
    const double spin = (line * s.spin_step_deg) * M_PI / 180.0;
    for (int b = 0; b < beams; ++b) {
      const double alpha = (-0.5 * s.fov_deg + b * s.beam_step_deg) * M_PI / 180.0;
      const Eigen::Vector3d d_sensor(std::cos(alpha), std::sin(alpha) * std::cos(spin), std::sin(alpha) * std::sin(spin));
      direction[b] = d_sensor;
      range[b] = caster.cast(origin, sensor_to_floor * d_sensor, s.range_max_m, hit[b]);
    }
    for (int b = 0; b < beams; ++b) {
      const int n = b + 1 < beams ? b + 1 : b - 1;
      int object = hit[b];
      const double r = returns.measure(s, range[b], n >= 0 ? range[n] : -1, object);
      if (r < 0) continue;
      scan.cloud.points.push_back((r * direction[b]).cast<float>());
      scan.object.push_back(object);
    }
  }
}

}  // namespace

Scan simulate_scan(const Scene& scene) {
  const SensorSpec& s = scene.sensor;
  const auto solids = scene_solids(scene);
  const RayCaster caster(solids);
  const Eigen::Isometry3d floor_sensor = scene.floor_sensor();
  const Eigen::Isometry3d sensor_floor = floor_sensor.inverse();

  Scan scan;
  for (const auto& solid : solids) scan.object_kind.push_back(solid.kind);
  for (std::size_t i = 0; i < scene.ladders.size(); ++i) {
    scan.T_sensor_model.push_back((sensor_floor * scene.ladders[i].floor_model()).matrix());
    scan.ladder_object.push_back(static_cast<int>(scene.objects.size() + i));
  }
  BeamReturns returns(scene.seed);
  if (s.type == SensorType::SpinningLidar) scan_spinning_lidar(s, caster, floor_sensor, returns, scan);
  else scan_line_scanner(s, caster, floor_sensor, returns, scan);
  return scan;
}

}  // namespace ladderflow::sim
