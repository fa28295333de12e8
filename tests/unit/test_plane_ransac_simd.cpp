// PlaneRansac's inlier count runs 8 floats at a time where the processor
// has AVX2: the same arithmetic, so the same count as the scalar loop, for
// every plane, length and value (NaN and infinities included).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../../plugins/common/plane_ransac.hpp"

using namespace ladderflow;

TEST(PlaneRansacSimd, Avx2CountIsTheScalarCount) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!plane_ransac_detail::has_avx2()) GTEST_SKIP() << "this processor has no AVX2";
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> u(-3, 3);
  std::vector<float> x(5003), y(5003), z(5003);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = u(rng), y[i] = u(rng), z[i] = 0.02f * u(rng);
  x[17] = std::numeric_limits<float>::quiet_NaN();
  y[40] = std::numeric_limits<float>::infinity();
  std::size_t total = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector4f plane = Eigen::Vector4f(0.01f * u(rng), 0.01f * u(rng), 1, 0.01f * u(rng)).normalized();
    const float distance = 0.001f + 0.01f * std::abs(u(rng));
    for (std::size_t n : {x.size(), std::size_t{7}, std::size_t{8}, std::size_t{1001}}) {
      const std::size_t scalar = plane_ransac_detail::count_within_scalar(x.data(), y.data(), z.data(), n, plane, distance);
      ASSERT_EQ(plane_ransac_detail::count_within_avx2(x.data(), y.data(), z.data(), n, plane, distance), scalar) << k << " " << n;
      total += scalar;
    }
  }
  EXPECT_GT(total, 100000u);
#else
  GTEST_SKIP() << "not an x86-64 build";
#endif
}
