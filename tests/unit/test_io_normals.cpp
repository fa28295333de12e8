// io.read_model's normals of a model given as bare points come from PCL's
// NormalEstimation compiled from its templates inside the io library (so
// that it need not load libpcl_features): the same bits as libpcl_features'
// own, which this program links.
#include <gtest/gtest.h>

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <random>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

TEST(IoNormals, BarePointModelNormalsAreLibpclFeaturesOwn) {
  PointCloud sphere;
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss;
  for (int i = 0; i < 1500; ++i)
    sphere.points.push_back(Eigen::Vector3f(gauss(rng), 0.5f * gauss(rng), gauss(rng)).normalized() + Eigen::Vector3f(2, 0, 1));
  const std::string path = test::temporary_dir("io_normals") + "/model.pcd";
  Params write;
  write.set("path", path);
  run_single_node(test::registry(), "io.write_cloud", write, {{"in", Value::of(sphere)}});
  Params read;
  read.set("path", path);
  const PointCloud model = run_single_node(test::registry(), "io.read_model", read).at("cloud").get<PointCloud>();
  ASSERT_EQ(model.size(), sphere.size());

  // io's orientation (mesh_file.cpp) on libpcl_features' normals.
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : sphere.points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setKSearch(12);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& p : sphere.points) centroid += p;
  centroid /= static_cast<float>(sphere.size());
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    ASSERT_EQ(model.points[i], sphere.points[i]) << i;
    Eigen::Vector3f n = normals[i].getNormalVector3fMap();
    if (!n.allFinite() || n.squaredNorm() < 0.5f) n = (sphere.points[i] - centroid).normalized();
    if (n.dot(sphere.points[i] - centroid) < 0) n = -n;
    ASSERT_EQ(model.normals[i], n.normalized()) << i;
  }
}
