#include "fixed_ladder.hpp"

#include <cmath>

namespace ladderflow::sim {

namespace {

constexpr double kBracketThickness = 0.05;  // flat bar, 50 mm high
constexpr double kBracketSpacing = 1.0;     // one pair every metre up
constexpr double kFirstBracket = 0.5;
constexpr double kFlatWallThickness = 0.1;
constexpr double kFlatWallAboveLadder = 0.5;

}  // namespace

double rail_outer_x(const LadderSpec& spec) { return 0.5 * spec.inner_width_m + spec.rail_width_m; }

bool mount_on_round_wall(LadderPlacement& ladder, double cx, double cy, double r) {
  const double ox = ladder.x_m - cx, oy = ladder.y_m - cy, off_axis = std::hypot(ox, oy);
  const double edge = rail_outer_x(ladder.spec), clear = r - ladder.standoff_m;
  if (off_axis < 1e-6 || clear <= edge) return false;
  // The rear outer edges, at (+-edge, -depth/2) in the model frame, are the
  // nearest points to the wall: put them at distance r - standoff from the
  // axis, which lies on the model's +y (the ladder faces the axis).
  const double foot_to_axis = std::sqrt(clear * clear - edge * edge) - 0.5 * ladder.spec.rail_depth_m;
  if (foot_to_axis <= 0) return false;
  const double ux = ox / off_axis, uy = oy / off_axis;  // outwards, toward the wall
  ladder.x_m = cx + ux * foot_to_axis;
  ladder.y_m = cy + uy * foot_to_axis;
  // Model y = -u (inwards); model x = y cross z.
  ladder.yaw_deg = std::atan2(ux, -uy) * 180.0 / M_PI;
  ladder.wall = WallKind::Round;
  ladder.wall_center_x_m = cx;
  ladder.wall_center_y_m = cy;
  ladder.wall_radius_m = r;
  return true;
}

double wall_model_y(const LadderPlacement& ladder, double model_x) {
  const double rear = -0.5 * ladder.spec.rail_depth_m;
  if (ladder.wall != WallKind::Round) return rear - ladder.standoff_m;
  const Eigen::Vector3d axis =
      ladder.floor_model().inverse() * Eigen::Vector3d(ladder.wall_center_x_m, ladder.wall_center_y_m, 0.0);
  const double dx = model_x - axis.x();
  return axis.y() - std::sqrt(std::max(0.0, ladder.wall_radius_m * ladder.wall_radius_m - dx * dx));
}

std::vector<SceneObject> mounting_solids(const LadderPlacement& ladder) {
  std::vector<SceneObject> solids;
  if (ladder.mounting != Mounting::Fixed) return solids;
  const Eigen::Isometry3d floor_model = ladder.floor_model();
  const LadderSpec& spec = ladder.spec;
  const double rail_x = 0.5 * (spec.inner_width_m + spec.rail_width_m), rear = -0.5 * spec.rail_depth_m;
  SceneObject brackets{"bracket", {}};
  for (double side : {-1.0, 1.0}) {
    // From 5 mm inside the rail to 1 cm into the wall, so no gap shows.
    const double front = rear + 0.005, back = wall_model_y(ladder, side * rail_x) - 0.01;
    for (double z = kFirstBracket; z <= spec.height_m - 0.2; z += kBracketSpacing) {
      Primitive bracket;
      bracket.pose = floor_model * Eigen::Translation3d(side * rail_x, 0.5 * (front + back), z);
      bracket.half_size = Eigen::Vector3d(0.5 * spec.rail_width_m, 0.5 * (front - back), 0.5 * kBracketThickness);
      brackets.parts.push_back(bracket);
    }
  }
  if (!brackets.parts.empty()) solids.push_back(brackets);
  if (ladder.wall == WallKind::Flat) {
    const double height = spec.height_m + kFlatWallAboveLadder;
    Primitive wall;
    wall.pose = floor_model * Eigen::Translation3d(0.0, wall_model_y(ladder, 0.0) - 0.5 * kFlatWallThickness, 0.5 * height);
    wall.half_size = Eigen::Vector3d(0.5 * ladder.wall_width_m, 0.5 * kFlatWallThickness, 0.5 * height);
    solids.push_back({"wall", {wall}});
  }
  return solids;
}

}  // namespace ladderflow::sim
