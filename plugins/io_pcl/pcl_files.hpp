// Cloud and model files through PCL's readers and writers (and, for STL,
// its VTK bridge): what io.read_cloud_pcl, io.write_cloud_pcl and
// io.read_model_pcl do, beside the own ones of plugins/io. Kept so that
// the library's behaviour stays selectable and comparable
// (tests/unit/test_io_pcl.cpp). The checks that keep PCL 1.13 from
// crashing or misreading run first; a layout PCL is known to lay out
// wrong is an error here, never a wrong cloud.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ladderflow/types.hpp"

namespace pcl {
struct PCLPointCloud2;
}

namespace ladderflow {

// As read_cloud_file (plugins/io/cloud_file.hpp), through pcl::PCDReader
// and pcl::PLYReader.
PointCloud read_cloud_file_pcl(const std::string& path, std::size_t& dropped);

// As write_cloud_file, through pcl::io::savePCDFile* and savePLYFileBinary.
void write_cloud_file_pcl(const std::string& path, const PointCloud& cloud, const std::string& pcd_format);

// As read_model_points, through pcl::io::loadPolygonFileSTL (VTK),
// loadPLYFile and loadOBJFile.
PointCloud read_model_points_pcl(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how);

struct PlyHeader;

// What keeps PCL's PLYReader from a file it would misread: a vertex element
// with its coordinates, laid out as PCL lays it out right, and in ASCII
// every value a number. Throws std::runtime_error naming `path`.
void check_ply_for_pcl(const std::string& path, const PlyHeader& header);

// The x y z of every point PCL read into `blob` (a mesh's vertices too), in
// file order, each converted from whatever type the file stores it in:
// pcl::fromPCLPointCloud2 leaves a float field at 0 when the file's is a
// double or an integer. Non-finite points are kept (faces index them).
// Throws std::runtime_error naming `path` for a missing coordinate or a
// blob smaller than its own layout.
std::vector<Eigen::Vector3f> blob_points(const std::string& path, const pcl::PCLPointCloud2& blob);

}  // namespace ladderflow
