// Model files: CAD meshes (STL, PLY with faces, OBJ) read by ladderflow's
// own readers and sampled uniformly by area; point clouds (PCD, PLY
// without faces) read as they are. The sampling and the normals of a bare
// cloud are shared with io.read_model_pcl, which reads through PCL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ladderflow/types.hpp"

namespace ladderflow {

// `count` points drawn uniformly by area from the faces (polygons are
// fanned into triangles; faces without a finite, positive area are left
// out), seeded, each with the normal of its triangle (by the order of its
// corners). Throws std::runtime_error naming `path` for a corner the
// vertices do not have, or no face with an area.
PointCloud sample_mesh(const std::vector<Eigen::Vector3f>& vertices, const std::vector<std::vector<std::int64_t>>& faces,
                       std::size_t count, std::uint64_t seed, const std::string& path);

// A model given as points: at least three, and normals from 12
// neighbours turned away from the centroid when the file has none. `how`
// says what was done, for the log.
PointCloud model_from_cloud(const std::string& path, PointCloud cloud, std::string& how);

// Points with the normals of the triangles they were sampled from (or the
// cloud file's own, if any). `how` says what was done, for the log.
// Throws std::runtime_error naming the file.
PointCloud read_model_points(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how);

}  // namespace ladderflow
