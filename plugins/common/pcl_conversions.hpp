// Conversions between the core's PointCloud and PCL clouds. Header-only and
// used only inside plugins: PCL types never cross the plugin boundary.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "ladderflow/types.hpp"

namespace ladderflow::pcl_bridge {

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->points.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out->points[i].getVector3fMap() = points[i];
  out->width = static_cast<std::uint32_t>(points.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

inline pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const PointCloud& cloud) { return to_pcl(cloud.points); }

inline pcl::PointCloud<pcl::PointNormal>::Ptr to_pcl_normals(const PointCloud& cloud) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  out->points.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    out->points[i].getVector3fMap() = cloud.points[i];
    if (cloud.has_normals()) out->points[i].getNormalVector3fMap() = cloud.normals[i];
  }
  out->width = static_cast<std::uint32_t>(cloud.size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

template <class PointT>
PointCloud from_pcl(const pcl::PointCloud<PointT>& cloud) {
  PointCloud out;
  out.points.reserve(cloud.size());
  for (const auto& p : cloud.points) out.points.emplace_back(p.x, p.y, p.z);
  return out;
}

inline PointCloud from_pcl_normals(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  PointCloud out;
  out.points.reserve(cloud.size());
  out.normals.reserve(cloud.size());
  for (const auto& p : cloud.points) {
    out.points.emplace_back(p.x, p.y, p.z);
    out.normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
  }
  return out;
}

}  // namespace ladderflow::pcl_bridge
