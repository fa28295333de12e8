// Cloud files through PCL: what io.read_cloud, io.write_cloud and
// io.read_model share.
#pragma once

#include <string>
#include <vector>

#include "ladderflow/types.hpp"

namespace pcl {
struct PCLPointCloud2;
}

namespace ladderflow {

// The file's extension in lower case, with its dot (".pcd").
std::string lower_extension(const std::string& path);

// Reads a PCD or PLY file (by extension, case-insensitive). Points with a
// non-finite coordinate are skipped and counted in `dropped`; normals are
// kept when the file has normal_x/y/z. Throws std::runtime_error naming the
// file when it is missing, unreadable or malformed.
PointCloud read_cloud_file(const std::string& path, std::size_t& dropped);

// The x y z of every point PCL read into `blob` (a mesh's vertices too), in
// file order, each converted from whatever type the file stores it in:
// pcl::fromPCLPointCloud2 leaves a float field at 0 when the file's is a
// double or an integer. Non-finite points are kept (faces index them).
// Throws std::runtime_error naming `path` for a missing coordinate or a
// blob smaller than its own layout.
std::vector<Eigen::Vector3f> blob_points(const std::string& path, const pcl::PCLPointCloud2& blob);

// Writes PCD (`binary`, `binary_compressed`, `ascii`) or PLY (by the
// extension .ply) atomically: a temporary file beside it, then rename, so a
// failed write never leaves a half-written file under the final name.
void write_cloud_file(const std::string& path, const PointCloud& cloud, const std::string& pcd_format);

}  // namespace ladderflow
