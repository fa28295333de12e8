// The result file of ../shared/conventions.md: found, T_sensor_model,
// score, passes, timing_ms, written atomically.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "ladderflow/executor.hpp"

namespace ladderflow {

nlohmann::json value_to_json(const Value& value);
nlohmann::json matrix_to_json(const Eigen::Matrix4d& matrix);
// The inverse of matrix_to_json; throws nlohmann::json::exception on a bad shape.
Eigen::Matrix4d matrix_from_json(const nlohmann::json& rows);

// The graph outputs named `pose`, `score` and `found` fill the fields of
// the same meaning; every output is also listed under `outputs`.
nlohmann::json result_to_json(const ValidatedGraph& graph, const RunResult& result);

// Temporary file in the same folder, then rename. Throws Error.
void write_json_atomically(const std::string& path, const nlohmann::json& json);

// Fails early (UsageError) when the result could not be written later.
void check_output_path(const std::string& path);

}  // namespace ladderflow
