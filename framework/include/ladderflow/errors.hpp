// The project's errors. Each kind maps to one documented exit status of the
// CLI (docs/cli.md): a usage or graph error is 2, a failure while running 1.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "ladderflow/export.hpp"

namespace ladderflow {

// A place in a file: 1-based line and column, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// One finding of the graph loader or validator: `file:line:column: node
// 'id': message`.
struct Diagnostic {
  SourceLocation where;
  std::string node;  // empty when it concerns no single node
  std::string message;

  LADDERFLOW_API std::string text() const;
};

class LADDERFLOW_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  virtual int exit_status() const { return 1; }
};

// Bad command line or bad graph: nothing ran. Exit status 2.
class LADDERFLOW_API UsageError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return 2; }
};

// Every problem found in one graph, reported together.
class LADDERFLOW_API GraphError : public UsageError {
 public:
  explicit GraphError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A failure while running (unreadable cloud, a node's exception). Exit 1.
class LADDERFLOW_API RunError : public Error {
 public:
  using Error::Error;
};

}  // namespace ladderflow
