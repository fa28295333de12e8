// PCD files without PCL: PCL 1.13's PCDReader crashes on malformed files
// (text that is no PCD at all, fields whose counts disagree, sizes its
// header parser takes without a check) and on some sound ones (the fuzz
// target found binary bodies whose bytes alone crash it), and reads an
// ASCII body's words as 0 without saying so. The header is checked, then
// the body read here, from the file in memory.
#pragma once

#include <string>

#include "ladderflow/types.hpp"

namespace ladderflow {

// Empty when the header is sound and the file holds the data it declares
// (for ASCII: every row there, with as many numbers as the header says);
// otherwise what is wrong, in words for the user. Also the guard in front
// of PCL's reader (io.read_cloud_pcl).
std::string pcd_header_problem(const std::string& path);

// Every point of the file (ascii, binary, binary_compressed), non-finite
// ones included: x y z and, when the file has all three with a COUNT of
// 1, normal_x normal_y normal_z (else `normals` is empty), each rounded
// once to float from whatever type the file stores. Throws
// std::runtime_error "<path>: malformed pcd file: <what>" for what
// pcd_header_problem finds or a compressed body that is no LZF, and
// "<path>: the file has no 'z' coordinate (its fields: ...)" or "<path>:
// field 'x' holds 3 values a point, not one coordinate".
PointCloud read_pcd_points(const std::string& path);

}  // namespace ladderflow
