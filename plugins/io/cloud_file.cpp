#include "cloud_file.hpp"

#include "pcd_header_check.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace ladderflow {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {

bool has_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  return std::any_of(blob.fields.begin(), blob.fields.end(), [&](const pcl::PCLPointField& f) { return f.name == name; });
}

}  // namespace

PointCloud read_cloud_file(const std::string& path, std::size_t& dropped) {
  // PCL prints its own messages; ours name the file and say what is wrong.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
  const std::string ext = lower_extension(path);
  pcl::PCLPointCloud2 blob;
  int status = -1;
  if (ext == ".pcd") {
    const std::string problem = pcd_header_problem(path);
    if (!problem.empty()) throw std::runtime_error(path + ": malformed pcd file: " + problem);
    pcl::PCDReader reader;
    status = reader.read(path, blob);
  } else if (ext == ".ply") {
    pcl::PLYReader reader;
    status = reader.read(path, blob);
  } else {
    throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");
  }
  if (status < 0) throw std::runtime_error(path + ": malformed or unreadable " + ext.substr(1) + " file");
  if (!has_field(blob, "x") || !has_field(blob, "y") || !has_field(blob, "z"))
    throw std::runtime_error(path + ": the file has no x, y, z fields");
  if (blob.data.size() < static_cast<std::size_t>(blob.width) * blob.height * blob.point_step)
    throw std::runtime_error(path + ": the file is truncated (fewer bytes than its header declares)");

  const bool with_normals = has_field(blob, "normal_x") && has_field(blob, "normal_y") && has_field(blob, "normal_z");
  PointCloud out;
  dropped = 0;
  if (with_normals) {
    pcl::PointCloud<pcl::PointNormal> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    for (const auto& p : cloud.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        ++dropped;
        continue;
      }
      out.points.emplace_back(p.x, p.y, p.z);
      out.normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
    }
    const bool all_finite = std::all_of(out.normals.begin(), out.normals.end(), [](const Eigen::Vector3f& n) {
      return n.allFinite() && n.squaredNorm() > 0.5f;
    });
    if (!all_finite) out.normals.clear();  // unusable normals: keep points only
  } else {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2(blob, cloud);
    out.points.reserve(cloud.size());
    for (const auto& p : cloud.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        ++dropped;
        continue;
      }
      out.points.emplace_back(p.x, p.y, p.z);
    }
  }
  return out;
}

void write_cloud_file(const std::string& path, const PointCloud& cloud, const std::string& pcd_format) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(path + ": the folder " + dir.string() + " does not exist");
  const std::string ext = lower_extension(path);
  // Same folder, so the rename is atomic; the extension is kept for PCL.
  const fs::path temporary = dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + ext);

  if (ext != ".pcd" && ext != ".ply")
    throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");

  int status = -1;
  if (cloud.size() == 0 && ext == ".pcd") {
    // PCL's writers refuse empty clouds; an empty result is still a result.
    std::ofstream out(temporary);
    out << pcl::PCDWriter::generateHeader(pcl::PointCloud<pcl::PointXYZ>()) << "DATA ascii\n";
    status = out.good() ? 0 : -1;
  } else if (cloud.has_normals()) {
    pcl::PointCloud<pcl::PointNormal> out;
    out.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      out.points[i].getVector3fMap() = cloud.points[i];
      out.points[i].getNormalVector3fMap() = cloud.normals[i];
    }
    if (ext == ".ply") status = pcl::io::savePLYFileBinary(temporary.string(), out);
    else if (pcd_format == "ascii") status = pcl::io::savePCDFileASCII(temporary.string(), out);
    else if (pcd_format == "binary_compressed") status = pcl::io::savePCDFileBinaryCompressed(temporary.string(), out);
    else status = pcl::io::savePCDFileBinary(temporary.string(), out);
  } else {
    pcl::PointCloud<pcl::PointXYZ> out;
    out.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) out.points[i].getVector3fMap() = cloud.points[i];
    if (ext == ".ply") status = pcl::io::savePLYFileBinary(temporary.string(), out);
    else if (pcd_format == "ascii") status = pcl::io::savePCDFileASCII(temporary.string(), out);
    else if (pcd_format == "binary_compressed") status = pcl::io::savePCDFileBinaryCompressed(temporary.string(), out);
    else status = pcl::io::savePCDFileBinary(temporary.string(), out);
  }
  if (status < 0) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot write the cloud");
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot move the written cloud into place: " + ec.message());
  }
}

}  // namespace ladderflow
