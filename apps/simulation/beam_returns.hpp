// What comes back from one cast beam, shared by both sensors: Gaussian
// range noise, and on a depth edge a mixed pixel between the two surfaces.
#pragma once

#include <cmath>
#include <random>

#include "scene.hpp"

namespace ladderflow::sim {

class BeamReturns {
 public:
  explicit BeamReturns(std::uint64_t seed) : rng_(seed) {}

  // `range` is the beam's exact hit (negative: none), `neighbour_range`
  // that of the next beam along the scan line (negative: none). Returns
  // the measured range, or a negative number when nothing is returned;
  // `object` becomes -1 for a mixed pixel. The draws are made in one fixed
  // order, so the same seed gives the same scan.
  double measure(const SensorSpec& s, double range, double neighbour_range, int& object) {
    if (range < 0) return -1;
    double r = range;
    if (neighbour_range > 0 && std::abs(neighbour_range - r) > s.mixed_pixel_jump_m &&
        uniform_(rng_) < s.mixed_pixel_probability) {
      r += uniform_(rng_) * (neighbour_range - r);
      object = -1;
    }
    r += s.noise_sigma_m * noise_(rng_);
    if (r < s.range_min_m || r > s.range_max_m) return -1;
    return r;
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace ladderflow::sim
