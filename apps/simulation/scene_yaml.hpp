// Reading scene YAML with errors that name the file, line and column: the
// checks every section shares, and the readers of the sections that have
// their own files (sensor, ladders, sequence).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scene.hpp"

namespace ladderflow::sim {

class SceneYaml {
 public:
  explicit SceneYaml(std::string file) : file_(std::move(file)) {}

  // Throws std::runtime_error "file:line:column: message".
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  double number(const YAML::Node& node, const std::string& what) const;
  // A scalar's text; a list or a map there is an error naming the file.
  std::string text(const YAML::Node& node, const std::string& what) const;
  std::vector<double> numbers(const YAML::Node& node, std::size_t n, const std::string& what) const;
  double positive(const YAML::Node& node, const std::string& what) const;
  int integer(const YAML::Node& node, int min, int max, const std::string& what) const;
  std::string word(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& what) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;
  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) const;

 private:
  std::string file_;
};

void read_sensor(const SceneYaml& yaml, const YAML::Node& node, SensorSpec& sensor);

// `sensor` is the scene's, read before: the start of the sequence.
SequenceSpec read_sequence(const SceneYaml& yaml, const YAML::Node& node, const SensorSpec& sensor);

// `objects` are the scene's solids read so far: a ladder fixed to a round
// wall is put on the nearest of them.
LadderPlacement read_ladder(const SceneYaml& yaml, const YAML::Node& node, const std::vector<SceneObject>& objects);

}  // namespace ladderflow::sim
