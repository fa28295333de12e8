// The cell of an angle, floor((atan2(y, x) + offset) / cell), with the
// angle as the C library's atan2f gives it, but mostly without calling
// atan2f: a polynomial decides the cell unless the angle lies within
// kAngleCellMargin of a cell's edge, and there atan2f decides. The sensor's
// view bins every return of a scan this way; atan2f was most of its cost.
// The same cells bit for bit: a test compares both over millions of
// directions and right at the edges (tests/unit/test_radius_grid.cpp).
#pragma once

#include <cmath>
#include <cstdint>

namespace ladderflow {

// atan2(y, x) to within about 2e-6 rad (the test measures it): a
// degree-11 odd polynomial (a least-squares fit made near minimax on
// [0, 1]) in the ratio of the smaller to the larger of |x| and |y|,
// folded into the right octant.
inline float approx_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big == 0.f) return 0.f;
  const float a = small / big, s = a * a;
  float r = a * (0.99997723f +
                 s * (-0.33262283f + s * (0.19354036f + s * (-0.11642643f + s * (0.05264729f + s * -0.011719106f)))));
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0.f) r = 3.14159274f - r;
  return std::signbit(y) ? -r : r;  // atan2f(-0, -1) is -pi
}

// Far more than the polynomial's error and float rounding together.
constexpr double kAngleCellMargin = 2e-5;

// The cells of one size. `exact` gives the angle as the caller's
// reference computes it. The approximate path multiplies by the inverse
// cell and truncates (no division, no call to floor): that moves t by a
// few units in its last place, a billionth of the margin, so the cell it
// decides is still the reference's, and near an edge the reference decides.
class AngleCells {
 public:
  explicit AngleCells(double cell) : cell_(cell), inverse_(1 / cell), margin_(kAngleCellMargin / cell) {}

  template <class Exact>
  int of(float approx_angle, double offset, Exact&& exact) const {
    const double t = (static_cast<double>(approx_angle) + offset) * inverse_;
    if (std::abs(t) < 1e9) {
      double f = static_cast<double>(static_cast<std::int64_t>(t));  // toward zero
      if (f > t) f -= 1;                                              // floor
      if (t - f > margin_ && f + 1 - t > margin_) return static_cast<int>(f);
    }
    return static_cast<int>(std::floor((static_cast<double>(exact()) + offset) / cell_));
  }

 private:
  double cell_, inverse_, margin_;
};

template <class Exact>
int angle_cell(float approx_angle, double offset, double cell, Exact&& exact) {
  return AngleCells(cell).of(approx_angle, offset, exact);
}

}  // namespace ladderflow
