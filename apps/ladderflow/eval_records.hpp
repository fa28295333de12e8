// The scans an evaluation runs and the record of each run: one JSON object
// per (scan, repeat, graph), as eval writes it to its JSON-lines file the
// moment the run ends, and as summaries, `--resume` and `--merge` read it
// back (docs/evaluation.md, "Run records").
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "session.hpp"

namespace ladderflow::cli {

// One scan of a scene folder and what its truth file says.
struct EvalScene {
  std::size_t index = 0;  // in the whole set, sorted by truth file name (shards keep it)
  std::string truth_path;
  std::string sequence;  // tracking: the folder of the sequence; empty otherwise
  std::string name, scan, model_file;
  nlohmann::json truth;
  bool has_ladder = false;
  Eigen::Vector3d gravity_sensor = Eigen::Vector3d(0, 0, -1);
  double sensor_height_m = std::nan("");  // above the floor (the truth's T_floor_sensor); NaN when not given
  double tilt_deg = 0;
  std::string sensor_type = "line_scanner";
  std::string mounting = "none";  // of the first ladder: free, fixed; none without a ladder
  std::string wall = "none";
  std::string error;  // the truth file could not be read: the run is recorded as failed
};

// DIR/*.truth.json sorted by name, or when DIR holds none, those of each
// of its folders in name order (a folder of sequences); with `sequences`
// each folder is a sequence. Throws UsageError when there is none.
std::vector<EvalScene> list_scenes(const std::string& dir, bool sequences);

// The graph parameters of one run: `scene`, `seed` (base + repeat), the
// scan's own `model`, with `from_truth.gravity` its true gravity and with
// `from_truth.sensor_height` its sensor's true height above the floor.
struct FromTruth {
  bool gravity = false, sensor_height = false;
};
ParamMap run_params(const EvalScene& scene, const ParamMap& base, int base_seed, int repeat, FromTruth from_truth);

// The record of a run that gave a result, scored against the truth.
nlohmann::json score_run(const EvalScene& scene, const ScanOutcome& outcome, std::size_t graph_index,
                         const std::string& graph_path, int repeat);
// The record of a run whose graph (or truth file) failed.
nlohmann::json failed_run(const EvalScene& scene, std::size_t graph_index, const std::string& graph_path, int repeat,
                          const std::string& error);

// Records in the order one uninterrupted, unsharded run writes them.
void sort_records(std::vector<nlohmann::json>& records);
// The key that names a run in a record set: scene index, repeat, graph.
std::string record_key(const nlohmann::json& record);

// A graph parameter's text for a direction: "[x, y, z]".
std::string vector_text(const Eigen::Vector3d& v);

}  // namespace ladderflow::cli
