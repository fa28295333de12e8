// Cloud files written byte for byte in the tests, as other tools write
// them, and reading them back through io.read_cloud.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/test_support.hpp"

namespace ladderflow::test {

// One property of a hand-written file: its PLY type name and, for each
// point, its value.
struct Column {
  std::string type, name;
  std::vector<double> values;
};

const std::vector<double> kX = {1.25, -0.002, 100.5, 0.001, -7.75};
const std::vector<double> kY = {-3.5, 2.75, -0.125, 0.004, 3.0e-3};
const std::vector<double> kZ = {0.001, 0.007, 3.0, -12.5, 0.1};
const std::vector<double> kNx = {0, 0, 1, 0.6, 0}, kNy = {0, 1, 0, 0.8, 0}, kNz = {1, 0, 0, 0, -1};
const std::vector<double> kRed = {255, 0, 128, 7, 1}, kGreen = {0, 2, 64, 8, 2}, kBlue = {10, 3, 32, 9, 3}, kAlpha = {200, 4, 16, 10, 4};

inline std::vector<double> constant(double value) { return std::vector<double>(kX.size(), value); }

inline std::size_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

// `value` stored as PLY type `t`, in the byte order asked for.
inline std::string binary(const std::string& t, double value, bool big_endian) {
  char bytes[8];
  auto store = [&](auto v) { std::memcpy(bytes, &v, sizeof v); };
  if (t == "char" || t == "int8") store(static_cast<std::int8_t>(value));
  else if (t == "uchar" || t == "uint8") store(static_cast<std::uint8_t>(value));
  else if (t == "short" || t == "int16") store(static_cast<std::int16_t>(value));
  else if (t == "ushort" || t == "uint16") store(static_cast<std::uint16_t>(value));
  else if (t == "int" || t == "int32") store(static_cast<std::int32_t>(value));
  else if (t == "uint" || t == "uint32") store(static_cast<std::uint32_t>(value));
  else if (t == "float" || t == "float32") store(static_cast<float>(value));
  else store(value);
  const std::size_t size = type_size(t);
  if (big_endian) std::reverse(bytes, bytes + size);  // the tests run on a little-endian machine
  return std::string(bytes, size);
}

inline std::string ascii(const std::string& t, double value) {
  std::ostringstream out;
  out.precision(t == "float" || t == "float32" ? 9 : 17);
  out << value;
  return out.str();
}

// A PLY file: `comments` after the format line, one vertex element of
// `columns`, then `more_elements` (header lines) whose body is `more_body`.
inline std::string ply(const std::string& format, const std::vector<Column>& columns, const std::string& comments = "",
                const std::string& more_elements = "", const std::string& more_body = "") {
  std::string out = "ply\nformat " + format + " 1.0\n" + comments + "element vertex " +
                    std::to_string(columns[0].values.size()) + "\n";
  for (const auto& c : columns) out += "property " + c.type + " " + c.name + "\n";
  out += more_elements + "end_header\n";
  for (std::size_t i = 0; i < columns[0].values.size(); ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (format == "ascii") out += (k ? " " : "") + ascii(columns[k].type, columns[k].values[i]);
      else out += binary(columns[k].type, columns[k].values[i], format == "binary_big_endian");
    }
    if (format == "ascii") out += "\n";
  }
  return out + more_body;
}

inline std::vector<Column> xyz(const std::string& type) { return {{type, "x", kX}, {type, "y", kY}, {type, "z", kZ}}; }

inline std::string write(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

inline std::string read_graph(const std::string& path) {
  return "nodes:\n  - {id: read, type: io.read_cloud, params: {path: '" + path +
         "'}}\n  - {id: sink, type: testing.cloud_sink}\nedges: [read.out -> sink.in]\noutputs: {cloud: sink.cloud}\n";
}

inline PointCloud read(const std::string& path) { return run_yaml(read_graph(path)).output("cloud").get<PointCloud>(); }

inline std::string read_error(const std::string& path) {
  try {
    read(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// The points read are the values written, each rounded to float once.
inline void expect_points(const PointCloud& cloud, const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z) {
  ASSERT_EQ(cloud.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(cloud.points[i].x(), static_cast<float>(x[i])) << "point " << i;
    EXPECT_EQ(cloud.points[i].y(), static_cast<float>(y[i])) << "point " << i;
    EXPECT_EQ(cloud.points[i].z(), static_cast<float>(z[i])) << "point " << i;
  }
}

inline void expect_error(const std::string& path, const std::string& reason) {
  const std::string message = read_error(path);
  EXPECT_EQ(message.find(path + ": "), message.find(path)) << message;
  EXPECT_NE(message.find(path + ": "), std::string::npos) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
}

// ctest runs each test on its own, in parallel: a folder a test.
inline std::string own_name() {
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

}  // namespace ladderflow::test
