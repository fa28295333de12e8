// The node interface: a node type states its contract (a static
// `contract()`), is configured once with checked parameters, then processes
// once per pass. The executor owns the call order (PDAL's prepare/execute,
// ecto's configure/process).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ladderflow/contract.hpp"
#include "ladderflow/export.hpp"
#include "ladderflow/value.hpp"

namespace ladderflow {

// What a node sees while it processes: its inputs for this pass and a place
// for its outputs. Inputs and outputs are checked against the contract by
// the executor, so a node reads them by name without checking types itself.
class LADDERFLOW_API ProcessContext {
 public:
  ProcessContext(const Contract& contract, int pass, std::map<std::string, Value> inputs, int threads = 1);

  int pass() const { return pass_; }  // 1-based
  // Workers the node may use inside process(). Its outputs must not depend
  // on it: split work into a fixed partition and combine in a fixed order.
  int threads() const { return threads_; }
  bool has_input(const std::string& port) const;
  const Value& input_value(const std::string& port) const;

  template <class T>
  const T& input(const std::string& port) const {
    return input_value(port).get<T>();
  }

  void set_output(const std::string& port, Value value);
  template <class T>
  void output(const std::string& port, T payload) {
    set_output(port, Value::of<T>(std::move(payload)));
  }

  // A line for the run log and the result file (why a detection was
  // rejected, how many NaN points a reader dropped, ...).
  void note(std::string message) { notes_.push_back(std::move(message)); }

  const std::map<std::string, Value>& outputs() const { return outputs_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  const Contract& contract_;
  int pass_;
  int threads_;
  std::map<std::string, Value> inputs_;
  std::map<std::string, Value> outputs_;
  std::vector<std::string> notes_;
};

class LADDERFLOW_API Node {
 public:
  virtual ~Node();

  // Called once, before the first pass. Throw to reject a combination of
  // parameters the contract's ranges cannot express.
  virtual void configure(const Params& params);

  // Called once per pass. Throw on failure: the executor turns the exception
  // into an error naming the node and the pass.
  virtual void process(ProcessContext& context) = 0;
};

}  // namespace ladderflow
