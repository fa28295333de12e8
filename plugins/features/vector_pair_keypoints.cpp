// features.vector_pair_keypoints: the key-points of the paper's section
// 2.2.3, after Akizuki's 3D Vector Pairs.
//
// A vector pair is three points P, Q1, Q2 with |PQ1| ~ l1, |PQ2| ~ l2 and
// the angle between them ~ theta (Eq. 1). Its features are the dot
// products of the pair's plane normal n with the three point normals,
// S = (n.nP, n.nQ1, n.nQ2) (Eq. 2). Pairs are kept when
// I = w1 Obs(v) + w2 (1 - Ph(S)) > I_th (Eq. 6), where Ph is the share of
// pairs whose S falls in the same histogram bin (Eq. 3) and Obs the share
// of K random view directions from which all three points face the viewer
// (Eqs. 4, 5). A key-point is K = G + c S, G the pair's centroid (Eq. 7).
//
// The paper also says the features and the centroid "are concatenated in a
// vector, which is defined as the Key-point" (2.2.3 A): `keypoint_form`
// chooses the reading. `sum` (Eq. 7): `points` = G + c S, `features` = S.
// `concat`: the 6-vector (G, c S), `points` = `centroids` = G (what a rigid
// motion moves) and `features` = c S (what it does not), for an ICP that
// pairs in six dimensions and moves G alone (registration.icp). Its
// key-points are invariant to the cloud's motion, draw for draw: a turned
// copy of a cloud gives the same pairs, the same features and the centroids
// turned. Two things make it so where `sum` keeps its original behaviour:
// the neighbours a pair is drawn from are taken in index order rather than
// in the k-d tree's (which depends on the coordinates), and the K view
// directions of Eq. (5) are drawn in each pair's own frame (P->Q1, the
// pair's normal) rather than the sensor's, so Obs does not change with the
// pair's orientation. Neither changes what is sampled on average.
//
// Defaults come from the ladder: l1 = 0.45 m across the ladder (a rung's
// length between the rails), l2 = 0.30 m up it (one rung pitch), theta =
// 90 deg: a pair then spans one cell of the rail-and-rung lattice, a shape
// little else in a room has. The paper's values: bin width 0.2, K = 500,
// w1 = 0.12, w2 = 0.88, I_th = 0.9, c = 1, 800 key-points.
//
//   - id: keypoints
//     type: features.vector_pair_keypoints
//     params: {count: 800, c: 1.0, keypoint_form: sum, seed: "${seed}"}
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../common/pcl_conversions.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class VectorPairKeypoints : public Node {
 public:
  static Contract contract() {
    Contract c("features.vector_pair_keypoints", "3D Vector Pair key-points, K = G + c S or (G, c S) (paper section 2.2.3, Eqs. 1-7).");
    c.input("in", PortType::CloudNormals, "candidate points with normals");
    c.output("keypoints", PortType::Keypoints,
             "sum: points K = G + c S, centroids G, features S; concat: points and centroids G, features c S");
    c.output("pairs", PortType::Integer, "vector pairs generated for the histogram");
    c.integer("count", 800, "key-points wanted").range(1, 1e7);
    c.integer("pool_factor", 20, "vector pairs generated per key-point wanted (the histogram's sample)").range(1, 10000);
    c.real("l1_m", 0.45, "target length of P->Q1 (Eq. 1)").range(0.001, 100).with_unit("m");
    c.real("l2_m", 0.30, "target length of P->Q2 (Eq. 1)").range(0.001, 100).with_unit("m");
    c.real("l_th_m", 0.03, "length tolerance l_th (Eq. 1)").range(0, 100).with_unit("m");
    c.real("theta_deg", 90.0, "target angle between the two vectors (Eq. 1)").range(0, 180).with_unit("deg");
    c.real("theta_th_deg", 10.0, "angle tolerance theta_th (Eq. 1)").range(0, 180).with_unit("deg");
    c.real("bin_width", 0.2, "histogram bin width of each feature (Eq. 3)").range(0.01, 2);
    c.integer("views", 500, "random view directions K (Eq. 4)").range(1, 1e6);
    c.real("w1", 0.12, "weight of observability (Eq. 6)").range(0, 1e6);
    c.real("w2", 0.88, "weight of uniqueness (Eq. 6)").range(0, 1e6);
    c.real("i_th", 0.9, "selection threshold I_th (Eq. 6)").range(-1e6, 1e6);
    c.real("c", 1.0, "coefficient turning S into a length (Eq. 7)").range(0, 1e6).with_unit("m");
    c.integer("attempts_per_point", 20, "tries to complete a pair from one P before drawing another").range(1, 1e6);
    c.integer("seed", 1, "random seed").range(0, 4294967295.0);
    c.string("keypoint_form", std::string("sum"),
             "sum: the key-point is the 3-vector K = G + c S (Eq. 7); concat: the 6-vector (G, c S) (2.2.3 A), "
             "invariant to the cloud's rigid motion");
    return c;
  }

  void configure(const Params& p) override {
    count_ = static_cast<std::size_t>(p.integer("count"));
    pool_ = count_ * static_cast<std::size_t>(p.integer("pool_factor"));
    l1_ = p.real("l1_m");
    l2_ = p.real("l2_m");
    l_th_ = p.real("l_th_m");
    theta_ = p.real("theta_deg") * M_PI / 180.0;
    theta_th_ = p.real("theta_th_deg") * M_PI / 180.0;
    bin_width_ = p.real("bin_width");
    views_ = static_cast<int>(p.integer("views"));
    w1_ = p.real("w1");
    w2_ = p.real("w2");
    i_th_ = p.real("i_th");
    c_ = p.real("c");
    attempts_ = static_cast<int>(p.integer("attempts_per_point"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    const std::string& form = p.string("keypoint_form");
    if (form != "sum" && form != "concat") throw std::invalid_argument("keypoint_form must be sum or concat, not '" + form + "'");
    concat_ = form == "concat";
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    KeypointSet keypoints;
    std::vector<Pair> pairs = generate_pairs(cloud);
    if (pairs.empty()) {
      context.note("no vector pair satisfies Eq. (1) in " + std::to_string(cloud.size()) + " points");
      context.output("keypoints", std::move(keypoints));
      context.output("pairs", std::int64_t{0});
      return;
    }
    // Eq. (3): occurrence probability of each pair's feature bin.
    const int bins = static_cast<int>(std::ceil(2.0 / bin_width_));
    auto bin = [&](float s) { return std::clamp(static_cast<int>(std::floor((s + 1.0) / bin_width_)), 0, bins - 1); };
    std::vector<int> histogram(static_cast<std::size_t>(bins * bins * bins), 0);
    std::vector<int> cell(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto& S = pairs[i].features;
      cell[i] = (bin(S[0]) * bins + bin(S[1])) * bins + bin(S[2]);
      ++histogram[cell[i]];
    }
    // Eqs. (4), (5): the same K view directions for every pair.
    std::mt19937_64 rng(seed_ ^ 0x9e3779b97f4a7c15ULL);
    std::normal_distribution<float> gauss(0.f, 1.f);
    std::vector<Eigen::Vector3f> views(static_cast<std::size_t>(views_));
    for (auto& v : views) {
      do v = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
      while (v.squaredNorm() < 1e-12f);
      v.normalize();
    }
    std::size_t passed = 0;
    for (std::size_t i = 0; i < pairs.size() && keypoints.size() < count_; ++i) {
      const Pair& pair = pairs[i];
      Eigen::Vector3f np = cloud.normals[pair.p], nq1 = cloud.normals[pair.q1], nq2 = cloud.normals[pair.q2];
      if (concat_) {
        // The views in the pair's frame: o.n_world = o.(R^T n_world).
        const Eigen::Matrix3f to_pair = pair_frame(cloud, pair).transpose();
        np = to_pair * np, nq1 = to_pair * nq1, nq2 = to_pair * nq2;
      }
      int visible = 0;
      for (const auto& o : views) visible += np.dot(o) > 0 && nq1.dot(o) > 0 && nq2.dot(o) > 0;
      const double observability = static_cast<double>(visible) / views_;
      const double probability = static_cast<double>(histogram[cell[i]]) / static_cast<double>(pairs.size());
      const double importance = w1_ * observability + w2_ * (1.0 - probability);  // Eq. (6)
      if (importance <= i_th_) continue;
      ++passed;
      keypoints.centroids.push_back(pair.centroid);
      if (concat_) {
        keypoints.features.push_back(static_cast<float>(c_) * pair.features);
        keypoints.points.push_back(pair.centroid);
      } else {
        keypoints.features.push_back(pair.features);
        keypoints.points.push_back(pair.centroid + static_cast<float>(c_) * pair.features);  // Eq. (7)
      }
    }
    if (keypoints.size() < count_)
      context.note(std::to_string(keypoints.size()) + " of " + std::to_string(count_) + " key-points pass I > I_th (" +
                   std::to_string(pairs.size()) + " pairs)");
    context.output("keypoints", std::move(keypoints));
    context.output("pairs", static_cast<std::int64_t>(pairs.size()));
  }

 private:
  struct Pair {
    int p, q1, q2;
    Eigen::Vector3f centroid, features;
  };

  // Eq. (1) by construction: a random P, then Q1 and Q2 drawn among its
  // neighbours at distance l1 and l2 (within l_th) until the angle fits.
  // Equivalent to drawing three points at random and discarding those that
  // fail Eq. (1), without the millions of rejected draws.
  std::vector<Pair> generate_pairs(const PointCloud& cloud) const {
    std::vector<Pair> pairs;
    if (cloud.size() < 3) return pairs;
    const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setSortedResults(false);
    tree.setInputCloud(pcl_cloud);
    std::mt19937_64 rng(seed_);
    const double radius = std::max(l1_, l2_) + l_th_;
    pcl::Indices neighbours;
    std::vector<float> squared;
    std::vector<int> near1, near2;
    const std::size_t max_draws = pool_ * 4 + 1000;
    for (std::size_t draw = 0; draw < max_draws && pairs.size() < pool_; ++draw) {
      const int p = static_cast<int>(rng() % cloud.size());
      tree.radiusSearch(pcl_cloud->points[p], radius, neighbours, squared);
      near1.clear();
      near2.clear();
      for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const double d = std::sqrt(squared[k]);
        if (std::abs(d - l1_) <= l_th_) near1.push_back(neighbours[k]);
        if (std::abs(d - l2_) <= l_th_) near2.push_back(neighbours[k]);
      }
      if (near1.empty() || near2.empty()) continue;
      if (concat_) {
        std::sort(near1.begin(), near1.end());
        std::sort(near2.begin(), near2.end());
      }
      for (int attempt = 0; attempt < attempts_; ++attempt) {
        const int q1 = near1[rng() % near1.size()], q2 = near2[rng() % near2.size()];
        if (q1 == q2) continue;
        const Eigen::Vector3f d1 = cloud.points[q1] - cloud.points[p], d2 = cloud.points[q2] - cloud.points[p];
        const double cosine = std::clamp<double>(d1.dot(d2) / (d1.norm() * d2.norm()), -1.0, 1.0);
        if (std::abs(std::acos(cosine) - theta_) > theta_th_) continue;
        // Eq. (2), with n made a unit vector as the text says.
        const Eigen::Vector3f n = d1.cross(d2).normalized();
        if (!n.allFinite()) continue;
        Pair pair{p, q1, q2, (cloud.points[p] + cloud.points[q1] + cloud.points[q2]) / 3.f,
                  Eigen::Vector3f(n.dot(cloud.normals[p]), n.dot(cloud.normals[q1]), n.dot(cloud.normals[q2]))};
        pairs.push_back(pair);
        break;
      }
    }
    return pairs;
  }

  // The pair's own frame: columns P->Q1 (unit), n x P->Q1, and the
  // normal n of Eq. (2); it turns with the cloud.
  static Eigen::Matrix3f pair_frame(const PointCloud& cloud, const Pair& pair) {
    const Eigen::Vector3f d1 = cloud.points[pair.q1] - cloud.points[pair.p], d2 = cloud.points[pair.q2] - cloud.points[pair.p];
    Eigen::Matrix3f frame;
    frame.col(0) = d1.normalized();
    frame.col(2) = d1.cross(d2).normalized();
    frame.col(1) = frame.col(2).cross(frame.col(0));
    return frame;
  }

  std::size_t count_ = 800, pool_ = 16000;
  double l1_ = 0.45, l2_ = 0.30, l_th_ = 0.03, theta_ = M_PI / 2, theta_th_ = 0.17;
  double bin_width_ = 0.2, w1_ = 0.12, w2_ = 0.88, i_th_ = 0.9, c_ = 1.0;
  int views_ = 500, attempts_ = 20;
  std::uint64_t seed_ = 1;
  bool concat_ = false;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(VectorPairKeypoints)
}  // namespace ladderflow
