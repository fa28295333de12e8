// ladderflow eval over sets where things go wrong: a scan that fails, a
// run killed or interrupted and resumed, a set split into shards and
// merged. Every per-scan field (all but the times, which are measured)
// must be what one uninterrupted run gives.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using ladderflow::test::run_cli;

namespace {

// Two scans with a ladder and one without, simulated once per test binary.
const std::string& scene_set() {
  static const std::string dir = [] {
    // ctest runs each case in a process of its own, at once: a folder each.
    const std::string d = ladderflow::test::temporary_dir("eval_runs_set_" + std::to_string(::getpid()));
    std::ofstream(d + "/empty_room.yaml") << "name: empty_room\nroom: {x_m: [-2, 4], y_m: [-3, 3]}\n"
                                             "objects: [{type: drum, center_m: [2, 1], radius_m: 0.3, height_m: 0.9}]\n";
    const std::string scenes = ladderflow::test::source_dir() + "/scenes/";
    const auto r = run_cli("simulate " + scenes + "pattern1.yaml " + scenes + "pattern2.yaml " + d + "/empty_room.yaml --out " + d);
    EXPECT_EQ(r.status, 0) << r.output;
    return d;
  }();
  return dir;
}

std::string graph() { return ladderflow::test::source_dir() + "/graphs/ladder.yaml"; }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<nlohmann::json> read_lines(const std::string& path) {
  std::vector<nlohmann::json> records;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) records.push_back(nlohmann::json::parse(line));
  return records;
}

// A record without what is measured rather than computed.
nlohmann::json without_times(nlohmann::json record) {
  for (const char* key : {"time_ms", "time_without_io_ms", "node_ms"}) record.erase(key);
  return record;
}

void expect_same_runs(const nlohmann::json& a, const nlohmann::json& b) {
  ASSERT_EQ(a["runs"].size(), b["runs"].size());
  for (std::size_t i = 0; i < a["runs"].size(); ++i)
    EXPECT_EQ(without_times(a["runs"][i]).dump(), without_times(b["runs"][i]).dump()) << "run " << i;
  for (const char* key : {"success_rate", "rejection_rate", "failed_runs", "wrong_found", "median_position_error_m",
                          "median_rotation_error_deg"})
    EXPECT_EQ(a[key].dump(), b[key].dump()) << key;
}

}  // namespace

TEST(EvalRuns, EachRunIsALineAndAFailedScanDoesNotStopTheRest) {
  const std::string dir = ladderflow::test::temporary_dir("eval_runs_failure");
  for (const auto& entry : fs::directory_iterator(scene_set())) fs::copy(entry.path(), dir + "/" + entry.path().filename().string());
  // pattern2's scan cut short: its graph fails to read it.
  fs::resize_file(dir + "/pattern2.pcd", 200);
  const auto r = run_cli("eval " + graph() + " --scenes " + dir + " --quiet --output " + dir + "/e.json");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(dir + "/pattern2.pcd"), std::string::npos) << r.output;
  const auto lines = read_lines(dir + "/e.runs.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["name"], "empty_room");
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_FALSE(lines[0]["found"].get<bool>());
  EXPECT_EQ(lines[2]["name"], "pattern2");
  EXPECT_EQ(lines[2]["status"], "failed");
  EXPECT_NE(lines[2]["error"].get<std::string>().find("pattern2.pcd"), std::string::npos);
  EXPECT_TRUE(lines[1]["success"].get<bool>());  // pattern1 still ran, after the failure's neighbour
  // Each record says why, as the result does: found with its coverage, and no ladder in the empty room.
  EXPECT_NE(lines[1]["reason"].get<std::string>().find("visible model points confirmed"), std::string::npos) << lines[1].dump();
  EXPECT_FALSE(lines[0]["reason"].get<std::string>().empty()) << lines[0].dump();
  const auto summary = read_json(dir + "/e.json");
  EXPECT_EQ(summary["failed_runs"], 1);
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_EQ(summary["runs"].size(), 3u);
}

TEST(EvalRuns, AResumedRunGivesTheSummaryOfOneRun) {
  const std::string dir = ladderflow::test::temporary_dir("eval_runs_resume");
  auto r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --quiet --output " + dir + "/whole.json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto whole = read_json(dir + "/whole.json");
  // A run killed while writing its second line: one record and a cut line.
  const auto lines = read_lines(dir + "/whole.runs.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  {
    std::ofstream cut(dir + "/cut.runs.jsonl");
    cut << lines[0].dump() << "\n" << lines[1].dump().substr(0, 40);
  }
  r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --output " + dir + "/cut.json --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("resuming: 1 runs recorded in " + dir + "/cut.runs.jsonl"), std::string::npos) << r.output;
  expect_same_runs(read_json(dir + "/cut.json"), whole);
  EXPECT_EQ(read_lines(dir + "/cut.runs.jsonl").size(), 3u);

  // Resuming a finished file runs nothing more.
  r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --output " + dir + "/cut.json --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("found="), std::string::npos) << r.output;
  expect_same_runs(read_json(dir + "/cut.json"), whole);

  // Another graph's runs are not taken for this one's.
  r = run_cli("eval " + ladderflow::test::source_dir() + "/graphs/ladder_paper.yaml --scenes " + scene_set() +
              " --output " + dir + "/cut.json --resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/cut.runs.jsonl: written for other graphs"), std::string::npos) << r.output;
}

TEST(EvalRuns, ShardsMergedEqualOneRun) {
  const std::string dir = ladderflow::test::temporary_dir("eval_runs_shards");
  const std::string two = graph() + " " + ladderflow::test::source_dir() + "/graphs/ladder_paper.yaml";
  auto r = run_cli("eval " + two + " --scenes " + scene_set() + " --quiet --output " + dir + "/whole.json");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int i = 0; i < 2; ++i) {
    r = run_cli("eval " + two + " --scenes " + scene_set() + " --quiet --shard " + std::to_string(i) + "/2 --output " + dir +
                "/shard" + std::to_string(i) + ".json");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_EQ(read_json(dir + "/shard0.json")["graphs"][0]["runs"].size(), 2u);  // scans 0 and 2
  EXPECT_TRUE(read_json(dir + "/shard0.json")["complete"].get<bool>());  // its own slice is whole
  r = run_cli("eval --merge " + dir + "/shard1.json " + dir + "/shard0.json --quiet --output " + dir + "/merged.json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto merged = read_json(dir + "/merged.json"), whole = read_json(dir + "/whole.json");
  EXPECT_TRUE(merged["complete"].get<bool>());
  ASSERT_EQ(merged["graphs"].size(), 2u);
  for (int g = 0; g < 2; ++g) expect_same_runs(merged["graphs"][g], whole["graphs"][g]);

  r = run_cli("eval --merge " + dir + "/shard0.json " + dir + "/shard0.json --output " + dir + "/twice.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("is in two of the files merged"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/twice.json"));
  r = run_cli("eval --merge " + dir + "/shard0.json " + dir + "/missing.json --output " + dir + "/m.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/missing.json: not an eval summary to merge"), std::string::npos) << r.output;
  for (const char* bad : {"2/2", "1", "a/3", "0/0", "-1/2"}) {
    r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --shard " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.output.find("--shard takes I/N with 0 <= I < N"), std::string::npos) << r.output;
  }
}

TEST(EvalRuns, CtrlCStopsAfterTheScanAtHandWithTheSummaryOfWhatWasDone) {
  const std::string dir = ladderflow::test::temporary_dir("eval_runs_interrupt");
  // Many repeats, so the signal comes while runs remain; the shell waits
  // for the first record, then sends SIGINT as Ctrl-C does.
  const std::string script = dir + "/interrupt.sh";
  std::ofstream(script) << "\"" << LADDERFLOW_CLI << "\" eval " << graph() << " --scenes " << scene_set()
                        << " --repeat 200 --quiet --threads 1 --output " << dir << "/e.json > " << dir << "/out.txt 2>&1 &\n"
                        << "pid=$!\nwhile [ ! -s " << dir << "/e.runs.jsonl ]; do sleep 0.05; done\n"
                        << "kill -INT $pid\nwait $pid\necho $? > " << dir << "/status.txt\n";
  ASSERT_EQ(std::system(("bash " + script).c_str()), 0);
  std::ifstream status_file(dir + "/status.txt");
  int status = -1;
  status_file >> status;
  EXPECT_EQ(status, 130);
  const auto summary = read_json(dir + "/e.json");
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_FALSE(summary["complete"].get<bool>());
  const auto lines = read_lines(dir + "/e.runs.jsonl");
  EXPECT_GE(lines.size(), 1u);
  EXPECT_LT(lines.size(), 600u);
  EXPECT_EQ(summary["runs"].size(), lines.size());
  std::ifstream out(dir + "/out.txt");
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("interrupted; " + std::to_string(lines.size()) + " runs recorded, carry on with --resume"),
            std::string::npos)
      << text;
}

TEST(EvalRuns, UsageMistakesAreNamed) {
  const std::string dir = ladderflow::test::temporary_dir("eval_runs_usage");
  auto r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--resume needs the runs file: --runs FILE.jsonl or --output"), std::string::npos) << r.output;
  r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --track --repeat 2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--track runs each sequence once; leave out --repeat"), std::string::npos) << r.output;
  r = run_cli("eval --merge " + dir + "/a.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("eval --merge needs --output ALL.json"), std::string::npos) << r.output;
  // A runs file with a bad line that is not the last: not a kill's cut, so refused.
  std::ofstream(dir + "/bad.runs.jsonl") << "not json\n{\"index\": 0}\n";
  r = run_cli("eval " + graph() + " --scenes " + scene_set() + " --runs " + dir + "/bad.runs.jsonl --resume");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/bad.runs.jsonl:1: not a run record"), std::string::npos) << r.output;
}
