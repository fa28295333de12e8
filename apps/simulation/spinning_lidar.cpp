#include "spinning_lidar.hpp"

#include <cmath>

namespace ladderflow::sim {

std::vector<double> ring_elevations(const SensorSpec& s) {
  std::vector<double> elevations;
  const double fov = s.vertical_fov_deg * M_PI / 180.0;
  for (int ring = 0; ring < s.rings; ++ring)
    elevations.push_back(s.rings == 1 ? 0.0 : -0.5 * fov + ring * fov / (s.rings - 1));
  return elevations;
}

std::vector<Eigen::Vector3d> spinning_lidar_directions(const SensorSpec& s) {
  const auto elevations = ring_elevations(s);
  std::vector<Eigen::Vector3d> directions;
  directions.reserve(static_cast<std::size_t>(s.rings) * s.columns);
  for (int column = 0; column < s.columns; ++column) {
    const double azimuth = 2 * M_PI * column / s.columns;
    for (double elevation : elevations)
      directions.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                              std::sin(elevation));
  }
  return directions;
}

void scan_spinning_lidar(const SensorSpec& s, const RayCaster& caster, const Eigen::Isometry3d& floor_sensor,
                         BeamReturns& returns, Scan& scan) {
  const auto directions = spinning_lidar_directions(s);
  const Eigen::Vector3d origin = floor_sensor.translation();
  const Eigen::Matrix3d sensor_to_floor = floor_sensor.linear();
  // The whole revolution first: a beam's neighbour along its ring is in
  // the next column, which wraps round to the first.
  std::vector<double> range(directions.size());
  std::vector<int> hit(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
    range[i] = caster.cast(origin, sensor_to_floor * directions[i], s.range_max_m, hit[i]);
  const std::size_t rings = static_cast<std::size_t>(s.rings), columns = static_cast<std::size_t>(s.columns);
  for (std::size_t column = 0; column < columns; ++column) {
    const std::size_t next = columns > 1 ? (column + 1) % columns : column;
    for (std::size_t ring = 0; ring < rings; ++ring) {
      const std::size_t i = column * rings + ring, n = next * rings + ring;
      int object = hit[i];
      const double r = returns.measure(s, range[i], n != i ? range[n] : -1, object);
      if (r < 0) continue;
      scan.cloud.points.push_back((r * directions[i]).cast<float>());
      scan.object.push_back(object);
    }
  }
}

}  // namespace ladderflow::sim
