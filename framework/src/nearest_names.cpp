// "Did you mean" hints: the known names nearest to a misspelt one, by
// edit distance, with the near misses people make with dotted type names.
#include <algorithm>

#include "graph_params.hpp"

namespace ladderflow {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> nearest_names(const std::string& name, const std::vector<std::string>& known) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  for (const auto& candidate : known) {
    std::size_t d = edit_distance(name, candidate);
    // A type written without its family ("voxel_grid") is a near miss too.
    const auto dot = candidate.find('.');
    if (dot != std::string::npos) d = std::min(d, edit_distance(name, candidate.substr(dot + 1)) + 1);
    // So is a name cut short or run on ("prev" for "previous", "input" for "in").
    const bool prefix = !name.empty() && !candidate.empty() &&
                        (candidate.rfind(name, 0) == 0 || name.rfind(candidate, 0) == 0);
    if (prefix) d = std::min(d, limit);
    if (d <= limit) scored.emplace_back(d, candidate);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> best;
  for (std::size_t i = 0; i < scored.size() && i < 3; ++i) best.push_back(scored[i].second);
  return best;
}

namespace validation {

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  const auto near = nearest_names(name, known);
  if (near.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) out += (i ? i + 1 == near.size() ? " or '" : ", '" : "'") + near[i] + "'";
  return out + "?)";
}

}  // namespace validation
}  // namespace ladderflow
