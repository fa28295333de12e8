// Normals, 3D Vector Pair key-points, ICP and the model reader on small
// inputs whose answers are known.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

std::map<std::string, Value> run(const std::string& type, const Params& params, std::map<std::string, Value> inputs) {
  return run_single_node(test::registry(), type, params, std::move(inputs));
}

// Two perpendicular 1 m squares (a corner), every 2 cm.
PointCloud corner() {
  PointCloud cloud;
  for (double a = 0; a < 1.0; a += 0.02)
    for (double b = 0; b < 1.0; b += 0.02) {
      cloud.points.emplace_back(2.0, a - 0.5, b);       // facing the sensor (-x)
      cloud.points.emplace_back(2.0 + a, 0.5, b);       // a side wall
    }
  return cloud;
}

PointCloud with_normals(const PointCloud& cloud) {
  Params params;
  params.set("radius_m", 0.05);
  return run("features.normals", params, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
}

KeypointSet keypoints_of(const PointCloud& cloud, std::int64_t seed, double c = 1.0) {
  Params params;
  params.set("count", std::int64_t{200});
  params.set("l1_m", 0.3);
  params.set("l2_m", 0.2);
  params.set("l_th_m", 0.03);
  params.set("i_th", -1.0);  // keep every pair: this test checks the geometry, not the selection
  params.set("c", c);
  params.set("seed", seed);
  return run("features.vector_pair_keypoints", params, {{"in", Value::cloud_with_normals(cloud)}})
      .at("keypoints")
      .get<KeypointSet>();
}

}  // namespace

TEST(Normals, TheGridAndFlannGiveTheSameNormalsBitForBit) {
  // A noisy corner with scattered points (some without neighbours: dropped).
  PointCloud cloud = corner();
  std::mt19937 random(9);
  std::normal_distribution<float> noise(0.f, 0.004f);
  for (auto& p : cloud.points) p += Eigen::Vector3f(noise(random), noise(random), noise(random));
  std::uniform_real_distribution<float> anywhere(-3.f, 3.f);
  for (int k = 0; k < 500; ++k) cloud.points.emplace_back(anywhere(random), anywhere(random), anywhere(random));
  Params grid, flann;
  grid.set("radius_m", 0.05);
  flann.set("radius_m", 0.05);
  flann.set("search", std::string("flann"));
  const auto a = run("features.normals", grid, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
  const auto b = run("features.normals", flann, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT(a.size(), cloud.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.points[i], b.points[i]) << i;
    ASSERT_EQ(a.normals[i], b.normals[i]) << i;
  }
  Params wrong;
  wrong.set("search", std::string("kdtree"));
  try {
    run("features.normals", wrong, {{"in", Value::of(cloud)}});
    ADD_FAILURE() << "an unknown search must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("search must be grid or flann, not 'kdtree'"), std::string::npos) << e.what();
  }
}

TEST(Normals, FitPlanesAndFaceTheViewpoint) {
  const PointCloud cloud = with_normals(corner());
  ASSERT_GT(cloud.size(), 4000u);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    if (std::abs(p.x() - 2.0f) < 1e-6f && p.y() < 0.4f && p.y() > -0.4f && p.z() > 0.1f && p.z() < 0.9f) {
      EXPECT_GT(cloud.normals[i].dot(Eigen::Vector3f(-1, 0, 0)), 0.99f);  // toward the origin
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
}

TEST(VectorPairKeypoints, EveryPairSatisfiesEquationOneAndSeven) {
  const PointCloud cloud = with_normals(corner());
  const KeypointSet keys = keypoints_of(cloud, 1, 1.0);
  ASSERT_EQ(keys.size(), 200u);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_TRUE(keys.points[i].isApprox(keys.centroids[i] + keys.features[i], 1e-5f));  // K = G + c S
    EXPECT_LE(keys.features[i].cwiseAbs().maxCoeff(), 1.0f + 1e-5f);                     // dot products of unit vectors
  }
}

TEST(VectorPairKeypoints, SameSeedSameKeypointsOtherSeedOthers) {
  const PointCloud cloud = with_normals(corner());
  const auto a = keypoints_of(cloud, 5), b = keypoints_of(cloud, 5), c = keypoints_of(cloud, 6);
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
}

TEST(VectorPairKeypoints, SelectionKeepsRareObservablePairs) {
  // With the paper's weights and threshold, a pair passes only when its
  // feature bin is rare: on a single plane every pair shares one bin.
  PointCloud plane;
  for (double a = 0; a < 1.0; a += 0.02)
    for (double b = 0; b < 1.0; b += 0.02) plane.points.emplace_back(2.0, a - 0.5, b);
  Params params;
  params.set("count", std::int64_t{100});
  params.set("l1_m", 0.3);
  params.set("l2_m", 0.2);
  const auto out = run("features.vector_pair_keypoints", params, {{"in", Value::cloud_with_normals(with_normals(plane))}});
  EXPECT_EQ(out.at("keypoints").get<KeypointSet>().size(), 0u);
  EXPECT_GT(out.at("pairs").get<std::int64_t>(), 100);
}

TEST(Icp, RecoversAKnownMotion) {
  KeypointSet target;
  for (double a = 0; a < 1.0; a += 0.05)
    for (double b = 0; b < 1.0; b += 0.05) {
      target.points.emplace_back(a, b, 0.3 * std::sin(3 * a) + 0.2 * b * b);
    }
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();
  truth.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  truth.topRightCorner<3, 1>() = Eigen::Vector3d(0.05, -0.03, 0.02);
  KeypointSet source;  // target = truth * source
  const Eigen::Matrix4d inverse = truth.inverse();
  for (const auto& p : target.points) source.points.push_back((inverse * p.cast<double>().homogeneous()).head<3>().cast<float>());
  Params params;
  params.set("max_correspondence_m", 0.3);
  params.set("initial_yaw_deg", 0.0);
  const auto out = run("registration.icp", params, {{"source", Value::of(source)}, {"target", Value::of(target)}});
  EXPECT_TRUE(out.at("converged").get<bool>());
  EXPECT_TRUE(out.at("pose").get<Pose>().matrix.isApprox(truth, 1e-3)) << out.at("pose").get<Pose>().matrix;
  EXPECT_LT(out.at("fitness").get<double>(), 1e-6);
}

TEST(Icp, TooFewKeypointsIsNotFoundRatherThanAnError) {
  Params params;
  const auto out = run("registration.icp", params, {{"source", Value::of(KeypointSet{})}, {"target", Value::of(KeypointSet{})}});
  EXPECT_FALSE(out.at("converged").get<bool>());
}

TEST(ReadModel, SamplesTheBundledStlWithNormalsAndSymmetries) {
  Params params;
  params.set("path", test::source_dir() + "/data/models/ladder.stl");
  params.set("points", std::int64_t{5000});
  const auto out = run("io.read_model", params, {});
  const auto& model = out.at("model").get<Model>();
  ASSERT_EQ(model.cloud.size(), 5000u);
  ASSERT_TRUE(model.cloud.has_normals());
  ASSERT_EQ(model.symmetries.size(), 2u);
  EXPECT_DOUBLE_EQ(model.symmetries[1](0, 0), -1.0);
  float top = 0, widest = 0;
  for (const auto& p : model.cloud.points) top = std::max(top, p.z()), widest = std::max(widest, std::abs(p.x()));
  EXPECT_NEAR(top, 3.0f, 0.01f);      // the default ladder is 3 m tall
  EXPECT_NEAR(widest, 0.25f, 0.01f);  // 0.45 m between rails of 2.5 cm
  // Same seed, same points.
  EXPECT_EQ(run("io.read_model", params, {}).at("model").get<Model>().cloud.points, model.cloud.points);
}

TEST(ReadModel, ReadsPlyAndObjMeshesAndPointClouds) {
  const std::string dir = test::temporary_dir("models");
  ASSERT_EQ(test::run_cli("ladder-model " + dir + "/l.ply --height-m 2").status, 0);
  Params params;
  params.set("path", dir + "/l.ply");
  params.set("points", std::int64_t{2000});
  const Model mesh_model = run("io.read_model", params, {}).at("model").get<Model>();
  float top = 0;
  for (const auto& p : mesh_model.cloud.points) top = std::max(top, p.z());
  EXPECT_NEAR(top, 2.0f, 0.01f);
  // The same ladder as OBJ.
  ASSERT_EQ(test::run_cli("ladder-model " + dir + "/l.obj --height-m 2").status, 0);
  params.set("path", dir + "/l.obj");
  const Model obj_model = run("io.read_model", params, {}).at("model").get<Model>();
  ASSERT_EQ(obj_model.cloud.size(), 2000u);
  float obj_top = 0;
  for (const auto& p : obj_model.cloud.points) obj_top = std::max(obj_top, p.z());
  EXPECT_NEAR(obj_top, 2.0f, 0.01f);
  params.set("path", dir + "/l.ply");
  // A PCD of bare points: used as it is, normals estimated.
  Params write;
  write.set("path", dir + "/points.pcd");
  PointCloud bare;
  for (const auto& p : mesh_model.cloud.points) bare.points.push_back(p);
  run_single_node(test::registry(), "io.write_cloud", write, {{"in", Value::of(bare)}});
  params.set("path", dir + "/points.pcd");
  const Model cloud_model = run("io.read_model", params, {}).at("model").get<Model>();
  EXPECT_EQ(cloud_model.cloud.size(), 2000u);
  EXPECT_TRUE(cloud_model.cloud.has_normals());
}

TEST(ReadModel, BadFilesAreNamed) {
  const std::string dir = test::temporary_dir("bad_models");
  std::ofstream(dir + "/bad.stl") << "solid nothing\nendsolid\n";
  std::ofstream(dir + "/m.step") << "ISO-10303-21;\n";
  std::ofstream(dir + "/dangling.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  for (const auto& [file, message] : std::vector<std::pair<std::string, std::string>>{
           {dir + "/bad.stl", "malformed or empty STL file"},
           {dir + "/dangling.ply", "a face refers to a vertex the file does not have"},
           {dir + "/m.step", "unsupported model format '.step' (expected .stl, .ply, .obj or .pcd)"},
           {dir + "/none.obj", "no such file"}}) {
    Params params;
    params.set("path", file);
    try {
      run("io.read_model", params, {});
      FAIL() << file;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), file + ": " + message);
    }
  }
}

namespace {

// A ladder as a lattice on a 1 cm grid: two rails 46 cm apart, 1.5 m tall,
// a rung every 30 cm; each point with a seeded random normal, so that pair
// features spread over many histogram bins. On the grid, distances between
// points keep clear of the tolerances below (squared distances in cm^2 are
// integers, the bounds are not), so a turned copy, rounded to floats
// differently, passes Eq. (1) for exactly the same pairs.
PointCloud lattice_ladder() {
  PointCloud cloud;
  for (int z = 0; z <= 150; ++z) cloud.points.emplace_back(-0.23f, 0.f, 0.01f * z), cloud.points.emplace_back(0.23f, 0.f, 0.01f * z);
  for (int rung = 15; rung <= 150; rung += 30)
    for (int x = -22; x <= 22; ++x) cloud.points.emplace_back(0.01f * x, 0.f, 0.01f * rung);
  std::mt19937 rng(7);
  std::normal_distribution<float> gauss(0.f, 1.f);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud.normals.push_back(Eigen::Vector3f(gauss(rng), gauss(rng) - 1.5f, gauss(rng)).normalized());
  return cloud;
}

PointCloud moved(const PointCloud& cloud, const Eigen::Matrix4d& T) {
  PointCloud out;
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out.points.push_back(R * cloud.points[i] + t);
    out.normals.push_back(R * cloud.normals[i]);
  }
  return out;
}

Eigen::Matrix4d motion(double yaw_deg, double roll_deg, const Eigen::Vector3d& t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(roll_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  T.topRightCorner<3, 1>() = t;
  return T;
}

KeypointSet lattice_keypoints(const PointCloud& cloud, const std::string& form) {
  Params params;
  params.set("count", std::int64_t{150});
  params.set("l_th_m", 0.0305);  // off the grid's distances (see lattice_ladder)
  params.set("keypoint_form", form);
  params.set("seed", std::int64_t{3});
  return run("features.vector_pair_keypoints", params, {{"in", Value::cloud_with_normals(cloud)}})
      .at("keypoints")
      .get<KeypointSet>();
}

Pose icp_pose(const KeypointSet& source, const KeypointSet& target, const std::string& form) {
  Params params;
  params.set("keypoint_form", form);
  params.set("max_correspondence_m", 1.0);
  params.set("max_iterations", std::int64_t{100});
  params.set("transformation_epsilon", 1e-6);
  return run("registration.icp", params, {{"source", Value::of(source)}, {"target", Value::of(target)}})
      .at("pose")
      .get<Pose>();
}

double rotation_error_deg(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  const Eigen::Matrix3d relative = a.topLeftCorner<3, 3>().transpose() * b.topLeftCorner<3, 3>();
  return std::acos(std::clamp(0.5 * (relative.trace() - 1.0), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

TEST(VectorPairKeypoints, ConcatenatedFormIsInvariantToRigidMotion) {
  const PointCloud model = lattice_ladder();
  const Eigen::Matrix4d T = motion(60, 15, Eigen::Vector3d(2.0, -0.7, 0.3));
  const KeypointSet a = lattice_keypoints(model, "concat"), b = lattice_keypoints(moved(model, T), "concat");
  ASSERT_GT(a.size(), 50u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((b.features[i] - a.features[i]).norm(), 1e-4f) << i;  // c S: the same for the turned copy
    const Eigen::Vector3f turned = (T * a.centroids[i].cast<double>().homogeneous()).head<3>().cast<float>();
    EXPECT_LT((b.centroids[i] - turned).norm(), 1e-4f) << i;  // G: turned with it
    EXPECT_EQ(b.points[i], b.centroids[i]);                    // registration moves G
  }
  // The sum form on the same cloud: K = G + c S, with S unscaled beside it.
  const KeypointSet sum = lattice_keypoints(model, "sum");
  ASSERT_GT(sum.size(), 0u);
  EXPECT_TRUE(sum.points[0].isApprox(sum.centroids[0] + sum.features[0], 1e-5f));
}

TEST(Icp, ConcatenatedKeypointsRecoverASixtyDegreeYawWhereSummedOnesDoNot) {
  const PointCloud model = lattice_ladder();
  const Eigen::Matrix4d T = motion(60, 0, Eigen::Vector3d(2.0, 0.5, 0.1));
  const PointCloud scene = moved(model, T);
  const Pose concat = icp_pose(lattice_keypoints(model, "concat"), lattice_keypoints(scene, "concat"), "concat");
  EXPECT_LT(rotation_error_deg(concat.matrix, T), 0.01) << concat.matrix;
  EXPECT_LT((concat.matrix.topRightCorner<3, 1>() - T.topRightCorner<3, 1>()).norm(), 1e-3) << concat.matrix;
  // K = G + c S: the offsets c S do not turn with the ladder, and ICP on
  // them stays far from the 60 deg.
  const Pose sum = icp_pose(lattice_keypoints(model, "sum"), lattice_keypoints(scene, "sum"), "sum");
  EXPECT_GT(rotation_error_deg(sum.matrix, T), 20.0) << sum.matrix;
}

TEST(Icp, ConcatNeedsCentroidsAndFeatures) {
  KeypointSet bare;
  for (int i = 0; i < 5; ++i) bare.points.emplace_back(i, 0, 0);
  Params params;
  params.set("keypoint_form", std::string("concat"));
  EXPECT_THROW(run("registration.icp", params, {{"source", Value::of(bare)}, {"target", Value::of(bare)}}), std::runtime_error);
}

TEST(VectorPairKeypoints, KeypointFormIsSumOrConcat) {
  Params params;
  params.set("keypoint_form", std::string("product"));
  EXPECT_ANY_THROW(run("features.vector_pair_keypoints", params, {{"in", Value::cloud_with_normals(lattice_ladder())}}));
  EXPECT_ANY_THROW(run("registration.icp", params, {{"source", Value::of(KeypointSet{})}, {"target", Value::of(KeypointSet{})}}));
}
