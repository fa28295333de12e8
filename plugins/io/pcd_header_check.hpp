// A check of a PCD file's header before PCL reads it: PCL 1.13's PCDReader
// crashes on some malformed files (text that is no PCD at all, fields whose
// counts disagree) instead of returning an error, and reads an ASCII body's
// words as 0 without saying so.
#pragma once

#include <string>

namespace ladderflow {

// Empty when the header is sound and the file holds the data it declares
// (for ASCII: every row there, with as many numbers as the header says);
// otherwise what is wrong, in words for the user.
std::string pcd_header_problem(const std::string& path);

}  // namespace ladderflow
