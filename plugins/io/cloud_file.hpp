// Cloud files without PCL: what io.read_cloud, io.write_cloud and
// io.read_model share, and with them their PCL twins (plugins/io_pcl),
// which keep PCL's readers and writers selectable.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ladderflow/types.hpp"

namespace ladderflow {

struct PlyHeader;

// The file's extension in lower case, with its dot (".pcd").
std::string lower_extension(const std::string& path);

// Throws std::runtime_error "<path>: no such file" or "<path>: not a
// regular file".
void require_regular_file(const std::string& path);

// Removes the points with a non-finite coordinate (their normals with
// them) and counts them in `dropped`; then drops the normals unless every
// one is finite and of about unit length.
void keep_finite_points(PointCloud& cloud, std::size_t& dropped);

// The vertex properties a cloud is read from: x y z, then nx ny nz or
// normal_x normal_y normal_z when all three are there. Throws
// std::runtime_error naming `path` when there is no vertex element, or a
// coordinate is missing ("the vertex element has no 'z' coordinate (its
// properties: x y intensity)") or a list.
std::vector<std::string> ply_point_properties(const std::string& path, const PlyHeader& header);

// Every vertex of a PLY file (non-finite ones included), with its normals
// (nx ny nz, or normal_x ...) when it has all three; `faces`, when given,
// gets the face element's corner lists. Throws std::runtime_error naming
// the file.
PointCloud read_ply_points(const std::string& path, std::vector<std::vector<std::int64_t>>* faces = nullptr);

// Reads a PCD or PLY file (by extension, case-insensitive). Points with a
// non-finite coordinate are skipped and counted in `dropped`; normals are
// kept when the file has normal_x/y/z. Throws std::runtime_error naming
// the file when it is missing, unreadable or malformed.
PointCloud read_cloud_file(const std::string& path, std::size_t& dropped);

// Writes `path` through `write`, which is given a temporary path in the
// same folder with the same extension and returns false when it failed;
// then renames it into place, so that a failed write never leaves a
// half-written file under the final name. Throws std::runtime_error
// naming `path` (the folder missing, the write failed, the rename).
void write_atomically(const std::string& path, const std::function<bool(const std::string& temporary)>& write);

// Writes PCD (`binary`, `binary_compressed`, `ascii`) or binary PLY (by the
// extension .ply), atomically, as PCL's writers lay them out (x y z, or
// PCL's PointNormal: x y z normal_x normal_y normal_z curvature).
void write_cloud_file(const std::string& path, const PointCloud& cloud, const std::string& pcd_format);

}  // namespace ladderflow
