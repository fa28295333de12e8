// The simulator's sensor attitudes, spinning lidar, round walls, fixed
// ladders and the real variety of the random set.
#include <gtest/gtest.h>


#include "../support/test_support.hpp"
#include "fixed_ladder.hpp"
#include "laser_scanner.hpp"
#include "random_scenes.hpp"
#include "ray_caster.hpp"
#include "spinning_lidar.hpp"

using namespace ladderflow;
using namespace ladderflow::sim;

namespace {

// Distance from p to the surface of a box or finite cylinder (0 inside).
double distance_to(const Primitive& part, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = part.pose.inverse() * p;
  if (part.kind == Primitive::Kind::Box) return (q.cwiseAbs() - part.half_size).cwiseMax(0.0).norm();
  const double radial = std::max(0.0, std::hypot(q.x(), q.y()) - part.radius);
  const double along = std::max(0.0, std::abs(q.z()) - part.half_length);
  return std::hypot(radial, along);
}

double distance_to_ladder(const LadderSpec& spec, const Eigen::Vector3d& model_point) {
  double best = 1e9;
  for (const auto& part : ladder_primitives(spec)) best = std::min(best, distance_to(part, model_point));
  return best;
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ULL;
  return hash;
}

// The float bits of scenes/pattern1.yaml's scan, as the simulator made it
// before sensors had roll, yaw or kinds.
constexpr std::uint64_t kPattern1ScanHash = 1179619280094056487ULL;

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

}  // namespace

TEST(SensorAttitude, GravityAndTiltForKnownAttitudes) {
  struct Case {
    const char* sensor;
    Eigen::Vector3d gravity;
    double tilt;
  };
  const double s30 = 0.5, c30 = std::sqrt(3.0) / 2;
  const std::vector<Case> cases{
      {"{}", {0, 0, -1}, 0},
      {"{yaw_deg: 70}", {0, 0, -1}, 0},                 // yaw turns about gravity
      {"{pitch_deg: 30}", {s30, 0, -c30}, 30},          // nose down: gravity comes forward
      {"{pitch_deg: -30, yaw_deg: 120}", {-s30, 0, -c30}, 30},
      {"{roll_deg: 90}", {0, -1, 0}, 90},               // left side up: gravity to the right
      {"{roll_deg: 180}", {0, 0, 1}, 180},              // upside down
      {"{roll_deg: 180, pitch_deg: 180}", {0, 0, -1}, 0},
  };
  for (const auto& c : cases) {
    const Scene scene = parse_scene(std::string("sensor: ") + c.sensor + "\n", "g.yaml");
    EXPECT_LT((scene.gravity_sensor() - c.gravity).norm(), 1e-12) << c.sensor << ": " << scene.gravity_sensor().transpose();
    EXPECT_NEAR(scene.tilt_deg(), c.tilt, 1e-5) << c.sensor;
  }
}

// In any attitude, with either sensor, the truth pose puts the model on the
// points labelled as the ladder, and the floor lies `height_m` along the
// truth's gravity.
TEST(SensorAttitude, TruthPoseAndGravityMatchTheScanInAnyAttitude) {
  const std::vector<std::string> sensors{
      "{roll_deg: 20, pitch_deg: -15, yaw_deg: 40, spin_step_deg: 1.0}",
      "{roll_deg: 180, height_m: 1.5, spin_step_deg: 1.0}",
      "{type: spinning_lidar, rings: 64, vertical_fov_deg: 90, columns: 1024, pitch_deg: 35, roll_deg: -10, yaw_deg: -150}",
      "{type: spinning_lidar, rings: 128, vertical_fov_deg: 45, columns: 2048, roll_deg: 30, height_m: 0.5}",
  };
  for (const auto& sensor : sensors) {
    const Scene scene = parse_scene("seed: 3\nsensor: {noise_sigma_m: 0.002, mixed_pixel_probability: 0, " +
                                        sensor.substr(1) + "\nroom: {x_m: [-6, 6], y_m: [-6, 6]}\n" +
                                        "ladders: [{position_m: [-1.5, 1.8], yaw_deg: -20, lean_deg: 10}]\n",
                                    "t.yaml");
    const Scan scan = simulate_scan(scene);
    ASSERT_EQ(scan.T_sensor_model.size(), 1u);
    const Eigen::Matrix4d model_sensor = scan.T_sensor_model[0].inverse();
    std::vector<double> off_model, off_floor;
    const Eigen::Vector3d gravity = scene.gravity_sensor();
    for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
      const Eigen::Vector3d p = scan.cloud.points[i].cast<double>();
      if (scan.object[i] == scan.ladder_object[0])
        off_model.push_back(distance_to_ladder(scene.ladders[0].spec, (model_sensor * p.homogeneous()).head<3>()));
      else if (scan.object[i] >= 0 && scan.object_kind[scan.object[i]] == "floor")
        off_floor.push_back(std::abs(p.dot(gravity) - scene.sensor.height_m));
    }
    ASSERT_GT(off_model.size(), 100u) << sensor;
    ASSERT_GT(off_floor.size(), 1000u) << sensor;
    EXPECT_LT(percentile(off_model, 0.5), 0.003) << sensor;
    EXPECT_LT(percentile(off_model, 0.99), 0.01) << sensor;
    EXPECT_LT(percentile(off_floor, 0.99), 0.01) << sensor;
  }
}

TEST(SpinningLidar, RingsTimesColumnsBeamsAtTheRingElevations) {
  SensorSpec s;
  s.type = SensorType::SpinningLidar;
  s.rings = 32;
  s.vertical_fov_deg = 45;
  s.columns = 1024;
  const auto elevations = ring_elevations(s);
  ASSERT_EQ(elevations.size(), 32u);
  EXPECT_NEAR(elevations.front(), -22.5 * M_PI / 180, 1e-12);
  EXPECT_NEAR(elevations.back(), 22.5 * M_PI / 180, 1e-12);
  for (std::size_t r = 1; r < elevations.size(); ++r) EXPECT_NEAR(elevations[r] - elevations[r - 1], 45.0 / 31 * M_PI / 180, 1e-12);
  EXPECT_EQ(spinning_lidar_directions(s).size(), 32u * 1024u);

  // Inside a closed tower every beam returns: one point per beam, each on
  // one of the ring elevations, all around the sensor (behind it too).
  const Scene scene = parse_scene("sensor: {type: spinning_lidar, rings: 32, vertical_fov_deg: 45, columns: 1024, "
                                  "noise_sigma_m: 0, mixed_pixel_probability: 0}\n"
                                  "room: {shape: round, radius_m: 5, height_m: 10}\n",
                                  "l.yaml");
  const Scan scan = simulate_scan(scene);
  ASSERT_EQ(scan.cloud.size(), 32u * 1024u);
  int behind = 0;
  for (const auto& p : scan.cloud.points) {
    const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    double nearest = 1e9;
    for (double e : elevations) nearest = std::min(nearest, std::abs(e - elevation));
    EXPECT_LT(nearest, 1e-5);
    behind += p.x() < -1;
  }
  EXPECT_GT(behind, 8000);
}

TEST(RoundRoom, RayFromInsideHitsTheWallAtTheRadius) {
  Primitive tower;
  tower.kind = Primitive::Kind::CurvedWall;
  tower.radius = 3.0;
  tower.half_length = 4.0;
  tower.pose.translation() = Eigen::Vector3d(1.0, -0.5, 4.0);
  const Eigen::Vector3d origin(0.3, 0.2, 1.2);  // inside, off the axis
  for (double a = -M_PI; a < M_PI; a += 0.37) {
    const Eigen::Vector3d d = Eigen::Vector3d(std::cos(a), std::sin(a), 0.2).normalized();
    const double t = intersect(tower, origin, d);
    ASSERT_GT(t, 0);
    const Eigen::Vector3d hit = origin + t * d;
    EXPECT_NEAR(std::hypot(hit.x() - 1.0, hit.y() + 0.5), 3.0, 1e-9);
  }
  EXPECT_LT(intersect(tower, origin, {0, 0, 1}), 0);              // up the axis: open at the top
  EXPECT_NEAR(intersect(tower, {-4, -0.5, 1}, {1, 0, 0}), 2.0, 1e-9);  // from outside: the near side

  // A scan inside a round room: the wall points are at the radius.
  const Scene scene = parse_scene("sensor: {noise_sigma_m: 0, mixed_pixel_probability: 0, spin_step_deg: 3, pitch_deg: 20}\n"
                                  "room: {shape: round, center_m: [1, -0.5], radius_m: 3, height_m: 8}\n",
                                  "r.yaml");
  const Scan scan = simulate_scan(scene);
  const Eigen::Isometry3d floor_sensor = scene.floor_sensor();
  int on_wall = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    if (scan.object[i] < 0 || scan.object_kind[scan.object[i]] != "round_wall") continue;
    const Eigen::Vector3d p = floor_sensor * scan.cloud.points[i].cast<double>();
    EXPECT_NEAR(std::hypot(p.x() - 1.0, p.y() + 0.5), 3.0, 1e-4);
    ++on_wall;
  }
  EXPECT_GT(on_wall, 10000);
}

TEST(FixedLadder, RailsStandOffFlatAndRoundWallsByStandoff) {
  const Scene flat = parse_scene("ladders: [{position_m: [1.5, 0.5], yaw_deg: 100, mounting: fixed, standoff_m: 0.17,"
                                 " model: {height_m: 4.2}}]\n",
                                 "f.yaml");
  const Scene round = parse_scene("room: {shape: round, center_m: [0.5, 0.2], radius_m: 2.5, height_m: 7}\n"
                                  "ladders: [{position_m: [0, 3], mounting: fixed, wall: round, standoff_m: 0.18,"
                                  " model: {height_m: 6}}]\n",
                                  "r.yaml");
  for (const Scene* scene : {&flat, &round}) {
    const LadderPlacement& l = scene->ladders[0];
    ASSERT_EQ(l.mounting, Mounting::Fixed);
    const Eigen::Isometry3d T = l.floor_model();
    EXPECT_NEAR(T.translation().z(), 0.0, 1e-12);           // foot on the floor
    EXPECT_NEAR(T.linear().col(2).z(), 1.0, 1e-12);         // upright
    // The rails' rear faces, sampled over their width and height.
    const double outer = rail_outer_x(l.spec), inner = outer - l.spec.rail_width_m, rear = -0.5 * l.spec.rail_depth_m;
    double nearest = 1e9;
    for (double side : {-1.0, 1.0})
      for (double x = inner; x <= outer + 1e-12; x += l.spec.rail_width_m / 10)
        for (double z = 0; z <= l.spec.height_m; z += 0.5) {
          const Eigen::Vector3d p = T * Eigen::Vector3d(side * x, rear, z);
          double gap;
          if (l.wall == WallKind::Round) {
            gap = l.wall_radius_m - std::hypot(p.x() - l.wall_center_x_m, p.y() - l.wall_center_y_m);
          } else {
            // The flat wall's front face: the plane the ladder's -y meets.
            const auto solids = scene_solids(*scene);
            const Primitive& wall = solids.back().parts[0];
            ASSERT_EQ(solids.back().kind, "wall");
            gap = (wall.pose.inverse() * p).y() - wall.half_size.y();
          }
          EXPECT_GE(gap, l.standoff_m - 1e-9);
          nearest = std::min(nearest, gap);
        }
    EXPECT_NEAR(nearest, l.standoff_m, 1e-9);
  }
  // On the round wall, the ladder faces the axis.
  const LadderPlacement& l = round.ladders[0];
  const Eigen::Vector3d to_axis = Eigen::Vector3d(0.5, 0.2, 0) - l.floor_model().translation();
  EXPECT_NEAR(to_axis.normalized().dot(l.floor_model().linear().col(1)), 1.0, 1e-12);

  // A ray from the back of a rail toward the wall meets it at the standoff
  // (between brackets); the brackets reach from each rail to the wall.
  const auto solids = scene_solids(flat);
  const RayCaster caster(solids);
  const LadderPlacement& f = flat.ladders[0];
  const Eigen::Isometry3d T = f.floor_model();
  const double rail_x = 0.5 * (f.spec.inner_width_m + f.spec.rail_width_m), rear = -0.5 * f.spec.rail_depth_m;
  int object = -1;
  const double gap = caster.cast(T * Eigen::Vector3d(rail_x, rear - 1e-4, 1.0), T.linear() * Eigen::Vector3d(0, -1, 0), 5, object);
  EXPECT_NEAR(gap, 0.17 - 1e-4, 1e-9);
  EXPECT_EQ(solids[object].kind, "wall");
  const auto& brackets = solids[solids.size() - 2];
  ASSERT_EQ(brackets.kind, "bracket");
  ASSERT_EQ(brackets.parts.size(), 2u * 4u);  // at 0.5, 1.5, 2.5 and 3.5 m of a 4.2 m ladder
  for (std::size_t i = 0; i < brackets.parts.size(); ++i) {
    const double side = i < 4 ? -1 : 1, z = 0.5 + (i % 4);
    EXPECT_EQ(distance_to(brackets.parts[i], T * Eigen::Vector3d(side * rail_x, rear, z)), 0.0) << i;
    EXPECT_EQ(distance_to(brackets.parts[i], T * Eigen::Vector3d(side * rail_x, rear - 0.17, z)), 0.0) << i;
  }
}

TEST(RandomScenes, DefaultDrawIsUnchanged) {
  // The 100 scene files of --seed 1 as they were before the real variety.
  RandomSceneOptions options;
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (int i = 0; i < 100; ++i) {
    const std::string yaml = random_scene_yaml(options, i);
    hash = fnv1a(yaml.data(), yaml.size(), hash);
  }
  EXPECT_EQ(hash, 0xe5a1fa49e9624342ULL);
  // And a pattern's scan, bit for bit, though the sensor has gained roll and yaw.
  const Scan scan = simulate_scan(load_scene(test::source_dir() + "/scenes/pattern1.yaml"));
  EXPECT_EQ(scan.cloud.size(), 246095u);
  EXPECT_EQ(fnv1a(scan.cloud.points.data(), scan.cloud.points.size() * sizeof(scan.cloud.points[0])), kPattern1ScanHash);
}

TEST(RandomScenes, RealVarietyIsSeededAndDrawsWhatItSays) {
  RandomSceneOptions options;
  options.seed = 5;
  options.variety = SceneVariety::Real;
  EXPECT_EQ(random_scene_yaml(options, 7), random_scene_yaml(options, 7));
  EXPECT_NE(random_scene_yaml(options, 7), random_scene_yaml(options, 8));
  RandomSceneOptions other = options;
  other.seed = 6;
  EXPECT_NE(random_scene_yaml(options, 7), random_scene_yaml(other, 7));
  int lidars = 0, fixed = 0, round = 0, behind = 0, empty = 0;
  const int count = 100;
  for (int k = 0; k < count; ++k) {
    const Scene scene = parse_scene(random_scene_yaml(options, k), "r.yaml");
    const double bin = kTiltBins[k % 5];
    EXPECT_NEAR(scene.tilt_deg(), bin == 0 ? 1.25 : bin, 2.51) << k;
    EXPECT_GE(scene.sensor.height_m, 0.4);
    EXPECT_LE(scene.sensor.height_m, 1.6);
    const bool lidar = scene.sensor.type == SensorType::SpinningLidar;
    lidars += lidar;
    if (lidar) {
      EXPECT_TRUE(scene.sensor.rings == 32 || scene.sensor.rings == 64 || scene.sensor.rings == 128);
      EXPECT_TRUE(scene.sensor.vertical_fov_deg == 45 || scene.sensor.vertical_fov_deg == 90);
      EXPECT_TRUE(scene.sensor.columns == 1024 || scene.sensor.columns == 2048);
    }
    if (scene.ladders.empty()) {
      ++empty;
      continue;
    }
    const LadderPlacement& l = scene.ladders[0];
    const double distance = std::hypot(l.x_m, l.y_m);
    const double off_heading = std::remainder(std::atan2(l.y_m, l.x_m) - scene.sensor.yaw_deg * M_PI / 180, 2 * M_PI);
    behind += std::abs(off_heading) > M_PI / 2;
    if (!lidar) EXPECT_LE(std::abs(off_heading), 0.5 + 1e-3) << k;  // the line scanner's ladder is in front
    if (l.mounting == Mounting::Fixed) {
      ++fixed;
      round += l.wall == WallKind::Round;
      EXPECT_GE(distance, 0.49) << k;
      EXPECT_LE(distance, 1.01) << k;
      EXPECT_GE(l.standoff_m, 0.15);
      EXPECT_LE(l.standoff_m, 0.20);
      EXPECT_GE(l.spec.height_m, 3.0);
      EXPECT_LE(l.spec.height_m, 6.0);
    } else {
      EXPECT_GE(distance, 0.99) << k;
      EXPECT_LE(distance, 6.01) << k;
    }
  }
  EXPECT_GT(lidars, 30);
  EXPECT_LT(lidars, 70);
  EXPECT_GT(fixed, 40);
  EXPECT_GT(round, 15);
  EXPECT_GT(behind, 5);  // a 360 deg lidar's ladder may be behind it
  EXPECT_GE(empty, 3);
  EXPECT_LE(empty, 20);
}

TEST(Simulator, BadSensorRoomAndMountingKeysNameFileLineAndColumn) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sensor: {type: flash}\n", "s.yaml:1:16: unknown sensor type 'flash' (expected line_scanner, spinning_lidar)"},
      {"sensor: {type: spinning_lidar, fov_deg: 90}\n", "s.yaml:1:41: fov_deg belongs to a line_scanner; this sensor is a spinning_lidar"},
      {"sensor: {rings: 32}\n", "s.yaml:1:17: rings belongs to a spinning_lidar; this sensor is a line_scanner"},
      {"sensor: {type: spinning_lidar, rings: 32.5}\n", "s.yaml:1:39: rings must be a whole number from 1 to 1024"},
      {"sensor: {type: spinning_lidar, vertical_fov_deg: 200}\n", "s.yaml:1:50: vertical_fov_deg must be at most 180"},
      {"sensor: {roll_deg: x}\n", "s.yaml:1:20: roll_deg must be a number, not 'x'"},
      {"sensor: {yaw_deg: 400}\n", "s.yaml:1:19: yaw_deg must be from -360 to 360"},
      {"room: {shape: oval}\n", "s.yaml:1:15: unknown room shape 'oval' (expected box, round)"},
      {"room: {shape: round}\n", "s.yaml:1:7: a round room needs radius_m"},
      {"room: {shape: round, radius_m: 3, x_m: [0, 1]}\n", "s.yaml:1:35: unknown key 'x_m' in a round room"},
      {"objects: [{type: curved_wall, center_m: [0, 0], radius_m: 2}]\n",
       "s.yaml:1:11: curved_wall needs center_m [x, y], radius_m and height_m"},
      {"ladders: [{mounting: bolted}]\n", "s.yaml:1:22: unknown mounting 'bolted' (expected free, fixed)"},
      {"ladders: [{standoff_m: 0.2}]\n", "s.yaml:1:24: standoff_m is for a ladder with mounting: fixed"},
      {"ladders: [{mounting: fixed, lean_deg: 10}]\n", "s.yaml:1:39: a fixed ladder stands upright: lean_deg must be 0"},
      {"ladders: [{mounting: fixed, standoff_m: 2}]\n", "s.yaml:1:41: standoff_m must be at most 1"},
      {"ladders: [{mounting: fixed, wall: curved}]\n", "s.yaml:1:35: unknown wall 'curved' (expected flat, round)"},
      {"ladders: [{mounting: fixed, wall: round}]\n",
       "s.yaml:1:35: wall: round needs a round room or a curved_wall object in the scene"},
      {"room: {shape: round, radius_m: 3}\nladders: [{mounting: fixed, wall: round, yaw_deg: 10}]\n",
       "s.yaml:2:51: a ladder on a round wall faces the wall's axis: leave yaw_deg out"},
      {"room: {shape: round, radius_m: 0.3}\nladders: [{mounting: fixed, wall: round, position_m: [0.2, 0]}]\n",
       "s.yaml:2:11: the ladder does not fit inside its round wall"},
      {"room: {shape: round, radius_m: 3, height_m: 2}\nladders: [{mounting: fixed, wall: round}]\n",
       "s.yaml:2:11: the ladder is taller than its round wall"},
  };
  for (const auto& [yaml, message] : cases) {
    try {
      parse_scene(yaml, "s.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}
