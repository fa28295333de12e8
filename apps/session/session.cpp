#include "session.hpp"

#include <cmath>

#include "ladderflow/errors.hpp"
#include "result_json.hpp"

namespace ladderflow {

namespace {

// The parameter text an in-memory scan stands under in the result file.
const char* kInMemoryScene = "<in-memory scan>";

ParamMap merged(const ParamMap& base, const ParamMap& overrides) {
  ParamMap all = base;
  for (const auto& entry : overrides) all[entry.first] = entry.second;
  return all;
}

}  // namespace

std::vector<std::size_t> nodes_reading_param(const GraphDef& definition, const ValidatedGraph& graph,
                                             const std::string& name) {
  const std::string reference = "${" + name + "}";
  std::vector<std::size_t> found;
  for (const NodeDef& node : definition.nodes)
    for (const auto& param : node.params)
      if (param.second.kind == RawValue::Kind::Scalar && param.second.scalar == reference) {
        const std::size_t index = graph.node_index(node.id);
        if (index < graph.nodes.size()) found.push_back(index);
      }
  return found;
}

Session::Session(const std::string& graph_path, ParamMap params, SessionOptions options)
    : options_(std::move(options)), params_(std::move(params)) {
  registry_ = std::make_unique<PluginRegistry>(PluginRegistry::default_search_dirs(options_.plugin_dirs));
  definition_ = parse_graph_file(graph_path);
  graph_ = std::make_unique<ValidatedGraph>(validate_graph(definition_, *registry_, params_));
  spare_ = std::make_unique<ValidatedGraph>();
  configured_with_ = params_;
  executor_ = std::make_unique<Executor>(*graph_);  // configure() may reject parameter combinations
}

Session::~Session() = default;

const ValidatedGraph& Session::configure(const ParamMap& overrides) {
  const ParamMap wanted = merged(params_, overrides);
  if (wanted == configured_with_) return *graph_;
  *spare_ = validate_graph(definition_, *registry_, wanted);
  executor_->reconfigure(*spare_);
  std::swap(graph_, spare_);
  configured_with_ = wanted;
  return *graph_;
}

std::size_t Session::scene_reader() const {
  for (std::size_t index : nodes_reading_param(definition_, *graph_, "scene")) {
    const std::string& type = graph_->nodes[index].type->contract.type_name;
    if (type.rfind("io.read_cloud", 0) == 0) return index;
  }
  throw UsageError(graph_->file + ": an in-memory scan needs an io.read_cloud node whose path is ${scene}");
}

ScanOutcome Session::execute_once(const ParamMap& overrides_in, const Value* cloud, const Value* dropped,
                                  bool with_prior) {
  // A scan with a prior runs with the graph's `tracking: params` (a wider
  // first ICP step: the sensor moved since the last scan).
  const ParamMap overrides = with_prior ? merged(overrides_in, graph_->tracking.params) : overrides_in;
  const ValidatedGraph& graph = configure(overrides);
  RunOptions run;
  run.threads = options_.threads;
  run.on_node_done = options_.on_node_done;
  if (cloud) run.given_outputs[scene_reader()] = {{"out", *cloud}, {"dropped", *dropped}};
  if (with_prior) {
    run.first_pass_values = carried_;
    run.skipped = graph.tracking.skip;
    run.passes = graph.tracking.passes;
  }
  ScanOutcome outcome;
  outcome.result = executor_->run(run);
  outcome.graph = &graph;
  outcome.json = result_to_json(graph, outcome.result);
  return outcome;
}

ScanOutcome Session::execute(const ParamMap& overrides_in, const std::optional<PointCloud>& cloud, bool tracking) {
  ParamMap overrides = overrides_in;
  Value cloud_value, dropped_value;
  if (cloud) {
    scene_reader();  // throws when nothing in the graph reads ${scene}
    // As io.read_cloud reads a file: points with a NaN or an infinite
    // coordinate are dropped and counted.
    PointCloud finite;
    finite.points.reserve(cloud->points.size());
    const bool normals = cloud->has_normals();
    for (std::size_t i = 0; i < cloud->points.size(); ++i) {
      if (!cloud->points[i].allFinite()) continue;
      finite.points.push_back(cloud->points[i]);
      if (normals) finite.normals.push_back(cloud->normals[i]);
    }
    const auto dropped = static_cast<std::int64_t>(cloud->points.size() - finite.points.size());
    cloud_value = normals ? Value::cloud_with_normals(std::move(finite)) : Value::of(std::move(finite));
    dropped_value = Value::of(dropped);
    overrides["scene"] = kInMemoryScene;
  }
  const Value* cloud_ptr = cloud ? &cloud_value : nullptr;
  const Value* dropped_ptr = cloud ? &dropped_value : nullptr;

  const bool with_prior = tracking && !carried_.empty();
  ScanOutcome outcome = execute_once(overrides, cloud_ptr, dropped_ptr, with_prior);
  bool confirmed = outcome.json.value("found", false);
  bool redetected = false;
  double ms = outcome.result.total_ms;
  if (with_prior && !confirmed) {
    // The prior was not confirmed: the ladder moved, or left the view.
    // Detect it from scratch, global search included.
    outcome = execute_once(overrides, cloud_ptr, dropped_ptr, false);
    redetected = true;
    ms += outcome.result.total_ms;
  }
  if (tracking) {
    // What the next scan starts from: each carried edge's source value at
    // the end of this scan, when its condition held.
    const ValidatedGraph& graph = *outcome.graph;
    const PassResult& last = outcome.result.passes.back();
    carried_.clear();
    for (std::size_t e = 0; e < graph.edges.size(); ++e) {
      const Connection& edge = graph.edges[e];
      if (!edge.next_scan) continue;
      auto condition = last.outputs[edge.condition_node].find(edge.condition_port);
      if (condition == last.outputs[edge.condition_node].end() || condition->second.type() != PortType::Boolean ||
          !condition->second.get<bool>())
        continue;
      auto value = last.outputs[edge.from_node].find(edge.from_port);
      if (value != last.outputs[edge.from_node].end() && !value->second.empty()) carried_[e] = value->second;
    }
    outcome.json["track"] = {{"prior", with_prior},
                             {"confirmed", with_prior && confirmed},
                             {"redetected", redetected},
                             {"prior_for_next", !carried_.empty()},
                             {"ms", ms}};  // both attempts when the prior was lost
  }
  return outcome;
}

ScanOutcome Session::run(const ParamMap& overrides) { return execute(overrides, std::nullopt, false); }

ScanOutcome Session::run_cloud(PointCloud cloud, const ParamMap& overrides) {
  return execute(overrides, std::move(cloud), false);
}

ScanOutcome Session::track(const ParamMap& overrides) { return execute(overrides, std::nullopt, true); }

ScanOutcome Session::track_cloud(PointCloud cloud, const ParamMap& overrides) {
  return execute(overrides, std::move(cloud), true);
}

}  // namespace ladderflow
