#include "ladderflow/errors.hpp"

namespace ladderflow {

std::string Diagnostic::text() const {
  std::string out = where.file;
  if (where.line > 0) out += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  out += ": ";
  if (!node.empty()) out += "node '" + node + "': ";
  return out + message;
}

namespace {
std::string join(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += (out.empty() ? "" : "\n") + d.text();
  return out;
}
}  // namespace

GraphError::GraphError(std::vector<Diagnostic> diagnostics)
    : UsageError(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace ladderflow
