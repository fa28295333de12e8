// registration.fpfh_ransac: the standard baseline every benchmark compares
// against, as PCL's alignment_prerejective tutorial does it: FPFH features
// (PCL FPFHEstimation) on model and scene, then
// SampleConsensusPrerejective. It returns its best alignment and
// "converged" whether or not a ladder is there: the baseline has no
// verification, which is what the comparison measures.
//
//   - id: align
//     type: registration.fpfh_ransac
//     params: {feature_radius_m: 0.25, max_iterations: 20000, seed: "${seed}"}
#include <pcl/features/fpfh.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include <cstdlib>
#include <mutex>

#include "../common/pcl_conversions.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

using PointT = pcl::PointNormal;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

Features::Ptr fpfh(const pcl::PointCloud<PointT>::Ptr& cloud, double radius) {
  pcl::FPFHEstimation<PointT, PointT, pcl::FPFHSignature33> estimation;
  estimation.setInputCloud(cloud);
  estimation.setInputNormals(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<PointT>>());
  estimation.setRadiusSearch(radius);
  auto features = pcl::make_shared<Features>();
  estimation.compute(*features);
  return features;
}

// SampleConsensusPrerejective draws with std::rand(): seeding it is the
// only way to make the baseline follow `seed`, and the global generator
// must not be shared by two runs at once.
std::mutex rand_mutex;

class FpfhRansac : public Node {
 public:
  static Contract contract() {
    Contract c("registration.fpfh_ransac", "Baseline: PCL FPFH features + SampleConsensusPrerejective.");
    c.input("source", PortType::CloudNormals, "model points with normals, model frame");
    c.input("target", PortType::CloudNormals, "scene points with normals, sensor frame");
    c.output("pose", PortType::Pose, "T_sensor_model");
    c.output("fitness", PortType::Scalar, "PCL getFitnessScore (mean squared distance, m^2)");
    c.output("converged", PortType::Boolean, "PCL hasConverged");
    c.output("inlier_fraction", PortType::Scalar, "share of model points with a scene point within max_correspondence_m");
    c.real("feature_radius_m", 0.25, "FPFH radius").range(1e-4, 100).with_unit("m");
    c.integer("max_iterations", 20000, "RANSAC iterations").range(1, 1e8);
    c.integer("samples", 3, "correspondences per hypothesis").range(3, 100);
    c.integer("correspondence_randomness", 5, "nearest features to draw a match from").range(1, 100);
    c.real("similarity", 0.9, "polygonal edge-length similarity for pre-rejection").range(0, 1);
    c.real("max_correspondence_m", 0.1, "inlier distance").range(1e-4, 100).with_unit("m");
    c.real("inlier_fraction_min", 0.25, "hypotheses with fewer inliers are rejected").range(0, 1);
    c.integer("seed", 1, "random seed").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    radius_ = p.real("feature_radius_m");
    iterations_ = static_cast<int>(p.integer("max_iterations"));
    samples_ = static_cast<int>(p.integer("samples"));
    randomness_ = static_cast<int>(p.integer("correspondence_randomness"));
    similarity_ = static_cast<float>(p.real("similarity"));
    max_distance_ = p.real("max_correspondence_m");
    inlier_fraction_ = static_cast<float>(p.real("inlier_fraction_min"));
    seed_ = static_cast<unsigned>(p.integer("seed"));
  }

  void process(ProcessContext& context) override {
    const auto source = pcl_bridge::to_pcl_normals(context.input<PointCloud>("source"));
    const auto target = pcl_bridge::to_pcl_normals(context.input<PointCloud>("target"));
    if (source->size() < 10 || target->size() < 10) {
      context.note("too few points for FPFH alignment");
      context.output("pose", Pose{});
      context.output("fitness", std::numeric_limits<double>::infinity());
      context.output("converged", false);
      context.output("inlier_fraction", 0.0);
      return;
    }
    const auto source_features = fpfh(source, radius_);
    const auto target_features = fpfh(target, radius_);
    pcl::SampleConsensusPrerejective<PointT, PointT, pcl::FPFHSignature33> align;
    align.setInputSource(source);
    align.setSourceFeatures(source_features);
    align.setInputTarget(target);
    align.setTargetFeatures(target_features);
    align.setMaximumIterations(iterations_);
    align.setNumberOfSamples(samples_);
    align.setCorrespondenceRandomness(randomness_);
    align.setSimilarityThreshold(similarity_);
    align.setMaxCorrespondenceDistance(max_distance_);
    align.setInlierFraction(inlier_fraction_);
    pcl::PointCloud<PointT> aligned;
    {
      std::lock_guard<std::mutex> lock(rand_mutex);
      std::srand(seed_);
      align.align(aligned);
    }
    const double inliers = static_cast<double>(align.getInliers().size()) / static_cast<double>(source->size());
    context.output("pose", Pose{align.getFinalTransformation().cast<double>()});
    context.output("fitness", align.getFitnessScore(max_distance_));
    context.output("converged", align.hasConverged());
    context.output("inlier_fraction", inliers);
  }

 private:
  double radius_ = 0.25, max_distance_ = 0.1;
  int iterations_ = 20000, samples_ = 3, randomness_ = 5;
  float similarity_ = 0.9f, inlier_fraction_ = 0.25f;
  unsigned seed_ = 1;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(FpfhRansac)
}  // namespace ladderflow
