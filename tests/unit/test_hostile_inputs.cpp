// Hostile files (tests/hostile/ and generated here) through the command
// line, as a user would give them to the default ladder graph: each must
// end with exit status 1 or 2 and a message naming the file, or with
// status 0 and `found: false`; never a crash, a sanitizer report or a hang.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "../support/test_support.hpp"

namespace {

struct Hostile {
  std::string name;
  std::string option;  // --param scene=..., --param model=..., or validate / simulate
};

void PrintTo(const Hostile& c, std::ostream* out) { *out << c.option << " " << c.name; }

std::string hostile_dir() { return ladderflow::test::source_dir() + "/tests/hostile"; }

std::string generated_dir() {
  static const std::string dir = [] {
    // One folder per test process: ctest runs the cases in parallel
    // processes, and a shared folder would be cleared under another's feet.
    const std::string d = ladderflow::test::temporary_dir("hostile_generated_" + std::to_string(::getpid()));
    auto put = [&](const std::string& name, const std::string& bytes) { std::ofstream(d + "/" + name, std::ios::binary) << bytes; };
    for (const char* empty : {"empty.pcd", "empty.ply", "empty.stl", "empty.obj"}) put(empty, "");
    std::mt19937 rng(20261217);
    for (const char* name : {"random.pcd", "random.ply", "random.stl", "random.obj"}) {
      std::string bytes(4096, '\0');
      for (char& c : bytes) c = static_cast<char>(rng());
      put(name, bytes);
    }
    // Random bytes after a sound header: the body is what is hostile.
    std::string body(1200, '\0');
    for (char& c : body) c = static_cast<char>(rng());
    put("random_body.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA binary\n" + body);
    put("truncated.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n" +
                             std::string(120, '\0'));
    put("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 500\nproperty float x\nproperty float y\n"
                         "property float z\nend_header\n" + std::string(100, '\0'));
    std::string stl = std::string(80, ' ');
    const std::uint32_t count = 1000;
    stl += std::string(reinterpret_cast<const char*>(&count), 4) + std::string(50 * 3, '\0');
    put("truncated.stl", stl);
    // A face whose corners are NaN, in a binary STL.
    std::string nan_stl = std::string(80, ' ');
    const std::uint32_t one = 1;
    nan_stl += std::string(reinterpret_cast<const char*>(&one), 4);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 12; ++i) nan_stl += std::string(reinterpret_cast<const char*>(&nan), 4);
    put("nan_faces.stl", nan_stl + std::string(2, '\0'));
    std::string deep = "nodes:\n  - {id: n, type: testing.accumulate, params: {start: ";
    put("deep_graph.yaml", deep + std::string(8000, '[') + "1" + std::string(8000, ']') + "}}\n");
    return d;
  }();
  return dir;
}

class HostileInput : public ::testing::TestWithParam<Hostile> {};

std::string path_of(const std::string& name) {
  std::ifstream committed(hostile_dir() + "/" + name);
  return committed ? hostile_dir() + "/" + name : generated_dir() + "/" + name;
}

}  // namespace

TEST_P(HostileInput, FailsCleanlyOrFindsNoLadder) {
  const Hostile& c = GetParam();
  const std::string file = path_of(c.name);
  // A folder per case, not per file: a file read as a scene and as a model
  // is two cases, which ctest may run at once.
  const std::string out = ladderflow::test::temporary_dir("hostile_out_" + c.option + "_" + c.name);
  std::string args = "run " + ladderflow::test::source_dir() + "/graphs/ladder.yaml --quiet --param " + c.option + "=" +
                     file + " --output " + out + "/result.json";
  if (c.option == "validate") args = "validate " + file;
  if (c.option == "simulate") args = "simulate " + file + " --out " + out;
  const auto start = std::chrono::steady_clock::now();
  const auto result = ladderflow::test::run_cli_bounded(args, 120);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(result.timed_out) << c.name << " hung";
  ASSERT_EQ(result.signal, 0) << c.name << " crashed:\n" << result.output.substr(0, 2000);
  EXPECT_EQ(result.output.find("Sanitizer"), std::string::npos) << result.output.substr(0, 3000);
  EXPECT_EQ(result.output.find("runtime error:"), std::string::npos) << result.output.substr(0, 3000);
  if (result.status == 0) {
    ASSERT_NE(c.option, "validate") << c.name << " was accepted as a graph";
    ASSERT_NE(c.option, "simulate") << c.name << " was accepted as a scene";
    std::ifstream in(out + "/result.json");
    const auto json = nlohmann::json::parse(in);
    EXPECT_EQ(json["found"], false) << c.name << ": a ladder found in a hostile file";
  } else {
    EXPECT_TRUE(result.status == 1 || result.status == 2) << c.name << ": status " << result.status << "\n" << result.output;
    EXPECT_NE(result.output.find(file), std::string::npos) << c.name << ": the message does not name the file:\n" << result.output;
  }
  // Bombs and deep graphs are refused at once, not after a long walk.
  if (c.option == "validate" || c.option == "simulate") {
    EXPECT_LT(seconds, 20.0) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, HostileInput,
    ::testing::Values(Hostile{"empty.pcd", "scene"}, Hostile{"empty.ply", "scene"}, Hostile{"all_nan.pcd", "scene"},
                      Hostile{"all_inf.pcd", "scene"}, Hostile{"coordinates_1e30.pcd", "scene"},
                      Hostile{"wall_and_1e30.pcd", "scene"}, Hostile{"truncated.pcd", "scene"},
                      Hostile{"truncated.ply", "scene"}, Hostile{"header_lies.ply", "scene"},
                      Hostile{"random.pcd", "scene"}, Hostile{"random.ply", "scene"}, Hostile{"random_body.pcd", "scene"},
                      Hostile{"empty.stl", "model"}, Hostile{"empty.obj", "model"}, Hostile{"random.stl", "model"},
                      Hostile{"random.obj", "model"}, Hostile{"truncated.stl", "model"}, Hostile{"zero_area.stl", "model"},
                      Hostile{"nan_faces.obj", "model"}, Hostile{"nan_faces.stl", "model"},
                      Hostile{"coordinates_1e30.pcd", "model"}, Hostile{"model_coordinates_2e38.pcd", "model"},
                      // Out-of-bounds reads and writes and an unbounded allocation in
                      // the rewritten readers, reproduced by fuzz_ply and fuzz_pcd under
                      // AddressSanitizer (tests/unit/test_reader_regressions.cpp checks
                      // their messages).
                      Hostile{"two_vertex_elements.ply", "model"}, Hostile{"two_vertex_elements.ply", "scene"},
                      Hostile{"ascii_row_of_100003_values.pcd", "scene"},
                      Hostile{"ascii_declares_1e14_points.pcd", "scene"}, Hostile{"ascii_declares_1e14_points.pcd", "model"},
                      Hostile{"alias_bomb_graph.yaml", "validate"},
                      Hostile{"deep_graph.yaml", "validate"}, Hostile{"alias_bomb_scene.yaml", "simulate"}),
    [](const ::testing::TestParamInfo<Hostile>& info) {
      std::string name = info.param.option + "_" + info.param.name;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });
