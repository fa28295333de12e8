// Wavefront OBJ meshes without PCL: PCL 1.13's OBJReader reads past its
// arrays on a short `v` line (a crash in boost's number parser), and throws
// std::length_error from a short `f` line, instead of an error.
// Only what a model needs is read: `v` positions and `f` faces (their
// vertex indices, whatever texture and normal indices they carry; negative
// indices count back from the last vertex). Other statements are skipped.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ascii_number.hpp"

namespace ladderflow {

struct ObjMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::vector<std::int64_t>> faces;  // 0-based, checked against `vertices`
};

// Throws std::runtime_error "<path>: line N: ..." on a statement it cannot
// read: a vertex with fewer than three numbers, a face index that is no
// whole number, is 0, or names a vertex the file does not have.
inline ObjMesh read_obj_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  ObjMesh mesh;
  std::string line, word;
  for (long number = 1; std::getline(in, line); ++number) {
    const std::string at = path + ": line " + std::to_string(number) + ": ";
    line = line.substr(0, line.find('#'));
    const char* cursor = line.c_str();
    while (*cursor == ' ' || *cursor == '\t') ++cursor;
    if (cursor[0] == 'v' && (cursor[1] == ' ' || cursor[1] == '\t')) {
      cursor += 2;
      double xyz[3];
      for (double& value : xyz)
        if (!next_ascii_number(cursor, value, word))
          throw std::runtime_error(at + "a vertex needs three numbers, x y z" +
                                   (word.empty() ? std::string() : " ('" + word.substr(0, 40) + "' is none)"));
      mesh.vertices.emplace_back(static_cast<float>(xyz[0]), static_cast<float>(xyz[1]), static_cast<float>(xyz[2]));
    } else if (cursor[0] == 'f' && (cursor[1] == ' ' || cursor[1] == '\t')) {
      cursor += 2;
      std::vector<std::int64_t> face;
      while (true) {
        while (*cursor == ' ' || *cursor == '\t' || *cursor == '\r') ++cursor;
        if (!*cursor) break;
        // "i", "i/t", "i/t/n" or "i//n": the position's index comes first.
        char* end = nullptr;
        const long long index = std::strtoll(cursor, &end, 10);
        const long long count = static_cast<long long>(mesh.vertices.size());
        const long long zero_based = index < 0 ? count + index : index - 1;
        if (end == cursor || (*end && *end != '/' && *end != ' ' && *end != '\t' && *end != '\r'))
          throw std::runtime_error(at + "a face's vertex index is not a whole number");
        // A negative index counts back from here; a positive one may name
        // a vertex further down, so it is checked at the end.
        if (index == 0 || zero_based < 0)
          throw std::runtime_error(at + "a face refers to vertex " + std::to_string(index) + ", which the file does not have");
        face.push_back(zero_based);
        cursor = end;
        while (*cursor && *cursor != ' ' && *cursor != '\t' && *cursor != '\r') ++cursor;
      }
      if (face.size() >= 3) mesh.faces.push_back(std::move(face));
    }
  }
  for (const auto& face : mesh.faces)
    for (const std::int64_t index : face)
      if (index >= static_cast<std::int64_t>(mesh.vertices.size()))
        throw std::runtime_error(path + ": a face refers to vertex " + std::to_string(index + 1) + " of " +
                                 std::to_string(mesh.vertices.size()));
  return mesh;
}

}  // namespace ladderflow
