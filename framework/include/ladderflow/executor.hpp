// Runs a validated graph for its number of passes.
//
// Within a pass, nodes run in topological order of the forward edges; nodes
// with no path between them may run at once on up to `threads` workers. A
// feedback edge delivers, in pass k+1, the value its source produced in pass
// k (in pass 1, its first-pass value). Nodes must be pure functions of their
// inputs and parameters (random ones take a seed), so results are the same
// for every thread count.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ladderflow/export.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow {

struct NodeRun {
  std::string node;
  std::string type;
  int pass = 0;
  double ms = 0;
  std::size_t points_in = 0;
  std::size_t points_out = 0;
  bool reused = false;  // outputs taken from the previous pass (same inputs)
  std::vector<std::string> notes;
};

struct PassResult {
  std::vector<std::map<std::string, Value>> outputs;  // by node index
  std::vector<NodeRun> runs;                          // by node index
  double ms = 0;
};

struct LADDERFLOW_API RunResult {
  std::vector<PassResult> passes;
  double total_ms = 0;

  // A graph output (by its name in `outputs:`) in pass `pass` (1-based;
  // 0 means the last). Empty when the node did not produce it.
  Value output(const ValidatedGraph& graph, const std::string& name, int pass = 0) const;
};

struct RunOptions {
  int threads = 0;  // 0: all cores
  // Called after each node, from the thread that ran it, one call at a time.
  std::function<void(const NodeRun&)> on_node_done;
};

class LADDERFLOW_API Executor {
 public:
  // Creates and configures every node. Throws GraphError naming the node
  // when its configure() rejects the parameters.
  explicit Executor(const ValidatedGraph& graph);
  ~Executor();

  // Throws RunError naming the node and the pass when a node fails.
  RunResult run(const RunOptions& options = {});

 private:
  void run_pass(int pass, PassResult& result, const PassResult* previous, const RunOptions& options);
  void run_node(std::size_t index, int pass, PassResult& result, const PassResult* previous);

  const ValidatedGraph& graph_;
  std::vector<std::shared_ptr<Node>> nodes_;
  // Per node, the inputs of its last run: equal values (the same shared
  // payloads) let a later pass reuse the outputs.
  std::vector<std::map<std::string, Value>> previous_inputs_;
};

// Resolves `threads` = 0 to the number of cores.
LADDERFLOW_API int effective_thread_count(int threads);

}  // namespace ladderflow
