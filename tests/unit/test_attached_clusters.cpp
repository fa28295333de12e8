// registration.ladder_axis on a fixed ladder's short view in one cluster
// with what holds it (filters.remove_large_clusters' removed points, given
// as `attached`): split along its planes, its face is found; a piece with
// its cluster bulging in front of it is not.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "../support/ladder_fixtures.hpp"
#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;
using test::add_ladder_front;
using test::expect_face_between;
using test::ladder_model;
using test::run;

namespace {

// A ladder's band, 0.6 m of it at x = 0.7, on brackets to a wall at 0.92.
PointCloud band_on_its_wall() {
  PointCloud cloud;
  add_ladder_front(cloud, 0.7, -0.3, 0.3);
  for (double y = -0.6; y <= 0.6; y += 0.01)
    for (double z = -0.3; z < 0.3; z += 0.02) cloud.points.emplace_back(0.92, y, z);  // the wall
  for (double side : {-0.2375, 0.2375})
    for (double x = 0.72; x < 0.92; x += 0.01)
      for (double z : {-0.2, 0.1}) cloud.points.emplace_back(x, side, z);  // brackets
  return cloud;
}

// Range noise of `sigma` along x, the line of sight.
void add_range_noise(PointCloud& cloud, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, sigma);
  for (auto& p : cloud.points) p.x() += noise(rng);
}

// ladder_axis on `attached` alone (no candidates), a short face allowed,
// the floor at -1.2 m.
std::map<std::string, Value> hypotheses_from_attached(const PointCloud& attached, Params params = {},
                                                     std::optional<double> noise_sigma = std::nullopt) {
  params.set("tolerance_m", 0.08);
  params.set("min_face_height_m", 0.35);
  std::map<std::string, Value> inputs{{"candidates", Value::of(PointCloud{})}, {"attached", Value::of(attached)},
                                      {"model", Value::of(ladder_model())}, {"floor_z", Value::of(-1.2)}};
  if (noise_sigma) inputs["noise_sigma"] = Value::of(*noise_sigma);
  return run("registration.ladder_axis", params, inputs);
}

}  // namespace

// A ladder's band (0.6 m of it, 0.7 m away) bolted to a wall 0.2 m behind it: one cluster too thick
// for a ladder, and wider than tall (its long axis lies across), handed
// over as `attached`; split along its planes, its face is still found.
TEST(LadderAxis, AShortViewOfALadderOnItsWallIsSplitFromIt) {
  expect_face_between(hypotheses_from_attached(band_on_its_wall()), 0.7, 0.8);
}

// As above, from a noisy lidar: 2.4 cm of range noise (along x, the line
// of sight) spreads the face over 3 cm of its plane. With the noise
// measured (`noise_sigma`), the split takes the face whole.
TEST(LadderAxis, ANoisyLadderOnItsWallIsSplitFromItByItsMeasuredNoise) {
  PointCloud attached = band_on_its_wall();
  add_range_noise(attached, 0.024f, 7);
  EXPECT_FALSE(hypotheses_from_attached(attached).at("found").get<bool>());  // split at 3 cm: in pieces
  expect_face_between(hypotheses_from_attached(attached, {}, 0.024), 0.68, 0.82);
}

// A ladder's band in one cluster with a curved surface 20 cm deep (a
// drum's half): behind it, as a wall and brackets would be, the band is
// split off and taken for a face; in front of it, toward the sensor, the
// band is what a plane through a drum leaves, and is refused.
TEST(LadderAxis, ASplitPieceWithItsClusterBulgingInFrontIsNoFace) {
  const auto band_with_bulge = [](double side) {
    PointCloud cloud;
    add_ladder_front(cloud, 2.0, -0.3, 0.4);
    for (double a = -1.2; a <= 1.2; a += 0.1)
      for (double z = -0.3; z < 0.4; z += 0.04) cloud.points.emplace_back(2.0 + side * 0.2 * std::cos(a), 0.26 * std::sin(a), z);
    return cloud;
  };
  Params params;
  params.set("max_face_fill", 0.6);
  const auto found_with = [&](const PointCloud& attached) {
    return hypotheses_from_attached(attached, params).at("found").get<bool>();
  };
  EXPECT_TRUE(found_with(band_with_bulge(+1)));   // behind: a ladder on its wall
  EXPECT_FALSE(found_with(band_with_bulge(-1)));  // in front: no ladder's face
}

// A noisy ladder's band alone in `attached`: the large-cluster filter took
// it for too thick (2.4 cm of range noise spreads it over 8 cm), but it is
// no thicker than a face may be, so there is nothing to split off: it is
// read as a face as it is.
TEST(LadderAxis, ANoisyBandTheLargeClusterFilterTookIsStillAFace) {
  PointCloud band;
  add_ladder_front(band, 0.7, -0.3, 0.3);
  add_range_noise(band, 0.024f, 11);
  expect_face_between(hypotheses_from_attached(band, {}, 0.024), 0.68, 0.82);
}
