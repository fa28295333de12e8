// PCD files without PCL: PCL 1.13's PCDReader crashes on malformed files
// (text that is no PCD at all, fields whose counts disagree, sizes its
// header parser takes without a check) and on some sound ones (the fuzz
// target found binary bodies whose bytes alone crash it), and reads an
// ASCII body's words as 0 without saying so. The header is checked, then
// the body read here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ladderflow {

// Empty when the header is sound and the file holds the data it declares
// (for ASCII: every row there, with as many numbers as the header says);
// otherwise what is wrong, in words for the user.
std::string pcd_header_problem(const std::string& path);

struct PcdCloud {
  std::vector<std::string> fields;          // as the header names them
  std::vector<std::size_t> counts;          // each field's COUNT
  std::vector<std::vector<float>> columns;  // a field's value per point (empty when its COUNT is not 1)
};

// Every field of COUNT 1 of every point (ascii, binary, binary_compressed),
// rounded once to float. Throws std::runtime_error "<path>: malformed pcd
// file: <what>" for what pcd_header_problem finds, or a compressed body
// that is no LZF.
PcdCloud read_pcd_file(const std::string& path);

}  // namespace ladderflow
