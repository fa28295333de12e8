#include "eval_scene_facts.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ladderflow::cli {

namespace {

bool number_at(const nlohmann::json& object, const char* key, double& value) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return false;
  value = object[key].get<double>();
  return std::isfinite(value);
}

bool matrix_at(const nlohmann::json& rows, Eigen::Matrix4d& matrix) {
  if (!rows.is_array() || rows.size() != 4) return false;
  for (int i = 0; i < 4; ++i) {
    if (!rows[i].is_array() || rows[i].size() != 4) return false;
    for (int j = 0; j < 4; ++j) {
      if (!rows[i][j].is_number()) return false;
      matrix(i, j) = rows[i][j].get<double>();
    }
  }
  return matrix.allFinite();
}

// Gravity in the sensor frame: the truth's gravity_sensor, else (an older
// truth file) from the sensor's angles as eval reads them, else straight
// down the sensor's -z.
Eigen::Vector3d gravity_of(const nlohmann::json& truth) {
  const auto& g = truth.contains("gravity_sensor") ? truth["gravity_sensor"] : nlohmann::json();
  if (g.is_array() && g.size() == 3 && g[0].is_number() && g[1].is_number() && g[2].is_number()) {
    const Eigen::Vector3d v(g[0].get<double>(), g[1].get<double>(), g[2].get<double>());
    if (v.allFinite() && v.norm() > 1e-9) return v.normalized();
  }
  const nlohmann::json sensor = truth.contains("sensor") ? truth["sensor"] : nlohmann::json::object();
  auto angle = [&](const char* key) {
    double deg = 0;
    return number_at(sensor, key, deg) ? deg * M_PI / 180.0 : 0.0;
  };
  const Eigen::Matrix3d floor_sensor = (Eigen::AngleAxisd(angle("yaw_deg"), Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(angle("pitch_deg"), Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(angle("roll_deg"), Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
  return floor_sensor.transpose() * Eigen::Vector3d(0, 0, -1);
}

}  // namespace

nlohmann::json scene_facts(const nlohmann::json& truth) {
  nlohmann::json facts = nlohmann::json::object();
  if (!truth.is_object()) return facts;
  double noise = 0;
  if (truth.contains("sensor") && number_at(truth["sensor"], "noise_sigma_m", noise)) facts["noise_m"] = noise;

  if (!truth.contains("ladders") || !truth["ladders"].is_array() || truth["ladders"].empty()) return facts;
  const nlohmann::json& ladder = truth["ladders"][0];
  if (!ladder.is_object()) return facts;
  double distance = NAN;
  const bool recorded = number_at(ladder, "distance_m", distance);
  Eigen::Matrix4d T;
  if (!ladder.contains("T_sensor_model") || !matrix_at(ladder["T_sensor_model"], T)) {
    if (recorded) facts["distance_m"] = distance;
    return facts;
  }
  // Horizontal: the plane normal to gravity, through the sensor. The
  // sensor's own height above the floor does not change what is
  // horizontal, so this is the level frame's x-y plane seen from the sensor.
  const Eigen::Vector3d down = gravity_of(truth);
  auto horizontal = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v - v.dot(down) * down; };
  const Eigen::Vector3d foot = T.block<3, 1>(0, 3);
  if (!recorded) distance = horizontal(foot).norm();
  facts["distance_m"] = distance;

  double height_m = 3.0;  // the default model's
  if (ladder.contains("model")) number_at(ladder["model"], "height_m", height_m);
  const Eigen::Vector3d middle = foot + 0.5 * height_m * T.block<3, 1>(0, 2);
  const Eigen::Vector3d to_sensor = -horizontal(middle);
  const Eigen::Vector3d face = horizontal(T.block<3, 1>(0, 1));
  if (to_sensor.norm() < 1e-9 || face.norm() < 1e-9) return facts;  // overhead, or a face normal along gravity
  const double cosine = std::clamp(to_sensor.normalized().dot(face.normalized()), -1.0, 1.0);
  double angle = std::acos(cosine) * 180.0 / M_PI;
  if (angle > 90) angle = 180 - angle;
  facts["view_angle_deg"] = angle;
  return facts;
}

}  // namespace ladderflow::cli
