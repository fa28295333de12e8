#include "ladderflow/executor.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <sys/stat.h>
#include <thread>

#include "ladderflow/errors.hpp"

namespace ladderflow {

int effective_thread_count(int threads) {
  if (threads > 0) return threads;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

Value RunResult::output(const ValidatedGraph& graph, const std::string& name, int pass) const {
  if (passes.empty()) return {};
  const std::size_t p = pass <= 0 ? passes.size() - 1 : static_cast<std::size_t>(pass - 1);
  if (p >= passes.size()) return {};
  for (const auto& out : graph.outputs) {
    if (out.name != name) continue;
    const auto& produced = passes[p].outputs[out.node];
    auto it = produced.find(out.port);
    return it == produced.end() ? Value() : it->second;
  }
  return {};
}

Executor::Executor(const ValidatedGraph& graph) : graph_(&graph) {
  std::vector<Diagnostic> failures;
  nodes_.resize(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) create_node(i, failures);
  if (!failures.empty()) throw GraphError(failures);
  previous_inputs_.resize(nodes_.size());
  last_run_.resize(nodes_.size());
}

void Executor::create_node(std::size_t index, std::vector<Diagnostic>& failures) {
  const ValidatedNode& node = graph_->nodes[index];
  std::shared_ptr<Node> instance = node.type->instantiate();
  try {
    instance->configure(node.params);
  } catch (const std::exception& e) {
    failures.push_back({node.where, node.id, e.what()});
  }
  nodes_[index] = std::move(instance);
}

void Executor::reconfigure(const ValidatedGraph& graph) {
  const ValidatedGraph& old = *graph_;
  bool same_nodes = graph.nodes.size() == old.nodes.size();
  for (std::size_t i = 0; same_nodes && i < graph.nodes.size(); ++i)
    same_nodes = graph.nodes[i].id == old.nodes[i].id && graph.nodes[i].type == old.nodes[i].type;
  if (!same_nodes) throw std::invalid_argument(graph.file + ": reconfigure needs the same nodes as the graph loaded");
  std::vector<bool> changed(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i)
    changed[i] = graph.nodes[i].params.entries() != old.nodes[i].params.entries();
  graph_ = &graph;
  std::vector<Diagnostic> failures;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    if (!changed[i]) continue;
    create_node(i, failures);
    last_run_[i].clear();
  }
  if (!failures.empty()) throw GraphError(failures);
}

Executor::~Executor() = default;

namespace {

// What the files that a node's parameters name looked like: a scan or a
// model rewritten between two runs must be read again.
std::string file_stamps(const Params& params) {
  std::string stamps;
  for (const auto& entry : params.entries()) {
    const auto* text = std::get_if<std::string>(&entry.second);
    struct stat info {};
    if (!text || text->empty() || ::stat(text->c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
    stamps += *text + '|' + std::to_string(info.st_size) + '|' + std::to_string(info.st_mtim.tv_sec) + '.' +
              std::to_string(info.st_mtim.tv_nsec) + '|' + std::to_string(info.st_ino) + ';';
  }
  return stamps;
}

}  // namespace

void Executor::run_node(std::size_t index, int pass, PassResult& result, const PassResult* previous,
                        const RunOptions& options) {
  const ValidatedNode& node = graph_->nodes[index];
  const Contract& contract = node.type->contract;
  NodeRun& run = result.runs[index];
  run.node = node.id;
  run.type = contract.type_name;
  run.pass = pass;
  if (std::find(options.skipped.begin(), options.skipped.end(), index) != options.skipped.end()) {
    run.skipped = true;
    return;
  }
  auto given = options.given_outputs.find(index);
  if (given != options.given_outputs.end()) {
    for (const auto& port : contract.outputs) {
      auto it = given->second.find(port.name);
      if (it == given->second.end() || it->second.empty())
        throw std::invalid_argument("its output '" + port.name + "' was to be given but is missing");
      if (!port_type_accepts(port.type, it->second.type()))
        throw std::invalid_argument("its given output '" + port.name + "' is '" + port_type_name(it->second.type()) +
                                    "', not '" + port_type_name(port.type) + "'");
      result.outputs[index][port.name] = it->second;
      run.points_out += it->second.point_count();
    }
    run.given = true;
    return;
  }

  std::map<std::string, Value> inputs;
  for (std::size_t e = 0; e < graph_->edges.size(); ++e) {
    const Connection& edge = graph_->edges[e];
    if (edge.to_node != index) continue;
    Value value;
    const std::map<std::string, Value>* source = nullptr;
    if (!edge.feedback) {
      source = &result.outputs[edge.from_node];
    } else if (previous && !edge.scans_only) {
      source = &previous->outputs[edge.from_node];
    } else {  // the first pass, or an edge that carries values between scans only
      auto first = options.first_pass_values.find(e);
      value = first != options.first_pass_values.end() ? first->second : edge.initial;
    }
    if (source) {
      auto it = source->find(edge.from_port);
      if (it != source->end()) value = it->second;  // absent: its node was skipped
    }
    if (!value.empty()) inputs[edge.to_port] = value;
  }
  for (const auto& entry : inputs) run.points_in += entry.second.point_count();
  if (previous && contract.reuse_across_passes && previous_inputs_[index] == inputs) {
    result.outputs[index] = previous->outputs[index];
    for (const auto& entry : result.outputs[index]) run.points_out += entry.second.point_count();
    run.reused = true;
    return;
  }
  previous_inputs_[index] = inputs;

  const std::size_t p = static_cast<std::size_t>(pass - 1);
  LastRun& last = last_run_[index][p];
  std::string stamps;
  if (contract.reuse_across_passes) {
    stamps = file_stamps(node.params);
    if (last.valid && last.inputs == inputs && last.file_stamps == stamps) {
      result.outputs[index] = last.outputs;
      for (const auto& entry : result.outputs[index]) run.points_out += entry.second.point_count();
      run.notes = last.notes;
      run.from_last_run = true;
      return;
    }
  }

  last.valid = false;
  ProcessContext context(contract, pass, inputs, effective_thread_count(options.threads));
  const auto start = std::chrono::steady_clock::now();
  nodes_[index]->process(context);
  run.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (const auto& port : contract.outputs) {
    if (!context.outputs().count(port.name))
      throw std::logic_error("the node did not produce its output '" + port.name + "'");
  }
  for (const auto& entry : context.outputs()) run.points_out += entry.second.point_count();
  run.notes = context.notes();
  result.outputs[index] = context.outputs();
  if (contract.reuse_across_passes) {
    last.inputs = std::move(inputs);
    last.outputs = result.outputs[index];
    last.notes = run.notes;
    last.file_stamps = std::move(stamps);
    last.valid = true;
  }
}

void Executor::run_pass(int pass, PassResult& result, const PassResult* previous, const RunOptions& options) {
  const std::size_t n = graph_->nodes.size();
  result.outputs.assign(n, {});
  result.runs.assign(n, {});
  // One node at a time, in topological order, each given every worker for
  // its own work (ProcessContext::threads). Independent nodes run at once
  // used to share the workers: a chain like ladder.yaml's then ran slower
  // on two threads than on one (two nodes splitting their work over two
  // workers each, on two cores, and the chain moving between cores).
  for (std::size_t index : graph_->order) {
    try {
      run_node(index, pass, result, previous, options);
    } catch (const std::exception& e) {
      const auto& node = graph_->nodes[index];
      throw RunError(graph_->file + ": node '" + node.id + "' (" + node.type->contract.type_name + ") failed in pass " +
                     std::to_string(pass) + ": " + e.what());
    } catch (...) {
      const auto& node = graph_->nodes[index];
      throw RunError(graph_->file + ": node '" + node.id + "' (" + node.type->contract.type_name + ") failed in pass " +
                     std::to_string(pass) + ": unknown exception");
    }
    if (options.on_node_done) options.on_node_done(result.runs[index]);
  }
}

RunResult Executor::run(const RunOptions& options) {
  RunResult result;
  previous_inputs_.assign(nodes_.size(), {});
  const int passes = options.passes > 0 ? options.passes : graph_->passes;
  for (auto& by_pass : last_run_)
    if (by_pass.size() < static_cast<std::size_t>(passes)) by_pass.resize(passes);
  const auto start = std::chrono::steady_clock::now();
  for (int pass = 1; pass <= passes; ++pass) {
    PassResult pass_result;
    const auto pass_start = std::chrono::steady_clock::now();
    run_pass(pass, pass_result, result.passes.empty() ? nullptr : &result.passes.back(), options);
    pass_result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pass_start).count();
    result.passes.push_back(std::move(pass_result));
    if (graph_->has_until) {
      const auto& produced = result.passes.back().outputs[graph_->until_node];
      const auto it = produced.find(graph_->until_port);
      if (it != produced.end() && !it->second.empty() && it->second.get<bool>()) break;
    }
  }
  result.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ladderflow
