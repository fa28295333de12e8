// PCL's sample-consensus classes seed their own generator with a fixed
// value, so the only way to make their outcome follow a node's `seed` is
// to hand them the points in a seeded order. Same seed, same order, same
// result.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace ladderflow {

inline std::vector<int> seeded_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  // Fisher-Yates with our own draws: std::shuffle's use of the engine is
  // implementation-defined, this is the same everywhere.
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

}  // namespace ladderflow
