// The numbers of an ASCII cloud body, one at a time, so that a word where
// a number belongs is an error: PCL's readers turn one into 0 (PCD) or NaN
// (PLY) and carry on.
#pragma once

#include <cstdlib>
#include <string>

namespace ladderflow {

// Reads the number at `cursor` (after spaces, tabs or a carriage return)
// and moves past it. False at the end of the line (`word` empty) or when
// the next word is no number (`word` is that word). `nan` and `inf` are
// numbers: organised scans mark missing returns with them.
inline bool next_ascii_number(const char*& cursor, double& value, std::string& word) {
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (*cursor && is_space(*cursor)) ++cursor;
  word.clear();
  if (!*cursor) return false;
  char* end = nullptr;
  value = std::strtod(cursor, &end);
  if (end == cursor || (*end && !is_space(*end))) {
    const char* stop = cursor;
    while (*stop && !is_space(*stop)) ++stop;
    word.assign(cursor, stop);
    return false;
  }
  cursor = end;
  return true;
}

}  // namespace ladderflow
