// The corpus under tests/bad_graphs: each file states, in `# expect:`
// comments, the diagnostics it must produce (file:line:column and message
// prefix). Checked through the library and through `ladderflow validate`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using namespace ladderflow;

namespace {

std::vector<std::string> expectations(const fs::path& file) {
  std::vector<std::string> expected;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
  return expected;
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(test::source_dir()) / "tests" / "bad_graphs"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

class BadGraph : public ::testing::TestWithParam<fs::path> {};

}  // namespace

TEST_P(BadGraph, LibraryReportsEachExpectedDiagnostic) {
  const fs::path file = GetParam();
  const auto expected = expectations(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";
  std::string all;
  try {
    auto graph = validate_graph(parse_graph_file(file.string()), test::registry());
    Executor configured(graph);
    FAIL() << file << " was accepted";
  } catch (const GraphError& e) {
    all = e.what();
  }
  for (const auto& want : expected) {
    // Expectations with a position start "line:col:"; the text then reads
    // "<file>:line:col: ...". Without one, the message must appear anywhere.
    const bool positioned = std::isdigit(static_cast<unsigned char>(want[0]));
    const std::string needle = positioned ? file.string() + ":" + want : want;
    EXPECT_NE(all.find(needle), std::string::npos) << "missing: " << needle << "\nin:\n" << all;
  }
}

TEST_P(BadGraph, CliExitsTwoWithPosition) {
  const fs::path file = GetParam();
  const auto result = test::run_cli("validate '" + file.string() + "'");
  EXPECT_EQ(result.status, 2) << result.output;
  const std::string first = expectations(file).at(0);
  if (std::isdigit(static_cast<unsigned char>(first[0]))) {
    EXPECT_NE(result.output.find(file.string() + ":" + first.substr(0, first.find(' ') - 1)), std::string::npos)
        << result.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadGraph, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<fs::path>& info) { return info.param.stem().string(); });
