// A seeded RANSAC plane fit, for filters.remove_planes (`ransac: own`).
// PCL's SampleConsensusModelPlane does the same work, but the Debian build
// is for generic x86-64: without SSE4.1 its inlier count takes the scalar
// path, a dynamic-size Eigen dot product per point, and that count is
// nearly all of plane removal's time. Here the points are laid out as
// three float arrays so the count loop vectorises (with AVX2 where the
// processor has it), and the draws come from the node's seed. Same termination rule as PCL (stop when
// a better plane is unlikely at 99% confidence), same least-squares refit
// on the inliers of the best plane. Benchmarked against PCL's in
// benchmarks/bench_stages.cpp.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace ladderflow {

namespace plane_ransac_detail {

// The points within `distance` of the plane: |a x + b y + c z + d| <
// distance in float, summed left to right. The Debian build targets
// generic x86-64 (4 floats a step); on a processor with AVX2 the same
// arithmetic runs 8 at a time, with the same count (tests/unit/
// test_plane_ransac_simd.cpp compares the two).
inline std::size_t count_within_scalar(const float* x, const float* y, const float* z, std::size_t n, const Eigen::Vector4f& plane,
                                       float distance) {
  const float a = plane[0], b = plane[1], c = plane[2], d = plane[3];
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += std::abs(a * x[i] + b * y[i] + c * z[i] + d) < distance;
  return count;
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) inline std::size_t count_within_avx2(const float* x, const float* y, const float* z, std::size_t n,
                                                                     const Eigen::Vector4f& plane, float distance) {
  const __m256 a = _mm256_set1_ps(plane[0]), b = _mm256_set1_ps(plane[1]), c = _mm256_set1_ps(plane[2]), d = _mm256_set1_ps(plane[3]);
  const __m256 limit = _mm256_set1_ps(distance), sign = _mm256_set1_ps(-0.0f);
  std::size_t count = 0, i = 0;
  for (; i + 8 <= n; i += 8) {
    // ((a x + b y) + c z) + d: the scalar loop's order, no fused multiply-add.
    __m256 v = _mm256_add_ps(_mm256_mul_ps(a, _mm256_loadu_ps(x + i)), _mm256_mul_ps(b, _mm256_loadu_ps(y + i)));
    v = _mm256_add_ps(_mm256_add_ps(v, _mm256_mul_ps(c, _mm256_loadu_ps(z + i))), d);
    const __m256 within = _mm256_cmp_ps(_mm256_andnot_ps(sign, v), limit, _CMP_LT_OQ);
    count += static_cast<std::size_t>(__builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(within))));
  }
  return count + count_within_scalar(x + i, y + i, z + i, n - i, plane, distance);
}

inline bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#endif

inline std::size_t count_within(const float* x, const float* y, const float* z, std::size_t n, const Eigen::Vector4f& plane,
                                float distance) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (has_avx2()) return count_within_avx2(x, y, z, n, plane, distance);
#endif
  return count_within_scalar(x, y, z, n, plane, distance);
}

}  // namespace plane_ransac_detail

class PlaneRansac {
 public:
  explicit PlaneRansac(const std::vector<Eigen::Vector3f>& points) {
    x_.reserve(points.size()), y_.reserve(points.size()), z_.reserve(points.size());
    for (const auto& p : points) x_.push_back(p.x()), y_.push_back(p.y()), z_.push_back(p.z());
  }

  // The plane (unit normal n, offset d: n.p + d = 0) with the most points
  // within `distance`, refitted to them; nothing if no three points span one.
  std::optional<Eigen::Vector4f> fit(float distance, int max_iterations, std::uint64_t seed) const {
    const std::size_t n = x_.size();
    if (n < 3) return std::nullopt;
    std::mt19937_64 rng(seed);
    std::optional<Eigen::Vector4f> best;
    std::size_t best_count = 0;
    double needed = max_iterations;
    for (int iteration = 0; iteration < max_iterations && iteration < needed; ++iteration) {
      const std::size_t a = rng() % n, b = rng() % n, c = rng() % n;
      const Eigen::Vector3f pa = point(a), normal = (point(b) - pa).cross(point(c) - pa);
      if (normal.norm() < 1e-9f) continue;
      const Eigen::Vector3f unit = normal.normalized();
      const Eigen::Vector4f plane(unit.x(), unit.y(), unit.z(), -unit.dot(pa));
      const std::size_t count = count_within(plane, distance);
      if (count <= best_count) continue;
      best_count = count;
      best = plane;
      const double w = static_cast<double>(count) / static_cast<double>(n);
      const double p_all_inliers = w * w * w;
      needed = p_all_inliers >= 1.0 ? 0 : std::log(0.01) / std::log1p(-std::max(p_all_inliers, 1e-12));
    }
    if (!best) return std::nullopt;
    return refit(*best, distance);
  }

 private:
  Eigen::Vector3f point(std::size_t i) const { return {x_[i], y_[i], z_[i]}; }

  std::size_t count_within(const Eigen::Vector4f& plane, float distance) const {
    return plane_ransac_detail::count_within(x_.data(), y_.data(), z_.data(), x_.size(), plane, distance);
  }

  // Least squares: the plane through the inliers' centroid, normal along
  // their covariance's smallest axis (as PCL's optimizeModelCoefficients).
  Eigen::Vector4f refit(const Eigen::Vector4f& plane, float distance) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    std::size_t count = 0;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      if (std::abs(plane.head<3>().dot(point(i)) + plane[3]) >= distance) continue;
      const Eigen::Vector3d p = point(i).cast<double>();
      sum += p;
      outer += p * p.transpose();
      ++count;
    }
    if (count < 3) return plane;
    const Eigen::Vector3d centroid = sum / static_cast<double>(count);
    const Eigen::Matrix3d covariance = outer / static_cast<double>(count) - centroid * centroid.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d normal = solver.eigenvectors().col(0);
    if (normal.dot(plane.head<3>().cast<double>()) < 0) normal = -normal;
    return Eigen::Vector4f(static_cast<float>(normal.x()), static_cast<float>(normal.y()), static_cast<float>(normal.z()),
                           static_cast<float>(-normal.dot(centroid)));
  }

  std::vector<float> x_, y_, z_;
};

}  // namespace ladderflow
