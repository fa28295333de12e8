// testing.synthetic_cloud: a seeded source of simple shapes, so graph tests
// run headless without any file.
//
//   - id: source
//     type: testing.synthetic_cloud
//     params: {shape: plane, count: 1000, size_m: [2, 2, 0], seed: 1}
#include <random>

#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class SyntheticCloud : public Node {
 public:
  static Contract contract() {
    Contract c("testing.synthetic_cloud", "Seeded points on a plane, in a box or on a sphere, for tests.");
    c.output("out", PortType::Cloud, "the points");
    c.string("shape", std::string("box"), "plane (z = 0), box (filled) or sphere (surface)");
    c.integer("count", 1000, "number of points").range(0, 100000000);
    c.reals("center_m", {0, 0, 0}, "shape centre").size(3).with_unit("m");
    c.reals("size_m", {1, 1, 1}, "extent along x, y, z (sphere: diameter from x)").size(3).range(0, 1e6).with_unit("m");
    c.integer("seed", 1, "random seed").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& params) override {
    shape_ = params.string("shape");
    if (shape_ != "plane" && shape_ != "box" && shape_ != "sphere")
      throw std::invalid_argument("shape must be plane, box or sphere, not '" + shape_ + "'");
    count_ = static_cast<std::size_t>(params.integer("count"));
    const auto& c = params.reals("center_m");
    const auto& s = params.reals("size_m");
    center_ = Eigen::Vector3f(c[0], c[1], c[2]);
    size_ = Eigen::Vector3f(s[0], s[1], s[2]);
    seed_ = static_cast<std::uint32_t>(params.integer("seed"));
  }

  void process(ProcessContext& context) override {
    std::mt19937 rng(seed_);
    std::uniform_real_distribution<float> unit(-0.5f, 0.5f);
    std::normal_distribution<float> gauss(0.f, 1.f);
    PointCloud cloud;
    cloud.points.reserve(count_);
    for (std::size_t i = 0; i < count_; ++i) {
      Eigen::Vector3f p;
      if (shape_ == "sphere") {
        Eigen::Vector3f d(gauss(rng), gauss(rng), gauss(rng));
        p = d.normalized() * (0.5f * size_.x());
      } else {
        p = Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).cwiseProduct(size_);
        if (shape_ == "plane") p.z() = 0.f;
      }
      cloud.points.push_back(center_ + p);
    }
    context.output("out", std::move(cloud));
  }

 private:
  std::string shape_;
  std::size_t count_ = 0;
  Eigen::Vector3f center_, size_;
  std::uint32_t seed_ = 1;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(SyntheticCloud)
}  // namespace ladderflow
