// Runs a validated graph for its number of passes.
//
// Within a pass, nodes run one at a time in topological order of the
// forward edges, each splitting its own work over up to `threads` workers. A
// feedback edge delivers, in pass k+1, the value its source produced in pass
// k (in pass 1, its first-pass value). Nodes must be pure functions of their
// inputs and parameters (random ones take a seed), so results are the same
// for every thread count.
//
// One executor runs its graph many times (a session: `eval`, `track`, the
// Python module). A node whose parameters, inputs (the very same values)
// and the files its parameters name are those of the previous run gives
// that run's outputs again without running: the model is read and sampled
// once for a whole sequence of scans.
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
  bool reused = false;          // outputs taken from the previous pass (same inputs)
  bool from_last_run = false;   // outputs taken from the previous run (same inputs, parameters, files)
  bool given = false;           // outputs given by the caller (RunOptions::given_outputs)
  bool skipped = false;         // not run (RunOptions::skipped)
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
  // Called after each node, from the thread that runs the graph.
  std::function<void(const NodeRun&)> on_node_done;
  // Nodes (by index) whose outputs are given instead of computed: an
  // in-memory scan in place of the node that reads the scan file. Every
  // output of the node's contract must be given, with its type.
  std::map<std::size_t, std::map<std::string, Value>> given_outputs;
  // Feedback edges (by index in ValidatedGraph::edges) whose first-pass
  // value is this one instead of the edge's `initial`: the prior of the
  // previous scan when tracking.
  std::map<std::size_t, Value> first_pass_values;
  // Nodes (by index) that do not run: their outputs are absent, so inputs
  // they feed get no value (the validator checks that each is optional).
  std::vector<std::size_t> skipped;
  int passes = 0;  // 0: the graph's
};

class LADDERFLOW_API Executor {
 public:
  // Creates and configures every node. Throws GraphError naming the node
  // when its configure() rejects the parameters. `graph` must outlive the
  // executor (or the next reconfigure).
  explicit Executor(const ValidatedGraph& graph);
  ~Executor();

  // The same graph validated with other graph-level parameters: nodes whose
  // parameters changed are created and configured anew (and forget their
  // last run); the others are kept. Throws GraphError as the constructor,
  // std::invalid_argument when `graph` has other nodes.
  void reconfigure(const ValidatedGraph& graph);

  // Throws RunError naming the node and the pass when a node fails.
  RunResult run(const RunOptions& options = {});

 private:
  struct LastRun {  // one node's inputs and outputs in one pass of the last run
    bool valid = false;
    std::map<std::string, Value> inputs;
    std::map<std::string, Value> outputs;
    std::vector<std::string> notes;
    std::string file_stamps;
  };

  void run_pass(int pass, PassResult& result, const PassResult* previous, const RunOptions& options);
  void run_node(std::size_t index, int pass, PassResult& result, const PassResult* previous,
                const RunOptions& options);
  void create_node(std::size_t index, std::vector<Diagnostic>& failures);

  const ValidatedGraph* graph_;
  std::vector<std::shared_ptr<Node>> nodes_;
  // Per node, the inputs of its last run: equal values (the same shared
  // payloads) let a later pass reuse the outputs.
  std::vector<std::map<std::string, Value>> previous_inputs_;
  // Per node and pass (0-based), what it did in the previous run().
  std::vector<std::vector<LastRun>> last_run_;
};

// Resolves `threads` = 0 to the number of cores.
LADDERFLOW_API int effective_thread_count(int threads);

}  // namespace ladderflow
