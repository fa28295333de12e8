// A graph loaded, validated and configured once, then run on many scans:
// the one object behind `ladderflow run`, `eval`, `track` and the Python
// module.
//
// Each run may override graph-level parameters (the scene, a seed, the
// gravity); only the nodes whose parameters change are configured again,
// and nodes whose inputs, parameters and files are those of the last run
// give its outputs again (the model is read and sampled once). A scan may
// be given in memory instead of as a file: it then stands in for the node
// that reads `${scene}`.
//
// Tracking (docs/graph-format.md, "Tracking"): a graph whose feedback
// edges `across: scans` carry the last scan's confirmed pose into the next
// scan. With a prior, the nodes listed under `tracking: skip` (the global
// search) do not run; when the prior is not confirmed, the scan is
// detected again from scratch.
#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ladderflow/executor.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow {

using ParamMap = std::map<std::string, std::string>;

struct SessionOptions {
  std::vector<std::string> plugin_dirs;  // searched after the default folders
  int threads = 0;                       // 0: all cores
  // Called after each node (the CLI's progress lines).
  std::function<void(const NodeRun&)> on_node_done;
};

// What one scan gave: the executor's result, the result file's JSON, and
// the graph as it was configured for it.
struct ScanOutcome {
  RunResult result;
  nlohmann::json json;
  const ValidatedGraph* graph = nullptr;
};

class Session {
 public:
  // Reads, validates and configures. Throws UsageError (file unreadable,
  // plugin refused) and GraphError (file:line:column, node).
  Session(const std::string& graph_path, ParamMap params = {}, SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const GraphDef& definition() const { return definition_; }
  const ValidatedGraph& graph() const { return *graph_; }  // with the last run's parameters
  PluginRegistry& registry() { return *registry_; }
  const SessionOptions& options() const { return options_; }
  void set_threads(int threads) { options_.threads = threads; }

  // Validates with `overrides` over the session's parameters (and
  // reconfigures what changed) without running. Throws GraphError.
  const ValidatedGraph& configure(const ParamMap& overrides = {});

  // One scan from scratch. Throws RunError naming the node and the pass.
  ScanOutcome run(const ParamMap& overrides = {});
  // The scan given in memory, in the sensor frame. Points with a NaN or
  // infinite coordinate are dropped and counted, as io.read_cloud does.
  // Throws UsageError when the graph has no io.read_cloud node reading
  // `${scene}`.
  ScanOutcome run_cloud(PointCloud cloud, const ParamMap& overrides = {});

  // The next scan of a sequence, with the last confirmed pose as its prior
  // (none at the start or after reset_track()). The JSON gains `track`:
  // {prior, confirmed, redetected}.
  ScanOutcome track(const ParamMap& overrides = {});
  ScanOutcome track_cloud(PointCloud cloud, const ParamMap& overrides = {});
  void reset_track() { carried_.clear(); }
  bool has_prior() const { return !carried_.empty(); }

 private:
  ScanOutcome execute(const ParamMap& overrides, const std::optional<PointCloud>& cloud, bool tracking);
  ScanOutcome execute_once(const ParamMap& overrides, const Value* cloud, const Value* dropped, bool with_prior);
  std::size_t scene_reader() const;  // the io.read_cloud node fed by ${scene}

  SessionOptions options_;
  ParamMap params_;
  std::unique_ptr<PluginRegistry> registry_;
  GraphDef definition_;
  // Two graphs alternate: the executor keeps a pointer to the current one
  // until reconfigure() has moved it to the other.
  std::unique_ptr<ValidatedGraph> graph_, spare_;
  ParamMap configured_with_;
  std::unique_ptr<Executor> executor_;
  std::map<std::size_t, Value> carried_;  // across-scans edge index -> value for the next scan
};

// ${name} in a graph file's node parameters: the nodes whose parameter is
// exactly that reference (the scene readers of `${scene}`).
std::vector<std::size_t> nodes_reading_param(const GraphDef& definition, const ValidatedGraph& graph,
                                             const std::string& name);

}  // namespace ladderflow
