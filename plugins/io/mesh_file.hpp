// Model files: CAD meshes read through PCL (STL through its VTK bridge,
// PLY and OBJ natively) and sampled uniformly by area; point clouds read
// as they are.
#pragma once

#include <cstdint>
#include <string>

#include "ladderflow/types.hpp"

namespace ladderflow {

// Points with the normals of the triangles they were sampled from (or the
// cloud file's own, if any). `how` says what was done, for the log.
// Throws std::runtime_error naming the file.
PointCloud read_model_points(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how);

}  // namespace ladderflow
