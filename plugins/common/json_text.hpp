// A 3-vector as the JSON list the nodes' JSON outputs carry (the result
// file embeds them): fixed decimals, so the text is the same on every run.
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <string>

namespace ladderflow {

inline std::string json_vector(const Eigen::Vector3d& v, int decimals) {
  char text[128];
  std::snprintf(text, sizeof(text), "[%.*f, %.*f, %.*f]", decimals, v.x(), decimals, v.y(), decimals, v.z());
  return text;
}

}  // namespace ladderflow
