// What the file nodes of plugins/io and plugins/io_pcl share: ports,
// parameters, notes and outputs. The pair of each kind (io.read_cloud and
// io.read_cloud_pcl, ...) differ only in the function that reads or
// writes the file, given by `Files`:
//   struct Files {
//     static constexpr const char* type = "io.read_cloud";
//     static constexpr const char* doc = "...";
//     static PointCloud read(const std::string& path, std::size_t& dropped);           // ReadCloudNode
//     static PointCloud read(const std::string& path, std::size_t points,
//                            std::uint64_t seed, std::string& how);                    // ReadModelNode
//     static void write(const std::string& path, const PointCloud&, const std::string& pcd_format);  // WriteCloudNode
//   };
#pragma once

#include <stdexcept>
#include <string>

#include "ladderflow/plugin.hpp"

namespace ladderflow {

template <class Files>
class ReadCloudNode : public Node {
 public:
  static Contract contract() {
    Contract c(Files::type, Files::doc);
    c.output("out", PortType::Cloud, "the points, in the file's frame");
    c.output("dropped", PortType::Integer, "points dropped for a NaN or infinite coordinate");
    c.string("path", std::nullopt, "the PCD or PLY file");
    return c;
  }

  void configure(const Params& params) override { path_ = params.string("path"); }

  void process(ProcessContext& context) override {
    std::size_t dropped = 0;
    PointCloud cloud = Files::read(path_, dropped);
    if (dropped) context.note("dropped " + std::to_string(dropped) + " NaN points");
    context.output("out", std::move(cloud));
    context.output("dropped", static_cast<std::int64_t>(dropped));
  }

 private:
  std::string path_;
};

template <class Files>
class ReadModelNode : public Node {
 public:
  static Contract contract() {
    Contract c(Files::type, Files::doc);
    c.output("model", PortType::Model, "the model with its symmetries (for scoring)");
    c.output("cloud", PortType::CloudNormals, "the model's points with outward normals (the mesh's, or estimated for a cloud without them)");
    c.string("path", std::nullopt, "STL, PLY, OBJ or PCD file, in metres, in the model frame");
    c.integer("points", 20000, "points sampled from a mesh").range(10, 1e8);
    c.string("symmetry", std::string("half_turn_z"), "half_turn_z (identity and a half turn about z) or none");
    c.integer("seed", 1, "random seed of the sampling").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    path_ = p.string("path");
    points_ = static_cast<std::size_t>(p.integer("points"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    symmetry_ = p.string("symmetry");
    if (symmetry_ != "half_turn_z" && symmetry_ != "none")
      throw std::invalid_argument("symmetry must be half_turn_z or none, not '" + symmetry_ + "'");
  }

  void process(ProcessContext& context) override {
    Model model;
    model.name = path_;
    std::string how;
    model.cloud = Files::read(path_, points_, seed_, how);
    context.note(how);
    if (symmetry_ == "half_turn_z") {
      Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
      half(0, 0) = -1;
      half(1, 1) = -1;
      model.symmetries.push_back(half);
    }
    context.set_output("cloud", Value::cloud_with_normals(model.cloud));
    context.output("model", std::move(model));
  }

 private:
  std::string path_, symmetry_;
  std::size_t points_ = 20000;
  std::uint64_t seed_ = 1;
};

template <class Files>
class WriteCloudNode : public Node {
 public:
  static Contract contract() {
    Contract c(Files::type, Files::doc);
    c.runs_every_pass();
    c.input("in", PortType::Cloud, "the cloud to write");
    c.output("count", PortType::Integer, "points written");
    c.string("path", std::nullopt, "the file to write (.pcd or .ply); {pass} is replaced by the pass number");
    c.string("format", std::string("binary"), "PCD encoding: binary, binary_compressed or ascii");
    return c;
  }

  void configure(const Params& params) override {
    path_ = params.string("path");
    format_ = params.string("format");
    if (format_ != "binary" && format_ != "binary_compressed" && format_ != "ascii")
      throw std::invalid_argument("format must be binary, binary_compressed or ascii, not '" + format_ + "'");
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    std::string path = path_;
    const auto at = path.find("{pass}");
    if (at != std::string::npos) path.replace(at, 6, std::to_string(context.pass()));
    Files::write(path, cloud, format_);
    context.output("count", static_cast<std::int64_t>(cloud.size()));
  }

 private:
  std::string path_, format_;
};

}  // namespace ladderflow
